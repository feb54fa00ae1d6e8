#!/usr/bin/env bash
# The README's pictures, made again from the shipped scenes (about a minute on two cores), into docs/img/:
#   rings.png    scenes/default.ini (R = 6 chi), coloured by cell size: the rings of Fig. 1d
#   fingers.png  scenes/fig4_channel_medium.ini at w = 160 a to t = 24, beta = 0.75: fingers into the passive slab
#   panel.png    colony sweep scenes/ci_fig1a.sweep, then colony panel --sweep: Fig. 1a's phase diagram at CI size
# usage: scripts/readme_pictures.sh [OUT]   (default docs/img; the runs go to out/readme)
set -euo pipefail
cd "$(dirname "$0")/.."
case ${1:-} in -h | --help) sed -n 2,6p "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
img=${1:-docs/img}
C=build/colony
[ -x "$C" ] || { echo "readme_pictures.sh: $PWD/$C not found: build first (bash scripts/quickstart.sh)" >&2; exit 2; }
mkdir -p "$img" out/readme
"$C" run scenes/default.ini -o out/readme/default.h5 --force -q
"$C" render out/readme/default.h5 --color size --size 480 -o "$img/rings.png" --force
"$C" run scenes/fig4_channel_medium.ini -o out/readme/fingers.h5 --set geometry.width=160 --set run.t_end=24 \
  --set medium.beta=0.75 --set output.fields=none --set output.profiles=none --force -q
"$C" render out/readme/fingers.h5 --color type --size 480 -o "$img/fingers.png" --force
"$C" sweep scenes/ci_fig1a.sweep -o out/readme/fig1a --progress-every 0
"$C" panel --sweep out/readme/fig1a --cols model.theta1 --rows model.theta2 --tile 200 --color size \
  -o "$img/panel.png" --force
echo "readme_pictures.sh: $img/rings.png, $img/fingers.png, $img/panel.png"
