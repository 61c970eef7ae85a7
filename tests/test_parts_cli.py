"""``switchsurf build-slices FILE.slcs --out FILE [--track TRACK --curve right]`` end to end."""

import warnings

import numpy as np

from switchsurf import demo
from switchsurf.cli import main
from switchsurf.course.demo import track_path
from switchsurf.errors import SwitchSurfWarning
from switchsurf.io.track import read_track
from switchsurf.io.slcs import surface_from_slices as from_slices
from switchsurf.io.slcs import write_slices
from switchsurf.surfaces.parts import SliceSet

from contact_data import SHIPPED


def test_build_slices_writes_the_parts_surface_without_absent_parts(tmp_path, capsys):
    out = tmp_path / "uk.csv"
    slcs = SHIPPED / "uk_interrupt_v1.slcs"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SwitchSurfWarning)
        assert main(["build-slices", str(slcs), "--out", str(out), "--profile-scale", "1000",
                     "--n-t", "5", "--n-S", "11"]) == 0
        surf = from_slices(slcs, profile_scale=1000.0)
    text = capsys.readouterr().out
    assert "wrote" in text and "6 parts" in text and "20 slices on a straight reference line" in text
    assert "absent parts left out" in text and "crease" in text
    data = np.genfromtxt(out, delimiter=",", names=True)
    assert 0 < data.size < 6 * 11 * 5
    assert np.all(np.isfinite(data["x"])) and np.allclose(data["x"], data["S"], rtol=0, atol=1e-15)
    np.testing.assert_allclose(np.hypot(np.hypot(data["nx"], data["ny"]), data["nz"]), 1.0, atol=1e-14)
    seg = data["segment"].astype(int)
    np.testing.assert_allclose(np.stack([data["y_local"], data["z_local"]], -1),
                               surf.local_point(seg, data["t"], data["S"]), rtol=0, atol=1e-15)


def test_build_slices_on_a_track_curve(tmp_path, capsys):
    # the demo switch written as a slices file, placed back on the demo track's right curve
    track = read_track(track_path())
    write_slices(tmp_path / "demo.slcs", SliceSet.from_sections(demo.load()[1]))
    out = tmp_path / "demo.obj"
    assert main(["build-slices", str(tmp_path / "demo.slcs"), "--track", str(track_path()), "--curve", "right",
                 "--out", str(out), "--n-t", "4", "--n-S", "9"]) == 0
    text = capsys.readouterr().out
    assert "3 parts" in text and "9 slices on the right curve" in text and "left out" not in text
    v = np.array([[float(x) for x in line.split()[1:]] for line in out.read_text().splitlines()
                  if line.startswith("v ")])
    assert v.shape == (3 * 9 * 4, 3)
    surf = from_slices(tmp_path / "demo.slcs", curve=track.right)
    np.testing.assert_allclose(v[:4], surf.point(0, np.linspace(0, 1, 4), surf.S_range[0]), rtol=0, atol=1e-12)


def test_build_slices_refuses_bad_arguments(tmp_path, capsys):
    slcs = str(SHIPPED / "cross_nose.slcs")
    assert main(["build-slices", slcs, "--out", str(tmp_path / "s.stl")]) == 2
    assert ".obj, .vtk or .csv" in capsys.readouterr().err
    assert main(["build-slices", slcs, "--curve", "right", "--out", str(tmp_path / "s.obj")]) == 2
    assert "no --track" in capsys.readouterr().err
    # the nose lies at S = -0.1 .. 0.1 m, outside the demo track: a clear error, not a traceback
    assert main(["build-slices", slcs, "--track", str(track_path()), "--out", str(tmp_path / "s.obj")]) == 2
    assert "outside the right curve" in capsys.readouterr().err
    assert main(["build-slices", str(tmp_path / "missing.slcs"), "--out", str(tmp_path / "s.obj")]) == 2
