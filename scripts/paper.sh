#!/usr/bin/env bash
# The paper's figures, run through colony and gathered into a report to browse (OUT/index.html: every figure,
# movie and table with the command and wall time that made it, the paper's claim and a measured verdict).
#
#   scripts/paper.sh --ci [OUT]   CI size (default out/paper_ci): Fig. 1a (Theta1 x Theta2 sweep), Fig. 2 (chi x
#                                 beta into a passive annulus), Fig. 4b (a channel into a passive slab at three
#                                 beta), Fig. 4d (narrow vs wide channel, clones) and Fig. 5's bottom panel (the
#                                 theory's fields across the interface), a minute on two cores.
#                                 Reductions (printed on each figure and in the report):
#     Fig. 1a: Theta1 in {3e-3, 1e-2, 1e-1} (paper down to 1e-4), Theta2 in {0.1, 1, 10}, grown to R = 4 chi
#              (scenes/ci_fig1a.sweep; the paper's whole grid is scenes/fig1a.sweep)
#     Fig. 2:  chi in {2.5, 5} a (paper up to ~20), beta in {0.1, 0.75}, Theta2 = 1 (paper 0.1 and 10), passive
#              annulus to 6 chi, grown to R = 4 chi
#     Fig. 4b: chi = 5 a (paper 10), w = 60 a (paper 250), Lambda = 5, Theta2 = 1 (paper 10), t = 6
#     Fig. 4d: beta = 0.75, w = 12 a and 60 a, otherwise as 4b
#   scripts/paper.sh [OUT]        the paper's parameters (default out/paper): Fig. 1a's whole grid
#                                 (scenes/fig1a.sweep, 12 runs, about 2.5 hours on two cores: README "Sweeps")
#                                 with its panel and panel movie, and Fig. 5; then the report of what OUT holds.
#
# Every figure's runs go through colony sweep or colony run into OUT/runs (a rerun redoes nothing a sweep has
# done); OUT/commands.tsv records each step's figure, wall time and command; scripts/report.py writes the
# tables (FIG.csv) and OUT/index.html. Needs build/colony and Debian's python3 (h5py not needed).
set -euo pipefail
cd "$(dirname "$0")/.."
ci=0
if [ "${1:-}" = --ci ]; then ci=1; shift; fi
case "${1:-}" in -h|--help) sed -n '2,22p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; -*) echo "paper.sh: unknown option $1" >&2; exit 2 ;; esac
out=${1:-$([ $ci = 1 ] && echo out/paper_ci || echo out/paper)}
C=build/colony # relative, as the report shows the commands: run them from the repository's root
[ -x "$C" ] || { echo "paper.sh: $PWD/$C not found: build first (cmake -S . -B build && cmake --build build)" >&2; exit 2; }
mkdir -p "$out/runs"
log="$out/commands.tsv"
[ -f "$log" ] || printf 'figure\twall_s\tcommand\n' > "$log"
step() { # figure, command...: run it, record its wall time
  local fig=$1; shift
  local t0 t1
  t0=$(date +%s.%N)
  "$@"
  t1=$(date +%s.%N)
  local cmd
  cmd=$(printf '%q ' "$@") # shell-quoted: the line runs as it is, from the repository's root
  printf '%s\t%.1f\t%s\n' "$fig" "$(awk "BEGIN{print $t1 - $t0}")" "${cmd% }" >> "$log"
}
step_to() { # file, figure, command...: as step, with the command's standard output into the file
  local file=$1 fig=$2; shift 2
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > "$file"
  t1=$(date +%s.%N)
  local cmd
  cmd=$(printf '%q ' "$@")
  printf '%s\t%.1f\t%s> %q\n' "$fig" "$(awk "BEGIN{print $t1 - $t0}")" "$cmd" "$file" >> "$log"
}
if [ $ci = 1 ]; then
  run() { # figure, name, overrides...: a free colony (the command recorded as it ran)
    local fig=$1 name=$2; shift 2
    step "$fig" "$C" run scenes/ci_free.ini -q --force --threads 2 -o "$out/runs/$name.h5" --set output.profiles=none "$@"
  }
  echo "paper: Fig. 1a"
  step fig1a "$C" sweep scenes/ci_fig1a.sweep -o "$out/fig1a" --threads 1 --progress-every 0
  step fig1a "$C" panel --sweep "$out/fig1a" --cols model.theta1 --rows model.theta2 --tile 320 -o "$out/fig1a.png" \
    --title "Fig. 1a (CI size): free colonies at R = 4 chi, colour = cell size"
  echo "paper: Fig. 2"
  for chi in 2.5 5; do t1=$(awk "BEGIN{print 1/(4*$chi*$chi)}"); for beta in 0.1 0.75; do
    run fig2 "fig2_${chi}_${beta}" --set model.theta1=$t1 --set model.theta2=1 --set medium.beta=$beta \
      --set medium.radius=6 --set run.stop_R_chi=4 --set output.frame_dt=0
  done; done
  step fig2 "$C" panel "$out"/runs/fig2_*.h5 --cols chi --rows beta --color type --tile 320 -o "$out/fig2.png" \
    --title "Fig. 2 (CI size): into a passive annulus, Theta2 = 1"
  echo "paper: Fig. 4b, 4d"
  ch() { # figure, name, width, beta: a channel into a passive slab
    step "$1" "$C" run scenes/ci_channel.ini -q --force --threads 2 -o "$out/runs/$2.h5" --set geometry.width=$3 \
      --set model.theta1=0.01 --set model.theta2=1 --set medium.beta=$4 --set medium.thickness=5 --set run.t_end=6 \
      --set run.stop_L_chi=1000 --set output.frame_dt=1 --set output.profiles=none
  }
  for beta in 0.02 0.1 0.75; do ch fig4b "fig4b_$beta" 60 "$beta"; done
  step fig4b "$C" panel "$out"/runs/fig4b_*.h5 --cols beta --rows theta2 --color type --tile 320 --sinusoid \
    -o "$out/fig4b.png" --title "Fig. 4b (CI size): channel w = 60 a into a passive slab, chi = 5 a, t = 6"
  step fig4b "$C" movie "$out/runs/fig4b_0.75.h5" --color type -o "$out/fig4b_beta0.75.mp4" --size 480
  ch fig4d fig4d_12 12 0.75
  step fig4d "$C" panel "$out/runs/fig4d_12.h5" "$out/runs/fig4b_0.75.h5" --cols width --rows beta --color clone \
    --tile 320 -o "$out/fig4d.png" --title "Fig. 4d (CI size): w = 12 a (stable), 60 a; beta = 0.75"
  step fig4d "$C" movie "$out/runs/fig4d_12.h5" --color clone -o "$out/fig4d_w12.mp4" --size 240
fi
# Fig. 5 (bottom) is the theory's own at every size: the fields across the interface (Supplement S4.2) at the
# contrasts of the Supplement's dispersion figure, kappa = 2 (beta = 0.5) and 0.5 (beta = 2)
echo "paper: Fig. 5"
for k in 2 0.5; do
  step_to "$out/fig5_kappa$k.csv" fig5 "$C" theory fields --kappa $k --Lambda 5 --yI 4 --points 361
done
if [ $ci = 1 ]; then
  :
else
  echo "paper: Fig. 1a (12 runs at the paper's parameters; resumable: run this again to continue)"
  step fig1a "$C" sweep scenes/fig1a.sweep -o "$out/fig1a"
  step fig1a "$C" panel --sweep "$out/fig1a" --cols model.theta1 --rows model.theta2 -o "$out/fig1a.png" \
    --title "Fig. 1a: free colonies at R = 8 chi, colour = cell size"
  step fig1a "$C" panel --sweep "$out/fig1a" --cols model.theta1 --rows model.theta2 --movie "$out/fig1a.mp4"
fi
echo "paper: the report"
/usr/bin/python3 scripts/report.py "$out" $([ $ci = 1 ] && echo --ci)
echo "paper: $out/index.html"
