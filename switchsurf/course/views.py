"""The course's interactive views: one plain function per chapter.

Each ``show_*`` function prints a few rounded numbers, draws a matplotlib
figure and returns a dict of the numbers, so pytest can call it directly and
:mod:`switchsurf.course.widgets` can wrap it in controls. Under the inline
backend a figure is shown as it is drawn; under any other it is closed
(the returned dict keeps it).
"""

from __future__ import annotations

import numpy as np

from ..segments import segment_name
from .analysis import (CHOICE_HEADER, format_choice_row, noisy_section, profile_overshoot,
                       spline_choice_numbers, with_kind)

__all__ = ["show_rotation", "show_track_frame", "show_profile", "show_segments", "show_segmentation_rules",
           "show_node_interpolation",
           "show_surface", "show_spline_choice", "show_crossing_section", "show_contact", "show_wheelset"]


def _render(fig):
    """Show ``fig`` now (inside the widget's output area); close it where nothing shows it."""
    import matplotlib
    import matplotlib.pyplot as plt

    if "inline" in matplotlib.get_backend() or "ipympl" in matplotlib.get_backend():
        plt.show()
    else:
        plt.close(fig)
    return fig


def show_rotation(phi=0.3, theta=0.1, psi=0.6, point=(0.6, 0.4, 0.3), origin=(0.5, 0.2, 0.1)):
    """Print A = Rz(ψ)Ry(θ)Rx(φ) and draw frame 2 in frame 1 with r1 = R + A·r2 (thesis Fig. 7).

    Parameters
    ----------
    phi, theta, psi : float
        Euler angles (rad).
    point : (3,) float
        r2, a point in frame 2.
    origin : (3,) float
        R, the origin of frame 2 in frame 1.

    Returns
    -------
    dict
        ``A`` (3, 3) and ``r1`` (3,).
    """
    import matplotlib.pyplot as plt

    from ..rotation import rotation_matrix

    A = rotation_matrix(phi, theta, psi)
    R, r2 = np.asarray(origin, float), np.asarray(point, float)
    r1 = R + A @ r2
    print("A = Rz(ψ)·Ry(θ)·Rx(φ) =")
    print(np.array2string(np.round(A, 4) + 0.0, precision=4, floatmode="fixed", suppress_small=True))
    print("r1 = R + A·r2 =", np.array2string(np.round(r1, 4) + 0.0, precision=4, floatmode="fixed"))
    fig = plt.figure(figsize=(5.5, 5))
    ax = fig.add_subplot(projection="3d")
    for k, (c, lab) in enumerate(zip(("tab:red", "tab:green", "tab:blue"), "XYZ")):
        e = np.eye(3)[k]
        ax.quiver(0, 0, 0, *e, color="0.6", arrow_length_ratio=0.08)
        ax.text(*(1.08 * e), f"{lab}₁", color="0.4")
        ax.quiver(*R, *A[:, k], color=c, arrow_length_ratio=0.08, linewidth=2)
        ax.text(*(R + 1.1 * A[:, k]), f"{lab.lower()}₂", color=c)
    ax.plot(*np.c_[np.zeros(3), R], "k:", lw=1)
    ax.plot(*np.c_[R, r1], "k--", lw=1)
    ax.plot(*np.c_[np.zeros(3), r1], color="tab:purple", lw=1.5)
    ax.scatter(*r1, color="tab:purple", s=30)
    ax.text(*r1, "  P", color="tab:purple")
    ax.set(xlim=(-1, 1.5), ylim=(-1, 1.5), zlim=(-1, 1.5), xlabel="X₁", ylabel="Y₁", zlabel="Z₁",
           title="frame 2 (colour) in frame 1 (grey): r₁ = R + A·r₂")
    _render(fig)
    return {"A": A, "r1": r1, "figure": fig}


