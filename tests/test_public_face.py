"""The public names (the README's and the documented API), called as external code calls them."""

import numpy as np

import switchsurf as ss


def test_public_names_exist_and_work_together():
    track, sections = ss.demo.load()
    curve = track.right
    assert ss.rotation_matrix(0.1, 0.2, 0.3).shape == (3, 3)
    assert curve.S_range[0] < sections[0].S and curve.position(5.0).shape == (3,)
    assert curve.frame([5.0, 6.0]).shape == (2, 3, 3) and curve.to_global(5.0, 0.0, 0.0).shape == (3,)
    sec = sections[0]
    assert sec(sec.y[:3]).shape == (3,) and sec.breakpoints.size == 4
    y, z = ss.rail_head("60E1", inclination=1 / 40)
    assert y.shape == z.shape
    surf = ss.SwitchSurface(curve, sections, longitudinal="cubic", ends="sweep")
    assert surf.n_segments == 3
    seg, t, S = np.array([0, 1, 2]), np.array([[0.2], [0.8]]), 12.0
    assert surf.local_point(seg, t, S).shape == (2, 3, 2)
    assert surf.point(seg, t, S).shape == (2, 3, 3)
    r_t, r_S = surf.tangents(seg, t, S)
    n = surf.normal(seg, t, S)
    np.testing.assert_allclose(np.linalg.norm(n, axis=-1), 1.0)
    assert np.abs(np.einsum("...i,...i", n, r_t)).max() < 1e-12
    assert np.abs(np.einsum("...i,...i", n, r_S)).max() < 1e-12
    assert np.isfinite(surf.height(12.0, 0.0))
    assert issubclass(ss.SwitchSurfError, ValueError)


def test_the_other_public_names(tmp_path):
    """Parts mode, the field's formats and the rest of the public face, as external code calls them."""
    import warnings

    track, sections = ss.demo.load()
    sec = sections[2]
    assert sec(sec.y[:3]).shape == (3,) and isinstance(sec.z, np.ndarray) and not callable(sec.z)
    y0, y1 = sec.segment_ends(0)
    assert y0 > y1                                           # right rail: segment I from the gauge side
    ss.write_track(tmp_path / "t.csv", track)
    again = ss.read_track(tmp_path / "t.csv")
    assert isinstance(again.right, ss.TrackCurve) and again.right.name == "right"
    curve = ss.TrackCurve(track.right.S, track.right.X, track.right.Y, track.right.Z, track.right.phi,
                          track.right.theta, track.right.psi, name="right")
    assert curve.name == "right"
    assert len(ss.read_profiles(ss.demo.switch_path())) == len(sections)
    # parts mode from arrays and from sections
    slices = ss.SliceSet.from_sections(sections)
    parts = ss.PartsSurface(slices, curve=None)
    assert parts.n_segments == 3 and parts.curve.S_range[0] < slices.S[0]
    arrays = ss.SliceSet.from_arrays(slices.S, slices.profiles, slices.features, side="right")
    assert ss.PartsSurface(arrays, track.right).n_segments == 3
    e = parts.evaluate(np.array([0, 1, 2]), 0.5, 12.0)
    assert set(e) == {"point", "r_t", "r_S", "normal"} and e["normal"].shape == (3, 3)
    # the field's formats and SwitchSurface.from_slices
    ss.write_slices(tmp_path / "demo.slcs", slices)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.SwitchSurfWarning)
        back = ss.SwitchSurface.from_slices(tmp_path / "demo.slcs")
    assert isinstance(back, ss.PartsSurface) and back.n_segments == 3
    assert ss.read_slcs(tmp_path / "demo.slcs").n_slices == slices.n_slices
    y, z = ss.rail_head("60E1", inclination=1 / 40)
    ss.write_prr(tmp_path / "r.prr", -1000 * y, -1000 * z)
    np.testing.assert_allclose(ss.read_prr(tmp_path / "r.prr").y, -1000 * y)
    assert ss.TrackCurve.straight((0.0, 2.0)).position(1.0).tolist() == [1.0, 0.0, 0.0]
