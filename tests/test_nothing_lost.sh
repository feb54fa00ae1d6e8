#!/usr/bin/env bash
# Nothing lost: outputs are written as OUT.part and renamed only when complete, so a bad option, an output
# that names an input, a second run writing the same file, and a full disk each leave an earlier file of
# that name as it was, with one clear error and the right exit status (never a crash).
#   usage: tests/test_nothing_lost.sh path/to/colony [WORKDIR]
# The full-disk part mounts a 1 MiB tmpfs, which needs root: otherwise it is skipped with a message.
source "$(dirname "$0")/lib.sh"
small_colony "$tmp/s.ini" "t_end = 2" "[output]" "frame_dt = 0.2"
"$colony" run "$tmp/s.ini" -o "$tmp/run.h5" -q 2>/dev/null
"$colony" render "$tmp/run.h5" -o "$tmp/old.png" 2>/dev/null
"$colony" movie "$tmp/run.h5" -o "$tmp/old.mp4" --size 64x64 2>/dev/null
cp "$tmp/run.h5" "$tmp/run.copy"
cp "$tmp/s.ini" "$tmp/s.copy"
cp "$tmp/old.png" "$tmp/png.copy"
cp "$tmp/old.mp4" "$tmp/mp4.copy"
check "the reference outputs exist" "[ -s '$tmp/run.h5' ] && [ -s '$tmp/old.png' ] && [ -s '$tmp/old.mp4' ]"
intact() { cmp -s "$tmp/run.h5" "$tmp/run.copy" && cmp -s "$tmp/s.ini" "$tmp/s.copy" && cmp -s "$tmp/old.png" "$tmp/png.copy" &&
  cmp -s "$tmp/old.mp4" "$tmp/mp4.copy" && [ -z "$(ls "$tmp" | grep '\.part$')" ]; }

# -o naming an input (the same path, or a symlink to it)
"$colony" run "$tmp/s.ini" -o "$tmp/s.ini" -q 2>"$tmp/e"; st=$?
check "run -o SCENE: exit 2, '$(cat "$tmp/e")'" "[ $st -eq 2 ] && grep -q 'is an input' '$tmp/e' && intact"
ln -sf "$tmp/run.h5" "$tmp/alias.mp4"
ln -sf "$tmp/run.h5" "$tmp/alias.png"
"$colony" render "$tmp/run.h5" -o "$tmp/alias.png" 2>"$tmp/e"; st=$?
check "render -o RUN (a symlink to it named .png): exit 2, '$(cat "$tmp/e")'" "[ $st -eq 2 ] && grep -q 'is an input' '$tmp/e' && intact"
"$colony" movie "$tmp/run.h5" -o "$tmp/alias.mp4" 2>"$tmp/e"; st=$?
check "movie -o RUN (a symlink named .mp4): exit 2" "[ $st -eq 2 ] && grep -q 'is an input' '$tmp/e' && intact"
"$colony" panel "$tmp/run.h5" -o "$tmp/alias.png" 2>"$tmp/e"; st=$?
check "panel -o RUN (a symlink named .png): exit 2" "[ $st -eq 2 ] && grep -q 'is an input' '$tmp/e' && intact"
rm -f "$tmp/alias.mp4" "$tmp/alias.png"
"$colony" render "$tmp/run.h5" -o "$tmp/x.jpg" 2>"$tmp/e"; st=$?
check "render -o x.jpg: exit 2, nothing written ('$(head -c 100 "$tmp/e")')" "[ $st -eq 2 ] && [ ! -e '$tmp/x.jpg' ] && grep -q 'ending in .png' '$tmp/e'"
"$colony" movie "$tmp/run.h5" -o "$tmp/x.avi" 2>"$tmp/e"; st=$?
check "movie -o x.avi: exit 2, nothing written" "[ $st -eq 2 ] && [ ! -e '$tmp/x.avi' ] && grep -q 'ending in .mp4' '$tmp/e'"
ln "$tmp/run.h5" "$tmp/hard.h5"
"$colony" run --restart "$tmp/run.h5" -o "$tmp/hard.h5" -q 2>"$tmp/e"; st=$?
rm -f "$tmp/hard.h5"
check "run --restart RUN -o a hard link to RUN: exit 2" "[ $st -eq 2 ] && intact"

