#!/usr/bin/env bash
# colony join: a run killed with SIGKILL (twice), continued from its last frames and joined is, dataset for
# dataset and bit for bit, the file of the uninterrupted run; so is a finished run joined with a branch
# restarted from one of its frames. Parts that are not one chain, and -o naming a part, are refused with
# the earlier output left as it was.
#   usage: tests/test_join.sh path/to/colony [WORKDIR]
source "$(dirname "$0")/lib.sh"
py=/usr/bin/python3
$py -c 'import h5py, numpy' 2>/dev/null || { check "python3 with h5py and numpy (python3-h5py)" false; finish; exit; }
command -v h5dump >/dev/null || { check "h5dump found (install hdf5-tools)" false; finish; exit; }

small_colony "$tmp/run.ini" "t_end = 8" "[output]" "frame_dt = 0.2" "series_dt = 0.05" \
  "fields = overlap velocity generation" "profiles = all"
# same A B: every dataset of B is in A with the same values, and A has no other
cat >"$tmp/same.py" <<'EOF'
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
bad, names = [], []
def visit(n, o):
    if isinstance(o, h5py.Dataset):
        names.append(n)
        if n not in a:
            bad.append("missing " + n)
        else:
            x, y = a[n][()], o[()]
            if not (np.array_equal(x, y) if isinstance(y, np.ndarray) else x == y):
                bad.append(n)
b.visititems(visit)
a.visititems(lambda n, o: bad.append("extra " + n) if isinstance(o, h5py.Dataset) and n not in b else None)
print(f"{len(names)} datasets, {len(a['frames/time'])} frames" + (f"; differ: {bad[:6]}" if bad else ""))
sys.exit(1 if bad else 0)
EOF
# killrun OUT FRAMES ARGS...: run ARGS into OUT, SIGKILL it once it has more than FRAMES frames; the run
# writes OUT.part until it ends, which is moved to OUT here
killrun() {
  local out=$1 want=$2 n=0
  shift 2
  "$colony" run "$@" -o "$out" -q 2>/dev/null &
  local pid=$!
  while kill -0 $pid 2>/dev/null; do
    n=$(h5_frames "$out.part"); n=${n:-0}
    [ "$n" -gt "$want" ] && break
    sleep 0.02
  done
  kill -9 $pid 2>/dev/null
  wait $pid 2>/dev/null
  mv "$out.part" "$out"
}

"$colony" run "$tmp/run.ini" -o "$tmp/whole.h5" -q 2>/dev/null
total=$(( $(h5_frames "$tmp/whole.h5") - 1 ))
check "the uninterrupted run: $total frames" "[ $total -gt 30 ]"

killrun "$tmp/p1.h5" $((total / 3)) "$tmp/run.ini"
killrun "$tmp/p2.h5" 6 --restart "$tmp/p1.h5"
"$colony" run --restart "$tmp/p2.h5" -o "$tmp/p3.h5" -q 2>/dev/null
check "killed twice (frames $(($(h5_frames "$tmp/p1.h5") - 1)) and $(($(h5_frames "$tmp/p2.h5") - 1)) of its parts), the run ends on the third part" \
  "[ $? -eq 0 ] && [ \$(h5dump -d /run/status '$tmp/p3.h5' | grep -c t_end) -ge 1 ]"
"$colony" join "$tmp/p1.h5" "$tmp/p2.h5" "$tmp/p3.h5" -o "$tmp/joined.h5" 2>"$tmp/join.err"
check "colony join of the three parts succeeds ($(cat "$tmp/join.err"))" "[ $? -eq 0 ]"
msg=$($py "$tmp/same.py" "$tmp/joined.h5" "$tmp/whole.h5")
check "the joined file is the uninterrupted run's, every dataset bit for bit ($msg)" \
  "$py '$tmp/same.py' '$tmp/joined.h5' '$tmp/whole.h5' >/dev/null"
