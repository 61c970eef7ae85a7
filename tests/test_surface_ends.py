"""Swept ends (C¹ blend), joins and creases, height z(S, y), and bad input of SwitchSurface."""

import numpy as np
import pytest

from switchsurf.errors import DomainError, SegmentationError, SurfaceError, SwitchSurfError
from switchsurf.profile import ProfileSection
from switchsurf.surfaces import SwitchSurface
from test_surface_cases import BREAKS, arc_curve, crown, demo, straight_curve, varying_sections

UNEVEN_S = (3.0, 5.5, 7.0, 10.0, 14.5, 16.0, 20.0, 26.0)


@pytest.fixture(scope="module")
def surf():
    return SwitchSurface(arc_curve()[0], varying_sections(UNEVEN_S))


# ------------------------------------------------------------------ ends
@pytest.mark.parametrize("longitudinal", ["cubic", "pchip", "akima"])
def test_sweep_is_c1_in_S_at_both_junctions(longitudinal):
    s = SwitchSurface(arc_curve()[0], varying_sections(UNEVEN_S), longitudinal=longitudinal,
                      blend_length=(2.0, 3.0))
    t = np.linspace(0, 1, 5)
    (l0, l1) = s.blend_length
    eps = 1e-7
    for j in range(3):
        for S_e in (s.S_sections[0], s.S_sections[-1], s.S_sections[0] - l0, s.S_sections[-1] + l1):
            below = s.local_point(j, t, S_e - eps)
            above = s.local_point(j, t, S_e + eps)
            d_below = s.local_point(j, t, S_e - eps, nu_S=1)
            d_above = s.local_point(j, t, S_e + eps, nu_S=1)
            assert np.abs(above - below).max() < 1e-9
            assert np.abs(d_above - d_below).max() < 1e-6            # continuous slope
            # and the analytic slopes are the one-sided finite differences
            h = 1e-6
            fd_above = (s.local_point(j, t, S_e + 2 * h) - s.local_point(j, t, S_e)) / (2 * h)
            fd_below = (s.local_point(j, t, S_e) - s.local_point(j, t, S_e - 2 * h)) / (2 * h)
            assert np.abs(fd_above - fd_below).max() < 1e-5
            r_t_a, r_S_a = s.tangents(j, t, S_e + eps)
            r_t_b, r_S_b = s.tangents(j, t, S_e - eps)
            assert np.abs(r_S_a - r_S_b).max() < 1e-6


