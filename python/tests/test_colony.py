"""The Python module colony against the command it wraps: docs/library.md's snippet as written, runs bit for bit
`colony run`'s files (h5compare, every dataset and attribute), cut into parts or interrupted, errors, the GIL,
the theory and the renders. Run by ctest (test_python) with COLONY (the colony command) and COLONY_SRC set."""
import os
import shutil
import signal
import subprocess
import sys
import threading
import time

import h5py
import numpy as np
import pytest

import colony

COLONY = os.path.abspath(os.environ["COLONY"])
SRC = os.path.abspath(os.environ["COLONY_SRC"])
SCENES = os.path.join(SRC, "scenes")


def same_files(a, b):
    """tests/h5compare.py: 0 when every dataset and attribute is identical."""
    r = subprocess.run([sys.executable, os.path.join(SRC, "tests", "h5compare.py"), a, b], capture_output=True,
                       text=True)
    return r.returncode == 0, r.stdout + r.stderr


def colony_run(scene, out, *args):
    subprocess.run([COLONY, "run", scene, "-o", out, "-q", "--no-xdmf", "--force", *args], check=True)


def readme_snippet():
    """The Python block of docs/library.md's "As a library": the issue's snippet, which must run as written."""
    text = open(os.path.join(SRC, "docs", "library.md")).read()
    i = text.index("**Python** (Debian's python3-numpy; no PyPI)")
    j = text.index("```python\n", i) + len("```python\n")
    return text[j:text.index("```", j)]


def test_readme_snippet_as_written(tmp_path, monkeypatch):
    # docs/library.md's snippet, verbatim, from a folder with scenes/ and the quickstart's out/default.h5
    os.symlink(SCENES, tmp_path / "scenes")
    (tmp_path / "out").mkdir()
    colony_run(os.path.join(SCENES, "default.ini"), str(tmp_path / "out" / "default.h5"), "--set", "run.stop_R_chi=3")
    monkeypatch.chdir(tmp_path)
    code = readme_snippet()
    assert "colony.Simulation(" in code and "colony.render(f" in code
    ns = {}
    exec(compile(code, "docs/library.md", "exec"), ns)
    sim, run, f = ns["sim"], ns["run"], ns["f"]
    # and what it said is so
    assert sim.stopped == "stop_R_chi" and sim.size_chi >= 3
    n = sim.n
    for name, width, dtype in [("position", 2, np.float64), ("radius", 1, np.float64), ("velocity", 2, np.float64),
                               ("overlap", 1, np.float64), ("type", 1, np.uint8), ("id", 1, np.int64),
                               ("clone", 1, np.int64)]:
        a = getattr(sim.cells, name)
        assert a.dtype == dtype and a.shape == ((n, 2) if width == 2 else (n,)), name
    # save: the current state as a run file, read back the same
    x = colony.open("out/x.h5")
    assert len(x.frames) == 1 and x.status == "stop_R_chi"
    np.testing.assert_array_equal(x.frames[-1].position, sim.cells.position)
    np.testing.assert_array_equal(x.frames[-1].radius, sim.cells.radius)
    # the stored run, as h5py reads it
    with h5py.File("out/default.h5") as h:
        assert len(run.frames) == len(h["frames/time"])
        o = h["frames/offset"][-2:]
        np.testing.assert_array_equal(f.position, h["cells/position"][o[0]:o[1]])
        assert f.t == h["frames/time"][-1]
    sim.close()


@pytest.mark.parametrize("scene,threads", [("ci_free.ini", 1), ("ci_free.ini", 2), ("ci_channel.ini", 2),
                                           ("ci_medium.ini", 1)])
def test_bit_identical_to_colony_run(tmp_path, scene, threads):
    cli, py = str(tmp_path / "cli.h5"), str(tmp_path / "py.h5")
    colony_run(os.path.join(SCENES, scene), cli, "--threads", str(threads))
    with colony.Simulation(os.path.join(SCENES, scene), threads=threads, output=py) as sim:
        sim.run()
    ok, why = same_files(cli, py)
    assert ok, why


def test_cut_into_parts_and_read_between(tmp_path):
    # advance, step and run in turn, the cells (rates included) read between: the file of one colony run
    scene = os.path.join(SCENES, "ci_free.ini")
    cli, py = str(tmp_path / "cli.h5"), str(tmp_path / "py.h5")
    colony_run(scene, cli, "--threads", "1")
    sim = colony.Simulation(scene, threads=1, output=py)
    sim.advance(t=0.5)
    assert sim.t >= 0.5 - 1e-9 and sim.stopped is None
    v = sim.cells.velocity
    sim.step(7)
    sim.cells.overlap, sim.cells.growth
    assert not np.array_equal(sim.cells.velocity, v)
    sim.run()
    assert sim.stopped == "stop_R_chi"
    sim.run()  # at its stop condition: nothing more
    sim.close()
    ok, why = same_files(cli, py)
    assert ok, why


