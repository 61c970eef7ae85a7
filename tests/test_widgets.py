"""Widgets: set a control, read the result; broken callbacks fail loudly."""

import json
import re
import subprocess
import sys

import numpy as np
import pytest

pytest.importorskip("ipywidgets")

import switchsurf as ss  # noqa: E402
from switchsurf.course import analysis, views, widgets  # noqa: E402
from switchsurf.course.demo import load_track  # noqa: E402
from test_analysis import brute_overshoot  # noqa: E402


def test_rotation_widget_result_follows_sliders():
    w = widgets.rotation_widget()
    assert all(c.continuous_update is False for c in w.controls.values())
    res = w.set(phi=0.5, theta=-0.1, psi=1.2)
    np.testing.assert_allclose(res["A"], ss.rotation_matrix(0.5, -0.1, 1.2), atol=0)
    np.testing.assert_allclose(res["r1"], [0.5, 0.2, 0.1] + ss.rotation_matrix(0.5, -0.1, 1.2) @ [0.6, 0.4, 0.3])


def test_rotation_callback_prints_the_matrix(capsys):
    views.show_rotation(0.0, 0.0, 0.0)
    out = capsys.readouterr().out
    assert "A = Rz(ψ)·Ry(θ)·Rx(φ) =" in out and "1.0000" in out


def test_track_widget_moves_the_frame():
    track = load_track()
    w = widgets.track_widget(track)
    res = w.set(S=20.0)
    np.testing.assert_allclose(res["R"], track.center.position(20.0))
    np.testing.assert_allclose(res["A"], track.center.frame(20.0))


def test_broken_callback_raises_at_creation_and_on_change():
    def broken(x=1.0):
        raise ZeroDivisionError("boom")

    with pytest.raises(widgets.WidgetCallbackError) as info:
        widgets.Interactive(broken, x=widgets.slider(1.0, 0, 2, 0.1, "x"))
    assert isinstance(info.value.__cause__, ZeroDivisionError)

    def fragile(x=1.0):
        if x > 1.5:
            raise ValueError("too far")
        return x

    w = widgets.Interactive(fragile, x=widgets.slider(1.0, 0, 2, 0.1, "x"))
    assert w.set(x=1.2) == pytest.approx(1.2)
    with pytest.raises(widgets.WidgetCallbackError, match="too far"):
        w.set(x=1.8)


def test_broken_callback_fails_an_nbval_run(tmp_path):
    """The guarantee the course relies on: nbval cannot miss a failing callback."""
    nb = {
        "cells": [{"cell_type": "code", "execution_count": None, "metadata": {}, "outputs": [],
                   "source": "from switchsurf import widgets\n"
                             "def f(x=1.0):\n    raise RuntimeError('callback broke')\n"
                             "widgets.Interactive(f, x=widgets.slider(1.0, 0, 2, 0.1, 'x'))"}],
        "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}},
        "nbformat": 4, "nbformat_minor": 5,
    }
    path = tmp_path / "broken.ipynb"
    path.write_text(json.dumps(nb))
    proc = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "--nbval-lax",
                           "--nbval-current-env", str(path)], capture_output=True, text=True, timeout=300,
                          cwd=tmp_path)
    out = re.sub(r"\x1b\[[0-9;]*m", "", proc.stdout)
    assert proc.returncode == 1, out[-2000:]
    assert "Cell execution caused an exception" in out and "callback broke" in out


# ------------------------------------------------------------ course widgets
@pytest.fixture(scope="module")
def demo_switch():
    from switchsurf import demo

    return demo.load()


def test_profile_widget_follows_section_and_kind(demo_switch):
    _, sections = demo_switch
    w = widgets.profile_widget(sections)
    assert all(c.continuous_update is False for c in w.controls.values() if hasattr(c, "continuous_update"))
    res = w.set(section=5, kind="pchip")
    sec = sections[5]
    assert res["S"] == sec.S and res["n_nodes"] == sec.y.size and res["kind"] == "pchip"
    pchip = sec.with_spline("pchip")
    # the drawn curve is the pchip spline; scipy's PchipInterpolator is the independent truth
    from scipy.interpolate import PchipInterpolator

    np.testing.assert_allclose(res["z"], PchipInterpolator(sec.y, np.asarray(sec.z))(res["y"]), atol=1e-15)
    assert res["overshoot"] <= 1e-15                 # PCHIP never overshoots
    assert res["node_residual"] <= 1e-15
    dense = np.linspace(sec.y[0], sec.y[-1], 1500)
    assert res["max_from_cubic"] == pytest.approx(np.abs(pchip(dense) - sec(dense)).max())
    res = w.set(kind="cubic")
    assert res["max_from_cubic"] == 0.0
    # the interval sampling agrees with a dense brute-force search
    assert res["overshoot"] == pytest.approx(brute_overshoot(sec), rel=0.05)
    assert res["overshoot"] > 0


