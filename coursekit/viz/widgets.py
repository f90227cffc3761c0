"""Sliders, toggles and a Play control bound to a model: one update and one render per change.

The pattern in every notebook::

    view = View(bones := Bones.of(skel))
    controls = bind(view, lambda theta1, theta2: bones.update(forward_kinematics(skel, pose(theta1, theta2))),
                    theta1=angle_slider("θ1"), theta2=angle_slider("θ2", -90, 90))
    controls          # the view with its sliders beside it

``update_fn(**values)`` receives every control's current value, converted for the model: an
:func:`angle_slider` shows degrees and hands over **radians** (conventions: radians in the math, degrees only at
the widgets), a :func:`time_slider` shows a frame number and hands over the time. After ``update_fn`` each bound
view renders exactly once. A change on the main thread (nbval, nbconvert, a test assigning ``slider.value``) is
applied at once, so the new frame is there right after the assignment; a change on a JupyterLab subshell thread
is handed to the main thread, and several such changes before it gets there are applied once.

:class:`PlotView` is the 2D counterpart: a matplotlib figure drawn to an image widget that updates in place
(no flicker, no ``Output`` widget, the same main-thread rule).
"""

from __future__ import annotations

import base64
import collections
import contextlib
import inspect
import io
import itertools
import math
import sys
import threading
import time
import traceback
import weakref
from typing import Any, Callable, Sequence

import ipywidgets as widgets
import numpy as np
import traitlets

from ._mainthread import Renderable

__all__ = [
    "AngleSlider",
    "angle_slider",
    "TimeSlider",
    "time_slider",
    "play_widget",
    "bind",
    "Controls",
    "side_by_side",
    "PlotView",
    "all_controls",
]

# Every Controls made in this kernel, so a test can sweep every slider of a notebook (weak: closing frees them).
_ALL_CONTROLS: "weakref.WeakSet[Controls]" = weakref.WeakSet()


_SERIAL = itertools.count()
# A value the page drew from a table of frames ahead (bind(precompute=True)) reaches the kernel through
# ipywidgets while the drag goes on; the kernel applies the last of them once they rest this long, and sends that
# one frame, instead of a frame per value the page has drawn already (each costs the server and the page).
DEFER_S = 0.2


def all_controls() -> list["Controls"]:
    """Every live :class:`Controls` in this kernel, oldest first (the sweep test sets each slider to min/mid/max)."""
    return sorted(_ALL_CONTROLS, key=lambda c: c._serial)


class AngleSlider(widgets.FloatSlider):
    """A slider in **degrees** whose value reaches the model in **radians** (``to_model``)."""

    def to_model(self, value: float) -> float:
        return math.radians(value)

    @property
    def radians(self) -> float:
        return math.radians(self.value)


def _check_range(lo: float, hi: float, value: float, what: str) -> None:
    for name, v in (("min", lo), ("max", hi), ("value", value)):
        if not isinstance(v, (int, float, np.integer, np.floating)) or not math.isfinite(v):
            raise ValueError(f"{what} {name} must be a finite number, got {v!r}")
    if not lo < hi:
        raise ValueError(f"{what} min must be < max, got min={lo!r}, max={hi!r}")
    if not lo <= value <= hi:
        raise ValueError(f"{what} value must lie in [min, max] = [{lo}, {hi}], got {value!r}")


def angle_slider(
    description: str = "θ",
    min: float = -180.0,
    max: float = 180.0,
    value: float = 0.0,
    step: float = 1.0,
    **kwargs: Any,
) -> AngleSlider:
    """A degree slider for an angle; ``bind`` passes its value to the model in radians.

    ``min``, ``max``, ``value`` and ``step`` are in degrees (what the student sees).
    """
    _check_range(min, max, value, "angle_slider")
    kwargs.setdefault("readout_format", ".0f" if float(step).is_integer() else ".1f")
    kwargs.setdefault("continuous_update", True)
    kwargs.setdefault("tooltip", "degrees")
    return AngleSlider(description=description, min=min, max=max, value=value, step=step, **kwargs)


