#!/usr/bin/env bash
# bench/eta.sh: how right the ETA of `colony run`'s progress lines and `colony run --check`'s wall estimate are.
#
#   bash bench/eta.sh [--every S] [CASE]...
#
# Each case runs with the defaults and --progress-every S (default 1); every progress line's ETA is compared
# with the time the run really had left (its wall time at the end minus the line's), and the table gives, from
# a quarter of the run on, the largest |ETA / left - 1| and the median, then --check's estimate over the wall.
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
printf "%-8s %8s %6s %14s %14s %10s %10s\n" case wall_s lines max_err_q1 median_err_q1 check_s check/wall
for c in "${cases[@]}"; do
  log=out/bench/eta_$c.log
  # shellcheck disable=SC2046
  check=$("$bin" run $(args_of "$c") --check | sed -n 's/.*= ~\([0-9.e+]*\) s of wall time.*/\1/p')
  # every stderr line stamped with the time it arrived (s since the command started): the time left at a
  # progress line is the summary line's stamp minus its own
  # shellcheck disable=SC2046
  { "$bin" run $(args_of "$c") -o "$tmp/$c.h5" --progress-every "$every" 2>&1 >/dev/null || echo "FAILED"; } |
    /usr/bin/python3 -uc 'import sys, time
t0 = time.monotonic()
for line in sys.stdin: print("%.3f %s" % (time.monotonic() - t0, line), end="")' > "$log"
  if grep -q '^[0-9.]* FAILED$' "$log"; then echo "bench/eta.sh: $c failed, see $log" >&2; exit 1; fi
  wall=$(grep -m1 -o 'wall [0-9.]* s' "$log" | grep -o '[0-9.]*')
  endt=$(grep -m1 ' colony: [a-z_]*: t = .*wall ' "$log" | awk '{print $1}')
  start=$(awk -v e="$endt" -v w="$wall" 'BEGIN{print e - w}')
  grep ' colony: progress: ' "$log" | sed -n 's/^\([0-9.]*\) colony: progress: .*ETA \([0-9.]*\) s.*/\1 \2/p' |
    awk -v w="$wall" -v c="$c" -v chk="$check" -v end="$endt" -v start="$start" '
      { el = $1 - start; eta = $2; left = end - $1; if (el >= 0.25 * w && left > 0) { e = eta / left - 1; if (e < 0) e = -e; err[++n] = e; if (e > mx) mx = e } ; lines++ }
      END {
        asort(err); med = n ? (n % 2 ? err[(n + 1) / 2] : (err[n / 2] + err[n / 2 + 1]) / 2) : 0
        printf "%-8s %8.1f %6d %13.0f%% %13.0f%% %10.3g %10.2f\n", c, w, lines, 100 * mx, 100 * med, chk, chk / w }'
  rm -f "$tmp/$c.h5" "$tmp/$c.xmf" "$tmp/$c.xmf.hdf5"
done