def test_segments_widget_noise_and_suppression(demo_switch):
    _, sections = demo_switch
    w = widgets.segments_widget(sections)
    assert all(c.continuous_update is False for c in w.controls.values() if hasattr(c, "continuous_update"))
    res = w.set(section=4)
    np.testing.assert_allclose(res["breakpoints"], sections[4].breakpoints, atol=0)
    assert res["n_segments"] == 3 and list(res["signs"]) == [-1, 1, -1]
    # the literal rule counts every sign change: one more segment than changes
    res = w.set(min_width_mm=0.0, curvature_threshold=0.0)
    assert res["n_segments"] == res["raw_sign_changes"].size + 1
    # noise: the same seeded noise as numpy's default_rng(0), and the raw changes are those of that profile
    res = w.set(noise_um=5.0, min_width_mm=1.0, curvature_threshold=0.5)
    z = np.asarray(sections[4].z) + 5e-6 * np.random.default_rng(0).standard_normal(sections[4].y.size)
    ref = ss.ProfileSection(sections[4].S, sections[4].y, z, curve="right")
    np.testing.assert_allclose(res["raw_sign_changes"], ss.sign_changes(ref.pp, ref.y[0], ref.y[-1]), atol=0)
    assert res["raw_sign_changes"].size > 50 and res["n_segments"] > 3
    # every kept breakpoint is one of the raw sign changes
    for b in res["breakpoints"][1:-1]:
        assert np.min(np.abs(res["raw_sign_changes"] - b)) < 1e-12
    # suppression restores the three segments, close to the clean breakpoints
    res = w.set(min_width_mm=4.0)
    assert res["n_segments"] == 3
    np.testing.assert_allclose(res["breakpoints"], sections[4].breakpoints, atol=0.2e-3)
    res = w.set(min_width_mm=0.0, curvature_threshold=0.0, spline="smoothing")
    assert res["n_segments"] == 3


@pytest.fixture(scope="module")
def demo_surface(demo_switch):
    track, sections = demo_switch
    return ss.SwitchSurface(track.right, sections)


def test_node_interpolation_widget_matches_the_surface(demo_surface, capsys):
    surf = demo_surface
    w = widgets.node_interpolation_widget(surf)
    labels = {c.description for c in w.controls.values()}
    assert {"t", "S"} <= labels
    assert w.controls["t"].continuous_update is False and w.controls["S"].continuous_update is False
    res = w.set(t=0.37, S=13.3)
    np.testing.assert_allclose(res["point"], surf.local_point(0, 0.37, 13.3), rtol=0, atol=1e-13)
    np.testing.assert_allclose(res["point"], surf.literal_point(0, 0.37, 13.3, local=True), rtol=0, atol=1e-13)
    np.testing.assert_allclose(res["global"], surf.point(0, 0.37, 13.3), rtol=0, atol=1e-12)
    line = [ln for ln in w.stdout.splitlines() if ln.startswith("interpolated point:")][-1]
    y_mm, z_mm = (float(v) for v in re.findall(r"[-+]?\d+\.\d+", line)[:2])
    assert y_mm == pytest.approx(1000 * res["y"], abs=6e-5) and z_mm == pytest.approx(1000 * res["z"], abs=6e-5)
    # at a section the interpolated point is the section's own point (thesis §3.3)
    for segment in range(surf.n_segments):
        w.set(segment=segment)
        for k in (0, 3, 7):
            sec = surf.sections[k]
            res = w.set(t=0.62, S=float(sec.S))
            y0, y1 = sec.segment_ends(segment)
            y = (1 - 0.62) * y0 + 0.62 * y1
            np.testing.assert_allclose(res["point"], [y, sec(y)], rtol=0, atol=1e-13)
            np.testing.assert_allclose(res["section_points"][k], [y, sec(y)], rtol=0, atol=1e-15)


