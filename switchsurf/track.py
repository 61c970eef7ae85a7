"""The track curve and its frame (thesis ch. 1.3, 2.1, 3.2).

A track curve is a list of nodes (S, C_H, X, Y, Z, φ, θ, ψ): arc length,
horizontal curvature, global position and the Euler angles of the track
frame. Splines in S through X, Y, Z, φ, θ, ψ give the position R(S) and the
frame A(S) = Rz(ψ)Ry(θ)Rx(φ) anywhere on the curve (thesis §3.2). The frame
has its x axis tangent to the curve and its yz-plane tilted by the bank angle;
with z up, y points to the left of the direction of travel.

The data must agree with themselves; :meth:`TrackCurve.diagnostics` measures

- the angle between dR/dS and the frame's x axis A·e_x,
- the stretch |dR/dS| − 1 (S must be arc length),
- the curvature residual C_H − ψ′/cos θ (C_H is the curvature of the plan
  view; on level track it is simply dψ/dS),

and warns (:class:`~switchsurf.errors.ConsistencyWarning`) when one exceeds
:data:`TOLERANCES`.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from .errors import ConsistencyWarning, DomainError, TrackError
from .rotation import Rx, Ry, Rz
from .splines import MIN_NODES, check_kind, make_spline
from .validate import real, real_scalar, within

__all__ = ["TrackCurve", "Track", "TrackDiagnostics", "TOLERANCES", "CURVE_NAMES"]

CURVE_NAMES = ("center", "left", "right")

#: Consistency limits of :meth:`TrackCurve.diagnostics`: tangent angle (rad),
#: stretch (dimensionless) and curvature residual (1/m). 1e-4 rad is a
#: lateral drift of 0.1 mm per metre, well below what profile measurements resolve.
TOLERANCES = {"tangent_angle": 1e-4, "stretch": 1e-4, "curvature": 1e-4}

#: Slack (m) allowed when a query S is checked against the curve's ends, so
#: that S computed by floating-point arithmetic at an end is accepted.
S_SLACK = 1e-9


@dataclass(frozen=True)
class TrackDiagnostics:
    """How far a track curve's data disagree with themselves.

    Each ``max_*`` is the largest absolute residual over the sample points
    (nodes and interval midpoints), ``S_*`` where it occurs (m). Curvature is
    ``None`` when the curve has no C_H data. Made by
    :meth:`TrackCurve.diagnostics`; each parameter is kept as the attribute
    of that name.

    Parameters
    ----------
    max_tangent_angle : float
        Largest angle between dR/dS and the frame's x axis A·e_x (rad).
    S_tangent_angle : float
        S where it occurs (m).
    max_stretch : float
        Largest ``| |dR/dS| − 1 |`` (dimensionless; S must be arc length).
    S_stretch : float
        S where it occurs (m).
    max_curvature : float or None
        Largest ``|C_H − ψ′/cos θ|`` over the nodes (1/m); None without C_H data.
    S_curvature : float or None
        S where it occurs (m); None without C_H data.
    tolerances : dict
        Limits the residuals are judged by, keys ``"tangent_angle"`` (rad),
        ``"stretch"`` and ``"curvature"`` (1/m): :data:`TOLERANCES` with the
        caller's overrides.
    """

    max_tangent_angle: float
    S_tangent_angle: float
    max_stretch: float
    S_stretch: float
    max_curvature: float | None
    S_curvature: float | None
    tolerances: dict

    @property
    def ok(self):
        """True when every residual is within :data:`TOLERANCES`."""
        return not self.failures()

    def failures(self):
        """List of human-readable descriptions of the residuals beyond tolerance.

        Returns
        -------
        list of str
            One sentence per residual beyond its tolerance, saying how far and
            at which S; empty when the data are consistent (:attr:`ok`).
        """
        out = []
        t = self.tolerances
        if self.max_tangent_angle > t["tangent_angle"]:
            out.append(f"dR/dS deviates from the frame's x axis by {self.max_tangent_angle:.3g} rad "
                       f"at S = {self.S_tangent_angle:.4g} m (tolerance {t['tangent_angle']:g})")
        if self.max_stretch > t["stretch"]:
            out.append(f"|dR/dS| - 1 reaches {self.max_stretch:.3g} at S = {self.S_stretch:.4g} m; "
                       f"S is not arc length (tolerance {t['stretch']:g})")
        if self.max_curvature is not None and self.max_curvature > t["curvature"]:
            out.append(f"C_H differs from psi'/cos(theta) by {self.max_curvature:.3g} 1/m "
                       f"at S = {self.S_curvature:.4g} m (tolerance {t['curvature']:g})")
        return out

    def __str__(self):
        curv = ("n/a" if self.max_curvature is None
                else f"{self.max_curvature:.2e} 1/m at S = {self.S_curvature:.3f} m")
        return (f"tangent angle  {self.max_tangent_angle:.2e} rad at S = {self.S_tangent_angle:.3f} m\n"
                f"stretch        {self.max_stretch:.2e} at S = {self.S_stretch:.3f} m\n"
                f"curvature      {curv}\n"
                f"{'consistent' if self.ok else 'INCONSISTENT: ' + '; '.join(self.failures())}")


class TrackCurve:
    """A track curve R(S), A(S) splined through its nodes (thesis §3.2).

    Parameters
    ----------
    S : array_like, shape (n,)
        Arc length of the nodes (m), strictly increasing.
    X, Y, Z : array_like, shape (n,)
        Global positions of the nodes (m).
    phi, theta, psi : array_like, shape (n,)
        Bank, grade and heading of the track frame (rad). They are unwrapped
        (jumps of 2π removed) before fitting, so a heading that crosses ±π
        is splined smoothly.
    CH : array_like, shape (n,), optional
        Horizontal curvature (1/m), positive turning left. Used only by the
        diagnostics.
    spline : str
        Spline kind in S for all six coordinates (see :mod:`switchsurf.splines`;
        default not-a-knot cubic, fourth-order accurate in the node spacing).
    name : {"center", "left", "right"}, optional
        Which curve of a track this is; profile sections name the curve they
        belong to.
    check : bool
        Run :meth:`diagnostics` and warn when the data disagree with themselves.

    Notes
    -----
    The node values are kept unchanged (``curve.X`` etc.), so writing a curve
    and reading it back gives the same curve exactly.
    """

    def __init__(self, S, X, Y, Z, phi, theta, psi, CH=None, spline="cubic", *, name=None, check=True):
        check_kind(spline, error=TrackError, what="track spline")
        if name is not None and name not in CURVE_NAMES:
            raise TrackError(f"unknown curve name {name!r}", fix="use 'center', 'left' or 'right'")
        cols = {"S": S, "X": X, "Y": Y, "Z": Z, "phi": phi, "theta": theta, "psi": psi}
        if CH is not None:
            cols["CH"] = CH
        arrays = {}
        for key, val in cols.items():
            a = real(val, key, error=TrackError, unit="", allow_nan=True, allow_inf=True)
            if a.ndim != 1:
                raise TrackError(f"{key} must be one-dimensional, got shape {a.shape}")
            arrays[key] = a
        n = arrays["S"].size
        bad = [k for k, a in arrays.items() if a.size != n]
        if bad:
            raise TrackError(f"{', '.join(bad)} do not have one value per node ({n} values of S)",
                             fix="give every column the same length")
        for key, a in arrays.items():
            if not np.all(np.isfinite(a)):
                i = int(np.argmax(~np.isfinite(a)))
                raise TrackError(f"{key} of node {i} is {a[i]}; NaN and infinity are not allowed",
                                 fix="remove or repair that node")
        if n < MIN_NODES[spline]:
            raise TrackError(f"{spline!r} track spline needs at least {MIN_NODES[spline]} nodes, got {n}",
                             fix="add nodes or choose spline='linear'")
        dS = np.diff(arrays["S"])
        if np.any(dS <= 0):
            i = int(np.argmax(dS <= 0)) + 1
            raise TrackError(f"S must be strictly increasing; node {i} (S = {arrays['S'][i]:.9g} m) "
                             f"does not exceed node {i - 1} (S = {arrays['S'][i - 1]:.9g} m)",
                             fix="sort the nodes by S and remove duplicates")
        for key, a in arrays.items():
            a.setflags(write=False)
        self.S, self.X, self.Y, self.Z = arrays["S"], arrays["X"], arrays["Y"], arrays["Z"]
        self.phi, self.theta, self.psi = arrays["phi"], arrays["theta"], arrays["psi"]
        self.CH = arrays.get("CH")
        self.spline = spline
        self.name = name
        angles = np.unwrap(np.stack([self.phi, self.theta, self.psi], axis=1), axis=0)
        data = np.column_stack([self.X, self.Y, self.Z, angles])
        self._pp = make_spline(self.S, data, spline, error=TrackError)
        self._pp_d = [self._pp, self._pp.derivative(1), self._pp.derivative(2)]
        if check:
            report = self.diagnostics()
            if not report.ok:
                warnings.warn(f"{self.label}: " + "; ".join(report.failures()), ConsistencyWarning, stacklevel=2)

    @classmethod
    def straight(cls, S_range, *, name=None):
        """A straight, level curve along the global X axis: R(S) = (S, 0, 0), A(S) = I.

        The reference line of a surface given without a track (parts mode
        with ``curve=None``): track coordinates are then global ones.

        Parameters
        ----------
        S_range : (float, float)
            First and last S (m), first < last.
        name : {"center", "left", "right"}, optional
        """
        lo, hi = (float(real_scalar(v, "S_range", error=TrackError)) for v in S_range)
        if not lo < hi:
            raise TrackError(f"S_range {S_range!r} must be two finite numbers, the first below the second",
                             fix="give (S_first, S_last) in metres")
        S = np.array([lo, hi])
        zero = np.zeros(2)
        return cls(S, S, zero, zero, zero, zero, zero, CH=zero, spline="linear", name=name, check=False)

    # ----------------------------------------------------------------- queries
    @property
    def S_range(self):
        """(S_first, S_last) of the nodes (m)."""
        return float(self.S[0]), float(self.S[-1])

    @property
    def label(self):
        """How messages name this curve: "right curve", or "track curve" when it has no name."""
        return f"{self.name} curve" if self.name else "track curve"

    @property
    def length(self):
        """S_last − S_first (m)."""
        return float(self.S[-1] - self.S[0])

    def _check_S(self, S):
        """S as a float array, checked (real, finite) and within :attr:`S_range` up to rounding."""
        S = real(S, "S", error=DomainError, allow_nan=True, allow_inf=True)     # within() says where S may lie
        lo, hi = self.S_range
        within(S, lo, hi, name="S", slack=S_SLACK, what=f"the {self.label}", error=DomainError,
               fix="query within the curve's S_range, or extend the track data")
        return S

    def _values(self, S, nu):
        if nu not in (0, 1, 2):
            raise DomainError(f"derivative order nu = {nu!r} is not available", fix="use nu = 0, 1 or 2")
        return self._pp_d[nu](self._check_S(S))

    def jets(self, S, nd):
        """Position and Euler angles with their S-derivatives 0..nd, in one pass.

        Parameters
        ----------
        S : array_like, shape (Q,)
            Arc length (m), within :attr:`S_range`.
        nd : {0, 1, 2}

        Returns
        -------
        ndarray, shape (Q, nd + 1, 6)
            [:, k, :3] the k-th derivative of R (m, 1, 1/m) and [:, k, 3:] of
            (φ, θ, ψ) (rad per m^k), as :meth:`position` and :meth:`angles`.
        """
        if nd not in (0, 1, 2):
            raise DomainError(f"derivative order nd = {nd!r} is not available", fix="use 0, 1 or 2")
        S = self._check_S(np.asarray(S, dtype=float).ravel())
        return np.stack([self._pp_d[k](S) for k in range(nd + 1)], axis=1)   # scipy's compiled evaluation

    def position(self, S, nu=0):
        """Position R(S) on the curve, or its ``nu``-th S-derivative.

        Parameters
        ----------
        S : array_like, shape (...)
            Arc length (m), within :attr:`S_range`.
        nu : {0, 1, 2}

        Returns
        -------
        ndarray, shape (..., 3)
            Global coordinates (m; for nu = 1 dimensionless, nu = 2 in 1/m).
        """
        return self._values(S, nu)[..., :3]

    def angles(self, S, nu=0):
        """Euler angles (φ, θ, ψ) at S, or their ``nu``-th S-derivatives; shape (..., 3), rad.

        Parameters
        ----------
        S : array_like, shape (...)
            Arc length (m), within :attr:`S_range`.
        nu : {0, 1, 2}
            Order of the S-derivative.

        Returns
        -------
        ndarray, shape (..., 3)
            (φ, θ, ψ) in rad, or their derivatives in rad per m^nu. The angles
            are those of the unwrapped splines: a heading may leave (−π, π].

        Raises
        ------
        DomainError
            S not real, or outside :attr:`S_range` beyond rounding; ``nu`` not
            0, 1 or 2.
        """
        return self._values(S, nu)[..., 3:]

    def frame(self, S, nu=0):
        """Track frame A(S) = Rz(ψ)Ry(θ)Rx(φ), or its ``nu``-th S-derivative.

        Derivatives follow by the chain and product rules through φ(S), θ(S),
        ψ(S): for each factor F(a(S)), F′ = F_a·a′ and F″ = F_aa·a′² + F_a·a″.

        Parameters
        ----------
        S : array_like, shape (...)
        nu : {0, 1, 2}

        Returns
        -------
        ndarray, shape (..., 3, 3)
            Columns are the frame's x, y, z axes in global coordinates.
        """
        a = [self.angles(S, k) for k in range(nu + 1)]
        phi, theta, psi = (a[0][..., i] for i in range(3))
        factors = []
        for R, i, ang in ((Rz, 2, psi), (Ry, 1, theta), (Rx, 0, phi)):
            F = [R(ang)]
            if nu >= 1:
                F.append(R(ang, 1) * a[1][..., i, None, None])
            if nu >= 2:
                F.append(R(ang, 2) * a[1][..., i, None, None] ** 2 + R(ang, 1) * a[2][..., i, None, None])
            factors.append(F)
        (z, y, x) = factors
        if nu == 0:
            return z[0] @ y[0] @ x[0]
        if nu == 1:
            return z[1] @ y[0] @ x[0] + z[0] @ y[1] @ x[0] + z[0] @ y[0] @ x[1]
        return (z[2] @ y[0] @ x[0] + z[0] @ y[2] @ x[0] + z[0] @ y[0] @ x[2]
                + 2 * (z[1] @ y[1] @ x[0] + z[1] @ y[0] @ x[1] + z[0] @ y[1] @ x[1]))

    def to_global(self, S, y, z):
        """Global point R(S) + A(S)·[0, y, z] of a profile-plane point (thesis eq. 2.5).

        Parameters
        ----------
        S, y, z : array_like
            Track position and lateral/vertical coordinates in the frame (m);
            broadcast against each other.

        Returns
        -------
        ndarray, shape (..., 3)
        """
        S, y, z = np.broadcast_arrays(*(real(v, k, error=DomainError) for k, v in (("S", S), ("y", y), ("z", z))))
        A = self.frame(S)
        return self.position(S) + A[..., :, 1] * y[..., None] + A[..., :, 2] * z[..., None]

    # ------------------------------------------------------------- diagnostics
    def diagnostics(self, tolerances=None):
        """Measure how far the data disagree with themselves.

        Residuals are sampled at every node and every interval midpoint.

        Parameters
        ----------
        tolerances : dict, optional
            Overrides of :data:`TOLERANCES` for the report's ``ok``.

        Returns
        -------
        TrackDiagnostics
        """
        tol = dict(TOLERANCES, **(tolerances or {}))
        mid = 0.5 * (self.S[1:] + self.S[:-1])
        s = np.sort(np.concatenate([self.S, mid]))
        dR = self.position(s, 1)
        ex = self.frame(s)[..., :, 0]
        norm = np.linalg.norm(dR, axis=-1)
        cosang = np.clip(np.einsum("...i,...i", dR, ex) / norm, -1.0, 1.0)
        # arccos loses accuracy near 0; the cross product's norm does not.
        angle = np.arctan2(np.linalg.norm(np.cross(dR, ex), axis=-1), cosang * norm) 
        stretch = np.abs(norm - 1.0)
        i_a, i_s = int(np.argmax(angle)), int(np.argmax(stretch))
        max_c = S_c = None
        if self.CH is not None:
            theta = self.angles(self.S)[..., 1]
            dpsi = self.angles(self.S, 1)[..., 2]
            res = np.abs(self.CH - dpsi / np.cos(theta))
            i_c = int(np.argmax(res))
            max_c, S_c = float(res[i_c]), float(self.S[i_c])
        return TrackDiagnostics(float(angle[i_a]), float(s[i_a]), float(stretch[i_s]), float(s[i_s]),
                                max_c, S_c, tol)

    def __repr__(self):
        label = f"{self.name!r}, " if self.name else ""
        return (f"TrackCurve({label}{self.S.size} nodes, S = {self.S[0]:.4g}..{self.S[-1]:.4g} m, "
                f"spline={self.spline!r})")


@dataclass(frozen=True)
class Track:
    """The three curves of a track file: ``center``, ``left`` and ``right``.

    ``track["left"]`` is ``track.left``; each parameter is kept as the
    attribute of that name.

    Parameters
    ----------
    center : TrackCurve
        The track's centre line.
    left, right : TrackCurve
        The reference lines of the left and right rails, each with its own
        arc length, frame and Euler angles (the demo track's are the centre
        line offset by ±748.034 mm in the canted plane, placed by the gauge rule).
    """

    center: TrackCurve
    left: TrackCurve
    right: TrackCurve

    def __post_init__(self):
        for name in CURVE_NAMES:
            if not isinstance(getattr(self, name), TrackCurve):
                raise TrackError(f"the {name} curve must be a TrackCurve, got {type(getattr(self, name)).__name__}",
                                 fix="build each with ss.TrackCurve(...), or read a track file with ss.read_track")

    def __getitem__(self, name):
        if name not in CURVE_NAMES:
            raise TrackError(f"unknown curve name {name!r}", fix="use 'center', 'left' or 'right'")
        return getattr(self, name)

    def curves(self):
        """The curves as a dict name -> TrackCurve, in file order.

        Returns
        -------
        dict of str -> TrackCurve
            ``{"center": ..., "left": ..., "right": ...}``, in the order of
            :data:`CURVE_NAMES`.
        """
        return {n: getattr(self, n) for n in CURVE_NAMES}
