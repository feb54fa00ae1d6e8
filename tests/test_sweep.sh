#!/usr/bin/env bash
# colony sweep on one machine: a grid's runs, names and manifest; a bad sweep file stops before any run; a rerun
# redoes nothing; new values add only their runs; a missing file is redone; a failed run waits for
# --retry-failed; a sweep killed (SIGKILL of all its processes) or interrupted (SIGINT) is completed by the next
# one into the same files an uninterrupted sweep makes (every dataset and attribute, tests/h5compare.py); one
# sweep a folder at a time. And colony run in batch: exit codes, --force, progress lines in a log, --check.
#   usage: tests/test_sweep.sh path/to/colony [WORKDIR]
source "$(dirname "$0")/lib.sh"
cd "$tmp"
py=/usr/bin/python3
small_colony s.ini "t_end = 3" "[output]" "frame_dt = 0.25"
cat >g.sweep <<'EOF'
[sweep]
scene = s.ini
seeds = 1, 2
[grid]
model.theta2 = 0.1, 1   ; two values
model.theta1 = 1e-2, 4e-2
[set]
run.t_end = 2.5
EOF
col() { # manifest column of a file's row: col DIR FILE COLUMN
  $py -c "import csv,sys; r=[x for x in csv.DictReader(open('$1/manifest.csv')) if x['file']=='$2']; print(r[0]['$3'] if r else 'none')"
}

# bad sweep files: file:line and the key, exit 2, nothing written
bad() { # name, expected text, sweep lines...
  local name=$1 want=$2
  shift 2
  printf '%s\n' "$@" >"$name.sweep"
  "$colony" sweep "$name.sweep" -o "out_$name" 2>"$name.err"
  local st=$?
  check "bad sweep ($name): exit 2, '$(head -c 150 "$name.err")'" \
    "[ $st -eq 2 ] && grep -q -- '$want' '$name.err' && [ ! -e out_$name ]"
}
bad section "section.sweep:3: unknown section \[grids\]" "[sweep]" "scene = s.ini" "[grids]" "model.theta1 = 1"
bad key "key.sweep:2: \[sweep\]: unknown key .scenes." "[sweep]" "scenes = s.ini"
bad empty "empty.sweep:4: model.theta1: an empty value" "[sweep]" "scene = s.ini" "[grid]" "model.theta1 = 1e-2, , 3e-2"
bad twice "twice.sweep:4: model.theta1: the value .1e-2. is given twice" "[sweep]" "scene = s.ini" "[grid]" "model.theta1 = 1e-2, 1e-2"
bad noscene "noscene.sweep: \[sweep\] scene: missing" "[grid]" "model.theta1 = 1e-2"
bad nofile "nofile.sweep:2: \[sweep\] scene: cannot open" "[sweep]" "scene = nothere.ini"
bad seeds "seeds.sweep:3: \[sweep\] seeds: .x. is not a non-negative integer" "[sweep]" "scene = s.ini" "seeds = 1, x"
bad value "value.sweep:5: run theta2=1_theta1=-1: .*theta1: expected a number > 0" "[sweep]" "scene = s.ini" "[grid]" "model.theta2 = 1" "model.theta1 = 1e-2, -1"
bad unknown "unknown.sweep:4: run" "[sweep]" "scene = s.ini" "[grid]" "model.bogus = 1, 2"
bad long "long.sweep:3: line longer than" "[sweep]" "scene = s.ini" "seeds = $(seq -s ', ' 1 80)"
# four values of 150 characters: the name passes its 512-byte buffer (the fuzzer's find: no write past it)
v150=$(printf 'x%.0s' $(seq 150))
bad longname "longname.sweep:4: the run name .* is longer than 200 characters" "[sweep]" "scene = s.ini" "[grid]" "run.t_end = 1$v150" "run.dt = 1$v150" "model.theta1 = 1$v150" "model.theta2 = 1$v150"
bad sameseed "sameseed.sweep:3: \[sweep\] seeds: .1. and .01. are the same seed" "[sweep]" "scene = s.ini" "seeds = 1, 01"
printf '[sweep]\nscene = s.ini\n[grid]\nmodel.theta1 = 1e-2,\n    4e-2, 2e-2\nmodel.theta2 = 1\n' >cont.sweep
# -o A/B/C: the folder and its missing parents are made (mkdir -p); a file in the way is named
printf '[sweep]\nscene = s.ini\n[set]\nrun.t_end = 0.2\n' >deepo.sweep
"$colony" sweep deepo.sweep -o new1/new2/out >/dev/null 2>&1; st=$?
check "-o new1/new2/out: exit $st, the folder and its parents made, the run in it" "[ $st -eq 0 ] && [ -s new1/new2/out/runs/run.h5 ]"
: >afile
"$colony" sweep deepo.sweep -o afile/out 2>afile.err; st=$?
check "-o afile/out under a file: exit $st, '$(cat afile.err)'" "[ $st -eq 2 ] && grep -q 'cannot create afile/out: Not a directory' afile.err"
"$colony" sweep deepo.sweep -o "" 2>empty.err; st=$?
check "-o '' (empty): exit $st, '$(cat empty.err)', no /runs made" "[ $st -eq 2 ] && grep -q 'needs a folder' empty.err"
"$colony" sweep cont.sweep -o cont --dry-run >cont.out 2>&1
check "a list continued on an indented line: 3 runs" "[ \$(grep -c pending cont.out) -eq 3 ]"
check "... the scene's own message names the key (model.bogus)" "grep -q 'bogus' unknown.err"
# [zip]: lists that vary together are one axis (2 x 3 runs, not 2 x 3 x 3); a value may repeat there
printf '[sweep]\nscene = s.ini\n[grid]\nmodel.theta2 = 1, 10\n[zip]\nmodel.theta1 = 1e-2, 4e-2, 2e-2\nrun.t_end = 1, 2, 1\n' >zip.sweep
"$colony" sweep zip.sweep -o zip --dry-run >zip.out 2>&1
check "[zip]: 2 x 3 runs, each with its row's values (theta2=10_theta1=4e-2_t_end=2)" \
  "[ \$(grep -c pending zip.out) -eq 6 ] && grep -q 'runs/theta2=10_theta1=4e-2_t_end=2.h5' zip.out && ! grep -q 'theta1=4e-2_t_end=1' zip.out"
