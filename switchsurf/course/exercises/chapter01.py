"""Exercises of chapter 1, rotations and frames (thesis ch. 2.2).

The student builds the elementary rotations and composes them in the
thesis's order, takes a matrix apart into its angles (also at gimbal lock)
and moves a point from the track frame into the global frame. The data each
task gives are the constants below; the notebook's task cells quote them.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from ...rotation import rotation_matrix
from .base import Exercise, array, number

#: 1.1: (φ, θ, ψ) in rad of the matrix to compose.
COMPOSE_ANGLES = (0.12, -0.03, 0.7)
#: 1.2: the angles (rad) behind the matrix the task prints (ψ beyond π/2, so the quadrant matters).
HIDDEN_ANGLES = (-0.08, 0.025, 2.3)
#: 1.3: the frame's origin R (m), its angles (φ, θ, ψ) in rad, and the point r2 in it (m).
FRAME_ORIGIN = (120.0, 35.0, 1.2)
FRAME_ANGLES = (0.02, 0.004, 0.45)
POINT_IN_FRAME = (0.0, -0.7175, 0.005)
#: 1.4: φ and ψ (rad) of the matrix at gimbal lock (θ = π/2) the task prints.
LOCKED_ANGLES = (0.35, 1.1)


def given_matrix():
    """The matrix of exercise 1.2, as the task prints it.

    Returns
    -------
    ndarray, shape (3, 3)
        Rz(ψ)·Ry(θ)·Rx(φ) of :data:`HIDDEN_ANGLES`.
    """
    return rotation_matrix(*HIDDEN_ANGLES)


def locked_matrix():
    """The matrix of exercise 1.4, at gimbal lock, as the task prints it.

    Returns
    -------
    ndarray, shape (3, 3)
        Rz(ψ)·Ry(π/2)·Rx(φ) of :data:`LOCKED_ANGLES`.
    """
    phi, psi = LOCKED_ANGLES
    return rotation_matrix(phi, math.pi / 2, psi)


@lru_cache(maxsize=None)
def _point_in_global():
    A = rotation_matrix(*FRAME_ANGLES)
    return tuple(np.asarray(FRAME_ORIGIN) + A @ np.asarray(POINT_IN_FRAME))


def _compose(answer):
    A = rotation_matrix(*COMPOSE_ANGLES)
    phi, theta, psi = COMPOSE_ANGLES
    wrong_order = rotation_matrix(phi, 0, 0) @ rotation_matrix(0, theta, 0) @ rotation_matrix(0, 0, psi)
    return array("1.1", answer, A, 1e-12, hint="build Rx(φ), Ry(θ), Rz(ψ) from their definitions and "
                 "check each is orthogonal (R @ R.T is the identity) before multiplying",
                 mistakes=((wrong_order, "the product is taken in the other order: A = Rz(ψ) @ Ry(θ) @ Rx(φ), "
                                         "Rz on the left"),
                           (A.T, "that is the transpose of A: the columns of A are frame 2's axes seen "
                                 "from frame 1")))


def _angles(answer):
    phi, theta, psi = HIDDEN_ANGLES
    return array("1.2", answer, HIDDEN_ANGLES, 1e-9, what="three angles (φ, θ, ψ) in rad",
                 hint="write out the first column and the last row of Rz·Ry·Rx: sin θ, then tan φ and "
                      "tan ψ, appear there",
                 mistakes=(((phi, theta, psi - math.pi), "ψ is in the wrong quadrant: np.arctan gives "
                                                         "angles in (-π/2, π/2); np.arctan2(s, c) does not"),
                           ((psi, theta, phi), "the order asked for is (φ, θ, ψ): bank, grade, heading"),
                           (np.degrees(HIDDEN_ANGLES), "the angles are wanted in radians, not degrees")))


def _point(answer):
    A = rotation_matrix(*FRAME_ANGLES)
    r2 = np.asarray(POINT_IN_FRAME)
    return array("1.3", answer, _point_in_global(), 1e-6, unit="m", what="a point (x, y, z)",
                 hint="r1 = R + A·r2 with A = Rz(ψ)·Ry(θ)·Rx(φ) of the frame's angles",
                 mistakes=((np.asarray(FRAME_ORIGIN) + A.T @ r2, "A.T takes frame 1 to frame 2; from frame 2 "
                                                                  "to frame 1 it is A itself"),
                           (A @ r2, "the frame's origin R is missing")))


def _locked(answer):
    phi, psi = LOCKED_ANGLES
    return number("1.4", answer, psi - phi, 1e-9, unit="rad", what="one angle, ψ − φ",
                  hint="with cos θ = 0 and sin θ = 1, multiply out Rz(ψ)·Ry(π/2)·Rx(φ): the entries "
                       "that do not vanish hold sines and cosines of one combination of φ and ψ",
                  mistakes=((psi + phi, "that is ψ + φ; at θ = +π/2 it is ψ − φ that the matrix fixes "
                                        "(look at the signs again)"),
                            (-(psi - phi), "the sign is the other way: the task asks for ψ − φ")))


EXERCISES = (
    Exercise("1.1", "Compose a frame", "Build Rx, Ry, Rz from their definitions and compose "
             "A = Rz(ψ)·Ry(θ)·Rx(φ) for given angles.", _compose, "1e-12 in every entry"),
    Exercise("1.2", "Angles back from a matrix", "Recover (φ, θ, ψ) from a printed rotation matrix "
             "whose heading lies beyond π/2 (np.arctan2, not np.arctan).", _angles, "1e-9 rad"),
    Exercise("1.3", "From the track frame to the global frame", "Transform a point given in a frame "
             "with origin R and angles (φ, θ, ψ) into the global frame: r1 = R + A·r2.", _point,
             "1 µm in each coordinate"),
    Exercise("1.4", "Gimbal lock", "At θ = π/2 only one combination of φ and ψ is defined: "
             "find it from the matrix's entries.", _locked, "1e-9 rad", harder=True),
)
