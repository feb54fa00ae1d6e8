#!/usr/bin/env bash
# The two GL backends draw the same image: a frame rendered with COLONY_GL=egl (Mesa's surfaceless EGL) and
# with COLONY_GL=osmesa agrees per channel within 1/255 on all but 0.1 % of the pixels (both are Mesa's
# llvmpipe: the bound allows for rounding in a different code path, no more); each render's summary names its
# backend; a bad COLONY_GL is an error. A build with one backend only checks that one.
#   usage: tests/test_gl_backends.sh path/to/colony [WORKDIR]
source "$(dirname "$0")/lib.sh"
cd "$tmp"
small_colony s.ini "t_end = 4" "[output]" "frame_dt = 1"
"$colony" run s.ini -o run.h5 -q --no-xdmf 2>/dev/null
have=""
for b in egl osmesa; do
  if COLONY_GL=$b "$colony" render run.h5 -o $b.png --size 800x600 --outline 2>$b.err; then
    have="$have $b"
    check "COLONY_GL=$b: the summary names the backend ($(grep -o '; [^;]*)$' $b.err))" \
      "grep -qi '$([ $b = egl ] && echo 'EGL 1' || echo 'OSMesa')' $b.err"
  else
    echo "skip - COLONY_GL=$b: $(head -c 200 $b.err)"
  fi
done
if [ "$have" = " egl osmesa" ]; then
  out=$(/usr/bin/python3 -c "
import numpy as np
from PIL import Image
a = np.asarray(Image.open('egl.png')).astype(int); b = np.asarray(Image.open('osmesa.png')).astype(int)
d = np.abs(a - b).max(axis=2)
print('%.5f %d' % ((d > 1).mean(), d.max()))")
  check "EGL and OSMesa images agree within 1/255 on all but 0.1 % of the pixels (fraction beyond, max difference: $out)" \
    "/usr/bin/python3 -c 'import sys; f = float(\"$out\".split()[0]); sys.exit(0 if f <= 0.001 else 1)'"
fi
COLONY_GL=vulkan "$colony" render run.h5 -o x.png 2>e.txt; st=$?
check "COLONY_GL=vulkan: exit 1, '$(head -c 120 e.txt)'" "[ $st -eq 1 ] && grep -q 'expected egl or osmesa' e.txt && [ ! -e x.png ]"
"$colony" render run.h5 -o default.png 2>d.err
check "unset: the first that works ($(grep -o '; [^;]*)$' d.err))" "[ -s default.png ]"
finish
