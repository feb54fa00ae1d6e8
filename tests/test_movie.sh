#!/usr/bin/env bash
# colony render and colony movie end to end: the MP4 decodes as H.264 with the right frame count, size,
# duration and colour tags, and a decoded frame's mean colour is close to the PNG of the same frame.
# usage: test_movie.sh COLONY TMPDIR
source "$(dirname "$0")/lib.sh"
"$colony" run "$here/scenes/ci_free.ini" -o "$tmp/run.h5" --set output.frame_dt=0.25 -q
nf=$(/usr/bin/python3 -c "import h5py; print(len(h5py.File('$tmp/run.h5')['frames/time']))")
"$colony" movie "$tmp/run.h5" -o "$tmp/run.mp4" --size 320x240 --fps 5 2>/dev/null
check "colony movie exits 0" "[ $? -eq 0 ]"
probe() { ffprobe -v error -select_streams v:0 -show_entries "stream=$1" -of default=nw=1:nk=1 "$tmp/run.mp4"; }
check "codec h264" "[ '$(probe codec_name)' = h264 ]"
check "yuv420p, 320x240" "[ '$(probe pix_fmt)' = yuv420p ] && [ '$(probe width)' = 320 ] && [ '$(probe height)' = 240 ]"
check "BT.709 tags" "[ '$(probe color_space)' = bt709 ] && [ '$(probe color_primaries)' = bt709 ]"
decoded=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of default=nw=1:nk=1 "$tmp/run.mp4")
check "every stored frame decodes ($decoded of $nf)" "[ '$decoded' = '$nf' ]"
cp "$tmp/run.mp4" "$tmp/keep.mp4"
"$colony" movie "$tmp/run.h5" -o "$tmp/keep.mp4" --color nosuchfield 2>/dev/null
rc=$?
check "a bad --color fails (exit $rc) and leaves the existing movie as it was" "[ $rc -ne 0 ] && cmp -s '$tmp/run.mp4' '$tmp/keep.mp4'"
dur=$(probe duration)
check "duration = frames / fps ($dur s for $nf frames at 5 fps)" "/usr/bin/python3 -c 'import sys; sys.exit(0 if abs($dur - $nf / 5) < 1e-6 else 1)'"
check "faststart: the moov box comes before mdat" "/usr/bin/python3 -c \"d=open('$tmp/run.mp4','rb').read(); import sys; sys.exit(0 if 0 <= d.find(b'moov') < d.find(b'mdat') else 1)\""
# the last frame, decoded, against the PNG of the same frame at the same size and view
"$colony" render "$tmp/run.h5" --frame last --size 320x240 -o "$tmp/last.png" 2>/dev/null
ffmpeg -v error -y -i "$tmp/run.mp4" -vf "select=eq(n\,$((nf - 1)))" -vsync 0 -frames:v 1 "$tmp/dec.png"
check "decoded last frame's mean colour within 2/255 per channel of the PNG's (yuv420p, crf 20)" \
  "/usr/bin/python3 -c \"
import sys, zlib, struct
import numpy as np
def load(p):
    import subprocess
    raw = subprocess.run(['ffmpeg','-v','error','-i',p,'-f','rawvideo','-pix_fmt','rgb24','-'], capture_output=True).stdout
    return np.frombuffer(raw, np.uint8).reshape(240, 320, 3).astype(float)
a, b = load('$tmp/last.png'), load('$tmp/dec.png')
d = np.abs(a.mean(axis=(0,1)) - b.mean(axis=(0,1)))
print('# mean colour difference per channel', d)
sys.exit(0 if d.max() < 2 else 1)
\""
check "PNG text chunks carry time and colour field" "grep -aq 'colony:time' '$tmp/last.png' && grep -aq 'colony:color' '$tmp/last.png'"
# the scale bar: its length in pixels, converted with the view stored in the PNG, equals its label
"$colony" render "$tmp/run.h5" --size 800x800 -o "$tmp/sb.png" 2>/dev/null
check "scale bar length in pixels matches its label (within 1 px)" "/usr/bin/python3 -c \"
import sys, subprocess, re
import numpy as np
d = open('$tmp/sb.png', 'rb').read()
view = [float(x) for x in re.search(rb'colony:view\\x00([-0-9.e ]+)', d).group(1).split()]
lab = float(re.search(rb'colony:scalebar_a\\x00([0-9.e+-]+)', d).group(1))
raw = subprocess.run(['ffmpeg','-v','error','-i','$tmp/sb.png','-f','rawvideo','-pix_fmt','rgb24','-'], capture_output=True).stdout
im = np.frombuffer(raw, np.uint8).reshape(800, 800, 3).astype(int)
ink = (np.abs(im - 20).max(axis=2) <= 2)
best = 0
for y in range(700, 800):           # the bar sits in the bottom-right corner
    row = ink[y, 400:]
    run = n = 0
    for v in row:
        n = n + 1 if v else 0
        run = max(run, n)
    best = max(best, run)
