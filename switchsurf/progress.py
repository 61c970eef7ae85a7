"""Progress of long work: what long functions report, and two ways to show it.

A function that may take more than a moment (:func:`switchsurf.contact_scan`,
:func:`switchsurf.surface_mesh`, :func:`switchsurf.read_slices`) takes a
keyword ``progress=None`` and calls it as

    progress(done, total, message)

with ``done`` the units of work finished so far (0 … total), ``total`` the
units in all (positions, segments, slices) and ``message`` a few words saying
what the work is. It is called once with ``done = 0`` before the work starts
and once with ``done = total`` when it ends.

- ``None`` (the default) is :func:`silent`: the library prints nothing;
  so is ``False``.
- :func:`stderr_bar` draws a text bar on standard error, but only once the
  work has taken longer than its ``delay`` (0.5 s), so quick jobs stay
  silent; the command line uses it. ``True`` is a new ``stderr_bar()``.
- In a notebook, :func:`switchsurf.course.widgets.progress_bar` shows an
  ipywidgets bar.

Any callable with that signature will do, and so will an object with an
``update(done, total, message)`` method (:func:`as_progress` accepts both).
"""

from __future__ import annotations

import sys
import time
from typing import Protocol, runtime_checkable

__all__ = ["Progress", "silent", "as_progress", "StderrBar", "stderr_bar"]


# numpydoc reads a Protocol's signature as Protocol's own (*args, **kwargs);
# the Parameters below are those of the call, as on __call__.
@runtime_checkable
class Progress(Protocol):  # numpydoc ignore=PR01,PR02
    """What long functions call: ``progress(done, total, message)``.

    A protocol, not a class to instantiate: any callable of
    ``(done, total, message)`` is one.

    Parameters
    ----------
    done : int
        Units of work finished, 0 … total.
    total : int
        Units of work in all.
    message : str
        What the work is ("first touch", "reading slices", ...).
    """

    def __call__(self, done: int, total: int, message: str = "") -> None:
        """Report how far the work has come.

        Parameters
        ----------
        done : int
            Units of work finished, 0 … total.
        total : int
            Units of work in all.
        message : str
            What the work is ("first touch", "reading slices", ...).
        """


def silent(done, total, message=""):
    """The default progress: report nothing.

    Parameters
    ----------
    done : int
        Units of work finished, 0 … total (ignored).
    total : int
        Units of work in all (ignored).
    message : str
        What the work is (ignored).
    """


def as_progress(progress):
    """The callable a long function calls: ``silent`` for None or False, a new :func:`stderr_bar` for True,
    the object itself when it is callable, its ``update`` method when it has one.

    Parameters
    ----------
    progress : callable, object with an ``update`` method, bool or None
        What the caller of a long function passed as its ``progress``
        keyword: a function of ``(done, total, message)`` (such as
        :func:`stderr_bar`'s bar), an object with an
        ``update(done, total, message)`` method, None or False for
        :func:`silent`, True for a text bar on standard error.

    Returns
    -------
    callable
        A function of ``(done, total, message)`` to call as the work goes on.

    Raises
    ------
    TypeError
        Anything else, naming what was given.
    """
    if progress is None or progress is False:
        return silent
    if progress is True:
        return stderr_bar()
    if callable(progress):
        return progress
    update = getattr(progress, "update", None)
    if callable(update):
        return update
    raise TypeError(f"progress = {progress!r} is neither callable nor has an update(done, total, message) "
                    "method; pass None (or False), True (or switchsurf.progress.stderr_bar()), or a function of "
                    "(done, total, message)")


class StderrBar:
    """A one-line text bar on standard error, drawn only once the work has taken longer than ``delay``.

    ``bar(done, total, message)`` redraws the line ``message [#####-----] done/total``
    in place (carriage return), at most every ``interval`` seconds, and ends
    it with a newline when ``done == total``. Nothing is written until
    ``delay`` seconds have passed since the bar was made: a quick job prints
    nothing at all. No thread is used; the time is read on each call.

    Parameters
    ----------
    delay : float
        Seconds of work before anything is drawn.
    stream : file-like, optional
        Where to draw; default ``sys.stderr`` at the time of each call.
    width : int
        Characters of the bar itself.
    interval : float
        Least time (s) between two redraws of an unfinished bar.
    clock : callable, optional
        Returns the time in seconds; default ``time.monotonic`` (tests pass a fake clock).

    Attributes
    ----------
    drawn : int
        Number of times a line was drawn.
    """

    def __init__(self, delay=0.5, *, stream=None, width=30, interval=0.1, clock=None):
        self.delay, self.width, self.interval = float(delay), int(width), float(interval)
        self._stream = stream
        self._clock = time.monotonic if clock is None else clock
        self.start = self._clock()
        self._last = None              # time of the last redraw
        self._open = 0                 # length of the unfinished line on screen, 0 when none
        self.drawn = 0

    @property
    def stream(self):
        """The file-like object drawn on: the one given, else ``sys.stderr`` at the time of the call."""
        return sys.stderr if self._stream is None else self._stream

    def __call__(self, done, total, message=""):
        """Redraw the bar, if ``delay`` has passed and the last redraw is ``interval`` old.

        Parameters
        ----------
        done : int
            Units of work finished, 0 … total; ``done >= total`` ends the line.
        total : int or None
            Units of work in all; None or 0 draws only ``message done``, without a bar.
        message : str
            What the work is, written before the bar.
        """
        now = self._clock()
        if now - self.start <= self.delay:
            return
        finished = total is not None and done >= total
        if not finished and self._last is not None and now - self._last < self.interval:
            return
        self._last = now
        if total:
            filled = int(round(self.width * min(max(done / total, 0.0), 1.0)))
            text = f"{message} [{'#' * filled}{'-' * (self.width - filled)}] {done}/{total}"
        else:
            text = f"{message} {done}"
        pad = " " * max(self._open - len(text), 0)
        self.stream.write("\r" + text + pad + ("\n" if finished else ""))
        self.stream.flush()
        self.drawn += 1
        self._open = 0 if finished else len(text)

    def close(self):
        """End an unfinished line (a job that stopped early, by an error), so the next output starts afresh."""
        if self._open:
            self.stream.write("\n")
            self.stream.flush()
            self._open = 0


def stderr_bar(delay=0.5, **options):
    """A :class:`StderrBar`: a text bar on standard error once the work has taken more than ``delay`` s.

    Parameters
    ----------
    delay : float
        Seconds of work before anything is drawn.
    **options
        Passed on to :class:`StderrBar`: ``stream``, ``width``, ``interval``, ``clock``.

    Returns
    -------
    StderrBar
        The bar, to pass as a long function's ``progress``.
    """
    return StderrBar(delay, **options)
