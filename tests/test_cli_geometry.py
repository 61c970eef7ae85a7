"""``switchsurf geometry SOURCE --wheel W --S a:b:n --y a:b:n --out table.csv`` end to end.

The CSV is held against ``ss.contact_geometry`` called directly on the same rails and wheelset:
its numbers are written to round trip, so they agree exactly. SOURCE is a track and the profile
files of its two rails (thesis mode; the demo turnout) or a pair of slices files (parts mode).
"""

import numpy as np
import pytest

import switchsurf as ss
from switchsurf import cli
from switchsurf.cli import main
from switchsurf.io.slcs import write_slices
from switchsurf.progress import StderrBar
from switchsurf.surfaces.parts import SliceSet

DATA = ss.demo.track_path().parent
WHEEL = str(ss.demo.contact_path("MBench_S1002_v3.prw"))
DEMO = [str(DATA / "demo_track.csv"), str(DATA / "demo_left_rail.csv"), str(DATA / "demo_switch.csv"),
        "--incoming", str(DATA / "demo_incoming.csv"), "--outgoing", str(DATA / "demo_outgoing.csv")]


@pytest.fixture(autouse=True)
def no_progress_bar(monkeypatch):
    """No bar on stderr (as in test_cli.py): a loaded machine would draw it before the messages read here."""
    monkeypatch.setattr(cli, "stderr_bar", lambda: StderrBar(1e9))


def read_table(path):
    lines = path.read_text().splitlines()
    assert lines[0].startswith("# switchsurf-contact-geometry")
    names = lines[2].split(",")
    rows = np.array([[float(v) for v in line.split(",")] for line in lines[3:]])
    return dict(zip(names, rows.T))


def assert_same_table(csv, table):
    nS, ny = table.dz.shape
    assert csv["S"].size == nS * ny
    np.testing.assert_array_equal(csv["S"], np.repeat(table.S, ny))
    np.testing.assert_array_equal(csv["y"], np.tile(table.y, nS))
    for name in ("dz", "roll", "delta_r"):
        np.testing.assert_array_equal(csv[name], getattr(table, name).ravel(), err_msg=name)
    for side in ("left", "right"):
        for field in ("y", "y_wheel", "radius", "angle", "n_contacts", "second_gap"):
            np.testing.assert_array_equal(csv[f"{side}_{field}"], getattr(getattr(table, side), field).ravel(),
                                          err_msg=f"{side}_{field}")


