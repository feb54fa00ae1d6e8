#!/usr/bin/env bash
# Hostile run files, one of each class: every reader (render, movie, analyze, run --restart, join) refuses
# them with exit 2 (bad input, as every command) and a message naming the file, the dataset or attribute and what was expected; none
# crashes (a crash exits with 128 + the signal). The files are a small valid run changed with h5py.
#   usage: tests/test_bad_files.sh path/to/colony [WORKDIR]
source "$(dirname "$0")/lib.sh"
py=/usr/bin/python3
$py -c 'import h5py, numpy' 2>/dev/null || { check "python3 with h5py and numpy (python3-h5py)" false; finish; exit; }
small_colony "$tmp/s.ini" "t_end = 3" "[output]" "frame_dt = 0.5" "series_dt = 0.1" "fields = overlap velocity" \
  "profiles = all"
"$colony" run "$tmp/s.ini" -o "$tmp/good.h5" -q 2>/dev/null
check "the reference run" "[ -s '$tmp/good.h5' ]"

# bad NAME 'PYTHON (f is the open copy)'
bad() {
  cp "$tmp/good.h5" "$tmp/$1.h5"
  $py - "$tmp/$1.h5" <<EOF
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r+")
$2
f.close()
EOF
}
bad negative_radius 'r = f["cells/radius"]; v = r[:]; v[-1] = -1; r[...] = v'
bad nan_position 'p = f["cells/position"]; v = p[:]; v[2, 0] = np.nan; p[...] = v'
bad decreasing_offsets 'o = f["frames/offset"]; v = o[:]; v[2], v[3] = v[3], v[2]; o[...] = v'
bad offsets_past_end 'o = f["frames/offset"]; v = o[:]; v[-1] = 10**12; o[...] = v'
bad rank3_positions 'del f["cells/position"]; f["cells/position"] = np.zeros((4, 2, 2))'
bad array_attribute 'del f["checkpoint"].attrs["n"]; f["checkpoint"].attrs["n"] = np.arange(5)'
bad string_attribute 'del f.attrs["theta1"]; f.attrs["theta1"] = "0.01"'
bad short_series 'R = f["series/R"]; R.resize((3,))'
bad nan_frame_time 't = f["frames/time"]; v = t[:]; v[2] = np.nan; t[...] = v'
bad decreasing_frame_times 't = f["frames/time"]; v = t[:]; v[3] = v[1]; t[...] = v'
bad nan_series_time 't = f["series/time"]; v = t[:]; v[1] = np.nan; t[...] = v'
bad division_positions 'del f["divisions/position"]; f["divisions/position"] = np.zeros(len(f["divisions/time"]))'
bad profile_offsets 'o = f["profiles/offset"]; v = o[:]; v[1] = v[-1] + 5; o[...] = v'
bad duplicate_ids 'i = f["checkpoint/id"]; v = i[:]; v[1] = v[0]; i[...] = v'
bad checkpoint_dt 'f["checkpoint"].attrs["dt"] = -1.0'
bad no_active 't = f["checkpoint/type"]; t[...] = np.ones(len(t), dtype=np.uint8)'
bad restart_columns 'f["restart/scalars"].attrs["columns"] = "t,step"'
bad nan_frame_step 's = f["frames/step"]; v = s[:].astype(float); del f["frames/step"]; v[1] = np.nan; f["frames/step"] = v'
bad rank2_frame_step 'n = len(f["frames/step"]); del f["frames/step"]; f["frames/step"] = np.zeros((n, 2))'
bad short_profile_offsets 'del f["profiles/offset"]; f["profiles/offset"] = np.zeros((2, 2))'
# ranks above 2 (HDF5 fills up to 32 dims: a reader's dims[2] overflowed into its dataset id, found by fuzz_h5)
bad rank5_frame_offset 'n = len(f["frames/offset"]); del f["frames/offset"]; f["frames/offset"] = np.zeros((n, 1, 1, 1, 1))'
# a channel of width 0 (fuzz_h5: the fingers' front columns divided by it and cast a NaN to a column index)
bad zero_width 'f.attrs["geometry"] = np.bytes_(b"channel"); f.attrs["width"] = 0.0'
bad rank4_cells_type 'n = len(f["cells/type"]); del f["cells/type"]; f["cells/type"] = np.zeros((n, 1, 1, 1), dtype=np.uint8)'

