#!/usr/bin/env bash
# Scene keys are described once, in the table of scene/keys.c: the key section of scenes/README.md must be
# what that table generates (scripts/scene_keys.sh COLONY rewrites it), `colony help scene` must document
# every key the shipped scenes use, and each documented key must be one the parser accepts.
# usage: test_scene_doc.sh COLONY TMPDIR
source "$(dirname "$0")/lib.sh"
bash "$here/scripts/scene_keys.sh" --check "$colony" > "$tmp/readme.diff" 2>&1
r=$?
check "scenes/README.md's key section is what scene/keys.c's table generates (else run scripts/scene_keys.sh)" "[ $r -eq 0 ]"
[ $r -eq 0 ] || head -n 40 "$tmp/readme.diff"
"$colony" help scene > "$tmp/text"
check "colony help scene exits 0" "[ $? -eq 0 ]"
"$colony" help scene --markdown > "$tmp/md"
check "colony help scene --markdown exits 0" "[ $? -eq 0 ]"
# every key of every shipped scene is documented, under its section
missing=""
for f in "$here"/scenes/*.ini; do
  sec=""
  while IFS= read -r line; do
    line=${line%%;*}
    case $line in
      \[*\]*) sec=${line#[}; sec=${sec%%]*}; sec=${sec// /} ;;
      *=*) key=${line%%=*}; key=${key// /}
           awk -v s="[$sec]" -v k="| \`$key\` |" 'index($0, "### " s) == 1 { in_s = 1; next } /^### / { in_s = 0 }
             in_s && index($0, k) == 1 { found = 1 } END { exit !found }' "$tmp/md" || missing="$missing $sec.$key" ;;
    esac
  done < "$f"
done
check "every key of scenes/*.ini is documented in its section${missing:+ (missing:$missing)}" "[ -z '$missing' ]"
# every documented key is a key of the parser (a bad value gets "expected ...", not "unknown key"; no run starts)
unknown=""
for sk in $(awk '/^### \[/ { s = substr($2, 2, length($2) - 2) } /^\| `/ { k = $2; gsub("`", "", k); print s "." k }' "$tmp/md"); do
  "$colony" run "$here/scenes/ci_free.ini" --no-output -q --set "$sk=@" 2> "$tmp/err"
  grep -q "unknown key\|unknown section" "$tmp/err" && unknown="$unknown $sk"
done
check "every documented key is a key the parser knows${unknown:+ (unknown:$unknown)}" "[ -z '$unknown' ]"
finish
