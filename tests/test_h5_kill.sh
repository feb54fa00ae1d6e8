#!/usr/bin/env bash
# A run killed with SIGKILL leaves an HDF5 file that h5dump (and h5py) can read, with every complete frame:
# start a long free-colony run, wait until it has stored >= 3 frames, kill -9 it, then check the file.
#   usage: tests/test_h5_kill.sh path/to/colony [WORKDIR]
# A kill can land anywhere (between frames, inside a frame's writes, inside a flush), so this is repeated
# ROUNDS times (default 4), each killing at a different moment after the third frame.
# Needs h5dump (Debian hdf5-tools); also reads the file with h5py when a python3 with h5py is found. The
# run writes OUT.part and renames it when it ends, so the killed file is OUT.part. A kill inside a flush
# used to leave "addr overflow" on reads (HDF5 1.10 writes the superblock last); the writer's file driver
# now writes it first and journals each flush (h5/vfd.c), so any unreadable dataset fails here once colony
# has read the file (bench/kill_loop.sh: 1000 kills; bench/kill_restart.sh: 200 with restarts).
# Prints one line per check and "N passed, M failed" at the end; exit status 1 on any failure.
set -u

COLONY=${1:?usage: $0 path/to/colony [WORKDIR]}
ROUNDS=${ROUNDS:-4}
pass=0
fail=0
check() { # check MESSAGE STATUS (0 = pass)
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
    [ "$fail" -eq 0 ] && exit 0
    exit 1
}

command -v h5dump >/dev/null || { check "h5dump found (install hdf5-tools)" 1; finish; }
[ -x "$COLONY" ] || { check "$COLONY is an executable" 1; finish; }

if [ -n "${2:-}" ]; then
    dir=$2
    rm -rf "$dir" && mkdir -p "$dir" || { check "create $dir" 1; finish; }
else
    dir=$(mktemp -d "${TMPDIR:-/tmp}/test_h5_kill.XXXXXX")
