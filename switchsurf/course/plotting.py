"""Figures of tracks, sections and surfaces (matplotlib; never imported by the core).

Every function draws into a new figure (or the axes given), returns the
figure, and leaves saving and showing to the caller.
"""

from __future__ import annotations

import numpy as np

from ..segments import segment_name
from ..surfaces.parts.surface import SliceSection

#: One colour per curve, used wherever curves are drawn.
CURVE_COLOURS = {"center": "0.35", "left": "tab:blue", "right": "tab:red"}


def _axes(ax, **figure):
    """(figure, axes): those of ``ax``, or a new figure with one axes (``figure``: plt.subplots keywords)."""
    import matplotlib.pyplot as plt

    if ax is None:
        return plt.subplots(**figure)
    return ax.figure, ax


def _mark_sections(ax, surface, S, **style):
    """Vertical lines at the sections' S and the end profiles' (if any) within the samples ``S`` (m)."""
    for S_k in np.union1d(surface.S_sections, surface.S_ends):
        if S[0] <= S_k <= S[-1]:
            ax.axvline(S_k, **style)


#: A slice of a parts-mode surface seen as a section; the class moved to the surfaces
#: (:class:`switchsurf.surfaces.parts.surface.SliceSection`, ``PartsSurface.data_sections``).
SliceView = SliceSection


def sections_of(surface):
    """The sections a surface was built from (tuple): :attr:`RunningSurface.data_sections
    <switchsurf.surfaces.base.RunningSurface.data_sections>` — ``surface.sections`` in thesis
    mode, a :class:`SliceSection` per slice in parts mode.

    Parameters
    ----------
    surface : RunningSurface
        A thesis-mode (:class:`~switchsurf.SwitchSurface`) or parts-mode
        (:class:`~switchsurf.PartsSurface`) surface.

    Returns
    -------
    tuple of ProfileSection or SliceSection
        One per section or slice, in increasing S; each callable as z(y)
        (m) and with its ``S`` (m) and segment ends.
    """
    return tuple(surface.data_sections)


def plot_track(track, *, frames_every=3.0, axis_length=0.6):
    """Plan and elevation of a track's three curves with frames drawn along them.

    The counterpart of thesis Figs 1 and 6: each curve with its track frame's
    x (tangent) and y (lateral) axes at stations ``frames_every`` metres apart,
    then the elevation Z(S) of each curve, where cant separates the rails.

    Parameters
    ----------
    track : Track
        The track; its center, left and right curves are drawn.
    frames_every : float
        Spacing of the drawn frames along each curve (m).
    axis_length : float
        Drawn length of each frame axis (m).

    Returns
    -------
    matplotlib.figure.Figure
        The new figure.
    """
    import matplotlib.pyplot as plt

    fig, (plan, elev) = plt.subplots(2, 1, figsize=(11, 5.5), height_ratios=[1, 1.3], layout="constrained")
    for name, cv in track.curves().items():
        col = CURVE_COLOURS[name]
        s = np.linspace(*cv.S_range, 400)
        R = cv.position(s)
        plan.plot(R[:, 0], R[:, 1], color=col, label=f"{name} curve")
        elev.plot(s, 1000 * R[:, 2], color=col, label=name)
        st = np.arange(cv.S_range[0], cv.S_range[1] + 1e-9, frames_every)
        P, A = cv.position(st), cv.frame(st)
        for axis, style in ((0, dict(color="k")), (1, dict(color=col, alpha=0.7))):
            plan.quiver(P[:, 0], P[:, 1], A[:, 0, axis], A[:, 1, axis], angles="xy", scale_units="xy",
                        scale=1 / axis_length, width=0.0025, **style)
        plan.plot(cv.X, cv.Y, ".", color=col, ms=3)
    plan.set_aspect("equal")
    plan.set_xlabel("X (m)")
    plan.set_ylabel("Y (m)")
    plan.set_title("Plan: curves, nodes and track frames (black: x axis, coloured: y axis)")
    plan.legend(loc="lower left", fontsize="small")
    elev.set_xlabel("S along each curve (m)")
    elev.set_ylabel("Z (mm)")
    elev.set_title("Elevation: the grade lifts all three; cant turns the rails about the centre line")
    elev.grid(alpha=0.3)
    elev.legend(fontsize="small")
    return fig


#: Colours of segments I, II, III, ... (crowns warm, valley cool, as in thesis Fig 11).
SEGMENT_COLOURS = ("tab:red", "tab:blue", "tab:green", "tab:purple", "tab:orange", "tab:brown")


def plot_sections(sections, ax=None, *, offset=0.0, nodes=False, samples=400):
    """Profile sections with their segments coloured and breakpoints marked.

    The counterpart of thesis Figs 2, 4, 5 and 8–11: each section's spline
    z(y) drawn segment by segment in the colour of its segment number
    (I, II, III, … from the gauge side outward), breakpoints as black dots,
    in millimetres.

    Parameters
    ----------
    sections : ProfileSection or sequence of ProfileSection
        The sections drawn, y and z in m (shown in mm).
    ax : matplotlib.axes.Axes, optional
        Axes to draw into; a new figure when omitted.
    offset : float
        Vertical shift between consecutive sections (m), to separate
        overlapping curves; 0 draws them on top of one another.
    nodes : bool
        Also mark the measured nodes.
    samples : int
        Evaluation points per segment.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given).

    Notes
    -----
    A section whose segmentation fails is drawn in grey, with the error's
    words in the legend.
    """

    from ..errors import SegmentationError

    if hasattr(sections, "breakpoints"):
        sections = [sections]
    sections = list(sections)
    fig, ax = _axes(ax, figsize=(10, 5), layout="constrained")
    named = set()
    for k, sec in enumerate(sections):
        shift = k * offset
        name = f"S = {sec.S:.4g} m"
        try:
            m = sec.n_segments
        except SegmentationError as exc:
            yy = np.linspace(sec.y[0], sec.y[-1], samples)
            ax.plot(1000 * yy, 1000 * (sec(yy) + shift), color="0.6",
                    label=f"{name}: {exc.what[:40]}")
            continue
        for j in range(m):
            a, b = sec.segment_ends(j)
            yy = np.linspace(a, b, samples)
            col = SEGMENT_COLOURS[j % len(SEGMENT_COLOURS)]
            label = None
            if j not in named:
                label = f"segment {segment_name(j)}"
                named.add(j)
            ax.plot(1000 * yy, 1000 * (sec(yy) + shift), color=col, lw=1.4, label=label)
        bp = sec.breakpoints
        ax.plot(1000 * bp, 1000 * (sec(bp) + shift), "o", color="k", ms=3.5,
                label="breakpoints" if k == 0 else None)
        if nodes:
            ax.plot(1000 * sec.y, 1000 * (np.asarray(sec.z) + shift), ".", color="0.4", ms=1.5)
        ax.annotate(name, (1000 * sec.y[0], 1000 * (sec.z[0] + shift)), fontsize="x-small",
                    ha="right", va="center", xytext=(-3, 0), textcoords="offset points")
    curve = {s.curve for s in sections}
    side = ""
    if curve == {"right"}:
        side = " (right rail: gauge side at +y, segments numbered from there)"
    elif curve == {"left"}:
        side = " (left rail: gauge side at −y, segments numbered from there)"
    ax.set_xlabel("y (mm), to the left" + side)
    ax.set_ylabel("z (mm)" + (f", sections shifted by {1000 * offset:g} mm each" if offset else ""))
    ax.set_title("Profile sections and their segments (z'' < 0: crowns, z'' > 0: valley)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small", loc="best")
    return fig