def test_sweep_derivatives_match_finite_differences_in_blend_zone():
    s = SwitchSurface(arc_curve()[0], varying_sections(UNEVEN_S))
    rng = np.random.default_rng(0)
    Q = 30
    seg, t = rng.integers(0, 3, Q), rng.uniform(0.05, 0.95, Q)
    S = np.concatenate([rng.uniform(3.0 - 2.4, 3.0 - 0.1, Q // 2), rng.uniform(26.1, 29.5, Q - Q // 2)])
    e = s.evaluate(seg, t, S, second=True)
    h = 1e-6
    P = lambda dt, dS: s.point(seg, t + dt, S + dS) - e["point"]  # noqa: E731
    assert np.abs((P(h, 0) - P(-h, 0)) / (2 * h) - e["r_t"]).max() < 1e-8
    assert np.abs((P(0, h) - P(0, -h)) / (2 * h) - e["r_S"]).max() < 1e-8
    h2 = 2e-6
    rt_p, rS_p = s.tangents(seg, t, S + h2)
    rt_m, rS_m = s.tangents(seg, t, S - h2)
    assert np.abs((rS_p - rS_m) / (2 * h2) - e["r_SS"]).max() < 1e-7
    assert np.abs((rt_p - rt_m) / (2 * h2) - e["r_tS"]).max() < 1e-7
    rt_p, _ = s.tangents(seg, t + h2, S)
    rt_m, _ = s.tangents(seg, t - h2, S)
    assert np.abs((rt_p - rt_m) / (2 * h2) - e["r_tt"]).max() < 1e-7


def test_beyond_the_blend_the_end_profiles_are_swept():
    surf = SwitchSurface(arc_curve()[0], varying_sections(UNEVEN_S), blend_length=2.0)
    t = np.linspace(0, 1, 6)
    first, last = surf.sections[0], surf.sections[-1]
    for j in range(3):
        for sec, S in ((first, 0.2), (first, first.S - surf.blend_length[0] - 1e-3),
                       (last, 29.9), (last, last.S + surf.blend_length[1] + 1e-3)):
            y0, y1 = sec.segment_ends(j)
            y = (1 - t) * y0 + t * y1
            assert np.abs(surf.local_point(j, t, S) - np.stack([y, sec(y)], -1)).max() < 1e-15
            assert np.abs(surf.point(j, t, S) - surf.curve.to_global(S, y, sec(y))).max() < 1e-12
            assert np.abs(surf.local_point(j, t, S, nu_S=1)).max() == 0.0


def test_clamped_longitudinal_meets_sweep_without_a_bump():
    s = SwitchSurface(arc_curve()[0], varying_sections(UNEVEN_S), longitudinal="cubic-clamped")
    t = np.linspace(0, 1, 5)
    for j in range(3):
        assert np.abs(s.local_point(j, t, s.S_sections[0], nu_S=1)).max() < 1e-15
        inside = s.local_point(j, t, s.S_sections[0])
        assert np.abs(s.local_point(j, t, s.S_sections[0] - 1.0) - inside).max() < 1e-15


def test_ends_error_refuses_S_outside_the_sections():
    s = SwitchSurface(arc_curve()[0], varying_sections(UNEVEN_S), ends="error")
    assert s.S_range == (3.0, 26.0)
    with pytest.raises(DomainError, match=r"outside the sections.*ends='error'"):
        s.point(0, 0.5, 2.9)
    with pytest.raises(DomainError, match="ends='sweep'"):
        s.normal(1, 0.5, [10.0, 26.5])


def test_S_outside_the_track_curve_always_errors(surf):
    with pytest.raises(DomainError, match="outside the track curve") as err:
        surf.point(0, 0.5, 30.5)
    assert err.value.S == 30.5
    with pytest.raises(DomainError, match="outside the track curve"):
        surf.height(-1.0, 0.0)


# ------------------------------------------------------------- joins
def test_joins_are_continuous(surf):
    S = np.linspace(0, 30, 301)
    for j in range(surf.n_segments - 1):
        assert np.abs(surf.point(j, 1.0, S) - surf.point(j + 1, 0.0, S)).max() < 1e-12
        assert np.abs(surf.local_point(j, 1.0, S, nu_S=1) - surf.local_point(j + 1, 0.0, S, nu_S=1)).max() < 1e-12


def test_crease_is_zero_for_a_constant_profile_and_measured_otherwise(surf):
    y = np.linspace(-0.03, 0.03, 61)
    const = [ProfileSection(S, y, crown(y), curve="right", breakpoints=BREAKS[1:-1]) for S in UNEVEN_S]
    flat = SwitchSurface(straight_curve(), const)
    assert flat.max_crease()[0] < 1e-7
    S, ang = surf.join_creases()
    assert ang.shape == (2, S.size)
    angle, join, S_max = surf.max_crease()
    assert angle == ang.max() and angle > 1e-4
    n1 = surf.normal(join, 1.0, S_max)
    n2 = surf.normal(join + 1, 0.0, S_max)
    assert abs(np.arccos(np.clip(n1 @ n2, -1, 1)) - angle) < 1e-7


def test_demo_crease_is_reported():
    track, sections = demo()
    s = SwitchSurface(track.right, sections)
    angle, join, S = s.max_crease()
    assert 0 < angle < np.radians(10)
    assert join in (0, 1)


# ------------------------------------------------------------ height
@pytest.mark.parametrize("longitudinal", ["cubic", "pchip"])
@pytest.mark.parametrize("parameterisation", ["y-linear", "arc-length"])
def test_height_inverts_the_lateral_coordinate(longitudinal, parameterisation):
    s = SwitchSurface(arc_curve()[0], varying_sections(UNEVEN_S), longitudinal=longitudinal,
                      parameterisation=parameterisation)
    rng = np.random.default_rng(1)
    Q = 200
    seg, t, S = rng.integers(0, 3, Q), rng.uniform(0, 1, Q), rng.uniform(0, 30, Q)
    y, z = s.local_point(seg, t, S).T
    assert np.abs(s.height(S, y) - z).max() < 1e-12
    seg2, t2 = s.locate(S, y)
    inner = (t > 1e-9) & (t < 1 - 1e-9)
    assert np.array_equal(seg2[inner], seg[inner])
    assert np.abs(t2 - t)[inner].max() < 1e-9


def test_height_outside_the_rail_is_nan_and_locate_refuses_it(surf):
    assert np.isnan(surf.height(10.0, 0.2))
    with pytest.raises(DomainError, match="beyond the surface"):
        surf.locate(10.0, 0.2)


# --------------------------------------------------------- bad queries
def test_t_outside_unit_interval(surf):
    for bad in (-0.1, 1.0000001, np.nan):
        with pytest.raises(DomainError, match=r"outside \[0, 1\]"):
            surf.point(0, bad, 10.0)


def test_segment_out_of_range(surf):
    with pytest.raises(DomainError, match=r"segment 3 is out of range.*3 segments.*0 \.\. 2"):
        surf.point(3, 0.5, 10.0)
    with pytest.raises(DomainError, match="out of range"):
        surf.normal([0, -1], 0.5, 10.0)
    with pytest.raises(DomainError, match="must be integers"):
        surf.point(0.5, 0.5, 10.0)


def test_arrays_that_do_not_broadcast(surf):
    with pytest.raises(DomainError, match=r"do not broadcast.*\(2,\), \(3,\)"):
        surf.point([0, 1], [0.1, 0.2, 0.3], 10.0)
    with pytest.raises(DomainError, match="do not broadcast"):
        surf.height([1.0, 2.0], [0.0, 0.01, 0.02])


def test_errors_are_value_errors(surf):
    with pytest.raises(ValueError):
        surf.point(0, 2.0, 10.0)
    assert issubclass(DomainError, SwitchSurfError)


# ---------------------------------------------------- bad construction
def test_sections_of_a_different_curve():
    curve, _ = arc_curve(name="right")
    sections = varying_sections(UNEVEN_S)
    sections[3] = varying_sections([UNEVEN_S[3]], curve="left")[0]
    with pytest.raises(SurfaceError, match=r"different track curve.*section 3 at S = 10 m belongs to the left") as err:
        SwitchSurface(curve, sections)
    assert err.value.S == 10.0


def test_too_few_sections_for_the_longitudinal_spline():
    curve, _ = arc_curve()
    with pytest.raises(SurfaceError, match=r"'cubic' spline needs at least 4 sections, got 3"):
        SwitchSurface(curve, varying_sections((3.0, 8.0, 12.0)))
    # the same three sections are enough for a linear scheme
    assert SwitchSurface(curve, varying_sections((3.0, 8.0, 12.0)), longitudinal="linear").n_sections == 3


def test_differing_segment_counts_list_every_offender():
    curve, _ = arc_curve()
    sections = varying_sections(UNEVEN_S)
    y = sections[2].y
    sections[2] = ProfileSection(sections[2].S, y, sections[2].z, curve="right", breakpoints=[0.0])
    sections[5] = ProfileSection(sections[5].S, sections[5].y, sections[5].z, curve="right",
                                 breakpoints=[-0.02, -0.01, 0.01, 0.02])
    with pytest.raises(SegmentationError, match=r"(?s)2 of 8 sections.*S = 7 m: 2 segment.*S = 16 m: 5 segment"):
        SwitchSurface(curve, sections)


def test_duplicate_and_outside_section_positions():
    curve, _ = arc_curve(length=30.0)
    with pytest.raises(SurfaceError, match="same position S = 5.5 m"):
        SwitchSurface(curve, varying_sections((3.0, 5.5, 5.5, 10.0, 12.0)))
    with pytest.raises(SurfaceError, match="outside the track curve"):
        SwitchSurface(curve, varying_sections((3.0, 5.5, 10.0, 31.0)))


def test_unknown_options_and_smoothing_without_lam():
    curve, _ = arc_curve()
    sections = varying_sections(UNEVEN_S)
    with pytest.raises(SurfaceError, match="unknown longitudinal spline kind 'spline'"):
        SwitchSurface(curve, sections, longitudinal="spline")
    with pytest.raises(SurfaceError, match="unknown parameterisation"):
        SwitchSurface(curve, sections, parameterisation="chord")
    with pytest.raises(SurfaceError, match="unknown ends"):
        SwitchSurface(curve, sections, ends="clamp")
    with pytest.raises(SurfaceError, match="needs a fixed smoothing parameter lam"):
        SwitchSurface(curve, sections, longitudinal="smoothing")
    with pytest.raises(SurfaceError, match="blend_length"):
        SwitchSurface(curve, sections, blend_length=0.0)
    with pytest.raises(SurfaceError, match="no profile sections"):
        SwitchSurface(curve, [])


def test_sections_are_used_in_order_of_S():
    curve, _ = arc_curve()
    sections = varying_sections(UNEVEN_S)
    a = SwitchSurface(curve, sections)
    b = SwitchSurface(curve, sections[::-1])
    assert np.array_equal(a.S_sections, b.S_sections)
    assert np.array_equal(a.point(1, 0.3, 12.0), b.point(1, 0.3, 12.0))
