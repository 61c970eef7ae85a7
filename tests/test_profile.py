"""ProfileSection: spline kinds, derivatives, segment numbering, bad input (thesis ch. 2.3–2.5)."""

import numpy as np
import pytest
from scipy import interpolate

from switchsurf import DomainError, ProfileError, ProfileSection, SegmentationError
from switchsurf.splines import MIN_NODES, SPLINE_KINDS

# A smooth, crown-valley-crown profile: z = c(a y²/2 − y⁴/12), inflections at ±√a.
A, C = 0.02 ** 2, 7500.0
Y = np.arange(-70, 71) * 0.5e-3
Z = C * (A * Y ** 2 / 2 - Y ** 4 / 12)


@pytest.mark.parametrize("kind", SPLINE_KINDS)
def test_every_kind_constructs_and_interpolates(kind):
    sec = ProfileSection(3.0, Y, Z, kind)
    assert sec.spline == kind
    if kind != "smoothing":
        assert np.max(np.abs(sec(Y) - Z)) < 1e-12
    else:
        # Not through the nodes, but close to such smooth, noise-free data,
        # where cross-validation must choose a small lam.
        assert np.max(np.abs(sec(Y) - Z)) < 1e-8


@pytest.mark.parametrize("kind, reference", [
    ("cubic", lambda y, z: interpolate.CubicSpline(y, z, bc_type="not-a-knot")),
    ("cubic-natural", lambda y, z: interpolate.CubicSpline(y, z, bc_type="natural")),
    ("cubic-clamped", lambda y, z: interpolate.CubicSpline(y, z, bc_type="clamped")),
    ("pchip", interpolate.PchipInterpolator),
    ("akima", lambda y, z: interpolate.Akima1DInterpolator(y, z)),
    ("makima", lambda y, z: interpolate.Akima1DInterpolator(y, z, method="makima")),
])
def test_derivatives_match_scipy(kind, reference):
    rng = np.random.default_rng(1)
    y = np.sort(rng.uniform(-0.03, 0.03, 25))
    z = 1e-3 * rng.standard_normal(25)
    sec = ProfileSection(0.0, y, z, kind)
    ref = reference(y, z)
    q = np.linspace(y[0], y[-1], 333)
    for nu in range(4):
        np.testing.assert_allclose(sec(q, nu), ref(q, nu), rtol=1e-10,
                                   atol=1e-10 * np.max(np.abs(ref(q, nu))))


def test_smoothing_matches_scipy_for_fixed_lam():
    lam = 1e-9
    sec = ProfileSection(0.0, Y, Z, "smoothing", lam=lam)
    ref = interpolate.make_smoothing_spline(Y, Z, lam=lam)
    q = np.linspace(Y[0], Y[-1], 301)
    np.testing.assert_allclose(sec(q), ref(q), atol=1e-13)
    np.testing.assert_allclose(sec(q, 2), ref(q, 2), rtol=1e-8, atol=1e-6)


def _gcv_direct(y, z, lam):
    """GCV score computed column by column with scipy (slow, obviously right)."""
    n = y.size
    hat = np.column_stack([interpolate.make_smoothing_spline(y, e, lam=lam)(y) for e in np.eye(n)])
    r = z - hat @ z
    return n * (r @ r) / (n - np.trace(hat)) ** 2


def test_smoothing_gcv_finds_the_minimum_and_does_not_depend_on_units():
    rng = np.random.default_rng(3)
    y, z = Y[::3], (Z + 20e-6 * rng.standard_normal(Z.size))[::3]
    sec = ProfileSection(0.0, y, z, "smoothing")
    lam = sec.lam
    best = _gcv_direct(y, z, lam)
    for factor in (0.3, 3.0):
        assert best <= _gcv_direct(y, z, lam * factor)
    # The same data in mm: lam scales with length³, the fit is the same shape.
    in_mm = ProfileSection(0.0, 1000 * y, 1000 * z, "smoothing")
    assert in_mm.lam == pytest.approx(lam * 1e9, rel=0.02)
    q = np.linspace(y[0], y[-1], 201)
    np.testing.assert_allclose(sec(q), in_mm(1000 * q) / 1000, atol=1e-8)
    # It removes most of the 20 µm noise.
    assert np.sqrt(np.mean((sec(y) - Z[::3]) ** 2)) < 12e-6


