"""CONTACT's profile smoothing (``ismooth = 0``): switchsurf.smoothing.

Truth:
- a slow literal reading of the penalised least-squares problem
  min Σ w_i (f(s_i) − d_i)² + λ ∫ f''² over natural cubic splines with knots at
  the data, its energy built column by column from scipy's natural
  ``CubicSpline`` and integrated exactly (Gauss–Legendre), solved densely;
  and ``scipy.interpolate.make_smoothing_spline`` (same λ convention:
  Σ w (y − g)² + λ ∫ g''²);
- the limits λ → 0 (interpolation) and λ → ∞ (the weighted least-squares line
  of each section);
- CONTACT's own results in its test bank (repository eve70a/CONTACT,
  ``testbank/testbank.inp`` and ``testbank/testbank.ref_out``): the kinks it
  lists for case 28 and the "profile spline deviates up to … mm from input
  profile" it prints for cases 27, 28, 31 and 32 (and does not print, so
  ≤ 0.1 mm, for cases 22 and 30).
"""

import math
import warnings

import numpy as np
import pytest
from scipy.interpolate import CubicSpline, make_smoothing_spline

from switchsurf.errors import ProfileError
from switchsurf.io.miniprof import read_ban
from switchsurf.smoothing import KINK_WEIGHT, find_kinks, smooth_profile, smooth_section, turning_angles

MEASURED = "data/contact/measured"


# ----------------------------------------------------------------------------- references

def literal_smoothing(s, d, lam, w):
    """Values at the knots of argmin Σ w (f(s_i) − d_i)² + λ ∫ f''² over natural cubic splines on s.

    The spline with knot values v is Σ v_j N_j, N_j scipy's natural cubic spline
    through the unit vector e_j; ∫ f''² = vᵀ K v with K_jk = ∫ N_j'' N_k'',
    integrated exactly per interval (N'' is linear: 2-point Gauss–Legendre is
    exact). The minimiser solves (W + λ K) v = W d.
    """
    m = s.size
    basis = [CubicSpline(s, np.eye(m)[j], bc_type="natural").derivative(2) for j in range(m)]
    g, gw = np.polynomial.legendre.leggauss(2)
    mid, half = 0.5 * (s[1:] + s[:-1]), 0.5 * np.diff(s)
    x = (mid[:, None] + half[:, None] * g[None]).ravel()
    q = (half[:, None] * gw[None]).ravel()
    B = np.array([b(x) for b in basis])                  # (m, quadrature points)
    K = (B * q) @ B.T
    W = np.diag(w)
    return np.linalg.solve(W + lam * K, W @ d)


def chord(y, z):
    return np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])


def noisy_arc(n=80, seed=3):
    """A 40 mm arc of radius 300 mm with 10 µm noise and 0.01 mm quantisation, points 0.5 mm apart."""
    rng = np.random.default_rng(seed)
    t = np.linspace(-20.0, 20.0, n)
    y = t + 0.05 * rng.standard_normal(n)
    y.sort()
    z = 300.0 - np.sqrt(300.0 ** 2 - y ** 2) + 0.01 * rng.standard_normal(n)
    return np.round(y, 2), np.round(z, 2)


# ----------------------------------------------------------------------------- (a) the minimisation

@pytest.mark.parametrize("lam", [1e-3, 0.1, 10.0])
def test_one_section_against_the_literal_minimiser_and_scipy(lam):
    y, z = noisy_arc()
    assert find_kinks(y, z).tolist() == [0, y.size - 1]          # a smooth arc: one section
    s = chord(y, z)
    ys, zs = smooth_profile(y, z, lam)
    for got, d in ((ys, y), (zs, z)):
        slow = literal_smoothing(s, d, lam, np.ones(s.size))
        assert np.abs(got - slow).max() < 1e-9
        assert np.abs(got - make_smoothing_spline(s, d, lam=lam)(s)).max() < 1e-9


