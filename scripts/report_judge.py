"""The report's judging (scripts/report.py): verdicts of measured numbers against the continuum theory's, with
their stated tolerances, seeds' means and errors, and the numbers as the page prints them."""
import csv
import html
import json
import math
import os
import re
import shlex
import subprocess
import sys

from report_run import *  # noqa: F401,F403 (colony, regime: the theory's numbers the verdicts compare with)


def chi_of(theta1):
    return 0.5 / math.sqrt(theta1)


def fmt(x, digits=3):
    if isinstance(x, str):
        return x
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "—"
    return "%.*g" % (digits, x)


def deviation_from_theory(t, size, k1, tt, st, bound_of):
    """The largest |size - theory| from sample k1 on, and the largest ratio of it to bound_of(t - t[k1]); the theory
    (tt, st) is linear between its samples (off by at most h^2/8 max |size''|, ~1e-4 chi at 200-400 samples, far
    below any bound here)."""
    worst, ratio = 0.0, 0.0
    for k in range(k1, len(t)):
        j = next((j for j in range(1, len(tt)) if tt[j] >= t[k]), None)
        if j is None:
            continue
        sth = st[j - 1] + (st[j] - st[j - 1]) * (t[k] - tt[j - 1]) / (tt[j] - tt[j - 1])
        d = abs(size[k] - sth)
        worst = max(worst, d)
        ratio = max(ratio, d / bound_of(t[k] - t[k1]))
    return worst, ratio


def profiles_within(profs, tol):
    """Whether every profile's rms (d/d_c and u/u0) is within tol; profiles without bins (null rms: a colony a few
    cells across) are left out."""
    return all(j["rms_d"] <= tol and j["rms_u"] <= tol for j in profs if j["rms_d"] is not None and j["rms_u"] is not None)


# Student's t, the two-sided 95 % quantile for df degrees of freedom: a seeds' mean is within tolerance when it is
# within t95(n - 1) standard errors (with 2 or 3 seeds the standard error is itself uncertain, so 2 would be far
# too strict: 12.7 and 4.3)
T95 = [float("nan"), 12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
       2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086]


def t95(df):
    return T95[df] if df < len(T95) else 2.0


def seeds_text(rows, rule):
    """The verdicts' account of the seeds: "the means of 3 seeds (1-3 where runs are missing), RULE"."""
    ns = [x["seeds"] for x in rows]
    if max(ns) <= 1:
        return "one seed each, no error bar"
    return "the means of %s seeds, %s" % ("%d" % max(ns) if min(ns) == max(ns) else "%d-%d" % (min(ns), max(ns)), rule)


def seeds_rule(rows):
    """The verdicts' rule with their seeds: how a mean above its bound is judged."""
    return seeds_text(rows, "a mean above its bound disagrees only beyond the seeds' 95 % interval (t95 standard "
                            "errors, Student's: 4.3 with 3 seeds), inconclusive within it")


def over_seeds(per_run, keys, metrics):
    """Rows per parameter set from rows per run: for each metric its mean over the seeds and the standard error of
    that mean (NaN with one seed), as METRIC and METRIC_se, with "seeds" the number of runs; NaN values (a run
    where the metric is not measured) are left out of both, and METRIC_n counts the values averaged where it is
    fewer than the runs."""
    groups = {}
    for r in per_run:
        groups.setdefault(tuple(r[k] for k in keys), []).append(r)
    rows = []
    for key in sorted(groups):
        rs = groups[key]
        row = dict(zip(keys, key))
        row["seeds"] = len(rs)
        for m in metrics:
            v = [r[m] for r in rs if r[m] is not None and math.isfinite(r[m])]
            n = len(v)
            mean = sum(v) / n if n else float("nan")
            row[m] = mean
            row[m + "_se"] = math.sqrt(sum((x - mean) ** 2 for x in v) / (n - 1) / n) if n > 1 else float("nan")
            row["__n_" + m] = n
        rows.append(row)
    for row in rows:  # the counts that differ from the runs, as columns; the others hidden (keys with "__")
        for m in metrics:
            if row["__n_" + m] != row["seeds"] and 0 < row["__n_" + m]:
                row[m + "_n"] = row["__n_" + m]
    return rows


def judge(x, se, n, bound):
    """A measured x (a mean of n seeds with standard error se) against a bound it should keep: "agrees" when
    x <= bound, "disagrees" when x exceeds it by more than the seeds' 95 % interval (t95(n - 1) se; with one value,
    when it exceeds it at all), "inconclusive" in between; None where x was not measured."""
    if x is None or not math.isfinite(x):
        return None
    if x <= bound:
        return "agrees"
    if n > 1 and math.isfinite(se) and x <= bound + t95(n - 1) * se:
        return "inconclusive"
    return "disagrees"


def rate_judge(x, se, n, pred):
    """A measured rate (mean of n seeds, standard error se) against a prediction with no tolerance of its own:
    "disagrees" beyond the seeds' 95 % interval (t95(n - 1) se), "agrees" within it when the interval is narrower
    than |pred| (it can tell the predicted rate from none), else "inconclusive" (fewer than 2 seeds too)."""
    if n < 2 or not math.isfinite(x) or not math.isfinite(se):
        return "inconclusive"
    half = t95(n - 1) * se
    if abs(x - pred) > half:
        return "disagrees"
    return "agrees" if half < abs(pred) else "inconclusive"


def overall(words):
    """One word from several judgments: disagrees if any, else inconclusive if any, else agrees (None: unmeasured)."""
    words = [w for w in words if w]
    return "disagrees" if "disagrees" in words else "inconclusive" if "inconclusive" in words else "agrees"


def within(row, m, bound):
    """judge() on the seeds' mean of metric m in an over_seeds row."""
    return judge(row[m], row[m + "_se"], row["__n_" + m], bound)


def difference(a, b, m):
    """a's mean of m minus b's, and whether it is resolved: beyond t95 standard errors of the difference (df the
    smaller set's n - 1, the conservative choice); None when either side has fewer than 2 values."""
    d = a[m] - b[m]
    na, nb = a["__n_" + m], b["__n_" + m]
    if na < 2 or nb < 2:
        return d, None
    return d, abs(d) > t95(min(na, nb) - 1) * math.hypot(a[m + "_se"], b[m + "_se"])


def dispersion_theory(theta1, beta, Lambda, lo, hi, points=300):
    """Eq. (12) over lambda' in [lo, hi] (colony theory dispersion): (lambda', sigma) lists and the band's headline."""
    rows = colony("theory", "dispersion", "--theta1", repr(theta1), "--beta", repr(beta), "--Lambda", repr(Lambda),
                  "--lambda-min", repr(lo), "--lambda-max", repr(hi), "--points", str(points))
    head = colony("theory", "dispersion", "--theta1", repr(theta1), "--beta", repr(beta), "--Lambda", repr(Lambda),
                  "--lambda-min", repr(lo), "--lambda-max", repr(hi), "--json")
    return [float(x["lambda[chi]"]) for x in rows], [float(x["sigma[nu/a]"]) for x in rows], head
