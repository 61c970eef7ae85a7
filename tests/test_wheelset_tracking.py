"""The wheelset's roll steps that follow each wheel's minima (switchsurf.contact.tracking) against full searches.

- The followed solve against the solve that searches both wheels in full at
  every roll step (``MAX_ROUNDS = 0``, the wheelset solve as it was before
  the steps were followed; the full search is held to the brute force and
  closed forms in test_contact*.py and test_wheelset.py): the same dz, roll
  and contacts on the demo turnout (switch panel, blend zones, flange
  contact), on CONTACT's Manchester benchmark with yaw, and on measured worn
  wheels.
- The check: where the followed steps miss the deepest valley (the seeds
  made to hold only the shallowest of the coarse valleys), the full search
  at the settled roll finds it, the roll is solved again, and the answer is
  still the full-search solve's.
- Newton's method in (s, φ) (locus.newton_minimum) lands on first_touch's
  minimum from starts a few mm away, and gives up at a ridge.
- find_edge: the end of a run of rail, where a cone wheel's circles leave a
  rail head of known width, against the closed form (a root of the wheel
  profile's own y(s)) to 1e-10 m.
"""

import warnings

import numpy as np
import pytest
from scipy import optimize

import switchsurf as ss
from switchsurf.contact import WheelProfile, locus
from switchsurf.contact import wheelset as W
from switchsurf.contact.placement import Placement, check_query

from contact_data import SHARED
from test_wheelset import circle_head, mbench, parts_rail


def both(rails, ws, S, y, yaw, monkeypatch):
    """(followed, searched at every step) solutions at the same positions."""
    S, y, yaw = (np.asarray(v, dtype=float) for v in np.broadcast_arrays(S, y, yaw))
    S, y, yaw = S.ravel(), y.ravel(), yaw.ravel()
    followed = W.solve_wheelsets(rails, ws, S, y, yaw)
    with monkeypatch.context() as m:
        m.setattr(W, "MAX_ROUNDS", 0)
        searched = W.solve_wheelsets(rails, ws, S, y, yaw)
    assert np.all(searched.searches == 2 * searched.iterations + 2)      # every step searched in full
    return followed, searched


def assert_same_solution(a, b, dz=1e-10, roll=1e-9):
    assert np.max(np.abs(a.dz - b.dz)) <= dz
    assert np.max(np.abs(a.roll - b.roll)) <= roll
    for side in ("left", "right"):
        for ta, tb in zip(getattr(a, side), getattr(b, side)):
            assert ta.n_contacts == tb.n_contacts
            # the first contact's place: to 1 µm along a conformal tread, where the gap is flat to 1e-12 m
            assert abs(ta.contacts[0].y - tb.contacts[0].y) < 1e-6


def test_followed_steps_give_the_full_search_solution_on_the_demo_turnout(monkeypatch):
    rails, ws = ss.demo.rails(), ss.demo.wheelset()
    lo, hi = rails.S_range
    S = np.array([lo + 0.5, 2.0, 6.0, 12.5, 18.0, 24.0, 27.5, hi - 0.5])      # blends, switch panel, sweep
    y = np.array([-0.0062, -0.003, 0.0, 0.0025, 0.0062])                        # flange contacts on both sides
    followed, searched = both(rails, ws, S[:, None], y[None, :], 0.0, monkeypatch)
    assert_same_solution(followed, searched)
    # the followed steps search each wheel in full about twice (its coarse valleys, then the check) instead
    # of at every roll step
    assert followed.searches.mean() < 0.6 * searched.searches.mean()


def test_followed_steps_give_the_full_search_solution_with_yaw(monkeypatch):
    rails, ws = mbench()
    y = np.array([-0.0068, -0.004, 0.0, 0.003, 0.0065])
    for yaw in (0.004, -0.012):
        followed, searched = both(rails, ws, 1.5, y, yaw, monkeypatch)
        assert_same_solution(followed, searched)


def test_followed_steps_give_the_full_search_solution_on_measured_worn_wheels(monkeypatch):
    d = SHARED / "measured"
    if not (d / "worn_high_mileage.prw").is_file():
        pytest.skip("measured profiles absent")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.SwitchSurfWarning)
        wl = ss.read_wheel(d / "worn_high_mileage.prw", side="left")
        wr = ss.read_wheel(d / "worn_high_mileage.prw", side="right")
    ws = ss.Wheelset(wl, wr, spacing=1.5)
    rails, _ = mbench()
    followed, searched = both(rails, ws, 1.5, np.linspace(-0.006, 0.006, 7), 0.002, monkeypatch)
    assert_same_solution(followed, searched)


