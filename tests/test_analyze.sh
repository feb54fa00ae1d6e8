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
t = [float(r['t[t*]']) for r in rows]; L = [float(r['size[chi]']) for r in rows]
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
ok &= [(r['mode'], r['wavelength[a]'], r['amplitude[a]']) for r in tail] == [(r['mode'], r['wavelength[a]'], r['amplitude[a]']) for r in last]
sys.exit(0 if ok else 1)
PY"
"$colony" analyze "$tmp/ch.h5" fingers --spectrum --json >/dev/null 2>&1
check "fingers --spectrum --json is refused (exit 2)" "[ \$? -eq 2 ]"
# --time T: the stored frame nearest in time (Fig. 1f), every frame with profiles a candidate (the JSON prints t to
# 10 digits); one frame choice only
j=$("$colony" analyze "$tmp/free.h5" profiles --time 1.3 --json)
check "profiles --time 1.3 takes the frame nearest t = 1.3 among those with profiles" \
  "$py -c 'import h5py,json,sys; t=h5py.File(sys.argv[2])[\"frames/time\"][:]; j=json.loads(sys.argv[1]); k=min(range(len(t)-1), key=lambda q: abs(t[q]-1.3)); sys.exit(0 if j[\"frame\"]==k and abs(j[\"t\"]-t[k])<=1e-9*max(1,t[k]) else 1)' '$j' '$tmp/free.h5'"
"$colony" analyze "$tmp/free.h5" profiles --time 1 --at 1 >/dev/null 2>&1
check "profiles --time with --at is refused (exit 2)" "[ \$? -eq 2 ]"
"$colony" analyze "$tmp/ch.h5" fingers --at 1 >/dev/null 2>&1
check "fingers --at is refused (exit 2: --at picks a profiles frame only)" "[ \$? -eq 2 ]"
"$colony" analyze "$tmp/ch.h5" front --spectrum >/dev/null 2>&1
check "front --spectrum is refused (exit 2)" "[ \$? -eq 2 ]"
"$colony" analyze "$tmp/free.h5" bogus >/dev/null 2>&1
check "unknown analysis is an error" "[ \$? -eq 2 ]"
"$colony" theory dispersion --theta1 0.0025 --beta 0.1 --Lambda 5 --points 3 2> "$tmp/th.err" > "$tmp/th.csv"
check "colony theory dispersion: CSV header first, regime on stderr (beta = 0.1: one finger, Fig. 4a)" \
  "head -1 '$tmp/th.csv' | grep -qx 'lambda\[chi\],sigma\[nu/a\]' && grep -q 'one system-size finger' '$tmp/th.err'"
# every CSV header names each column with its unit in brackets (none for counts and ratios), the same names in
# theory and analyze for the same quantity
"$colony" analyze "$tmp/ch.h5" front > "$tmp/af.csv" 2>/dev/null
"$colony" theory channel --from "$tmp/ch.h5" --points 5 > "$tmp/tf.csv" 2>/dev/null
check "analyze front and theory channel share t[t*], size[chi], speed[u0]" \
  "head -1 '$tmp/af.csv' | grep -qxF 't[t*],size[chi],speed[u0],speed_theory[u0]' && head -1 '$tmp/tf.csv' | grep -qxF 't[t*],size[chi],speed[u0]'"
