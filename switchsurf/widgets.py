"""Notebook controls for the course: thin ipywidgets over pure functions.

Each ``*_widget`` function returns an :class:`Interactive` (controls with
``continuous_update=False`` and an output area) whose callback is a
``show_*`` function of this module. The ``show_*`` functions
are plain: they print a few rounded numbers, draw a matplotlib figure and
return a dict of the numbers, so pytest can call them, or set a slider's
value and read ``widget.result``, without a notebook.

An exception raised in a callback is shown in the widget's output area,
where a test runner cannot see it; :class:`Interactive` also re-raises it
(as :class:`WidgetCallbackError`), so a broken callback fails the notebook
cell that created or moved the widget. :class:`Interactive` catches what a
callback prints and draws in the kernel and fills the output area itself,
so headless executors (nbconvert, Voilà, myst-nb) never stall on it.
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
    "int_slider",
    "dropdown",
    "demo_switch",
    "demo_surface",
    "profile_overshoot",
    "show_profile",
    "profile_widget",
    "noisy_section",
    "show_segments",
    "segments_widget",
    "show_node_interpolation",
    "node_interpolation_widget",
    "show_surface",
    "surface_widget",
    "spline_choice_numbers",
    "spline_choice_table",
    "show_spline_choice",
    "spline_choice_widget",
]


class WidgetCallbackError(RuntimeError):
    """A widget's callback raised; the original exception is the ``__cause__``."""


def _vbox():
    from ipywidgets import VBox

    return VBox


class Interactive(_vbox()):
    """Controls, a callback and an output area: ``ipywidgets.interactive`` without its capture.

    ``Interactive(f, name=control, ...)`` calls ``f(**values)`` once at
    creation and again whenever a control's value changes. Each control is an
    ipywidgets value widget (a slider, a dropdown) or ``ipywidgets.fixed``
    for a constant argument.

    What the callback prints and displays (its figures included) is caught
    in the kernel and written into the output area as the widget's
    ``outputs`` state. ``ipywidgets.interactive`` instead renders inside
    ``with output:``, which asks the front end to capture messages by their
    ``msg_id``; a headless executor (nbclient, which ``jupyter nbconvert
    --execute``, Voilà and myst-nb use) imitates that front end by sending a
    ``comm_msg`` on the shell channel for every captured output, while it
    waits on the same socket for the cell's ``execute_reply``. That send
    swallows the socket's wake-up when the reply has just arrived, and the
    executor then waits forever (nbclient issue 312). Filling ``outputs``
    directly needs no capture by the front end, so there is nothing to race.

    Attributes
    ----------
    result
        The callback's last return value.
    controls : dict
        Argument name -> control widget (``fixed`` arguments left out).
    out : ipywidgets.Output
        The output area; ``out.outputs`` holds what the last call printed
        and displayed, as nbformat output dicts.
    error : Exception or None
        The exception of the last call, if it raised.

    Raises
    ------
    WidgetCallbackError
        From the constructor, :meth:`update` or a control's value change when
        the callback raises; the traceback is also shown in the output area.
        A broken callback therefore fails the notebook cell that created or
        moved the widget, under nbval as in a browser.
    """

    def __init__(self, f, **kwargs):
        from ipywidgets import Output, ValueWidget, fixed

        controls, constants = {}, {}
        for name, value in kwargs.items():
            if isinstance(value, fixed):
                constants[name] = value.value
            elif isinstance(value, ValueWidget):
                controls[name] = value
            else:
                raise TypeError(f"Interactive: argument {name!r} is {type(value).__name__}; pass a control "
                                "widget (slider, dropdown) or ipywidgets.fixed(value) for a constant")
        out = Output()
        super().__init__(children=[*controls.values(), out])
        self.add_class("widget-interact")
        self.f, self.out, self.result, self.error = f, out, None, None
        self._controls, self._constants = controls, constants
        for control in controls.values():
            control.observe(self._on_change, names="value")
        self.update()

    @property
    def controls(self):
        """dict of argument name -> control widget (``fixed`` arguments left out)."""
        return dict(self._controls)

    @property
    def kwargs(self):
        """The arguments of the next call: constants and the controls' current values."""
        return {**self._constants, **{name: w.value for name, w in self._controls.items()}}

    @property
    def stdout(self):
        """What the last call printed to standard output (str)."""
        return "".join(o.get("text", "") for o in self.out.outputs
                       if o.get("output_type") == "stream" and o.get("name") == "stdout")

    def _on_change(self, change):
        self.update()

    def update(self, *args):
        """Call the callback with the current values and show what it printed and drew."""
        self.error = None
        with _Capture() as capture:
            try:
                result = self.f(**self.kwargs)
            except Exception as exc:  # shown in the output area, then re-raised
                self.error = exc
        self.out.outputs = tuple(capture.outputs(self.error))
        if self.error is not None:
            raise WidgetCallbackError(f"the widget's callback failed: {self.error!r}") from self.error
        self.result = result
        return result

    def set(self, **values):
        """Set controls by argument name (each triggers the callback); returns ``result``."""
        unknown = sorted(set(values) - set(self._controls))
        if unknown:
            raise KeyError(f"no control named {', '.join(map(repr, unknown))}; "
                           f"the controls are {', '.join(map(repr, self._controls))}")
        for name, value in values.items():
            self._controls[name].value = value
        return self.result


