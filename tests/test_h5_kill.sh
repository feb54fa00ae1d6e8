#!/usr/bin/env bash
# A run killed with SIGKILL leaves an HDF5 file that h5dump (and h5py) can read, with every complete frame:
# start a long free-colony run, wait until it has stored >= 3 frames, kill -9 it, then check the file.
#   usage: tests/test_h5_kill.sh path/to/colony
# Needs h5dump (Debian hdf5-tools); uses h5py too when a python3 with h5py is found.
# Prints one line per check and "N passed, M failed" at the end; exit status 1 on any failure.
set -u

COLONY=${1:?usage: $0 path/to/colony}
pass=0
fail=0
check() { # check NAME CONDITION-STATUS
    if [ "$2" -eq 0 ]; then
        echo "PASS: $1"
        pass=$((pass + 1))
    else
        echo "FAIL: $1"
        fail=$((fail + 1))
    fi
}
finish() {
    echo "$pass passed, $fail failed"
    [ "$fail" -eq 0 ]
    exit $?
}

command -v h5dump >/dev/null || { echo "FAIL: h5dump not found (install hdf5-tools)"; fail=1; finish; }
[ -x "$COLONY" ] || { echo "FAIL: $COLONY is not an executable"; fail=1; finish; }

dir=$(mktemp -d "${TMPDIR:-/tmp}/test_h5_kill.XXXXXX")
pid=
cleanup() {
    if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null; fi
    rm -rf "$dir"
}
trap cleanup EXIT

cat >"$dir/kill.ini" <<'EOF'
; test_h5_kill.sh: a free colony that would run for a long time (it is killed after a few frames)
[model]
theta1 = 1e-2
theta2 = 1

[geometry]
type = free

[run]
seed = 3
t_end = 1000

[output]
frame_dt = 0.1
fields = overlap
profiles = all
EOF
out="$dir/out.h5"

# rows of a dataset (first dimension), from h5dump's header; empty on failure
rows() { # rows FILE DATASET
    h5dump -H -A 0 -d "$2" "$1" 2>/dev/null | grep -m1 'DATASPACE' | sed -n 's/.*SIMPLE { ( \([0-9]*\).*/\1/p'
}
# all values of a 1-D dataset, one per line
values() { # values FILE DATASET
    h5dump -A 0 -y -w 0 -d "$2" "$1" 2>/dev/null | awk '/DATA {/ {on = 1; next} on && /}/ {on = 0} on' |
        tr ',' '\n' | tr -d ' ' | grep -v '^$'
}

"$COLONY" run "$dir/kill.ini" -o "$out" --quiet >"$dir/stdout" 2>"$dir/stderr" &
pid=$!

# Poll while the writer holds the file: HDF5 1.10 locks files it writes, so the reader opts out of locking.
nt=0
deadline=$((SECONDS + 60))
while [ $SECONDS -lt $deadline ]; do
    if ! kill -0 "$pid" 2>/dev/null; then break; fi
    if [ -f "$out" ]; then
        n=$(HDF5_USE_FILE_LOCKING=FALSE rows "$out" /frames/time)
        if [ -n "$n" ] && [ "$n" -ge 3 ]; then
            nt=$n
            break
        fi
    fi
    sleep 0.05
done
alive=1
kill -0 "$pid" 2>/dev/null || alive=0
check "the run was still running when it had >= 3 frames (saw $nt within 60 s)" $([ "$alive" -eq 1 ] && [ "$nt" -ge 3 ]; echo $?)
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
status=$?
pid=
check "the run died of SIGKILL (exit status $status = 128 + 9)" $([ "$status" -eq 137 ]; echo $?)

# From here on the file is read exactly as a user would, with locking as usual.
h5dump -H "$out" >"$dir/header.txt" 2>"$dir/h5dump.err"
check "h5dump -H reads the killed file" $?
h5dump "$out" >/dev/null 2>"$dir/h5dump_all.err"
check "h5dump reads every dataset of the killed file" $?

T=$(rows "$out" /frames/time)
K=$(rows "$out" /frames/offset)
M=$(rows "$out" /cells/radius)
T=${T:-0} K=${K:-0} M=${M:-0}
check "/frames/time has >= 3 entries (T = $T)" $([ "$T" -ge 3 ]; echo $?)
check "len(/frames/offset) = $K is T+1 (last frame complete) or T (killed inside a frame)" \
    $([ "$K" -eq $((T + 1)) ] || [ "$K" -eq "$T" ]; echo $?)
mapfile -t off < <(values "$out" /frames/offset)
last=${off[$((${#off[@]} - 1))]:-x}
check "/frames/offset read back (${#off[@]} values of $K), offset[0] = ${off[0]:-x}" \
    $([ "${#off[@]}" -eq "$K" ] && [ "${off[0]:-x}" = 0 ]; echo $?)
check "last offset $last <= len(/cells/radius) = $M" $([ "$last" != x ] && [ "$last" -le "$M" ]; echo $?)
mapfile -t fn < <(values "$out" /frames/n)
ok=0
for ((k = 0; k + 1 < ${#off[@]}; k++)); do
    [ "$((off[k + 1] - off[k]))" -eq "${fn[$k]:--1}" ] || ok=1
done
check "offset[k+1] - offset[k] = /frames/n[k] for every complete frame" $ok
for d in /cells/position /cells/type /cells/id /cells/clone /cells/overlap; do
    r=$(rows "$out" "$d")
    check "$d has >= offset[-1] rows (${r:-none} >= $last)" $([ -n "$r" ] && [ "$r" -ge "$last" ]; echo $?)
done
P=$(rows "$out" /profiles/offset)
check "/profiles/offset has T or T+1 entries ($P)" $([ "${P:-0}" -eq "$T" ] || [ "${P:-0}" -eq $((T + 1)) ]; echo $?)
grep -q '"running"' < <(h5dump -A 0 -d /run/status "$out" 2>/dev/null)
check "/run/status still says \"running\"" $?

# h5py, when available: opens plainly and reads every complete frame
py=
for p in python3 /usr/bin/python3; do
    if command -v "$p" >/dev/null && "$p" -c 'import h5py' 2>/dev/null; then py=$p; break; fi
done
if [ -n "$py" ]; then
    "$py" - "$out" <<'EOF'
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r") as f:
    t, off, n = f["frames/time"][:], f["frames/offset"][:], f["frames/n"][:]
    T = min(len(t), len(off) - 1)
    assert T >= 3, T
    assert np.all(np.diff(off[:T + 1]) == n[:T]), "offsets disagree with n"
    for k in range(T):
        a, b = off[k], off[k + 1]
        r, p = f["cells/radius"][a:b], f["cells/position"][a:b]
        assert len(r) == n[k] and p.shape == (n[k], 2), k
        assert np.all(r > 0) and np.all(np.isfinite(p)), k
    print(f"h5py read {T} complete frames, {off[T]} cell rows")
EOF
    check "h5py opens the killed file and reads every complete frame" $?
else
    echo "SKIP: no python3 with h5py"
fi

finish