def test_ctrl_c_raises_and_leaves_the_simulation_usable(tmp_path):
    # SIGINT in the middle of run(): KeyboardInterrupt, stopped "interrupted"; run() again finishes it, and the
    # file is colony run's, uninterrupted
    # default.ini to R = 5 chi takes ~1 s on one thread: the signal at 0.3 s comes mid-run
    scene = os.path.join(SCENES, "default.ini")
    cli, py = str(tmp_path / "cli.h5"), str(tmp_path / "py.h5")
    colony_run(scene, cli, "--threads", "1", "--set", "run.stop_R_chi=5")
    sim = colony.Simulation(scene, set={"run.stop_R_chi": 5}, threads=1, output=py)
    t0 = sim.t
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sim.run()
    timer.join()
    assert sim.stopped == "interrupted" and sim.t > t0
    sim.run()
    assert sim.stopped == "stop_R_chi"
    sim.close()
    ok, why = same_files(cli, py)
    assert ok, why


def test_gil_released_while_stepping():
    # the main thread runs Python while another steps: with the GIL held it could not run until the end
    # default.ini to R = 5 chi: ~1 s of stepping; counting to 2e5 in Python takes ~20 ms
    sim = colony.Simulation(os.path.join(SCENES, "default.ini"), set={"run.stop_R_chi": 5}, threads=1)
    th = threading.Thread(target=sim.run)
    th.start()
    time.sleep(0.05)
    count = 0
    while th.is_alive() and count < 200000:
        count += 1
    alive = th.is_alive()
    th.join()
    assert alive and count == 200000, f"the main thread counted {count} while the simulation stepped"
    assert sim.stopped == "stop_R_chi"
    sim.close()


def test_errors_carry_colonys_message(tmp_path):
    with pytest.raises(colony.SceneError, match=r"theta2"):
        colony.Simulation("[model]\ntheta1 = 1e-3\n[geometry]\ntype = free\n")
    with pytest.raises(colony.SceneError, match=r"unknown|no key|stop_R_kai"):
        colony.Simulation(os.path.join(SCENES, "ci_free.ini"), set={"run.stop_R_kai": 3})
    with pytest.raises(colony.Error, match=r"nonexistent\.ini"):
        colony.Simulation(os.path.join(SCENES, "nonexistent.ini"))
    bad = tmp_path / "bad.ini"
    bad.write_text("[model]\ntheta1 = -1\ntheta2 = 1\n[geometry]\ntype = free\n")
    with pytest.raises(colony.SceneError, match=r"bad\.ini:2"):
        colony.Simulation(str(bad))
    # a field the run did not store: the error names it
    out = str(tmp_path / "x.h5")
    colony_run(os.path.join(SCENES, "ci_free.ini"), out, "--set", "output.fields=velocity")
    with pytest.raises(AttributeError, match=r"growth"):
        colony.open(out).frames[-1].growth
    with pytest.raises(IndexError):
        colony.open(out).frames[1000]
    sim = colony.Simulation(os.path.join(SCENES, "ci_free.ini"))
    with pytest.raises(KeyError, match="no key"):
        sim.get("run.nothing")
    assert sim.get("run.dt") == "auto" and sim.get("geometry.type") == "free"
    sim.close()
    with pytest.raises(colony.Error, match="closed"):
        sim.run()


def test_restart_continues_bit_for_bit(tmp_path):
    scene = os.path.join(SCENES, "ci_free.ini")
    whole, part = str(tmp_path / "whole.h5"), str(tmp_path / "part.h5")
    colony_run(scene, whole, "--threads", "1")
    k = len(colony.open(whole).frames) // 2
    cli, py = str(tmp_path / "cli_r.h5"), str(tmp_path / "py_r.h5")
    shutil.copy(whole, part)
    subprocess.run([COLONY, "run", "--restart", part, "--frame", str(k), "-o", cli, "-q", "--no-xdmf", "--threads", "1"],
                   check=True)
    with colony.restart(part, frame=k, threads=1, output=py) as sim:
        sim.run()
    ok, why = same_files(cli, py)
    assert ok, why


