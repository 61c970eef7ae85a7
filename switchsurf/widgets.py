"""Notebook controls for the course: thin ipywidgets over pure functions.

Each ``*_widget`` function returns an :class:`Interactive` (an
``ipywidgets.interactive`` with ``continuous_update=False`` sliders) whose
callback is a ``show_*`` function of this module. The ``show_*`` functions
are plain: they print a few rounded numbers, draw a matplotlib figure and
return a dict of the numbers, so pytest can call them, or set a slider's
value and read ``widget.result``, without a notebook.

ipywidgets shows an exception raised in a callback inside the widget's output
area, where a test runner cannot see it. :class:`Interactive` re-raises it
(as :class:`WidgetCallbackError`) after it has been shown, so a broken
callback fails the notebook cell that created or moved the widget.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "Interactive",
    "WidgetCallbackError",
    "slider",
    "show_rotation",
    "rotation_widget",
    "show_track_frame",
    "track_widget",
]


class WidgetCallbackError(RuntimeError):
    """A widget's callback raised; the original exception is the ``__cause__``."""


def _interactive_base():
    from ipywidgets import interactive

    return interactive


class Interactive(_interactive_base()):
    """``ipywidgets.interactive`` that re-raises callback exceptions.

    Parameters are those of :func:`ipywidgets.interactive`. ``result`` holds
    the callback's last return value; ``controls`` maps argument names to
    their widgets.
    """

    def __init__(self, f, **kwargs):
        self.error = None

        def guarded(**kw):
            try:
                return f(**kw)
            except Exception as exc:
                self.error = exc
                raise

        guarded.__name__ = getattr(f, "__name__", "callback")
        guarded.__doc__ = f.__doc__
        import inspect

        guarded.__signature__ = inspect.signature(f)
        super().__init__(guarded, **kwargs)

    @property
    def controls(self):
        """dict of argument name -> control widget (``fixed`` arguments left out)."""
        from ipywidgets import Widget

        return {w._kwarg: w for w in self.kwargs_widgets if isinstance(w, Widget)}

    def update(self, *args):
        self.error = None
        super().update(*args)
        if self.error is not None:
            err, self.error = self.error, None
            raise WidgetCallbackError(f"the widget's callback failed: {err!r}") from err

    def set(self, **values):
        """Set controls by argument name (each triggers the callback); returns ``result``."""
        for name, value in values.items():
            self.controls[name].value = value
        return self.result


def slider(value, lo, hi, step, description, readout_format=".3f"):
    """A FloatSlider that updates only on release (``continuous_update=False``)."""
    from ipywidgets import FloatSlider

    return FloatSlider(value=value, min=lo, max=hi, step=step, description=description,
                       continuous_update=False, readout_format=readout_format)


def _render(fig):
    """Show ``fig`` now (inside the widget's output area); close it where nothing shows it."""
    import matplotlib
    import matplotlib.pyplot as plt

    if "inline" in matplotlib.get_backend() or "ipympl" in matplotlib.get_backend():
        plt.show()
    else:
        plt.close(fig)
    return fig


# --------------------------------------------------------------- rotations
def show_rotation(phi=0.3, theta=0.1, psi=0.6, point=(0.6, 0.4, 0.3), origin=(0.5, 0.2, 0.1)):
    """Print A = Rz(ψ)Ry(θ)Rx(φ) and draw frame 2 in frame 1 with r1 = R + A·r2 (thesis Fig. 7).

    Parameters
    ----------
    phi, theta, psi : float
        Euler angles (rad).
    point : (3,) float
        r2, a point in frame 2.
    origin : (3,) float
        R, the origin of frame 2 in frame 1.

    Returns
    -------
    dict
        ``A`` (3, 3) and ``r1`` (3,).
    """
    import matplotlib.pyplot as plt

    from .rotation import rotation_matrix

    A = rotation_matrix(phi, theta, psi)
    R, r2 = np.asarray(origin, float), np.asarray(point, float)
    r1 = R + A @ r2
    print("A = Rz(ψ)·Ry(θ)·Rx(φ) =")
    print(np.array2string(np.round(A, 4) + 0.0, precision=4, floatmode="fixed", suppress_small=True))
    print("r1 = R + A·r2 =", np.array2string(np.round(r1, 4) + 0.0, precision=4, floatmode="fixed"))
    fig = plt.figure(figsize=(5.5, 5))
    ax = fig.add_subplot(projection="3d")
    for k, (c, lab) in enumerate(zip(("tab:red", "tab:green", "tab:blue"), "XYZ")):
        e = np.eye(3)[k]
        ax.quiver(0, 0, 0, *e, color="0.6", arrow_length_ratio=0.08)
        ax.text(*(1.08 * e), f"{lab}₁", color="0.4")
        ax.quiver(*R, *A[:, k], color=c, arrow_length_ratio=0.08, linewidth=2)
        ax.text(*(R + 1.1 * A[:, k]), f"{lab.lower()}₂", color=c)
    ax.plot(*np.c_[np.zeros(3), R], "k:", lw=1)
    ax.plot(*np.c_[R, r1], "k--", lw=1)
    ax.plot(*np.c_[np.zeros(3), r1], color="tab:purple", lw=1.5)
    ax.scatter(*r1, color="tab:purple", s=30)
    ax.text(*r1, "  P", color="tab:purple")
    ax.set(xlim=(-1, 1.5), ylim=(-1, 1.5), zlim=(-1, 1.5), xlabel="X₁", ylabel="Y₁", zlabel="Z₁",
           title="frame 2 (colour) in frame 1 (grey): r₁ = R + A·r₂")
    _render(fig)
    return {"A": A, "r1": r1, "figure": fig}


