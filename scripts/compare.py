#!/usr/bin/python3
"""The paper's comparisons of the discrete model with the continuum theory, one command per figure.

    /usr/bin/python3 scripts/compare.py FIG [--out DIR] [--jobs J] [--no-run]
        FIG: fig1bc fig1g fig3b fig3c fig4ab fig4c fig4regimes dispersion infiltration fig4c_full fig4c_modes
             lineages all
        (all: the quick ones; dispersion, infiltration, fig4c_full, fig4c_modes and lineages run many scenes, J at a
        time, from minutes to an hour and more; fig4regimes runs three large ones in turn)

Each runs the scenes it needs (reduced sizes, listed below and in the plot titles), measures with
`colony analyze`, computes the prediction with `colony theory` (no fitted parameter anywhere) and writes
DIR/FIG.csv and DIR/FIG.png (default DIR out/compare). Needs build/colony and Debian's python3-matplotlib.

Reductions from the paper, in the quick ones (fig1bc, fig1g, fig3b, fig3c, fig4ab, fig4c), to keep each to
minutes: colonies grown to R (L) = 6 chi instead of 8 chi; Theta1 down to 3e-3 instead of 1e-4 (the hard
panel itself is scenes/fig1_free.ini, ~5 min on two cores); Fig. 4 at chi = 5 a, w = 60 a, Theta2 = 1. The
sweeps (dispersion, infiltration, fig4c_full, fig4c_modes) and fig4regimes run at the paper's chi = 10-20 a.
"""
import argparse
import csv
import io
import json
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
COLONY = os.environ.get("COLONY_BIN", os.path.join(ROOT, "build", "colony"))  # COLONY_BIN: another build


def slope(pts):
    """The least-squares slope of y on t over pts, a list of (t, y)."""
    mt = sum(t for t, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    return sum((t - mt) * (y - my) for t, y in pts) / sum((t - mt) ** 2 for t, _ in pts)


def mean_se(xs, single=float("nan")):
    """The mean of xs and its standard error (single where there is one value; nan, nan for none)."""
    n = len(xs)
    if not n:
        return float("nan"), float("nan")
    mu = sum(xs) / n
    return mu, (math.sqrt(sum((x - mu) ** 2 for x in xs) / (n - 1) / n) if n > 1 else single)


def colony(*args, json_out=False):
    r = subprocess.run([COLONY, *args], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("colony %s failed: %s" % (" ".join(args), r.stderr.strip()))
    if json_out:
        return json.loads(r.stdout)
    # the columns by name without their unit ("t[t*]" as "t"), where that name is the header's only one
    rows = list(csv.DictReader(io.StringIO(r.stdout)))
    if not rows:
        return rows
    bare = [k.split("[")[0] for k in rows[0]]
    keys = [b if bare.count(b) == 1 else k for k, b in zip(rows[0], bare)]
    return [dict(zip(keys, row.values())) for row in rows]


def run_args(path, scene, sets, *extra):
    """colony run's arguments for scene (in scenes/) with the overrides sets, into path"""
    args = ["run", os.path.join(ROOT, "scenes", scene), "-q", *extra, "-o", path]
    for s in sets:
        args += ["--set", s]
    return args


def run(out, name, scene, *sets):
    path = os.path.join(out, "runs", name + ".h5")
    if not os.path.exists(path):
        colony(*run_args(path, scene, sets))
    return path


def col(rows, k):
    return [float(r[k]) for r in rows]


FREE_SETS = [(1e-1, 1), (1e-2, 1), (3e-3, 1), (1e-2, 0.1), (1e-2, 10)]


def fig1bc(out):
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5))
    rows = []
    for t1, t2 in FREE_SETS:
        h5 = run(out, "free_%g_%g" % (t1, t2), "ci_free.ini", "model.theta1=%g" % t1, "model.theta2=%g" % t2,
                 "run.stop_R_chi=6", "output.series_dt=0.02", "output.frame_dt=0", "output.profiles=none")
        m = colony("analyze", h5, "front")
        t, R, v = col(m, "t"), col(m, "size"), col(m, "speed")
        lab = "Θ1=%g, Θ2=%g" % (t1, t2)
        a.plot(t, R, ".", ms=2, label=lab)
        b.plot(t, v, ".", ms=2, label=lab)
        th = colony("theory", "front", "--from", h5, "--points", "300")  # matched at the run's first R >= chi, on its clock
        a.plot(col(th, "t"), col(th, "size"), "k-", lw=0.8)
        b.plot(col(th, "t"), col(th, "speed"), "k-", lw=0.8)
        rows += [dict(theta1=t1, theta2=t2, t=x, R=y, speed=z) for x, y, z in zip(t, R, v)]
    a.set(xlabel="t / t*", ylabel="R / χ", yscale="log", title="Fig. 1b: R(t), theory (black) matched at R = χ")
    b.set(xlabel="t / t*", ylabel="(dR/dt) / u0", ylim=(0, 1.3), title="Fig. 1c: front speed")
    b.axhline(1, ls="--", c="gray")
    a.legend(fontsize=7)
    return fig, rows


