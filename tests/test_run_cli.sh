#!/usr/bin/env bash
# `colony run` end to end: reproducibility (same scene and seed -> identical datasets, 1 and 2 threads
# identical), a different seed differs, the dt rules of the stability bound, --help.
# usage: test_run_cli.sh COLONY TMPDIR
source "$(dirname "$0")/lib.sh"
cmp="/usr/bin/python3 $(dirname "$0")/h5compare.py"

cat > "$tmp/free.ini" <<'INI'
[model]
theta1 = 1e-2
theta2 = 1
[geometry]
type = free
[run]
seed = 3
t_end = 6.5   ; ends near 3000 cells: past COL_OMP_MIN, so 2 threads really run in parallel
[output]
frame_dt = 0.5
series_dt = 0.05
fields = velocity overlap generation
profiles = all
INI
cat > "$tmp/channel.ini" <<'INI'
[model]
theta1 = 1e-2
theta2 = 1
[geometry]
type = channel
width = 20
[medium]
beta = 0.1
thickness = 1
[run]
seed = 5
t_end = 1.5
[output]
frame_dt = 0.5
fields = velocity overlap
profiles = all
INI
for sc in free channel; do
  "$colony" run "$tmp/$sc.ini" -o "$tmp/${sc}_a.h5" --threads 1 -q 2> "$tmp/err1"
  r1=$?
  "$colony" run "$tmp/$sc.ini" -o "$tmp/${sc}_b.h5" --threads 2 -q 2> "$tmp/err2"
  r2=$?
  "$colony" run "$tmp/$sc.ini" -o "$tmp/${sc}_c.h5" --threads 2 -q 2> "$tmp/err3"
  r3=$?
  check "$sc: three runs succeed" "[ $r1 -eq 0 ] && [ $r2 -eq 0 ] && [ $r3 -eq 0 ]"
  check "$sc: same scene and seed, 2 threads twice: files identical" "$cmp '$tmp/${sc}_b.h5' '$tmp/${sc}_c.h5'"
  check "$sc: 1 thread and 2 threads: files identical" "$cmp '$tmp/${sc}_a.h5' '$tmp/${sc}_b.h5'"
  "$colony" run "$tmp/$sc.ini" -o "$tmp/${sc}_d.h5" --set run.seed=99 -q 2>/dev/null
  check "$sc: another seed gives another file" "! $cmp '$tmp/${sc}_a.h5' '$tmp/${sc}_d.h5' >/dev/null"
done

# who chose the threads and the wait policy, in the summary: the user's explicit settings win (ctest sets
# OMP_NUM_THREADS=2 and OMP_WAIT_POLICY=passive for every test: each case below sets or clears them itself)
summary() { "$colony" run "$tmp/free.ini" --no-output --set run.t_end=4 "$@" 2>&1 | grep '^colony: threads: '; }
s=$(env -u OMP_NUM_THREADS -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT -u SLURM_CPUS_PER_TASK "$colony" run "$tmp/free.ini" --no-output --set run.t_end=4 2>&1 | grep '^colony: threads: ')
cores=$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc) # GNU nproc obeys OMP_NUM_THREADS, which ctest sets
if [ "$cores" -gt 1 ]; then
  check "defaults: the run chooses up to the $cores cores by measured speed, and says libgomp's default wait policy ($s)" \
    "echo \"\$s\" | grep -q 'threads: up to $cores, chosen by measured speed: ' && echo \"\$s\" | grep -q \"OpenMP wait policy: the OpenMP runtime's default\""
else
  check "defaults on one core: one thread, and libgomp's default wait policy ($s)" \
    "echo \"\$s\" | grep -q 'threads: 1 thread;' && echo \"\$s\" | grep -q \"OpenMP wait policy: the OpenMP runtime's default\""
