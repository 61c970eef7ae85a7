"""The command line end to end, one section per subcommand.

- ``switchsurf demo``: the main job writes its figures;
- ``switchsurf build TRACK PROFILES --curve right --out FILE``;
- ``switchsurf build-slices FILE.slcs --out FILE [--track TRACK --curve right]``;
- ``switchsurf contact SOURCE --wheel FILE --S a:b:n --y a:b:n --out scan.csv``: the CSV is
  held against ``ss.contact_scan`` called directly on the same surface and wheel: the numbers
  are written as the shortest decimal that reads back as the same double, so they agree exactly.

A user's mistakes on every subcommand are probed in ``test_bad_inputs_cli.py``, beside the
probes of the API and the readers.
"""

import subprocess
import sys
import warnings

import numpy as np
import pytest

import switchsurf as ss
from switchsurf import cli, demo
from switchsurf.cli import main
from switchsurf.course.demo import track_path
from switchsurf.errors import SwitchSurfWarning
from switchsurf.io.scan import SCAN_COLUMNS
from switchsurf.io.slcs import surface_from_slices as from_slices
from switchsurf.io.slcs import write_slices
from switchsurf.io.track import read_track
from switchsurf.progress import StderrBar
from switchsurf.surfaces.parts import SliceSet

from contact_data import SHIPPED, contact_dir


@pytest.fixture(autouse=True)
def no_progress_bar(monkeypatch):
    """No bar on stderr unless a test asks for one: a loaded machine would draw it before a message
    these tests read from the start of stderr (the tests of the bar set their own)."""
    monkeypatch.setattr(cli, "stderr_bar", lambda: StderrBar(1e9))


# ------------------------------------------------------------------ switchsurf demo