def test_nodes_are_read_only_and_z_is_both_array_and_function():
    sec = ProfileSection(1.0, Y, Z)
    assert not sec.y.flags.writeable and not sec.z.flags.writeable
    assert type(sec.z * 1) is np.ndarray and type(sec.z[3:5]) is np.ndarray
    assert sec.z[10] == Z[10]
    assert sec(Y[10]) == pytest.approx(Z[10], abs=1e-15)
    np.testing.assert_array_equal(np.asarray(sec.z), Z)
    other = sec.with_spline("pchip")
    assert other.spline == "pchip" and sec.spline == "cubic"
    np.testing.assert_array_equal(other.y, sec.y)


def test_curvature_is_signed_kappa():
    sec = ProfileSection(0.0, Y, Z)
    q = np.linspace(-0.03, 0.03, 7)
    d1 = C * (A * q - q ** 3 / 3)
    d2 = C * (A - q ** 2)
    np.testing.assert_allclose(sec.curvature(q), d2 / (1 + d1 ** 2) ** 1.5, atol=1e-3)


def test_segment_numbering_right_rail_starts_on_the_gauge_side():
    right = ProfileSection(0.0, Y, Z, curve="right")
    left = ProfileSection(0.0, Y, Z, curve="left")
    b = right.breakpoints
    assert b[0] == Y[0] and b[-1] == Y[-1] and np.all(np.diff(b) > 0)
    assert right.n_segments == 3
    # Right rail: track centre at +y, segment 0 starts at b_m.
    assert right.segment_ends(0) == (b[3], b[2])
    assert right.segment_ends(2) == (b[1], b[0])
    assert left.segment_ends(0) == (b[0], b[1])
    assert left.segment_ends(2) == (b[2], b[3])
    none = ProfileSection(0.0, Y, Z)
    assert none.segment_ends(1) == (b[1], b[2])
    # The quartic: crowns are the outer parts where z'' = c(a − y²) < 0.
    assert list(right.segment_signs) == [-1, 1, -1]
    assert right.segment_name(1) == "II"
    with pytest.raises(DomainError, match="segment 3 does not exist"):
        right.segment_ends(3)


def test_explicit_breakpoints_interior_or_full():
    sec = ProfileSection(0.0, Y, Z, breakpoints=[-0.01, 0.0, 0.01])
    np.testing.assert_array_equal(sec.breakpoints, [Y[0], -0.01, 0.0, 0.01, Y[-1]])
    full = ProfileSection(0.0, Y, Z, breakpoints=[Y[0], 0.0, Y[-1]])
    assert full.n_segments == 2
    with pytest.raises(ProfileError, match="breakpoints .* must increase strictly"):
        ProfileSection(0.0, Y, Z, breakpoints=[0.01, -0.01])
    with pytest.raises(ProfileError, match="inside the section's y range"):
        ProfileSection(0.0, Y, Z, breakpoints=[0.5])


def test_outside_the_range_is_refused_unless_extrapolating():
    sec = ProfileSection(2.5, Y, Z, label=7)
    with pytest.raises(DomainError) as info:
        sec(0.05)
    assert "section 7" in str(info.value) and "S = 2.5 m" in str(info.value)
    assert "extrapolate=True" in str(info.value)
    assert np.isfinite(sec(0.05, extrapolate=True))


def test_derivative_orders():
    sec = ProfileSection(0.0, Y, Z)
    with pytest.raises(ProfileError, match="nu = 4"):
        sec(0.0, 4)
    lin = ProfileSection(0.0, Y, Z, "linear")
    assert lin(0.001, 1) == pytest.approx((Z[73] - Z[72]) / 0.5e-3)
    with pytest.raises(ProfileError, match="no second or third derivative"):
        lin(0.0, 2)


# --- bad input: one test per case, each asserting the type and the helpful words ---

def test_unsorted_y():
    y = Y.copy()
    y[[10, 11]] = y[[11, 10]]
    with pytest.raises(ProfileError) as info:
        ProfileSection(4.0, y, Z, label=3)
    msg = str(info.value)
    assert "section 3" in msg and "S = 4 m" in msg and "not increasing" in msg
    assert "node 11" in msg and "sort the nodes" in msg


def test_duplicate_y():
    y = Y.copy()
    y[20] = y[19]
    with pytest.raises(ProfileError) as info:
        ProfileSection(4.0, y, Z, label="A")
    msg = str(info.value)
    assert "section A" in msg and "duplicate y" in msg and "nodes 19 and 20" in msg
    assert "remove the duplicate" in msg


