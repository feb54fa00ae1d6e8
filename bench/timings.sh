#!/usr/bin/env bash
# bench/timings.sh: the wall time of every shipped scene as a user runs it (the defaults: no --threads, all
# cores, the count the run chooses), beside `colony run --check`'s estimate. These are the numbers the README,
# scenes/README.md and the scenes' comments quote.
#
#   bash bench/timings.sh [SCENE.ini]...      (default: every scenes/*.ini)
#
# One run after another, each writing its file to a temporary folder (deleted); the table goes to stdout and
# to out/bench/timings.tsv, each run's summary to out/bench/timings_<scene>.log. Run it on an idle machine.
# COLONY_BIN=PATH: the build to time (default ./build/colony).
set -euo pipefail
cd "$(dirname "$0")/.."
case ${1:-} in -h|--help) awk 'NR > 1 && !/^#/ {exit} NR > 1 {sub(/^# ?/, ""); print}' "$0"; exit 0 ;; esac
bin=${COLONY_BIN:-./build/colony}
[ -x "$bin" ] || { echo "bench/timings.sh: $bin: build colony first (README)" >&2; exit 1; }
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=(scenes/*.ini)
for sc in "${scenes[@]}"; do # every scene checked before out/bench/timings.tsv is rewritten
  [ -f "$sc" ] || { echo "bench/timings.sh: $sc: no such scene" >&2; exit 2; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p out/bench
{
  echo "# bench/timings.sh: $(nproc) cores, $("$bin" version 2>/dev/null | head -1), $(date -u +%FT%TZ)"
  printf "%-28s %9s %8s %9s %11s %10s %11s  %s\n" scene wall_s steps cells particles check_s check/wall threads
} | tee out/bench/timings.tsv
for sc in "${scenes[@]}"; do
  name=$(basename "$sc" .ini)
  log=out/bench/timings_$name.log
  check=$("$bin" run "$sc" --check | sed -n 's/.*= ~\([0-9.e+-]*\) s of wall time.*/\1/p')
  "$bin" run "$sc" -o "$tmp/$name.h5" 2> "$log" || { echo "bench/timings.sh: $sc failed, see $log" >&2; exit 1; }
  wall=$(grep -m1 -o 'wall [0-9.]* s' "$log" | grep -o '[0-9.]*')
  steps=$(grep -m1 -o 'steps = [0-9]*' "$log" | grep -o '[0-9]*')
  cells=$(grep -m1 -o 'N = [0-9]* active' "$log" | grep -o '[0-9]*')
  parts=$(grep -m1 -o '([0-9]* total)' "$log" | grep -o '[0-9]*')
  th=$(grep -m1 -o 'threads: [^;]*' "$log" | sed 's/threads: //; s/, chosen by measured speed//' | cut -c1-60)
  ratio=$(awk -v c="${check:-nan}" -v w="$wall" 'BEGIN{printf "%.2f", c / w}')
  printf "%-28s %9s %8s %9s %11s %10s %11s  %s\n" "$name" "$wall" "$steps" "$cells" "$parts" "${check:-nan}" "$ratio" "$th" |
    tee -a out/bench/timings.tsv
  rm -rf "$tmp"/*
done