# ----------------------------------------------------------------- surfaces
def local_axes_3d(ax, box=(2.4, 1.4, 0.8)):
    """Label 3-D axes for a surface drawn in its track frame (S in m; y, z in mm) and set their box.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        The 3-D axes, changed in place.
    box : (float, float, float)
        The box aspect of (S, y, z), as ``Axes3D.set_box_aspect`` takes it.
    """
    ax.set_xlabel("S (m)", labelpad=8)
    ax.set_ylabel("y (mm)", labelpad=8)
    ax.set_zlabel("z (mm)", labelpad=4)
    ax.set_box_aspect(box, zoom=1.2)


def plot_skinning(surface, ax=None, *, t=(0.0, 0.5, 1.0), samples=200):
    """Sections placed along the track and the longitudinal splines between them.

    The counterpart of thesis Fig. 12: every section z_k(y) drawn at its own
    S in the track frame (S along, y across, z up, in mm), with the points of
    parameter ``t`` in each segment (solid) joined by the longitudinal
    splines of the surface. Drawn in track-frame coordinates because a
    switch is tens of metres long and a few centimetres wide: in global
    coordinates the sections would be invisible.

    Parameters
    ----------
    surface : SwitchSurface
        A thesis-mode surface, with its sections.
    ax : mpl_toolkits.mplot3d.Axes3D, optional
        3-D axes to draw into; a new figure when omitted.
    t : sequence of float
        Segment parameters whose longitudinal splines are drawn.
    samples : int
        Points per drawn curve.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given).
    """
    import matplotlib.pyplot as plt

    if ax is None:
        fig = plt.figure(figsize=(10, 5.5), layout="constrained")
        ax = fig.add_subplot(projection="3d")
    else:
        fig = ax.figure
    S_k = surface.S_sections
    for sec in surface.data_sections:
        yy = np.linspace(sec.y[0], sec.y[-1], samples)
        ax.plot(np.full_like(yy, sec.S), 1000 * yy, 1000 * sec(yy), color="0.45", lw=0.9)
    S = np.linspace(S_k[0], S_k[-1], samples)
    for j in range(surface.n_segments):
        col = SEGMENT_COLOURS[j % len(SEGMENT_COLOURS)]
        for tv in t:
            nodes = surface.local_point(j, tv, S_k)
            curve = surface.local_point(j, tv, S)
            ax.plot(S, 1000 * curve[:, 0], 1000 * curve[:, 1], color=col, lw=1.2)
            ax.plot(S_k, 1000 * nodes[:, 0], 1000 * nodes[:, 1], "o", color=col, ms=3.5)
    local_axes_3d(ax)
    ax.view_init(elev=28, azim=-58)
    ax.set_title("Sections placed along the track (grey) and longitudinal splines through\n"
                 f"the points t = {', '.join(f'{v:g}' for v in t)} of every segment (colours)")
    return fig


#: Camera angles (elevation, azimuth in degrees) of the named surface views.
SURFACE_VIEWS = {
    "oblique": (32, 120),
    "along the track": (10, 172),
    "from the gauge side": (14, 95),
    "from above": (89, 90),
}


def plot_surface(surface, ax=None, *, segments=None, n_t=15, n_S=120, S=None, view="oblique",
                 shade="segment"):
    """The skinned surface in track-frame coordinates (S, y, z), one colour per segment.

    The counterpart of thesis Figs 14–17: each segment surface (t from 0 to
    1 across, S along) drawn from :meth:`SwitchSurface.grid`; with all
    segments together it is the complete surface.

    Parameters
    ----------
    surface : SwitchSurface
        The surface drawn, in its track frame.
    ax : mpl_toolkits.mplot3d.Axes3D, optional
        3-D axes to draw into; a new figure when omitted.
    segments : sequence of int, optional
        Segments to draw (default all).
    n_t, n_S : int
        Grid points across each segment and along the track.
    S : array_like, optional
        Explicit track positions (m), instead of ``n_S`` over ``surface.S_range``.
    view : str
        A name of :data:`SURFACE_VIEWS`.
    shade : {"segment", "height"}
        Colour by segment number, or by height z.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given).
    """
    import matplotlib.pyplot as plt

    if view not in SURFACE_VIEWS:
        raise ValueError(f"unknown view {view!r}; use one of {', '.join(map(repr, SURFACE_VIEWS))}")
    if ax is None:
        fig = plt.figure(figsize=(10, 5.5), layout="constrained")
        ax = fig.add_subplot(projection="3d")
    else:
        fig = ax.figure
    segs = list(range(surface.n_segments)) if segments is None else list(segments)
    grid = surface.grid(n_t=n_t, n_S=n_S, S=S, segments=segs)
    SS = np.broadcast_to(grid.S[:, None], grid.local.shape[1:3])
    zlo, zhi = 1000 * grid.local[..., 1].min(), 1000 * grid.local[..., 1].max()
    for i, j in enumerate(segs):
        y, z = 1000 * grid.local[i, ..., 0], 1000 * grid.local[i, ..., 1]
        if shade == "height":
            colours = plt.cm.viridis((z - zlo) / max(zhi - zlo, 1e-12))
            ax.plot_surface(SS, y, z, facecolors=colours, shade=False, rstride=1, cstride=1, linewidth=0)
        else:
            ax.plot_surface(SS, y, z, color=SEGMENT_COLOURS[j % len(SEGMENT_COLOURS)], alpha=0.95,
                            rstride=1, cstride=1, linewidth=0, antialiased=True, shade=True)
    for S_k, sec in zip(surface.S_sections, surface.data_sections):
        if grid.S[0] <= S_k <= grid.S[-1]:
            ends = [sec.segment_ends(j) for j in segs]
            lo, hi = min(min(e) for e in ends), max(max(e) for e in ends)
            yy = np.linspace(lo, hi, 200)
            ax.plot(np.full_like(yy, S_k), 1000 * yy, 1000 * sec(yy), color="k", lw=0.8)
    local_axes_3d(ax)
    ax.view_init(*SURFACE_VIEWS[view])
    names = ", ".join(segment_name(j) for j in segs)
    ax.set_title(f"switch surface, segment{'s' if len(segs) > 1 else ''} {names} "
                 f"({n_t} × {grid.S.size} points each; black: the sections)")
    return fig


