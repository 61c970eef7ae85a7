"""The exercises listed for people: a Markdown table built from the exercises themselves.

The teacher's page of the site (``docs/course/teacher.md``) shows this
table, so the list there is always the list ``switchsurf.course.check`` knows: a new
exercise appears on the page without the page being edited.
"""

from __future__ import annotations

from . import exercises

__all__ = ["exercise_table"]

HEADER = ("| exercise | what the student computes | right within |", "|---|---|---|")


def _cell(text):
    """Text fit for one cell of a Markdown table: no line breaks, ``|`` escaped."""
    return " ".join(str(text).split()).replace("|", "\\|")


def exercise_table(chapter=None):
    """A Markdown table of the exercises: key and title, the task, the tolerance; harder ones marked.

    Parameters
    ----------
    chapter : int, optional
        Only the exercises of this chapter; by default all, in order.

    Returns
    -------
    str
        The table's lines, joined by newlines: one row per exercise, e.g.
        ``| **6.1** A crease between two segments | Compute … | 1e-6 rad |``;
        a harder exercise's title ends in *(harder)*. An empty string when
        the chapter has none.
    """
    rows = []
    for ex in exercises(chapter):
        title = f"**{ex.key}** {_cell(ex.title)}" + (" *(harder)*" if ex.harder else "")
        rows.append(f"| {title} | {_cell(ex.task)} | {_cell(ex.tolerance)} |")
    return "\n".join(HEADER + tuple(rows)) if rows else ""
