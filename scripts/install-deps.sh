#!/usr/bin/env bash
# Install the Debian 12 packages colony needs, by group (each group includes the ones before it):
#   default  build and run: the compiler with OpenMP, CMake, HDF5 (and h5dump), GSL, libinih, Mesa's EGL and OSMesa,
#            libpng, FFmpeg's libraries, FreeType and DejaVu Sans, OpenMPI (colony sweep under mpirun), and
#            python3-dev, numpy and h5py (the Python module and the examples)
#   test     what the test suite adds: the readers it checks colony's files against (ASE, LAMMPS, meshio, ParaView's
#            pvpython, with xvfb for its headless screenshot), ffmpeg/ffprobe (decoding the movies back), pytest, matplotlib
#   all      what the rest adds: clang with libFuzzer and the sanitizers (scripts/fuzz.sh), Chromium, its driver and
#            Selenium (scripts/check_report.py, CI's browser check of the report)
# What each costs on a minimal Debian 12 is measured in README.md ("Start").
set -euo pipefail

GROUPS_ALL=(default test all)
DEFAULT=(
  build-essential cmake pkg-config
  libhdf5-dev hdf5-tools
  libgsl-dev
  libinih-dev
  libosmesa6-dev libegl-dev libegl-mesa0 libgbm-dev libpng-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libfreetype-dev fonts-dejavu-core
  libopenmpi-dev openmpi-bin
  python3-dev python3-numpy python3-h5py
)
TEST=(
  ffmpeg
  python3-pytest python3-matplotlib
  python3-ase lammps python3-meshio python3-paraview xvfb xauth
)
ALL=(
  clang libclang-rt-14-dev libomp-dev
  chromium chromium-driver python3-selenium
)

usage() {
  cat <<'EOF'
usage: scripts/install-deps.sh [GROUP]          install GROUP's Debian packages (default: default)
       scripts/install-deps.sh --list [GROUP]   print GROUP's packages, one a line, and install nothing

GROUP, each including the ones before it:
  default   build and run colony, its C library, its Python module and the examples
  test      default + what the test suite reads colony's files back with (ASE, LAMMPS, meshio,
            ParaView with xvfb, ffprobe, pytest, matplotlib)
  all       test + the fuzzers (clang) and CI's browser check of the report (Chromium, Selenium)

Packages already installed are skipped; the rest go through apt-get (with sudo when not root).
What each group costs on disk: README.md, "Start".
EOF
}

packages() { # the packages of group $1 and of those before it
  case "$1" in
    default) printf '%s\n' "${DEFAULT[@]}" ;;
    test) printf '%s\n' "${DEFAULT[@]}" "${TEST[@]}" ;;
    all) printf '%s\n' "${DEFAULT[@]}" "${TEST[@]}" "${ALL[@]}" ;;
    *) echo "install-deps.sh: unknown group '$1' (expected one of: ${GROUPS_ALL[*]}; see --help)" >&2; return 2 ;;
  esac
}

list=0 group=""
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --list) list=1 ;;
    -*) echo "install-deps.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) [ -z "$group" ] || { echo "install-deps.sh: one GROUP, not '$group' and '$1' (see --help)" >&2; exit 2; }
       group=$1 ;;
  esac
  shift
done
group=${group:-default}
pkgs=$(packages "$group") || exit 2
if [ "$list" = 1 ]; then printf '%s\n' "$pkgs"; exit 0; fi

need=()
for p in $pkgs; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
[ "${#need[@]}" -eq 0 ] && exit 0
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps.sh: not root and no sudo: install as root: apt-get install ${need[*]}" >&2; exit 1; }
  SUDO=sudo
fi
echo "install-deps.sh: installing the '$group' group's ${#need[@]} missing packages: ${need[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}"
