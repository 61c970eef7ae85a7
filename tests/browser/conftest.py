"""Browser tests: widget notebooks served by Voilà or JupyterLab, and the
documentation site, driven in headless Chromium.

nbval executes the notebooks without a front end; these tests open them the
way a student does, in a real browser, move the sliders and check that the
printed text and the figure follow; and they read the built site as a reader
does.

* The notebooks are served by Voilà from *this* Python environment
  (``sys.executable -m voila``) on a free 127.0.0.1 port, started once per
  session with a bounded wait and stopped at the end. JupyterLab is started
  the same way, with a token, as ``make lab`` starts it, on a copy of
  ``notebooks/`` (so that nothing it saves can touch the repository).
* The site (``docs/_build/html``, or ``$SWITCHSURF_SITE``) is served by a
  plain HTTP server on 127.0.0.1; its tests are skipped, saying so, when the
  site has not been built (``make docs``).
* Chromium is Debian's ``/usr/bin/chromium`` (or ``$SWITCHSURF_CHROMIUM``),
  driven by Playwright through pytest-playwright; Playwright's own browser
  download is never used.
* Every state a test checks is saved as a PNG under ``browser-screenshots/``
  (or ``$SWITCHSURF_SCREENSHOTS``); the folder is printed at the end of the run.
* Without a browser, Voilà or Playwright the tests are skipped with a message
  saying how to enable them.
"""

from __future__ import annotations

import functools
import http.server
import json
import os
import re
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from dataclasses import dataclass, field
from importlib.util import find_spec
from pathlib import Path
from typing import Callable

import pytest

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
FIXTURES = HERE / "fixtures"

CHROMIUM = os.environ.get("SWITCHSURF_CHROMIUM", "/usr/bin/chromium")
SITE = Path(os.environ.get("SWITCHSURF_SITE", REPO / "docs" / "_build" / "html"))
SCREENSHOTS = Path(os.environ.get("SWITCHSURF_SCREENSHOTS", REPO / "browser-screenshots"))

# Headless Chromium as root on a closed network: no sandbox (root), no GPU,
# and none of the background connections Chromium makes at start-up. Playwright
# adds --headless itself and gives every launch a fresh, empty --user-data-dir.
CHROMIUM_FLAGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    # The page asks a CDN for icon fonts; only the local server may be
    # reached, so every other host name fails at once instead of waiting on
    # a lookup the closed network may never answer.
    "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1",
]

SERVER_START_TIMEOUT = 60.0  # s, Voilà or JupyterLab answering HTTP
# A page is loaded once. Kernel start, every cell run and the widgets drawn
# take 3-10 s here; a page that has not shown its widgets within this bound
# has stalled, and the test fails with the page's screenshot and the log of
# Voilà and its kernel. (Stalls came from the Output-widget capture of
# ipywidgets.interactive under Voilà's executor; switchsurf.course.widgets.Interactive
# fills its output area itself, see tests/test_notebook_execution.py.)
NOTEBOOK_LOAD_TIMEOUT = 60_000  # ms
UPDATE_TIMEOUT = 20_000  # ms, one slider move -> new text and figure

HOW_TO_ENABLE = (
    "To run them: install Chromium (Debian/Ubuntu: `sudo apt-get install chromium`; "
    "`.ci/run` does this when run as root) or set SWITCHSURF_CHROMIUM to a "
    "Chromium/Chrome binary, and install the test extra "
    "(`pip install -e \".[test,notebooks]\"`, or `make test-browser`)."
)


def _missing() -> str | None:
    """Why the browser tests cannot run here, or None when they can."""
    for module, package in (("playwright", "playwright"), ("pytest_playwright", "pytest-playwright"),
                            ("voila", "voila")):
        if find_spec(module) is None:
            return f"{package} is not installed"
    if not (os.path.isfile(CHROMIUM) and os.access(CHROMIUM, os.X_OK)):
        return f"no Chromium at {CHROMIUM}"
    return None


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "browser: drives a served notebook in headless Chromium (tests/browser)"
    )
    # pytest-base-url (which pytest-playwright brings) defines its session
    # fixture in a way pytest 9 deprecates; nothing here uses it.
    config.addinivalue_line(
        "filterwarnings",
        "ignore:Session-scoped fixtures defined as instance methods:pytest.PytestDeprecationWarning",
    )