def test_node_interpolation_other_longitudinal_kinds(demo_switch):
    track, sections = demo_switch
    for kind in ("pchip", "linear"):
        surf = ss.SwitchSurface(track.right, sections, longitudinal=kind)
        res = views.show_node_interpolation(surf, 2, 0.8, 19.0)
        np.testing.assert_allclose(res["point"], surf.local_point(2, 0.8, 19.0), rtol=0, atol=1e-13)
    # linear: exactly the chord between the two neighbouring sections
    k = np.searchsorted(surf.S_sections, 19.0) - 1
    a, b = res["section_points"][k], res["section_points"][k + 1]
    u = (19.0 - surf.S_sections[k]) / (surf.S_sections[k + 1] - surf.S_sections[k])
    np.testing.assert_allclose(res["point"], (1 - u) * a + u * b, rtol=0, atol=1e-15)


def test_surface_widget_grid_and_creases(demo_surface):
    surf = demo_surface
    w = widgets.surface_widget(surf)
    assert w.controls["resolution"].continuous_update is False
    res = w.set(segment=1, resolution=6, view="from above")
    assert res["segments"] == [1] and res["n_points"] == 6 * 48
    grid = res["grid"]
    np.testing.assert_allclose(grid.local[0, :, 0], surf.local_point(1, 0.0, grid.S), rtol=0, atol=1e-13)
    np.testing.assert_allclose(grid.points[0, 5, 3], surf.point(1, grid.t[3], grid.S[5]), rtol=0, atol=1e-12)
    assert res["z_range"] == (grid.local[..., 1].min(), grid.local[..., 1].max())
    # the largest crease, recomputed from the normals on both sides of each join
    S = np.union1d(np.linspace(surf.S_sections[0], surf.S_sections[-1], 401), surf.S_sections)
    worst = max(np.arccos(np.clip(np.einsum("si,si->s", surf.normal(j, 1.0, S), surf.normal(j + 1, 0.0, S)), -1, 1)).max()
                for j in range(surf.n_segments - 1))
    assert res["max_crease"] == pytest.approx(worst, rel=1e-6)
    res = w.set(segment="all", view="cross-section with normals")
    assert res["segments"] == [0, 1, 2] and res["n_points"] == 3 * 6 * 48


def test_spline_choice_widget_against_direct_checks(demo_switch, demo_surface):
    track, sections = demo_switch
    ref = analysis.spline_choice_numbers(track.right, sections, reference=demo_surface)
    # PCHIP along S never leaves the range of the neighbouring section values
    w = widgets.spline_choice_widget(track.right, sections)
    assert all(c.description for c in w.controls.values())
    row = w.set(longitudinal="pchip")
    assert row["ok"] and row["longitudinal_overshoot"] <= 1e-15 and ref["longitudinal_overshoot"] > 1e-5
    # a linear longitudinal spline: the height at a section is that of the section itself
    row = w.set(longitudinal="linear")
    surf = row["surface"]
    sec = sections[5]
    yy = np.linspace(sec.segment_ends(0)[1], sec.segment_ends(0)[0], 7)
    np.testing.assert_allclose(surf.height(sec.S, yy), sec(yy), rtol=0, atol=1e-12)
    assert row["normal_jump"] > 1e-5                      # C⁰ in S: the normal kinks at the sections


# ------------------------------------------------------------ notebook 08: a real crossing
@pytest.fixture(scope="module")
def uk_crossing():
    slices = ss.read_slices(ss.demo.contact_path("uk_interrupt_v1.slcs"), profile_scale=1000.0)
    return ss.PartsSurface(slices)


def _polyline_distance(points, polyline):
    """Distance (m) of each point (n, 2) to a polyline (m, 2), by brute force over its segments."""
    a, b = polyline[:-1], polyline[1:]
    ab = b - a
    t = np.clip(np.einsum("nmi,mi->nm", points[:, None] - a[None], ab) / np.einsum("mi,mi->m", ab, ab), 0, 1)
    nearest = a[None] + t[..., None] * ab[None]
    return np.linalg.norm(points[:, None] - nearest, axis=-1).min(axis=1)


