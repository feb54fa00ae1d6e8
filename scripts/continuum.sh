#!/usr/bin/env bash
# The continuum limit of the theory, measured (issue 31): Eq. (12)'s seeded-mode rate and the fronts R(t), L(t)
# against the theory as a/chi -> 0, into OUT/continuum (default out/paper/continuum), then the report
# (scripts/report.py OUT: its section "The continuum limit", OUT/continuum.png and OUT/continuum.csv).
#
#   scripts/continuum.sh [OUT] [--jobs N]
#
#   OUT/continuum/sigma     scenes/continuum_sigma.sweep: seeded fronts at chi = 10, 20, 40 a, lambda = 3 .. 16 chi,
#                           Theta2 = 1 and 10, beta = 0.75, 4 seeds (120 runs; the chi = 40 a runs ~1000 s and
#                           ~170 MB each on one thread: ~6 h on one core, ~3 h on two, ~12 GB)
#   OUT/continuum/free      scenes/continuum_fronts_free.sweep: free colonies to R = 4 chi at Theta1 = 1e-2 .. 1e-5,
#                           Theta2 = 1 and 10, 4 seeds (32 runs, ~35 min on one core by colony run --check)
#   OUT/continuum/channel   scenes/continuum_fronts_channel.sweep: channels to L = 8 chi, the same grid (32 runs)
#
# Each sweep is resumable (a rerun redoes nothing done, continues what was interrupted) and runs under mpirun too
# (docs/sweeps.md "Sweeps"); --jobs N runs N at once (default 2, one thread each). OUT/commands.tsv records each step's
# wall time. `scripts/paper.sh --ci` runs the same at CI size (scenes/ci_continuum_*.sweep) for the CI report.
set -euo pipefail
cd "$(dirname "$0")/.."
out= jobs=2
while [ $# -gt 0 ]; do
  case $1 in
    -h|--help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --jobs) [ $# -ge 2 ] && [[ $2 =~ ^[1-9][0-9]*$ ]] || { echo "continuum.sh: --jobs needs a positive integer" >&2; exit 2; }
            jobs=$2; shift 2 ;;
    -*) echo "continuum.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) [ -z "$out" ] || { echo "continuum.sh: one OUT folder, not '$out' and '$1' (see --help)" >&2; exit 2; }
       out=$1; shift ;;
  esac
done
out=${out:-out/paper}
C=build/colony
[ -x "$C" ] || { echo "continuum.sh: $PWD/$C not found: build first (cmake -S . -B build && cmake --build build)" >&2; exit 2; }
mkdir -p "$out/continuum"
log="$out/commands.tsv"
[ -f "$log" ] || printf 'figure\twall_s\tcommand\n' > "$log"
for k in sigma fronts_free fronts_channel; do
  d="$out/continuum/${k#fronts_}"
  echo "continuum: scenes/continuum_$k.sweep -> $d"
  t0=$(date +%s.%N)
  "$C" sweep "scenes/continuum_$k.sweep" -o "$d" --jobs "$jobs" --threads 1
  t1=$(date +%s.%N)
  printf 'continuum\t%.1f\t%s\n' "$(awk "BEGIN{print $t1 - $t0}")" \
    "$(printf '%q ' "$C" sweep "scenes/continuum_$k.sweep" -o "$d" --jobs "$jobs" --threads 1)" >> "$log"
done
/usr/bin/python3 scripts/report.py "$out"
echo "continuum: $out/index.html#continuum"