def rotation_widget(phi=0.3, theta=0.1, psi=0.6):
    """Sliders φ, θ, ψ (rad) moving frame 2 (thesis Fig. 7)."""
    return Interactive(
        show_rotation,
        phi=slider(phi, -np.pi, np.pi, 0.01, "φ"),
        theta=slider(theta, -np.pi / 2, np.pi / 2, 0.01, "θ"),
        psi=slider(psi, -np.pi, np.pi, 0.01, "ψ"),
        point=_fixed((0.6, 0.4, 0.3)),
        origin=_fixed((0.5, 0.2, 0.1)),
    )


def _fixed(value):
    from ipywidgets import fixed

    return fixed(value)


# ------------------------------------------------------------- track curve
def show_track_frame(track, S=10.0, curve="center"):
    """Print the frame of ``track[curve]`` at S and draw the plan with that frame.

    Returns
    -------
    dict
        ``R`` (3,) position (m), ``A`` (3, 3) frame, ``angles`` (3,) φ, θ, ψ (rad).
    """
    import matplotlib.pyplot as plt

    from .plotting import CURVE_COLOURS

    cv = track[curve]
    S = float(np.clip(S, *cv.S_range))
    R, A, ang = cv.position(S), cv.frame(S), cv.angles(S)
    print(f"{curve} curve at S = {S:.3f} m")
    print("R =", np.array2string(np.round(R, 4) + 0.0, precision=4, floatmode="fixed"), "m")
    print("φ, θ, ψ =", np.array2string(np.round(ang, 6) + 0.0, precision=6, floatmode="fixed"), "rad")
    fig, (plan, side) = plt.subplots(1, 2, figsize=(11, 3.8), layout="constrained")
    for name, c in track.curves().items():
        s = np.linspace(*c.S_range, 300)
        P = c.position(s)
        plan.plot(P[:, 0], P[:, 1], color=CURVE_COLOURS[name], lw=1)
    for k, col in enumerate(("k", CURVE_COLOURS[curve], "tab:green")):
        plan.annotate("", R[:2] + A[:2, k], R[:2], arrowprops=dict(arrowstyle="->", color=col))
    plan.plot(*R[:2], "o", color=CURVE_COLOURS[curve])
    plan.set(aspect="equal", xlabel="X (m)", ylabel="Y (m)", title="plan, frame at S (x black, y coloured)")
    # cross-section view looking along x: the frame's y and z axes show the cant
    ey, ez = A[:, 1], A[:, 2]
    horiz = np.cross([0, 0, 1.0], A[:, 0])
    horiz /= np.linalg.norm(horiz)
    for vec, col, lab in ((ey, CURVE_COLOURS[curve], "y"), (ez, "tab:green", "z")):
        u = np.array([vec @ horiz, vec[2]])
        side.annotate("", u, (0, 0), arrowprops=dict(arrowstyle="->", color=col, lw=2))
        side.text(*(1.08 * u), lab, color=col)
    side.axhline(0, color="0.7", lw=0.8)
    side.set(xlim=(-1.3, 1.3), ylim=(-0.3, 1.3), aspect="equal",
             title=f"looking forward: bank φ = {ang[0]:.4f} rad", xlabel="horizontal (left +)", ylabel="up")
    _render(fig)
    return {"R": R, "A": A, "angles": ang, "figure": fig}


def track_widget(track, curve="center", S=None):
    """A slider for S moving the track frame along ``track[curve]``."""
    lo, hi = track[curve].S_range
    return Interactive(
        show_track_frame,
        track=_fixed(track),
        S=slider((lo + hi) / 2 if S is None else S, lo, hi, 0.1, "S"),
        curve=_fixed(curve),
    )