class TimeSlider(widgets.IntSlider):
    """A frame-number slider whose value reaches the model as a time ``t0 + (t1 − t0) · k / (frames − 1)``.

    An integer slider so that an ``ipywidgets.Play`` can drive it in the browser (``jslink``): the animation
    then runs without a kernel round trip per tick for the Play itself. ``.play`` holds that Play widget.
    """

    t0: float = 0.0
    t1: float = 1.0
    play: widgets.Play | None = None

    def to_model(self, value: int) -> float:
        n = self.max - self.min
        return self.t0 + (self.t1 - self.t0) * ((value - self.min) / n if n else 0.0)

    @property
    def time(self) -> float:
        return self.to_model(self.value)


def time_slider(
    description: str = "frame",
    t0: float = 0.0,
    t1: float = 1.0,
    frames: int = 60,
    value: int = 0,
    *,
    play: bool = True,
    interval: int = 50,
    **kwargs: Any,
) -> TimeSlider:
    """A :class:`TimeSlider` over ``frames`` frames spanning ``[t0, t1]``, with a Play button if ``play``.

    ``interval``: milliseconds between Play ticks. ``bind`` hands the model the time (a float), not the frame.
    """
    if not (isinstance(frames, (int, np.integer)) and frames >= 2):
        raise ValueError(f"frames must be an integer >= 2, got {frames!r}")
    _check_range(0, frames - 1, value, "time_slider")
    for name, v in (("t0", t0), ("t1", t1)):
        if not isinstance(v, (int, float, np.integer, np.floating)) or not math.isfinite(v):
            raise ValueError(f"time_slider {name} must be a finite number, got {v!r}")
    if not t1 > t0:
        raise ValueError(f"time_slider t1 must be > t0, got t0={t0!r}, t1={t1!r}")
    kwargs.setdefault("continuous_update", True)
    s = TimeSlider(description=description, min=0, max=int(frames) - 1, value=int(value), step=1, **kwargs)
    s.t0, s.t1 = float(t0), float(t1)
    if play:
        s.play = play_widget(s, interval=interval)
    return s


def play_widget(slider: widgets.IntSlider, *, interval: int = 50) -> widgets.Play:
    """An ``ipywidgets.Play`` that drives an integer ``slider`` in the browser (``jslink`` of the values)."""
    if not isinstance(slider, widgets.IntSlider):
        raise TypeError(
            f"slider must be an ipywidgets.IntSlider (a Play counts in integers), got {type(slider).__name__}"
        )
    if not (isinstance(interval, (int, np.integer)) and interval >= 1):
        raise ValueError(f"interval must be a positive integer of milliseconds, got {interval!r}")
    play = widgets.Play(
        min=slider.min, max=slider.max, step=slider.step, value=slider.value, interval=int(interval), description="play"
    )
    widgets.jslink((play, "value"), (slider, "value"))
    return play


def figure_alt_text(figure: Any) -> str:
    """A matplotlib figure in words: the figure's title and each axes' title and axis labels."""
    parts = []
    suptitle = getattr(figure, "_suptitle", None)
    if suptitle is not None and suptitle.get_text():
        parts.append(suptitle.get_text())
    for ax in figure.axes:
        words = [
            w
            for w in (
                ax.get_title(),
                ax.get_xlabel() and f"x: {ax.get_xlabel()}",
                ax.get_ylabel() and f"y: {ax.get_ylabel()}",
            )
            if w
        ]
        if words:
            parts.append(", ".join(words))
    return "Plot" + (" of " + "; ".join(parts) if parts else "") + "."