class _Capture:
    """Catch stdout, stderr and rich displays in the kernel, as nbformat output dicts.

    IPython's ``capture_output`` swaps ``sys.stdout``/``sys.stderr`` and the
    shell's display publisher (so a figure shown by the inline backend is
    caught too); outside IPython only the streams are caught.
    """

    def __enter__(self):
        from IPython.utils.capture import capture_output

        self._cm = capture_output(stdout=True, stderr=True, display=True)
        self._captured = self._cm.__enter__()
        return self

    def __exit__(self, *exc):
        self._cm.__exit__(*exc)
        return False

    def outputs(self, error=None):
        import base64

        out = []
        for name, text in (("stdout", self._captured.stdout), ("stderr", self._captured.stderr)):
            if text:
                out.append({"output_type": "stream", "name": name, "text": text})
        for rich in self._captured.outputs:
            data = {mime: base64.b64encode(v).decode("ascii") if isinstance(v, bytes) else v
                    for mime, v in rich.data.items()}
            out.append({"output_type": "display_data", "data": data, "metadata": rich.metadata or {}})
        if error is not None:
            out.append(_error_output(error))
        return out


def _error_output(error):
    """An nbformat ``error`` output for ``error``, formatted as IPython shows tracebacks."""
    import traceback

    from IPython import get_ipython

    shell = get_ipython()
    if shell is not None:
        lines = shell.InteractiveTB.structured_traceback(type(error), error, error.__traceback__)
    else:
        lines = traceback.format_exception(type(error), error, error.__traceback__)
    return {"output_type": "error", "ename": type(error).__name__, "evalue": str(error),
            "traceback": list(lines)}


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


# ------------------------------------------------------------ shared helpers
def int_slider(value, lo, hi, description, step=1):
    """An IntSlider that updates only on release (``continuous_update=False``)."""
    from ipywidgets import IntSlider

    return IntSlider(value=value, min=lo, max=hi, step=step, description=description,
                     continuous_update=False)


def dropdown(options, value, description):
    """A Dropdown; ``options`` as for ipywidgets (values, or (label, value) pairs)."""
    from ipywidgets import Dropdown

    return Dropdown(options=options, value=value, description=description)


def demo_switch():
    """(track, sections) of the bundled demo switch: :func:`switchsurf.demo.load`."""
    from . import demo

    return demo.load()


def demo_surface(**options):
    """The demo switch surface on the right rail: ``SwitchSurface(track.right, sections, **options)``."""
    from .surface import SwitchSurface

    track, sections = demo_switch()
    return SwitchSurface(track.right, sections, **options)


#: Smoothing parameter (m³) of a ``smoothing`` profile in the course's comparisons:
#: about a tenth of the node spacing cubed (0.5 mm nodes). It keeps every demo section
#: at three segments; even so, z(y) misses the steep gauge corner of the blade by a
#: fraction of a millimetre, where z' is large and the ∫z''² penalty dominates. Fixed,
#: so that the comparison is of the spline, not of a parameter search.
SMOOTHING_LAM = 1e-11


def _mm(v, digits=4):
    return np.round(1000 * np.asarray(v, float), digits) + 0.0


def _roman(j):
    from .surface import segment_name

    return segment_name(int(j))


# ------------------------------------------------------- profile splines (03)
def profile_overshoot(section, per_interval=16):
    """Largest excursion (m) of z(y) beyond the two node values of any node interval.

    Between nodes y_i and y_i+1 a spline that "does not overshoot" stays
    within [min(z_i, z_i+1), max(z_i, z_i+1)] (PCHIP guarantees it). A
    smooth crown between two nodes near its top rises slightly above both,
    so a small value is genuine shape; large values are ringing.

    Parameters
    ----------
    section : ProfileSection
    per_interval : int
        Samples inside each interval.

    Returns
    -------
    overshoot : float
        Metres (>= 0).
    y_at : float
        Where it occurs (m).
    """
    y = section.y
    u = (np.arange(1, per_interval + 1) / (per_interval + 1))[None, :]
    yy = y[:-1, None] + np.diff(y)[:, None] * u                       # (n-1, k)
    zz = section.z(yy)
    zn = np.asarray(section.z)
    hi = np.maximum(zn[:-1], zn[1:])[:, None]
    lo = np.minimum(zn[:-1], zn[1:])[:, None]
    excess = np.maximum(zz - hi, lo - zz).clip(min=0.0)
    i = int(np.argmax(excess))
    return float(excess.ravel()[i]), float(yy.ravel()[i])


