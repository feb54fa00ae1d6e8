"""A picture of a colony run in ParaView, headless: the run's XDMF (RUN.xmf, which colony run writes beside RUN.h5)
read by ParaView's Xdmf3 reader, one frame's particles drawn as discs of their radius (Point Gaussian, scale by
radius) coloured by a field, saved as a PNG.

    xvfb-run -a pvpython scripts/paraview_screenshot.py RUN.xmf OUT.png [--frame K] [--color FIELD] [--size W H]

Debian's ParaView is built for X: its pvpython and pvbatch crash rendering without a display (SIGSEGV in XSync,
SIGABRT), so run it under xvfb-run (Debian's xvfb: `bash scripts/install-deps.sh test` installs both), which gives
it a virtual one. FIELD is a point array of the XDMF (radius, the default, type, clone, overlap, ...); K a frame
index, -1 (the default) the last. Exit 0 with the PNG written, 2 on bad usage. On a loaded machine ParaView's first
connection to the fresh Xvfb is now and then refused ("bad X server connection", SIGABRT): run it again."""
import os
import sys


def main(argv):
    args, frame, field, size = [], -1, "radius", (1024, 1024)
    i = 0
    while i < len(argv):
        a = argv[i]
        if a in ("-h", "--help"):
            print(__doc__)
            return 0
        if a in ("--frame", "--color", "--size") and i + 1 >= len(argv):
            print("paraview_screenshot.py: %s needs a value (see --help)" % a, file=sys.stderr)
            return 2
        if a == "--frame":
            try:
                frame, i = int(argv[i + 1]), i + 2
            except ValueError:
                print("paraview_screenshot.py: --frame %s: expected an integer (negative from the end)" % argv[i + 1],
                      file=sys.stderr)
                return 2
        elif a == "--color":
            field, i = argv[i + 1], i + 2
        elif a == "--size":
            if i + 2 >= len(argv):
                print("paraview_screenshot.py: --size needs W and H", file=sys.stderr)
                return 2
            try:
                size, i = (int(argv[i + 1]), int(argv[i + 2])), i + 3
            except ValueError:
                print("paraview_screenshot.py: --size %s %s: expected two integers" % (argv[i + 1], argv[i + 2]), file=sys.stderr)
                return 2
        elif a.startswith("-"):
            print("paraview_screenshot.py: unknown option %s (see --help)" % a, file=sys.stderr)
            return 2
        else:
            args.append(a)
            i += 1
    if len(args) != 2 or not args[0].endswith(".xmf") or not args[1].endswith(".png"):
        print("usage: xvfb-run -a pvpython scripts/paraview_screenshot.py RUN.xmf OUT.png [--frame K] [--color FIELD] "
              "[--size W H]", file=sys.stderr)
        return 2
    xmf, png = args
    if not os.path.exists(xmf):
        print("paraview_screenshot.py: %s not found (colony run writes RUN.xmf beside RUN.h5; colony export RUN.h5 "
              "--format xdmf -o RUN.xmf makes one)" % xmf, file=sys.stderr)
        return 2
    if not os.environ.get("DISPLAY"):  # Debian's ParaView would crash rendering (SIGSEGV): say what works instead
        print("paraview_screenshot.py: no X display: run it as xvfb-run -a pvpython scripts/paraview_screenshot.py ... "
              "(Debian's xvfb)", file=sys.stderr)
        return 2
    from paraview import simple as pv

    r = pv.Xdmf3ReaderS(FileName=[os.path.abspath(xmf)])
    times = list(r.TimestepValues) if r.TimestepValues else [0.0]
    if not -len(times) <= frame < len(times):
        print("paraview_screenshot.py: frame %d does not exist (%d frames: 0..%d, or -1 for the last)"
              % (frame, len(times), len(times) - 1), file=sys.stderr)
        return 2
    t = times[frame]
    r.UpdatePipeline(t)
    names = r.PointData.keys()
    if field not in names:
        print("paraview_screenshot.py: no point array '%s' (the run's: %s)" % (field, ", ".join(names)), file=sys.stderr)
        return 2
    view = pv.CreateView("RenderView")
    view.ViewSize = list(size)
    view.ViewTime = t
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    try:  # ParaView 5.10+: the palette would override Background
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    d = pv.Show(r, view)
    d.SetRepresentationType("Point Gaussian")
    d.ShaderPreset = "Sphere"
    d.ScaleByArray = 1
    d.SetScaleArray = ["POINTS", "radius"]
    d.ScaleTransferFunction.Points = [0, 0, 0.5, 0, 100, 100, 0.5, 0]  # the scale is the radius itself
    d.GaussianRadius = 1
    pv.ColorBy(d, ("POINTS", field))
    d.RescaleTransferFunctionToDataRange(True, False)
    d.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(pv.GetColorTransferFunction(field), view)  # dark on the white background
    bar.TitleColor, bar.LabelColor, bar.Title, bar.ComponentTitle = [0, 0, 0], [0, 0, 0], field, ""
    view.InteractionMode = "2D"
    pv.ResetCamera(view)
    pv.SaveScreenshot(png, view, ImageResolution=list(size))
    print("paraview_screenshot.py: frame %d (t = %g) of %s coloured by %s -> %s" % (frame % len(times), t, xmf, field, png))
    return 0


if __name__ == "__main__":
    rc = main(sys.argv[1:])
    # the PNG is written; ParaView's own teardown under Xvfb then fails in glXMakeCurrent (GLXBadContext) and exits 1:
    # leave without it
    sys.stdout.flush(), sys.stderr.flush()
    os._exit(rc)