def plot_creases(surface, ax=None, *, S=None):
    """Crease angle across each segment join along the track (mrad).

    The segment surfaces meet continuously, but their tangent planes may
    kink (thesis §3.4); :meth:`SwitchSurface.join_creases` measures the angle
    between the two normals. Section positions are marked.

    Parameters
    ----------
    surface : RunningSurface
        The surface (thesis or parts mode); one curve per join of
        neighbouring segments, none for a single segment.
    ax : matplotlib.axes.Axes, optional
        Axes to draw into; a new figure when omitted.
    S : array_like, shape (n,), optional
        Track positions (m) where the crease is measured; default as
        :meth:`~switchsurf.RunningSurface.join_creases` (401 points over the
        sections plus the section positions).

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given): crease angle in
        mrad against S in m, NaN (a gap) where a part is absent.
    """

    fig, ax = _axes(ax, figsize=(10, 3.4), layout="constrained")
    S, ang = surface.join_creases(S)
    for j in range(ang.shape[0]):
        ax.plot(S, 1000 * ang[j], color=SEGMENT_COLOURS[(j + 1) % len(SEGMENT_COLOURS)],
                label=f"join {segment_name(j)}|{segment_name(j + 1)}")
    for S_k in surface.S_sections:
        ax.axvline(S_k, color="0.8", lw=0.8, zorder=0)
    ax.set(xlabel="S (m)", ylabel="crease angle (mrad)",
           title="Angle between the normals of neighbouring segments at their join (grey: sections)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    return fig


def plot_blend(surface, y, ax=None, *, n_S=600, S=None):
    """Height z(S) at fixed lateral positions over the whole track curve.

    Between the first and last section the skinned surface; beyond them the
    blend zones (shaded) into the end profiles — the incoming and outgoing
    rail of a complete switch, else the end sections themselves — and their
    sweep (``ends="sweep"``).

    Parameters
    ----------
    surface : RunningSurface
        Thesis or parts mode.
    y : sequence of float
        Lateral positions (m); the height is NaN (a gap in the curve) where
        nothing covers y.
    ax : matplotlib.axes.Axes, optional
        Axes to draw into; a new figure when omitted.
    n_S : int
        Track positions over ``surface.S_range``.
    S : array_like, shape (n,), optional
        Explicit track positions (m) instead, within ``surface.S_range``:
        to look at the blend zones of a short set of slices.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given): z in mm against
        S in m, one curve per y.
    """

    fig, ax = _axes(ax, figsize=(10, 3.8), layout="constrained")
    S = np.linspace(*surface.S_range, n_S) if S is None else np.asarray(S, dtype=float)
    for k, yv in enumerate(y):
        ax.plot(S, 1000 * surface.height(S, np.full_like(S, yv)), label=f"y = {1000 * yv:g} mm")
    label = "blend zones"
    for a, b in surface.blend_zones:
        a, b = max(a, S[0]), min(b, S[-1])
        if a < b and (surface.ends == "sweep" or surface.S_ends[0] <= a <= surface.S_ends[1]):
            ax.axvspan(a, b, color="0.9", zorder=0, label=label)
            label = None
    _mark_sections(ax, surface, S, color="0.75", lw=0.8, zorder=0)
    ax.set(xlabel="S (m)", ylabel="z (mm)",
           title="Height along the rail at fixed y: sections (grey lines), blends, swept ends")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small", ncol=2)
    return fig


# ------------------------------------------------------------- parts mode
def _feature_points(slices, k):
    """(y, z) (m), shape (n_present, 2), of slice k's present features on its spline (y(s), z(s))."""
    from scipy.interpolate import CubicSpline

    f = slices.features[k]
    f = f[np.isfinite(f)]
    s = slices.arc_length(k)
    return CubicSpline(s, slices.profiles[k], bc_type="not-a-knot")(np.clip(f, s[0], s[-1]))


def _pattern_changes(slices):
    """Indices k >= 1 of the slices whose set of present parts differs from slice k − 1's."""
    present = slices.present
    return np.flatnonzero(np.any(present[1:] != present[:-1], axis=1)) + 1


def plot_slices(slices, ax=None, *, features=True, cmap="viridis"):
    """Every slice of a slice set, coloured by its position S, with its features marked.

    A slice k is a parametric curve (y(s), z(s)) in summed chord length s
    from its first point (:class:`~switchsurf.surfaces.parts.SliceSet`);
    features at arc lengths F_k,0 < F_k,1 < … split it into parts. Drawn in
    the track frame in millimetres, with y (which points to the left of the
    track) increasing to the right of the figure, as in notebooks 03–06.

    Parameters
    ----------
    slices : SliceSet
        n slices, points (y, z) in m, shape (m_k, 2) each.
    ax : matplotlib.axes.Axes, optional
        Axes to draw into; a new figure when omitted.
    features : bool
        Mark the present features (black dots, on the slice's spline) and
        each slice's first point, s = 0 (open circle).
    cmap : str
        Colour map of S.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given).
    """
    import matplotlib.pyplot as plt
    from matplotlib.colors import Normalize

    fig, ax = _axes(ax, figsize=(10, 4.2), layout="constrained")
    S = 1000 * np.asarray(slices.S)
    norm = Normalize(S[0], S[-1] if S[-1] > S[0] else S[0] + 1)
    colours = plt.get_cmap(cmap)
    for k in range(slices.n_slices):
        p = 1000 * slices.profiles[k]
        ax.plot(p[:, 0], p[:, 1], color=colours(norm(S[k])), lw=0.9)
        if features:
            f = 1000 * _feature_points(slices, k)
            ax.plot(f[:, 0], f[:, 1], "k.", ms=3.5, label="features" if k == 0 else None)
            ax.plot(p[0, 0], p[0, 1], "o", mfc="none", mec="k", ms=4, label="first point, s = 0" if k == 0 else None)
    fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=colours), ax=ax, label="S (mm)", shrink=0.85)
    ax.set(aspect="equal", xlabel="y (mm), to the left", ylabel="z (mm), up",
           title=f"{slices.n_slices} slices (colour: S), {slices.n_parts} parts between "
                 f"{slices.n_features} features")
    ax.grid(alpha=0.3)
    if features:
        ax.legend(fontsize="small", loc="lower left")
    return fig


