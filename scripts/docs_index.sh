#!/usr/bin/env bash
# docs/README.md: every page of docs/ and its sections, in the order of README.md's documentation list.
#   scripts/docs_index.sh           rewrite docs/README.md
#   scripts/docs_index.sh --check   only compare: exit 1 when it differs (tests/test_readme.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
case ${1:-} in -h | --help) sed -n 2,4p "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
gen() {
  /usr/bin/python3 - <<'PY'
import re
order = ["running", "sweeps", "theory", "library", "paper", "commands", "file-format", "integrators", "development",
         "measurements", "fingering", "lineages"]
out = ["# colony documentation", "",
       "Every page and its sections (this index: `scripts/docs_index.sh`; `tests/test_readme.sh` checks that it is "
       "current). Start from [the README](../README.md).", ""]
for name in order:
    lines = open("docs/%s.md" % name).read().split("\n")
    out.append("- [%s.md](%s.md): %s" % (name, name, lines[0][2:]))
    for l in lines:
        m = re.match(r"^(#{2,3}) (.*)$", l)
        if m:
            out.append("  " * (len(m.group(1)) - 1) + "- " + m.group(2))
print("\n".join(out))
PY
}
if [ "${1:-}" = --check ]; then
  diff <(gen) docs/README.md >/dev/null || { echo "docs/README.md is not current: bash scripts/docs_index.sh" >&2; exit 1; }
else
  gen > docs/README.md
  echo "docs_index.sh: docs/README.md"
fi