# expect NAME STATUS PATTERN COMMAND...: the command exits with STATUS and its stderr matches PATTERN
expect() {
  local name=$1 want=$2 pat=$3
  shift 3
  "$@" >/dev/null 2>"$tmp/err"
  local st=$?
  check "$name: exit $st, '$(head -c 240 "$tmp/err" | tr '\n' ' ')'" "[ $st -eq $want ] && grep -q -E '$pat' '$tmp/err'"
}
expect "negative radius, render" 2 'radius -1.*expected' "$colony" render "$tmp/negative_radius.h5" -o "$tmp/x.png"
expect "NaN position, movie" 2 'position \(nan.*expected a finite' "$colony" movie "$tmp/nan_position.h5" -o "$tmp/x.mp4"
expect "decreasing offsets, render" 2 'frames/offset.*never decrease' "$colony" render "$tmp/decreasing_offsets.h5" --frame 2 -o "$tmp/x.png"
expect "offsets past the cells, render" 2 'frames/offset.*past the [0-9]* rows' "$colony" render "$tmp/offsets_past_end.h5" -o "$tmp/x.png"
expect "positions of rank 3, render" 2 'cells/position has rank 3 .*expected rank 2' "$colony" render "$tmp/rank3_positions.h5" -o "$tmp/x.png"
expect "an array where a number belongs, restart" 2 'attribute n holds 5 values, expected one number' "$colony" run --restart "$tmp/array_attribute.h5" --frame 0 -o "$tmp/x.h5" -q
expect "a string where a number belongs, render" 2 'attribute theta1 has another type, expected one number' "$colony" render "$tmp/string_attribute.h5" -o "$tmp/x.png"
expect "a short series, analyze front" 2 'series/R has 3 rows.*must agree' "$colony" analyze "$tmp/short_series.h5" front
expect "division positions of one column, analyze rings" 2 'divisions/position has 1 values a row, expected 2' "$colony" analyze "$tmp/division_positions.h5" rings
expect "profile offsets past the bins, analyze profiles" 2 'profiles/offset\[1\].*offsets must' "$colony" analyze "$tmp/profile_offsets.h5" profiles
mkdir -p "$tmp/afolder"
expect "a folder for a run, analyze front" 2 'afolder/? is a folder, not a run' "$colony" analyze "$tmp/afolder/" front
expect "duplicate ids, restart" 2 'cell id [0-9]+ twice' "$colony" run --restart "$tmp/duplicate_ids.h5" -o "$tmp/x.h5" -q
expect "dt < 0, restart" 2 'dt = -1.*expected' "$colony" run --restart "$tmp/checkpoint_dt.h5" -o "$tmp/x.h5" -q
expect "no active cell, restart" 2 'no active cell' "$colony" run --restart "$tmp/no_active.h5" -o "$tmp/x.h5" -q
expect "restart columns that lack a scalar, restart --frame 0" 2 "restart/scalars.*(no column|values a row)" "$colony" run --restart "$tmp/restart_columns.h5" --frame 0 -o "$tmp/x.h5" -q
"$colony" join "$tmp/good.h5" -o "$tmp/j.h5" 2>/dev/null
check "a single good part joins" "[ -s '$tmp/j.h5' ]"
rm -f "$tmp/j.h5"
"$colony" run --restart "$tmp/good.h5" --frame 2 -o "$tmp/b.h5" -q 2>/dev/null
expect "a part whose positions have rank 3, join" 2 'cells/position.*rank' "$colony" join "$tmp/rank3_positions.h5" "$tmp/b.h5" -o "$tmp/j.h5"
expect "a channel of width 0, analyze fingers" 2 'channel of width 0: expected a width in' "$colony" analyze "$tmp/zero_width.h5" fingers
expect "a NaN frame time, render of another frame" 2 'frames/time\[2\] = nan.*finite' "$colony" render "$tmp/nan_frame_time.h5" --frame 0 -o "$tmp/x.png"
expect "frame times that decrease, export" 2 'frames/time\[3\].*never decrease' "$colony" export "$tmp/decreasing_frame_times.h5" --format extxyz -o "$tmp/x.xyz"
expect "a NaN series time, analyze front" 2 'series/time\[1\] = nan' "$colony" analyze "$tmp/nan_series_time.h5" front
expect "offsets that decrease, render of another frame" 2 'frames/offset\[[0-9]+\].*never decrease' "$colony" render "$tmp/decreasing_offsets.h5" --frame 0 -o "$tmp/x.png"
# the index every reader uses, checked once in h5/ (the XDMF export and the LAMMPS dump read it there too)
expect "a NaN frame time, export as XDMF" 2 'frames/time\[2\] = nan.*finite' "$colony" export "$tmp/nan_frame_time.h5" --format xdmf -o "$tmp/x.xmf"
expect "offsets past the cells, export as XDMF" 2 'frames/offset.*past' "$colony" export "$tmp/offsets_past_end.h5" --format xdmf -o "$tmp/x.xmf"
expect "a NaN frame step, LAMMPS dump" 2 'frames/step\[1\] = nan.*whole numbers' "$colony" export "$tmp/nan_frame_step.h5" --format lammps-dump -o "$tmp/x.dump"
expect "frame steps of rank 2, render" 2 'frames/step has [0-9]+ rows of 2 values' "$colony" render "$tmp/rank2_frame_step.h5" -o "$tmp/x.png"
expect "profile offsets of rank 2, analyze profiles" 2 'profiles/offset.*values a row' "$colony" analyze "$tmp/short_profile_offsets.h5" profiles
expect "frame offsets of rank 5, render" 2 'frames/offset has rank 5, expected 1 or 2' "$colony" render "$tmp/rank5_frame_offset.h5" -o "$tmp/x.png"
expect "frame offsets of rank 5, join" 2 'frames/offset.*rank 5' "$colony" join "$tmp/rank5_frame_offset.h5" "$tmp/b.h5" -o "$tmp/j.h5"
expect "frame offsets of rank 5, export as XDMF" 2 'frames/offset has rank 5' "$colony" export "$tmp/rank5_frame_offset.h5" --format xdmf -o "$tmp/x.xmf"
expect "cell types of rank 4, join" 2 'cells/type.*rank 4' "$colony" join "$tmp/rank4_cells_type.h5" "$tmp/b.h5" -o "$tmp/j.h5"
check "no output was left by any of them" "[ ! -e '$tmp/x.png' ] && [ ! -e '$tmp/x.mp4' ] && [ ! -e '$tmp/x.h5' ] && [ ! -e '$tmp/j.h5' ] && [ ! -e '$tmp/x.xmf' ] && [ ! -e '$tmp/x.dump' ] && [ -z \"\$(ls '$tmp' | grep part)\" ]"
finish
