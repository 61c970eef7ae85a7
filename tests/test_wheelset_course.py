"""The course's wheelset functions (notebook 10): views, widget, figures and the blade transfer."""

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
pytest.importorskip("ipywidgets")

import matplotlib.pyplot as plt  # noqa: E402

import switchsurf as ss  # noqa: E402
from switchsurf.course import analysis, plotting, views, widgets  # noqa: E402


@pytest.fixture(scope="module")
def rails():
    return ss.demo.rails()


@pytest.fixture(scope="module")
def wheelset():
    return ss.demo.wheelset()


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def test_wheel_outline_passes_through_the_contacts(rails, wheelset):
    # the rolled wheel drawn at its pose meets each rail at the contact the solve found:
    # the profile point of the contact lies on the contact's rail point (yaw 0, contacts under the axle)
    for S, y in ((1.0, 0.003), (16.0, 0.002), (20.0, -0.004)):
        g = ss.wheelset_contact(rails, wheelset, S, y)
        assert abs(g.roll) > 1e-5
        for side in ("left", "right"):
            touch, wheel = getattr(g, side), getattr(wheelset, side)
            for c in touch.contacts[:1]:
                py, pz = plotting.wheel_outline(wheel, touch, [c.s_wheel])
                tol = 1e-9 + abs(c.x_wheel) * 0.1        # a contact ahead of the axle sits a little higher
                assert abs(py[0] - c.y) < 1e-9 and abs(pz[0] - c.z) < tol, (S, y, side)


def test_on_blade_splits_the_valley_of_the_true_sections(rails):
    # at each demo section the valley lies between the noise-free breakpoints k = 1 and 2 (the
    # generator's closed-form geometry, y increasing: k = 0 the stock rail's field side, 3 the blade's
    # gauge side); the thesis rule finds them within 1 mm where the probe rests on the planed face
    truth = ss.demo.load_true_breakpoints()
    for bp in truth.values():
        mid = 0.5 * (bp.y[1] + bp.y[2])
        y = np.array([0.5 * (bp.y[0] + bp.y[1]), mid - 1.5e-3, mid + 1.5e-3, 0.5 * (bp.y[2] + bp.y[3])])
        assert analysis.on_blade(rails.right, bp.S, y).tolist() == [False, False, True, True], bp.S
    # before the toe only the stock rail, beyond the sections only the blade
    assert not analysis.on_blade(rails.right, 1.0, np.linspace(-0.04, 0.03, 8)).any()
    assert analysis.on_blade(rails.right, 28.0, np.linspace(-0.03, 0.03, 7)).all()


def test_blade_transfer_agrees_with_a_bisection(rails, wheelset):
    # the slow literal way: bisect on which rail wheelset_contact's first contact lies
    def blade(S):
        c = ss.wheelset_contact(rails, wheelset, S, 0.0).right.contacts[0]
        return bool(analysis.on_blade(rails.right, c.x, c.y))

    a, b = 15.0, 16.0
    assert not blade(a) and blade(b)
    while b - a > 2e-3:
        m = 0.5 * (a + b)
        a, b = (m, b) if not blade(m) else (a, m)
    S = analysis.blade_transfer(rails, wheelset, (15.0, 16.0), 0.0, tol=1e-2)
    assert abs(S - 0.5 * (a + b)) < 1e-2
    with pytest.raises(ValueError, match="not on the stock rail"):
        analysis.blade_transfer(rails, wheelset, (16.0, 17.0), 0.0)


def test_blade_transfers_of_a_table(rails, wheelset):
    table = ss.contact_geometry(rails, wheelset, np.arange(12.0, 19.0), [0.0, 0.003])
    on, S = analysis.blade_transfers(rails, wheelset, table)
    assert on.shape == (7, 2) and not on[0].any() and on[-1].all()
    # further left the right wheel is further from the blade: it takes it later
    assert 15.0 < S[0] < 16.0 and S[0] < S[1] < 17.0
    d = analysis.wheelset_along_switch(rails, wheelset, np.arange(12.0, 19.0))
    assert d["transfer"] == S[0]
    np.testing.assert_array_equal(d["delta_r"], table.delta_r[:, 0])


def test_show_wheelset_prints_and_returns_the_solved_pose(rails, wheelset, capsys):
    res = views.show_wheelset(rails, wheelset, 1.0, 0.003)
    g = ss.wheelset_contact(rails, wheelset, 1.0, 0.003)
    assert (res["dz"], res["roll"], res["delta_r"]) == (g.dz, g.roll, g.delta_r)
    out = capsys.readouterr().out
    assert f"Δr = r_left − r_right = {1000 * g.delta_r:+.4f} mm" in out
    assert "left  contact 1" in out and "right contact 1" in out
    assert len(res["figure"].axes) == 4


def test_wheelset_widget_follows_the_sliders(rails, wheelset):
    w = widgets.wheelset_widget(rails, wheelset, S=16.0)
    S_control, y_control = w.controls["S"], w.controls["y"]
    assert S_control.continuous_update is False
    assert (S_control.min, S_control.max) == rails.S_range and (y_control.min, y_control.max) == (-0.006, 0.006)
    res = w.set(S=20.0, y=-0.004)
    assert res["delta_r"] == ss.wheelset_contact(rails, wheelset, 20.0, -0.004).delta_r


def test_figures_of_a_table(rails, wheelset):
    table = ss.contact_geometry(rails, wheelset, [2.0, 16.0, 20.0], [-0.003, 0.0, 0.003])
    on, S = analysis.blade_transfers(rails, wheelset, table)
    fig = plotting.plot_delta_r_along(table, transfers=S)
    assert len(fig.axes[0].lines) >= 3
    fig = plotting.plot_blade_map(table, on, S)
    assert fig.axes[0].get_xlabel().startswith("S")


def test_demo_blade_transfer_of_another_spline_choice(wheelset):
    track, sections = ss.demo.load()
    cubic = analysis.demo_blade_transfer(ss.SwitchSurface(track.right, sections), wheelset)
    linear = analysis.demo_blade_transfer(ss.SwitchSurface(track.right, sections, longitudinal="linear"), wheelset)
    assert 15.5 < cubic < 15.8 and linear > cubic + 0.2