# a bad option with an existing output, and numbers parsed whole
"$colony" render "$tmp/run.h5" -o "$tmp/old.png" --color bogus 2>/dev/null; st=$?
check "render --color bogus: exit 2, old PNG intact" "[ $st -eq 2 ] && intact"
"$colony" movie "$tmp/run.h5" -o "$tmp/old.mp4" --fps 2.5 2>"$tmp/e"; st=$?
check "movie --fps 2.5: exit 2 ('$(cat "$tmp/e")'), old MP4 intact" "[ $st -eq 2 ] && intact"
"$colony" movie "$tmp/run.h5" -o "$tmp/old.mp4" --size 100xabc 2>/dev/null; st=$?
check "movie --size 100xabc: exit 2, old MP4 intact" "[ $st -eq 2 ] && intact"
"$colony" analyze "$tmp/run.h5" profiles --at abc >/dev/null 2>&1; st=$?
check "analyze --at abc: exit 2" "[ $st -eq 2 ]"
"$colony" run "$tmp/s.ini" -o "$tmp/run.h5" --set model.theta1=abc -q 2>/dev/null; st=$?
check "run --set model.theta1=abc: exit 2, old run intact" "[ $st -eq 2 ] && intact"
"$colony" panel "$tmp/run.h5" -o "$tmp/old.png" --cols bogus 2>/dev/null; st=$?
check "panel --cols bogus: exit 2, old PNG intact" "[ $st -eq 2 ] && intact"

# Ctrl-C in the middle of a movie: exit 130, the .part removed, the earlier movie intact
"$colony" run "$tmp/s.ini" --set run.t_end=6 --set output.frame_dt=0.05 -o "$tmp/long.h5" -q 2>/dev/null
"$colony" movie "$tmp/long.h5" -o "$tmp/old.mp4" --size 1024x1024 2>/dev/null &
pid=$!
for _ in $(seq 200); do [ -e "$tmp/old.mp4.part" ] && break; sleep 0.02; done
kill -INT $pid
wait $pid
st=$?
check "SIGINT during a movie: exit $st (130 expected), no .part left, the earlier movie intact" "[ $st -eq 130 ] && intact"

# two runs writing the same output; the file a killed run left; the file of a run killed before its first frame
"$colony" run "$tmp/s.ini" --set run.t_end=1000 -o "$tmp/two.h5" -q 2>/dev/null &
pid=$!
# offsets has frames + 1 entries: wait for two complete frames
for _ in $(seq 200); do [ "$(h5_frames "$tmp/two.h5.part")" -ge 3 ] 2>/dev/null && break; sleep 0.05; done
"$colony" run "$tmp/s.ini" -o "$tmp/two.h5" -q 2>"$tmp/e"; st=$?
check "a second run writing the same output: exit 2, the first is running ($(head -c 140 "$tmp/e"))" \
  "[ $st -eq 2 ] && grep -q 'two.h5.part is being written by a running colony' '$tmp/e' && kill -0 $pid"
"$colony" run "$tmp/s.ini" -o "$tmp/two.h5" --force -q 2>"$tmp/e"; st=$?
check "... --force does not override a running run's file: exit 2" \
  "[ $st -eq 2 ] && grep -q 'being written by a running colony' '$tmp/e' && kill -0 $pid"
kill -9 $pid; wait $pid 2>/dev/null
"$colony" run "$tmp/s.ini" -o "$tmp/two.h5" -q 2>"$tmp/e"; st=$?
check "the file a killed run left (with frames) is not overwritten: exit 2, the message says how to continue it" \
  "[ $st -eq 2 ] && grep -q 'complete frames' '$tmp/e' && grep -q 'restart' '$tmp/e' && h5dump -H '$tmp/two.h5.part' >/dev/null 2>&1"
rm -f "$tmp/two.h5.part"
# killed in its first moments: an OUT.part of HDF5's first bytes and nothing readable (here: its first 808 bytes)
head -c 808 "$tmp/run.h5" > "$tmp/early.h5.part"
"$colony" run --restart "$tmp/early.h5.part" -o "$tmp/early_r.h5" -q 2>"$tmp/e"; st=$?
check "a restart of a run killed before its first frame: exit 2, it says there is nothing to continue ($(head -c 100 "$tmp/e"))" \
  "[ $st -eq 2 ] && grep -q 'before its first complete frame' '$tmp/e'"
