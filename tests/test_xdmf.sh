#!/usr/bin/env bash
# XDMF for ParaView, VisIt and meshio: colony run writes RUN.xmf and RUN.xmf.hdf5 beside RUN.h5; every frame
# read back through the XDMF equals the HDF5 file's rows (meshio's time-series reader; ParaView's own Xdmf3
# reader under pvpython, headless, when installed), the companion holds views (HDF5 virtual datasets), not
# copies, and the three files moved together still open.
#   usage: tests/test_xdmf.sh path/to/colony [WORKDIR]
source "$(dirname "$0")/lib.sh"
cd "$tmp"
py=/usr/bin/python3
small_colony s.ini "t_end = 3" "[output]" "frame_dt = 0.25" "fields = velocity overlap"
"$colony" run s.ini -o run.h5 -q 2>/dev/null; st=$?
check "colony run writes run.xmf and run.xmf.hdf5 beside run.h5" "[ $st -eq 0 ] && [ -s run.xmf ] && [ -s run.xmf.hdf5 ]"
"$colony" run s.ini -o bare.h5 -q --no-xdmf 2>/dev/null
check "--no-xdmf writes none" "[ -s bare.h5 ] && [ ! -e bare.xmf ] && [ ! -e bare.xmf.hdf5 ]"
cat >meshio_check.py <<'EOS'
import sys, h5py, numpy as np, meshio
run, xmf = sys.argv[1], sys.argv[2]
f = h5py.File(run, "r")
o, t = f["frames/offset"][:], f["frames/time"][:]
with meshio.xdmf.TimeSeriesReader(xmf) as r:
    pts, cells = r.read_points_cells()
    assert r.num_steps == len(t), (r.num_steps, len(t))
    assert np.array_equal(pts, f["cells/position"][o[0]:o[1]]) and cells[0].type == "vertex"
    for k in range(r.num_steps):
        tk, pd, _ = r.read_data(k)
        s = slice(o[k], o[k + 1])
        assert tk == t[k]
        for name in ("position", "radius", "type", "id", "clone", "velocity", "overlap"):
            assert np.array_equal(pd[name], f["cells/" + name][s]), (k, name)