def test_a_valley_the_steps_do_not_follow_is_found_by_the_check(monkeypatch):
    """The coarse valleys cut to the shallowest one: the followed roll settles on the wrong contact, the check's
    full search finds the deeper one, its contacts are followed, and the answer is the full-search solve's."""
    rails, ws = ss.demo.rails(), ss.demo.wheelset()
    S, y = np.full(4, 12.5), np.array([-0.0062, -0.004, 0.004, 0.0062])
    whole = W.valleys

    def shallowest(surface, wheel, query, margin=0.0005):
        P, s, x = whole(surface, wheel, query, margin=0.002)
        keep = []
        for i in np.unique(P):
            k = np.flatnonzero(P == i)
            keep.append(k[-1] if k.size > 1 else k[0])      # the valley farthest along the profile
        keep = np.array(keep)
        return P[keep], s[keep], x[keep]

    reference = W.solve_wheelsets(rails, ws, S, y, np.zeros(4))
    monkeypatch.setattr(W, "valleys", shallowest)
    cut = W.solve_wheelsets(rails, ws, S, y, np.zeros(4))
    assert_same_solution(cut, reference)
    assert np.any(cut.searches > reference.searches)          # a check failed and the roll was solved again


def test_table_is_the_same_whatever_the_chunks_with_followed_steps():
    rails, ws = ss.demo.rails(), ss.demo.wheelset()
    S, y = [2.0, 14.0, 27.0], np.linspace(-0.006, 0.006, 5)
    whole = ss.contact_geometry(rails, ws, S, y)
    parts = ss.contact_geometry(rails, ws, S, y, chunk=4)
    for name in ("dz", "roll", "delta_r"):
        assert np.array_equal(getattr(whole, name), getattr(parts, name))
    assert np.array_equal(whole.right.y, parts.right.y)


# ===================================================================== the kernels


def right_wheel_on(rail, S=1.5, y=0.0):
    """A Placement of CONTACT's S1002 right wheel on a right rail, and its first touch."""
    wheel = ss.read_wheel(ss.demo.contact_path("MBench_S1002_v3.prw"), side="right")
    pl = Placement(rail, wheel, check_query(rail, wheel, S, y, near=0.0))
    return pl, ss.first_touch(rail, wheel, S, y, near=0.0)


@pytest.mark.parametrize("shift", [-0.004, -0.0015, 0.0015, 0.004])
def test_newton_minimum_lands_on_first_touchs_minimum(shift):
    rail, _ = mbench()
    pl, touch = right_wheel_on(rail.right)
    c = touch.contacts[0]
    p = np.zeros(1, dtype=int)
    s0 = np.array([c.s_wheel + shift])
    phi0 = pl.phi_at_x(p, pl.points(p, s0), np.array([c.x_wheel]))
    r = locus.newton_minimum(pl, p, s0, phi0)
    assert r.valid[0]
    assert abs(-r.G[0] - touch.dz) < 1e-12                 # the minimum: the lift first_touch gives
    assert abs(r.s[0] - c.s_wheel) < 2e-6                  # along a conformal tread, flat to 1e-12 m


def test_newton_minimum_gives_up_at_a_ridge():
    """A rail of two circular heads side by side (their V-shaped meeting at y = 0): under a cylindrical wheel
    the gap g has its valleys over the heads' tops and a ridge over their meeting, where G is not convex."""
    y = np.arange(-0.035, 0.035 + 1e-9, 2.5e-4)
    z = np.maximum(np.sqrt(0.3 ** 2 - (y + 0.015) ** 2), np.sqrt(0.3 ** 2 - (y - 0.015) ** 2)) - 0.3
    rail = parts_rail(y, z, "right")
    wheel = WheelProfile(np.linspace(-0.06, 0.06, 241), np.zeros(241), nominal_radius=0.46, side="right")
    pl = Placement(rail, wheel, check_query(rail, wheel, 1.5, 0.0, near=0.0))
    p = np.zeros(1, dtype=int)
    s_ridge = np.array([0.06])                             # the profile point over y = 0
    r = locus.newton_minimum(pl, p, s_ridge + 1e-7, pl.phi_at_x(p, pl.points(p, s_ridge), 0.0))
    assert not r.valid[0] or abs(r.s[0] - 0.06) > 0.01       # never a minimum at the ridge


@pytest.mark.parametrize("half_width", [0.021, 0.0337])
def test_find_edge_against_the_closed_form(half_width):
    """Unrotated at y = 0 the circle of profile point s lies at y_w(s): it meets the rail while y_w(s) is within
    the rail's width, so the run of rail ends where y_w(s) = the rail's last y, a root of the wheel's own y(s)."""
    y, z = circle_head(0.3, half_width=half_width)
    rail = parts_rail(y, z, "right")
    t = np.linspace(-0.06, 0.06, 241)
    wheel = WheelProfile(t, -0.025 * t, nominal_radius=0.46, side="right")
    pl = Placement(rail, wheel, check_query(rail, wheel, 1.5, 0.0, near=0.0))
    p = np.zeros(1, dtype=int)

    def y_w(s):
        return float(wheel.point(np.array([s]))[0][0])

    s_edge = optimize.brentq(lambda s: y_w(s) - y.max(), 0.0, wheel.length, xtol=1e-15)
    inward = -1.0 if y_w(s_edge - 1e-3) < y.max() else 1.0       # the side of s_edge with rail under the circle
    s_in, s_out = np.array([s_edge + inward * 0.004]), np.array([s_edge - inward * 0.003])
    s_found, _ = locus.find_edge(pl, p, s_in, s_out, pl.phi_at_x(p, pl.points(p, s_in), 0.0))
    assert abs(s_found[0] - s_edge) < 1e-10
    assert (s_edge - s_found[0]) * inward <= 1e-12              # found on the rail's side of its end
