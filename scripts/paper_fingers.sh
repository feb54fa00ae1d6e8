#!/usr/bin/env bash
# The paper's fingering figures at full size (not in CI): one command each, into out/paper/ (or OUTDIR).
#   scripts/paper_fingers.sh fig4b [OUTDIR]  Fig. 4b: chi = 10 a, w = 250 a, Lambda = 5, Theta2 = 10, to t = 60,
#                                            beta = 0.02, 0.1, 0.75 (scenes/fig4_channel_medium.ini), the
#                                            dominant measured mode's sinusoid drawn over each front (the panel at
#                                            t = 60, one image each at t = 40); a movie each
#   scripts/paper_fingers.sh fig4d [OUTDIR]  Fig. 4d: chi = 15 a, beta = 0.75, w = 12 a (stable) and 150 a,
#                                            to t = 40 (scenes/fig4c_stable.ini), the fronts at t = 10, 20, 30, 40 in
#                                            clone colours; a movie of the wide one
#   scripts/paper_fingers.sh fig2 [OUTDIR]   Fig. 2: free colonies into a passive annulus (scenes/fig2_medium.ini),
#                                            chi = 5, 10, 20 a x beta = 0.1, 0.75, 2, at Theta2 = 0.1 and 10, grown
#                                            to R = 6 chi inside an annulus to 8 chi; one panel per Theta2, a movie each
#                                            of the chi = 10 a, beta = 0.75 and 2 runs
#   scripts/paper_fingers.sh all [OUTDIR]
# A run already in OUTDIR/runs is not run again (delete it to redo); each run's wall time goes to
# OUTDIR/wall_times.csv. Needs build/colony (and Debian's python3-matplotlib for Fig. 4d's layout).
set -euo pipefail
cd "$(dirname "$0")/.."
usage() { echo "usage: scripts/paper_fingers.sh fig2|fig4b|fig4d|all [OUTDIR]   (default OUTDIR out/paper)"; }
case ${1:-} in
  -h|--help) usage; sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  fig2|fig4b|fig4d|all) ;;
  *) usage >&2; exit 2 ;;
esac
what=$1
out=${2:-out/paper}
C=${COLONY_BIN:-./build/colony}  # COLONY_BIN: another build
threads=${COLONY_THREADS:-2}
mkdir -p "$out/runs"
[ -f "$out/wall_times.csv" ] || echo "run,scene,overrides,wall_s,summary" > "$out/wall_times.csv"

run() { # name scene overrides...: the run, its wall time recorded
  local name=$1 scene=$2; shift 2
  local h5="$out/runs/$name.h5" sets=() o
  if [ -f "$h5" ]; then echo "paper: $name exists, not run again"; return; fi
  for o in "$@"; do sets+=(--set "$o"); done
  echo "paper: $name ($scene $*)"
  local t0 t1
  t0=$(date +%s.%N)
  "$C" run "scenes/$scene" --threads "$threads" -o "$h5.part" "${sets[@]}" 2> "$out/runs/$name.log"
  t1=$(date +%s.%N)
  mv "$h5.part" "$h5"
  local wall
  wall=$(awk "BEGIN{printf \"%.0f\", $t1 - $t0}")
  echo "$name,$scene,$*,$wall,\"$(grep -m1 'colony: t_end\|colony: stop' "$out/runs/$name.log" | tr -d '"' || true)\"" >> "$out/wall_times.csv"
  echo "paper: $name: ${wall} s"
}

fig4b() {
  for b in 0.75 0.1 0.02; do run "fig4b_beta$b" fig4_channel_medium.ini "medium.beta=$b"; done
  "$C" panel "$out"/runs/fig4b_beta{0.02,0.1,0.75}.h5 --cols beta --rows theta2 --color type --sinusoid --tile 600 \
    -o "$out/fig4b.png" --title "Fig. 4b, t = 60: chi = 10 a, w = 250 a, Theta2 = 10; red: dominant mode"
  for b in 0.75 0.1 0.02; do
    "$C" movie "$out/runs/fig4b_beta$b.h5" --color type --sinusoid --size 720 -o "$out/fig4b_beta$b.mp4"
    "$C" render "$out/runs/fig4b_beta$b.h5" --frame 40 --color type --sinusoid --size 1000 -o "$out/fig4b_beta${b}_t40.png"
  done
}

fig4d() {
  run fig4d_w12 fig4c_stable.ini run.t_end=40
  run fig4d_w150 fig4c_stable.ini geometry.width=150 run.t_end=40
  local w k
  for w in 12 150; do for k in 10 20 30 40; do
    "$C" render "$out/runs/fig4d_w$w.h5" --frame "$k" --color clone --size 400x1000 -o "$out/runs/fig4d_w${w}_t$k.png"
  done; done
  /usr/bin/python3 - "$out" <<'PY'
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out = sys.argv[1]
fig, ax = plt.subplots(1, 8, figsize=(16, 5.6), gridspec_kw=dict(width_ratios=[1] * 8))
for i, (w, k) in enumerate([(w, k) for w in (12, 150) for k in (10, 20, 30, 40)]):
    ax[i].imshow(plt.imread("%s/runs/fig4d_w%d_t%d.png" % (out, w, k)))
    ax[i].set_title("w = %d a, t = %d t*" % (w, k), fontsize=9)
    ax[i].axis("off")
fig.suptitle("Fig. 4d: chi = 15 a, beta = 0.75, Lambda = 5, Theta2 = 10; clone colours; w = 12 a (stable) and 150 a")
fig.tight_layout()
fig.savefig("%s/fig4d.png" % out, dpi=110)
PY
  "$C" movie "$out/runs/fig4d_w150.h5" --color clone --size 720 -o "$out/fig4d_w150.mp4"
}

fig2() {
  local t2 chi b t1
  for t2 in 10 0.1; do for chi in 5 10 20; do for b in 0.1 0.75 2; do
    t1=$(awk "BEGIN{printf \"%.10g\", 1/(4*$chi*$chi)}")
    run "fig2_t${t2}_chi${chi}_beta$b" fig2_medium.ini "model.theta1=$t1" "model.theta2=$t2" "medium.beta=$b"
  done; done
    "$C" panel "$out"/runs/fig2_t${t2}_chi*_beta*.h5 --cols chi --rows beta --color type --tile 400 \
      -o "$out/fig2_theta2_$t2.png" --title "Fig. 2: free colonies into a passive annulus, Theta2 = $t2, R = 6 chi"
    for b in 0.75 2; do  # the fingering rows (beta >= 0.75), at chi = 10 a
      "$C" movie "$out/runs/fig2_t${t2}_chi10_beta$b.h5" --color type --size 720 -o "$out/fig2_theta2_${t2}_chi10_beta$b.mp4"
    done
  done
}

case $what in
  fig2) fig2 ;;
  fig4b) fig4b ;;
  fig4d) fig4d ;;
  all) fig4b; fig4d; fig2 ;;
esac
ls -1 "$out"/*.png "$out"/*.mp4 2>/dev/null || true
