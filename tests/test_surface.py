"""SwitchSurface against independent truth: the literal thesis procedure, closed forms,
data the cubic spline reproduces exactly, and finite differences (thesis ch. 3.3-3.4)."""

import zlib

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from switchsurf.profile import ProfileSection
from switchsurf.splines import SPLINE_KINDS
from switchsurf.surfaces import SwitchSurface
from test_surface_cases import BREAKS, arc_curve, crown, demo, straight_curve, varying_sections

LONGITUDINAL = SPLINE_KINDS
PROFILE = SPLINE_KINDS
UNEVEN_S = (3.0, 5.5, 7.0, 10.0, 14.5, 16.0, 20.0, 26.0)


def make(longitudinal="cubic", profile="cubic", parameterisation="y-linear", ends="sweep", curve=None, **kw):
    curve = curve or arc_curve()[0]
    lam = {"lam": 0.5} if longitudinal == "smoothing" else {}
    return SwitchSurface(curve, varying_sections(UNEVEN_S, spline=profile), longitudinal=longitudinal,
                         parameterisation=parameterisation, ends=ends, **lam, **kw)


def queries(rng, surface, Q, S_range=None):
    lo, hi = S_range or (surface.S_sections[0], surface.S_sections[-1])
    return (rng.integers(0, surface.n_segments, Q), rng.uniform(0, 1, Q), rng.uniform(lo, hi, Q))


@pytest.fixture(scope="module")
def demo_data():
    return demo()


# ----------------------------------------------------------- fast == literal
@pytest.mark.parametrize("longitudinal", LONGITUDINAL)
def test_fast_path_equals_literal_procedure_on_random_sections(longitudinal):
    s = make(longitudinal)
    rng = np.random.default_rng(11)
    seg, t, S = queries(rng, s, 40)
    t[:3] = [0.0, 1.0, 0.5]
    S[3:5] = s.S_sections[[0, -1]]
    assert np.abs(s.local_point(seg, t, S) - s.literal_point(seg, t, S, local=True)).max() < 1e-12
    assert np.abs(s.point(seg, t, S) - s.literal_point(seg, t, S)).max() < 1e-12


@pytest.mark.parametrize("longitudinal", ["cubic", "pchip", "akima", "linear"])
def test_fast_path_equals_literal_procedure_arc_length(longitudinal):
    # the literal arc-length placement uses adaptive quadrature and Brent's method
    s = make(longitudinal, parameterisation="arc-length")
    rng = np.random.default_rng(5)
    seg, t, S = queries(rng, s, 3)
    assert np.abs(s.local_point(seg, t, S) - s.literal_point(seg, t, S, local=True)).max() < 1e-12


@pytest.mark.parametrize("longitudinal", LONGITUDINAL)
def test_fast_path_equals_literal_procedure_on_demo(demo_data, longitudinal):
    track, sections = demo_data
    lam = {"lam": 0.5} if longitudinal == "smoothing" else {}
    s = SwitchSurface(track.right, sections, longitudinal=longitudinal, **lam)
    rng = np.random.default_rng(3)
    seg, t, S = queries(rng, s, 30)
    assert np.abs(s.local_point(seg, t, S) - s.literal_point(seg, t, S, local=True)).max() < 1e-12
    assert np.abs(s.point(seg, t, S) - s.literal_point(seg, t, S)).max() < 1e-12


def test_arc_length_places_t_by_arc_length():
    s = make(parameterisation="arc-length")
    sec = s.sections[2]
    t = np.linspace(0, 1, 9)
    y, z = s.local_point(1, t, sec.S).T
    seg_len = np.hypot(np.diff(y), np.diff(z))
    # equal steps in t give (nearly) equal chords; y-linear steps do not
    assert np.ptp(seg_len) / seg_len.mean() < 1e-3
    y_lin = s.segment_ends[2, 1, 0] + t * (s.segment_ends[2, 1, 1] - s.segment_ends[2, 1, 0])
    assert np.abs(y - y_lin).max() > 1e-5