"$colony" run "$tmp/s.ini" -o "$tmp/early.h5" 2>"$tmp/e"; st=$?
check "... and a fresh run to the same output replaces it without --force, and says so" \
  "[ $st -eq 0 ] && grep -q 'replaced .*early.h5.part' '$tmp/e' && [ ! -e '$tmp/early.h5.part' ] && h5dump -H '$tmp/early.h5' >/dev/null 2>&1"

# the sidecars beside -o: a user's own OUT.xmf is never replaced (refused before the run, exit 2), colony's is
echo "my notes" > "$tmp/side.xmf"
"$colony" run "$tmp/s.ini" -o "$tmp/side.h5" -q 2>"$tmp/e"; st=$?
check "a user's OUT.xmf beside -o: refused before anything runs (exit $st: $(cat "$tmp/e")), the file as it was" \
  "[ $st -eq 2 ] && [ \"\$(cat '$tmp/side.xmf')\" = 'my notes' ] && grep -q 'side.xmf exists and is not colony' '$tmp/e' && [ ! -e '$tmp/side.h5' ]"
echo "my data" > "$tmp/side.xmf.hdf5"; rm -f "$tmp/side.xmf"
"$colony" run "$tmp/s.ini" -o "$tmp/side.h5" -q 2>"$tmp/e"; st=$?
check "a user's OUT.xmf.hdf5 with no XMF: refused likewise (exit $st)" \
  "[ $st -eq 2 ] && [ \"\$(cat '$tmp/side.xmf.hdf5')\" = 'my data' ] && grep -q 'side.xmf.hdf5 exists' '$tmp/e'"
rm -f "$tmp/side.xmf.hdf5"
rm -f "$tmp/side.xmf"
"$colony" run "$tmp/s.ini" -o "$tmp/side.h5" -q --force 2>/dev/null
"$colony" run "$tmp/s.ini" -o "$tmp/side.h5" -q --force 2>"$tmp/e"; st=$?
check "... and colony's own is rewritten by the next run, silently" "[ $st -eq 0 ] && [ ! -s '$tmp/e' ] && grep -q 'colony:' '$tmp/side.xmf'"

# every output under the same rules (sim/outfile.h): a file in the way that is not colony's of that kind is refused
# without --force, before anything is written; colony's own picture or movie is made again; never an input
echo "not a picture" > "$tmp/mine.png"; echo "not a movie" > "$tmp/mine.mp4"; echo "my table" > "$tmp/mine.xyz"
"$colony" render "$tmp/run.h5" -o "$tmp/mine.png" 2>"$tmp/e"; st=$?
check "render -o over a user's file: exit 2 ($(cat "$tmp/e")), the file as it was" \
  "[ $st -eq 2 ] && grep -q 'is not colony' '$tmp/e' && [ \"\$(cat '$tmp/mine.png')\" = 'not a picture' ] && intact"
"$colony" render "$tmp/run.h5" -o "$tmp/mine.png" --force 2>/dev/null; st=$?
check "... with --force it is replaced by a PNG" "[ $st -eq 0 ] && head -c 4 '$tmp/mine.png' | grep -q PNG"
"$colony" render "$tmp/run.h5" -o "$tmp/mine.png" --color type 2>/dev/null; st=$?
check "... and that colony PNG is made again without --force" "[ $st -eq 0 ] && [ -z \"\$(ls '$tmp' | grep '\\.part$')\" ]"
"$colony" movie "$tmp/run.h5" -o "$tmp/mine.mp4" --size 64x64 2>"$tmp/e"; st=$?
check "movie -o over a user's file: exit 2, the file as it was" \
  "[ $st -eq 2 ] && grep -q 'is not colony' '$tmp/e' && [ \"\$(cat '$tmp/mine.mp4')\" = 'not a movie' ]"
