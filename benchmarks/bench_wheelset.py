"""Speed of the wheelset's contact geometry table on the demo turnout, against a baseline in the same process.

Run ``python benchmarks/bench_wheelset.py`` (``--quick`` for a smaller table).

1. ``contact_geometry`` of CONTACT's S1002 wheelset (spacing 1.5 m) on the
   demo turnout — the complete switch as the right rail, a plain stock rail
   (the mirrored incoming profile) as the left, placed by the gauge rule —
   over S × y, in this process (one core). Goal: >= 300 wheelset positions
   per second. Printed: positions per second, the roll steps and the full
   searches of a wheel a position takes, and the share of the time spent in the
   surfaces' ``height(S, y, gradient=True)`` (clocked from outside, as in
   ``bench_contact.py``), with what a faster height would give.
   ``ss.demo.rails()`` and ``ss.demo.wheelset()`` are used where the package
   has them; otherwise the pair is built here.
2. Baseline: scipy's ``NdBSpline`` value + both first derivatives of a cubic
   tensor spline of the thesis surface's size at 1e5 points, timed
   interleaved with the table (``_timing``): the table's cost is also given
   as NdBSpline point evaluations per wheelset position, a figure that does
   not depend on the machine's speed.
3. ``height(S, y, gradient=True)`` per point on the thesis-mode demo switch
   against the same baseline (the issue's 3.3×).

Measured (Linux x86_64, Intel Xeon, 2 CPUs shared with other work, Python
3.11.7, numpy 2.4.6, scipy 1.17.1; two runs each, alternating, in each of two
sittings, the "before" with ``PYTHONPATH`` at a checkout of f74d1ec;
``docs/development/speed.md`` says what changed). Before, every roll step
searched both wheels in full; now the steps follow each wheel's minima
(``switchsurf.contact.tracking``) and one full search of each wheel checks
the roll they settle on:

==============================================  ==============  ==============
                                                before          after
==============================================  ==============  ==============
positions per second (goal >= 300)              107–122         367–402
NdBSpline point evaluations per position        9,800–10,800    3000–3240
roll steps per position, max                    3.60, 5         3.61, 5
full searches of a wheel per position           4.60            1.00
``height`` points per position                  8138            1970–1994
share of the time in ``height``                 43–44 %         49–50 %
==============================================  ==============  ==============

The table's values are the same to 5e-12 m in dz and 4e-11 rad in roll.
Both rails are thesis-mode ``SwitchSurface`` s (the left a two-section
plain rail). Of what is left, about two thirds is the check's full search,
most of it its fine pass over every 0.1 mm of the wheel where the gap is
within ``near`` (0.5 mm) of the lowest: the price of listing every contact
within ``near`` and missing none on a worn rail. The right rail's blend
zones into the incoming and outgoing profiles (S < 3 m and S > 26 m; a
fifth of the table's positions) cost the most per point: ``height`` there
still takes about 1 ms per call of a few hundred points and 1.5–3 µs per
point in a large batch, against 0.2 ms and 0.3–0.4 µs between the sections.
"""

from __future__ import annotations

import argparse
import time
import warnings

import numpy as np

import switchsurf as ss

from _timing import best_interleaved, machine, ndbspline_like, points_on_rail


class TimedHeight:
    """Clocks a surface's ``height``: installed on the instance (shadowing the method), removed by ``remove``."""

    def __init__(self, surface):
        self.surface, self.inner = surface, surface.height
        self.seconds, self.points = 0.0, 0
        surface.height = self

    def __call__(self, S, y, **options):
        t0 = time.perf_counter()
        out = self.inner(S, y, **options)
        self.seconds += time.perf_counter() - t0
        self.points += np.size(S)
        return out

    def remove(self):
        del self.surface.height


