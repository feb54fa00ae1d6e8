#!/usr/bin/env bash
# The seeded front (scenes/dispersion.ini, [init] cells = block) at CI size: a channel one wavelength wide,
# lambda = 32 a = 6.4 chi (chi = 5 a), Theta2 = 1, Lambda = 5, its front seeded with a 2.4 a cosine
# (k A = 0.47: as small as the noise of a 32 a front allows, see below). Main text Eq. (12) calls that mode
# unstable at beta = 0.75 (sigma = +0.13 nu/a) and stable at beta = 0.02 (sigma = -0.60 nu/a): the seeded mode
# must grow in the first and decay in the second, on average over seeds 1-3. (At beta = 0.1, sigma = -0.30,
# it does not decay measurably at this size: the cells' own roughness holds mode 1 at 1-2 a, seed to seed.)
# The sign expected is Eq. (12)'s own, from `colony theory`, not typed in.
# Measured: P(t), the mode's amplitude projected on its initial phase (colony analyze fingers --spectrum),
# from t = 2 (the block's loose lattice fills and the slab starts moving) to t = 10 (Eq. 12: x2.8 and x0.12).
# "Grows" means the seeds' mean of P(10) - P(2) exceeds twice its noise, sqrt(sum over seeds of n2^2 + n10^2) / 3
# with n the median mode amplitude of the frame (the cells' roughness puts about that much into every mode, at
# random phase); "decays", the same with the opposite sign. A decay cannot take more than P(2) off: the seed must exceed 2 sqrt 2 x the noise
# (measured ~0.6 a at t = 2..10), hence 2.4 a.
# usage: test_dispersion.sh COLONY TMPDIR
source "$(dirname "$0")/lib.sh"
for b in 0.75 0.02; do
  for seed in 1 2 3; do
    "$colony" run "$here/scenes/dispersion.ini" -q --threads 2 -o "$tmp/b$b.$seed.h5" --set model.theta1=0.01 \
      --set model.theta2=1 --set geometry.width=32 --set medium.beta=$b --set init.amplitude=2.4 \
      --set run.t_end=10 --set output.frame_dt=0.5 --set run.seed=$seed 2>"$tmp/b$b.$seed.err"
    check "seeded front, beta = $b, seed $seed: the run exits 0" "[ $? -eq 0 ]"
    "$colony" analyze "$tmp/b$b.$seed.h5" fingers --spectrum > "$tmp/b$b.$seed.csv" 2>>"$tmp/b$b.$seed.err"
  done
  "$colony" theory dispersion --theta1 0.01 --beta $b --Lambda 5 --lambda-min 6.4 --lambda-max 12.8 --points 2 \
    2>/dev/null | awk -F, 'NR == 2 {print $2}' > "$tmp/b$b.sigma"
