"""PartsSurface's contact geometry and export: principal curvatures, second derivatives,
join creases, locate, segment boundaries, meshes.

Truth: closed forms (a constant crown swept along a straight line is a
cylinder: one principal curvature is the profile's, the other zero), the
thesis-mode surface where both modes describe the same surface (a constant
profile, on a curved track), finite differences, and the shape operator.
"""

import warnings

import numpy as np
import pytest

from switchsurf.errors import DomainError, SwitchSurfWarning
from switchsurf.export import surface_mesh, write_mesh
from switchsurf.io.slcs import surface_from_slices as from_slices
from switchsurf.surfaces.parts import PartsSurface
from switchsurf.profile import ProfileSection
from switchsurf.surfaces.parts import SliceSet
from switchsurf.surfaces import SwitchSurface
from switchsurf.track import TrackCurve

from contact_data import contact_dir
from test_surface_cases import BREAKS, arc_curve, crown, straight_curve

S_POS = (3.0, 5.5, 7.0, 10.0, 14.5, 16.0, 20.0, 26.0)
W, AMP = 0.03, 0.002


def _crown_sections(n_nodes=61):
    y = np.linspace(-W, W, n_nodes)
    return [ProfileSection(S, y, crown(y), curve="right", breakpoints=BREAKS[1:-1]) for S in S_POS]


def _crown_curvature(y):
    """Exact curvature z''/(1 + z'²)^1.5 of crown(y) (1/m)."""
    a = 0.9 * np.pi / W
    return AMP * a * a * np.cos(a * y) / (1 + (AMP * a * np.sin(a * y)) ** 2) ** 1.5


@pytest.fixture(scope="module")
def wing():
    S = np.linspace(-1.0, 1.0, 41)
    psi = S / 50.0
    curve = TrackCurve(S, 50 * np.sin(psi), 50 * (1 - np.cos(psi)), 0 * S, 0 * S + 0.02, 0 * S, psi)
    return from_slices(contact_dir() / "wing_rail.slcs", curve=curve)


@pytest.fixture(scope="module")
def uk():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SwitchSurfWarning)
        return from_slices(contact_dir() / "uk_interrupt_v1.slcs", profile_scale=1000.0)


# ------------------------------------------------------------- curvatures
@pytest.mark.parametrize("curve", [None, "straight"])
def test_principal_curvatures_of_a_swept_crown_converge_to_the_profile_curvature(curve):
    rng = np.random.default_rng(9)
    seg, t, S = rng.integers(0, 3, 200), rng.uniform(0.05, 0.95, 200), rng.uniform(3.0, 26.0, 200)
    errors = []
    for n in (31, 61, 121):
        surf = PartsSurface(SliceSet.from_sections(_crown_sections(n)), straight_curve() if curve else None)
        kappa, dirs = surf.principal_curvatures(seg, t, S)
        k = _crown_curvature(surf.local_point(seg, t, S)[:, 0])
        across = np.where(k < 0, 0, 1)                       # κ_profile's place in the ascending pair
        q = np.arange(200)
        errors.append(np.max(np.abs(kappa[q, across] - k)))
        assert np.max(np.abs(kappa[q, 1 - across])) < 1e-9  # along the straight sweep: zero
        assert np.max(np.abs(dirs[q, across, 0])) < 1e-9     # the profile's direction is across the track
        assert np.max(np.abs(np.abs(dirs[q, 1 - across, 0]) - 1)) < 1e-9
    # measured 0.163, 0.0189, 0.0041 1/m (of 17.7 1/m): second order in the node spacing
    assert errors[1] < 0.03 and errors[2] < 0.007
    assert errors[0] / errors[1] > 3.5 and errors[1] / errors[2] > 3.5


def test_principal_curvatures_agree_with_thesis_mode_on_a_curved_track():
    curve, _ = arc_curve()
    secs = _crown_sections()
    parts = PartsSurface(SliceSet.from_sections(secs), curve)
    thesis = SwitchSurface(curve, secs)
    S = np.linspace(4.0, 25.0, 30)
    y = np.linspace(-0.025, 0.025, 30)
    seg_p, t_p = parts.locate(S, y)
    seg_t, t_t = thesis.locate(S, y)
    np.testing.assert_array_equal(seg_p, seg_t)
    np.testing.assert_allclose(parts.height(S, y), thesis.height(S, y), rtol=0, atol=2e-7)
    kp, dp = parts.principal_curvatures(seg_p, t_p, S)
    kt, dt = thesis.principal_curvatures(seg_t, t_t, S)
    assert np.max(np.abs(kp - kt)) < 0.01                   # measured 0.0048 1/m of 17.7: the two profile splines
    np.testing.assert_allclose(np.abs(np.sum(dp * dt, axis=-1)), 1.0, atol=1e-4)
    np.testing.assert_allclose(parts.normal(seg_p, t_p, S), thesis.normal(seg_t, t_t, S), atol=1e-4)