bad ziplen "ziplen.sweep:5: \[zip\] run.t_end has 2 values, model.theta1 (line 4) 3" "[sweep]" "scene = s.ini" "[zip]" "model.theta1 = 1e-2, 4e-2, 2e-2" "run.t_end = 1, 2"
bad zipsame "zipsame.sweep:4: \[zip\] positions 1 and 3 have the same values in every key" "[sweep]" "scene = s.ini" "[zip]" "model.theta1 = 1e-2, 4e-2, 1e-2" "run.t_end = 1, 2, 1"
bad zipset "zipset.sweep:7: \[set\] run.t_end is also swept in \[zip\] (line 5)" "[sweep]" "scene = s.ini" "[zip]" "model.theta1 = 1e-2, 4e-2" "run.t_end = 1, 2" "[set]" "run.t_end = 3"
bad zipgrid "zipgrid.sweep:6: model.theta1: given twice (first at line 4)" "[sweep]" "scene = s.ini" "[grid]" "model.theta1 = 1e-2, 4e-2" "[zip]" "model.theta1 = 1e-2, 2e-2"

# the sweep
"$colony" sweep g.sweep -o ref --jobs 1 2>ref.log; st=$?
check "a sweep of 2 x 2 values x 2 seeds: exit 0, 8 files" "[ $st -eq 0 ] && [ \$(ls ref/runs/*.h5 | wc -l) -eq 8 ]"
check "file names from the values: runs/theta2=0.1_theta1=4e-2_seed=2.h5, with its .xmf (ParaView, meshio)" \
  "[ -f 'ref/runs/theta2=0.1_theta1=4e-2_seed=2.h5' ] && [ -f 'ref/runs/theta2=0.1_theta1=4e-2_seed=2.xmf' ] && [ -f 'ref/runs/theta2=0.1_theta1=4e-2_seed=2.xmf.hdf5' ]"
