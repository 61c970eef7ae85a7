"""The course's exercises: every check accepts the right answer, computed here independently, and
refuses wrong ones — numbers just beyond the stated tolerance, known slips, wrong shapes, wrong
types — with a message that never holds the expected value; the stub gets "not answered yet".

Most tests run over :func:`switchsurf.course.exercises.exercises`, so a new exercise is held to
them as soon as it exists. A new exercise needs two entries here: its right answer in ``RIGHT``
(computed another way than its module does: scipy, a closed form, a file's own numbers, a slow
literal procedure) and the numeric tolerance its task states in ``TOL``. The notebooks' sections
and the solution notebooks are checked against the same list.
"""

from __future__ import annotations

import ast
import json
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.interpolate import CubicSpline
from scipy.optimize import brentq
from scipy.spatial.transform import Rotation

import switchsurf as ss
from switchsurf.course import exercises as course_exercises
from switchsurf.course.exercises import base, chapter01, chapter02, chapter03, chapter04, chapter05

REPO = Path(__file__).resolve().parents[1]
NOTEBOOKS = REPO / "notebooks"
#: Chapters 1–5; those of chapters 6–10 are held to the same in tests/test_exercises_b.py.
EXERCISES = tuple(ex for ex in course_exercises.exercises() if ex.chapter <= 5)
KEYS = [ex.key for ex in EXERCISES]


def _zyx(phi, theta, psi):
    """Rz(ψ)·Ry(θ)·Rx(φ) by scipy (intrinsic "ZYX"), not by switchsurf."""
    return Rotation.from_euler("ZYX", [psi, theta, phi]).as_matrix()


# ====================================================================== right answers, independently

def _right_1_2():
    psi, theta, phi = Rotation.from_matrix(chapter01.given_matrix()).as_euler("ZYX")
    return np.array([phi, theta, psi])


def _right_1_3():
    return np.asarray(chapter01.FRAME_ORIGIN) + _zyx(*chapter01.FRAME_ANGLES) @ chapter01.POINT_IN_FRAME


def _center():
    return ss.demo.load_track().center


def _right_2_1():
    c = _center()
    return c.position(chapter02.PLACE_S) + _zyx(*c.angles(chapter02.PLACE_S)) @ [0.0, *chapter02.PLACE_YZ]


def _right_2_2():
    """The track file's own C_H column at the node S = 11 m (the file states it; the check derives it)."""
    c = _center()
    node = int(np.argmin(abs(c.S - chapter02.CURVATURE_S)))
    assert abs(c.S[node] - chapter02.CURVATURE_S) < 1e-12
    return float(c.CH[node])


def _right_2_3():
    """The track file's right rail, its own curve: its length is the demo generator's offset rail."""
    return ss.demo.load_track().right.length


def _right_3_1():
    return float(CubicSpline(chapter03.NODES_Y, chapter03.NODES_Z, bc_type="natural")(chapter03.NATURAL_AT))


def _right_3_2():
    grid = np.linspace(0.0, 7.0, 700001)
    return float(CubicSpline(chapter03.STEP_Y, chapter03.STEP_Z)(grid).max() - 1.0)


def _right_3_3():
    """The 60E1 head's published R80 arc (y from 10.228 to 26.0265 mm), which y = 18 mm lies on."""
    return 80.0


def _section():
    return ss.demo.load()[1][chapter04.SECTION]


def _zpp_roots(sec):
    """Every root of z'' by brentq on each node interval where z'' has opposite signs at its ends."""
    d2 = lambda y: float(sec(y, nu=2))
    y = sec.y
    return np.array([brentq(d2, a, b, xtol=1e-15) for a, b in zip(y[:-1], y[1:]) if d2(a) * d2(b) < 0])


def _right_4_1():
    return 1000 * _zpp_roots(_section())


