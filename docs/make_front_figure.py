"""Draw the front page's picture: the demo switch's complete surface.

The demo sections joined to the incoming stock rail and the outgoing blade
(``ss.SwitchSurface(track.right, sections, incoming=..., outgoing=...)``),
drawn by the library's own ``switchsurf.course.plotting.plot_surface``. The
README and the site's front page show the PNG this writes:

    .venv/bin/python docs/make_front_figure.py          # -> docs/_static/complete-surface.png
"""

from __future__ import annotations

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402

import switchsurf as ss  # noqa: E402
from switchsurf.course import plotting  # noqa: E402

OUT = pathlib.Path(__file__).resolve().parent / "_static" / "complete-surface.png"


def complete_surface():
    """The demo switch from the incoming to the outgoing rail profile."""
    track, sections = ss.demo.load()
    incoming, outgoing = ss.demo.load_end_profiles()
    return ss.SwitchSurface(track.right, sections, incoming=incoming, outgoing=outgoing)


def draw(path=OUT, dpi=110):
    surface = complete_surface()
    lo, hi = surface.incoming.S, surface.outgoing.S
    S = np.linspace(lo, hi, 260)
    fig = plotting.plot_surface(surface, S=S, n_t=14, view="oblique", shade="segment")
    fig.set_size_inches(9.0, 4.6)
    fig.axes[0].set_title(f"The demo switch, complete: from the incoming stock rail (S = {lo:g} m) "
                          f"to the full blade (S = {hi:g} m);\nsegments I (blade), II (valley), "
                          "III (stock rail), black: the sections", fontsize=10)
    fig.savefig(path, dpi=dpi, metadata={"Software": None})
    return path


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=OUT, help=f"PNG to write (default {OUT})")
    print(draw(parser.parse_args().out))