def test_second_derivatives_by_finite_differences(wing):
    S, t, h = 0.11, 0.37, 1e-6
    for p in range(wing.n_segments):
        r_tt, r_tS, r_SS = wing.second_derivatives(p, t, S)
        fd_tt = (wing.tangents(p, t + h, S)[0] - wing.tangents(p, t - h, S)[0]) / (2 * h)
        fd_tS = (wing.tangents(p, t, S + h)[0] - wing.tangents(p, t, S - h)[0]) / (2 * h)
        fd_SS = (wing.tangents(p, t, S + h)[1] - wing.tangents(p, t, S - h)[1]) / (2 * h)
        scale = np.linalg.norm(wing.tangents(p, t, S)[0])
        np.testing.assert_allclose(r_tt, fd_tt, rtol=1e-5, atol=1e-7 * scale)
        np.testing.assert_allclose(r_tS, fd_tS, rtol=1e-5, atol=1e-7 * scale)
        np.testing.assert_allclose(r_SS, fd_SS, rtol=1e-5, atol=1e-7)
        e = wing.evaluate(p, t, S, second=True)
        np.testing.assert_array_equal(e["r_tt"], r_tt)
        np.testing.assert_allclose(e["normal"], wing.normal(p, t, S), atol=1e-15)


def test_principal_directions_satisfy_the_shape_operator(wing):
    rng = np.random.default_rng(3)
    seg, t, S = rng.integers(0, wing.n_segments, 40), rng.uniform(0, 1, 40), rng.uniform(-0.9, 0.9, 40)
    kappa, dirs = wing.principal_curvatures(seg, t, S)
    e = wing.evaluate(seg, t, S, second=True)
    n = e["normal"]
    for i in range(2):
        ab = np.array([np.linalg.lstsq(np.stack([e["r_t"][q], e["r_S"][q]], -1), dirs[q, i], rcond=None)[0]
                       for q in range(40)])
        a, b = ab[:, 0], ab[:, 1]
        II = (a * a * np.sum(e["r_tt"] * n, -1) + 2 * a * b * np.sum(e["r_tS"] * n, -1)
              + b * b * np.sum(e["r_SS"] * n, -1))
        np.testing.assert_allclose(II, kappa[:, i], rtol=1e-7, atol=1e-8)
    assert np.all(kappa[:, 0] <= kappa[:, 1])
    assert np.max(np.abs(np.sum(dirs[:, 0] * dirs[:, 1], -1))) < 1e-8


def test_absent_parts_give_nan_geometry(uk):
    present = uk.slices.present
    p = int(np.argmin(present[0]))                           # a part absent in the first slice
    kappa, _ = uk.principal_curvatures(p, 0.5, uk.S_range[0])
    assert np.all(np.isnan(kappa))


# ------------------------------------------------------------- joins, locate
def test_joins_are_tangent_continuous_where_both_parts_are_present(wing, uk):
    S, ang = wing.join_creases()
    assert ang.shape == (wing.n_segments - 1, S.size) and np.nanmax(ang) < 1e-9
    angle, join, S_at = wing.max_crease()
    assert angle < 1e-9 and 0 <= join < wing.n_segments - 1 and wing.S_range[0] <= S_at <= wing.S_range[1]
    S, ang = uk.join_creases()
    assert np.any(np.isnan(ang)) and np.nanmax(ang) < 1e-9   # NaN where a part of the join is absent
    assert uk.max_crease()[0] < 1e-9


def test_locate_inverts_local_point_and_agrees_with_height(wing):
    for p in range(wing.n_segments):
        t = np.linspace(0.05, 0.95, 7)
        yz = wing.local_point(p, t, 0.2)
        seg, tt = wing.locate(0.2, yz[:, 0])
        back = wing.local_point(seg, tt, 0.2)
        np.testing.assert_allclose(back, yz, rtol=0, atol=1e-12)   # same point (the first root in v)
        # height evaluates at the root's v itself; locate's t maps back to v with a rounding
        np.testing.assert_allclose(back[:, 1], wing.height(0.2, yz[:, 0]), rtol=0, atol=1e-16)


