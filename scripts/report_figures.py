"""The report's drawing (scripts/report.py): each figure of the paper, its claim, the measurement that decides it
(report_run, report_judge, and compare.py's, imported as a module) and its panels."""
import csv
import html
import json
import math
import os
import re
import shlex
import subprocess
import sys

import compare
from report_judge import *  # noqa: F401,F403
from report_run import *  # noqa: F401,F403


# ---------- the figures: what the paper claims, and the measurement that decides it ----------


def fig1a(out):
    """Late front speed of each run of the sweep against u0 I1/I0(R/chi) at the same sizes."""
    man = os.path.join(out, "fig1a", "manifest.csv")
    if not os.path.exists(man):
        return None
    groups, rows, waiting = {}, [], {}
    for r in csv.DictReader(open(man)):
        key = (r["model.theta1"], r["model.theta2"])
        if r["status"] != "done":
            waiting[key] = waiting.get(key, 0) + 1  # counted in its set's row, not a row of its own
            continue
        j = colony("analyze", os.path.join(out, "fig1a", r["file"]), "front", "--json")
        groups.setdefault(key, []).append(j)
    for key, js in sorted(groups.items(), key=lambda kv: (float(kv[0][0]), float(kv[0][1]))):
        t1 = float(key[0])
        v = [j["late_speed"] for j in js]
        n = len(v)
        mean = sum(v) / n
        se = math.sqrt(sum((x - mean) ** 2 for x in v) / (n - 1) / n) if n > 1 else float("nan")
        theory = sum(j["late_speed_theory"] for j in js) / n  # each run's own final size: the same to ~1e-3
        # a/chi, the theory's first-order discreteness correction (judge: beyond it by more than the seeds' 95 %
        # interval of the mean is a disagreement, within that interval inconclusive)
        tol = 2 * math.sqrt(t1)
        d = mean - theory
        rows.append({"Theta1": t1, "Theta2": float(key[1]), "status": "done", "seeds": n,  # numbers, as other tables
                     "runs_not_done": waiting.pop(key, 0),
                     "size[chi]": sum(j["size_final"] for j in js) / n, "late_speed[u0]": mean,
                     "late_speed_se[u0]": se, "late_speed_theory[u0]": theory, "difference[u0]": d,
                     "tolerance[u0]": tol, "interval95[u0]": t95(n - 1) * se if n > 1 else float("nan"),
                     "verdict": judge(abs(d), se, n, tol)})
    for key, k in sorted(waiting.items()):  # sets with no run done yet
        rows.append({"Theta1": float(key[0]), "Theta2": float(key[1]), "status": "not done", "seeds": 0,
                     "runs_not_done": k})
    done = [r for r in rows if r["status"] == "done"]
    if not done:
        return None  # the sweep has begun but no run has ended
    seeds = max((r["seeds"] for r in done), default=0)
    # the paper's claim is for Theta2 >= 1: at 0.1 it expects the theory to overestimate the speed
    main = [r for r in done if float(r["Theta2"]) >= 1]
    low = [r for r in done if float(r["Theta2"]) < 1]
    ok = [r for r in main if r["verdict"] == "agrees"]
    worst = max((abs(r["difference[u0]"]) - r["tolerance[u0]"] for r in main), default=float("nan"))
    verdict = overall(r["verdict"] for r in main) + ": %d of %d parameter sets at Theta2 >= 1 within a/chi of the " \
              "theory's speed, %d beyond it by more than the seeds' 95 %% interval (%s; the worst set's |difference| - " \
              "a/chi %s u0, negative when within); at Theta2 = 0.1, where the paper expects the theory to run ahead, " \
              "%d of %d within, the measured speeds %s the theory's" % (
                  len(ok), len(main), sum(r["verdict"] == "disagrees" for r in main), seeds_rule(done), fmt(worst),
                  sum(r["verdict"] == "agrees" for r in low), len(low),
                  "all below" if low and all(r["difference[u0]"] < 0 for r in low) else "not all below")
    return rows, verdict


def fig1bc(out):
    """R(t) and dR/dt of the Fig. 1a runs against the theory started at each run's own R = chi (theory front --from)."""
    man = os.path.join(out, "fig1a", "manifest.csv")
    if not manifest_runs(out, "fig1a"):
        return None
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.6))
    ia = a.inset_axes([0.08, 0.62, 0.3, 0.32])  # the paper's insets: the raw curves, R in a and dR/dt in a/t*
    ib = b.inset_axes([0.08, 0.62, 0.3, 0.32])
    per_run, t1s = [], []
    listed = list(csv.DictReader(open(man)))
    first = min((r["seed"] for r in listed if r["status"] == "done"), key=int, default="1")
    for r in sorted(listed, key=lambda x: int(x["seed"])):
        if r["status"] != "done":
            continue
        seed1 = r["seed"] == first  # the curves of one seed, as the paper's panel; the table over every seed
        h5 = os.path.join(out, "fig1a", r["file"])
        m = colony("analyze", h5, "front")
        t = [float(x["t[t*]"]) for x in m]
        R = [float(x["size[chi]"]) for x in m]
        v = [float(x["speed[u0]"]) for x in m]
        k1 = next((k for k in range(len(R)) if R[k] >= 1), None)
        if k1 is None:
            continue
        th = colony("theory", "front", "--from", h5, "--t0", repr(t[k1]), "--points", "200")
        tt = [float(x["t[t*]"]) for x in th]
        Rt = [float(x["size[chi]"]) for x in th]
        vt = [float(x["speed[u0]"]) for x in th]
        lab = "Θ1=%s, Θ2=%s" % (r["model.theta1"], r["model.theta2"])
        if seed1:
            chi = chi_of(float(r["model.theta1"]))
            line, = a.plot(t, R, ".", ms=2, label=lab)
            a.plot(tt, Rt, "-", c=line.get_color(), lw=0.8)
            b.plot(t, v, ".", ms=2, c=line.get_color())
            b.plot(tt, vt, "-", c=line.get_color(), lw=0.8)
            ia.plot(t, [x * chi for x in R], "-", c=line.get_color(), lw=0.8)
            ib.plot(t, [x * 2 * chi for x in v], "-", c=line.get_color(), lw=0.8)  # u0 = 2 chi a/t*
            t1s.append(t[k1])
        # the theory from R(t1) = chi on: its first-order discreteness error a/chi accumulates at most (a/chi) u0 per t*,
        # 2 (a/chi) chi per t*, on top of a/chi (R is a maximum over discrete cells): the bound of tests/test_analyze.sh
        tol_of = lambda dt: (2 * math.sqrt(float(r["model.theta1"]))) * (2 * dt + 1)
        worst, ratio = deviation_from_theory(t, R, k1, tt, Rt, tol_of)
        per_run.append({"Theta1": float(r["model.theta1"]), "Theta2": float(r["model.theta2"]), "t1[t*]": t[k1],
                        "t_end[t*]": t[-1], "max_deviation[chi]": worst, "bound_at_end[chi]": tol_of(t[-1] - t[k1]),
                        "max_deviation_over_bound": ratio})
    if t1s:  # the paper's dashed guide in (b): R ~ e^(t/t*), through R = chi at the runs' mean t1
        tm = sum(t1s) / len(t1s)
        t0 = max(0.0, tm - 2.5)
        a.plot([t0, tm + 1], [math.exp(x - tm) for x in (t0, tm + 1)], "k--", lw=0.8, label="∝ e^(t/t*)")
    b.axhline(1, c="k", ls="--", lw=0.8, label="dR/dt = u0")
    b.plot([], [], "-", c="0.4", lw=0.8, label="lines: u0 I1/I0(R/χ) from each run's R = χ (colony theory front --from)")
    a.set(xlabel="t / t*", ylabel="R / χ", yscale="log", title="Fig. 1b: R(t) / χ, theory (lines) from each run's R = χ")
    b.set(xlabel="t / t*", ylabel="(dR/dt) / u0", ylim=(0, 1.6), title="Fig. 1c: front speed")
    ia.set_title("raw: R / a against t / t*", fontsize=7)
    ia.set_yscale("log")
    ib.set_title("raw: dR/dt in a/t*", fontsize=7)
    for ax in (ia, ib):
        ax.tick_params(labelsize=6)
    a.legend(fontsize=6, loc="lower right")
    b.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig1bc.png"), dpi=100)
    plt.close(fig)
    if not per_run:
        return None
    rows = over_seeds(per_run, ("Theta1", "Theta2"), ["t1[t*]", "t_end[t*]", "max_deviation[chi]", "bound_at_end[chi]",
                                                      "max_deviation_over_bound"])
    for x in rows:
        x["verdict"] = within(x, "max_deviation_over_bound", 1)
    verdict = overall(x["verdict"] for x in rows) + ": %d of %d parameter sets stay within the bound (a/chi)" \
              "(2 (t - t1) + 1) chi of the theory started at their own R = chi (the largest deviation over its bound; " \
              "%s)" % (sum(x["verdict"] == "agrees" for x in rows), len(rows), seeds_rule(rows))
    return rows, verdict


