"""Notebook controls for the course: each chapter's view wired to its sliders.

Each ``*_widget`` function returns an :class:`Interactive` (controls with
``continuous_update=False`` and an output area) whose callback is a plain
``show_*`` function of :mod:`switchsurf.course.views`, so pytest can call the
function directly, or set a slider's value and read ``widget.result``,
without a notebook.

An exception raised in a callback is shown in the widget's output area,
where a test runner cannot see it; :class:`Interactive` also re-raises it
(as :class:`WidgetCallbackError`), so a broken callback fails the notebook
cell that created or moved the widget. :class:`Interactive` catches what a
callback prints and draws in the kernel and fills the output area itself,
so headless executors (nbconvert, Voilà, myst-nb) never stall on it.

Displayed, an :class:`Interactive` offers two static representations beside
its live view: ``text/html`` (the controls' values, the printed text and the
figures of its output area) and ``text/plain`` (the values and the text).
A live front end (JupyterLab, Voilà) draws the widget; the documentation
site, which has no kernel to run the callbacks, shows the snapshot of the
widget as it was displayed.
"""

from __future__ import annotations

import re

import numpy as np
from ipywidgets import Dropdown, FloatSlider, HBox, IntProgress, IntSlider, Label, Output, ValueWidget, VBox, fixed

from ..segments import segment_name
from .views import (show_contact, show_crossing_section, show_node_interpolation, show_profile, show_rotation,
                    show_segmentation_rules, show_segments, show_spline_choice, show_surface, show_track_frame,
                    show_wheelset)

__all__ = ["Interactive", "WidgetCallbackError", "slider", "int_slider", "dropdown", "rotation_widget",
           "track_widget", "profile_widget", "segments_widget", "segmentation_rules_widget",
           "node_interpolation_widget", "surface_widget", "spline_choice_widget", "crossing_widget", "contact_widget", "wheelset_widget", "ProgressBar", "progress_bar"]


class WidgetCallbackError(RuntimeError):
    """A widget's callback raised; the original exception is the ``__cause__``."""


class Interactive(VBox):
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

    Parameters
    ----------
    f : callable
        The callback, called as ``f(**values)`` with one keyword per entry of
        ``kwargs``; usually a ``show_*`` function of
        :mod:`switchsurf.course.views`. Its return value is kept as
        ``result``.
    **kwargs
        Argument name -> an ipywidgets value widget (its ``value`` is passed,
        and a change of it calls ``f`` again) or ``ipywidgets.fixed(value)``
        (``value`` passed every time). The controls are shown in this order,
        above the output area.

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
    TypeError
        From the constructor, for an argument that is neither a value widget
        nor ``ipywidgets.fixed``.

    Notes
    -----
    When displayed, the widget's mime bundle holds, besides the widget view
    (``application/vnd.jupyter.widget-view+json``, which JupyterLab and
    Voilà draw), a static snapshot of its state at that moment
    (:meth:`snapshot`): ``text/html`` with the controls' values, the printed
    text and the figures as inline PNGs, and ``text/plain`` with the values
    and the text. A front end without the widget manager or without a
    kernel (the documentation site, a notebook viewer, a console) shows the
    snapshot instead of a placeholder.
    """

    def __init__(self, f, **kwargs):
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
        """Call the callback with the current values and show what it printed and drew.

        Parameters
        ----------
        *args
            Ignored: room for the change record ipywidgets passes to an
            observer, so that ``update`` can observe a control itself.

        Returns
        -------
        object
            The callback's return value, also kept as ``result``.

        Raises
        ------
        WidgetCallbackError
            The callback raised; its exception is the ``__cause__``, kept as
            ``error`` and shown as a traceback in the output area. ``result``
            keeps the previous call's value.
        """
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

    def snapshot(self):
        """The widget as it is now, without a front end: ``{"text/html": ..., "text/plain": ...}``.

        The controls' values as their readouts show them, then what the last
        call printed and displayed: text as preformatted blocks, figures
        (``image/png``) inline as data URIs, a traceback when the call raised.

        Returns
        -------
        dict of str -> str
            ``"text/html"``: the values as a list, then the outputs, in a
            ``<div class="switchsurf-snapshot">``; ``"text/plain"``: the
            values on one line, then the printed text.
        """
        return {"text/html": _snapshot_html(self), "text/plain": _snapshot_text(self)}

    def _repr_mimebundle_(self, **kwargs):
        bundle = super()._repr_mimebundle_(**kwargs)
        if bundle is None:
            return None
        return {**bundle, **self.snapshot()}

    def set(self, **values):
        """Set controls by argument name (each triggers the callback); returns ``result``.

        Parameters
        ----------
        **values
            Argument name -> new value of its control, in the control's own
            units (a slider clips it to its range).

        Returns
        -------
        object
            ``result``: the callback's return value after the last change.

        Raises
        ------
        KeyError
            A name that is not a control (a ``fixed`` argument included),
            before any control is set.
        WidgetCallbackError
            The callback raised on a change.
        """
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


def _readout(control):
    """A control's value as its readout shows it: a selection's label, a slider's formatted value."""
    label = getattr(control, "label", None)
    if label is not None:
        return str(label)
    value = control.value
    fmt = getattr(control, "readout_format", None)
    if fmt:
        try:
            return format(value, fmt)
        except (TypeError, ValueError):
            pass
    return str(value)


