"""The browser check itself, on two small fixture notebooks.

``slider_ok.ipynb`` has one slider ``a`` whose callback prints
``amplitude: <a>`` and draws a*sin(x). ``slider_broken.ipynb`` is the same
page with a deliberately broken callback: it opens fine, and fails as soon as
the slider moves. The same check passes on the first and must fail on the
second, which shows the suite catches a widget that stops working.
"""

import re
import sys
from pathlib import Path

import pytest

from conftest import UPDATE_TIMEOUT

OK = "tests/browser/fixtures/slider_ok.ipynb"
BROKEN = "tests/browser/fixtures/slider_broken.ipynb"


def printed_amplitude(nb) -> str:
    m = re.search(r"amplitude: (\S+)", nb.text("a"))
    assert m, f"no 'amplitude:' line under slider a; the output reads:\n{nb.text('a')}"
    return m.group(1)


def check_amplitude_slider(nb, timeout: float = UPDATE_TIMEOUT) -> None:
    """Move ``a`` by keyboard, by mouse and by typing; after each move the
    printed amplitude must equal the slider's readout and the figure must be
    redrawn. Raises AssertionError when the page does not follow."""
    assert nb.value("a") == "1.00"
    assert printed_amplitude(nb) == "1.00"

    value = nb.move_and_wait("a", lambda: nb.press("a", "ArrowRight"), "a-keyboard-right", timeout)
    assert value == "1.25"  # one step of 0.25
    assert printed_amplitude(nb) == value

    value = nb.move_and_wait("a", lambda: nb.drag("a", 0.9), "a-mouse-drag", timeout)
    assert float(value) > 2.0
    assert printed_amplitude(nb) == value

    value = nb.move_and_wait("a", lambda: nb.type_value("a", "0.5"), "a-typed-0.5", timeout)
    assert value == "0.50"
    assert printed_amplitude(nb) == value


def test_slider_redraws_text_and_figure(open_notebook):
    nb = open_notebook(OK)
    # the served kernel is this environment's Python
    line = nb.page.get_by_text(re.compile(r"^kernel prefix: ")).inner_text()
    assert Path(line.split(":", 1)[1].strip()) == Path(sys.prefix)
    check_amplitude_slider(nb)


def test_broken_callback_fails_the_check(open_notebook):
    from playwright.sync_api import expect

    nb = open_notebook(BROKEN)
    # The page looks right before anything moves ...
    assert printed_amplitude(nb) == "1.00"
    assert nb.figure("a").count() == 1
    # ... and the check reports the failure once the slider moves.
    with pytest.raises(AssertionError, match="figure"):
        check_amplitude_slider(nb, timeout=3000)
    expect(nb.output("a")).to_contain_text("deliberately broken callback")
    nb.shot("traceback-shown")
