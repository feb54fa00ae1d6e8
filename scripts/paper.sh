#!/usr/bin/env bash
# The paper's figures, run through colony and gathered into a report to browse (OUT/index.html: every figure,
# movie and table with the command and wall time that made it, the paper's claim and a measured verdict).
#
#   scripts/paper.sh [OUT]        the paper's parameters (default out/paper), in this order (the longest last):
#                                 Fig. 5 (the theory's fields across the interface), Fig. 4d (scenes/fig4d.sweep:
#                                 6 runs), Fig. 2 (fig2.sweep: 54), Fig. 3 (fig3.sweep: 36, the channel over Fig.
#                                 1a's grid), Fig. 4b (fig4b.sweep: 9), Fig. 4a (fig4a.sweep: 36 seeded fronts,
#                                 Eq. (12) measured), Fig. 4c (fig4c.sweep: 24), Fig. 1a with Figs. 1b-g from its
#                                 runs (fig1a.sweep: 36; fig1f.sweep: 3, the sets that reach R = 8 chi before
#                                 Fig. 1f's t = 5, run to t = 5), each with its panel or images and a movie where the
#                                 paper has a morphology; then the report. Measured 9.6 h on two cores (Fig. 4b's
#                                 seeds beside other jobs; docs/paper.md "The paper in one command"
#                                 gives each figure's wall time and disk: 13.2 GB).
#   scripts/paper.sh --ci [OUT]   the same figures at CI size (default out/paper_ci), from scenes/ci_FIG.sweep, 2-3
#                                 minutes on two cores. Reductions (in each figure's title where it has one, and
#                                 in the report):
#     Fig. 1a: Theta1 in {3e-3, 1e-2, 1e-1} (paper down to 1e-4), Theta2 in {0.1, 1, 10}, grown to R = 4 chi,
#              3 seeds each (Figs. 1b-g from seed 1; Fig. 1f from ci_fig1f.sweep, the nine sets run to t = 5)
#     Fig. 2:  chi in {2.5, 5} a (paper up to 20), beta in {0.1, 0.75}, Theta2 = 1 (paper 0.1 and 10), passive
#              annulus to 6 chi, grown to R = 4 chi
#     Fig. 3:  Theta1 and Theta2 as Fig. 1a, w = 40 a (paper 100), L = 4 chi (paper 8), 3 seeds each
#     Fig. 4b: chi = 5 a (paper 10), w = 60 a (paper 250), Lambda = 5, Theta2 = 1 (paper 10), t = 6
#     Fig. 4a: chi = 5 a (paper 10), Theta2 = 1 (paper 10), beta = 0.75 (paper also 0.1), lambda = 3, 6.4, 10 chi,
#              3 seeds, t = 10 (paper 20)
#     Fig. 4c: chi = 10 a (paper also 15, 20), w = 12 a and 60 a (paper 150), 3 seeds (paper 4), t = 12 (paper 50)
#     Fig. 4d: beta = 0.75, w = 12 a and 60 a, otherwise as 4b (chi = 5 a puts Eq. (12)'s band inside 12 a)
#
# Every figure's runs go through colony sweep into OUT/FIG (a rerun redoes nothing done, continues what was
# interrupted; colony sweep runs under mpirun too); OUT/commands.tsv records each step's figure, wall time and
# command; scripts/report.py writes the tables (FIG.csv) and OUT/index.html. Needs build/colony and Debian's
# python3 with matplotlib (h5py not needed).
set -euo pipefail
cd "$(dirname "$0")/.."
ci=0 out=
for arg in "$@"; do
  case $arg in
    -h|--help) sed -n '2,32p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --ci) ci=1 ;;
    -*) echo "paper.sh: unknown option $arg (see --help)" >&2; exit 2 ;;
    *) [ -z "$out" ] || { echo "paper.sh: one OUT folder, not '$out' and '$arg' (see --help)" >&2; exit 2; }
       out=$arg ;;
  esac
