"""Parts mode (switchsurf.parts) against independent truth.

- A held-out, literal and slow implementation of CONTACT's published scheme
  (the CONTACT user guide's description), written here with scipy's make_interp_spline, BSpline
  design matrices and PPoly.solve — none of the fast path's algorithms
  (banded fourth-difference system, Hermite power form, sub-sampled Newton).
- The raw slices: at each slice position the surface reproduces them.
- Uneven subsets of the shared sets: the default surface stays within the
  range of neighbouring slices.
- Finite differences for tangents; geometry for normals.
"""

import functools
import math
import warnings

import numpy as np
import pytest
from scipy import interpolate

import switchsurf as ss
from switchsurf.errors import DomainError, SurfaceError, SwitchSurfWarning
from switchsurf.io.slcs import surface_from_slices as from_slices
from switchsurf.surfaces.parts import PartsSurface
from switchsurf.surfaces.parts.build import sparse_intervals
from switchsurf.io.slcs import read_slices
from switchsurf.surfaces.parts import SliceSet

from contact_data import SETS, contact_dir, scale_for

# ===================================================================== reference


class ReferenceScheme:
    """The appendix, read literally. Slow; for a few hundred queries."""

    def __init__(self, sl, ds=0.5e-3):
        self.S = sl.S
        n = sl.n_slices
        F = sl.features
        here = ~np.isnan(F[:, :-1]) & ~np.isnan(F[:, 1:])
        L = np.array([max(F[k, p + 1] - F[k, p] for k in range(n) if here[k, p]) for p in range(sl.n_parts)])
        nseg = [math.ceil(L[p] / ds - 1e-9) for p in range(sl.n_parts)]
        start = np.concatenate([[0], np.cumsum(nseg)]).astype(int)
        self.N = start[-1] + 1
        self.coef = [dict() for _ in range(n)]           # slice -> {centre m: (y, z) coefficient}
        self.points = []
        for k in range(n):
            P = sl.profiles[k]
            s = np.concatenate([[0], np.cumsum(np.sqrt(np.sum(np.diff(P, axis=0) ** 2, axis=1)))])
            spl = interpolate.make_interp_spline(s, P, k=3)       # not-a-knot by default
            parts = [p for p in range(sl.n_parts) if here[k, p]]
            sj = []
            for p in parts:
                pts = np.linspace(F[k, p], F[k, p + 1], nseg[p] + 1)
                sj.extend(pts if not sj else pts[1:])
            j0, j1 = start[parts[0]], start[parts[-1] + 1]
            vals = spl(np.clip(sj, s[0], s[-1]))
            self.points.append((j0, j1, vals))
            vv = np.arange(j0, j1 + 1, dtype=float)
            fv = interpolate.make_interp_spline(vv, vals, k=3)
            t = np.arange(j0 - 3, j1 + 4, dtype=float)            # uniform, extended
            x = np.sort(np.concatenate([vv, [j0 + 0.5, j1 - 0.5]]))
            B = interpolate.BSpline.design_matrix(x, t, 3).toarray()
            c = np.linalg.solve(B, fv(x))
            for i in range(c.shape[0]):
                self.coef[k][j0 - 1 + i] = c[i]
        self.runs = {}
        for m in range(-1, self.N + 1):
            ks = [k for k in range(n) if m in self.coef[k]]
            runs, cur = [], []
            for k in ks:
                if cur and k != cur[-1] + 1:
                    runs.append(cur)
                    cur = []
                cur.append(k)
            if cur:
                runs.append(cur)
            self.runs[m] = [(r[0], r[-1], interpolate.make_interp_spline(self.S[r], np.array(
                [self.coef[k][m] for k in r]), k=3)) for r in runs if len(r) >= 4]

    def column(self, m, S):
        i = min(np.searchsorted(self.S, S, side="right") - 1, len(self.S) - 2)
        for k0, k1, f in self.runs.get(m, []):
            if k0 <= i < k1:
                return f(S)
        return None

    def curve_at(self, S):
        """(y, z) B-splines in v at S and the defined v segments."""
        c = {m: self.column(m, S) for m in range(-1, self.N + 1)}
        ok = [all(c[m] is not None for m in range(j - 1, j + 3)) for j in range(self.N - 1)]
        cc = np.array([c[m] if c[m] is not None else [0.0, 0.0] for m in range(-1, self.N + 1)])
        t = np.arange(-3, self.N + 3, dtype=float)
        return interpolate.BSpline(t, cc, 3, extrapolate=False), np.array(ok)

    def height(self, S, y):
        b, ok = self.curve_at(S)
        by = interpolate.BSpline(b.t, b.c[:, 0], 3, extrapolate=False)
        pp = interpolate.PPoly.from_spline(by)
        roots = [r for r in pp.solve(y, extrapolate=False) if np.isfinite(r)]
        roots = [r for r in sorted(roots) if 0 <= r <= self.N - 1 and ok[min(int(r), self.N - 2)]]
        if not roots:
            return np.nan
        return float(max(b(r)[1] for r in roots))          # the top of the section


