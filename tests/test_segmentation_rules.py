"""The two segmentation rules where sections are made: the thesis's z'' sign rule (default) and
the pattern rule for measured profiles, in thesis mode (ProfileSection, read_profiles) and in
parts mode (SliceSet.segmented), held against the demo generator's noise-free breakpoints."""

import numpy as np
import pytest

import switchsurf as ss
from switchsurf.errors import ProfileError, SegmentationError


@pytest.fixture(scope="module")
def demo():
    track, sections = ss.demo.load()
    return track, sections, ss.demo.load_true_breakpoints()


def noisy(sections, noise, seed, **options):
    rng = np.random.default_rng(seed)
    return [ss.ProfileSection(s.S, s.y, np.asarray(s.z) + noise * rng.standard_normal(s.y.size), curve="right",
                              label=s.label, **options) for s in sections]


def test_the_sign_rule_fails_on_measured_noise_and_says_what_to_do(demo):
    track, sections, _ = demo
    with pytest.raises(SegmentationError, match=r"(?s)sections do not split.*segmentation='pattern'"):
        ss.SwitchSurface(track.right, noisy(sections, 10e-6, 7))


@pytest.mark.parametrize("noise", [10e-6, 20e-6])
def test_the_pattern_rule_gives_the_thesis_segments_on_noisy_sections(demo, noise):
    track, sections, truth = demo
    secs = noisy(sections, noise, 11, segmentation="pattern")
    surf = ss.SwitchSurface(track.right, secs)                  # every section: the same three segments
    assert surf.n_segments == 3
    worst = 0.0
    for sec in secs:
        assert sec.n_segments == 3 and sec.segment_signs.tolist() == [-1, 1, -1]
        assert np.all(sec.evidence > 0.3) and sec.pattern_fit is not None
        worst = max(worst, np.abs(sec.breakpoints - truth[sec.label].y).max())
    assert worst < (1.0e-3 if noise == 10e-6 else 1.5e-3)
    # the surface passes through the noisy sections (the spline is still through every node)
    for sec in secs[::3]:
        y = sec.y[5:-5:10]
        np.testing.assert_allclose(surf.height(sec.S, y), sec(y), rtol=0, atol=1e-12)


def test_on_exact_data_the_rules_agree_or_the_pattern_rule_is_nearer_the_truth(demo):
    _, sections, truth = demo
    for sec in sections:
        sign = sec.breakpoints
        pattern = sec.replace(segmentation="pattern").breakpoints
        true = truth[sec.label].y
        assert np.all(np.minimum(np.abs(pattern - sign), np.abs(pattern - true)) <= 0.2e-3), sec.label


def test_a_plain_head_has_no_valley_and_says_so():
    y, z = ss.rail_head("60E1", inclination=1 / 40)
    z = z + 10e-6 * np.random.default_rng(2).standard_normal(z.size)
    sec = ss.ProfileSection(5.0, y, z, curve="right", segmentation="pattern", label="head")
    with pytest.raises(SegmentationError, match=r"section head, S = 5 m: the data do not support the pattern "
                                                r"\(-1, 1, -1\): segment II \(z'' > 0.*turns the tangent by only.*"
                                                r"min_turn = 0.3 rad.*force=True") as err:
        sec.breakpoints
    assert err.value.section == "head"
    forced = sec.replace(force=True)
    assert forced.n_segments == 3 and forced.evidence[1] < 0.3
    one = sec.replace(pattern=(-1,))
    assert one.n_segments == 1 and one.evidence[0] > 2.0


def test_spikes_are_dropped_and_reported(demo):
    _, sections, truth = demo
    sec = sections[4]
    z = np.asarray(sec.z).copy()
    z[[40, 120]] += (0.2e-3, -0.2e-3)
    spiky = ss.ProfileSection(sec.S, sec.y, z, curve="right", segmentation="pattern")
    assert set(spiky.spikes.tolist()) >= {40, 120}
    assert np.abs(spiky.breakpoints - truth[sec.label].y).max() < 0.5e-3


def test_the_rule_is_chosen_where_sections_are_read(tmp_path, demo):
    _, sections, _ = demo
    ss.write_profiles(tmp_path / "noisy.csv", noisy(sections, 10e-6, 3), curve="right")
    secs = ss.read_profiles(tmp_path / "noisy.csv", segmentation="pattern")
    assert all(s.n_segments == 3 and s.segmentation_rule == "pattern" for s in secs)
    assert secs[0].replace(segmentation="sign").segmentation_rule == "sign"


def test_bad_choices_are_refused(demo):
    sec = demo[1][0]
    with pytest.raises(ProfileError, match="unknown segmentation 'curvature'"):
        sec.replace(segmentation="curvature")
    with pytest.raises(ProfileError, match="apply only to segmentation='pattern'"):
        ss.ProfileSection(sec.S, sec.y, sec.z, pattern=(-1, 1, -1))
    with pytest.raises(SegmentationError, match="alternat"):
        sec.replace(segmentation="pattern", pattern=(-1, -1, 1)).breakpoints


def test_parts_mode_finds_features_on_slices_that_have_none(demo):
    """Measured slices without feature columns get the pattern's parts; they land on the truth."""
    track, sections, truth = demo
    rng = np.random.default_rng(5)
    profiles = [np.stack([s.y[::-1], (np.asarray(s.z) + 10e-6 * rng.standard_normal(s.y.size))[::-1]], axis=1)
                for s in sections]                                   # from the track-centre side
    raw = ss.SliceSet.from_arrays([s.S for s in sections], profiles, side="right")
    assert raw.n_parts == 1
    slices = raw.segmented()
    assert slices.n_parts == 3 and slices.present.all()
    surf = ss.PartsSurface(slices, track.right)
    ends = surf.segment_boundaries(np.array([s.S for s in sections]))
    for sec, b in zip(sections, ends):
        assert np.abs(np.sort(b) - truth[sec.label].y).max() < 1e-3
    with pytest.raises(SegmentationError, match=r"section 0, S = 3 m"):
        raw.segmented(pattern=(-1, 1, -1, 1, -1))