done
[ -n "$out" ] || out=$([ $ci = 1 ] && echo out/paper_ci || echo out/paper)
C=build/colony # relative, as the report shows the commands: run them from the repository's root
[ -x "$C" ] || { echo "paper.sh: $PWD/$C not found: build first (cmake -S . -B build && cmake --build build)" >&2; exit 2; }
# the report draws with matplotlib: say so now, not after hours of runs
/usr/bin/python3 -c 'import matplotlib' 2>/dev/null ||
  { echo "paper.sh: the report needs Debian's python3-matplotlib: bash scripts/install-deps.sh test" >&2; exit 2; }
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
S=$([ $ci = 1 ] && echo ci_ || true) # the sweep files: scenes/ci_FIG.sweep at CI size, scenes/FIG.sweep at the paper's
sweep() { # sweep [figure]: scenes/SWEEP.sweep into OUT/SWEEP (resumable: a rerun redoes nothing done), a run a
  # core, its wall time counted in figure (default SWEEP: the report's figure of that name)
  local fig=$1 id=${2:-$1}
  echo "paper: Fig. ${fig#fig} (scenes/$S$fig.sweep)"
  step "$id" "$C" sweep "scenes/$S$fig.sweep" -o "$out/$fig" --threads 1 --progress-every 0
}
tile=$([ $ci = 1 ] && echo 320 || echo 480)
# Fig. 5 (bottom) is the theory's own at every size: the fields across the interface (Supplement S4.2) at the
# contrasts of the Supplement's dispersion figure, kappa = 2 (beta = 0.5) and 0.5 (beta = 2)
echo "paper: Fig. 5"
for k in 2 0.5; do
  step_to "$out/fig5_kappa$k.csv" fig5 "$C" theory fields --kappa $k --Lambda 5 --yI 4 --points 361