"$colony" movie "$tmp/run.h5" -o "$tmp/old.mp4" --size 64x64 2>"$tmp/e"; st=$?
check "movie -o over colony's own movie: made again (exit $st)" "[ $st -eq 0 ] && ffprobe -v error '$tmp/old.mp4'"
cp "$tmp/old.mp4" "$tmp/mp4.copy"
"$colony" panel "$tmp/run.h5" -o "$tmp/mine.png" --force 2>/dev/null
echo "not a picture" > "$tmp/mine2.png"
"$colony" panel "$tmp/run.h5" -o "$tmp/mine2.png" 2>"$tmp/e"; st=$?
check "panel -o over a user's file: exit 2, the file as it was" "[ $st -eq 2 ] && [ \"\$(cat '$tmp/mine2.png')\" = 'not a picture' ]"
"$colony" export "$tmp/run.h5" --format extxyz -o "$tmp/mine.xyz" 2>"$tmp/e"; st=$?
check "export -o over an existing file: exit 2 ($(cat "$tmp/e")), the file as it was" \
  "[ $st -eq 2 ] && grep -q 'give --force' '$tmp/e' && [ \"\$(cat '$tmp/mine.xyz')\" = 'my table' ]"
"$colony" export "$tmp/run.h5" --format extxyz -o "$tmp/mine.xyz" --force 2>/dev/null; st=$?
check "... with --force it is replaced" "[ $st -eq 0 ] && head -1 '$tmp/mine.xyz' | grep -q '^[0-9]'"
cp "$tmp/run.h5" "$tmp/sib.hdf5"
"$colony" export "$tmp/sib.hdf5" --format xdmf -o "$tmp/sib" --force 2>"$tmp/e"; st=$?
check "export --format xdmf -o STEM whose companion STEM.hdf5 is the input: exit 2 even with --force, the input intact" \
  "[ $st -eq 2 ] && grep -q 'is an input' '$tmp/e' && cmp -s '$tmp/sib.hdf5' '$tmp/run.copy' && [ ! -e '$tmp/sib' ]"
"$colony" join "$tmp/run.h5" -o "$tmp/mine.xyz" 2>"$tmp/e"; st=$?
check "join -o over an existing file: exit 2, the file as it was" "[ $st -eq 2 ] && head -1 '$tmp/mine.xyz' | grep -q '^[0-9]'"
mkdir -p "$tmp/frames_in_way" && echo "mine" > "$tmp/frames_in_way/frame_00002.png"
"$colony" run "$tmp/s.ini" -o "$tmp/fr.h5" --frames "$tmp/frames_in_way" --size 64 -q 2>"$tmp/e"; st=$?
check "run --frames DIR with a user's frame_00002.png: refused before the run (exit 2 naming it), nothing written" \
  "[ $st -eq 2 ] && grep -q 'frame_00002.png exists and is not colony' '$tmp/e' && [ \"\$(cat '$tmp/frames_in_way/frame_00002.png')\" = mine ] && [ ! -e '$tmp/fr.h5' ] && [ ! -e '$tmp/frames_in_way/frame_00000.png' ]"
# an output whose .part is an input: the killed run's file joined or continued into OUT
cp "$tmp/run.h5" "$tmp/k.h5.part"
"$colony" join "$tmp/k.h5.part" -o "$tmp/k.h5" 2>"$tmp/e"; st=$?
check "join RUN.h5.part -o RUN.h5 (written as the input): exit 2 ($(cat "$tmp/e")), the input intact" \
  "[ $st -eq 2 ] && grep -q 'which is an input' '$tmp/e' && cmp -s '$tmp/k.h5.part' '$tmp/run.copy' && [ ! -e '$tmp/k.h5' ]"
"$colony" run --restart "$tmp/k.h5.part" -o "$tmp/k.h5" -q 2>"$tmp/e"; st=$?
check "run --restart RUN.h5.part -o RUN.h5: exit 2 before anything runs, the input intact" \
  "[ $st -eq 2 ] && grep -q 'which is an input' '$tmp/e' && cmp -s '$tmp/k.h5.part' '$tmp/run.copy'"