def test_geometry_of_the_demo_turnout(tmp_path, capsys):
    out = tmp_path / "demo.csv"
    assert main(["geometry", *DEMO, "--wheel", WHEEL, "--S", "1:21:3", "--y", "-0.003:0.003:3",
                 "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "9 positions (3 S x 3 y)" in text and "on the curves of demo_track.csv" in text
    csv = read_table(out)
    table = ss.contact_geometry(ss.demo.rails(), ss.demo.wheelset(), [1.0, 11.0, 21.0], [-0.003, 0.0, 0.003])
    assert_same_table(csv, table)
    # on the approach (S = 1 m) the turnout is symmetric: the centred wheelset is level
    assert csv["delta_r"][1] == 0.0 and csv["roll"][1] == 0.0


def test_flange_backs_place_the_wheels_as_the_spacing_does(tmp_path):
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    common = ["--wheel", WHEEL, "--S", "2", "--y", "0.004"]
    assert main(["geometry", *DEMO, *common, "--out", str(a)]) == 0
    assert main(["geometry", *DEMO, *common, "--flange-back", "1.360", "--flange-back-position", "-0.070",
                 "--out", str(b)]) == 0
    ta, tb = read_table(a), read_table(b)
    for name in ("dz", "roll", "delta_r", "right_y"):
        np.testing.assert_allclose(ta[name], tb[name], rtol=0, atol=1e-12)


def test_geometry_of_a_pair_of_slices_files(tmp_path):
    # the demo's plain incoming rail as a prismatic slices file; read as the left rail it is mirrored
    incoming, _ = ss.demo.load_end_profiles()
    plain = [incoming.replace(S=float(S)) for S in range(4)]
    write_slices(tmp_path / "rail.slcs", SliceSet.from_sections(plain))
    rail = str(tmp_path / "rail.slcs")
    out = tmp_path / "pair.csv"
    assert main(["geometry", rail, rail, "--wheel", WHEEL, "--S", "1.5", "--y", "-0.004:0.004:5",
                 "--out", str(out)]) == 0
    csv = read_table(out)
    left = ss.SwitchSurface.from_slices(rail, side="left")
    right = ss.SwitchSurface.from_slices(rail, side="right")
    rails = ss.RailPair.by_gauge(left, right, gauge=1.435, depth=0.014)
    assert_same_table(csv, ss.contact_geometry(rails, ss.demo.wheelset(), [1.5], np.linspace(-0.004, 0.004, 5)))
    # mirror-image rails and wheels: delta r odd in y, nothing at the centre; off the centre to 1e-8 m, as in
    # test_wheelset's symmetric track: each search stops where the gap is within 1e-12 m of its minimum, which
    # places a contact on a conformal tread (where the gap is that flat over µm) nm apart in the mirrored searches
    np.testing.assert_allclose(csv["delta_r"], -csv["delta_r"][::-1], rtol=0, atol=1e-8)
    assert abs(csv["delta_r"][2]) < 1e-15


@pytest.mark.parametrize("argv, words", [
    (["a.csv", "b.csv", "--wheel", WHEEL], "give TRACK LEFT_PROFILES RIGHT_PROFILES"),
    ([str(DATA / "demo_track.csv"), str(DATA / "demo_switch.csv"), str(DATA / "demo_left_rail.csv"),
      "--wheel", WHEEL], "declares the right curve"),
    ([*DEMO, "--wheel", WHEEL, "--spacing", "1.5", "--flange-back", "1.36"], "--spacing and --flange-back"),
    ([*DEMO, "--wheel", WHEEL, "--gauge", "1.435"], "--gauge places slices files"),
    ([*DEMO, "--wheel", WHEEL, "--spacing", "-1"], "--spacing"),
    ([*DEMO[:3], "--incoming", str(DATA / "demo_switch.csv"), "--wheel", WHEEL], "must hold one section"),
])
def test_mistakes_are_one_line_and_exit_2(tmp_path, capsys, argv, words):
    out = tmp_path / "t.csv"
    assert main(["geometry", *argv, "--S", "1", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("switchsurf: error:") and "\n" not in err and words in err, err
    assert not out.exists()


def test_the_output_is_checked_before_any_work(tmp_path, capsys):
    assert main(["geometry", *DEMO, "--wheel", WHEEL, "--S", "1", "--out", str(tmp_path / "t.txt")]) == 2
    assert "CSV" in capsys.readouterr().err
    assert main(["geometry", *DEMO, "--wheel", WHEEL, "--S", "1:2:x", "--out", str(tmp_path / "t.csv")]) == 2
    assert "--S" in capsys.readouterr().err


def test_slices_files_on_the_curves_of_a_track(tmp_path):
    # the same prismatic rail, as the left and the right rail of the demo track: on its straight
    # approach the pair is the demo's plain track, the table that of RailPair.from_track
    incoming, _ = ss.demo.load_end_profiles()
    track = ss.demo.load_track()
    plain = [incoming.replace(S=float(S)) for S in np.linspace(0.0, 29.9, 4)]
    write_slices(tmp_path / "rail.slcs", SliceSet.from_sections(plain))
    rail = str(tmp_path / "rail.slcs")
    out = tmp_path / "track.csv"
    assert main(["geometry", rail, rail, "--track", str(DATA / "demo_track.csv"), "--wheel", WHEEL,
                 "--S", "2", "--y", "-0.003:0.003:3", "--out", str(out)]) == 0
    left = ss.SwitchSurface.from_slices(rail, curve=track.left, side="left")
    right = ss.SwitchSurface.from_slices(rail, curve=track.right, side="right")
    rails = ss.RailPair.from_track(track, left, right)
    csv = read_table(out)
    assert_same_table(csv, ss.contact_geometry(rails, ss.demo.wheelset(), [2.0], [-0.003, 0.0, 0.003]))
    # parts mode resamples the profile: within a few µm of the thesis-mode demo's Δr there
    demo = ss.contact_geometry(ss.demo.rails(), ss.demo.wheelset(), [2.0], [-0.003, 0.0, 0.003])
    np.testing.assert_allclose(csv["delta_r"], demo.delta_r[0], rtol=0, atol=5e-6)
    assert main(["geometry", rail, rail, "--track", str(DATA / "demo_track.csv"), "--gauge", "1.435",
                 "--wheel", WHEEL, "--S", "2", "--out", str(tmp_path / "x.csv")]) == 2