fi
pid=
cleanup() {
    if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then
        kill -9 "$pid" 2>/dev/null
        wait "$pid" 2>/dev/null
    fi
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

py=
for p in python3 /usr/bin/python3; do
    if command -v "$p" >/dev/null && "$p" -c 'import h5py, numpy' 2>/dev/null; then
        py=$p
        break
    fi
done
cat >"$dir/check.py" <<'EOF'
# Open the killed file plainly and read every complete frame.
import sys
import h5py
import numpy as np
with h5py.File(sys.argv[1], "r") as f:
    t, off, n = f["frames/time"][:], f["frames/offset"][:], f["frames/n"][:]
    T = min(len(t), len(off) - 1)
    assert T >= 3, f"only {T} complete frames"
    assert off[0] == 0 and np.all(np.diff(off[:T + 1]) == n[:T]), "offsets disagree with /frames/n"
    for k in range(T):
        a, b = off[k], off[k + 1]
        r, p, o = f["cells/radius"][a:b], f["cells/position"][a:b], f["cells/overlap"][a:b]
        assert len(r) == n[k] and p.shape == (n[k], 2) and len(o) == n[k], f"frame {k} short"
        assert np.all(r > 0) and np.all(np.isfinite(p)) and np.all(np.isfinite(o)), f"frame {k} garbage"
    po = f["profiles/offset"][:]
    assert po[0] == 0 and np.all(np.diff(po) >= 0), "profile offsets"
    for name in ("time", "id", "parent", "generation", "position"):
        f["divisions/" + name][:]
    status = f["run/status"][()]
    assert status.rstrip(b"\0") == b"running", status
print(f"h5py read {T} complete frames, {off[T]} cell rows")
EOF

# rows of a dataset (its first dimension), from h5dump's header; empty on failure
rows() { # rows FILE DATASET
    h5dump -H -A 0 -d "$2" "$1" 2>/dev/null | grep -m1 'DATASPACE' | sed -n 's/.*SIMPLE { ( \([0-9]*\).*/\1/p'
}
# all values of a 1-D dataset, one per line
values() { # values FILE DATASET
    h5dump -A 0 -y -w 0 -d "$2" "$1" 2>/dev/null | awk '/DATA {/ {on = 1; next} on && /}/ {on = 0} on' |
        tr ',' '\n' | tr -d ' ' | grep -v '^$'
}

# One round: start the run, wait for >= 3 frames, wait DELAY seconds more, kill -9, check the file.
round() { # round TAG DELAY
    local tag=$1 delay=$2 final="$dir/$1.h5" out="$dir/$1.h5.part" # a run writes OUT.part, renamed when it ends
    "$COLONY" run "$dir/kill.ini" -o "$final" --quiet >"$dir/$tag.stdout" 2>"$dir/$tag.stderr" &
    pid=$!

    # Polling reads the file while the writer holds it: HDF5 locks the files it writes, so the reader
    # opts out of locking (HDF5_USE_FILE_LOCKING=FALSE) and may see a half-written state: it just retries.
    local nt=0 n deadline=$((SECONDS + 60))
    while [ $SECONDS -lt $deadline ] && kill -0 "$pid" 2>/dev/null; do
        if [ -f "$out" ]; then
            n=$(HDF5_USE_FILE_LOCKING=FALSE rows "$out" /frames/time)
            if [ -n "$n" ] && [ "$n" -ge 3 ]; then
                nt=$n
                break
            fi
        fi
        sleep 0.05
    done
    [ "$nt" -ge 3 ] && sleep "$delay"
    local alive=0
    kill -0 "$pid" 2>/dev/null && alive=1
    check "[$tag] the run was still running after >= 3 frames (saw $nt within 60 s) + ${delay} s" \
        $([ "$alive" -eq 1 ] && [ "$nt" -ge 3 ]; echo $?)
    kill -9 "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    local status=$?
    pid=
    check "[$tag] the run died of SIGKILL (exit status $status = 128 + 9)" $([ "$status" -eq 137 ]; echo $?)
    check "[$tag] the killed run left its file as OUT.part, and no OUT" $([ -f "$out" ] && [ ! -e "$final" ]; echo $?)

    # From here on the file is read as a user would, with the usual locking, after colony has read it once
    # (a kill inside a flush leaves its journal, which colony's first read completes: the window case below)
    "$COLONY" analyze "$out" front >/dev/null 2>&1
    h5dump -H "$out" >"$dir/$tag.header" 2>"$dir/$tag.h5dump_header.err"
    check "[$tag] h5dump -H reads the killed file" $?
    h5dump --enable-error-stack "$out" >/dev/null 2>"$dir/$tag.h5dump_all.err"
    local rc=$?
    check "[$tag] h5dump reads every dataset of the killed file$([ $rc -ne 0 ] && echo ": $(grep -m1 -i -E 'error|overflow' "$dir/$tag.h5dump_all.err")")" $rc

    local T K M last
    T=$(rows "$out" /frames/time)
    K=$(rows "$out" /frames/offset)
    M=$(rows "$out" /cells/radius)
    T=${T:-0} K=${K:-0} M=${M:-0}
    check "[$tag] /frames/time has >= 3 entries (T = $T)" $([ "$T" -ge 3 ]; echo $?)
    check "[$tag] len(/frames/offset) = $K is T+1 (last frame complete) or T (killed inside a frame)" \
        $([ "$K" -eq $((T + 1)) ] || [ "$K" -eq "$T" ]; echo $?)
    local -a off fn
    mapfile -t off < <(values "$out" /frames/offset)
    mapfile -t fn < <(values "$out" /frames/n)
    last=${off[$((${#off[@]} - 1))]:-x}
    check "[$tag] /frames/offset reads back (${#off[@]} values of $K), offset[0] = ${off[0]:-x}" \
        $([ "${#off[@]}" -eq "$K" ] && [ "$K" -gt 0 ] && [ "${off[0]:-x}" = 0 ]; echo $?)
    check "[$tag] last offset $last <= len(/cells/radius) = $M" \
        $([ "$last" != x ] && [ "$last" -le "$M" ]; echo $?)
    local ok=0 k
    [ "${#off[@]}" -ge 2 ] || ok=1
    for ((k = 0; k + 1 < ${#off[@]}; k++)); do
        [ "$((off[k + 1] - off[k]))" -eq "${fn[$k]:--1}" ] || ok=1
    done
    check "[$tag] offset[k+1] - offset[k] = /frames/n[k] for every complete frame" $ok
    local d r
    for d in /cells/position /cells/type /cells/id /cells/clone /cells/overlap; do
        r=$(rows "$out" "$d")
        check "[$tag] $d has >= offset[-1] rows (${r:-none} >= $last)" \
            $([ -n "$r" ] && [ "$last" != x ] && [ "$r" -ge "$last" ]; echo $?)
    done
    local P
    P=$(rows "$out" /profiles/offset)
    check "[$tag] /profiles/offset has T or T+1 entries (${P:-none})" \
        $([ "${P:-0}" -eq "$T" ] || [ "${P:-0}" -eq $((T + 1)) ]; echo $?)
    h5dump -A 0 -d /run/status "$out" 2>/dev/null | grep -q '"running"'
    check "[$tag] /run/status still says \"running\"" $?

    if [ -n "$py" ]; then
        local msg
        msg=$("$py" "$dir/check.py" "$out" 2>&1 | tail -1)
        check "[$tag] h5py opens the killed file and reads every complete frame: $msg" \
            $("$py" "$dir/check.py" "$out" >/dev/null 2>&1; echo $?)
    else
        echo "SKIP: [$tag] no python3 with h5py"
    fi
}

for ((r = 0; r < ROUNDS; r++)); do
    round "kill$r" "$(awk -v r="$r" 'BEGIN { print r * 0.3 }')"
done

# Inside the window, deterministically: the file driver's fault injection (h5/vfd.c) kills the run in
# the middle of its Nth flush, with the superblock and half the flush's metadata written in place and the rest
# not (this driver's order: the whole flush is journalled past the end of the file first), or between the
# metadata and the superblock (HDF5's own order, COLONY_FAULT_HDF5_ORDER=1, no journal). In this driver's
# order the file ends in the journal, which colony's next read of the file (here a restart or an analysis)
# replays and cuts off: then h5dump reads every dataset (before it, a file half old and half new may not
# read: "wrong B-tree signature", 1 in 200 random kills of bench/kill_restart.sh). HDF5's order must show the
# window (readers fail with "addr overflow": the test can see it).
journal_at_end() { [ "$(tail -c 40 "$1" | head -c 8 | tr -d '\000')" = colJRNL1 ]; }
for N in 3 5 8 13 21 34; do
    for order in 0 1; do
        f="$dir/window$N.$order.h5"
        (COLONY_FAULT_KILL_FLUSH=$N COLONY_FAULT_HDF5_ORDER=$order "$COLONY" run "$dir/kill.ini" -o "$f" --quiet) 2>/dev/null
        st=$?
        if [ "$order" -eq 0 ]; then
            h5dump --enable-error-stack "$f.part" >/dev/null 2>&1
            before=$?
            journal_at_end "$f.part"
            jr=$?
            if [ "$N" -lt 8 ]; then # the first flushes make the skeleton and frame 0: no restart point yet
                "$COLONY" analyze "$f.part" front >/dev/null 2>"$dir/window.rerr"
            else
                "$COLONY" run --restart "$f.part" -o "$dir/window$N.restart.h5" --set run.t_end=0.5 --quiet 2>"$dir/window.rerr"
                rs=$?
            fi
            h5dump --enable-error-stack "$f.part" >/dev/null 2>"$dir/window.err"
            rc=$?
            check "[window] killed inside flush $N, half its metadata in place (exit $st), the journal at the end ($jr): colony's next read completes it, h5dump reads every dataset (before: exit $before)" \
                $([ "$st" -eq 137 ] && [ "$jr" -eq 0 ] && ! journal_at_end "$f.part" && [ "$rc" -eq 0 ]; echo $?)
            [ "$N" -lt 8 ] && continue
            check "[window] ... and it restarts $(head -c 300 "$dir/window.rerr")" "$rs"
        else
            h5dump --enable-error-stack "$f.part" >/dev/null 2>"$dir/window.err"
            rc=$?
            over=$(grep -c 'addr overflow' "$dir/window.err")
            check "[window] killed inside flush $N in HDF5's order, metadata before the superblock: the window shows ($over addr overflows)" \
                $([ "$st" -eq 137 ] && [ "$rc" -ne 0 ] && [ "$over" -gt 0 ]; echo $?)
        fi
    done
done
finish
