"""Speed of the first-touch search on the UK crossing, against brute force run alongside.

Run ``python benchmarks/bench_contact.py`` (``--quick`` for fewer positions,
``--accuracy`` to print the closed-form and CONTACT comparisons and the
transfer positions too).

1. ``contact_scan`` (contact locus) of the S1002 wheel over
   ``uk_interrupt_v2.slcs`` (20 slices, 11 features, interruptions), at
   positions spread over the whole S range and lateral shifts of −3, 0 and
   +3 mm. Goal: >= 200 positions per second at 0.5 µm accuracy in dz.
2. Baseline: ``first_touch_brute`` — a 1 mm × 4 mm mesh of the wheel's
   lower surface for where to look, the envelope min_φ G on a 10 µm grid of
   profile points, each of its minima refined by derivative-free zooming
   grids — on a subset of the same positions, its zooms stopped at 20 µm
   (dz good to 0.5 µm as well); the two agree on every compared position
   (printed).
3. The share of the locus search's time spent in the surface's
   ``height(S, y, gradient=True)`` (timed from outside: :class:`TimedHeight`
   wraps the surface's ``height`` while the search runs, and clocks it), and what the search would reach with a faster native height: it
   needs the points per position printed, and runs at
   1 / (t_rest + points · t_height).

4. ``height(S, y, gradient=True)`` per point in both modes — parts mode on
   ``uk_interrupt_v2.slcs``, thesis mode on the complete demo switch —
   against scipy's ``NdBSpline`` value + both first derivatives of a cubic
   tensor spline of the same size, at 1e5 random points where there is rail.
   Goals: parts mode <= 4× the baseline, thesis mode <= 1.5× (its
   ``evaluate`` — point, tangents, normal — >= 2× faster than the baseline:
   ``bench_surface.py``).

5. ``first_touch`` on every rail × wheel of the shared measured set
   (``tests/test_contact_measured.py``: worn, noisy, undercut and z-up
   profiles, a guard rail), shifts −16 .. +8 mm, with and without roll and
   yaw: ms per position for single calls and for ``contact_scan``, against
   ``first_touch_brute`` (the 10 µm grid the tests hold it to). Goal:
   <= 20 ms per position. ``--measured`` runs this section only.

Timings are the best of interleaved repetitions (``_timing``), so a busy
machine slows the search and its baseline alike.
"""

from __future__ import annotations

import argparse
import pathlib
import sys
import time
import warnings

import numpy as np

import switchsurf as ss
from switchsurf.contact import contact_scan, first_touch, read_wheel
from switchsurf.contact.brute import first_touch_brute

from _timing import best_interleaved, machine, ndbspline_like, points_on_rail

DATA = pathlib.Path(ss.__file__).resolve().parent / "data" / "contact"


class TimedHeight:
    """Clocks a running surface's ``height`` (calls, points, seconds) while in a ``with`` block.

    The surface itself is searched (the contact search checks that it is a
    running surface); its ``height`` is wrapped on the instance, and
    restored on leaving the block.
    """

    def __init__(self, surface):
        self._surface = surface
        self.calls, self.points, self.seconds = 0, 0, 0.0

    def __enter__(self):
        inner = self._surface.height

        def height(S, y, **options):
            t0 = time.perf_counter()
            out = inner(S, y, **options)
            self.seconds += time.perf_counter() - t0
            self.calls += 1
            self.points += np.size(S)
            return out

        self._surface.height = height
        return self

    def __exit__(self, *exc):
        del self._surface.height
        return False


def load():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.SwitchSurfWarning)
        surf = ss.SwitchSurface.from_slices(DATA / "uk_interrupt_v2.slcs", profile_scale=1000.0)
    return surf, read_wheel(DATA / "MBench_S1002_v3.prw", nominal_radius=0.46)


