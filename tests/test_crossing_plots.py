"""The figures of notebook 08 (a real crossing): each returns a figure with axes,
and what it draws is what the library computes."""

import warnings

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

import switchsurf as ss  # noqa: E402
from switchsurf.course import plotting  # noqa: E402
from switchsurf.errors import SwitchSurfWarning  # noqa: E402


@pytest.fixture(scope="module")
def uk():
    slices = ss.read_slices(ss.demo.contact_path("uk_interrupt_v1.slcs"), profile_scale=1000.0)
    return ss.PartsSurface(slices)


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def test_plot_slices_draws_every_slice_and_its_features(uk):
    sl = uk.slices
    fig = plotting.plot_slices(sl)
    ax = fig.axes[0]
    lines = ax.get_lines()
    slice_lines = [ln for ln in lines if ln.get_linestyle() == "-"]
    assert len(slice_lines) == sl.n_slices
    np.testing.assert_allclose(slice_lines[7].get_xydata(), 1000 * sl.profiles[7])
    # the feature dots of a slice lie on its points where a feature is a point (s = 0 and the end)
    dots = [ln for ln in lines if ln.get_marker() == "."]
    assert len(dots) == sl.n_slices
    f7 = dots[7].get_xydata()
    assert f7.shape == (np.isfinite(sl.features[7]).sum(), 2)
    np.testing.assert_allclose(f7[[0, -1]], 1000 * sl.profiles[7][[0, -1]], atol=1e-9)
    assert len(fig.axes) == 2                             # the axes and the colour bar of S


def test_plot_parts_present_shows_slices_present(uk):
    sl = uk.slices
    fig = plotting.plot_parts_present(sl)
    image = fig.axes[0].get_images()[0]
    np.testing.assert_array_equal(np.asarray(image.get_array()), sl.present.T)
    # one red line where the set of parts changes: before slice 7, where the nose begins
    assert [ln.get_xdata()[0] for ln in fig.axes[0].get_lines()] == [6.5]


def test_plot_height_map_is_the_surface_height(uk):
    S = np.linspace(uk.slices.S[0], uk.slices.S[-1], 30)
    y = np.linspace(-0.1, 0.04, 25)
    fig = plotting.plot_height_map(uk, S, y)
    mesh = fig.axes[0].collections[0]
    H = np.ma.filled(mesh.get_array(), np.nan).reshape(y.size, S.size)
    np.testing.assert_allclose(H, 1000 * uk.height(S[:, None], y[None, :]).T, rtol=0, atol=1e-12)
    assert np.isnan(H).any() and np.isfinite(H).any()    # the nose's flangeway is absent before slice 7
    assert len(fig.axes) == 2


def test_plot_slice_deviation_bars_are_the_slice_deviations(uk):
    fig = plotting.plot_slice_deviation(uk)
    heights = [bar.get_height() for bar in fig.axes[0].patches]
    np.testing.assert_allclose(heights, [1e6 * uk.slice_deviation(k) for k in range(uk.slices.n_slices)])


def test_plot_cross_sections_and_longitudinal(uk):
    S = np.linspace(uk.slices.S[0], uk.slices.S[-1], 3)
    fig = plotting.plot_cross_sections(uk, S, samples=20)
    lines = fig.axes[0].get_lines()
    assert len(lines) == S.size * uk.n_segments
    np.testing.assert_allclose(lines[-1].get_xydata(), 1000 * uk.local_point(5, np.linspace(0, 1, 20), S[-1]))
    v = int(uk.v_start[4]) + 10
    SS = np.linspace(uk.slices.S[2], uk.slices.S[5], 50)
    fig = plotting.plot_longitudinal([uk], v, SS)
    curve, dots = fig.axes[0].get_lines()
    np.testing.assert_allclose(curve.get_ydata(), 1000 * uk.local_point_v(np.full_like(SS, v), SS)[:, 1])
    np.testing.assert_allclose(dots.get_ydata(), 1000 * uk.resampled[2:6, v, 1])


def test_plot_blend_over_chosen_positions(uk):
    S = np.linspace(uk.slices.S[0] - 0.05, uk.slices.S[-1] + 0.02, 80)
    fig = plotting.plot_blend(uk, [-0.04, 0.03], S=S)
    first, second = fig.axes[0].get_lines()[:2]
    np.testing.assert_allclose(first.get_xdata(), S)
    np.testing.assert_allclose(second.get_ydata(), 1000 * uk.height(S, np.full_like(S, 0.03)))


def test_plots_of_the_stretched_set_draw_both_schemes(uk):
    part = uk.slices.subset(range(7, 20))
    S_moved = part.S.copy()
    S_moved[6:] += 2.0
    stretched = part.moved(S_moved)
    published = ss.PartsSurface(stretched, longitudinal="not-a-knot")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SwitchSurfWarning)
        default = ss.PartsSurface(stretched)
    fig = plotting.plot_longitudinal([published, default], 94, np.linspace(S_moved[4], S_moved[7], 100))
    assert [t.get_text() for t in fig.axes[0].get_legend().get_texts()] == ["not-a-knot", "adaptive", "slices"]
