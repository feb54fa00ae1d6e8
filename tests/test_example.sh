#!/usr/bin/env bash
# The library as a program embeds it: install the build, build examples/ against the install with
# find_package(colony), run it on a small scene, and check that its file is the one `colony run` writes.
# usage: test_example.sh COLONY TMPDIR SOURCE_DIR BUILD_DIR
source "$(dirname "$0")/lib.sh"
src=$3
bld=$4
rm -rf "$tmp/prefix" "$tmp/ex"
cmake --install "$bld" --prefix "$tmp/prefix" > "$tmp/install.log" 2>&1
lib=$(find "$tmp/prefix" -name libcolony_sim.a)
cfg=$(find "$tmp/prefix" -name colonyConfig.cmake)
check "cmake --install puts the library, headers and package files in the prefix" \
  "[ -n '$lib' ] && [ -n '$cfg' ] && [ -f '$tmp/prefix/include/colony/colony.h' ]"
check "the installed headers are the public API alone: colony.h, colony_err.h, colony_theory.h" \
  "[ \"\$(ls '$tmp/prefix/include/colony' | tr '\n' ' ')\" = 'colony.h colony_err.h colony_theory.h ' ]"
check "no internal type in them (grid, list, integrator state, kernel scratch, tuning constants)" \
  "! grep -Eq 'col_grid|col_nlist|col_rkc|col_sim\b|COL_RKC|COL_LAMBDA|COL_DT_' '$tmp/prefix/include/colony/'*.h"
cmake -S "$src/examples" -B "$tmp/ex" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release > "$tmp/ex.log" 2>&1 &&
  cmake --build "$tmp/ex" >> "$tmp/ex.log" 2>&1
check "examples/ configures with find_package(colony) and builds warning-free against the install" \
  "[ -x '$tmp/ex/embed' ] && [ -x '$tmp/ex/run_scene' ] && ! grep -q 'warning:' '$tmp/ex.log'"
check "examples/run_scene.c runs a scene in under 15 lines of C (code lines, comments and blanks not counted)" \
  "[ \$(grep -cvE '^\s*(/\*.*\*/)?\s*\$' '$src/examples/run_scene.c') -lt 15 ]"
"$colony" run "$src/scenes/ci_free.ini" -o "$tmp/cli.h5" -q 2>/dev/null
"$tmp/ex/run_scene" "$src/scenes/ci_free.ini" "$tmp/short.h5" > "$tmp/short.out" 2>&1
check "run_scene runs ci_free.ini silently (exit 0, no output) into the file colony run writes" \
  "[ ! -s '$tmp/short.out' ] && /usr/bin/python3 '$(dirname "$0")/h5compare.py' '$tmp/short.h5' '$tmp/cli.h5'"
"$tmp/ex/run_scene" "$src/scenes/nonexistent.ini" > "$tmp/bad.out" 2>&1; bad=$?
check "run_scene on a missing scene exits 1 with colony's message" "[ $bad -eq 1 ] && grep -q 'nonexistent.ini' '$tmp/bad.out'"
"$tmp/ex/embed" "$src/scenes/ci_free.ini" "$tmp/embed.h5" > "$tmp/embed.out" 2> "$tmp/embed.err"
check "the example runs ci_free.ini (exit 0) and reports through its own callbacks" \
  "grep -q '^\[summary\] stop_R_chi' '$tmp/embed.out' && grep -q 'continuum front' '$tmp/embed.out' && [ ! -s '$tmp/embed.err' ]"
check "the embedded run's file is identical to colony run's" "/usr/bin/python3 '$(dirname "$0")/h5compare.py' '$tmp/embed.h5' '$tmp/cli.h5'"
finish