def speed(quick):
    surf, wheel = load()
    lo, hi = surf.S_range
    n_S = 40 if quick else 134
    S = np.repeat(np.linspace(lo + 1e-3, hi - 1e-3, n_S), 3)
    y = np.tile([-0.003, 0.0, 0.003], n_S)
    n_brute = 6 if quick else 15
    pick = np.linspace(0, S.size - 1, n_brute).round().astype(int)
    repeat = 2 if quick else 3

    contact_scan(surf, wheel, S=S[:6], y=y[:6])              # build the surface's lookup tables once
    scan = {}

    def locus():
        scan["r"] = contact_scan(surf, wheel, S=S, y=y)

    def brute():
        scan["b"] = [first_touch_brute(surf, wheel, S[i], y[i], tol=2e-5) for i in pick]

    t_locus, t_brute = best_interleaved([locus, brute], repeat)
    rate, rate_b = S.size / t_locus, n_brute / t_brute
    with TimedHeight(surf) as timed:
        t0 = time.perf_counter()
        r = contact_scan(surf, wheel, S=S, y=y)
        t_again = time.perf_counter() - t0
    st = {"calls": timed.calls, "points": timed.points, "seconds": timed.seconds}
    diff = np.array([r.dz[i] - b.dz for i, b in zip(pick, scan["b"])])
    same_n = all(r.n_contacts[i] == b.n_contacts for i, b in zip(pick, scan["b"]))
    share = st["seconds"] / t_again
    pts = st["points"] / S.size
    t_h = st["seconds"] / st["points"]
    t_rest = (t_again - st["seconds"]) / S.size

    print(f"\n1. contact_scan, S1002 on uk_interrupt_v2.slcs, {S.size} positions (S over [{lo:.4f}, {hi:.4f}] m, "
          f"y = -3, 0, +3 mm): {t_locus:.3f} s -> {rate:.0f} positions/s; goal >= 200 -> "
          f"{'met' if rate >= 200 else 'NOT met'}")
    print(f"   contacts per position: {np.bincount(r.n_contacts).tolist()} (index = count)")
    print(f"2. baseline first_touch_brute (10 um envelope grid, zooms to 20 um), {n_brute} of the "
          f"positions: {t_brute / n_brute * 1e3:.1f} ms each -> {rate_b:.1f} positions/s; ratio locus / brute = "
          f"{rate / rate_b:.0f}")
    print(f"   dz locus - brute on those positions: max |diff| = {np.abs(diff).max() * 1e9:.2f} nm "
          f"(goal < 500 nm); same number of contacts: {same_n}")
    print(f"3. time in the surface's height: {share * 100:.0f} % ({st['points'] / 1e3:.1f}k points in "
          f"{st['calls']} calls, {t_h * 1e6:.2f} us per point, {pts:.0f} points per position); the rest of the search: "
          f"{t_rest * 1e6:.0f} us per position")
    for t_native in (2e-6, 1e-6, 0.25e-6):
        print(f"   with a native height+gradient at {t_native * 1e6:.2f} us per point: "
              f"~{1 / (t_rest + pts * t_native):.0f} positions/s")


