"""Exercises of chapter 5, node interpolation (thesis ch. 3.2–3.3).

On the demo switch: one node placed on one section by the y-linear rule,
the interpolated point between the sections from cubic splines in S, and
the surface's unit normal from central differences of its points (harder).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ...splines import make_spline
from ...surfaces import SwitchSurface
from ..demo import load
from .base import Exercise, array

#: 5.1: the section (index into ``demo.load()``'s sections), segment (0-based: 1 is II) and t.
NODE_SECTION, NODE_SEGMENT, NODE_T = 3, 1, 0.3
#: 5.2: the S (m) of the interpolated point of segment II at t = 0.3.
POINT_S = 13.0
#: 5.3: segment, t and S (m) of the normal.
NORMAL_AT = (2, 0.25, 16.5)


@lru_cache(maxsize=None)
def _demo():
    track, sections = load()
    return track, tuple(sections), SwitchSurface(track.right, sections)


def _node_on(sec, t):
    y_start, y_end = sec.segment_ends(NODE_SEGMENT)
    y = (1 - t) * y_start + t * y_end
    return np.array([y, float(sec(y))])


def _node(answer):
    sec = _demo()[1][NODE_SECTION]
    want = 1000 * _node_on(sec, NODE_T)
    return array("5.1", answer, want, 1e-6, unit="mm", what="one node (y, z)",
                 hint="y = (1 − t)·y_start + t·y_end with (y_start, y_end) = sec.segment_ends(1), then "
                      "z = sec(y); both in mm",
                 mistakes=((1000 * _node_on(sec, 1 - NODE_T), "t = 0 is y_start, the segment's end towards "
                                                              "the track centre (segment_ends gives it "
                                                              "first)"),
                           (want / 1000, "those are metres; the task asks for mm")))


def _point(answer):
    _, sections, surface = _demo()
    want = 1000 * surface.local_point(NODE_SEGMENT, NODE_T, POINT_S)
    S_k = np.array([s.S for s in sections])
    nodes = 1000 * np.array([_node_on(s, NODE_T) for s in sections])
    linear = [np.interp(POINT_S, S_k, nodes[:, i]) for i in range(2)]
    natural = make_spline(S_k, nodes, "cubic-natural")(POINT_S)
    return array("5.2", answer, want, 1e-6, unit="mm", what="one interpolated point (y, z)",
                 hint="place the node of t = 0.3 on every section, then run a cubic spline in S (not-a-knot, "
                      "switchsurf's 'cubic') through (S_k, y_k) and (S_k, z_k) and evaluate it at S",
                 mistakes=((linear, "that is straight-line interpolation between the two nearest sections; "
                                    "the thesis runs a cubic spline through all of them"),
                           (natural, "that spline has natural ends; switchsurf's 'cubic' has not-a-knot "
                                     "ends")))


def _normal(answer):
    surface = _demo()[2]
    want = surface.normal(*NORMAL_AT)
    return array("5.3", answer, want, 1e-6, what="one unit vector (x, y, z), global",
                 hint="r_t and r_S from central differences of surface.point (h = 1e-6), then "
                      "n = r_S × r_t / |r_S × r_t|",
                 mistakes=((-want, "that normal points into the rail; the surface's points away from the "
                                   "material, upwards"),))


EXERCISES = (
    Exercise("5.1", "One node by the y-linear rule", "Place the node of t = 0.3 in segment II on the "
             "section at S = 9 m: y = (1 − t)·y_start + t·y_end, z = z_k(y).", _node, "1e-6 mm"),
    Exercise("5.2", "The interpolated point", "Interpolate the nodes of t = 0.3 in segment II along the "
             "track with cubic splines in S and evaluate at S = 13 m.", _point, "1e-6 mm"),
    Exercise("5.3", "The normal by finite differences", "Compute the surface's unit normal at segment III, "
             "t = 0.25, S = 16.5 m from central differences of its points.", _normal, "1e-6", harder=True),
)
