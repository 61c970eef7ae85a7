"""The exercises of chapters 6–9: right answers computed here pass, wrong ones fail.

Every right answer is computed in this file on its own road — finite
differences, root finders, literal loops, the library's full builds — not
taken from the exercise modules. Every check is then fed wrong numbers just
beyond its tolerance, wrong shapes, wrong types, None, NaN, a string, a bool
and the stub ``...``, and held to failing; no message may show the expected
value. The notebooks hold an exercise cell pair for every key, and the
solutions notebooks assert every check of their chapter.
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest
from scipy import integrate, interpolate, optimize

import switchsurf as ss
from switchsurf.course.exercises import chapter06, chapter07, chapter08, chapter09, chapter10, check, exercises

REPO = Path(__file__).resolve().parents[1]
NOTEBOOKS = {6: "06-switch-surface", 7: "07-spline-choices", 8: "08-real-crossing", 9: "09-wheel-on-the-switch", 10: "10-wheelset"}


# ------------------------------------------------------------ independent truths
@pytest.fixture(scope="module")
def surface():
    track, sections = ss.demo.load()
    return ss.SwitchSurface(track.right, sections)


@pytest.fixture(scope="module")
def demo():
    return ss.demo.load()


@pytest.fixture(scope="module")
def crossing():
    uk = ss.read_slices(ss.demo.contact_path("uk_interrupt_v1.slcs"), profile_scale=1000.0)
    return uk, ss.SwitchSurface.from_slices(uk)


@pytest.fixture(scope="module")
def switch_wheel(demo):
    track, sections = demo
    incoming, outgoing = ss.demo.load_end_profiles()
    switch = ss.SwitchSurface(track.right, sections, incoming=incoming, outgoing=outgoing)
    return switch, ss.read_wheel(ss.demo.contact_path("MBench_S1002_v3.prw"), nominal_radius=0.46)


def differences(surf, seg, t, S, h):
    """r_t, r_S, r_tt, r_tS, r_SS of surf.point by central differences of step h."""
    P = lambda t, S: surf.point(seg, t, S)  # noqa: E731
    return ((P(t + h, S) - P(t - h, S)) / (2 * h), (P(t, S + h) - P(t, S - h)) / (2 * h),
            (P(t + h, S) - 2 * P(t, S) + P(t - h, S)) / h**2,
            (P(t + h, S + h) - P(t + h, S - h) - P(t - h, S + h) + P(t - h, S - h)) / (4 * h * h),
            (P(t, S + h) - 2 * P(t, S) + P(t, S - h)) / h**2)


def upward_normal(r_t, r_S):
    n = np.cross(r_t, r_S)
    n = n / np.linalg.norm(n, axis=-1, keepdims=True)
    return n * np.sign(n[..., 2:3])


def breakpoint_excursion(surf, n=1201):
    worst = 0.0
    for a, b in zip(surf.S_sections[:-1], surf.S_sections[1:]):
        z = surf.local_point(1, 0.0, np.linspace(a, b, n))[:, 1]
        worst = max(worst, z.max() - max(z[0], z[-1]), min(z[0], z[-1]) - z.min())
    return worst


@pytest.fixture(scope="module")
def truths(surface, demo, crossing, switch_wheel):
    """Every right answer, each computed on a road of its own."""
    track, sections = demo
    r_t, r_S, r_tt, r_tS, r_SS = differences(surface, 0, 0.5, 15.0, 1e-4)
    n = upward_normal(r_t, r_S)
    a, b = surface.normal(0, 1.0, 10.0), surface.normal(1, 0.0, 10.0)
    # 6.2: the normals by differences too, every 0.5 mm, and the largest angle
    S6 = np.linspace(24.0, 24.8, 1601)
    n1, n2 = (upward_normal(*differences(surface, j, t, S6, 1e-5)[:2]) for j, t in ((0, 1.0 - 1e-5), (1, 1e-5)))
    largest = S6[np.argmax(np.arccos(np.clip(np.einsum("ij,ij->i", n1, n2), -1, 1)))]
    # 6.3: the segment whose ends straddle y = 0, then brentq
    ends = [surface.local_point(j, np.array([0.0, 1.0]), 15.0)[:, 0] for j in range(surface.n_segments)]
    j = next(j for j, e in enumerate(ends) if e.min() <= 0.0 <= e.max())
    t = optimize.brentq(lambda t: surface.local_point(j, t, 15.0)[0], 0.0, 1.0, xtol=1e-14)
    # 7.3: the fundamental forms
    E, F, G = r_t @ r_t, r_t @ r_S, r_S @ r_S
    L, M, N = r_tt @ n, r_tS @ n, r_SS @ n
    H, K = (E * N - 2 * F * M + G * L) / (2 * (E * G - F * F)), (L * N - M * M) / (E * G - F * F)
    kappa = max((H - math.sqrt(H * H - K), H + math.sqrt(H * H - K)), key=abs)
    # 7.4: arc length by quadrature
    sec = sections[0]
    y0, y1 = surface.local_point(0, np.array([0.0, 1.0]), sec.S)[:, 0]
    arc = lambda u, v: integrate.quad(lambda y: math.hypot(1.0, sec(y, nu=1)), u, v, epsabs=1e-14, limit=200)[0]  # noqa: E731
    y_arc = optimize.brentq(lambda y: arc(y, y0) - 0.5 * arc(y1, y0), min(y0, y1), max(y0, y1), xtol=1e-14)
    # 8.1: the library's full build at the coarser step
    uk, surf = crossing
    N_coarse = ss.PartsSurface(uk, ds=0.8e-3).n_points
    # 8.2: a literal loop over the intervals
    S8 = chapter08.POSITIONS
    h8 = [S8[i + 1] - S8[i] for i in range(len(S8) - 1)]
    sparse = [i for i in range(len(h8)) if (i > 0 and h8[i] > 10 * h8[i - 1])
              or (i + 1 < len(h8) and h8[i] > 10 * h8[i + 1])]
    # 8.3: v* from a dense sampling of y(S, v) and a root finder on the first bracket
    v = np.linspace(0, surf.n_points - 1, 40 * (surf.n_points - 1) + 1)
    yv = surf.local_point_v(v, np.full_like(v, 0.130))[:, 0] + 0.060
    i = int(np.flatnonzero(np.isfinite(yv[:-1]) & (np.sign(yv[:-1]) != np.sign(yv[1:])))[0])
    v_star = optimize.brentq(lambda q: float(surf.local_point_v(np.array([q]), np.array([0.130]))[0, 0]) + 0.060,
                             v[i], v[i + 1], xtol=1e-12)
    # 9.1: a grid, 9.2: the profile, 9.3: a bisection of its own
    switch, wheel = switch_wheel
    s = np.linspace(0.0, wheel.length, 6001)
    y_w, z_w = wheel.point(s)
    rho = wheel.nominal_radius - z_w
    phi = np.linspace(-0.008, 0.008, 33)[:, None]
    X = 10.0 + rho * np.sin(phi)
    G9 = wheel.nominal_radius - rho * np.cos(phi) - switch.height(X, np.broadcast_to(y_w, X.shape))
    touch = ss.first_touch(switch, wheel, 16.09, 0.0)
    stock, blade = sorted(touch.contacts, key=lambda c: c.y)
    radius = {c: wheel.nominal_radius - float(wheel.point(c.s_wheel)[1]) for c in (stock, blade)}
    lo, hi = 15.0, 17.0                         # the stock rail carries at 15 m, the blade at 17 m
    assert ss.first_touch(switch, wheel, lo, 0.003).contacts[0].y < 0 < ss.first_touch(switch, wheel, hi, 0.003).contacts[0].y
    while hi - lo > 1e-5:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ss.first_touch(switch, wheel, mid, 0.003).contacts[0].y < 0 else (lo, mid)
    # 10: the continuous Δr's harmonic integral by quadrature, λ(A) = 0.1 by its own root finder
    def lam(A):
        dr = lambda tau: chapter10.rolling_radius_difference(A * math.sin(tau)) * math.sin(tau)  # noqa: E731
        return integrate.quad(dr, 0.0, 2 * math.pi, points=[math.pi / 2, math.pi, 1.5 * math.pi],
                              epsabs=1e-15, limit=200)[0] / math.pi / (2 * A)
    lam6 = lam(0.006)
    A10 = optimize.brentq(lambda A: lam(A) - 0.1, 0.0055, 0.0095, xtol=1e-12)
    return {"10.1": lam6, "10.2": 2 * math.pi * math.sqrt(0.75 * 0.46 / lam6), "10.3": A10,
            "6.1": math.atan2(np.linalg.norm(np.cross(a, b)), a @ b), "6.2": largest, "6.3": (j, t),
            "7.1": breakpoint_excursion(surface), "7.3": kappa, "7.4": y_arc,
            "7.2": {k for k in chapter07.LONGITUDINAL_KINDS
                    if breakpoint_excursion(ss.SwitchSurface(track.right, sections, longitudinal=k), 601) <= 1e-7},
            "8.1": N_coarse, "8.2": sparse, "8.3": v_star, "9.1": -np.nanmin(G9),
            "9.2": radius[blade] - radius[stock], "9.3": 0.5 * (lo + hi)}


KEYS = ["6.1", "6.2", "6.3", "7.1", "7.2", "7.3", "7.4", "8.1", "8.2", "8.3", "9.1", "9.2", "9.3",
        "10.1", "10.2", "10.3"]
#: Absolute tolerances of the numeric answers, as the tasks state them.
TOL = {"6.1": 1e-6, "6.2": 0.01, "7.1": 1e-6, "7.3": 0.01, "7.4": 1e-6, "8.3": 1e-6, "9.1": 1e-6, "9.2": 1e-6,
       "9.3": 1e-3, "10.1": 1e-4, "10.2": 0.01, "10.3": 1e-5}


def test_chapters_6_to_10_have_their_exercises():
    for n in (6, 7, 8, 9, 10):
        keys = [ex.key for ex in exercises(n)]
        assert len(keys) >= 2 and keys == [k for k in KEYS if k.startswith(f"{n}.")]
        for ex in exercises(n):
            assert ex.title and ex.task and ex.tolerance
    assert {ex.key for ex in exercises() if ex.harder} >= {"7.3", "8.3", "9.3", "10.3"}


@pytest.mark.parametrize("key", KEYS)
def test_the_right_answer_passes(key, truths):
    verdict = check(key, truths[key])
    assert verdict and verdict.message == "right." and verdict.key == key


def test_the_solutions_ways_pass_too(truths):
    """Answers in the other forms a student may give them: lists, tuples, numpy scalars, sets."""
    assert check("6.1", np.float64(truths["6.1"])) and check("6.2", np.array(truths["6.2"]))
    assert check("6.3", [np.int64(truths["6.3"][0]), np.float64(truths["6.3"][1])])
    assert check("7.2", sorted(truths["7.2"])) and check("7.2", tuple(s.upper() for s in truths["7.2"]))
    assert check("8.1", float(truths["8.1"])) and check("8.1", np.int32(truths["8.1"]))
    assert check("8.2", np.array(truths["8.2"])) and check("8.2", set(truths["8.2"]))
    assert check("9.1", np.float64(truths["9.1"])) and check("9.3", np.array(truths["9.3"]))


def test_independent_truths_agree_with_the_modules_well_within_tolerance(truths):
    assert abs(truths["6.2"] - chapter06._largest_crease()) < 1e-3
    assert abs(truths["7.3"] - max(chapter07._curvatures(), key=abs)) < 1e-4
    assert abs(truths["9.3"] - chapter09._transfer()) < 1e-4
    for key in ("6.1", "7.1", "7.4", "8.3", "9.1", "9.2"):
        fn = {"6.1": chapter06._crease, "7.1": chapter07._overshoot, "7.4": lambda: chapter07._arc_y()[0],
              "8.3": chapter08._v_star, "9.1": chapter09._lift,
              "9.2": lambda: chapter09._radii()[1] - chapter09._radii()[0]}[key]
        assert abs(truths[key] - fn()) < TOL[key] / 10, key
    assert abs(truths["10.1"] - chapter10.conicity(0.006)) < 1e-10             # the closed form, to quadrature
    assert abs(truths["10.3"] - chapter10._amplitude()) < 1e-9


def test_the_sampled_conicity_is_within_tolerance_of_the_closed_form(truths):
    """What a student computes from the samples (and ss.equivalent_conicity, where it is) passes 10.1 and 10.3."""
    y, dr = chapter10.samples()
    tau = np.linspace(0.0, 2 * np.pi, 4096, endpoint=False)

    def sampled(A):
        return 2 * np.mean(np.interp(A * np.sin(tau), y, dr) * np.sin(tau)) / (2 * A)

    assert abs(sampled(0.006) - truths["10.1"]) < 0.2 * TOL["10.1"]
    assert check("10.1", sampled(0.006))
    assert check("10.3", optimize.brentq(lambda A: sampled(A) - 0.1, 0.0051, 0.0099, xtol=1e-10))
    if not hasattr(ss, "equivalent_conicity"):
        pytest.skip("ss.equivalent_conicity is not in this tree (the wheelset branch adds it)")
    assert abs(float(ss.equivalent_conicity(y, dr, 0.006)) - truths["10.1"]) < 0.2 * TOL["10.1"]


def beyond(key, right):
    """Wrong numbers just beyond the tolerance, on either side (one entry of an array)."""
    tol = TOL[key]
    if np.ndim(right) == 0:
        return [right + 1.5 * tol, right - 1.5 * tol]
    out = []
    for i in range(np.size(right)):
        for sign in (1, -1):
            w = np.array(right, dtype=float)
            w.flat[i] += sign * 1.5 * tol
            out.append(w)
    return out


@pytest.mark.parametrize("key", [k for k in KEYS if k in TOL])
def test_numbers_just_beyond_the_tolerance_fail(key, truths):
    for w in beyond(key, truths[key]):
        verdict = check(key, w)
        assert not verdict and verdict.answered and verdict.message.startswith("not yet — "), (key, w)


def test_wrong_counts_sets_and_pairs_fail(truths):
    j, t = truths["6.3"]
    for w in [(j, t + 2e-6), (j, t - 2e-6), (j - 1, t), ((j + 1) % 3, t), (t, j), (j,), (j, t, 0.0), [j + 0.5, t]]:
        assert not check("6.3", w), w
    right = truths["7.2"]
    for w in [right | {"akima"}, right - {next(iter(right))}, set(), set(chapter07.LONGITUDINAL_KINDS),
              right | {"smoothing"}, {"pchip, linear"}]:
        assert not check("7.2", w), w
    for w in [truths["8.1"] + 1, truths["8.1"] - 1, truths["8.1"] + 0.5, -truths["8.1"]]:
        assert not check("8.1", w), w
    sparse = truths["8.2"]
    for w in [sparse[1:], sparse + [sparse[-1] + 1], [i + 1 for i in sparse], [i - 1 for i in sparse], [],
              [float(i) + 0.5 for i in sparse]]:
        assert not check("8.2", w), w


@pytest.mark.parametrize("key", KEYS)
def test_wrong_types_shapes_none_nan_and_the_stub_fail_without_raising(key, truths):
    right = truths[key]
    bad = [None, "0.1", "", b"1", True, False, np.bool_(True), float("nan"), float("inf"), -np.inf, {"a": 1},
           set(), [], object(), [[1.0, 2.0], [3.0]], 1j, np.array([np.nan, 1.0, 2.0]), np.array(["1.0"]),
           np.full((7, 5), 0.1), np.zeros((0,)), lambda: 1.0, float]
    if np.ndim(right) == 0 and not isinstance(right, (set, list, tuple)):
        bad += [np.array([right, right]), [right], (right, right), str(right)]
    for w in bad:
        verdict = check(key, w)
        assert not verdict and verdict.answered, (key, w)
        assert verdict.message.startswith("not yet — ")
    for stub in (..., (..., ...), [1.0, ...]):
        verdict = check(key, stub)
        assert not verdict and not verdict.answered and "not answered yet" in verdict.message, (key, stub)


def shown(value):
    """The ways a number might be written in a message."""
    out = set()
    for v in np.ravel(np.asarray(value, dtype=float)):
        for scale in (1.0, 1e3, 1e6):
            for fmt in ("{:.3g}", "{:.4g}", "{:.6g}", "{:.3f}", "{:.4f}", "{:.6f}", "{!r}"):
                text = fmt.format(scale * float(v))
                if len(text.strip("-0.")) >= 3:
                    out.add(text)
    return out


@pytest.mark.parametrize("key", KEYS)
def test_no_message_shows_the_expected_value(key, truths):
    right = truths[key]
    answers = [..., None, "x", float("nan"), True, [1.0, 2.0]]
    if key in TOL:
        answers += beyond(key, right) + [np.asarray(right) * 1000, -np.asarray(right), np.asarray(right) + 1.0]
    if key == "6.3":
        answers += [(right[0], right[1] + 0.3), (right[0] + 1, right[1])]
    if key == "8.1":
        answers += [right + 1, right - 1, 534]
    messages = [check(key, a).message for a in answers]
    if key in ("7.2", "8.2"):
        return                      # the kinds' names and small indices are part of every task's text
    forms = shown(right[1]) if key == "6.3" else shown(right) | {str(right)}
    for m in messages:
        for f in forms:
            assert f not in m, (key, f, m)


def test_the_known_mistakes_get_their_own_hints(truths, surface):
    assert "degrees" in check("6.1", np.degrees(truths["6.1"])).message
    assert "π minus" in check("6.1", np.pi - truths["6.1"]).message
    assert "between the sections" in check("6.2", 26.0).message
    assert "millimetres" in check("7.1", 1000 * truths["7.1"]).message
    assert "sign" in check("7.3", -truths["7.3"]).message
    assert "along the track" in check("7.3", min(chapter07._curvatures(), key=abs)).message
    assert "linearly in y" in check("7.4", chapter07._arc_y()[1]).message
    assert "N = 1 + Σ n_p" in check("8.1", truths["8.1"] - 1).message
    assert "0.5 mm" in check("8.1", chapter08.crossing().n_points).message
    assert "next" in check("8.2", [i for i in truths["8.2"] if i > 0]).message
    assert "sign" in check("9.1", -truths["9.1"]).message
    assert "blade minus" in check("9.2", -truths["9.2"]).message
    assert "tread's conicity alone" in check("10.1", 0.05).message
    assert "twice" in check("10.1", 2 * truths["10.1"]).message
    assert "tread's cone" in check("10.2", 2 * math.pi * math.sqrt(0.75 * 0.46 / 0.05)).message
    assert "millimetres" in check("10.3", 1000 * truths["10.3"]).message


def cells(path):
    return json.loads(path.read_text(encoding="utf-8"))["cells"]


@pytest.mark.parametrize("chapter", sorted(NOTEBOOKS))
def test_each_notebook_ends_with_its_exercises_and_its_solutions_assert_them(chapter):
    nb = cells(REPO / "notebooks" / f"{NOTEBOOKS[chapter]}.ipynb")
    start = next(i for i, c in enumerate(nb) if c["cell_type"] == "markdown" and "".join(c["source"]).startswith("## Exercises"))
    tail = nb[start + 1:]
    keys = [ex.key for ex in exercises(chapter)]
    assert len(tail) == 3 * len(keys), "per exercise: the task, the stub, the check — and nothing after them"
    for k, key in enumerate(keys):
        task, stub, call = tail[3 * k: 3 * k + 3]
        assert task["cell_type"] == "markdown" and "".join(task["source"]).startswith(f"### {key} ·")
        assert "Right" in "".join(task["source"])
        assert ("(harder)" in "".join(task["source"])) == exercises(chapter)[k].harder
        assert "".join(stub["source"]).startswith("answer = ...") and not stub["outputs"]
        assert "".join(call["source"]) == f'ss.course.check("{key}", answer)' and not call["outputs"]
    solution = "\n".join("".join(c["source"]) for c in cells(
        REPO / "notebooks" / "solutions" / f"{NOTEBOOKS[chapter]}-solutions.ipynb") if c["cell_type"] == "code")
    for key in keys:
        assert f'assert ss.course.check("{key}", answer)' in solution


def test_the_teachers_page_lists_every_exercise():
    """docs/course/teacher.md builds its tables with exercise_table(N) for every chapter; they hold every key."""
    from switchsurf.course.exercises.catalogue import exercise_table

    page = (REPO / "docs" / "course" / "teacher.md").read_text(encoding="utf-8")
    assert page.startswith("---\nfile_format: mystnb\n")          # myst-nb runs its cells when the site is built
    assert "render_markdown_format: gfm" in page                  # so that the tables are tables
    chapters = sorted({ex.chapter for ex in exercises()})
    for n in range(1, 11):
        assert f"exercise_table({n})" in page, n
    for n in chapters:
        table = exercise_table(n).splitlines()
        assert len(table) == 2 + len(exercises(n))
        for row, ex in zip(table[2:], exercises(n)):
            assert row.startswith(f"| **{ex.key}** ") and row.count(" | ") == 2
            assert ex.tolerance in row and (("*(harder)*" in row) == ex.harder)
    every = exercise_table()
    assert all(f"**{ex.key}**" in every for ex in exercises())
    assert exercise_table(99) == ""