def show_profile(sections, section=0, kind="cubic", samples=1500):
    """One section's nodes and its spline z(y) of the chosen kind, and every kind side by side.

    Left: the whole section, nodes and spline (thesis Figs 2, 4, 5, 8).
    Right: every other kind minus the cubic spline (µm, clipped at ±60 µm),
    the chosen one thick: the kinds part company where the outline bends
    sharply, in the gap between blade and stock rail and at the corners.

    Parameters
    ----------
    sections : sequence of ProfileSection
    section : int
        Index into ``sections``.
    kind : str
        A name of :data:`switchsurf.SPLINE_KINDS` (``smoothing`` with the
        fixed λ = :data:`SMOOTHING_LAM`).

    Returns
    -------
    dict
        ``S`` (m), ``n_nodes``, ``kind``, ``overshoot`` (m) and ``overshoot_y``
        (m) of this kind, ``max_from_cubic`` (m, largest |z − z_cubic| over the
        section), ``node_residual`` (m, largest |z(y_i) − z_i|, zero for the
        interpolating kinds), ``y`` and ``z`` (samples, m), ``figure``.
    """
    import matplotlib.pyplot as plt

    from .splines import SPLINE_KINDS

    base = sections[int(section)]
    sec = _with_kind([base], kind)[0]
    cubic = _with_kind([base], "cubic")[0]
    yy = np.linspace(sec.y[0], sec.y[-1], samples)
    zz = sec.z(yy)
    over, over_y = profile_overshoot(sec)
    dev = float(np.max(np.abs(zz - cubic.z(yy))))
    resid = float(np.max(np.abs(sec.z(sec.y) - np.asarray(sec.z))))
    print(f"section {base.label if base.label is not None else section} at S = {sec.S:.3f} m: "
          f"{sec.y.size} nodes, y from {1000 * sec.y[0]:.3f} to {1000 * sec.y[-1]:.3f} mm")
    print(f"{kind}: overshoot {1e6 * over:.3f} µm (at y = {1000 * over_y:.3f} mm), "
          f"largest difference from cubic {1e6 * dev:.3f} µm, largest miss of a node {1e6 * resid:.3f} µm")

    fig, (whole, diff) = plt.subplots(1, 2, figsize=(12, 4.2), width_ratios=[1.3, 1], layout="constrained")
    whole.plot(1000 * sec.y, 1000 * np.asarray(sec.z), ".", color="0.3", ms=2.5, label="nodes")
    whole.plot(1000 * yy, 1000 * zz, color="tab:red", lw=1.2, label=f"z(y), {kind}")
    whole.set(xlabel="y (mm), to the left", ylabel="z (mm)",
              title=f"section at S = {sec.S:.2f} m: nodes and the spline z(y)")
    whole.grid(alpha=0.3)
    whole.legend(fontsize="small", loc="lower left")
    # every kind against the cubic spline: where and by how much they differ
    z_cubic = cubic.z(yy)
    for other in SPLINE_KINDS:
        if other == "cubic":
            continue
        zc = zz if other == kind else _with_kind([base], other)[0].z(yy)
        diff.plot(1000 * yy, 1e6 * (zc - z_cubic), lw=2.2 if other == kind else 0.7,
                  color="tab:red" if other == kind else None, label=other, zorder=3 if other == kind else 2)
    diff.axhline(0, color="k", lw=0.8)
    diff.set(xlabel="y (mm)", ylabel="z − z_cubic (µm)", ylim=(-60, 60),
             title="every kind minus the cubic spline (chosen kind thick)")
    diff.grid(alpha=0.3)
    diff.legend(fontsize="x-small", ncol=2, loc="lower left")
    _render(fig)
    return {"S": sec.S, "n_nodes": int(sec.y.size), "kind": kind, "overshoot": over, "overshoot_y": over_y,
            "max_from_cubic": dev, "node_residual": resid, "y": yy, "z": zz, "figure": fig}


def profile_widget(sections, section=0, kind="cubic"):
    """A slider for the section and a dropdown for the spline kind (thesis Figs 2, 8–10)."""
    from .splines import SPLINE_KINDS

    return Interactive(
        show_profile,
        sections=_fixed(list(sections)),
        section=int_slider(section, 0, len(sections) - 1, "section"),
        kind=dropdown(list(SPLINE_KINDS), kind, "spline"),
        samples=_fixed(1500),
    )


# ------------------------------------------------------------- segments (04)
def noisy_section(section, noise=0.0, seed=0, **options):
    """``section`` with Gaussian noise of standard deviation ``noise`` (m) added to its z.

    The noise is reproducible: numpy's ``default_rng(seed)``. ``options``
    are :class:`ProfileSection` keywords (``spline``, ``lam``,
    ``min_width``, ``curvature_threshold``...).
    """
    from .profile import ProfileSection

    z = np.asarray(section.z) + noise * np.random.default_rng(seed).standard_normal(section.y.size)
    keep = {"curve": section.curve, "label": section.label, "source": section.source}
    keep.update(options)
    if "spline" not in keep:
        keep["spline"] = section.spline
    return ProfileSection(section.S, section.y, z, **keep)


