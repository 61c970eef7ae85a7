"""What an exercise is, what its check answers, and the helpers that judge an answer.

An :class:`Exercise` pairs a task with a *judge*: a function of the student's
answer that returns a :class:`Verdict`. A verdict is truthy only for a right
answer and shows one short line — right, or not yet with a hint, or not
answered yet — and never the expected value, so that a check can be run as
often as the student likes without giving the answer away.

The helpers (:func:`number`, :func:`array`, :func:`integer`,
:func:`integers`, :func:`choice`) judge the usual kinds of answer. None of
them raises: an answer of the wrong type or shape, NaN, or the unanswered
stub ``...`` each get a verdict that says what to change. A ``bool`` is not a
number here (numpy would take ``True`` for 1.0), nor is a string of digits.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from typing import Callable

import numpy as np

__all__ = ["Verdict", "Exercise", "right", "wrong", "not_answered", "is_unanswered", "number", "array",
           "integer", "integers", "choice", "all_of"]

#: What the unanswered stub's verdict says.
NOT_ANSWERED = "not answered yet — replace the ... with your answer"


@dataclass(frozen=True)
class Verdict:
    """The result of checking one answer: truthy only when the answer is right.

    Parameters
    ----------
    key : str
        The exercise, ``"N.k"`` (chapter N, exercise k).
    ok : bool
        Whether the answer is right.
    message : str
        One short line: ``"right."``, ``"not yet — <hint>"`` or
        ``"not answered yet — …"``. It never holds the expected value.
    answered : bool, default True
        False for the unanswered stub ``...``.
    """

    key: str
    ok: bool
    message: str
    answered: bool = True

    def __bool__(self):
        return bool(self.ok)

    def __str__(self):
        return f"{self.key}: {self.message}"

    def __repr__(self):
        return str(self)

    def _repr_markdown_(self):
        mark = "✔" if self.ok else ("…" if not self.answered else "✘")
        return f"{mark} **{self.key}**: {self.message}"


@dataclass(frozen=True)
class Exercise:
    """One exercise of a chapter: its task, how its answer is judged, what counts as right.

    Parameters
    ----------
    key : str
        ``"N.k"``: chapter N, exercise k (both from 1).
    title : str
        A few words, e.g. ``"Angles back from a matrix"``.
    task : str
        One line for the teacher's page: what the student computes.
    judge : callable
        ``judge(answer) -> Verdict``; never raises for any answer.
    tolerance : str
        What counts as right, for people, e.g. ``"1e-9 rad"`` or ``"1 µm"``.
    harder : bool, default False
        Whether the exercise is marked as harder.
    """

    key: str
    title: str
    task: str
    judge: Callable[[object], Verdict]
    tolerance: str
    harder: bool = False

    @property
    def chapter(self):
        """int : The chapter number N of the key ``"N.k"``."""
        return int(self.key.split(".")[0])


# ---------------------------------------------------------------- verdicts


def right(key):
    """The verdict of a right answer.

    Parameters
    ----------
    key : str
        The exercise, ``"N.k"``.

    Returns
    -------
    Verdict
        Truthy, with the message ``"right."``.
    """
    return Verdict(key, True, "right.")


def wrong(key, hint):
    """The verdict of a wrong answer, with a hint.

    Parameters
    ----------
    key : str
        The exercise, ``"N.k"``.
    hint : str
        What to look at again; it must not hold the expected value.

    Returns
    -------
    Verdict
        Falsy, with the message ``"not yet — <hint>"``.
    """
    return Verdict(key, False, f"not yet — {hint}")


def not_answered(key):
    """The verdict of the unanswered stub ``answer = ...``.

    Parameters
    ----------
    key : str
        The exercise, ``"N.k"``.

    Returns
    -------
    Verdict
        Falsy, with the message ``"not answered yet — replace the ... with your answer"``.
    """
    return Verdict(key, False, NOT_ANSWERED, answered=False)


def is_unanswered(answer):
    """Whether ``answer`` is the stub ``...`` (also inside a tuple or list of parts).

    Parameters
    ----------
    answer : object
        The student's answer.

    Returns
    -------
    bool
        True when the answer is ``...`` or a tuple/list holding ``...``.
    """
    if answer is Ellipsis:
        return True
    return isinstance(answer, (tuple, list)) and any(a is Ellipsis for a in answer)


def _kind(x):
    """A short name of what ``x`` is, for messages: "None", "bool", "str", "list", …"""
    if x is None:
        return "None"
    if isinstance(x, (bool, np.bool_)):
        return "bool (True/False)"
    if isinstance(x, np.ndarray):
        return f"array of {x.dtype}"
    return type(x).__name__


def _unit_text(unit):
    return f" in {unit}" if unit else ""


def _scalar(key, answer, what, unit):
    """``(value, None)`` for an answer that is one real number, else ``(None, verdict)``."""
    if is_unanswered(answer):
        return None, not_answered(key)
    if isinstance(answer, (bool, np.bool_)) or (isinstance(answer, np.ndarray) and answer.dtype.kind == "b"):
        return None, wrong(key, f"the answer is {what}{_unit_text(unit)}, not True or False")
    if isinstance(answer, (str, bytes)):
        return None, wrong(key, f"the answer is {what}{_unit_text(unit)}, not a string: write it without quotes")
    if isinstance(answer, (complex, np.complexfloating)):
        return None, wrong(key, f"the answer is {what}{_unit_text(unit)}, not a complex number")
    if isinstance(answer, np.ndarray) and answer.ndim == 0 and answer.dtype.kind in "iuf":
        answer = answer[()]
    if isinstance(answer, np.ndarray):
        return None, wrong(key, f"the answer is {what}{_unit_text(unit)}, not an array of shape {answer.shape}; "
                                "take the one value you mean, e.g. float(a[0])")
    if isinstance(answer, (list, tuple)):
        return None, wrong(key, f"the answer is {what}{_unit_text(unit)}, not a {type(answer).__name__} of "
                                f"{len(answer)} values")
    if not isinstance(answer, numbers.Real):
        return None, wrong(key, f"the answer is {what}{_unit_text(unit)}; got a {_kind(answer)}")
    value = float(answer)
    if math.isnan(value):
        return None, wrong(key, "the answer is NaN: a step of the computation has no value (a 0/0, a point "
                                "outside a spline's range?)")
    if math.isinf(value):
        return None, wrong(key, "the answer is infinite: a division by zero somewhere?")
    return value, None


def _mistaken(key, value, mistakes, tol, hint):
    """The wrong verdict of a wrong ``value``: the hint of the first known mistake it matches
    (within ``tol``), else the general ``hint``."""
    for wrong_value, special in mistakes:
        w = np.asarray(wrong_value, dtype=float)
        if np.shape(value) == w.shape and np.all(np.abs(np.asarray(value, dtype=float) - w) <= tol):
            return wrong(key, special)
    return wrong(key, hint)


def number(key, answer, expected, tol, *, hint, unit="", mistakes=(), what="one number"):
    """Judge an answer that is one real number: right when ``|answer - expected| <= tol``.

    Parameters
    ----------
    key : str
        The exercise, ``"N.k"``.
    answer : object
        The student's answer: an int, a float, a numpy scalar or a 0-d array.
    expected : float
        The right value.
    tol : float
        The largest absolute difference that counts as right (same unit as ``expected``).
    hint : str
        What a wrong number should make the student look at again (not the value).
    unit : str, optional
        The unit the answer is wanted in, for messages (e.g. ``"m"``).
    mistakes : sequence of (float, str), optional
        Known wrong answers, each with its own hint (e.g. the value in mm when
        metres are asked for); matched within ``tol``.
    what : str, optional
        What the answer is, for messages about its type.

    Returns
    -------
    Verdict
        Truthy only for a right answer.
    """
    value, verdict = _scalar(key, answer, what, unit)
    if verdict is not None:
        return verdict
    if abs(value - float(expected)) <= tol:
        return right(key)
    return _mistaken(key, value, mistakes, tol, hint)


def _real_array(key, answer, what, unit):
    """``(float array, None)`` for an answer numpy reads as real numbers, else ``(None, verdict)``."""
    if is_unanswered(answer):
        return None, not_answered(key)
    if answer is None or isinstance(answer, (str, bytes, dict, set)):
        return None, wrong(key, f"the answer is {what}{_unit_text(unit)}; got a {_kind(answer)}")
    try:
        raw = np.asarray(answer)
    except (ValueError, TypeError):              # ragged lists, objects numpy cannot hold
        return None, wrong(key, f"the answer is {what}{_unit_text(unit)}; numpy cannot read it as an array "
                                "(rows of different lengths?)")
    if raw.dtype.kind == "b":
        return None, wrong(key, f"the answer is {what}{_unit_text(unit)}, not True/False values")
    if raw.dtype.kind == "c":
        return None, wrong(key, f"the answer is {what}{_unit_text(unit)}, not complex numbers")
    if raw.dtype.kind not in "iuf":
        return None, wrong(key, f"the answer is {what}{_unit_text(unit)}; it holds something that is not a "
                                "number (a string, None, a nested object?)")
    values = raw.astype(float)
    if np.isnan(values).any():
        return None, wrong(key, "the answer holds NaN: a step of the computation has no value there")
    if np.isinf(values).any():
        return None, wrong(key, "the answer holds an infinite value: a division by zero somewhere?")
    return values, None


def array(key, answer, expected, tol, *, shape=None, hint, unit="", mistakes=(), what=None, shape_hint=None):
    """Judge an answer that is an array of real numbers: right when every entry is within ``tol``.

    Parameters
    ----------
    key : str
        The exercise, ``"N.k"``.
    answer : object
        The student's answer: an array, or a list/tuple numpy reads as one.
    expected : array_like
        The right values.
    tol : float
        The largest absolute difference, entry by entry, that counts as right.
    shape : tuple of int, optional
        The shape the answer must have; by default that of ``expected``.
    hint : str
        What a wrong answer should make the student look at again (not the values).
    unit : str, optional
        The unit the answer is wanted in, for messages.
    mistakes : sequence of (array_like, str), optional
        Known wrong answers, each with its own hint; matched within ``tol``.
    what : str, optional
        What the answer is, for messages; by default "an array of shape ...".
    shape_hint : str, optional
        The hint for an answer of the wrong shape, where the shape would give
        part of the answer away (the number of roots, say); by default the
        message names the shape wanted.

    Returns
    -------
    Verdict
        Truthy only for a right answer.
    """
    expected = np.asarray(expected, dtype=float)
    shape = tuple(expected.shape if shape is None else shape)
    what = what or f"an array of shape {shape}"
    values, verdict = _real_array(key, answer, what, unit)
    if verdict is not None:
        return verdict
    if values.shape != shape:
        return wrong(key, shape_hint or f"the answer should have shape {shape}, yours has shape {values.shape}")
    if np.all(np.abs(values - expected) <= tol):
        return right(key)
    return _mistaken(key, values, mistakes, tol, hint)


def _whole(x):
    """``int(x)`` for an int, a numpy integer or an integral float; None otherwise (bools included)."""
    if isinstance(x, (bool, np.bool_)):
        return None
    if isinstance(x, np.ndarray) and x.ndim == 0:
        x = x[()]
    if isinstance(x, numbers.Integral):
        return int(x)
    if isinstance(x, numbers.Real) and math.isfinite(float(x)) and float(x).is_integer():
        return int(x)
    return None


def integer(key, answer, expected, *, hint, what="a whole number", mistakes=()):
    """Judge an answer that is one whole number (a count, an index): right when it equals ``expected``.

    Parameters
    ----------
    key : str
        The exercise, ``"N.k"``.
    answer : object
        The student's answer: an int, a numpy integer, or a float with no fraction (3.0).
    expected : int
        The right number.
    hint : str
        What a wrong number should make the student look at again (not the number).
    what : str, optional
        What the answer is, for messages about its type.
    mistakes : sequence of (int, str), optional
        Known wrong answers, each with its own hint.

    Returns
    -------
    Verdict
        Truthy only for a right answer.
    """
    if is_unanswered(answer):
        return not_answered(key)
    n = _whole(answer)
    if n is None:
        if isinstance(answer, float) and math.isnan(answer):
            return wrong(key, "the answer is NaN: a step of the computation has no value")
        return wrong(key, f"the answer is {what}; got a {_kind(answer)}" +
                     (" with a fraction" if isinstance(answer, numbers.Real)
                      and not isinstance(answer, (bool, np.bool_)) else ""))
    if n == int(expected):
        return right(key)
    return wrong(key, next((h for w, h in mistakes if n == int(w)), hint))


def integers(key, answer, expected, *, hint, ordered=True, what="a list of whole numbers"):
    """Judge an answer that is a list of whole numbers (indices, counts): right when it equals ``expected``.

    Parameters
    ----------
    key : str
        The exercise, ``"N.k"``.
    answer : object
        The student's answer: a list, tuple, set or 1-d array of whole numbers.
    expected : sequence of int
        The right numbers.
    hint : str
        What a wrong list should make the student look at again (not the list).
    ordered : bool, default True
        Whether the order counts; when False the answer is compared as a set
        (and a set is accepted).
    what : str, optional
        What the answer is, for messages about its type.

    Returns
    -------
    Verdict
        Truthy only for a right answer.
    """
    if is_unanswered(answer):
        return not_answered(key)
    items = sorted(answer) if isinstance(answer, (set, frozenset)) and not ordered else answer
    if isinstance(items, np.ndarray) and items.ndim == 1:
        items = list(items)
    if not isinstance(items, (list, tuple)):
        return wrong(key, f"the answer is {what}; got a {_kind(answer)}")
    whole = [_whole(x) for x in items]
    if any(n is None for n in whole):
        return wrong(key, f"the answer is {what}; an item of yours is not a whole number")
    want = [int(e) for e in expected]
    same = whole == want if ordered else sorted(whole) == sorted(want)
    return right(key) if same else wrong(key, hint)


def choice(key, answer, expected, options, *, hint):
    """Judge an answer that is one of a few words: right when it is ``expected`` (case and spaces ignored).

    Parameters
    ----------
    key : str
        The exercise, ``"N.k"``.
    answer : object
        The student's answer, a string.
    expected : str
        The right option.
    options : sequence of str
        Every option offered in the task.
    hint : str
        What a wrong option should make the student look at again.

    Returns
    -------
    Verdict
        Truthy only for a right answer.
    """
    if is_unanswered(answer):
        return not_answered(key)
    listed = ", ".join(f'"{o}"' for o in options)
    if not isinstance(answer, str):
        return wrong(key, f"the answer is one of the words {listed}, as a string; got a {_kind(answer)}")
    said = " ".join(answer.lower().split())
    if said not in [" ".join(o.lower().split()) for o in options]:
        return wrong(key, f"the answer is one of {listed}")
    return right(key) if said == " ".join(expected.lower().split()) else wrong(key, hint)


def all_of(key, verdicts):
    """One verdict for an answer of several parts: the first part not right, else right.

    Parameters
    ----------
    key : str
        The exercise, ``"N.k"``.
    verdicts : iterable of Verdict
        The parts' verdicts, in the order the task names the parts.

    Returns
    -------
    Verdict
        Truthy only when every part is right; otherwise the first wrong part's
        message (or "not answered yet" when a part is the stub).
    """
    for v in verdicts:
        if not v:
            return Verdict(key, False, v.message, v.answered)
    return right(key)
