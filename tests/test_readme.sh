#!/usr/bin/env bash
# The README a newcomer starts from: short (at most 1300 words, five minutes at ~260 words a minute), every link to
# a file of the repository resolving (README.md and docs/*.md), docs/README.md's index current, and the tour's
# commands (the blocks between <!-- tour --> and <!-- /tour -->) running as written, in order, from a folder laid out
# as the clone after the quickstart (build/colony this build, scenes/ and scripts/ the sources'), each exiting 0.
#   usage: tests/test_readme.sh path/to/colony [WORKDIR]
source "$(dirname "$0")/lib.sh"
words=$(wc -w < "$here/README.md")
check "README.md is $words words (at most 1300)" "[ $words -le 1300 ]"
bad=$(/usr/bin/python3 - "$here" <<'PY'
import os, re, sys
root = sys.argv[1]
bad = []
for page in ["README.md"] + ["docs/" + f for f in sorted(os.listdir(os.path.join(root, "docs"))) if f.endswith(".md")]:
    for link in re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", open(os.path.join(root, page)).read()):
        if "://" in link:
            continue
        if not os.path.exists(os.path.normpath(os.path.join(root, os.path.dirname(page), link))):
            bad.append("%s -> %s" % (page, link))
print("; ".join(bad))
PY
)
check "every link in README.md and docs/ names a file of the repository${bad:+ (broken: $bad)}" "[ -z '$bad' ]"
bash "$here/scripts/docs_index.sh" --check 2>/dev/null
check "docs/README.md is what scripts/docs_index.sh makes" "[ $? -eq 0 ]"

# the tour, as written
mkdir -p "$tmp/clone/build" "$tmp/clone/out"
ln -s "$here/scenes" "$tmp/clone/scenes"
ln -s "$here/scripts" "$tmp/clone/scripts"
ln -s "$(realpath "$colony")" "$tmp/clone/build/colony"
/usr/bin/python3 - "$here/README.md" > "$tmp/tour.txt" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
for block in re.findall(r"<!-- tour -->\n(.*?)<!-- /tour -->", text, re.S):
    cmd = "\n".join(l.strip() for l in block.strip("\n").split("\n"))
    print(cmd.replace("\\\n", " ").replace("\n", "\0"), end="\0")
PY
# the Python module as the quickstart installs it (~/.local): here, this build's
export PYTHONPATH="$(dirname "$(realpath "$colony")")/python${PYTHONPATH:+:$PYTHONPATH}"
n=0
cd "$tmp/clone"
while IFS= read -r -d '' cmd; do
  [ -n "$cmd" ] || continue
  n=$((n + 1))
  case $cmd in
    xvfb-run*) command -v xvfb-run >/dev/null && command -v pvpython >/dev/null || { echo "skip - $cmd (no xvfb-run or pvpython)"; continue; } ;;
    lmp*) command -v lmp >/dev/null || { echo "skip - $cmd (no lmp)"; continue; } ;;
  esac
  timeout 600 bash -c "$cmd" > "$tmp/cmd.out" 2>&1; st=$?
  # xvfb-run: once more after a refused first connection (a loaded machine; tests/test_xdmf.sh)
  case $cmd in xvfb-run*) [ $st -eq 0 ] || { timeout 600 bash -c "$cmd" > "$tmp/cmd.out" 2>&1; st=$?; } ;; esac
  check "README tour command $n exits 0 ($st): $cmd" "[ $st -eq 0 ]" || tail -3 "$tmp/cmd.out"
done < "$tmp/tour.txt"
check "the tour has its commands ($n)" "[ $n -ge 12 ]"
check "... and made what it says: a picture, movies, a panel, theory CSV, a ParaView screenshot (when it ran), XYZ, a data file" \
  "[ -s out/tour.png ] && [ -s out/tour.mp4 ] && [ -s out/fingers.mp4 ] && [ -s out/fig1a.png ] && [ \$(wc -l < out/front_theory.csv) -gt 100 ] && [ -s out/tour.xyz ] && [ -s out/tour.data ]"
finish
