"""Exercises of chapter 6, the switch surface (thesis ch. 3.4).

On the demo switch's surface (the demo sections along the right rail, the
notebook's ``surface``) the student computes a unit normal by finite
differences of ``surface.point``, the crease angle between two segments at
their join, and finds by a root finder where on the surface a lateral place
lies — the lookup behind ``surface.height``. The data each task gives are the
constants below; the notebook's task cells quote them.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from .base import Exercise, all_of, array, integer, is_unanswered, not_answered, number, wrong

#: 6.1: (segment, t, S in m) of the point whose normal is asked for.
NORMAL_AT = (0, 0.5, 15.0)
#: 6.2: S (m) of the crease asked for, on the join of segments I and II (between two sections).
CREASE_S = 10.0
#: 6.3: (S, y) in m of the lateral place to find on the surface.
PLACE = (15.0, 0.0)


@lru_cache(maxsize=1)
def demo_surface():
    """The notebook's surface: the demo sections along the right rail, every option at its default.

    Returns
    -------
    SwitchSurface
        ``SwitchSurface(track.right, sections)`` of :func:`switchsurf.demo.load`.
    """
    from ...surfaces.thesis import SwitchSurface
    from ..demo import load

    track, sections = load()
    return SwitchSurface(track.right, sections)


@lru_cache(maxsize=None)
def _normal():
    return tuple(demo_surface().normal(*NORMAL_AT))


@lru_cache(maxsize=None)
def _crease():
    surf = demo_surface()
    a, b = surf.normal(0, 1.0, CREASE_S), surf.normal(1, 0.0, CREASE_S)
    return float(np.arctan2(np.linalg.norm(np.cross(a, b)), a @ b))


@lru_cache(maxsize=None)
def _place():
    segment, t = demo_surface().locate(*PLACE)
    return int(segment), float(t)


def _judge_normal(answer):
    n = np.asarray(_normal())
    if not is_unanswered(answer):
        values = np.asarray(answer, dtype=float) if _is_real_vector(answer) else None
        if values is not None and values.shape == (3,) and abs(np.linalg.norm(values) - 1.0) > 1e-3:
            return wrong("6.1", "the normal asked for is a unit vector: divide r_t × r_S by its length")
    frame = demo_surface().curve.frame(NORMAL_AT[2])
    return array("6.1", answer, n, 1e-6, what="a unit vector (x, y, z), global",
                 hint="take central differences of surface.point in t and in S (steps of about 1e-5), "
                      "then the cross product of the two tangents, normalised",
                 mistakes=((-n, "that normal points into the rail: flip its sign so that it points out of "
                                "the material (upwards on the running surface)"),
                           (frame.T @ n, "that is the normal in the track frame (Aᵀn); the task asks for it "
                                         "in the global frame, as surface.point gives points")))


def _is_real_vector(answer):
    """Whether numpy reads ``answer`` as real numbers (the helpers judge every other case)."""
    if isinstance(answer, (str, bytes, bool, dict, set)) or answer is None:
        return False
    try:
        return np.asarray(answer).dtype.kind in "iuf"
    except (TypeError, ValueError):
        return False


def _judge_crease(answer):
    angle = _crease()
    return number("6.2", answer, angle, 1e-6, unit="rad", what="one angle",
                  hint="the angle between the unit normals of segment I at t = 1 and segment II at t = 0, "
                       "both at the S given: arccos of their dot product (or arctan2 of |a × b| and a·b)",
                  mistakes=((np.degrees(angle), "the angle is wanted in radians, not degrees"),
                            (np.pi - angle, "that is π minus the crease: both normals must point out of the "
                                            "material before you compare them")))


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
    Exercise("6.1", "A normal by finite differences", "Compute the unit normal of segment I at t = 0.5, "
             "S = 15 m from central differences of surface.point (r_t × r_S, normalised, pointing out of "
             "the rail).", _judge_normal, "1e-6 in every component"),
    Exercise("6.2", "A crease between two segments", "Compute the angle between the normals of segments I "
             "and II on their join at S = 10 m, between two sections.", _judge_crease, "1e-6 rad"),
    Exercise("6.3", "Where a lateral place lies", "Find the segment and the t at which the surface passes "
             "through y = 0 at S = 15 m, by a root finder on surface.local_point (the lookup behind "
             "surface.height).", _judge_place, "t to 1e-6, the segment exactly"),
)
