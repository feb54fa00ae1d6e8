#!/usr/bin/env bash
# [run] sleep (sim/sleep.c): calm cells freeze and the force loops skip them. What must hold whatever the
# tolerance: a run with sleep is reproducible (one thread and two give the same file, bit for bit) and restarts
# exactly (a restart from a middle frame, joined, is the uninterrupted run: the calm counters are checkpointed);
# cells do fall asleep in a deep channel's bulk and the summary says how many; sleep = 0 writes no sleep line.
# And the front: sleep = 0.01 leaves out growth below 1 % of full growth, which slows the front by a fraction of
# about 0.01 (sim/sleep.c), so the time to reach L = 20 chi, three seeds each way, may differ by at most
# 0.01 of it plus the seed scatter's 95 % interval of a difference of means (2.78 x its standard error: Student's
# t at 4 degrees of freedom); a sleep that froze the front or let it run away fails it. The same under rkc1.
#   usage: tests/test_sleep.sh path/to/colony [WORKDIR]
source "$(dirname "$0")/lib.sh"
py=/usr/bin/python3
cat >"$tmp/c.ini" <<'EOT'
; test_sleep.sh: a channel w = 40 a, chi = 5 a, whose bulk jams behind the front
[model]
theta1 = 1e-2
theta2 = 1
[geometry]
type = channel
width = 40
[run]
seed = 1
t_end = 8
[output]
frame_dt = 1
series_dt = 0.1
fields = velocity growth overlap
EOT
"$colony" run "$tmp/c.ini" --set run.sleep=3e-2 -o "$tmp/one.h5" --threads 1 >"$tmp/one.out" 2>&1
st1=$?
"$colony" run "$tmp/c.ini" --set run.sleep=3e-2 -o "$tmp/two.h5" --threads 2 -q 2>/dev/null
st2=$?
frac=$(sed -n 's/.*sleep 0.03: \([0-9.]*\) % of cell-steps asleep.*/\1/p' "$tmp/one.out")
check "sleep = 0.03: the run ends (exit $st1, $st2) and the summary counts asleep cell-steps: ${frac:-none} %" \
  "[ $st1 -eq 0 ] && [ $st2 -eq 0 ] && [ -n '$frac' ] && awk 'BEGIN { exit !($frac > 10) }'"
# the file keeps the summary's numbers (/run, where a sweep's runs, which print no summary, have them)
ffrac=$($py -c "import h5py; r = h5py.File('$tmp/one.h5', 'r')['run'].attrs; print('%.1f %d' % (100 * r['sleep_asleep_fraction'], r['sleep_wakes']))" 2>/dev/null)
swakes=$(sed -n 's/.*asleep.*, \([0-9]*\) wakes\{0,1\}$/\1/p' "$tmp/one.out")
check "... /run's sleep_asleep_fraction and sleep_wakes are the summary's: ${ffrac:-none} against $frac ${swakes:-?}" \
  "[ '$ffrac' = '$frac $swakes' ]"
check "... one thread and two give the same file, bit for bit" \
  "$py '$here/tests/h5compare.py' '$tmp/one.h5' '$tmp/two.h5' --ignore-attr scene_path >'$tmp/cmp1' 2>&1"
# a restart from each middle frame, joined, is the uninterrupted run (Euler, then rkc1: before the restored list
# was built with sleep on, frame 2 differed under Euler and frames 3-5 under rkc1)
"$colony" run "$tmp/c.ini" --set run.sleep=3e-2 --set run.integrator=rkc1 -o "$tmp/one_rkc1.h5" --threads 1 -q 2>/dev/null
for m in one one_rkc1; do
  same=0 tried=""
  for k in 1 2 3 4 5 6; do
    "$colony" run --restart "$tmp/$m.h5" --frame $k -o "$tmp/cont.h5" --force -q --no-xdmf 2>"$tmp/r.err" &&
      "$colony" join "$tmp/$m.h5" "$tmp/cont.h5" -o "$tmp/joined.h5" --force --no-xdmf >/dev/null 2>&1 &&
      $py "$here/tests/h5compare.py" "$tmp/joined.h5" "$tmp/$m.h5" --ignore-attr scene_path >"$tmp/cmp2" 2>&1 &&
      same=$((same + 1)) || tried="$tried $k"
  done
  check "... $m: a restart from each of frames 1-6, joined, is the uninterrupted run ($same of 6; differ:${tried:- none})" "[ $same -eq 6 ]"
done
"$colony" run "$tmp/c.ini" -o "$tmp/exact.h5" >"$tmp/exact.out" 2>&1
check "sleep = 0 (the default): no sleep line in the summary" "! grep -q 'asleep' '$tmp/exact.out'"
check "... and no sleep attributes in /run" \
  "$py -c \"import h5py, sys; sys.exit('sleep_wakes' in h5py.File('$tmp/exact.h5', 'r')['run'].attrs)\""
