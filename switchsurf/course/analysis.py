"""Plain functions of the course: the numbers the notebooks print and the tests check.

Nothing here draws or needs ipywidgets; :mod:`switchsurf.course.views` draws
with them and :mod:`switchsurf.course.widgets` wires them to controls.
"""

from __future__ import annotations

import numpy as np

__all__ = ["SMOOTHING_LAM", "demo_switch", "demo_surface", "profile_overshoot", "noisy_section", "with_kind",
           "normal_angle", "longitudinal_excursion", "spline_choice_numbers", "spline_choice_table",
           "format_choice_row", "CHOICE_HEADER"]


def demo_switch():
    """(track, sections) of the bundled demo switch: :func:`switchsurf.course.demo.load`."""
    from . import demo

    return demo.load()


def demo_surface(**options):
    """The demo switch surface on the right rail: ``SwitchSurface(track.right, sections, **options)``."""
    from ..surfaces.thesis import SwitchSurface

    track, sections = demo_switch()
    return SwitchSurface(track.right, sections, **options)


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
    """
    from ..profile import ProfileSection

    z = np.asarray(section.z) + noise * np.random.default_rng(seed).standard_normal(section.y.size)
    keep = {"curve": section.curve, "label": section.label, "source": section.source}
    keep.update(options)
    if "spline" not in keep:
        keep["spline"] = section.spline
    return ProfileSection(section.S, section.y, z, **keep)


def with_kind(sections, kind, lam=None):
    """The sections with profile spline ``kind`` (themselves when they have it already).

    A ``smoothing`` kind gets the fixed ``lam`` (default :data:`SMOOTHING_LAM`).
    """
    if kind == "smoothing":
        lam = SMOOTHING_LAM if lam is None else lam
        return [s if (s.spline == kind and s.lam == lam) else s.with_spline(kind, lam=lam) for s in sections]
    return [s if s.spline == kind else s.with_spline(kind) for s in sections]


def normal_angle(a, b):
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.einsum("...i,...i->...", a, b))


def spline_choice_numbers(curve, sections, profile="cubic", longitudinal="cubic",
                          parameterisation="y-linear", *, reference=None, n_t=9, n_between=4,
                          lam=1e-8):
    """Key numbers of one choice of profile spline, longitudinal spline and parameterisation.

    Parameters
    ----------
    curve : TrackCurve
    sections : sequence of ProfileSection
        Their spline kind is replaced by ``profile``.
    profile, longitudinal : str
        Names of :data:`switchsurf.SPLINE_KINDS`. A ``smoothing`` profile
        uses λ = :data:`SMOOTHING_LAM`; a ``smoothing`` longitudinal spline
        the fixed ``lam`` (m³, weighing ∫p''² dS against squared misses).
    parameterisation : {"y-linear", "arc-length"}
    reference : SwitchSurface, optional
        Surface to compare normals, heights and curvatures with, at the same
        (S, y); default cubic / cubic / y-linear.
    n_t : int
        Parameter values per segment sampled.
    n_between : int
        Positions sampled between neighbouring sections (plus the sections).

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
    out["normal_jump"] = float(np.max(normal_angle(na, nb)))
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
    out["normal_change"] = float(np.max(normal_angle(surf.normal(sg1, t1, SS), reference.normal(sg2, t2, SS))))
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

    Returns
    -------
    list of dict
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
    """One line of a spline-choice table (µm, mrad, 1/m)."""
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
