"""The complete switch: the sections joined to the incoming and outgoing rail, the blade from its toe on.

Held against independent truth: the end profiles' own splines z(y), the
sections, one-sided finite differences across every blend junction, and the
range of neighbouring profiles (no overshoot), in thesis and parts mode.
"""

import warnings

import numpy as np
import pytest

import switchsurf as ss
from switchsurf.errors import ProfileError, SegmentationError, SurfaceError


@pytest.fixture(scope="module")
def demo():
    track, sections = ss.demo.load()
    incoming, outgoing = ss.demo.load_end_profiles()
    return track, sections, incoming, outgoing


@pytest.fixture(scope="module")
def thesis(demo):
    track, sections, incoming, outgoing = demo
    return ss.SwitchSurface(track.right, sections, incoming=incoming, outgoing=outgoing)


@pytest.fixture(scope="module")
def parts(demo):
    track, sections, incoming, outgoing = demo
    slices = ss.SliceSet.from_sections(sections, incoming=incoming, outgoing=outgoing)
    with warnings.catch_warnings():
        warnings.simplefilter("error")                 # no warning: every run has 4 slices or more
        return ss.PartsSurface(slices, track.right)


def test_the_demo_knows_its_toe(demo):
    _, sections, incoming, outgoing = demo
    assert sections[0].S == ss.demo.TOE == 3.0
    assert incoming.S < ss.demo.TOE < outgoing.S
    toe = sections[0]
    # at the toe the blade (segment I) is thin and low: under 5 mm of it shows, its top more than the
    # 6 mm of the blade's lowering below the stock rail's (the visible part is its gauge corner)
    a, b = toe.segment_ends(0)
    yy = np.linspace(b, a, 2001)
    assert 3e-3 < a - b < 5e-3
    y3 = np.linspace(*sorted(toe.segment_ends(2)), 4001)
    assert np.max(toe(y3)) - np.max(toe(yy)) > 6e-3


def test_which_segments_continue_is_found_from_the_geometry(thesis):
    assert thesis.incoming.mapping == (2,)         # the stock rail's crown (III)
    assert thesis.outgoing.mapping == (0,)         # the blade's crown (I)
    assert thesis.S_ends == (2.0, 28.0)


def _parts_reproduction(parts, S, prof):
    """Largest distance (m) of a profile's nodes from the parts-mode surface's curve at S
    (its parts sampled every 1/16 of a resampling step, as a polyline)."""
    v = np.linspace(0, parts.n_points - 1, 16 * (parts.n_points - 1) + 1)
    curve = parts.local_point_v(v, np.full(v.shape, S))
    from switchsurf.surfaces.parts.surface import _point_polyline_distance

    pts = np.stack([prof.y, prof.z], axis=1)
    d = np.full(len(pts), np.inf)
    for run in np.split(curve, np.flatnonzero(np.isnan(curve[:, 0]))):
        run = run[np.isfinite(run[:, 0])]
        if len(run) > 1:
            d = np.minimum(d, _point_polyline_distance(pts, run))
    return float(d.max())


def test_at_and_beyond_the_end_profiles_the_surface_is_the_plain_rail(demo, thesis, parts):
    """Thesis mode: height = the profile's z(y) to 1e-9 m. Parts mode resamples every slice at
    0.5 mm and resplines it in v: it reproduces the profile's data within 5 µm."""
    _, _, incoming, outgoing = demo
    for prof, positions in ((incoming, (0.0, 1.0, incoming.S)), (outgoing, (outgoing.S, 29.0, 29.955))):
        y = np.linspace(prof.y[0], prof.y[-1], 1501)[1:-1]
        for S in positions:
            z = thesis.height(S, y)
            assert np.all(np.isfinite(z)) and np.abs(z - prof(y)).max() < 1e-9, S
            assert np.all(np.isfinite(parts.height(S, y)))
            assert _parts_reproduction(parts, S, prof) < 5e-6, S


