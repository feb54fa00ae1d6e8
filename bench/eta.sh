#!/usr/bin/env bash
# bench/eta.sh: how right the ETA of `colony run`'s progress lines and `colony run --check`'s wall estimate are.
#
#   bash bench/eta.sh [--every S] [CASE]...
#
# Each case runs with the defaults and --progress-every S (default 1); every progress line's ETA is compared
# with the time the run really had left (its wall time at the end minus the line's), and the table gives, from
# a quarter of the run on until a tenth of it is left, the largest |ETA / left - 1| and the median; in the last
# tenth (where a second's rounding and the last frame's writing are much of what is left) the largest
# |ETA - left| in seconds; then --check's estimate over the wall. The machine's own speed varies over minutes
# here (the same run measured 1.6x apart): no ETA can foresee that, so read the errors with it.
# Cases (default: stiff medium):
#   stiff    scenes/fig1_free.ini to R = 4 chi (a growing stiff colony, ~20 s)
#   medium   scenes/fig4_channel_medium.ini to t = 20 (a channel pushing a passive slab, ~1 min)
#   default  scenes/default.ini (~2 s)
#   fig1     scenes/fig1_free.ini whole (R = 8 chi, ~2 min)
#   fig4b    scenes/fig4_channel_medium.ini whole (t = 60, ~3 min)
# COLONY_BIN=PATH: the build to time (default ./build/colony). Logs: out/bench/eta_<case>.log.
set -euo pipefail
cd "$(dirname "$0")/.."
every=1
cases=()
while [ $# -gt 0 ]; do
  case $1 in
    -h|--help) awk 'NR > 1 && !/^#/ {exit} NR > 1 {sub(/^# ?/, ""); print}' "$0"; exit 0 ;;
    --every) [ $# -ge 2 ] || { echo "bench/eta.sh: --every needs a value" >&2; exit 2; }; every=$2; shift 2 ;;
    stiff|medium|default|fig1|fig4b) cases+=("$1"); shift ;;
    *) echo "bench/eta.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ $every =~ ^[0-9]*\.?[0-9]+$ ]] && awk -v e="$every" 'BEGIN{exit !(e > 0)}' ||
  { echo "bench/eta.sh: --every '$every': expected a positive number of seconds" >&2; exit 2; }
[ ${#cases[@]} -gt 0 ] || cases=(stiff medium)
bin=${COLONY_BIN:-./build/colony}
[ -x "$bin" ] || { echo "bench/eta.sh: $bin: build colony first (README)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p out/bench
args_of() {
  case $1 in
    stiff) echo "scenes/fig1_free.ini --set run.stop_R_chi=4" ;;
    medium) echo "scenes/fig4_channel_medium.ini --set run.t_end=20" ;;
    default) echo "scenes/default.ini" ;;
    fig1) echo "scenes/fig1_free.ini" ;;
    fig4b) echo "scenes/fig4_channel_medium.ini" ;;
  esac
}
printf "%-8s %8s %6s %13s %13s %13s %10s %10s\n" case wall_s lines max_err_q1 median_err_q1 last_tenth_s check_s check/wall
for c in "${cases[@]}"; do
  log=out/bench/eta_$c.log
  # shellcheck disable=SC2046
  check=$("$bin" run $(args_of "$c") --check | sed -n 's/.*= ~\([0-9.e+-]*\) s of wall time.*/\1/p')
  # every stderr line stamped with the time it arrived (s since the command started): the time left at a
  # progress line is the summary line's stamp minus its own
  # shellcheck disable=SC2046
  { "$bin" run $(args_of "$c") -o "$tmp/$c.h5" --progress-every "$every" 2>&1 >/dev/null || echo "FAILED"; } |
    /usr/bin/python3 -uc 'import sys, time
t0 = time.monotonic()
for line in sys.stdin: print("%.3f %s" % (time.monotonic() - t0, line), end="")' > "$log"
  if grep -q '^[0-9.]* FAILED$' "$log"; then echo "bench/eta.sh: $c failed, see $log" >&2; exit 1; fi
  /usr/bin/python3 - "$log" "$c" "$check" <<'PY'
import re, sys, statistics
log, case, check = sys.argv[1], sys.argv[2], float(sys.argv[3] or "nan")
lines = open(log).read().splitlines()
end = wall = None
for l in lines:
    m = re.match(r"([0-9.]+) colony: [A-Za-z_]+: t = .* wall ([0-9.]+) s", l)
    if m: end, wall = float(m.group(1)), float(m.group(2)); break
if end is None: sys.exit("bench/eta.sh: %s: no summary line in %s" % (case, log))
start, errs, n, late = end - wall, [], 0, 0.0
for l in lines:
    m = re.match(r"([0-9.]+) colony: progress: .*ETA ([0-9.e+-]+) s", l)
    if not m: continue
    n += 1
    at, eta = float(m.group(1)), float(m.group(2))
    left = end - at
    if at - start >= 0.25 * wall and left >= 0.1 * wall: errs.append(abs(eta / left - 1))
    elif left < 0.1 * wall: late = max(late, abs(eta - left))
mx = 100 * max(errs) if errs else float("nan")
med = 100 * statistics.median(errs) if errs else float("nan")
print("%-8s %8.1f %6d %12.0f%% %12.0f%% %13.1f %10.3g %10.2f" % (case, wall, n, mx, med, late, check, check / wall))
PY
  rm -f "$tmp/$c.h5" "$tmp/$c.xmf" "$tmp/$c.xmf.hdf5"
done
