#!/usr/bin/python3
"""The report of scripts/paper.sh: OUT/index.html, a static page (no server, no network, no script, no external
font) with every figure, movie and table of OUT, the exact commands and wall times that made them (OUT/commands.tsv),
the paper's claim beside each result in one sentence and a verdict measured from the runs, and OUT/FIG.csv with
what each table holds.

    /usr/bin/python3 scripts/report.py OUT [--ci]

It runs (scripts/report_run.py), judges (scripts/report_judge.py) and draws (scripts/report_figures.py).

Each verdict comes from `colony analyze` against `colony theory`, with no fitted parameter; its tolerance is
stated beside it. A figure whose runs are not in OUT is listed as not run.
"""
import csv
import html
import json
import math
import os
import re
import shlex
import subprocess
import sys

from report_figures import FIGURES
from report_judge import *  # noqa: F401,F403
from report_run import *  # noqa: F401,F403


REDUCTIONS_CI = {
    "fig1a": "CI size: Theta1 in {3e-3, 1e-2, 1e-1} (paper down to 1e-4), Theta2 in {0.1, 1, 10}, R = 4 chi (paper 8), "
             "3 seeds each (the panel shows seed 1).",
    "fig1bc": "CI size: the nine runs of Fig. 1a, Theta1 down to 3e-3 (paper 1e-4), R = 4 chi (paper 8).",
    "fig1dg": "CI size: the nine runs of Fig. 1a, Theta1 down to 3e-3 (paper 1e-4), R = 4 chi (paper 8); Fig. 1e "
              "from the Theta1 = 3e-3, Theta2 = 10 run; Fig. 1f at t = 5 from ci_fig1f.sweep (the nine sets run to t = 5); the "
              "table over 3 seeds, the curves of seed 1.",
    "fig2": "CI size: chi = 2.5 and 5 a (paper up to ~20 a), beta = 0.1 and 0.75, Theta2 = 1 (paper 0.1 and 10), "
            "annulus to 6 chi, R = 4 chi.",
    "fig3": "CI size: Theta1 in {3e-3, 1e-2, 1e-1} (paper down to 1e-4), Theta2 in {0.1, 1, 10}, w = 40 a, "
            "L = 4 chi (paper 8), 3 seeds each (the curves show seed 1).",
    "fig4b": "CI size: chi = 5 a (paper 10 a), w = 60 a (paper 250 a), Theta2 = 1 (paper 10), t = 6 (paper 60).",
    "fig4a": "CI size: chi = 5 a (paper 10 a), Theta2 = 1 (paper 10), beta = 0.75 only, lambda = 3, 6.4, 10 chi, 3 "
             "seeds, t = 10 (paper 20); the band of the CI Fig. 4b (w = 60 a).",
    "fig4c": "CI size: chi = 10 a only (paper 10, 15, 20 a), w = 12 a and 60 a (paper 150 a), 3 seeds (paper 4), "
             "t = 12 (paper 50).",
    "fig4d": "CI size: beta = 0.75, w = 12 a and 60 a (paper 150 a), chi = 5 a (paper 15 a), t = 6.",
    "fig5": "None: the theory at kappa = 2 and 0.5, Lambda = 5, the interface at 4 chi.",
    "continuum": "CI size: chi = 2.5, 3.75, 5 a (paper 10, 20, 40 a), lambda = 4.5 and 10 chi, Theta2 = 1 (paper also "
                 "10), 2 seeds (paper 4), t = 8 (paper 15); fronts at Theta1 = 1e-1, 1e-2, 3e-3 (paper down to 1e-5), "
                 "2 seeds: so coarse a colony decides nothing of the continuum limit, the plot is drawn.",
}


CSS = """body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222;line-height:1.4}
h1{font-size:1.6em}h2{font-size:1.25em;margin-top:2.2em;border-bottom:1px solid #ccc}
figure{margin:1em 0}img,video{max-width:100%;border:1px solid #ddd}
table{border-collapse:collapse;font-size:.85em;margin:.8em 0}td,th{border:1px solid #ccc;padding:.2em .5em;text-align:right}
th{background:#f4f4f4}.claim{font-style:italic}.agrees{color:#1a7f37;font-weight:bold}
.disagrees{color:#b42318;font-weight:bold}.inconclusive{color:#9a6700;font-weight:bold}.theory{color:#1f4e9a;font-weight:bold}.notrun{color:#777}pre{background:#f6f6f6;padding:.6em;overflow-x:auto;font-size:.8em}
.small{font-size:.85em;color:#555}.wide{overflow-x:auto;max-width:100%}"""


def table_html(rows):
    keys = []
    for r in rows:
        keys += [k for k in r if k not in keys and not k.startswith("__")]
    h = ['<div class="wide"><table><tr>' + "".join("<th>%s</th>" % html.escape(k) for k in keys) + "</tr>"]
    for r in rows:
        cells = []
        for k in keys:
            v = r.get(k, "")
            cls = ' class="%s"' % v if v in ("agrees", "disagrees", "inconclusive") else ""
            cells.append("<td%s>%s</td>" % (cls, html.escape(fmt(v) if not isinstance(v, str) else v)))
        h.append("<tr>" + "".join(cells) + "</tr>")
    return "\n".join(h) + "</table></div>"  # a wide table scrolls sideways within the page