def _figure_html(figure: Any) -> str:
    """An inline figure as HTML: the PNG with its text alternative (JupyterLab shows a plain image output as an
    <img> without one, and prefers this HTML when a figure has it)."""
    import html
    from io import BytesIO

    buf = BytesIO()
    figure.canvas.print_figure(buf, format="png", bbox_inches="tight")
    data = base64.b64encode(buf.getvalue()).decode("ascii")
    return f'<img src="data:image/png;base64,{data}" alt="{html.escape(figure_alt_text(figure), quote=True)}"/>'


def install_figure_alt_text() -> bool:
    """In IPython, give every matplotlib figure a notebook shows (``plt.show()`` inline) a text alternative: an
    HTML form of it beside the PNG. Idempotent; False outside IPython."""
    try:
        from IPython import get_ipython
        from matplotlib.figure import FigureBase
    except ImportError:  # pragma: no cover - IPython comes with Jupyter
        return False
    ip = get_ipython()
    if ip is None:
        return False
    # registered for FigureBase, not Figure: `%matplotlib inline` removes every formatter registered for Figure
    ip.display_formatter.formatters["text/html"].for_type(FigureBase, _figure_html)
    return True


class AltImage(widgets.Image):
    """An ``ipywidgets.Image`` whose ``tooltip`` is its text alternative (the <img>'s title, which screen readers
    and axe accept as its name).

    ipywidgets 8's page code sets the title only for a widget whose ``description`` is empty and fails to draw one
    that has none at all (Image has none): this adds an empty ``description`` so that ``tooltip`` works.
    """

    description = traitlets.Unicode("").tag(sync=True)


def _plain(value: Any) -> Any:
    """A widget value as JSON can carry it (numbers, strings, booleans; anything else as its str)."""
    if isinstance(value, (bool, int, float, str)) or value is None:
        return value
    if isinstance(value, (np.integer, np.floating)):
        return value.item()
    return str(value)


def _to_model(widget: widgets.Widget, value: Any) -> Any:
    conv = getattr(widget, "to_model", None)
    return conv(value) if callable(conv) else value


