"""The course's widget notebooks, as a student uses them in a browser.

Each test opens a course notebook in Voilà, moves its sliders by keyboard,
mouse and typing, and checks that the printed numbers follow the sliders and
that the figure is redrawn. The numbers are checked against an independent
computation from the slider readouts (SciPy for the rotations).
"""

import re

import numpy as np
import pytest

from conftest import REPO

ROTATIONS = "notebooks/01-rotations.ipynb"
NODE_INTERPOLATION = "notebooks/05-node-interpolation.ipynb"

_FLOAT = r"[-+]?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?"


def _require(notebook: str) -> None:
    if not (REPO / notebook).is_file():
        pytest.skip(f"{notebook} is not in the repository yet; this test runs once it is")


# --------------------------------------------------------------- rotations

def printed_matrix(nb) -> np.ndarray:
    """The matrix printed under 'A = Rz(ψ)·Ry(θ)·Rx(φ) =' in the φ slider's output."""
    text = nb.text("φ")
    m = re.search(r"A = Rz\(ψ\)·Ry\(θ\)·Rx\(φ\) =\s*(\[\[.*?\]\])", text, re.S)
    assert m, f"no matrix after 'A = Rz(ψ)·Ry(θ)·Rx(φ) =' under the sliders; the output reads:\n{text}"
    values = [float(v) for v in re.findall(_FLOAT, m.group(1))]
    assert len(values) == 9, f"expected 9 entries, read {values}"
    return np.array(values).reshape(3, 3)


def expected_matrix(nb) -> np.ndarray:
    """Rz(ψ)·Ry(θ)·Rx(φ) from the slider readouts (radians), computed by SciPy."""
    from scipy.spatial.transform import Rotation

    phi, theta, psi = (nb.number(k) for k in ("φ", "θ", "ψ"))
    return Rotation.from_euler("ZYX", [psi, theta, phi]).as_matrix()


def check_matrix(nb) -> None:
    # The readouts show the angles to 3 decimals (the slider snaps to steps
    # of 0.01 counted from -π, so the true angle may differ by 5e-4); each
    # entry of A moves by at most |dφ| + |dθ| + |dψ|, plus 5e-5 of printing.
    np.testing.assert_allclose(printed_matrix(nb), expected_matrix(nb), rtol=0, atol=3 * 5e-4 + 5e-5)


def test_rotations_matrix_follows_the_sliders(open_notebook):
    _require(ROTATIONS)
    nb = open_notebook(ROTATIONS)
    for label in ("φ", "θ", "ψ"):
        assert nb.slider(label).count() == 1, f"no slider labelled {label}"
    check_matrix(nb)
    start = printed_matrix(nb)

    before = nb.number("φ")
    nb.move_and_wait("φ", lambda: nb.press("φ", "ArrowRight"), "phi-keyboard-right")
    assert 0 < nb.number("φ") - before <= 0.0105  # one step of 0.01, snapped to the grid
    check_matrix(nb)
    assert not np.allclose(printed_matrix(nb), start, atol=1e-4), "the matrix did not change"

    nb.move_and_wait("φ", lambda: nb.type_value("φ", "-1.2"), "phi-typed--1.2")
    assert nb.number("φ") == pytest.approx(-1.2, abs=0.0051)
    check_matrix(nb)

    nb.move_and_wait("ψ", lambda: nb.drag("ψ", 0.2), "psi-mouse-drag")
    check_matrix(nb)


# ------------------------------------------------------ node interpolation

def printed_point(nb) -> tuple[float, float]:
    """(y, z) in mm from the 'interpolated point:' line under the t slider."""
    text = nb.text("t")
    line = next((ln for ln in text.splitlines() if ln.strip().startswith("interpolated point:")), None)
    assert line, f"no 'interpolated point:' line under the sliders; the output reads:\n{text}"
    numbers = [float(v) for v in re.findall(_FLOAT, line.split(":", 1)[1])]
    assert len(numbers) >= 2, f"expected y and z on {line!r}"
    return numbers[0], numbers[1]


@pytest.fixture(scope="module")
def demo_surface():
    """The surface notebook 05 builds: the demo sections along the right rail."""
    import switchsurf as ss
    from switchsurf import demo

    track, sections = demo.load()
    return ss.SwitchSurface(track.right, sections)


def check_point(nb, surface) -> None:
    """The printed point is the surface's point at the slider readouts (segment I).

    The widget builds it literally (section points at t, a spline through
    them along S); ``surface.local_point`` is the library's own evaluation.
    The t and S sliders sit on their grids, so the readouts are exact.
    """
    t, S = nb.number("t"), nb.number("S")
    expected = 1000 * surface.local_point(0, t, S)
    np.testing.assert_allclose(printed_point(nb), expected, rtol=0, atol=6e-5,
                               err_msg=f"interpolated point at t = {t}, S = {S}")


def test_node_interpolation_point_follows_the_sliders(open_notebook, demo_surface):
    _require(NODE_INTERPOLATION)
    nb = open_notebook(NODE_INTERPOLATION)
    for label in ("t", "S"):
        assert nb.slider(label).count() == 1, f"no slider labelled {label}"
    check_point(nb, demo_surface)
    start = printed_point(nb)

    t0 = nb.number("t")
    nb.move_and_wait("t", lambda: nb.press("t", "ArrowRight"), "t-keyboard-right")
    assert nb.number("t") == pytest.approx(t0 + 0.01)
    check_point(nb, demo_surface)
    after_t = printed_point(nb)
    assert after_t != start, "moving t did not change the interpolated point"

    nb.move_and_wait("S", lambda: nb.drag("S", 0.8), "S-mouse-drag")
    check_point(nb, demo_surface)
    assert printed_point(nb) != after_t, "moving S did not change the interpolated point"

    nb.move_and_wait("t", lambda: nb.type_value("t", "0.8"), "t-typed-0.8")
    assert nb.number("t") == pytest.approx(0.8)
    check_point(nb, demo_surface)
