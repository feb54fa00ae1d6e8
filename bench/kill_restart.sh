#!/usr/bin/env bash
# The kill-and-restart loop: a run killed with SIGKILL at any moment leaves either nothing or a file that the
# next ordinary command continues, and the result is the uninterrupted run's, bit for bit. A small colony
# (about 2 s, a frame every 0.05 t*, every frame a restart point) is run once whole (the reference), then KILLS
# times killed at a random moment: a quarter of the kills uniformly in its first 0.2 s (the file's creation,
# its skeleton, its first frame), the rest uniformly over the whole run. After each kill the script does what
# a user would, without --force or removing anything:
#   the run had ended (OUT there)          -> OUT compared with the reference
#   OUT.part is there                      -> colony run --restart OUT.part -o CONT; colony join OUT.part CONT
#                                             compared with the reference; if the restart says the .part has
#                                             nothing to continue (no complete frame), colony run SCENE -o OUT
#                                             (which must replace it by itself) compared with the reference
#   nothing is there                       -> colony run SCENE -o OUT compared with the reference
# The comparison is tests/h5compare.py (every dataset and attribute; scene_path, the restart's "RUN[scene]",
# excepted). Counted: resumed bit-identical, fresh run after a kill that left nothing to continue, ended
# before the kill, and "by hand" (any command above failing, or a file that differs: kept in WORKDIR/bad-N).
# usage: bench/kill_restart.sh [KILLS (200)] [COLONY (build/colony)] [WORKDIR]
# Exit status 1 when any kill needed anything by hand.
set -u
case ${1:-} in -h | --help) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
kills=${1:-200}
colony=${2:-build/colony}
dir=${3:-$(mktemp -d "${TMPDIR:-/tmp}/kill_restart.XXXXXX")}
case $kills in '' | *[!0-9]*) echo "bench/kill_restart.sh: KILLS must be a positive integer, got '$kills'" >&2; exit 2 ;; esac
[ -x "$colony" ] || { echo "bench/kill_restart.sh: $colony is not an executable (build first)" >&2; exit 2; }
here=$(cd "$(dirname "$0")/.." && pwd)
py=/usr/bin/python3
cmp_ref() { $py "$here/tests/h5compare.py" "$1" "$dir/ref.h5" --ignore-attr scene_path >"$dir/cmp.out" 2>&1; }
mkdir -p "$dir"
cat >"$dir/k.ini" <<'EOF'
; bench/kill_restart.sh: a small colony, a frame (and restart point) every 0.05 t*
[model]
theta1 = 1e-2
theta2 = 1
[geometry]
type = free
[run]
seed = 5
t_end = 9
[output]
frame_dt = 0.05
EOF
pid=
stop_run() { [ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; }
trap stop_run EXIT
trap 'stop_run; exit 130' INT TERM
t0=$(date +%s.%N)
"$colony" run "$dir/k.ini" -o "$dir/ref.h5" --force --no-xdmf -q || { echo "bench/kill_restart.sh: the reference run failed" >&2; exit 1; }
dur=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.3f", b - a }')
echo "reference: $dir/ref.h5 in $dur s; $kills kills, a quarter in the first 0.2 s"
resumed=0 fresh=0 fresh_empty=0 ended=0 hand=0 early=0 journals=0
start=$SECONDS
for ((k = 1; k <= kills; k++)); do
  rm -f "$dir"/run.h5* "$dir"/cont.h5* "$dir"/joined.h5*
  if (( RANDOM % 4 == 0 )); then
    at=$(awk -v r=$RANDOM 'BEGIN { printf "%.3f", 0.2 * r / 32768 }')
    (( early++ ))
  else
    at=$(awk -v r=$RANDOM -v d="$dur" 'BEGIN { printf "%.3f", d * r / 32768 }')
  fi
  "$colony" run "$dir/k.ini" -o "$dir/run.h5" --no-xdmf -q >/dev/null 2>&1 &
  pid=$!
  sleep "$at"
  kill -9 $pid 2>/dev/null
  wait $pid 2>/dev/null
  pid=
  how= ok=0
  if [ -e "$dir/run.h5" ]; then
    how=ended
    cmp_ref "$dir/run.h5" && ok=1
  elif [ -e "$dir/run.h5.part" ]; then
    # killed inside a flush: the file ends in the flush's journal, which the restart's read replays (h5/vfd.c)
    [ "$(tail -c 40 "$dir/run.h5.part" | head -c 8 | tr -d '\000')" = colJRNL1 ] && ((journals++))
    if "$colony" run --restart "$dir/run.h5.part" -o "$dir/cont.h5" --no-xdmf -q >"$dir/restart.out" 2>&1; then
      how=resumed
      "$colony" join "$dir/run.h5.part" "$dir/cont.h5" -o "$dir/joined.h5" --no-xdmf >>"$dir/restart.out" 2>&1 &&
        cmp_ref "$dir/joined.h5" && ok=1
    elif grep -q 'nothing to continue\|no complete frame\|before its first' "$dir/restart.out"; then
      how=fresh
      "$colony" run "$dir/k.ini" -o "$dir/run.h5" --no-xdmf -q >>"$dir/restart.out" 2>&1 && cmp_ref "$dir/run.h5" && ok=1
    else
      how=restart-refused
    fi
  else
    how=fresh-empty
    "$colony" run "$dir/k.ini" -o "$dir/run.h5" --no-xdmf -q >"$dir/restart.out" 2>&1 && cmp_ref "$dir/run.h5" && ok=1
  fi
  if [ $ok = 1 ]; then
    case $how in ended) ((ended++)) ;; resumed) ((resumed++)) ;; fresh) ((fresh++)) ;; fresh-empty) ((fresh_empty++)) ;; esac
  else
    ((hand++))
    mkdir -p "$dir/bad-$k"
    cp "$dir"/run.h5* "$dir"/cont.h5 "$dir"/restart.out "$dir"/cmp.out "$dir/bad-$k/" 2>/dev/null
    echo "kill $k at $at s: $how, needs a hand: $(tail -c 300 "$dir/restart.out" "$dir/cmp.out" 2>/dev/null | tr '\n' ' ')" >&2
  fi
  if ((k % 20 == 0)); then echo "  $k kills ($((SECONDS - start)) s): $resumed resumed, $fresh + $fresh_empty fresh, $ended ended, $hand by hand"; fi
done
echo "kill_restart: $kills SIGKILLs ($early in the first 0.2 s) of a $dur s run, each followed by the next ordinary command:"
echo "  resumed bit-identical (restart + join = the uninterrupted run): $resumed"
echo "  a .part without a complete frame, replaced by a fresh run without --force (bit-identical): $fresh"
echo "  nothing written yet, a fresh run (bit-identical): $fresh_empty"
echo "  the run had ended (bit-identical): $ended"
echo "  (killed inside a flush, the .part ending in its journal, which colony's next read replayed: $journals)"
if [ "$hand" -gt 0 ]; then echo "  needed anything by hand: $hand (kept in $dir/bad-N)"; else echo "  needed anything by hand: 0"; fi
echo "  ($((SECONDS - start)) s; files in $dir)"
[ "$hand" -eq 0 ]