def test_weighted_section_against_the_literal_minimiser():
    """Unequal weights (CONTACT's ×100 at kinks) enter as w_i in the data term."""
    y, z = noisy_arc(40, seed=5)
    s = chord(y, z)
    w = np.ones(s.size)
    w[[0, 17, -1]] = KINK_WEIGHT
    got = smooth_section(s, np.stack([y, z], 1), 0.5, w)
    for j, d in enumerate((y, z)):
        assert np.abs(got[:, j] - literal_smoothing(s, d, 0.5, w)).max() < 1e-9
        assert np.abs(got[:, j] - make_smoothing_spline(s, d, w=w, lam=0.5)(s)).max() < 1e-9


def corner(noise=0.005, seed=7):
    """A flat top meeting a 1:1 flank at a sharp corner (90° turn), with noise; the corner is point 40."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 20.0, 41)
    y = np.concatenate([-20.0 + t, (t[1:] / math.sqrt(2.0))])
    z = np.concatenate([np.zeros(41), t[1:] / math.sqrt(2.0)])
    y, z = y + noise * rng.standard_normal(y.size), z + noise * rng.standard_normal(z.size)
    y[40], z[40] = 0.0, 0.0
    return y, z


def test_sections_split_at_kinks_each_its_own_minimiser():
    """Two sections meeting at the kink, each the literal minimiser with the kink weighted 100."""
    y, z = corner()
    br = find_kinks(y, z)
    assert br.tolist() == [0, 40, y.size - 1]
    ys, zs = smooth_profile(y, z, 1.0)
    s = chord(y, z)
    w = np.ones(y.size)
    w[40] = KINK_WEIGHT
    for got, d in ((ys, y), (zs, z)):
        first = literal_smoothing(s[:41], d[:41], 1.0, w[:41])
        second = literal_smoothing(s[40:], d[40:], 1.0, w[40:])
        assert np.abs(got[:40] - first[:40]).max() < 1e-9
        assert np.abs(got[40:] - second).max() < 1e-9        # the kink's value is the later section's
        assert abs(first[-1] - second[0]) < 1e-3             # the two sections nearly agree there (×100)


def test_result_does_not_depend_on_the_frame():
    """Smoothing each coordinate in chord length commutes with rotations and mirrorings."""
    y, z = noisy_arc()
    c, s_ = math.cos(0.7), math.sin(0.7)
    yr, zr = c * y - s_ * z, s_ * y + c * z
    a, b = smooth_profile(y, z, 0.3)
    ar, br = smooth_profile(-yr, zr, 0.3)
    assert np.abs(-ar - (c * a - s_ * b)).max() < 1e-9 and np.abs(br - (s_ * a + c * b)).max() < 1e-9


# ----------------------------------------------------------------------------- (b) the limits

def test_lambda_zero_interpolates():
    y, z = noisy_arc()
    ys, zs = smooth_profile(y, z, 0.0)
    assert np.array_equal(ys, y) and np.array_equal(zs, z)
    ys, zs = smooth_profile(y, z, 1e-10)                       # CONTACT's threshold: still interpolation
    assert np.array_equal(ys, y) and np.array_equal(zs, z)
    ys, zs = smooth_profile(y, z, 1e-8)                        # just above it: almost the data
    assert np.abs(ys - y).max() < 1e-5 and np.abs(zs - z).max() < 1e-5


def test_lambda_infinite_is_the_weighted_least_squares_line_of_each_section():
    y, z = corner()
    s = chord(y, z)
    ys, zs = smooth_profile(y, z, 1e12)
    w = np.ones(y.size)
    w[40] = KINK_WEIGHT
    for lo, hi, kept in ((0, 40, slice(0, 40)), (40, y.size - 1, slice(40, None))):   # the kink: section 2
        idx = np.arange(lo, hi + 1)
        X = np.stack([np.ones(idx.size), s[idx]], 1) * np.sqrt(w[idx])[:, None]
        for got, d in ((ys, y), (zs, z)):
            coef = np.linalg.lstsq(X, d[idx] * np.sqrt(w[idx]), rcond=None)[0]
            line = coef[0] + coef[1] * s
            assert np.abs(got[kept] - line[kept]).max() < 1e-6


# ----------------------------------------------------------------------------- (c) kinks

def test_a_sharp_corner_is_kept():
    """Split at the kink, the corner stays within a micrometre; one section would round it by 0.1 mm."""
    y, z = corner()
    ys, zs = smooth_profile(y, z, 10.0)
    assert math.hypot(ys[40], zs[40]) < 2e-3                      # noise 5 µm, weight 100
    rounded = smooth_section(chord(y, z), np.stack([y, z], 1), 10.0, np.ones(y.size))
    assert math.hypot(*rounded[40]) > 0.1
    # the turn at the corner survives: still about 45° + 45° = 90°
    assert abs(abs(turning_angles(ys, zs)[40]) - math.pi / 4) < 0.05


def test_kink_rule_neighbours_and_extra_break():
    """A sharp turn is a kink only where its neighbours within the width are straight; a kink two points
    after a break adds the point between them."""
    y, z = corner(noise=0.0)
    assert find_kinks(y, z).tolist() == [0, 40, 80]
    assert find_kinks(y, z, high=math.pi).tolist() == [0, 80]        # high = π: no kinks
    # a second corner 3 points on (1.5 mm, inside the 2 mm window): neither is a kink ...
    y2, z2 = y.copy(), z.copy()
    z2[43:] += 10.0 * (y2[43:] - y2[43])
    assert find_kinks(y2, z2).tolist() == [0, 80]
    # ... unless the window is 0 (CONTACT's KNKWID = 0), and two points apart adds the one between
    z3 = z.copy()
    z3[42:] += 10.0 * (y[42:] - y[42])
    assert find_kinks(y, z3, width=0.0).tolist() == [0, 40, 41, 42, 80]


def test_bad_arguments_are_refused():
    y, z = noisy_arc()
    with pytest.raises(ProfileError, match="lam"):
        smooth_profile(y, z, -1.0, path="x.ban")
    with pytest.raises(ProfileError, match="x.ban"):
        smooth_profile(y, z, float("nan"), path="x.ban")
    with pytest.raises(ProfileError, match="one place"):
        smooth_profile(np.r_[y[:3], y[2], y[3:]], np.r_[z[:3], z[2], z[3:]], 0.1)
    with pytest.raises(ProfileError, match="one length"):
        smooth_profile(y, z[:-1], 0.1)


# ----------------------------------------------------------------------------- (d) CONTACT's own results

def contact_points(shared, name, wheel):
    """A test-bank file in the orientation CONTACT smooths it: mirrored as the case asks, a rail's y
    ascending and a wheel's descending (its check_inversion)."""
    path = shared / MEASURED / name
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        p = read_ban(path, mirror_y=not wheel, mirror_z=not wheel)
    y, z = np.asarray(p.y, float), np.asarray(p.z, float)
    if (y[0] > y[-1]) != wheel:
        y, z = y[::-1], z[::-1]
    return y, z