def accuracy():
    """Closed-form and CONTACT comparisons (the tests assert them; this prints the numbers)."""
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests"))
    import test_contact as tc                                   # the closed forms live with their tests

    print("\naccuracy (first_touch against closed forms and CONTACT, errors)")
    rows = []
    for mode, build in sorted(tc.BUILDERS.items()):
        surf = build(tc.crown(0.3))
        cyl = ss.WheelProfile(np.linspace(-0.07, 0.07, 141), np.zeros(141), nominal_radius=tc.R0)
        cone = tc.cone_wheel(1 / 20)
        for roll, shift in ((0.02, 0.004), (-0.015, -0.003)):
            t = ss.first_touch(surf, cyl, 0.5, shift, roll=roll, pivot_y=tc.PIVOT)
            ys, zs = -0.3 * np.sin(roll), 0.3 * np.cos(roll) - 0.3
            dz = zs - tc.R0 + tc.R0 * np.cos(roll) - np.tan(roll) * (ys - shift - tc.PIVOT - tc.R0 * np.sin(roll))
            c = t.contacts[0]
            rows.append((mode, f"cylinder/crown roll {roll}", t.dz - dz,
                         max(abs(c.x - 0.5), abs(c.y - ys), abs(c.z - zs)), c.angle - roll))
        for roll, yaw, shift in ((0.01, 0.004, -0.002), (-0.008, -0.006, 0.003)):
            t = ss.first_touch(surf, cone, 0.5, shift, roll=roll, yaw=yaw, pivot_y=tc.PIVOT)
            dz, X, beta, _ = tc.cone_on_crown(0.5, shift, roll, yaw, 1 / 20, 0.3, tc.PIVOT)
            c = t.contacts[0]
            rows.append((mode, f"cone/crown roll {roll} yaw {yaw}", t.dz - dz,
                         np.abs(np.array([c.x, c.y, c.z]) - X).max(), c.angle - beta))
        prof = tc.flat()
        fs = (build(prof, rise=0.1) if mode == "parts"
              else build(prof, rise=0.1, breakpoints=[prof[0][0], prof[0][-1]]))
        t = ss.first_touch(fs, tc.barrel_wheel(0.2), 0.5, 0.0)
        x = 0.5 + tc.R0 * np.sin(np.arctan(0.1))
        c = t.contacts[0]
        rows.append((mode, "barrel/flat rising 1:10", t.dz - (0.05 + tc.R0 * (np.sqrt(1.01) - 1)),
                     max(abs(c.x - x), abs(c.y), abs(c.z - x / 10)), c.angle))
        y, z, joins = tc.two_crowns()
        ts = build((y, z)) if mode == "parts" else build((y, z), breakpoints=[y[0], joins[0], joins[1], y[-1]])
        t = ss.first_touch(ts, tc.barrel_wheel(0.5), 0.5, 0.001)
        dzs = [top - 0.08 - 0.5 + np.sqrt(0.58 ** 2 - (0.001 - cc) ** 2) for top, cc in ((0.0, -0.02), (-2e-4, 0.02))]
        Y = (0.08 * 0.001 + 0.5 * -0.02) / 0.58
        c = t.contacts[0]
        rows.append((mode, "two crowns (first contact)", t.dz - max(dzs),
                     max(abs(c.x - 0.5), abs(c.y - Y), abs(c.z - (np.sqrt(0.08 ** 2 - (Y + 0.02) ** 2) - 0.08))),
                     c.angle - np.arcsin((Y - 0.001) / 0.5)))
        rows.append((mode, "two crowns (second gap)", t.contacts[1].gap - abs(dzs[0] - dzs[1]), np.nan, np.nan))
    print(f"   {'mode':6s} {'case':34s} {'dz error (m)':>13s} {'point (m)':>10s} {'angle (rad)':>12s}")
    for mode, case, edz, ept, eang in rows:
        print(f"   {mode:6s} {case:34s} {edz:+13.1e} {ept:10.1e} {eang:+12.1e}")
    surf_c = tc.contact_surface("cross_nose.slcs")
    surf_w = tc.contact_surface("wing_rail.slcs")
    wheel = tc.s1002()
    tn = ss.first_touch(surf_c, wheel, 0.0)
    tw = ss.first_touch(surf_w, wheel, 0.1)
    zn = -2.1275 - 0.03368 / np.cos(0.0198)
    zw = 0.6589 - 0.03453 / np.cos(0.0774)
    print(f"   CONTACT cross_locus: dz {tn.dz * 1e3:.7f} mm, z0 = {zn:.7f} mm -> diff {(tn.dz + zn / 1e3) * 1e9:+.1f} nm;"
          f" contact {tn.contacts[0].x_wheel * 1e3:.3f} mm ahead (CONTACT's patch 45.758)")
    print(f"   CONTACT wing_locus:  dz {tw.dz * 1e3:.7f} mm, z0 = {zw:.7f} mm -> diff {(tw.dz + zw / 1e3) * 1e9:+.1f} nm")
    uk = tc.contact_surface("uk_crossing.slcs", longitudinal="not-a-knot")
    Y = np.array(sorted(tc.UK_Z0))
    sc = contact_scan(uk, wheel, S=0.239, y=-Y / 1000)
    d = sc.dz + np.array([tc.UK_Z0[v] for v in Y]) / 1000
    print(f"   CONTACT mbench_locus (8 shifts, z_cnt0 printed to 0.1 um): max |diff| {np.abs(d).max() * 1e9:.0f} nm")


def transfers():
    """Where the first contact jumps from one rail to the other, by bisection on which rail touches first."""
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests"))
    import test_contact as tc

    wheel = tc.s1002()

    def bisect(first_on_a, lo, hi, steps=40):
        for _ in range(steps):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if first_on_a(mid) else (lo, mid)
        return 0.5 * (lo + hi)

    print("\ntransfers (bisection of first_touch on which rail touches first)")
    uk = tc.contact_surface("uk_crossing.slcs", longitudinal="not-a-knot")
    y_t = bisect(lambda y: ss.first_touch(uk, wheel, 0.239, y).contacts[0].y < -0.01, -0.965e-3, -0.970e-3)
    t = ss.first_touch(uk, wheel, 0.239, y_t)
    print(f"   UK crossing, s = 239 mm, moving right: wing rail -> nose at y = {y_t * 1e3:.6f} mm "
          f"(CONTACT's Y_WS = {-y_t * 1e3:.6f} mm); contacts at y = "
          + ", ".join(f"{c.y * 1e3:.2f}" for c in t.contacts) + " mm")
    S_t = bisect(lambda S: ss.first_touch(uk, wheel, S, 0.0).contacts[0].y < -0.01, 0.240, 0.260)
    print(f"   UK crossing, y = 0, rolling on: wing rail -> nose at S = {S_t * 1e3:.4f} mm")
    track, sections = ss.demo.load()
    incoming, outgoing = ss.demo.load_end_profiles()
    demo = ss.SwitchSurface(track.right, sections, incoming=incoming, outgoing=outgoing)
    S_d = bisect(lambda S: ss.first_touch(demo, wheel, S, 0.0).contacts[0].y < -0.005, 15.0, 17.0)
    t = ss.first_touch(demo, wheel, S_d, 0.0)
    print(f"   complete demo switch (thesis mode, track.right), y = 0: stock rail -> blade at S = {S_d:.6f} m; contacts at "
          "y = " + ", ".join(f"{c.y * 1e3:.2f}" for c in t.contacts) + " mm")