def show_track_frame(track, S=10.0, curve="center"):
    """Print the frame of ``track[curve]`` at S and draw the plan with that frame.

    Left: the plan (X, Y in m) of the track's three curves with the frame's
    x and y axes at S; right: the frame's y and z axes seen along x, where
    the bank φ shows.

    Parameters
    ----------
    track : Track
        The track (:func:`~switchsurf.course.demo.load_track`).
    S : float
        Position along the curve (m); clipped to the curve's ``S_range``.
    curve : {"center", "left", "right"}
        The curve whose frame is shown.

    Returns
    -------
    dict
        ``R`` (3,) position (m), ``A`` (3, 3) frame, ``angles`` (3,) φ, θ, ψ (rad),
        all at the clipped S; ``figure``, the matplotlib Figure drawn.

    Raises
    ------
    TrackError
        ``curve`` names no curve of the track.
    """
    import matplotlib.pyplot as plt

    from .plotting import CURVE_COLOURS

    cv = track[curve]
    S = float(np.clip(S, *cv.S_range))
    R, A, ang = cv.position(S), cv.frame(S), cv.angles(S)
    print(f"{curve} curve at S = {S:.3f} m")
    print("R =", np.array2string(np.round(R, 4) + 0.0, precision=4, floatmode="fixed"), "m")
    print("φ, θ, ψ =", np.array2string(np.round(ang, 6) + 0.0, precision=6, floatmode="fixed"), "rad")
    fig, (plan, side) = plt.subplots(1, 2, figsize=(11, 3.8), layout="constrained")
    for name, c in track.curves().items():
        s = np.linspace(*c.S_range, 300)
        P = c.position(s)
        plan.plot(P[:, 0], P[:, 1], color=CURVE_COLOURS[name], lw=1)
    for k, col in enumerate(("k", CURVE_COLOURS[curve], "tab:green")):
        plan.annotate("", R[:2] + A[:2, k], R[:2], arrowprops=dict(arrowstyle="->", color=col))
    plan.plot(*R[:2], "o", color=CURVE_COLOURS[curve])
    plan.set(aspect="equal", xlabel="X (m)", ylabel="Y (m)", title="plan, frame at S (x black, y coloured)")
    # cross-section view looking along x: the frame's y and z axes show the cant
    ey, ez = A[:, 1], A[:, 2]
    horiz = np.cross([0, 0, 1.0], A[:, 0])
    horiz /= np.linalg.norm(horiz)
    for vec, col, lab in ((ey, CURVE_COLOURS[curve], "y"), (ez, "tab:green", "z")):
        u = np.array([vec @ horiz, vec[2]])
        side.annotate("", u, (0, 0), arrowprops=dict(arrowstyle="->", color=col, lw=2))
        side.text(*(1.08 * u), lab, color=col)
    side.axhline(0, color="0.7", lw=0.8)
    side.set(xlim=(-1.3, 1.3), ylim=(-0.3, 1.3), aspect="equal",
             title=f"looking forward: bank φ = {ang[0]:.4f} rad", xlabel="horizontal (left +)", ylabel="up")
    _render(fig)
    return {"R": R, "A": A, "angles": ang, "figure": fig}


def _mm(v, digits=4):
    return np.round(1000 * np.asarray(v, float), digits) + 0.0


def show_profile(sections, section=0, kind="cubic", samples=1500):
    """One section's nodes and its spline z(y) of the chosen kind, and every kind side by side.

    Left: the whole section, nodes and spline (thesis Figs 2, 4, 5, 8).
    Right: every other kind minus the cubic spline (µm, clipped at ±60 µm),
    the chosen one thick: the kinds part company where the outline bends
    sharply, in the gap between blade and stock rail and at the corners.

    Parameters
    ----------
    sections : sequence of ProfileSection
    section : int
        Index into ``sections``.
    kind : str
        A name of :data:`switchsurf.SPLINE_KINDS` (``smoothing`` with the
        fixed λ = :data:`~switchsurf.course.analysis.SMOOTHING_LAM`).
    samples : int
        Points y, evenly spaced over the section's nodes, where the splines
        are evaluated, drawn and compared.

    Returns
    -------
    dict
        ``S`` (m), ``n_nodes``, ``kind``, ``overshoot`` (m) and ``overshoot_y``
        (m) of this kind, ``max_from_cubic`` (m, largest |z − z_cubic| over the
        section), ``node_residual`` (m, largest |z(y_i) − z_i|, zero for the
        interpolating kinds), ``y`` and ``z`` (samples, shape (samples,), m),
        ``figure`` (the matplotlib Figure drawn).

    Raises
    ------
    ProfileError
        An unknown ``kind``.
    """
    import matplotlib.pyplot as plt

    from ..splines import SPLINE_KINDS

    base = sections[int(section)]
    sec = with_kind([base], kind)[0]
    cubic = with_kind([base], "cubic")[0]
    yy = np.linspace(sec.y[0], sec.y[-1], samples)
    zz = sec(yy)
    over, over_y = profile_overshoot(sec)
    dev = float(np.max(np.abs(zz - cubic(yy))))
    resid = float(np.max(np.abs(sec(sec.y) - np.asarray(sec.z))))
    print(f"section {base.label if base.label is not None else section} at S = {sec.S:.3f} m: "
          f"{sec.y.size} nodes, y from {1000 * sec.y[0]:.3f} to {1000 * sec.y[-1]:.3f} mm")
    print(f"{kind}: overshoot {1e6 * over:.3f} µm (at y = {1000 * over_y:.3f} mm), "
          f"largest difference from cubic {1e6 * dev:.3f} µm, largest miss of a node {1e6 * resid:.3f} µm")

    fig, (whole, diff) = plt.subplots(1, 2, figsize=(12, 4.2), width_ratios=[1.3, 1], layout="constrained")
    whole.plot(1000 * sec.y, 1000 * np.asarray(sec.z), ".", color="0.3", ms=2.5, label="nodes")
    whole.plot(1000 * yy, 1000 * zz, color="tab:red", lw=1.2, label=f"z(y), {kind}")
    whole.set(xlabel="y (mm), to the left", ylabel="z (mm)",
              title=f"section at S = {sec.S:.2f} m: nodes and the spline z(y)")
    whole.grid(alpha=0.3)
    whole.legend(fontsize="small", loc="lower left")
    # every kind against the cubic spline: where and by how much they differ
    z_cubic = cubic(yy)
    for other in SPLINE_KINDS:
        if other == "cubic":
            continue
        zc = zz if other == kind else with_kind([base], other)[0](yy)
        diff.plot(1000 * yy, 1e6 * (zc - z_cubic), lw=2.2 if other == kind else 0.7,
                  color="tab:red" if other == kind else None, label=other, zorder=3 if other == kind else 2)
    diff.axhline(0, color="k", lw=0.8)
    diff.set(xlabel="y (mm)", ylabel="z − z_cubic (µm)", ylim=(-60, 60),
             title="every kind minus the cubic spline (chosen kind thick)")
    diff.grid(alpha=0.3)
    diff.legend(fontsize="x-small", ncol=2, loc="lower left")
    _render(fig)
    return {"S": sec.S, "n_nodes": int(sec.y.size), "kind": kind, "overshoot": over, "overshoot_y": over_y,
            "max_from_cubic": dev, "node_residual": resid, "y": yy, "z": zz, "figure": fig}


