#!/usr/bin/env bash
# colony sweep under MPI: `mpirun --oversubscribe -np 3` (rank 0 hands out the runs, ranks 1 and 2 run them)
# makes the same files (every dataset and attribute but /run's provenance: tests/h5compare.py) as a local sweep with --jobs 1; a sweep stopped under MPI (SIGTERM to
# mpirun, as a batch system's time limit sends it) records its runs as interrupted, and the next MPI sweep
# completes them into the files of the uninterrupted sweep (every dataset and attribute).
#   usage: tests/test_sweep_mpi.sh path/to/colony [WORKDIR]
source "$(dirname "$0")/lib.sh"
cd "$tmp"
py=/usr/bin/python3
if ! command -v mpirun >/dev/null || ! "$colony" sweep --help >/dev/null; then
  echo "skip - mpirun not installed (scripts/install-deps.sh installs OpenMPI)"
  finish
  exit
fi
# OpenMPI refuses root unless told (CI runs as root); loopback only, no other network needed
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader OMPI_MCA_rmaps_base_oversubscribe=1
mpi() { mpirun --oversubscribe -np 3 "$colony" sweep "$@"; }
small_colony s.ini "t_end = 3" "[output]" "frame_dt = 0.25"
cat >m.sweep <<'EOS'
[sweep]
scene = s.ini
[grid]
model.theta2 = 0.1, 1, 10
model.theta1 = 1e-2, 4e-2
[set]
run.t_end = 6
EOS
"$colony" sweep m.sweep -o local --jobs 1 --threads 1 2>/dev/null
mpi m.sweep -o mpi --threads 1 2>mpi.log; st=$?
same=0
for f in local/runs/*.h5; do /usr/bin/python3 "$here/tests/h5compare.py" "$f" "mpi/runs/$(basename "$f")" >/dev/null && same=$((same + 1)); done
check "mpirun -np 3: exit 0, 6 files the local sweep's, every dataset and attribute (h5compare; /run's provenance aside) ($same of 6)" "[ $st -eq 0 ] && [ $same -eq 6 ]"
check "... rank 0 handed them to 2 ranks, and the manifest has 6 done rows" \
  "grep -q 'on 2 MPI ranks' mpi.log && [ \$(grep -c ',done,0,' mpi/manifest.csv) -eq 6 ]"
mpi m.sweep -o mpi --threads 1 2>again.log; st=$?
check "a second MPI sweep redoes nothing" "[ $st -eq 0 ] && grep -q '6 done, 0 to start' again.log"

# stopped under MPI, completed by the next MPI sweep
sed 's/^run.t_end = 6/run.t_end = 9/' m.sweep >l.sweep
"$colony" sweep l.sweep -o full --jobs 1 --threads 1 2>/dev/null
mpirun --oversubscribe -np 3 "$colony" sweep l.sweep -o stop --threads 1 2>/dev/null & # mpirun itself: it gets the signal
pid=$!
for _ in $(seq 400); do n=$(grep -c running stop/manifest.csv 2>/dev/null); [ "${n:-0}" -ge 2 ] && break; sleep 0.05; done
sleep 1
kill -TERM $pid
wait $pid
nint=$(grep -c ',interrupted,' stop/manifest.csv)
check "SIGTERM to mpirun: $nint runs recorded interrupted" "[ $nint -ge 1 ]"
mpi l.sweep -o stop --threads 1 2>/dev/null; st=$?
same=0
for f in full/runs/*.h5; do $py "$here/tests/h5compare.py" "$f" "stop/runs/$(basename "$f")" >/dev/null && same=$((same + 1)); done
check "... the next MPI sweep completes them: exit 0, files equal to the uninterrupted sweep's ($same of 6)" \
  "[ $st -eq 0 ] && [ $same -eq 6 ] && [ \$(grep -c ',done,0,' stop/manifest.csv) -eq 6 ]"
finish
