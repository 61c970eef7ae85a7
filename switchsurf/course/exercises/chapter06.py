"""Exercises of chapter 6, the switch surface (thesis ch. 3.4).

On the demo switch's surface (the demo sections along the right rail, the
notebook's ``surface``) the student computes the crease angle between two
segments at their join, finds where along the join it is largest, and finds
by a root finder where on the surface a lateral place lies — the lookup
behind ``surface.height``. The data each task gives are the
constants below; the notebook's task cells quote them.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from .base import Exercise, all_of, integer, is_unanswered, not_answered, number, wrong

#: 6.1: S (m) of the crease asked for, on the join of segments I and II (between two sections).
CREASE_S = 10.0
#: 6.2: the stretch of S (m) between two sections where the largest crease of the join I|II is sought.
CREASE_BETWEEN = (21.5, 26.0)
#: 6.3: (S, y) in m of the lateral place to find on the surface.
PLACE = (15.0, 0.0)


@lru_cache(maxsize=1)
def demo_surface():
    """The notebook's surface: the demo sections along the right rail, every option at its default.

    Returns
    -------
    SwitchSurface
        ``SwitchSurface(track.right, sections)`` of ``switchsurf.demo.load()``.
    """
    from ...surfaces.thesis import SwitchSurface
    from ..demo import load

    track, sections = load()
    return SwitchSurface(track.right, sections)


@lru_cache(maxsize=None)
def _crease():
    return float(crease_angle(CREASE_S))


def crease_angle(S):
    """Angle (rad) between the normals of segments I and II on their join, at S.

    Parameters
    ----------
    S : float or array_like
        Track position(s) (m) on the demo surface.

    Returns
    -------
    ndarray
        The angle, of S's shape: arctan2(|a × b|, a·b) of the unit normals a
        (segment I at t = 1) and b (segment II at t = 0).
    """
    surf = demo_surface()
    a, b = surf.normal(0, 1.0, S), surf.normal(1, 0.0, S)
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.einsum("...i,...i", a, b))


@lru_cache(maxsize=None)
def _largest_crease():
    from scipy.optimize import minimize_scalar

    S = np.linspace(*CREASE_BETWEEN, 451)
    k = int(np.argmax(crease_angle(S)))
    best = minimize_scalar(lambda v: -float(crease_angle(v)), bounds=(S[k - 1], S[k + 1]), method="bounded",
                           options={"xatol": 1e-7})
    return float(best.x)


@lru_cache(maxsize=None)
def _place():
    segment, t = demo_surface().locate(*PLACE)
    return int(segment), float(t)


def _judge_crease(answer):
    angle = _crease()
    return number("6.1", answer, angle, 1e-6, unit="rad", what="one angle",
                  hint="the angle between the unit normals of segment I at t = 1 and segment II at t = 0, "
                       "both at the S given: arccos of their dot product (or arctan2 of |a × b| and a·b)",
                  mistakes=((np.degrees(angle), "the angle is wanted in radians, not degrees"),
                            (np.pi - angle, "that is π minus the crease: both normals must point out of the "
                                            "material before you compare them")))


def _judge_largest(answer):
    lo, hi = CREASE_BETWEEN
    return number("6.2", answer, _largest_crease(), 0.01, unit="m", what="one track position S",
                  hint=f"sample the crease of 6.1 finely (every few mm) over S from {lo:g} to {hi:g} m and take the "
                       "S of the largest; np.argmax gives its index",
                  mistakes=((lo, "at a section the crease vanishes: the largest lies between the sections"),
                            (hi, "at a section the crease vanishes: the largest lies between the sections")))


def _judge_place(answer):
    segment, t = _place()
    if is_unanswered(answer):
        return not_answered("6.3")
    if not isinstance(answer, (tuple, list)) or len(answer) != 2:
        return wrong("6.3", "the answer is a pair (segment, t): the segment number from 0 and the t in "
                            "[0, 1] within it")
    return all_of("6.3", (
        integer("6.3", answer[0], segment, what="the segment number (0, 1 or 2)",
                hint="the segment is the one whose y range at this S holds the y given: look at "
                     "surface.local_point(j, [0, 1], S) for each j"),
        number("6.3", answer[1], t, 1e-6, what="the t within the segment",
               hint="solve surface.local_point(segment, t, S)[0] = y for t in [0, 1], e.g. with "
                    "scipy.optimize.brentq"),
    ))


EXERCISES = (
    Exercise("6.1", "A crease between two segments", "Compute the angle between the normals of segments I "
             "and II on their join at S = 10 m, between two sections.", _judge_crease, "1e-6 rad"),
    Exercise("6.2", "Where the crease is largest", "Find the S between the sections at 21.5 and 26 m where "
             "the crease on the join of segments I and II is largest.", _judge_largest, "1 cm"),
    Exercise("6.3", "Where a lateral place lies", "Find the segment and the t at which the surface passes "
             "through y = 0 at S = 15 m, by a root finder on surface.local_point (the lookup behind "
             "surface.height).", _judge_place, "t to 1e-6, the segment exactly"),
)