def show_segments(sections, section=4, noise_um=0.0, min_width_mm=1.0, curvature_threshold=0.5,
                  spline="cubic", lam=1e-8, seed=0, samples=3000):
    """z'' of one section, its sign, and the segments it gives (thesis ch. 2.5, Fig. 11).

    Parameters
    ----------
    sections : sequence of ProfileSection
    section : int
        Index into ``sections``.
    noise_um : float
        Standard deviation of Gaussian noise added to z (µm), seeded.
    min_width_mm : float
        Narrowest run of one sign of z'' kept as a segment (mm).
    curvature_threshold : float
        Smallest peak |κ| of a run kept as a segment (1/m).
    spline : {"cubic", "smoothing", ...}
        Profile spline kind; ``"smoothing"`` uses the fixed ``lam`` (m³).
    lam : float
        Smoothing parameter (m³) of a ``"smoothing"`` spline; unused for any
        other kind.
    seed : int
        Seed of the noise (numpy's ``default_rng``).
    samples : int
        Points y, evenly spaced over the section, where z and z'' are drawn.

    Returns
    -------
    dict
        ``raw_sign_changes`` (m), ``breakpoints`` (m), ``n_segments``,
        ``signs`` (in segment order), ``section`` (the ProfileSection used),
        ``figure`` (the matplotlib Figure drawn).

    Raises
    ------
    ProfileError
        An unknown ``spline`` or a bad ``min_width_mm``,
        ``curvature_threshold`` or ``lam``.
    """
    import matplotlib.pyplot as plt

    from .plotting import SEGMENT_COLOURS

    base = sections[int(section)]
    opts = {"spline": spline, "min_width": min_width_mm * 1e-3, "curvature_threshold": curvature_threshold}
    if spline == "smoothing":
        opts["lam"] = lam
    sec = noisy_section(base, noise_um * 1e-6, seed, **opts)
    seg = sec.segmentation
    raw, bp = seg.raw_sign_changes, seg.breakpoints
    m = bp.size - 1
    signs = sec.segment_signs
    names = [sec.segment_name(j) for j in range(m)]
    print(f"section at S = {sec.S:.3f} m, noise {noise_um:.2f} µm, {spline} spline"
          + (f" (λ = {lam:.0e} m³)" if spline == "smoothing" else ""))
    print(f"z'' changes sign {raw.size} times; kept (min width {min_width_mm:.2f} mm, "
          f"|κ| >= {curvature_threshold:.2f} 1/m): {m} segments")
    print("breakpoints (mm):", np.array2string(_mm(bp, 3), precision=3, floatmode="fixed"))
    print("signs of z'' in segment order", " ".join(f"{n}:{'+' if s > 0 else '−'}" for n, s in zip(names, signs)),
          "— the thesis's three" if m == 3 and list(signs) == [-1, 1, -1] else "— NOT the thesis's I−, II+, III−")

    yy = np.linspace(sec.y[0], sec.y[-1], samples)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(11, 6), sharex=True, height_ratios=[1.2, 1],
                                      layout="constrained")
    for j in range(m):
        a, b = sorted(sec.segment_ends(j))
        part = yy[(yy >= a) & (yy <= b)]
        col = SEGMENT_COLOURS[j % len(SEGMENT_COLOURS)]
        top.plot(1000 * part, 1000 * sec(part), color=col, lw=1.5, label=f"segment {names[j]}" if j < 6 else None)
    top.plot(1000 * bp, 1000 * sec(bp), "o", color="k", ms=4, label="breakpoints")
    top.set(ylabel="z (mm)", title=f"{m} segment{'s' if m != 1 else ''} at S = {sec.S:.2f} m "
                                     "(numbered from the gauge side)")
    top.grid(alpha=0.3)
    top.legend(fontsize="small", ncol=4, loc="lower left")
    d2 = sec(yy, 2)
    bottom.fill_between(1000 * yy, d2, 0, where=d2 > 0, color="tab:blue", alpha=0.35, label="z'' > 0")
    bottom.fill_between(1000 * yy, d2, 0, where=d2 < 0, color="tab:red", alpha=0.35, label="z'' < 0")
    bottom.plot(1000 * yy, d2, color="k", lw=0.6)
    for r in raw:
        bottom.axvline(1000 * r, color="0.5", lw=0.5, ls=":")
    for b_ in bp[1:-1]:
        bottom.axvline(1000 * b_, color="k", lw=1.0)
    lim = np.percentile(np.abs(d2), 99) * 1.3 + 1e-9
    bottom.set(xlabel="y (mm), to the left", ylabel="z'' (1/m)", ylim=(-lim, lim),
               title="second derivative: dotted every sign change, solid the breakpoints kept "
                     "(peaks in the gap clipped)")
    bottom.grid(alpha=0.3)
    bottom.legend(fontsize="small", loc="lower left")
    _render(fig)
    return {"raw_sign_changes": raw, "breakpoints": bp, "n_segments": m, "signs": signs,
            "section": sec, "figure": fig}


