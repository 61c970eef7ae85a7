"""The demo switch surface for the main job: figures (thesis Figs 12-17), mesh, key numbers.

:func:`surface_demo` is called by ``switchsurf demo``; it builds the surface
of the bundled demo switch on the right rail, draws the thesis's surface
figures and writes the mesh. Figures are drawn in track coordinates
(S in m along the rail, y and z in mm in the rail's frame), because in global
coordinates a 70 mm wide rail head 30 m long is a line.
"""

from __future__ import annotations

import pathlib
import time

import numpy as np

from .export import surface_mesh, write_obj
from .surface import SwitchSurface, segment_name

__all__ = ["surface_demo", "evaluation_speed"]

from .plotting import SEGMENT_COLOURS  # one colour per segment in every figure


def _colour(j):
    return SEGMENT_COLOURS[j % len(SEGMENT_COLOURS)]


def evaluation_speed(surface, n=200_000, repeat=3, seed=0):
    """Points per second of point + tangents + normal over random queries (best of ``repeat``)."""
    rng = np.random.default_rng(seed)
    lo, hi = surface.S_sections[0], surface.S_sections[-1]
    seg, t, S = rng.integers(0, surface.n_segments, n), rng.uniform(0, 1, n), rng.uniform(lo, hi, n)
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        surface.evaluate(seg, t, S)
        best = min(best, time.perf_counter() - t0)
    return n / best


def _axes3d(fig, pos=111, title=None):
    ax = fig.add_subplot(pos, projection="3d")
    ax.set_xlabel("S (m)")
    ax.set_ylabel("y (mm)")
    ax.set_zlabel("z (mm)")
    if title:
        ax.set_title(title)
    ax.view_init(elev=35, azim=-60)
    return ax


def _draw_segment(ax, grid, j, alpha=0.9):
    S = grid.S[:, None] * np.ones_like(grid.t)[None, :]
    y, z = 1e3 * grid.local[j, ..., 0], 1e3 * grid.local[j, ..., 1]
    ax.plot_surface(S, y, z, color=_colour(j), alpha=alpha, linewidth=0, antialiased=True, shade=True)


def figure_complete_surface(surface, grid):
    """Thesis Fig. 17: the complete surface, segments coloured."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(9, 6))
    ax = _axes3d(fig, title="Complete switch surface (thesis Fig. 17)")
    for j in range(surface.n_segments):
        _draw_segment(ax, grid, j)
        ax.plot([], [], color=_colour(j), lw=6, label=f"segment {segment_name(j)}")
    for sec in surface.sections:
        ax.plot(np.full(sec.y.size, sec.S), 1e3 * sec.y, 1e3 * np.asarray(sec.z(sec.y)), color="k", lw=0.6)
    ax.legend(loc="upper left")
    fig.tight_layout()
    return fig


def figure_segment(surface, grid, j):
    """Thesis Figs 14-16: the surface of one segment, from two viewpoints."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(12, 5))
    for i, (elev, azim) in enumerate(((35, -60), (60, 30))):
        ax = _axes3d(fig, 121 + i, title=f"Segment {segment_name(j)} (thesis Fig. {14 + j})" if i == 0 else "other view")
        _draw_segment(ax, grid, j)
        ax.view_init(elev=elev, azim=azim)
    fig.tight_layout()
    return fig


