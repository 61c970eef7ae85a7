"""The course beside the library: demo data, figures, notebook widgets, analysis.

- :mod:`~switchsurf.course.demo` — the bundled demo switch and ``make demo``;
- :mod:`~switchsurf.course.analysis` — plain functions the notebooks and tests call;
- :mod:`~switchsurf.course.plotting` — matplotlib figures of tracks, sections and surfaces;
- :mod:`~switchsurf.course.views` — one plain function per chapter: its figure and printed numbers;
- :mod:`~switchsurf.course.widgets` — ipywidgets controls, one thin builder per chapter;
- :mod:`~switchsurf.course.demo_figures` — the figures, mesh and key numbers of ``make demo``.

Importing this package imports none of them; matplotlib and ipywidgets load
only with :mod:`plotting`, :mod:`views` and :mod:`widgets`.
"""