def show_segmentation_rules(sections, truth, section=4, noise_um=10.0, seed=0):
    """One section with measurement noise, segmented by the thesis's rule and by the pattern rule.

    Prints each rule's number of segments and the pattern rule's breakpoint
    error against the noise-free truth; draws the noisy profile with both
    rules' breakpoints (top) and its tangent angle θ(s) with the pattern
    rule's piecewise-monotone fit (bottom).

    Parameters
    ----------
    sections : sequence of ProfileSection
    truth : dict of int -> Breakpoints
        ``demo.load_true_breakpoints()``.
    section : int
        Index into ``sections``.
    noise_um : float
        Standard deviation of the Gaussian noise in z (µm), seeded.
    seed : int

    Returns
    -------
    dict
        That of :func:`~switchsurf.course.analysis.compare_segmentations`, with ``figure``.
    """
    import matplotlib.pyplot as plt

    from .analysis import compare_segmentations

    base = sections[int(section)]
    res = compare_segmentations(base, truth[base.label], noise_um * 1e-6, seed)
    sign, pattern = res["sign"], res["pattern"]
    print(f"section {base.label} at S = {base.S:g} m, {noise_um:.1f} µm noise: "
          f"the sign rule gives {res['n_sign']} segments, the pattern rule {res['n_pattern']}")
    if res["n_pattern"]:
        print("pattern rule: breakpoints (mm)", _mm(pattern.breakpoints, 3), "| largest error against the "
              f"truth {1000 * res['error']:.3f} mm | evidence (rad)", np.round(res["evidence"], 3),
              f"| spikes dropped {res['spikes'].size}")
    else:
        print("pattern rule:", res["refused"])
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(10, 6.2), layout="constrained")
    top.plot(1000 * sign.y, 1000 * np.asarray(sign.z), ".", color="0.55", ms=2, label="noisy nodes")
    for b in sign.breakpoints[1:-1]:
        top.axvline(1000 * b, color="tab:orange", lw=0.6, alpha=0.6)
    top.plot([], [], color="tab:orange", lw=0.8, label=f"sign rule: {res['n_sign']} segments")
    if res["n_pattern"]:
        for b in pattern.breakpoints[1:-1]:
            top.axvline(1000 * b, color="tab:blue", lw=2)
        top.plot([], [], color="tab:blue", lw=2, label="pattern rule: I, II, III")
    top.plot(1000 * truth[base.label].y[1:-1], 1000 * truth[base.label].z[1:-1], "k+", ms=12, mew=2,
             label="true breakpoints")
    top.set(xlabel="y (mm)", ylabel="z (mm)", title=f"S = {base.S:g} m with {noise_um:.1f} µm of noise")
    top.legend(fontsize="small", loc="lower center")
    fit = pattern.pattern_fit if res["n_pattern"] else None
    if fit is not None:
        s_mid = np.concatenate([[0.0], np.cumsum(fit.chord_length)])
        s_mid = 0.5 * (s_mid[1:] + s_mid[:-1])
        bottom.plot(1000 * s_mid, fit.theta, ".", color="0.6", ms=2, label="θ of every chord")
        bottom.plot(1000 * s_mid, fit.theta_fit, color="tab:blue", lw=1.5, label="monotone pieces (the fit)")
        for sb in fit.breakpoints_s[1:-1]:
            bottom.axvline(1000 * sb, color="tab:blue", lw=0.8, ls="--")
        bottom.set(xlabel="s (mm, along the profile)", ylabel="θ (rad)",
                   title="tangent angle: decreasing on a crown, increasing in the valley")
        bottom.legend(fontsize="small")
    _render(fig)
    return res | {"figure": fig}