def profiles(out, geometry):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    rows = []
    sets = [(1e-2, 1), (3e-3, 1), (1e-2, 10)]
    for t1, t2 in sets:
        if geometry == "free":
            h5 = run(out, "prof_free_%g_%g" % (t1, t2), "ci_free.ini", "model.theta1=%g" % t1, "model.theta2=%g" % t2,
                     "run.stop_R_chi=6", "output.frame_dt=0.05", "output.profiles=all", "output.series_dt=0.05")
        else:
            h5 = run(out, "prof_ch_%g_%g" % (t1, t2), "ci_channel.ini", "model.theta1=%g" % t1, "model.theta2=%g" % t2,
                     "geometry.width=40", "run.stop_L_chi=6", "output.frame_dt=0.05", "output.profiles=all")
        for size in (1, 6):
            m = colony("analyze", h5, "profiles", "--at", str(size))
            r, d, u = col(m, "r"), col(m, "d"), col(m, "u")
            lab = "Θ1=%g, Θ2=%g, %s=%gχ" % (t1, t2, "R" if geometry == "free" else "L", size)
            axes[0].plot(r, d, "o", ms=3, label=lab)
            axes[1].plot(r, u, "o", ms=3, label=lab)
            th = colony("theory", "profiles", "--R", str(size), "--points", "200", *(["--channel"] if geometry != "free" else []))
            axes[0].plot(col(th, "r"), col(th, "d"), "k-", lw=0.8)
            axes[1].plot(col(th, "r"), col(th, "u"), "k-", lw=0.8)
            rows += [dict(theta1=t1, theta2=t2, size=size, r=x, d=y, u=z) for x, y, z in zip(r, d, u)]
    x = "r / χ" if geometry == "free" else "y / χ"
    name = "Fig. 1g" if geometry == "free" else "Fig. 3b"
    axes[0].set(xlabel=x, ylabel="d / d_c", title="%s: overlap, theory in black" % name)
    axes[1].set(xlabel=x, ylabel="u / u0", title="%s: velocity" % name)
    axes[0].legend(fontsize=6)
    return fig, rows


def fig3c(out):
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5))
    rows = []
    for t1, t2 in [(1e-1, 1), (1e-2, 1), (3e-3, 1), (1e-2, 0.1), (1e-2, 10)]:
        h5 = run(out, "ch_%g_%g" % (t1, t2), "ci_channel.ini", "model.theta1=%g" % t1, "model.theta2=%g" % t2,
                 "geometry.width=40", "run.stop_L_chi=6", "output.series_dt=0.02", "output.frame_dt=0")
        m = colony("analyze", h5, "front")
        t, L, v = col(m, "t"), col(m, "size"), col(m, "speed")
        # the closed form collapses onto asinh(exp(z)) with z = u0 t / chi + ln sinh(L0 / chi)
        z = [2 * x + math.log(math.sinh(L[0])) for x in t]
        lab = "Θ1=%g, Θ2=%g" % (t1, t2)
        a.plot(z, L, ".", ms=2, label=lab)
        b.plot(z, v, ".", ms=2, label=lab)
        rows += [dict(theta1=t1, theta2=t2, t=x, z=zz, L=y, speed=s) for x, zz, y, s in zip(t, z, L, v)]
    zz = [i * 0.05 - 6 for i in range(300)]
    a.plot(zz, [math.asinh(math.exp(q)) for q in zz], "k-", lw=1)
    b.plot(zz, [math.tanh(math.asinh(math.exp(q))) for q in zz], "k-", lw=1)
    a.set(xlabel="u0 t / χ + ln sinh(L0 / χ)", ylabel="L / χ", title="Fig. 3c: channel L(t), closed form in black")
    b.set(xlabel="u0 t / χ + ln sinh(L0 / χ)", ylabel="(dL/dt) / u0", ylim=(0, 1.3))
    a.legend(fontsize=7)
    return fig, rows


def fig4ab(out):
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5))
    rows = []
    chi, w = 5.0, 60.0
    for beta in (0.02, 0.1, 0.75):
        th = colony("theory", "dispersion", "--theta1", str(1 / (4 * chi * chi)), "--beta", str(beta), "--Lambda", "5",
                    "--lambda-min", "0.05", "--lambda-max", "50", "--points", "400")
        a.plot(col(th, "lambda"), col(th, "sigma"), label="β = %g" % beta)
        h5 = run(out, "fing_%g" % beta, "ci_channel.ini", "geometry.width=%g" % w, "model.theta1=%g" % (1 / (4 * chi * chi)),
                 "model.theta2=1", "medium.beta=%g" % beta, "medium.thickness=5", "run.t_end=8", "run.stop_L_chi=1000",
                 "output.frame_dt=1", "output.profiles=none")
        j = colony("analyze", h5, "fingers", "--json", json_out=True)
        m = colony("analyze", h5, "fingers")
        b.plot(col(m, "wavelength"), col(m, "amplitude"), ".-", label="β = %g: dominant %.3g a" % (beta, j["wavelength"]))
        rows.append(dict(beta=beta, dominant_wavelength=j["wavelength"], fingers=j["fingers"], roughness=j["roughness"]))
    a.axvspan(1 / chi, w / chi, color="0.9", label="accessible band a..w")
    a.axhline(0, c="gray", lw=0.5)
    a.set(xscale="log", xlabel="λ / χ", ylabel="σ / (ν/a)", ylim=(-1, 0.3), title="Fig. 4a: Eq. (12), χ = 5 a, w = 60 a, Λ = 5")
    b.set(xscale="log", xlabel="λ / a", ylabel="front mode amplitude / a", title="Fig. 4b: measured front modes at t = 8")
    a.legend(fontsize=7)
    b.legend(fontsize=7)
    return fig, rows


