#!/usr/bin/env bash
# The key section of scenes/README.md, between the lines "<!-- keys:begin ..." and "<!-- keys:end -->", is
# generated from the table of keys in scene/keys.c (through `colony help scene --markdown`).
#   scripts/scene_keys.sh COLONY           rewrite that section
#   scripts/scene_keys.sh --check COLONY   only compare: exit 1 with a diff when the README differs
set -eu
check=0
if [ "${1:-}" = --check ]; then check=1; shift; fi
colony=${1:?usage: scripts/scene_keys.sh [--check] COLONY}
readme=$(cd "$(dirname "$0")/.." && pwd)/scenes/README.md
if ! grep -q '^<!-- keys:begin' "$readme" || ! grep -q '^<!-- keys:end -->' "$readme"; then
  echo "$readme: the <!-- keys:begin --> and <!-- keys:end --> lines are missing" >&2
  exit 1
fi
keys=$(mktemp) new=$(mktemp)
trap 'rm -f "$keys" "$new"' EXIT
"$colony" help scene --markdown > "$keys"
awk -v keys="$keys" '
  /^<!-- keys:begin/ { print; print ""; while ((getline l < keys) > 0) print l; print ""; skip = 1; next }
  /^<!-- keys:end -->/ { skip = 0 }
  !skip' "$readme" > "$new"
if [ $check = 1 ]; then
  diff -u "$readme" "$new"
else
  cp "$new" "$readme"
fi