def plot_parts_present(slices, ax=None):
    """Which part is present in which slice: the interruptions of a slice set.

    Part p is present in slice k when features p and p + 1 are both given
    there (``slices.present[k, p]``). A coefficient column of the surface is
    interpolated along S only over the runs of slices that have it.

    Parameters
    ----------
    slices : SliceSet
        The slices, with their ``present`` table (slice × part).
    ax : matplotlib.axes.Axes, optional
        Axes to draw into; a new figure when omitted.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given).
    """
    from matplotlib.colors import ListedColormap
    from matplotlib.ticker import MaxNLocator

    fig, ax = _axes(ax, figsize=(8, 3), layout="constrained")
    present = slices.present
    ax.imshow(present.T, aspect="auto", origin="lower", cmap=ListedColormap(["0.93", "0.15"]), vmin=0, vmax=1,
              extent=[-0.5, slices.n_slices - 0.5, -0.5, slices.n_parts - 0.5], interpolation="nearest")
    for k in _pattern_changes(slices):
        ax.axvline(k - 0.5, color="tab:red", lw=1.2)
        ax.annotate(f"S = {1000 * slices.S[k]:.2f} mm", (k - 0.5, slices.n_parts - 0.5), xytext=(3, -10),
                    textcoords="offset points", color="tab:red", fontsize="small")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set(xlabel="slice k", ylabel="part p (0: track-centre side)", yticks=range(slices.n_parts),
           title="parts present (dark) and absent (light); red: where the set of parts changes")
    return fig


def plot_slice_deviation(surface, ax=None):
    """Largest distance (µm) from each slice's raw points to the surface at its S, as bars.

    :meth:`PartsSurface.slice_deviation`: at S_k the surface curve
    v ↦ (y, z)(S_k, v) is the spline in v through the resampled points,
    not the slice's own spline in s, so it misses the raw points slightly,
    most where the slice bends sharply.

    Parameters
    ----------
    surface : PartsSurface
        A parts-mode surface, with the slices it was built from.
    ax : matplotlib.axes.Axes, optional
        Axes to draw into; a new figure when omitted.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given).
    """

    fig, ax = _axes(ax, figsize=(8, 2.8), layout="constrained")
    dev = 1e6 * np.array([surface.slice_deviation(k) for k in range(surface.slices.n_slices)])
    from matplotlib.ticker import MaxNLocator

    ax.bar(np.arange(dev.size), dev, color="tab:blue")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set(xlabel="slice k", ylabel="largest distance (µm)",
           title=f"surface at S_k against the raw slice k (largest {dev.max():.1f} µm)")
    ax.grid(alpha=0.3, axis="y")
    return fig


def plot_height_map(surface, S, y, ax=None, *, cmap="terrain"):
    """Plan view of the height z(S, y) of a parts-mode surface.

    ``surface.height(S, y)`` takes the first root of y(S, v) = y from the
    track-centre side (:mod:`~switchsurf.surfaces.parts.roots`); blank where
    no present part covers y. Thin grey ticks at the top mark the slices,
    dashed lines the slices where the set of present parts changes.

    Parameters
    ----------
    surface : PartsSurface
        A parts-mode surface.
    S : array_like, shape (n_S,)
        Track positions (m), within ``surface.S_range``.
    y : array_like, shape (n_y,)
        Lateral positions (m).
    ax : matplotlib.axes.Axes, optional
        Axes to draw into; a new figure when omitted.
    cmap : str
        Matplotlib colour map of the height (mm).

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given).
    """

    fig, ax = _axes(ax, figsize=(10, 3.8), layout="constrained")
    S, y = np.asarray(S, dtype=float), np.asarray(y, dtype=float)
    H = 1000 * surface.height(S[:, None], y[None, :])
    im = ax.pcolormesh(1000 * S, 1000 * y, H.T, shading="auto", cmap=cmap)
    fig.colorbar(im, ax=ax, label="z (mm)")
    S_k = 1000 * np.asarray(surface.S_sections)
    inside = (S_k >= 1000 * S.min()) & (S_k <= 1000 * S.max())
    ax.plot(S_k[inside], np.full(inside.sum(), 1000 * y.max()), "|", color="0.3", ms=8, clip_on=False)
    for S_change in surface.presence_changes:
        ax.axvline(1000 * S_change, color="k", lw=0.8, ls="--")
    ax.set(xlabel="S (mm)", ylabel="y (mm), to the left",
           title="height z(S, y) (ticks: slices; dashed: the set of parts changes)")
    return fig


