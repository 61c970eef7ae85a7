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


def _mesh(tmp_path, name, *options):
    out = tmp_path / name
    assert main(["build", str(track_path()), str(PROFILES), "--out", str(out), "--n-t", "5", "--n-S", "31",
                 *options]) == 0
    return np.genfromtxt(out, delimiter=",", names=True)


def test_build_the_complete_switch_from_its_plain_rails(tmp_path):
    from switchsurf.io.profiles import read_profiles

    incoming = PROFILES.with_name("demo_incoming.csv")
    complete = _mesh(tmp_path, "complete.csv", "--incoming", str(incoming),
                     "--outgoing", str(PROFILES.with_name("demo_outgoing.csv")))
    swept = _mesh(tmp_path, "swept.csv")
    # the blade (I) begins at its toe, S = 3 m; swept, it reaches back to the track's start
    assert complete["S"][complete["segment"] == 0].min() >= 3.0
    assert swept["S"][swept["segment"] == 0].min() < 1.0
    # before the incoming profile (S = 2 m) the stock rail (III) is that profile swept: its own spline
    rail = read_profiles(incoming)[0]
    before = (complete["segment"] == 2) & (complete["S"] < rail.S)
    assert before.sum() >= 5
    assert np.allclose(complete["z_local"][before], rail(complete["y_local"][before]), atol=1e-12)


def test_build_with_the_pattern_rule(tmp_path):
    import switchsurf as ss

    pattern = _mesh(tmp_path, "pattern.csv", "--segmentation", "pattern")
    sign = _mesh(tmp_path, "sign.csv")
    track, sections = ss.demo.load()
    truth = ss.demo.load_true_breakpoints()
    by_pattern = [sec.replace(segmentation="pattern") for sec in sections]
    # the rule took effect: the segments are the pattern fit's, at the sections within 0.1 mm of the
    # generator's true breakpoints (the sign rule misses the planed blade face's by up to 1.2 mm)
    assert max(np.abs(sec.breakpoints - truth[sec.label].y).max() for sec in by_pattern) < 1e-4
    surface = ss.SwitchSurface(track.right, by_pattern)
    for seg in range(3):
        for t in (0.0, 1.0):
            a = pattern[(pattern["segment"] == seg) & (pattern["t"] == t)]
            b = sign[(sign["segment"] == seg) & (sign["t"] == t)]
            assert np.array_equal(a["S"], b["S"])
            assert np.allclose(a["y_local"], surface.segment_boundaries(a["S"])[:, seg + int(t)], atol=1e-12)
    assert np.abs(pattern["y_local"] - sign["y_local"]).max() > 5e-4
