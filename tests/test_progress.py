"""Progress of long work: silent by default, a bar on stderr only for work longer than its delay.

Long jobs are made long with a fake clock that advances on every reading,
never by timing real work.
"""

import io
import warnings

import numpy as np
import pytest

import switchsurf as ss
from switchsurf.progress import Progress, StderrBar, as_progress, silent, stderr_bar

from contact_data import contact_dir


class FakeClock:
    """A clock that advances by ``step`` seconds every time it is read."""

    def __init__(self, step):
        self.now, self.step = 0.0, step

    def __call__(self):
        self.now += self.step
        return self.now


class Recorder:
    """A progress object with an ``update`` method, keeping every call."""

    def __init__(self):
        self.calls = []

    def update(self, done, total, message=""):
        self.calls.append((done, total, message))


def test_a_long_job_draws_the_bar_on_stderr(capsys):
    bar = stderr_bar(clock=FakeClock(0.2))        # 0.2 s per step: past the 0.5 s delay at the third
    for k in range(11):
        bar(k, 10, "work")
    out, err = capsys.readouterr()
    assert out == ""
    assert err.endswith("work [" + "#" * 30 + "] 10/10\n")
    assert err.count("\n") == 1 and err.count("\r") == bar.drawn
    # nothing before the delay: the call at 0.6 s after the start (done = 2) is the first one shown
    first = err.split("\r")[1]
    assert first == "work [" + "#" * 6 + "-" * 24 + "] 2/10"


def test_a_quick_job_prints_nothing(capsys):
    bar = stderr_bar(clock=FakeClock(1e-3))       # the whole job takes 12 ms
    for k in range(11):
        bar(k, 10, "work")
    assert capsys.readouterr() == ("", "") and bar.drawn == 0


def test_redraws_are_rate_limited_but_the_end_is_always_drawn():
    stream = io.StringIO()
    bar = StderrBar(0.5, stream=stream, interval=0.1, clock=FakeClock(0.01))
    for k in range(1001):
        bar(k, 1000, "many small steps")
    text = stream.getvalue()
    # 10 s of work past the delay at 0.01 s a step, redrawn every 0.1 s at most: about 95 lines, and the last
    assert 80 <= bar.drawn <= 100
    assert text.endswith("] 1000/1000\n")


def test_close_ends_an_unfinished_line():
    stream = io.StringIO()
    bar = StderrBar(0.0, stream=stream, clock=FakeClock(1.0))
    bar(3, 10, "stopped early")
    bar.close()
    assert stream.getvalue().endswith("3/10\n")
    bar.close()                                    # nothing more to end
    assert stream.getvalue().count("\n") == 1


def test_a_shorter_message_overwrites_the_longer_line():
    stream = io.StringIO()
    bar = StderrBar(0.0, stream=stream, interval=0.0, clock=FakeClock(1.0))
    bar(1, 2, "a long description of the work")
    bar(1, 2, "short")
    last = stream.getvalue().split("\r")[-1]
    assert len(last) == len(stream.getvalue().split("\r")[1])


def test_as_progress_takes_none_callables_and_update_objects():
    assert as_progress(None) is silent
    f = lambda done, total, message="": None  # noqa: E731
    assert as_progress(f) is f
    rec = Recorder()
    as_progress(rec)(1, 2, "x")
    assert rec.calls == [(1, 2, "x")]
    assert isinstance(stderr_bar(), Progress)
    with pytest.raises(TypeError, match="neither callable"):
        as_progress(42)


def test_as_progress_takes_false_for_silent_and_true_for_a_bar():
    assert as_progress(False) is silent
    bar = as_progress(True)
    assert isinstance(bar, StderrBar)
    assert as_progress(True) is not bar                  # a new bar for each long call