check "manifest columns" "head -1 ref/manifest.csv | grep -qxF 'model.theta2,model.theta1,seed,file,status,exit,wall[s],t[t*],cells,size[chi],message'"
check "every row done, exit 0" "[ \$(grep -c ',done,0,' ref/manifest.csv) -eq 8 ]"
f='runs/theta2=1_theta1=1e-2_seed=1.h5'
check "a row's t and cells are its file's last frame ($(col ref "$f" "t[t*]"), $(col ref "$f" cells) cells)" \
  "$py -c \"import h5py,sys; h=h5py.File('ref/$f'); o=h['frames/offset'][:]; ty=h['cells/type'][o[-2]:o[-1]]; t=h['frames/time'][-1]; sys.exit(0 if abs(t-$(col ref "$f" "t[t*]"))<1e-5 and (ty==0).sum()==$(col ref "$f" cells) else 1)\""
check "a run's seed is its row's (the file's seed attribute)" \
  "$py -c \"import h5py,sys; sys.exit(0 if h5py.File('ref/runs/theta2=1_theta1=1e-2_seed=2.h5').attrs['seed']==2 else 1)\""
check "whole-sweep progress on stderr" "grep -q 'of 8 done' ref.log"

# a rerun redoes nothing
md5sum ref/runs/*.h5 >sums
"$colony" sweep g.sweep -o ref 2>rerun.log; st=$?
check "a rerun: exit 0, nothing run, files untouched ($(head -1 rerun.log | cut -c1-80))" \
  "[ $st -eq 0 ] && grep -q '8 done, 0 to start' rerun.log && md5sum -c --quiet sums"
# --dry-run writes nothing
"$colony" sweep g.sweep -o dry --dry-run >dry.out 2>&1
check "--dry-run lists 8 runs, longest predicted first, and writes nothing" \
  "[ \$(grep -c 'pending' dry.out) -eq 8 ] && [ ! -e dry ] && head -3 dry.out | tail -1 | grep -q 'theta1=1e-2'"

# new values add only their runs; a missing file is redone
sed 's/^model.theta2 = 0.1, 1 .*/model.theta2 = 0.1, 1, 3/' g.sweep >g3.sweep
cp -r ref grow
rm 'grow/runs/theta2=0.1_theta1=1e-2_seed=1.h5'
md5sum grow/runs/*.h5 >sums3
"$colony" sweep g3.sweep -o grow 2>grow.log; st=$?
check "a new value: its 4 runs and the missing one run, nothing else ($(head -1 grow.log | cut -c1-90))" \
  "[ $st -eq 0 ] && grep -q '12 runs of g3.sweep: 7 done, 5 to start' grow.log && md5sum -c --quiet sums3 && [ \$(ls grow/runs/*.h5 | wc -l) -eq 12 ]"
check "... the redone run is the same as before" "$py $here/tests/h5compare.py 'ref/runs/theta2=0.1_theta1=1e-2_seed=1.h5' 'grow/runs/theta2=0.1_theta1=1e-2_seed=1.h5'"

# a failed run: recorded; not rerun without --retry-failed
cat >f.sweep <<'EOF'
[sweep]
scene = s.ini
[grid]
run.dt = 1e-3, 0.5   ; 0.5 exceeds explicit Euler's bound: that run fails
[set]
run.integrator = euler
run.t_end = 0.5
EOF
"$colony" sweep f.sweep -o fail 2>fail.log; st=$?
check "a failing run: sweep exit 1, row failed with colony run's exit 2 and the reason" \
  "[ $st -eq 1 ] && [ '$(col fail runs/dt=0.5.h5 status)' = failed ] && [ '$(col fail runs/dt=0.5.h5 exit)' = 2 ] && grep -q 'stability bound' fail/manifest.csv && [ '$(col fail runs/dt=1e-3.h5 status)' = done ]"
"$colony" sweep f.sweep -o fail 2>fail2.log
check "... a rerun leaves it failed and runs nothing" "grep -q '1 done, 1 failed left as they are (--retry-failed runs them again), 0 to start' fail2.log && [ '$(col fail runs/dt=0.5.h5 status)' = failed ]"
"$colony" sweep f.sweep -o fail --retry-failed 2>fail3.log
check "... --retry-failed runs it again" "grep -q '1 done, retrying 1 failed, 0 to start' fail3.log"

# a plan of any size in n log n: 1e5 runs (one list of 1e5 seeds, 10 a line) planned with --dry-run. Measured
# 1.6 s (2 cores, 2026-12-24); its quadratic checks took 50 s before. The bound, 20 s, sits between the two
# plan_1e5 NAME HEADER: a sweep of 1e5 values (10 a line) after HEADER, planned with --dry-run, in under 20 s
plan_1e5() {
  /usr/bin/python3 -c "
v = [str(i) for i in range(1, 100001)]
print('[sweep]\nscene = s.ini\n$2' + ',\n    '.join(', '.join(v[k:k + 10]) for k in range(0, len(v), 10)))" > "$1.sweep"
  local t0 t1 secs st
  t0=$(date +%s.%N)
  timeout 60 "$colony" sweep "$1.sweep" -o "$1" --dry-run > "$1.out" 2> "$1.err"; st=$?
  t1=$(date +%s.%N)
  secs=$(/usr/bin/python3 -c "print(round($t1 - $t0, 2))")
  check "1e5 $1 planned in $secs s (under 20 s; exit $st)" "[ $st -eq 0 ] && /usr/bin/python3 -c 'import sys; sys.exit(0 if $secs < 20 else 1)'"
}
plan_1e5 plan_runs '[grid]\nrun.seed = '
# ... and the same 1e5 as [sweep] seeds, whose check that no two are one number ("7", "07") was pairwise and ran
# again at every continuation line (59 s; measured 2.1 s now)
plan_1e5 plan_seeds 'seeds = '

# a sweep file's path too long for its buffer is refused (cut to fit, it named another file)
deep=$(/usr/bin/python3 -c "print('/'.join(c * 200 for c in 'abcdef'))")
mkdir -p "$deep" && cp s.ini "$deep/s.ini" && printf '[sweep]\nscene = s.ini\n[grid]\nrun.seed = 1, 2\n' > "$deep/x.sweep"
"$colony" sweep "$deep/x.sweep" -o deep --dry-run > deep.out 2> deep.err; st=$?
check "a sweep file's path of ${#deep} characters: exit 2, 'longer than' (not cut)" "[ $st -eq 2 ] && grep -q 'longer than' deep.err"
rm -rf aaaa*

# killed: SIGKILL of the sweep and its runs (a lost node); the next sweep completes it
slow() { sed 's/^run.t_end = 2.5/run.t_end = 8/' g.sweep >long.sweep; }
slow
"$colony" sweep long.sweep -o full --jobs 1 2>/dev/null
setsid "$colony" sweep long.sweep -o kill --jobs 2 2>/dev/null &
pid=$!
for _ in $(seq 200); do [ "$(ls kill/runs 2>/dev/null | grep -c part)" -ge 2 ] && break; sleep 0.05; done
sleep 0.5
kill -9 -- -"$(ps -o pgid= $pid | tr -d ' ')"
wait $pid 2>/dev/null
parts=$(ls kill/runs | grep -c '\.part$')
"$colony" sweep long.sweep -o kill 2>kill.log; st=$?
same=0
for f in full/runs/*.h5; do $py "$here/tests/h5compare.py" "$f" "kill/runs/$(basename "$f")" >/dev/null && same=$((same + 1)); done
check "SIGKILL with $parts runs under way: the rerun exits 0 and its 8 files equal the uninterrupted sweep's ($same of 8)" \
  "[ $parts -ge 1 ] && [ $st -eq 0 ] && [ $same -eq 8 ] && [ -z \"\$(ls kill/runs | grep -v -e '\\.h5\$' -e '\\.xmf\$' -e '\\.xmf\\.hdf5\$')\" ]"

# orphaned: SIGKILL of the sweep's own process only, its runs far from done (t_end = 1e4, wall_time 120 s); they die with it
# (stopping cleanly on the SIGTERM their parent's death sends them): no run goes on alone, and each file says
# "interrupted", so the next sweep continues them at once (without the fix they ran on, and the resume was refused)
{ sed 's/^run.t_end = 2.5/run.t_end = 1e4/' g.sweep; echo 'run.wall_time = 120'; } > endless.sweep # [set] is last
setsid "$colony" sweep endless.sweep -o orphan --jobs 2 2>/dev/null &
pid=$!
for _ in $(seq 200); do [ "$(ls orphan/runs 2>/dev/null | grep -c part)" -ge 2 ] && break; sleep 0.05; done
sleep 0.5
pg=$(ps -o pgid= $pid | tr -d ' ')
kill -9 $pid
wait $pid 2>/dev/null
left=1
for _ in $(seq 100); do
  left=$(pgrep -g "$pg" 2>/dev/null | wc -l)
  [ "$left" -eq 0 ] && break
  sleep 0.05
done
[ "$left" -eq 0 ] || pkill -9 -g "$pg" 2>/dev/null
nint=0
for f in orphan/runs/*.h5; do
  [ "$($py -c "import h5py, sys; print(h5py.File(sys.argv[1])['run/status'][()].decode())" "$f" 2>/dev/null)" = interrupted ] && nint=$((nint + 1))
done
check "SIGKILL of the sweep alone: its runs end within 5 s ($left left), their files 'interrupted' ($nint)" \
  "[ $left -eq 0 ] && [ $nint -ge 2 ]"

# interrupted: SIGINT to the sweep alone; its runs stop cleanly, then the next sweep completes them
"$colony" sweep long.sweep -o int --jobs 2 2>/dev/null &
pid=$!
for _ in $(seq 200); do n=$(grep -c running int/manifest.csv 2>/dev/null); [ "${n:-0}" -ge 2 ] && break; sleep 0.05; done
sleep 0.5
kill -INT $pid
wait $pid; st=$?
nint=$(grep -c ',interrupted,130,' int/manifest.csv)
check "SIGINT: exit 130, $nint runs recorded interrupted with exit 130" "[ $st -eq 130 ] && [ $nint -ge 1 ]"
ndone=$(grep -c ',done,' int/manifest.csv)
"$colony" sweep long.sweep -o int 2>int.log; st=$?
same=0
for f in full/runs/*.h5; do $py "$here/tests/h5compare.py" "$f" "int/runs/$(basename "$f")" >/dev/null && same=$((same + 1)); done
check "... the rerun completes them: exit 0, the files equal the uninterrupted sweep's ($same of 8)" "[ $st -eq 0 ] && [ $same -eq 8 ]"
check "... and says which it continues: '$(head -1 int.log)'" \
  "head -1 int.log | grep -q ': $ndone done, continuing $nint (interrupted: each from its latest restart point), $((8 - ndone - nint)) to start'"

# killed twice: once in its first part and once while being continued; then completed
one_run_sweep() { # FILE [SET LINES...]: a sweep of one run of s.ini at Theta2 = 1 to t = 10
  local f=$1; shift
  printf '%s\n' '[sweep]' 'scene = s.ini' '[grid]' 'model.theta2 = 1' '[set]' 'run.t_end = 10' "$@" >"$f"
}
one_run_sweep one.sweep
"$colony" sweep one.sweep -o onefull 2>/dev/null
killgroup() { kill -9 -- -"$(ps -o pgid= "$1" | tr -d ' ')"; wait "$1" 2>/dev/null; }
setsid "$colony" sweep one.sweep -o twice 2>/dev/null &
pid=$!
for _ in $(seq 200); do n=$(h5_frames twice/runs/theta2=1.h5.part); [ "${n:-0}" -ge 8 ] && break; sleep 0.05; done
killgroup $pid
setsid "$colony" sweep one.sweep -o twice 2>/dev/null &
pid=$!
for _ in $(seq 200); do n=$(h5_frames twice/runs/theta2=1.cont.h5.part); [ "${n:-0}" -ge 4 ] && break; sleep 0.05; done
pieces=$(ls twice/runs | tr '\n' ' ')
killgroup $pid
"$colony" sweep one.sweep -o twice 2>/dev/null; st=$?
check "killed twice (the second time while continued: $pieces): the next sweep completes it, equal to the uninterrupted run" \
  "[ $st -eq 0 ] && echo '$pieces' | grep -q 'cont.h5.part' && $py $here/tests/h5compare.py onefull/runs/theta2=1.h5 twice/runs/theta2=1.h5"

# restart points in the checkpoint only: a wall_time-limited run still advances from sweep to sweep
one_run_sweep ck.sweep 'run.wall_time = 1' 'output.restart_points = checkpoint'
ts=""
for round in $(seq 12); do
  "$colony" sweep ck.sweep -o ck 2>/dev/null; st=$?
  ts="$ts $(col ck runs/theta2=1.h5 "t[t*]")"
  [ $st -eq 0 ] && break
done
check "restart_points = checkpoint, wall_time = 1 s: each sweep continues from the checkpoint (t:$ts), done by sweep $round" \
  "[ $st -eq 0 ] && [ $round -ge 2 ] && $py -c \"import sys; t=[float(x) for x in '$ts'.split()]; sys.exit(0 if all(b > a for a, b in zip(t, t[1:])) else 1)\""

# one sweep a folder at a time
rm -rf lock
"$colony" sweep long.sweep -o lock --jobs 1 2>/dev/null &
pid=$!
for _ in $(seq 100); do [ -e lock/manifest.csv ] && break; sleep 0.05; done
"$colony" sweep long.sweep -o lock 2>lock.err; st=$?
kill -INT $pid; wait $pid 2>/dev/null
check "a second sweep on a folder in use: exit 2, '$(cat lock.err)'" "[ $st -eq 2 ] && grep -q 'another colony sweep' lock.err"

# colony run in batch
"$colony" run s.ini -o r.h5 -q 2>/dev/null
"$colony" run s.ini -o r.h5 -q 2>e.txt; st=$?
check "run: an existing output is refused without --force (exit 2, '$(cat e.txt)')" "[ $st -eq 2 ] && grep -q -- '--force' e.txt"
"$colony" run s.ini -o r.h5 -q --force; st=$?
check "... and replaced with --force" "[ $st -eq 0 ]"
"$colony" run s.ini -o w.h5 -q --set run.t_end=1000 --set run.wall_time=1 2>/dev/null; st=$?
check "run: stopped by wall_time exits 75 (resubmit)" "[ $st -eq 75 ]"
"$colony" run s.ini -o term.h5 -q --set run.t_end=1000 2>/dev/null &
pid=$!
for _ in $(seq 100); do [ -e term.h5.part ] && break; sleep 0.05; done
sleep 0.3
kill -TERM $pid; wait $pid; st=$?
check "run: SIGTERM exits 143" "[ $st -eq 143 ]"
# the run reports every 0.5 s, the log takes a report once a second has passed: 2 to 4 lines in 4 s
"$colony" run s.ini -o log.h5 --set run.t_end=1000 --set run.wall_time=4 --progress-every 1 2>log.txt
n=$(grep -c '^colony: progress: ' log.txt)
check "run with stderr a file: a plain progress line a second ($n in 4 s), no carriage return" \
  "[ $n -ge 2 ] && [ $n -le 4 ] && ! grep -q \$'\\r' log.txt"
env -u OMP_NUM_THREADS SLURM_CPUS_PER_TASK=1 "$colony" run s.ini --check >check.txt 2>&1; st=$?
check "run --check: exit 0, the initial state, an estimate with wall time, at SLURM_CPUS_PER_TASK's 1 thread; nothing written" \
  "[ $st -eq 0 ] && grep -q '^initial state: 1 particles' check.txt && grep -q '^estimate: t_end at t = 3 ' check.txt && grep -q 'at 1 thread) = ' check.txt && [ ! -e s.h5 ]"
"$colony" run s.ini --check --set model.theta1=-1 >/dev/null 2>&1
check "run --check of a bad scene: exit 2" "[ $? -eq 2 ]"
finish