print(r.num_steps, "frames,", o[-1], "rows")
EOS
out=$($py meshio_check.py run.h5 run.xmf 2>&1); st=$?
check "meshio's XDMF time-series reader: every frame's time, positions, radii, types, ids, clones, velocities, overlaps ($out)" "[ $st -eq 0 ]"
views=$($py -c "
import h5py
g = h5py.File('run.xmf.hdf5', 'r')
ds = []
g.visititems(lambda n, o: ds.append(o) if isinstance(o, h5py.Dataset) else None)
print(sum(d.is_virtual for d in ds), len(ds))")
check "the companion's datasets are views ($views virtual: all but /connectivity)" \
  "[ \"\$(echo $views | cut -d' ' -f1)\" -eq \$((\$(echo $views | cut -d' ' -f2) - 1)) ]"
# colony join writes the joined file's own XDMF, read as exactly (a run continued to t = 5 and joined)
"$colony" run --restart run.h5 -o cont.h5 -q --set run.t_end=5 2>/dev/null
"$colony" join run.h5 cont.h5 -o joined.h5 2>/dev/null; st=$?
out=$($py meshio_check.py joined.h5 joined.xmf 2>&1); st2=$?
check "colony join writes joined.xmf, read exactly by meshio ($out)" "[ $st -eq 0 ] && [ $st2 -eq 0 ] && [ -s joined.xmf.hdf5 ]"
"$colony" join run.h5 cont.h5 -o joined.xmf 2>/dev/null
check "join -o X.xmf over colony's own XDMF of that name: refused without --force (it is not data)" "[ \$? -eq 2 ] && grep -q Xdmf joined.xmf"
"$colony" join run.h5 cont.h5 -o joined.xmf --force 2>/dev/null
check "a joined file named X.xmf stays HDF5 (its XDMF is X.xmf.xmf)" \
  "$py -c \"import h5py; h5py.File('joined.xmf', 'r')['frames/time']\" && [ -s joined.xmf.xmf ]"
"$colony" join run.h5 cont.h5 -o joined2.h5 --no-xdmf 2>/dev/null
check "colony join --no-xdmf writes none" "[ -s joined2.h5 ] && [ ! -e joined2.xmf ]"
mkdir moved && mv run.h5 run.xmf run.xmf.hdf5 moved/
out=$($py meshio_check.py moved/run.h5 moved/run.xmf 2>&1); st=$?
check "the three files moved to another folder still read ($out)" "[ $st -eq 0 ]"
if command -v pvpython >/dev/null; then
  cat >pv_check.py <<'EOS'
import os, sys, h5py
from paraview.simple import Xdmf3ReaderS
from paraview import servermanager as sm
from vtk.util.numpy_support import vtk_to_numpy
import numpy as np
f = h5py.File("moved/run.h5", "r")
o, t = f["frames/offset"][:], f["frames/time"][:]
r = Xdmf3ReaderS(FileName=[os.path.abspath("moved/run.xmf")])
ts = r.TimestepValues
assert len(ts) == len(t) and np.allclose(ts, t, rtol=0, atol=0), (len(ts), len(t))
for k in range(len(t)):
    r.UpdatePipeline(ts[k])
    d = sm.Fetch(r)
    s = slice(o[k], o[k + 1])
    assert d.GetNumberOfPoints() == o[k + 1] - o[k]
    assert np.array_equal(vtk_to_numpy(d.GetPoints().GetData())[:, :2], f["cells/position"][s])
    assert np.array_equal(vtk_to_numpy(d.GetPointData().GetArray("radius")), f["cells/radius"][s])
print(len(t), "frames")
EOS
  out=$(timeout 300 pvpython pv_check.py 2>&1 | tail -1)
  check "ParaView (pvpython, its Xdmf3 reader, headless): every frame's points and radii ($out)" "[ \"\$out\" = '$(h5_frames moved/run.h5 | awk '{print $1 - 1}') frames' ]"
  # the README's picture in ParaView, headless: xvfb-run -a pvpython scripts/paraview_screenshot.py RUN.xmf OUT.png
  if command -v xvfb-run >/dev/null; then
    # once more after a failure: on a loaded machine ParaView's first connection to a fresh Xvfb is now and then
    # refused ("bad X server connection"; seen 4 times in ~20 runs here, never twice in a row)
    for try in 1 2; do
      timeout 300 xvfb-run -a -n $((200 + $$ % 500)) -e xvfb.err pvpython "$here/scripts/paraview_screenshot.py" moved/run.xmf pv.png --size 400 400 >pv.out 2>&1; st=$?
      [ $st -eq 0 ] && break
    done
    px=$(ffmpeg -v error -i pv.png -f rawvideo -pix_fmt rgb24 - 2>/dev/null | $py -c "
import sys, numpy as np
b = np.frombuffer(sys.stdin.buffer.read(), np.uint8).reshape(-1, 3).astype(int)
print(int((b.max(1) - b.min(1) > 40).sum()))")  # coloured pixels: the discs, not the white background
    check "xvfb-run -a pvpython scripts/paraview_screenshot.py RUN.xmf OUT.png: exit $st, a picture of the discs ($px coloured pixels of 160000)" \
      "[ $st -eq 0 ] && [ '${px:-0}' -gt 2000 ]"
  else
    echo "skip - xvfb-run not installed (scripts/install-deps.sh test installs xvfb): no ParaView screenshot"
  fi
  env -u DISPLAY pvpython "$here/scripts/paraview_screenshot.py" moved/run.xmf nodisp.png >/dev/null 2>pv.err; st=$?
  check "... without a display it says to use xvfb-run (exit $st) instead of crashing" "[ $st -eq 2 ] && grep -q 'xvfb-run -a pvpython' pv.err"
else
  echo "skip - ParaView (pvpython) not installed"
fi
"$colony" export moved/run.h5 --format xdmf -o again.xmf 2>/dev/null; st=$?
out=$($py meshio_check.py moved/run.h5 again.xmf 2>&1)
check "colony export --format xdmf into another folder (absolute view targets): reads back ($out)" "[ $st -eq 0 ] && $py meshio_check.py moved/run.h5 again.xmf >/dev/null 2>&1"
finish