def _control_values(widget):
    return [f"{control.description or name} = {_readout(control)}" for name, control in widget.controls.items()]


#: Terminal colour codes, which IPython's tracebacks carry.
_ANSI = re.compile(r"\x1b\[[0-9;]*[A-Za-z]")


def _plain(text):
    """Text without terminal colour codes."""
    return _ANSI.sub("", text)


def _texts(output):
    """The text parts of one nbformat output dict, in order."""
    kind = output.get("output_type")
    if kind == "stream":
        return [output.get("text", "")]
    if kind == "error":
        return [_plain("\n".join(output.get("traceback", [])))]
    data = output.get("data", {})
    if "text/plain" in data and not ({"image/png", "text/html", "image/svg+xml"} & set(data)):
        return [data["text/plain"]]
    return []


def _snapshot_text(widget):
    parts = [", ".join(_control_values(widget))]
    for output in widget.out.outputs:
        parts.extend(t.rstrip("\n") for t in _texts(output))
    return "\n".join(p for p in parts if p) + "\n"


def _snapshot_html(widget):
    from html import escape

    items = "".join(f"<li>{escape(v)}</li>" for v in _control_values(widget))
    parts = [f'<ul class="switchsurf-snapshot-controls">{items}</ul>']
    for output in widget.out.outputs:
        data = output.get("data", {})
        if "image/png" in data:
            png = data["image/png"]
            png = png if isinstance(png, str) else png.decode("ascii")
            alt = escape(str(data.get("text/plain", "figure")), quote=True)
            parts.append(f'<img src="data:image/png;base64,{png.strip()}" alt="{alt}">')
        elif "image/svg+xml" in data:
            parts.append(str(data["image/svg+xml"]))
        elif "text/html" in data:
            parts.append(str(data["text/html"]))
        else:
            parts.extend(f"<pre>{escape(t)}</pre>" for t in _texts(output) if t)
    return f'<div class="switchsurf-snapshot">{"".join(parts)}</div>'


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
    """A FloatSlider that updates only on release (``continuous_update=False``).

    Parameters
    ----------
    value : float
        Initial value, in the units of the argument it drives (m, rad, ...);
        clipped to [lo, hi].
    lo, hi : float
        Slider range, same units.
    step : float
        Slider step, same units.
    description : str
        Label shown beside the slider (and in a widget's snapshot).
    readout_format : str
        Format specification of the readout (``format(value, readout_format)``).

    Returns
    -------
    ipywidgets.FloatSlider
    """
    return FloatSlider(value=value, min=lo, max=hi, step=step, description=description,
                       continuous_update=False, readout_format=readout_format)


def rotation_widget(phi=0.3, theta=0.1, psi=0.6):
    """Sliders φ, θ, ψ (rad) moving frame 2 (thesis Fig. 7).

    Parameters
    ----------
    phi, theta, psi : float
        Initial Euler angles (rad) of the rotation Rz(ψ)·Ry(θ)·Rx(φ); the
        sliders run over [−π, π] for φ and ψ and [−π/2, π/2] for θ, in steps
        of 0.01 rad. The point r2 in frame 2 and the origin R of frame 2
        in frame 1 are fixed at (0.6, 0.4, 0.3) and (0.5, 0.2, 0.1).

    Returns
    -------
    Interactive
        Calls :func:`~switchsurf.course.views.show_rotation`; ``result`` is
        its dict.
    """
    return Interactive(
        show_rotation,
        phi=slider(phi, -np.pi, np.pi, 0.01, "φ"),
        theta=slider(theta, -np.pi / 2, np.pi / 2, 0.01, "θ"),
        psi=slider(psi, -np.pi, np.pi, 0.01, "ψ"),
        point=fixed((0.6, 0.4, 0.3)),
        origin=fixed((0.5, 0.2, 0.1)),
    )


