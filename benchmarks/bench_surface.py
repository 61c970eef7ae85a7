"""Speed of the switch surface on the demo switch, as ratios against baselines run alongside.

Run ``python benchmarks/bench_surface.py`` (``--quick`` for fewer points).
Every ratio compares two timings taken in this process, interleaved and
each the best of several repetitions, so a busy machine slows both sides.

1. Fast path (point + tangents + normal) against the literal thesis
   procedure (ch. 3.3: fit the longitudinal splines per query) computing
   points only. Goal >= 300.
2. Fast path against scipy's ``NdBSpline`` evaluating value and both first
   derivatives of a cubic tensor-product spline of the same size (as many t
   intervals as the surface's union grid, as many S intervals as sections,
   3-vector values), on the same random points. Goal >= 2.0.
3. The same for grid evaluation (``SwitchSurface.grid``, which evaluates the
   track frame once per S) against ``NdBSpline`` on the grid's points.
4. Building the demo surface from its (already segmented) sections. Goal
   well under 0.1 s.
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np
from scipy.interpolate import NdBSpline

from switchsurf.surfaces import SwitchSurface

from _timing import best_interleaved, machine


def load_demo():
    from switchsurf import demo

    return demo.load()


def tensor_spline_like(surface, dim=3, seed=0):
    """A cubic NdBSpline with as many (t, S) intervals as the surface's exact patch."""
    patch = surface._patch
    n_t = sum(T.size - 1 for T in patch.t_knots) if patch is not None else 1000
    n_S = surface.n_sections - 1
    k = 3
    u = np.concatenate([[0.0] * k, np.linspace(0.0, surface.n_segments, n_t + 1), [surface.n_segments] * k])
    lo, hi = surface.S_sections[0], surface.S_sections[-1]
    s = np.concatenate([[lo] * k, np.linspace(lo, hi, n_S + 1), [hi] * k])
    c = np.random.default_rng(seed).random((u.size - k - 1, s.size - k - 1, dim))
    return NdBSpline((u, s), c, k), (n_t, n_S)


def run(quick=False):
    n_points = 20_000 if quick else 200_000
    repeat = 3 if quick else 7
    track, sections = load_demo()
    t0 = time.perf_counter()
    for sec in sections:
        sec.breakpoints
    t_segmentation = time.perf_counter() - t0
    curve = track.right
    (t_build,) = best_interleaved([lambda: SwitchSurface(curve, sections)], repeat)
    surface = SwitchSurface(curve, sections)
    rng = np.random.default_rng(0)
    lo, hi = surface.S_sections[0], surface.S_sections[-1]
    seg = rng.integers(0, surface.n_segments, n_points)
    t = rng.uniform(0, 1, n_points)
    S = rng.uniform(lo, hi, n_points)
    n_lit = 50 if quick else 300
    spline, (n_t, n_S) = tensor_spline_like(surface)
    uS = np.column_stack([seg + t, S])

    def fast():
        surface.evaluate(seg, t, S)

    def literal():
        surface.literal_point(seg[:n_lit], t[:n_lit], S[:n_lit])

    def ndb():
        spline(uS)
        spline(uS, nu=(1, 0))
        spline(uS, nu=(0, 1))

    # grid: all segments, n_S x n_t points each
    gt, gS = 41, max(2, n_points // (3 * 41))
    grid_u = (np.arange(3)[:, None, None] + np.linspace(0, 1, gt)[None, None, :]) * np.ones((1, gS, 1))
    grid_S = np.linspace(lo, hi, gS)[None, :, None] * np.ones((3, 1, gt))
    grid_pts = np.column_stack([grid_u.ravel(), grid_S.ravel()])

    def grid():
        surface.grid(n_t=gt, S=np.linspace(lo, hi, gS))

    def ndb_grid():
        spline(grid_pts)
        spline(grid_pts, nu=(1, 0))
        spline(grid_pts, nu=(0, 1))

    T_fast, T_lit, T_ndb, T_grid, T_ndb_grid = best_interleaved([fast, literal, ndb, grid, ndb_grid], repeat)
    per = {
        "fast": T_fast / n_points,
        "literal": T_lit / n_lit,
        "ndb": T_ndb / n_points,
        "grid": T_grid / grid_pts.shape[0],
        "ndb_grid": T_ndb_grid / grid_pts.shape[0],
    }
    rows = [
        ("fast point+tangents+normal", per["fast"], "literal thesis procedure, points only",
         per["literal"], per["literal"] / per["fast"], ">= 300"),
        ("fast point+tangents+normal", per["fast"], "NdBSpline value + 2 first derivatives",
         per["ndb"], per["ndb"] / per["fast"], ">= 2.0"),
        ("grid points+normals", per["grid"], "NdBSpline value + 2 first derivatives",
         per["ndb_grid"], per["ndb_grid"] / per["grid"], ">= 1.0"),
    ]
    print(f"machine: {machine()}")
    print(f"demo surface: {surface.n_sections} sections, {surface.n_segments} segments, "
          f"exact patch {n_t} t-intervals x {n_S} S-intervals "
          f"({surface._patch.n_coefficients} coefficients of z); NdBSpline of the same size, 3-vector values")
    print(f"random points: {n_points} (literal: {n_lit}); grid {3} x {gS} x {gt}; best of {repeat}, interleaved")
    print()
    print(f"| {'workload':28s} | {'us/point':>9s} | {'baseline':38s} | {'us/point':>9s} | {'ratio':>8s} | goal   |")
    print(f"|{'-' * 30}|{'-' * 11}|{'-' * 40}|{'-' * 11}|{'-' * 10}|--------|")
    for name, a, base, b, ratio, goal in rows:
        print(f"| {name:28s} | {1e6 * a:9.3f} | {base:38s} | {1e6 * b:9.3f} | {ratio:8.1f} | {goal:6s} |")
    print()
    print(f"build of the demo surface (sections segmented): {1e3 * t_build:.1f} ms (goal well under 100 ms); "
          f"first segmentation of the {len(sections)} sections (profile module): {1e3 * t_segmentation:.1f} ms")
    print(f"fast path: {1 / per['fast']:.3g} points/s (point + tangents + normal)")
    return rows, t_build


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="fewer points and repetitions")
    args = p.parse_args(argv)
    run(quick=args.quick)
    return 0


if __name__ == "__main__":
    sys.exit(main())