def pytest_collection_modifyitems(config, items):
    reason = _missing()
    for item in items:
        if HERE not in Path(item.path).resolve().parents:
            continue
        item.add_marker(pytest.mark.browser)
        if reason:
            item.add_marker(pytest.mark.skip(reason=f"browser tests skipped: {reason}. {HOW_TO_ENABLE}"))


@pytest.fixture(scope="session", autouse=True)
def _fresh_screenshots():
    """Empty the screenshot folder once per run, so every picture in it belongs to this run."""
    if SCREENSHOTS.is_dir():
        shutil.rmtree(SCREENSHOTS, ignore_errors=True)
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)


def pytest_terminal_summary(terminalreporter):
    if SCREENSHOTS.is_dir():
        n = sum(1 for _ in SCREENSHOTS.rglob("*.png"))
        terminalreporter.write_sep("-", "browser screenshots")
        terminalreporter.write_line(f"{n} screenshots in {SCREENSHOTS}")


# --------------------------------------------------------------------------- server


def _wait_for(proc, server, name, answers):
    """Poll ``answers()`` until it is true; fail with the server's log if it exits or stays silent."""
    deadline = time.monotonic() + SERVER_START_TIMEOUT
    while True:
        if proc.poll() is not None:
            pytest.fail(f"{name} exited with code {proc.returncode}:\n{server.log_tail()}")
        try:
            if answers():
                return
        except (urllib.error.URLError, OSError, ValueError):
            pass
        if time.monotonic() > deadline:
            pytest.fail(f"{name} did not answer on {server.url} within "
                        f"{SERVER_START_TIMEOUT:.0f} s:\n{server.log_tail()}")
        time.sleep(0.1)


def _log_tail(log: Path, n: int) -> str:
    """The last ``n`` lines of a server's log file."""
    try:
        return "\n".join(log.read_text(errors="replace").splitlines()[-n:])
    except OSError:
        return "(no log)"


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@dataclass
class VoilaServer:
    url: str
    log: Path

    def render_url(self, notebook: str | Path) -> str:
        rel = Path(notebook).resolve().relative_to(REPO).as_posix()
        return f"{self.url}/voila/render/{rel}"

    def log_tail(self, n: int = 40) -> str:
        return _log_tail(self.log, n)


@pytest.fixture(scope="session")
def voila_server(tmp_path_factory) -> VoilaServer:
    """Voilà serving the repository (course notebooks and test fixtures)."""
    home = tmp_path_factory.mktemp("jupyter")
    env = _isolated_jupyter_env(home)
    log = home / "voila.log"
    port = _free_port()
    cmd = [
        sys.executable, "-m", "voila", str(REPO),
        "--no-browser",
        f"--port={port}",
        "--Voila.ip=127.0.0.1",
        "--Voila.port_retries=0",
        "--show_tracebacks=True",
    ]
    with open(log, "wb") as out:
        proc = subprocess.Popen(cmd, cwd=REPO, env=env, stdout=out, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, start_new_session=True)
    server = VoilaServer(url=f"http://127.0.0.1:{port}", log=log)
    def answers():
        with urllib.request.urlopen(server.url + "/", timeout=2) as r:
            return r.status == 200

    try:
        _wait_for(proc, server, "Voilà", answers)
        yield server
    finally:
        _stop(proc)          # Voilà and its kernels share one process group


def _stop(proc: subprocess.Popen) -> None:
    """End a server started with start_new_session=True, and its kernels (one process group)."""
    try:
        os.killpg(proc.pid, signal.SIGTERM)
        proc.wait(timeout=10)
    except ProcessLookupError:
        pass
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)


