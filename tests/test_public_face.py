"""The names DESIGN §5 promises, called as external code calls them."""

import numpy as np

import switchsurf as ss


def test_public_names_exist_and_work_together():
    track, sections = ss.demo.load()
    curve = track.right
    assert ss.rotation_matrix(0.1, 0.2, 0.3).shape == (3, 3)
    assert curve.S_range[0] < sections[0].S and curve.position(5.0).shape == (3,)
    assert curve.frame([5.0, 6.0]).shape == (2, 3, 3) and curve.to_global(5.0, 0.0, 0.0).shape == (3,)
    sec = sections[0]
    assert sec.z(sec.y[:3]).shape == (3,) and sec.breakpoints.size == 4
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