def show_segments(sections, section=3, noise_um=0.0, min_width_mm=1.0, curvature_threshold=0.5,
                  spline="cubic", lam=1e-8, seed=0, samples=3000):
    """z'' of one section, its sign, and the segments it gives (thesis ch. 2.5, Fig. 11).

    Parameters
    ----------
    sections : sequence of ProfileSection
    section : int
        Index into ``sections``.
    noise_um : float
        Standard deviation of Gaussian noise added to z (µm), seeded.
    min_width_mm : float
        Narrowest run of one sign of z'' kept as a segment (mm).
    curvature_threshold : float
        Smallest peak |κ| of a run kept as a segment (1/m).
    spline : {"cubic", "smoothing", ...}
        Profile spline kind; ``"smoothing"`` uses the fixed ``lam`` (m³).

    Returns
    -------
    dict
        ``raw_sign_changes`` (m), ``breakpoints`` (m), ``n_segments``,
        ``signs`` (in segment order), ``section`` (the ProfileSection used),
        ``figure``.
    """
    import matplotlib.pyplot as plt

    from .plotting import SEGMENT_COLOURS

    base = sections[int(section)]
    opts = {"spline": spline, "min_width": min_width_mm * 1e-3, "curvature_threshold": curvature_threshold}
    if spline == "smoothing":
        opts["lam"] = lam
    sec = noisy_section(base, noise_um * 1e-6, seed, **opts)
    seg = sec.segmentation
    raw, bp = seg.raw_sign_changes, seg.breakpoints
    m = bp.size - 1
    signs = sec.segment_signs
    names = [sec.segment_name(j) for j in range(m)]
    print(f"section at S = {sec.S:.3f} m, noise {noise_um:.2f} µm, {spline} spline"
          + (f" (λ = {lam:.0e} m³)" if spline == "smoothing" else ""))
    print(f"z'' changes sign {raw.size} times; kept (min width {min_width_mm:.2f} mm, "
          f"|κ| >= {curvature_threshold:.2f} 1/m): {m} segments")
    print("breakpoints (mm):", np.array2string(_mm(bp, 3), precision=3, floatmode="fixed"))
    print("signs of z'' in segment order", " ".join(f"{n}:{'+' if s > 0 else '−'}" for n, s in zip(names, signs)),
          "— the thesis's three" if m == 3 and list(signs) == [-1, 1, -1] else "— NOT the thesis's I−, II+, III−")

    yy = np.linspace(sec.y[0], sec.y[-1], samples)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(11, 6), sharex=True, height_ratios=[1.2, 1],
                                      layout="constrained")
    for j in range(m):
        a, b = sorted(sec.segment_ends(j))
        part = yy[(yy >= a) & (yy <= b)]
        col = SEGMENT_COLOURS[j % len(SEGMENT_COLOURS)]
        top.plot(1000 * part, 1000 * sec.z(part), color=col, lw=1.5, label=f"segment {names[j]}" if j < 6 else None)
    top.plot(1000 * bp, 1000 * sec.z(bp), "o", color="k", ms=4, label="breakpoints")
    top.set(ylabel="z (mm)", title=f"{m} segment{'s' if m != 1 else ''} at S = {sec.S:.2f} m "
                                     "(numbered from the gauge side)")
    top.grid(alpha=0.3)
    top.legend(fontsize="small", ncol=4, loc="lower left")
    d2 = sec.z(yy, 2)
    bottom.fill_between(1000 * yy, d2, 0, where=d2 > 0, color="tab:blue", alpha=0.35, label="z'' > 0")
    bottom.fill_between(1000 * yy, d2, 0, where=d2 < 0, color="tab:red", alpha=0.35, label="z'' < 0")
    bottom.plot(1000 * yy, d2, color="k", lw=0.6)
    for r in raw:
        bottom.axvline(1000 * r, color="0.5", lw=0.5, ls=":")
    for b_ in bp[1:-1]:
        bottom.axvline(1000 * b_, color="k", lw=1.0)
    lim = np.percentile(np.abs(d2), 99) * 1.3 + 1e-9
    bottom.set(xlabel="y (mm), to the left", ylabel="z'' (1/m)", ylim=(-lim, lim),
               title="second derivative: dotted every sign change, solid the breakpoints kept "
                     "(peaks in the gap clipped)")
    bottom.grid(alpha=0.3)
    bottom.legend(fontsize="small", loc="lower left")
    _render(fig)
    return {"raw_sign_changes": raw, "breakpoints": bp, "n_segments": m, "signs": signs,
            "section": sec, "figure": fig}


def segments_widget(sections, section=3, noise_um=0.0, min_width_mm=1.0, curvature_threshold=0.5,
                    spline="cubic"):
    """Controls for the section, the noise and the suppression thresholds (thesis Fig. 11)."""
    return Interactive(
        show_segments,
        sections=_fixed(list(sections)),
        section=int_slider(section, 0, len(sections) - 1, "section"),
        noise_um=slider(noise_um, 0.0, 20.0, 0.5, "noise (µm)", ".1f"),
        min_width_mm=slider(min_width_mm, 0.0, 6.0, 0.25, "min width (mm)", ".2f"),
        curvature_threshold=slider(curvature_threshold, 0.0, 10.0, 0.5, "min |κ| (1/m)", ".1f"),
        spline=dropdown(["cubic", "smoothing"], spline, "spline"),
        lam=_fixed(1e-8),
        seed=_fixed(0),
        samples=_fixed(3000),
    )


