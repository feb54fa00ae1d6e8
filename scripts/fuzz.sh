#!/usr/bin/env bash
# Fuzz one of colony's readers with libFuzzer (clang), AddressSanitizer and UBSan:
#   scene   the scene parser (tests/fuzz/fuzz_scene.c), seeded with tests/fuzz/corpus/scene and scenes/*.ini
#   h5      every reader of run files on mutated copies of a small valid run (tests/fuzz/fuzz_h5.c)
#   sweep   the sweep-file parser and its plan (tests/fuzz/fuzz_sweep.c), seeded with tests/fuzz/corpus/sweep
#   frames  the --frames LIST parser (tests/fuzz/fuzz_frames.c), seeded with tests/fuzz/corpus/frames
# usage: scripts/fuzz.sh scene|h5|sweep|frames SECONDS [--fast] [-- LIBFUZZER_OPTIONS...]
# A campaign that should go on past a crash: scripts/fuzz.sh h5 1800 -- -fork=1 -ignore_crashes=1
# Builds build-fuzz/ (CC=clang, -DCOLONY_FUZZ=ON) when needed; the growing corpus is build-fuzz/corpus/TARGET
# (the committed seeds are read, never written), a crash's input goes to build-fuzz/crashes/TARGET/. Prints
# libFuzzer's final statistics and "fuzz TARGET: N executions in S s, C crashes"; exit status 1 on a crash.
# --fast: UBSan without AddressSanitizer (build-fuzz-fast/, the same corpus): ~12x the executions of the h5
# harness (HDF5 under ASan is most of its time); each crash it finds is then replayed under ASan for the report.
set -euo pipefail
usage() { sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; }
[ "${1:-}" = -h ] || [ "${1:-}" = --help ] && { usage; exit 0; }
target=${1:-}
secs=${2:-}
case $target in scene | h5 | sweep | frames) ;; *) usage >&2; exit 2 ;; esac
case $secs in '' | *[!0-9]*) echo "scripts/fuzz.sh: SECONDS must be a positive integer, got '$secs'" >&2; exit 2 ;; esac
shift 2
fast=0
[ "${1:-}" = --fast ] && fast=1 && shift
[ "${1:-}" = -- ] && shift
here=$(cd "$(dirname "$0")/.." && pwd)
asan_build=${COLONY_FUZZ_BUILD:-$here/build-fuzz}
command -v clang >/dev/null || { echo "scripts/fuzz.sh: needs clang and libclang-rt-14-dev (bash scripts/install-deps.sh all)" >&2; exit 2; }
configure() { # $1 the folder, $2 ON/OFF: AddressSanitizer
  if [ ! -f "$1/CMakeCache.txt" ]; then
    CC=clang cmake -S "$here" -B "$1" -DCOLONY_FUZZ=ON -DCOLONY_FUZZ_ASAN="$2" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  fi
  cmake --build "$1" --target "fuzz_$target" -j2 >/dev/null
}
if [ $fast = 1 ]; then build=$here/build-fuzz-fast; configure "$build" OFF; else build=$asan_build; configure "$build" ON; fi
corpus=$asan_build/corpus/$target
crashes=$asan_build/crashes/$target
mkdir -p "$corpus" "$crashes"
seeds=("$here/tests/fuzz/corpus/$target")
opts=(-max_total_time="$secs" -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$crashes/")
case $target in
  scene) seeds+=("$here/scenes"); opts+=(-dict="$here/tests/fuzz/scene.dict" -max_len=4096) ;;
  sweep) opts+=(-dict="$here/tests/fuzz/scene.dict" -max_len=2048) ;;
  frames) opts+=(-max_len=64) ;;
  *) opts+=(-max_len=256) ;;
esac
before=$(ls "$crashes" | wc -l)
log=$build/fuzz_$target.log
set +e
OMP_NUM_THREADS=1 ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  "$build/fuzz_$target" "${opts[@]}" "$@" "$corpus" "${seeds[@]}" 2>"$log"
rc=$?
set -e
grep '^stat::' "$log" || true
execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
# -fork mode reports "#N: cov: ... crash: a/b/c ..." lines instead of the final statistics
[ -n "$execs" ] || execs=$(sed -n 's/^#\([0-9]*\): cov:.*/\1/p' "$log" | tail -1)
found=$(( $(ls "$crashes" | wc -l) - before ))
echo "fuzz $target$([ $fast = 1 ] && echo ' (--fast: UBSan)'): ${execs:-?} executions in $secs s, $found crashes (log $log${found:+, inputs in $crashes})"
if [ "$rc" -ne 0 ] || [ "$found" -gt 0 ]; then
  grep -m5 -E 'ERROR|SUMMARY|runtime error' "$log" >&2 || true
  if [ $fast = 1 ]; then # the report of each new crash under AddressSanitizer
    configure "$asan_build" ON
    for c in $(ls -t "$crashes" | head -n "$found"); do
      echo "replayed under ASan: $crashes/$c" >&2
      OMP_NUM_THREADS=1 "$asan_build/fuzz_$target" "$crashes/$c" 2>&1 | grep -m8 -E 'ERROR|SUMMARY|runtime error|#[0-4] ' >&2 || true
    done
  fi
  exit 1
fi
