#!/usr/bin/env bash
# The architecture's rules, checked on the built objects and the sources:
#   - the library's files call each other without a cycle (no two files calling each other, no longer loop):
#     an edge a -> b is a symbol that a's object needs and b's object defines (nm);
#   - its rooms call only downwards: api/ (the public API, the run driver) -> h5/ (the file format) -> scene/
#     (scenes) -> sim/ (the physics), and include only downwards; include/ (the public API) includes nothing
#     internal;
#   - sim/ includes nothing of render/ and writes nothing to the terminal: no stdout, stderr, printf, puts,
#     perror (sim/error.c's col_err_print, the one function whose job is to print an error for the
#     application, is the exception; strings built in memory, e.g. col_scene_doc's, are not output).
# usage: test_layers.sh COLONY TMPDIR SOURCE_DIR OBJECT...
source "$(dirname "$0")/lib.sh"
src=$3
shift 3
for o in "$@"; do
  f=$(basename "$o" .o); f=$(basename "$(dirname "$o")")/${f%.c}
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
rank = {"sim": 0, "scene": 1, "h5": 2, "api": 3}
up = sorted(f"{a} -> {b}" for a in edges for b in edges[a] if rank.get(a.split("/")[0], 9) < rank.get(b.split("/")[0], 9))
print("upward", "; ".join(up) if up else "none")
rooms = collections.Counter(f.split("/")[0] for f in set(defs.values()))
print("rooms", ", ".join(f"{r} {rooms[r]}" for r in sorted(rooms, key=lambda r: rank.get(r, 9))))
PY
cat "$tmp/graph"
check "the library ($(sed -n 4p "$tmp/graph")): $(head -1 "$tmp/graph"), the call graph has no cycle ($(sed -n 2p "$tmp/graph"))" \
  "[ \"\$(sed -n 2p '$tmp/graph')\" = 'cycle none' ] && [ \$(head -1 '$tmp/graph' | awk '{print \$2}') -gt 25 ]"
check "its rooms call only downwards, api/ -> h5/ -> scene/ -> sim/ ($(sed -n 3p "$tmp/graph"))" \
  "[ \"\$(sed -n 3p '$tmp/graph')\" = 'upward none' ]"
# includes: a room's files include no header of a room above it, nor of render/ or app/
above() { case $1 in sim) echo 'scene/|h5/|api/';; scene) echo 'h5/|api/';; h5) echo 'api/';; api) echo 'app/';; esac; }
bad=""
for r in sim scene h5 api; do
  b=$(grep -lE "#include *\"($(above $r)|render/|app/|colony_render\.h)" "$src/$r/"*.[ch] 2>/dev/null | tr '\n' ' ')
  bad="$bad$b"
done
check "no room includes a header of a room above it (nor render/ or app/)${bad:+: $bad}" "[ -z '$bad' ]"
pub=$(grep -lE '#include *"(sim|scene|h5|api|render|app)/' "$src"/include/*.h | tr '\n' ' ')
check "include/ (the public API) includes nothing internal${pub:+: $pub}" "[ -z '$pub' ]"
out=$(grep -nE '\b(stdout|stderr)\b|(^|[^a-z_])(printf|vprintf|puts|putchar|perror)\s*\(' "$src"/sim/*.c "$src"/scene/*.c \
  "$src"/h5/*.c "$src"/api/*.c | grep -v '^[^:]*/sim/error\.c:')
sig=$(grep -nE '(^|[^a-z_])(raise|kill|abort)\s*\(' "$src"/sim/*.c "$src"/scene/*.c "$src"/h5/*.c "$src"/api/*.c | tr '\n' ' ')
check "the library sends no signal and aborts nothing (a program's hook kills, for the tests: col_h5_set_fault)${sig:+: $sig}" "[ -z \"\$sig\" ]"
check "the library writes nothing to the terminal (it reports through col_reporter)${out:+: $out}" "[ -z \"\$out\" ]"
finish