def test_the_surface_passes_through_every_section(demo, thesis, parts):
    _, sections, _, _ = demo
    for sec in sections:
        y = np.linspace(sec.y[0], sec.y[-1], 801)[1:-1]
        assert np.abs(thesis.height(sec.S, y) - sec(y)).max() < 1e-12
        assert _parts_reproduction(parts, sec.S, sec) < 5e-6


@pytest.mark.parametrize("mode", ["thesis", "parts"])
def test_before_the_toe_nothing_stands_above_the_incoming_rail(demo, thesis, parts, mode):
    _, _, incoming, _ = demo
    surf = thesis if mode == "thesis" else parts
    y = np.linspace(incoming.y[-1] + 1e-6, 0.045, 200)     # beyond the stock rail's gauge-side end
    lowest = np.min(incoming.z)
    for S in np.linspace(0.0, ss.demo.TOE - 1e-9, 40):
        z = surf.height(S, y)
        assert np.all(np.isnan(z) | (z < lowest)), (mode, S)
    # and from the toe on, the blade is there
    assert np.isfinite(surf.height(ss.demo.TOE, 0.0335))


def _d(f, S, h, side):
    """One-sided second-order difference of f at S (side −1: from the left)."""
    return side * (-3 * f(S) + 4 * f(S + side * h) - f(S + 2 * side * h)) / (2 * h)


@pytest.mark.parametrize("mode", ["thesis", "parts"])
def test_C1_along_constant_y_across_every_blend_junction(demo, thesis, parts, mode):
    _, sections, incoming, outgoing = demo
    surf = thesis if mode == "thesis" else parts
    h = 1e-5
    checked = 0
    y = np.linspace(-0.045, 0.040, 171)
    f = lambda S: surf.height(S, y)  # noqa: E731
    for S_j in (incoming.S, sections[0].S, sections[-1].S, outgoing.S):
        near = np.array([f(S_j + k * h) for k in (-2, -1, 0, 1, 2)])
        slope = (surf.height(S_j, y + 1e-6) - surf.height(S_j, y - 1e-6)) / 2e-6
        ok = np.all(np.isfinite(near), axis=0) & (np.abs(slope) < 1.0)     # defined on both sides, not steep
        dl, dr = _d(f, S_j, h, -1)[ok], _d(f, S_j, h, 1)[ok]
        assert np.abs(f(S_j - 1e-12) - f(S_j + 1e-12))[ok].max() < 1e-11, (mode, S_j)
        bad = np.abs(dl - dr) > 1e-6 * np.maximum(np.abs(dl), np.abs(dr)) + 1e-9
        assert not np.any(bad), (mode, S_j, y[ok][bad], dl[bad], dr[bad])
        checked += ok.sum()
    assert checked > 300


def _blend_excursion(surf, S_a, S_b, n_S=241, n_y=1801):
    """Largest excursion (m) of the height along constant y beyond [min, max] of the heights of the two
    neighbouring profiles at S_a and S_b at that y, over S strictly between them: at the y where both
    have material and neither is steep (|dz/dy| < 1; along constant y a height means nothing on a
    steep face). Returns (excursion, S, y) at its largest."""
    y = np.linspace(-0.045, 0.045, n_y)
    (za, _, ga), (zb, _, gb) = (surf.height(S, y, gradient=True) for S in (S_a, S_b))
    use = np.isfinite(za) & np.isfinite(zb) & (np.abs(ga) < 1.0) & (np.abs(gb) < 1.0)
    lo, hi = np.minimum(za, zb)[use], np.maximum(za, zb)[use]
    S = np.linspace(S_a, S_b, n_S)[1:-1]
    z = surf.height(S[:, None], y[use][None, :])
    assert np.all(np.isfinite(z))                     # both neighbours have material: so has the blend
    exc = np.maximum(z - hi, lo - z)
    i, j = np.unravel_index(np.argmax(exc), exc.shape)
    return float(exc[i, j]), float(S[i]), float(y[use][j])