def _merged_valley(sec, min_width=1e-3):
    """Segment II by the rule the task spells out, done slowly: runs of one sign of z'', then the
    run narrower than ``min_width`` whose tangent turns least merged with its neighbours, repeated."""
    edges = [sec.y[0], *_zpp_roots(sec), sec.y[-1]]
    signs = [np.sign(float(sec(0.5 * (a + b), nu=2))) for a, b in zip(edges[:-1], edges[1:])]
    turn = lambda k: abs(math.atan(sec(edges[k + 1], nu=1)) - math.atan(sec(edges[k], nu=1)))
    while any(b - a < min_width for a, b in zip(edges[:-1], edges[1:])):
        k = min((k for k in range(len(signs)) if edges[k + 1] - edges[k] < min_width), key=turn)
        lo, hi = max(k - 1, 0), min(k + 1, len(signs) - 1)
        sign = signs[lo] if k > 0 else signs[hi]
        del edges[lo + 1:hi + 1]
        signs[lo:hi + 1] = [sign]
    assert signs == [-1, 1, -1], signs
    return 1000 * np.array(edges[1:3])


def _right_4_2():
    return _merged_valley(_section())


def _right_4_3():
    sec, h = _section(), 1e-7
    slope = lambda y: float(sec(y + h) - sec(y - h)) / (2 * h)
    low, high = _right_4_2() / 1000
    return math.atan(slope(high)) - math.atan(slope(low))


def _node(sec, t):
    """The y-linear node of segment II from the section's breakpoints and scipy's spline of its nodes."""
    b = np.sort(sec.breakpoints)
    y_start, y_end = b[2], b[1]            # a right rail: segment II's end towards the track centre is the larger y
    y = (1 - t) * y_start + t * y_end
    return np.array([y, float(CubicSpline(sec.y, np.asarray(sec.z))(y))])


def _right_5_1():
    return 1000 * _node(ss.demo.load()[1][chapter05.NODE_SECTION], chapter05.NODE_T)


def _right_5_2():
    sections = ss.demo.load()[1]
    S_k = [s.S for s in sections]
    nodes = np.array([_node(s, chapter05.NODE_T) for s in sections])
    return 1000 * CubicSpline(S_k, nodes)(chapter05.POINT_S)


def _right_5_3():
    track, sections = ss.demo.load()
    surface = ss.SwitchSurface(track.right, sections)
    j, t, S = chapter05.NORMAL_AT
    h = 1e-5
    r_t = (surface.point(j, t + h, S) - surface.point(j, t - h, S)) / (2 * h)
    r_S = (surface.point(j, t, S + h) - surface.point(j, t, S - h)) / (2 * h)
    n = np.cross(r_S, r_t)
    n /= np.linalg.norm(n)
    return n if n[2] > 0 else -n


#: key -> a function giving the right answer, computed another way than the exercise's module.
RIGHT = {
    "1.1": lambda: _zyx(*chapter01.COMPOSE_ANGLES),
    "1.2": _right_1_2,
    "1.3": _right_1_3,
    "1.4": lambda: chapter01.LOCKED_ANGLES[1] - chapter01.LOCKED_ANGLES[0],
    "2.1": _right_2_1,
    "2.2": _right_2_2,
    "2.3": _right_2_3,
    "3.1": _right_3_1,
    "3.2": _right_3_2,
    "3.3": _right_3_3,
    "4.1": _right_4_1,
    "4.2": _right_4_2,
    "4.3": _right_4_3,
    "5.1": _right_5_1,
    "5.2": _right_5_2,
    "5.3": _right_5_3,
}

#: key -> the tolerance the task states, as a number in the answer's unit.
TOL = {
    "1.1": 1e-12, "1.2": 1e-9, "1.3": 1e-6, "1.4": 1e-9,
    "2.1": 1e-6, "2.2": 1e-6, "2.3": 1e-3,
    "3.1": 1e-9, "3.2": 1e-4, "3.3": 0.5,
    "4.1": 1e-6, "4.2": 1e-3, "4.3": 1e-6,
    "5.1": 1e-6, "5.2": 1e-6, "5.3": 1e-6,
}