def demo_pair():
    """(rails, wheelset, right surface) of the demo turnout."""
    if hasattr(ss.demo, "rails") and hasattr(ss.demo, "wheelset"):
        rails = ss.demo.rails()
        return rails, ss.demo.wheelset(), rails.right
    track, sections = ss.demo.load()
    incoming, outgoing = ss.demo.load_end_profiles()
    right = ss.SwitchSurface(track.right, sections, incoming=incoming, outgoing=outgoing)
    lo, hi = right.S_range
    Sc = np.linspace(lo, hi, 11)
    zero = np.zeros_like(Sc)
    straight = ss.TrackCurve(Sc, Sc, zero, zero, zero, zero, zero, name="left")
    y, z = -incoming.y[::-1], incoming.z[::-1]                     # the mirror image of the incoming rail
    left = ss.SwitchSurface(straight, [ss.ProfileSection(float(s), y, z, curve="left") for s in Sc[1:-1]])
    prw = ss.demo.contact_path("MBench_S1002_v3.prw")
    ws = ss.Wheelset.by_flange_back(ss.read_wheel(prw, side="left"), ss.read_wheel(prw, side="right"),
                                    distance=1.360, position=-0.070)
    return ss.RailPair.by_gauge(left, right, gauge=1.435, depth=0.014), ws, right


def table(quick):
    rails, ws, right = demo_pair()
    lo, hi = rails.S_range
    S = np.linspace(lo + 0.5, hi - 0.5, 8 if quick else 30)
    y = np.linspace(-0.006, 0.006, 9 if quick else 11)
    rng = np.random.default_rng(0)
    n_base = 100_000
    base = ndbspline_like(right.n_sections, 600, n_base, rng)
    t_table, t_base = best_interleaved([lambda: ss.contact_geometry(rails, ws, S, y), base], 2 if quick else 3)
    n = S.size * y.size
    rate = n / t_table
    per_point = t_base / n_base
    print(f"1. contact_geometry, {S.size} S x {y.size} y = {n} wheelset positions on the demo turnout: "
          f"{rate:.1f} positions/s (goal >= 300), {t_table / n * 1e3:.2f} ms per position")
    print(f"2. NdBSpline value+gradient: {per_point * 1e6:.3f} us/point; one wheelset position costs "
          f"{t_table / n / per_point:.0f} NdBSpline point evaluations")
    # where the time goes: evaluations per position and the share in height
    from switchsurf.contact.wheelset import solve_wheelsets

    clocks = [TimedHeight(rails.left), TimedHeight(rails.right)]
    Sf, yf = np.repeat(S, y.size), np.tile(y, S.size)
    t0 = time.perf_counter()
    sol = solve_wheelsets(rails, ws, Sf, yf, np.zeros(n))
    total = time.perf_counter() - t0
    for c in clocks:
        c.remove()
    th = sum(c.seconds for c in clocks)
    pts = sum(c.points for c in clocks)
    searches = getattr(sol, "searches", None)                 # full searches of a wheel (both wheels')
    searched = (f", full searches of a wheel {searches.mean() / 2:.2f} (max {searches.max() / 2:.1f}) and a look "
                "at its coarse grid's valleys"
                if searches is not None else "")
    print(f"   roll steps per position: mean {sol.iterations.mean():.2f}, "
          f"max {sol.iterations.max()}{searched}; height takes {th / total * 100:.0f} % of the time "
          f"({pts / n:.0f} points per position); with a height as fast as NdBSpline: "
          f"{n / (total - th + pts * per_point):.0f} positions/s")


def heights(quick):
    rng = np.random.default_rng(1)
    n = 20_000 if quick else 100_000
    track, sections = ss.demo.load()
    incoming, outgoing = ss.demo.load_end_profiles()
    surf = ss.SwitchSurface(track.right, sections, incoming=incoming, outgoing=outgoing)
    S, y = points_on_rail(surf, n, rng)
    t_h, t_b = best_interleaved([lambda: surf.height(S, y, gradient=True),
                                 ndbspline_like(surf.n_sections, 600, S.size, rng)], 3 if quick else 5)
    print(f"3. thesis-mode height(gradient=True) on the demo switch: {t_h / S.size * 1e6:.2f} us/point, "
          f"{t_h / t_b:.2f} x NdBSpline value+gradient")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    print(machine())
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.SwitchSurfWarning)
        table(args.quick)
        heights(args.quick)


if __name__ == "__main__":
    main()