def track_widget(track, curve="center", S=None):
    """A slider for S moving the track frame along ``track[curve]``.

    Parameters
    ----------
    track : Track
        The track (:func:`~switchsurf.course.demo.load_track`).
    curve : {"center", "left", "right"}
        The curve whose frame is shown (fixed).
    S : float, optional
        Initial position (m); default the middle of the curve's ``S_range``,
        over which the slider runs in steps of 0.1 m.

    Returns
    -------
    Interactive
        Calls :func:`~switchsurf.course.views.show_track_frame`; ``result``
        is its dict.

    Raises
    ------
    TrackError
        ``curve`` names no curve of the track.
    """
    lo, hi = track[curve].S_range
    return Interactive(
        show_track_frame,
        track=fixed(track),
        S=slider((lo + hi) / 2 if S is None else S, lo, hi, 0.1, "S"),
        curve=fixed(curve),
    )


def int_slider(value, lo, hi, description, step=1):
    """An IntSlider that updates only on release (``continuous_update=False``).

    Parameters
    ----------
    value : int
        Initial value; clipped to [lo, hi].
    lo, hi : int
        Slider range, both included.
    description : str
        Label shown beside the slider (and in a widget's snapshot).
    step : int
        Slider step.

    Returns
    -------
    ipywidgets.IntSlider
    """
    return IntSlider(value=value, min=lo, max=hi, step=step, description=description,
                     continuous_update=False)


def dropdown(options, value, description):
    """A Dropdown; ``options`` as for ipywidgets (values, or (label, value) pairs).

    Parameters
    ----------
    options : sequence
        The choices: values (each shown as its str), or (label, value) pairs.
    value : object
        Initial value, one of the options' values.
    description : str
        Label shown beside the dropdown (and in a widget's snapshot).

    Returns
    -------
    ipywidgets.Dropdown
    """
    return Dropdown(options=options, value=value, description=description)


def profile_widget(sections, section=0, kind="cubic"):
    """A slider for the section and a dropdown for the spline kind (thesis Figs 2, 8–10).

    Parameters
    ----------
    sections : sequence of ProfileSection
        The sections to choose from (:func:`~switchsurf.course.demo.load_sections`).
    section : int
        Initial index into ``sections``; the slider runs over all of them.
    kind : str
        Initial profile spline kind, one of :data:`switchsurf.SPLINE_KINDS`
        (the dropdown offers them all).

    Returns
    -------
    Interactive
        Calls :func:`~switchsurf.course.views.show_profile` (1500 samples);
        ``result`` is its dict.
    """
    from ..splines import SPLINE_KINDS

    return Interactive(
        show_profile,
        sections=fixed(list(sections)),
        section=int_slider(section, 0, len(sections) - 1, "section"),
        kind=dropdown(list(SPLINE_KINDS), kind, "spline"),
        samples=fixed(1500),
    )


def segments_widget(sections, section=4, noise_um=0.0, min_width_mm=1.0, curvature_threshold=0.5,
                    spline="cubic"):
    """Controls for the section, the noise and the suppression thresholds (thesis Fig. 11).

    Parameters
    ----------
    sections : sequence of ProfileSection
        The sections to choose from (:func:`~switchsurf.course.demo.load_sections`).
    section : int
        Initial index into ``sections``.
    noise_um : float
        Initial standard deviation of the noise added to z (µm, 0 … 20).
    min_width_mm : float
        Initial narrowest run of one sign of z'' kept as a segment (mm, 0 … 6).
    curvature_threshold : float
        Initial smallest peak |κ| of a run kept as a segment (1/m, 0 … 10).
    spline : {"cubic", "smoothing"}
        Initial profile spline kind; ``"smoothing"`` with λ = 1e-8 m³.

    Returns
    -------
    Interactive
        Calls :func:`~switchsurf.course.views.show_segments` (noise seed 0);
        ``result`` is its dict. Initial values outside a slider's range are clipped to it.
    """
    return Interactive(
        show_segments,
        sections=fixed(list(sections)),
        section=int_slider(section, 0, len(sections) - 1, "section"),
        noise_um=slider(noise_um, 0.0, 20.0, 0.5, "noise (µm)", ".1f"),
        min_width_mm=slider(min_width_mm, 0.0, 6.0, 0.25, "min width (mm)", ".2f"),
        curvature_threshold=slider(curvature_threshold, 0.0, 10.0, 0.5, "min |κ| (1/m)", ".1f"),
        spline=dropdown(["cubic", "smoothing"], spline, "spline"),
        lam=fixed(1e-8),
        seed=fixed(0),
        samples=fixed(3000),
    )