@functools.cache
def _read(name):
    """The set, read once per test run (a SliceSet is immutable)."""
    return read_slices(contact_dir() / name, profile_scale=scale_for(name))


@functools.cache
def _reference(name):
    """The literal published scheme of a set, built once and shared by the tests against it."""
    return ReferenceScheme(_read(name))


def _queries(surf, n, rng):
    pts = surf.resampled[np.isfinite(surf.resampled[..., 0])]
    S = rng.uniform(surf.S_sections[0], surf.S_sections[-1], n)   # between the slices
    y = rng.uniform(pts[:, 0].min(), pts[:, 0].max(), n)
    return S, y


# ===================================================================== against the reference

@pytest.mark.parametrize("name", sorted(SETS))
def test_heights_agree_with_the_literal_published_scheme(name):
    sl = _read(name)
    surf = PartsSurface(sl, longitudinal="not-a-knot")
    ref = _reference(name)
    assert ref.N == surf.n_points
    rng = np.random.default_rng(6)
    S, y = _queries(surf, 120, rng)
    fast = surf.height(S, y)
    slow = np.array([ref.height(a, b) for a, b in zip(S, y)])
    both = np.isfinite(fast) & np.isfinite(slow)
    assert np.array_equal(np.isfinite(fast), np.isfinite(slow))
    assert both.sum() > 40
    assert np.max(np.abs(fast[both] - slow[both])) < 3e-6          # "a few micrometres"
    assert np.max(np.abs(fast[both] - slow[both])) < 1e-9          # in fact: round-off


@pytest.mark.parametrize("n_sub", [1, 4])
def test_height_index_bounds_hold_every_point_of_their_patch(n_sub):
    from switchsurf.surfaces.parts import build, roots

    patch = PartsSurface(_read("uk_interrupt_v1.slcs")).patch
    lo, hi = roots.patch_bounds(patch, n_sub)
    K, nj = patch.knots.size - 1, patch.n_points - 1
    assert lo.shape == hi.shape == (K * n_sub, nj)
    rng = np.random.default_rng(11)
    r, j = np.nonzero(np.isfinite(lo))
    pick = rng.choice(r.size, 4000, replace=False)
    r, j = np.repeat(r[pick], 6), np.repeat(j[pick], 6)
    tau, u = rng.uniform(0, 1, r.size), rng.uniform(0, 1, r.size)
    i, m = r // n_sub, r % n_sub
    S = patch.knots[i] + (m + tau) * np.diff(patch.knots)[i] / n_sub
    y = build.evaluate(patch, j + u, S)[:, 0]                 # sampled by the patch's own evaluation
    ok = np.isfinite(y)
    assert ok.mean() > 0.99
    assert np.all(lo[r, j][ok] <= y[ok] + 1e-15) and np.all(y[ok] <= hi[r, j][ok] + 1e-15)
    if n_sub > 1:                                             # shorter sub-pieces: tighter bounds
        lo1, hi1 = (np.repeat(b, n_sub, axis=0) for b in roots.patch_bounds(patch, 1))
        fin = np.isfinite(lo1)
        assert np.array_equal(fin, np.isfinite(lo))
        assert np.all(lo1[fin] <= lo[fin] + 1e-15) and np.all(hi[fin] <= hi1[fin] + 1e-15)
        assert (hi - lo)[fin].mean() < 0.6 * (hi1 - lo1)[fin].mean()