def test_contact_geometry_with_progress_false_or_true(capsys):
    rails, ws = ss.demo.rails(), ss.demo.wheelset()
    quiet = ss.contact_geometry(rails, ws, [12.0], [0.0, 0.002], progress=False)
    shown = ss.contact_geometry(rails, ws, [12.0], [0.0, 0.002], progress=True)
    assert np.array_equal(quiet.dz, shown.dz) and np.array_equal(quiet.roll, shown.roll)
    assert capsys.readouterr().out == ""                 # a bar goes to standard error, nothing to stdout


# ---------------------------------------------------------------- the library's long functions
@pytest.fixture(scope="module")
def demo_surface():
    track, sections = ss.demo.load()
    return ss.SwitchSurface(track.right, sections, incoming=ss.demo.load_end_profiles()[0],
                            outgoing=ss.demo.load_end_profiles()[1])


@pytest.fixture(scope="module")
def wheel():
    return ss.read_wheel(contact_dir() / "MBench_S1002_v3.prw", nominal_radius=0.46)


def test_contact_scan_reports_its_chunks_and_gives_the_same_result(demo_surface, wheel, capsys):
    S = np.linspace(1.0, 28.0, 70)
    rec = Recorder()
    with_progress = ss.contact_scan(demo_surface, wheel, S, 0.001, progress=rec)
    quiet = ss.contact_scan(demo_surface, wheel, S, 0.001)
    assert capsys.readouterr() == ("", "")
    assert rec.calls == [(0, 70, "first touch"), (32, 70, "first touch"), (64, 70, "first touch"),
                         (70, 70, "first touch")]
    for name in ("dz", "x", "y", "z", "angle", "second_gap"):
        np.testing.assert_array_equal(getattr(with_progress, name), getattr(quiet, name))


def test_contact_scan_draws_the_bar_when_slow(demo_surface, wheel, capsys):
    bar = stderr_bar(clock=FakeClock(0.3))
    ss.contact_scan(demo_surface, wheel, np.linspace(1.0, 28.0, 70), 0.0, progress=bar)
    out, err = capsys.readouterr()
    assert out == "" and err.endswith("first touch [" + "#" * 30 + "] 70/70\n")


def test_read_slices_reports_every_slice(capsys):
    rec = Recorder()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.SwitchSurfWarning)
        slices = ss.read_slices(contact_dir() / "uk_interrupt_v1.slcs", profile_scale=1000.0, progress=rec)
        ss.read_slices(contact_dir() / "uk_interrupt_v1.slcs", profile_scale=1000.0)
    assert capsys.readouterr() == ("", "")
    assert rec.calls == [(k, slices.n_slices, "reading slices") for k in range(slices.n_slices + 1)]


def test_surface_from_slices_passes_progress_to_the_reader():
    rec = Recorder()
    ss.SwitchSurface.from_slices(contact_dir() / "cross_nose.slcs", progress=rec)
    assert rec.calls[0] == (0, 21, "reading slices") and rec.calls[-1] == (21, 21, "reading slices")


def test_surface_mesh_reports_blocks_and_meshes_as_one_grid(demo_surface, capsys):
    rec = Recorder()
    mesh = ss.surface_mesh(demo_surface, n_t=5, n_S=23, progress=rec)
    assert capsys.readouterr() == ("", "")
    total = demo_surface.n_segments * 10
    assert rec.calls == [(k, total, "meshing") for k in range(total + 1)]
    # one grid, all at once, gives the same numbers (the blade's samples before its toe left out)
    g = demo_surface.grid(n_t=5, n_S=23)
    ok = np.isfinite(g.points).all(axis=-1) & np.isfinite(g.normals).all(axis=-1)
    np.testing.assert_array_equal(mesh.vertices, g.points[ok])
    np.testing.assert_array_equal(mesh.normals, g.normals[ok])


def test_surface_mesh_with_fewer_samples_than_blocks(demo_surface):
    rec = Recorder()
    mesh = ss.surface_mesh(demo_surface, n_t=3, n_S=4, S=[10.0, 12.0, 14.0, 16.0], segments=[1], progress=rec)
    assert mesh.n_vertices == 12 and rec.calls[-1] == (4, 4, "meshing")