#: key -> known slips (beyond the generic ones below), each of which must fail.
SLIPS = {
    "1.1": [lambda: _zyx(*chapter01.COMPOSE_ANGLES).T,
            lambda: np.linalg.multi_dot([_zyx(chapter01.COMPOSE_ANGLES[0], 0, 0), _zyx(0, chapter01.COMPOSE_ANGLES[1], 0),
                                         _zyx(0, 0, chapter01.COMPOSE_ANGLES[2])])],
    "1.2": [lambda: _right_1_2()[::-1], lambda: _right_1_2() - [0, 0, math.pi], lambda: np.degrees(_right_1_2())],
    "1.4": [lambda: sum(chapter01.LOCKED_ANGLES), lambda: -RIGHT["1.4"]()],
    "2.2": [lambda: -_right_2_2(), lambda: 1 / _right_2_2()],
    "2.3": [lambda: _center().length, lambda: ss.demo.load_track().left.length],
    "3.1": [lambda: float(CubicSpline(chapter03.NODES_Y, chapter03.NODES_Z)(chapter03.NATURAL_AT))],
    "3.2": [lambda: 0.0],
    "3.3": [lambda: 0.080, lambda: 1000 / 80.0, lambda: 300.0, lambda: 13.0],
    "4.1": [lambda: _right_4_1()[:-1], lambda: _right_4_1()[::-1], lambda: _right_4_1() / 1000],
    "4.2": [lambda: _right_4_1()[[0, 1]], lambda: _right_4_1()[[0, 3]], lambda: _right_4_2()[::-1]],
    "4.3": [lambda: -_right_4_3(), lambda: math.degrees(_right_4_3())],
    "5.1": [lambda: 1000 * _node(ss.demo.load()[1][chapter05.NODE_SECTION], 1 - chapter05.NODE_T),
            lambda: _right_5_1() / 1000, lambda: _right_5_1()[::-1]],
    "5.2": [lambda: _right_5_1()],
    "5.3": [lambda: -_right_5_3(), lambda: np.cross(*[_right_5_3()] * 2)],
}

#: Answers of the wrong type or form: every check refuses each, without raising.
JUNK = [None, "", "0.5", "an answer", b"1", True, False, np.bool_(True), 1j, np.nan, np.inf, -np.inf, [],
        {}, set(), (1, "a"), [[1.0, 2.0], [3.0]], object(), np.array(["1.0"]), np.full((7, 5), 0.1),
        np.zeros((0,)), lambda: 1.0, float, Ellipsis]


@pytest.fixture(scope="module")
def right():
    return {key: np.asarray(RIGHT[key](), dtype=float) for key in KEYS if key in RIGHT}


def test_every_exercise_has_an_independent_answer_and_a_tolerance_here():
    assert sorted(RIGHT) == sorted(KEYS) == sorted(TOL), "add the new exercises' right answers and tolerances"


def test_the_keys_are_in_order_and_each_chapter_has_two_to_four():
    parsed = [tuple(int(p) for p in k.split(".")) for k in KEYS]
    assert parsed == sorted(parsed) and len(set(parsed)) == len(parsed)
    for module in course_exercises.CHAPTERS:
        n = int(module.__name__.rsplit("chapter", 1)[1])
        keys = [ex.key for ex in module.EXERCISES]
        assert 2 <= len(keys) <= 4 and keys == [f"{n}.{k}" for k in range(1, len(keys) + 1)], module.__name__
    for ex in EXERCISES:
        assert ex.title and ex.task and ex.tolerance and isinstance(ex.harder, bool)


# ====================================================================== the checks judge

@pytest.mark.parametrize("key", KEYS)
def test_the_right_answer_is_right_also_within_the_tolerance(key, right):
    want, tol = right[key], TOL[key]
    for answer in (want, want.tolist(), want + 0.5 * tol, want - 0.5 * tol):
        verdict = ss.course.check(key, answer[()] if isinstance(answer, np.ndarray) and answer.ndim == 0 else answer)
        assert verdict and verdict.ok is True and verdict.message == "right.", (answer, verdict)
        assert verdict.key == key and repr(verdict) == f"{key}: right."
    if want.ndim == 0:
        assert ss.course.check(key, float(want)) and ss.course.check(key, np.array(float(want)))