want = lab * 800 / (view[2] - view[0])
print('# bar %d px, label %g a = %.2f px' % (best, lab, want))
sys.exit(0 if abs(best - want) <= 1 else 1)
\""
"$colony" movie "$tmp/nope.h5" -o "$tmp/x.mp4" 2>/dev/null
check "a missing run is an error" "[ $? -ne 0 ]"

# a run and its restart as one movie: the restart's first frame (the checkpoint's state, stored by both) once
"$colony" run "$here/scenes/ci_free.ini" -q --set run.stop_R_chi=100 --set run.t_end=2 --set output.frame_dt=0.25 -o "$tmp/chainA.h5"
"$colony" run --restart "$tmp/chainA.h5" -q --set run.t_end=3 -o "$tmp/chainB.h5"
"$colony" run "$here/scenes/ci_free.ini" -q --set run.stop_R_chi=100 --set run.t_end=3 --set output.frame_dt=0.25 -o "$tmp/chainAB.h5"
"$colony" movie "$tmp/chainA.h5" "$tmp/chainB.h5" --size 256 -o "$tmp/chain.mp4" 2>/dev/null
"$colony" movie "$tmp/chainAB.h5" --size 256 -o "$tmp/whole.mp4" 2>/dev/null
nchain=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$tmp/chain.mp4")
nwhole=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$tmp/whole.mp4")
nstored=$(/usr/bin/python3 -c "import h5py; print(len(h5py.File('$tmp/chainAB.h5')['frames/time']))")
check "a run and its restart make one movie: $nchain frames, as the uninterrupted run's $nwhole (its file stores $nstored)" \
  "[ '$nchain' = '$nwhole' ] && [ '$nwhole' = '$nstored' ]"
# in situ: colony run --movie and --frames render every stored frame while the run goes (through the public
# API's frame callback), and its file is the one a run without them writes
"$colony" run "$here/scenes/ci_free.ini" -o "$tmp/insitu.h5" --set output.frame_dt=0.25 --movie "$tmp/insitu.mp4" \
  --frames "$tmp/insitu_frames" --size 160 -q 2> "$tmp/insitu.err"
rc=$?
ni=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of default=nw=1:nk=1 "$tmp/insitu.mp4" 2>/dev/null)
np=$(ls "$tmp/insitu_frames"/frame_*.png 2>/dev/null | wc -l)
check "colony run --movie --frames: exit $rc, $ni movie frames and $np PNGs for the run's $nf frames" \
  "[ $rc -eq 0 ] && [ '$ni' = '$nf' ] && [ '$np' = '$nf' ]"
check "its file is the run's without renders" "/usr/bin/python3 '$here/tests/h5compare.py' '$tmp/insitu.h5' '$tmp/run.h5'"
# run --movie frames what colony movie frames: a colony in a passive annulus wider than its stop size (Fig. 2, small:
# chi = 5 a, the medium out to 4 chi, stop at R = 2.5 chi) is drawn whole, every particle of the last frame inside
# the last PNG's view (colony:view), as colony render's view of that frame holds it too
small_colony "$tmp/ring.ini" "stop_R_chi = 2.5" "[medium]" "beta = 0.1" "radius = 4" "[output]" "frame_dt = 0.5"
"$colony" run "$tmp/ring.ini" -o "$tmp/ring.h5" --frames "$tmp/ring_frames" --size 200 -q 2>/dev/null
last=$(ls "$tmp/ring_frames"/frame_*.png 2>/dev/null | tail -1)
check "run --frames of a colony in a medium wider than its stop size: the last picture's view holds every particle of the last frame" "/usr/bin/python3 - '$tmp/ring.h5' '$last' <<'PY'
import sys, struct, zlib, h5py
def text(png):  # the tEXt chunks of a PNG
    b, k, out = open(png, 'rb').read(), 8, {}
    while k < len(b):
        n, t = struct.unpack('>I4s', b[k:k + 8])
        if t == b'tEXt':
            key, val = b[k + 8:k + 8 + n].split(b'\\0', 1)
            out[key.decode()] = val.decode()
        k += 12 + n
    return out
