#!/usr/bin/env bash
# The command line: one table of commands behind `colony --help`, `colony help CMD` and dispatch, --help on
# every command, and one strict option parser (a bad or missing number is refused with exit status 2 and a
# message naming the option, the value and what was expected). usage: test_cli.sh COLONY TMPDIR
source "$(dirname "$0")/lib.sh"

"$colony" --help > "$tmp/help"
check "colony --help exits 0" "[ $? -eq 0 ]"
for c in run sweep join render movie panel theory analyze bench version help; do
  check "colony --help lists $c" "grep -q '^  $c ' '$tmp/help' || grep -q '^  $c\$' '$tmp/help'"
  "$colony" $c --help > "$tmp/$c.help" 2>&1
  r=$?
  check "colony $c --help exits 0" "[ $r -eq 0 ] && [ -s '$tmp/$c.help' ]"
  "$colony" help $c > "$tmp/$c.help2" 2>&1
  check "colony help $c is colony $c --help" "cmp -s '$tmp/$c.help' '$tmp/$c.help2'"
done
check "colony help bench is the overview of the benchmarks" \
  "grep -q 'colony bench NAME' '$tmp/bench.help2' && grep -q '^  throughput ' '$tmp/bench.help2' && grep -q '^  accuracy ' '$tmp/bench.help2' && grep -q '^  render ' '$tmp/bench.help2'"
for b in throughput accuracy render; do
  "$colony" bench $b --help > "$tmp/b.help" 2>&1
  r=$?
  check "colony bench $b --help exits 0 and describes $b" "[ $r -eq 0 ] && grep -q 'usage: colony bench $b' '$tmp/b.help'"
  "$colony" help bench $b > "$tmp/b.help2" 2>&1
  check "colony help bench $b is colony bench $b --help" "cmp -s '$tmp/b.help' '$tmp/b.help2'"
done
"$colony" > /dev/null 2>&1
check "colony alone exits 2" "[ $? -eq 2 ]"
"$colony" help nosuch > /dev/null 2>&1
check "colony help of an unknown command exits 2" "[ $? -eq 2 ]"
"$colony" bench nosuch > /dev/null 2>&1
check "an unknown benchmark exits 2" "[ $? -eq 2 ]"
"$colony" version | grep -q '^colony [0-9]'
check "colony version prints the version" "[ $? -eq 0 ]"

# refuse CMD... NEEDLE...: exit status 2, and stderr holds every needle ('--' separates the command)
refuse() {
  local args=() needles=()
  while [ "$1" != -- ]; do args+=("$1"); shift; done
  shift
  needles=("$@")
  "$colony" "${args[@]}" > /dev/null 2> "$tmp/err"
  local r=$? ok=1
  [ $r -eq 2 ] || ok=0
  for n in "${needles[@]}"; do grep -qF -- "$n" "$tmp/err" || ok=0; done
  check "${args[*]}: refused (exit $r): $(head -c 160 "$tmp/err" | tr '\n' ' ')" "[ $ok -eq 1 ]"
}
sc="$here/scenes/ci_free.ini"
refuse run "$sc" --fps 2.5 -- "--fps" "'2.5'" "integer"
refuse run "$sc" --threads 0 -- "--threads" "'0'" "1..4096"
refuse run "$sc" --threads 2x -- "--threads" "'2x'"
refuse run "$sc" --size 100xabc -- "--size" "'100xabc'" "WxH"
refuse run "$sc" --size 100 -- "--size" "goes with --movie"
# one table of picture options: a flag of another group is refused with what it is for, in every command
refuse render x.h5 --fps 5 -- "--fps does not apply to colony render" "movie"
refuse movie x.h5 --frame 3 -- "--frame does not apply to colony movie" "one frame"
refuse run "$sc" --movie m.mp4 --at 2 -- "--at does not apply to colony run"
refuse panel x.h5 -o p.png --follow -- "--follow" "--movie"
refuse panel x.h5 -o p.png --size 300x200 -- "--size 300x200" "square"
refuse movie x.h5 --preset quick -- "--preset" "'quick'" "veryfast"
refuse render x.h5 --frame 0 --at 2 -- "--frame and --at both pick the frame"
refuse render x.h5 --range 1:1 -- "--range" "LO < HI" "1:1"
refuse render x.h5 --range 1:0.5 -- "--range" "LO < HI"
refuse movie x.h5 --range nan:1 -- "--range" "two numbers"
refuse theory channel --medium --kappa 3 -- "--kappa" "dispersion-eta"
# every drawing command documents the same picture flags (one table prints them)
missing=
for c in render movie panel; do
  h=$("$colony" $c --help)
  for f in --color --cmap --range --size --outline --bare --background --sinusoid; do
    grep -qe "^  $f" <<<"$h" || missing="$missing $c:$f"
  done