done
# the cheaper figures first (at full size: 4d, 2, 3, 4b, 4a, 4c, then 1a, the longest), so that an interrupted run has
# whole figures to show
sweep fig4d
if [ $ci = 1 ]; then
  step fig4d "$C" panel "$out"/fig4d/runs/*_seed=1.h5 --cols width --rows beta --color clone --tile 320 -o "$out/fig4d.png" \
    --title "Fig. 4d (CI size): w = 12 a and 60 a, beta = 0.75, chi = 5 a"
  step fig4d "$C" movie --force "$out/fig4d/runs/width=12_seed=1.h5" --color clone -o "$out/fig4d_w12.mp4" --size 240
else
  # the fronts at t = 10, 20, 30, 40 side by side, as the paper's Fig. 4d
  for w in 12 150; do for k in 10 20 30 40; do
    step fig4d "$C" render "$out/fig4d/runs/width=${w}_seed=1.h5" --frame "$k" --color clone --size 400x1000 \
      -o "$out/fig4d/w${w}_t$k.png"
  done; done
  step fig4d /usr/bin/python3 scripts/compose.py "$out/fig4d.png" \
    "Fig. 4d: chi = 15 a, beta = 0.75, Lambda = 5, Theta2 = 10; clone colours; w = 12 a (stable) and 150 a" \
    "$out"/fig4d/w12_t{10,20,30,40}.png "$out"/fig4d/w150_t{10,20,30,40}.png \
    --labels "w = 12 a, t = 10;w = 12 a, t = 20;w = 12 a, t = 30;w = 12 a, t = 40;w = 150 a, t = 10;w = 150 a, t = 20;w = 150 a, t = 30;w = 150 a, t = 40"
  step fig4d "$C" movie --force "$out/fig4d/runs/width=150_seed=1.h5" --color clone --size 720 -o "$out/fig4d_w150.mp4"
fi
sweep fig2
if [ $ci = 1 ]; then
  step fig2 "$C" panel "$out"/fig2/runs/*_seed=1.h5 --cols chi --rows beta --color type --tile 320 -o "$out/fig2.png" \
    --title "Fig. 2 (CI size): into a passive annulus, Theta2 = 1"
else
  for t2 in 0.1 10; do
    step fig2 "$C" panel "$out"/fig2/runs/theta2=${t2}_*_seed=1.h5 --cols chi --rows beta --color type --tile 400 \
      -o "$out/fig2_theta2_$t2.png" --title "Fig. 2: free colonies into a passive annulus, Theta2 = $t2, R = 6 chi"
    step fig2 "$C" movie --force "$out/fig2/runs/theta2=${t2}_theta1=0.0025_beta=0.75_seed=1.h5" --color type --size 720 \
      -o "$out/fig2_theta2_${t2}_chi10_beta0.75.mp4"
  done
fi
sweep fig3
# Fig. 3a: a snapshot of the channel colony (Theta1 = 1e-2, Theta2 = 1 at CI size; 1e-3, 1 at the paper's), and its movie
r3=$([ $ci = 1 ] && echo "theta1=1e-2_theta2=1_seed=1" || echo "theta1=1e-3_theta2=1_seed=1")
step fig3 "$C" render "$out/fig3/runs/$r3.h5" --color size -o "$out/fig3a.png" --size $([ $ci = 1 ] && echo 400 || echo 600)
step fig3 "$C" movie --force "$out/fig3/runs/$r3.h5" --color size -o "$out/fig3a.mp4" --size $([ $ci = 1 ] && echo 240 || echo 480)
sweep fig4b
step fig4b "$C" panel "$out"/fig4b/runs/*_seed=1.h5 --cols beta --rows theta2 --color type --tile $tile --sinusoid \
  -o "$out/fig4b.png" --title "$([ $ci = 1 ] && echo "Fig. 4b (CI size): channel w = 60 a into a passive slab, chi = 5 a, t = 6" ||
    echo "Fig. 4b, t = 60: chi = 10 a, w = 250 a, Lambda = 5, Theta2 = 10; red: the dominant mode")"
step fig4b "$C" movie --force "$out/fig4b/runs/beta=0.75_seed=1.h5" --color type --sinusoid -o "$out/fig4b_beta0.75.mp4" \
  --size $([ $ci = 1 ] && echo 480 || echo 720)
# Figs. 4a and 4c: their panels are the report's (scripts/report.py measures the runs and draws them)
sweep fig4a
sweep fig4c
sweep fig1a
if [ $ci = 1 ]; then
  step fig1a "$C" panel --sweep "$out/fig1a" --cols model.theta1 --rows model.theta2 --tile 320 -o "$out/fig1a.png" \
    --title "Fig. 1a (CI size): free colonies at R = 4 chi, colour = cell size"
else
  step fig1a "$C" panel --sweep "$out/fig1a" --cols model.theta1 --rows model.theta2 -o "$out/fig1a.png" \
    --title "Fig. 1a: free colonies at R = 8 chi, colour = cell size"
  step fig1a "$C" panel --force --sweep "$out/fig1a" --cols model.theta1 --rows model.theta2 --movie "$out/fig1a.mp4"
fi
# Fig. 1f's sets at t = 5 that Fig. 1a's runs stop before (R = 8 chi first): the same scenes run to t = 5, seconds
sweep fig1f fig1dg
# the continuum limit: its own command at full size (scripts/continuum.sh: hours), the plot at CI size here
if [ $ci = 1 ]; then
  mkdir -p "$out/continuum"
  for k in sigma fronts_free fronts_channel; do
    echo "paper: the continuum limit (scenes/ci_continuum_$k.sweep)"
    step continuum "$C" sweep "scenes/ci_continuum_$k.sweep" -o "$out/continuum/${k#fronts_}" --threads 1 --progress-every 0
  done
fi
echo "paper: the report"
/usr/bin/python3 scripts/report.py "$out" $([ $ci = 1 ] && echo --ci)
echo "paper: $out/index.html"