# a kill inside a flush can leave rows extended but never written (zeros) at the end of /series and
# /divisions (seen once in CI): the join ends a part's rows where their order breaks
cp "$tmp/p2.h5" "$tmp/p2z.h5"
$py -c "
import h5py
f = h5py.File('$tmp/p2z.h5', 'r+')
for g in ('series', 'divisions'):
    for d in f[g].values():
        if isinstance(d, h5py.Dataset) and d.maxshape[0] is None:
            d.resize(d.shape[0] + 3, axis=0)
"
"$colony" join "$tmp/p1.h5" "$tmp/p2z.h5" "$tmp/p3.h5" -o "$tmp/joinedz.h5" 2>/dev/null
msg=$($py "$tmp/same.py" "$tmp/joinedz.h5" "$tmp/whole.h5")
check "a part ending in 3 unwritten (zero) rows of /series and /divisions joins into the same file ($msg)" \
  "$py '$tmp/same.py' '$tmp/joinedz.h5' '$tmp/whole.h5' >/dev/null"

k=$((total / 2))
"$colony" run --restart "$tmp/whole.h5" --frame $k -o "$tmp/branch.h5" -q 2>/dev/null
"$colony" join "$tmp/whole.h5" "$tmp/branch.h5" -o "$tmp/joined2.h5" 2>/dev/null
msg=$($py "$tmp/same.py" "$tmp/joined2.h5" "$tmp/whole.h5")
check "a finished run joined with its restart from frame $k is the run again ($msg)" \
  "$py '$tmp/same.py' '$tmp/joined2.h5' '$tmp/whole.h5' >/dev/null"

"$colony" run "$tmp/run.ini" --set run.seed=4 --set run.t_end=1 -o "$tmp/other.h5" -q 2>/dev/null
cp "$tmp/joined.h5" "$tmp/keep.h5"
"$colony" join "$tmp/p1.h5" "$tmp/other.h5" -o "$tmp/joined.h5" --force 2>"$tmp/bad.err"
st=$?
check "parts of different runs: exit 2 (bad input) naming why ($(head -c 160 "$tmp/bad.err"))" \
  "[ $st -eq 2 ] && grep -q 'not a continuation' '$tmp/bad.err'"
check "... and the earlier output is left as it was, no .part behind" \
  "cmp -s '$tmp/joined.h5' '$tmp/keep.h5' && [ ! -e '$tmp/joined.h5.part' ]"
"$colony" join "$tmp/p2.h5" "$tmp/p1.h5" -o "$tmp/rev.h5" 2>/dev/null
check "parts out of order: exit 2 (bad input), no output" "[ $? -eq 2 ] && [ ! -e '$tmp/rev.h5' ]"
"$colony" join "$tmp/p1.h5" "$tmp/p2.h5" -o "$tmp/p2.h5" 2>/dev/null
check "-o naming a part: exit 2, the part intact" "[ $? -eq 2 ] && h5dump -H '$tmp/p2.h5' >/dev/null 2>&1"
ln -sf "$tmp/p1.h5" "$tmp/link.h5"
"$colony" join "$tmp/p1.h5" "$tmp/p2.h5" -o "$tmp/link.h5" 2>/dev/null
check "... also through a symlink to it" "[ $? -eq 2 ]"
"$colony" join "$tmp/p1.h5" 2>/dev/null
check "no -o: exit 2" "[ $? -eq 2 ]"
check "colony join --help exits 0" "'$colony' join --help | grep -q 'RESTART.h5'"
# colony run --restart RUN.h5 --append: RUN.h5 extended in place, as one uninterrupted run's file (its datasets; its
# scene attributes record the overrides); a kill during the continuation leaves RUN.h5 byte for byte as it was, and the
# next --append joins the killed continuation's frames first and completes it; --json says what happened; /run keeps the wall time, the parts, the host and machine
"$colony" run "$tmp/run.ini" -o "$tmp/ap.h5" --set run.t_end=3 -q 2>/dev/null
cp "$tmp/ap.h5" "$tmp/ap.copy"
"$colony" run --restart "$tmp/ap.h5" --append --set run.t_end=8 -q 2>/dev/null &
pid=$!
for _ in $(seq 400); do n=$(h5_frames "$tmp/ap.h5.append.h5.part"); [ "${n:-0}" -gt 3 ] && break; sleep 0.02; done
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
check "a kill during --append (continuation at ${n:-0} frames): RUN.h5 byte for byte as it was" "cmp -s '$tmp/ap.h5' '$tmp/ap.copy'"
"$colony" run --restart "$tmp/ap.h5" --append --set run.t_end=8 --json > "$tmp/ap.json" 2>"$tmp/ap.err"; st=$?
msg=$($py "$tmp/same.py" "$tmp/ap.h5" "$tmp/whole.h5")
check "the next --append (exit $st) completes it: the uninterrupted run's datasets ($msg), no file left beside it" \
  "[ $st -eq 0 ] && $py '$tmp/same.py' '$tmp/ap.h5' '$tmp/whole.h5' >/dev/null && grep -q 'joining .*ap.h5.append.h5.part, the continuation a killed --append left' '$tmp/ap.err' && [ -z \"\$(ls '$tmp' | grep '^ap.h5.append')\" ]"