@pytest.mark.parametrize("mode", ["thesis", "parts"])
@pytest.mark.parametrize("zone", ["incoming", "outgoing"])
def test_along_constant_y_the_blends_stay_between_their_profiles(demo, thesis, parts, mode, zone):
    """The blends into the end profiles move points along the profiles, not along chords across a
    shared crown: along constant y the height stays within 0.1 mm of the range of the last (first)
    section and the outgoing (incoming) profile. Measured: thesis 1 µm (incoming) and 17 µm
    (outgoing, the slope term at the blade's field corner), parts 3 and 32 µm; the old blend along
    chords reached 13/618 µm and 186/498 µm."""
    _, sections, incoming, outgoing = demo
    surf = thesis if mode == "thesis" else parts
    S_a, S_b = (incoming.S, sections[0].S) if zone == "incoming" else (sections[-1].S, outgoing.S)
    exc, S, y = _blend_excursion(surf, S_a, S_b)
    assert exc < 1e-4, (mode, zone, exc, S, y)
    if zone == "outgoing":                         # where the old blend rose 0.20 mm above both
        z = surf.height(np.linspace(S_a, S_b, 401)[1:-1], -28.75e-3)
        ends = surf.height(np.array([S_a, S_b]), -28.75e-3)
        assert z.max() < ends.max() + 2e-5 and z.min() > ends.min() - 2e-5


def _fd_jets(surf, seg, t, S, h_t=1e-6, h_S=1e-6):
    """Local derivatives up to (2, 2) from central differences of the surface's own lower orders (steps small
    enough not to straddle a profile knot, where third derivatives in y jump, at these t)."""
    f = lambda a, b, dt=0.0, dS=0.0: surf.local_point(seg, t + dt, S + dS, nu_t=a, nu_S=b)  # noqa: E731
    out = {}
    for a in range(3):
        for b in range(3):
            if a:
                out[a, b] = (f(a - 1, b, h_t) - f(a - 1, b, -h_t)) / (2 * h_t)
            elif b:
                out[a, b] = (f(a, b - 1, 0.0, h_S) - f(a, b - 1, 0.0, -h_S)) / (2 * h_S)
    return out


@pytest.mark.parametrize("mode", ["thesis", "parts"])
def test_the_blend_zones_derivatives_are_their_differences(demo, thesis, parts, mode):
    """Every local derivative up to second order in t and in S (what normals and curvatures use)
    against central differences of the next lower order, inside both blend zones, on both sides of
    the end slope's decay length a."""
    _, sections, incoming, outgoing = demo
    surf = thesis if mode == "thesis" else parts
    t = np.linspace(0.05, 0.95, 19)
    for seg, S_e, S_T, tg in ((2, sections[0].S, incoming.S, getattr(surf, "incoming", None)),
                              (0, sections[-1].S, outgoing.S, getattr(surf, "outgoing", None))):
        side = np.sign(S_T - S_e)
        L = abs(S_T - S_e)
        for s in (0.01, 0.02, 0.3, 0.5 * L, 0.9 * L):
            S = np.full(t.shape, S_e + side * s)
            if tg is not None and abs(s - tg.decay) < 2e-3:
                continue
            fd = _fd_jets(surf, seg, t, S)
            for (a, b), want in fd.items():
                got = surf.local_point(seg, t, S, nu_t=a, nu_S=b)
                scale = np.abs(want).max() + 1e-3
                assert np.abs(got - want).max() < 2e-5 * scale + 1e-9, (mode, seg, s, a, b)


