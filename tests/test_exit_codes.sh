#!/usr/bin/env bash
# One contract for every command: exit 2 for bad input or options (an unknown option, a file that is missing, is
# not HDF5 or is a folder, a frame the run does not have, data the run did not store), 1 for a failure while
# running (a full disk), and error messages without colony's call chain (function:line) unless --debug.
#   usage: tests/test_exit_codes.sh path/to/colony [WORKDIR]
source "$(dirname "$0")/lib.sh"
cd "$tmp" || exit 1
small_colony s.ini "t_end = 1" "[output]" "frame_dt = 0.5" "profiles = none"
"$colony" run s.ini -o run.h5 -q 2>/dev/null
check "the small run" "[ -s run.h5 ]"
nf=$(h5_frames run.h5)
echo "not a run" > text.h5
mkdir -p afolder
chain='\[[a-z_0-9]+:[0-9]+( < [a-z_0-9]+:[0-9]+)*\]' # "[col_h5_reader_frame:195 < ...]"

# bad NAME COMMAND...: exit 2, a message, no call chain
bad() {
  local name=$1
  shift
  "$colony" "$@" >/dev/null 2>err
  local st=$?
  check "$name: exit $st, '$(head -c 160 err | tr '\n' ' ')'" \
    "[ $st -eq 2 ] && [ -s err ] && ! grep -q -E '$chain' err"
}
for c in run sweep join export render movie panel theory analyze bench; do
  bad "colony $c --no-such-option" $c --no-such-option
done
bad "colony no-such-command" no-such-command
bad "run of a missing scene" run missing.ini -o x.h5
bad "run --restart of a file that is not HDF5" run --restart text.h5 -o x.h5
bad "run --restart --frame past the last" run --restart run.h5 --frame 99 -o x.h5
bad "render of a missing run" render missing.h5 -o x.png
bad "render of a folder" render afolder -o x.png
bad "render of a file that is not HDF5" render text.h5 -o x.png
bad "render --frame past the last" render run.h5 --frame $((nf + 5)) -o x.png
bad "movie of a file that is not HDF5" movie text.h5 -o x.mp4
bad "panel with a file that is not HDF5" panel run.h5 text.h5 -o x.png
bad "export of a file that is not HDF5" export text.h5 --format extxyz -o x.xyz
bad "export --frames past the last" export run.h5 --format extxyz --frames 99 -o x.xyz
bad "join of a file that is not HDF5" join run.h5 text.h5 -o x.h5
bad "theory --from a file that is not HDF5" theory front --from text.h5
bad "analyze of a missing run" analyze missing.h5 front
bad "analyze of a file that is not HDF5" analyze text.h5 front
bad "analyze profiles of a run that stored none" analyze run.h5 profiles
bad "analyze fingers --frame past the last" analyze run.h5 fingers --frame 99
bad "analyze rings of a colony too small" analyze run.h5 rings
bad "analyze WHAT unknown" analyze run.h5 nothing
bad "bench NAME unknown" bench nothing
bad "version with an argument" version extra
printf '[sweep]\nscene = s.ini\n[grid]\nmodel.nothing = 1, 2\n' > bad.sweep
bad "sweep of an unknown key" sweep bad.sweep -o sw

# --debug (anywhere) and COLONY_DEBUG=1 add the chain, the status unchanged
"$colony" render run.h5 --frame 99 -o x.png --debug 2>err; st=$?
check "--debug after the options: exit $st, the chain shown ('$(head -c 200 err)')" "[ $st -eq 2 ] && grep -q -E '$chain' err"
COLONY_DEBUG=1 "$colony" analyze text.h5 front 2>err; st=$?
check "COLONY_DEBUG=1: exit $st, the chain shown" "[ $st -eq 2 ] && grep -q -E '$chain' err"
"$colony" --debug render run.h5 -o ok.png 2>/dev/null; st=$?
check "--debug before the command: a good render still exits 0" "[ $st -eq 0 ] && [ -s ok.png ]"

# a failure while running: 1 (a full disk: root mounts a small tmpfs)
if [ "$(id -u)" -ne 0 ] || ! mkdir -p full || ! mount -t tmpfs -o size=256k tmpfs full 2>/dev/null; then
  echo "skip - a full disk: needs root to mount a small tmpfs"
else
  small_colony big.ini "t_end = 3" "[output]" "frame_dt = 0.1"
  "$colony" run big.ini -o full/big.h5 -q 2>err; st=$?
  umount full
  check "run onto a full disk: exit $st (1: a failure while running), no chain ('$(head -c 160 err | tr '\n' ' ')')" \
    "[ $st -eq 1 ] && [ -s err ] && ! grep -q -E '$chain' err"
fi
finish