check "--json: the file, status t_end, exit 0, appended, t_final within a step past 8 ($(head -c 160 "$tmp/ap.json"))" "$py - <<PY
import json, sys
j = json.load(open('$tmp/ap.json'))
sys.exit(0 if j['file'].endswith('ap.h5') and j['status'] == 't_end' and j['exit'] == 0 and j['appended'] and 0 <= j['t_final'] - 8 <= j['dt'] and j['units']['wall_s'] == 's' else 1)
PY"
check "/run keeps wall_s > 0, parts = 3 (RUN.h5, the killed continuation joined first, the last), host and machine" "$py - <<PY
import sys, h5py
a = h5py.File('$tmp/ap.h5')['run'].attrs
sys.exit(0 if a['wall_s'] > 0 and a['parts'] == 3 and a['host'] and 'cores' in a['machine'] and a['started'].endswith('Z') else 1)
PY"
"$colony" run --restart "$tmp/ap.h5" --append -o "$tmp/x.h5" 2>"$tmp/e"; st=$?
cp "$tmp/ap.h5" "$tmp/ap2.h5.part"
"$colony" run --restart "$tmp/ap2.h5.part" --append 2>>"$tmp/e"; st2=$?
check "--append with -o, and of a killed run's .part: exit 2 ($st, $st2), saying why" \
  "[ $st -eq 2 ] && [ $st2 -eq 2 ] && grep -q 'not both' '$tmp/e' && grep -q 'rename it' '$tmp/e'"
# a continuation that fails is not joined: RUN.h5 keeps its good end, the failed one is kept beside it
cp "$tmp/ap.h5" "$tmp/apf.h5"
cp "$tmp/apf.h5" "$tmp/apf.copy"
"$colony" run --restart "$tmp/apf.h5" --append --set run.t_end=40 --set run.stop_R_chi=1000 --set run.integrator=euler \
  --set run.dt=0.9 --set run.allow_unstable_dt=true -q 2>"$tmp/apf.err"; st=$?
check "a failing continuation (exit $st): RUN.h5 byte for byte as it was, the failed one kept as RUN.h5.append.failed.h5" \
  "[ $st -eq 1 ] && cmp -s '$tmp/apf.h5' '$tmp/apf.copy' && [ -s '$tmp/apf.h5.append.failed.h5' ] && grep -q 'is as it was' '$tmp/apf.err'"
echo "not colony's" > "$tmp/notes.mp4"
"$colony" run --restart "$tmp/apf.h5" --append --set run.t_end=9 --movie "$tmp/notes.mp4" -q 2>"$tmp/e"; st=$?
check "--append keeps the rules of every output: a movie in the way that is not colony's is refused (exit $st)" \
  "[ $st -eq 2 ] && grep -q \"not colony's\" '$tmp/notes.mp4' && cmp -s '$tmp/apf.h5' '$tmp/apf.copy'"
finish
