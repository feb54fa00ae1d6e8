#!/usr/bin/env bash
# The SIGKILL loop: how often does a run killed at a random moment leave a file that plain HDF5 readers
# cannot read whole? A small colony stores a frame after every step (so flushes, where the window lies,
# are most of its time), is killed with SIGKILL at a random moment, and the file is read with h5dump.
# Each kill is classed as:
#   whole     h5dump reads every dataset and attribute
#   h5clear   h5dump fails with "addr overflow" (metadata written past the end of the allocated space that
#             the superblock records) and `h5clear --increment` repairs it: HDF5's superblock window
#   broken    anything else (then the file and h5dump's message are kept in WORKDIR/broken-N)
#   early     the first frame did not appear within 5 s (not counted)
# Each kill comes at a random moment 0 .. 1 s after the file holds its first frame (its skeleton made and
# flushed): a kill inside the file's creation leaves nothing worth keeping, in any version. The killed file
# is RUN.h5.part (colony renames it to RUN.h5 when a run ends), or RUN.h5 for builds that renamed it when
# it was made.
# usage: bench/kill_loop.sh [KILLS (1000)] [COLONY (build/colony)] [WORKDIR]
set -u
kills=${1:-1000}
colony=${2:-build/colony}
dir=${3:-$(mktemp -d "${TMPDIR:-/tmp}/kill_loop.XXXXXX")}
case $kills in '' | *[!0-9]*) echo "bench/kill_loop.sh: KILLS must be a positive integer, got '$kills'" >&2; exit 2 ;; esac
[ -x "$colony" ] || { echo "bench/kill_loop.sh: $colony is not an executable (build first)" >&2; exit 2; }
command -v h5dump >/dev/null && command -v h5clear >/dev/null || { echo "bench/kill_loop.sh: needs h5dump and h5clear (hdf5-tools)" >&2; exit 2; }
mkdir -p "$dir"
cat >"$dir/tiny.ini" <<'EOF'
; bench/kill_loop.sh: a small colony writing a frame every few steps, killed at random moments
[model]
theta1 = 1e-2
theta2 = 1
[geometry]
type = free
[run]
seed = 3
t_end = 30
[output]
frame_dt = 1e-9
fields = overlap velocity
profiles = all
EOF
whole=0 clear=0 broken=0 early=0
pid=
# a run left behind would go on writing a frame every step until the disk is full: never leave one
stop_run() { [ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; }
trap stop_run EXIT
trap 'stop_run; exit 130' INT TERM
start=$SECONDS
for ((k = 1; k <= kills; k++)); do
  rm -f "$dir/run.h5" "$dir/run.h5.part"
  "$colony" run "$dir/tiny.ini" -o "$dir/run.h5" --force -q >/dev/null 2>&1 &
  pid=$!
  for ((w = 0; w < 500; w++)); do # the first frame is in the file (read without locking: it is being written)
    f="$dir/run.h5"
    [ -f "$f" ] || f="$dir/run.h5.part"
    n=$(HDF5_USE_FILE_LOCKING=FALSE h5dump -H -A 0 -d /frames/offset "$f" 2>/dev/null | grep -m1 DATASPACE |
      sed -n 's/.*SIMPLE { ( \([0-9]*\).*/\1/p')
    [ "${n:-0}" -ge 2 ] && break
    sleep 0.01
  done
  sleep "$(awk -v r=$RANDOM 'BEGIN { printf "%.3f", r / 32768 }')"
  kill -9 $pid 2>/dev/null
  wait $pid 2>/dev/null
  f="$dir/run.h5"
  [ -f "$f" ] || f="$dir/run.h5.part"
  if [ "${n:-0}" -lt 2 ]; then
    early=$((early + 1))
  elif h5dump --enable-error-stack "$f" >/dev/null 2>"$dir/err"; then
    whole=$((whole + 1))
  elif grep -q 'addr overflow' "$dir/err" && h5clear --increment=0 "$f" >/dev/null 2>&1 &&
    h5dump "$f" >/dev/null 2>&1; then
    clear=$((clear + 1))
  else
    broken=$((broken + 1))
    mkdir -p "$dir/broken-$k" && cp "$f" "$dir/err" "$dir/broken-$k/"
  fi
  if [ $((k % 100)) -eq 0 ]; then
    echo "  $k kills: $whole whole, $clear need h5clear, $broken broken, $early early ($((SECONDS - start)) s)" >&2
  fi
done
echo "$kills kills of $colony: $whole read whole, $clear needed h5clear --increment (superblock window), $broken broken, $early without a first frame in 5 s ($((SECONDS - start)) s; work in $dir)"
[ "$broken" -eq 0 ]
