#!/usr/bin/env bash
# The paper's figures at CI size: Fig. 1a (Theta1 x Theta2 sweep), Fig. 2 (chi x beta, free colony in a
# passive annulus), Fig. 4b (channel into a passive slab, beta = 0.02, 0.1, 0.75) and Fig. 4d (stable
# narrow vs unstable wide channel). Reduced from the paper's sizes so that all of it runs in a few
# minutes on two cores; the reductions are printed on each figure's title and listed here:
#   Fig. 1a: Theta1 in {3e-3, 1e-2, 1e-1} (paper down to 1e-4), Theta2 in {0.1, 1, 10}, grown to R = 4 chi
#            (scenes/ci_fig1a.sweep; the paper's whole grid is scenes/fig1a.sweep)
#   Fig. 2:  chi in {2.5, 5} a (Theta1 = 0.04, 0.01; paper chi up to ~20), beta in {0.1, 0.75}, Theta2 = 1
#            (paper 0.1 and 10), passive annulus to 6 chi, grown to R = 4 chi
#   Fig. 4b: chi = 5 a (paper 10), w = 60 a (paper 250), Lambda = 5, Theta2 = 1 (paper 10), t = 6
#   Fig. 4d: beta = 0.75, w = 12 a and 60 a, otherwise as 4b
# usage: scripts/figures.sh [OUTDIR]   (default out/figures); needs build/colony
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/figures}
C=./build/colony
mkdir -p "$out/runs"
run() { # name, overrides...
  local name=$1; shift
  "$C" run scenes/ci_free.ini -q --force --threads 2 -o "$out/runs/$name.h5" --set output.profiles=none "$@"
}
echo "figures: Fig. 1a"
# a sweep (a rerun redoes nothing done); its runs, manifest.csv and panel in $out/fig1a
"$C" sweep scenes/ci_fig1a.sweep -o "$out/fig1a" --threads 1 --progress-every 0
"$C" panel --sweep "$out/fig1a" --cols model.theta1 --rows model.theta2 --tile 320 -o "$out/fig1a.png" \
  --title "Fig. 1a (CI size): free colonies at R = 4 chi, colour = cell size"
echo "figures: Fig. 2"
for chi in 2.5 5; do t1=$(awk "BEGIN{print 1/(4*$chi*$chi)}"); for beta in 0.1 0.75; do
  run "fig2_${chi}_${beta}" --set model.theta1=$t1 --set model.theta2=1 --set medium.beta=$beta \
    --set medium.radius=6 --set run.stop_R_chi=4 --set output.frame_dt=0
done; done
"$C" panel "$out"/runs/fig2_*.h5 --cols chi --rows beta --color type --tile 320 -o "$out/fig2.png" \
  --title "Fig. 2 (CI size): into a passive annulus, Theta2 = 1"
echo "figures: Fig. 4b, 4d"
ch() { # name, width, beta
  "$C" run scenes/ci_channel.ini -q --force --threads 2 -o "$out/runs/$1.h5" --set geometry.width=$2 --set model.theta1=0.01 \
    --set model.theta2=1 --set medium.beta=$3 --set medium.thickness=5 --set run.t_end=6 --set run.stop_L_chi=1000 --set output.frame_dt=1 \
    --set output.profiles=none
}
for beta in 0.02 0.1 0.75; do ch "fig4b_$beta" 60 "$beta"; done
"$C" panel "$out"/runs/fig4b_*.h5 --cols beta --rows theta2 --color type --tile 320 -o "$out/fig4b.png" \
  --title "Fig. 4b (CI size): channel w = 60 a into a passive slab, chi = 5 a, t = 6"
ch fig4d_12 12 0.75
"$C" panel "$out/runs/fig4d_12.h5" "$out/runs/fig4b_0.75.h5" --cols width --rows beta --color clone --tile 320 \
  -o "$out/fig4d.png" --title "Fig. 4d (CI size): w = 12 a (stable), 60 a; beta = 0.75"
"$C" movie "$out/runs/fig4b_0.75.h5" --color type -o "$out/fig4b_beta0.75.mp4" --size 480
ls -1 "$out"/*.png "$out"/*.mp4