def test_crossing_widget_section_between_slices(uk_crossing):
    surf, sl = uk_crossing, uk_crossing.slices
    w = widgets.crossing_widget(surf)
    control = w.controls["S"]
    assert control.continuous_update is False
    # the slider runs from the first to the last slice and through both blend zones
    assert control.min == pytest.approx(sl.S[0] - surf.blend_length[0])
    assert control.max == pytest.approx(sl.S[-1] + surf.blend_length[1])
    for S in (0.05, 0.116, sl.S[7] + 1e-4, 0.150, 0.175):
        res = w.set(S=S)
        k = int(np.searchsorted(sl.S, res["S"]) - 1)
        assert sl.S[k] < res["S"] < sl.S[k + 1] and res["neighbours"] == (k, k + 1)
        # a part exists between two slices exactly where both have it
        np.testing.assert_array_equal(res["present"], sl.present[k] & sl.present[k + 1])
        assert res["parts"] == np.flatnonzero(sl.present[k] & sl.present[k + 1]).tolist()
        for p in range(sl.n_parts):
            if p in res["parts"]:
                np.testing.assert_allclose(res["points"][p], surf.local_point(p, res["t"], res["S"]),
                                           rtol=0, atol=1e-13)
            else:
                assert np.all(np.isnan(res["points"][p]))
        shown = res["points"][res["present"]].reshape(-1, 2)
        assert res["y_range"] == (shown[:, 0].min(), shown[:, 0].max())
        assert res["z_range"] == (shown[:, 1].min(), shown[:, 1].max())
        # the printed lines say the same, rounded
        out = w.stdout.splitlines()
        parts_line = [ln for ln in out if ln.startswith("parts present:")][-1]
        assert parts_line.split(":")[1].split("(")[0].replace(" ", "") == ",".join(map(str, res["parts"]))
        section_line = [ln for ln in out if ln.startswith("section:")][-1]
        printed = [float(v) for v in re.findall(r"[-+]?\d+\.\d+", section_line)]
        np.testing.assert_allclose(printed, 1000 * np.array([*res["y_range"], *res["z_range"]]), rtol=0, atol=6e-4)
    res = w.set(S=0.116)
    assert res["parts"] == [4, 5]                          # before the nose begins: the wing rail alone


def test_crossing_section_at_a_slice_lies_on_the_slice(uk_crossing):
    surf, sl = uk_crossing, uk_crossing.slices
    for k in (3, 7, 12):
        res = views.show_crossing_section(surf, float(sl.S[k]), samples=60)
        assert res["neighbours"] == (k, k + 1)
        assert res["parts"] == np.flatnonzero(sl.present[k]).tolist()
        pts = res["points"][res["present"]].reshape(-1, 2)
        # within the surface's slice deviation (< 5 µm) plus the chord error of the raw polyline
        assert _polyline_distance(pts, sl.profiles[k]).max() < 2e-5


def test_crossing_section_beyond_the_slices_and_other_raw_slices(uk_crossing, capsys):
    surf, sl = uk_crossing, uk_crossing.slices
    before = views.show_crossing_section(surf, sl.S[0] - 0.5 * surf.blend_length[0])
    assert before["neighbours"] == (0,) and before["parts"] == np.flatnonzero(sl.present[0]).tolist()
    after = views.show_crossing_section(surf, sl.S[-1] + 0.5)
    assert after["neighbours"] == (sl.n_slices - 1,) and after["parts"] == list(range(sl.n_parts))
    # beyond the blend zone the section is the last slice's, swept
    np.testing.assert_allclose(after["points"], views.show_crossing_section(surf, sl.S[-1])["points"],
                               rtol=0, atol=1e-13)
    assert "beyond the slices, end slice 19" in capsys.readouterr().out
    # other raw slices (every second one) decide the neighbours drawn, not the surface's
    every_second = sl.subset(range(0, sl.n_slices, 2))
    res = views.show_crossing_section(surf, 0.150, slices=every_second)
    k = int(np.searchsorted(every_second.S, 0.150) - 1)
    assert res["neighbours"] == (k, k + 1) and every_second.S[k] < 0.150 < every_second.S[k + 1]


# ------------------------------------------------------------ notebook 09: a wheel on the switch
@pytest.fixture(scope="module")
def complete_switch():
    from switchsurf import demo

    track, sections = demo.load()
    incoming, outgoing = demo.load_end_profiles()
    return ss.SwitchSurface(track.right, sections, incoming=incoming, outgoing=outgoing)


