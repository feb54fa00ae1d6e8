#!/usr/bin/env bash
# bench/speed.sh: wall time of the shipped hard scenes, the code as it is against a baseline commit, side by
# side in one run (alternating, same machine, same threads), with each run's per-step statistics and the
# ratio base/current. The baseline is built in a git worktree under build-base/ (kept for the next run).
#
#   bash bench/speed.sh [--base REV] [--threads T] [CASE]...
#
# Cases (default: fig1_free fig4b):
#   fig1_free      scenes/fig1_free.ini to its stop (R = 8 chi, ~2e5 cells), with its frames and profiles
#   fig4b          scenes/fig4_channel_medium.ini (Fig. 4b, beta = 0.75) to its t_end = 60
#   fig1_free_R4   the same colony to R = 4 chi (a quick look, ~1 min)
#   fig4b_t20      Fig. 4b to t = 20 (a quick look)
# --base REV: the baseline (default 76e1b89, main before issue 11's cheaper steps). --threads: default 2.
# COLONY_BIN=PATH: the current build to time (default ./build/colony; a relative PATH is from the repository root;
# point it at a copy of the build so that a rebuild during the run cannot change it).
# OpenMP's wait policy is the caller's (unset: libgomp spins a while at each barrier before it sleeps, what a
# user gets; OMP_WAIT_POLICY=passive sleeps at once, measured 1.2x slower on fig1_free to R = 3 chi).
# Output files go to a temporary folder and are deleted; the table goes to stdout, the runs' summaries
# to out/bench/speed_<case>_<variant>.log.
set -euo pipefail
cd "$(dirname "$0")/.."
base=76e1b89
threads=2
cases=()
while [ $# -gt 0 ]; do
  case $1 in
    -h|--help) awk 'NR > 1 && !/^#/ {exit} NR > 1 {sub(/^# ?/, ""); print}' "$0"; exit 0 ;;
    --base|--threads)
      [ $# -ge 2 ] || { echo "bench/speed.sh: $1 needs a value (see --help)" >&2; exit 2; }
      if [ "$1" = --base ]; then base=$2; else threads=$2; fi
      shift 2 ;;
    fig1_free|fig4b|fig1_free_R4|fig4b_t20) cases+=("$1"); shift ;;
    *) echo "bench/speed.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ ${#cases[@]} -gt 0 ] || cases=(fig1_free fig4b)
[[ $threads =~ ^[1-9][0-9]*$ ]] || { echo "bench/speed.sh: --threads '$threads': expected a positive integer" >&2; exit 2; }
git rev-parse --verify -q "$base^{commit}" >/dev/null || {
  echo "bench/speed.sh: --base '$base': not a commit of this repository" >&2; exit 2; }

cur=${COLONY_BIN:-./build/colony}  # COLONY_BIN: another build as "current" (point it at a copy: a rebuild mid-run cannot change that)
[ -x "$cur" ] || { echo "bench/speed.sh: $cur: build colony first (README)" >&2; exit 1; }
if [ ! -x build-base/build/colony ] || [ "$(git -C build-base rev-parse HEAD 2>/dev/null)" != "$(git rev-parse "$base^{commit}")" ]; then
  echo "speed: building the baseline $base in build-base/" >&2
  git worktree remove --force build-base 2>/dev/null || rm -rf build-base
  git worktree add --detach build-base "$base" >/dev/null 2>&1
  cmake -S build-base -B build-base/build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build-base/build -j"$threads" --target colony >/dev/null
fi
basebin=build-base/build/colony
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p out/bench

args_of() {
  case $1 in
    fig1_free) echo "scenes/fig1_free.ini" ;;
    fig4b) echo "scenes/fig4_channel_medium.ini" ;;
    fig1_free_R4) echo "scenes/fig1_free.ini --set run.stop_R_chi=4" ;;
    fig4b_t20) echo "scenes/fig4_channel_medium.ini --set run.t_end=20" ;;
  esac
}

printf "%-13s %-8s %9s %7s %9s %9s %8s %8s\n" case variant wall_s steps evals/st relax/st redone ratio
for c in "${cases[@]}"; do
  declare -A wall=()
  for v in base current; do
    bin=$cur; [ $v = base ] && bin=$basebin
    log=out/bench/speed_${c}_$v.log
    # shellcheck disable=SC2046
    "$bin" run $(args_of "$c") --threads "$threads" -o "$tmp/$c.$v.h5" 2> "$log" || {
      echo "speed: $c ($v) failed, see $log" >&2; exit 1; }
    # the run's summary lines: "... steps = S, ..., wall W s, ..." and "per step (...): E force evaluations ...,
    # X of the force evaluations were division-relaxation substeps; R steps redone" (builds before 2026-12-17:
    # "X of them division-relaxation")
    w=$(grep -m1 -o 'wall [0-9.]* s' "$log" | grep -o '[0-9.]*' || echo nan)
    steps=$(grep -m1 -o 'steps = [0-9]*' "$log" | grep -o '[0-9]*' || echo nan)
    ev=$(grep -m1 -o '[0-9][0-9.]* force evaluations' "$log" | grep -o '^[0-9.]*' || echo nan)
    rx=$(grep -m1 -o '[0-9][0-9.]* of \(them\|the force evaluations were\) division-relaxation' "$log" | grep -o '^[0-9.]*' || echo nan)
    rj=$(grep -m1 -o '[0-9]* steps redone' "$log" | grep -o '^[0-9]*' || echo nan)
    wall[$v]=$w
    ratio=""
    [ $v = current ] && ratio=$(awk "BEGIN{printf \"%.2f\", ${wall[base]} / $w}")
    printf "%-13s %-8s %9s %7s %9s %9s %8s %8s\n" "$c" "$v" "$w" "$steps" "$ev" "$rx" "$rj" "$ratio"
    rm -f "$tmp/$c.$v.h5"
  done
  unset wall
done
