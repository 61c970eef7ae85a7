"""The evaluation face shared by the thesis-mode and parts-mode surfaces.

:class:`SwitchSurface` and :class:`PartsSurface` differ in how they compute
the local point p(t, S) = (y, z) and its partial derivatives; everything a
contact search asks of a surface — global point, tangents, normal, second
derivatives, principal curvatures, the creases across joins — follows from
those derivatives and the track frame in the same way, and is written once
here. A subclass provides

- ``_derivatives(segment, t, S, nd)`` → ``(g, seg, shape)``: ``g`` a dict of
  flat (Q, 3) arrays ``"r"``, and for nd ≥ 1 ``"r_t"``, ``"r_S"``, for nd = 2
  ``"r_tt"``, ``"r_tS"``, ``"r_SS"`` (see :func:`switchsurf._geometry.global_derivatives`);
  ``seg`` the flat segment numbers (Q,); ``shape`` the broadcast query shape;
- ``_unit_normal(seg, r_t, r_S)`` → (Q, 3), oriented away from the material;
- ``n_segments`` and ``S_sections``.

Where a part of a parts-mode surface is absent the results are NaN.
"""

from __future__ import annotations

import numpy as np

from . import _geometry as geo


class SurfaceFace:
    """Mixin: point, tangents, normal, curvatures and join creases from ``_derivatives``."""

    def _query(self, segment, t, S, nd):
        with np.errstate(invalid="ignore"):
            return self._derivatives(segment, t, S, nd)

    def point(self, segment, t, S):
        """Global point r(t, S) = R(S) + A(S)·[0, y, z] (thesis eq. 2.5, §3.3).

        Parameters
        ----------
        segment : int or array_like of int
            Segment (part) number, 0 .. n_segments − 1, from the track-centre side.
        t : float or array_like
            Place within the segment, 0 <= t <= 1.
        S : float or array_like
            Track position (m), within ``S_range``.

        Returns
        -------
        ndarray, shape (..., 3)
            Global coordinates (m); ``...`` is the broadcast shape of segment, t and S.
        """
        g, _, shape = self._query(segment, t, S, 0)
        return g["r"].reshape(shape + (3,))

    def tangents(self, segment, t, S):
        """Tangent vectors (r_t, r_S) of the surface.

        r_t = A·[0, y_t, z_t] (m per unit t, across the rail) and
        r_S = R′ + A′·[0, y, z] + A·[0, y_S, z_S] (dimensionless, along it).

        Returns
        -------
        r_t, r_S : ndarray, shape (..., 3)
        """
        g, _, shape = self._query(segment, t, S, 1)
        return g["r_t"].reshape(shape + (3,)), g["r_S"].reshape(shape + (3,))

    def normal(self, segment, t, S):
        """Unit normal, shape (..., 3), pointing away from the rail material (upwards on the running surface)."""
        g, seg, shape = self._query(segment, t, S, 1)
        with np.errstate(invalid="ignore"):
            return self._unit_normal(seg, g["r_t"], g["r_S"]).reshape(shape + (3,))

    def evaluate(self, segment, t, S, second=False):
        """Point, tangents and normal in one pass (what a contact search needs).

        Returns
        -------
        dict of str -> ndarray
            ``"point"``, ``"r_t"``, ``"r_S"``, ``"normal"``, each of shape
            (..., 3); with ``second=True`` also ``"r_tt"``, ``"r_tS"``, ``"r_SS"``.
        """
        g, seg, shape = self._query(segment, t, S, 2 if second else 1)
        with np.errstate(invalid="ignore"):
            out = {"point": g["r"], "r_t": g["r_t"], "r_S": g["r_S"],
                   "normal": self._unit_normal(seg, g["r_t"], g["r_S"])}
        if second:
            out.update(r_tt=g["r_tt"], r_tS=g["r_tS"], r_SS=g["r_SS"])
        return {k: v.reshape(shape + (3,)) for k, v in out.items()}

    def second_derivatives(self, segment, t, S):
        """(r_tt, r_tS, r_SS), each of shape (..., 3).

        r_tt = A·p_tt, r_tS = A′·p_t + A·p_tS,
        r_SS = R″ + A″·p + 2A′·p_S + A·p_SS, with p = [0, y, z].
        """
        e = self.evaluate(segment, t, S, second=True)
        return e["r_tt"], e["r_tS"], e["r_SS"]

    def principal_curvatures(self, segment, t, S):
        """Principal curvatures and directions of the surface.

        From the first fundamental form (E, F, G) = (r_t·r_t, r_t·r_S, r_S·r_S)
        and the second (L, M, N) = (r_tt·n, r_tS·n, r_SS·n) with the unit
        normal n of :meth:`normal`: κ = H ± √(H² − K). The sign convention
        follows the normal: κ < 0 where the surface bends away from n (a
        convex rail crown, z″ < 0 in the thesis's terms), κ > 0 in a valley.

        Returns
        -------
        kappa : ndarray, shape (..., 2)
            Principal curvatures (1/m), ascending.
        directions : ndarray, shape (..., 2, 3)
            Corresponding unit tangent directions (global).
        """
        g, seg, shape = self._query(segment, t, S, 2)
        with np.errstate(invalid="ignore"):
            n = self._unit_normal(seg, g["r_t"], g["r_S"])
            kappa, dirs = geo.principal_curvatures(g["r_t"], g["r_S"], g["r_tt"], g["r_tS"], g["r_SS"], n)
        return kappa.reshape(shape + (2,)), dirs.reshape(shape + (2, 3))

    def _S_samples(self, S):
        if S is None:
            lo, hi = float(self.S_sections[0]), float(self.S_sections[-1])
            S = np.union1d(np.linspace(lo, hi, 401), self.S_sections)
        return np.asarray(S, dtype=float).ravel()

    def join_creases(self, S=None):
        """Angle between the normals of neighbouring segments across each join.

        The thesis's scheme makes the joins continuous but not tangent
        continuous (§3.4); this measures the kink. NaN where a part is absent.

        Parameters
        ----------
        S : array_like, shape (n_S,), optional
            Where to measure (m); default 401 points over the sections plus
            the section positions.

        Returns
        -------
        S : ndarray, shape (n_S,)
        angle : ndarray, shape (n_segments − 1, n_S)
            Crease angle (rad) of join j (between segment j and j + 1).
        """
        S = self._S_samples(S)
        m = self.n_segments
        if m < 2:
            return S, np.zeros((0, S.size))
        seg = np.concatenate([np.repeat(np.arange(m - 1), S.size), np.repeat(np.arange(1, m), S.size)])
        t = np.concatenate([np.ones((m - 1) * S.size), np.zeros((m - 1) * S.size)])
        n = self.normal(seg, t, np.tile(S, 2 * (m - 1))).reshape(2, m - 1, S.size, 3)
        cos = np.einsum("jsi,jsi->js", n[0], n[1])
        sin = np.linalg.norm(np.cross(n[0], n[1]), axis=-1)
        return S, np.arctan2(sin, cos)

    def max_crease(self, S=None):
        """Largest join crease: (angle in rad, join number, S in m).

        Joins where a part is absent are left out; (0.0, None, None) when
        there is no join anywhere.
        """
        S, ang = self.join_creases(S)
        if ang.size == 0 or not np.any(np.isfinite(ang)):
            return 0.0, None, None
        j, i = np.unravel_index(int(np.nanargmax(ang)), ang.shape)
        return float(ang[j, i]), int(j), float(S[i])
