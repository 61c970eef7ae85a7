"""Exercises of chapter 8, a real crossing: slices, parts and interruptions.

On CONTACT's UK crossing around its nose (the notebook's ``uk`` and
``surf``) the student counts the resampled points of a coarser step from the
features, applies the spacing rule that marks an interval of slice positions
sparse, and finds the lateral parameter v* at which a height is taken — the
first root of y(S, v) = y (harder). The data each task gives are the
constants below; the notebook's task cells quote them.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from .base import Exercise, integer, integers, is_unanswered, not_answered, number, wrong

#: The slices file of the UK crossing around its nose, and its scale (mm in the file).
SLICES = "uk_interrupt_v1.slcs"
#: 8.1: a coarser resampling step Δs (m) than CONTACT's default 0.5 mm.
STEP = 0.8e-3
#: 8.2: slice positions (m) of a measured crossing, to test for sparse intervals.
POSITIONS = (0.0, 3.0, 3.2, 3.5, 3.9, 8.4, 8.5, 8.6, 8.65, 8.7, 10.9, 11.2, 11.5, 13.9)
#: 8.2: the spacing ratio above which an interval is sparse.
RATIO = 10.0
#: 8.3: (S, y) in m of the height whose lateral parameter v* is asked for.
HEIGHT_AT = (0.130, -0.060)


@lru_cache(maxsize=1)
def crossing():
    """The notebook's UK crossing around its nose, built with CONTACT's defaults.

    Returns
    -------
    PartsSurface
        ``SwitchSurface.from_slices(read_slices(contact_path(SLICES), profile_scale=1000.0))``.
    """
    from ...io.slcs import read_slices
    from ...surfaces.parts import PartsSurface
    from ..demo import contact_path

    return PartsSurface(read_slices(contact_path(SLICES), profile_scale=1000.0))


@lru_cache(maxsize=None)
def _points():
    from ...surfaces.parts.build import resample

    return resample(crossing().slices, STEP).n_points


@lru_cache(maxsize=None)
def _sparse():
    from ...surfaces.parts.build import sparse_intervals

    return tuple(int(i) for i in sparse_intervals(POSITIONS, RATIO))


@lru_cache(maxsize=None)
def _v_star():
    surf = crossing()
    part, t = surf.locate(*HEIGHT_AT)
    return float(surf.v_start[int(part)] + float(t) * surf.nseg[int(part)])


def _judge_points(answer):
    n = _points()
    return integer("8.1", answer, n, what="a whole number of points",
                   hint="the length L_p of part p is the largest F[k, p + 1] − F[k, p] over the slices where "
                        "it is present (np.nanmax skips the absent ones); n_p = ⌈L_p/Δs − 1e-9⌉ with the new "
                        "Δs, and N = 1 + Σ n_p",
                   mistakes=((n - 1, "consecutive parts share their end point, and the first point counts "
                                     "too: N = 1 + Σ n_p"),
                             (int(crossing().n_points), "that is the count at the default step of 0.5 mm; the "
                                                        "task asks for Δs = 0.8 mm")))


def _judge_sparse(answer):
    one_sided = [i for i in range(1, len(POSITIONS) - 1)
                 if POSITIONS[i + 1] - POSITIONS[i] > RATIO * (POSITIONS[i] - POSITIONS[i - 1])]
    verdict = integers("8.2", answer, _sparse(), ordered=False, what="a list of interval indices i (from 0)",
                       hint="interval i runs from S[i] to S[i + 1]; it is sparse when h_i > 10·h_(i−1) or "
                            "h_i > 10·h_(i+1), with h = np.diff(S)")
    if verdict or not verdict.answered:
        return verdict
    same = integers("8.2", answer, one_sided, ordered=False, hint="")
    if same:
        return wrong("8.2", "an interval is sparse also when it is more than 10 times its *next* "
                            "neighbour, not only its previous one")
    return verdict


def _judge_v_star(answer):
    if is_unanswered(answer):
        return not_answered("8.3")
    v = _v_star()
    return number("8.3", answer, v, 1e-6, what="one lateral parameter v (the point index, 0 .. N − 1)",
                  hint="at this S the y of the surface is a cubic spline in v: find its roots of y(S, v) = y "
                       "(e.g. PPoly.solve, or surf.locate and v = v_p + t·n_p) and take the smallest")


EXERCISES = (
    Exercise("8.1", "How many points at a coarser step", "From the features of the UK crossing's slices, "
             "count the resampled points N = 1 + Σ n_p, n_p = ⌈L_p/Δs − 1e-9⌉, for a step Δs = 0.8 mm.",
             _judge_points, "the exact count"),
    Exercise("8.2", "Which intervals are sparse", "For a given list of slice positions, find every interval "
             "more than 10 times as long as a neighbouring interval.", _judge_sparse, "the exact indices"),
    Exercise("8.3", "The first root", "Find the lateral parameter v* at which the UK crossing's height at "
             "S = 130 mm, y = −60 mm is taken: the smallest v with y(S, v) = y.", _judge_v_star, "1e-6",
             harder=True),
)