def segmentation_rules_widget(sections, truth, section=4, noise_um=10.0):
    """Controls for the section and the noise (0–20 µm): the sign rule against the pattern rule.

    Parameters
    ----------
    sections : sequence of ProfileSection
        The noise-free sections to choose from (:func:`~switchsurf.course.demo.load_sections`).
    truth : dict of int -> Breakpoints
        Their true breakpoints by section id
        (:func:`~switchsurf.course.demo.load_true_breakpoints`).
    section : int
        Initial index into ``sections``.
    noise_um : float
        Initial standard deviation of the noise added to z (µm, 0 … 20).

    Returns
    -------
    Interactive
        Calls :func:`~switchsurf.course.views.show_segmentation_rules` (noise
        seed 0); ``result`` is its dict. Initial values outside a slider's range are clipped to it.
    """
    return Interactive(
        show_segmentation_rules,
        sections=fixed(list(sections)),
        truth=fixed(truth),
        section=int_slider(section, 0, len(sections) - 1, "section"),
        noise_um=slider(noise_um, 0.0, 20.0, 0.5, "noise (µm)", ".1f"),
        seed=fixed(0),
    )


def node_interpolation_widget(surface, segment=0, t=0.5, S=12.0):
    """Sliders ``t`` and ``S`` and a segment choice for the node interpolation (thesis Fig. 13).

    Parameters
    ----------
    surface : SwitchSurface
        A thesis-mode surface.
    segment : int
        Initial segment, 0 … ``surface.n_segments`` − 1 (0 is segment I).
    t : float
        Initial segment parameter, in [0, 1] (slider step 0.01).
    S : float
        Initial track position (m); the slider runs from the first to the
        last section in steps of 0.05 m.

    Returns
    -------
    Interactive
        Calls :func:`~switchsurf.course.views.show_node_interpolation` (300
        samples); ``result`` is its dict. Initial values outside a slider's range are clipped to it.
    """
    lo, hi = float(surface.S_sections[0]), float(surface.S_sections[-1])
    return Interactive(
        show_node_interpolation,
        surface=fixed(surface),
        segment=dropdown([(segment_name(j), j) for j in range(surface.n_segments)], segment, "segment"),
        t=slider(t, 0.0, 1.0, 0.01, "t", ".2f"),
        S=slider(S, lo, hi, 0.05, "S", ".2f"),
        samples=fixed(300),
    )


def surface_widget(surface, segment="all", resolution=15, view="oblique"):
    """Controls for the segment, the resolution and the view (thesis Figs 14–17).

    Parameters
    ----------
    surface : SwitchSurface
        The surface drawn.
    segment : int or "all"
        Initial choice: one segment (0 is I) or the complete surface.
    resolution : int
        Initial grid points across each segment (4 … 40); along the track
        eight times as many.
    view : str
        Initial view: a name of :data:`switchsurf.course.plotting.SURFACE_VIEWS`
        or ``"cross-section with normals"``.

    Returns
    -------
    Interactive
        Calls :func:`~switchsurf.course.views.show_surface`; ``result`` is
        its dict. Initial values outside a slider's range are clipped to it.
    """
    from .plotting import SURFACE_VIEWS

    options = [(f"segment {segment_name(j)}", j) for j in range(surface.n_segments)] + [("complete surface", "all")]
    return Interactive(
        show_surface,
        surface=fixed(surface),
        segment=dropdown(options, segment, "show"),
        resolution=int_slider(resolution, 4, 40, "resolution"),
        view=dropdown(list(SURFACE_VIEWS) + ["cross-section with normals"], view, "view"),
    )