fi
s=$(unset OMP_NUM_THREADS; OMP_WAIT_POLICY=passive summary --threads 1)
check "--threads 1 wins and is named; OMP_WAIT_POLICY=passive named as the environment's ($s)" \
  "echo \"\$s\" | grep -q 'threads: 1 thread (--threads); OpenMP wait policy: OMP_WAIT_POLICY=passive (the environment.s)'"
s=$(unset OMP_WAIT_POLICY; OMP_NUM_THREADS=1 GOMP_SPINCOUNT=1000 summary)
check "OMP_NUM_THREADS=1 wins and is named, as GOMP_SPINCOUNT ($s)" \
  "echo \"\$s\" | grep -q 'threads: 1 thread (OMP_NUM_THREADS); OpenMP wait policy: GOMP_SPINCOUNT=1000 (the environment.s)'"
s=$(OMP_NUM_THREADS=1 summary --threads 2)
check "--threads 2 wins over OMP_NUM_THREADS=1 ($s)" "echo \"\$s\" | grep -q 'threads: 2 threads (--threads)'"
s=$(unset OMP_NUM_THREADS; SLURM_CPUS_PER_TASK=1 summary)
check "SLURM_CPUS_PER_TASK=1 bounds the run's choice: one thread ($s)" "echo \"\$s\" | grep -q 'threads: 1 thread;'"

# explicit dt above the Euler bound (2/(7.3 Theta2/Theta1) = 2.74e-3 here) is refused, naming the bound
"$colony" run "$tmp/free.ini" -o "$tmp/dt.h5" --set run.dt=0.004 --set run.integrator=euler -q 2> "$tmp/dt.err"
r=$?
check "dt = 0.004 above the bound is refused (exit $r)" "[ $r -ne 0 ] && grep -q 'exceeds the explicit Euler stability bound 0.00274' '$tmp/dt.err'"
"$colony" run "$tmp/free.ini" -o "$tmp/dt2.h5" --set run.dt=0.002 --set run.integrator=euler -q 2>/dev/null
check "dt = 0.002 below the bound runs" "[ $? -eq 0 ]"
# allowed past the bound for experiments: the run must stop on rattling, name step and cell, keep its file
"$colony" run "$tmp/free.ini" -o "$tmp/dt3.h5" --set run.dt=0.0036 --set run.allow_unstable_dt=true --set run.integrator=euler --set run.t_end=20 -q 2> "$tmp/dt3.err"
r=$?
check "dt = 1.3 x bound with allow_unstable_dt stops non-zero naming step, cell, rattling" \
  "[ $r -ne 0 ] && grep -q 'rattling' '$tmp/dt3.err' && grep -q 'step [0-9]' '$tmp/dt3.err' && grep -q 'cell id [0-9]' '$tmp/dt3.err'"
check "the stopped run's file is readable and says why" "h5dump -d /run/status '$tmp/dt3.h5' 2>/dev/null | grep -q 'rattling'"
# restart: a run continued from its checkpoint ends exactly where one uninterrupted run ends
"$colony" run "$tmp/free.ini" -o "$tmp/r1.h5" --set run.t_end=2 -q 2>/dev/null
"$colony" run --restart "$tmp/r1.h5" -o "$tmp/r2.h5" --set run.t_end=4 -q 2>/dev/null
r=$?
"$colony" run "$tmp/free.ini" -o "$tmp/r3.h5" --set run.t_end=4 -q 2>/dev/null
check "restart from t = 2 to t = 4 succeeds" "[ $r -eq 0 ]"
check "restarted run's final state is bit-identical to the uninterrupted run's" \
  "/usr/bin/python3 -c \"import h5py,numpy as np,sys; a=h5py.File('$tmp/r2.h5')['checkpoint']; b=h5py.File('$tmp/r3.h5')['checkpoint']; sys.exit(0 if all(np.array_equal(a[k][:],b[k][:]) for k in b) and a.attrs['t']==b.attrs['t'] and len(b['radius'])>100 else 1)\""