done
/usr/bin/python3 - "$tmp" > "$tmp/verdict" <<'PY'
import csv, math, sys
tmp = sys.argv[1]
def seeded(path):
    """(P(2), P(10), noise of their difference) of one run's mode 1"""
    frames = {}
    for r in csv.DictReader(open(path)):
        frames.setdefault(int(r["frame"]), []).append(r)
    ph0 = float(frames[0][0]["phase[rad]"])
    t, P, noise = [], [], []
    for f in sorted(frames):
        m = frames[f]
        t.append(float(m[0]["t[t*]"]))
        P.append(float(m[0]["amplitude[a]"]) * math.cos(float(m[0]["phase[rad]"]) - ph0))
        amps = sorted(float(r["amplitude[a]"]) for r in m[1:])
        noise.append(amps[len(amps) // 2])
    i2 = min(range(len(t)), key=lambda i: abs(t[i] - 2))
    i10 = min(range(len(t)), key=lambda i: abs(t[i] - 10))
    return P[i2], P[i10], math.hypot(noise[i2], noise[i10])
for b in ("0.75", "0.02"):
    sigma = float(open("%s/b%s.sigma" % (tmp, b)).read())
    runs = [seeded("%s/b%s.%d.csv" % (tmp, b, seed)) for seed in (1, 2, 3)]
    p2 = sum(r[0] for r in runs) / 3
    p10 = sum(r[1] for r in runs) / 3
    nz = math.sqrt(sum(r[2] ** 2 for r in runs)) / 3
    dP = p10 - p2
    want = "grows" if sigma > 0 else "decays"
    ok = dP > 2 * nz if sigma > 0 else -dP > 2 * nz
    print("%s %s Eq. 12 sigma = %+.3f: the seeded mode %s: seeds' mean P(2) = %.3f a, P(10) = %.3f a, noise of the "
          "change %.3f a" % ("ok" if ok else "FAIL", b, sigma, want, p2, p10, nz))
PY
vrc=$?
# render --sinusoid draws the front's selected mode where the analysis puts it: every red pixel column over the
# channel's width has its red pixels centred on mean + A cos(2 pi m x / w - phi) (fingers --json and --spectrum's
# last frame) within one pixel (the line is drawn by distance to a polyline of 721 points, ~0.05 px off a curve
# this gentle), and at least 95 % of the columns have one (the ends are drawn to x = 0 and w)
"$colony" render "$tmp/b0.75.1.h5" --color type --bare --sinusoid --size 600x1200 -o "$tmp/sin.png" 2>"$tmp/sin.err"
check "render --sinusoid exits 0" "[ \$? -eq 0 ]"
"$colony" analyze "$tmp/b0.75.1.h5" fingers --json > "$tmp/sin.json" 2>/dev/null
/usr/bin/python3 - "$tmp" > "$tmp/sin.verdict" <<'PY'
import csv, json, math, re, subprocess, sys
import numpy as np
tmp = sys.argv[1]
# decoded by ffmpeg and the view read from its text chunk, as test_movie and test_rings do
png = tmp + "/sin.png"
view = re.search(rb"colony:view\x00([-0-9.e ]+)", open(png, "rb").read()).group(1)
raw = subprocess.run(["ffmpeg", "-v", "error", "-i", png, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                     capture_output=True).stdout
H, W = 1200, 600
im = np.frombuffer(raw, np.uint8).reshape(H, W, 3)
x0, y0, x1, y1 = map(float, view.split())
j = json.load(open(tmp + "/sin.json"))
m, mean, A = j["fingers"], j["front_mean"], j["amplitude"]
spec = list(csv.DictReader(open(tmp + "/b0.75.1.csv")))
last = max(int(r["frame"]) for r in spec)
phi = next(float(r["phase[rad]"]) for r in spec if int(r["frame"]) == last and int(r["mode"]) == m)
w = 32.0
px = (y1 - y0) / H
worst, cols, hit = 0.0, 0, 0
for i in range(W):
    x = x0 + (i + 0.5) * (x1 - x0) / W
    if not (0.5 * px < x < w - 0.5 * px):
        continue
    cols += 1
    red = np.nonzero((im[:, i] == (214, 39, 40)).all(axis=1))[0].tolist()
    if not red:
        continue
    hit += 1
    yc = y1 - (sum(red) / len(red) + 0.5) * px
    worst = max(worst, abs(yc - (mean + A * math.cos(2 * math.pi * m * x / w - phi))) / px)
ok = m >= 1 and hit >= 0.95 * cols and worst <= 1
print("%s mode %d (A = %.3g a): red in %d of %d columns, centred within %.3g px of the curve" %
      ("ok" if ok else "FAIL", m, A, hit, cols, worst))
PY
read -r v rest < "$tmp/sin.verdict"
check "render --sinusoid: $rest" "[ '$v' = ok ]"
check "the verdicts were computed" "[ $vrc -eq 0 ] && [ \$(wc -l < '$tmp/verdict') -eq 2 ]"
while read -r v rest; do check "beta = $rest" "[ '$v' = ok ]"; done < "$tmp/verdict"
finish
