"""Exercises of chapter 3, profile sections and their splines (thesis ch. 2.3–2.4).

A natural cubic spline through a few given nodes, the overshoot of a cubic
spline at a step, and a radius of curvature of the 60E1 head read from its
spline and compared with the published arc.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ...profile import ProfileSection
from ...railhead import rail_head
from ...splines import make_spline
from .base import Exercise, number

#: 3.1: the nodes (mm) of a small profile, and the y (mm) where its natural cubic spline is wanted.
NODES_Y = (0.0, 2.0, 5.0, 6.0, 9.0)
NODES_Z = (0.0, 0.4, 0.3, -0.2, -1.5)
NATURAL_AT = 3.5
#: 3.2: a step (mm): z = 0 on the first four nodes, 1 on the last four, nodes 1 mm apart.
STEP_Y = tuple(float(i) for i in range(8))
STEP_Z = (0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0)
#: 3.3: y (mm) on the 60E1 head inclined 1:40 (right rail) where the radius is wanted.
RADIUS_AT = 18.0


def _natural(answer):
    want = float(make_spline(NODES_Y, NODES_Z, "cubic-natural")(NATURAL_AT))
    not_a_knot = float(make_spline(NODES_Y, NODES_Z, "cubic")(NATURAL_AT))
    linear = float(np.interp(NATURAL_AT, NODES_Y, NODES_Z))
    return number("3.1", answer, want, 1e-9, unit="mm", what="one height z",
                  hint="a natural cubic spline has z'' = 0 at both ends: solve the tridiagonal system for "
                       "z'' at the inner nodes (or use scipy's CubicSpline with bc_type='natural')",
                  mistakes=((not_a_knot, "that is the not-a-knot spline (scipy's default); the task asks for "
                                         "natural ends, z'' = 0"),
                            (linear, "that is the straight line between the two nodes; a cubic spline bends")))


@lru_cache(maxsize=None)
def _overshoot():
    spline = make_spline(STEP_Y, STEP_Z, "cubic")
    turning = spline.derivative().roots(extrapolate=False)
    candidates = np.concatenate([turning, STEP_Y])
    return float(spline(candidates).max() - 1.0)


def _step(answer):
    return number("3.2", answer, _overshoot(), 1e-4, unit="mm", what="one height above 1 mm",
                  hint="evaluate the cubic (not-a-knot) spline on a fine grid over the whole range, take its "
                       "largest value and subtract the step's height 1 mm",
                  mistakes=((0.0, "pchip and linear splines do not overshoot; a cubic spline does"),))


@lru_cache(maxsize=None)
def _radius():
    y, z = rail_head("60E1", inclination=1 / 40, side="right")
    head = ProfileSection(0.0, y, z)
    at = RADIUS_AT / 1000
    dz, d2z = float(head(at, nu=1)), float(head(at, nu=2))
    return 1000 * (1 + dz ** 2) ** 1.5 / abs(d2z)


def _head(answer):
    want = _radius()
    return number("3.3", answer, want, 0.5, unit="mm", what="one radius",
                  hint="the radius is 1/|κ| with κ = z''/(1 + z'^2)^(3/2), z' and z'' from the spline's "
                       "derivatives (sec(y, nu=1), sec(y, nu=2)) at y in metres; then convert to mm",
                  mistakes=((want / 1000, "that is in metres; the task asks for mm"),
                            (1000 / want, "that is the curvature κ in 1/m, not the radius 1/κ in mm")))


EXERCISES = (
    Exercise("3.1", "A natural cubic spline by hand", "Fit the natural cubic spline (z'' = 0 at both ends) "
             "through five given nodes and evaluate it between two of them.", _natural, "1e-9 mm"),
    Exercise("3.2", "Overshoot at a step", "How far above a step's top does the cubic (not-a-knot) spline "
             "through it rise?", _step, "1e-4 mm"),
    Exercise("3.3", "A radius of the 60E1 head", "Read the radius of curvature of the 60E1 head (1:40) at "
             "y = 18 mm from its spline's z' and z'', and say which published arc it lies on.", _head,
             "0.5 mm"),
)
