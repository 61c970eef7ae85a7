"""Speed of parts mode on the UK crossing (20 slices), with baselines run alongside.

Run ``python benchmarks/bench_slices.py`` (``--quick`` for fewer repetitions).
Each timing is the best of several repetitions, interleaved with its
baseline, so a busy machine slows both sides.

1. Reading the 20-slice UK set (``read_slices``) and building its surface
   (``PartsSurface``). Goal: well under 1 s together. Baseline: ``np.loadtxt``
   of the same 20 profile files.
2. 1e5 ``height(S, y)`` evaluations at random points over the crossing.
   Goal: at most 4× the baseline, scipy's ``NdBSpline`` evaluating a cubic
   tensor spline of the same size (slices × resampled points) at the same
   number of points — a pure evaluation, no root finding.
3. Reading and building the full UK crossing (``uk_crossing.slcs``, 148
   slices spaced from 1.1 mm to 23.7 m). Goal: at most 0.5 s; and the cost
   should grow like the data, compared with the 20-slice set.
"""

from __future__ import annotations

import argparse
import warnings
import pathlib

import numpy as np
from scipy.interpolate import NdBSpline

import switchsurf as ss
from _timing import best_interleaved, machine
from switchsurf.surfaces.parts import PartsSurface

DATA = pathlib.Path(ss.__file__).resolve().parent / "data" / "contact"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    repeat = 2 if args.quick else 5
    print(machine())

    path = DATA / "uk_interrupt_v1.slcs"
    sf = ss.read_slcs(path)
    files = [sf.profile_path(k) for k in range(sf.n_slices)]

    def read_build():
        return PartsSurface(ss.read_slices(path, profile_scale=1000.0))

    def loadtxt():
        return [np.loadtxt(f) for f in files]

    t_rb, t_lt = best_interleaved([read_build, loadtxt], repeat)
    sl = ss.read_slices(path, profile_scale=1000.0)
    t_read = min(best_interleaved([lambda: ss.read_slices(path, profile_scale=1000.0)], repeat))
    t_build = min(best_interleaved([lambda: PartsSurface(sl)], repeat))
    print(f"\n1. read + build UK set: {t_rb * 1000:.0f} ms (read {t_read * 1000:.0f} ms, build "
          f"{t_build * 1000:.0f} ms); goal well under 1000 ms -> {'met' if t_rb < 0.5 else 'NOT met'}")
    print(f"   baseline np.loadtxt of the 20 files: {t_lt * 1000:.0f} ms; ratio read+build / loadtxt = "
          f"{t_rb / t_lt:.1f}")

    surf = read_build()
    rng = np.random.default_rng(0)
    n = 100_000
    S = rng.uniform(surf.S_sections[0], surf.S_sections[-1], n)   # over the slices
    y = rng.uniform(-0.105, 0.040, n)
    lo, hi = surf.S_sections[0], surf.S_sections[-1]
    tS = np.concatenate([[lo] * 3, np.linspace(lo, hi, sl.n_slices), [hi] * 3])
    tv = np.concatenate([[0.0] * 3, np.arange(surf.n_points, dtype=float), [surf.n_points - 1.0] * 3])
    coef = rng.standard_normal((tS.size - 4, tv.size - 4, 2))
    nd = NdBSpline((tS, tv), coef, 3)
    xi = np.stack([S, rng.uniform(0, surf.n_points - 1, n)], axis=1)
    surf.height(S[:10], y[:10])                      # build the lookup tables once
    t_h, t_nd = best_interleaved([lambda: surf.height(S, y), lambda: nd(xi)], repeat)
    h = surf.height(S, y)
    print(f"\n2. 1e5 heights: {t_h * 1000:.0f} ms ({np.isfinite(h).mean() * 100:.0f} % of the points on the "
          f"surface); goal under 1000 ms -> {'met' if t_h < 1.0 else 'NOT met'}")
    print(f"   baseline NdBSpline, 1e5 evaluations of a {sl.n_slices} x {surf.n_points} cubic tensor spline: "
          f"{t_nd * 1000:.0f} ms; ratio height / NdBSpline = {t_h / t_nd:.1f} (goal <= 4)")

    full = DATA / "uk_crossing.slcs"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.SwitchSurfWarning)       # its extreme spacing is reported
        t_full, t_small = best_interleaved([lambda: PartsSurface(ss.read_slices(full, profile_scale=1000.0)),
                                            read_build], repeat)
    n_full = ss.read_slcs(full).n_slices
    print(f"\n3. read + build the full UK crossing ({n_full} slices): {t_full * 1000:.0f} ms "
          f"(goal <= 500 ms -> {'met' if t_full <= 0.5 else 'NOT met'}); {t_full / t_small:.1f}x the "
          f"{sl.n_slices}-slice set for {n_full / sl.n_slices:.1f}x the slices")


if __name__ == "__main__":
    main()