def fig4c(out):
    """Delta g = g(wide) - g(narrow) against exp(2 sigma_max t), beta = 0.75, Lambda = 5, chi = 10 a (as the paper's
    smallest chi), w = 12 a and 150 a, Theta2 = 1 (paper 10)."""
    chi, beta, wide = 10.0, 0.75, 150
    t1 = 1 / (4 * chi * chi)
    g = {}
    # the narrow channel holds a dozen cells across, whose divisions stay in step: its g oscillates with the
    # cycle. Averaging it over 8 seeds dephases the cycles (the wide channel averages over its width itself).
    seeds = {12: range(1, 9), wide: range(1, 2)}
    for w in (12, wide):
        acc = None
        for seed in seeds[w]:
            h5 = run(out, "growth_%g_%d_s%d" % (chi, w, seed), "ci_channel.ini", "geometry.width=%d" % w, "model.theta1=%g" % t1,
                     "model.theta2=1", "medium.beta=%g" % beta, "medium.thickness=5", "run.t_end=15", "run.stop_L_chi=1000",
                     "run.seed=%d" % seed, "output.series_dt=0.02", "output.frame_dt=0", "output.profiles=none")
            m = colony("analyze", h5, "growth", "--window", "0.3")
            tt, gg = col(m, "t"), col(m, "g")
            if acc is None:
                acc = (tt, [0.0] * len(gg), 0)
            n = min(len(acc[0]), len(gg))
            acc = (acc[0][:n], [acc[1][i] + gg[i] for i in range(n)], acc[2] + 1)
        g[w] = (acc[0], [x / acc[2] for x in acc[1]])
    th = subprocess.run([COLONY, "theory", "dispersion", "--theta1", str(t1), "--beta", str(beta), "--Lambda", "5",
                         "--lambda-min", str(1 / chi), "--lambda-max", str(wide / chi), "--points", "2"],
                        capture_output=True, text=True).stderr
    smax = float(th.split("sigma_max = ")[1].split()[0])
    tn, gn = g[12]
    tw, gw = g[wide]
    rows, ts, dg = [], [], []
    for t, x in zip(tw, gw):
        # narrow channel's g at the same time (linear interpolation)
        k = next((i for i in range(1, len(tn)) if tn[i] >= t), None)
        if k is None or math.isnan(x):
            continue
        y = gn[k - 1] + (gn[k] - gn[k - 1]) * (t - tn[k - 1]) / (tn[k] - tn[k - 1])
        rows.append(dict(t=t, g_wide=x, g_narrow=y, delta_g=x - y, predicted_rate=2 * smax))
        ts.append(t), dg.append(x - y)
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5))
    a.plot(tn, gn, label="w = 12 a (stable), 8 seeds")
    a.plot(tw, gw, label="w = %d a" % wide)
    a.set(xlabel="t / t*", ylabel="g / (ν/a)", title="Fig. 4c: intensive growth rate, β = 0.75, χ = %g a, Λ = 5" % chi)
    a.legend()
    pos = [(t, d) for t, d in zip(ts, dg) if d > 0]
    b.semilogy([p[0] for p in pos], [p[1] for p in pos], ".", ms=2, label="Δg measured")
    if pos:
        t0, d0 = pos[len(pos) // 2]
        b.semilogy(ts, [d0 * math.exp(2 * smax * (t - t0)) for t in ts], "k--", label="∝ exp(2 σ_max t), 2σ_max = %.3f" % (2 * smax))
    b.set(xlabel="t / t*", ylabel="Δg", title="Δg against the predicted growth (slope only)")
    b.legend(fontsize=8)
    return fig, rows


def fig4regimes(out):
    """The three regimes of Fig. 4a/b in runs at the paper's chi = 10 a, w = 250 a, Lambda = 5 (Theta2 = 1, not 10):
    the selected front mode over time for beta = 0.02, 0.1, 0.75. beta = 0.75 and 0.1 reach t = 15 in minutes;
    beta = 0.02 to t = 6 takes longer (its particles' 50x mobility: ~6x the stages per step)."""
    fig, a = plt.subplots(1, 1, figsize=(6, 4.5))
    rows = []
    for beta, tend in ((0.02, 6), (0.1, 15), (0.75, 15)):
        h5 = run(out, "regime_%g" % beta, "fig4_channel_medium.ini", "model.theta2=1", "medium.beta=%g" % beta,
                 "run.t_end=%g" % tend, "output.frame_dt=1", "output.profiles=none", "output.fields=none")
        n = len(colony("analyze", h5, "front"))  # series rows: not needed, but checks the file
        ts, amps = [], []
        for k in range(1, 100):
            try:
                j = colony("analyze", h5, "fingers", "--frame", str(k), "--json", json_out=True)
            except SystemExit:
                break
            rows.append(dict(beta=beta, t=j["t"], fingers=j["fingers"], wavelength=j["wavelength"], amplitude=j["amplitude"],
                             roughness=j["roughness"]))
            ts.append(j["t"]), amps.append(j["roughness"])
        th = subprocess.run([COLONY, "theory", "dispersion", "--theta1", "0.0025", "--beta", str(beta), "--Lambda", "5",
                             "--points", "2"], capture_output=True, text=True).stderr.strip().splitlines()[-1]
        a.plot(ts, amps, "o-", label="β = %g (%s)" % (beta, th.split(": ")[-1]))
        del n
    a.set(xlabel="t / t*", ylabel="front roughness / a", title="Fig. 4a/b regimes: χ = 10 a, w = 250 a, Λ = 5, Θ2 = 1")
    a.legend(fontsize=7)
    return fig, rows


NO_RUN = False  # --no-run: the sweeps use the runs already made and leave out the missing ones


def runs_parallel(out, jobs, specs):
    """Run the missing ones of specs [(name, scene, sets...)] jobs at a time, one thread each (the output does not
    depend on the thread count); returns their paths in order."""
    import concurrent.futures as cf
    paths = [os.path.join(out, "runs", sp[0] + ".h5") for sp in specs]
    todo = [] if NO_RUN else [sp for sp, p in zip(specs, paths) if not os.path.exists(p)]
    def one(sp):
        p = os.path.join(out, "runs", sp[0] + ".h5")
        colony(*run_args(p + ".part", sp[1], sp[2:], "--threads", "1"))
        os.replace(p + ".part", p)  # only a finished run counts: an interrupted sweep resumes where it stopped
        return sp[0]
    def guarded(sp):
        try:
            return one(sp), None
        except SystemExit as x:  # a run that fails is reported, and the sweep goes on without it
            return sp[0], str(x)
    with cf.ThreadPoolExecutor(max_workers=jobs) as ex:
        for k, (name, err) in enumerate(ex.map(guarded, todo)):
            print("  [%d/%d] %s%s" % (k + 1, len(todo), name, ": FAILED: " + err if err else ""), flush=True)
    return [p if os.path.exists(p) else None for p in paths]


def theory_sigma(t1, beta, lam):
    """Eq. (12) at lambda' = lam, from `colony theory` (its first row is lambda_min itself)."""
    th = colony("theory", "dispersion", "--theta1", repr(t1), "--beta", repr(beta), "--Lambda", "5", "--lambda-min", repr(lam),
                "--lambda-max", repr(2 * lam), "--points", "2")
    return float(th[0]["sigma"])


def seeded_rate(h5, t_from, lam):
    """sigma of the seeded mode 1 of one run: the least-squares slope of ln P(t), P the mode's amplitude projected
    on its initial phase, over t >= t_from while P stays above 3 x the frame's median mode amplitude (the noise
    of the front's cells) and k P < 1 (linear: the seeded k A0 is 0.3). Returns (sigma, t, P, window)."""
    rows = colony("analyze", h5, "fingers", "--spectrum")
    frames = {}
    for r in rows:
        frames.setdefault(int(r["frame"]), []).append(r)
    k = 2 * math.pi / lam
    ts, ps, ok = [], [], []
    ph0 = None
    for f in sorted(frames):
        modes = frames[f]
        m1 = modes[0]
        A, ph = float(m1["amplitude"]), float(m1["phase"])
        if ph0 is None:
            ph0 = ph
        amps = sorted(float(r["amplitude"]) for r in modes[1:])
        noise = amps[len(amps) // 2] if amps else 0.0
        P = A * math.cos(ph - ph0)
        ts.append(float(m1["t"])), ps.append(P)
        ok.append(P > 3 * noise and k * P < 1)
    win = []
    for t, P, good in zip(ts, ps, ok):
        if t < t_from or (not good and not win):
            continue  # before the window: the transient, or a seeded mode still beyond the linear regime
        if not good:
            break
        win.append((t, math.log(P)))
    if len(win) < 4:
        return float("nan"), ts, ps, (t_from, t_from)
    return slope(win), ts, ps, (win[0][0], win[-1][0])


# The seeded-front ensemble: (Theta2, beta, chi) -> wavelengths lambda/chi, seeds, t_end; Lambda = 5 throughout.
DISPERSION = {
    (1, 0.75, 10): ([1.5, 2.0, 3.0, 4.5, 6.4, 10.0, 16.0], 4, 15),
    (1, 0.1, 10): ([4.0, 6.4, 10.0, 16.0, 25.0], 3, 12),
    (10, 0.75, 10): ([1.5, 2.0, 3.0, 4.5, 6.4, 10.0, 16.0], 4, 20),
    (10, 0.1, 10): ([4.0, 6.4, 10.0, 16.0, 25.0], 3, 15),
    (1, 0.75, 15): ([6.4], 4, 15),
    (1, 0.75, 20): ([6.4], 4, 15),
}
DISP_FROM = 2.0  # t*: the block's loose lattice (area fraction 0.66) fills and the slab starts to move


def dispersion(out, jobs=2):
    """Eq. (12) measured point by point: channels one wavelength wide (w = lambda) whose 3 chi deep block carries a
    seeded cosine of amplitude 0.05 lambda (scenes/dispersion.ini), seeds for the error bars; beta = 0.75 and 0.1 at
    chi = 10 a, and beta = 0.75, lambda = 6.4 chi at chi = 15 and 20 a (Eq. 12: sigma independent of chi at fixed
    lambda/chi; the paper's Fig. 4c inset: chi sigma_max constant)."""
    specs, keys = [], []
    for (t2, beta, chi), (lams, nseed, tend) in DISPERSION.items():
        t1 = 1 / (4 * chi * chi)
        for lam in lams:
            w = round(lam * chi, 6)
            amp = max(1.0, 0.05 * w)
            for seed in range(1, nseed + 1):
                name = "disp_t%g_b%g_c%g_l%g_s%d" % (t2, beta, chi, lam, seed)
                specs.append((name, "dispersion.ini", "model.theta1=%r" % t1, "model.theta2=%g" % t2, "geometry.width=%r" % w,
                              "medium.beta=%g" % beta, "init.amplitude=%g" % amp, "run.t_end=%g" % tend, "run.seed=%d" % seed))
                keys.append((t2, beta, chi, lam, seed, w))
    paths = runs_parallel(out, jobs, specs)
    meas = {}
    traces = {}
    for (t2, beta, chi, lam, seed, w), h5 in zip(keys, paths):
        if h5 is None:
            meas.setdefault((t2, beta, chi, lam), [])
            continue
        sig, ts, ps, win = seeded_rate(h5, DISP_FROM, w)
        meas.setdefault((t2, beta, chi, lam), []).append(sig)
        if seed == 1:
            traces[(t2, beta, chi, lam)] = (ts, ps, win)
    rows = []
    for (t2, beta, chi, lam), sigs in meas.items():
        good = [x for x in sigs if not math.isnan(x)]
        n = len(good)
        mean, err = mean_se(good)
        th = theory_sigma(1 / (4 * chi * chi), beta, lam)
        rows.append(dict(theta2=t2, beta=beta, chi=chi, lambda_chi=lam, wavelength=lam * chi, seeds=len(sigs), fitted=n,
                         sigma_measured=mean, sigma_err=err, sigma_eq12=th, ratio=mean / th if th else float("nan")))
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.8))
    for a, t2 in zip(axes[:2], (1, 10)):
        for beta, c in ((0.75, "C0"), (0.1, "C1")):
            th = colony("theory", "dispersion", "--theta1", "0.0025", "--beta", str(beta), "--Lambda", "5", "--lambda-min", "0.5",
                        "--lambda-max", "30", "--points", "300")
            a.plot(col(th, "lambda"), col(th, "sigma"), c=c, label="Eq. (12), β = %g" % beta)
            for chi, mk in ((10, "o"), (15, "s"), (20, "^")):
                rr = [r for r in rows if r["theta2"] == t2 and r["beta"] == beta and r["chi"] == chi]
                if rr:
                    a.errorbar([r["lambda_chi"] for r in rr], [r["sigma_measured"] for r in rr], [r["sigma_err"] for r in rr],
                               fmt=mk, c=c, ms=4, capsize=2, label="measured, β = %g, χ = %g a" % (beta, chi))
        a.axhline(0, c="gray", lw=0.5)
        a.set(xscale="log", xlabel="λ / χ", ylabel="σ / (ν/a)", ylim=(-1.0, 0.3),
              title="Eq. (12) measured, Θ2 = %g: seeded fronts, Λ = 5 (±1 s.e.)" % t2)
        a.legend(fontsize=6)
    b = axes[2]
    for (t2, beta, chi, lam), (ts, ps, win) in sorted(traces.items()):
        if chi != 10 or beta != 0.75:
            continue
        ln = b.semilogy(ts, [max(p, 1e-3) for p in ps], lw=0.8, ls="-" if t2 == 1 else "--", label="Θ2 = %g, λ = %g χ" % (t2, lam))
        b.axvspan(win[0], win[1], color=ln[0].get_color(), alpha=0.04)
    b.set(xlabel="t / t*", ylabel="seeded mode's amplitude P / a", ylim=(0.05, 30),
          title="β = 0.75, seed 1: P(t), fitted windows shaded")
    b.legend(fontsize=5, ncol=2)
    return fig, rows


