"""The bundled demo switch: reproducible, three segments everywhere, a rising blade."""

import importlib.util
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from scipy import interpolate

import switchsurf as ss
from switchsurf import check_segment_counts, rail_head, read_profiles

ROOT = pathlib.Path(__file__).resolve().parents[1]
DATA = ROOT / "switchsurf" / "data"
FILES = ("demo_switch.csv", "demo_incoming.csv", "demo_outgoing.csv", "demo_switch_breakpoints.csv",
         "demo_left_rail.csv")
PROBE_RADIUS = 3e-3            # the generator's stated probe radius (m)


@pytest.fixture(scope="module")
def sections():
    return read_profiles(DATA / "demo_switch.csv")


def test_generator_reproduces_the_files_byte_for_byte(tmp_path):
    subprocess.run([sys.executable, str(ROOT / "scripts" / "make_demo_switch.py"), "--out", str(tmp_path)],
                   check=True, capture_output=True)
    for name in FILES:
        assert (tmp_path / name).read_bytes() == (DATA / name).read_bytes(), name


def test_layout_along_the_right_rail(sections):
    assert len(sections) == 9
    S = [s.S for s in sections]
    assert S[0] == ss.demo.TOE == 3.0 and S[-1] <= 26.0 and np.all(np.diff(S) > 0)
    assert all(s.curve == "right" for s in sections)
    (inc,) = read_profiles(DATA / "demo_incoming.csv")
    (out,) = read_profiles(DATA / "demo_outgoing.csv")
    assert inc.S < S[0] and out.S > S[-1] and inc.curve == out.curve == "right"
    # About 0.5 mm between nodes along the profile.
    for s in sections:
        step = np.hypot(np.diff(s.y), np.diff(np.asarray(s.z)))
        assert 0.45e-3 < np.median(step) < 0.55e-3


def test_every_section_has_exactly_three_segments_by_the_thesis_rule(sections):
    assert check_segment_counts(sections, expected=3) == 3
    for s in sections:
        assert s.n_segments == 3
        # I and III crowns (z'' < 0), II the valley (z'' > 0), I on the gauge side.
        assert list(s.segment_signs) == [-1, 1, -1]
        assert s.segment_ends(0)[0] == s.y[-1] and s.segment_ends(2)[1] == s.y[0]
        # Suppression only removes sign changes; it never invents a breakpoint.
        raw = s.segmentation.raw_sign_changes
        for b in s.breakpoints[1:-1]:
            assert np.min(np.abs(raw - b)) == 0.0


def test_segments_have_the_curvature_their_names_say(sections):
    # Checked with scipy's own spline through the file's nodes.
    for s in sections:
        spline = interpolate.CubicSpline(s.y, np.asarray(s.z))
        a, b = s.segment_ends(1)
        mid = 0.5 * (a + b)
        kappa = spline(mid, 2) / (1 + spline(mid, 1) ** 2) ** 1.5
        # The valley is the probe's arc.
        assert kappa == pytest.approx(1 / PROBE_RADIUS, rel=0.1)
        for j in (0, 2):
            a, b = s.segment_ends(j)
            yy = np.linspace(min(a, b), max(a, b), 2001)[1:-1]
            assert np.mean(spline(yy, 2) < 0) > 0.97


def test_blade_rises_and_widens_while_the_stock_rail_stays(sections):
    crown, width_I, stock_top = [], [], []
    for s in sections:
        a, b = s.segment_ends(0)
        yy = np.linspace(b, a, 4001)
        crown.append(np.max(s(yy)))
        width_I.append(a - b)
        a, b = s.segment_ends(2)
        yy = np.linspace(b, a, 20001)
        zz = s(yy)
        stock_top.append((yy[np.argmax(zz)], np.max(zz)))
    crown = np.array(crown)
    assert np.all(np.diff(crown) >= -1e-6)
    assert crown[-1] - crown[0] > 5e-3          # several millimetres
    assert np.all(np.diff(width_I) > 0)
    # The stock rail's crown: 60E1 at 1:40, its top at the inclined R300's
    # highest point, 300·sin(atan(1/40)) mm to the field side of its centre,
    # whose y is −w(S) = −(5 mm + (S − 3 m)²/(2·4000 m)) by the stated layout.
    shift = 0.3 * math.sin(math.atan(1 / 40))
    top = 0.3 * (1 - math.cos(math.atan(1 / 40)))
    for s, (y_top, z_top) in zip(sections, stock_top):
        w = 5e-3 + (s.S - 3.0) ** 2 / 8000.0
        assert y_top == pytest.approx(-w - shift, abs=0.1e-3)
        assert z_top == pytest.approx(top, abs=1e-6)


