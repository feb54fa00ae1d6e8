#!/usr/bin/env bash
# bench/speed.sh: wall time of the shipped hard scenes, the code as it is against a baseline commit, side by
# side in one run (alternating, same machine, same threads), with each run's per-step statistics and the
# ratio base/current. The baseline is built in a git worktree under build-base/ (kept for the next run).
#
#   bash bench/speed.sh [--base REV] [--threads T|default] [CASE]...
#   bash bench/speed.sh --busy [--repeats R] [CASE]...
#
# Cases (default: fig1_free fig4b):
#   fig1_free      scenes/fig1_free.ini to its stop (R = 8 chi, ~2e5 cells), with its frames and profiles
#   fig4b          scenes/fig4_channel_medium.ini (Fig. 4b, beta = 0.75) to its t_end = 60
#   fig1_free_R4   the same colony to R = 4 chi (a quick look, ~1 min)
#   fig4b_t20      Fig. 4b to t = 20 (a quick look)
#   fig4b_b01      Fig. 4b at beta = 0.1 (one system-size finger) to t = 60, ~1.1e5 particles
#   fig4b_b002     Fig. 4b at beta = 0.02 (a flat front, the stiffest medium) to t = 60
#   default        scenes/default.ini (the README's first run, ~2 s)
# --base REV: the baseline (default 76e1b89, main before issue 11's cheaper steps); a baseline older than the
# scene keys a case uses runs the scene of its own tree. --threads: default 2; "default" passes no --threads
# to either build (what a user gets: all cores, the count chosen by the build).
# --busy: the current build only, each case four ways in a row: one thread and the defaults (no --threads: all
# cores, the count the run chooses), on the idle machine and beside one competing CPU-bound process of the same
# priority (a shell loop, started before the run and killed after it); with --repeats R each quadruple R times,
# the medians printed last. The ratio all/one is the defaults' wall over one thread's: above 1, the second core
# cost time. Nothing else should run on the machine meanwhile.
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
busy=0
repeats=1
cases=()
while [ $# -gt 0 ]; do
  case $1 in
    -h|--help) awk 'NR > 1 && !/^#/ {exit} NR > 1 {sub(/^# ?/, ""); print}' "$0"; exit 0 ;;
    --base|--threads|--repeats)
      [ $# -ge 2 ] || { echo "bench/speed.sh: $1 needs a value (see --help)" >&2; exit 2; }
      case $1 in --base) base=$2 ;; --threads) threads=$2 ;; --repeats) repeats=$2 ;; esac
      shift 2 ;;
    --busy) busy=1; shift ;;
    fig1_free|fig4b|fig1_free_R4|fig4b_t20|fig4b_b01|fig4b_b002|default) cases+=("$1"); shift ;;
    *) echo "bench/speed.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ ${#cases[@]} -gt 0 ] || cases=(fig1_free fig4b)
[[ $threads =~ ^([1-9][0-9]*|default)$ ]] || { echo "bench/speed.sh: --threads '$threads': expected a positive integer or default" >&2; exit 2; }
[[ $repeats =~ ^[1-9][0-9]*$ ]] || { echo "bench/speed.sh: --repeats '$repeats': expected a positive integer" >&2; exit 2; }
git rev-parse --verify -q "$base^{commit}" >/dev/null || {
  echo "bench/speed.sh: --base '$base': not a commit of this repository" >&2; exit 2; }

cur=${COLONY_BIN:-./build/colony}  # COLONY_BIN: another build as "current" (point it at a copy: a rebuild mid-run cannot change that)
[ -x "$cur" ] || { echo "bench/speed.sh: $cur: build colony first (README)" >&2; exit 1; }
basebin=build-base/build/colony
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p out/bench