def infiltration(out, jobs=2):
    """The paper's Theta2 remark (passive particles infiltrate the colony for Theta2 > 1, not for Theta2 < 1),
    measured: a flat 3 chi deep block (scenes/dispersion.ini, amplitude 0) pushing the slab, chi = 10 a,
    w = 128 a, beta = 0.75, Lambda = 5, to t = 20, at Theta2 = 0.1, 1, 10, three seeds each; the infiltrated
    fraction (passive centres more than 1 a below the front of their column, `colony analyze RUN fingers`)
    frame by frame."""
    specs, keys = [], []
    for t2 in (0.1, 1, 10):
        for seed in (1, 2, 3):
            specs.append(("infil_t%g_s%d" % (t2, seed), "dispersion.ini", "model.theta2=%g" % t2, "geometry.width=128",
                          "init.amplitude=0", "run.t_end=20", "run.seed=%d" % seed, "output.frame_dt=1"))
            keys.append((t2, seed))
    paths = runs_parallel(out, jobs, specs)
    series = {}
    for (t2, seed), h5 in zip(keys, paths):
        if h5 is None:
            continue
        for k in range(0, 21):  # by frame: Euler's dt = auto puts a frame at t = 20.001 rather than 20
            j = colony("analyze", h5, "fingers", "--frame", str(k), "--json", json_out=True)
            series.setdefault(t2, {}).setdefault(k, []).append((j["t"], j["infiltrated_fraction"]))
    rows = []
    fig, a = plt.subplots(1, 1, figsize=(6, 4.5))
    for t2, byk in sorted(series.items()):
        ks = sorted(byk)
        ts = [sum(x[0] for x in byk[k]) / len(byk[k]) for k in ks]
        fr = [[x[1] for x in byk[k]] for k in ks]
        m, se = zip(*(mean_se(v, single=0) for v in fr))
        a.errorbar(ts, m, se, fmt="o-", ms=3, capsize=2, label="Θ2 = %g (%d seeds)" % (t2, len(fr[-1])))
        rows.append(dict(theta2=t2, t=ts[-1], seeds=len(fr[-1]), infiltrated_fraction=m[-1], err=se[-1]))
    a.set(xlabel="t / t*", ylabel="passive particles infiltrated (fraction)",
          title="Θ2 remark: χ = 10 a, w = 128 a, β = 0.75, Λ = 5 (±1 s.e.)")
    a.legend()
    return fig, rows