def test_incoming_and_outgoing_are_single_60e1_heads():
    y, z = rail_head("60E1", 1 / 40, "right", spacing=0.5e-3)
    # the incoming stock rail sits where the first sections put it (5 mm to the
    # field side of the blade's gauge face), the outgoing blade at y = 0
    for name, shift in zip(FILES[1:3], (-5e-3, 0.0)):
        (sec,) = read_profiles(DATA / name)
        sec = sec.replace(y=np.asarray(sec.y) - shift)
        assert sec.n_segments == 1 and list(sec.segment_signs) == [-1]
        np.testing.assert_allclose(sec.y, y, atol=0.051e-6)
        np.testing.assert_allclose(np.asarray(sec.z), z, atol=0.051e-6)


def test_left_rail_is_the_mirror_image_of_the_incoming_rail():
    # a left 60E1 head inclined 1:40 towards the track centre (now at -y), its crown at y = +5 mm
    y, z = rail_head("60E1", 1 / 40, "left", spacing=0.5e-3)
    (left,) = read_profiles(DATA / "demo_left_rail.csv")
    (inc,) = read_profiles(DATA / "demo_incoming.csv")
    assert left.curve == "left" and left.n_segments == 1
    np.testing.assert_allclose(left.y, y + 5e-3, atol=0.051e-6)
    np.testing.assert_allclose(np.asarray(left.z), z, atol=0.051e-6)
    u = np.linspace(-0.03, 0.03, 61)
    np.testing.assert_allclose(left(u), inc(-u), rtol=0, atol=1e-15)


def test_optional_noise_is_seeded(tmp_path):
    script = str(ROOT / "scripts" / "make_demo_switch.py")
    for d in ("a", "b"):
        subprocess.run([sys.executable, script, "--out", str(tmp_path / d), "--noise", "0.01", "--seed", "7"],
                       check=True, capture_output=True)
    noisy = (tmp_path / "a" / "demo_switch.csv").read_bytes()
    assert noisy == (tmp_path / "b" / "demo_switch.csv").read_bytes()
    assert noisy != (DATA / "demo_switch.csv").read_bytes()
    # the truth a noisy variant is measured against does not depend on the noise
    truth = (tmp_path / "a" / "demo_switch_breakpoints.csv").read_bytes()
    assert truth == (DATA / "demo_switch_breakpoints.csv").read_bytes()
    clean = read_profiles(DATA / "demo_switch.csv")
    rough = read_profiles(tmp_path / "a" / "demo_switch.csv")
    dz = np.concatenate([np.asarray(r.z) - np.asarray(c.z) for r, c in zip(rough, clean)])
    assert 0.008e-3 < np.std(dz) < 0.012e-3


def test_plot_sections_colours_segments_and_marks_breakpoints(sections):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from switchsurf.course.plotting import SEGMENT_COLOURS, plot_sections

    fig = plot_sections(sections, offset=-0.01, nodes=True)
    ax = fig.axes[0]
    lines = ax.get_lines()
    coloured = [ln for ln in lines if ln.get_color() in SEGMENT_COLOURS[:3]]
    assert len(coloured) == 3 * len(sections)
    marks = [ln for ln in lines if ln.get_marker() == "o"]
    assert sum(len(ln.get_xdata()) for ln in marks) == 4 * len(sections)
    # Breakpoints are drawn where they are, in mm.
    np.testing.assert_allclose(marks[0].get_xdata(), 1000 * sections[0].breakpoints)
    labels = {t.get_text() for t in ax.get_legend().get_texts()}
    assert {"segment I", "segment II", "segment III", "breakpoints"} <= labels
    plt.close(fig)
    fig, ax = plt.subplots()
    assert plot_sections(sections[0], ax=ax) is fig
    plt.close(fig)