# an asleep cell keeps the overlap it had (its row in the list is empty: the kernel's sum of it is 0): the bulk's
# mean overlap at t = 8 is the exact run's within 10 % (the bulk is jammed at d ~ d_c = 1/Theta2 either way; the
# growth left out, below 3 % of full, moves it by less), and no more cells read 0 than in the exact run
ov=$($py - "$tmp/one.h5" "$tmp/exact.h5" <<'PY'
import sys, h5py, numpy as np
def bulk(p):
    with h5py.File(p, "r") as f:
        o = f["frames/offset"][:]; k = len(f["frames/time"]) - 1
        d = f["cells/overlap"][o[k]:o[k + 1]]; y = f["cells/position"][o[k]:o[k + 1], 1]
        b = y < 0.5 * y.max()
        return d[b].mean(), int((d[b] == 0).sum())
(a, za), (b, zb) = bulk(sys.argv[1]), bulk(sys.argv[2])
print("%.4f %.4f %d %d %d" % (a, b, za, zb, abs(a / b - 1) <= 0.1 and za <= zb))
PY
)
read -r om oe zs ze ook <<<"$ov"
check "... asleep cells keep their overlap: the bulk's mean ${om:-?} against ${oe:-?} exact, ${zs:-?} cells at 0 against ${ze:-?}" \
  "[ '${ook:-0}' = 1 ]"

# Two sets of three runs against each other: PREFIX_0_SEED.h5 (exact) and PREFIX_TOL_SEED.h5, by DATASET's last
# value; prints the means, their difference and the bound TOL x the exact mean + 2.78 standard errors of the
# difference (Student's t at 4 degrees of freedom), and 1 when the difference is within it
compare_sets() { # prefix tol dataset
  $py - "$1" "$2" "$3" <<'PY'
import sys, h5py, math
prefix, tol, ds = sys.argv[1], sys.argv[2], sys.argv[3]
def last(p):
    with h5py.File(p, "r") as f:
        return float(f[ds][-1])
a = [last("%s_0_%d.h5" % (prefix, s)) for s in (1, 2, 3)]
b = [last("%s_%s_%d.h5" % (prefix, tol, s)) for s in (1, 2, 3)]
m = lambda x: sum(x) / len(x)
v = lambda x: sum((y - m(x)) ** 2 for y in x) / (len(x) - 1)
se = math.sqrt(v(a) / 3 + v(b) / 3)
d = m(b) - m(a)
bound = float(tol) * m(a) + 2.78 * se
print("%.4f %.4f %.4f %.4f %d" % (m(a), m(b), d, bound, abs(d) <= bound))
PY
}

# the front, three seeds each way
for s in 1 2 3; do
  for sl in 0 0.01; do
    "$colony" run "$tmp/c.ini" --set run.seed=$s --set run.t_end=1e9 --set run.stop_L_chi=20 --set output.fields=none \
      --set output.frame_dt=0 --set run.sleep=$sl -o "$tmp/f_${sl}_$s.h5" -q 2>/dev/null
  done
done
read -r ta tb d bound ok <<<"$(compare_sets "$tmp/f" 0.01 frames/time)"
check "the front: L = 20 chi at t = ${tb:-?} with sleep = 0.01 against ${ta:-?} exact (3 seeds each): difference ${d:-?}, bound ${bound:-?} (0.01 of it + 2.78 s.e.)" \
  "[ '${ok:-0}' = 1 ]"
# under rkc1 (ci_medium.ini: a channel pushing a medium, auto's choice), whose steps are ~15 x Euler's: three
# seeds each way to t = 6, the front L at the end with sleep = 0.03 within 0.03 of the exact one plus the seeds'
# 95 % interval (as above). Without the wakes a moving cell passes to the asleep cells it touches, the front
# stalled here (L = 7.3-8.4 chi against 9.8 exact: measured with them switched off)
for s in 1 2 3; do
  for sl in 0 0.03; do
    "$colony" run "$here/scenes/ci_medium.ini" --set run.seed=$s --set run.t_end=6 --set run.sleep=$sl \
      --set output.frame_dt=0 --set output.fields=none --set output.profiles=none -o "$tmp/m_${sl}_$s.h5" -q 2>/dev/null
  done
done
read -r la lb d bound ok <<<"$(compare_sets "$tmp/m" 0.03 series/L)"
check "rkc1 (ci_medium.ini): L at t = 6 is ${lb:-?} a with sleep = 0.03 against ${la:-?} exact (3 seeds each): difference ${d:-?}, bound ${bound:-?} (0.03 of it + 2.78 s.e.)" \
  "[ '${ok:-0}' = 1 ]"
finish