def plot_cross_sections(surface, S, ax=None, *, samples=60, cmap="plasma"):
    """Cross-sections of a surface at several track positions, coloured by S.

    Parameters
    ----------
    surface : RunningSurface
        Parts or thesis mode; each segment (part) drawn for t in [0, 1].
    S : array_like, shape (n,)
        Track positions (m), within ``surface.S_range``.
    ax : matplotlib.axes.Axes, optional
        Axes to draw into; a new figure when omitted.
    samples : int
        Points per part.
    cmap : str
        Matplotlib colour map of the track position S.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given).
    """
    import matplotlib.pyplot as plt
    from matplotlib.colors import Normalize

    fig, ax = _axes(ax, figsize=(7, 3.4), layout="constrained")
    S = np.atleast_1d(np.asarray(S, dtype=float))
    norm = Normalize(1000 * S.min(), 1000 * S.max() if S.max() > S.min() else 1000 * S.min() + 1)
    colours = plt.get_cmap(cmap)
    t = np.linspace(0.0, 1.0, samples)
    for Sv in S:
        for part in range(surface.n_segments):
            p = 1000 * surface.local_point(part, t, Sv)
            ax.plot(p[:, 0], p[:, 1], color=colours(norm(1000 * Sv)), lw=1)
    fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=colours), ax=ax, label="S (mm)", shrink=0.85)
    ax.set(aspect="equal", xlabel="y (mm), to the left", ylabel="z (mm)",
           title=f"sections at {S.size} positions")
    ax.grid(alpha=0.3)
    return fig


def plot_longitudinal(surfaces, v, S, ax=None, *, labels=None, coordinate=1):
    """One coordinate of the surface point of fixed lateral parameter v, against S.

    The curve S ↦ z(S, v) (or y) of each parts-mode surface, and the
    resampled slice points at v (black dots) of the first: where the slice
    spacing is very uneven, a not-a-knot spline in S swings far outside them.

    Parameters
    ----------
    surfaces : sequence of PartsSurface
        Built from the same slices.
    v : float
        Lateral parameter (resampled-point index), 0 … N − 1.
    S : array_like, shape (n,)
        Track positions (m), within every surface's ``S_range``.
    ax : matplotlib.axes.Axes, optional
        Axes to draw into; a new figure when omitted.
    labels : sequence of str, optional
        One per surface; default the longitudinal scheme.
    coordinate : {0, 1}
        0 for y, 1 for z.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given).
    """

    fig, ax = _axes(ax, figsize=(9, 3.2), layout="constrained")
    surfaces = list(surfaces)
    labels = [s.longitudinal for s in surfaces] if labels is None else list(labels)
    S = np.asarray(S, dtype=float)
    for surf, label in zip(surfaces, labels):
        ax.plot(S, 1000 * surf.local_point_v(np.full_like(S, v), S)[:, coordinate], label=label)
    first = surfaces[0]
    S_k = np.asarray(first.S_sections)
    inside = (S_k >= S.min()) & (S_k <= S.max())
    if float(v).is_integer():
        ax.plot(S_k[inside], 1000 * first.resampled[inside, int(v), coordinate], "ko", ms=4, label="slices")
    name = "yz"[coordinate]
    ax.set(xlabel="S (m)", ylabel=f"{name} (mm)", title=f"{name}(S, v) at v = {v:g} along the track")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    return fig


def plot_toe_region(surface, *, S=None, y=None, sections_at=None):
    """The complete switch where the blade begins: heights from above, and cross-sections.

    Left: z(S, y) over the toe region (blank where there is no material:
    beyond the rail, and beside the stock rail before the toe). Right: the
    cross-sections at a few S before, at and after the blade's toe.

    Parameters
    ----------
    surface : RunningSurface
        A complete switch (thesis mode with ``incoming=``, or parts mode with
        an incoming slice).
    S : array_like, optional
        Track positions of the plan view (m); default from the incoming
        profile (or the first section less 1 m) to 3 m past the first section.
    y : array_like, optional
        Lateral positions (m); default the rail's width there.
    sections_at : sequence of float, optional
        Where to draw cross-sections (m); default half-way to the incoming
        rail, just before, at and just after the first section, and 1 m on.

    Returns
    -------
    matplotlib.figure.Figure
        The new figure.
    """
    import matplotlib.pyplot as plt

    S0 = float(surface.S_sections[0])
    # the incoming profile where the surface has one before its first section
    start = surface.S_ends[0] if surface.S_ends[0] < S0 else S0 - 1.0
    if S is None:
        S = np.linspace(max(start - 0.5, surface.S_range[0]), S0 + 3.0, 320)
    if sections_at is None:
        sections_at = (0.5 * (start + S0), S0 - 1e-3, S0, S0 + 0.2, S0 + 1.0)
    if y is None:
        b = surface.segment_boundaries(np.asarray(S))
        y = np.linspace(np.nanmin(b) - 1e-3, np.nanmax(b) + 1e-3, 300)
    S, y = np.asarray(S, dtype=float), np.asarray(y, dtype=float)
    fig, (plan, cut) = plt.subplots(1, 2, figsize=(13, 4.2), layout="constrained",
                                    gridspec_kw={"width_ratios": [1.3, 1]})
    H = 1000 * surface.height(S[:, None], y[None, :])
    im = plan.pcolormesh(S, 1000 * y, H.T, shading="auto", cmap="terrain")
    fig.colorbar(im, ax=plan, label="z (mm)")
    _mark_sections(plan, surface, S, color="k", lw=0.6, ls="--")
    plan.set(xlabel="S (m)", ylabel="y (mm), to the left",
             title="from above (dashed: sections and end profiles; blank: no material)")
    colours = plt.get_cmap("viridis")(np.linspace(0, 0.9, len(sections_at)))
    # the gauge side, where the blade begins: from a little inside the first section's blade crown
    b0 = surface.segment_boundaries(S0)
    edge = np.nanmax(b0) if np.nanmax(b0) > 0 else np.nanmin(b0)
    lo_y, hi_y = sorted((edge - np.sign(edge) * 15e-3, edge + np.sign(edge) * 1e-3))
    yy = np.linspace(lo_y, hi_y, 1200)
    for Sv, colour in zip(sections_at, colours):
        cut.plot(1000 * yy, 1000 * surface.height(Sv, yy), color=colour, lw=1.4, label=f"S = {Sv:.3f} m")
    cut.set(aspect="equal", xlabel="y (mm), to the left", ylabel="z (mm)",
            title="cross-sections on the gauge side, where the blade begins")
    cut.grid(alpha=0.3)
    cut.legend(fontsize="small")
    return fig


# ------------------------------------------------------------ wheel on the rail
#: Colours of the first contact and of the further ones.
CONTACT_COLOURS = ("tab:red", "tab:orange", "tab:purple", "tab:brown")


