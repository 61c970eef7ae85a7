"""Segmentation by a curvature-sign pattern on measured-like profiles: accuracy and speed.

Run ``python benchmarks/bench_pattern.py`` (``--runs N`` noise draws per case,
default 25; ``--quick`` for 3). Prints:

1. Speed: :func:`switchsurf.pattern.segment_by_pattern` on the 323-point
   demo section (S = 26 m, 10 µm noise), against the thesis rule in the same
   run — ``ProfileSection(S, y, z).breakpoints``, the cubic spline and the
   sign changes of its z'' — on the same points (where noise gives it dozens
   of runs to merge) and on the noise-free ones. Goal: under 0.2 s.
2. The demo switch's eight sections (``switchsurf/data/demo_switch.csv``)
   with Gaussian noise in z (the model of ``make_demo_switch.py --noise``),
   1 % of the points displaced by ±0.2 mm, or a 3 mm stretch of points
   removed at least 3 mm from every breakpoint, each drawn ``--runs`` times:
   how often the pattern (−1, +1, −1) comes out with every segment supported
   (no error at the default ``min_turn``), and the distance in the (y, z)
   plane of the found breakpoints from the generator's noise-free ones
   (``demo_switch_breakpoints.csv``). Goals: 100 % of runs; 10 µm (and 10 µm
   with spikes or a gap): 95th percentile <= 0.5 mm, max <= 1.0 mm; 20 µm:
   <= 0.75 mm and <= 1.5 mm. The thesis rule's segment counts on the same
   noisy data are shown beside.
3. Plain 60E1 and 54E1 heads (:func:`switchsurf.rail_head`; upright, 1:40,
   1:20; right and left rails; points in either direction) asked for
   (−1, +1, −1), exact, with 10 or 20 µm noise, with spikes: how often the
   missing valley is reported (``SegmentationError``). Goal: >= 99 %.
   With the evidence of the forced valley beside the real valleys'
   evidence, the two distributions the default ``min_turn`` separates.
"""

from __future__ import annotations

import argparse
import pathlib

import numpy as np

import switchsurf as ss
from _timing import best_interleaved, machine
from switchsurf.pattern import DEFAULT_MIN_TURN, segment_by_pattern

DATA = pathlib.Path(ss.__file__).resolve().parent / "data"
PATTERN = (-1, 1, -1)
SPIKE, SPIKE_SHARE, GAP = 0.2e-3, 0.01, 3e-3

CASES = {                      # name: (noise in z (m), spikes, gap)
    "10 um": (10e-6, False, False),
    "20 um": (20e-6, False, False),
    "10 um + spikes": (10e-6, True, False),
    "10 um + gap": (10e-6, False, True),
    "20 um + spikes + gap": (20e-6, True, True),
}
GOALS = {"10 um": (0.5, 1.0), "20 um": (0.75, 1.5), "10 um + spikes": (0.5, 1.0), "10 um + gap": (0.5, 1.0)}


def demo_truth():
    """[(section, (4, 2) noise-free breakpoints (y, z) in m)] of the demo switch."""
    truth = ss.demo.load_true_breakpoints()
    return [(sec, truth[sec.label].points) for sec in ss.read_profiles(DATA / "demo_switch.csv")]


def corrupt(y, z, truth, rng, noise, spikes, gap):
    """Noisy copy of a section's points: Gaussian z noise, spikes, a gap away from the breakpoints."""
    z = z + noise * rng.standard_normal(z.size)
    if spikes:
        k = max(1, round(SPIKE_SHARE * z.size))
        idx = rng.choice(z.size, k, replace=False)
        z[idx] += SPIKE * rng.choice([-1.0, 1.0], k)
    if gap:
        s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
        sb = np.interp(truth[1:-1, 0], y, s)
        centres = np.linspace(GAP, s[-1] - GAP, 2000)
        allowed = centres[np.all(np.abs(centres[:, None] - sb[None, :]) > 1.5 * GAP, axis=1)]
        c = rng.choice(allowed)
        keep = np.abs(s - c) > GAP / 2
        y, z = y[keep], z[keep]
    return y, z


def demo_statistics(runs):
    truth = demo_truth()
    rows = {}
    for case, (noise, spikes, gap) in CASES.items():
        rng = np.random.default_rng(12345)
        errors, ok, total, evidence, thesis_counts = [], 0, 0, [], []
        for run in range(runs):
            for sec, pts in truth:
                y, z = corrupt(sec.y.copy(), np.asarray(sec.z).copy(), pts, rng, noise, spikes, gap)
                total += 1
                # force=True returns what would otherwise be refused; weak lists the refused segments
                seg = segment_by_pattern(y, z, PATTERN, force=True)
                if seg.weak.size == 0 and list(seg.segment_signs) == list(PATTERN):
                    ok += 1
                found = np.stack([seg.breakpoints_y, seg.breakpoints_z], axis=1)[1:-1]
                errors.append(np.hypot(*(found - pts[1:-1]).T))
                evidence.append(seg.evidence[1])
                if run < 2:                     # the thesis rule is slow on noise; a sample suffices
                    thesis_counts.append(ss.ProfileSection(sec.S, y, z).n_segments)
        errors = 1000 * np.concatenate(errors)
        rows[case] = dict(ok=ok, total=total, p95=np.percentile(errors, 95), max=errors.max(),
                          p50=np.median(errors), evidence=np.array(evidence),
                          thesis=(int(np.min(thesis_counts)), int(np.median(thesis_counts)),
                                  int(np.max(thesis_counts))))
    return rows