# ------------------------------------------------------------- exact truths
@pytest.mark.parametrize("longitudinal", [k for k in LONGITUDINAL if k != "smoothing"])
def test_surface_passes_through_every_section(longitudinal):
    s = make(longitudinal)
    t = np.linspace(0, 1, 7)
    for k, sec in enumerate(s.sections):
        for j in range(s.n_segments):
            y0, y1 = sec.segment_ends(j)
            y = (1 - t) * y0 + t * y1
            p = s.local_point(j, t, sec.S)
            assert np.abs(p[:, 0] - y).max() < 1e-12
            assert np.abs(p[:, 1] - sec(y)).max() < 1e-12
            assert np.abs(s.point(j, t, sec.S) - s.curve.to_global(sec.S, y, sec(y))).max() < 1e-12


@pytest.mark.parametrize("longitudinal", ["cubic", "cubic-natural", "linear", "pchip", "akima", "makima"])
def test_sections_varying_linearly_in_S_are_reproduced_between_sections(longitudinal):
    # z_k(y) = f(y) + (S_k − S_0)·g(y) on common nodes with fixed breakpoints: the cubic
    # longitudinal spline (and every scheme that reproduces straight lines) is exact between sections
    y = np.linspace(-0.03, 0.03, 81)
    f, g = crown(y), 0.0004 * np.sin(40 * y) + 0.0001

    def section(S):
        return ProfileSection(S, y, f + (S - 3.0) * g, curve="right", breakpoints=BREAKS[1:-1])

    curve = straight_curve()
    s = SwitchSurface(curve, [section(S) for S in UNEVEN_S], longitudinal=longitudinal)
    rng = np.random.default_rng(2)
    for S in rng.uniform(3.0, 26.0, 12):
        truth = section(S)
        t = rng.uniform(0, 1, 9)
        for j in range(3):
            y0, y1 = truth.segment_ends(j)
            yt = (1 - t) * y0 + t * y1
            p = s.local_point(j, t, S)
            assert np.abs(p[:, 0] - yt).max() < 1e-15
            assert np.abs(p[:, 1] - truth(yt)).max() < 1e-12


def test_constant_profile_on_canted_circular_arc_is_the_closed_form_sweep():
    # Nodes 1 m apart on an R = 150 m arc: the cubic track spline is within ~1e-9 m there.
    curve, exact = arc_curve(radius=150.0, cant=0.06, length=30.0, spacing=1.0)
    y = np.linspace(-0.03, 0.03, 61)
    z = crown(y)
    sections = [ProfileSection(S, y, z, curve="right", breakpoints=BREAKS[1:-1]) for S in UNEVEN_S]
    ref = sections[0]
    for longitudinal in ("cubic", "pchip", "akima"):
        s = SwitchSurface(curve, sections, longitudinal=longitudinal)
        rng = np.random.default_rng(4)
        Q = 400
        seg, t, S = rng.integers(0, 3, Q), rng.uniform(0, 1, Q), rng.uniform(0.0, 30.0, Q)  # sweep included
        ends = np.array([ref.segment_ends(j) for j in range(3)])
        yt = (1 - t) * ends[seg, 0] + t * ends[seg, 1]
        R, A = exact(S)
        local = np.stack([np.zeros(Q), yt, ref(yt)], axis=-1)
        point = R + np.einsum("qij,qj->qi", A, local)
        n_local = np.stack([np.zeros(Q), -ref(yt, 1), np.ones(Q)], axis=-1)
        n_local /= np.linalg.norm(n_local, axis=-1, keepdims=True)
        normal = np.einsum("qij,qj->qi", A, n_local)
        assert np.abs(s.point(seg, t, S) - point).max() < 1e-8
        assert np.abs(s.normal(seg, t, S) - normal).max() < 1e-6