@pytest.mark.parametrize("name", ["uk_interrupt_v1.slcs", "cross+wing.slcs"])
def test_points_agree_with_the_literal_published_scheme(name):
    sl = _read(name)
    surf = PartsSurface(sl, longitudinal="not-a-knot")
    ref = _reference(name)
    rng = np.random.default_rng(1)
    for S in rng.uniform(surf.S_sections[0], surf.S_sections[-1], 5):
        b, ok = ref.curve_at(S)
        v = rng.uniform(0, surf.n_points - 1, 40)
        fast = surf.local_point_v(v, np.full_like(v, S))
        slow = b(v)
        okv = ok[np.minimum(v.astype(int), surf.n_points - 2)]
        assert np.array_equal(np.isfinite(fast[:, 0]), okv)
        np.testing.assert_allclose(fast[okv], slow[okv], rtol=0, atol=1e-11)


@pytest.mark.parametrize("name", sorted(SETS))
def test_resampling_matches_the_reference(name):
    sl = _read(name)
    surf = PartsSurface(sl, longitudinal="not-a-knot")
    ref = _reference(name)
    for k, (j0, j1, vals) in enumerate(ref.points):
        assert (surf.patch.resampling.j0[k], surf.patch.resampling.j1[k]) == (j0, j1)
        np.testing.assert_allclose(surf.resampled[k, j0:j1 + 1], vals, rtol=0, atol=1e-12)


# ===================================================================== reproducing the slices

#: Largest distance (mm) from a raw slice point to the surface at its slice, per set,
#: as measured (the issue's bound is 0.06 mm).
DEVIATION_MM = {
    "cross_nose.slcs": 0.003,
    "wing_rail.slcs": 0.003,
    "cross+wing.slcs": 0.001,
    "uk_interrupt_v1.slcs": 0.006,
    "uk_interrupt_v2.slcs": 0.005,
}


@pytest.mark.parametrize("name", sorted(SETS))
def test_surface_reproduces_every_raw_slice(name):
    surf = from_slices(_read(name))
    dev = max(surf.slice_deviation(k) for k in range(surf.slices.n_slices)) * 1000
    assert dev < 0.06
    assert dev < DEVIATION_MM[name]


def _brute_distance(pts, poly):
    """Point-to-polyline distance by measuring every segment (the definition)."""
    a, b = poly[:-1], poly[1:]
    ab = b - a
    L2 = np.sum(ab * ab, axis=1)
    L2[L2 == 0] = 1.0
    p = pts[:, None, :]
    t = np.clip(np.sum((p - a) * ab, axis=-1) / L2, 0.0, 1.0)
    return np.sqrt(np.min(np.sum((p - (a + t[..., None] * ab)) ** 2, axis=-1), axis=1))


def test_slice_deviation_measures_the_distance_to_every_segment():
    from switchsurf.surfaces.parts.surface import _point_polyline_distance

    rng = np.random.default_rng(4)
    walk = np.cumsum(rng.normal(size=(300, 2)), axis=0)           # crossing, uneven polyline
    pts = rng.uniform(walk.min(axis=0), walk.max(axis=0), (1500, 2))
    np.testing.assert_array_equal(_point_polyline_distance(pts, walk), _brute_distance(pts, walk))
    surf = from_slices(_read("cross_nose.slcs"))
    k = 4
    v = np.linspace(surf.patch.resampling.j0[k], surf.patch.resampling.j1[k], (surf.patch.resampling.j1[k] - surf.patch.resampling.j0[k]) * 8 + 1)
    curve = surf.local_point_v(v, np.full(v.shape, surf.slices.S[k]))
    raw = surf.slices.profiles[k]
    assert surf.slice_deviation(k) == np.max(_brute_distance(raw, curve))


