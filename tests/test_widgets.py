"""Widgets: set a control, read the result; broken callbacks fail loudly."""

import json
import re
import subprocess
import sys

import numpy as np
import pytest

pytest.importorskip("ipywidgets")

import switchsurf as ss  # noqa: E402
from switchsurf import widgets  # noqa: E402
from switchsurf.demo import load_track  # noqa: E402


def test_rotation_widget_result_follows_sliders():
    w = widgets.rotation_widget()
    assert all(c.continuous_update is False for c in w.controls.values())
    res = w.set(phi=0.5, theta=-0.1, psi=1.2)
    np.testing.assert_allclose(res["A"], ss.rotation_matrix(0.5, -0.1, 1.2), atol=0)
    np.testing.assert_allclose(res["r1"], [0.5, 0.2, 0.1] + ss.rotation_matrix(0.5, -0.1, 1.2) @ [0.6, 0.4, 0.3])


def test_rotation_callback_prints_the_matrix(capsys):
    widgets.show_rotation(0.0, 0.0, 0.0)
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


def _brute_overshoot(sec, k=200):
    """Overshoot by dense sampling of every node interval (the slow reference)."""
    worst = 0.0
    zn = np.asarray(sec.z)
    for i in range(sec.y.size - 1):
        yy = np.linspace(sec.y[i], sec.y[i + 1], k)[1:-1]
        zz = sec.z(yy)
        worst = max(worst, zz.max() - max(zn[i], zn[i + 1]), min(zn[i], zn[i + 1]) - zz.min())
    return worst


def test_profile_widget_follows_section_and_kind(demo_switch):
    _, sections = demo_switch
    w = widgets.profile_widget(sections)
    assert all(c.continuous_update is False for c in w.controls.values() if hasattr(c, "continuous_update"))
    res = w.set(section=4, kind="pchip")
    sec = sections[4]
    assert res["S"] == sec.S and res["n_nodes"] == sec.y.size and res["kind"] == "pchip"
    pchip = sec.with_spline("pchip")
    # the drawn curve is the pchip spline; scipy's PchipInterpolator is the independent truth
    from scipy.interpolate import PchipInterpolator

    np.testing.assert_allclose(res["z"], PchipInterpolator(sec.y, np.asarray(sec.z))(res["y"]), atol=1e-15)
    assert res["overshoot"] <= 1e-15                 # PCHIP never overshoots
    assert res["node_residual"] <= 1e-15
    dense = np.linspace(sec.y[0], sec.y[-1], 1500)
    assert res["max_from_cubic"] == pytest.approx(np.abs(pchip.z(dense) - sec.z(dense)).max())
    res = w.set(kind="cubic")
    assert res["max_from_cubic"] == 0.0
    # the interval sampling agrees with a dense brute-force search
    assert res["overshoot"] == pytest.approx(_brute_overshoot(sec), rel=0.05)
    assert res["overshoot"] > 0


def test_profile_overshoot_of_a_known_ringing_spline():
    # a step sampled at 0, 1, 2, 3, 4: the not-a-knot cubic rings, pchip does not
    sec = ss.ProfileSection(0.0, [0, 1, 2, 3, 4, 5], [0, 0, 0, 1, 1, 1])
    over, at = widgets.profile_overshoot(sec, per_interval=400)
    assert over == pytest.approx(_brute_overshoot(sec, 2000), rel=1e-3)
    assert over > 0.01
    assert widgets.profile_overshoot(sec.with_spline("pchip"))[0] <= 1e-15


def test_segments_widget_noise_and_suppression(demo_switch):
    _, sections = demo_switch
    w = widgets.segments_widget(sections)
    assert all(c.continuous_update is False for c in w.controls.values() if hasattr(c, "continuous_update"))
    res = w.set(section=3)
    np.testing.assert_allclose(res["breakpoints"], sections[3].breakpoints, atol=0)
    assert res["n_segments"] == 3 and list(res["signs"]) == [-1, 1, -1]
    # the literal rule counts every sign change: one more segment than changes
    res = w.set(min_width_mm=0.0, curvature_threshold=0.0)
    assert res["n_segments"] == res["raw_sign_changes"].size + 1
    # noise: the same seeded noise as numpy's default_rng(0), and the raw changes are those of that profile
    res = w.set(noise_um=5.0, min_width_mm=1.0, curvature_threshold=0.5)
    z = np.asarray(sections[3].z) + 5e-6 * np.random.default_rng(0).standard_normal(sections[3].y.size)
    ref = ss.ProfileSection(sections[3].S, sections[3].y, z, curve="right")
    np.testing.assert_allclose(res["raw_sign_changes"], ss.sign_changes(ref.pp, ref.y[0], ref.y[-1]), atol=0)
    assert res["raw_sign_changes"].size > 50 and res["n_segments"] > 3
    # every kept breakpoint is one of the raw sign changes
    for b in res["breakpoints"][1:-1]:
        assert np.min(np.abs(res["raw_sign_changes"] - b)) < 1e-12
    # suppression restores the three segments, close to the clean breakpoints
    res = w.set(min_width_mm=4.0)
    assert res["n_segments"] == 3
    np.testing.assert_allclose(res["breakpoints"], sections[3].breakpoints, atol=0.2e-3)
    res = w.set(min_width_mm=0.0, curvature_threshold=0.0, spline="smoothing")
    assert res["n_segments"] == 3
