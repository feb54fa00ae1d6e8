#!/usr/bin/env bash
# Malformed scenes must fail with a message that names FILE:LINE of the offending key (when there is
# one) and the key; a valid scene must run. Usage: test_scene_errors.sh COLONY [TMPDIR]
#
# The line numbers are looked up in the scene text (grep -n of the offending line), never typed in, so
# editing a case cannot leave a stale number behind.
set -u

BIN=${1:?usage: test_scene_errors.sh COLONY [TMPDIR]}
DIR=${2:-}
if [[ -z $DIR ]]; then
    DIR=$(mktemp -d)
    trap 'rm -rf "$DIR"' EXIT
fi
mkdir -p "$DIR" || exit 2

pass=0
fail=0

# A valid tiny scene; cases edit a copy of it.
base() {
    cat <<'EOF'
; a valid tiny scene
[model]
theta1 = 1e-2
theta2 = 1

[geometry]
type = free

[run]
t_end = 0.05

[output]
frame_dt = 0
EOF
}

base_channel() {
    cat <<'EOF'
[model]
theta1 = 1e-2
theta2 = 1
[geometry]
type = channel
width = 20
[run]
t_end = 0.05
EOF
}

# line FILE FIXED-STRING: number of the first line containing the string
line() { grep -nF -- "$2" "$1" | head -n1 | cut -d: -f1; }

report() {
    if [[ $1 == ok ]]; then
        pass=$((pass + 1))
        echo "ok - $2"
    else
        fail=$((fail + 1))
        echo "not ok - $2"
        shift 2
        for m in "$@"; do echo "#   $m"; done
    fi
}

