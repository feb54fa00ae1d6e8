"""colony: proliferating cell collectives whose growth is inhibited by mechanical stress, from Python.

The simulator of the ``colony`` command (a C library; include/colony.h), with numpy arrays::

    import colony
    sim = colony.Simulation("scenes/default.ini", set={"run.stop_R_chi": 3}, threads=1)
    sim.run()                              # to the scene's stop condition; sim.advance(t=...), sim.step(n)
    sim.t, sim.n                           # time (t* = a/nu), particles
    sim.cells.position                     # numpy (n, 2); .radius .velocity .overlap .type .id .clone ...
    sim.save("out/x.h5")                   # a run file of this state (colony render/--restart read it)
    run = colony.open("out/default.h5")    # a stored run, no h5py needed
    f = run.frames[-1]; f.t, f.position, f.radius
    colony.theory.front(theta1=1e-3, R0=1, t_end=5)   # Eq. (10) as arrays
    colony.render(f, color="size")         # an RGB numpy array (png=True: PNG bytes)

Units are the library's: a (division radius) = nu (growth speed) = 1, time in t* = a/nu; chi = Theta1^(-1/2)/2.
A run from Python is bit for bit `colony run` of the same scene, seed and thread count; with output=PATH it
writes the very file `colony run -o PATH` writes.
"""
from . import _colony
from . import theory
from ._colony import Error, SceneError, ColonyWarning, version

__all__ = ["Simulation", "open", "restart", "render", "theory", "Run", "Frame", "Cells", "Error", "SceneError",
           "ColonyWarning", "fields", "version"]

#: the per-cell fields a frame may hold (a run stores velocity, overlap, generation and growth when its
#: scene's [output] fields asks)
fields = tuple(_colony.field_names())


class Cells:
    """The cells of a simulation's current state or of a stored frame: each field (``fields``) a numpy array,
    read on access (a copy, read-only: stepping does not change it)."""

    __slots__ = ("_owner",)

    def __init__(self, owner):
        self._owner = owner

    def __getattr__(self, name):
        if name not in fields:
            raise AttributeError(f"no cell field {name!r} (the fields are {', '.join(fields)})")
        return self._owner._cells(name)

    def __dir__(self):
        return list(fields)

    def __len__(self):
        return len(self._owner._cells("radius"))

    def __repr__(self):
        return f"<colony.Cells: {len(self)} particles; fields {', '.join(fields)}>"


class Simulation(_colony.Simulation):
    """A simulation of a scene.

    Simulation(scene, set=None, threads=0, output=None, progress=False)
      scene     a scene file's path, or a scene's INI text (any string with a newline); scenes/README.md
                documents every key
      set       overrides {"section.key": value} (True/False for booleans), ["section.key=value", ...] or
                one "section.key=value"
      threads   OpenMP threads: 0 chooses while the run goes by measured speed; > 0 exactly that many
      output    the HDF5 run to write while stepping, the file ``colony run -o`` writes (frames on the scene's
                [output] schedule; it is OUTPUT.part until close(), which replaces an earlier OUTPUT; no .xmf
                beside it: ``colony export OUTPUT --format xdmf``); None for none (``save`` still writes the
                current state)
      progress  a progress line on stderr while stepping

    Simulation(restart="run.h5", frame=k) continues a stored run from frame k (< 0 from the end; without frame,
    its latest restart point, the checkpoint or the last frame, as ``colony run --restart``), bit for bit the
    uninterrupted run; ``colony.restart`` says the same.

    Stepping (run, advance, step) releases the GIL. Ctrl-C stops a run stepping in the main thread between steps
    and raises KeyboardInterrupt, the simulation usable as it stands; ``interrupt()``, from any thread, stops
    the current run the same way without raising (``stopped == "interrupted"``). While one thread steps, the
    simulation's other calls in other threads raise colony.Error (busy). Errors raise colony.Error (colony.SceneError for a
    bad scene) with colony's message; the library's warnings are Python warnings (colony.ColonyWarning), its
    set-up facts and the closing summary are in ``log``. Close it (or use ``with``) to finish the output.
    """

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    @property
    def cells(self):
        """The current cells: ``sim.cells.position`` etc., numpy arrays."""
        return Cells(self)

    @property
    def state(self):
        """The observables as a dict: t, steps, dt, n, active, channel, size (R or L, a), size_chi, area,
        theta1, theta2, chi, width, beta, wall_seconds (the run's own: not the pauses between calls)."""
        return self._state()

    t = property(lambda self: self._state()["t"], doc="time (t*)")
    n = property(lambda self: self._state()["n"], doc="particles (cells and passive medium)")
    active = property(lambda self: self._state()["active"], doc="active cells")
    steps = property(lambda self: self._state()["steps"], doc="steps since the initial state")
    dt = property(lambda self: self._state()["dt"], doc="the current step (t*)")
    size_chi = property(lambda self: self._state()["size_chi"], doc="R/chi (free) or L/chi (channel)")

    def __repr__(self):
        if self.closed:
            return "<colony.Simulation: closed>"
        s = self._state()
        return (f"<colony.Simulation: t = {s['t']:.4g}, {s['n']} particles, "
                f"{'L' if s['channel'] else 'R'} = {s['size_chi']:.3f} chi, stopped: {self.stopped}>")