class Controls:
    """Widgets bound to an update function and one or more views (made by :func:`bind`).

    ``sliders``: name → widget (every bound control, for a sweep test: set each to min/mid/max and check the
    frame). ``values()``: the converted values ``update_fn`` gets. ``set(**widget_values)``: assign widget values
    (in widget units, e.g. degrees). ``widget``: the controls as a VBox; ``box``: views and controls together,
    which is what displaying ``controls`` shows. ``apply_count``: how many times ``update_fn`` ran.
    """

    def __init__(
        self,
        views: Sequence[Renderable],
        update_fn: Callable[..., Any],
        controls: dict[str, Any],
        *,
        layout: str = "right",
        call_now: bool = True,
        precompute: bool = False,
    ) -> None:
        self.views = tuple(views)
        self.update_fn = update_fn
        self.sliders: dict[str, widgets.ValueWidget] = dict(controls)
        self.apply_count = 0
        # (time.monotonic(), thread) of the last changes the widgets reported: for benchmarks
        self.arrivals: collections.deque = collections.deque(maxlen=4096)
        self.error = widgets.HTML(value="", layout=widgets.Layout(display="none"))
        self._main = self.views[0]._main
        self._lock = threading.Lock()
        self._pending = False
        self._override: dict[str, Any] | None = None  # widget values a preview draws (see preview)
        self._applied: dict[str, Any] | None = None  # the widget values the views last showed
        rows = []
        for w in self.sliders.values():
            play = getattr(w, "play", None)
            # wrap: in a narrow column (controls beside a view) the slider goes under its Play buttons instead
            # of being squeezed to a track of zero width
            rows.append(
                widgets.HBox([play, w], layout=widgets.Layout(flex_flow="row wrap"))
                if isinstance(play, widgets.Play)
                else w
            )
        extra = []
        if not any(getattr(v, "renderer", None) == "webgl" for v in self.views):
            from .webview import ControlNames  # no 3D view's script in the page to name the controls: bring it

            extra.append(ControlNames(layout=widgets.Layout(width="0px", height="0px")))
        self.widget = widgets.VBox(rows + [self.error] + extra)
        self.widget.add_class("coursekit-controls")
        view_widgets = [v.widget for v in self.views]
        if layout == "right":
            self.box = widgets.HBox(view_widgets + [self.widget])
        elif layout == "below":
            self.box = widgets.VBox(view_widgets + [self.widget])
        else:
            raise ValueError(f"layout must be 'right' or 'below', got {layout!r}")
        for w in self.sliders.values():
            w.observe(self._on_change, names="value")
        first = True
        for v in self.views:
            if getattr(v, "renderer", None) == "webgl":
                v.watch_inputs(self, send=first)  # one view's page is enough to send the values
                first = False
        self._precompute = None
        self._deferred: Any = None  # the apply of slider values a page drew ahead (see _on_change)
        if precompute and all(getattr(v, "renderer", None) == "webgl" for v in self.views):
            from .ahead import Precompute

            self._precompute = Precompute(self)
        self._serial = next(_SERIAL)
        _ALL_CONTROLS.add(self)
        if call_now:
            self.apply()

    @property
    def view(self) -> Renderable:
        """The first bound view."""
        return self.views[0]

    def _value(self, name: str) -> Any:
        if self._override is not None:
            return self._override[name]
        return self.sliders[name].value

    def previewable(self, name: str) -> bool:
        """Can the page send this control's values as it moves? Numeric sliders (what a student drags)."""
        return isinstance(self.sliders[name], (widgets.FloatSlider, widgets.IntSlider))

    def preview(self, **widget_values: Any) -> None:
        """Draw the views for these widget values (widget units) as the page shows them during a drag, without
        setting the widgets (main thread). Values that are not numbers are ignored, others clamped to the
        slider's range as the slider itself would; nothing is drawn if the views show these values already."""
        values, given = {name: self._value(name) for name in self.sliders}, False
        for name, value in widget_values.items():
            w = self.sliders.get(name)
            if w is None or not self.previewable(name) or isinstance(value, bool):
                continue
            if not isinstance(value, (int, float)) or not math.isfinite(value):
                continue
            value = min(max(value, w.min), w.max)
            values[name] = int(round(value)) if isinstance(w, widgets.IntSlider) else float(value)
            given = True
        if not given or values == self._applied:
            return
        self._override = values
        try:
            self.apply()
        except Exception:  # shown in the error widget; a page message has nobody to raise to
            traceback.print_exc(file=sys.stderr)
        finally:
            self._override = None

    def values(self) -> dict[str, Any]:
        """Current values as ``update_fn`` receives them (radians for angle sliders, time for time sliders)."""
        return {name: _to_model(w, self._value(name)) for name, w in self.sliders.items()}

    def widget_values(self) -> dict[str, Any]:
        """Current values in widget units (degrees, frame numbers), as the page's controls show them."""
        return {name: self._value(name) for name in self.sliders}

    def state_text(self) -> str:
        """The controls' values in words, e.g. ``"θ1 twist 30°, L 1.5, skin on"`` (part of a view's text
        alternative)."""
        parts = []
        for name, w in self.sliders.items():
            label = (getattr(w, "description", "") or name).strip()
            v = self._value(name)
            if isinstance(w, AngleSlider):
                shown = f"{v:g}°"
            elif isinstance(w, TimeSlider):
                shown = f"{v} (t = {w.to_model(v):.3g})"
            elif isinstance(v, bool):
                shown = "on" if v else "off"
            elif isinstance(v, float):
                shown = f"{v:.4g}"
            else:
                shown = str(v)
            parts.append(f"{label} {shown}")
        return ", ".join(parts)

    def set(self, **widget_values: Any) -> None:
        """Assign widget values (widget units). Each assignment is one change, as if a student moved it."""
        for name, value in widget_values.items():
            if name not in self.sliders:
                raise ValueError(f"{name!r} is not one of the controls ({', '.join(self.sliders)})")
            self.sliders[name].value = value

    def _on_change(self, change: dict) -> None:
        self.arrivals.append((time.monotonic(), threading.current_thread().name))
        pc = self._precompute
        if pc is not None and "value" in (getattr(change["owner"], "_property_lock", None) or {}):
            name = next((n for n, w in self.sliders.items() if w is change["owner"]), None)
            if name is not None and pc.covers(name, change["new"]):
                # from the page, which drew this value from its table already: draw when the drag rests
                self._main.call(self._defer_apply)
                return
        if self._main.is_current():
            self.apply()
            return
        with self._lock:  # from a subshell thread: one apply on the main thread for a burst of changes
            if self._pending:
                return
            self._pending = True
        if not self._main.call_later_on_main(self._apply_pending):
            with self._lock:
                self._pending = False

    def _defer_apply(self) -> None:
        if self._deferred is not None:
            self._deferred.cancel()
        self._deferred = self._main.loop.call_later(DEFER_S, self._apply_deferred)

    def _apply_deferred(self) -> None:
        self._deferred = None
        self._apply_pending()

    def _apply_pending(self) -> None:
        with self._lock:
            self._pending = False
        try:
            self.apply()
        except Exception:  # already shown in the error widget; a loop callback has nobody to raise to
            traceback.print_exc(file=sys.stderr)

    def apply(self) -> None:
        """Call ``update_fn(**values())`` and render every bound view once (on the main thread)."""
        if not self._main.is_current():
            self._main.call_later_on_main(self._apply_pending)
            return
        with contextlib.ExitStack() as stack:
            for v in self.views:
                stack.enter_context(v.hold())
            try:
                self.update_fn(**self.values())
            except Exception as exc:
                self._show_error(exc)
                raise
            self._show_error(None)
            self.apply_count += 1
            self._applied = {name: self._value(name) for name in self.sliders}
            self.tell_views(self._frame_source() if self._precompute is not None else None)
            for v in self.views:
                v.request_render()  # inside hold(): marks dirty; leaving hold() renders once
        if self._precompute is not None:
            self._precompute.schedule()

    def tell_views(self, source: tuple | None = None) -> None:
        """Give every view the controls' values as they are now: in words (its text alternative names them) and
        as the tag its next frame carries, with what that frame is a function of (``source``, for frames ahead)."""
        text, tag = self.state_text(), self.frame_tag()
        for v in self.views:
            setter = getattr(v, "set_controls_state", None)
            if setter is not None:
                setter(text, tag, source)

    def frame_tag(self) -> dict:
        """What a frame of these controls carries to the page: the values it shows, by label, and which apply."""
        return {
            "values": {
                (getattr(w, "description", "") or name).strip(): _plain(self._value(name))
                for name, w in self.sliders.items()
            },
            "apply": self.apply_count,
        }

    def _frame_source(self) -> tuple[dict, tuple]:
        """What the scene is now a function of, for frames ahead: the numeric sliders' values by model id, and the
        other controls' values."""
        values = {w.model_id: self._value(n) for n, w in self.sliders.items() if self.previewable(n)}
        fixed = tuple((n, repr(self._value(n))) for n in self.sliders if not self.previewable(n))
        return values, fixed

    def _show_error(self, exc: BaseException | None) -> None:
        if exc is None:
            if self.error.value:
                self.error.value = ""
                self.error.layout.display = "none"
            return
        import html

        self.error.value = (
            f"<pre style='color:#b00020;white-space:pre-wrap'>{html.escape(type(exc).__name__)}: "
            f"{html.escape(str(exc))}</pre>"
        )
        self.error.layout.display = None

    def close(self) -> None:
        """Stop listening to the widgets (the views stay open)."""
        for w in self.sliders.values():
            w.unobserve(self._on_change, names="value")

    def _repr_mimebundle_(self, include: Any = None, exclude: Any = None) -> dict:
        for v in self.views:
            if v.on_main_thread and v._dirty and not v._closed:
                v.request_render()
        data = dict(self.box._repr_mimebundle_(include=include, exclude=exclude) or {})
        data["text/plain"] = repr(self)
        first = self.views[0]
        if getattr(first, "static_fallback", False) and getattr(first, "jpeg", b""):
            data["image/jpeg"] = base64.b64encode(first.jpeg).decode("ascii")  # for renderers without widgets
        return data

    def __repr__(self) -> str:
        return f"Controls({', '.join(self.sliders)})"