def plain_statistics(runs):
    cases = {"exact": (0.0, False), "10 um": (10e-6, False), "20 um": (20e-6, False),
             "10 um + spikes": (10e-6, True), "20 um + spikes": (20e-6, True)}
    rows = {}
    for case, (noise, spikes) in cases.items():
        rng = np.random.default_rng(54321)
        refused, total, evidence = 0, 0, []
        for name in ("60E1", "54E1"):
            for inclination in (0.0, 1 / 40, 1 / 20):
                for side in ("right", "left"):
                    y0, z0 = ss.rail_head(name, inclination, side)
                    for _ in range(runs if noise or spikes else 1):
                        y, z = y0.copy(), z0 + noise * rng.standard_normal(z0.size)
                        if spikes:
                            k = max(1, round(SPIKE_SHARE * z.size))
                            idx = rng.choice(z.size, k, replace=False)
                            z[idx] += SPIKE * rng.choice([-1.0, 1.0], k)
                        if rng.random() < 0.5:
                            y, z = y[::-1], z[::-1]
                        total += 1
                        seg = segment_by_pattern(y, z, PATTERN, force=True)
                        refused += seg.weak.size > 0    # without force: SegmentationError
                        evidence.append(seg.evidence[1])
        rows[case] = dict(refused=refused, total=total, evidence=np.array(evidence))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=25, help="noise draws per case")
    ap.add_argument("--quick", action="store_true", help="3 draws per case and fewer timing repetitions")
    args = ap.parse_args()
    runs = 3 if args.quick else args.runs
    repeat = 3 if args.quick else 7
    print(machine())

    truth = demo_truth()
    sec, pts = truth[-1]
    rng = np.random.default_rng(1)
    clean = np.asarray(sec.z)
    y, z = sec.y, clean + 10e-6 * rng.standard_normal(sec.y.size)
    t_pattern, t_thesis, t_thesis_clean = best_interleaved(
        [lambda: segment_by_pattern(y, z, PATTERN), lambda: ss.ProfileSection(sec.S, y, z).breakpoints,
         lambda: ss.ProfileSection(sec.S, y, clean).breakpoints], repeat)
    print(f"\n1. speed, section {sec.label} (S = {sec.S:g} m, {y.size} points, 10 um noise): "
          f"segment_by_pattern {1000 * t_pattern:.1f} ms; goal under 200 ms -> "
          f"{'met' if t_pattern < 0.2 else 'NOT met'}")
    print(f"   baseline thesis rule (cubic spline, sign changes of z'', run merging) on the same points: "
          f"{1000 * t_thesis:.2f} ms; ratio pattern / thesis rule = {t_pattern / t_thesis:.2f}")
    print(f"   thesis rule on the noise-free points (3 runs to merge, its usual case): "
          f"{1000 * t_thesis_clean:.2f} ms; ratio = {t_pattern / t_thesis_clean:.1f}")

    rows = demo_statistics(runs)
    print(f"\n2. demo switch, 8 sections x {runs} draws per case; breakpoint distance from the noise-free "
          "truth in the (y, z) plane")
    for case, r in rows.items():
        goal = GOALS.get(case)
        verdict = ""
        if goal:
            met = r["ok"] == r["total"] and r["p95"] <= goal[0] and r["max"] <= goal[1]
            verdict = f"; goal 100 %, p95 <= {goal[0]}, max <= {goal[1]} -> {'met' if met else 'NOT met'}"
        print(f"   {case:21s} pattern (-1, +1, -1) supported in {r['ok']}/{r['total']} runs; "
              f"median {r['p50']:.3f}, p95 {r['p95']:.3f}, max {r['max']:.3f} mm{verdict}")
        print(f"   {'':21s} valley evidence min {r['evidence'].min():.2f} rad; thesis rule's segment "
              f"count min/median/max {r['thesis'][0]}/{r['thesis'][1]}/{r['thesis'][2]} (should be 3; "
              "first 2 draws)")

    plain = plain_statistics(runs)
    print(f"\n3. plain 60E1/54E1 heads asked for (-1, +1, -1), 12 layouts x {runs} draws per noisy case; "
          f"min_turn = {DEFAULT_MIN_TURN} rad")
    for case, r in plain.items():
        share = r["refused"] / r["total"]
        ev = r["evidence"]
        print(f"   {case:15s} no valley reported in {r['refused']}/{r['total']} runs ({100 * share:.1f} %); "
              f"goal >= 99 % -> {'met' if share >= 0.99 else 'NOT met'}; forced valley's evidence "
              f"p99 {np.percentile(ev, 99):.3f}, max {ev.max():.3f} rad")
    real = np.concatenate([r["evidence"] for r in rows.values()])
    fake = np.concatenate([r["evidence"] for r in plain.values()])
    print(f"   real valleys (all cases above): evidence min {real.min():.3f} rad; forced valleys on plain "
          f"heads: max {fake.max():.3f} rad")


if __name__ == "__main__":
    main()