# expect_fail NAME SCENE "needle1" "needle2" ... [-- extra run args]
# Passes if the run exits non-zero and stderr contains every needle.
expect_fail() {
    local name=$1 scene=$2
    shift 2
    local needles=()
    while [[ $# -gt 0 && $1 != -- ]]; do
        needles+=("$1")
        shift
    done
    [[ $# -gt 0 ]] && shift
    local err="$DIR/$name.err"
    rm -f "$DIR/$name.h5"
    "$BIN" run "$scene" -o "$DIR/$name.h5" "$@" >"$DIR/$name.out" 2>"$err"
    local rc=$?
    local why=()
    [[ $rc -ne 0 ]] || why+=("exit code 0, expected non-zero")
    for n in "${needles[@]}"; do
        grep -qF -- "$n" "$err" || why+=("stderr lacks '$n'")
    done
    if [[ ${#why[@]} -eq 0 ]]; then
        report ok "$name"
    else
        report fail "$name" "${why[@]}" "stderr: $(head -c 400 "$err")"
    fi
}

expect_ok() {
    local name=$1 scene=$2
    shift 2
    local err="$DIR/$name.err"
    rm -f "$DIR/$name.h5"
    "$BIN" run "$scene" -o "$DIR/$name.h5" "$@" >"$DIR/$name.out" 2>"$err"
    local rc=$?
    if [[ $rc -eq 0 && -s "$DIR/$name.h5" ]]; then
        report ok "$name"
    else
        report fail "$name" "exit code $rc (output file: $([[ -s $DIR/$name.h5 ]] && echo present || echo missing))" \
            "stderr: $(head -c 400 "$err")"
    fi
}

# ---------- positive cases ----------

f="$DIR/valid.ini"
base >"$f"
expect_ok valid_scene "$f"
expect_ok valid_scene_with_set "$f" --set run.seed=7 --set output.fields=overlap
# indentation, CRLF line ends, an inline ';' comment, spaces inside the header brackets: all accepted
f="$DIR/valid_style.ini"
printf '[ model ]\r\n    theta1 = 1e-2   ; chi = 5\r\n\ttheta2=1\r\n[geometry]\r\ntype = free\r\n[run]\r\nt_end = 0.05\r\n' >"$f"
expect_ok valid_scene_style "$f"
f="$DIR/valid_channel.ini"
base_channel >"$f"
expect_ok valid_channel "$f"

# ---------- unknown section ----------
f="$DIR/unknown_section.ini"
{ base; printf '[foo]\nbar = 1\n'; } >"$f"
expect_fail unknown_section "$f" "$f:$(line "$f" '[foo]'):" "[foo]" "known:"
f="$DIR/unknown_empty_section.ini"
{ base; printf '[outputs]\n'; } >"$f"
expect_fail unknown_empty_section "$f" "$f:$(line "$f" '[outputs]'):" "[outputs]"

# ---------- unknown key ----------
f="$DIR/unknown_key.ini"
base | sed 's/^theta1 = 1e-2/thetaa = 1e-2/' >"$f"
expect_fail unknown_key "$f" "$f:$(line "$f" 'thetaa'):" "thetaa" "theta1, theta2"
f="$DIR/key_outside_section.ini"
{ printf 'seed = 3\n'; base; } >"$f"
expect_fail key_outside_section "$f" "$f:1:" "seed"

# ---------- bad numbers ----------
f="$DIR/bad_number.ini"
base | sed 's/^theta1 = 1e-2/theta1 = abc/' >"$f"
expect_fail bad_number "$f" "$f:$(line "$f" 'theta1 = abc'):" "theta1" "'abc'"
f="$DIR/bad_number_trailing.ini"
base | sed 's/^theta2 = 1$/theta2 = 1.5x/' >"$f"
expect_fail bad_number_trailing_junk "$f" "$f:$(line "$f" 'theta2 = 1.5x'):" "theta2" "'1.5x'"
f="$DIR/bad_number_nan.ini"
base | sed 's/^t_end = 0.05/t_end = nan/' >"$f"
expect_fail bad_number_nan "$f" "$f:$(line "$f" 't_end = nan'):" "t_end"
f="$DIR/bad_integer.ini"
{ base; printf '[run]\nmax_cells = 2.5\n'; } >"$f"
expect_fail bad_integer "$f" "$f:$(line "$f" 'max_cells'):" "max_cells"
f="$DIR/bad_seed.ini"
base | sed 's/^t_end = 0.05/t_end = 0.05\nseed = -1/' >"$f"
expect_fail bad_seed_negative "$f" "$f:$(line "$f" 'seed = -1'):" "seed"

# ---------- out of range ----------
f="$DIR/out_of_range.ini"
base | sed 's/^theta2 = 1$/theta2 = -1/' >"$f"
expect_fail out_of_range_negative "$f" "$f:$(line "$f" 'theta2 = -1'):" "theta2" "> 0"
f="$DIR/out_of_range_width.ini"
base_channel | sed 's/^width = 20/width = 3/' >"$f"
expect_fail out_of_range_width "$f" "$f:$(line "$f" 'width = 3'):" "width" ">= 5"
f="$DIR/out_of_range_packing.ini"
{ base_channel; printf '[medium]\nbeta = 0.1\nthickness = 2\npacking = 0.99\n'; } >"$f"
expect_fail out_of_range_packing "$f" "$f:$(line "$f" 'packing'):" "packing" "(0.3, 0.95]"

# ---------- bad enum / boolean / list ----------
f="$DIR/bad_enum.ini"
base | sed 's/^type = free/type = circle/' >"$f"
expect_fail bad_enum "$f" "$f:$(line "$f" 'type = circle'):" "type" "'circle'"
f="$DIR/bad_bool.ini"
base | sed 's/^t_end = 0.05/t_end = 0.05\nallow_unstable_dt = maybe/' >"$f"
expect_fail bad_bool "$f" "$f:$(line "$f" 'allow_unstable_dt'):" "allow_unstable_dt" "'maybe'"
f="$DIR/bad_list.ini"
{ base; printf 'fields = overlap, pressure\n'; } >"$f"
expect_fail bad_field_list "$f" "$f:$(line "$f" 'fields'):" "fields" "pressure"
f="$DIR/bad_integrator.ini"
base | sed 's/^t_end = 0.05/t_end = 0.05\nintegrator = rk99/' >"$f"
expect_fail bad_integrator "$f" "$f:$(line "$f" 'integrator'):" "integrator" "rk99"

# ---------- missing required key ----------
f="$DIR/missing_key.ini"
base | sed '/^theta2/d' >"$f"
expect_fail missing_required_key "$f" "$f: [model] theta2" "required"
f="$DIR/missing_width.ini"
base_channel | sed '/^width/d' >"$f"
expect_fail missing_required_width "$f" "$f: [geometry] width" "required"
f="$DIR/missing_medium_beta.ini"
{ base; printf '[medium]\nradius = 8\n'; } >"$f"
expect_fail missing_medium_beta "$f" "$f: [medium] beta" "required" "line $(line "$f" '[medium]')"

# ---------- duplicate key ----------
f="$DIR/duplicate.ini"
base | sed 's/^theta2 = 1$/theta2 = 1\ntheta1 = 2e-2/' >"$f"
expect_fail duplicate_key "$f" "$f:$(line "$f" 'theta1 = 2e-2'):" "theta1" "duplicate" \
    "line $(line "$f" 'theta1 = 1e-2')"
f="$DIR/duplicate_across.ini"
{ base; printf '[model]\ntheta2 = 3\n'; } >"$f"
expect_fail duplicate_key_repeated_section "$f" "$f:$(line "$f" 'theta2 = 3'):" "theta2" "duplicate"

# ---------- geometry-inconsistent keys ----------
f="$DIR/width_free.ini"
base | sed 's/^type = free/type = free\nwidth = 50/' >"$f"
expect_fail width_with_free "$f" "$f:$(line "$f" 'width = 50'):" "width" "channel"
f="$DIR/stop_L_free.ini"
base | sed 's/^t_end = 0.05/stop_L_chi = 3/' >"$f"
expect_fail stop_L_chi_with_free "$f" "$f:$(line "$f" 'stop_L_chi'):" "stop_L_chi" "channel"
f="$DIR/stop_R_channel.ini"
{ base_channel; printf 'stop_R_chi = 3\n'; } >"$f"
expect_fail stop_R_chi_with_channel "$f" "$f:$(line "$f" 'stop_R_chi'):" "stop_R_chi" "free"
f="$DIR/radius_channel.ini"
{ base_channel; printf '[medium]\nbeta = 0.1\nthickness = 2\nradius = 5\n'; } >"$f"
expect_fail medium_radius_with_channel "$f" "$f:$(line "$f" 'radius = 5'):" "radius" "free"
f="$DIR/thickness_free.ini"
{ base; printf '[medium]\nbeta = 0.1\nradius = 8\nthickness = 2\n'; } >"$f"
expect_fail medium_thickness_with_free "$f" "$f:$(line "$f" 'thickness = 2'):" "thickness" "channel"
f="$DIR/row_free.ini"
{ base; printf '[init]\ncells = row\n'; } >"$f"
expect_fail init_row_with_free "$f" "$f:$(line "$f" 'cells = row'):" "cells"
f="$DIR/block_free.ini"
{ base; printf '[init]\ncells = block\n'; } >"$f"
expect_fail init_block_with_free "$f" "$f:$(line "$f" 'cells = block'):" "cells" "channel"
f="$DIR/depth_row.ini"
{ base_channel; printf '[init]\ncells = row\ndepth = 3\n'; } >"$f"
expect_fail init_depth_without_block "$f" "$f:$(line "$f" 'depth = 3'):" "depth" "cells = block"
f="$DIR/amplitude_default.ini"
{ base_channel; printf '[init]\namplitude = 2\n'; } >"$f"
expect_fail init_amplitude_with_default_row "$f" "$f:$(line "$f" 'amplitude = 2'):" "amplitude" "cells = block"
# chi = 5 a: depth 3 chi = 15 a leaves no row at the troughs of a 14.5 a cosine
f="$DIR/amplitude_deep.ini"
{ base_channel; printf '[init]\ncells = block\namplitude = 14.5\n'; } >"$f"
expect_fail init_amplitude_beyond_depth "$f" "$f:$(line "$f" 'amplitude = 14.5'):" "amplitude" "depth - 1 a = 14 a"
f="$DIR/mode_short.ini"
{ base_channel; printf '[init]\ncells = block\nmode = 6\n'; } >"$f"
expect_fail init_mode_below_4a "$f" "$f:$(line "$f" 'mode = 6'):" "mode" "3.33333 a is below 4 a"
f="$DIR/mode_zero.ini"
{ base_channel; printf '[init]\ncells = block\nmode = 0\n'; } >"$f"
expect_fail init_mode_zero "$f" "$f:$(line "$f" 'mode = 0'):" "mode"
f="$DIR/block_ok.ini"
{ base_channel; printf '[init]\ncells = block\ndepth = 2\namplitude = 1\nmode = 2\n[medium]\nbeta = 0.5\nthickness = 1\n'; } >"$f"
expect_ok init_block_seeded_with_medium "$f"
# slope 2 pi 2 x 2 / 20 = 1.26 > 1
f="$DIR/slope.ini"
{ base_channel; printf '[init]\ncells = block\namplitude = 2\nmode = 2\n'; } >"$f"
expect_fail init_seed_too_steep "$f" "$f:$(line "$f" 'amplitude = 2'):" "amplitude" "slope"
f="$DIR/disc_channel.ini"
{ base_channel; printf '[init]\ncells = disc\n'; } >"$f"
expect_fail init_disc_with_channel "$f" "$f:$(line "$f" 'cells = disc'):" "cells" "free"
f="$DIR/founders_single.ini"
{ base; printf '[init]\nfounders = 5\n'; } >"$f"
expect_fail init_founders_without_disc "$f" "$f:$(line "$f" 'founders = 5'):" "founders" "cells = disc"
f="$DIR/founders_many.ini"
{ base; printf '[init]\ncells = disc\nfounders = 10001\n'; } >"$f"
expect_fail init_founders_too_many "$f" "$f:$(line "$f" 'founders = 10001'):" "founders" "at most 10000"
f="$DIR/disc_stop_inside.ini"
{ base; printf '[init]\ncells = disc\nfounders = 2000\n'; } >"$f"
expect_fail init_disc_stop_inside "$f" "stop_R_chi" "inside the initial disc" -- --set run.stop_R_chi=3
f="$DIR/disc_ok.ini"
{ base; printf '[init]\ncells = disc\nfounders = 19\n[medium]\nbeta = 0.5\nradius = 4\n'; } >"$f"
expect_ok init_disc_with_medium "$f"
f="$DIR/depth_free.ini"
{ base; printf '[init]\ndepth = 3\n'; } >"$f"
expect_fail init_depth_with_free "$f" "$f:$(line "$f" 'depth = 3'):" "depth" "channel"
f="$DIR/thin_medium.ini"
{ base; printf '[medium]\nbeta = 0.1\nradius = 0.3\n'; } >"$f"
expect_fail medium_thinner_than_a_particle "$f" "$f:$(line "$f" 'radius = 0.3'):" "radius"

# ---------- no stop condition ----------
f="$DIR/no_stop.ini"
base | sed 's/^t_end = 0.05/seed = 2/' >"$f"
expect_fail no_stop_condition "$f" "$f:$(line "$f" '[run]'):" "stop condition" "t_end"

# ---------- syntax errors ----------
f="$DIR/syntax.ini"
base | sed 's/^theta2 = 1$/theta2 1/' >"$f"
expect_fail syntax_error_no_equals "$f" "$f:$(line "$f" 'theta2 1'):" "syntax error"
f="$DIR/syntax_header.ini"
base | sed 's/^\[geometry\]/[geometry/' >"$f"
expect_fail syntax_error_header "$f" "$f:$(line "$f" '[geometry'):" "syntax error"

# ---------- missing file ----------
expect_fail missing_file "$DIR/does_not_exist.ini" "$DIR/does_not_exist.ini" "cannot open"

# ---------- overrides ----------
f="$DIR/valid.ini"
expect_fail bad_set_value "$f" "--set model.theta1=abc" "theta1" "'abc'" -- --set model.theta1=abc
expect_fail bad_set_unknown_key "$f" "--set model.thetaa=1" "thetaa" -- --set model.thetaa=1
expect_fail bad_set_unknown_section "$f" "--set modle.theta1=1" "modle" -- --set modle.theta1=1
expect_fail malformed_set_no_equals "$f" "--set model.theta1" "section.key=value" -- --set model.theta1
expect_fail malformed_set_no_dot "$f" "--set theta1=1" "section.key=value" -- --set theta1=1
expect_fail set_geometry_inconsistent "$f" "--set run.stop_L_chi=3" "stop_L_chi" -- --set run.stop_L_chi=3
expect_fail set_enables_medium_missing_radius "$f" "$f: [medium] radius" "required" -- --set medium.beta=0.1

# ---------- runs no machine ends: refused at load, with the estimate that says so ----------

f="$DIR/absurd.ini"
base >"$f"
expect_fail absurd_theta1 "$f" "theta1 = 1e-300" "would not end" "steps" "wall_time" -- --set model.theta1=1e-300
expect_fail absurd_theta2 "$f" "theta2 = 1e+300" "would not end" -- --set model.theta2=1e300
expect_fail absurd_soft "$f" "theta2 = 1e-300" "cells" -- --set model.theta2=1e-300
f="$DIR/absurd_medium.ini"
cp "$(dirname "$0")/../scenes/ci_medium.ini" "$f"
expect_fail absurd_beta_small "$f" "medium beta = 1e-300" "would not end" "steps" -- --set medium.beta=1e-300
# a rigid medium stops the front: a stop at a length is never reached (refused), a t_end still is (accepted:
# the run ends at t_end with the colony where the medium holds it)
sed 's/^t_end = .*/stop_L_chi = 4/' "$f" >"$DIR/absurd_stall.ini"
expect_fail absurd_beta_large "$DIR/absurd_stall.ini" "medium beta = 1e+300" "reaches none of its stop conditions" \
    -- --set medium.beta=1e300
if out=$("$BIN" run "$f" --check --set medium.beta=1e300 2>&1) && grep -q "^estimate: t_end at t = 3 t\*" <<<"$out"; then
    report ok "absurd_beta_large_t_end: a stalled front with t_end = 3 is accepted, estimated to end at t_end"
else
    report fail "absurd_beta_large_t_end" "$(head -c 400 <<<"$out")"
fi
f="$DIR/absurd.ini"
rc_check() { "$BIN" run "$f" --set model.theta1=1e-300 --set run.wall_time=0.5 --no-output -q 2>/dev/null; echo $?; }
rc=$(rc_check)
[[ $rc -eq 75 ]] && report ok "absurd_with_wall_time: accepted and stopped by wall_time (exit 75)" || report fail "absurd_with_wall_time" "exit $rc, expected 75"

# ---------- sizes that pass each key's range but would not fit or not advance (refused up front) ----------
f="$DIR/valid_channel.ini"
expect_fail huge_channel "$f" "--set geometry.width=1e12" "width" "1e+12 particles" "bytes" -- --set geometry.width=1e12
f="$DIR/valid.ini"
expect_fail huge_medium "$f" "--set medium.radius=1e12" "radius" "particles" -- --set medium.beta=1 --set medium.radius=1e12
expect_fail medium_1e300 "$f" "--set medium.radius=1e300" "radius" "particles" -- --set medium.beta=1 --set medium.radius=1e300
expect_fail frame_dt_below_rounding "$f" "--set output.frame_dt=1e-300" "frame_dt" "cannot advance t" -- --set output.frame_dt=1e-300
expect_fail dt_below_rounding "$f" "--set run.dt=1e-300" "[run] dt" "cannot advance t" -- --set run.dt=1e-300
expect_fail series_dt_below_rounding "$f" "--set output.series_dt=1e-30" "series_dt" "cannot advance t" -- --set output.series_dt=1e-30
expect_fail tiny_profile_bins "$f" "--set output.profile_width=1e-9" "profile_width" "bins a frame" -- --set output.profiles=all --set output.profile_width=1e-9 --set run.stop_R_chi=8

echo "$pass passed, $fail failed"
[[ $fail -eq 0 ]]