def contact_deviation(y, z, lam, width=2.0, k=10):
    """CONTACT's check of its spline (m_spline_make.f90, spline_check_deviation): the largest distance
    between the smoothed curve — per section the natural cubic through the section's smoothed values in
    the input's chord length — and the input polyline, at k points per segment."""
    s = chord(y, z)
    br = find_kinks(y, z, width=width)
    w = np.ones(y.size)
    w[br[1:-1]] = KINK_WEIGHT
    worst = 0.0
    for a, b in zip(br[:-1], br[1:]):
        vals = smooth_section(s[a:b + 1], np.stack([y[a:b + 1], z[a:b + 1]], 1), lam, w[a:b + 1])
        t = (s[a:b, None] + np.arange(k + 1)[None] / k * np.diff(s[a:b + 1])[:, None]).ravel()
        curve = CubicSpline(s[a:b + 1], vals, bc_type="natural")(t) if b - a > 1 else None
        lin = np.stack([np.interp(t, s, y), np.interp(t, s, z)], 1)
        worst = max(worst, 0.0 if curve is None else float(np.hypot(*(curve - lin).T).max()))
    return worst


#: (case, file, wheel?, λ from testbank.inp, KNKWID, the printed deviation in mm or None for "not
#: printed", i.e. at most 0.1 mm). testbank.ref_out: the line "WARNING: profile spline deviates up to
#: X mm from input profile" after "reading rail/wheel profile" in the case's block.
DEVIATIONS = [
    (22, "avg_HR.BAN", False, 10.0, 2.0, None),               # .inp case 22: 'avg_HR.BAN' 1 1. 10.0 0 1
    (22, "avg_wheel.whl", True, 10.0, 2.0, None),             # 'avg_wheel.whl' 0 1. 10.0 0 1
    (27, "rail_left_iter288.ban", False, 0.1, 2.0, 0.151),    # "deviates up to  0.151 mm" (rail)
    (27, "whl_left_iter288.whl", True, 10.0, 2.0, 0.184),     # "deviates up to  0.184 mm" (wheel)
    (28, "rail_left_iter288.ban", False, 0.1, 0.0, 0.112),    # KNKWID 0.0: "deviates up to  0.112 mm"
    (28, "whl_left_iter288.whl", True, 10.0, 0.0, 0.184),
    (30, "guard_rail_test.ban", False, 0.1, 2.0, None),       # 'guard_rail_test.ban' 1 1.00 0.100 1 1
    (31, "Car7216_0001r.whl", True, 10.0, 2.0, 0.547),        # "deviates up to  0.547 mm"
    (32, "Car7358_0001r.whl", True, 10.0, 2.0, 0.245),        # "deviates up to  0.245 mm"
]