def _beyond(want, tol):
    """Answers just beyond the tolerance: each entry in turn (the first, the last) moved by ±1.5 tol."""
    flat = want.ravel()
    out = []
    for i in sorted({0, flat.size - 1}):
        for sign in (1, -1):
            moved = flat.copy()
            moved[i] += sign * 1.5 * tol
            out.append(moved.reshape(want.shape)[()])
    return out


def _shapes(want):
    """The right numbers in a wrong shape."""
    return [np.append(want, 0.0), want.ravel()[:-1] if want.size > 1 else np.array([want[()], want[()]]),
            np.stack([want, want]), want.ravel()[:, None] if want.size > 1 else want.reshape(1, 1)]


def _wrong_answers(key, want):
    return ([("beyond the tolerance", a) for a in _beyond(want, TOL[key])]
            + [("a slip", f()) for f in SLIPS.get(key, [])]
            + [("in other units", want * 1000), ("zero", np.zeros_like(want)[()])]
            + [("wrong shape", a) for a in _shapes(want)]
            + [("a string of it", str(want.tolist())), ("as bools", want.astype(bool)[()]),
               ("with NaN", np.where(np.arange(want.size).reshape(want.shape) == 0, np.nan, want)[()])])


@pytest.mark.parametrize("key", KEYS)
def test_wrong_answers_fail_with_a_hint_that_hides_the_answer(key, right):
    want = right[key]
    for why, answer in _wrong_answers(key, want):
        verdict = ss.course.check(key, answer)
        assert not verdict and verdict.ok is False, (why, answer)
        assert verdict.message.startswith("not yet — ") and len(verdict.message) > 20, (why, verdict)
        assert verdict.answered
        _hides(verdict.message, want, why)


@pytest.mark.parametrize("junk", JUNK, ids=lambda j: type(j).__name__ + ":" + repr(j)[:12])
@pytest.mark.parametrize("key", KEYS)
def test_answers_of_the_wrong_type_fail_friendly(key, junk, right):
    verdict = ss.course.check(key, junk)                          # never raises
    assert not verdict and isinstance(verdict, base.Verdict)
    if junk is Ellipsis:
        assert verdict.message == base.NOT_ANSWERED and not verdict.answered
    else:
        assert verdict.message.startswith("not yet — ")
    _hides(verdict.message, right[key], repr(junk))


def _hides(message, want, why):
    """No entry of the expected value appears in the message, in any usual rounding."""
    for v in np.ravel(want):
        for shown in {f"{v:.3g}", f"{v:.4g}", f"{v:.6g}", f"{v:.3f}", f"{v:.4f}", repr(float(v))}:
            digits = re.sub(r"[^0-9]", "", shown).strip("0")
            if len(digits) >= 3:                               # "0", "1" and "1e-06" say nothing
                assert shown not in message, f"{why}: the message shows the expected {shown}: {message}"


@pytest.mark.parametrize("key", KEYS)
def test_the_stub_is_not_answered_yet(key):
    for stub in (..., (..., ...), [1.0, ...]):
        verdict = ss.course.check(key, stub)
        assert not verdict and not verdict.answered
        assert str(verdict) == f"{key}: not answered yet — replace the ... with your answer"
        assert "not answered yet" in verdict._repr_markdown_()


def test_an_unknown_key_is_an_error_naming_the_keys():
    for key in ("9.9", "1.0", "11.1", 1.1, None, ""):
        with pytest.raises(ss.SwitchSurfError, match=r"unknown exercise key .*not one of '1\.1', '1\.2'"):
            ss.course.check(key, 1.0)


