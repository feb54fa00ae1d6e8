#!/usr/bin/env bash
# The simulation against the continuum theory at small scale, through `colony analyze` (SPEC section 5).
# Tolerances: at Theta1 = 1e-2 (chi = 5 a) the theory's first-order discreteness corrections are of
# relative size a/chi = 0.2, so profile errors (rms over bins of d/d_c and u/u0) and speed errors (in u0)
# may reach 0.2; a position error accumulates at most (a/chi) u0 dt = 0.2 * 2 chi per t*.
# usage: test_analyze.sh COLONY TMPDIR
source "$(dirname "$0")/lib.sh"
py=/usr/bin/python3
common="--set output.profiles=all --set output.fields=overlap,velocity --set output.series_dt=0.02 -q"
"$colony" run "$here/scenes/ci_free.ini" -o "$tmp/free.h5" --set run.stop_R_chi=6 --set output.frame_dt=0.5 $common
"$colony" run "$here/scenes/ci_channel.ini" -o "$tmp/ch.h5" --set geometry.width=40 --set run.stop_L_chi=6 --set output.frame_dt=0.5 $common
j=$("$colony" analyze "$tmp/free.h5" profiles --at 6 --json)
echo "# free profiles: $j"
check "free colony at R = 6 chi: rms(d/d_c - Bessel) and rms(u/u0 - Bessel) <= a/chi = 0.2" \
  "$py -c 'import json,sys; j=json.loads(sys.argv[1]); sys.exit(0 if j[\"bins\"]>=5 and j[\"rms_d\"]<=0.2 and j[\"rms_u\"]<=0.2 else 1)' '$j'"
j=$("$colony" analyze "$tmp/ch.h5" profiles --json)
echo "# channel profiles: $j"
check "channel at L = 6 chi: rms(d/d_c - cosh) and rms(u/u0 - sinh) <= 0.2" \
  "$py -c 'import json,sys; j=json.loads(sys.argv[1]); sys.exit(0 if j[\"bins\"]>=5 and j[\"rms_d\"]<=0.2 and j[\"rms_u\"]<=0.2 else 1)' '$j'"
j=$("$colony" analyze "$tmp/free.h5" front --json)
echo "# free front: $j"
check "free front: late dR/dt within a/chi of u0 I1/I0 at the same R" \
  "$py -c 'import json,sys; j=json.loads(sys.argv[1]); sys.exit(0 if abs(j[\"late_speed\"]-j[\"late_speed_theory\"])<=0.2 else 1)' '$j'"
# channel L(t) against the closed form started where the colony is coarse-grainable (L = chi): the
# measured state, not a fitted parameter
check "channel L(t) against chi asinh(exp(u0 (t - t1)/chi) sinh(L1/chi)) from L1 >= chi: deviation <= 0.2 * 2 (t - t1) chi" \
  "$py - <<PY
import sys, subprocess, csv, io, math
out = subprocess.run(['$colony', 'analyze', '$tmp/ch.h5', 'front'], capture_output=True, text=True).stdout
rows = list(csv.DictReader(io.StringIO(out)))
t = [float(r['t']) for r in rows]; L = [float(r['size']) for r in rows]
k = next(i for i, x in enumerate(L) if x >= 1)
worst = 0; ok = True
for i in range(k, len(t)):
    th = math.asinh(math.exp(2 * (t[i] - t[k])) * math.sinh(L[k]))
    dev = abs(L[i] - th)
    worst = max(worst, dev)
    ok &= dev <= 0.2 * 2 * (t[i] - t[k]) + 0.2   # plus a/chi: L is a maximum over discrete cells
print('# max deviation %.3f chi over %.2f t*' % (worst, t[-1] - t[k]))
sys.exit(0 if ok else 1)
PY"
# the mode spectrum over time: one block of modes per stored frame, its last block the last frame's own analysis
"$colony" analyze "$tmp/ch.h5" fingers --spectrum > "$tmp/spec.csv" 2>/dev/null
"$colony" analyze "$tmp/ch.h5" fingers > "$tmp/last.csv" 2>/dev/null
check "fingers --spectrum: every frame's modes (40 a wide: 20 each), the last frame's equal to fingers' own" "/usr/bin/python3 - <<PY
import csv, sys, h5py
rows = list(csv.DictReader(open('$tmp/spec.csv')))
last = list(csv.DictReader(open('$tmp/last.csv')))
nf = len(h5py.File('$tmp/ch.h5')['frames/time'])
frames = sorted({int(r['frame']) for r in rows})
ok = frames == list(range(nf)) and all(sum(1 for r in rows if int(r['frame']) == k) == 20 for k in frames)
tail = [r for r in rows if int(r['frame']) == nf - 1]
ok &= [(r['mode'], r['wavelength'], r['amplitude']) for r in tail] == [(r['mode'], r['wavelength'], r['amplitude']) for r in last]
sys.exit(0 if ok else 1)
PY"
"$colony" analyze "$tmp/ch.h5" fingers --spectrum --json >/dev/null 2>&1
check "fingers --spectrum --json is refused (exit 2)" "[ \$? -eq 2 ]"
"$colony" analyze "$tmp/ch.h5" fingers --at 1 >/dev/null 2>&1
check "fingers --at is refused (exit 2: --at picks a profiles frame only)" "[ \$? -eq 2 ]"
"$colony" analyze "$tmp/ch.h5" front --spectrum >/dev/null 2>&1
check "front --spectrum is refused (exit 2)" "[ \$? -eq 2 ]"
"$colony" analyze "$tmp/free.h5" bogus >/dev/null 2>&1
check "unknown analysis is an error" "[ \$? -eq 2 ]"
"$colony" theory dispersion --theta1 0.0025 --beta 0.1 --Lambda 5 --points 3 2> "$tmp/th.err" > "$tmp/th.csv"
check "colony theory dispersion: CSV header first, regime on stderr (beta = 0.1: one finger, Fig. 4a)" \
  "head -1 '$tmp/th.csv' | grep -qx 'lambda,sigma' && grep -q 'one system-size finger' '$tmp/th.err'"
finish
