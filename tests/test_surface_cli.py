"""``switchsurf build TRACK PROFILES --curve right --out FILE`` end to end."""

import numpy as np

from switchsurf.cli import main
from switchsurf.demo import track_path

PROFILES = track_path().with_name("demo_switch.csv")


def test_build_writes_a_mesh_that_reads_back(tmp_path, capsys):
    out = tmp_path / "surface.csv"
    assert main(["build", str(track_path()), str(PROFILES), "--curve", "right", "--out", str(out),
                 "--n-t", "5", "--n-S", "11"]) == 0
    text = capsys.readouterr().out
    assert "wrote" in text and "3 segments" in text and "crease" in text
    data = np.genfromtxt(out, delimiter=",", names=True)
    assert data.size == 3 * 11 * 5
    assert set(np.unique(data["segment"]).astype(int)) == {0, 1, 2}
    assert np.allclose(np.hypot(np.hypot(data["nx"], data["ny"]), data["nz"]), 1.0, atol=1e-14)


def test_build_refuses_the_wrong_curve_and_format(tmp_path, capsys):
    assert main(["build", str(track_path()), str(PROFILES), "--curve", "left",
                 "--out", str(tmp_path / "s.obj")]) == 2
    err = capsys.readouterr().err
    assert "different track curve" in err and "right curve" in err
    assert main(["build", str(track_path()), str(PROFILES), "--out", str(tmp_path / "s.stl")]) == 2
    assert ".obj, .vtk or .csv" in capsys.readouterr().err