@pytest.mark.parametrize("case, name, wheel, lam, width, printed", DEVIATIONS)
def test_spline_deviation_as_contact_prints_it(shared, case, name, wheel, lam, width, printed):
    y, z = contact_points(shared, name, wheel)
    dev = contact_deviation(y, z, lam, width)
    if printed is None:
        assert dev <= 0.1
    else:
        assert abs(dev - printed) <= 0.0005 + 1e-6                # printed to 3 decimals


def test_kinks_of_case_28_as_contact_lists_them(shared):
    """testbank.ref_out case 28 (rail_left_iter288.ban, KNKWID 0): "Kink in rail profile at (y, z)
    (ip= i)" for ip 31, 32, 89, 91, 92, 94, 95, 98 and "adding additional break at ip= 90" and "ip= 93";
    no kinks printed for case 27 (KNKWID 2.0)."""
    y, z = contact_points(shared, "rail_left_iter288.ban", wheel=False)
    br = find_kinks(y, z, width=0.0)
    assert (br + 1).tolist() == [1, 31, 32, 89, 90, 91, 92, 93, 94, 95, 98, y.size]
    printed = {31: (-36.00, 31.10), 32: (-35.49, 31.18), 89: (-30.38, 16.61), 91: (-30.10, 16.07),
               92: (-29.82, 15.99), 94: (-29.78, 15.63), 95: (-30.03, 15.44), 98: (-29.95, 15.13)}
    for ip, (py, pz) in printed.items():
        assert abs(y[ip - 1] - py) <= 0.005 and abs(z[ip - 1] - pz) <= 0.005
    assert find_kinks(y, z).tolist() == [0, y.size - 1]


# ----------------------------------------------------------------------------- SliceSet(smooth=)

def test_slice_set_smooths_every_profile_and_moves_its_features():
    from switchsurf.surfaces.parts import SliceSet

    y, z = noisy_arc()
    raw = np.stack([-y, -z], 1) / 1000.0                       # a right rail in the track frame (m)
    s_raw = chord(raw[:, 0], raw[:, 1])
    feats = np.array([[0.0, s_raw[30], 0.5 * (s_raw[50] + s_raw[51]), np.inf]] * 2)
    sl = SliceSet.from_arrays([0.0, 1.0], [raw, raw * [1.0, 1.001]], feats, side="right", smooth=0.1)
    assert sl.smooth == 0.1
    for k, p in enumerate((raw, raw * [1.0, 1.001])):
        ys, zs = smooth_profile(p[:, 0] * 1000.0, p[:, 1] * 1000.0, 0.1)
        assert np.abs(sl.profiles[k] - np.stack([ys, zs], 1) / 1000.0).max() < 1e-15
    q = sl.profiles[0]
    s_new = chord(q[:, 0], q[:, 1])
    assert abs(sl.features[0, 1] - s_new[30]) < 1e-15                        # a feature at a point stays there
    assert abs(sl.features[0, 2] - 0.5 * (s_new[50] + s_new[51])) < 1e-12    # mid-segment stays mid-segment
    assert abs(sl.features[0, 3] - s_new[-1]) < 1e-15                        # the end is the smoothed end
    assert not np.allclose(s_new[-1], s_raw[-1], rtol=1e-4, atol=0)          # the noise is gone: shorter
    plain = SliceSet.from_arrays([0.0, 1.0], [raw, raw], feats, side="right")
    assert plain.smooth is None and np.array_equal(plain.profiles[0], raw)
    assert SliceSet.from_arrays([0.0, 1.0], [raw, raw], feats, smooth=0.0).smooth is None
    assert sl.moved([0.0, 2.0]).smooth == 0.1 and np.array_equal(sl.moved([0.0, 2.0]).profiles[0], q)