# the same under rkc1 on a stiff colony (stage counts, margin, Verlet skin 1.0 and reversal counts restored)
stiff="--set model.theta1=1e-4 --set model.theta2=10 --set run.integrator=rkc1"
"$colony" run "$tmp/free.ini" -o "$tmp/k1.h5" $stiff --set run.t_end=1.6 -q 2>/dev/null
"$colony" run --restart "$tmp/k1.h5" -o "$tmp/k2.h5" --set run.t_end=2.4 -q 2>/dev/null
r=$?
"$colony" run "$tmp/free.ini" -o "$tmp/k3.h5" $stiff --set run.t_end=2.4 -q 2>/dev/null
check "rkc1 restart from t = 1.6 to 2.4 is bit-identical to the uninterrupted run" \
  "[ $r -eq 0 ] && /usr/bin/python3 -c \"import h5py,numpy as np,sys; a=h5py.File('$tmp/k2.h5')['checkpoint']; b=h5py.File('$tmp/k3.h5')['checkpoint']; sys.exit(0 if all(np.array_equal(a[k][:],b[k][:]) for k in b) and a.attrs['t']==b.attrs['t'] and a.attrs['nlist_skin']==1.0 and len(b['radius'])>50 else 1)\""
"$colony" run --restart "$tmp/r1.h5" -o "$tmp/r1.h5" -q 2>/dev/null
check "restart refuses to overwrite its own input" "[ $? -eq 2 ] && h5dump -H '$tmp/r1.h5' >/dev/null 2>&1"
ln -sf "$tmp/r1.h5" "$tmp/link.h5"
"$colony" run --restart "$tmp/r1.h5" -o "$tmp/link.h5" -q 2>/dev/null
check "... also through another path to the same file (a symlink)" "[ $? -eq 2 ]"
# a scene whose comments mention --set: comments stay comments on restart
{ cat "$tmp/free.ini"; echo "; --set run.seed=7 would change the seed"; } > "$tmp/cm.ini"
"$colony" run "$tmp/cm.ini" -o "$tmp/cm1.h5" --set run.t_end=2 -q 2>/dev/null
"$colony" run --restart "$tmp/cm1.h5" -o "$tmp/cm2.h5" --set run.t_end=4 -q 2>/dev/null
check "a restart ignores '; --set' in the scene's comments and keeps the run's overrides" \
  "/usr/bin/python3 -c \"import h5py,numpy as np,sys; a=h5py.File('$tmp/cm2.h5'); b=h5py.File('$tmp/r3.h5'); sys.exit(0 if a.attrs['seed']==3 and np.array_equal(a['checkpoint/position'][:], b['checkpoint/position'][:]) and a.attrs['scene_overrides']=='run.t_end=2\\nrun.t_end=4\\n' else 1)\""
# SIGINT stops cleanly: status, checkpoint, exit 130, and the run can be continued
"$colony" run "$tmp/free.ini" -o "$tmp/int.h5" --set run.t_end=1000 -q 2>/dev/null &
pid=$!
sleep 2
kill -INT $pid
wait $pid
r=$?
check "SIGINT: exit 130" "[ $r -eq 130 ]"
check "SIGINT: status interrupted, checkpoint written" \
  "/usr/bin/python3 -c \"import h5py,sys; f=h5py.File('$tmp/int.h5'); sys.exit(0 if f['run/status'][()].startswith(b'interrupted') and f['checkpoint'].attrs['n']>0 else 1)\""
"$colony" run --restart "$tmp/int.h5" -o "$tmp/int2.h5" --set run.t_end=0.1 -q 2>/dev/null
check "an interrupted run restarts" "[ $? -eq 0 ]"
check "colony run --help exits 0 and documents --set" "'$colony' run --help | grep -q -- '--set'"
check "colony --help lists run" "'$colony' --help | grep -q 'run SCENE'"
"$colony" bogus >/dev/null 2>&1
check "unknown command exits 2" "[ $? -eq 2 ]"
finish