def main():
    if any(a in ("-h", "--help") for a in sys.argv[1:]):
        print(__doc__.strip())
        return
    args = [a for a in sys.argv[1:] if not a.startswith("-")]
    if len(args) != 1 or any(a != "--ci" for a in sys.argv[1:] if a.startswith("-")):
        print("usage: scripts/report.py OUT [--ci]", file=sys.stderr)
        sys.exit(2)
    out, ci = args[0], "--ci" in sys.argv
    if not os.path.isdir(out):
        print("report.py: %s: no such folder (the OUT of scripts/paper.sh)" % out, file=sys.stderr)
        sys.exit(2)
    steps = list(csv.DictReader(open(os.path.join(out, "commands.tsv")), delimiter="\t")) \
        if os.path.exists(os.path.join(out, "commands.tsv")) else []
    parts, summary = [], []
    for fid, title, measure, images, movies, claim in FIGURES:
        res = measure(out)
        mine = figure_steps(steps, fid)
        wall = sum(float(s["wall_s"]) for s in mine)
        p = ['<h2 id="%s">%s</h2>' % (fid, html.escape(title))]
        p.append('<p class="claim">The paper: %s</p>' % html.escape(claim))
        if ci:
            p.append('<p class="small">Reduction: %s</p>' % html.escape(REDUCTIONS_CI[fid]))
        if res is None:
            p.append('<p class="notrun">Not run: its runs are not in this folder.</p>')
            summary.append((fid, title, "not run", 0.0))
            parts.append("\n".join(p))
            continue
        rows, verdict = res
        word = verdict.split(":")[0]
        p.append('<p>Verdict: <span class="%s">%s</span>%s</p>' % (word, word, html.escape(verdict[len(word):])))
        for im in images:
            if os.path.exists(os.path.join(out, im)):
                p.append('<figure><img src="%s" alt="%s"><figcaption class="small">%s</figcaption></figure>' %
                         (html.escape(im), html.escape(title), html.escape(im)))
        for mv in movies:
            if os.path.exists(os.path.join(out, mv)):
                p.append('<figure><video controls preload="metadata" src="%s"></video><figcaption class="small">%s '
                         '(H.264 MP4)</figcaption></figure>' % (html.escape(mv), html.escape(mv)))
        p.append(table_html(rows))
        with open(os.path.join(out, fid + ".csv"), "w", newline="") as f:
            keys = []
            for r in rows:
                keys += [k for k in r if k not in keys and not k.startswith("__")]
            wr = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
            wr.writeheader()
            wr.writerows(rows)
        if mine:
            p.append('<p class="small">Table as CSV: <a href="%s.csv">%s.csv</a>. Made in %.1f s by:</p>' % (fid, fid, wall))
            p.append("<pre>%s</pre>" % html.escape("\n".join("%s   # %s s" % (s["command"], s["wall_s"]) for s in mine)))
        else:
            p.append('<p class="small">Table as CSV: <a href="%s.csv">%s.csv</a>. No commands of its own: it measures '
                     'the runs of a figure above (and calls colony analyze and colony theory).</p>' % (fid, fid))
        summary.append((fid, title, word, wall))
        parts.append("\n".join(p))
    head = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
            "<title>colony: the paper, measured%s</title>" % (" (CI size)" if ci else ""),
            "<style>%s</style></head><body>" % CSS,
            "<h1>colony: the paper's figures, measured against predicted%s</h1>" % (" (CI size)" if ci else ""),
            '<p class="small">Made by scripts/paper.sh%s with %s. Every verdict is a measurement of the runs against '
            "colony theory, with no fitted parameter.</p>" % (" --ci" if ci else "", html.escape(
                subprocess.run([COLONY, "version"], capture_output=True, text=True).stdout.strip() or "colony")),
            "<table><tr><th>figure</th><th>verdict</th><th>wall time, s</th><th>disk, MB</th></tr>"]
    for fid, title, word, wall in summary:
        head.append('<tr><td style="text-align:left"><a href="#%s">%s</a></td><td class="%s">%s</td><td>%.1f</td>'
                    '<td>%.1f</td></tr>' % (fid, html.escape(title), word if word in ("agrees", "disagrees", "inconclusive",
                                                                                 "theory") else "notrun", word, wall,
                                            disk_mb(out, fid)))
    head.append("</table>")
    with open(os.path.join(out, "index.html"), "w") as f:
        f.write("\n".join(head + parts + ["</body></html>\n"]))
    for fid, title, word, wall in summary:
        print("report: %-6s %-12s %8.1f s %8.1f MB  %s" % (fid, word, wall, disk_mb(out, fid), title))


if __name__ == "__main__":
    main()