def test_the_course_exposes_the_check_without_loading_the_exercises_on_import():
    code = ("import sys, switchsurf as ss\n"
            "before = 'switchsurf.course.exercises' in sys.modules\n"
            "v = ss.course.check('1.1', ...)\n"
            "print(before, bool(v), ss.course.exercises.exercises()[0].key)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["False", "False", "1.1"]
    assert ss.course.exercises is course_exercises
    assert ss.course.check("1.4", RIGHT["1.4"]()) == course_exercises.check("1.4", RIGHT["1.4"]())
    assert course_exercises.exercises(chapter=3) == chapter03.EXERCISES


def test_a_judge_that_fails_is_reported_not_raised(monkeypatch):
    def broken(answer):
        raise ZeroDivisionError("in the judge")
    ex = base.Exercise("1.1", "t", "task", broken, "1")
    monkeypatch.setattr(chapter01, "EXERCISES", (ex, *chapter01.EXERCISES[1:]))
    verdict = ss.course.check("1.1", 1.0)
    assert not verdict and "could not be judged (ZeroDivisionError)" in verdict.message


# ====================================================================== the helpers

def test_number_takes_numbers_and_nothing_else():
    n = lambda a: base.number("0.1", a, 2.5, 0.01, hint="h")
    for ok in (2.5, 2.505, np.float64(2.495), np.array(2.5), np.float32(2.5)):
        assert n(ok), ok
    from fractions import Fraction
    assert n(Fraction(5, 2))
    for bad, says in ((True, "not True or False"), ("2.5", "not a string"), (np.array([2.5]), "shape (1,)"),
                      ([2.5], "a list of 1 values"), (np.nan, "NaN"), (np.inf, "infinite"), (2.5 + 0j, "complex"),
                      (None, "got a None"), (2.52, "not yet — h")):
        v = n(bad)
        assert not v and says in v.message, (bad, v.message)
    assert base.number("0.1", 7.0, 2.5, 0.01, hint="h", mistakes=((7.0, "a slip"),)).message == "not yet — a slip"


def test_array_checks_shape_type_and_values():
    a = lambda x, **kw: base.array("0.2", x, [1.0, 2.0, 3.0], 1e-6, hint="h", **kw)
    assert a([1, 2, 3]) and a((1.0, 2.0, 3.0000005)) and a(np.array([1, 2, 3], dtype=np.int8))
    assert "shape (3,)" in a([1, 2]).message and "shape (2,)" in a([1, 2]).message
    assert a([1, 2], shape_hint="count again").message == "not yet — count again"
    assert "True/False" in a([True, True, True]).message
    assert "complex" in a([1j, 2, 3]).message
    assert "not a number" in a(["1", "2", "3"]).message and "not a number" in a([1, None, 3]).message
    assert "different lengths" in a([[1, 2], [3]]).message or "not a number" in a([[1, 2], [3]]).message
    assert "NaN" in a([1, np.nan, 3]).message and "infinite" in a([1, np.inf, 3]).message
    assert a([1, 2, 3.1]).message == "not yet — h"
    assert a([3, 2, 1], mistakes=(([3, 2, 1], "reversed"),)).message == "not yet — reversed"


def test_integer_integers_and_choice():
    i = lambda x: base.integer("0.3", x, 3, hint="h", mistakes=((4, "one too many"),))
    assert i(3) and i(np.int64(3)) and i(3.0) and i(np.array(3))
    assert not i(True) and not i(2.5) and not i("3") and not i(np.nan) and not i(None)
    assert i(4).message == "not yet — one too many" and i(5).message == "not yet — h"
    assert "with a fraction" in i(2.5).message
    s = lambda x, ordered=True: base.integers("0.4", x, [1, 4, 6], hint="h", ordered=ordered)
    assert s([1, 4, 6]) and s((1, 4.0, 6)) and s(np.array([1, 4, 6])) and not s([6, 4, 1])
    assert s([6, 4, 1], ordered=False) and s({6, 4, 1}, ordered=False) and not s({6, 4, 1})
    assert not s([1, 4]) and not s([1, 4, 6.5]) and not s([1, True, 6]) and not s(5) and not s(...)
    c = lambda x: base.choice("0.5", x, "pchip", ("cubic", "akima", "pchip"), hint="h")
    assert c("pchip") and c("  PCHIP ") and c("pchip")
    assert c("cubic").message == "not yet — h"
    assert "one of" in c("spline").message and "as a string" in c(3).message and not c(...).answered


def test_verdicts_are_truthy_only_when_right_and_show_one_line():
    r, w, u = base.right("0.6"), base.wrong("0.6", "look again"), base.not_answered("0.6")
    assert bool(r) and not w and not u
    assert str(r) == "0.6: right." and str(w) == "0.6: not yet — look again"
    assert r._repr_markdown_().endswith("**0.6**: right.") and "look again" in w._repr_markdown_()
    both = base.all_of("0.7", [r, w])
    assert not both and both.key == "0.7" and both.message == w.message
    assert base.all_of("0.7", [r, r]) and not base.all_of("0.7", [u, r]).answered


# ====================================================================== the notebooks

def _cells(path):
    return json.loads(path.read_text(encoding="utf-8"))["cells"]


def _source(cell):
    return "".join(cell["source"])


CHAPTER_NUMBERS = sorted({ex.chapter for ex in EXERCISES})


@pytest.mark.parametrize("chapter", CHAPTER_NUMBERS)
def test_each_chapter_ends_with_its_exercises(chapter):
    """The notebook's last section is "Exercises": per exercise its task (with the tolerance, and
    "harder" when marked), the stub ``answer = ...`` and the check of its key, in order."""
    (path,) = NOTEBOOKS.glob(f"{chapter:02d}-*.ipynb")
    cells = _cells(path)
    start = next(i for i, c in enumerate(cells) if c["cell_type"] == "markdown" and _source(c).startswith("## Exercises"))
    rest = cells[start + 1:]
    wanted = course_exercises.exercises(chapter)
    assert len(rest) == 3 * len(wanted), f"{path.name}: the Exercises section is not the notebook's end"
    for ex, (task, stub, check) in zip(wanted, zip(rest[0::3], rest[1::3], rest[2::3])):
        text = _source(task)
        assert task["cell_type"] == "markdown" and text.startswith(f"### {ex.key} ")
        assert "Right within" in text and ("(harder)" in text) == ex.harder, ex.key
        assert stub["cell_type"] == "code" and re.search(r"^answer = \.\.\.", _source(stub), re.M), ex.key
        assert _source(check).strip() == f'ss.course.check("{ex.key}", answer)'
        assert not stub.get("outputs") and not check.get("outputs")


@pytest.mark.parametrize("chapter", CHAPTER_NUMBERS)
def test_each_chapter_has_a_solutions_notebook_asserting_every_check(chapter):
    (path,) = NOTEBOOKS.glob(f"{chapter:02d}-*.ipynb")
    solutions = NOTEBOOKS / "solutions" / f"{path.stem}-solutions.ipynb"
    assert solutions.is_file(), f"no {solutions.relative_to(REPO)}"
    code = "\n".join(_source(c) for c in _cells(solutions) if c["cell_type"] == "code")
    for ex in course_exercises.exercises(chapter):
        assert f'assert ss.course.check("{ex.key}", answer)' in code, ex.key
    assert "answer = ..." not in code


def test_the_printed_matrices_are_the_modules():
    """Exercises 1.2 and 1.4 print their matrix in the answer cell: it is the one the check uses."""
    cells = {_source(c).split("\n")[0]: _source(c) for c in _cells(NOTEBOOKS / "01-rotations.ipynb")}
    for name, matrix in (("A_given", chapter01.given_matrix()), ("A_locked", chapter01.locked_matrix())):
        (text,) = [t for first, t in cells.items() if first.startswith(f"{name} = np.array(")]
        printed = np.array(ast.literal_eval(text.split("np.array(", 1)[1].split(")\n", 1)[0]))
        assert np.abs(printed - matrix).max() < 1e-14


def test_the_hidden_numbers_are_what_the_tasks_say():
    """Spot checks that the module's data are those the tasks quote (the solutions use the quoted ones)."""
    assert _center().S_range == (0.0, 30.0)
    assert chapter02.RIGHT_OFFSET == -0.748034 and chapter04.SECTION_S == _section().S == 14.5
    assert ss.demo.load()[1][chapter05.NODE_SECTION].S == 9.0