def figure_skinning(surface, n_t=5):
    """Thesis Figs 12-13: sections on the track, interpolated nodes and fitted longitudinal splines.

    Left: the sections placed along the track curve with their segments
    coloured (Fig. 12). Right: for a few t in each segment, the nodes
    (y_k(t), z_k(t)) on every section (solid) and the longitudinal splines
    through them (lines); a hollow circle marks an interpolated point between
    sections (Fig. 13).
    """
    from matplotlib.figure import Figure

    fig = Figure(figsize=(13, 5.5))
    ax = _axes3d(fig, 121, title="Sections placed along the track (thesis Fig. 12)")
    m = surface.n_segments
    for sec in surface.sections:
        for j in range(m):
            y0, y1 = sec.segment_ends(j)
            y = np.linspace(y0, y1, 60)
            ax.plot(np.full(y.size, sec.S), 1e3 * y, 1e3 * np.asarray(sec.z(y)), color=_colour(j), lw=1.2)
        b = sec.breakpoints
        ax.scatter(np.full(b.size, sec.S), 1e3 * b, 1e3 * np.asarray(sec.z(b)), color="k", s=8)
    ax2 = _axes3d(fig, 122, title="Interpolated nodes and fitted splines (thesis Fig. 13)")
    S_fine = np.linspace(surface.S_sections[0], surface.S_sections[-1], 300)
    S_mid = 0.5 * (surface.S_sections[2] + surface.S_sections[3])
    for j in range(m):
        for t in np.linspace(0, 1, n_t):
            nodes = surface.local_point(j, t, surface.S_sections)
            line = surface.local_point(j, t, S_fine)
            ax2.plot(S_fine, 1e3 * line[:, 0], 1e3 * line[:, 1], color=_colour(j), lw=1.0)
            ax2.scatter(surface.S_sections, 1e3 * nodes[:, 0], 1e3 * nodes[:, 1], color="k", s=10)
            p = surface.local_point(j, t, S_mid)
            ax2.scatter([S_mid], [1e3 * p[0]], [1e3 * p[1]], facecolors="none", edgecolors="k", s=30)
    fig.tight_layout()
    return fig


def surface_demo(out_dir, track, sections, *, n_t=21, n_S=221):
    """Build the demo surface, write its figures and mesh, and return its key numbers.

    Parameters
    ----------
    out_dir : str or path
        Output folder (created when missing).
    track : Track
        The demo track; the sections lie on ``track.right``.
    sections : sequence of ProfileSection
        The demo switch sections.
    n_t, n_S : int
        Mesh resolution across each segment and along the track.

    Returns
    -------
    dict
        ``n_segments``, ``n_sections``, ``S_range`` (m, where the surface is
        defined), ``S_sections`` (first, last section, m), ``max_crease_deg``
        with ``crease_join`` (0 = between I and II) and ``crease_S`` (m),
        ``build_seconds`` (the surface from segmented sections),
        ``segmentation_seconds`` (the sections' own first segmentation),
        ``points_per_second`` (point + tangents + normal),
        and ``files`` (name -> path).
    """
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    curve = track.right
    t0 = time.perf_counter()
    for sec in sections:
        sec.breakpoints                      # segmentation (profile module), computed once per section
    segmentation = time.perf_counter() - t0
    t0 = time.perf_counter()
    surface = SwitchSurface(curve, sections)
    build = time.perf_counter() - t0
    angle, join, S_crease = surface.max_crease()
    speed = evaluation_speed(surface)
    files = {}
    grid = surface.grid(n_t=n_t, n_S=n_S)
    fig = figure_complete_surface(surface, grid)
    files["fig17_complete_surface"] = out / "fig17_complete_surface.png"
    fig.savefig(files["fig17_complete_surface"], dpi=110)
    for j in range(surface.n_segments):
        key = f"fig{14 + j}_segment_{segment_name(j)}"
        files[key] = out / f"{key}.png"
        figure_segment(surface, grid, j).savefig(files[key], dpi=110)
    files["fig12_13_nodes_and_splines"] = out / "fig12_13_nodes_and_splines.png"
    figure_skinning(surface).savefig(files["fig12_13_nodes_and_splines"], dpi=110)
    files["mesh_obj"] = write_obj(out / "switch_surface.obj", surface_mesh(surface, n_t=n_t, n_S=n_S))
    return {
        "n_segments": surface.n_segments,
        "n_sections": surface.n_sections,
        "S_range": surface.S_range,
        "S_sections": (float(surface.S_sections[0]), float(surface.S_sections[-1])),
        "max_crease_deg": float(np.degrees(angle)),
        "crease_join": join,
        "crease_S": S_crease,
        "build_seconds": build,
        "segmentation_seconds": segmentation,
        "points_per_second": speed,
        "files": files,
    }