def lineages(out, jobs=2):
    """Gene surfing at a flat front: the number of clones at the front N against the distance travelled h = L - L0,
    4 seeds of scenes/lineages_channel.ini (w = 256 a, 181 founders, chi = 5 a, Theta2 = 1, to L = 100 chi), run by
    `colony sweep scenes/lineages.sweep` (resumable). The exponent of N ~ h^(-zeta) is fitted per seed by least
    squares in log-log over windows of h, and set against the two known results for sector boundaries at a flat
    front: random walks (zeta = 1/2, a smooth Edwards-Wilkinson-like front) and KPZ superdiffusion (zeta = 2/3,
    boundaries wandering as h^(2/3)). A free colony from 37 founders (scenes/lineages_free.ini) beside it."""
    sweep_dir = os.path.join(out, "lineages")
    if not NO_RUN:
        r = subprocess.run([COLONY, "sweep", os.path.join(ROOT, "scenes", "lineages.sweep"), "-o", sweep_dir,
                            "--jobs", str(jobs), "--threads", "1"], text=True)
        if r.returncode != 0:
            sys.exit("colony sweep scenes/lineages.sweep failed (exit %d)" % r.returncode)
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.8))
    rows, curves = [], {}
    for seed in (1, 2, 3, 4):
        h5 = os.path.join(sweep_dir, "runs", "seed=%d.h5" % seed)
        if not os.path.exists(h5):
            continue
        c = colony("analyze", h5, "clones")
        L, N, S = col(c, "size"), col(c, "front_clones"), col(c, "sectors")
        curves[seed] = [(l - L[0], n, s) for l, n, s in zip(L, N, S)][1:]
        a.loglog([x[0] for x in curves[seed]], [x[1] for x in curves[seed]], ".", ms=3, label="seed %d" % seed)
        rows += [dict(geometry="channel", seed=seed, h_chi=x[0], front_clones=x[1], sectors=x[2]) for x in curves[seed]]
    fits = []
    for lo, hi in ((2, 20), (5, 50), (10, 100)):
        ks = []
        for seed, cv in curves.items():
            pts = [(math.log(h), math.log(n)) for h, n, _ in cv if lo <= h <= hi]
            ks.append(-slope(pts))
        m, se = mean_se(ks)
        fits.append((lo, hi, m, se, len(ks)))
        print("lineages: zeta over h = %g..%g chi: %.3f +- %.3f (%d seeds; random walks 1/2, KPZ 2/3)" % (lo, hi, m, se, len(ks)))
    # reference slopes through the seeds' mean at h = 10 chi
    if curves:
        n10 = sum(min(cv, key=lambda x: abs(x[0] - 10))[1] for cv in curves.values()) / len(curves)
        hh = [2, 100]
        for z, ls, name in ((0.5, "--", "h^(-1/2): random walks"), (2 / 3, ":", "h^(-2/3): KPZ")):
            a.loglog(hh, [n10 * (h / 10) ** -z for h in hh], "k" + ls, lw=1, label=name)
    lo, hi, m, se, ns = fits[-1]
    a.set(xlabel="h = L - L0 (χ)", ylabel="clones at the front",
          title="Flat front, w = 256 a, χ = 5 a: ζ = %.2f ± %.2f over h = %g..%g χ (%d seeds)" % (m, se, lo, hi, ns))
    a.legend(fontsize=7)
    h5 = run(out, "lineages_free", "lineages_free.ini")
    c = colony("analyze", h5, "clones")
    b.plot(col(c, "size"), col(c, "front_clones"), "o-", ms=3, label="clones at the front")
    b.plot(col(c, "size"), col(c, "sectors"), ".-", ms=3, label="sectors")
    b.set(xlabel="R / χ", ylabel="count", title="Free colony from 37 founders (χ = 5 a)", ylim=(0, None))
    b.legend(fontsize=7)
    rows += [dict(geometry="free", seed=1, h_chi=float(r["size"]), front_clones=float(r["front_clones"]),
                  sectors=float(r["sectors"])) for r in c]
    rows += [dict(geometry="fit zeta %g..%g chi" % (lo, hi), seed=ns, h_chi=m, front_clones=se, sectors=float("nan"))
             for lo, hi, m, se, ns in fits]
    return fig, rows


