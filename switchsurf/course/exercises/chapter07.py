"""Exercises of chapter 7, spline choices in numbers.

On the demo switch the student measures how far a longitudinal spline
overshoots its section values, finds which longitudinal kinds never do,
computes a principal curvature from second differences (harder), and places
a point by arc length along a section's outline instead of linearly in y.
The data each task gives are the constants below; the notebook's task cells
quote them.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from .base import Exercise, is_unanswered, not_answered, number, right, wrong
from .chapter06 import demo_surface

#: 7.1, 7.2: (segment, t) of the surface point followed along the track: the breakpoint I|II.
BREAKPOINT = (1, 0.0)
#: 7.2: the longitudinal kinds offered (every kind of switchsurf.SPLINE_KINDS that needs no λ).
LONGITUDINAL_KINDS = ("cubic", "cubic-natural", "cubic-clamped", "akima", "makima", "pchip", "linear")
#: 7.2: an excursion beyond the section values larger than this (m) counts as overshooting.
OVERSHOOT_LIMIT = 1e-7
#: 7.3: (segment, t, S in m) of the point whose curvature across the rail is asked for.
CURVATURE_AT = (0, 0.5, 15.0)
#: 7.4: t of the point of segment I, on the first section, placed by arc length.
ARC_T = 0.5


@lru_cache(maxsize=None)
def _surface(longitudinal):
    from ...surfaces.thesis import SwitchSurface
    from ..demo import load

    if longitudinal == "cubic":
        return demo_surface()
    track, sections = load()
    return SwitchSurface(track.right, sections, longitudinal=longitudinal)


def breakpoint_excursion(longitudinal, samples=4001):
    """Largest excursion (m) of the breakpoint I|II's z beyond its values on the two neighbouring sections.

    Parameters
    ----------
    longitudinal : str
        The longitudinal spline kind of the demo surface (a name of
        ``LONGITUDINAL_KINDS``).
    samples : int
        Positions sampled in each interval between neighbouring sections,
        both ends included.

    Returns
    -------
    float
        max over the intervals and their samples of how far z(t = 0 of segment II, S)
        leaves [min, max] of its two end values (m); 0 when it never does.
    """
    surf = _surface(longitudinal)
    worst = 0.0
    for a, b in zip(surf.S_sections[:-1], surf.S_sections[1:]):
        z = surf.local_point(*BREAKPOINT, np.linspace(a, b, samples))[:, 1]
        lo, hi = min(z[0], z[-1]), max(z[0], z[-1])
        worst = max(worst, float(z.max() - hi), float(lo - z.min()))
    return worst


@lru_cache(maxsize=None)
def _overshoot():
    return breakpoint_excursion("cubic")


@lru_cache(maxsize=None)
def _never_overshooting():
    return frozenset(k for k in LONGITUDINAL_KINDS if breakpoint_excursion(k, 801) <= OVERSHOOT_LIMIT)


@lru_cache(maxsize=None)
def _curvatures():
    return tuple(float(k) for k in demo_surface().principal_curvatures(*CURVATURE_AT)[0])


@lru_cache(maxsize=None)
def _arc_y():
    from ...surfaces.thesis import SwitchSurface
    from ..demo import load

    track, sections = load()
    arc = SwitchSurface(track.right, sections, parameterisation="arc-length")
    S = sections[0].S
    return float(arc.local_point(0, ARC_T, S)[0]), float(demo_surface().local_point(0, ARC_T, S)[0])


def _judge_overshoot(answer):
    over = _overshoot()
    return number("7.1", answer, over, 1e-6, unit="m", what="one length",
                  hint="between every pair of neighbouring sections sample z of surface.local_point(1, 0.0, S) "
                       "finely and take how far it leaves [min, max] of its two values on those sections; "
                       "the answer is the largest over all pairs",
                  mistakes=((1000 * over, "the length is wanted in metres, not millimetres"),))


def _judge_kinds(answer):
    if is_unanswered(answer):
        return not_answered("7.2")
    if isinstance(answer, str) or not isinstance(answer, (set, frozenset, list, tuple)):
        return wrong("7.2", "the answer is a set of names, e.g. {\"cubic\", \"akima\"}")
    if not all(isinstance(a, str) for a in answer):
        return wrong("7.2", "every item of the set is a kind's name, as a string")
    names = {a.strip().lower() for a in answer}
    unknown = sorted(names - set(LONGITUDINAL_KINDS))
    if unknown:
        return wrong("7.2", f"{', '.join(repr(u) for u in unknown)} is not one of the kinds offered: "
                            f"{', '.join(LONGITUDINAL_KINDS)}")
    if names == _never_overshooting():
        return right("7.2")
    return wrong("7.2", "build the surface with each longitudinal kind in turn and measure as in 7.1; a kind "
                        "overshoots if any interval between sections does, by more than 0.1 µm")


def _judge_curvature(answer):
    k, other = max(_curvatures(), key=abs), min(_curvatures(), key=abs)
    return number("7.3", answer, k, 0.01, unit="1/m", what="one curvature",
                  hint="from central differences of surface.point: r_t, r_S, r_tt, r_tS, r_SS; with the unit "
                       "normal n the forms E, F, G and L, M, N, then κ = H ± √(H² − K); a step of 1e-3 or "
                       "smaller in t and S",
                  mistakes=((-k, "the sign is the other way: κ follows the normal pointing out of the rail, "
                                 "so a convex crown has κ < 0"),
                            (other, "that is the other principal curvature, the one along the track; the "
                                    "one asked for is the larger in magnitude")))


def _judge_arc(answer):
    y, y_linear = _arc_y()
    return number("7.4", answer, y, 1e-6, unit="m", what="one lateral place y",
                  hint="integrate √(1 + z′(y)²) over segment I of the first section (sec(y, nu=1) is z′), "
                       "then find the y at which the length from the segment's start is t times the whole",
                  mistakes=((y_linear, "that is the point placed linearly in y (the thesis's rule); here t is "
                                       "the fraction of the segment's arc length along the outline"),))


EXERCISES = (
    Exercise("7.1", "How far a cubic overshoots", "Measure the largest excursion of the breakpoint I|II's "
             "height z beyond its values on the two neighbouring sections, for the default cubic "
             "longitudinal spline.", _judge_overshoot, "1 µm"),
    Exercise("7.2", "Which kinds never overshoot", "Find every longitudinal kind whose breakpoint I|II "
             "stays within its section values (to 0.1 µm) between every pair of sections.", _judge_kinds,
             "the exact set of names"),
    Exercise("7.3", "A principal curvature by finite differences", "Compute the principal curvature across "
             "the rail of segment I at t = 0.5, S = 15 m from second differences of surface.point and the "
             "two fundamental forms.", _judge_curvature, "0.01 1/m", harder=True),
    Exercise("7.4", "Placing t by arc length", "On the first section, find the y of the point t = 0.5 of "
             "segment I when t is placed by arc length along the outline, not linearly in y.", _judge_arc,
             "1 µm"),
)
