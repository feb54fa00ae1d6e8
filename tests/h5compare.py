#!/usr/bin/python3
"""Exact comparison of two colony HDF5 files: every group, dataset (shape, dtype, values; NaN equal to
NaN) and attribute. Exit 0 when identical, 1 at the first difference (printed). h5diff is not enough:
it reports datasets of different shapes as 'not comparable' yet can exit 0.
usage: h5compare.py A.h5 B.h5 [--ignore-attr NAME]...  (attributes of that name are not compared; nor ever /run's
provenance: wall_s, parts, host, machine, started, colony_version, and the last part's sleep_asleep_fraction and
sleep_wakes, which a restart counts afresh)"""
import sys

import h5py
import numpy as np


def same(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape or a.dtype != b.dtype:
        return False
    if a.dtype.kind == "f":
        return bool(np.array_equal(a, b, equal_nan=True))
    return bool(np.array_equal(a, b))


# /run's provenance: where, when and how long a run took (h5/writer.c, write_provenance), not what it computed
# and what sleep did in the last part (counted afresh by a restart, as its wall time is)
PROVENANCE = ("wall_s", "parts", "host", "machine", "started", "colony_version", "sleep_asleep_fraction", "sleep_wakes")


def compare(fa, fb, ignore=()):
    ignore = tuple(ignore) + PROVENANCE
    names_a, names_b = [], []
    fa.visit(names_a.append)
    fb.visit(names_b.append)
    if sorted(names_a) != sorted(names_b):
        return "object lists differ: %s" % sorted(set(names_a) ^ set(names_b))
    for name in [""] + names_a:
        oa, ob = (fa[name], fb[name]) if name else (fa, fb)
        if sorted(set(oa.attrs) - set(ignore)) != sorted(set(ob.attrs) - set(ignore)):
            return "/%s: attribute lists differ" % name
        for k in set(oa.attrs) - set(ignore):
            if not same(oa.attrs[k], ob.attrs[k]):
                return "/%s: attribute %s differs" % (name, k)
        if isinstance(oa, h5py.Dataset) and not same(oa[()], ob[()]):
            return "/%s: data differ (shapes %s, %s)" % (name, oa.shape, ob.shape)
    return None


if __name__ == "__main__":
    args = sys.argv[1:]
    ignore = [args[i + 1] for i, a in enumerate(args[:-1]) if a == "--ignore-attr"]
    files = [a for i, a in enumerate(args) if a != "--ignore-attr" and (i == 0 or args[i - 1] != "--ignore-attr")]
    with h5py.File(files[0], "r") as fa, h5py.File(files[1], "r") as fb:
        diff = compare(fa, fb, ignore)
    if diff:
        print(diff)
        sys.exit(1)