@pytest.mark.parametrize("name", sorted(SETS))
def test_at_slice_positions_the_surface_passes_through_the_resampled_points(name):
    surf = from_slices(_read(name))
    v = np.arange(surf.n_points, dtype=float)
    for k in range(surf.slices.n_slices):
        got = surf.local_point_v(v, np.full_like(v, surf.slices.S[k]))
        want = surf.resampled[k]
        ok = np.isfinite(want[:, 0])
        np.testing.assert_allclose(got[ok], want[ok], rtol=0, atol=1e-12)


def test_uk_interruption_parts_absent_before_the_nose():
    surf = from_slices(_read("uk_interrupt_v1.slcs"))
    S_nose = surf.slices.S[7]
    p = surf.local_point([0, 0, 5, 5], 0.5, [S_nose - 1e-3, S_nose + 1e-3, S_nose - 1e-3, S_nose + 1e-3])
    assert np.isnan(p[0]).all() and np.isfinite(p[1]).all() and np.isfinite(p[2:]).all()
    # heights where only the wing rail is present
    j = surf.v_start[5] + 30                     # on the wing rail's top
    y_wing, z_wing = surf.resampled[2, j]
    assert surf.height(surf.slices.S[2], y_wing) == pytest.approx(z_wing, abs=1e-12)
    assert np.isnan(surf.height(surf.slices.S[2], surf.resampled[10, surf.v_start[2], 0]))


# ===================================================================== no overshoot

UNEVEN = {   # subsets of the shared sets with one interval > 10 x its neighbour
    "uk_interrupt_v1.slcs": [0, 1, 2, 6, 7, 8, 9, 10],     # 33, 33, 133, 5, 5, 5, 5 mm
    "uk_interrupt_v2.slcs": [0, 1, 2, 3, 8, 9, 10, 11, 12],
    "cross+wing.slcs": [0, 1, 2, 3, 13, 14, 15, 16],         # 20, 20, 20, 260, 40, 40, 40 mm
    "cross_nose.slcs": [0, 1, 2, 3, 15, 16, 17, 18],         # 10, 10, 10, 120, 10, 10, 10 mm
    "wing_rail.slcs": [0, 1, 2, 3, 4, 17, 18, 19, 20],
}


def _excursion(surf):
    """Largest excursion (m) of the surface beyond the range of the two neighbouring slices.

    Measured along the material lines v = const (the resampled points): between
    S_k and S_k+1 both y(S, v) and z(S, v) must stay within the range of the
    two slices' values. (Heights at a fixed y are no measure of overshoot: a
    wing rail that moves sideways legitimately puts a flank between two tops.)
    """
    S = surf.slices.S
    v = np.arange(surf.n_points, dtype=float)
    worst = 0.0
    for k in range(S.size - 1):
        a, b = surf.resampled[k], surf.resampled[k + 1]
        lo, hi = np.fmin(a, b), np.fmax(a, b)
        both = np.isfinite(a[:, 0]) & np.isfinite(b[:, 0])
        for s in np.linspace(S[k], S[k + 1], 41)[1:-1]:
            p = surf.local_point_v(v, np.full_like(v, s))
            ok = both & np.isfinite(p[:, 0])
            ex = np.maximum(p[ok] - hi[ok], lo[ok] - p[ok])
            worst = max(worst, float(ex.max(initial=0.0)))
    return worst