check "theory channel --from RUN: matched at the run's first sample of L >= 1 chi, drawn over its whole span on its clock" "$py - <<PY
import csv, json, subprocess, sys, h5py
f = h5py.File('$tmp/ch.h5')
t, L = f['series/time'][:], f['series/L'][:] / 5  # chi = 5 a (Theta1 = 1e-2)
k1 = next(k for k in range(len(L)) if L[k] >= 1)
rows = list(csv.DictReader(open('$tmp/tf.csv')))
j = json.loads(subprocess.run(['$colony', 'theory', 'channel', '--from', '$tmp/ch.h5', '--json'], capture_output=True, text=True).stdout)
ok = len(rows) == 5 and float(rows[0]['t[t*]']) == t[0] and abs(float(rows[-1]['t[t*]']) - t[-1]) <= 1e-9 * t[-1]
ok &= abs(j['t0'] - t[k1]) <= 1e-9 * t[k1] and abs(j['size0'] - L[k1]) <= 1e-9 * L[k1] and abs(j['t_final'] - t[-1]) <= 1e-9 * t[-1]  # %.10g
sys.exit(0 if ok else 1)
PY"
"$colony" theory front --from "$tmp/free.h5" --from-size 2 --json > "$tmp/fs.json" 2>/dev/null
"$colony" theory front --from "$tmp/free.h5" --from-size 2 --points 400 > "$tmp/fs.csv" 2>/dev/null
check "theory front --from RUN --from-size 2: matched at the first sample of R >= 2 chi; the backward part, run forward from its first R to the match, returns the matched R within 1e-7 (rk8pd at 1e-12 each way, %.10g printing)" "$py - <<PY
import csv, json, subprocess, sys, h5py
f = h5py.File('$tmp/free.h5')
t, R = f['series/time'][:], f['series/R'][:] / 5
k2 = next(k for k in range(len(R)) if R[k] >= 2)
j = json.load(open('$tmp/fs.json'))
rows = list(csv.DictReader(open('$tmp/fs.csv')))
ok = abs(j['t0'] - t[k2]) <= 1e-9 * t[k2] and abs(j['size0'] - R[k2]) <= 1e-9 * R[k2] and float(rows[0]['t[t*]']) == t[0]
r_start = float(rows[0]['size[chi]'])  # Eq. (10) integrated backward from (t0, size0) to the run's first sample
back = json.loads(subprocess.run(['$colony', 'theory', 'front', '--R0', repr(r_start), '--t-end', repr(j['t0'] - t[0]), '--json'],
                                 capture_output=True, text=True).stdout)
ok &= abs(back['size_final'] - j['size0']) <= 1e-7 * j['size0']  # rk8pd at 1e-12 each way
sys.exit(0 if ok else 1)
PY"
# a channel whose front has passed its slab: the theory's slab ahead of a flat front no longer holds, and theory and
# analyze say so (the last frame's passive particles moved behind the front with h5py, the rule's own input)
"$colony" run "$here/scenes/ci_medium.ini" -o "$tmp/slab.h5" -q 2>/dev/null
"$colony" theory channel --from "$tmp/slab.h5" --points 3 2>"$tmp/slab0.err" >/dev/null
cp "$tmp/slab.h5" "$tmp/passed.h5"
$py - "$tmp/passed.h5" <<'PY'
import sys, h5py
f = h5py.File(sys.argv[1], "r+")
o = f["frames/offset"][:]
a, b = int(o[-2]), int(o[-1])
typ = f["cells/type"][a:b]
pos = f["cells/position"][a:b]
pos[typ == 1, 1] = 1.0  # every passive particle 1 a above the wall: behind the front
f["cells/position"][a:b] = pos
PY
"$colony" theory channel --from "$tmp/passed.h5" --points 3 2>"$tmp/slab1.err" >/dev/null; st1=$?
"$colony" analyze "$tmp/passed.h5" front 2>"$tmp/slab2.err" >/dev/null; st2=$?
check "a slab still ahead: no warning; passed (all passive particles behind the front): theory channel and analyze front warn (exit $st1, $st2)" \
  "! grep -q 'passed its slab' '$tmp/slab0.err' && [ $st1 -eq 0 ] && [ $st2 -eq 0 ] && grep -q 'front has passed its slab: 100 %' '$tmp/slab1.err' && grep -q 'front has passed its slab' '$tmp/slab2.err'"
"$colony" analyze "$tmp/free.h5" growth > "$tmp/fg.csv" 2>/dev/null
check "analyze growth of a free colony: t, A, dA/dt only (g is a channel's), no NaN anywhere" \
  "head -1 '$tmp/fg.csv' | grep -qxF 't[t*],A[a^2],dAdt[a^2/t*]' && ! grep -qi nan '$tmp/fg.csv'"
# one name per quantity: theory --json and analyze front --json share t_final, size_final and speed_final
ja=$("$colony" analyze "$tmp/ch.h5" front --json 2>/dev/null); jt=$("$colony" theory channel --from "$tmp/ch.h5" --json 2>/dev/null)
cat > "$tmp/names.py" <<'PY'
import json, sys
a, t = json.loads(sys.argv[1]), json.loads(sys.argv[2])
keys = ("t_final", "size_final", "speed_final")
sys.exit(0 if all(k in a and k in t and a["units"][k] == t["units"][k] for k in keys) and abs(a["t_final"] - t["t_final"]) < 1e-9 else 1)
PY
$py "$tmp/names.py" "$ja" "$jt"
check "analyze front --json and theory --json name the final time, size and speed alike (t_final, size_final, speed_final)" "[ $? -eq 0 ]"
for what in front growth rings fingers clones; do
  [ $what = rings ] && run=free || run=ch
  "$colony" analyze "$tmp/$run.h5" $what > "$tmp/h_$what.csv" 2>/dev/null
