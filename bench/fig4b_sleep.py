#!/usr/bin/python3
"""The table of docs/measurements.md "Fig. 4b at full size": per run.sleep of a sweep of bench/fig4b_sleep.sweep,
the mean front at the last frame (colony analyze RUN fingers --json, front_mean), L/chi and the infiltrated share,
over the seeds done, and the difference from sleep = 0 with Welch's 95 % interval of a difference of two means.
usage: bench/fig4b_sleep.py SWEEP_DIR [--colony PATH]"""
import csv, json, os, statistics as st, subprocess, sys

import h5py
import scipy.stats as ss

if len(sys.argv) > 1 and sys.argv[1] in ("-h", "--help"):
    print(__doc__)
    sys.exit(0)
if len(sys.argv) < 2:
    print(__doc__, file=sys.stderr)
    sys.exit(2)
out = sys.argv[1]
if not os.path.isfile(os.path.join(out, "manifest.csv")):
    print("fig4b_sleep.py: %s has no manifest.csv: not a sweep's folder (colony sweep bench/fig4b_sleep.sweep -o %s)"
          % (out, out), file=sys.stderr)
    sys.exit(2)
colony = sys.argv[sys.argv.index("--colony") + 1] if "--colony" in sys.argv else \
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "colony")
groups = {}
with open(os.path.join(out, "manifest.csv")) as f:
    for row in csv.DictReader(f):
        if row["status"] != "done":
            continue
        path = os.path.join(out, row["file"])
        j = json.loads(subprocess.run([colony, "analyze", path, "fingers", "--json"], capture_output=True, text=True,
                                      check=True).stdout)
        with h5py.File(path, "r") as h:
            L = h["series/L"][-1] / h.attrs["chi"]
        groups.setdefault(float(row["run.sleep"]), []).append((j["front_mean"], L, j["infiltrated_fraction"]))
if 0.0 not in groups:
    sys.exit("fig4b_sleep.py: no finished run at run.sleep = 0 (the reference) in " + out)
ref = [r[0] for r in groups[0.0]]
print("| sleep | seeds | mean front, a (sd; each) | minus exact (95 %) | L, chi | infiltrated |")
print("|---|---|---|---|---|---|")
for tol in sorted(groups):
    rows = groups[tol]
    fr = [r[0] for r in rows]
    m, s = st.mean(fr), st.stdev(fr) if len(fr) > 1 else float("nan")
    diff = "—"
    if tol > 0 and len(fr) > 1 and len(ref) > 1:
        v1, v2 = st.variance(ref) / len(ref), s ** 2 / len(fr)
        dof = (v1 + v2) ** 2 / (v1 ** 2 / (len(ref) - 1) + v2 ** 2 / (len(fr) - 1))
        half = ss.t.ppf(0.975, dof) * (v1 + v2) ** 0.5
        diff = "%+.0f +- %.0f (%+.1f %%)" % (m - st.mean(ref), half, 100 * (m - st.mean(ref)) / st.mean(ref))
    print("| %g | %d | %.1f (sd %.1f; %s) | %s | %.2f | %.0f %% |" % (
        tol, len(fr), m, s, ", ".join("%.1f" % x for x in fr), diff, st.mean(r[1] for r in rows),
        100 * st.mean(r[2] for r in rows)))
