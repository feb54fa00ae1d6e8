#!/usr/bin/env bash
# run.integrator = auto: what it picks, what the file and --check say, and that its choice on a stiff medium
# scene gives the same front as the reference (Euler) within the seed scatter.
# usage: test_auto.sh COLONY TMPDIR
source "$(dirname "$0")/lib.sh"
py=/usr/bin/python3
# ci_medium (a channel pushing a passive slab whose particles are 10x more mobile) at Theta2 = 3:
# Theta2/(Theta1 beta) = 3e3, to t = 2
stiff="$here/scenes/ci_medium.ini --set model.theta2=3 --set run.t_end=2 --set output.frame_dt=1 --set output.fields=none --set output.profiles=none"
"$colony" run $stiff --check > "$tmp/check.out"
check "--check: auto takes rkc1 for the stiff medium scene and says why" \
  "grep -q '^integrator: rkc1 (requested auto; auto chose rkc1: predicted' '$tmp/check.out'"
"$colony" run "$here/scenes/ci_free.ini" --check > "$tmp/check2.out"
check "--check: auto keeps euler for ci_free (Theta2/Theta1 = 1e2)" "grep -q '^integrator: euler (requested auto' '$tmp/check2.out'"
"$colony" run "$here/scenes/ci_free.ini" --check --set run.integrator=auto --set run.dt=0.004 > "$tmp/check3.out"
check "--check: a fixed dt above Euler's bound makes auto take a Chebyshev method (equal cost: rkc, the second order)" \
  "grep -q '^integrator: rkc (requested auto; auto chose rkc: .*euler inf' '$tmp/check3.out'"
"$colony" run "$here/scenes/ci_free.ini" --check --set run.integrator=rkc > "$tmp/check4.out"
check "--check: a named integrator is kept" "grep -q '^integrator: rkc (requested rkc; named by the scene)' '$tmp/check4.out'"

# the same scene, 5 seeds each, auto (rkc1) against euler; the mean front L/chi at t = 2 must agree within
# 3 standard errors of the difference (both seed sets scatter; a 3-sigma bound fails by chance 0.3 % of the time)
for s in 1 2 3 4 5; do
  "$colony" run $stiff -o "$tmp/auto_$s.h5" --set run.seed=$s -q 2>/dev/null
  "$colony" run $stiff -o "$tmp/euler_$s.h5" --set run.seed=$s --set run.integrator=euler -q 2>/dev/null
done
check "the files say integrator = rkc1, integrator_requested = auto (and euler when named)" \
  "$py -c \"import h5py,sys; a=h5py.File('$tmp/auto_1.h5'); b=h5py.File('$tmp/euler_1.h5'); sys.exit(0 if a.attrs['integrator']=='rkc1' and a.attrs['integrator_requested']=='auto' and 'auto chose rkc1' in a.attrs['integrator_reason'] and b.attrs['integrator']=='euler' and b.attrs['integrator_requested']=='euler' else 1)\""
$py - "$tmp" > "$tmp/front.out" <<'PY'
import sys, h5py, numpy as np
d = sys.argv[1]
def fronts(kind):
    out = []
    for s in range(1, 6):
        with h5py.File("%s/%s_%d.h5" % (d, kind, s), "r") as f:
            chi = float(f.attrs["chi"])
            t, L = f["series/time"][:], f["series/L"][:]
            assert abs(t[-1] - 2) < 1e-6, t[-1]
            out.append(L[-1] / chi)
    return np.array(out)
a, e = fronts("auto"), fronts("euler")
se = np.sqrt(a.var(ddof=1) / len(a) + e.var(ddof=1) / len(e))
diff = a.mean() - e.mean()
print("L/chi at t = 2: auto (rkc1) %.4f +- %.4f, euler %.4f +- %.4f, difference %.4f, 3 sigma %.4f"
      % (a.mean(), a.std(ddof=1) / np.sqrt(5), e.mean(), e.std(ddof=1) / np.sqrt(5), diff, 3 * se))
print("ok" if se > 0 and abs(diff) <= 3 * se else "differ")
PY
check "$(head -1 "$tmp/front.out")" "[ \"\$(tail -1 '$tmp/front.out')\" = ok ]"

# rkc1's damping (0.3): a jammed Theta2 = 10 colony pushing very mobile particles (beta = 0.02, 0.1) runs to t = 6
# without one margin raise or let-be episode. At the usual damping 0.05 the same runs raised the margin 3-5 times and
# seeds 1-3 at beta = 0.02 stopped rattling at t = 4.7-5.6 (measured): modes inside the stability interval then shrink by
# only 0.95 per step, and the contacts switching on and off kick them faster than that.
for s in 1 2 3; do for b in 0.02 0.1; do
  "$colony" run "$here/scenes/ci_medium.ini" --no-output --set model.theta2=10 --set medium.beta=$b --set run.t_end=6 \
    --set run.seed=$s > "$tmp/damp_${s}_$b.out" 2>&1
  check "rkc1, Theta2 = 10, beta = $b, seed $s: t = 6 with no rattle raise ($(grep -o 'raised [0-9]* times[^)]*' "$tmp/damp_${s}_$b.out"))" \
    "grep -q '^colony: t_end: t = 6' '$tmp/damp_${s}_$b.out' && grep -q 'raised 0 times on rattling; 0 reversal episodes' '$tmp/damp_${s}_$b.out'"
done; done
finish