@pytest.mark.parametrize("mode", ["thesis", "parts"])
def test_the_blends_are_C1_at_constant_t_and_exact_at_their_ends(demo, thesis, parts, mode):
    """At constant t (thesis) or v (parts): the point and its S-slope continuous at the end section
    and at the end profile, the point there the section's and the profile's, no slope at the profile."""
    _, sections, incoming, outgoing = demo
    surf = thesis if mode == "thesis" else parts
    t = np.linspace(0.0, 1.0, 41)
    for seg, S_e, S_T in ((2, sections[0].S, incoming.S), (0, sections[-1].S, outgoing.S)):
        side = np.sign(S_T - S_e)
        for S_j in (S_e, S_T):
            p = [surf.local_point(seg, t, S_j + k * 1e-12) for k in (-1, 0, 1)]
            assert np.abs(p[0] - p[2]).max() < 1e-12 and np.abs(p[1] - p[2]).max() < 1e-12, (mode, S_j)
            d = [surf.local_point(seg, t, S_j + k * 1e-9, nu_S=1) for k in (-1, 1)]
            assert np.abs(d[0] - d[1]).max() < 1e-8, (mode, S_j)
        assert np.abs(surf.local_point(seg, t, S_T, nu_S=1)).max() < 1e-12
        if mode == "thesis":                                   # the ends: the section and the profile themselves
            prof = incoming if S_T == incoming.S else outgoing
            sec = sections[0] if S_T == incoming.S else sections[-1]
            for S_j, graph in ((S_e + side * 1e-12, sec), (S_T, prof)):
                p = surf.local_point(seg, t, S_j)
                assert np.abs(p[:, 1] - graph(p[:, 0])).max() < 1e-11


def test_beyond_an_end_profile_s_nodes_the_blend_uses_its_end_tangent(demo):
    """An outgoing profile shorter than the last section's continuing segment: the blend reaches y
    beyond the profile's last node, and there blends with the profile's tangent line at that node."""
    from switchsurf.surfaces.blend import Graph, smoothstep

    track, sections, _, outgoing = demo
    keep = outgoing.y > -0.031
    short = ss.ProfileSection(outgoing.S, outgoing.y[keep], outgoing.z[keep], curve=outgoing.curve)
    surf = ss.SwitchSurface(track.right, sections, outgoing=short)
    assert surf.outgoing.mapping == (0,)
    g = Graph(short.pp)
    y0 = short.y[0]
    y = np.array([-0.0335, -0.0325, -0.0315])                  # beyond the profile's first node
    np.testing.assert_allclose(g.jets(y, 2), np.stack([short(y0) + short(y0, 1) * (y - y0),
                                                       np.full(3, short(y0, 1)), np.zeros(3)]), atol=1e-15)
    # C¹ across the node
    for k in (0, 1):
        assert abs(g.jets(np.array([y0 - 1e-12]), 1)[k, 0] - g.jets(np.array([y0 + 1e-12]), 1)[k, 0]) < 1e-9
    S_e, L, a = sections[-1].S, short.S - sections[-1].S, surf.outgoing.decay
    assert a < 0.25 * L
    for S in (S_e + 0.3 * L, S_e + 0.7 * L):                    # beyond the slope term: a pure height blend
        h = smoothstep(np.array([S - S_e]), L, 0)[0]
        yy = y[y > surf.segment_boundaries(S)[1]]
        assert yy.size and yy.min() < y0
        want = (1 - h) * sections[-1](yy) + h * g.jets(yy, 0)[0]
        np.testing.assert_allclose(surf.height(S, yy), want, rtol=0, atol=1e-12)


def _overshoot_thesis(surf, sections, incoming, outgoing, blends=True, between=True):
    """Largest excursion (m) along constant t beyond the range of the two neighbouring profiles:
    in the blends to the end profiles, and/or between the switch's sections."""
    t = np.linspace(0.0, 1.0, 41)
    worst = 0.0
    for j in range(surf.n_segments):
        S_k = [s.S for s in sections]
        pairs = list(zip(S_k[:-1], S_k[1:])) if between else []
        if blends and j in surf.incoming.mapping:
            pairs.append((incoming.S, S_k[0]))
        if blends and j in surf.outgoing.mapping:
            pairs.append((S_k[-1], outgoing.S))
        for a, b in pairs:
            ends = surf.local_point(j, t[:, None], np.array([a, b])[None, :])          # (t, 2, 2)
            lo, hi = ends.min(axis=1), ends.max(axis=1)
            inside = surf.local_point(j, t[:, None], np.linspace(a, b, 60)[None, 1:-1])
            worst = max(worst, float(np.maximum(inside - hi[:, None], lo[:, None] - inside).max()))
    return worst