def _generator():
    spec = importlib.util.spec_from_file_location("make_demo_switch", ROOT / "scripts" / "make_demo_switch.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def read_truth():
    """{section id: (S, (4, 2) array of breakpoints (y, z) in m, list of junction texts)}."""
    return {sid: (b.S, b.points, list(b.junctions)) for sid, b in ss.demo.load_true_breakpoints().items()}


def test_breakpoints_file_names_every_section_and_its_ends(sections):
    truth = read_truth()
    assert sorted(truth) == [s.label for s in sections]
    for sec in sections:
        S, pts, names = truth[sec.label]
        assert S == sec.S and pts.shape == (4, 2)
        assert np.all(np.diff(pts[:, 0]) > 0)
        assert tuple(pts[0]) == (sec.y[0], sec.z[0]) and tuple(pts[-1]) == (sec.y[-1], sec.z[-1])
        assert "R13 | probe arc" in names[1]
        assert names[2].startswith(("probe arc | blade", "middle of the blade's planed face"))


def test_breakpoints_lie_on_the_sampled_profile(sections):
    # A parametric cubic through the nodes (in summed chord length) follows
    # the arcs to a few micrometres next to the jumps of curvature, where the
    # breakpoints are (4.3 µm at the toe, where the probe arc meets the blade's
    # R3 edge rounding); the truth must lie on it.
    truth = read_truth()
    for sec in sections:
        y, z = sec.y, np.asarray(sec.z)
        s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
        curve = interpolate.CubicSpline(s, np.stack([y, z], axis=1))
        fine = curve(np.linspace(0.0, s[-1], 200001))
        for p in truth[sec.label][1][1:3]:
            assert np.min(np.hypot(*(fine - p).T)) < 5e-6


def test_breakpoints_agree_with_the_generators_grid_morphology():
    # Independent of the closed form: where the probe's closing leaves the
    # envelope of the two rails on the generator's own 5 µm grid, and where
    # the planed face (seen on that grid) ends.
    g = _generator()
    truth = read_truth()
    for S, pts, names in truth.values():
        w, lower = g.blade_width(S), g.blade_lowering(S)
        grid = np.arange(round((-w - 0.05) / g.GRID), round(0.05 / g.GRID) + 1) * g.GRID
        stock, _ = g._head_on_grid(grid, -w, 0.0)
        blade, _ = g._head_on_grid(grid, 0.0, -lower)
        face = -w + 36.0 * g.MM
        top = float(np.interp(face, grid, blade))
        line = top + g.BEVEL * (grid - face)
        planed = np.where(grid < face, np.minimum(blade, line), blade)
        rounded = g.opening(planed, g.R_EDGE)
        envelope = np.maximum(stock, rounded)
        inside = (grid >= pts[0, 0]) & (grid <= pts[-1, 0])          # the sampled range
        bridge = np.flatnonzero((g.closing(envelope, g.R_PROBE) > envelope + 1e-9) & inside)
        assert np.all(np.diff(bridge) == 1)                   # one valley
        touch = grid[bridge[0] - 1], grid[bridge[-1] + 1]
        assert pts[1, 0] == pytest.approx(touch[0], abs=10e-6)
        if names[2].startswith("middle"):
            on_face = (grid > touch[1] - 1e-9) & (grid < face) & (np.abs(rounded - line) < 1e-9)
            ends = grid[on_face][[0, -1]]
            assert ends[0] == pytest.approx(touch[1], abs=10e-6)
            assert pts[2, 0] == pytest.approx(ends.mean(), abs=10e-6)
        else:
            assert pts[2, 0] == pytest.approx(touch[1], abs=10e-6)