args_of() { # CASE [TREE]: the scene of TREE (default: this one)
  local t=${2:-.}
  case $1 in
    fig1_free) echo "$t/scenes/fig1_free.ini" ;;
    fig4b) echo "$t/scenes/fig4_channel_medium.ini" ;;
    fig1_free_R4) echo "$t/scenes/fig1_free.ini --set run.stop_R_chi=4" ;;
    fig4b_t20) echo "$t/scenes/fig4_channel_medium.ini --set run.t_end=20" ;;
    fig4b_b01) echo "$t/scenes/fig4_channel_medium.ini --set medium.beta=0.1" ;;
    fig4b_b002) echo "$t/scenes/fig4_channel_medium.ini --set medium.beta=0.02" ;;
    default) echo "$t/scenes/default.ini" ;;
  esac
}
summary_of() { # LOG -> wall, steps, and the share of the wall at the most threads ("2 for 97 %"; - when fixed)
  local w st sh
  w=$(grep -m1 -o 'wall [0-9.]* s' "$1" | grep -o '[0-9.]*' || echo nan)
  st=$(grep -m1 -o 'steps = [0-9]*' "$1" | grep -o '[0-9]*' || echo nan)
  sh=$(grep -m1 -o 'threads: up to [0-9]*, chosen by measured speed: [0-9]* for [0-9]* %' "$1" | grep -o '[0-9]* %$' | tr -d ' ' || true)
  echo "$w $st ${sh:--}"
}
median() { sort -g | awk '{a[NR]=$1} END{print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }

if [ $busy = 1 ]; then
  competitor=""
  stop_competitor() { [ -z "$competitor" ] || { kill "$competitor" 2>/dev/null; wait "$competitor" 2>/dev/null || true; competitor=""; }; }
  trap 'stop_competitor; rm -rf "$tmp"' EXIT
  echo "# bench/speed.sh --busy: $(nproc) cores, $("$cur" version 2>/dev/null | head -1), $(date -u +%FT%TZ)"
  echo "# one = --threads 1; all = the defaults (no --threads); busy = beside one CPU-bound loop of the same priority"
  printf "%-13s %-5s %3s %10s %10s %9s %14s\n" case load rep one_s all_s all/one at_max_threads
  for c in "${cases[@]}"; do
    declare -A ratios=()
    for ((r = 1; r <= repeats; r++)); do
      for load in idle busy; do
        if [ $load = busy ]; then ( while :; do :; done ) & competitor=$!; fi
        declare -A w=()
        share=""
        for v in one all; do
          log=out/bench/busy_${c}_${load}_$v.log
          targs=(); [ $v = one ] && targs=(--threads 1)
          # shellcheck disable=SC2046
          "$cur" run $(args_of "$c") "${targs[@]}" -o "$tmp/$c.h5" --force 2> "$log" || {
            echo "speed: $c ($load, $v) failed, see $log" >&2; exit 1; }
          read -r wall _ sh < <(summary_of "$log")
          w[$v]=$wall
          [ $v = all ] && share=$sh
          rm -f "$tmp/$c.h5" "$tmp/$c.xmf" "$tmp/$c.xmf.hdf5"
        done
        stop_competitor
        ratio=$(awk "BEGIN{printf \"%.3f\", ${w[all]} / ${w[one]}}")
        ratios[$load]+="$ratio "
        printf "%-13s %-5s %3s %10s %10s %9s %14s\n" "$c" "$load" "$r" "${w[one]}" "${w[all]}" "$ratio" "$share"
        unset w
      done
    done
    if [ "$repeats" -gt 1 ]; then
      for load in idle busy; do
        # shellcheck disable=SC2086
        echo "# $c, $load: median all/one over $repeats = $(printf '%s\n' ${ratios[$load]} | median)"
      done
    fi
    unset ratios
  done
  exit 0
fi

if [ ! -x build-base/build/colony ] || [ "$(git -C build-base rev-parse HEAD 2>/dev/null)" != "$(git rev-parse "$base^{commit}")" ]; then
  echo "speed: building the baseline $base in build-base/" >&2
  git worktree remove --force build-base 2>/dev/null || rm -rf build-base
  git worktree add --detach build-base "$base" >/dev/null 2>&1
  cmake -S build-base -B build-base/build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build-base/build -j"$(nproc)" --target colony >/dev/null
fi
if [ ! -x build-base/build/colony ]; then echo "bench/speed.sh: the baseline build failed" >&2; exit 1; fi

printf "%-13s %-8s %9s %7s %9s %9s %8s %8s\n" case variant wall_s steps evals/st relax/st redone ratio
for c in "${cases[@]}"; do
  declare -A wall=()
  for v in base current; do
    bin=$cur tree=.; [ $v = base ] && bin=$basebin
    log=out/bench/speed_${c}_$v.log
    targs=(); [ "$threads" = default ] || targs=(--threads "$threads")
    # a baseline older than a scene's keys (integrator = auto came after 5fb5e5f) runs its own tree's scene
    # shellcheck disable=SC2046
    if [ $v = base ] && ! "$bin" run $(args_of "$c") --check >/dev/null 2>&1; then tree=build-base; fi
    # shellcheck disable=SC2046
    "$bin" run $(args_of "$c" "$tree") "${targs[@]}" -o "$tmp/$c.$v.h5" 2> "$log" || {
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