def restart(run, frame=None, **kw):
    """A Simulation continuing the stored run ``run`` from frame ``frame`` (< 0 from the end; None: its
    latest restart point, the checkpoint or the last frame, as ``colony run --restart``). Keywords as
    Simulation's."""
    if frame is None:
        return Simulation(restart=run, **kw)
    return Simulation(restart=run, frame=frame, **kw)


class Frame:
    """A stored frame: t, index, n, state (dict), and each cell field (``fields``) as a numpy array; a field
    the run did not store raises AttributeError naming it."""

    def __init__(self, c):
        self._c = c
        self._s = c._state()
        self.t = self._s["t"]
        self.index = self._s["index"]
        self.n = self._s["n"]

    @property
    def state(self):
        return dict(self._s)

    @property
    def cells(self):
        return Cells(self._c)

    def __getattr__(self, name):
        if name in fields:
            return self._c._cells(name)
        raise AttributeError(f"colony.Frame has no {name!r} (its fields are {', '.join(fields)}; also t, index, n, "
                             "state, cells)")

    def __repr__(self):
        return f"<colony.Frame {self.index}: t = {self.t:.4g}, {self.n} particles>"


class _Frames:
    def __init__(self, f):
        self._f = f

    def __len__(self):
        return self._f.nframes

    def __getitem__(self, k):
        if isinstance(k, slice):
            return [self[i] for i in range(*k.indices(len(self)))]
        return Frame(self._f.frame(k))

    def __iter__(self):
        for k in range(len(self)):
            yield self[k]


class Run:
    """A stored run (``colony run``'s HDF5, a sweep's, ``Simulation.save``'s): frames (a sequence of Frame),
    status (/run/status), outcome ("done", "wall_time", "interrupted", "running", "failed"), scene, overrides."""

    def __init__(self, path):
        self.path = str(path)
        self._f = _colony.File(path)
        self.frames = _Frames(self._f)

    status = property(lambda self: self._f.status)
    outcome = property(lambda self: _colony.status_outcome(self._f.status))
    scene = property(lambda self: self._f.scene)
    overrides = property(lambda self: self._f.overrides)

    def close(self):
        self._f.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __repr__(self):
        return f"<colony.Run {self.path}: {len(self.frames)} frames, status {self.status}>"


def open(path):
    """The stored run at ``path`` (a Run)."""
    return Run(path)


def render(obj, color="size", cmap=None, range=None, size=1024, height=0, bare=False, outline=False, black=False,
           png=False):
    """A frame (``run.frames[k]``) or a Simulation's current state drawn as ``colony render`` draws it: an RGB
    numpy array (height, width, 3) of uint8, or with png=True the PNG file's bytes. color: as
    ``colony render --color`` takes it (size, overlap, speed, vradial, type, clone); cmap, range
    (lo, hi): the colour map and its range; size: the width in pixels (height 0: the colony's aspect);
    bare: no legend, scale bar or text; outline: disc outlines; black: a black background."""
    c = obj._c if isinstance(obj, Frame) else obj
    return _colony.render(c, color=color, cmap=cmap, range=range, width=size, height=height, bare=bare,
                          outline=outline, black=black, png=png)