def test_principal_curvatures_of_a_cylinder():
    # constant profile on straight track: κ = {z''/(1+z'²)^1.5, 0}, directions across / along
    y = np.linspace(-0.03, 0.03, 61)
    sections = [ProfileSection(S, y, crown(y), curve="right", breakpoints=BREAKS[1:-1]) for S in UNEVEN_S]
    s = SwitchSurface(straight_curve(), sections)
    rng = np.random.default_rng(9)
    seg, t, S = queries(rng, s, 50)
    kappa, dirs = s.principal_curvatures(seg, t, S)
    yt = s.local_point(seg, t, S)[:, 0]
    k_profile = sections[0].curvature(yt)
    k_sorted = np.sort(np.stack([k_profile, np.zeros_like(k_profile)], axis=-1), axis=-1)
    assert np.abs(kappa - k_sorted).max() < 1e-9
    across = np.where(k_profile < 0, 0, 1)              # index of κ_profile in the ascending pair
    d = dirs[np.arange(50), across]
    assert np.abs(d[:, 0]).max() < 1e-9                 # across the rail: no x component
    along = dirs[np.arange(50), 1 - across]
    assert np.abs(np.abs(along[:, 0]) - 1).max() < 1e-9


def test_principal_curvatures_satisfy_the_shape_operator(demo_data):
    track, sections = demo_data
    s = SwitchSurface(track.right, sections)
    rng = np.random.default_rng(1)
    seg, t, S = queries(rng, s, 60)
    kappa, dirs = s.principal_curvatures(seg, t, S)
    e = s.evaluate(seg, t, S, second=True)
    n = e["normal"]
    # normal curvature along each principal direction equals κ; directions orthogonal
    for i in range(2):
        d = dirs[:, i]
        # write d = a r_t + b r_S, then II(d)/I(d)
        M = np.stack([e["r_t"], e["r_S"]], axis=-1)
        ab = np.linalg.lstsq(M[0], d[0], rcond=None)[0]
        a_b = np.array([np.linalg.lstsq(M[q], d[q], rcond=None)[0] for q in range(60)])
        a, b = a_b[:, 0], a_b[:, 1]
        II = (a * a * np.sum(e["r_tt"] * n, -1) + 2 * a * b * np.sum(e["r_tS"] * n, -1)
              + b * b * np.sum(e["r_SS"] * n, -1))
        assert np.allclose(II, kappa[:, i], rtol=1e-8, atol=1e-9)
        assert ab.shape == (2,)
    assert np.abs(np.sum(dirs[:, 0] * dirs[:, 1], -1)).max() < 1e-8
    # demo crowns are convex (κ < 0 across the rail somewhere), valleys concave
    assert kappa[:, 0].min() < -10 and kappa[:, 1].max() > 10


# ---------------------------------------------------------- derivatives
def smooth_queries(surface, rng, Q, delta):
    """Queries at least delta (in t and S) from every spline knot, where central
    differences of the piecewise polynomials are valid."""
    keep = []
    stack = surface._stack
    while len(keep) < Q:
        seg, t, S = queries(rng, surface, 4 * Q)
        t = 0.05 + 0.9 * t
        near_S = np.min(np.abs(S[:, None] - surface.S_sections[None, :]), axis=1) < delta
        lo = stack.nodes(seg, t - delta, 0)[0, ..., 0]
        hi = stack.nodes(seg, t + delta, 0)[0, ..., 0]
        near_t = np.zeros(t.size, bool)
        for k, x in enumerate(stack.knots):
            a, b = np.minimum(lo[k], hi[k]), np.maximum(lo[k], hi[k])
            i = np.searchsorted(x, a)
            near_t |= (i < x.size) & (x[np.minimum(i, x.size - 1)] <= b)
        ok = ~near_S & ~near_t
        keep += [(seg[i], t[i], S[i]) for i in np.flatnonzero(ok)]
    seg, t, S = map(np.array, zip(*keep[:Q]))
    return seg, t, S