# ---------------------------------------------------- node interpolation (05)
def show_node_interpolation(surface, segment=0, t=0.5, S=12.0, samples=300):
    """The thesis's node interpolation (ch. 3.3, Figs 12–13) at one (segment, t, S).

    On every section k the point of parameter t in the segment,
    y_k(t) = (1 − t)·y_start,k + t·y_end,k and z_k(t) = z_k(y_k(t)) (solid);
    splines in S through (S_k, y_k(t)) and (S_k, z_k(t)) of the surface's
    longitudinal kind; and their value at S, the interpolated point (hollow).
    The construction is done here literally, from the sections and
    :func:`switchsurf.splines.make_spline`; the surface's own
    ``local_point`` is the same number by a faster road.

    Parameters
    ----------
    surface : SwitchSurface
    segment : int
        0 .. n_segments − 1 (0 is segment I).
    t : float
        In [0, 1].
    S : float
        Track position (m). Beyond the first or last section (``ends="sweep"``)
        the point is the surface's swept end, not the spline's.

    Returns
    -------
    dict
        ``y``, ``z`` (m), ``point`` (2,) of the interpolated point, ``global``
        (3,) r = R(S) + A(S)·[0, y, z], ``section_points`` (n, 2) (y_k(t),
        z_k(t)), ``S_sections`` (n,), ``segment``, ``t``, ``S``, ``figure``.
    """
    import matplotlib.pyplot as plt

    from .plotting import SEGMENT_COLOURS, _local_axes_3d
    from .splines import make_spline

    segment, t, S = int(segment), float(t), float(S)
    S_k = np.asarray(surface.S_sections)
    if surface.parameterisation == "y-linear":
        pts = []
        for sec in surface.sections:
            y0, y1 = sec.segment_ends(segment)
            y = (1.0 - t) * y0 + t * y1
            pts.append((y, float(sec.z(y))))
        nodes = np.array(pts)
    else:  # arc-length placement of t: the surface knows where the nodes are
        nodes = surface.local_point(segment, t, S_k)
    spline = make_spline(S_k, nodes, surface.longitudinal, lam=surface.lam)
    inside = S_k[0] <= S <= S_k[-1]
    p = spline(S) if inside else surface.local_point(segment, t, S)
    r = surface.curve.to_global(S, p[0], p[1])
    name = _roman(segment)
    print(f"interpolated point: y = {1000 * p[0]:.4f} mm, z = {1000 * p[1]:.4f} mm "
          f"(segment {name}, t = {t:.2f}, S = {S:.2f} m)")
    print("global point r = R(S) + A(S)·[0, y, z] = [" + ", ".join(f"{v:.6f}" for v in r) + "] m"
          + ("" if inside else "  (beyond the sections: the swept end)"))

    col = SEGMENT_COLOURS[segment % len(SEGMENT_COLOURS)]
    fig = plt.figure(figsize=(12, 5.2), layout="constrained")
    gs = fig.add_gridspec(2, 2, width_ratios=[1.7, 1])
    ax = fig.add_subplot(gs[:, 0], projection="3d")
    for sec in surface.sections:
        yy = np.linspace(sec.y[0], sec.y[-1], samples)
        ax.plot(np.full_like(yy, sec.S), 1000 * yy, 1000 * sec.z(yy), color="0.6", lw=0.8)
    SS = np.linspace(S_k[0], S_k[-1], samples)
    curve = spline(SS)
    ax.plot(SS, 1000 * curve[:, 0], 1000 * curve[:, 1], color=col, lw=1.5)
    ax.scatter(S_k, 1000 * nodes[:, 0], 1000 * nodes[:, 1], color="k", s=22, depthshade=False)
    # the profile of this segment at S, t from 0 to 1, as the surface has it
    tt = np.linspace(0.0, 1.0, 60)
    prof = surface.local_point(segment, tt, np.full_like(tt, S))
    ax.plot(np.full_like(tt, S), 1000 * prof[:, 0], 1000 * prof[:, 1], color=col, ls="--", lw=1)
    ax.scatter([S], [1000 * p[0]], [1000 * p[1]], facecolors="white", edgecolors="k", s=70,
               linewidths=1.5, depthshade=False)
    _local_axes_3d(ax)
    ax.view_init(elev=26, azim=-60)
    ax.set_title(f"segment {name}: section points at t = {t:.2f} (solid), the longitudinal\n"
                 f"{surface.longitudinal} spline through them, the point at S = {S:.2f} m (hollow)")
    for row, (c, lab) in enumerate(((0, "y"), (1, "z"))):
        a2 = fig.add_subplot(gs[row, 1])
        a2.plot(SS, 1000 * curve[:, c], color=col)
        a2.plot(S_k, 1000 * nodes[:, c], "o", color="k", ms=5)
        a2.plot([S], [1000 * p[c]], "o", mfc="white", mec="k", ms=9, mew=1.5)
        a2.set(ylabel=f"{lab} (mm)", xlabel="S (m)" if row else None,
               title=f"{lab}_k(t) against S_k and the spline {lab}(t, S)")
        a2.grid(alpha=0.3)
    _render(fig)
    return {"y": float(p[0]), "z": float(p[1]), "point": np.asarray(p, float), "global": r,
            "section_points": nodes, "S_sections": S_k, "segment": segment, "t": t, "S": S, "figure": fig}


def node_interpolation_widget(surface, segment=0, t=0.5, S=12.0):
    """Sliders ``t`` and ``S`` and a segment choice for the node interpolation (thesis Fig. 13)."""
    lo, hi = float(surface.S_sections[0]), float(surface.S_sections[-1])
    return Interactive(
        show_node_interpolation,
        surface=_fixed(surface),
        segment=dropdown([(_roman(j), j) for j in range(surface.n_segments)], segment, "segment"),
        t=slider(t, 0.0, 1.0, 0.01, "t", ".2f"),
        S=slider(S, lo, hi, 0.05, "S", ".2f"),
        samples=_fixed(300),
    )


