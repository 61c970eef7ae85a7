"""``switchsurf build TRACK PROFILES --curve right --out FILE`` end to end."""

import numpy as np

from switchsurf.cli import main
from switchsurf.course.demo import track_path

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


def test_surface_demo_writes_figures_and_mesh(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    from switchsurf import demo
    from switchsurf.course.demo_figures import surface_demo

    track, sections = demo.load()
    out = surface_demo(tmp_path, track, sections, n_t=5, n_S=21)
    assert out["n_segments"] == 3 and out["n_sections"] == 9
    assert out["S_sections"] == (3.0, 26.0)
    assert 0 < out["max_crease_deg"] < 10 and out["points_per_second"] > 0
    names = {p.name for p in out["files"].values()}
    assert {"fig17_complete_surface.png", "fig14_segment_I.png", "fig15_segment_II.png",
            "fig16_segment_III.png", "fig12_13_nodes_and_splines.png", "switch_surface.obj"} <= names
    assert all(p.stat().st_size > 1000 for p in out["files"].values())