@pytest.mark.parametrize("profile", PROFILE)
@pytest.mark.parametrize("longitudinal", LONGITUDINAL)
def test_derivatives_match_central_differences(longitudinal, profile):
    s = make(longitudinal, profile)
    # a seed of its own per case, the same in every run (str hashes differ between processes)
    rng = np.random.default_rng(zlib.crc32(f"{longitudinal}/{profile}".encode()))
    h, h2 = 1e-6, 2e-6
    seg, t, S = smooth_queries(s, rng, 12, 1e-4)
    e = s.evaluate(seg, t, S, second=True)

    def P(dt, dS):
        return s.point(seg, t + dt, S + dS) - e["point"]

    assert np.abs((P(h, 0) - P(-h, 0)) / (2 * h) - e["r_t"]).max() < 1e-8
    assert np.abs((P(0, h) - P(0, -h)) / (2 * h) - e["r_S"]).max() < 1e-8
    # second derivatives: central differences of the exact first derivatives
    rt_p, rS_p = s.tangents(seg, t + h2, S)
    rt_m, rS_m = s.tangents(seg, t - h2, S)
    assert np.abs((rt_p - rt_m) / (2 * h2) - e["r_tt"]).max() < 1e-7
    assert np.abs((rS_p - rS_m) / (2 * h2) - e["r_tS"]).max() < 1e-7
    rt_p, rS_p = s.tangents(seg, t, S + h2)
    rt_m, rS_m = s.tangents(seg, t, S - h2)
    assert np.abs((rt_p - rt_m) / (2 * h2) - e["r_tS"]).max() < 1e-7
    assert np.abs((rS_p - rS_m) / (2 * h2) - e["r_SS"]).max() < 1e-7


@pytest.mark.parametrize("longitudinal", ["cubic", "pchip"])
def test_derivatives_match_central_differences_arc_length(longitudinal):
    s = make(longitudinal, parameterisation="arc-length")
    rng = np.random.default_rng(8)
    h, h2 = 1e-6, 2e-6
    seg, t, S = smooth_queries(s, rng, 12, 1e-4)
    e = s.evaluate(seg, t, S, second=True)
    P = lambda dt, dS: s.point(seg, t + dt, S + dS) - e["point"]  # noqa: E731
    assert np.abs((P(h, 0) - P(-h, 0)) / (2 * h) - e["r_t"]).max() < 1e-8
    assert np.abs((P(0, h) - P(0, -h)) / (2 * h) - e["r_S"]).max() < 1e-8
    rt_p, rt_m = s.tangents(seg, t + h2, S)[0], s.tangents(seg, t - h2, S)[0]
    assert np.abs((rt_p - rt_m) / (2 * h2) - e["r_tt"]).max() < 1e-7


def test_frame_derivatives_agree_with_track_curve():
    # r_S and r_SS assembled from the frame's angular velocity equal the formulas with A′, A″
    curve, _ = arc_curve(cant=0.05)
    from test_surface_cases import varying_sections as vs

    s = SwitchSurface(curve, vs(UNEVEN_S))
    rng = np.random.default_rng(6)
    seg, t, S = queries(rng, s, 30)
    e = s.evaluate(seg, t, S, second=True)
    D = s._local(seg, t, S, 2, 2)

    def p(a, b):
        return np.concatenate([np.zeros((30, 1)), D[:, a, b]], axis=-1)

    A = [curve.frame(S, k) for k in range(3)]
    R = [curve.position(S, k) for k in range(3)]

    def mv(M, v):
        return np.einsum("qij,qj->qi", M, v)

    assert np.abs(R[1] + mv(A[1], p(0, 0)) + mv(A[0], p(0, 1)) - e["r_S"]).max() < 1e-14
    assert np.abs(mv(A[1], p(1, 0)) + mv(A[0], p(1, 1)) - e["r_tS"]).max() < 1e-14
    r_SS = R[2] + mv(A[2], p(0, 0)) + 2 * mv(A[1], p(0, 1)) + mv(A[0], p(0, 2))
    assert np.abs(r_SS - e["r_SS"]).max() < 1e-14


# ------------------------------------------------------------- normals
def test_normals_unit_orthogonal_and_upward(demo_data):
    track, sections = demo_data
    for longitudinal in ("cubic", "pchip"):
        s = SwitchSurface(track.right, sections, longitudinal=longitudinal)
        rng = np.random.default_rng(0)
        seg, t, S = queries(rng, s, 500, S_range=s.S_range)
        e = s.evaluate(seg, t, S)
        n = e["normal"]
        assert np.abs(np.linalg.norm(n, axis=-1) - 1).max() < 1e-14
        assert np.abs(np.sum(n * e["r_t"], -1)).max() < 1e-15
        assert np.abs(np.sum(n * e["r_S"], -1)).max() < 1e-14
        up = np.einsum("qij,qi->qj", track.right.frame(S), n)[:, 2]
        assert up.min() > 0.0