def _rail_section(ax, surface, S, *, samples=120, **style):
    """Draw the surface's cross-section at S, segment by segment (mm); NaN (absent parts) left out."""
    t = np.linspace(0.0, 1.0, samples)
    for j in range(surface.n_segments):
        p = 1000 * surface.local_point(j, t, S)
        ax.plot(p[:, 0], p[:, 1], **style)
        style.pop("label", None)


def plot_wheel_on_rail(surface, wheel, touch, ax=None, *, margin=0.012, samples=120):
    """The wheel at first touch over the rail's cross-section, with its contacts.

    In the track frame's yz-plane (mm): the rail section at the wheel's S
    (black) and, where a contact lies ahead of or behind it, the section at
    the contact's x (dashed, in the contact's colour); the wheel's profile
    at the bottom of its circles, lifted by dz, (y + y_w, dz + z_w) (blue);
    each contact's rail point (dot) with its normal (6 mm arrow).

    Parameters
    ----------
    surface : RunningSurface
        The running surface under the wheel.
    wheel : WheelProfile
        The wheel that touched (:func:`switchsurf.read_wheel`).
    touch : FirstTouch
        Of an unrotated wheel (:func:`switchsurf.first_touch`).
    ax : matplotlib.axes.Axes, optional
        Axes to draw into; a new figure when omitted.
    margin : float
        Space (m) shown beyond the wheel's lateral extent.
    samples : int
        Points per segment of each section.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given).
    """
    fig, ax = _axes(ax, figsize=(9, 3.8), layout="constrained")
    S, y, dz = touch.S, touch.shift, touch.dz
    _rail_section(ax, surface, S, samples=samples, color="k", lw=1.3, label=f"rail at S = {S:.4f} m")
    s = np.linspace(0.0, wheel.length, 600)
    yw, zw = wheel.point(s)
    ax.plot(1000 * (y + yw), 1000 * (dz + zw), color="tab:blue", lw=1.6,
            label=f"wheel, lifted by dz = {1000 * dz:.4f} mm")
    for k, c in enumerate(touch.contacts):
        col = CONTACT_COLOURS[k % len(CONTACT_COLOURS)]
        if abs(c.x_wheel) > 0.5e-3:
            _rail_section(ax, surface, c.x, samples=samples, color=col, lw=0.8, ls="--",
                          label=f"rail at the contact {k + 1}, {1000 * c.x_wheel:+.1f} mm ahead")
        ax.plot(1000 * c.y, 1000 * c.z, "o", color=col, ms=6,
                label=f"contact {k + 1}: y = {1000 * c.y:.2f} mm, gap {1e6 * c.gap:.2f} µm")
        ax.annotate("", (1000 * c.y + 6 * c.normal[1], 1000 * c.z + 6 * c.normal[2]), (1000 * c.y, 1000 * c.z),
                    arrowprops=dict(arrowstyle="->", color=col, lw=1.2))
    lo, hi = y + wheel.y_range[0] - margin, y + wheel.y_range[1] + margin
    rail_top = max(1000 * float(np.nanmax(surface.height(S, np.linspace(lo, hi, 400)))), 1000 * (dz + zw.max()))
    ax.set(xlim=(1000 * lo, 1000 * hi), ylim=(1000 * (dz + zw.min()) - 4, rail_top + 8), aspect="equal",
           xlabel="y (mm), to the left",
           ylabel="z (mm)", title=f"wheel at first touch, S = {S:.4f} m, y = {1000 * y:+.3f} mm")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="x-small", loc="lower left")
    return fig


def plot_gap_function(gap, touch=None, ax=None, *, near=None):
    """The gap function g(s) against the lateral place of each wheel profile point, with its minima.

    g(s) = min over φ of G(s, φ) (:func:`switchsurf.course.analysis.gap_function`),
    drawn as g − min g (mm) against y + y_w(s); its local minima (open
    circles) and, when ``touch`` is given, the contacts of the first-touch
    search (crosses). The band below ``near`` is shaded: minima in it count
    as contacts.

    Parameters
    ----------
    gap : GapFunction
        The sampled gap function and its minima (:func:`switchsurf.course.analysis.gap_function`).
    touch : FirstTouch, optional
        The first-touch search at the same position, whose contacts are
        marked.
    ax : matplotlib.axes.Axes, optional
        Axes to draw into; a new figure when omitted.
    near : float, optional
        Default ``touch.near``, else 0.5 mm.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given).
    """
    fig, ax = _axes(ax, figsize=(9, 3.2), layout="constrained")
    near = (touch.near if touch is not None else 5e-4) if near is None else near
    low = -gap.dz
    ax.axhspan(0, 1000 * near, color="0.92", zorder=0, label=f"within near = {1000 * near:g} mm")
    ax.plot(1000 * gap.y, 1000 * (gap.gap - low), color="tab:blue", lw=1.3, label="g(s) − min g")
    for k, c in enumerate(gap.minima):
        ax.plot(1000 * c["y"], 1000 * c["gap"], "o", mfc="none", mec="k", ms=9, mew=1.2,
                label="local minima of g" if k == 0 else None)
    if touch is not None:
        for k, c in enumerate(touch.contacts):
            ax.plot(1000 * c.y, 1000 * c.gap, "x", color=CONTACT_COLOURS[k % len(CONTACT_COLOURS)], ms=8, mew=2,
                    label="first_touch's contacts" if k == 0 else None)
    ax.set(ylim=(-0.3 * 1000 * near, 6 * 1000 * near), xlabel="y + y_w(s) (mm), to the left",
           ylabel="gap (mm)", title=f"gap function: dz = −min g = {1000 * gap.dz:.4f} mm")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="x-small", loc="upper left")
    return fig