done
for f in --fps --crf --preset --follow; do "$colony" movie --help | grep -qe "^  $f" || missing="$missing movie:$f"; done
for f in --fps --crf --preset --follow --frame --at; do "$colony" panel --help | grep -qe "^  $f" || missing="$missing panel:$f"; done
for f in --frame --at; do "$colony" render --help | grep -qe "^  $f" || missing="$missing render:$f"; done
check "render, movie and panel --help list the shared picture flags${missing:+ (missing:$missing)}" "[ -z '$missing' ]"
refuse run "$sc" --threads -- "--threads" "missing value"
refuse run "$sc" --quiet=yes -- "--quiet" "takes no value"
refuse run "$sc" other.ini -- "more than one scene"
refuse run "$sc" --bogus -- "unknown option '--bogus'"
refuse render x.h5 --size 100xabc -- "--size" "'100xabc'"
refuse render x.h5 --frame 1.5 -- "--frame" "'1.5'"
refuse render x.h5 --range 0:abc -- "--range" "'0:abc'"
refuse render x.h5 --background grey -- "--background" "white or black"
refuse movie x.h5 --fps 2.5 -- "--fps" "'2.5'"
refuse movie x.h5 --crf 52 -- "--crf" "0..51"
refuse panel x.h5 -o x.png --tile 10 -- "--tile" "64..4096"
refuse panel x.h5 -o x.png --cols size -- "--cols" "theta1"
refuse theory front --theta1 abc -- "--theta1" "'abc'" "> 0"
refuse theory front --points 2.5 -- "--points" "'2.5'"
refuse theory front --t-end inf -- "--t-end" "'inf'"
refuse analyze x.h5 profiles --at abc -- "--at" "'abc'"
refuse analyze x.h5 profiles --window 0 -- "--window" "'0'"
refuse analyze x.h5 profiles --frame x -- "--frame" "'x'"
refuse bench throughput --steps 1.5 -- "--steps" "'1.5'"
refuse bench throughput --skin 3 -- "--skin" "(0, 2]"
refuse bench throughput --case fast -- "--case" "mechanics or growth_step"
refuse bench accuracy --stop-chi 11 -- "--stop-chi" "[1.5, 10]"
refuse bench accuracy --seeds 3.5 -- "--seeds" "'3.5'"
refuse bench accuracy --dt-stiff 1e-3 -- "--dt-stiff" "2 to 16"
refuse bench accuracy --euler-safety 0.5,2 -- "--euler-safety" "(0, 1]"
refuse bench render --size 101x100 -- "--size" "even"
refuse bench render --reps 0 -- "--reps" "1..1000"
# values in both spellings: --name value and --name=value
"$colony" theory front --theta1=1e-3 --points 3 > "$tmp/a.csv" 2>/dev/null
"$colony" theory front --theta1 1e-3 --points=3 > "$tmp/b.csv" 2>/dev/null
check "--name=value is --name value" "[ -s '$tmp/a.csv' ] && cmp -s '$tmp/a.csv' '$tmp/b.csv'"
# docs/commands.md is every command's --help as the program prints it
bash "$here/scripts/commands_doc.sh" --check "$colony" > "$tmp/cmddoc.diff" 2>&1; st=$?
check "docs/commands.md is what scripts/commands_doc.sh makes from --help (else run it: $(head -c 120 "$tmp/cmddoc.diff" | tr '\n' ' '))" "[ $st -eq 0 ]"
# scripts/install-deps.sh: each group includes the ones before it; --list prints one package a line; a bad group or
# option is refused with exit 2 (nothing installed: --list only)
d=$(bash "$here/scripts/install-deps.sh" --list default); t=$(bash "$here/scripts/install-deps.sh" --list test)
a=$(bash "$here/scripts/install-deps.sh" --list all)
bash "$here/scripts/install-deps.sh" --list nonesuch >/dev/null 2>&1; st=$?
bash "$here/scripts/install-deps.sh" --bogus >/dev/null 2>&1; st2=$?
check "install-deps.sh --list: default ($(echo "$d" | wc -l)) in test ($(echo "$t" | wc -l)) in all ($(echo "$a" | wc -l)), a bad group or option exit 2 ($st, $st2)" \
  "[ -n \"\$(echo '$d' | grep -x libhdf5-dev)\" ] && [ -n \"\$(echo '$t' | grep -x python3-paraview)\" ] && [ -z \"\$(echo '$d' | grep -x python3-paraview)\" ] && [ -z \"\$(comm -23 <(echo '$d' | sort) <(echo '$t' | sort))\" ] && [ -z \"\$(comm -23 <(echo '$t' | sort) <(echo '$a' | sort))\" ] && [ $st -eq 2 ] && [ $st2 -eq 2 ]"
finish
