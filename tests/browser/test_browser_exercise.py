"""An exercise answered in JupyterLab, as a student answers it.

JupyterLab is started as ``make lab`` starts it, on a copy of
``notebooks/``. The test opens chapter 8, runs its first cell (the imports),
goes to exercise 8.2's stub cell, types a wrong answer and runs it and the
check below it, and sees *not yet* with a hint; then replaces it with the few
lines of NumPy that answer the task, runs both cells again, and sees
*right*. The answer typed is worked out in the cell itself, from the task's
data, as a student would.

Every wait is bounded; a page that does not show what it should fails the
test with a screenshot and the tail of the JupyterLab log.
"""

import re

from conftest import NOTEBOOK_LOAD_TIMEOUT, UPDATE_TIMEOUT
from test_browser_lab import open_in_lab, own_session  # noqa: F401  (own_session: a fixture)

NOTEBOOK = "08-real-crossing.ipynb"
KEY = "8.2"
#: The stub cell of exercise 8.2 ends in this comment.
STUB = "# a list of interval indices"
#: One interval of the answer left out: the check must say "not yet".
WRONG = "answer = [4, 9]"
#: The task's rule, written out as a student would (one line: typed text is inserted as is).
RIGHT = ("S = np.array([0.0, 3.0, 3.2, 3.5, 3.9, 8.4, 8.5, 8.6, 8.65, 8.7, 10.9, 11.2, 11.5, 13.9]); "
         "h = np.diff(S); answer = [i for i in range(h.size) if (i > 0 and h[i] > 10 * h[i - 1]) "
         "or (i + 1 < h.size and h[i] > 10 * h[i + 1])]")


CODE_CELLS = ".jp-NotebookPanel .jp-CodeCell"


def code_cell(page, text):
    """The notebook's first code cell whose source holds ``text`` now, held by its place in the notebook
    (so that it is still found once its source has been replaced)."""
    sources = page.locator(CODE_CELLS).evaluate_all("cells => cells.map(c => c.textContent)")
    places = [i for i, source in enumerate(sources) if text in source]
    assert places, f"no code cell holds {text!r}"
    return page.locator(CODE_CELLS).nth(places[0])


def answer_and_check(page, stub, check, source, shots, name):
    """Replace the stub cell's source with ``source``, run it and the check below; return the check's output."""
    from playwright.sync_api import expect

    stub.scroll_into_view_if_needed()
    stub.locator(".cm-content").click()
    page.keyboard.press("Control+A")
    page.keyboard.insert_text(source)
    expect(stub.locator(".cm-content")).to_contain_text(source.split(";")[0])
    before = check.locator(".jp-InputPrompt").inner_text()
    page.keyboard.press("Shift+Enter")            # runs the stub cell, selects the check cell
    page.keyboard.press("Shift+Enter")            # runs the check
    expect(check.locator(".jp-InputPrompt")).not_to_have_text(before, timeout=UPDATE_TIMEOUT)
    expect(check.locator(".jp-InputPrompt")).to_have_text(re.compile(r"\[\d+\]"), timeout=UPDATE_TIMEOUT)
    output = check.locator(".jp-OutputArea-output")
    expect(output).to_have_count(1, timeout=UPDATE_TIMEOUT)
    check.scroll_into_view_if_needed()
    check.screenshot(path=str(shots / f"{name}.png"))
    return output.first


def test_lab_exercise_8_2_says_not_yet_then_right(page, lab_server, own_session, request):
    from playwright.sync_api import Error, expect

    shots, failed = open_in_lab(page, lab_server, NOTEBOOK, request)

    try:
        imports = code_cell(page, "import switchsurf as ss")
        imports.locator(".cm-content").click()
        page.keyboard.press("Shift+Enter")
        expect(imports.locator(".jp-InputPrompt")).to_have_text(re.compile(r"\[1\]"),
                                                                timeout=NOTEBOOK_LOAD_TIMEOUT)
        stub = code_cell(page, STUB)
        check = code_cell(page, f'ss.course.check("{KEY}", answer)')
    except (AssertionError, Error) as exc:
        raise failed("the first cell did not run, or the exercise's cells are not there", exc) from None

    try:
        verdict = answer_and_check(page, stub, check, WRONG, shots, "01-wrong")
        expect(verdict).to_contain_text(f"{KEY}: not yet")
        expect(verdict).to_contain_text("next")           # the hint of the one-sided rule
        assert "[0, 4, 9]" not in verdict.inner_text()
    except (AssertionError, Error) as exc:
        raise failed("a wrong answer did not get 'not yet' with its hint", exc) from None

    try:
        verdict = answer_and_check(page, stub, check, RIGHT, shots, "02-right")
        expect(verdict).to_contain_text(f"{KEY}: right.")
        expect(check.locator(".jp-OutputArea-output")).to_have_count(1)   # the old verdict is gone
        expect(stub.locator(".jp-OutputArea-output")).to_have_count(0)    # an assignment prints nothing
    except (AssertionError, Error) as exc:
        raise failed("the right answer did not get 'right.'", exc) from None