def heights(quick):
    """Height with its gradient per point in both modes, against NdBSpline value + gradient."""
    rng = np.random.default_rng(0)
    n = 20_000 if quick else 100_000
    repeat = 3 if quick else 5
    parts, _ = load()
    track, sections = ss.demo.load()
    incoming, outgoing = ss.demo.load_end_profiles()
    thesis = ss.SwitchSurface(track.right, sections, incoming=incoming, outgoing=outgoing)
    print("\n4. height(S, y, gradient=True), points where there is rail:")
    for name, surf, n_S, n_v in (("parts mode, uk_interrupt_v2", parts, parts.n_sections, parts.n_points),
                                 ("thesis mode, complete demo switch", thesis, thesis.n_sections, 600)):
        S, y = points_on_rail(surf, n, rng)
        t_h, t_b = best_interleaved([lambda: surf.height(S, y, gradient=True),
                                     ndbspline_like(n_S, n_v, S.size, rng)], repeat)
        goal = "goal <= 4" if surf is parts else "goal <= 1.5"
        print(f"   {name}: {t_h / S.size * 1e6:.2f} us/point; NdBSpline value+gradient "
              f"{t_b / S.size * 1e6:.2f} us/point; ratio {t_h / t_b:.2f} {goal}")


def measured(quick):
    """5. first_touch on every measured rail × wheel (tests/test_contact_measured.py), against the brute force."""
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests"))
    import test_contact_measured as tm

    ys = [-0.012, 0.0] if quick else [-0.016, -0.008, 0.0, 0.008]
    cases = [(rail, wheel) for rail in tm.RAILS for wheel in tm.WHEELS]
    single, scanned, brute = [], [], []
    for rail, wheel in cases:
        surf, w, y0 = tm.case(rail, wheel)
        first_touch(surf, w, tm.S0, y0)                          # the surface's lookup tables, once
        for roll, yaw in tm.ROTATIONS:
            kw = dict(roll=roll, yaw=yaw, pivot_y=0.75 - y0 if (roll or yaw) else None)
            Y = y0 + np.array(ys)

            def one():
                for v in Y:
                    first_touch(surf, w, tm.S0, v, **kw)

            def scan():
                contact_scan(surf, w, S=tm.S0, y=Y, **kw)

            def slow():
                first_touch_brute(surf, w, tm.S0, Y[0], **kw)

            t1, t2, tb = best_interleaved([one, scan, slow], 1 if quick else 2)
            single.append(t1 / Y.size)
            scanned.append(t2 / Y.size)
            brute.append(tb)
    single, scanned, brute = (np.array(v) * 1e3 for v in (single, scanned, brute))
    print(f"\n5. first_touch on the measured set ({len(cases)} rail x wheel pairs x {len(tm.ROTATIONS)} rotations x "
          f"{len(ys)} shifts), ms per position:")
    print(f"   single first_touch calls: mean {single.mean():.1f}, median {np.median(single):.1f}, worst pair "
          f"{single.max():.1f}; goal <= 20 -> {'met' if single.mean() <= 20 else 'NOT met'} (mean)")
    print(f"   contact_scan over the shifts: mean {scanned.mean():.1f}, worst pair {scanned.max():.1f}")
    print(f"   baseline first_touch_brute (10 um grid): mean {brute.mean():.0f} ms; ratio brute / single "
          f"first_touch = {brute.mean() / single.mean():.0f}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--accuracy", action="store_true", help="also the closed-form, CONTACT and transfer numbers")
    ap.add_argument("--measured", action="store_true", help="only the measured profiles (section 5)")
    args = ap.parse_args()
    print(machine())
    if args.measured:
        measured(args.quick)
        return
    speed(args.quick)
    heights(args.quick)
    measured(args.quick)
    if args.accuracy:
        accuracy()
        transfers()


if __name__ == "__main__":
    main()