def plot_contact_scan(scan, ax=None, *, along="S", split=0.0, transfers=()):
    """Where the wheel touches along a scan: the contacts' lateral place and the lift dz.

    Top: the first contact's y (filled, coloured by the side of ``split`` it
    lies on) and the second contact's (open) against the scanned variable;
    bottom: dz. Transfers (positions, m) are drawn as vertical lines.

    Parameters
    ----------
    scan : ContactScan
        First touches at a sequence of positions (:func:`switchsurf.contact_scan`).
    ax : sequence of two matplotlib.axes.Axes, optional
        Top and bottom axes to draw into; a new figure when omitted.
    along : {"S", "shift"}
        The scanned variable (m): the track position or the lateral shift.
    split : float
        Lateral place (m) between the two rails.
    transfers : sequence of float
        Positions (m) of the transfers to mark.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given).
    """
    import matplotlib.pyplot as plt

    if ax is None:
        fig, ax = plt.subplots(2, 1, figsize=(10, 4.8), sharex=True, height_ratios=[1.4, 1], layout="constrained")
    else:
        fig = ax[0].figure
    top, bottom = ax
    v = np.asarray(scan.S if along == "S" else scan.shift)
    scale, unit = (1.0, "m") if along == "S" and np.ptp(v) > 1.0 else (1000.0, "mm")
    vv = scale * v
    second = np.array([t.contacts[1].y if t.n_contacts > 1 else np.nan for t in scan.touches])
    left = scan.y > split
    top.plot(vv[left], 1000 * scan.y[left], ".", color="tab:red", ms=5, label=f"first contact, y > {1000 * split:g} mm")
    top.plot(vv[~left], 1000 * scan.y[~left], ".", color="tab:blue", ms=5,
             label=f"first contact, y < {1000 * split:g} mm")
    top.plot(vv, 1000 * second, "o", mfc="none", mec="0.5", ms=4, label="second contact (within near)")
    bottom.plot(vv, 1000 * scan.dz, color="k", lw=1.2)
    for k, p in enumerate(transfers):
        for a in ax:
            a.axvline(scale * p, color="tab:green", lw=1, ls="--", label=("transfer" if k == 0 and a is top else None))
    name = "S" if along == "S" else "lateral shift y"
    top.set(ylabel="contact y (mm)", title=f"contacts along the scan ({scan.S.size} positions)")
    bottom.set(xlabel=f"{name} ({unit})", ylabel="dz (mm)")
    for a in ax:
        a.grid(alpha=0.3)
    top.legend(fontsize="x-small", loc="best")
    return fig


def plot_contact_points(surface, scan, ax=None, *, margin=0.01, n=200, cmap="terrain"):
    """The contact points of a scan on the surface, seen from above.

    The height z(S, y) of the surface around the points (blank where there
    is no material) and each position's contacts at (x, y): the first
    filled, the others open.

    Parameters
    ----------
    surface : RunningSurface
        The surface scanned; its height is drawn.
    scan : ContactScan
        First touches at a sequence of positions (:func:`switchsurf.contact_scan`).
    ax : matplotlib.axes.Axes, optional
        Axes to draw into; a new figure when omitted.
    margin : float
        Space (m) around the points, along and across.
    n : int
        Samples each way of the height map.
    cmap : str
        Matplotlib colour map of the height map (z in mm).

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given): x along the track
        in m (mm when the points span less than 1 m) against y in mm.
    """
    fig, ax = _axes(ax, figsize=(10, 3.8), layout="constrained")
    xs = np.array([c.x for t in scan.touches for c in t.contacts])
    ys = np.array([c.y for t in scan.touches for c in t.contacts])
    lo_S, hi_S = max(xs.min() - margin, surface.S_range[0]), min(xs.max() + margin, surface.S_range[1])
    S = np.linspace(lo_S, hi_S, n)
    yy = np.linspace(ys.min() - 2 * margin, ys.max() + 2 * margin, n)
    H = 1000 * surface.height(S[:, None], yy[None, :])
    scale = 1.0 if hi_S - lo_S > 1.0 else 1000.0
    unit = "m" if scale == 1.0 else "mm"
    im = ax.pcolormesh(scale * S, 1000 * yy, H.T, shading="auto", cmap=cmap)
    fig.colorbar(im, ax=ax, label="z (mm)")
    ax.plot(scale * scan.x, 1000 * scan.y, "o", color="tab:red", ms=3.5, label="first contact")
    rest = [(c.x, c.y) for t in scan.touches for c in t.contacts[1:]]
    if rest:
        rx, ry = np.array(rest).T
        ax.plot(scale * rx, 1000 * ry, "o", mfc="none", mec="k", ms=4, label="further contacts (within near)")
    ax.set(xlabel=f"x along the track ({unit})", ylabel="y (mm), to the left",
           title="contact points on the surface, seen from above")
    ax.legend(fontsize="x-small", loc="best")
    return fig


# ------------------------------------------------------------- a wheelset on the turnout (notebook 10)
def wheel_outline(wheel, touch, s=None):
    """The wheel's profile at the bottom of its circles, placed as at a first touch, in the rail's frame.

    The wheel centre is C = (shift + pivot_y, R0 + dz); a profile point
    (y_w, z_w) lies at C + Rx(roll)·(y_w − pivot_y, z_w − R0) in the
    yz-plane (yaw, which moves the bottom points along the track, is left
    out: exact for yaw = 0).

    Parameters
    ----------
    wheel : WheelProfile
        The wheel that touched.
    touch : FirstTouch
        Its first touch (``shift``, ``roll``, ``pivot_y``, ``dz``).
    s : array_like, optional
        Profile arc lengths (m); default 600 points over the whole profile.

    Returns
    -------
    y, z : ndarray
        In the rail's frame (m), the shape of ``s``.
    """
    s = np.linspace(0.0, wheel.length, 600) if s is None else np.asarray(s, dtype=float)
    yw, zw = wheel.point(s)
    p = 0.0 if touch.pivot_y is None else touch.pivot_y
    R0 = wheel.nominal_radius
    c, sn = np.cos(touch.roll), np.sin(touch.roll)
    u, v = yw - p, zw - R0
    return touch.shift + p + c * u - sn * v, R0 + touch.dz + sn * u + c * v