def show_node_interpolation(surface, segment=0, t=0.5, S=12.0, samples=300):
    """The thesis's node interpolation (ch. 3.3, Figs 12–13) at one (segment, t, S).

    On every section k the point of parameter t in the segment,
    y_k(t) = (1 − t)·y_start,k + t·y_end,k and z_k(t) = z_k(y_k(t)) (solid);
    splines in S through (S_k, y_k(t)) and (S_k, z_k(t)) of the surface's
    longitudinal kind; and their value at S, the interpolated point (hollow).
    The construction is done here literally with
    :func:`switchsurf.splines.make_spline`, from the sections' own points
    under ``y-linear`` (under ``arc-length`` the nodes come from the
    surface's ``local_point`` at the sections); the surface's own
    ``local_point`` at S is the same number by a faster road.

    Parameters
    ----------
    surface : SwitchSurface
    segment : int
        0 .. n_segments − 1 (0 is segment I).
    t : float
        In [0, 1].
    S : float
        Track position (m). Beyond the first or last section (``ends="sweep"``)
        the point is the surface's swept end, not the spline's.
    samples : int
        Points drawn along each section's profile and along the
        longitudinal splines (first to last section).

    Returns
    -------
    dict
        ``y``, ``z`` (m), ``point`` (2,) of the interpolated point, ``global``
        (3,) r = R(S) + A(S)·[0, y, z], ``section_points`` (n, 2) (y_k(t),
        z_k(t)), ``S_sections`` (n,), ``segment``, ``t``, ``S``, ``figure``
        (the matplotlib Figure drawn).
    """
    import matplotlib.pyplot as plt

    from .plotting import SEGMENT_COLOURS, local_axes_3d
    from ..splines import make_spline

    segment, t, S = int(segment), float(t), float(S)
    S_k = np.asarray(surface.S_sections)
    if surface.parameterisation == "y-linear":
        pts = []
        for sec in surface.data_sections:
            y0, y1 = sec.segment_ends(segment)
            y = (1.0 - t) * y0 + t * y1
            pts.append((y, float(sec(y))))
        nodes = np.array(pts)
    else:  # arc-length placement of t: the surface knows where the nodes are
        nodes = surface.local_point(segment, t, S_k)
    spline = make_spline(S_k, nodes, surface.longitudinal, lam=surface.lam)
    inside = S_k[0] <= S <= S_k[-1]
    p = spline(S) if inside else surface.local_point(segment, t, S)
    r = surface.curve.to_global(S, p[0], p[1])
    name = segment_name(segment)
    print(f"interpolated point: y = {1000 * p[0]:.4f} mm, z = {1000 * p[1]:.4f} mm "
          f"(segment {name}, t = {t:.2f}, S = {S:.2f} m)")
    print("global point r = R(S) + A(S)·[0, y, z] = [" + ", ".join(f"{v:.6f}" for v in r) + "] m"
          + ("" if inside else "  (beyond the sections: the swept end)"))

    col = SEGMENT_COLOURS[segment % len(SEGMENT_COLOURS)]
    fig = plt.figure(figsize=(12, 5.2), layout="constrained")
    gs = fig.add_gridspec(2, 2, width_ratios=[1.7, 1])
    ax = fig.add_subplot(gs[:, 0], projection="3d")
    for sec in surface.data_sections:
        yy = np.linspace(sec.y[0], sec.y[-1], samples)
        ax.plot(np.full_like(yy, sec.S), 1000 * yy, 1000 * sec(yy), color="0.6", lw=0.8)
    SS = np.linspace(S_k[0], S_k[-1], samples)
    curve = spline(SS)
    ax.plot(SS, 1000 * curve[:, 0], 1000 * curve[:, 1], color=col, lw=1.5)
    ax.scatter(S_k, 1000 * nodes[:, 0], 1000 * nodes[:, 1], color="k", s=22, depthshade=False)
    # the profile of this segment at S, t from 0 to 1, as the surface has it
    tt = np.linspace(0.0, 1.0, 60)
    prof = surface.local_point(segment, tt, np.full_like(tt, S))
    ax.plot(np.full_like(tt, S), 1000 * prof[:, 0], 1000 * prof[:, 1], color=col, ls="--", lw=1)
    ax.scatter([S], [1000 * p[0]], [1000 * p[1]], facecolors="white", edgecolors="k", s=70,
               linewidths=1.5, depthshade=False)
    local_axes_3d(ax)
    ax.view_init(elev=26, azim=-60)
    ax.set_title(f"segment {name}: section points at t = {t:.2f} (solid), the longitudinal\n"
                 f"{surface.longitudinal} spline through them, the point at S = {S:.2f} m (hollow)")
    for row, (c, lab) in enumerate(((0, "y"), (1, "z"))):
        a2 = fig.add_subplot(gs[row, 1])
        a2.plot(SS, 1000 * curve[:, c], color=col)
        a2.plot(S_k, 1000 * nodes[:, c], "o", color="k", ms=5)
        a2.plot([S], [1000 * p[c]], "o", mfc="white", mec="k", ms=9, mew=1.5)
        a2.set(ylabel=f"{lab} (mm)", xlabel="S (m)" if row else None,
               title=f"{lab}_k(t) against S_k and the spline {lab}(t, S)")
        a2.grid(alpha=0.3)
    _render(fig)
    return {"y": float(p[0]), "z": float(p[1]), "point": np.asarray(p, float), "global": r,
            "section_points": nodes, "S_sections": S_k, "segment": segment, "t": t, "S": S, "figure": fig}