def profiles_plotted(h5, lab, size_name, ax_d, ax_u, drawn, draw=True):
    """A run's profiles at size chi and at its last frame (colony analyze profiles --json each), their d/d_c and u/u0
    drawn on ax_d and ax_u, with the theory's line once a size (it depends on the size in chi alone; drawn only
    inside the colony, where it holds); drawn holds the sizes already drawn. draw=False: measured, not drawn."""
    prof = {}
    for which, args in (("chi", ("--at", "1")), ("last", ())):
        j = colony("analyze", h5, "profiles", *args, "--json")
        prof[which] = j
        if not draw:
            continue
        m = colony("analyze", h5, "profiles", *args)
        x = [float(q["r[chi]"]) for q in m]
        ax_d.plot(x, [float(q["d[d_c]"]) for q in m], "o", ms=2.5, label="%s, %s = %.2g χ" % (lab, size_name, j["size"]))
        ax_u.plot(x, [float(q["u[u0]"]) for q in m], "o", ms=2.5)
        key = round(j["size"], 1)
        if key not in drawn:
            drawn.add(key)
            inside = [k for k in range(len(m)) if x[k] <= j["size"]]
            ax_d.plot([x[k] for k in inside], [float(m[k]["d_theory[d_c]"]) for k in inside], "k-", lw=0.7)
            ax_u.plot([x[k] for k in inside], [float(m[k]["u_theory[u0]"]) for k in inside], "k-", lw=0.7)
    return prof


def fig1dg(out):
    """Figs. 1d-g from the Fig. 1a runs: the ring spacing against u0 t_c (and its prefactor over chi (1 - 1/sqrt 2)),
    and the profiles at R = chi and at the last frame against the Bessel solution (rms within a/chi)."""
    runs = manifest_runs(out, "fig1a")
    if not runs:
        return None
    first = min((r["seed"] for r, _ in runs), key=int)
    every = sorted(runs, key=lambda x: (float(x[0]["model.theta1"]), float(x[0]["model.theta2"]), int(x[0]["seed"])))
    runs = [(r, h5) for r, h5 in runs if r["seed"] == first]  # the curves drawn: one seed; the table: every seed
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(2, 3, figsize=(17, 8.4))
    (p1d, pe, pf), (pd, pu, pspare) = axs
    pspare.axis("off")
    rows, drawn = [], set()
    runs = sorted(runs, key=lambda x: (float(x[0]["model.theta1"]), float(x[0]["model.theta2"])))
    # Fig. 1f: every parameter set at t = 5 t*, in raw units: Theta1 sets where the front is, Theta2 how compressed
    # the bulk. A set whose Fig. 1a run stops (R = 8 chi) before t = 5 is taken from fig1f.sweep, the same scene and
    # seed run to t = 5 (its steps are Fig. 1a's up to there); a set in neither is drawn at its end, and says so.
    t_f = 5.0
    later = {(float(r["model.theta1"]), float(r["model.theta2"])): h5
             for r, h5 in manifest_runs(out, "fig1f") or [] if r["seed"] == first}
    for r, h5 in runs:
        if float(r["t[t*]"]) < t_f:
            h5 = later.get((float(r["model.theta1"]), float(r["model.theta2"])), h5)
        j = colony("analyze", h5, "profiles", "--time", repr(t_f), "--json")
        m = colony("analyze", h5, "profiles", "--time", repr(t_f))
        chi, dc = chi_of(float(r["model.theta1"])), 1 / float(r["model.theta2"])
        pf.plot([float(q["r[chi]"]) * chi for q in m], [float(q["d[d_c]"]) * dc for q in m], "-",
                label="Θ1=%s, Θ2=%s (t = %.3g)" % (r["model.theta1"], r["model.theta2"], j["t"]))
    per_run = []
    num = lambda x: x if x is not None else float("nan")
    for r, h5 in every:
        t1, t2 = float(r["model.theta1"]), float(r["model.theta2"])
        tol = 2 * math.sqrt(t1)  # a/chi
        lab = "Θ1=%s, Θ2=%s" % (r["model.theta1"], r["model.theta2"])
        # None where the colony is too small for rings (a few cells across: Theta1 = 0.1)
        ring = colony("analyze", h5, "rings", "--json", may_fail=True) or \
            {"spacing": float("nan"), "R": float("nan"), "spacing_over_u0_tc": float("nan"), "spacing_over_ref": float("nan")}
        prof = profiles_plotted(h5, lab, "R", pd, pu, drawn, draw=r["seed"] == first)
        spacings = 0.7 * ring["R"] / ring["spacing"] if ring["spacing"] and math.isfinite(ring["spacing"]) else \
            float("nan")  # no rings: left out of the mean, as the spacing itself
        per_run.append({"Theta1": t1, "Theta2": t2, "tolerance_a_over_chi": tol, "ring_spacing[a]": num(ring["spacing"]),
                        "spacings_measured": spacings, "spacing_over_u0_tc": num(ring["spacing_over_u0_tc"]),
                        "spacing_over_chi_1_m_1_sqrt2": num(ring["spacing_over_ref"]),
                        "rms_d_at_chi[d_c]": num(prof["chi"]["rms_d"]), "rms_u_at_chi[u0]": num(prof["chi"]["rms_u"]),
                        "size_last[chi]": prof["last"]["size"], "rms_d_last[d_c]": num(prof["last"]["rms_d"]),
                        "rms_u_last[u0]": num(prof["last"]["rms_u"])})
    rms = ["rms_d_at_chi[d_c]", "rms_u_at_chi[u0]", "rms_d_last[d_c]", "rms_u_last[u0]"]
    rows = over_seeds(per_run, ("Theta1", "Theta2", "tolerance_a_over_chi"),
                      ["ring_spacing[a]", "spacings_measured", "spacing_over_u0_tc", "spacing_over_chi_1_m_1_sqrt2"] +
                      rms + ["size_last[chi]"])
    for x in rows:
        # the test_rings criterion: the spacing is u0 t_c within 15 % (about 7 spacings measured), whatever Theta1
        # (+ t95 standard errors of the seeds' mean); the profiles' rms within a/chi (+ t95 standard errors)
        ok_ring = None
        if x["spacings_measured"] >= 7 and math.isfinite(x["spacing_over_u0_tc"]):
            dev = dict(x, dev=abs(x["spacing_over_u0_tc"] - 1), dev_se=x["spacing_over_u0_tc_se"],
                       __n_dev=x["__n_spacing_over_u0_tc"])
            ok_ring = within(dev, "dev", 0.15)
        x["verdict"] = overall([within(x, m, x["tolerance_a_over_chi"]) for m in rms] + [ok_ring])
    # Fig. 1d: the radial distribution of cell sizes (colony analyze rings --sizes) of the smallest Theta1's runs at
    # Theta2 >= 1, with the predicted ring spacing as a band behind the front: SPEC's 2 chi (1 - 1/sqrt 2) = u0 t_c
    # and the paper's printed chi (1 - 1/sqrt 2)
    t1min = min(float(r["model.theta1"]) for r, _ in runs)
    shown = [(r, h5) for r, h5 in runs if float(r["model.theta1"]) == t1min and float(r["model.theta2"]) >= 1]
    for k, (r, h5) in enumerate(shown):
        m = colony("analyze", h5, "rings", "--sizes", may_fail=True)
        if not m:
            continue
        x = [float(q["r[chi]"]) for q in m if q["radius[a]"] not in ("nan", "")]
        y = [float(q["radius[a]"]) + 0.35 * k for q in m if q["radius[a]"] not in ("nan", "")]
        ring = colony("analyze", h5, "rings", "--json", may_fail=True)
        sp = " measured spacing %.2g χ" % (ring["spacing"] / ring["chi"]) if ring and ring["spacing"] else ""
        p1d.plot(x, y, "-", lw=0.8, label="Θ1=%s, Θ2=%s (+%.2g a):%s" % (r["model.theta1"], r["model.theta2"], 0.35 * k,
                                                                          sp))
    if shown:
        Rl = max(float(r["size[chi]"]) for r, _ in shown)
        band = 2 * (1 - 2 ** -0.5)
        p1d.axvspan(Rl - 1 - band, Rl - 1, color="C2", alpha=0.15, label="2 χ (1 - 1/√2) (SPEC: u0 t_c)")
        p1d.axvspan(Rl - 1 - band - band / 2, Rl - 1 - band, color="0.6", alpha=0.2, label="χ (1 - 1/√2) (as printed)")
    p1d.set(xlabel="r / χ", ylabel="mean cell radius a_i / a (0.5 a annuli)",
            title="Fig. 1d: radial distribution of cell sizes, Θ1 = %s" % fmt(t1min))
    p1d.legend(fontsize=6)
    # Fig. 1e: the profiles over time of the stiffest run (the paper's Theta1 = 1e-4, Theta2 = 10)
    r, h5 = min(runs, key=lambda x: (float(x[0]["model.theta1"]), -float(x[0]["model.theta2"])))
    for size in (1, 2, 4, 8):
        j = colony("analyze", h5, "profiles", "--at", str(size), "--json")
        if abs(j["size"] - size) > 0.25 * size:
            continue
        m = colony("analyze", h5, "profiles", "--at", str(size))
        line, = pe.plot([float(q["r[chi]"]) for q in m], [float(q["d[d_c]"]) for q in m], "-",
                        label="t = %.2g t* (R = %.2g χ): d/d_c solid, u/u0 dashed" % (j["t"], j["size"]))
        pe.plot([float(q["r[chi]"]) for q in m], [float(q["u[u0]"]) for q in m], "--", c=line.get_color())
    pd.set(xlabel="r / χ", ylabel="d / d_c", title="Fig. 1g: overlap at R = χ and the last R; Bessel in black")
    pu.set(xlabel="r / χ", ylabel="u / u0", title="Fig. 1g: velocity")
    pe.set(xlabel="r / χ", ylabel="d / d_c, u / u0", title="Fig. 1e: Θ1=%s, Θ2=%s over time" % (r["model.theta1"], r["model.theta2"]))
    pf.set(xlabel="r / a", ylabel="d / a", yscale="log", title="Fig. 1f: the parameter sets at t = %.3g t* (nearest "
           "frame)" % t_f)
    pd.legend(fontsize=5)
    pe.legend(fontsize=6)
    pf.legend(fontsize=5)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig1dg.png"), dpi=100)
    plt.close(fig)
    main = [x for x in rows if x["Theta2"] >= 1]
    ok = [x for x in main if x["verdict"] == "agrees"]
    pref = [x["spacing_over_chi_1_m_1_sqrt2"] for x in rows if x["spacings_measured"] >= 7]
    verdict = overall(x["verdict"] for x in main) + ": %d of %d parameter sets at Theta2 >= 1 have profile rms " \
              "within a/chi of the Bessel solution at R = chi and at their last frame and, where 7 or more rings are " \
              "measured, a ring spacing of u0 t_c within 15 %% (%s); the spacing over chi (1 - 1/sqrt 2) is %s (the paper prints 1; " \
              "front cells cycle in about 1 - 1/sqrt 2 t*, so the spacing u0 t_c is ~2 chi (1 - 1/sqrt 2)); at " \
              "Theta2 = 0.1 %d of %d agree" % (len(ok), len(main), seeds_rule(rows),
                                               ", ".join(fmt(p) for p in pref) or
                                               "not measured (no run shows 7 ring spacings at this size)",
                                      sum(x["verdict"] == "agrees" for x in rows if x["Theta2"] < 1),
                                      sum(1 for x in rows if x["Theta2"] < 1))
    return rows, verdict


