#!/usr/bin/env bash
# The ring test (SPEC section 8, issue 4): the ring spacing of a size-coloured free colony measured from the
# rendered PNG alone, against the spacing from the cell data and against u0 t_c of front cells, at two
# values of Theta1 (rings need chi >> a). The paper writes u0 t_c ~ chi (1 - 1/sqrt2); what holds is
# spacing = u0 t_c with t_c close to the free-growth cycle 1 - 1/sqrt2 of front cells, i.e. a prefactor
# near 2 (u0 = 2 chi / t*). The prefactor is printed, not tuned.
# Tolerance: a periodogram over a window of length W resolves wavelengths to about lambda / W (W = 0.7 R
# here, about 7 ring spacings): 15 %. Image and cell-data spacings, and the prefactors of the two Theta1,
# must agree within it; spacing / (u0 t_c) must be 1 within it.
# usage: test_rings.sh COLONY TMPDIR
source "$(dirname "$0")/lib.sh"
for t1 in 1e-3 3e-3; do
  "$colony" run "$here/scenes/default.ini" -o "$tmp/r_$t1.h5" --set model.theta1=$t1 --set output.frame_dt=0 \
    --set output.profiles=none --set output.fields=none -q
  "$colony" render "$tmp/r_$t1.h5" --bare --size 2048 -o "$tmp/r_$t1.png" 2>/dev/null
  "$colony" analyze "$tmp/r_$t1.h5" rings --json > "$tmp/r_$t1.json"
  echo "# Theta1 = $t1 cells: $(cat "$tmp/r_$t1.json")"
done
/usr/bin/python3 - "$tmp" > "$tmp/img.txt" <<'PY'
import json, re, subprocess, sys
import numpy as np
tmp = sys.argv[1]
for t1 in ["1e-3", "3e-3"]:
    png = f"{tmp}/r_{t1}.png"
    d = open(png, "rb").read()
    view = [float(x) for x in re.search(rb"colony:view\x00([-0-9.e ]+)", d).group(1).split()]
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", png, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                         capture_output=True).stdout
    im = np.frombuffer(raw, np.uint8).reshape(2048, 2048, 3).astype(float)
    ppa = 2048 / (view[2] - view[0])                       # pixels per a, from the view in the PNG
    cell = im.sum(axis=2) < 3 * 250                        # not background (white)
    ys, xs = np.nonzero(cell)
    cx, cy = xs.mean(), ys.mean()                          # the colony's centre in pixels
    r = np.hypot(xs - cx, ys - cy) / ppa                   # in a
    g = im[ys, xs, 1]                                      # viridis' green channel rises monotonically with size
    R = np.percentile(r, 99.9)
    h = 0.5
    edges = np.arange(0.3 * R, R - 1, h)
    idx = np.digitize(r, edges)
    prof = np.array([g[idx == i].mean() for i in range(1, len(edges))])
    x = (prof - prof.mean()) * np.hanning(len(prof))
    lams = np.geomspace(2.0, 0.5 * (R - 1 - 0.3 * R), 4000)
    n = np.arange(len(x))
    power = [abs(np.sum(x * np.exp(-2j * np.pi * n * h / lam))) ** 2 for lam in lams]
    print(t1, lams[int(np.argmax(power))])
PY
cat "$tmp/img.txt" | sed 's/^/# image spacing (a): /'
/usr/bin/python3 - "$tmp" <<'PY' > "$tmp/verdict.txt"
import json, sys
tmp = sys.argv[1]
img = dict(l.split() for l in open(f"{tmp}/img.txt"))
res = []
pref = {}
for t1 in ["1e-3", "3e-3"]:
    j = json.load(open(f"{tmp}/r_{t1}.json"))
    si = float(img[t1]); ref = j["chi"] * (1 - 2 ** -0.5)
    pref[t1] = si / ref
    res.append(("Theta1 = %s: image spacing %.2f a vs cell-data spacing %.2f a" % (t1, si, j["spacing"]), abs(si / j["spacing"] - 1) <= 0.15))
    res.append(("Theta1 = %s: image spacing / (u0 t_c) = %.3f (u0 t_c = %.2f a, t_c = %.3f t* over %d front cycles)" % (t1, si / j["u0_tc"], j["u0_tc"], j["t_c"], j["cycles"]), abs(si / j["u0_tc"] - 1) <= 0.15))
    print("# Theta1 = %s: prefactor spacing / (chi (1 - 1/sqrt2)) = %.3f (image), %.3f (cells)" % (t1, pref[t1], j["spacing_over_ref"]))
res.append(("prefactor the same at both Theta1 (spacing proportional to chi): %.3f vs %.3f" % (pref["1e-3"], pref["3e-3"]), abs(pref["1e-3"] / pref["3e-3"] - 1) <= 0.15))
for name, ok in res:
    print(("ok - " if ok else "not ok - ") + name)
PY
# Fig. 1d's radial profile of cell size (analyze rings --sizes) against the same annuli computed here from the
# run's last frame (h5py): every annulus' count exactly, its mean radius to 1e-9 a (printed with 10 digits)
"$colony" analyze "$tmp/r_3e-3.h5" rings --sizes > "$tmp/sizes.csv"
/usr/bin/python3 - "$tmp" <<'PY' >> "$tmp/verdict.txt"
import csv, sys
import h5py, numpy as np
tmp = sys.argv[1]
with h5py.File(f"{tmp}/r_3e-3.h5", "r") as f:
    o = f["frames/offset"][-2:]
    pos, rad, typ = f["cells/position"][o[0]:o[1]], f["cells/radius"][o[0]:o[1]], f["cells/type"][o[0]:o[1]]
act = typ == 0
cx, cy = pos[act, 0].mean(), pos[act, 1].mean()
r = np.hypot(pos[act, 0] - cx, pos[act, 1] - cy)
b = np.floor(r / 0.5).astype(int)
rows = list(csv.DictReader(open(f"{tmp}/sizes.csv")))
cnt_ok = len(rows) >= b.max() + 1 and all(int(float(x["count"])) == int((b == k).sum()) for k, x in enumerate(rows))
mean_err = max(abs(float(x["radius[a]"]) - rad[act][b == k].mean()) for k, x in enumerate(rows) if (b == k).any())
print(("ok - " if cnt_ok else "not ok - ") + "rings --sizes: %d annuli, the counts of the last frame's %d active cells" % (len(rows), act.sum()))
print(("ok - " if mean_err <= 1e-9 else "not ok - ") + "rings --sizes: mean radius per annulus within %.2g a of h5py's" % mean_err)
PY
cat "$tmp/verdict.txt"
pass=$((pass + $(grep -c '^ok' "$tmp/verdict.txt"))); fail=$((fail + $(grep -c '^not ok' "$tmp/verdict.txt")))
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ] && [ "$pass" -eq 7 ]
