#!/usr/bin/env bash
# bench/sleep.sh: [run] sleep's speed against its error, side by side with the exact run (sleep = 0), seed by seed.
#
#   bash bench/sleep.sh [--seeds N] [--tols T1,T2,...] [--length L] [--width W]
#
# The case is the long channel of issue 31: Theta1 = 1e-2 (chi = 5 a), Theta2 = 1, w = W a (100), grown to
# L = L chi (150), whose bulk jams behind a front a few chi deep. For each seed (1 .. N, default 3) the exact run
# and one run per tolerance (default 0.01,0.03) go in turn, with the defaults a user gets (threads and all);
# the table gives each variant's median wall time and its ratio to the exact run's (pair by pair: the machine's
# speed drifts), the fraction of cell-steps asleep, and the front against the exact runs': the time to reach
# 0.93 L (140 chi of 150) and the mean speed over 0.67-0.93 L (100-140 chi), means over the seeds with their
# standard errors, and the difference from exact with the standard error of a difference of means.
# COLONY_BIN=PATH: the build (default ./build/colony). Files: out/bench/sleep/.
set -euo pipefail
cd "$(dirname "$0")/.."
seeds=3 tols=0.01,0.03 length=150 width=100
while [ $# -gt 0 ]; do
  case $1 in
    -h|--help) awk 'NR > 1 && !/^#/ {exit} NR > 1 {sub(/^# ?/, ""); print}' "$0"; exit 0 ;;
    --seeds|--tols|--length|--width)
      [ $# -ge 2 ] || { echo "bench/sleep.sh: $1 needs a value" >&2; exit 2; }
      v=$2; k=${1#--}; printf -v "$k" '%s' "$v"; shift 2 ;;
    *) echo "bench/sleep.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case $seeds in '' | *[!0-9]* | 0) echo "bench/sleep.sh: --seeds must be a positive integer, got '$seeds'" >&2; exit 2 ;; esac
for v in "$length" "$width" ${tols//,/ }; do
  [[ $v =~ ^[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$ ]] || { echo "bench/sleep.sh: expected a number, got '$v'" >&2; exit 2; }
done
colony=${COLONY_BIN:-build/colony}
[ -x "$colony" ] || { echo "bench/sleep.sh: $colony is not an executable (build first)" >&2; exit 2; }
dir=out/bench/sleep
mkdir -p "$dir"
cat >"$dir/channel.ini" <<EOT
; bench/sleep.sh: the long channel (issue 31)
[model]
theta1 = 1e-2
theta2 = 1
[geometry]
type = channel
width = $width
[run]
seed = 1
stop_L_chi = $length
[output]
frame_dt = 0
series_dt = 0.25
fields = none
EOT
IFS=, read -r -a tl <<<"$tols"
variants=(0 "${tl[@]}")
: >"$dir/runs.csv"
for ((s = 1; s <= seeds; s++)); do
  for v in "${variants[@]}"; do
    f="$dir/s${s}_sleep$v.h5"
    t0=$(date +%s.%N)
    "$colony" run "$dir/channel.ini" --set run.seed=$s --set run.sleep=$v -o "$f" --force >"$dir/s${s}_sleep$v.log" 2>&1
    t1=$(date +%s.%N)
    asleep=$(sed -n 's/.* \([0-9.]*\) % of cell-steps asleep.*/\1/p' "$dir/s${s}_sleep$v.log")
    echo "$s,$v,$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }'),${asleep:-0},$f" >>"$dir/runs.csv"
    echo "seed $s sleep $v: $(tail -n 1 "$dir/runs.csv" | cut -d, -f3) s, ${asleep:-0} % asleep" >&2
  done
done
/usr/bin/python3 - "$dir/runs.csv" "$colony" "$length" <<'PY'
import csv, math, subprocess, sys
rows = list(csv.reader(open(sys.argv[1])))
colony, L = sys.argv[2], float(sys.argv[3])
def front(h5):
    out = subprocess.run([colony, "analyze", h5, "front"], capture_output=True, text=True, check=True).stdout
    r = list(csv.DictReader(l for l in out.splitlines() if not l.startswith("#")))
    t = [float(x["t[t*]"]) for x in r]; z = [float(x["size[chi]"]) for x in r]
    def t_at(zz):
        for k in range(1, len(z)):
            if z[k] >= zz:
                return t[k - 1] + (zz - z[k - 1]) / (z[k] - z[k - 1]) * (t[k] - t[k - 1])
        return float("nan")
    a, b = t_at(0.667 * L), t_at(0.933 * L)
    return b, (0.933 - 0.667) * L / (b - a)
by = {}
for s, v, wall, asleep, h5 in rows:
    by.setdefault(v, {})[s] = (float(wall), float(asleep)) + front(h5)
def ms(x):
    m = sum(x) / len(x)
    return m, (math.sqrt(sum((y - m) ** 2 for y in x) / (len(x) - 1) / len(x)) if len(x) > 1 else float("nan"))
ex = by["0"]
print("sleep  wall_median[s]  wall/exact(median of pairs)  asleep[%]  t(0.93 L)[t*] (+- se)  diff (+- se)  "
      "speed(0.67-0.93 L)[chi/t*] (+- se)  diff (+- se)")
for v, d in by.items():
    seeds = sorted(d)
    walls = sorted(d[s][0] for s in seeds)
    ratio = sorted(d[s][0] / ex[s][0] for s in seeds if s in ex)
    tm, tse = ms([d[s][2] for s in seeds]); um, use = ms([d[s][3] for s in seeds])
    te, tese = ms([ex[s][2] for s in seeds]); ue, uese = ms([ex[s][3] for s in seeds])
    print("%-6s %8.2f %14.3f %18.1f %12.3f (%.3f) %+8.3f (%.3f) %12.4f (%.4f) %+8.4f (%.4f)" % (
        v, walls[len(walls) // 2], ratio[len(ratio) // 2], sum(d[s][1] for s in seeds) / len(seeds), tm, tse,
        tm - te, math.hypot(tse, tese), um, use, um - ue, math.hypot(use, uese)))
PY