def bind(
    view: Renderable | Sequence[Renderable],
    update_fn: Callable[..., Any],
    *,
    layout: str = "right",
    call_now: bool = True,
    precompute: bool = False,
    **controls: widgets.ValueWidget,
) -> Controls:
    """Bind widgets to ``update_fn`` and view(s): each change calls ``update_fn(**values)``, then renders once.

    ``view``: a :class:`View` or :class:`PlotView`, or a list of them (all re-rendered after each update).
    ``controls``: keyword = widget with a ``value`` (sliders, checkboxes, dropdowns, ...); the keyword is the
    argument name ``update_fn`` receives. ``call_now``: apply once immediately so the view matches the widgets.
    ``layout``: ``"right"`` (controls beside the views) or ``"below"``.
    ``precompute``: ``update_fn`` is a function of the controls alone (the same values give the same scene), so
    once the controls rest the kernel computes every value of each numeric slider ahead and the page draws a drag
    by itself (:mod:`coursekit.viz.ahead`); only for 3D views drawn by the page (with the image renderer it does
    nothing). An ``update_fn`` found to give different scenes for the same values turns it off, with a warning.
    """
    views = [view] if isinstance(view, Renderable) else list(view) if isinstance(view, (list, tuple)) else None
    if not views or not all(isinstance(v, Renderable) for v in views):
        raise TypeError(f"view must be a View or PlotView (or a list of them), got {type(view).__name__}")
    if not callable(update_fn):
        raise TypeError(f"update_fn must be callable, got {type(update_fn).__name__}")
    if not controls:
        raise ValueError("bind needs at least one control, e.g. theta=angle_slider('θ')")
    for name, w in controls.items():
        if not (isinstance(w, widgets.Widget) and hasattr(w, "value")):
            raise TypeError(f"control {name!r} must be an ipywidgets widget with a value, got {type(w).__name__}")
    try:
        inspect.signature(update_fn).bind(**{name: None for name in controls})
    except TypeError as exc:
        raise TypeError(f"update_fn cannot take the controls {', '.join(controls)} as keywords: {exc}") from None
    except ValueError:  # no signature (a builtin): find out when it is called
        pass
    if not isinstance(precompute, bool):
        raise TypeError(f"precompute must be True or False, got {precompute!r}")
    if precompute:
        plots = [type(v).__name__ for v in views if isinstance(v, PlotView)]
        if plots:
            raise ValueError(
                "precompute=True computes frames of 3D views ahead, and the page draws them without the kernel: "
                f"a {plots[0]} bound beside them would lag behind; bind it separately or without precompute"
            )
    return Controls(views, update_fn, controls, layout=layout, call_now=call_now, precompute=precompute)


