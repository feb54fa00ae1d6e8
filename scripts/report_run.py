"""The report's running (scripts/report.py): colony's analyses and theory as data, and what the paper's runs
left in OUT (manifests, the commands and their wall times, disk use)."""
import csv
import html
import json
import math
import os
import re
import shlex
import subprocess
import sys


ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


COLONY = os.environ.get("COLONY_BIN", os.path.join(ROOT, "build", "colony"))


def colony(*args, may_fail=False):
    """colony's CSV rows (or its JSON with --json); a failure ends the report, or gives None with may_fail."""
    r = subprocess.run([COLONY, *args], capture_output=True, text=True)
    if r.returncode != 0:
        if may_fail:
            return None
        sys.exit("report.py: colony %s failed: %s" % (" ".join(args), r.stderr.strip()))
    return json.loads(r.stdout) if "--json" in args else list(csv.DictReader(r.stdout.splitlines()))


def regime(h5):
    """Eq. (12)'s prediction for a channel run: its Theta1, beta, Lambda, the band a .. w (colony theory dispersion)."""
    return colony("theory", "dispersion", "--from", h5, "--json")


def manifest_runs(out, fig):
    """The done runs of OUT/FIG's sweep: (manifest row, file) pairs; None when the sweep is not there."""
    man = os.path.join(out, fig, "manifest.csv")
    if not os.path.exists(man):
        return None
    return [(r, os.path.join(out, fig, r["file"])) for r in csv.DictReader(open(man)) if r["status"] == "done"]


def inputs_exist(cmd):
    """Whether every run a logged command read (a .../runs/NAME.h5 argument, relative to the repository's root,
    where paper.sh runs) is still there."""
    try:
        toks = shlex.split(cmd.split(">")[0])
    except ValueError:
        return True
    return all(os.path.exists(t if os.path.isabs(t) else os.path.join(ROOT, t))
               for t in toks if t.endswith(".h5") and "/runs/" in t)


def figure_steps(steps, fid):
    """A figure's steps from OUT/commands.tsv, once each: paper.sh appends on every invocation, so a rerun lists a
    panel or a movie again; a command's last run is kept, but a sweep's walls are summed (a rerun continues it)."""
    kept = {}
    for st in (x for x in steps if x["figure"] == fid):
        cmd = st["command"]
        if not inputs_exist(cmd):
            continue  # it drew a run that is gone (renamed, as seed 1 when a sweep gained seeds, or removed)
        if cmd in kept and " sweep " in " %s " % cmd:
            kept[cmd] = dict(st, wall_s="%.1f" % (float(kept[cmd]["wall_s"]) + float(st["wall_s"])))
        else:
            kept.pop(cmd, None)
            kept[cmd] = st
    return list(kept.values())


SWEEPS_OF = {"fig1dg": ("fig1f",)}  # a figure's own sweeps under another name (paper.sh: sweep fig1f fig1dg)


def disk_mb(out, fid):
    """What a figure keeps on disk: its sweeps' folders OUT/FIG (runs, logs, images) and OUT/FIG*.png|mp4|csv."""
    total = 0
    for folder in (os.path.join(out, f) for f in (fid,) + SWEEPS_OF.get(fid, ())):
        if os.path.isdir(folder):
            for root, _, files in os.walk(folder):
                total += sum(os.path.getsize(os.path.join(root, f)) for f in files)
    total += sum(os.path.getsize(os.path.join(out, f)) for f in os.listdir(out)
                 if f.startswith(fid) and os.path.isfile(os.path.join(out, f)))
    return total / 1e6