done
"$colony" analyze "$tmp/ch.h5" profiles > "$tmp/h_profiles.csv" 2>/dev/null
"$colony" analyze "$tmp/ch.h5" fingers --spectrum > "$tmp/h_spectrum.csv" 2>/dev/null
bad=
for f in "$tmp"/h_*.csv "$tmp/tf.csv"; do
  # a unit on every column but the counts and ratios
  head -1 "$f" | tr ',' '\n' | grep -vxE '[A-Za-z0-9_]+\[[^],]+\]' |
    grep -qvxE 'frame|mode|count|cycles|clones|front_clones|sectors|spacing_over_ref|u0_tc_over_ref|enhancement' &&
    bad="$bad $(basename "$f")"
  [ -s "$f" ] || bad="$bad $(basename "$f")(empty)"
done
check "every analyze CSV column is name[unit], but the counts and ratios${bad:+ (not:$bad)}" "[ -z '$bad' ]"
# theory: --json, and medium options refused where the prediction has no medium
j=$("$colony" theory dispersion --theta1 0.0025 --beta 0.75 --json 2>/dev/null)
check "theory dispersion --json: sigma_max > 0 with its wavelength and units (beta = 0.75: fingers, Fig. 4a)" \
  "$py -c 'import json,sys; j=json.loads(sys.argv[1]); sys.exit(0 if j[\"sigma_max\"]>0 and j[\"units\"][\"sigma_max\"]==\"nu/a\" and j[\"regime\"].startswith(\"fingers\") else 1)' '$j'"
# dispersion --from a channel run with a medium: Eq. (12) at the run's Theta1, beta, Lambda, the band up to its width,
# the same numbers as with the scene's values given by hand (scenes/ci_medium.ini: 1e-2, 0.1, 2 chi, w = 20 a: 4 chi)
"$colony" run "$here/scenes/ci_medium.ini" -o "$tmp/med.h5" --set run.t_end=0.1 $common
jf=$("$colony" theory dispersion --from "$tmp/med.h5" --json 2>/dev/null)
jh=$("$colony" theory dispersion --theta1 1e-2 --beta 0.1 --Lambda 2 --lambda-max 4 --json 2>/dev/null)
"$colony" theory dispersion --from "$tmp/free.h5" >/dev/null 2>&1; d1=$?
"$colony" theory dispersion --from "$tmp/ch.h5" >/dev/null 2>&1; d2=$?
check "theory dispersion --from RUN: the run's Theta1, beta, Lambda and width give the hand-given prediction; a free run and a run without a medium are refused (exit 2 each: $d1 $d2)" \
  "[ -n '$jf' ] && [ '$jf' = '$jh' ] && [ $d1 = 2 ] && [ $d2 = 2 ]"
"$colony" theory front --beta 0.5 >/dev/null 2>&1; r1=$?
"$colony" theory channel --Lambda 3 >/dev/null 2>&1; r2=$?
"$colony" theory dispersion --scene "$here/scenes/ci_free.ini" >/dev/null 2>&1; r3=$?
"$colony" theory front --from "$tmp/ch.h5" >/dev/null 2>&1; r4=$?
"$colony" theory channel --Lambda 3 --medium --points 3 >/dev/null 2>&1; r5=$?
check "theory refuses --beta for a free front, --Lambda without --medium, dispersion for a scene without a medium, front --from a channel run (exit 2 each: $r1 $r2 $r3 $r4); --Lambda with --medium runs ($r5)" \
  "[ $r1 = 2 ] && [ $r2 = 2 ] && [ $r3 = 2 ] && [ $r4 = 2 ] && [ $r5 = 0 ]"