rm -f "$tmp/k.h5.part"
mkfifo "$tmp/fifo" && "$colony" export "$tmp/run.h5" --format extxyz -o "$tmp/fifo" --force 2>"$tmp/e"; st=$?
check "export -o a FIFO, even with --force: exit 2 ($(cat "$tmp/e")), still a FIFO" "[ $st -eq 2 ] && [ -p '$tmp/fifo' ]"
rm -f "$tmp/fifo"
"$colony" movie "$tmp/run.h5" -o "$tmp/nodir/x.mp4" --size 64x64 2>"$tmp/e"; st=$?
check "movie -o into a missing folder: exit 2 before anything is drawn, naming the folder" "[ $st -eq 2 ] && grep -q 'no folder .*nodir' '$tmp/e'"
# a .part that is not this command's: another run's being written, a killed run's with frames, a symlink
small_colony "$tmp/slow.ini" "t_end = 6" "[output]" "frame_dt = 0.05"
"$colony" run "$tmp/slow.ini" -o "$tmp/live.h5" -q 2>/dev/null &
lpid=$!
for _ in $(seq 200); do [ -e "$tmp/live.h5.part" ] && break; sleep 0.02; done
"$colony" join "$tmp/run.h5" -o "$tmp/live.h5" 2>"$tmp/e"; st=$?
"$colony" export "$tmp/run.h5" --format extxyz -o "$tmp/live.h5" 2>"$tmp/e2"; st2=$?
wait $lpid; lst=$?
check "join and export -o OUT while a run writes OUT.part: exit 2 ($(head -c 150 "$tmp/e")), and the run ends well (exit $lst)" \
  "[ $st -eq 2 ] && [ $st2 -eq 2 ] && grep -q 'being written by a running colony' '$tmp/e' && [ $lst -eq 0 ] && h5dump -H '$tmp/live.h5' >/dev/null 2>&1"
cp "$tmp/run.h5" "$tmp/killed.h5.part"
"$colony" join "$tmp/run.h5" -o "$tmp/killed.h5" 2>"$tmp/e"; st=$?
check "join -o OUT over a killed run's OUT.part with frames: exit 2 ($(head -c 120 "$tmp/e")...), the .part intact" \
  "[ $st -eq 2 ] && grep -q 'complete frames' '$tmp/e' && cmp -s '$tmp/killed.h5.part' '$tmp/run.copy'"
rm -f "$tmp/killed.h5.part"
echo "precious" > "$tmp/precious.txt" && ln -s "$tmp/precious.txt" "$tmp/q.png.part"
"$colony" render "$tmp/run.h5" -o "$tmp/q.png" 2>"$tmp/e"; st=$?
check "render -o OUT with OUT.part a symlink: exit 2, what it points to intact" \
  "[ $st -eq 2 ] && grep -q 'not a regular file' '$tmp/e' && [ \"\$(cat '$tmp/precious.txt')\" = precious ] && [ ! -e '$tmp/q.png' ]"
rm -f "$tmp/q.png.part"
echo "a failed write" > "$tmp/stale.png.part"
"$colony" render "$tmp/run.h5" -o "$tmp/stale.png" 2>/dev/null; st=$?
check "... a failed picture's leftover OUT.part is replaced (exit $st)" "[ $st -eq 0 ] && [ ! -e '$tmp/stale.png.part' ] && head -c 4 '$tmp/stale.png' | grep -q PNG"
"$colony" run "$tmp/s.ini" -o "$tmp/same.mp4" --movie "$tmp/./same.mp4" -q 2>"$tmp/e"; st=$?
check "run -o X.mp4 --movie ./X.mp4: exit 2 before the run" "[ $st -eq 2 ] && grep -q 'name one file' '$tmp/e' && [ ! -e '$tmp/same.mp4' ]"
"$colony" run "$tmp/s.ini" -o "$tmp/mv.h5" --movie "$tmp/nodir/m.mp4" -q 2>"$tmp/e"; st=$?
check "run --movie into a missing folder: exit 2 before the run ($(cat "$tmp/e")), no -o file" \
  "[ $st -eq 2 ] && grep -q 'no folder' '$tmp/e' && [ ! -e '$tmp/mv.h5' ]"
"$colony" run "$tmp/s.ini" -o "$tmp/again.h5" -q 2>/dev/null && rm -f "$tmp/again.h5" "$tmp/again.xmf"
"$colony" run "$tmp/s.ini" -o "$tmp/again.h5" -q 2>"$tmp/e"; st=$?
check "a run again after removing OUT.h5 and OUT.xmf (colony's OUT.xmf.hdf5 left, its mark inside): exit $st" "[ $st -eq 0 ]"

# no fixed path buffer: a 1,500-byte path (PATH_MAX is 4096) is written where asked, not cut
long=$tmp; for k in 1 2 3 4 5 6; do long=$long/$(printf 'd%.0s' $(seq 240)); done
mkdir -p "$long"
"$colony" render "$tmp/run.h5" -o "$long/pic.png" 2>"$tmp/e"; st=$?
"$colony" run "$tmp/s.ini" -o "$long/run.h5" -q 2>>"$tmp/e"; st2=$?
check "render and run to a ${#long}-byte folder: both written there (exit $st, $st2)" \
  "[ $st -eq 0 ] && [ $st2 -eq 0 ] && [ -s '$long/pic.png' ] && [ -s '$long/run.h5' ] && [ -s '$long/run.xmf' ]"