def fig2(out):
    """Front roughness of free colonies in a passive annulus: beta = 0.75 (and 2) against 0.1 at each chi and Theta2,
    each the seeds' mean with its standard error."""
    runs = manifest_runs(out, "fig2")
    if not runs:
        return None
    per_run = []
    for r, h5 in runs:
        j = colony("analyze", h5, "fingers", "--json")
        f = colony("analyze", h5, "front", "--json")
        chi = chi_of(float(r["model.theta1"]))
        per_run.append({"Theta2": float(r.get("model.theta2", 1)), "chi[a]": chi, "beta": float(r["medium.beta"]),
                        "size[chi]": f["size_final"], "roughness[a]": j["roughness"],
                        "roughness_over_R": j["roughness"] / (f["size_final"] * chi), "fingers": float(j["fingers"]),
                        "infiltrated_fraction": j["infiltrated_fraction"]})
    rows = over_seeds(per_run, ("Theta2", "chi[a]", "beta"),
                      ["size[chi]", "roughness[a]", "roughness_over_R", "fingers", "infiltrated_fraction"])
    seeds = max(x["seeds"] for x in rows)
    res = {"rougher": 0, "smoother": 0, "unresolved": 0}
    for key in sorted({(x["Theta2"], x["chi[a]"]) for x in rows}):
        by = {x["beta"]: x for x in rows if (x["Theta2"], x["chi[a]"]) == key}
        for hi in (0.75, 2.0):
            if 0.1 in by and hi in by:
                # resolved beyond t95 standard errors of the difference; with one seed a set throughout, by its sign
                # alone (the verdict says so); a set short of seeds in a seeded sweep leaves it unresolved
                d, ok = difference(by[hi], by[0.1], "roughness_over_R")
                if ok is None and seeds <= 1:
                    ok = True
                res["unresolved" if not ok else "rougher" if d > 0 else "smoother"] += 1
                by[hi]["rougher_than_beta0.1"] = "no difference resolved" if not ok else "yes" if d > 0 else "no"
    n = sum(res.values())
    his = sorted({x["beta"] for x in rows if x["beta"] > 0.1})
    word = "disagrees" if res["smoother"] else "inconclusive" if res["unresolved"] else "agrees"
    verdict = word + ": the front is rougher (roughness / R) at beta = %s than at 0.1 in %d of %d comparisons at the " \
              "same chi and Theta2, smoother in %d, and %d not resolved (%s)" % (
                  " and ".join(fmt(b) for b in his), res["rougher"], n, res["smoother"], res["unresolved"],
                  seeds_text(rows, "a difference resolved beyond t95 standard errors") if seeds > 1 else
                  "one seed each: no error bar, so a difference of a few % decides nothing")
    return rows, verdict