def spline_choice_widget(curve, sections, profile="cubic", longitudinal="pchip", parameterisation="y-linear"):
    """Dropdowns for the profile kind, the longitudinal kind and the parameterisation.

    Parameters
    ----------
    curve : TrackCurve
        The rail curve the sections lie on (``track.right`` for the demo).
    sections : sequence of ProfileSection
        The sections (their spline kind is replaced by the profile choice).
    profile, longitudinal : str
        Initial profile and longitudinal spline kinds, names of
        :data:`switchsurf.SPLINE_KINDS` (each dropdown offers them all).
    parameterisation : {"y-linear", "arc-length"}
        Initial placement of t across each segment.

    Returns
    -------
    Interactive
        Calls :func:`~switchsurf.course.views.show_spline_choice`; ``result``
        is its dict (with ``ok`` False and no figure for a choice that
        cannot be built).
    """
    from ..splines import SPLINE_KINDS

    return Interactive(
        show_spline_choice,
        curve=fixed(curve),
        sections=fixed(list(sections)),
        profile=dropdown(list(SPLINE_KINDS), profile, "profile"),
        longitudinal=dropdown(list(SPLINE_KINDS), longitudinal, "longitudinal"),
        parameterisation=dropdown(["y-linear", "arc-length"], parameterisation, "t placed"),
    )


def crossing_widget(surface, S=None, slices=None, step=5e-4):
    """A slider for S moving the cross-section of a parts-mode surface (notebook 08).

    Parameters
    ----------
    surface : PartsSurface
    S : float, optional
        Initial position (m); default half-way between the first and last slice.
    slices : SliceSet, optional
        Raw slices drawn in grey; default ``surface.slices``.
    step : float
        Slider step (m).

    Returns
    -------
    Interactive
        Calls :func:`~switchsurf.course.views.show_crossing_section`. The
        slider runs from the first to the last slice and through the blend
        zones beyond them (as far as ``surface.S_range`` allows).
    """
    S_k = surface.S_sections
    lo = max(float(surface.S_range[0]), float(S_k[0]) - surface.blend_length[0])
    hi = min(float(surface.S_range[1]), float(S_k[-1]) + surface.blend_length[1])
    S = 0.5 * (float(S_k[0]) + float(S_k[-1])) if S is None else float(S)
    return Interactive(
        show_crossing_section,
        surface=fixed(surface),
        S=slider(S, lo, hi, step, "S (m)", ".4f"),
        slices=fixed(slices),
        samples=fixed(80),
    )


def _step(span):
    """A round slider step: a power of ten giving about 500 steps or more over ``span``."""
    return 10.0 ** np.floor(np.log10(span / 500.0))


def _position_sliders(S, y, S_range, y_range, S_step, y_step):
    """The S and y sliders of a wheel or wheelset position, as keyword arguments of :class:`Interactive`.

    S defaults to the middle of ``S_range`` and ``S_step`` to :func:`_step` of
    its span; the S readout shows as many decimals as the step has.
    """
    lo, hi = (float(v) for v in S_range)
    S = 0.5 * (lo + hi) if S is None else float(S)
    S_step = _step(hi - lo) if S_step is None else S_step
    digits = max(int(-np.floor(np.log10(S_step))), 0)
    return {"S": slider(S, lo, hi, S_step, "S (m)", f".{digits}f"),
            "y": slider(y, float(y_range[0]), float(y_range[1]), y_step, "y (m)", ".4f")}


def contact_widget(surface, wheel, S=None, y=0.0, *, S_range=None, y_range=(-0.01, 0.01), S_step=None,
                   y_step=1e-4, near=0.0005):
    """Sliders for the wheel's track position S and lateral shift y over a running surface (notebook 09).

    Parameters
    ----------
    surface : RunningSurface
    wheel : WheelProfile
    S, y : float, optional
        Initial position (m); S defaults to the middle of ``S_range``.
    S_range : (float, float), optional
        Slider range of S (m); default ``surface.S_range``.
    y_range : (float, float)
        Slider range of the lateral shift (m).
    S_step, y_step : float, optional
        Slider steps (m); S_step defaults to a power of ten giving at least 500 steps.
    near : float
        Further gap minima within ``near`` (m) are contacts.

    Returns
    -------
    Interactive
        Calls :func:`~switchsurf.course.views.show_contact`; ``result`` is its dict.
    """
    return Interactive(
        show_contact,
        surface=fixed(surface),
        wheel=fixed(wheel),
        **_position_sliders(S, y, surface.S_range if S_range is None else S_range, y_range, S_step, y_step),
        near=fixed(near),
        ds=fixed(1e-3),
    )


