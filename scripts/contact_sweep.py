"""first_touch against the brute force over every rail × wheel of the shared measured set: the full sweep.

Run ``python scripts/contact_sweep.py`` (``--step 0.5`` for every 0.5 mm,
``--cache FILE`` to keep the brute-force results between runs: they take
most of the time and do not depend on the search).

Every rail (``avg_HR.BAN``, ``rail_left_iter288.ban``, ``guard_rail_test.ban``
read with ``mirror_z=True``; ``site_b_hr.prr``, ``circ_r300.prr``) × every
wheel (``Car7216_0001r.whl``, ``Car7358_0001r.whl``, ``avg_wheel.whl``,
``whl_left_iter288.whl``, ``worn_high_mileage.prw``), as prismatic parts-mode
surfaces, at lateral shifts y = −16 .. +8 mm from the place where the
wheel's flange is 8 mm from the rail's gauge point (flange contact for y
below about −8 mm), each with no rotation and with two rolls and yaws
(``tests/test_contact_measured.py`` builds the geometry).

Printed per rail, per rotation and in all: positions, how many have dz of
first_touch within 0.1 µm and 1 µm of the brute force's, how many miss by
more than 10 µm and 100 µm, the positions where a contact of the brute force
at least 5 µm deep (and within ``near``) is not listed, and first_touch's
time per position (ms, mean and worst; the brute force is not timed).
"""

from __future__ import annotations

import argparse
import pathlib
import pickle
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests"))

import test_contact_measured as tm                      # noqa: E402  (the geometry lives with its tests)
from switchsurf.contact import first_touch               # noqa: E402
from switchsurf.contact.brute import first_touch_brute, valley_depths  # noqa: E402

NEAR = 0.0005


def brute_results(cases, ys, cache):
    """{(rail, wheel, y_mm, r): (dz, [(s_wheel, gap, depth)])} of the brute force, read from and kept in cache."""
    done = {}
    if cache and cache.is_file():
        done = pickle.loads(cache.read_bytes())
    todo = [(rail, wheel, y, r) for rail, wheel in cases for y in ys for r in range(len(tm.ROTATIONS))
            if (rail, wheel, y, r) not in done]
    t0 = time.perf_counter()
    geo = {}
    for n, (rail, wheel, y, r) in enumerate(todo):
        if (rail, wheel) not in geo:
            geo = {(rail, wheel): tm.case(rail, wheel)}
        surf, w, y0 = geo[rail, wheel]
        roll, yaw = tm.ROTATIONS[r]
        b = first_touch_brute(surf, w, tm.S0, y0 + y / 1000, roll=roll, yaw=yaw,
                              pivot_y=0.75 - y0 if (roll or yaw) else None, near=NEAR)
        d = valley_depths(surf, w, b)
        done[rail, wheel, y, r] = (b.dz, [(c.s_wheel, c.gap, float(dd)) for c, dd in zip(b.contacts, d)])
        if cache and (n % 50 == 49 or n == len(todo) - 1):
            cache.write_bytes(pickle.dumps(done))
        if n % 100 == 99:
            print(f"   brute force: {n + 1} of {len(todo)} in {time.perf_counter() - t0:.0f} s", file=sys.stderr)
    return done


def sweep(cases, ys, brute):
    """One row per position: (rail, wheel, y, r, dz error (m), missing deep contacts, search time (s))."""
    rows = []
    for rail, wheel in cases:
        surf, w, y0 = tm.case(rail, wheel)
        first_touch(surf, w, tm.S0, y0)                  # the surface's lookup tables, once
        for y in ys:
            for r, (roll, yaw) in enumerate(tm.ROTATIONS):
                t0 = time.perf_counter()
                f = first_touch(surf, w, tm.S0, y0 + y / 1000, roll=roll, yaw=yaw,
                                pivot_y=0.75 - y0 if (roll or yaw) else None, near=NEAR)
                dt = time.perf_counter() - t0
                dz, contacts = brute[rail, wheel, y, r]
                missing = sum(1 for s, gap, depth in contacts if depth >= tm.DEEP and gap <= NEAR - 1e-6
                              and not any(abs(c.s_wheel - s) < 5e-4 and abs(c.gap - gap) < 1e-6
                                          for c in f.contacts))
                rows.append((rail, wheel, y, r, f.dz - dz, missing, dt))
    return rows


def table(rows):
    """Print the counts per rail, per rotation, per zone of y and in all."""
    def line(name, sel):
        e = np.array([abs(q[4]) for q in sel])
        m = sum(1 for q in sel if q[5])
        t = np.array([q[6] for q in sel]) * 1e3
        print(f"{name:34s} {e.size:6d} {np.sum(e <= 1e-7):7d} {np.sum(e <= 1e-6):6d} {np.sum(e > 1e-5):6d} "
              f"{np.sum(e > 1e-4):6d} {m:8d} {t.mean():7.1f} {t.max():7.1f} {e.max() * 1e6:10.3f}")

    print(f"{'':34s} {'pos':>6s} {'<=0.1um':>7s} {'<=1um':>6s} {'>10um':>6s} {'>100um':>6s} {'missing2':>8s} "
          f"{'ms mean':>7s} {'ms max':>7s} {'worst um':>10s}")
    for rail in sorted({q[0] for q in rows}, key=list(tm.RAILS).index):
        line(rail, [q for q in rows if q[0] == rail])
    for r, rot in enumerate(tm.ROTATIONS):
        line(f"roll, yaw = {rot[0]:g}, {rot[1]:g}", [q for q in rows if q[3] == r])
    line("flange side, y <= -8.5 mm", [q for q in rows if q[2] <= -8.5])
    line("y > -8.5 mm", [q for q in rows if q[2] > -8.5])
    line("all", rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--step", type=float, default=1.0, help="spacing of the lateral shifts (mm)")
    ap.add_argument("--cache", type=pathlib.Path, default=None, help="file keeping the brute-force results")
    ap.add_argument("--worst", type=int, default=10, help="print this many worst positions")
    ap.add_argument("--rails", default=",".join(tm.RAILS), help="the rails, comma-separated (default: all)")
    args = ap.parse_args()
    ys = [float(v) for v in np.round(np.arange(-16.0, 8.0 + args.step / 2, args.step), 6)]
    cases = [(rail, wheel) for rail in args.rails.split(",") for wheel in tm.WHEELS]
    brute = brute_results(cases, ys, args.cache)
    rows = sweep(cases, ys, brute)
    table(rows)
    print("\nworst positions (rail, wheel, y mm, rotation, dz error um, missing contacts):")
    for q in sorted(rows, key=lambda q: -abs(q[4]))[:args.worst]:
        print(f"   {q[0]:22s} {q[1]:22s} {q[2]:6.1f} {q[3]} {q[4] * 1e6:10.3f} {q[5]}")
    for q in [q for q in rows if q[5]][:args.worst]:
        print(f"   missing: {q[0]:22s} {q[1]:22s} {q[2]:6.1f} {q[3]} {q[5]}")


if __name__ == "__main__":
    main()