def fig4c_specs():
    """The runs of fig4c_full (and fig4c_modes): [(name, scene, sets...)] and their (chi, w, seed)."""
    seeds = {12: 6, 150: 4}
    # to t = 50: to t = 25 no Delta g rose above the seeds' scatter; the slab (Lambda = 5) breaks through at t ~ 45
    tend = 50
    specs, keys = [], []
    for chi in (10, 15, 20):
        for w in (12, 150):
            for seed in range(1, seeds[w] + 1):
                specs.append(("g4c_c%g_w%d_s%d" % (chi, w, seed), "fig4c_stable.ini", "model.theta1=%r" % (1 / (4 * chi * chi)),
                              "geometry.width=%d" % w, "run.t_end=%g" % tend, "run.seed=%d" % seed,
                              # the wide runs keep a frame per t*: their fronts' mode spectra (colony analyze fingers --spectrum)
                              "output.frame_dt=%g" % (1 if w == 150 else 0),
                              "output.fields=none", "output.profiles=none", "output.series_dt=0.05"))
                keys.append((chi, w, seed))
    return specs, keys


def fig4c_modes(out, jobs=2):
    """The wide (w = 150 a) runs of fig4c_full, mode by mode: the growth rate of each Fourier mode of the front
    (lambda = 150 a / m) from its unseeded noise, the least-squares slope of ln A(t) per seed over t = 10..35 (after
    the row's start-up, before the slab breaks through at t ~ 45; frames where k A > 1 are left out as
    non-linear), mean +- standard error over the seeds, against Eq. (12) at the same lambda/chi."""
    specs, keys = fig4c_specs()
    paths = runs_parallel(out, jobs, specs)
    rows = []
    fig, ax = plt.subplots(1, 3, figsize=(13, 4.2), sharey=True)
    for a, chi in zip(ax, (10, 15, 20)):
        per_mode = {}
        for (c, w, seed), h5 in zip(keys, paths):
            if c != chi or w != 150 or h5 is None:
                continue
            amp = {}
            for r in colony("analyze", h5, "fingers", "--spectrum"):
                amp.setdefault(int(r["mode"]), []).append((float(r["t"]), float(r["amplitude"])))
            for m in range(1, 9):
                k = 2 * math.pi * m / 150
                pts = [(t, math.log(A)) for t, A in amp.get(m, []) if 10 <= t <= 35 + 1e-6 and A > 0 and k * A < 1]
                if len(pts) < 8:
                    continue
                per_mode.setdefault(m, []).append(slope(pts))
        lam_chi, meas, err, theo = [], [], [], []
        for m in sorted(per_mode):
            r = per_mode[m]
            mu, se = mean_se(r)
            sig = theory_sigma(1 / (4 * chi * chi), 0.75, 150 / m / chi)
            lam_chi.append(150 / m / chi), meas.append(mu), err.append(se), theo.append(sig)
            rows.append(dict(chi=chi, mode=m, wavelength_a=150 / m, wavelength_chi=150 / m / chi, seeds=len(r),
                             sigma_measured=mu, sigma_err=se, sigma_eq12=sig, ratio=mu / sig if sig else float("nan")))
        th = colony("theory", "dispersion", "--theta1", repr(1 / (4 * chi * chi)), "--beta", "0.75", "--Lambda", "5",
                    "--lambda-min", "1", "--lambda-max", "20", "--points", "200")
        a.plot([float(x["lambda"]) for x in th], [float(x["sigma"]) for x in th], "k-", lw=1, label="Eq. (12)")
        a.errorbar(lam_chi, meas, yerr=err, fmt="o", ms=4, capsize=2, label="front modes, w = 150 a (seeds)")
        a.axhline(0, c="0.7", lw=0.5)
        a.set(xscale="log", xlabel="λ / χ", title="χ = %g a" % chi)
        a.legend(fontsize=7)
    ax[0].set(ylabel="σ (ν/a)")
    fig.suptitle("Growth rates of the w = 150 a fronts' Fourier modes (t = 10..35, seeds' mean and standard error), "
                 "β = 0.75, Λ = 5, Θ2 = 10, against Eq. (12)", fontsize=9)
    return fig, rows


