#!/usr/bin/env bash
# Install the Debian 12 packages colony needs to build, test and read its files.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
# compiler with OpenMP and build system; HDF5 and its tools; GSL; libinih (scenes);
# h5py/numpy, with which the tests read the files as users do; EGL (Mesa's surfaceless platform) and OSMesa, libpng and
# FFmpeg's libraries (renderer, movies; ffmpeg/ffprobe decode them back in the tests);
# FreeType and DejaVu Sans (text on figures); clang with its libFuzzer and sanitizer runtimes and OpenMP
# (scripts/fuzz.sh); OpenMPI (colony sweep under mpirun; optional at build time, the tests use it); ASE and
# LAMMPS, which read colony export's files back in the tests (LAMMPS also for bench/lammps.sh); meshio and
# ParaView (pvpython), which read the XDMF of a run back in the tests; Chromium, its driver and Selenium, with which
# CI opens the report of scripts/paper.sh in a real browser (scripts/check_report.py)
PKGS=(
  build-essential cmake pkg-config
  libhdf5-dev hdf5-tools
  libgsl-dev
  libinih-dev
  python3-h5py python3-numpy python3-matplotlib python3-dev python3-pytest
  libosmesa6-dev libegl-dev libegl-mesa0 libgbm-dev libpng-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg
  libfreetype-dev fonts-dejavu-core
  clang libclang-rt-14-dev libomp-dev
  libopenmpi-dev openmpi-bin
  python3-ase lammps python3-meshio python3-paraview
  chromium chromium-driver python3-selenium
)
need=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ "${#need[@]}" -gt 0 ]; then
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}"
fi