@pytest.mark.parametrize("name", sorted(UNEVEN))
def test_default_surface_stays_within_neighbouring_slices_on_uneven_subsets(name):
    sub = _read(name).subset(UNEVEN[name])
    assert sparse_intervals(sub.S, 10.0).size >= 1
    with pytest.warns(SwitchSurfWarning, match="adaptive"):
        surf = from_slices(sub)
    assert surf.longitudinal == "adaptive"
    assert _excursion(surf) < 1e-3
    # heights stay defined wherever both neighbouring slices have them (and the same parts)
    S = surf.slices.S
    for k in range(S.size - 1):
        if not np.array_equal(surf.slices.present[k], surf.slices.present[k + 1]):
            continue
        ys = np.linspace(-0.08, 0.04, 200)
        ha, hb = surf.height(S[k], ys), surf.height(S[k + 1], ys)
        mid = surf.height(0.5 * (S[k] + S[k + 1]), ys)
        both = np.isfinite(ha) & np.isfinite(hb)
        inner = both & np.r_[False, both[:-1]] & np.r_[both[1:], False]
        assert np.mean(np.isfinite(mid[inner])) > 0.97


def test_published_scheme_overshoots_on_a_sparse_stretch_and_the_default_does_not():
    # the UK slices with the dense nose slices 5 mm apart and one stretch of 2 m
    sl = _read("uk_interrupt_v1.slcs").subset(range(7, 20))
    S = sl.S.copy()
    S[6:] += 2.0
    sl = sl.moved(S)
    published = from_slices(sl, longitudinal="not-a-knot")
    with pytest.warns(SwitchSurfWarning):
        default = from_slices(sl)
    e_pub, e_def = _excursion(published), _excursion(default)
    assert e_pub > 0.01            # more than 10 mm outside the slices
    assert e_def < 1e-3


def test_adaptive_scheme_is_local():
    # UK nose slices 5 mm apart, one stretch of 2 m in the middle
    sl = _read("uk_interrupt_v1.slcs").subset(range(7, 20))
    S = sl.S.copy()
    S[6:] += 2.0
    with pytest.warns(SwitchSurfWarning):
        surf = from_slices(sl.moved(S))
    assert surf.sparse.tolist() == [5]
    # away from the sparse interval (intervals 0-3 and 7-11) every coefficient
    # column is the published not-a-knot spline of its dense run alone
    rng = np.random.default_rng(3)
    for lo, hi, beside in ((0, 5, 4), (6, 12, 6)):            # nodes lo..hi; interval `beside` touches it
        cols = interpolate.CubicSpline(S[lo:hi + 1], surf.patch.lateral[lo:hi + 1], bc_type="not-a-knot")
        for i in range(lo, hi):
            if i == beside:
                continue
            s = rng.uniform(S[i], S[i + 1], 6)
            v = rng.uniform(0, surf.n_points - 1, 6)
            j = np.minimum(v.astype(int), surf.n_points - 2)
            c = cols(s)                                        # (6, M, 2)
            w = np.stack([(1 - (v - j)) ** 3, 3 * (v - j) ** 3 - 6 * (v - j) ** 2 + 4,
                          -3 * (v - j) ** 3 + 3 * (v - j) ** 2 + 3 * (v - j) + 1, (v - j) ** 3], 1) / 6
            want = np.einsum("qb,qbc->qc", w, c[np.arange(6)[:, None], j[:, None] + np.arange(4)])
            got = surf.local_point_v(v, s)
            np.testing.assert_allclose(got, want, rtol=0, atol=1e-12)


def test_ordinary_dense_spacing_keeps_the_published_scheme():
    sl = _read("uk_interrupt_v1.slcs")            # spacing ratio 33.2 / 5.0 = 6.65
    h = np.diff(sl.S)
    assert 6.5 < np.max(h[1:] / h[:-1]) < 7 or 6.5 < np.max(h[:-1] / h[1:]) < 7
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        surf = from_slices(sl)
    assert surf.longitudinal == "not-a-knot"