def delta_g_fit(narrow, wide):
    """Fig. 4c's exponent: narrow and wide are lists of (t, g) per seed (colony analyze growth), on one clock.
    Returns the seed means g_narrow, g_wide on the common samples t, and per wide seed that rose its fitted rate of
    Delta g_s = g_s - (narrow mean), its window and its points (t, ln Delta g).

    Measured: the seed-mean Delta g is one seed's event (at chi = 10 a one finger of four broke through the slab at
    t ~ 45, g 0.4 -> 2.2, while the other three rose by 0.02-0.15), so each seed is fitted on its own, and the rate
    is the mean +- standard error over the seeds that rose. A seed's window: its sustained rise up to where it first
    reaches half its maximum (past that the finger saturates and ln Delta g bends: a logistic's local rate is
    r (1 - Delta g / max), r / 2 at half the maximum), back to where it last was within 2 x the noise of one seed's
    difference (the narrow seeds' standard deviation x sqrt(1 + 1/k)), at least 1 t* long. With one narrow seed
    there is no noise estimate, and no seed is fitted."""
    n = min(len(x[0]) for x in narrow + wide)
    ts = narrow[0][0][:n]
    mean = lambda runs: [sum(r[1][i] for r in runs) / len(runs) for i in range(n)]
    gn, gw = mean(narrow), mean(wide)
    k_n = len(narrow)
    sd_n = [math.sqrt(sum((r[1][i] - gn[i]) ** 2 for r in narrow) / (k_n - 1)) if k_n > 1 else 0 for i in range(n)]
    noise = [x * math.sqrt(1 + 1 / k_n) for x in sd_n]
    rates, windows, points = [], [], []
    late = [i for i in range(n) if ts[i] > 1]
    for run in wide:
        d = [run[1][i] - gn[i] for i in range(n)]
        if not late or k_n < 2:
            continue  # no late samples, or one narrow seed: no noise to rise out of
        top = max(d[i] for i in late)
        if top <= 0:
            continue  # below the narrow mean throughout
        i1 = next(i for i in late if d[i] >= 0.5 * top)
        if not (top > 0 and d[i1] > 2 * noise[i1]):
            continue  # no rise out of the noise
        i0 = i1
        while i0 - 1 >= 0 and ts[i0 - 1] > 1 and d[i0 - 1] > 2 * noise[i0 - 1]:
            i0 -= 1
        if ts[i1] - ts[i0] < 1:
            continue
        pts = [(ts[i], math.log(d[i])) for i in range(i0, i1 + 1)]
        rates.append(slope(pts))
        windows.append((ts[i0], ts[i1]))
        points.append(pts)
    return dict(t=ts, g_narrow=gn, g_wide=gw, rates=rates, windows=windows, points=points)


