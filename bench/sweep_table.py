#!/usr/bin/python3
"""Per variant of a sweep (its grid values, the seeds pooled): the cells' mean overlap at the last frame, the mean
front (colony analyze RUN fingers --json, front_mean) and L/chi, each as the seeds' mean (sd); then, for every
grid key, each variant against the one that differs from it in that key alone (the key's first value as the
reference), with Welch's 95 % interval of a difference of two means. Channel runs (the fingers analysis).
usage: bench/sweep_table.py SWEEP_DIR [--colony PATH]"""
import csv, itertools, json, os, statistics as st, subprocess, sys

import h5py
import numpy as np
import scipy.stats as ss

if len(sys.argv) > 1 and sys.argv[1] in ("-h", "--help"):
    print(__doc__)
    sys.exit(0)
if len(sys.argv) < 2:
    print(__doc__, file=sys.stderr)
    sys.exit(2)
out = sys.argv[1]
manifest = os.path.join(out, "manifest.csv")
if not os.path.isfile(manifest):
    print("sweep_table.py: %s has no manifest.csv: not a sweep's folder" % out, file=sys.stderr)
    sys.exit(2)
colony = sys.argv[sys.argv.index("--colony") + 1] if "--colony" in sys.argv else \
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "colony")
rows = list(csv.DictReader(open(manifest)))
fixed = {"seed", "file", "status", "exit", "wall[s]", "t[t*]", "cells", "size[chi]", "message"}
keys = [k for k in (rows[0] if rows else {}) if k not in fixed]
first = {k: rows[0][k] for k in keys} if rows else {}  # each key's reference: its value in the sweep's first run
groups = {}
for r in rows:
    if r["status"] != "done":
        continue
    path = os.path.join(out, r["file"])
    j = json.loads(subprocess.run([colony, "analyze", path, "fingers", "--json"], capture_output=True, text=True,
                                  check=True).stdout)
    with h5py.File(path, "r") as h:
        nn = h["frames/n"]
        o, n = h["frames/offset"][len(nn) - 1], nn[-1]
        d = h["cells/overlap"][o:o + n][h["cells/type"][o:o + n] == 0]
        L = h["series/L"][-1] / h.attrs["chi"]
    groups.setdefault(tuple(r[k] for k in keys), []).append((float(np.mean(d)), j["front_mean"], L))
if not groups:
    print("sweep_table.py: no finished run in " + out, file=sys.stderr)
    sys.exit(2)
names = ("overlap", "front, a", "L, chi")
print("| " + " | ".join(keys) + " | seeds | " + " | ".join("%s (sd)" % q for q in names) + " |")
print("|" + "---|" * (len(keys) + 1 + len(names)))
for g in sorted(groups):
    v = groups[g]
    cols = ["%.5g (%.2g)" % (st.mean(x), st.stdev(x) if len(x) > 1 else float("nan"))
            for x in ([r[q] for r in v] for q in range(3))]
    print("| " + " | ".join(g) + " | %d | " % len(v) + " | ".join(cols) + " |")


def welch(a, b):
    v1, v2 = st.variance(a) / len(a), st.variance(b) / len(b)
    if v1 + v2 == 0:
        return st.mean(b) - st.mean(a), 0.0
    dof = (v1 + v2) ** 2 / (v1 ** 2 / (len(a) - 1) + v2 ** 2 / (len(b) - 1))
    return st.mean(b) - st.mean(a), ss.t.ppf(0.975, dof) * (v1 + v2) ** 0.5


print()
print("| variant | against | " + " | ".join("%s: difference (95 %%)" % q for q in names) + " |")
print("|---|---|" + "---|" * len(names))
for g, (i, k) in itertools.product(sorted(groups), enumerate(keys)):
    if g[i] == first[k]:
        continue
    ref = g[:i] + (first[k],) + g[i + 1:]
    if ref not in groups or len(groups[ref]) < 2 or len(groups[g]) < 2:
        continue
    cells = []
    for q in range(3):
        a, b = [r[q] for r in groups[ref]], [r[q] for r in groups[g]]
        dm, hw = welch(a, b)
        cells.append("%+.3g +- %.2g (%+.2f %%)%s" % (dm, hw, 100 * dm / st.mean(a), " **resolved**" if abs(dm) > hw else ""))
    print("| %s | %s | %s |" % (", ".join("%s=%s" % kv for kv in zip(keys, g)),
                                ", ".join("%s=%s" % kv for kv in zip(keys, ref)), " | ".join(cells)))
