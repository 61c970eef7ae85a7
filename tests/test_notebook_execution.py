"""Every widget notebook executes headless, as ``jupyter nbconvert --execute``,
Voilà and the documentation build run it, without ever stalling.

The stall these tests guard against: ``ipywidgets.interactive`` renders its
callback inside ``with output:``, which asks the front end to capture the
callback's messages. A headless executor (nbclient) imitates that front end
and, for every captured output, sends a ``comm_msg`` to the kernel on the
shell channel while it is waiting on the same socket for the cell's
``execute_reply``. jupyter_client sends through a synchronous shadow of the
asyncio socket; when the reply has just arrived, that send consumes the
socket's edge-triggered wake-up and the asyncio poll never returns
(nbclient issue 312). It struck one execution of notebook 05 in three here.
:class:`switchsurf.course.widgets.Interactive` fills its output area in the kernel
instead, so the executor never sends anything but execute requests.

Each notebook runs in a fresh kernel with the inline backend a student's
kernel uses (``MPLBACKEND`` unset), every cell within ``CELL_TIMEOUT``. Two
things fail a run, besides a cell error or a timeout:

* the executor sent a message other than an execute request on the shell
  channel (the precondition of the race, deterministic);
* a wait for a reply ended only when its timeout fired, with the reply
  already there (the race itself: a missed wake-up that a timeout rescued).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from time import monotonic

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")
pytest.importorskip("ipywidgets")

REPO = Path(__file__).resolve().parents[1]
NOTEBOOKS = REPO / "notebooks"
FIXTURES = REPO / "tests" / "browser" / "fixtures"
#: Notebooks with widgets: the course's and the browser suite's fixtures.
WIDGET_NOTEBOOKS = sorted(
    p for p in [*NOTEBOOKS.glob("*.ipynb"), *FIXTURES.glob("*.ipynb")]
    if "Interactive(" in p.read_text() or "_widget(" in p.read_text()
)
#: s per cell; the slowest cell here takes about 10 s.
CELL_TIMEOUT = 90


class WatchedClient(nbclient.NotebookClient):
    """nbclient's executor, recording what it sends on the shell channel and
    which reply waits ended only at their timeout."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.shell_sends: list[str] = []
        self.late_replies: list[str] = []

    async def async_start_new_kernel_client(self):
        kc = await super().async_start_new_kernel_client()
        channel = kc.shell_channel
        send, get_msg = channel.send, channel.get_msg

        def recording_send(msg):
            self.shell_sends.append(msg["header"]["msg_type"])
            return send(msg)

        async def watched_get_msg(timeout=None):
            start = monotonic()
            msg = await get_msg(timeout=timeout)
            if timeout and monotonic() - start >= 0.95 * timeout:
                self.late_replies.append(f"{msg['msg_type']} read only when its {timeout:.0f} s wait ran out")
            return msg

        channel.send, channel.get_msg = recording_send, watched_get_msg
        return kc


def execute(path: Path) -> WatchedClient:
    nb = nbformat.read(path, as_version=4)
    client = WatchedClient(nb, timeout=CELL_TIMEOUT, kernel_name="python3", interrupt_on_timeout=False,
                           resources={"metadata": {"path": str(path.parent)}})
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    client.execute(env=env)
    return client


def test_widget_notebooks_are_found():
    names = {p.name for p in WIDGET_NOTEBOOKS}
    assert {"01-rotations.ipynb", "05-node-interpolation.ipynb", "slider_ok.ipynb"} <= names, names


@pytest.mark.parametrize("path", WIDGET_NOTEBOOKS, ids=lambda p: p.name)
def test_widget_notebook_executes_without_stalling(path):
    client = execute(path)
    others = sorted({m for m in client.shell_sends if m != "execute_request" and m != "kernel_info_request"})
    assert not others, (f"{path.name}: the executor sent {others} on the shell channel while waiting there "
                        "for replies; that is what stalls it (see this module's docstring)")
    assert not client.late_replies, f"{path.name}: missed wake-ups: {client.late_replies}"
    widgets = [out for cell in client.nb.cells for out in cell.get("outputs", [])
               if "application/vnd.jupyter.widget-view+json" in out.get("data", {})]
    assert widgets, f"{path.name}: no widget was displayed"


def test_interactive_fills_its_output_area_with_text_figure_and_traceback():
    """In a kernel, what a callback prints and draws lands in ``out.outputs``
    (not in the cell), and a failing callback's traceback is shown there."""
    cells = [
        "%matplotlib inline\n"
        "import matplotlib.pyplot as plt\n"
        "from switchsurf.course import widgets\n"
        "def show(a=1.0):\n"
        "    print(f'amplitude: {a:.2f}')\n"
        "    if a > 2:\n"
        "        raise RuntimeError('too big')\n"
        "    plt.plot([0, 1], [0, a]); plt.show()\n"
        "    return a\n"
        "w = widgets.Interactive(show, a=widgets.slider(1.0, 0.0, 3.0, 0.25, 'a'))\n"
        "w",
        "w.set(a=1.5)\n"
        "kinds = [(o['output_type'], sorted(o.get('data', {}))) for o in w.out.outputs]\n"
        "print(kinds)\n"
        "print(repr(w.stdout))",
        "try:\n"
        "    w.set(a=2.5)\n"
        "except widgets.WidgetCallbackError as e:\n"
        "    print('raised:', e.__cause__)\n"
        "print([o['output_type'] for o in w.out.outputs], w.out.outputs[-1]['evalue'])",
    ]
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in cells])
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    path = Path(sys.prefix)  # any existing folder
    client = WatchedClient(nb, timeout=CELL_TIMEOUT, kernel_name="python3",
                           resources={"metadata": {"path": str(path)}})
    client.execute(env={k: v for k, v in os.environ.items() if k != "MPLBACKEND"})
    first, second, third = (c.outputs for c in client.nb.cells)
    # the creating cell shows the widget only: the callback's text and figure are inside it
    assert [o.output_type for o in first] == ["execute_result"], first
    text = "".join(o.get("text", "") for o in second)
    assert "[('stream', []), ('display_data', ['image/png', 'text/plain'])]" in text, text
    assert "'amplitude: 1.50\\n'" in text
    text = "".join(o.get("text", "") for o in third)
    assert "raised: too big" in text and "['stream', 'error'] too big" in text, text
    assert [m for m in client.shell_sends if m == "comm_msg"] == []