def _overshoot_parts(surf, blends=True, between=True):
    """Largest excursion (m) along constant v beyond the range of the two neighbouring slices
    (the first and last interval are the blends to the plain-rail end slices)."""
    v = np.linspace(0, surf.n_points - 1, 300)
    S_k = surf.S_sections
    pairs = list(zip(S_k[:-1], S_k[1:]))
    worst = 0.0
    for a, b in ([pairs[0], pairs[-1]] if blends else []) + (pairs[1:-1] if between else []):
        pa, pb = (surf.local_point_v(v, np.full(v.shape, s)) for s in (a, b))
        both = np.isfinite(pa[:, 0]) & np.isfinite(pb[:, 0])
        lo, hi = np.minimum(pa, pb)[both], np.maximum(pa, pb)[both]
        for s in np.linspace(a, b, 40)[1:-1]:
            p = surf.local_point_v(v[both], np.full(both.sum(), s))
            worst = max(worst, float(np.nanmax(np.maximum(p - hi, lo - p))))
    return worst


def test_no_overshoot_in_the_blends(demo, thesis, parts):
    """Along constant t (thesis) or v (parts), between an end profile and its neighbouring
    section the surface stays within their range plus 0.1 mm."""
    _, sections, incoming, outgoing = demo
    assert _overshoot_thesis(thesis, sections, incoming, outgoing, between=False) < 1e-4
    assert _overshoot_parts(parts, between=False) < 1e-4


def test_between_the_sections_pchip_along_the_track_never_overshoots(demo, thesis, parts):
    """Between the switch's own sections the default not-a-knot spline in S overshoots a little
    (on the demo 0.11 mm in thesis mode, 0.29 mm in parts mode, in the valley's last two
    intervals where it moves 20 mm sideways); PCHIP along the track never does."""
    track, sections, incoming, outgoing = demo
    assert 5e-5 < _overshoot_thesis(thesis, sections, incoming, outgoing, blends=False) < 0.2e-3
    assert 5e-5 < _overshoot_parts(parts, blends=False) < 0.4e-3
    pchip = ss.SwitchSurface(track.right, sections, longitudinal="pchip", incoming=incoming, outgoing=outgoing)
    slices = ss.SliceSet.from_sections(sections, incoming=incoming, outgoing=outgoing)
    assert _overshoot_thesis(pchip, sections, incoming, outgoing, blends=False) < 1e-12
    # parts mode: every coefficient column is monotone in S, their B-spline mix only nearly so
    assert _overshoot_parts(ss.PartsSurface(slices, track.right, longitudinal="pchip"), blends=False) < 1e-4


def test_the_two_modes_agree_as_the_parameterisations_allow(demo, parts):
    """Parts mode pairs points by arc length, as the thesis mode's arc-length parameterisation
    does, and both blend into the end profiles in the same way; on the complete switch they are
    defined at the same places and agree where the rail is not steep (|dz/dy| < 1) as they do
    between the sections (the README's figures)."""
    track, sections, incoming, outgoing = demo
    arc = ss.SwitchSurface(track.right, sections, incoming=incoming, outgoing=outgoing,
                           parameterisation="arc-length")
    S = np.linspace(0.0, 29.9, 120)
    y = np.linspace(-0.045, 0.040, 171)
    za, _, dz_dy = arc.height(S[:, None], y[None, :], gradient=True)
    zp = parts.height(S[:, None], y[None, :])
    # steep by the grid's differences, or by the surface's own slope where the grid's is unknown (next
    # to the material's edge, where the blends into the end profiles differ: the flank a blade gains)
    steep = (np.abs(np.gradient(za, y, axis=1)) >= 1.0) | (np.abs(dz_dy) >= 1.0)
    both = np.isfinite(za) & np.isfinite(zp) & ~steep
    assert np.array_equal(np.isfinite(za), np.isfinite(zp))      # the same material, the blade from the toe on
    assert np.abs(za - zp)[both].max() < 50e-6                       # measured 28 µm, at y = -32.5 mm in the outgoing blend