def test_demo_command_writes_track_figure(tmp_path):
    out = tmp_path / "demo"
    proc = subprocess.run([sys.executable, "-m", "switchsurf", "demo", "--out", str(out)],
                          capture_output=True, text=True, env={"MPLBACKEND": "Agg", "PATH": ""}, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert "smallest radius" in proc.stdout and "consistency" in proc.stdout
    assert "demo switch: 9 sections on the right rail" in proc.stdout
    for name in ("track_plan_elevation.png", "sections_segments.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name


# ------------------------------------------------------------------ switchsurf build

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


# ------------------------------------------------------------------ switchsurf build-slices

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


# ------------------------------------------------------------------ switchsurf contact

DATA = track_path().parent
WHEEL = str(DATA / "contact" / "MBench_S1002_v3.prw")
DEMO = [str(track_path()), str(DATA / "demo_switch.csv")]
ENDS = ["--incoming", str(DATA / "demo_incoming.csv"), "--outgoing", str(DATA / "demo_outgoing.csv")]


def read_csv(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    assert data.dtype.names == SCAN_COLUMNS
    return np.atleast_1d(data)


def assert_same_as_scan(data, scan):
    np.testing.assert_array_equal(data["S"], scan.S)
    np.testing.assert_array_equal(data["shift"], scan.shift)
    for name in ("dz", "x", "y", "z", "angle", "y_wheel", "second_gap"):
        np.testing.assert_array_equal(data[name], getattr(scan, name), err_msg=name)
    np.testing.assert_array_equal(data["n_contacts"], scan.n_contacts)
    np.testing.assert_array_equal(data["radius"], [t.contacts[0].radius for t in scan.touches])
    np.testing.assert_array_equal(data["x_wheel"], [t.contacts[0].x_wheel for t in scan.touches])
    second_y = [t.contacts[1].y if t.n_contacts > 1 else np.nan for t in scan.touches]
    np.testing.assert_array_equal(data["second_y"], second_y)


@pytest.fixture(scope="module")
def wheel():
    return ss.read_wheel(WHEEL, nominal_radius=0.46)


def test_contact_on_the_uk_crossing_writes_the_scan(tmp_path, capsys, wheel):
    """The full UK crossing at s = 239 mm across the wing rail → nose transfer (y = −0.9693 mm)."""
    out = tmp_path / "uk.csv"
    slcs = contact_dir() / "uk_crossing.slcs"
    assert main(["contact", str(slcs), "--profile-scale", "1000", "--longitudinal", "not-a-knot",
                 "--wheel", WHEEL, "--S", "0.239", "--y", "-0.00100:-0.00094:7", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert text.startswith(f"wrote {out}: 7 positions (1 S x 7 y) on uk_crossing.slcs (148 slices on a straight")
    assert "two or more contacts at 7 positions" in text and text.count("\n") == 1
    data = read_csv(out)
    surf = ss.SwitchSurface.from_slices(slcs, profile_scale=1000.0, longitudinal="not-a-knot")
    scan = ss.contact_scan(surf, wheel, 0.239, np.linspace(-0.00100, -0.00094, 7))
    assert_same_as_scan(data, scan)
    # moving right (y falling) past y = -0.9693 mm, the first contact jumps from the wing rail (y < 0) to the nose
    assert np.all(data["y"][:4] > 0.02) and np.all(data["y"][4:] < -0.03)
    assert data["n_contacts"].dtype.kind == "f" and set(data["n_contacts"]) == {2.0}


def test_contact_on_the_complete_demo_switch(tmp_path, capsys, wheel):
    """TRACK PROFILES with the incoming and outgoing rail: every S with every y, S outer."""
    out = tmp_path / "demo.csv"
    assert main(["contact", *DEMO, *ENDS, "--wheel", WHEEL, "--S", "1:28:4", "--y", "-0.004:0.004:3",
                 "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert ("12 positions (4 S x 3 y) on demo_switch.csv (9 sections on the right curve of demo_track.csv "
            "with incoming and outgoing)") in text
    data = read_csv(out)
    track, sections = ss.demo.load()
    incoming, outgoing = ss.demo.load_end_profiles()
    surf = ss.SwitchSurface(track.right, sections, incoming=incoming, outgoing=outgoing)
    S, y = np.repeat(np.linspace(1, 28, 4), 3), np.tile([-0.004, 0.0, 0.004], 4)
    assert_same_as_scan(data, ss.contact_scan(surf, wheel, S, y))
    # single positions in one n_contacts == 1 row: nan for the second contact
    one = data["n_contacts"] == 1
    assert one.any() and np.all(np.isnan(data["second_gap"][one])) and np.all(np.isnan(data["second_y"][one]))


def test_contact_with_roll_yaw_pivot_and_a_list_of_positions(tmp_path, wheel):
    out = tmp_path / "rolled.csv"
    slcs = contact_dir() / "cross_nose.slcs"
    assert main(["contact", str(slcs), "--wheel", WHEEL, "--S", "-0.05,0.0,0.04", "--y", "-0.002",
                 "--roll", "0.004", "--yaw", "-0.003", "--pivot-y", "0.75", "--near", "0.001",
                 "--out", str(out)]) == 0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.SwitchSurfWarning)
        surf = ss.SwitchSurface.from_slices(slcs)
    scan = ss.contact_scan(surf, wheel, [-0.05, 0.0, 0.04], -0.002, roll=0.004, yaw=-0.003, pivot_y=0.75,
                           near=0.001)
    assert_same_as_scan(read_csv(out), scan)


def test_contact_on_slices_placed_on_a_track_curve(tmp_path, wheel):
    """The demo switch written as a slices file and placed back on the demo track's right curve."""
    from switchsurf.io.slcs import write_slices
    from switchsurf.surfaces.parts import SliceSet

    track, sections = ss.demo.load()
    write_slices(tmp_path / "demo.slcs", SliceSet.from_sections(sections))
    out = tmp_path / "parts.csv"
    assert main(["contact", str(tmp_path / "demo.slcs"), "--track", str(track_path()), "--curve", "right",
                 "--wheel", WHEEL, "--S", "8:20:4", "--out", str(out)]) == 0
    surf = ss.SwitchSurface.from_slices(tmp_path / "demo.slcs", curve=track.right)
    assert_same_as_scan(read_csv(out), ss.contact_scan(surf, wheel, np.linspace(8, 20, 4), 0.0))


def test_contact_on_the_left_side(tmp_path):
    """--side left reads the wheel and the slices as their mirror images: the right-side result, y mirrored."""
    slcs = str(contact_dir() / "wing_rail.slcs")
    right, left = tmp_path / "right.csv", tmp_path / "left.csv"
    assert main(["contact", slcs, "--wheel", WHEEL, "--S", "0.1", "--y", "0.002", "--out", str(right)]) == 0
    assert main(["contact", slcs, "--wheel", WHEEL, "--side", "left", "--S", "0.1", "--y", "-0.002",
                 "--out", str(left)]) == 0
    r, lf = read_csv(right), read_csv(left)
    assert abs(r["dz"][0] - lf["dz"][0]) < 1e-10 and abs(r["y"][0] + lf["y"][0]) < 1e-7


@pytest.mark.parametrize("args, words", [
    (["--wheel", "missing.prw"], ["missing.prw", "wheel profile file not found"]),
    (["--S", "0:1"], ["--S '0:1' is not a range of positions", "a:b:n"]),
    (["--S", "0:1:1"], ["n = 1 positions cannot run from 0 to 1"]),
    (["--y", "nan"], ["not finite"]),
    (["--y", "0.5"], ["never meets the rail"]),
    (["--S", "40"], ["outside"]),
    (["--roll", "0.01"], ["pivot"]),
    (["--out", "scan.txt"], ["written as CSV", "name the output file .csv"]),
    (["--longitudinal", "akima"], ["not a scheme of parts mode", "not-a-knot"]),
    (["--incoming", "in.csv"], ["holds its own end slices"]),
    (["--segmentation", "pattern"], ["feature points", "SliceSet.segmented"]),
    (["--curve", "right"], ["no --track"]),
])
def test_contact_refuses_bad_input_clearly(tmp_path, capsys, args, words):
    base = {"--wheel": WHEEL, "--S": "0.0", "--y": "0", "--out": str(tmp_path / "scan.csv")}
    extra = []
    for k in range(0, len(args), 2):
        if args[k] in base:
            base[args[k]] = args[k + 1] if args[k] != "--out" else str(tmp_path / args[k + 1])
        else:
            extra += args[k:k + 2]
    argv = ["contact", str(contact_dir() / "cross_nose.slcs")] + [x for kv in base.items() for x in kv] + extra
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("switchsurf: error: ")
    for w in words:
        assert w in err, err


def test_contact_refuses_a_source_that_is_neither(tmp_path, capsys):
    out = ["--wheel", WHEEL, "--S", "5", "--out", str(tmp_path / "s.csv")]
    assert main(["contact", DEMO[1], *out]) == 2
    assert "is not a slices file (.slcs)" in capsys.readouterr().err
    assert main(["contact", *DEMO, DEMO[1], *out]) == 2
    assert "3 SOURCE files" in capsys.readouterr().err
    assert main(["contact", *DEMO, "--incoming", DEMO[1], *out]) == 2
    assert "holds 9 sections; it must hold one" in capsys.readouterr().err
    assert main(["contact", *DEMO, "--longitudinal", "not-a-knot", *out]) == 2
    assert "not a spline kind" in capsys.readouterr().err
    assert main(["contact", *DEMO, "--track", DEMO[0], *out]) == 2
    assert "the track is the first SOURCE" in capsys.readouterr().err
    assert main(["contact", *DEMO, "--wheel", WHEEL, "--S", "5", "--out", str(tmp_path / "no" / "s.csv")]) == 2
    err = capsys.readouterr().err
    assert "cannot write the scan" in err and "folder exists" in err


def test_negative_ranges_read_as_values():
    assert cli._attach_negative_ranges(["contact", "--y", "-0.004:0.004:5", "--S", "-.1", "--roll", "-0.1"]) == [
        "contact", "--y=-0.004:0.004:5", "--S=-.1", "--roll", "-0.1"]
    np.testing.assert_array_equal(cli.positions("-0.004:0.004:5", "--y"), np.linspace(-0.004, 0.004, 5))


# ------------------------------------------------------------------ the bar
class Clock:
    def __init__(self, step):
        self.now, self.step = 0.0, step

    def __call__(self):
        self.now += self.step
        return self.now


@pytest.mark.parametrize("command, bars", [
    (["contact", str(DATA / "contact" / "cross_nose.slcs"), "--wheel", WHEEL, "--S", "-0.05:0.05:40"],
     ["reading slices [", "] 21/21\n", "first touch [", "] 40/40\n"]),
    (["build", *DEMO, "--n-t", "3", "--n-S", "12"],
     ["segmenting sections [", "] 9/9\n", "meshing [", "] 30/30\n", "writing "]),
    (["build-slices", str(DATA / "contact" / "cross_nose.slcs"), "--n-t", "3", "--n-S", "12"],
     ["reading slices [", "meshing [", "] 40/40\n"]),
])
def test_commands_draw_the_bar_for_long_work_only(tmp_path, capsys, monkeypatch, command, bars):
    out = str(tmp_path / ("scan.csv" if command[0] == "contact" else "mesh.csv"))
    # long: the fake clock passes a second at every reading
    monkeypatch.setattr(cli, "stderr_bar", lambda: StderrBar(0.5, clock=Clock(1.0)))
    assert main(command + ["--out", out]) == 0
    err = capsys.readouterr().err
    for b in bars:
        assert b in err, err
    # quick: the same job in a millisecond prints its result and nothing on stderr
    monkeypatch.setattr(cli, "stderr_bar", lambda: StderrBar(0.5, clock=Clock(1e-6)))
    assert main(command + ["--out", out]) == 0
    text = capsys.readouterr()
    assert text.err == "" and text.out.startswith("wrote ")


def test_an_error_ends_the_bar_line_first(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(cli, "stderr_bar", lambda: StderrBar(0.0, clock=Clock(1.0)))
    assert main(["contact", str(DATA / "contact" / "cross_nose.slcs"), "--wheel", WHEEL, "--S", "0",
                 "--y", "0.5", "--out", str(tmp_path / "s.csv")]) == 2
    err = capsys.readouterr().err
    assert "] 21/21\n" in err and err.endswith("] 0/1\n" + err.split("\n")[-2] + "\n")
    last = err.split("\n")[-2]
    assert last.startswith("switchsurf: error: ") and "the wheel never meets the rail" in last


# ------------------------------------------------------------------ the readers' options: orientation, smoothing

def _rail_head(path, up=False):
    """A MiniProf rail (CONTACT's frame, mm): a 300 mm crown arc between steep sides; written z up when ``up``."""
    y = np.linspace(-35.0, 35.0, 71)
    z = 300.0 - np.sqrt(300.0 ** 2 - y ** 2)
    side = np.linspace(1.0, 20.0, 20)
    y = np.concatenate([-35.0 - 0.2 * side[::-1], y, 35.0 + 0.2 * side])
    z = np.concatenate([z[0] + side[::-1], z, z[-1] + side])
    sign = -1.0 if up else 1.0
    path.write_text("ColumnDef=X,Y\n\n" + "".join(f"{float(a)!r} {float(sign * b)!r}\n" for a, b in zip(y, z)))
    return path


def _two_slices(tmp_path, name, up):
    _rail_head(tmp_path / f"{name}.ban", up)
    s = tmp_path / f"{name}.slcs"
    s.write_text(" 0.0 1.0\n 4\n 1 0 0\n 1\n" + "".join(f" {u:.1f} '{name}.ban'\n" for u in (0, 50, 100, 150)))
    return s


def _shown(argv):
    """main(argv) with SwitchSurfWarnings shown as the command line shows them (pytest makes them errors)."""
    with warnings.catch_warnings():
        warnings.simplefilter("always", SwitchSurfWarning)
        return main(argv)


def _build(tmp_path, slcs, *options):
    out = tmp_path / f"{slcs.stem}{len(options)}{'_'.join(o.strip('-') for o in options)}.csv"
    assert _shown(["build-slices", str(slcs), "--out", str(out), "--n-t", "7", "--n-S", "3", *options]) == 0
    return np.genfromtxt(out, delimiter=",", names=True)


def test_build_slices_turns_a_z_up_rail_right_side_up_and_says_so(tmp_path, capsys):
    down = _build(tmp_path, _two_slices(tmp_path, "down", up=False))
    assert "warning" not in capsys.readouterr().err
    up_slcs = _two_slices(tmp_path, "up", up=True)
    up = _build(tmp_path, up_slcs)
    err = capsys.readouterr().err.splitlines()
    warned = [line for line in err if line.startswith("switchsurf: warning: ")]
    assert len(warned) == 1 and str(up_slcs) in warned[0] and warned[0].count("z pointed up") == 4
    for name in ("x", "y", "z"):
        np.testing.assert_array_equal(up[name], down[name])
    # in the track frame (z up) the crown is the top: the middle of the part lies above its edges
    assert up["z"][up["t"] == 0.5].min() > up["z"][up["t"] == 0.0].max()
    asked = _build(tmp_path, up_slcs, "--mirror-z")                 # explicit: the same, nothing decided
    assert "warning" not in capsys.readouterr().err
    np.testing.assert_array_equal(asked["z"], down["z"])
    as_written = _build(tmp_path, up_slcs, "--no-mirror-z")         # explicit: upside down, as asked
    np.testing.assert_allclose(as_written["z"], -down["z"], rtol=0, atol=1e-15)
    flipped = _build(tmp_path, _two_slices(tmp_path, "down", up=False), "--mirror-y")
    np.testing.assert_allclose(np.sort(flipped["y"]), np.sort(-down["y"]), rtol=0, atol=1e-15)


def test_build_slices_smooth_calls_the_kernel_and_is_checked(tmp_path, capsys, monkeypatch):
    from switchsurf.io import orientation

    calls = []
    monkeypatch.setattr(orientation, "smooth_profile", lambda y, z, lam, path=None: (calls.append(lam), (y, z))[1])
    slcs = _two_slices(tmp_path, "down", up=False)
    _build(tmp_path, slcs, "--smooth", "5")
    assert calls == [5.0] * 4
    for bad, words in (("0", "--smooth = 0.0 must be positive"), ("-1", "must be positive"),
                       ("nan", "--smooth is not finite"), ("soft", "invalid float value: 'soft'")):
        assert main(["build-slices", str(slcs), "--out", str(tmp_path / "s.csv"), "--smooth", bad]) == 2
        err = capsys.readouterr().err
        assert err.startswith("switchsurf: error: ") and words in err, err
    assert calls == [5.0] * 4                                     # refused before any work


def _wheel_whl(path, up=False):
    """The S1002 wheel of the Manchester benchmark written as a MiniProf wheel (CONTACT's frame, mm)."""
    p = ss.read_prr(WHEEL)
    sign = -1.0 if up else 1.0
    path.write_text("ColumnDef=X,Y\n\n" + "".join(f"{float(a)!r} {float(sign * b)!r}\n" for a, b in zip(p.y, p.z)))
    return str(path)


def test_contact_reads_a_z_up_wheel_flange_down(tmp_path, capsys, monkeypatch):
    slcs = str(contact_dir() / "cross_nose.slcs")
    run = ["contact", slcs, "--S", "0.0", "--y", "-0.002:0.002:3"]
    ref, up = tmp_path / "ref.csv", tmp_path / "up.csv"
    assert main([*run, "--wheel", WHEEL, "--out", str(ref)]) == 0
    wheel_up = _wheel_whl(tmp_path / "up.whl", up=True)
    capsys.readouterr()
    assert _shown([*run, "--wheel", wheel_up, "--out", str(up)]) == 0
    warned = [line for line in capsys.readouterr().err.splitlines() if "warning" in line]
    assert len(warned) == 1 and "up.whl" in warned[0] and "CONTACT's rule for wheels" in warned[0]
    a, b = read_csv(ref), read_csv(up)
    for name in ("dz", "y", "z", "radius"):
        np.testing.assert_allclose(b[name], a[name], rtol=0, atol=1e-12, err_msg=name)
    assert main([*run, "--wheel", wheel_up, "--wheel-no-mirror-z", "--out", str(up)]) == 2
    assert "unrecognized arguments" in capsys.readouterr().err
    flipped = tmp_path / "flipped.csv"                          # explicit: read as written, upside down
    assert main([*run, "--wheel", wheel_up, "--no-wheel-mirror-z", "--out", str(flipped)]) == 0
    assert np.abs(read_csv(flipped)["dz"] - a["dz"]).min() > 1e-4       # another wheel: another first touch
    from switchsurf.io import orientation

    calls = []
    monkeypatch.setattr(orientation, "smooth_profile", lambda y, z, lam, path=None: (calls.append(path), (y, z))[1])
    assert _shown([*run, "--wheel", wheel_up, "--wheel-smooth", "10", "--out", str(up)]) == 0
    assert calls == [wheel_up]                                    # the wheel only
    assert main([*run, "--wheel", WHEEL, "--smooth", "10", "--out", str(up)]) == 0
    assert len(calls) == 1 + len(ss.read_slcs(slcs).files)        # every slice profile


def test_contact_refuses_slice_options_for_native_profiles(tmp_path, capsys):
    out = ["--wheel", WHEEL, "--S", "5", "--out", str(tmp_path / "s.csv")]
    for opt in (["--smooth", "10"], ["--mirror-z"], ["--no-mirror-y"]):
        assert main(["contact", *DEMO, *opt, *out]) == 2
        err = capsys.readouterr().err
        assert "read the profiles of a slices file" in err and "--wheel-mirror-y" in err
