"""The course beside the library: demo data, figures, notebook widgets, analysis, exercises.

- :mod:`~switchsurf.course.demo` — the bundled demo switch and ``make demo``;
- :mod:`~switchsurf.course.analysis` — plain functions the notebooks and tests call;
- :mod:`~switchsurf.course.plotting` — matplotlib figures of tracks, sections and surfaces;
- :mod:`~switchsurf.course.views` — one plain function per chapter: its figure and printed numbers;
- :mod:`~switchsurf.course.widgets` — ipywidgets controls, one thin builder per chapter;
- :mod:`~switchsurf.course.demo_figures` — the figures, mesh and key numbers of ``make demo``;
- :mod:`~switchsurf.course.exercises` — each chapter's exercises and :func:`check`, which
  judges an answer (``ss.course.check("1.2", answer)``).

Importing this package imports none of them; matplotlib and ipywidgets load
only with :mod:`plotting`, :mod:`views` and :mod:`widgets`, and the exercises
load at the first :func:`check` (or the first use of ``ss.course.exercises``).
"""

from __future__ import annotations

import importlib


def check(key, answer):
    """Judge an answer to exercise ``key`` ("N.k": chapter N, exercise k).

    Parameters
    ----------
    key : str
        The exercise, as the notebook names it, e.g. ``"1.2"``.
    answer : object
        The answer, as the task asks for it; the stub ``...`` counts as not
        answered yet.

    Returns
    -------
    switchsurf.course.exercises.Verdict
        Truthy only for a right answer; it shows "right.", "not yet — <a
        hint>" or "not answered yet", never the expected value.

    See Also
    --------
    switchsurf.course.exercises.check : The same function, where it lives.
    """
    from .exercises import check as judge

    return judge(key, answer)


def __getattr__(name):
    # ``ss.course.exercises`` without importing the exercises with the package
    if name == "exercises":
        return importlib.import_module(".exercises", __name__)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
