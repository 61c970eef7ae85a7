"""The demo turnout as a wheelset meets it: ss.demo.rails() and ss.demo.wheelset()."""

import numpy as np
import pytest

import switchsurf as ss
from switchsurf import demo


@pytest.fixture(scope="module")
def rails():
    return demo.rails()


@pytest.fixture(scope="module")
def wheelset():
    return demo.wheelset()


def test_the_rails_lie_on_the_demo_tracks_curves(rails):
    track = demo.load_track()
    assert rails.track is not None
    # the profile origins 1.496068 m apart: the rail curves of the demo track (test_demo_track)
    gap = np.hypot(track.left.X[0] - track.right.X[0], track.left.Y[0] - track.right.Y[0])
    assert rails.spacing == pytest.approx(gap, abs=1e-12)
    assert rails.spacing == pytest.approx(1.496068, abs=1e-9)


def test_right_is_the_complete_switch_and_left_the_mirrored_stock_rail(rails):
    track, sections = demo.load()
    incoming, outgoing = demo.load_end_profiles()
    switch = ss.SwitchSurface(track.right, sections, incoming=incoming, outgoing=outgoing)
    S = np.array([0.5, 2.0, 3.1, 9.0, 16.0, 25.0, 29.0])
    y = np.linspace(-0.03, 0.02, 11)
    np.testing.assert_array_equal(rails.right.height(S[:, None], y[None, :]), switch.height(S[:, None], y[None, :]))
    # the left rail: the incoming profile's z at −y, all along its curve
    u = np.linspace(-0.025, 0.035, 13)
    for S_left in (0.0, 7.3, 18.0, track.left.S_range[1]):
        np.testing.assert_allclose(rails.left.height(S_left, u), incoming(-u), rtol=0, atol=1e-15)


def test_the_rails_are_one_gauge_apart(rails):
    # RailPair.by_gauge measures the gauge again, on the surfaces at the start; the demo track
    # was made with the gauge rule on the profile's spline (test_demo_track holds it to the 60E1
    # arcs, to 0.7 µm per rail): by_gauge brackets the face's crossing between samples and solves
    # it on the surface's height, so the two agree to far below a micrometre (samples alone,
    # 0.18 mm apart in y on a face steeper than 12:1, left it 28 µm off per rail)
    again = ss.RailPair.by_gauge(rails.left, rails.right)
    assert again.spacing == pytest.approx(rails.spacing, abs=1e-6)
    assert again.offset == pytest.approx(0.0, abs=1e-12)


def test_the_s1002_wheelset(wheelset):
    # CONTACT's S1002 wheelset: flange backs 1360 mm apart, each 70 mm from its profile origin
    assert wheelset.spacing == pytest.approx(1.5, abs=1e-15)
    assert wheelset.left.side == "left" and wheelset.right.side == "right"
    assert wheelset.right.nominal_radius == wheelset.left.nominal_radius == 0.46
    # the flange back is the profile's gauge-side end, within 0.5 mm of 70 mm
    assert wheelset.right.y_range[1] == pytest.approx(0.070, abs=5e-4)
    assert wheelset.left.y_range[0] == pytest.approx(-0.070, abs=5e-4)


def test_centred_on_the_approach_it_stands_level(rails, wheelset):
    # mirror-image rails and wheels: no roll, no rolling radius difference, the same contact on both
    for S in (0.5, 2.0):
        g = ss.wheelset_contact(rails, wheelset, S, 0.0)
        assert g.roll == pytest.approx(0.0, abs=1e-12)
        assert g.delta_r == pytest.approx(0.0, abs=1e-12)
        assert g.left.contacts[0].y == pytest.approx(-g.right.contacts[0].y, abs=1e-9)


def test_on_the_approach_delta_r_is_odd_in_y(rails, wheelset):
    for y in (0.002, 0.005):
        a = ss.wheelset_contact(rails, wheelset, 1.0, y)
        b = ss.wheelset_contact(rails, wheelset, 1.0, -y)
        assert a.delta_r > 0 and a.roll > 0          # shifted left: the left wheel rolls on a larger radius
        # Δr to 1e-8 m, as in test_wheelset's symmetric track: each search stops where the gap is within
        # 1e-12 m of its minimum, which places a contact on a conformal tread nm apart in mirrored searches
        assert b.delta_r == pytest.approx(-a.delta_r, abs=1e-8)
        assert b.roll == pytest.approx(-a.roll, abs=1e-12)
        assert b.dz == pytest.approx(a.dz, abs=1e-12)


def test_through_the_switch_the_right_wheel_goes_over_to_the_blade(rails, wheelset):
    # before the toe the right wheel runs on the stock rail, its contact on the field side of the
    # blade's place (y < 0 in the right rail's frame); at 20 m the risen blade carries it (y > 0)
    before = ss.wheelset_contact(rails, wheelset, 2.0, 0.0)
    after = ss.wheelset_contact(rails, wheelset, 20.0, 0.0)
    assert before.right.contacts[0].y < -0.004
    assert after.right.contacts[0].y > 0.010