def _isolated_jupyter_env(home: Path) -> dict:
    """The environment of a Jupyter server: this environment's kernel spec and settings only,
    none from the user's home (so the kernel is this environment's Python), and no MPLBACKEND
    (a non-interactive one such as the Agg that `make test` sets would stop inline figures)."""
    env = dict(os.environ)
    env.pop("MPLBACKEND", None)
    env.update(
        JUPYTER_CONFIG_DIR=str(home / "config"),
        JUPYTER_DATA_DIR=str(home / "data"),
        JUPYTER_RUNTIME_DIR=str(home / "runtime"),
        JUPYTER_PREFER_ENV_PATH="1",
        PYTHONUNBUFFERED="1",
    )
    return env


# --------------------------------------------------------------------------- JupyterLab


@dataclass
class LabServer:
    url: str
    token: str
    root: Path
    log: Path

    def tree_url(self, notebook: str) -> str:
        """The URL that opens ``notebook`` (a name in ``root``) in JupyterLab, token included, in a reset
        workspace: only that notebook open, whatever an earlier test of the session left open."""
        return f"{self.url}/lab/tree/{notebook}?reset&token={self.token}"

    def api(self, path: str):
        """GET ``/api/<path>`` as JSON."""
        with urllib.request.urlopen(f"{self.url}/api/{path}?token={self.token}", timeout=5) as r:
            return json.load(r)

    def log_tail(self, n: int = 60) -> str:
        return _log_tail(self.log, n)


#: JupyterLab user settings for the test: no news notification over the page,
#: no autosave (the copy it works on is thrown away anyway).
LAB_SETTINGS = {
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {"fetchNews": "false"},
    "@jupyterlab/docmanager-extension/plugin.jupyterlab-settings": {"autosave": False},
    # every cell rendered, editors included: the tests find cells by their text, and a windowed
    # notebook leaves the cells far below the view (a chapter's exercises) without their editors
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
}


@pytest.fixture(scope="session")
def lab_server(tmp_path_factory) -> LabServer:
    """JupyterLab on 127.0.0.1 with a token, serving a copy of notebooks/ (what ``make lab`` opens)."""
    home = tmp_path_factory.mktemp("jupyterlab")
    root = home / "notebooks"
    shutil.copytree(REPO / "notebooks", root, ignore=shutil.ignore_patterns(".ipynb_checkpoints"))
    for name, values in LAB_SETTINGS.items():
        path = home / "settings" / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(values))
    env = _isolated_jupyter_env(home)
    env.update(JUPYTERLAB_SETTINGS_DIR=str(home / "settings"), JUPYTERLAB_WORKSPACES_DIR=str(home / "workspaces"))
    token = secrets.token_hex(16)
    port = _free_port()
    log = home / "lab.log"
    cmd = [
        sys.executable, "-m", "jupyter", "lab",
        "--no-browser",
        f"--ServerApp.root_dir={root}",
        "--ServerApp.ip=127.0.0.1",
        f"--ServerApp.port={port}",
        "--ServerApp.port_retries=0",
        f"--IdentityProvider.token={token}",
        # the closed network: no news feed, no update check
        "--LabApp.news_url=",
        "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
    ]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        cmd.append("--allow-root")          # CI runs as root
    with open(log, "wb") as out:
        proc = subprocess.Popen(cmd, cwd=root, env=env, stdout=out, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, start_new_session=True)
    server = LabServer(url=f"http://127.0.0.1:{port}", token=token, root=root, log=log)
    def answers():
        server.api("status")
        return True

    try:
        _wait_for(proc, server, "JupyterLab", answers)
        yield server
    finally:
        _stop(proc)


# --------------------------------------------------------------------------- the built site


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    """Serves the site without printing a line per request."""

    def log_message(self, format, *args):  # noqa: A002 (the base class's name)
        pass


