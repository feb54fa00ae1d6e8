#!/usr/bin/env bash
# The architecture's rules, checked on the built objects and the sources:
#   - the files of sim/ call each other without a cycle (no two files calling each other, no longer loop):
#     an edge a -> b is a symbol that a's object needs and b's object defines (nm);
#   - sim/ includes nothing of render/ and writes nothing to the terminal: no stdout, stderr, printf, puts,
#     perror (sim/error.c's col_err_print, the one function whose job is to print an error for the
#     application, is the exception; strings built in memory, e.g. col_scene_doc's, are not output).
# usage: test_layers.sh COLONY TMPDIR SOURCE_DIR OBJECT...
source "$(dirname "$0")/lib.sh"
src=$3
shift 3
for o in "$@"; do
  f=$(basename "$o" .o); f=${f%.c}
  nm --defined-only -g "$o" | awk -v f="$f" 'NF == 3 {print "D", f, $3}'
  nm -u "$o" | awk -v f="$f" '{print "U", f, $NF}'
done > "$tmp/symbols"
/usr/bin/python3 - "$tmp/symbols" > "$tmp/graph" <<'PY'
import sys, collections
defs, uses = {}, collections.defaultdict(set)
for line in open(sys.argv[1]):
    kind, f, sym = line.split()
    if kind == "D": defs[sym] = f
    else: uses[f].add(sym)
edges = collections.defaultdict(set)
for f, syms in uses.items():
    for s in syms:
        if s in defs and defs[s] != f: edges[f].add(defs[s])
# a cycle: Tarjan-free check by depth-first search with colours
state, cycle = {}, []
def visit(v, path):
    state[v] = 1
    for w in sorted(edges[v]):
        if state.get(w) == 1: cycle.append(path[path.index(w):] + [w]); return True
        if not state.get(w) and visit(w, path + [w]): return True
    state[v] = 2
    return False
for v in sorted(set(edges) | set(defs.values())):
    if not state.get(v) and visit(v, [v]): break
print("files", len(set(defs.values())), "edges", sum(len(e) for e in edges.values()))
print("cycle", " -> ".join(cycle[0]) if cycle else "none")
PY
cat "$tmp/graph"
check "sim/: $(head -1 "$tmp/graph"), the call graph has no cycle ($(sed -n 2p "$tmp/graph"))" \
  "[ \"\$(sed -n 2p '$tmp/graph')\" = 'cycle none' ] && [ \$(head -1 '$tmp/graph' | awk '{print \$2}') -gt 20 ]"
inc=$(grep -ln '#include *"\(render/\|colony_render\.h\|internal\.h\)' "$src"/sim/*.c "$src"/sim/*.h 2>/dev/null)
check "sim/ includes nothing of render/${inc:+: $inc}" "[ -z '$inc' ]"
out=$(grep -nE '\b(stdout|stderr)\b|(^|[^a-z_])(printf|vprintf|puts|putchar|perror)\s*\(' "$src"/sim/*.c | grep -v '^[^:]*/error\.c:')
check "sim/ writes nothing to the terminal (it reports through col_reporter)${out:+: $out}" "[ -z \"\$out\" ]"
finish
