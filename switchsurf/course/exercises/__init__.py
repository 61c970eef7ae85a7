"""The course's exercises: a task in each chapter, and the check that judges its answer.

Each chapter notebook ends with a section *Exercises*; every exercise there
has a task, an answer cell holding the stub ``answer = ...`` and a check::

    ss.course.check("1.2", answer)

A check returns a :class:`~switchsurf.course.exercises.base.Verdict`:
truthy only for a right answer, shown as one short line — right, not yet
with a hint, or not answered yet. It never shows the expected value, and it
never raises for an answer, whatever its type or shape (only an unknown key
is an error).

- :mod:`~switchsurf.course.exercises.base` — :class:`Exercise`,
  :class:`Verdict` and the helpers that judge numbers, arrays, whole numbers
  and words;
- ``chapter01`` … — one module per chapter, each with its tuple
  ``EXERCISES``.

The solutions are the notebooks ``notebooks/solutions/NN-…-solutions.ipynb``.
"""

from __future__ import annotations

from dataclasses import replace

from ...validate import choice
from . import chapter01, chapter02, chapter03, chapter04, chapter05
from . import chapter06, chapter07, chapter08, chapter09, chapter10
from .base import Exercise, Verdict, not_answered

__all__ = ["check", "exercises", "exercise", "Exercise", "Verdict"]

#: The chapter modules, in order.
CHAPTERS = (chapter01, chapter02, chapter03, chapter04, chapter05, chapter06, chapter07, chapter08, chapter09,
            chapter10)


def exercises(chapter=None):
    """Every exercise of the course in order, or those of one chapter.

    Parameters
    ----------
    chapter : int, optional
        Only the exercises of this chapter (1–10).

    Returns
    -------
    tuple of Exercise
        In order of their keys ``"N.k"``.
    """
    every = tuple(ex for module in CHAPTERS for ex in module.EXERCISES)
    return every if chapter is None else tuple(ex for ex in every if ex.chapter == chapter)


def exercise(key):
    """The exercise of a key.

    Parameters
    ----------
    key : str
        ``"N.k"``: chapter N, exercise k.

    Returns
    -------
    Exercise
        The exercise.

    Raises
    ------
    SwitchSurfError
        When no exercise has that key (``"N.k"``, a string); the message lists the keys there are.
    """
    by_key = {ex.key: ex for ex in exercises()}
    return by_key[choice(key.strip() if isinstance(key, str) else key, "exercise key", tuple(by_key))]


def check(key, answer):
    """Judge an answer to exercise ``key``: a verdict, truthy only when the answer is right.

    Parameters
    ----------
    key : str
        ``"N.k"``: chapter N, exercise k, as the notebook names it.
    answer : object
        The answer, as the task asks for it (a number, an array, …); the stub
        ``...`` counts as not answered yet.

    Returns
    -------
    Verdict
        ``bool(verdict)`` is True only for a right answer; it shows "right.",
        "not yet — <a hint>" or "not answered yet", never the expected value.

    Raises
    ------
    SwitchSurfError
        When ``key`` names no exercise (the message lists the keys); never for
        the answer.

    Examples
    --------
    >>> from switchsurf.course.exercises import check
    >>> check("1.3", ...)
    1.3: not answered yet — replace the ... with your answer
    >>> bool(check("1.3", "12"))
    False
    """
    ex = exercise(key)
    if answer is Ellipsis:
        return not_answered(ex.key)
    try:
        verdict = ex.judge(answer)
    except Exception as exc:                     # a judge must not fail a student's run
        return Verdict(ex.key, False, f"not yet — the answer could not be judged ({type(exc).__name__}); "
                                      "give it in the form the task asks for")
    return verdict if verdict.key == ex.key else replace(verdict, key=ex.key)
