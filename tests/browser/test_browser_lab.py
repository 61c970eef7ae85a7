"""The course as students open it: JupyterLab, Run All Cells, move a slider.

JupyterLab is started as ``make lab`` starts it (127.0.0.1, a token) on a
copy of ``notebooks/``. The test opens notebook 05, waits until its kernel
is ready, runs every cell from the *Run* menu, moves the t slider by keyboard
and by typing, and checks after each move that the printed point is
``SwitchSurface.local_point`` at the sliders' readouts (the check of the
Voilà test, ``test_browser_course.py``).

Every wait is bounded; a page that does not show what it should fails the
test with a screenshot and the tail of the JupyterLab log. Nothing is
reloaded or retried.
"""

import re
import time
import urllib.request

import numpy as np
import pytest

from conftest import NOTEBOOK_LOAD_TIMEOUT, REPO, SCREENSHOTS, UPDATE_TIMEOUT, NotebookPage
from test_browser_course import check_point, printed_point

NOTEBOOK = "05-node-interpolation.ipynb"
#: s: the kernel of a freshly opened notebook started and connected
KERNEL_READY_TIMEOUT = 60.0
#: The notebook's last cell prints this once every cell before it has run.
LAST_LINE = "agrees with surface.local_point to 1e-12 m: True"


@pytest.fixture(scope="module")
def demo_surface():
    """The surface notebook 05 builds: the demo sections along the right rail."""
    import switchsurf as ss

    track, sections = ss.demo.load()
    return ss.SwitchSurface(track.right, sections)


class Failure:
    """Turn a failed step into an AssertionError with a screenshot and the server log."""

    def __init__(self, page, server, shots):
        self.page, self.server, self.shots = page, server, shots

    def __call__(self, what, error):
        from playwright.sync_api import Error

        shot = self.shots / "99-failed.png"
        try:
            self.page.screenshot(path=str(shot), full_page=True)
        except Error:
            shot = "(no screenshot: the page is gone)"
        return AssertionError(f"JupyterLab: {what}: {error.__class__.__name__}: {error}\n"
                              f"screenshot {shot}; JupyterLab log:\n{self.server.log_tail()}")


def wait_for_kernel(server, deadline):
    """Until the server has one session whose kernel is idle with a client connected.

    On first opening a notebook JupyterLab may start a kernel, replace it
    and connect to the second; cells run before that are lost, so the test
    waits for the settled state instead of for the first 'idle'.
    """
    while True:
        kernels, sessions = server.api("kernels"), server.api("sessions")
        if (len(sessions) == 1 and len(kernels) == 1 and sessions[0]["kernel"]["id"] == kernels[0]["id"]
                and kernels[0]["execution_state"] == "idle" and kernels[0]["connections"] > 0):
            return kernels[0]
        if time.monotonic() > deadline:
            raise TimeoutError(f"no settled kernel: kernels {kernels}, sessions {sessions}")
        time.sleep(0.2)


def open_in_lab(page, lab_server, notebook, request):
    """Open ``notebook`` (the repository's own, copied) in JupyterLab and wait for its settled, idle kernel.

    Returns ``(shots, failed)``: the test's screenshot folder and its :class:`Failure`.
    """
    from playwright.sync_api import Error, expect

    assert (lab_server.root / notebook).read_bytes() == (REPO / "notebooks" / notebook).read_bytes()
    shots = SCREENSHOTS / re.sub(r"[^\w.-]+", "_", request.node.name)
    shots.mkdir(parents=True, exist_ok=True)
    page.set_default_timeout(UPDATE_TIMEOUT)
    failed = Failure(page, lab_server, shots)
    try:
        page.goto(lab_server.tree_url(notebook), wait_until="commit", timeout=NOTEBOOK_LOAD_TIMEOUT)
        expect(page.locator(".jp-NotebookPanel .jp-Cell").first).to_be_visible(timeout=NOTEBOOK_LOAD_TIMEOUT)
        wait_for_kernel(lab_server, time.monotonic() + KERNEL_READY_TIMEOUT)
        expect(page.locator('.jp-Notebook-ExecutionIndicator[data-status="idle"]')).to_have_count(
            1, timeout=UPDATE_TIMEOUT)
    except (AssertionError, Error, TimeoutError) as exc:
        raise failed(f"{notebook} did not open with a ready kernel", exc) from None
    return shots, failed


@pytest.fixture
def own_session(lab_server):
    """Shut down, after the test, the sessions and kernels it opened: every JupyterLab test waits for
    the one kernel of its own notebook, whichever ran before it."""
    yield
    for session in lab_server.api("sessions"):
        req = urllib.request.Request(f"{lab_server.url}/api/sessions/{session['id']}?token={lab_server.token}",
                                     method="DELETE")
        urllib.request.urlopen(req, timeout=10).close()
    deadline = time.monotonic() + KERNEL_READY_TIMEOUT
    while lab_server.api("kernels") or lab_server.api("sessions"):
        assert time.monotonic() < deadline, "the kernels of the test did not shut down"
        time.sleep(0.2)


def test_lab_runs_notebook_05_and_its_point_follows_the_t_slider(page, lab_server, own_session, demo_surface,
                                                                  request):
    from playwright.sync_api import Error, expect

    shots, failed = open_in_lab(page, lab_server, NOTEBOOK, request)
    nb = NotebookPage(page=page, name=request.node.name, shots=shots)
    page.screenshot(path=str(shots / "00-opened.png"))

    try:
        page.locator(".lm-MenuBar-itemLabel", has_text=re.compile(r"^Run$")).click()
        page.locator(".lm-Menu-item", has=page.locator(".lm-Menu-itemLabel",
                                                       has_text=re.compile(r"^Run All Cells$"))).click()
        # every cell has run once the last one has printed its check
        expect(page.get_by_text(LAST_LINE)).to_be_visible(timeout=NOTEBOOK_LOAD_TIMEOUT)
        nb.slider("t").scroll_into_view_if_needed()
        expect(nb.output("t").locator(".jp-RenderedText").first).to_contain_text("interpolated point:")
        expect(nb.figure("t")).to_have_count(1)
    except (AssertionError, Error) as exc:
        raise failed("Run All Cells did not show the widget, its text and its figure", exc) from None
    nb.shot("after-run-all", "t")

    # the notebook's own cell sets t = 0.25, S = 15 m after the widget is drawn
    assert (nb.number("t"), nb.number("S")) == (0.25, 15.0)
    check_point(nb, demo_surface)
    start = printed_point(nb)

    try:
        nb.move_and_wait("t", lambda: nb.press("t", "ArrowRight"), "t-keyboard-right")
        assert nb.number("t") == pytest.approx(0.26)
        check_point(nb, demo_surface)
        assert printed_point(nb) != start, "moving t did not change the interpolated point"

        nb.move_and_wait("t", lambda: nb.type_value("t", "0.8"), "t-typed-0.8")
        assert nb.number("t") == pytest.approx(0.8)
        check_point(nb, demo_surface)
    except (AssertionError, Error) as exc:
        raise failed("the t slider did not follow", exc) from None
    np.testing.assert_allclose(printed_point(nb), 1000 * demo_surface.local_point(0, 0.8, 15.0), atol=6e-5)
