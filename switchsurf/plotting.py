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