def plot_wheelset(rails, wheelset, contact, axes=None, *, margin=0.01):
    """Both wheels on both rails at a solved pose, and the contacts on the wheel profiles.

    Top: each rail's cross-section at its S (black) with its wheel at the
    solved lift and roll (blue) and the contacts (dots, first filled), in
    that rail's frame (mm), left rail left. Bottom: each wheel's own profile
    (y_w, z_w) with the same contacts at their places on the wheel, labelled
    with their rolling radii.

    Parameters
    ----------
    rails : RailPair
        The rails (:func:`switchsurf.demo.rails`).
    wheelset : Wheelset
        The wheels.
    contact : WheelsetContact
        :func:`switchsurf.wheelset_contact`'s result for them.
    axes : array of matplotlib.axes.Axes, shape (2, 2), optional
        Axes to draw into; a new figure when omitted.
    margin : float
        Space (m) shown beyond each wheel's lateral extent.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into.
    """
    import matplotlib.pyplot as plt

    if axes is None:
        fig, axes = plt.subplots(2, 2, figsize=(12, 6.4), height_ratios=[1.3, 1], layout="constrained")
    else:
        fig = axes[0, 0].figure
    for col, side in enumerate(("left", "right")):
        rail, wheel, touch = getattr(rails, side), getattr(wheelset, side), getattr(contact, side)
        top, bottom = axes[0, col], axes[1, col]
        _rail_section(top, rail, touch.S, color="k", lw=1.3, label=f"{side} rail at S = {touch.S:.3f} m")
        y, z = wheel_outline(wheel, touch)
        top.plot(1000 * y, 1000 * z, color="tab:blue", lw=1.5, label=f"{side} wheel")
        s = np.linspace(0.0, wheel.length, 600)
        yw, zw = wheel.point(s)
        bottom.plot(1000 * yw, 1000 * zw, color="tab:blue", lw=1.5)
        for k, c in enumerate(touch.contacts):
            col_k = CONTACT_COLOURS[k % len(CONTACT_COLOURS)]
            fill = col_k if k == 0 else "none"
            top.plot(1000 * c.y, 1000 * c.z, "o", mfc=fill, mec=col_k, ms=7,
                     label=f"contact {k + 1}: rail y = {1000 * c.y:.2f} mm, {c.angle:+.3f} rad")
            py, pz = wheel.point(c.s_wheel)
            bottom.plot(1000 * py, 1000 * pz, "o", mfc=fill, mec=col_k, ms=7,
                        label=f"contact {k + 1}: y_w = {1000 * c.y_wheel:.2f} mm, r = {1000 * c.radius:.3f} mm")
        lo, hi = touch.shift + wheel.y_range[0] - margin, touch.shift + wheel.y_range[1] + margin
        z_rail = rail.height(touch.S, np.linspace(lo, hi, 300))
        top.set(xlim=(1000 * lo, 1000 * hi), ylim=(1000 * (np.nanmin(z) - 0.004), 1000 * (np.nanmax(z_rail) + 0.012)),
                aspect="equal", xlabel=f"y (mm) in the {side} rail's frame", ylabel="z (mm)",
                title=f"{side}: wheel on rail")
        bottom.set(xlabel="y_w (mm) on the wheel", ylabel="z_w (mm)", title=f"{side} wheel's profile")
        for a in (top, bottom):
            a.grid(alpha=0.3)
            a.legend(fontsize="x-small", loc="lower left")
    fig.suptitle(f"wheelset at S = {contact.S:.3f} m, y = {1000 * contact.y:+.2f} mm: dz = {1000 * contact.dz:.4f} mm, "
                 f"roll = {1000 * contact.roll:+.4f} mrad, Δr = {1000 * contact.delta_r:+.4f} mm")
    return fig


def plot_delta_r_along(table, ax=None, *, transfers=None):
    """Δr = r_left − r_right along the track, one line per lateral place of a contact geometry table.

    Parameters
    ----------
    table : ContactGeometry
        :func:`switchsurf.contact_geometry`'s table.
    ax : matplotlib.axes.Axes, optional
        Axes to draw into; a new figure when omitted.
    transfers : array_like, shape (n_y,), optional
        The S (m) where the right wheel takes the blade, per lateral place
        (:func:`~switchsurf.course.analysis.blade_transfers`), marked on each
        line; NaN for none.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given).
    """
    import matplotlib.pyplot as plt

    fig, ax = _axes(ax, figsize=(10, 4), layout="constrained")
    colours = plt.get_cmap("coolwarm")(np.linspace(0.0, 1.0, table.y.size))
    for j, y in enumerate(table.y):
        ax.plot(table.S, 1000 * table.delta_r[:, j], ".-", color=colours[j], lw=1, ms=3,
                label=f"y = {1000 * y:+.1f} mm")
        if transfers is not None and np.isfinite(transfers[j]):
            ax.axvline(transfers[j], color=colours[j], lw=0.8, ls=":")
    ax.set(xlabel="S (m), centre line", ylabel="Δr = r_left − r_right (mm)",
           title="rolling radius difference along the turnout" + ("; dotted: the right wheel takes the blade"
                                                                 if transfers is not None else ""))
    ax.grid(alpha=0.3)
    ax.legend(fontsize="x-small", ncol=2)
    return fig


def plot_blade_map(table, on_blade, transfers, ax=None):
    """Which rail carries the right wheel over (S, y), and the line where the blade takes it.

    Parameters
    ----------
    table : ContactGeometry
        :func:`switchsurf.contact_geometry`'s table.
    on_blade : ndarray of bool, shape (n_S, n_y)
        Whether the right wheel's first contact is on the blade
        (:func:`~switchsurf.course.analysis.blade_transfers`).
    transfers : ndarray, shape (n_y,)
        The S (m) of the transfer per lateral place (NaN for none).
    ax : matplotlib.axes.Axes, optional
        Axes to draw into; a new figure when omitted.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (that of ``ax`` when given).
    """
    from matplotlib.colors import ListedColormap

    fig, ax = _axes(ax, figsize=(10, 3.6), layout="constrained")
    ax.pcolormesh(table.S, 1000 * table.y, on_blade.T.astype(float), shading="nearest",
                  cmap=ListedColormap(["#c6dbef", "#fcbba1"]), vmin=0, vmax=1)
    ok = np.isfinite(transfers)
    ax.plot(np.asarray(transfers)[ok], 1000 * table.y[ok], "o-", color="k", lw=1.5, ms=4,
            label="the right wheel takes the blade")
    ax.plot([], [], "s", color="#c6dbef", ms=9, label="on the stock rail")
    ax.plot([], [], "s", color="#fcbba1", ms=9, label="on the blade")
    ax.set(xlabel="S (m), centre line", ylabel="wheelset y (mm), to the left",
           title="the right wheel's first contact over the turnout")
    ax.legend(fontsize="x-small", loc="upper left")
    return fig