def side_by_side(*items: Any) -> widgets.HBox:
    """An HBox of views, plot views, controls or plain widgets."""
    children = []
    for item in items:
        w = getattr(item, "box", None) or getattr(item, "widget", None) or item
        if not isinstance(w, widgets.Widget):
            raise TypeError(f"side_by_side takes views, controls or widgets, got {type(item).__name__}")
        children.append(w)
    return widgets.HBox(children)


class PlotView(Renderable):
    """A matplotlib figure shown as an image widget that is redrawn in place (energy plots, spline plots).

    ``PlotView()`` makes a figure with one axes (``plot.ax``); or pass ``figure=`` (a pyplot figure is
    detached from pyplot so the inline backend does not show it a second time). Change artists (``set_data``,
    ``ax.set_xlim``...) then ``plot.update()``, or bind it with the 3D view: ``bind([view, plot], fn, ...)``.
    Drawing happens on the main thread only, like the 3D view.
    """

    def __init__(
        self, figure: Any = None, *, size: Sequence[int] = (480, 320), dpi: int = 100, loop: Any = None
    ) -> None:
        super().__init__(loop)
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        try:
            w, h = (int(s) for s in size)
        except (TypeError, ValueError):
            raise ValueError(f"size must be (width, height) in pixels, got {size!r}") from None
        if not (16 <= w <= 4096 and 16 <= h <= 4096):
            raise ValueError(f"size must be between 16 and 4096 pixels per side, got {size!r}")
        if figure is None:
            figure = Figure(figsize=(w / dpi, h / dpi), dpi=dpi, layout="constrained")
        elif not isinstance(figure, Figure):
            raise TypeError(f"figure must be a matplotlib Figure, got {type(figure).__name__}")
        else:
            import matplotlib.pyplot as plt

            if plt.fignum_exists(getattr(figure, "number", -1)):
                plt.close(figure)
        FigureCanvasAgg(figure)  # its own Agg canvas: draws without a GUI or the inline backend
        self.figure = figure
        self.ax = figure.axes[0] if figure.axes else figure.add_subplot()
        self._frame: np.ndarray | None = None
        self._png = b""
        self._controls_text = ""
        self.image = AltImage(format="png")
        self.image.add_class("coursekit-plot")

    @property
    def widget(self) -> widgets.Image:
        return self.image

    def _render_now(self) -> None:
        if not self._main.is_current():
            self.invalidate()
            return
        if self._closed:
            return
        self._dirty = False
        canvas = self.figure.canvas
        canvas.draw()
        rgb = np.asarray(canvas.buffer_rgba())[..., :3].copy()
        from PIL import Image as _PILImage

        buf = io.BytesIO()
        _PILImage.fromarray(rgb).save(buf, format="PNG", compress_level=1)
        self._frame = rgb
        self._png = buf.getvalue()
        self.render_count += 1
        with self.image.hold_sync():  # one message: the picture and its words
            self.image.tooltip = self.alt_text()  # the <img>'s title: its text alternative
            self.image.value = self._png

    def alt_text(self) -> str:
        """The plot in words: each axes' title and axis labels, and what the bound controls say now."""
        text = figure_alt_text(self.figure)
        if self._controls_text:
            text = text.rstrip(".") + ". " + self._controls_text + "."
        return text

    def set_controls_state(self, text: str, tag: Any = None, source: tuple | None = None) -> None:
        self._controls_text = str(text)

    def frame(self) -> np.ndarray:
        """The current picture, ``(h, w, 3)`` uint8 (drawn first if anything changed)."""
        if self._main.is_current() and (self._dirty or self._frame is None) and not self._hold_depth:
            self._render_now()
        if self._frame is None:
            raise RuntimeError("no frame yet: the plot has not been drawn (call plot.frame() on the main thread)")
        return self._frame.copy()

    def _repr_mimebundle_(self, include: Any = None, exclude: Any = None) -> dict:
        if not self._closed and self._main.is_current() and (self._dirty or self._frame is None):
            self._render_now()
        data = dict(self.image._repr_mimebundle_(include=include, exclude=exclude) or {})
        data["text/plain"] = repr(self)
        return data

    def __repr__(self) -> str:
        return f"PlotView({len(self.figure.axes)} axes)"

    def close(self) -> None:
        if not self._closed:
            self._closed = True
            self.image.close()
