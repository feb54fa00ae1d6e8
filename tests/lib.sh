# Shared by the shell tests: arguments, a fresh work folder, and the TAP-like checks with the closing
# "N passed, M failed" line that CI reads.  Usage, at the top of a test:  source "$(dirname "$0")/lib.sh"
set -u
colony=$1
tmp=${2:-$(mktemp -d)}
rm -rf "$tmp" && mkdir -p "$tmp"
here=$(cd "$(dirname "$0")/.." && pwd)
pass=0 fail=0
# check NAME SHELL-CONDITION
check() { if eval "$2"; then echo "ok - $1"; pass=$((pass + 1)); else echo "not ok - $1"; fail=$((fail + 1)); fi; }
# finish: the closing line, and the exit status
finish() {
  echo "$pass passed, $fail failed"
  [ "$fail" -eq 0 ]
}