def test_locate_outside_raises_or_gives_nan(uk):
    with pytest.raises(DomainError, match="no part of the surface covers"):
        uk.locate(0.0, 5.0)
    p = int(np.argmax(uk.slices.present.all(axis=0)))        # a part present everywhere
    y = uk.local_point(p, 0.5, 0.0)[0]
    seg, t = uk.locate(np.array([0.0, 0.0]), np.array([5.0, y]), missing="nan")
    assert seg[0] == -1 and np.isnan(t[0]) and seg[1] == p and t[1] == pytest.approx(0.5, abs=1e-9)


def test_segment_boundaries_are_the_feature_curves(uk):
    S = np.array([uk.S_range[0], 0.0, uk.S_range[1]])
    b = uk.segment_boundaries(S)
    assert b.shape == (3, uk.n_segments + 1)
    for p in range(uk.n_segments):
        np.testing.assert_array_equal(b[:, p], uk.local_point(p, 0.0, S)[:, 0])
    np.testing.assert_array_equal(b[:, -1], uk.local_point(uk.n_segments - 1, 1.0, S)[:, 0])
    assert np.any(np.isnan(b[0])) and np.all(np.diff(b[2][np.isfinite(b[2])]) < 0)   # right rail: y falls outward


# ------------------------------------------------------------- export
@pytest.mark.parametrize("ext", [".obj", ".vtk", ".csv"])
def test_mesh_of_a_parts_surface_leaves_out_absent_parts(uk, tmp_path, ext):
    mesh = surface_mesh(uk, n_t=5, n_S=21)
    full = uk.n_segments * 21 * 5
    assert 0 < mesh.n_vertices < full                        # the absent parts are left out
    assert np.all(np.isfinite(mesh.vertices)) and np.all(np.isfinite(mesh.normals))
    assert mesh.faces.min() >= 0 and mesh.faces.max() < mesh.n_vertices
    assert mesh.face_segment.size == mesh.n_faces and set(np.unique(mesh.face_segment)) <= set(range(uk.n_segments))
    # every vertex is the surface at its (segment, t, S)
    np.testing.assert_allclose(mesh.vertices, uk.point(mesh.vertex_segment, mesh.vertex_t, mesh.vertex_S),
                               rtol=0, atol=1e-15)
    # quads face the way the normals point (running surface up)
    P = mesh.vertices[mesh.faces]
    facing = np.einsum("fi,fi->f", np.cross(P[:, 1] - P[:, 0], P[:, 3] - P[:, 0]), mesh.normals[mesh.faces[:, 0]])
    assert np.mean(facing > 0) > 0.95
    path = write_mesh(tmp_path / f"uk{ext}", mesh)
    text = path.read_text()
    assert "nan" not in text.lower()
    if ext == ".csv":
        data = np.genfromtxt(path, delimiter=",", names=True)
        assert data.size == mesh.n_vertices
    if ext == ".obj":
        assert sum(line.startswith("f ") for line in text.splitlines()) == mesh.n_faces


def test_mesh_of_a_fully_present_parts_surface_is_the_whole_grid(wing):
    mesh = surface_mesh(wing, n_t=4, n_S=6)
    assert mesh.n_vertices == wing.n_segments * 6 * 4 and mesh.n_faces == wing.n_segments * 5 * 3


# ------------------------------------------------------------- section view, plots
def test_slices_seen_as_sections(uk):
    from switchsurf.course.plotting import sections_of

    sections = sections_of(uk)
    assert uk.n_sections == len(sections) == uk.slices.n_slices
    for k in (0, 10, uk.n_sections - 1):
        sec = sections[k]
        assert sec.S == uk.slices.S[k] and sec.curve == "right" and sec.n_segments == uk.n_segments
        np.testing.assert_array_equal(np.asarray(sec.z), uk.slices.profiles[k][:, 1])
        y = uk.resampled[k, np.isfinite(uk.resampled[k, :, 0])]
        np.testing.assert_allclose(sec(y[5:-5:7, 0]), y[5:-5:7, 1], rtol=0, atol=1e-9)  # z(y) = height at S_k
        for j in range(uk.n_segments):
            a, b = sec.segment_ends(j)
            assert uk.slices.present[k, j] == (np.isfinite(a) and np.isfinite(b))
        assert np.all(np.diff(sec.breakpoints) > 0) and sec.breakpoints.size == np.isfinite(uk.slices.features[k]).sum()


def test_thesis_plots_draw_a_parts_surface(uk):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from switchsurf.course import plotting

    for fig in (plotting.plot_surface(uk, n_t=5, n_S=15), plotting.plot_skinning(uk, samples=20),
                plotting.plot_creases(uk), plotting.plot_sections(plotting.sections_of(uk)[::5])):
        assert fig.axes
        plt.close(fig)