# -------------------------------------------------------- switch surface (06)
def show_surface(surface, segment="all", resolution=15, view="oblique"):
    """Segment surfaces and the complete surface (thesis ch. 3.4, Figs 14–17).

    Parameters
    ----------
    surface : SwitchSurface
    segment : int or "all"
        One segment (0 is I) or the complete surface.
    resolution : int
        Grid points across each segment; along the track eight times as many.
    view : str
        A name of :data:`switchsurf.plotting.SURFACE_VIEWS`, or
        ``"cross-section with normals"``: the profile at the middle of the
        sections with its unit normals, in the track frame.

    Returns
    -------
    dict
        ``segments`` (list of int), ``n_points``, ``z_range`` (m, min and
        max of the drawn grid), ``max_crease`` (rad), ``crease_join``,
        ``crease_S`` (m), ``grid`` (SurfaceGrid), ``figure``.
    """
    import matplotlib.pyplot as plt

    from .plotting import SEGMENT_COLOURS, plot_surface

    segs = list(range(surface.n_segments)) if segment == "all" else [int(segment)]
    n_t, n_S = int(resolution), 8 * int(resolution)
    grid = surface.grid(n_t=n_t, n_S=n_S, segments=segs)
    angle, join, S_c = surface.max_crease()
    zr = (float(grid.local[..., 1].min()), float(grid.local[..., 1].max()))
    names = ", ".join(_roman(j) for j in segs)
    print(f"segment{'s' if len(segs) > 1 else ''} {names}: {len(segs)} × {n_t} × {n_S} = "
          f"{len(segs) * n_t * n_S} points, S from {grid.S[0]:.2f} to {grid.S[-1]:.2f} m")
    print(f"height z from {1000 * zr[0]:.3f} to {1000 * zr[1]:.3f} mm (track frame)")
    if join is not None:
        print(f"largest crease of the complete surface: {1000 * angle:.3f} mrad "
              f"at join {_roman(join)}|{_roman(join + 1)}, S = {S_c:.2f} m")
    if view == "cross-section with normals":
        S_mid = 0.5 * (surface.S_sections[0] + surface.S_sections[-1])
        A = surface.curve.frame(S_mid)
        fig, ax = plt.subplots(figsize=(11, 4.5), layout="constrained")
        for j in segs:
            tt = np.linspace(0, 1, 120)
            p = surface.local_point(j, tt, S_mid)
            ax.plot(1000 * p[:, 0], 1000 * p[:, 1], color=SEGMENT_COLOURS[j % len(SEGMENT_COLOURS)],
                    lw=1.6, label=f"segment {_roman(j)}")
            tq = np.linspace(0, 1, max(3, n_t // 2))
            q = surface.local_point(j, tq, S_mid)
            n_loc = surface.normal(j, tq, S_mid) @ A      # A^T n: the normal in the track frame
            ax.quiver(1000 * q[:, 0], 1000 * q[:, 1], n_loc[:, 1], n_loc[:, 2], angles="xy",
                      scale_units="xy", scale=1 / 6.0, width=0.002, color="k")
        ax.set(aspect="equal", xlabel="y (mm)", ylabel="z (mm)",
               title=f"profile at S = {S_mid:.2f} m with unit normals (6 mm long), away from the material")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    else:
        fig = plot_surface(surface, segments=segs, n_t=n_t, n_S=n_S, view=view)
    _render(fig)
    return {"segments": segs, "n_points": len(segs) * n_t * n_S, "z_range": zr, "max_crease": angle,
            "crease_join": join, "crease_S": S_c, "grid": grid, "figure": fig}


def surface_widget(surface, segment="all", resolution=15, view="oblique"):
    """Controls for the segment, the resolution and the view (thesis Figs 14–17)."""
    from .plotting import SURFACE_VIEWS

    options = [(f"segment {_roman(j)}", j) for j in range(surface.n_segments)] + [("complete surface", "all")]
    return Interactive(
        show_surface,
        surface=_fixed(surface),
        segment=dropdown(options, segment, "show"),
        resolution=int_slider(resolution, 4, 40, "resolution"),
        view=dropdown(list(SURFACE_VIEWS) + ["cross-section with normals"], view, "view"),
    )


# -------------------------------------------------------- spline choices (07)
def _with_kind(sections, kind, lam=None):
    """The sections with profile spline ``kind`` (themselves when they have it already).

    A ``smoothing`` kind gets the fixed ``lam`` (default :data:`SMOOTHING_LAM`).
    """
    if kind == "smoothing":
        lam = SMOOTHING_LAM if lam is None else lam
        return [s if (s.spline == kind and s.lam == lam) else s.with_spline(kind, lam=lam) for s in sections]
    return [s if s.spline == kind else s.with_spline(kind) for s in sections]


def _normal_angle(a, b):
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.einsum("...i,...i->...", a, b))


def spline_choice_numbers(curve, sections, profile="cubic", longitudinal="cubic",
                          parameterisation="y-linear", *, reference=None, n_t=9, n_between=4,
                          lam=1e-8):
    """Key numbers of one choice of profile spline, longitudinal spline and parameterisation.

    Parameters
    ----------
    curve : TrackCurve
    sections : sequence of ProfileSection
        Their spline kind is replaced by ``profile``.
    profile, longitudinal : str
        Names of :data:`switchsurf.SPLINE_KINDS`. A ``smoothing`` profile
        uses λ = :data:`SMOOTHING_LAM`; a ``smoothing`` longitudinal spline
        the fixed ``lam`` (m³, weighing ∫p''² dS against squared misses).
    parameterisation : {"y-linear", "arc-length"}
    reference : SwitchSurface, optional
        Surface to compare normals, heights and curvatures with, at the same
        (S, y); default cubic / cubic / y-linear.
    n_t : int
        Parameter values per segment sampled.
    n_between : int
        Positions sampled between neighbouring sections (plus the sections).

    Returns
    -------
    dict
        ``ok`` (False when the surface cannot be built; ``error`` says why),
        ``profile_overshoot`` (m, largest over the sections, see
        :func:`profile_overshoot`), ``longitudinal_overshoot`` (m, largest
        excursion of y(t, S) or z(t, S) beyond the values at the two
        neighbouring sections), ``max_crease`` (rad, across the segment
        joins), ``normal_jump`` (rad, largest change of the normal across a
        section: nonzero only for a C⁰ longitudinal spline), ``normal_change``
        (rad, largest angle to the reference's normal at the same (S, y)),
        ``height_change`` (m, largest |z − z_ref| there), ``max_curvature``
        (1/m, largest |principal curvature|), ``curvature_change`` (1/m,
        largest |κ − κ_ref| at the same (S, y)), ``surface``.
    """
    from .errors import SwitchSurfError
    from .surface import SwitchSurface

    out = {"profile": profile, "longitudinal": longitudinal, "parameterisation": parameterisation, "ok": True}
    try:
        secs = _with_kind(sections, profile)
        # ask every section for its segments first: a kind without curvature
        # (linear) then fails with the section's own SegmentationError
        [s.n_segments for s in secs]
        surf = SwitchSurface(curve, secs, longitudinal=longitudinal, parameterisation=parameterisation,
                             lam=lam if longitudinal == "smoothing" else None)
    except SwitchSurfError as exc:
        out.update(ok=False, error=getattr(exc, "what", str(exc)))
        return out
    if reference is None:
        reference = SwitchSurface(curve, _with_kind(sections, "cubic"))
    S_k = surf.S_sections
    out["profile_overshoot"] = max(profile_overshoot(s)[0] for s in secs)
    # longitudinal overshoot, between each pair of neighbouring sections
    u = np.arange(1, n_between + 1) / (n_between + 1)
    S_in = (S_k[:-1, None] + np.diff(S_k)[:, None] * u).ravel()             # (q,)
    t = np.linspace(0.0, 1.0, n_t)
    m = surf.n_segments
    seg = np.arange(m)[:, None, None]
    P = surf.local_point(seg, t[None, :, None], S_in[None, None, :])         # (m, n_t, q, 2)
    N = surf.local_point(seg, t[None, :, None], S_k[None, None, :])         # (m, n_t, n, 2)
    left = np.repeat(np.arange(S_k.size - 1), n_between)
    lo = np.minimum(N[:, :, left], N[:, :, left + 1])
    hi = np.maximum(N[:, :, left], N[:, :, left + 1])
    out["longitudinal_overshoot"] = float(np.max(np.maximum(P - hi, lo - P).clip(min=0.0)))
    out["max_crease"] = surf.max_crease()[0]
    # the normal on both sides of every inner section
    eps = 1e-6
    Sa, Sb = S_k[1:-1] - eps, S_k[1:-1] + eps
    na = surf.normal(seg, t[None, :, None], Sa[None, None, :])
    nb = surf.normal(seg, t[None, :, None], Sb[None, None, :])
    out["normal_jump"] = float(np.max(_normal_angle(na, nb)))
    # compare with the reference at the same (S, y): inside both surfaces' lateral extent
    S_all = np.union1d(S_in, S_k[1:-1])
    b1, b2 = surf.segment_boundaries(S_all), reference.segment_boundaries(S_all)
    y_lo = np.maximum(b1.min(axis=1), b2.min(axis=1))
    y_hi = np.minimum(b1.max(axis=1), b2.max(axis=1))
    w = np.linspace(0.02, 0.98, 4 * n_t)
    Y = y_lo[:, None] + (y_hi - y_lo)[:, None] * w[None, :]
    SS = np.broadcast_to(S_all[:, None], Y.shape)
    sg1, t1 = surf.locate(SS, Y)
    sg2, t2 = reference.locate(SS, Y)
    out["normal_change"] = float(np.max(_normal_angle(surf.normal(sg1, t1, SS), reference.normal(sg2, t2, SS))))
    out["height_change"] = float(np.max(np.abs(surf.height(SS, Y) - reference.height(SS, Y))))
    k1 = surf.principal_curvatures(sg1, t1, SS)[0]
    k2 = reference.principal_curvatures(sg2, t2, SS)[0]
    # the across-rail curvature is the one of larger magnitude; compare the pair
    out["max_curvature"] = float(np.max(np.abs(k1)))
    out["curvature_change"] = float(np.max(np.abs(k1 - k2)))
    out["surface"] = surf
    return out


def spline_choice_table(curve, sections, choices=None, **options):
    """:func:`spline_choice_numbers` for a list of (profile, longitudinal, parameterisation).

    By default: every profile kind with cubic longitudinal splines, every
    longitudinal kind with cubic profiles, and both parameterisations with
    cubic / cubic — the exploration the thesis leaves open.

    Returns
    -------
    list of dict
    """
    from .splines import SPLINE_KINDS

    if choices is None:
        choices = ([(k, "cubic", "y-linear") for k in SPLINE_KINDS]
                   + [("cubic", k, "y-linear") for k in SPLINE_KINDS if k != "cubic"]
                   + [("cubic", "cubic", "arc-length")])
    from .surface import SwitchSurface

    # one set of sections per profile kind: segmenting them is the slow part
    by_kind = {}
    for c in choices:
        if c[0] not in by_kind:
            by_kind[c[0]] = _with_kind(sections, c[0])
    reference = SwitchSurface(curve, by_kind.get("cubic") or _with_kind(sections, "cubic"))
    return [spline_choice_numbers(curve, by_kind[c[0]], *c, reference=reference, **options) for c in choices]


def format_choice_row(row):
    """One line of a spline-choice table (µm, mrad, 1/m)."""
    head = f"{row['profile']:13s} {row['longitudinal']:13s} {row['parameterisation']:10s}"
    if not row["ok"]:
        why = " ".join(row["error"].split())
        return f"{head}  cannot be built: {why[:150]}"
    return (f"{head} {1e6 * row['profile_overshoot']:9.3f} {1e6 * row['longitudinal_overshoot']:9.3f} "
            f"{1000 * row['max_crease']:8.3f} {1000 * row['normal_jump']:8.3f} "
            f"{1000 * row['normal_change']:8.3f} {1e6 * row['height_change']:9.3f} "
            f"{row['max_curvature']:8.1f} {row['curvature_change']:8.2f}")


CHOICE_HEADER = (f"{'profile':13s} {'longitud.':13s} {'param.':10s} {'prof.os':>9s} {'long.os':>9s} "
                 f"{'crease':>8s} {'n-jump':>8s} {'Δnormal':>8s} {'Δheight':>9s} {'max|κ|':>8s} {'Δκ':>8s}\n"
                 f"{'':13s} {'':13s} {'':10s} {'µm':>9s} {'µm':>9s} {'mrad':>8s} {'mrad':>8s} "
                 f"{'mrad':>8s} {'µm':>9s} {'1/m':>8s} {'1/m':>8s}")


def show_spline_choice(curve, sections, profile="cubic", longitudinal="cubic", parameterisation="y-linear"):
    """Numbers and a picture of one spline choice against cubic / cubic / y-linear.

    Left: crease angle along the joins. Right: the height difference from the
    reference across the rail at the middle of the widest section gap.

    Returns
    -------
    dict
        Those of :func:`spline_choice_numbers`, and ``figure``.
    """
    import matplotlib.pyplot as plt

    from .plotting import plot_creases
    from .surface import SwitchSurface

    ref = SwitchSurface(curve, _with_kind(sections, "cubic"))
    row = spline_choice_numbers(curve, sections, profile, longitudinal, parameterisation, reference=ref)
    print(CHOICE_HEADER)
    print(format_choice_row(row))
    if not row["ok"]:
        row["figure"] = None
        return row
    surf = row["surface"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 3.8), layout="constrained")
    plot_creases(surf, ax=a)
    a.set_title("crease at the joins (grey: sections)", fontsize="medium")
    gap = int(np.argmax(np.diff(surf.S_sections)))
    S_mid = float(surf.S_sections[gap:gap + 2].mean())
    bnd = surf.segment_boundaries(S_mid)
    bref = ref.segment_boundaries(S_mid)
    lo, hi = max(bnd.min(), bref.min()), min(bnd.max(), bref.max())
    yy = np.linspace(lo, hi, 800)
    dz = surf.height(S_mid, yy) - ref.height(S_mid, yy)
    b.plot(1000 * yy, 1e6 * dz, color="tab:purple")
    for y_b in bnd:
        b.axvline(1000 * y_b, color="0.7", lw=0.8)
    b.set(xlabel="y (mm)", ylabel="z − z_reference (µm)",
          title=f"height against cubic / cubic / y-linear at S = {S_mid:.2f} m (grey: joins)")
    b.grid(alpha=0.3)
    _render(fig)
    row["figure"] = fig
    return row


def spline_choice_widget(curve, sections, profile="cubic", longitudinal="pchip", parameterisation="y-linear"):
    """Dropdowns for the profile kind, the longitudinal kind and the parameterisation."""
    from .splines import SPLINE_KINDS

    return Interactive(
        show_spline_choice,
        curve=_fixed(curve),
        sections=_fixed(list(sections)),
        profile=dropdown(list(SPLINE_KINDS), profile, "profile"),
        longitudinal=dropdown(list(SPLINE_KINDS), longitudinal, "longitudinal"),
        parameterisation=dropdown(["y-linear", "arc-length"], parameterisation, "t placed"),
    )