def show_surface(surface, segment="all", resolution=15, view="oblique"):
    """Segment surfaces and the complete surface (thesis ch. 3.4, Figs 14–17).

    Parameters
    ----------
    surface : SwitchSurface
    segment : int or "all"
        One segment (0 is I) or the complete surface.
    resolution : int
        Grid points across each segment; along the track eight times as many.
    view : str
        A name of :data:`switchsurf.course.plotting.SURFACE_VIEWS`, or
        ``"cross-section with normals"``: the profile at the middle of the
        sections with its unit normals, in the track frame.

    Returns
    -------
    dict
        ``segments`` (list of int), ``n_points``, ``z_range`` (m, min and
        max of the drawn grid), ``max_crease`` (rad), ``crease_join``,
        ``crease_S`` (m), ``grid`` (SurfaceGrid), ``figure``.
    """
    import matplotlib.pyplot as plt

    from .plotting import SEGMENT_COLOURS, plot_surface

    segs = list(range(surface.n_segments)) if segment == "all" else [int(segment)]
    n_t, n_S = int(resolution), 8 * int(resolution)
    grid = surface.grid(n_t=n_t, n_S=n_S, segments=segs)
    angle, join, S_c = surface.max_crease()
    zr = (float(grid.local[..., 1].min()), float(grid.local[..., 1].max()))
    names = ", ".join(segment_name(j) for j in segs)
    print(f"segment{'s' if len(segs) > 1 else ''} {names}: {len(segs)} × {n_t} × {n_S} = "
          f"{len(segs) * n_t * n_S} points, S from {grid.S[0]:.2f} to {grid.S[-1]:.2f} m")
    print(f"height z from {1000 * zr[0]:.3f} to {1000 * zr[1]:.3f} mm (track frame)")
    if join is not None:
        print(f"largest crease of the complete surface: {1000 * angle:.3f} mrad "
              f"at join {segment_name(join)}|{segment_name(join + 1)}, S = {S_c:.2f} m")
    if view == "cross-section with normals":
        S_mid = 0.5 * (surface.S_sections[0] + surface.S_sections[-1])
        A = surface.curve.frame(S_mid)
        fig, ax = plt.subplots(figsize=(11, 4.5), layout="constrained")
        for j in segs:
            tt = np.linspace(0, 1, 120)
            p = surface.local_point(j, tt, S_mid)
            ax.plot(1000 * p[:, 0], 1000 * p[:, 1], color=SEGMENT_COLOURS[j % len(SEGMENT_COLOURS)],
                    lw=1.6, label=f"segment {segment_name(j)}")
            tq = np.linspace(0, 1, max(3, n_t // 2))
            q = surface.local_point(j, tq, S_mid)
            n_loc = surface.normal(j, tq, S_mid) @ A      # A^T n: the normal in the track frame
            ax.quiver(1000 * q[:, 0], 1000 * q[:, 1], n_loc[:, 1], n_loc[:, 2], angles="xy",
                      scale_units="xy", scale=1 / 6.0, width=0.002, color="k")
        ax.set(aspect="equal", xlabel="y (mm)", ylabel="z (mm)",
               title=f"profile at S = {S_mid:.2f} m with unit normals (6 mm long), away from the material")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    else:
        fig = plot_surface(surface, segments=segs, n_t=n_t, n_S=n_S, view=view)
    _render(fig)
    return {"segments": segs, "n_points": len(segs) * n_t * n_S, "z_range": zr, "max_crease": angle,
            "crease_join": join, "crease_S": S_c, "grid": grid, "figure": fig}


def show_spline_choice(curve, sections, profile="cubic", longitudinal="cubic", parameterisation="y-linear"):
    """Numbers and a picture of one spline choice against cubic / cubic / y-linear.

    Left: crease angle along the joins. Right: the height difference from the
    reference across the rail at the middle of the widest section gap.

    Parameters
    ----------
    curve : TrackCurve
        The rail curve the sections lie on (``track.right`` for the demo).
    sections : sequence of ProfileSection
        The sections; their spline kind is replaced by ``profile``.
    profile, longitudinal : str
        Names of :data:`switchsurf.SPLINE_KINDS`: the profile spline z(y) of
        every section and the longitudinal spline in S (``smoothing`` with
        the fixed λ of :func:`~switchsurf.course.analysis.spline_choice_numbers`).
    parameterisation : {"y-linear", "arc-length"}
        How t runs across each segment of a section: linear in y, or in arc
        length along the profile.

    Returns
    -------
    dict
        Those of :func:`~switchsurf.course.analysis.spline_choice_numbers`,
        and ``figure``: the matplotlib Figure drawn, or None (and nothing
        drawn) when the choice cannot be built (``ok`` False, ``error`` says
        why).
    """
    import matplotlib.pyplot as plt

    from .plotting import plot_creases
    from ..surfaces.thesis import SwitchSurface

    ref = SwitchSurface(curve, with_kind(sections, "cubic"))
    row = spline_choice_numbers(curve, sections, profile, longitudinal, parameterisation, reference=ref)
    print(CHOICE_HEADER)
    print(format_choice_row(row))
    if not row["ok"]:
        row["figure"] = None
        return row
    surf = row["surface"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 3.8), layout="constrained")
    plot_creases(surf, ax=a)
    a.set_title("crease at the joins (grey: sections)", fontsize="medium")
    gap = int(np.argmax(np.diff(surf.S_sections)))
    S_mid = float(surf.S_sections[gap:gap + 2].mean())
    bnd = surf.segment_boundaries(S_mid)
    bref = ref.segment_boundaries(S_mid)
    lo, hi = max(bnd.min(), bref.min()), min(bnd.max(), bref.max())
    yy = np.linspace(lo, hi, 800)
    dz = surf.height(S_mid, yy) - ref.height(S_mid, yy)
    b.plot(1000 * yy, 1e6 * dz, color="tab:purple")
    for y_b in bnd:
        b.axvline(1000 * y_b, color="0.7", lw=0.8)
    b.set(xlabel="y (mm)", ylabel="z − z_reference (µm)",
          title=f"height against cubic / cubic / y-linear at S = {S_mid:.2f} m (grey: joins)")
    b.grid(alpha=0.3)
    _render(fig)
    row["figure"] = fig
    return row


def show_crossing_section(surface, S, slices=None, samples=80):
    """The cross-section of a parts-mode surface at S, by part, against the neighbouring raw slices.

    Between slices k and k + 1 a part exists where it is present in both
    (its coefficient columns are interpolated in S only over runs of slices
    that have them); before the first and after the last slice the surface
    is the blend and the sweep of the end slice, with its parts.

    Parameters
    ----------
    surface : PartsSurface
    S : float
        Track position (m), within ``surface.S_range``.
    slices : SliceSet, optional
        The raw slices drawn in grey (and whose positions decide the
        neighbours); default ``surface.slices``.
    samples : int
        Points per part, t from 0 to 1.

    Returns
    -------
    dict
        ``S`` (m); ``neighbours`` (tuple of int: slices k, k + 1 with
        S_k <= S < S_k+1, or S_k+1 = S at the last slice; the end slice
        alone beyond the slices);
        ``present`` (ndarray of bool, shape (n_parts,): the part's interior
        is defined at S); ``parts`` (list of the present parts); ``t``
        (samples,); ``points`` (n_parts, samples, 2) local (y, z) in m, from
        ``surface.local_point(part, t, S)``, NaN for absent parts; ``y_range``
        and ``z_range`` (m, min and max over the present parts); ``figure``.
    """
    import matplotlib.pyplot as plt

    from .plotting import SEGMENT_COLOURS

    slices = surface.slices if slices is None else slices
    S = float(S)
    S_k = np.asarray(slices.S)
    n = S_k.size
    if S < S_k[0]:
        neighbours = (0,)
    elif S > S_k[-1]:
        neighbours = (n - 1,)
    else:
        k = int(np.clip(np.searchsorted(S_k, S, side="right") - 1, 0, n - 2))
        neighbours = (k, k + 1)
    t = np.linspace(0.0, 1.0, samples)
    points = np.stack([surface.local_point(part, t, S) for part in range(surface.n_segments)])
    # a part's ends are shared with its neighbours, so presence is read off its interior
    present = np.all(np.isfinite(points[:, 1:-1]), axis=(1, 2))
    points[~present] = np.nan
    parts = np.flatnonzero(present).tolist()
    shown = points[present].reshape(-1, 2)
    y_range = (float(np.nanmin(shown[:, 0])), float(np.nanmax(shown[:, 0]))) if parts else (np.nan, np.nan)
    z_range = (float(np.nanmin(shown[:, 1])), float(np.nanmax(shown[:, 1]))) if parts else (np.nan, np.nan)
    absent = [p for p in range(surface.n_segments) if p not in parts]
    where = (" and ".join(f"{k} (S = {1000 * S_k[k]:.3f} mm)" for k in neighbours))
    print(f"S = {1000 * S:.3f} mm, " + ("between slices " if len(neighbours) == 2 else "beyond the slices, end slice ")
          + where)
    print("parts present:", ", ".join(map(str, parts)) or "none",
          f"(absent: {', '.join(map(str, absent))})" if absent else "(all)")
    if parts:
        print(f"section: y from {1000 * y_range[0]:.3f} to {1000 * y_range[1]:.3f} mm, "
              f"z from {1000 * z_range[0]:.3f} to {1000 * z_range[1]:.3f} mm")

    fig, ax = plt.subplots(figsize=(10, 3.8), layout="constrained")
    for j, k in enumerate(neighbours):
        p = 1000 * slices.profiles[k]
        ax.plot(p[:, 0], p[:, 1], color="0.6" if j == 0 else "0.8", lw=4, zorder=0,
                label=f"slice {k}, S = {1000 * S_k[k]:.2f} mm")
    for part in parts:
        p = 1000 * points[part]
        ax.plot(p[:, 0], p[:, 1], color=SEGMENT_COLOURS[part % len(SEGMENT_COLOURS)], lw=1.6, label=f"part {part}")
    every = np.concatenate([1000 * pr for pr in slices.profiles])
    pad = 3.0
    ax.set(xlim=(every[:, 0].min() - pad, every[:, 0].max() + pad), ylim=(every[:, 1].min() - pad,
                                                                       every[:, 1].max() + pad),
           aspect="equal", xlabel="y (mm), to the left", ylabel="z (mm)",
           title=f"the surface at S = {1000 * S:.2f} mm by part, the neighbouring slices in grey")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="x-small", ncol=4, loc="lower left")
    _render(fig)
    return {"S": S, "neighbours": neighbours, "present": present, "parts": parts, "t": t, "points": points,
            "y_range": y_range, "z_range": z_range, "figure": fig}