def fig4a(out):
    """Eq. (12) for beta = 0.02, 0.1, 0.75 over the accessible band of Fig. 4b, and sigma measured point by point:
    each run of OUT/fig4a is a channel one wavelength wide with a seeded cosine, its rate the slope of ln P(t)
    (compare.py's seeded_rate), mean +- standard error over the seeds."""
    runs = manifest_runs(out, "fig4a")
    if not runs:
        return None
    cmp = compare
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    meas, traces, prm = {}, {}, {}
    for r, h5 in runs:
        th = regime(h5)  # the run's Theta1, beta, Lambda and chi
        w = float(r["geometry.width"])
        key = (th["beta"], w)
        prm[key] = th
        sig, ts, ps, win = cmp.seeded_rate(h5, cmp.DISP_FROM, w)
        meas.setdefault(key, []).append(sig)
        traces.setdefault(key, (ts, ps, win))
    any_th = next(iter(prm.values()))
    theta1, chi, Lambda = any_th["theta1"], any_th["chi"], any_th["Lambda"]
    # the band of Fig. 4b: a .. its channel's width (from a run of OUT/fig4b; the paper's 250 a if none)
    b4 = manifest_runs(out, "fig4b")
    if b4:
        r4 = regime(b4[0][1])
        w4 = r4["lambda_max"] * r4["chi"]
    else:  # Fig. 4b not run: the widest seeded channel
        w4 = max(w for _, w in meas)
    rows = []
    for (beta, w), sigs in sorted(meas.items()):
        good = [x for x in sigs if math.isfinite(x)]
        mean, se = cmp.mean_se(good) if good else (float("nan"), float("nan"))
        th = float(colony("theory", "dispersion", "--theta1", repr(theta1), "--beta", repr(beta), "--Lambda", repr(Lambda),
                          "--lambda-min", repr(w / chi), "--lambda-max", repr(2 * w / chi), "--points", "2")[0]["sigma[nu/a]"])
        v = rate_judge(mean, se, len(good), th)
        rows.append({"beta": beta, "chi[a]": chi, "lambda[chi]": w / chi, "lambda[a]": w, "seeds": len(sigs),
                     "seeds_fitted": len(good), "sigma_measured[nu/a]": mean, "sigma_se[nu/a]": se,
                     "sigma_eq12[nu/a]": th, "measured_over_eq12": mean / th if th else float("nan"), "verdict": v})
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.6))
    lo, hi = 1 / chi, w4 / chi
    for beta, c in ((0.02, "C2"), (0.1, "C1"), (0.75, "C0")):
        x, y, head = dispersion_theory(theta1, beta, Lambda, 0.3, 2 * hi)
        a.plot(x, y, c=c, label="Eq. (12), β = %g" % beta)
        # the most unstable accessible mode (the paper's star)
        _, _, acc = dispersion_theory(theta1, beta, Lambda, lo, hi, points=2)
        a.plot([acc["lambda_star"]], [acc["sigma_max"]], "*", c=c, ms=12, mec="k", mew=0.5)
        mr = [q for q in rows if q["beta"] == beta and math.isfinite(q["sigma_measured[nu/a]"])]
        if mr:
            a.errorbar([q["lambda[chi]"] for q in mr], [q["sigma_measured[nu/a]"] for q in mr],
                       [q["sigma_se[nu/a]"] if math.isfinite(q["sigma_se[nu/a]"]) else 0 for q in mr], fmt="o", c=c,
                       ms=4, capsize=2, label="measured, β = %g (seeded fronts, ±1 s.e.)" % beta)
    a.axvspan(lo, hi, color="0.92", zorder=0, label="accessible: a .. w = %g a" % w4)
    a.axhline(0, c="gray", lw=0.5)
    a.set(xscale="log", xlabel="λ' = λ / χ", ylabel="σ / (ν/a)", ylim=(-0.6, 0.3),
          title="Fig. 4a: Eq. (12), χ = %g a, Λ = %g; stars: most unstable accessible mode" % (chi, Lambda))
    a.legend(fontsize=6)
    for (beta, w), (ts, ps, win) in sorted(traces.items()):
        ln = b.semilogy(ts, [max(p, 1e-3) for p in ps], lw=0.8, ls="-" if beta >= 0.75 else "--",
                        label="β = %g, λ = %g χ" % (beta, w / chi))
        if win[1] > win[0]:
            b.axvspan(win[0], win[1], color=ln[0].get_color(), alpha=0.05)
    b.set(xlabel="t / t*", ylabel="seeded mode's amplitude P / a", ylim=(0.05, 30),
          title="the first seed of each: P(t), fitted windows shaded")
    b.legend(fontsize=5, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4a.png"), dpi=100)
    plt.close(fig)
    fitted = [q for q in rows if math.isfinite(q["sigma_measured[nu/a]"])]
    ratios = [q["measured_over_eq12"] for q in fitted if q["seeds_fitted"] >= 2 and q["sigma_eq12[nu/a]"] > 0]
    signs = [q for q in fitted if (q["sigma_measured[nu/a]"] > 0) == (q["sigma_eq12[nu/a]"] > 0)]
    n_ = lambda w: sum(q["verdict"] == w for q in rows)
    verdict = overall(q["verdict"] for q in rows) + ": of %d (beta, lambda) points %d agree with Eq. (12) (within the " \
              "seeds' 95 %% interval, t95 standard errors, Student's, and that interval narrower than Eq. (12)'s rate: " \
              "the seeds' scatter is the only tolerance, Eq. (12) has no discreteness correction to add), %d disagree " \
              "(beyond it), %d are inconclusive (fewer than 2 seeds fitted, or an interval as wide as the rate itself); " \
              "%d of %d measured rates have Eq. (12)'s sign; where Eq. (12) is positive the measured rate is %s of it" % (
                  len(rows), n_("agrees"), n_("disagrees"), n_("inconclusive"), len(signs), len(fitted),
                  "%s-%s" % (fmt(min(ratios), 2), fmt(max(ratios), 2)) if ratios else "—")
    return rows, verdict


def rate_text(q):
    """Fig. 4c's measured rate as the verdict says it: with its standard error, or why there is none (no fit: no wide
    seed's Delta g rose out of the narrow seeds' noise; one seed: a rate but no scatter to judge it by)."""
    if q["seeds_rose"] == 0 or not math.isfinite(q["Delta_g_rate[nu/a]"]):
        return "no rate (no wide seed's Delta g rose out of the narrow seeds' noise, so nothing to fit)"
    if q["seeds_rose"] < 2 or not math.isfinite(q["Delta_g_rate_se[nu/a]"]):
        return "rate %s from one seed (no standard error: a single seed has no scatter)" % fmt(q["Delta_g_rate[nu/a]"])
    return "rate %s +- %s" % (fmt(q["Delta_g_rate[nu/a]"]), fmt(q["Delta_g_rate_se[nu/a]"], 2))


def fig4c(out):
    """g(t) of the narrow (stable) and wide channels, Delta g's exponent against 2 sigma_max of Eq. (12) over the
    wide channel's band, and the inset chi sigma (compare.py's delta_g_fit)."""
    runs = manifest_runs(out, "fig4c")
    if not runs:
        return None
    cmp = compare
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    g, wide_h5 = {}, {}
    for r, h5 in runs:
        t1, w = float(r["model.theta1"]), float(r["geometry.width"])
        m = colony("analyze", h5, "growth", "--window", "0.5")
        g.setdefault((t1, w), []).append(([float(x["t[t*]"]) for x in m], [float(x["g[nu/a]"]) for x in m],
                                          [float(x["g_theory[nu/a]"]) for x in m]))
        wide_h5[(t1, w)] = h5
    widths = sorted({w for _, w in g})
    if len(widths) < 2:
        return None
    wn, ww = widths[0], widths[-1]
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(15, 4.4), gridspec_kw={"width_ratios": [1.2, 1.2, 0.8]})
    rows = []
    for k, t1 in enumerate(sorted({t for t, _ in g}, reverse=True)):
        if (t1, wn) not in g or (t1, ww) not in g:
            continue
        chi = chi_of(t1)
        col_ = "C%d" % k
        d = cmp.delta_g_fit([x[:2] for x in g[(t1, wn)]], [x[:2] for x in g[(t1, ww)]])
        ts = d["t"]
        a.plot(ts, d["g_narrow"], c=col_, lw=0.8, ls="--", label="χ = %g a, w = %g a (%d seeds)" % (chi, wn, len(g[(t1, wn)])))
        a.plot(ts, d["g_wide"], c=col_, lw=1, label="χ = %g a, w = %g a (%d seeds)" % (chi, ww, len(g[(t1, ww)])))
        a.fill_between(ts, d["g_narrow"], d["g_wide"], color=col_, alpha=0.15)
        gth = g[(t1, wn)][0][2][:len(ts)]
        a.plot(ts, gth, c=col_, lw=0.6, ls=":")
        th = regime(wide_h5[(t1, ww)])
        smax = th["sigma_max"]
        for rate, pts in zip(d["rates"], d["points"]):
            b.semilogy([t / chi for t, _ in pts], [math.exp(y) for _, y in pts], ".", c=col_, ms=2)
            t0, y0 = pts[0]
            b.semilogy([t / chi for t, _ in pts], [math.exp(y0 + rate * (t - t0)) for t, _ in pts], "--", c=col_, lw=0.8)
        fit, err = cmp.mean_se(d["rates"]) if d["rates"] else (float("nan"), float("nan"))
        # the narrow channel's late g (the second half of the run) against the flat front's 2 (1 - q_I) tanh(L/chi)
        half = [i for i in range(len(ts)) if ts[i] >= ts[-1] / 2]
        gl = sum(d["g_narrow"][i] for i in half) / len(half)
        gtl = sum(gth[i] for i in half) / len(half)
        nrise = len(d["rates"])
        v = rate_judge(fit, err, nrise, 2 * smax)
        rows.append({"chi[a]": chi, "seeds_narrow": len(g[(t1, wn)]), "seeds_wide": len(g[(t1, ww)]), "seeds_rose": nrise,
                     "windows[t*]": " ".join("%.1f-%.1f" % x for x in d["windows"]) or "—",
                     "Delta_g_rate[nu/a]": fit, "Delta_g_rate_se[nu/a]": err, "two_sigma_max_eq12[nu/a]": 2 * smax,
                     "rate_over_2sigma_max": fit / (2 * smax) if smax else float("nan"),
                     "chi_sigma_measured": chi * fit / 2, "chi_sigma_se": chi * err / 2, "chi_sigma_max_eq12": chi * smax,
                     "g_narrow_late[nu/a]": gl, "g_flat_theory_late[nu/a]": gtl, "verdict": v})
    if not rows:
        return None
    for q in rows:  # the table says why a rate or its error is missing, not only "—"
        q["rate"] = rate_text(q)
    fitted = [q for q in rows if math.isfinite(q["chi_sigma_measured"])]
    if fitted:
        c.errorbar([q["chi[a]"] for q in fitted], [q["chi_sigma_measured"] for q in fitted],
                   [q["chi_sigma_se"] if math.isfinite(q["chi_sigma_se"]) else 0 for q in fitted], fmt="o", capsize=3,
                   label="measured (Δg's rate / 2, ±1 s.e.)")
    c.plot([q["chi[a]"] for q in rows], [q["chi_sigma_max_eq12"] for q in rows], "k-s", ms=4, label="Eq. (12): χ σ_max")
    # the times Fig. 4d shows its fronts at, shaded as in the paper's Fig. 4c: paper.sh's OUT/fig4d/w*_tK.png is
    # frame K, at t = K (fig4c_stable.ini and fig4d.sweep's runs write a frame every 1 t*)
    import glob
    frame = re.compile(r"_t(\d+)\.png$")
    shown = sorted({int(m.group(1)) for m in (frame.search(f) for f in glob.glob(os.path.join(out, "fig4d", "w*_t*.png")))
                    if m})
    for k, tk in enumerate(shown):
        a.axvspan(tk - 0.5, tk + 0.5, color="0.5", alpha=0.25, lw=0, label="Fig. 4d's times" if k == 0 else None)
    a.set(xlabel="t / t*", ylabel="g / (ν/a)", title="Fig. 4c: g(t), seed means; dotted: flat front's g; filled: Δg")
    a.legend(fontsize=6)
    if not any(q["seeds_rose"] for q in rows):
        b.text(0.5, 0.5, "no wide seed's Δg rose out of\nthe narrow seeds' noise", ha="center", va="center",
               transform=b.transAxes)
    b.set(xlabel="t / χ  (t* / a)", ylabel="Δg / (ν/a)", title="Δg per wide seed over its fitted window; dashed: fits")
    c.set(xlabel="χ / a", ylabel="χ σ", title="inset: χ σ_max")
    c.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4c.png"), dpi=100)
    plt.close(fig)
    verdict = overall(q["verdict"] for q in rows) + ": %s; a rate is judged where 2 or more wide seeds rose out of " \
              "the narrow seeds' noise: it disagrees beyond the seeds' 95 %% interval of 2 sigma_max (t95 standard " \
              "errors, Student's; the seeds' scatter the only tolerance), agrees within it where that interval is " \
              "narrower than 2 sigma_max itself, else is inconclusive; the narrow channels' late g is %s of the flat " \
              "front's" % (
                  "; ".join("chi = %s a: %d of %d seeds rose, %s against 2 sigma_max = %s (%s)" % (
                      fmt(q["chi[a]"]), q["seeds_rose"], q["seeds_wide"], rate_text(q), fmt(q["two_sigma_max_eq12[nu/a]"]),
                      q["verdict"]) for q in rows),
                  ", ".join("%s" % fmt(q["g_narrow_late[nu/a]"] / q["g_flat_theory_late[nu/a]"], 3) for q in rows))
    return rows, verdict


