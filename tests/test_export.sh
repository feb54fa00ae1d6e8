#!/usr/bin/env bash
# colony export against its real consumers: the extended XYZ read back by ASE (every frame: count, positions,
# radii, ids, types, velocities, time; a channel's periodic cell), and the LAMMPS dump read by LAMMPS itself
# (read_dump of a frame into a 2D sphere system, written back by write_dump): the values are the HDF5 file's,
# exactly in both (%.17g round-trips a double; write_dump is told to write %.17g too).
#   usage: tests/test_export.sh path/to/colony [WORKDIR]
source "$(dirname "$0")/lib.sh"
cd "$tmp"
py=/usr/bin/python3
small_colony s.ini "t_end = 2" "[output]" "frame_dt = 0.25" "fields = velocity overlap generation"
"$colony" run s.ini -o run.h5 -q 2>/dev/null
printf '[model]\ntheta1 = 1e-2\ntheta2 = 1\n[geometry]\ntype = channel\nwidth = 12\n[run]\nseed = 2\nt_end = 1.5\n[output]\nframe_dt = 0.5\n' >c.ini
"$colony" run c.ini -o ch.h5 -q 2>/dev/null
"$colony" export run.h5 --format extxyz -o run.xyz 2>/dev/null; st=$?
"$colony" export ch.h5 --format extxyz -o ch.xyz 2>/dev/null
check "export extxyz: exit 0" "[ $st -eq 0 ] && [ -s run.xyz ]"
cat >ase_check.py <<'EOS'
import sys, h5py, numpy as np, ase.io
h5, xyz = sys.argv[1], sys.argv[2]
f = h5py.File(h5, "r")
o, t = f["frames/offset"][:], f["frames/time"][:]
frames = ase.io.read(xyz, index=":", format="extxyz")
assert len(frames) == len(t), (len(frames), len(t))
for k, a in enumerate(frames):
    s = slice(o[k], o[k + 1])
    assert len(a) == o[k + 1] - o[k]
    assert np.array_equal(a.positions[:, :2], f["cells/position"][s]) and not a.positions[:, 2].any()
    assert np.array_equal(a.arrays["radius"], f["cells/radius"][s])
    assert np.array_equal(a.arrays["id"], f["cells/id"][s]) and np.array_equal(a.arrays["type"], f["cells/type"][s])
    assert np.array_equal(a.arrays["clone"], f["cells/clone"][s])
    assert a.get_chemical_symbols() == ["C" if x == 0 else "Ar" for x in f["cells/type"][s]]
    if "velocity" in f["cells"]:
        assert np.array_equal(a.arrays["velocity"][:, :2], f["cells/velocity"][s])
        assert np.array_equal(a.get_velocities()[:, :2], f["cells/velocity"][s]) and not a.get_velocities()[:, 2].any()
        assert np.array_equal(a.arrays["overlap"], f["cells/overlap"][s])
    assert a.info["Time"] == t[k]
    if f.attrs["geometry"] == "channel":
        assert list(a.pbc) == [True, False, False] and a.cell[0, 0] == f.attrs["width"]
    else:
        assert not a.pbc.any()
print(len(frames), "frames,", o[-1], "rows")
EOS
out=$($py ase_check.py run.h5 run.xyz 2>&1)
check "ASE reads the extxyz: every frame's positions, radii, ids, types (species C, Ar), clones, velocities (atoms.get_velocities()), overlaps, time ($out)" "[ \$? -eq 0 ] && $py ase_check.py run.h5 run.xyz >/dev/null 2>&1"
check "ASE reads a channel's extxyz: the periodic cell of width w, pbc T F F" "$py ase_check.py ch.h5 ch.xyz >/dev/null 2>&1"
"$colony" export run.h5 --format lammps-dump --frames -1 -o last.dump 2>/dev/null; st=$?
check "export lammps-dump --frames -1: exit 0, one frame" "[ $st -eq 0 ] && [ \$(grep -c 'ITEM: TIMESTEP' last.dump) -eq 1 ]"
step=$(sed -n 2p last.dump)
read -r x0 x1 < <(sed -n 6p last.dump)
read -r y0 y1 < <(sed -n 7p last.dump)
cat >in.check <<EOS
units lj
dimension 2
atom_style sphere
boundary f f p
region box block $x0 $x1 $y0 $y1 -0.5 0.5
create_box 2 box
read_dump last.dump $step x y box yes add keep
write_dump all custom back.dump id type x y modify format float %.17g
EOS
if command -v lmp >/dev/null; then
  lmp -in in.check -log none -screen none; st=$?
  cat >lmp_check.py <<'EOS'
