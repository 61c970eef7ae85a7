"""The course's plain analysis functions (no ipywidgets needed)."""

import numpy as np
import pytest

import switchsurf as ss
from switchsurf.course import analysis


def brute_overshoot(sec, k=200):
    """Overshoot by dense sampling of every node interval (the slow reference)."""
    worst = 0.0
    zn = np.asarray(sec.z)
    for i in range(sec.y.size - 1):
        yy = np.linspace(sec.y[i], sec.y[i + 1], k)[1:-1]
        zz = sec(yy)
        worst = max(worst, zz.max() - max(zn[i], zn[i + 1]), min(zn[i], zn[i + 1]) - zz.min())
    return worst


def test_profile_overshoot_of_a_known_ringing_spline():
    # a step sampled at 0, 1, 2, 3, 4: the not-a-knot cubic rings, pchip does not
    sec = ss.ProfileSection(0.0, [0, 1, 2, 3, 4, 5], [0, 0, 0, 1, 1, 1])
    over, _ = analysis.profile_overshoot(sec, per_interval=400)
    assert over == pytest.approx(brute_overshoot(sec, 2000), rel=1e-3)
    assert over > 0.01
    assert analysis.profile_overshoot(sec.with_spline("pchip"))[0] <= 1e-15


@pytest.fixture(scope="module")
def demo_switch():
    return ss.demo.load()


def test_spline_choice_numbers_against_direct_checks(demo_switch):
    track, sections = demo_switch
    reference = ss.SwitchSurface(track.right, sections)
    ref = analysis.spline_choice_numbers(track.right, sections, reference=reference)
    assert ref["ok"] and ref["normal_change"] == 0 and ref["height_change"] == 0 and ref["curvature_change"] == 0
    assert ref["normal_jump"] < 1e-6                      # cubic in S: C², no jump across a section
    # a profile kind without curvature cannot be segmented: reported, not raised
    bad = analysis.spline_choice_numbers(track.right, sections, profile="linear")
    assert not bad["ok"] and "zero everywhere" in bad["error"]


def test_longitudinal_excursion_against_dense_sampling():
    import warnings

    slices = ss.read_slices(ss.demo.contact_path("uk_interrupt_v1.slcs"), profile_scale=1000.0).subset(range(7, 20))
    S = slices.S.copy()
    S[6:] += 2.0
    stretched = slices.moved(S)
    published = ss.PartsSurface(stretched, longitudinal="not-a-knot")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.SwitchSurfWarning)
        adaptive = ss.PartsSurface(stretched)
    v = 94
    SS = np.linspace(S[5], S[6], 20001)[1:-1]
    for surf in (published, adaptive):
        z = surf.local_point_v(np.full_like(SS, v), SS)[:, 1]
        ends = surf.resampled[5:7, v, 1]
        brute = max(0.0, z.max() - ends.max(), ends.min() - z.min())
        assert analysis.longitudinal_excursion(surf, v, 5) == pytest.approx(brute, rel=1e-4, abs=1e-15)
    assert analysis.longitudinal_excursion(published, v, 5) > 0.08    # tens of millimetres
    assert analysis.longitudinal_excursion(adaptive, v, 5) == 0.0      # PCHIP slopes at a sparse interval


def test_compare_segmentations_holds_both_rules_against_the_truth():
    track, sections = ss.demo.load()
    truth = ss.demo.load_true_breakpoints()
    sec = sections[4]
    res = analysis.compare_segmentations(sec, truth[sec.label], 10e-6, seed=3)
    z = np.asarray(sec.z) + 10e-6 * np.random.default_rng(3).standard_normal(sec.y.size)
    direct = ss.ProfileSection(sec.S, sec.y, z, curve="right", segmentation="pattern")
    np.testing.assert_array_equal(res["pattern"].breakpoints, direct.breakpoints)
    assert res["n_pattern"] == 3 and res["n_sign"] > 3 and np.isnan(res["error_sign"])
    assert res["error"] == pytest.approx(np.abs(direct.breakpoints - truth[sec.label].y).max())
    clean = analysis.compare_segmentations(sec, truth[sec.label])
    assert clean["n_sign"] == 3 and clean["error_sign"] < 0.2e-3 and clean["error"] < 0.1e-3