x0, y0, x1, y1 = map(float, text(sys.argv[2])['colony:view'].split())
f = h5py.File(sys.argv[1])
o = f['frames/offset'][:]
p, r = f['cells/position'][o[-2]:o[-1]], f['cells/radius'][o[-2]:o[-1]]
inside = (p[:, 0] - r >= x0) & (p[:, 0] + r <= x1) & (p[:, 1] - r >= y0) & (p[:, 1] + r <= y1)
print('# view', x0, y0, x1, y1, 'particles outside', int((~inside).sum()), 'of', len(r))
sys.exit(0 if inside.all() and (f['cells/type'][o[-2]:o[-1]] == 1).any() else 1)
PY"
# every particle type drawn has a legend entry: with --color size the passive particles (grey, outside the colour
# map) get a grey swatch in the legend band below the colony; a run without any has no such grey there
"$colony" render "$tmp/ring.h5" -o "$tmp/ring_size.png" --size 400 2>/dev/null
"$colony" render "$tmp/run.h5" -o "$tmp/plain_size.png" --size 400 2>/dev/null
greys() { # the legend band's (bottom 12 %, left half) pixels of the passive grey (190 or the renderer's NaN 191)
  ffmpeg -v error -i "$1" -f rawvideo -pix_fmt rgb24 - | /usr/bin/python3 -c "
import sys, numpy as np
b = np.frombuffer(sys.stdin.buffer.read(), np.uint8).reshape(400, -1, 3).astype(int)
band = b[int(400 * 0.88):, : b.shape[1] // 2]
g = ((abs(band[..., 0] - 190) <= 1) & (band[..., 0] == band[..., 1]) & (band[..., 1] == band[..., 2])).astype(int)
c = g.cumsum(0).cumsum(1)  # 4 x 4 blocks all grey: a swatch, not a text edge's antialiasing
w = c[4:, 4:] - c[:-4, 4:] - c[4:, :-4] + c[:-4, :-4]
print(int((w == 16).sum()))"
}
ng=$(greys "$tmp/ring_size.png"); n0=$(greys "$tmp/plain_size.png")
check "render --color size of a run with passive particles: a grey legend swatch ($ng grey 4x4 blocks; $n0 without passive particles)" \
  "[ '$ng' -ge 1 ] && [ '$n0' -eq 0 ]"
# panels: each tile's scale bar is round in chi (1, 2 or 5 times a power of ten), the unit the tiles share
"$colony" run "$tmp/ring.ini" -o "$tmp/ring2.h5" --set model.theta1=0.003 --set run.stop_R_chi=2 -q 2>/dev/null
"$colony" panel "$tmp/ring.h5" "$tmp/ring2.h5" -o "$tmp/panel.png" 2>/dev/null
bars=$(/usr/bin/python3 - "$tmp/panel.png" <<'PY'
import struct, sys
b, k = open(sys.argv[1], "rb").read(), 8
while k < len(b):  # the tEXt chunk colony:scalebars_chi, by its length (not a pattern over the bytes)
    n, t = struct.unpack(">I4s", b[k:k + 8])
    if t == b"tEXt" and b[k + 8:k + 8 + n].startswith(b"colony:scalebars_chi\0"):
        print(b[k + 8:k + 8 + n].split(b"\0", 1)[1].decode())
    k += 12 + n
PY
)
check "panel scale bars round in chi: '$bars'" "/usr/bin/python3 -c '
import math, sys
v = [float(x) for x in sys.argv[1].split()]
ok = len(v) == 2 and all(round(x / 10 ** math.floor(math.log10(x)), 9) in (1, 2, 5) for x in v)
sys.exit(0 if ok else 1)' '$bars'"
# legend labels apart: under --color type the gap between "active" and "passive" (the widest run of columns without
# ink in the label row) is at least 3/4 of a swatch (the rule gives max(swatch/2, 2/3 of a line); the old one
# swatch/2, with letters 1-3 px apart)
"$colony" render "$tmp/ring.h5" --color type --size 400 -o "$tmp/legend.png" 2>/dev/null
gap=$(ffmpeg -v error -i "$tmp/legend.png" -f rawvideo -pix_fmt rgb24 - | /usr/bin/python3 -c "
import sys, numpy as np
b = np.frombuffer(sys.stdin.buffer.read(), np.uint8).reshape(400, -1, 3).astype(int)
band = b[320:, : b.shape[1] // 2]
g = (abs(band[..., 0] - 68) <= 2) & (abs(band[..., 1] - 140) <= 2) & (abs(band[..., 2] - 90) <= 2)  # the active swatch
ys, xs = np.nonzero(g)
ink = (band[ys.max() + 2:, :].max(2) < 120).any(0)
cols = np.nonzero(ink)[0]
print(xs.max() - xs.min() + 1, int(np.diff(cols).max() - 1) if len(cols) > 1 else 0)")
read -r sw gp <<< "$gap"
check "legend labels apart: 'active' and 'passive' $gp px apart for a swatch of $sw px (at least 3/4 of it)" \
  "[ -n '$gp' ] && [ \$((4 * ${gp:-0})) -ge \$((3 * ${sw:-99})) ]"
finish
