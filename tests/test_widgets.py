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