def test_published_mode_refuses_short_runs_and_default_reports_them():
    sl = _read("uk_interrupt_v1.slcs").subset([0, 1, 2, 3, 4, 5, 6, 7, 8, 9])   # nose in 3 slices
    with pytest.raises(SurfaceError, match="only 3 consecutive slices"):
        from_slices(sl, longitudinal="not-a-knot")
    with pytest.warns(SwitchSurfWarning, match="too short for a not-a-knot"):
        surf = from_slices(sl)
    assert np.isfinite(surf.local_point(0, 0.5, sl.S[8]))[0]


def test_approximating_option_stays_in_the_hull_of_the_slices():
    sl = _read("wing_rail.slcs")
    surf = from_slices(sl, approximate=True)
    assert surf.approximate
    assert _excursion(surf) < 1e-4
    mid = surf.local_point(1, 0.5, sl.S[10])
    exact = from_slices(sl).local_point(1, 0.5, sl.S[10])
    assert np.all(np.abs(mid - exact) < 1e-3)


# ===================================================================== public face

@pytest.fixture(scope="module")
def nose():
    return from_slices(contact_dir() / "cross_nose.slcs")


def test_public_face_shapes_and_broadcasting(nose):
    assert nose.n_segments == 4 and (nose.S_sections[0], nose.S_sections[-1]) == pytest.approx((-0.1, 0.1))
    # ends="sweep": S_range covers the blend zones (one slice spacing, 10 mm) and the reference line beyond
    assert nose.S_range == pytest.approx((-0.1 - 0.01 - 1.0, 0.1 + 0.01 + 1.0))
    t = np.linspace(0, 1, 5)
    S = np.array([-0.05, 0.0, 0.05])[:, None]
    assert nose.local_point(2, t, S).shape == (3, 5, 2)
    assert nose.point(2, t, S).shape == (3, 5, 3)
    r_t, r_S = nose.tangents(2, t, S)
    assert r_t.shape == r_S.shape == (3, 5, 3)
    assert nose.normal(2, t, S).shape == (3, 5, 3)
    assert nose.height(S, np.linspace(-0.03, 0.0, 4)).shape == (3, 4)
    # without a curve: straight reference line, S = X, frame = identity
    p = nose.point(1, 0.3, 0.02)
    np.testing.assert_allclose(p, [0.02, *nose.local_point(1, 0.3, 0.02)], rtol=0, atol=1e-15)


def test_parts_join_continuously(nose):
    S = np.linspace(-0.1, 0.1, 9)
    for p in range(nose.n_segments - 1):
        np.testing.assert_allclose(nose.local_point(p, 1.0, S), nose.local_point(p + 1, 0.0, S), atol=1e-15)


def test_tangents_by_finite_differences(nose):
    S, t, h = 0.013, 0.37, 1e-6
    for p in range(nose.n_segments):
        r_t, r_S = nose.tangents(p, t, S)
        fd_t = (nose.point(p, t + h, S) - nose.point(p, t - h, S)) / (2 * h)
        fd_S = (nose.point(p, t, S + h) - nose.point(p, t, S - h)) / (2 * h)
        np.testing.assert_allclose(r_t, fd_t, rtol=1e-6, atol=1e-9)
        np.testing.assert_allclose(r_S, fd_S, rtol=1e-6, atol=1e-9)


def test_normals_unit_perpendicular_and_away_from_the_material(nose):
    t = np.linspace(0.05, 0.95, 7)
    for p in range(nose.n_segments):
        n = nose.normal(p, t, 0.03)
        r_t, r_S = nose.tangents(p, t, 0.03)
        np.testing.assert_allclose(np.linalg.norm(n, axis=-1), 1, atol=1e-12)
        assert np.max(np.abs(np.sum(n * r_t, -1))) < 1e-12 and np.max(np.abs(np.sum(n * r_S, -1))) < 1e-12
    # the running surface on top of the nose faces up; the gauge face (part 0) faces the track centre (+y)
    # parts of the nose: 0 flank on the track-centre side, 1 top (rising 1:10), 2 far flank, 3 floor
    top = nose.normal(1, 0.5, 0.0)
    np.testing.assert_allclose(top, [-0.1, 0, 1] / np.sqrt(1.01), atol=1e-9)
    assert nose.normal(0, 0.5, 0.0)[1] > 0.98 and nose.normal(2, 0.5, 0.0)[1] < -0.98
    left = from_slices(read_slices(contact_dir() / "cross_nose.slcs", side="left"))
    assert left.normal(1, 0.5, 0.0)[2] > 0.99 and left.normal(0, 0.5, 0.0)[1] < -0.98


