"""Exercises of chapter 2, the track curve (thesis ch. 1.3, 3.2).

On the demo track: a point placed in the centre line's frame, the horizontal
curvature read from the heading's derivative, and the length of a rail
built from the centre line (harder).
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from scipy.integrate import quad

from ..demo import load_track
from .base import Exercise, array, number

#: 2.1: S (m) on the centre line and the point (y, z) in its frame (m): where the left rail runs.
PLACE_S = 20.0
PLACE_YZ = (0.748034, 0.0)
#: 2.2: S (m) on the centre line, in the transition, where C_H is wanted.
CURVATURE_S = 11.0
#: 2.3: the right rail's offset from the centre line in the canted plane (m; y points left).
RIGHT_OFFSET = -0.748034


@lru_cache(maxsize=None)
def _center():
    return load_track().center


def _place(answer):
    c = _center()
    y, z = PLACE_YZ
    want = c.to_global(PLACE_S, y, z)
    R, A = c.position(PLACE_S), c.frame(PLACE_S)
    return array("2.1", answer, want, 1e-6, unit="m", what="a global point (X, Y, Z)",
                 hint="r = R(S) + A(S)·[0, y, z] with R and A of the centre line at that S",
                 mistakes=((R + A.T @ np.array([0.0, y, z]), "A.T takes global vectors into the frame; into "
                                                             "the global frame it is A"),
                           (R + A @ np.array([0.0, -y, z]), "y points to the left of the direction of travel"),
                           (A @ np.array([0.0, y, z]), "the frame's origin R(S) is missing")))


@lru_cache(maxsize=None)
def _curvature():
    c = _center()
    _, theta, _ = c.angles(CURVATURE_S)
    return float(c.angles(CURVATURE_S, 1)[2] / math.cos(theta))


def _ch(answer):
    want = _curvature()
    return number("2.2", answer, want, 1e-6, unit="1/m", what="one curvature C_H",
                  hint="C_H = ψ′(S)/cos θ; difference ψ at S ± h with a small h (1 mm, say)",
                  mistakes=((-want, "the sign: the curve turns to the right, so ψ decreases along S and "
                                    "C_H is negative"),
                            (1 / want, "that is a radius (1/C_H); the curvature is asked for")))


@lru_cache(maxsize=None)
def _right_length():
    c = _center()
    offset = np.array([0.0, RIGHT_OFFSET, 0.0])

    def speed(S):
        return float(np.linalg.norm(c.position(S, 1) + c.frame(S, 1) @ offset))

    lo, hi = c.S_range
    return quad(speed, lo, hi, limit=400, epsabs=1e-10)[0]


def _length(answer):
    c = _center()
    return number("2.3", answer, _right_length(), 1e-3, unit="m", what="one length",
                  hint="place points R(S) + A(S)·[0, y, 0] on the rail for many S over the whole centre "
                       "line and add up the distances between neighbours",
                  mistakes=((c.length, "that is the centre line's length; the right rail is the inner rail "
                                       "of a right-hand curve"),
                            (2 * c.length - _right_length(), "that is the outer (left) rail: with y to the "
                                                             "left, the right rail is at y = −0.748034 m")))


EXERCISES = (
    Exercise("2.1", "A point in the track frame", "Place the point (y, z) = (748.034 mm, 0) of the centre "
             "line's frame at S = 20 m in global coordinates: R(S) + A(S)·[0, y, z].", _place,
             "1 µm in each coordinate"),
    Exercise("2.2", "Curvature from the heading", "Find C_H at S = 11 m (in the transition) from the "
             "heading: a central difference of ψ(S), divided by cos θ.", _ch, "1e-6 1/m"),
    Exercise("2.3", "How long is the right rail?", "Build the right rail from the centre line (748.034 mm to "
             "the right in the canted plane) and add up chord lengths over the whole track.", _length,
             "1 mm", harder=True),
)