def wheelset_widget(rails, wheelset, S=None, y=0.0, *, S_range=None, y_range=(-0.006, 0.006), S_step=None,
                    y_step=1e-4):
    """Sliders for a wheelset's position S and lateral place y on a pair of rails (notebook 10).

    Parameters
    ----------
    rails : RailPair
        The rails (:func:`switchsurf.demo.rails`).
    wheelset : Wheelset
        The wheels.
    S, y : float, optional
        Initial position (m); S defaults to the middle of ``S_range``.
    S_range : (float, float), optional
        Slider range of S (m); default ``rails.S_range``.
    y_range : (float, float)
        Slider range of the lateral place (m).
    S_step, y_step : float, optional
        Slider steps (m); S_step defaults to a power of ten giving at least 500 steps.

    Returns
    -------
    Interactive
        Calls :func:`~switchsurf.course.views.show_wheelset`; ``result`` is its dict.
    """
    return Interactive(
        show_wheelset,
        rails=fixed(rails),
        wheelset=fixed(wheelset),
        **_position_sliders(S, y, rails.S_range if S_range is None else S_range, y_range, S_step, y_step),
    )


class ProgressBar:
    """A progress callable backed by an ipywidgets ``IntProgress`` with a label beside it.

    ``bar(done, total, message)`` (the :mod:`switchsurf.progress` protocol)
    sets the bar's ``max`` to total and its ``value`` to done, and the label
    to ``message done/total``; the bar turns green when done reaches total.
    Pass it as ``progress=`` to a long function (``ss.contact_scan``).
    Displayed, it offers a static snapshot too (:meth:`snapshot`, an HTML
    ``<progress>``); shown by :func:`progress_bar`, that display is updated
    when the work finishes, so a saved notebook (and the documentation site)
    shows the finished bar.

    Parameters
    ----------
    description : str
        Text shown before the bar (and in its snapshot).

    Attributes
    ----------
    bar : ipywidgets.IntProgress
    label : ipywidgets.Label
    widget : ipywidgets.HBox
        The two together, what is displayed.
    calls : int
        Updates received.
    """

    def __init__(self, description=""):
        self.bar = IntProgress(value=0, min=0, max=1, description=description)
        self.label = Label("")
        self.widget = HBox([self.bar, self.label])
        self.calls = 0
        self._display = None

    def __call__(self, done, total, message=""):
        """Show ``done`` of ``total`` units finished, and ``message``.

        Parameters
        ----------
        done : int
            Units of work finished, 0 … total (more counts as total).
        total : int
            Units of work in all (at least 1 is shown); a new total resets
            the bar's ``max``.
        message : str
            What the work is; the label reads ``message done/total``.
        """
        total = max(int(total), 1)
        if self.bar.max != total:
            if self.bar.value > total:
                self.bar.value = 0
            self.bar.max = total
        self.bar.value = min(int(done), total)
        self.label.value = f"{message} {int(done)}/{total}".strip()
        self.bar.bar_style = "success" if done >= total else ""
        self.calls += 1
        if done >= total and self._display is not None:
            self._display.update(self)      # the saved output holds the finished bar

    def snapshot(self):
        """The bar as it is now, without a front end: ``{"text/html": ..., "text/plain": ...}``.

        An HTML ``<progress>`` element with the description and label beside
        it; the plain text is ``description: label``.

        Returns
        -------
        dict of str -> str
            ``"text/html"`` and ``"text/plain"`` (``done/total`` when there
            is neither description nor label).
        """
        from html import escape

        value, total = int(self.bar.value), int(self.bar.max)
        words = " ".join(w for w in (self.bar.description, self.label.value) if w)
        html = (f'<div class="switchsurf-progress"><progress value="{value}" max="{total}"></progress> '
                f"{escape(words)}</div>")
        text = f"{self.bar.description}: {self.label.value}" if self.bar.description else self.label.value
        return {"text/html": html, "text/plain": text or f"{value}/{total}"}

    def _repr_mimebundle_(self, **kwargs):
        bundle = self.widget._repr_mimebundle_(**kwargs)
        if bundle is None:
            return None
        return {**bundle, **self.snapshot()}


def progress_bar(description="", *, display=True):
    """A :class:`ProgressBar`, shown at once in the notebook (``display=False`` to show it yourself).

    Parameters
    ----------
    description : str
        Text shown before the bar.
    display : bool
        Display the bar now (with a display id, so that the saved output is
        updated to the finished bar when the work ends).

    Returns
    -------
    ProgressBar
        Pass it as ``progress=`` to a long function.

    Examples
    --------
    ``scan = ss.contact_scan(surface, wheel, S, y, progress=widgets.progress_bar("scan"))``
    """
    bar = ProgressBar(description)
    if display:
        from IPython.display import display as show

        bar._display = show(bar, display_id=True)
    return bar