def show_contact(surface, wheel, S, y=0.0, near=0.0005, ds=1e-3):
    """A wheel lowered onto the rail at (S, y): dz, its contacts, and the gap function (notebook 09).

    Prints dz and, per contact, its lateral place y and height z (mm), its
    contact angle (rad) and its gap (µm); draws the wheel over the rail's
    cross-section (:func:`~switchsurf.course.plotting.plot_wheel_on_rail`)
    and the gap function g(s) with its minima
    (:func:`~switchsurf.course.plotting.plot_gap_function`). The first
    touch is :func:`switchsurf.first_touch` (the contact locus); the gap
    function samples the same locus every ``ds`` and keeps every local
    minimum of g (:func:`~switchsurf.course.analysis.gap_function`):
    dz = −min g, and the contacts are among the minima of g within ``near``.

    Parameters
    ----------
    surface : RunningSurface
    wheel : WheelProfile
    S, y : float
        Wheel position and lateral shift (m); the wheel is unrotated.
    near : float
        Second and further gap minima within ``near`` (m) are contacts.
    ds : float
        Spacing (m) of the gap function's profile points.

    Returns
    -------
    dict
        ``S``, ``y`` (m); ``touch`` (FirstTouch); ``dz`` (m); ``contacts``
        (list of dict: ``x``, ``y``, ``z`` (m), ``angle`` (rad), ``gap`` (m));
        ``gap`` (GapFunction); ``figure``.
    """
    import matplotlib.pyplot as plt

    from ..contact import first_touch
    from .analysis import gap_function
    from .plotting import plot_gap_function, plot_wheel_on_rail

    S, y = float(S), float(y)
    touch = first_touch(surface, wheel, S, y, near=near)
    gap = gap_function(surface, wheel, S, y, ds=ds, near=near)
    contacts = [{"x": c.x, "y": c.y, "z": c.z, "angle": c.angle, "gap": c.gap} for c in touch.contacts]
    print(f"S = {S:.4f} m, y = {1000 * y:+.3f} mm: dz = {1000 * touch.dz:.4f} mm, "
          f"{touch.n_contacts} contact{'s' if touch.n_contacts != 1 else ''} (gap function: dz = "
          f"{1000 * gap.dz:.4f} mm, {len(gap.minima)} minim{'a' if len(gap.minima) != 1 else 'um'} within "
          f"{1000 * near:g} mm)")
    for k, c in enumerate(touch.contacts):
        print(f"  contact {k + 1}: y = {1000 * c.y:8.3f} mm, z = {1000 * c.z:8.3f} mm, "
              f"angle = {c.angle:+.4f} rad, gap = {1e6 * c.gap:8.3f} µm, {1000 * c.x_wheel:+.2f} mm ahead")
    fig, (a, b) = plt.subplots(2, 1, figsize=(10, 7), height_ratios=[1.35, 1], layout="constrained")
    plot_wheel_on_rail(surface, wheel, touch, ax=a)
    plot_gap_function(gap, touch, ax=b)
    b.set_xlim(a.get_xlim())
    _render(fig)
    return {"S": S, "y": y, "touch": touch, "dz": touch.dz, "contacts": contacts, "gap": gap, "figure": fig}


