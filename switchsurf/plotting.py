"""Figures of tracks, sections and surfaces (matplotlib; never imported by the core).

Every function draws into a new figure (or the axes given), returns the
figure, and leaves saving and showing to the caller.
"""

from __future__ import annotations

import numpy as np

#: One colour per curve, used wherever curves are drawn.
CURVE_COLOURS = {"center": "0.35", "left": "tab:blue", "right": "tab:red"}


def plot_track(track, *, frames_every=3.0, axis_length=0.6):
    """Plan and elevation of a track's three curves with frames drawn along them.

    The counterpart of thesis Figs 1 and 6: each curve with its track frame's
    x (tangent) and y (lateral) axes at stations ``frames_every`` metres apart,
    then the elevation Z(S) of each curve, where cant separates the rails.

    Parameters
    ----------
    track : Track
    frames_every : float
        Spacing of the drawn frames along each curve (m).
    axis_length : float
        Drawn length of each frame axis (m).

    Returns
    -------
    matplotlib.figure.Figure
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

    Notes
    -----
    A section whose segmentation fails is drawn in grey, with the error's
    words in the legend.
    """
    import matplotlib.pyplot as plt

    from .errors import SegmentationError
    from .segments import ROMAN

    if hasattr(sections, "breakpoints"):
        sections = [sections]
    sections = list(sections)
    if ax is None:
        fig, ax = plt.subplots(figsize=(10, 5), layout="constrained")
    else:
        fig = ax.figure
    named = set()
    for k, sec in enumerate(sections):
        shift = k * offset
        name = f"S = {sec.S:.4g} m"
        try:
            m = sec.n_segments
        except SegmentationError as exc:
            yy = np.linspace(sec.y[0], sec.y[-1], samples)
            ax.plot(1000 * yy, 1000 * (sec.z(yy) + shift), color="0.6",
                    label=f"{name}: {exc.what[:40]}")
            continue
        for j in range(m):
            a, b = sec.segment_ends(j)
            yy = np.linspace(a, b, samples)
            col = SEGMENT_COLOURS[j % len(SEGMENT_COLOURS)]
            label = None
            if j not in named:
                label = f"segment {ROMAN[j] if j < len(ROMAN) else j + 1}"
                named.add(j)
            ax.plot(1000 * yy, 1000 * (sec.z(yy) + shift), color=col, lw=1.4, label=label)
        bp = sec.breakpoints
        ax.plot(1000 * bp, 1000 * (sec.z(bp) + shift), "o", color="k", ms=3.5,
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