def test_height_inverts_local_point(nose):
    t = np.linspace(0.1, 0.9, 9)
    for p in (1, 2, 3):
        yz = nose.local_point(p, t, 0.04)
        np.testing.assert_allclose(nose.height(0.04, yz[:, 0]), yz[:, 1], rtol=0, atol=1e-12)


def test_with_a_track_curve():
    sl = read_slices(contact_dir() / "wing_rail.slcs")
    S = np.linspace(-1.0, 1.0, 41)
    R = 50.0
    psi = S / R
    curve = ss.TrackCurve(S, R * np.sin(psi), R * (1 - np.cos(psi)), 0 * S, 0 * S + 0.02, 0 * S, psi)
    surf = from_slices(sl, curve=curve)
    local = from_slices(sl)
    t, s = 0.4, 0.11
    yz = local.local_point(2, t, s)
    np.testing.assert_allclose(surf.point(2, t, s), curve.to_global(s, yz[0], yz[1]), atol=1e-13)
    h = 1e-6
    r_t, r_S = surf.tangents(2, t, s)
    fd = (surf.point(2, t, s + h) - surf.point(2, t, s - h)) / (2 * h)
    np.testing.assert_allclose(r_S, fd, rtol=1e-6, atol=1e-9)


def test_ends_sweep_and_error(nose):
    far = nose.local_point(2, 0.5, 0.5)
    np.testing.assert_allclose(far, nose.local_point(2, 0.5, 0.1), atol=1e-15)
    assert np.allclose(nose.tangents(2, 0.5, 0.5)[1], [1, 0, 0])
    strict = from_slices(contact_dir() / "cross_nose.slcs", ends="error")
    with pytest.raises(DomainError, match="outside the slices"):
        strict.height(0.2, 0.0)


@pytest.mark.parametrize("call, words", [
    (lambda s: s.local_point(4, 0.5, 0.0), "outside 0..3"),
    (lambda s: s.local_point(1, 1.5, 0.0), "t must lie"),
    (lambda s: s.local_point(1.5, 0.5, 0.0), "whole number"),
])
def test_bad_queries(nose, call, words):
    with pytest.raises(DomainError, match=words):
        call(nose)


def test_bad_construction():
    sl = read_slices(contact_dir() / "cross_nose.slcs")
    with pytest.raises(SurfaceError, match="unknown longitudinal"):
        PartsSurface(sl, longitudinal="cubic")
    with pytest.raises(SurfaceError, match="SliceSet"):
        PartsSurface("cross_nose.slcs")
    with pytest.raises(SurfaceError, match="at least two"):
        PartsSurface(sl.subset([0]))
    with pytest.raises(SurfaceError, match="ds"):
        PartsSurface(sl, ds=0)


def test_segment_counts_follow_the_published_rule():
    # a part exactly 20 ds long gets 20 segments, not 21
    a = np.linspace(0, 0.02, 41)
    prof = np.stack([-a, 0 * a], 1)
    sl = SliceSet.from_arrays([0, 1, 2, 3], [prof] * 4, [[0.0, 0.010]] * 4)
    assert from_slices(sl).nseg.tolist() == [20]
    sl = SliceSet.from_arrays([0, 1, 2, 3], [prof] * 4, [[0.0, 0.0101]] * 4)
    assert from_slices(sl).nseg.tolist() == [21]
