#!/usr/bin/python3
"""Speed against error from `colony bench accuracy --csv FILE`: one row of panels per case (stiff, mild),
columns for the front error and the overlap-profile error; wall time per run against error, log-log, each
point labelled with its step, the seed-scatter noise floor as a grey band.

    /usr/bin/python3 scripts/plot_accuracy.py accuracy.csv [more.csv ...] accuracy.png

Several CSVs (e.g. one per case) are read as one table.
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) < 3 or sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help") else 2
    rows = []
    for path in sys.argv[1:-1]:
        with open(path) as f:
            rows += list(csv.DictReader(line for line in f if not line.startswith("#")))
    if not rows:
        print(f"plot_accuracy.py: no rows in {', '.join(sys.argv[1:-1])}", file=sys.stderr)
        return 1
    cases = [c for c in ("stiff", "mild") if any(r["case"] == c for r in rows)]
    fig, axes = plt.subplots(len(cases), 2, figsize=(11, 4.2 * len(cases)), squeeze=False)
    colors = {"rkc": "tab:blue", "rkc1": "tab:green", "euler": "tab:red"}
    for ci, case in enumerate(cases):
        rs = [r for r in rows if r["case"] == case]
        th = f"Theta1 = {rs[0]['theta1']}, Theta2 = {rs[0]['theta2']}"
        for col, (key, noise, label) in enumerate((("err_front_chi", "noise_front_chi", "front error rms <R>(t)/chi"),
                                                   ("err_overlap_dc", "noise_overlap_dc", "overlap error rms <d>(r)/d_c"))):
            ax = axes[ci][col]
            floor = max(float(r[noise]) for r in rs if r["is_reference"] == "1")
            ax.axvspan(1e-9, floor, color="0.88", zorder=0, label=f"seed-scatter floor ({floor:.2g})")
            for integ in ("rkc", "rkc1", "euler"):
                pts = [r for r in rs if r["integrator"] == integ and r["is_reference"] != "1"]
                bad = [r for r in pts if r.get("stable", "1") == "0" or not math.isfinite(float(r[key]))]
                pts = [r for r in pts if r not in bad]
                if bad:
                    ax.text(0.02, 0.02 + 0.06 * ("rkc", "rkc1", "euler").index(integ), f"{integ} unstable at dt = " +
                            ", ".join(f"{float(r['dt_mean']):.2g}" for r in bad), transform=ax.transAxes,
                            fontsize=7, color=colors[integ])
                if not pts:
                    continue
                x = [max(float(r[key]), 1e-9) for r in pts]
                y = [float(r["wall_s_per_run"]) for r in pts]
                ax.plot(x, y, "s" if integ == "euler" else "o-", color=colors[integ], label=integ)
                for r, xi, yi in zip(pts, x, y):
                    tag = f"dt={float(r['dt_mean']):.2g}"
                    if integ == "euler":
                        tag += f" ({float(r['safety']):.1f} bound)"
                    ax.annotate(tag, (xi, yi), textcoords="offset points", xytext=(4, 4), fontsize=7)
            ref = [r for r in rs if r["is_reference"] == "1"][0]
            ax.axhline(float(ref["wall_s_per_run"]), color="tab:blue", ls=":", lw=1,
                       label=f"reference: rkc dt={float(ref['dt_mean']):.2g}")
            ax.set_xscale("log")
            ax.set_yscale("log")
            xs = [float(r[key]) for r in rs if r["is_reference"] != "1" and float(r[key]) > 0
                  and math.isfinite(float(r[key]))] + [floor]
            ax.set_xlim(min(xs) / 3, max(xs) * 3)
            ax.set_xlabel(label)
            ax.set_ylabel("wall time per run (s)")
            ax.set_title(f"{case}: {th}, to R = 4 chi", fontsize=10)
            ax.legend(fontsize=7, loc="center right")
            ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(sys.argv[-1], dpi=110)
    print(f"wrote {sys.argv[-1]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