import h5py, numpy as np
f = h5py.File("run.h5", "r")
o = f["frames/offset"][:]
s = slice(o[-2], o[-1])
d = np.loadtxt("back.dump", skiprows=9)
d = d[np.argsort(d[:, 0])]
i = np.argsort(f["cells/id"][s])
assert len(d) == o[-1] - o[-2]
assert np.array_equal(d[:, 0], f["cells/id"][s][i] + 1)
assert np.allclose(d[:, 2:4], f["cells/position"][s][i], rtol=0, atol=0), abs(d[:, 2:4] - f["cells/position"][s][i]).max()
print(len(d))
EOS
  n=$($py lmp_check.py 2>&1)
  check "LAMMPS read_dump takes the dump: $n atoms, their ids and positions exactly (write_dump at %.17g; Debian's LAMMPS of 2021 reads no type or z in 2D)" \
    "[ $st -eq 0 ] && $py lmp_check.py >/dev/null 2>&1"
  # a data file: read_data gives LAMMPS the radii (as diameters), types, velocities and, for a channel, its periodic box
  printf '[model]\ntheta1 = 1e-2\ntheta2 = 1\n[geometry]\ntype = channel\nwidth = 12\n[run]\nseed = 2\nt_end = 1.5\n[output]\nframe_dt = 0.5\nfields = velocity\n' >cv.ini
  "$colony" run cv.ini -o cv.h5 -q 2>/dev/null
  for r in run cv; do
    "$colony" export $r.h5 --format lammps-data -o $r.data 2>/dev/null
    [ $r = cv ] && bnd="p f p" || bnd="f f p"
    printf 'units lj\ndimension 2\natom_style sphere\nboundary %s\nread_data %s.data\nwrite_dump all custom %s_back.dump id type diameter x y vx vy modify format float %%.17g\n' \
      "$bnd" $r $r >in_$r.data
    lmp -in in_$r.data -log none -screen none; st=$?
    n=$($py - $r <<'EOS'
import sys, h5py, numpy as np
r = sys.argv[1]
f = h5py.File(r + ".h5", "r")
o = f["frames/offset"][:]
s = slice(o[-2], o[-1])
d = np.loadtxt(r + "_back.dump", skiprows=9)
d = d[np.argsort(d[:, 0])]
i = np.argsort(f["cells/id"][s])
assert len(d) == o[-1] - o[-2]
assert np.array_equal(d[:, 0], f["cells/id"][s][i] + 1) and np.array_equal(d[:, 1], f["cells/type"][s][i] + 1)
assert np.array_equal(d[:, 2], 2 * f["cells/radius"][s][i])
assert np.array_equal(d[:, 3:5], f["cells/position"][s][i]), abs(d[:, 3:5] - f["cells/position"][s][i]).max()
assert np.array_equal(d[:, 5:7], f["cells/velocity"][s][i])
box = open(r + "_back.dump").read().split("ITEM: BOX BOUNDS")[1].split("\n")
if r == "cv":
    assert box[0].split()[:2] == ["pp", "ff"] and [float(x) for x in box[1].split()] == [0, 12], box[:2]
print(len(d))
EOS
)
    check "LAMMPS read_data takes the $r lammps-data ($bnd): $n atoms, their ids, types, diameters 2 a_i, positions and velocities exactly" \
      "[ $st -eq 0 ] && [ -n '$n' ] && [ '$n' -gt 0 ]"
  done
else
  echo "skip - LAMMPS (lmp) not installed"
fi
"$colony" export run.h5 --format lammps-data --frames 0:2 -o many.data 2>e.txt; st=$?
check "lammps-data of several frames is refused (exit $st): a data file holds one" "[ $st -eq 2 ] && grep -q 'holds one frame' e.txt && [ ! -e many.data ]"
"$colony" export run.h5 --format extxyz --frames 3:99 -o x.xyz 2>e.txt; st=$?
check "--frames outside the run: exit 2, '$(cat e.txt)'" "[ $st -eq 2 ] && grep -q 'outside' e.txt && [ ! -e x.xyz ]"
"$colony" export run.h5 --format pdb -o x.pdb 2>/dev/null
check "--format pdb: exit 2" "[ $? -eq 2 ]"
finish
