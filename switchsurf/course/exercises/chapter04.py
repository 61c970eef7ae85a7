"""Exercises of chapter 4, segments: where z'' changes sign (thesis ch. 2.5).

On the demo switch's section at S = 14.5 m, whose z'' flickers across zero:
every sign change located from z'' at the nodes, the two breakpoints that
bound segment II once the narrow runs are merged (harder), and the
turn of the tangent across that segment — the pattern rule's evidence.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from ...segments import sign_changes
from ..demo import load_sections
from .base import Exercise, array, number

#: The section the exercises use: index into ``demo.load_sections()`` and its S (m).
SECTION = 5
SECTION_S = 14.5


@lru_cache(maxsize=None)
def _section():
    return load_sections()[SECTION]


@lru_cache(maxsize=None)
def _raw():
    sec = _section()
    return tuple(1000 * sign_changes(sec.pp, sec.y[0], sec.y[-1]))


def _changes(answer):
    return array("4.1", answer, _raw(), 1e-6, unit="mm", shape=(len(_raw()),),
                 what="a 1-d array of every y where z'' changes sign",
                 shape_hint="not every sign change, or one too many: on each node interval where z'' has "
                            "opposite signs at the two ends there is exactly one, and none elsewhere",
                 hint="on an interval [y_i, y_i+1] where z'' goes from a to b with a·b < 0 the root is "
                      "y_i + (y_i+1 − y_i)·a/(a − b); in mm, in increasing order",
                 mistakes=((np.asarray(_raw()) / 1000, "those are metres; the task asks for mm"),))


@lru_cache(maxsize=None)
def _valley():
    return tuple(1000 * np.sort(_section().segment_ends(1)))


def _breakpoints(answer):
    raw = _raw()
    return array("4.2", answer, _valley(), 1e-3, unit="mm", what="the two ends (low, high) of segment II",
                 hint="list the runs of one sign of z'' between the sign changes with their widths and the "
                      "turn of θ = arctan z' across each; merge the narrow one that turns least first, then "
                      "look again",
                 mistakes=(((raw[0], raw[1]), "the runs narrower than 1 mm just beyond the second sign change "
                                              "are merged too, one at a time"),
                           ((raw[0], raw[3]), "merge the narrow run whose tangent turns least first, not the "
                                              "narrowest"),
                           (np.asarray(_valley()) / 1000, "those are metres; the task asks for mm")))


@lru_cache(maxsize=None)
def _turn():
    sec = _section()
    low, high = np.sort(sec.segment_ends(1))
    return float(math.atan(sec(high, nu=1)) - math.atan(sec(low, nu=1)))


def _evidence(answer):
    want = _turn()
    return number("4.3", answer, want, 1e-6, unit="rad", what="one angle",
                  hint="θ(y) = arctan z'(y) from the spline's first derivative, at the two ends of segment "
                       "II (in metres), high end minus low end",
                  mistakes=((-want, "the sign: z'' > 0 in the valley, so θ increases with y"),
                            (math.degrees(want), "that is in degrees; the task asks for radians")))


EXERCISES = (
    Exercise("4.1", "Every sign change of z''", "Locate every sign change of z'' on the section at "
             "S = 14.5 m from z'' at its nodes (z'' is linear between nodes).", _changes, "1e-6 mm"),
    Exercise("4.2", "The breakpoints of segment II", "Merge the runs of z'' narrower than 1 mm, the one whose "
             "tangent turns least first, and give the two ends of the valley, segment II.", _breakpoints,
             "1e-3 mm", harder=True),
    Exercise("4.3", "The evidence of the valley", "The turn of the tangent angle θ = arctan z' across "
             "segment II of the same section.", _evidence, "1e-6 rad"),
)