def test_parts_mode_holds_the_interruptions(parts):
    present = parts.slices.present
    assert present[0].tolist() == [False, False, True]          # incoming: the stock rail alone
    assert present[-1].tolist() == [True, False, False]         # outgoing: the blade alone
    assert present[1:-1].all()
    assert parts.slices.plain_ends == (True, True)


def test_a_slices_file_carries_the_complete_switch(tmp_path, demo, parts):
    track, sections, incoming, outgoing = demo
    ss.write_slices(tmp_path / "complete.slcs", parts.slices)
    again = ss.read_slices(tmp_path / "complete.slcs", plain_ends=(True, True))
    assert np.array_equal(again.present, parts.slices.present)
    surf = ss.PartsSurface(again, track.right)
    y = np.linspace(-0.04, 0.035, 60)
    for S in (1.0, 2.5, 3.5, 15.0, 27.0):
        np.testing.assert_allclose(surf.height(S, y), parts.height(S, y), rtol=0, atol=1e-9)


def test_ends_error_covers_the_end_profiles(demo):
    track, sections, incoming, outgoing = demo
    surf = ss.SwitchSurface(track.right, sections, ends="error", incoming=incoming, outgoing=outgoing)
    assert surf.S_range == (2.0, 28.0)
    with pytest.raises(ss.DomainError, match="ends='error'"):
        surf.height(1.9, 0.0)


def test_explicit_mapping_and_its_errors(demo):
    track, sections, incoming, outgoing = demo
    same = ss.SwitchSurface(track.right, sections, incoming=incoming, outgoing=outgoing,
                            incoming_segments={0: 2}, outgoing_segments=[0])
    assert same.incoming.mapping == (2,)
    with pytest.raises(SegmentationError, match=r"incoming_segments \(1,\) pairs incoming segment I .* opposite"):
        ss.SwitchSurface(track.right, sections, incoming=incoming, incoming_segments=[1])
    with pytest.raises(SegmentationError, match=r"outgoing_segments \(5,\): the sections have segments 0 \.\. 2"):
        ss.SwitchSurface(track.right, sections, outgoing=outgoing, outgoing_segments=[5])
    with pytest.raises(SegmentationError, match="names 2 segment"):
        ss.SwitchSurface(track.right, sections, incoming=incoming, incoming_segments=[1, 2])


def test_bad_end_profiles_are_named(demo):
    track, sections, incoming, outgoing = demo
    late = incoming.replace(S=3.0)
    with pytest.raises(SurfaceError, match="incoming profile at S = 3 m is not before the first section") as err:
        ss.SwitchSurface(track.right, sections, incoming=late)
    assert err.value.section == "incoming"
    early = outgoing.replace(S=25.0)
    with pytest.raises(SurfaceError, match="outgoing profile at S = 25 m is not after the last section"):
        ss.SwitchSurface(track.right, sections, outgoing=early)
    left = incoming.replace(curve="left")
    with pytest.raises(SurfaceError, match="incoming profile belongs to the left curve"):
        ss.SwitchSurface(track.right, sections, incoming=left)
    with pytest.raises(ProfileError, match="incoming profile belongs to the left curve"):
        ss.SliceSet.from_sections(sections, incoming=left)
    with pytest.raises(ProfileError, match="outgoing profile at S = 25 m is not after the last section"):
        ss.SliceSet.from_sections(sections, outgoing=early)
    with pytest.raises(SurfaceError, match="must be a ProfileSection"):
        ss.SwitchSurface(track.right, sections, incoming=(incoming.y, incoming.z))
    with pytest.raises(SurfaceError, match="incoming_segments given without an incoming profile"):
        ss.SwitchSurface(track.right, sections, incoming_segments=[2])
    with pytest.raises(ProfileError, match="outgoing_segments given without an outgoing profile"):
        ss.SliceSet.from_sections(sections, outgoing_segments=[0])
    with pytest.raises(ProfileError, match="must be a ProfileSection"):
        ss.SliceSet.from_sections(sections, incoming=(incoming.y, incoming.z))