def test_normal_is_upward_on_a_left_rail():
    curve, _ = arc_curve(name="left")
    s = SwitchSurface(curve, varying_sections(UNEVEN_S, curve="left"))
    rng = np.random.default_rng(0)
    seg, t, S = queries(rng, s, 200)
    n = s.normal(seg, t, S)
    assert np.einsum("qij,qi->qj", curve.frame(S), n)[:, 2].min() > 0.0


# ----------------------------------------------------------- broadcasting
def test_broadcasting_shapes():
    s = make()
    seg = np.array([0, 1, 2]).reshape(3, 1, 1)
    t = np.linspace(0, 1, 4).reshape(1, 4, 1)
    S = np.linspace(4, 20, 5)
    assert s.local_point(seg, t, S).shape == (3, 4, 5, 2)
    assert s.point(seg, t, S).shape == (3, 4, 5, 3)
    r_t, r_S = s.tangents(seg, t, S)
    assert r_t.shape == r_S.shape == (3, 4, 5, 3)
    assert s.normal(seg, t, S).shape == (3, 4, 5, 3)
    k, d = s.principal_curvatures(seg, t, S)
    assert k.shape == (3, 4, 5, 2) and d.shape == (3, 4, 5, 2, 3)
    assert s.point(1, 0.5, 10.0).shape == (3,)
    assert s.height(10.0, 0.0).shape == ()
    assert np.allclose(s.point(seg, t, S)[2, 1, 3], s.point(2, t[0, 1, 0], S[3]), atol=0, rtol=0)


def test_grid_equals_pointwise_evaluation():
    s = make()
    g = s.grid(n_t=5, n_S=7)
    seg = np.arange(3)[:, None, None]
    assert np.array_equal(g.points.shape, (3, 7, 5, 3))
    assert np.abs(g.points - s.point(seg, g.t[None, None, :], g.S[None, :, None])).max() < 1e-15
    assert np.abs(g.normals - s.normal(seg, g.t[None, None, :], g.S[None, :, None])).max() < 1e-15


def test_large_queries_are_chunked_consistently():
    s = make()
    rng = np.random.default_rng(0)
    seg, t, S = queries(rng, s, 3 * SwitchSurface.CHUNK + 17)
    whole = s.evaluate(seg, t, S)["point"]
    part = s.point(seg[-50:], t[-50:], S[-50:])
    assert np.array_equal(whole[-50:], part)


# ------------------------------------------------------------- properties
@settings(max_examples=25, deadline=None)
@given(seg=st.integers(0, 2), t=st.floats(0, 1), S=st.floats(3.0, 26.0),
       kind=st.sampled_from(["cubic", "pchip", "akima", "linear"]))
def test_property_joins_continuous_and_normal_orthogonal(seg, t, S, kind):
    s = _SURFACES[kind]
    r_t, r_S = s.tangents(seg, t, S)
    n = s.normal(seg, t, S)
    assert abs(n @ r_t) < 1e-14 and abs(n @ r_S) < 1e-14
    if seg < 2:
        assert np.abs(s.point(seg, 1.0, S) - s.point(seg + 1, 0.0, S)).max() < 1e-12


@settings(max_examples=25, deadline=None)
@given(k=st.integers(0, len(UNEVEN_S) - 1), seg=st.integers(0, 2), t=st.floats(0, 1),
       kind=st.sampled_from(["cubic", "pchip", "makima", "cubic-natural"]))
def test_property_passes_through_sections(k, seg, t, kind):
    s = _SURFACES[kind]
    sec = s.sections[k]
    y0, y1 = sec.segment_ends(seg)
    y = (1 - t) * y0 + t * y1
    assert np.abs(s.point(seg, t, sec.S) - s.curve.to_global(sec.S, y, sec(y))).max() < 1e-12


_SURFACES = {k: make(k) for k in ("cubic", "pchip", "akima", "linear", "makima", "cubic-natural")}