# theory fields (Fig. 5 bottom): the S4.2 field is continuous at y_I with kappa q'(y_I+) = q'(y_I-) (the flux
# condition), checked by one-sided differences of step h = 1e-3 chi, whose error is at most h/2 max|q''| = h/2 (1 - q_I)
# plus the CSV's rounding (10 digits: 5e-11 a value, so 1e-7 a difference quotient, 3e-7 for left - kappa right);
# p_nutrient vanishes at y_I, n = 1 - q, q(L) = 0; and q_I is the interface pressure of the channel-with-medium law, whose
# speed tends to u0 (1 - q_I) (colony theory channel --medium at t = 20: L ~ 11 chi, tanh(L/chi) = 1 within 1e-9)
"$colony" theory fields --kappa 2 --Lambda 5 --yI 4 --points 9001 > "$tmp/fields.csv" 2>/dev/null
"$colony" theory fields --beta 0.5 --Lambda 5 --json > "$tmp/qi.json" 2>/dev/null
"$colony" theory channel --medium --beta 0.5 --Lambda 5 --t-end 20 --json > "$tmp/chm.json" 2>/dev/null
check "theory fields: continuity and kappa-flux continuity at y_I (within h/2 (1 - q_I)), p_nutrient(y_I) = 0, n = 1 - q, q(L) = 0; q_I = 1 - the medium front's speed" "$py - <<PY
import csv, json, sys
r = list(csv.DictReader(open('$tmp/fields.csv')))
y = [float(x['y[chi]']) for x in r]; q = [float(x['q[q_c]']) for x in r]
h = y[1] - y[0]; i = min(range(len(y)), key=lambda k: abs(y[k] - 4))
qI = 1 / (1 + 2 / 5.0)
left = (q[i] - q[i - 1]) / h; right = (q[i + 1] - q[i]) / h
ok = abs(y[i] - 4) < 1e-9 and abs(q[i] - qI) < 1e-9 and abs(2 * right - left) <= h / 2 * (1 - qI) + 3e-7
ok &= abs(float(r[i]['p_nutrient[q_c]'])) < 1e-9 and r[i + 1]['p_nutrient[q_c]'] == ''
ok &= all(abs(float(x['n[n0]']) - (1 - float(x['q[q_c]']))) < 1e-9 for x in r) and abs(q[-1]) < 1e-9
j, c = json.load(open('$tmp/qi.json')), json.load(open('$tmp/chm.json'))
ok &= abs(j['q_interface'] - 1 / (1 + 2 / 5.0)) < 1e-9 and abs(c['speed_final'] - (1 - j['q_interface'])) < 1e-8
print('# left %.6f, kappa right %.6f, q_I %.6f, medium speed %.9f' % (left, 2 * right, j['q_interface'], c['speed_final']))
sys.exit(0 if ok else 1)
PY"
# clones: the row of w = 40 a holds 28 cells, each its own clone and each alone in its 1 a column (spacing 40/28 a):
# 28 clones, 28 at the front, 28 sectors at frame 0, exactly; the clones stay 28 (no cell dies); a single-cell
# colony has 1 clone and 1 sector throughout
check "clones: the channel's row founds 28 clones, 28 sectors at frame 0; 28 clones in every frame; a free colony 1" "$py - <<PY
import csv, sys
ch = list(csv.DictReader(open('$tmp/h_clones.csv')))
ok = ch[0]['frame'] == '0' and (ch[0]['clones'], ch[0]['front_clones'], ch[0]['sectors']) == ('28', '28', '28')
ok &= all(r['clones'] == '28' and 1 <= int(r['sectors']) and int(r['front_clones']) <= 28 for r in ch)
print('# channel sectors over frames:', [r['sectors'] for r in ch])
sys.exit(0 if ok else 1)
PY"
"$colony" analyze "$tmp/free.h5" clones > "$tmp/fc.csv" 2>/dev/null
check "clones of a one-cell colony: 1 clone, 1 sector in every frame" \
  "awk -F, 'NR > 1 && (\$4 != 1 || \$5 != 1 || \$6 != 1) {bad = 1} END {exit bad || NR < 3}' '$tmp/fc.csv'"
"$colony" theory front --from "$tmp/free.h5" --theta1 0.5 >/dev/null 2>&1; r1=$?
"$colony" analyze "$tmp/ch.h5" clones --frame 2 >/dev/null 2>&1; r2=$?
"$colony" analyze "$tmp/ch.h5" clones --window 3 >/dev/null 2>&1; r3=$?
check "refused, not ignored: theory --from with --theta1 ($r1), analyze clones --frame ($r2), --window ($r3)" \
  "[ $r1 = 2 ] && [ $r2 = 2 ] && [ $r3 = 2 ]"
"$colony" analyze "$tmp/ch.h5" clones --boundaries > "$tmp/bd.csv" 2>/dev/null
check "clones --boundaries: as many rows per frame as sectors (> 1), positions in [0, w)" "$py - <<PY
import csv, sys, collections
sec = {r['frame']: int(r['sectors']) for r in csv.DictReader(open('$tmp/h_clones.csv'))}
bd = list(csv.DictReader(open('$tmp/bd.csv')))
n = collections.Counter(r['frame'] for r in bd)
ok = all(n.get(k, 0) == (v if v > 1 else 0) for k, v in sec.items()) and all(0 <= float(r['position[a]']) < 40 for r in bd)
sys.exit(0 if ok else 1)
PY"
finish