@dataclass
class SiteServer:
    url: str

    def page_url(self, rel: str) -> str:
        return f"{self.url}/{rel.lstrip('/')}"


@pytest.fixture(scope="session")
def site_server() -> SiteServer:
    """The built documentation site, served on 127.0.0.1 (skips when it has not been built)."""
    if not (SITE / "index.html").is_file():
        pytest.skip(f"the documentation site is not built ({SITE / 'index.html'} is missing): "
                    "run `make docs` first (`.ci/run` does)")
    handler = functools.partial(_QuietHandler, directory=str(SITE))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, name="site-server", daemon=True)
    thread.start()
    try:
        yield SiteServer(url=f"http://127.0.0.1:{httpd.server_address[1]}")
    finally:
        httpd.shutdown()
        httpd.server_close()
        thread.join(timeout=10)


# --------------------------------------------------------------------------- browser


@pytest.fixture(scope="session")
def browser_type_launch_args(browser_type_launch_args):
    """pytest-playwright's launch options, pointed at the system Chromium."""
    args = list(CHROMIUM_FLAGS)
    if browser_type_launch_args.get("headless", True):
        args.insert(0, "--headless")
    return {**browser_type_launch_args, "executable_path": CHROMIUM, "args": args}


@pytest.fixture(scope="session")
def browser_context_args(browser_context_args):
    return {**browser_context_args, "viewport": {"width": 1100, "height": 900}}


# --------------------------------------------------------------------------- page helper


#: From a slider, the nearest enclosing box that also holds an output area.
_BOX_XPATH = ("xpath=ancestor::div[.//div[contains(concat(' ', normalize-space(@class), ' '),"
              " ' widget-output ')]][1]")


def _exact(text: str) -> re.Pattern:
    return re.compile(r"^\s*" + re.escape(text) + r"\s*$")