def test_theory_is_eq10_and_eq11():
    # Eq. (10): the curve's slope is 2 I1(R)/I0(R) chi per t* (u0 = 2 chi / t*); central differences of an
    # rk8pd solution at 1e-12 with h = t_end/(n-1) = 0.005 are off by h^2 R'''/6 < 1e-5 (R''' < 1 here)
    f = colony.theory.front(theta1=1e-3, R0=1, t_end=5, n=1001)
    slope = (f.R[2:] - f.R[:-2]) / (f.t[2:] - f.t[:-2])
    np.testing.assert_allclose(slope, 2 * f.speed[1:-1], atol=1e-5)
    assert f.R[0] == 1 and np.all(np.diff(f.R) > 0) and np.all((f.speed > 0) & (f.speed < 1))
    np.testing.assert_allclose(f.R_a, f.R * 0.5 / np.sqrt(1e-3))
    # Eq. (11) in closed form
    c = colony.theory.channel(theta1=1e-3, L0=0.5, t=[0, 1, 2])
    np.testing.assert_allclose(c.L, np.arcsinh(np.exp(2 * c.t) * np.sinh(0.5)), rtol=1e-12)
    p, u = colony.theory.profile([0, 1, 2], 2.0)
    assert p[-1] == pytest.approx(0, abs=1e-15) and u[0] == 0 and p[0] > p[1] > 0


def test_render_is_colony_renders(tmp_path):
    mpimg = pytest.importorskip("matplotlib.image")
    out, png = str(tmp_path / "x.h5"), str(tmp_path / "x.png")
    colony_run(os.path.join(SCENES, "ci_free.ini"), out)
    subprocess.run([COLONY, "render", out, "--color", "clone", "--size", "300", "-o", png], check=True,
                   capture_output=True)
    f = colony.open(out).frames[-1]
    im = colony.render(f, color="clone", size=300)
    ref = (mpimg.imread(png)[:, :, :3] * 255).round().astype(np.uint8)
    assert im.shape == ref.shape and im.dtype == np.uint8
    np.testing.assert_array_equal(im, ref)
    assert colony.render(f, png=True, size=64).startswith(b"\x89PNG\r\n\x1a\n")
    # a Simulation's state draws as its saved frame does
    sim = colony.Simulation(os.path.join(SCENES, "ci_free.ini"))
    sim.step(20)
    sim.save(str(tmp_path / "s.h5"))
    np.testing.assert_array_equal(colony.render(sim, size=200), colony.render(colony.open(str(tmp_path / "s.h5")).frames[-1], size=200))
    sim.close()


def test_interrupt_from_another_thread_and_busy():
    # a run stepping in a worker: the other calls say it is busy; interrupt() stops it between steps, without an
    # exception, and it goes on afterwards
    sim = colony.Simulation(os.path.join(SCENES, "default.ini"), set={"run.stop_R_chi": 5}, threads=1)
    th = threading.Thread(target=sim.run)
    th.start()
    time.sleep(0.2)
    with pytest.raises(colony.Error, match="busy"):
        sim.close()
    sim.interrupt()
    th.join(timeout=10)
    assert not th.is_alive() and sim.stopped == "interrupted" and sim.size_chi < 5
    sim.run()
    assert sim.stopped == "stop_R_chi"
    sim.close()


def test_restart_defaults_to_the_latest_point(tmp_path):
    # colony.restart(run) and colony run --restart RUN continue from the same point: the checkpoint written
    # after the last frame
    scene = os.path.join(SCENES, "ci_free.ini")
    part = str(tmp_path / "k.h5")
    sim = colony.Simulation(scene, threads=1, output=part)
    sim.advance(t=1.1)
    sim.write_restart()
    t_ckpt = sim.t
    sim.close()  # status "interrupted": its last frame is t = 1.1 too, written at close
    with colony.restart(part, threads=1) as r:
        assert r.t == t_ckpt
    first = colony.open(part).frames[1].t
    with colony.restart(part, frame=1, threads=1) as r:
        assert r.t == first < t_ckpt


def test_inputs_checked():
    scene = os.path.join(SCENES, "ci_free.ini")
    with colony.Simulation(scene, set="run.stop_R_chi=2") as sim:   # one override as a string
        assert sim.get("run.stop_R_chi") == "2"
    with colony.Simulation(scene, set={"run.stop_R_chi": 2.3}) as sim:
        assert sim.get("run.stop_R_chi") == "2.3"                  # the shortest text of the double
    with pytest.raises(TypeError, match="two items"):
        colony.Simulation(scene, set=[("run.seed",)])
    with pytest.raises(ValueError, match="threads"):
        colony.Simulation(scene, threads=100000)
    with pytest.raises(ValueError, match="t_end"):
        colony.theory.front(theta1=1e-3, R0=1)
    with pytest.raises(ValueError, match="theta1"):
        colony.theory.front(theta1=-1, R0=1, t_end=1)
    with colony.Simulation(scene) as sim:
        a = colony.render(sim, size=64, range=[0.7, 1.0])           # a list as well as a tuple
        assert a.shape[1] == 64
        with pytest.raises(ValueError, match="lo < hi"):
            colony.render(sim, size=64, range=(1.0, 0.7))
        with pytest.raises(ValueError, match="finite"):
            colony.render(sim, size=64, range=(float("nan"), 1))
    s = colony._colony.Simulation.__new__(colony._colony.Simulation)
    assert s.log == [] and s.closed                                 # never opened: no crash
