#!/usr/bin/env bash
# colony against LAMMPS on the same mechanics, side by side on this machine.
#
#   bash bench/lammps.sh [--cells "1e4 1e5 1e6"] [--steps 1000] [--repeats 1] [--colony build/colony]
#
# LAMMPS runs ../shared/bench/lammps/in.disks (N polydisperse disks, radii uniform in [0.7, 1], packing
# fraction 0.95, linear overlap force K = 1, overdamped first-order Euler at dt = 0.02, skin 0.3, 100
# untimed relaxation steps); colony runs `colony bench throughput --case mechanics`, which builds the same
# state the same way (its square has free edges, LAMMPS's box is periodic). One process against one
# thread, two MPI ranks against two threads. For each (N, cores) the two programs run one after the other,
# and the ratio is of those two runs; with --repeats R each pair is repeated R times and the median ratio
# printed too. Throughput = N * steps / time of the timed steps (LAMMPS: its "Loop time").
# Needs the Debian package lammps (binary lmp, with mpirun); scripts/install-deps.sh test installs it.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cells="1e4 1e5 1e6" steps=1000 repeats=1 colony="$here/build/colony"
input="$here/../shared/bench/lammps/in.disks"
while [ $# -gt 0 ]; do
    case "$1" in
        --cells) cells="$2"; shift 2 ;;
        --steps) steps="$2"; shift 2 ;;
        --repeats) repeats="$2"; shift 2 ;;
        --colony) colony="$2"; shift 2 ;;
        --input) input="$2"; shift 2 ;;
        -h|--help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        *) echo "bench/lammps.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    esac
done
command -v lmp >/dev/null || { echo "bench/lammps.sh: lmp not found: apt-get install lammps (or bash scripts/install-deps.sh test)" >&2; exit 2; }
[ -x "$colony" ] || { echo "bench/lammps.sh: $colony not found: build first (cmake --build build)" >&2; exit 2; }
[ -f "$input" ] || { echo "bench/lammps.sh: $input not found (--input)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

lammps_rate() { # N procs -> particle-steps/s and mean contacts
    local n=$1 np=$2 log="$work/lmp.log"
    local cmd=(lmp -in "$input" -var N "$n" -var nrelax 100 -var nsteps "$steps" -screen none -log "$log")
    if [ "$np" -gt 1 ]; then cmd=(mpirun --allow-run-as-root --oversubscribe -np "$np" "${cmd[@]}"); fi
    (cd "$work" && "${cmd[@]}" >/dev/null 2>&1) || { echo "bench/lammps.sh: LAMMPS failed (N = $n, $np ranks); see its log:" >&2; tail -5 "$log" >&2; exit 1; }
    # the timed run is the last "Loop time ... for $steps steps"
    local loop z
    loop=$(grep "^Loop time of .* for $steps steps" "$log" | tail -1 | awk '{print $4}')
    z=$(awk '/c_zavg/{getline; print $3}' "$log" | tail -1)
    awk -v n="$n" -v s="$steps" -v t="$loop" -v z="$z" 'BEGIN{printf "%.6g %s\n", n*s/t, z}'
}
colony_rate() { # N threads -> particle-steps/s and mean contacts
    local n=$1 th=$2 line
    line=$(OMP_NUM_THREADS=$th "$colony" bench throughput --case mechanics --cells "$n" --steps "$steps" --threads "$th" 2>/dev/null | grep "threads=$th " | tail -1)
    [ -n "$line" ] || { echo "bench/lammps.sh: colony bench failed (N = $n, $th threads)" >&2; exit 1; }
    echo "$line" | tr ' ' '\n' | awk -F= '/^particle_steps_per_s=/{r=$2} /^contacts_per_cell=/{z=$2} END{print r, z}'
}

echo "# colony vs LAMMPS, mechanics step, $steps timed steps, $(nproc) cores, $(date -u +%FT%TZ)"
echo "# $(lmp -h 2>/dev/null | grep -m1 'Large-scale' || echo LAMMPS) ; $("$colony" version 2>/dev/null || echo colony)"
printf '%-9s %-5s %-14s %-14s %-8s %-9s %-9s\n' N cores colony_ps_s lammps_ps_s ratio z_colony z_lammps
for n in $cells; do
    nn=$(awk -v v="$n" 'BEGIN{printf "%d", v}')
    for p in 1 2; do
        ratios=()
        for ((r = 0; r < repeats; r++)); do
            read -r cr cz < <(colony_rate "$nn" "$p")
            read -r lr lz < <(lammps_rate "$nn" "$p")
            ratio=$(awk -v a="$cr" -v b="$lr" 'BEGIN{printf "%.2f", a/b}')
            ratios+=("$ratio")
            printf '%-9s %-5s %-14s %-14s %-8s %-9s %-9s\n' "$nn" "$p" "$cr" "$lr" "$ratio" "$cz" "$lz"
        done
        if [ "$repeats" -gt 1 ]; then
            med=$(printf '%s\n' "${ratios[@]}" | sort -g | awk '{a[NR]=$1} END{print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}')
            echo "# N = $nn, $p cores: median ratio over $repeats pairs = $med"
        fi
    done
done