@dataclass
class NotebookPage:
    """A Voilà-rendered notebook with ipywidgets sliders, seen as a user sees it.

    Sliders are found by their visible label; the output that belongs to a
    slider is the output area of the nearest widget box around it (what
    ``ipywidgets.interactive`` builds).
    """

    page: "object"
    name: str
    shots: Path
    _count: int = field(default=0)

    # -- finding things
    def slider(self, label: str):
        lab = self.page.locator("label.widget-label", has_text=_exact(label))
        return self.page.locator(".widget-slider").filter(has=lab)

    def handle(self, label: str):
        return self.slider(label).locator(".noUi-handle")

    def readout(self, label: str):
        return self.slider(label).locator(".widget-readout")

    def value(self, label: str) -> str:
        """The slider's readout as shown (ipywidgets writes minus as U+2212)."""
        return self.readout(label).inner_text().strip()

    def number(self, label: str) -> float:
        """The slider's readout as a float."""
        return float(self.value(label).replace("\u2212", "-"))

    def box(self, label: str | None = None):
        """The widget box holding slider ``label`` (default: the first slider) and its output."""
        slider = self.slider(label) if label else self.page.locator(".widget-slider").first
        return slider.locator(_BOX_XPATH)

    def output(self, label: str):
        return self.box(label).locator(".widget-output").first

    def text(self, label: str) -> str:
        """What the callback printed (stdout and stderr) under slider ``label``."""
        return "\n".join(self.output(label).locator(".jp-RenderedText").all_inner_texts())

    def figure(self, label: str):
        return self.output(label).locator("img")

    def figure_src(self, label: str) -> str | None:
        img = self.figure(label)
        return img.first.get_attribute("src") if img.count() else None

    # -- moving sliders
    def press(self, label: str, key: str, times: int = 1) -> None:
        """Keyboard: focus the slider's handle and press ``key``."""
        handle = self.handle(label)
        handle.focus()
        for _ in range(times):
            handle.press(key)

    def drag(self, label: str, fraction: float) -> None:
        """Mouse: drag the handle to ``fraction`` (0..1) of the track."""
        track = self.slider(label).locator(".noUi-base").bounding_box()
        hb = self.handle(label).bounding_box()
        y = hb["y"] + hb["height"] / 2
        self.page.mouse.move(hb["x"] + hb["width"] / 2, y)
        self.page.mouse.down()
        self.page.mouse.move(track["x"] + fraction * track["width"], y, steps=8)
        self.page.mouse.up()

    def type_value(self, label: str, value: str) -> None:
        """Keyboard: type a value into the slider's readout and press Enter."""
        readout = self.readout(label)
        readout.click()
        self.page.keyboard.press("Control+A")
        self.page.keyboard.type(value)
        self.page.keyboard.press("Enter")

    # -- evidence
    def shot(self, state: str, label: str | None = None) -> Path:
        """Save the widget box of slider ``label`` (sliders, text, figure) as
        ``NN-state.png``. The page itself scrolls inside a fixed frame, so a
        picture of the box shows more than one of the page."""
        self._count += 1
        path = self.shots / f"{self._count:02d}-{state}.png"
        self.box(label).screenshot(path=str(path))
        return path

    def move_and_wait(self, label: str, move: Callable[[], None], state: str,
                      timeout: float = UPDATE_TIMEOUT, figure_changes: bool = True) -> str:
        """Move slider ``label`` with ``move``; wait until its callback has run
        again (the readout changed, new text printed and, if ``figure_changes``,
        a new figure drawn); screenshot as ``state``; return the new readout.

        Raises AssertionError (from Playwright's ``expect``) when the page does
        not follow within ``timeout`` ms.
        """
        from playwright.sync_api import expect

        before_value = self.value(label)
        before_src = self.figure_src(label)
        before_text = self.output(label).inner_text()
        move()
        try:
            expect(self.readout(label), f"slider {label} did not move").not_to_have_text(
                before_value, timeout=timeout)
            if figure_changes:
                img = self.figure(label)
                expect(img, f"no figure under slider {label} after the move").to_have_count(
                    1, timeout=timeout)
                if before_src is not None:
                    expect(img, f"figure under slider {label} was not redrawn").not_to_have_attribute(
                        "src", before_src, timeout=timeout)
            else:
                expect(self.output(label), f"text under slider {label} did not change").not_to_have_text(
                    before_text, timeout=timeout)
        finally:
            self.shot(state, label)
        return self.value(label)


@pytest.fixture
def open_notebook(page, voila_server, request) -> Callable[[str | Path], NotebookPage]:
    """Open a notebook (path relative to the repository) in Voilà; wait until
    its widgets and first figure are drawn; screenshot it as ``initial``."""
    from playwright.sync_api import expect

    page.set_default_timeout(UPDATE_TIMEOUT)

    def _open(notebook: str | Path, wait_for: str = ".widget-slider") -> NotebookPage:
        path = REPO / notebook
        name = re.sub(r"[^\w.-]+", "_", request.node.name)
        shots = SCREENSHOTS / name
        shots.mkdir(parents=True, exist_ok=True)
        # Voilà runs the notebook on the server while it streams the page.
        page.goto(voila_server.render_url(path), wait_until="commit", timeout=NOTEBOOK_LOAD_TIMEOUT)
        try:
            expect(page.locator(wait_for).first).to_be_visible(timeout=NOTEBOOK_LOAD_TIMEOUT)
            expect(page.locator(".widget-output img").first).to_be_visible(timeout=NOTEBOOK_LOAD_TIMEOUT)
        except AssertionError:
            shot = shots / "00-failed-to-load.png"
            page.screenshot(path=str(shot), full_page=True)
            raise AssertionError(
                f"{notebook} did not show its widgets and figure within "
                f"{NOTEBOOK_LOAD_TIMEOUT / 1000:.0f} s (screenshot {shot}); log of Voilà and its "
                f"kernel:\n{voila_server.log_tail()}"
            ) from None
        nb = NotebookPage(page=page, name=name, shots=shots)
        nb.shot("initial")
        return nb

    return _open
