#!/usr/bin/env bash
# Two builds of colony, the same files: every shipped scene (scenes/*.ini) run by both, cut at --cells active
# cells (run.max_cells, a deterministic stop) so that the long ones end in seconds, and the files compared
# with tests/h5compare.py (every dataset and attribute, bit for bit); then a restart of each run from its
# middle frame by both, compared the same way. A check that a change of the code changes nothing a user gets.
# With --sweeps, also every CI sweep (scenes/ci_*.sweep) by colony sweep --jobs 2 --threads 1, run file by run file.
# usage: scripts/same_files.sh OLD_COLONY NEW_COLONY [--cells N] [--threads T] [--out DIR] [--sweeps]
set -uo pipefail
case ${1:-} in -h | --help) sed -n 2,7p "$0"; exit 0 ;; esac
if [ $# -lt 2 ] || [ ! -x "$1" ] || [ ! -x "$2" ]; then
  echo "same_files.sh: give two colony programs, OLD and NEW (see --help)" >&2
  exit 2
fi
old=$1 new=$2; shift 2
cells=3000 threads=2 out=${TMPDIR:-/tmp}/same_files sweeps=0
while [ $# -gt 0 ]; do
  case $1 in
    --cells) cells=$2; shift 2;;
    --threads) threads=$2; shift 2;;
    --out) out=$2; shift 2;;
    --sweeps) sweeps=1; shift;;
    -h|--help) sed -n 2,6p "$0"; exit 0;;
    *) echo "same_files.sh: unknown option $1" >&2; exit 2;;
  esac
done
src=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$out"; mkdir -p "$out/old" "$out/new" "$out/w"
py() { /usr/bin/python3 -c "import h5py, sys; f = h5py.File(sys.argv[1], 'r'); $1" "$2"; }
# run BUILD (old|new) with ARGS... writing $out/w/NAME, then keep it as $out/BUILD/NAME: both builds write the
# same path, which a run stores (a restart's scene is named after its file)
run_as() {
  local v=$1 name=$2; shift 2
  local exe=$old; [ "$v" = new ] && exe=$new
  "$exe" run "$@" --threads "$threads" -o "$out/w/$name" -q --no-xdmf 2> "$out/$v/$name.err"
  echo $? > "$out/$v/$name.rc"
  [ -f "$out/w/$name" ] && mv "$out/w/$name" "$out/$v/$name"
}
fail=0 n=0
for sc in "$src"/scenes/*.ini; do
  b=$(basename "$sc" .ini)
  n=$((n + 1))
  for v in old new; do run_as $v "$b.h5" "$sc" --set run.max_cells=$cells; done
  if ! cmp -s "$out/old/$b.h5.rc" "$out/new/$b.h5.rc"; then
    echo "DIFFER $b: exit $(cat "$out/old/$b.h5.rc") vs $(cat "$out/new/$b.h5.rc")"; fail=1; continue
  fi
  if [ ! -f "$out/old/$b.h5" ]; then echo "same   $b (no file: exit $(cat "$out/old/$b.h5.rc"))"; continue; fi
  if /usr/bin/python3 "$src/tests/h5compare.py" "$out/old/$b.h5" "$out/new/$b.h5" > "$out/$b.cmp" 2>&1; then
    echo "same   $b ($(py "print(len(f['frames/time']), 'frames,', f['run/status'][()].decode())" "$out/new/$b.h5"))"
  else
    echo "DIFFER $b: $(head -3 "$out/$b.cmp" | tr '\n' ' ')"; fail=1; continue
  fi
  k=$(( $(py "print(len(f['frames/time']))" "$out/new/$b.h5") / 2 ))
  for v in old new; do
    cp "$out/$v/$b.h5" "$out/w/$b.h5"
    run_as $v "$b.r.h5" --restart "$out/w/$b.h5" --frame $k
    rm -f "$out/w/$b.h5"
  done
  if /usr/bin/python3 "$src/tests/h5compare.py" "$out/old/$b.r.h5" "$out/new/$b.r.h5" > "$out/$b.r.cmp" 2>&1; then
    echo "same   $b restarted from frame $k"
  else
    echo "DIFFER $b restarted from frame $k: $(head -3 "$out/$b.r.cmp" | tr '\n' ' ')"; fail=1
  fi
done
nsw=0 nruns=0
if [ $sweeps = 1 ]; then
  for sw in "$src"/scenes/ci_*.sweep; do
    b=$(basename "$sw" .sweep)
    nsw=$((nsw + 1))
    for v in old new; do
      exe=$old; [ "$v" = new ] && exe=$new
      rm -rf "$out/w/$b"
      "$exe" sweep "$sw" -o "$out/w/$b" --jobs 2 --threads 1 > "$out/$v/$b.sweep.log" 2>&1
      rm -rf "$out/$v/$b"; mv "$out/w/$b" "$out/$v/$b"
    done
    bad=0 k=0
    for f in "$out/old/$b/runs/"*.h5; do
      k=$((k + 1))
      /usr/bin/python3 "$src/tests/h5compare.py" "$f" "$out/new/$b/runs/$(basename "$f")" > "$out/$b.cmp" 2>&1 ||
        { bad=1; echo "DIFFER $b/$(basename "$f"): $(head -2 "$out/$b.cmp" | tr '\n' ' ')"; }
    done
    nruns=$((nruns + k))
    [ $bad = 0 ] && echo "same   $b ($k runs)" || fail=1
  done
fi
echo "$n scenes$([ $sweeps = 1 ] && echo " and $nsw sweeps ($nruns runs)"): $([ $fail = 0 ] && echo 'every file identical' || echo 'some differ')"
exit $fail