def test_slice_set_refuses_a_bad_smooth():
    from switchsurf.surfaces.parts import SliceSet

    y, z = noisy_arc()
    raw = np.stack([-y, -z], 1) / 1000.0
    with pytest.raises(ProfileError, match="smooth"):
        SliceSet.from_arrays([0.0, 1.0], [raw, raw], smooth=-0.1)
    with pytest.raises(ProfileError, match="smooth"):
        SliceSet.from_arrays([0.0, 1.0], [raw, raw], smooth="0.1")


def test_kink_options_reach_the_kink_rule():
    y, z = corner(noise=0.0)
    z[42:] += 10.0 * (y[42:] - y[42])                       # two sharp turns 1 mm apart
    a = smooth_profile(y, z, 1.0)                            # 2 mm window: no kinks, one section
    one = smooth_section(chord(y, z), np.stack([y, z], 1), 1.0, np.ones(y.size))
    assert np.abs(np.stack(a, 1) - one).max() < 1e-12
    b = smooth_profile(y, z, 1.0, kink_width=0.0)           # KNKWID 0: both corners kept
    assert math.hypot(b[0][40], b[1][40]) < 1e-3
    c = smooth_profile(y, z, 1.0, kink_high=math.pi)        # no kink can exceed π
    assert np.abs(np.stack(c, 1) - one).max() < 1e-12
    with pytest.raises(ProfileError, match="kink_width"):
        smooth_profile(y, z, 1.0, kink_width=-1.0)


@pytest.mark.parametrize("name, wheel, lam", [("rail_left_iter288.ban", False, 0.1), ("avg_HR.BAN", False, 10.0),
                                              ("whl_left_iter288.whl", True, 10.0),
                                              ("Car7216_0001r.whl", True, 10.0), ("guard_rail_test.ban", False, 0.1)])
def test_downstream_spline_through_the_smoothed_points_stays_on_contacts_curve(shared, name, wheel, lam):
    """The module docstring's claim: re-parameterised by their own chord length, a not-a-knot cubic through
    the smoothed points lies within 1 µm of CONTACT's curve (per section, natural, in the input's chord
    length), while the points themselves moved by far more."""
    from scipy.spatial import cKDTree

    y, z = contact_points(shared, name, wheel)
    ys, zs = smooth_profile(y, z, lam)
    s = chord(y, z)
    br = find_kinks(y, z)
    w = np.ones(y.size)
    w[br[1:-1]] = KINK_WEIGHT
    theirs = np.concatenate([CubicSpline(s[a:b + 1], smooth_section(s[a:b + 1], np.stack([y, z], 1)[a:b + 1], lam,
                                                                    w[a:b + 1]), bc_type="natural")(
        np.linspace(s[a], s[b], 20 * (b - a) + 1)) for a, b in zip(br[:-1], br[1:])])
    t = chord(ys, zs)
    ours = CubicSpline(t, np.stack([ys, zs], 1))(np.linspace(0.0, t[-1], 1000 * t.size))   # 0.5 µm apart
    assert cKDTree(ours).query(theirs)[0].max() < 1e-3
    assert np.hypot(ys - y, zs - z).max() > 10e-3