rm -rf "$tmp/dddd"* "$tmp/d"*[d]

# a full disk
if [ "$(id -u)" -ne 0 ] || ! mkdir -p "$tmp/full" || ! mount -t tmpfs -o size=1m tmpfs "$tmp/full" 2>/dev/null; then
  echo "skip - a full disk: needs root to mount a small tmpfs"
else
  d=$tmp/full
  # a test stopped half way must not leave the tmpfs mounted (the next run could not remove its folder)
  trap 'umount "$d" 2>/dev/null' EXIT
  cp "$tmp/run.h5" "$tmp/old.png" "$tmp/old.mp4" "$d/"
  head -c 1048576 /dev/zero >"$d/filler" 2>/dev/null
  rm -f "$d/filler" && head -c $(( $(df -k --output=avail "$d" | tail -1) * 1024 - 120000 )) /dev/zero >"$d/filler"
  "$colony" run "$tmp/s.ini" --set run.t_end=6 -o "$d/run.h5" --force -q 2>"$tmp/e"; st=$?
  check "run onto a full disk: exit 1 (not a crash: $st), one error naming the file ($(head -c 160 "$tmp/e"))" \
    "[ $st -eq 1 ] && [ \$(grep -c 'error' '$tmp/e') -eq 1 ] && grep -q 'run.h5.part' '$tmp/e' && grep -q 'No space left' '$tmp/e'"
  check "... the earlier run.h5 intact, and run.h5.part readable whole (its last complete flush)" \
    "cmp -s '$d/run.h5' '$tmp/run.copy' && h5dump '$d/run.h5.part' >/dev/null 2>&1"
  rm -f "$d/run.h5.part"
  rm -f "$d/filler" && head -c $(( $(df -k --output=avail "$d" | tail -1) * 1024 - 20000 )) /dev/zero >"$d/filler"
  "$colony" render "$tmp/run.h5" -o "$d/old.png" --size 2048x2048 2>"$tmp/e"; st=$?
  check "render onto a full disk: exit 1 naming old.png.part, old PNG intact, no .part left" \
    "[ $st -eq 1 ] && grep -q 'old.png.part' '$tmp/e' && cmp -s '$d/old.png' '$tmp/png.copy' && [ ! -e '$d/old.png.part' ]"
  "$colony" movie "$tmp/run.h5" -o "$d/old.mp4" --size 512x512 2>"$tmp/e"; st=$?
  check "movie onto a full disk: exit 1 naming old.mp4.part, old MP4 intact, no .part left" \
    "[ $st -eq 1 ] && grep -q 'old.mp4.part' '$tmp/e' && cmp -s '$d/old.mp4' '$tmp/mp4.copy' && [ ! -e '$d/old.mp4.part' ]"
  # the commands that write HDF5 besides run: join and export's XDMF companion (they crashed at exit: HDF5's exit
  # handler closed again a file whose close had failed)
  rm -f "$d/filler" && head -c $(( $(df -k --output=avail "$d" | tail -1) * 1024 - 20000 )) /dev/zero >"$d/filler"
  "$colony" run "$tmp/s.ini" --set run.t_end=6 --set output.frame_dt=0.05 -o "$tmp/big.h5" -q 2>/dev/null
  "$colony" join "$tmp/big.h5" -o "$d/j.h5" 2>"$tmp/e"; st=$?
  check "join onto a full disk: exit 1 (not a crash: $st), no file or .part left ($(head -c 100 "$tmp/e"))" \
    "[ $st -eq 1 ] && grep -q 'error' '$tmp/e' && [ ! -e '$d/j.h5' ] && [ ! -e '$d/j.h5.part' ]"
  "$colony" export "$tmp/big.h5" --format xdmf -o "$d/x.xmf" 2>"$tmp/e"; st=$?
  check "export --format xdmf onto a full disk: exit 1 (not a crash: $st), no file or .part left" \
    "[ $st -eq 1 ] && grep -q 'error' '$tmp/e' && [ -z \"\$(ls '$d' | grep -e '^x\\.')\" ]"
  umount "$d" && trap - EXIT
fi
finish
