"""Plain functions of the course: the numbers the notebooks print and the tests check.

Nothing here draws or needs ipywidgets; :mod:`switchsurf.course.views` draws
with them and :mod:`switchsurf.course.widgets` wires them to controls.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..surfaces.geometry import angle_between

__all__ = ["SMOOTHING_LAM", "profile_overshoot", "noisy_section",
           "compare_segmentations", "with_kind",
           "longitudinal_excursion", "spline_choice_numbers", "spline_choice_table",
           "format_choice_row", "CHOICE_HEADER", "GapFunction", "gap_function", "contact_transfers",
           "transfer_position", "on_blade", "blade_transfer", "blade_transfers", "wheelset_along_switch",
           "demo_blade_transfer"]


#: Smoothing parameter (m³) of a ``smoothing`` profile in the course's comparisons:
#: about a tenth of the node spacing cubed (0.5 mm nodes). It keeps every demo section
#: at three segments; even so, z(y) misses the steep gauge corner of the blade by a
#: fraction of a millimetre, where z' is large and the ∫z''² penalty dominates. Fixed,
#: so that the comparison is of the spline, not of a parameter search.
SMOOTHING_LAM = 1e-11


def profile_overshoot(section, per_interval=16):
    """Largest excursion (m) of z(y) beyond the two node values of any node interval.

    Between nodes y_i and y_i+1 a spline that "does not overshoot" stays
    within [min(z_i, z_i+1), max(z_i, z_i+1)] (PCHIP guarantees it). A
    smooth crown between two nodes near its top rises slightly above both,
    so a small value is genuine shape; large values are ringing.

    Parameters
    ----------
    section : ProfileSection
        The section whose spline z(y) is sampled between its nodes (y, z).
    per_interval : int
        Samples inside each interval.

    Returns
    -------
    overshoot : float
        Metres (>= 0).
    y_at : float
        Where it occurs (m).
    """
    y = section.y
    u = (np.arange(1, per_interval + 1) / (per_interval + 1))[None, :]
    yy = y[:-1, None] + np.diff(y)[:, None] * u                       # (n-1, k)
    zz = section(yy)
    zn = np.asarray(section.z)
    hi = np.maximum(zn[:-1], zn[1:])[:, None]
    lo = np.minimum(zn[:-1], zn[1:])[:, None]
    excess = np.maximum(zz - hi, lo - zz).clip(min=0.0)
    i = int(np.argmax(excess))
    return float(excess.ravel()[i]), float(yy.ravel()[i])


def longitudinal_excursion(surface, v, k, *, coordinate=1, samples=400):
    """Largest excursion (m) of a parts-mode surface between slices k and k + 1 at fixed v.

    At an integer v the surface passes through the resampled points of both
    slices; a longitudinal scheme that "does not overshoot" keeps
    S ↦ z(S, v) within [min(z_k, z_k+1), max(z_k, z_k+1)] on the open
    interval (S_k, S_k+1). A not-a-knot spline across a long interval beside
    short ones swings far outside.

    Parameters
    ----------
    surface : PartsSurface
        The surface, with its resampled slice points ``resampled``.
    v : int
        Resampled-point index, 0 … N − 1, present in both slices.
    k : int
        Interval between slices k and k + 1.
    coordinate : {0, 1}
        0 for y, 1 for z.
    samples : int
        Positions sampled inside the interval.

    Returns
    -------
    float
        Metres (>= 0).
    """
    S_k = surface.S_sections
    S = S_k[k] + (S_k[k + 1] - S_k[k]) * np.arange(1, samples + 1) / (samples + 1)
    x = surface.local_point_v(np.full_like(S, v), S)[:, coordinate]
    ends = surface.resampled[k:k + 2, int(v), coordinate]
    return float(max(0.0, np.max(x - ends.max()), np.max(ends.min() - x)))


def noisy_section(section, noise=0.0, seed=0, **options):
    """``section`` with Gaussian noise of standard deviation ``noise`` (m) added to its z.

    The noise is reproducible: numpy's ``default_rng(seed)``. ``options``
    are :class:`ProfileSection` keywords (``spline``, ``lam``,
    ``min_width``, ``curvature_threshold``...).

    Parameters
    ----------
    section : ProfileSection
        The section to copy: its S, node y, curve, label and source are
        kept; its spline kind too, unless ``options`` give ``spline``.
    noise : float, optional
        Standard deviation of the noise added to each node's z (m); 0 gives
        the same nodes.
    seed : int, optional
        Seed of the noise.
    **options
        Further :class:`ProfileSection` keywords of the new section.

    Returns
    -------
    ProfileSection
        A new section with the noisy z (m) at the same y; ``section`` does
        not change.

    Raises
    ------
    ProfileError
        ``options`` that cannot define the section (an unknown spline kind,
        a bad value).
    """
    from ..profile import ProfileSection

    z = np.asarray(section.z) + noise * np.random.default_rng(seed).standard_normal(section.y.size)
    keep = {"curve": section.curve, "label": section.label, "source": section.source}
    keep.update(options)
    if "spline" not in keep:
        keep["spline"] = section.spline
    return ProfileSection(section.S, section.y, z, **keep)


def compare_segmentations(section, truth, noise=0.0, seed=0):
    """Both segmentation rules on one section with seeded noise, against the true breakpoints.

    Parameters
    ----------
    section : ProfileSection
        A noise-free section.
    truth : Breakpoints
        Its true breakpoints (``demo.load_true_breakpoints()[section.label]``).
    noise : float
        Standard deviation of Gaussian noise added to z (m).
    seed : int
        Seed of the noise (see :func:`noisy_section`): both rules see the
        same noisy nodes.

    Returns
    -------
    dict
        ``sign`` and ``pattern``: the noisy ProfileSection of each rule (the
        thesis's sign rule with its default suppression, and the pattern
        rule); ``n_sign``, ``n_pattern``: their segment counts; ``error``
        (m): the pattern rule's largest breakpoint error against the truth
        (in y; NaN when it refuses); ``error_sign`` (m), the sign rule's when
        it gives the pattern's count, else NaN; ``evidence`` (rad, segment
        order) and ``spikes`` of the pattern rule.
    """
    from ..errors import SegmentationError

    sign = noisy_section(section, noise, seed)
    pattern = sign.replace(segmentation="pattern")
    out = {"sign": sign, "pattern": pattern, "n_sign": sign.n_segments}
    try:
        out["n_pattern"] = pattern.n_segments
        out["error"] = float(np.abs(pattern.breakpoints - truth.y).max())
        out["evidence"], out["spikes"] = pattern.evidence, pattern.spikes
    except SegmentationError as exc:
        out.update(n_pattern=0, error=np.nan, evidence=None, spikes=None, refused=str(exc))
    same = sign.n_segments == truth.y.size - 1
    out["error_sign"] = float(np.abs(sign.breakpoints - truth.y).max()) if same else np.nan
    return out


def with_kind(sections, kind, lam=None):
    """The sections with profile spline ``kind`` (themselves when they have it already).

    A ``smoothing`` kind gets the fixed ``lam`` (default :data:`SMOOTHING_LAM`).

    Parameters
    ----------
    sections : sequence of ProfileSection
        The sections; they do not change.
    kind : str
        Profile spline kind z(y), one of :data:`switchsurf.SPLINE_KINDS`.
    lam : float, optional
        Smoothing parameter (m³) of a ``smoothing`` kind; ignored for any
        other kind.

    Returns
    -------
    list of ProfileSection
        One per section, in order: the section itself when it already has
        ``kind`` (and, for ``smoothing``, that ``lam``), else a copy with the
        same nodes and the new spline.

    Raises
    ------
    ProfileError
        An unknown ``kind``, or a bad ``lam``.
    """
    if kind == "smoothing":
        lam = SMOOTHING_LAM if lam is None else lam
        return [s if (s.spline == kind and s.lam == lam) else s.with_spline(kind, lam=lam) for s in sections]
    return [s if s.spline == kind else s.with_spline(kind) for s in sections]


def spline_choice_numbers(curve, sections, profile="cubic", longitudinal="cubic",
                          parameterisation="y-linear", *, reference=None, n_t=9, n_between=4,
                          lam=1e-8):
    """Key numbers of one choice of profile spline, longitudinal spline and parameterisation.

    Parameters
    ----------
    curve : TrackCurve
        The rail curve the sections lie on (``track.right`` for the demo).
    sections : sequence of ProfileSection
        Their spline kind is replaced by ``profile``.
    profile, longitudinal : str
        Names of :data:`switchsurf.SPLINE_KINDS`. A ``smoothing`` profile
        uses λ = :data:`SMOOTHING_LAM`; a ``smoothing`` longitudinal spline
        the fixed ``lam`` (m³, weighing ∫p''² dS against squared misses).
    parameterisation : {"y-linear", "arc-length"}
        How the parameter t runs across each segment of a section: linear in
        y, or in arc length along the profile.
    reference : SwitchSurface, optional
        Surface to compare normals, heights and curvatures with, at the same
        (S, y); default cubic / cubic / y-linear.
    n_t : int
        Parameter values per segment sampled.
    n_between : int
        Positions sampled between neighbouring sections (plus the sections).
    lam : float
        Smoothing parameter (m³) of a ``smoothing`` longitudinal spline;
        unused for any other longitudinal kind.

    Returns
    -------
    dict
        ``ok`` (False when the surface cannot be built; ``error`` says why),
        ``profile_overshoot`` (m, largest over the sections, see
        :func:`profile_overshoot`), ``longitudinal_overshoot`` (m, largest
        excursion of y(t, S) or z(t, S) beyond the values at the two
        neighbouring sections), ``max_crease`` (rad, across the segment
        joins), ``normal_jump`` (rad, largest change of the normal across a
        section: nonzero only for a C⁰ longitudinal spline), ``normal_change``
        (rad, largest angle to the reference's normal at the same (S, y)),
        ``height_change`` (m, largest |z − z_ref| there), ``max_curvature``
        (1/m, largest |principal curvature|), ``curvature_change`` (1/m,
        largest |κ − κ_ref| at the same (S, y)), ``surface``.
    """
    from ..errors import SwitchSurfError
    from ..surfaces.thesis import SwitchSurface

    out = {"profile": profile, "longitudinal": longitudinal, "parameterisation": parameterisation, "ok": True}
    try:
        secs = with_kind(sections, profile)
        # ask every section for its segments first: a kind without curvature
        # (linear) then fails with the section's own SegmentationError
        [s.n_segments for s in secs]
        surf = SwitchSurface(curve, secs, longitudinal=longitudinal, parameterisation=parameterisation,
                             lam=lam if longitudinal == "smoothing" else None)
    except SwitchSurfError as exc:
        out.update(ok=False, error=getattr(exc, "what", str(exc)))
        return out
    if reference is None:
        reference = SwitchSurface(curve, with_kind(sections, "cubic"))
    S_k = surf.S_sections
    out["profile_overshoot"] = max(profile_overshoot(s)[0] for s in secs)
    # longitudinal overshoot, between each pair of neighbouring sections
    u = np.arange(1, n_between + 1) / (n_between + 1)
    S_in = (S_k[:-1, None] + np.diff(S_k)[:, None] * u).ravel()             # (q,)
    t = np.linspace(0.0, 1.0, n_t)
    m = surf.n_segments
    seg = np.arange(m)[:, None, None]
    P = surf.local_point(seg, t[None, :, None], S_in[None, None, :])         # (m, n_t, q, 2)
    N = surf.local_point(seg, t[None, :, None], S_k[None, None, :])         # (m, n_t, n, 2)
    left = np.repeat(np.arange(S_k.size - 1), n_between)
    lo = np.minimum(N[:, :, left], N[:, :, left + 1])
    hi = np.maximum(N[:, :, left], N[:, :, left + 1])
    out["longitudinal_overshoot"] = float(np.max(np.maximum(P - hi, lo - P).clip(min=0.0)))
    out["max_crease"] = surf.max_crease()[0]
    # the normal on both sides of every inner section
    eps = 1e-6
    Sa, Sb = S_k[1:-1] - eps, S_k[1:-1] + eps
    na = surf.normal(seg, t[None, :, None], Sa[None, None, :])
    nb = surf.normal(seg, t[None, :, None], Sb[None, None, :])
    out["normal_jump"] = float(np.max(angle_between(na, nb)))
    # compare with the reference at the same (S, y): inside both surfaces' lateral extent
    S_all = np.union1d(S_in, S_k[1:-1])
    b1, b2 = surf.segment_boundaries(S_all), reference.segment_boundaries(S_all)
    y_lo = np.maximum(b1.min(axis=1), b2.min(axis=1))
    y_hi = np.minimum(b1.max(axis=1), b2.max(axis=1))
    w = np.linspace(0.02, 0.98, 4 * n_t)
    Y = y_lo[:, None] + (y_hi - y_lo)[:, None] * w[None, :]
    SS = np.broadcast_to(S_all[:, None], Y.shape)
    sg1, t1 = surf.locate(SS, Y)
    sg2, t2 = reference.locate(SS, Y)
    out["normal_change"] = float(np.max(angle_between(surf.normal(sg1, t1, SS), reference.normal(sg2, t2, SS))))
    out["height_change"] = float(np.max(np.abs(surf.height(SS, Y) - reference.height(SS, Y))))
    k1 = surf.principal_curvatures(sg1, t1, SS)[0]
    k2 = reference.principal_curvatures(sg2, t2, SS)[0]
    # the across-rail curvature is the one of larger magnitude; compare the pair
    out["max_curvature"] = float(np.max(np.abs(k1)))
    out["curvature_change"] = float(np.max(np.abs(k1 - k2)))
    out["surface"] = surf
    return out


def spline_choice_table(curve, sections, choices=None, **options):
    """:func:`spline_choice_numbers` for a list of (profile, longitudinal, parameterisation).

    By default: every profile kind with cubic longitudinal splines, every
    longitudinal kind with cubic profiles, and both parameterisations with
    cubic / cubic — the exploration the thesis leaves open.

    Parameters
    ----------
    curve : TrackCurve
        The rail curve the sections lie on.
    sections : sequence of ProfileSection
        The sections; each choice uses them with its own profile kind
        (:func:`with_kind`, made once per kind).
    choices : sequence of (str, str, str), optional
        (profile, longitudinal, parameterisation) triples, as the arguments
        of :func:`spline_choice_numbers`; default the list above.
    **options
        Passed to every :func:`spline_choice_numbers` call (``n_t``,
        ``n_between``, ``lam``). The reference surface of every row is the
        cubic / cubic / y-linear one.

    Returns
    -------
    list of dict
        :func:`spline_choice_numbers`' dict of each choice, in the order of
        ``choices`` (a choice that cannot be built has ``ok`` False).
    """
    from ..splines import SPLINE_KINDS

    if choices is None:
        choices = ([(k, "cubic", "y-linear") for k in SPLINE_KINDS]
                   + [("cubic", k, "y-linear") for k in SPLINE_KINDS if k != "cubic"]
                   + [("cubic", "cubic", "arc-length")])
    from ..surfaces.thesis import SwitchSurface

    # one set of sections per profile kind: segmenting them is the slow part
    by_kind = {}
    for c in choices:
        if c[0] not in by_kind:
            by_kind[c[0]] = with_kind(sections, c[0])
    reference = SwitchSurface(curve, by_kind.get("cubic") or with_kind(sections, "cubic"))
    return [spline_choice_numbers(curve, by_kind[c[0]], *c, reference=reference, **options) for c in choices]


def format_choice_row(row):
    """One line of a spline-choice table (µm, mrad, 1/m).

    The columns are those of :data:`CHOICE_HEADER`: the three names, then
    profile and longitudinal overshoot (µm), crease, normal jump and normal
    change (mrad), height change (µm), largest |κ| and its change (1/m).

    Parameters
    ----------
    row : dict
        One of :func:`spline_choice_numbers`' dicts, its numbers in SI units
        (m, rad, 1/m).

    Returns
    -------
    str
        The line, without a newline; for a row with ``ok`` False the three
        names and why it cannot be built (its ``error``, whitespace joined,
        cut at 150 characters).
    """
    head = f"{row['profile']:13s} {row['longitudinal']:13s} {row['parameterisation']:10s}"
    if not row["ok"]:
        why = " ".join(row["error"].split())
        return f"{head}  cannot be built: {why[:150]}"
    return (f"{head} {1e6 * row['profile_overshoot']:9.3f} {1e6 * row['longitudinal_overshoot']:9.3f} "
            f"{1000 * row['max_crease']:8.3f} {1000 * row['normal_jump']:8.3f} "
            f"{1000 * row['normal_change']:8.3f} {1e6 * row['height_change']:9.3f} "
            f"{row['max_curvature']:8.1f} {row['curvature_change']:8.2f}")


CHOICE_HEADER = (f"{'profile':13s} {'longitud.':13s} {'param.':10s} {'prof.os':>9s} {'long.os':>9s} "
                 f"{'crease':>8s} {'n-jump':>8s} {'Δnormal':>8s} {'Δheight':>9s} {'max|κ|':>8s} {'Δκ':>8s}\n"
                 f"{'':13s} {'':13s} {'':10s} {'µm':>9s} {'µm':>9s} {'mrad':>8s} {'mrad':>8s} "
                 f"{'mrad':>8s} {'µm':>9s} {'1/m':>8s} {'1/m':>8s}")


# ------------------------------------------------------------- wheel on the rail (notebook 09)
@dataclass(frozen=True)
class GapFunction:
    """The gap function of a wheel over a rail: the lowest gap on each wheel profile point's circle.

    For profile point s at angle φ on its circle, with the wheel unrotated and
    not lifted (dz = 0), G(s, φ) = R0 − ρ(s)·cos φ − h(S + ρ(s)·sin φ, y + y_w(s)),
    and g(s) = G(s, φ*(s)), φ*(s) the circle's lowest point where the wheel's
    and the rail's slopes along x agree (the contact locus; see :func:`gap_function`).

    Each parameter is kept as the attribute of that name.

    Parameters
    ----------
    S, shift : float
        Wheel position (m) and lateral shift (m).
    s : ndarray, shape (m,)
        Arc length along the wheel profile (m).
    y_wheel : ndarray, shape (m,)
        y_w(s) (m); ``shift + y_wheel`` is the lateral place over the rail.
    gap : ndarray, shape (m,)
        g(s) (m); NaN where the point's circle meets no rail.
    x : ndarray, shape (m,)
        Where on the circle the minimum lies: x − S = ρ·sin φ* (m), ahead positive.
    slope_x : ndarray, shape (m,)
        The rail's slope ∂h/∂x there; at an interior minimum tan φ* = ∂h/∂x.
    minima : list of dict
        The local minima of g, deepest first: ``s``, ``y`` (lateral place, m),
        ``gap`` (above the deepest, m), ``g`` (m), ``x`` (ahead of S, m).
    dz : float
        −min g: the lift at first touch (m).
    """

    S: float
    shift: float
    s: np.ndarray
    y_wheel: np.ndarray
    gap: np.ndarray
    x: np.ndarray
    slope_x: np.ndarray
    minima: list
    dz: float

    @property
    def y(self):
        """Lateral place of each profile point over the rail, shift + y_w (m)."""
        return self.shift + self.y_wheel


def _locus_at(pl, s):
    """The library's tight locus solve at profile points s of the one placed wheel: points and Locus."""
    from ..contact.locus import TOL_PHI, solve_locus

    p = np.zeros(s.size, dtype=int)
    points = pl.points(p, s)
    return points, solve_locus(pl, p, points, pl.phi_bounds(p, points)[2], TOL_PHI)


def _refined_minima(pl, s, locus, i):
    """The interior sampled minima i of g refined by the library's regula falsi on g′ = 0.

    Each is bracketed by the grid interval beside it where g′ changes sign
    from − to + (the one on the side g′ points to, else both intervals).
    Returns the refined points' s, g, x (ahead of S), y_w, and where each is
    kept: one without such a bracket, or whose refinement is no lower than
    the sample, is not.
    """
    from ..contact.locus import Brackets, refine_brackets

    D = locus.Gs
    a = np.where(D[i] < 0, i, i - 1)
    b = a + 1
    wide = ~((D[a] < 0) & (D[b] > 0))
    a, b = np.where(wide, i - 1, a), np.where(wide, i + 1, b)
    ok = (D[a] < 0) & (D[b] > 0)
    a, b = a[ok], b[ok]
    refined = refine_brackets(pl, Brackets(np.zeros(a.size, dtype=int), s[a], s[b], locus.G[a], locus.G[b],
                                           D[a], D[b], locus.phi[a], locus.phi[b]))
    s_min = s[i].copy()
    k = np.flatnonzero(refined.found)
    s_min[np.flatnonzero(ok)[k]] = refined.s[k]
    points, at = _locus_at(pl, s_min)
    keep = at.valid & np.isfinite(at.G) & (at.G <= locus.G[i])       # never worse than the sample
    return s_min, at.G, points.rho * np.sin(at.phi), points.yw, keep


def gap_function(surface, wheel, S, y=0.0, *, ds=1e-3, near=0.0005):
    """The gap function g(s) of an unrotated wheel at (S, y), sampled finely, with all its local minima.

    For every profile point s (every ``ds`` of arc length) the lowest point
    of its circle is the library's contact locus
    (:func:`switchsurf.contact.locus.solve_locus`, solved tightly from x = 0:
    the branch ``first_touch`` follows), and each interior local minimum of
    the sampled g is refined by the library's regula falsi on g′(s) = 0
    (:func:`switchsurf.contact.locus.refine_brackets`) in the grid interval
    beside it where g′ changes sign; a minimum where g falls to the end of
    the rail is kept as sampled. Two minima closer than about ``ds`` show as
    one.

    Unlike :func:`switchsurf.first_touch` it keeps every local minimum of g
    within ``near``, also a shoulder in the side of a deeper valley (the
    search drops those rising less than ``SEPARATION`` above it, and samples
    g every 1.5 mm): what the search counts as one contact shows here. The
    independent check of both is the brute-force mesh
    (:func:`switchsurf.contact.brute.first_touch_brute`).

    Parameters
    ----------
    surface : RunningSurface
        The running surface (its track frame is the frame of everything here).
    wheel : WheelProfile
        The wheel (:func:`switchsurf.read_wheel`).
    S, y : float
        Wheel position and lateral shift (m); roll and yaw are zero.
    ds : float
        Spacing of the profile points (m).
    near : float
        Minima more than ``near`` (m) above the deepest are left out of ``minima``.

    Returns
    -------
    GapFunction
        ``dz`` is −(the deepest refined minimum).
    """
    from ..contact.placement import Placement, check_query, rail_height

    pl = Placement(surface, wheel, check_query(surface, wheel, S, y, near=near))
    s = np.linspace(0.0, wheel.length, max(int(np.ceil(wheel.length / ds)), 2) + 1)
    points, locus = _locus_at(pl, s)
    yw = points.yw
    has = locus.valid & np.isfinite(locus.G)
    nan = np.where(has, 0.0, np.nan)
    g = locus.G + nan
    x = points.rho * np.sin(locus.phi) + nan
    slope = rail_height(surface, locus.X[:, 0], locus.X[:, 1])[1] + nan
    gi = np.where(has, g, np.inf)
    left, right = np.r_[np.inf, gi[:-1]], np.r_[gi[1:], np.inf]
    low = has & (((gi <= left) & (gi < right)) | ((gi < left) & (gi <= right)))
    interior = low & np.isfinite(left) & np.isfinite(right)
    minima = [{"s": float(s[j]), "g": float(g[j]), "x": float(x[j]), "y": float(y + yw[j])}
              for j in np.flatnonzero(low & ~interior)]
    i = np.flatnonzero(interior)
    if i.size:
        s_min, g_min, x_min, yw_min, keep = _refined_minima(pl, s, locus, i)
        for k, j in enumerate(i):
            if keep[k]:
                minima.append({"s": float(s_min[k]), "g": float(g_min[k]), "x": float(x_min[k]),
                               "y": float(y + yw_min[k])})
            else:
                minima.append({"s": float(s[j]), "g": float(g[j]), "x": float(x[j]), "y": float(y + yw[j])})
    minima.sort(key=lambda c: c["g"])
    for c in minima:
        c["gap"] = c["g"] - minima[0]["g"]
    minima = [c for c in minima if c["gap"] <= near]
    return GapFunction(S=float(S), shift=float(y), s=s, y_wheel=yw, gap=g, x=x, slope_x=slope, minima=minima,
                       dz=-minima[0]["g"] if minima else float("nan"))


def contact_transfers(scan, split=0.0, along="S"):
    """Where the first contact of a scan moves across the lateral line y = ``split`` (m).

    Parameters
    ----------
    scan : ContactScan
        Positions in order along ``along``.
    split : float
        A lateral place (m) between the two rails (the flangeway or the
        valley between blade and stock rail).
    along : {"S", "shift"}
        The scanned variable.

    Returns
    -------
    list of dict
        Per crossing: ``between`` (the two neighbouring positions, m),
        ``index`` (of the later one), ``from_y`` and ``to_y`` (the first
        contact's lateral place before and after, m).
    """
    v = np.asarray(scan.S if along == "S" else scan.shift)
    side = scan.y > split
    out = []
    for k in np.flatnonzero(side[1:] != side[:-1]) + 1:
        out.append({"between": (float(v[k - 1]), float(v[k])), "index": int(k),
                    "from_y": float(scan.y[k - 1]), "to_y": float(scan.y[k])})
    return out


def transfer_position(surface, wheel, between, *, along="S", S=None, y=0.0, split=0.0, tol=1e-9, near=0.0005):
    """Bisection of :func:`switchsurf.first_touch` on which side of ``split`` the first contact lies.

    Parameters
    ----------
    surface : RunningSurface
        The running surface.
    wheel : WheelProfile
        The wheel (:func:`switchsurf.read_wheel`).
    between : (float, float)
        Two positions (m) with the first contact on either side of y = split
        (``contact_transfers(...)["between"]``).
    along : {"S", "shift"}
        Bisect in the track position S (at lateral shift ``y``) or in the
        lateral shift (at track position ``S``).
    S : float, optional
        Track position (m) of every placement when ``along="shift"``
        (required then); unused when ``along="S"``.
    y : float
        Lateral shift (m) of every placement when ``along="S"``; unused when
        ``along="shift"``.
    split : float
        The lateral line y = ``split`` (m) the first contact crosses.
    tol : float
        Width of the final interval (m).
    near : float
        As for :func:`switchsurf.first_touch`: the gap (m) within which a
        second minimum counts as a contact.

    Returns
    -------
    position : float
        The middle of the final interval (m).
    touch : FirstTouch
        First touch there (both contacts, their gaps within a few tol).

    Raises
    ------
    ValueError
        The first contact lies on the same side of ``split`` at both ends of
        ``between``.
    DomainError, ContactError
        As :func:`switchsurf.first_touch`, for a placement outside the
        surface or a wheel that does not meet the rail.
    """
    from ..contact import first_touch

    def place(v):
        return first_touch(surface, wheel, v, y, near=near) if along == "S" else \
            first_touch(surface, wheel, S, v, near=near)

    a, b = (float(v) for v in between)
    side_a = place(a).contacts[0].y > split
    if (place(b).contacts[0].y > split) == side_a:
        raise ValueError(f"the first contact lies on the same side of y = {split} m at {a} and {b}")
    while abs(b - a) > tol:
        mid = 0.5 * (a + b)
        if (place(mid).contacts[0].y > split) == side_a:
            a = mid
        else:
            b = mid
    mid = 0.5 * (a + b)
    return mid, place(mid)


# ------------------------------------------------------------- a wheelset on the turnout (notebook 10)
def on_blade(surface, S, y):
    """Whether rail points (S, y) of a blade-beside-stock-rail switch lie on the blade.

    The switch's sections have three segments (the demo's: I the blade's
    crown, II the valley, III the stock rail's crown, in decreasing y); a
    point is on the blade on segment I, or on the half of the valley next
    to it. Before the toe the incoming stock rail continues segment III
    (nothing is on the blade), beyond the sections the outgoing blade
    continues segment I (all is).

    Parameters
    ----------
    surface : SwitchSurface
        The switch rail (a right rail: the blade at the larger y).
    S, y : array_like
        Track positions along the rail and lateral places in its frame (m),
        broadcast together (a contact's ``x`` and ``y``).

    Returns
    -------
    ndarray of bool
        The broadcast shape of S and y; False where no segment covers y.
    """
    seg, t = surface.locate(S, y, missing="nan")
    with np.errstate(invalid="ignore"):
        return (seg == 0) | ((seg == 1) & (t < 0.5))


def _refine_transfers(rails, wheelset, lo, hi, y, tol, points):
    """Narrow each interval [lo_i, hi_i] (stock rail at lo, blade at hi) to ``tol`` by grids of ``points``.

    All intervals are refined together: every grid is one batch of wheelsets
    (:func:`~switchsurf.contact.wheelset.solve_wheelsets`), which costs little
    more than one position. Returns the middles of the final intervals.
    """
    from ..contact.wheelset import solve_wheelsets

    lo, hi, y = (np.array(v, dtype=float) for v in (lo, hi, y))
    u = np.linspace(0.0, 1.0, points)
    while lo.size and np.max(hi - lo) > tol:
        S = lo[:, None] + (hi - lo)[:, None] * u[None, :]
        Y = np.broadcast_to(y[:, None], S.shape)
        sol = solve_wheelsets(rails, wheelset, S.ravel(), Y.ravel(), np.zeros(S.size))
        x = np.array([t.contacts[0].x for t in sol.right])
        yc = np.array([t.contacts[0].y for t in sol.right])
        blade = on_blade(rails.right, x, yc).reshape(S.shape)
        blade[:, -1] = True                      # hi is on the blade: the bracket holds
        k = np.maximum(np.argmax(blade, axis=1), 1)
        rows = np.arange(S.shape[0])
        lo, hi = S[rows, k - 1], S[rows, k]
    return 0.5 * (lo + hi)


def blade_transfer(rails, wheelset, between, y=0.0, *, tol=1e-2, points=12):
    """Where in S the right wheel's first contact goes over to the blade, at lateral place y.

    The interval is searched by grids of ``points`` positions, each over the
    interval the last one found, until it is ``tol`` wide; a grid is one
    batch of wheelsets, which places many for little more than the price of
    one.

    Parameters
    ----------
    rails : RailPair
        Its right rail the switch (:func:`on_blade` tells the blade).
    wheelset : Wheelset
        The wheels.
    between : (float, float)
        Two centre-line positions (m), the first contact on the stock rail
        at the first and on the blade at the second.
    y : float
        Lateral place of the wheelset centre (m).
    tol : float
        Width of the final interval (m).
    points : int
        Positions per grid, ends included (>= 3).

    Returns
    -------
    float
        The middle of the final interval (m, centre-line S): between the
        last position on the stock rail and the first on the blade.

    Raises
    ------
    ValueError
        The first contact on the blade at the first end of ``between`` or on
        the stock rail at the second.
    """
    from ..contact import contact_geometry

    a, b = (float(v) for v in between)
    ends = contact_geometry(rails, wheelset, [a, b], [float(y)])
    on = on_blade(rails.right, ends.right.x[:, 0], ends.right.y[:, 0])
    if on[0] or not on[1]:
        raise ValueError(f"the first contact is not on the stock rail at S = {a} m and on the blade at "
                         f"{b} m (y = {y} m)")
    return float(_refine_transfers(rails, wheelset, [a], [b], [float(y)], tol, points)[0])


def blade_transfers(rails, wheelset, table, *, tol=1e-2, points=12):
    """Per lateral place of a contact geometry table, the first S where the right wheel takes the blade.

    Parameters
    ----------
    rails : RailPair
        The rails of the table (its right rail the switch).
    wheelset : Wheelset
        Its wheels.
    table : ContactGeometry
        :func:`switchsurf.contact_geometry` over increasing S.
    tol : float
        Each transfer is refined to ``tol`` (m), as :func:`blade_transfer`
        does, all of them together.
    points : int
        Positions per refining grid (>= 3).

    Returns
    -------
    on : ndarray of bool, shape (n_S, n_y)
        Whether the right wheel's first contact lies on the blade.
    S : ndarray, shape (n_y,)
        The first S (m) where it goes over to the blade; NaN where it does
        not within the table.
    """
    on = on_blade(rails.right, table.right.x, table.right.y)
    out = np.full(table.y.size, np.nan)
    found = [(j, int(k[0])) for j, k in ((j, np.flatnonzero(on[1:, j] & ~on[:-1, j])) for j in range(table.y.size))
             if k.size]
    if found:
        cols = [j for j, _ in found]
        lo = [table.S[k] for _, k in found]
        hi = [table.S[k + 1] for _, k in found]
        out[cols] = _refine_transfers(rails, wheelset, lo, hi, table.y[cols], tol, points)
    return on, out


def wheelset_along_switch(rails, wheelset, S, y=0.0, *, tol=1e-2):
    """Δr along the switch at one lateral place, and where the right wheel takes the blade.

    Parameters
    ----------
    rails : RailPair
        Its right rail the switch.
    wheelset : Wheelset
        The wheels.
    S : array_like, shape (n,)
        Increasing centre-line positions (m).
    y : float
        Lateral place of the wheelset centre (m).
    tol : float
        The transfer is bisected to ``tol`` (m).

    Returns
    -------
    dict
        ``S`` (m), ``delta_r`` and ``roll`` (shape (n,), m and rad),
        ``transfer`` (m, NaN when the blade does not take the wheel within
        S) and ``table`` (the :class:`~switchsurf.contact.ContactGeometry`).
    """
    from ..contact import contact_geometry

    table = contact_geometry(rails, wheelset, np.asarray(S, dtype=float), [float(y)])
    _, transfer = blade_transfers(rails, wheelset, table, tol=tol)
    return {"S": table.S, "delta_r": table.delta_r[:, 0], "roll": table.roll[:, 0],
            "transfer": float(transfer[0]), "table": table}


def demo_blade_transfer(right, wheelset=None, S=(13.0, 14.0, 15.0, 16.0, 17.0, 18.0), y=0.0, *, tol=1e-2):
    """Where the demo wheelset's right wheel takes the blade of a demo switch built another way (notebook 07).

    The surface replaces the right rail of :func:`switchsurf.demo.rails`
    (the left stays the plain stock rail); the transfer is found among the
    positions ``S`` and refined to ``tol`` (:func:`wheelset_along_switch`).

    Parameters
    ----------
    right : SwitchSurface
        A surface of the demo's sections on ``track.right`` (any spline
        choice, with or without the plain-rail ends).
    wheelset : Wheelset, optional
        Default :func:`switchsurf.demo.wheelset`.
    S : sequence of float
        Increasing centre-line positions (m) to look for the transfer among.
    y : float
        Lateral place of the wheelset centre (m).
    tol : float
        The transfer is refined to ``tol`` (m).

    Returns
    -------
    float
        Centre-line S (m) of the transfer; NaN when the blade does not take
        the wheel within ``S``.
    """
    from ..contact import RailPair
    from . import demo

    track = demo.load_track()
    rails = RailPair.from_track(track, demo.left_rail(track=track), right)
    return wheelset_along_switch(rails, wheelset or demo.wheelset(), S, y, tol=tol)["transfer"]
