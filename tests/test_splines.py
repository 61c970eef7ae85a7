"""The named spline schemes against scipy's own objects."""

import numpy as np
import pytest
from scipy import interpolate

import switchsurf as ss
from switchsurf.splines import MIN_NODES, SPLINE_KINDS, is_linear, make_spline

x = np.linspace(0.0, 2.0, 12) ** 1.3
Y = np.column_stack([np.sin(3 * x), np.cos(x) + x**2])


@pytest.mark.parametrize("kind", SPLINE_KINDS)
def test_every_kind_returns_a_ppoly_with_vector_values(kind):
    p = make_spline(x, Y, kind, lam=1e-3 if kind == "smoothing" else None)
    assert isinstance(p, interpolate.PPoly)
    assert p(0.5).shape == (2,) and p(np.zeros((3, 4))).shape == (3, 4, 2)
    if kind != "smoothing":
        np.testing.assert_allclose(p(x), Y, atol=1e-13)


def test_linear_and_smoothing_match_scipy_bsplines():
    xs = np.linspace(x[0], x[-1], 97)
    lin = interpolate.make_interp_spline(x, Y, k=1)
    np.testing.assert_allclose(make_spline(x, Y, "linear")(xs), lin(xs), atol=1e-14)
    sm = interpolate.make_smoothing_spline(x, Y[:, 0], lam=1e-2)
    np.testing.assert_allclose(make_spline(x, Y[:, 0], "smoothing", lam=1e-2)(xs), sm(xs), atol=1e-12)
    np.testing.assert_allclose(make_spline(x, Y[:, 0], "smoothing", lam=1e-2)(xs, 2), sm(xs, 2), atol=1e-9)


def test_clamped_end_slopes():
    p = make_spline(x, Y, "cubic-clamped", end_slopes=([1.0, 2.0], [3.0, 4.0]))
    np.testing.assert_allclose(p(x[0], 1), [1, 2], atol=1e-12)
    np.testing.assert_allclose(p(x[-1], 1), [3, 4], atol=1e-12)
    np.testing.assert_allclose(make_spline(x, Y, "cubic-clamped")(x[[0, -1]], 1), 0, atol=1e-12)


@pytest.mark.parametrize("kind", [k for k in SPLINE_KINDS if is_linear(k, lam=1.0)])
def test_linear_kinds_are_linear_in_the_data(kind):
    rng = np.random.default_rng(3)
    a, b = rng.normal(size=(2, x.size))
    xs = np.linspace(x[0], x[-1], 41)
    f = lambda v: make_spline(x, v, kind, lam=1e-2 if kind == "smoothing" else None)(xs)  # noqa: E731
    np.testing.assert_allclose(f(2 * a - 3 * b), 2 * f(a) - 3 * f(b), atol=1e-11)


def test_gcv_choice_does_not_depend_on_units():
    rng = np.random.default_rng(5)
    y = np.linspace(-0.03, 0.03, 121)                       # metres, 0.5 mm spacing
    z = -y**2 / 0.6 + rng.normal(scale=2e-6, size=y.size)
    in_m = make_spline(y, z, "smoothing")
    in_mm = make_spline(1000 * y, 1000 * z, "smoothing")
    ys = np.linspace(y[0], y[-1], 50)
    np.testing.assert_allclose(1000 * in_m(ys), in_mm(1000 * ys), atol=1e-4)
    # and it smooths: closer to the noise-free curve than the data are
    assert np.abs(in_m(y) - (-y**2 / 0.6)).std() < np.abs(z - (-y**2 / 0.6)).std()


def test_bad_input():
    with pytest.raises(ss.SwitchSurfError, match="unknown spline kind 'spline'"):
        make_spline(x, Y, "spline")
    with pytest.raises(ss.SwitchSurfError, match=f"at least {MIN_NODES['cubic']} nodes"):
        make_spline(x[:3], Y[:3], "cubic")
    with pytest.raises(ss.SwitchSurfError, match="strictly increasing"):
        make_spline(x[::-1], Y, "cubic")
    with pytest.raises(ss.SwitchSurfError, match="NaN"):
        make_spline(x, Y * np.nan, "pchip")
    with pytest.raises(ss.SwitchSurfError, match="out of range"):
        make_spline(x, Y, "smoothing", lam=-1.0)
    with pytest.raises(ss.SwitchSurfError, match="one ordinate per abscissa"):
        make_spline(x, Y[:-1], "cubic")
