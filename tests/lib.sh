# Shared by the shell tests: arguments, a fresh work folder, and the TAP-like checks with the closing
# "N passed, M failed" line that CI reads.  Usage, at the top of a test:  source "$(dirname "$0")/lib.sh"
set -u
colony=$1
tmp=${2:-$(mktemp -d)}
# a mount an earlier, killed run of a test left inside its folder (test_nothing_lost's tmpfs) would stop rm
awk -v t="$tmp/" 'index($2, t) == 1 { print $2 }' /proc/mounts 2>/dev/null | while read -r m; do umount "$m"; done
rm -rf "$tmp" && mkdir -p "$tmp"
here=$(cd "$(dirname "$0")/.." && pwd)
pass=0 fail=0
# check NAME SHELL-CONDITION
check() { if eval "$2"; then echo "ok - $1"; pass=$((pass + 1)); else echo "not ok - $1"; fail=$((fail + 1)); fi; }
# small_colony FILE [LINE...]: the tests' small free colony (Theta1 = 1e-2, Theta2 = 1, seed 3; [run] open), then LINEs
small_colony() {
  local f=$1
  shift
  printf '; a small free colony for %s\n[model]\ntheta1 = 1e-2\ntheta2 = 1\n[geometry]\ntype = free\n[run]\nseed = 3\n' \
    "$(basename "$0")" >"$f"
  printf '%s\n' "$@" >>"$f"
}
# h5_frames FILE: rows of /frames/offset (complete frames + 1) of a run file, read without locking: it may be
# being written (HDF5 locks what it writes); empty when unreadable
h5_frames() { HDF5_USE_FILE_LOCKING=FALSE h5dump -H -A 0 -d /frames/offset "$1" 2>/dev/null | grep -m1 DATASPACE | sed -n 's/.*SIMPLE { ( \([0-9]*\).*/\1/p'; }
# finish: the closing line, and the exit status
finish() {
  echo "$pass passed, $fail failed"
  [ "$fail" -eq 0 ]
}