def fig4c_full(out, jobs=2):
    """Fig. 4c at the paper's parameters: g(t) = dA/dt / (w chi) of a narrow (w = 12 a, stable) and a wide
    (w = 150 a) channel from a row, beta = 0.75, Lambda = 5, Theta2 = 10, at chi = 10, 15, 20 a
    (scenes/fig4c_stable.ini), seeds averaged; Delta g = g_wide - g_narrow and its exponential growth rate,
    fitted seed by seed over its sustained rise out of the noise up to half its maximum, mean +- standard error over the
    seeds that rose, against 2 sigma_max (Eq. 12 over the band a..w) and, for the paper's
    inset, chi sigma_max."""
    specs, keys = fig4c_specs()
    paths = runs_parallel(out, jobs, specs)
    g = {}
    for (chi, w, seed), h5 in zip(keys, paths):
        if h5 is None:
            continue
        m = colony("analyze", h5, "growth", "--window", "0.5")
        g.setdefault((chi, w), []).append((col(m, "t"), col(m, "g")))
    rows = []
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.8))
    for chi, c in ((10, "C0"), (15, "C1"), (20, "C2")):
        if (chi, 12) not in g or (chi, 150) not in g:
            continue
        d = delta_g_fit(g[(chi, 12)], g[(chi, 150)])
        ts, gn, gw, rates, windows = d["t"], d["g_narrow"], d["g_wide"], d["rates"], d["windows"]
        a.plot(ts, gn, c=c, lw=0.8, ls="--", label="χ = %g a, w = 12 a" % chi)
        a.plot(ts, gw, c=c, lw=1, label="χ = %g a, w = 150 a" % chi)
        for rate, (t0, t1), pts in zip(rates, windows, d["points"]):
            b.semilogy([t for t, _ in pts], [math.exp(y) for _, y in pts], ".", c=c, ms=2,
                       label="χ = %g a, a seed: %.3f over t = %.1f..%.1f" % (chi, rate, t0, t1))
        fit = mean_se(rates)
        th = subprocess.run([COLONY, "theory", "dispersion", "--theta1", repr(1 / (4 * chi * chi)), "--beta", "0.75", "--Lambda",
                             "5", "--lambda-min", repr(1 / chi), "--lambda-max", repr(150 / chi), "--points", "2"],
                            capture_output=True, text=True).stderr
        smax = float(th.split("sigma_max = ")[1].split()[0])
        rows.append(dict(chi=chi, seeds_narrow=len(g[(chi, 12)]), seeds_wide=len(g[(chi, 150)]), seeds_fitted=len(rates),
                         windows=" ".join("%.1f-%.1f" % w_ for w_ in windows), fitted_rate=fit[0],
                         fitted_err=fit[1], two_sigma_max_eq12=2 * smax, chi_sigma_fit=chi * fit[0] / 2, chi_sigma_max=chi * smax))
    a.set(xlabel="t / t*", ylabel="g / (ν/a)", title="Fig. 4c: g(t), β = 0.75, Λ = 5, Θ2 = 10 (seed means)")
    a.legend(fontsize=6)
    b.set(xlabel="t / t*", ylabel="Δg (fitted window)", title="Δg ~ exp(rate t) against 2 σ_max of Eq. (12)")
    b.legend(fontsize=7)
    return fig, rows


FIGS = {"lineages": lineages, "fig4c_full": fig4c_full, "fig4c_modes": fig4c_modes, "infiltration": infiltration, "dispersion": dispersion, "fig4regimes": fig4regimes, "fig4c": fig4c, "fig1bc": fig1bc, "fig1g": lambda o: profiles(o, "free"), "fig3b": lambda o: profiles(o, "channel"),
        "fig3c": fig3c, "fig4ab": fig4ab}


def positive_int(text):
    """argparse type: an integer >= 1"""
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError("expected a positive integer, got %r" % text)
    if v < 1:
        raise argparse.ArgumentTypeError("expected a positive integer, got %r" % text)
    return v


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("fig", choices=list(FIGS) + ["all"])
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "compare"),
                    help="the folder for FIG.csv, FIG.png and runs/ (default out/compare)")
    ap.add_argument("--jobs", type=positive_int, default=2,
                    help="dispersion, infiltration, fig4c_full, fig4c_modes, lineages: runs at a time, one thread each (default 2)")
    ap.add_argument("--no-run", action="store_true",
                    help="dispersion, infiltration, fig4c_full, fig4c_modes: start no run; analyse the ones already in "
                         "DIR/runs and leave out the missing ones (the CSV says how many seeds each point has)")
    a = ap.parse_args()
    global NO_RUN
    NO_RUN = a.no_run
    os.makedirs(os.path.join(a.out, "runs"), exist_ok=True)
    sweeps = ("dispersion", "infiltration", "fig4c_full", "fig4c_modes", "lineages")  # run several scenes at a time
    for name in [f for f in FIGS if f not in ("fig4regimes",) + sweeps] if a.fig == "all" else [a.fig]:  # all: the quick ones
        fig, rows = FIGS[name](a.out, a.jobs) if name in sweeps else FIGS[name](a.out)
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, name + ".png"), dpi=110)
        with open(os.path.join(a.out, name + ".csv"), "w", newline="") as f:
            wr = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            wr.writeheader()
            wr.writerows(rows)
        print("wrote", os.path.join(a.out, name + ".png"), "and .csv")


if __name__ == "__main__":
    main()