def show_wheelset(rails, wheelset, S, y=0.0):
    """A wheelset resting on both rails at (S, y): its lift, roll, Δr and each wheel's contacts (notebook 10).

    Prints the solved pose (:func:`switchsurf.wheelset_contact`) and, per
    wheel, every contact: its place on the rail and on the wheel, rolling
    radius and contact angle; draws both wheels on both rails and the
    contacts on the wheel profiles
    (:func:`~switchsurf.course.plotting.plot_wheelset`).

    Parameters
    ----------
    rails : RailPair
        The rails (:func:`switchsurf.demo.rails`).
    wheelset : Wheelset
        The wheels (:func:`switchsurf.demo.wheelset`).
    S, y : float
        Centre-line position and lateral place of the wheelset centre (m).

    Returns
    -------
    dict
        ``S``, ``y``, ``dz`` (m), ``roll`` (rad), ``delta_r`` (m),
        ``contact`` (the WheelsetContact), ``figure``.
    """
    from ..contact import wheelset_contact
    from .plotting import plot_wheelset

    g = wheelset_contact(rails, wheelset, float(S), float(y))
    print(f"S = {g.S:.3f} m, y = {1000 * g.y:+.2f} mm: dz = {1000 * g.dz:.4f} mm, roll = {1000 * g.roll:+.4f} mrad, "
          f"Δr = r_left − r_right = {1000 * g.delta_r:+.4f} mm")
    for side in ("left", "right"):
        for k, c in enumerate(getattr(g, side).contacts):
            print(f"  {side:5s} contact {k + 1}: rail y = {1000 * c.y:8.3f} mm, wheel y_w = {1000 * c.y_wheel:8.3f} mm, "
                  f"r = {1000 * c.radius:8.3f} mm, angle = {c.angle:+.4f} rad, gap = {1e6 * c.gap:7.2f} µm")
    fig = plot_wheelset(rails, wheelset, g)
    _render(fig)
    return {"S": g.S, "y": g.y, "dz": g.dz, "roll": g.roll, "delta_r": g.delta_r, "contact": g, "figure": fig}