@pytest.mark.parametrize("kind", SPLINE_KINDS)
def test_too_few_points(kind):
    n = MIN_NODES[kind] - 1
    with pytest.raises(ProfileError) as info:
        ProfileSection(1.0, Y[:n], Z[:n], kind, label=2)
    msg = str(info.value)
    assert f"{n} nodes are too few" in msg and f"at least {MIN_NODES[kind]}" in msg
    assert "section 2" in msg and "measure more points" in msg


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_nan_or_infinity(bad):
    z = Z.copy()
    z[5] = bad
    with pytest.raises(ProfileError) as info:
        ProfileSection(1.5, Y, z, label=1)
    msg = str(info.value)
    assert "node 5 is not finite" in msg and "section 1" in msg and "S = 1.5 m" in msg
    assert "remove or repair" in msg


@pytest.mark.parametrize("lam", [-1.0, np.nan, np.inf, "big"])
def test_smoothing_parameter_out_of_range(lam):
    with pytest.raises(ProfileError) as info:
        ProfileSection(1.0, Y, Z, "smoothing", lam=lam, label=4)
    msg = str(info.value)
    assert "lam" in msg and "out of range" in msg and "section 4" in msg
    assert "lam >= 0" in msg and "cross-validation" in msg


def test_smoothing_parameter_for_another_kind():
    with pytest.raises(ProfileError, match="applies only to spline='smoothing'"):
        ProfileSection(1.0, Y, Z, "cubic", lam=1e-9)


def test_unknown_kind_and_curve():
    with pytest.raises(ProfileError, match="unknown profile spline kind 'spline3'.*'cubic'"):
        ProfileSection(1.0, Y, Z, "spline3")
    with pytest.raises(ProfileError, match="curve must be 'left', 'right' or None"):
        ProfileSection(1.0, Y, Z, curve="center")


def test_mismatched_lengths_and_bad_S():
    with pytest.raises(ProfileError, match="equal length"):
        ProfileSection(1.0, Y, Z[:-1])
    with pytest.raises(ProfileError, match="not finite"):
        ProfileSection(np.nan, Y, Z)


def test_bad_thresholds():
    with pytest.raises(ProfileError, match="min_width = -1"):
        ProfileSection(1.0, Y, Z, min_width=-1)
    with pytest.raises(ProfileError, match="curvature_threshold"):
        ProfileSection(1.0, Y, Z, curvature_threshold=np.nan)


def test_linear_profile_cannot_be_segmented_by_curvature():
    sec = ProfileSection(1.0, Y, Z, "linear", label=5)
    with pytest.raises(SegmentationError) as info:
        sec.breakpoints
    assert "zero everywhere" in str(info.value) and "breakpoints=" in str(info.value)
    assert ProfileSection(1.0, Y, Z, "linear", breakpoints=[0.0]).n_segments == 2


def test_pattern_is_checked_and_kept_as_signs():
    sec = ProfileSection(1.0, Y, Z, segmentation="pattern", pattern=np.array([-1, 1, -1]), label=6)
    assert sec.pattern == (-1, 1, -1) and all(type(p) is int for p in sec.pattern)
    assert ProfileSection(1.0, Y, Z, segmentation="pattern").pattern == (-1, 1, -1)
    for bad, words in [((), "empty"), ((-1, 1.5, -1), "other than \\+1 and -1"),
                       (("a",), "not a sequence of signs"), ((-1, -1), "does not alternate")]:
        with pytest.raises(SegmentationError, match=words) as info:
            ProfileSection(1.0, Y, Z, segmentation="pattern", pattern=bad, label=6)
        assert info.value.section == 6 and info.value.S == 1.0


def test_errors_name_the_file_and_line_of_the_source():
    z = Z.copy()
    z[5] = np.nan
    with pytest.raises(ProfileError) as info:
        ProfileSection(1.5, Y, z, label=1, source="dir/sections.csv:12")
    assert (info.value.file, info.value.line, info.value.section) == ("dir/sections.csv", 12, 1)
    assert str(info.value).startswith("dir/sections.csv:12, section 1, S = 1.5 m: ")
    sec = ProfileSection(1.5, Y, Z, label=1, source="C:\\data\\sections.csv", segmentation="pattern",
                         pattern=(-1, 1, -1, 1, -1), min_turn=10.0)
    with pytest.raises(SegmentationError) as info:
        sec.breakpoints                                   # found lazily, still naming the file
    assert info.value.file == "C:\\data\\sections.csv" and info.value.line is None