def whitened_fingers(h5, j, th):
    """The number of fingers of a front Eq. (12) calls stable, judged against what its noise alone gives. Every mode
    of a stable front decays at its own rate sigma(lambda) < 0, so noise of one strength leaves it a stationary
    amplitude ~ |sigma|^(-1/2) (an Ornstein-Uhlenbeck mode): the slowest-decaying mode stands above the median of
    the raw spectrum with no finger at all (the raw rule called beta = 0.02's flat front fingered). Each mode's
    amplitude is multiplied by |sigma(lambda)|^(1/2) (Eq. (12) at its wavelength, `colony theory dispersion
    --from`), which makes noise alone white again, and the raw rule (above 3 x the median, wavelength >= 4 a) is
    applied to that. 0, or the number of fingers of the selected mode."""
    modes = colony("analyze", h5, "fingers")
    disp = colony("theory", "dispersion", "--from", h5)
    chi = th["chi"]
    lam = [float(d["lambda[chi]"]) for d in disp]
    sig = [float(d["sigma[nu/a]"]) for d in disp]
    if len(lam) < 2:
        return j["fingers"]

    def sigma_at(x):  # Eq. (12) between its samples; outside the band: the edge's value
        if x <= lam[0]:
            return sig[0]
        for k in range(1, len(lam)):
            if x <= lam[k]:
                f = (x - lam[k - 1]) / (lam[k] - lam[k - 1])
                return sig[k - 1] + f * (sig[k] - sig[k - 1])
        return sig[-1]
    w = []
    for m in modes:
        wl, amp = float(m["wavelength[a]"]), float(m["amplitude[a]"])
        w.append((int(m["mode"]), wl, amp * math.sqrt(abs(sigma_at(wl / chi)))))
    if not w:
        return 0
    med = sorted(x[2] for x in w)[len(w) // 2]
    cand = [x for x in w if x[1] >= 4]
    best = max(cand, key=lambda x: x[2]) if cand else None
    return best[0] if best and best[2] > 3 * med else 0


def fig4b(out):
    """Eq. (12)'s regime at each beta against the measured front of every seed: a selected mode, or none."""
    runs = manifest_runs(out, "fig4b")
    if not runs:
        return None
    per_run = []
    for r, h5 in runs:
        th = regime(h5)
        j = colony("analyze", h5, "fingers", "--json")
        stable = th["sigma_max"] <= 0
        fingers = j["fingers"] if not stable else whitened_fingers(h5, j, th)
        # a mode is "selected" once it stands 3 x above the median of the others: a mode that Eq. (12) lets grow
        # by less than 3 x over the whole run cannot be expected to, so such a front decides nothing
        gain = math.exp(th["sigma_max"] * j["t"])
        if not stable and gain < 3:
            v = "inconclusive"
        else:
            v = "agrees" if (fingers == 0) == stable else "disagrees"
        per_run.append({"beta": float(r["medium.beta"]), "regime_eq12": th["regime"],
                        "sigma_max[nu/a]": th["sigma_max"], "lambda_star[a]": th["lambda_star_a"], "t[t*]": j["t"],
                        "fingers_measured": float(fingers), "fingers_raw_3x_median": float(j["fingers"]),
                        "wavelength_measured[a]": j["wavelength"] if fingers else float("nan"),
                        "roughness[a]": j["roughness"], "__verdict": v})
    rows = over_seeds(per_run, ("beta", "regime_eq12", "sigma_max[nu/a]", "lambda_star[a]"),
                      ["t[t*]", "fingers_measured", "wavelength_measured[a]", "roughness[a]"])
    for x in rows:
        x["gain_exp_sigma_t"] = math.exp(x["sigma_max[nu/a]"] * x["t[t*]"])
        # each seed's front is a yes or no against Eq. (12): the set agrees when every seed's does, disagrees when
        # every seed's does not, and is inconclusive when the seeds differ (or Eq. (12) cannot be told, above)
        vs = [q["__verdict"] for q in per_run if q["beta"] == x["beta"]]
        x["seeds_as_eq12"] = "%d yes, %d no, %d undecided" % (vs.count("agrees"), vs.count("disagrees"),
                                                              vs.count("inconclusive"))
        x["verdict"] = "agrees" if set(vs) == {"agrees"} else "disagrees" if set(vs) == {"disagrees"} \
            else "inconclusive"
    ok = sum(r["verdict"] == "agrees" for r in rows)
    inc = sum(r["verdict"] == "inconclusive" for r in rows)
    seeds = max(r["seeds"] for r in rows)
    verdict = overall(r["verdict"] for r in rows) + ": %d of %d beta as Eq. (12) says in every seed (fingered where " \
              "unstable, flat where stable; a selected mode is one above 3 x the median amplitude, where Eq. (12) is stable of " \
              "the spectrum whitened by its decay: each mode's amplitude times |sigma(lambda)|^(1/2), as noise alone " \
              "leaves a stable mode ~ |sigma|^(-1/2)), %d inconclusive " \
              "(the seeds differ, or Eq. (12) lets the fastest mode grow by less than 3 x over the run); %s" % (
                  ok, len(rows), inc, "%d seeds a beta" % seeds if seeds > 1 else "one seed")
    return rows, verdict


def fig4d(out):
    """The narrow channel against the wide one: Eq. (12)'s band, the front's roughness and its clones (the seeds'
    means and standard errors)."""
    runs = manifest_runs(out, "fig4d")
    if not runs or len({r["geometry.width"] for r, _ in runs}) < 2:
        return None
    per_run = []
    for r, h5 in runs:
        th = regime(h5)
        j = colony("analyze", h5, "fingers", "--json")
        c = colony("analyze", h5, "clones")
        per_run.append({"width[a]": float(r["geometry.width"]), "chi[a]": th["chi"], "regime_eq12": th["regime"],
                        "sigma_max[nu/a]": th["sigma_max"], "roughness[a]": j["roughness"],
                        "clones": float(c[-1]["clones"]), "front_clones": float(c[-1]["front_clones"])})
    rows = over_seeds(per_run, ("width[a]", "chi[a]", "regime_eq12", "sigma_max[nu/a]"),
                      ["roughness[a]", "clones", "front_clones"])
    n, wd = rows[0], rows[-1]
    d, resolved = difference(wd, n, "roughness[a]")
    one = max(x["seeds"] for x in rows) <= 1
    if resolved is None and one:
        resolved = True  # one seed throughout: by the sign alone (the verdict says so)
    if n["sigma_max[nu/a]"] > 0:
        # the claim is about a channel narrower than Eq. (12)'s unstable band: where the theory calls the narrow one
        # unstable too (chi = 5 a at CI size), the pair tests nothing
        word = "inconclusive"
    else:
        word = "inconclusive" if not resolved else "agrees" if d > 0 else "disagrees"
    how = "smoother" if resolved and d > 0 else "rougher" if resolved else "not resolved from the wide one"
    pm = lambda x, m: fmt(x[m]) + (" +- %s" % fmt(x[m + "_se"], 2) if math.isfinite(x[m + "_se"]) else "")
    verdict = word + ": the narrow front is %s (roughness %s a against %s a; %s); clones at the front: %s of %s and " \
              "%s of %s. Eq. (12) calls w = %s a %s (sigma_max %s nu/a at chi = %s a)%s" % (
                  how, pm(n, "roughness[a]"), pm(wd, "roughness[a]"),
                  "one seed, by the sign alone" if one else seeds_text(rows, "a difference resolved beyond t95 standard "
                                                                          "errors"),
                  pm(n, "front_clones"), pm(n, "clones"), pm(wd, "front_clones"), pm(wd, "clones"),
                  fmt(n["width[a]"]), "stable" if n["sigma_max[nu/a]"] <= 0 else "unstable", fmt(n["sigma_max[nu/a]"]),
                  fmt(n["chi[a]"]), ": the claim needs a narrow channel that Eq. (12) calls stable"
                  if n["sigma_max[nu/a]"] > 0 else "")
    return rows, verdict


def fig3(out):
    """The channel: profiles at L = chi and at the last frame against the cosh solution (rms within a/chi, the
    discreteness bound of tests/test_analyze.sh), and L(t) against the closed form started at each run's L = chi;
    drawn as the paper's Fig. 3b-c: the profiles, L(tau)/chi and dL/dt/u0 collapsed with the transition's inset."""
    runs = manifest_runs(out, "fig3")
    if not runs:
        return None
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (pa, pb, pc, pv) = plt.subplots(1, 4, figsize=(20, 4.4))
    # the inset: the exponential-linear transition (L ~ chi) on linear axes, as the paper's
    pz = pc.inset_axes([0.6, 0.08, 0.37, 0.3])  # lower right, where the collapse leaves room (L > chi there)
    per_run, zs = [], []
    drawn = set()
    first = min((r["seed"] for r, _ in runs), key=int)
    for r, h5 in sorted(runs, key=lambda x: (float(x[0]["model.theta1"]), float(x[0]["model.theta2"]), int(x[0]["seed"]))):
        t1, t2 = float(r["model.theta1"]), float(r["model.theta2"])
        tol = 2 * math.sqrt(t1)  # a/chi
        lab = "Θ1=%s, Θ2=%s" % (r["model.theta1"], r["model.theta2"])
        seed1 = r["seed"] == first  # the curves of one seed are drawn; every seed is measured
        prof = profiles_plotted(h5, lab, "L", pa, pb, drawn, draw=seed1)
        f = colony("analyze", h5, "front")
        t = [float(x["t[t*]"]) for x in f]
        L = [float(x["size[chi]"]) for x in f]
        v = [float(x["speed[u0]"]) for x in f]
        k1 = next((k for k in range(len(L)) if L[k] >= 1), None)
        worst, ok_L, ratio = float("nan"), False, float("nan")
        if k1 is not None and k1 < len(t) - 1:
            th = colony("theory", "channel", "--from", h5, "--t0", repr(t[k1]), "--points", "400")
            tt = [float(x["t[t*]"]) for x in th]
            Lt = [float(x["size[chi]"]) for x in th]
            worst, ratio = deviation_from_theory(t, L, k1, tt, Lt, lambda dt: tol * (2 * dt + 1))
            ok_L = ratio <= 1
            # Fig. 3c's collapse: L/chi against tau = u0 t/chi + ln sinh(L0/chi) from the run's first sample
            z = [2 * (x - t[0]) + math.log(math.sinh(L[0])) for x in t]
            if seed1:
                pc.plot(z, L, ".", ms=2, label=lab)
                pz.plot(z, L, ".", ms=1.5)
                pv.plot(z, v, ".", ms=2, label=lab)
                zs += z
        num = lambda x: x if x is not None else float("nan")
        per_run.append({"Theta1": t1, "Theta2": t2, "tolerance_a_over_chi": tol,
                        "rms_d_at_chi[d_c]": num(prof["chi"]["rms_d"]), "rms_u_at_chi[u0]": num(prof["chi"]["rms_u"]),
                        "size_last[chi]": prof["last"]["size"], "rms_d_last[d_c]": num(prof["last"]["rms_d"]),
                        "rms_u_last[u0]": num(prof["last"]["rms_u"]), "L_max_deviation[chi]": worst,
                        "L_bound_at_end[chi]": tol * (2 * (t[-1] - t[k1]) + 1) if k1 is not None else float("nan"),
                        "L_max_deviation_over_bound": ratio})
    rms = ["rms_d_at_chi[d_c]", "rms_u_at_chi[u0]", "rms_d_last[d_c]", "rms_u_last[u0]"]
    rows = over_seeds(per_run, ("Theta1", "Theta2", "tolerance_a_over_chi"),
                      rms + ["size_last[chi]", "L_max_deviation[chi]", "L_bound_at_end[chi]", "L_max_deviation_over_bound"])
    for x in rows:
        # each mean within its bound (a/chi for the profiles, 1 for L(t)'s deviation over its bound) + t95 s.e.
        ok = [within(x, m, x["tolerance_a_over_chi"]) for m in rms] + [within(x, "L_max_deviation_over_bound", 1)]
        x["verdict"] = overall(ok) if ok[-1] is not None else "disagrees"  # no L = chi: L(t) not compared
    z0, z1 = (min(zs) - 0.5, max(zs) + 0.5) if zs else (-6, 6)
    zz = [z0 + (z1 - z0) * i / 399 for i in range(400)]
    pc.plot(zz, [math.asinh(math.exp(q)) for q in zz], "k-", lw=1, label="asinh(e^τ) (closed form)")
    zi = [-2 + 5 * i / 199 for i in range(200)]
    pz.plot(zi, [math.asinh(math.exp(q)) for q in zi], "k-", lw=1)
    pz.set(xlim=(-2, 3), ylim=(0, 3.2), title="the transition, L ~ χ (linear axes)", ylabel="L / χ")
    pz.tick_params(labelsize=6)
    pz.title.set_fontsize(7), pz.xaxis.label.set_fontsize(7), pz.yaxis.label.set_fontsize(7)
    # dL/dt = u0 tanh(L/chi) (Eq. 11) at L/chi = asinh(e^tau): e^tau / sqrt(1 + e^(2 tau))
    pv.plot(zz, [1 / math.sqrt(1 + math.exp(-2 * q)) for q in zz], "k-", lw=1, label="tanh(asinh(e^τ)) (Eq. 11)")
    pv.axhline(1, c="gray", ls="--", lw=0.8)
    pv.set(xlabel="τ = u0 t / χ + ln sinh(L0 / χ)", ylabel="dL/dt / u0", ylim=(-0.1, 1.5),
           title="Fig. 3c: front speed collapse")
    pv.legend(fontsize=5)
    pa.set(xlabel="y / χ", ylabel="d / d_c", title="Fig. 3b: overlap at L = χ and the last L; theory in black")
    pb.set(xlabel="y / χ", ylabel="u / u0", title="Fig. 3b: velocity")
    pc.set(xlabel="τ = u0 t / χ + ln sinh(L0 / χ)", ylabel="L / χ", yscale="log", title="Fig. 3c: L(τ) collapse")
    pa.legend(fontsize=5)
    pc.legend(fontsize=5, loc="upper left")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig3bc.png"), dpi=100)
    plt.close(fig)
    # the paper's claim is for Theta2 >= 1; at Theta2 = 0.1 it expects the theory to overestimate the speed
    main = [x for x in rows if x["Theta2"] >= 1]
    low = [x for x in rows if x["Theta2"] < 1]
    ok = [x for x in main if x["verdict"] == "agrees"]
    verdict = overall(x["verdict"] for x in main) + ": %d of %d parameter sets at Theta2 >= 1 have profile rms " \
              "(d/d_c, u/u0) within a/chi of the cosh solution at L = chi and at their last frame, and L(t) within " \
              "(a/chi)(2 (t - t1) + 1) chi of the closed form started at their own L = chi (%s); at Theta2 = 0.1, " \
              "where the paper expects the theory to run ahead, %d of %d do" % (
                  len(ok), len(main), seeds_rule(rows), sum(x["verdict"] == "agrees" for x in low), len(low))
    return rows, verdict


def fig5(out):
    """The theory's fields across the interface (colony theory fields), plotted; checked against the flux condition."""
    files = [(k, os.path.join(out, "fig5_kappa%s.csv" % k)) for k in ("2", "0.5")]
    if not all(os.path.exists(f) for _, f in files):
        return None
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    rows = []
    for a, (k, f) in zip(axes, files):
        r = list(csv.DictReader(open(f)))
        y = [float(x["y[chi]"]) for x in r]
        col = lambda name: [float(x[name]) if x[name] else float("nan") for x in r]
        a.plot(y, col("q[q_c]"), "k-", lw=2.5, alpha=0.35, label="q_η (both models)")
        a.plot(y, col("p_mech[q_c]"), "C0--", label="p̃_0 = p (mechanical)")
        a.plot(y, col("p_nutrient[q_c]"), "C3-", label="p̃_1 (nutrient)")
        a.plot(y, col("n[n0]"), "C2:", label="n / n0")
        a.axvline(4, c="gray", lw=0.8)
        a.set(xlabel="y / χ", ylabel="field / q_c", title="κ_η = %s: Ω⁻ (colony) | Ω⁺ (medium or reservoir)" % k)
        a.legend(fontsize=7)
        i = max(j for j in range(len(y)) if y[j] <= 4 + 1e-9)  # the last sample in the colony: y_I (on the grid)
        rows.append({"kappa": float(k), "y[chi]": y[i], "q_interface[q_c]": float(r[i]["q[q_c]"]), "q_interface_theory[q_c]": 1 / (1 + float(k) / 5),
                     "p_mech_at_interface[q_c]": float(r[i]["p_mech[q_c]"]),
                     "p_nutrient_at_interface[q_c]": float(r[i]["p_nutrient[q_c]"])})
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig5.png"), dpi=100)
    plt.close(fig)
    ok = all(abs(r["y[chi]"] - 4) < 1e-9 and abs(r["q_interface[q_c]"] - r["q_interface_theory[q_c]"]) < 1e-9 and abs(r["p_nutrient_at_interface[q_c]"]) < 1e-9
             and r["p_mech_at_interface[q_c]"] > 0 for r in rows)
    verdict = ("theory" if ok else "disagrees") + ": the panel is the theory's own (no run); at the interface the " \
              "mechanical pressure is q_I = 1/(1 + kappa/Lambda) > 0 while the nutrient model's effective pressure " \
              "vanishes, and both share q_eta (flux continuity checked in tests/test_analyze.sh)"
    return rows, verdict


def wls_line(xs, ys, ses=None):
    """The weighted least-squares line y = c0 + c1 x (weights 1/se^2; unit weights where an se is missing or 0):
    (c0, se of c0, c1, se of c1, chi^2 per degree of freedom or NaN with two points). The standard errors are the
    fit's own, scaled by sqrt(chi^2/dof) where that exceeds 1 (the points scatter more than their error bars);
    with ses None, ordinary least squares whose errors are the residuals' (NaN with two points)."""
    ols = ses is None
    w = [1.0] * len(xs) if ols else [1 / (e * e) if e and math.isfinite(e) and e > 0 else 1.0 for e in ses]
    S, Sx, Sy = sum(w), sum(a * b for a, b in zip(w, xs)), sum(a * b for a, b in zip(w, ys))
    Sxx = sum(a * b * b for a, b in zip(w, xs))
    Sxy = sum(a * b * c for a, b, c in zip(w, xs, ys))
    D = S * Sxx - Sx * Sx
    if len(xs) < 2 or D <= 0:
        return float("nan"), float("nan"), float("nan"), float("nan"), float("nan")
    c1 = (S * Sxy - Sx * Sy) / D
    c0 = (Sy - c1 * Sx) / S
    e0, e1 = math.sqrt(Sxx / D), math.sqrt(S / D)
    dof = len(xs) - 2
    chi2 = sum(a * (y - c0 - c1 * x) ** 2 for a, x, y in zip(w, xs, ys)) / dof if dof > 0 else float("nan")
    if ols or (math.isfinite(chi2) and chi2 > 1):
        e0, e1 = e0 * math.sqrt(chi2), e1 * math.sqrt(chi2)
    return c0, e0, c1, e1, chi2


def continuum_verdict(r0, e0, dof_seeds):
    """What an extrapolated ratio r0 +- e0 (to a/chi = 0) says of Eq. (12): its 95 % interval (t95 at the seeds'
    degrees of freedom) holds 1 and is narrower than 0.5 (it can tell 1 from 0.5 or 1.5): converges to the theory;
    excludes 1: converges elsewhere, to r0; else cannot tell."""
    if not (math.isfinite(r0) and math.isfinite(e0)):
        return "inconclusive", "cannot tell (no extrapolation)"
    half = t95(max(dof_seeds, 1)) * e0
    if abs(r0 - 1) > half:
        return "disagrees", "converges elsewhere: to %s +- %s of Eq. (12)" % (fmt(r0), fmt(e0, 2))
    if half < 0.25:
        return "agrees", "converges to Eq. (12): %s +- %s" % (fmt(r0), fmt(e0, 2))
    return "inconclusive", "cannot tell: %s +- %s holds 1 but also values 25 %% away" % (fmt(r0), fmt(e0, 2))


def front_deviation(h5, kind, theta1):
    """The largest |size - theory| in chi of one run's front (R(t) of a free colony against u0 I1/I0(R/chi), L(t) of
    a channel against the closed form), the theory started at the run's own size = chi (as Figs. 1b-c and 3c), and
    its ratio to the first-order discreteness bound (a/chi)(2 (t - t1) + 1) chi."""
    m = colony("analyze", h5, "front")
    t = [float(x["t[t*]"]) for x in m]
    R = [float(x["size[chi]"]) for x in m]
    k1 = next((k for k in range(len(R)) if R[k] >= 1), None)
    if k1 is None or k1 >= len(t) - 1:
        return float("nan"), float("nan")
    th = colony("theory", "front" if kind == "free" else "channel", "--from", h5, "--t0", repr(t[k1]), "--points", "400")
    tt = [float(x["t[t*]"]) for x in th]
    st = [float(x["size[chi]"]) for x in th]
    tol = 2 * math.sqrt(theta1)  # a/chi
    return deviation_from_theory(t, R, k1, tt, st, lambda dt: tol * (2 * dt + 1))


def continuum(out):
    """Eq. (12) and the fronts in the continuum limit (scripts/continuum.sh): the seeded-mode rate over Eq. (12)'s
    against a/chi at fixed lambda/chi, extrapolated to a/chi = 0 (a line: the first-order discreteness correction),
    and the fronts' largest deviation from the theory against a/chi."""
    sig = manifest_runs(out, os.path.join("continuum", "sigma"))
    fronts = {k: manifest_runs(out, os.path.join("continuum", k)) for k in ("free", "channel")}
    if not sig and not any(fronts.values()):
        return None
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows, verdicts = [], []
    fig, (a, b) = plt.subplots(1, 2, figsize=(13, 4.8))
    # (a) the seeded modes
    per = {}
    for r, h5 in sig or []:
        t1, t2, w = float(r["model.theta1"]), float(r["model.theta2"]), float(r["geometry.width"])
        chi = chi_of(t1)
        lam = round(w / chi, 3)
        sg = compare.seeded_rate(h5, compare.DISP_FROM, w)[0]
        th = compare.theory_sigma(t1, 0.75, lam)
        per.setdefault((t2, lam, chi), []).append(sg / th if th and math.isfinite(sg) else float("nan"))
    lines = {}
    for (t2, lam, chi), rs in sorted(per.items()):
        good = [x for x in rs if math.isfinite(x)]
        mean, se = compare.mean_se(good) if good else (float("nan"), float("nan"))
        lines.setdefault((t2, lam), []).append((1 / chi, mean, se, len(good), len(rs)))  # a/chi, a = 1
    for k, (t2, lam) in enumerate(sorted(lines)):
        pts = sorted(lines[(t2, lam)])  # (a/chi, ratio, se, fitted, seeds)
        pts = [p for p in pts if math.isfinite(p[1])]
        if not pts:
            continue
        c = "C%d" % (k % 10)
        ls = "-" if t2 == 1 else "--"
        xs, ys, es = [p[0] for p in pts], [p[1] for p in pts], [p[2] for p in pts]
        a.errorbar(xs, ys, [e if math.isfinite(e) else 0 for e in es], fmt="o" if t2 == 1 else "s", c=c, ms=4,
                   capsize=2, label="Θ2 = %g, λ = %g χ" % (t2, lam))
        r0, e0, c1, e1, chi2 = wls_line(xs, ys, es)
        if math.isfinite(r0):
            a.plot([0, max(xs)], [r0, r0 + c1 * max(xs)], ls, c=c, lw=0.8)
            a.errorbar([0], [r0], [e0], fmt="*", c=c, ms=9, capsize=3)
        word, text = continuum_verdict(r0, e0, min(p[3] for p in pts) - 1)
        verdicts.append(word)
        for p in pts:
            rows.append({"part": "Eq. (12)", "Theta2": t2, "lambda[chi]": lam, "a/chi": p[0], "chi[a]": 1 / p[0],
                         "seeds": p[4], "seeds_fitted": p[3], "sigma_over_eq12": p[1], "sigma_over_eq12_se": p[2],
                         "extrapolated_to_a/chi=0": r0, "extrapolated_se": e0, "slope_in_a/chi": c1,
                         "chi2_per_dof": chi2, "verdict": word, "says": text})
    a.axhline(1, c="k", lw=0.8)
    a.set(xlabel="a / χ", ylabel="σ measured / σ of Eq. (12)", xlim=(-0.005, None),
          title="Eq. (12) in the continuum limit: seeded modes, β = 0.75, Λ = 5\n(lines: weighted fits in a/χ; stars: a/χ → 0, ±1 s.e.)")
    a.legend(fontsize=6, ncol=2)
    # (b) the fronts
    for kind, mk in (("free", "o"), ("channel", "s")):
        runs = fronts.get(kind) or []
        per = {}
        for r, h5 in runs:
            t1, t2 = float(r["model.theta1"]), float(r["model.theta2"])
            dev, ratio = front_deviation(h5, kind, t1)
            per.setdefault((t2, t1), []).append((dev, ratio))
        for t2 in sorted({k[0] for k in per}):
            pts = []
            for t1 in sorted({k[1] for k in per if k[0] == t2}, reverse=True):
                ds = [d for d, _ in per[(t2, t1)] if math.isfinite(d)]
                qs = [q for _, q in per[(t2, t1)] if math.isfinite(q)]
                if not ds:
                    continue
                dm, dse = compare.mean_se(ds)
                qm, qse = compare.mean_se(qs) if qs else (float("nan"), float("nan"))
                pts.append((2 * math.sqrt(t1), dm, dse, qm, qse, len(ds)))
            if not pts:
                continue
            xs = [p[0] for p in pts]
            b.errorbar(xs, [p[1] for p in pts], [p[2] if math.isfinite(p[2]) else 0 for p in pts], fmt=mk + ("-" if t2 == 1 else "--"),
                       ms=4, capsize=2, label="%s, Θ2 = %g" % ("R(t), free" if kind == "free" else "L(t), channel", t2))
            # the power of a/chi the deviation falls with: a line in log-log (unit weights: the scatter decides)
            lx = [math.log(p[0]) for p in pts if p[1] > 0]
            ly = [math.log(p[1]) for p in pts if p[1] > 0]
            q0, qe0, pw, pwe, _ = wls_line(lx, ly) if len(lx) >= 2 else (float("nan"),) * 5
            # the limit itself: the deviation as a line in a/chi (weights 1/se^2; its first-order discreteness
            # part), extrapolated to a/chi = 0. Converges to the theory when that limit's 95 % interval (t95 at the
            # seeds' degrees of freedom) holds 0 and the most continuum-like set keeps its first-order bound; converges
            # elsewhere when it excludes 0 (a deviation that stays as a/chi -> 0); cannot tell otherwise.
            d0, de0, _, _, _ = wls_line(xs, [p[1] for p in pts], [p[2] for p in pts]) if len(xs) >= 3 else (float("nan"),) * 5
            last = pts[-1]
            if math.isfinite(d0) and math.isfinite(de0):
                half = t95(max(min(p[5] for p in pts) - 1, 1)) * de0
                word = "disagrees" if abs(d0) > half else "agrees" if last[3] <= 1 else "inconclusive"
            else:
                word = "inconclusive"
            verdicts.append(word)
            for p in pts:
                rows.append({"part": "R(t)" if kind == "free" else "L(t)", "Theta2": t2, "Theta1": (p[0] / 2) ** 2,
                             "a/chi": p[0], "seeds": p[5], "max_deviation[chi]": p[1], "max_deviation_se": p[2],
                             "deviation_over_bound": p[3], "deviation_over_bound_se": p[4],
                             "power_of_a/chi": pw, "power_se": pwe, "deviation_at_a/chi=0": d0,
                             "deviation_at_a/chi=0_se": de0, "verdict": word})
    xs = [x["a/chi"] for x in rows if "max_deviation[chi]" in x]
    if xs:
        x0, x1 = min(xs), max(xs)
        b.plot([x0, x1], [x0, x1], "k:", lw=0.8, label="∝ a/χ (first order)")
    b.set(xscale="log", yscale="log", xlabel="a / χ", ylabel="largest |size − theory| / χ",
          title="the fronts: R(t) and L(t) against the theory from size = χ\n(means over the seeds, ±1 s.e.)")
    b.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "continuum.png"), dpi=100)
    plt.close(fig)
    if not rows:
        return None
    eq = [x for x in rows if x["part"] == "Eq. (12)"]
    says = sorted({"Theta2 = %g, lambda = %g chi: %s" % (x["Theta2"], x["lambda[chi]"], x["says"]) for x in eq})
    fr = [x for x in rows if x["part"] != "Eq. (12)"]
    frs = sorted({"%s at Theta2 = %g: deviation ~ (a/chi)^%s +- %s, extrapolated to a/chi = 0: %s +- %s chi (%s)"
                  % (x["part"], x["Theta2"], fmt(x["power_of_a/chi"], 2), fmt(x["power_se"], 2),
                     fmt(x["deviation_at_a/chi=0"]), fmt(x["deviation_at_a/chi=0_se"], 2),
                     "converges elsewhere" if x["verdict"] == "disagrees" else "converges" if x["verdict"] == "agrees"
                     else "cannot tell") for x in fr})
    verdict = overall(verdicts) + ": Eq. (12)'s rate, the seeded modes' ratio to it extrapolated linearly in a/chi " \
              "to 0 (a 95 %% interval holding 1 and narrower than 0.5 converges, one excluding 1 converges " \
              "elsewhere): %s. The fronts (largest deviation from the theory started at size = chi, in chi): %s " \
              "(the largest deviation extrapolated linearly in a/chi to 0: converges when its 95 %% interval holds 0 and " \
              "the smallest a/chi keeps its first-order bound, converges elsewhere when it excludes 0)" % ("; ".join(says) or "not run", "; ".join(frs) or "not run")
    return rows, verdict