@pytest.fixture(scope="module")
def s1002():
    return ss.read_wheel(ss.demo.contact_path("MBench_S1002_v3.prw"), nominal_radius=0.46)


def test_contact_widget_follows_the_sliders(complete_switch, s1002):
    from switchsurf.contact.brute import first_touch_brute

    w = widgets.contact_widget(complete_switch, s1002, S=16.0, y_range=(-0.008, 0.008))
    S_control, y_control = w.controls["S"], w.controls["y"]
    assert S_control.continuous_update is False and y_control.continuous_update is False
    assert (S_control.min, S_control.max) == complete_switch.S_range and S_control.step == 0.01
    assert (y_control.min, y_control.max) == (-0.008, 0.008)
    for S, y in ((16.09, 0.0), (20.0, -0.005), (5.0, 0.003)):
        res = w.set(S=S, y=y)
        direct = ss.first_touch(complete_switch, s1002, res["S"], res["y"])
        assert res["dz"] == direct.dz and len(res["contacts"]) == direct.n_contacts
        for c, d in zip(res["contacts"], direct.contacts):
            assert (c["y"], c["z"], c["angle"], c["gap"]) == (d.y, d.z, d.angle, d.gap)
        # independent: the brute-force mesh, and the literal gap function drawn beside
        assert abs(first_touch_brute(complete_switch, s1002, res["S"], res["y"]).dz - res["dz"]) < 1e-8
        assert abs(res["gap"].dz - res["dz"]) < 1e-9
        # the printed lines say the same, rounded
        head = [ln for ln in w.stdout.splitlines() if ln.startswith("S = ")][-1]
        assert f"dz = {1000 * direct.dz:.4f} mm" in head
        lines = [ln for ln in w.stdout.splitlines() if ln.lstrip().startswith("contact ")]
        assert len(lines) == direct.n_contacts and f"y = {1000 * direct.contacts[0].y:8.3f} mm" in lines[0]


def test_contact_widget_on_parts_mode_with_its_own_range(s1002):
    nose = ss.SwitchSurface.from_slices(ss.demo.contact_path("cross_nose.slcs"))
    w = widgets.contact_widget(nose, s1002, S_range=(-0.09, 0.09), y=0.001)
    assert w.controls["S"].step == 1e-4 and w.controls["S"].value == 0.0
    res = w.set(S=0.0)
    assert res["dz"] == ss.first_touch(nose, s1002, 0.0, 0.001).dz


def test_progress_bar_updates_its_widget(complete_switch, s1002):
    bar = widgets.progress_bar("scan", display=False)
    assert bar.bar.description == "scan" and bar.bar.value == 0
    bar(3, 10, "first touch")
    assert (bar.bar.value, bar.bar.max, bar.label.value) == (3, 10, "first touch 3/10")
    assert bar.bar.bar_style == ""
    bar(10, 10, "first touch")
    assert bar.bar.value == 10 and bar.bar.bar_style == "success"
    bar(2, 4, "next job")                      # a shorter job after a longer one
    assert (bar.bar.value, bar.bar.max) == (2, 4)
    # as the progress of a scan: at the end the bar is full
    again = widgets.progress_bar(display=False)
    ss.contact_scan(complete_switch, s1002, np.linspace(1.0, 28.0, 40), 0.0, progress=again)
    assert again.bar.value == again.bar.max == 40 and again.calls == 3
    bundle = again._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle
    # the static snapshot a saved notebook and the site show: the finished bar
    assert '<progress value="40" max="40">' in bundle["text/html"]
    assert bundle["text/plain"] == again.label.value and again.label.value.endswith("40/40")


def test_segmentation_rules_widget_follows_the_noise(demo_switch):
    _, sections = demo_switch
    truth = ss.demo.load_true_breakpoints()
    w = widgets.segmentation_rules_widget(sections, truth)
    assert w.controls["noise_um"].continuous_update is False
    res = w.set(noise_um=20.0, section=2)
    sec = sections[2]
    z = np.asarray(sec.z) + 20e-6 * np.random.default_rng(0).standard_normal(sec.y.size)
    direct = ss.ProfileSection(sec.S, sec.y, z, curve="right", segmentation="pattern")
    np.testing.assert_array_equal(res["pattern"].breakpoints, direct.breakpoints)
    assert f"the pattern rule {res['n_pattern']}" in w.stdout and res["n_pattern"] == 3