FIGURES = [
    ("fig1a", "Fig. 1a: the phase diagram Theta1 x Theta2", fig1a, ["fig1a.png"], ["fig1a.mp4"],
     "Colonies grow from one cell; once R exceeds chi the front advances at u0 I1(R/chi)/I0(R/chi), tending to "
     "u0 = 2 chi/t*, whatever Theta2 (main text Eq. 10), down to Theta2 = 1 (at 0.1 the theory slightly "
     "overestimates the speed)."),
    ("fig1bc", "Fig. 1b-c: front position and speed against the theory", fig1bc, ["fig1bc.png"], [],
     "The front follows dR/dt = u0 I1(R/chi)/I0(R/chi): exponential growth while R < chi, then a constant speed u0."),
    ("fig1dg", "Fig. 1d-g: rings, and the profiles against the theory", fig1dg, ["fig1dg.png"], [],
     "Rings of cell size are spaced by u0 t_c (the paper prints chi (1 - 1/sqrt 2); SPEC corrects it to 2 chi "
     "(1 - 1/sqrt 2)); the overlap and velocity profiles collapse onto "
     "the continuum (Bessel) profiles at R = chi and 8 chi, down to Theta2 = 1."),
    ("fig2", "Fig. 2: free colonies into a passive annulus", fig2,
     ["fig2.png", "fig2_theta2_0.1.png", "fig2_theta2_10.png"],
     ["fig2_theta2_0.1_chi10_beta0.75.mp4", "fig2_theta2_10_chi10_beta0.75.mp4"],
     "A colony pushing a passive medium fingers when the medium is viscous enough: the larger beta, the stronger "
     "the fingering."),
    ("fig3", "Fig. 3: the channel, profiles and L(t) against the theory", fig3, ["fig3a.png", "fig3bc.png"],
     ["fig3a.mp4"],
     "In a channel the profiles collapse onto the cosh solution at L = chi and 8 chi, and L(t) follows the closed "
     "form chi asinh(exp(u0 t/chi) sinh(L0/chi)) without adjustable parameters, down to Theta2 = 1 (at 0.1 the "
     "theory slightly overestimates the front speed)."),
    ("fig4a", "Fig. 4a: the dispersion relation, Eq. (12), measured", fig4a, ["fig4a.png"], [],
     "Eq. (12) has a band of unstable wavelengths with a maximum sigma_max at a wavelength set by chi; which of them "
     "the discrete model can show is bounded by a and the channel's width w."),
    ("fig4b", "Fig. 4b: a channel pushing a passive slab, three beta", fig4b, ["fig4b.png"], ["fig4b_beta0.75.mp4"],
     "Eq. (12) gives three regimes: a stable front at small beta, one system-size finger, and fingers at a selected "
     "wavelength at larger beta."),
    ("fig4c", "Fig. 4c: the intensive growth rate g(t), narrow against wide", fig4c, ["fig4c.png"], [],
     "A narrow channel (w = 12 a) keeps a constant g; a wide one (~150 a) fingers, and Delta g = g_wide - g_narrow "
     "grows as exp(2 sigma_max t), with chi sigma_max about constant over chi = 10-20 a."),
    ("fig4d", "Fig. 4d: narrow against wide channel, clone colours", fig4d, ["fig4d.png"],
     ["fig4d_w12.mp4", "fig4d_w150.mp4"],
     "A channel narrower than the unstable band keeps a flat front, and a few clones take it over; a wide one fingers."),
    ("continuum", "The continuum limit: Eq. (12) and the fronts as a/chi -> 0", continuum, ["continuum.png"], [],
     "The continuum theory is the limit a/chi -> 0 of the discrete model: the seeded modes grow at Eq. (12)'s rate and "
     "R(t), L(t) follow the theory, with deviations of first order in a/chi (not a claim of the paper's figures, "
     "which compare at a/chi = 0.01-0.2; measured by scripts/continuum.sh)."),
    ("fig5", "Fig. 5 (bottom): the fields across the interface, mechanical and nutrient", fig5, ["fig5.png"], [],
     "The mechanical pressure p plays the role of the nutrient deficit: both models share one field q_eta, but the "
     "nutrient model's effective pressure vanishes at the interface while p does not."),
]
