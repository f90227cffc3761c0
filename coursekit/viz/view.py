"""The interactive 3D view: a scene of pieces, drawn in the browser with WebGL, or by pyvista in the kernel.

Two renderers for one scene (``View(renderer=...)``, default ``"webgl"``, or the environment variable
``COURSEKIT_VIEW_RENDERER``):

``"webgl"``  the page draws the scene itself (three.js in :class:`~coursekit.viz.webview.SceneWidget`, every
             script inside the package: no CDN, no server of its own, works behind a JupyterHub prefix). A slider
             change sends only what changed (vertex arrays, matrices) over the widget channel; the camera turns in
             the page without a round trip. Measured in a real Lab with Chromium (``make benchmark``), this is
             what keeps a drag at the display's rate and costs the kernel no rendering.
``"image"``  the earlier design: an off-screen pyvista plotter whose frames go, as JPEG, into an
             ``ipywidgets.Image`` (kept for comparison in the benchmark and for pages without WebGL).

In both, the pyvista plotter holds the scene and renders it on demand for :meth:`View.frame` (tests, sweeps),
:attr:`View.jpeg` and the static picture in the output (nbconvert, GitHub). All VTK work happens on the thread
that built the view (the kernel's main thread), see ``_mainthread``.

Mouse: drag = arcball orbit of the camera about its focal point (:mod:`coursekit.arcball`), wheel = zoom, and,
with the view focused, arrow keys turn it and +/- zoom (webgl); :meth:`View.on_drag` routes drags to a notebook's
own handler instead (e.g. to rotate an object with the arcball), shift-drag still orbits. The camera's geometry
(``gluLookAt``, framing the scene, the arcball's orbit) is :mod:`~coursekit.viz.camera`'s.

Every view carries a text alternative (:meth:`View.alt_text`: what it shows, its overlay texts and its controls'
values, kept current), announced by screen readers as the view's name.
"""

from __future__ import annotations

import asyncio
import base64
import io
import os
from typing import Any, Callable, Sequence

import ipywidgets as widgets
import numpy as np
import pyvista as pv
from PIL import Image as _PILImage
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray

from .. import arcball as _arcball
from .. import quaternions as _quaternions
from .._checks import as_float_array, shape_str
from . import camera as _camera
from ._mainthread import Renderable
from ._offscreen import prepare_offscreen
from .camera import DEFAULT_DIRECTION, DEFAULT_UP, _camera_triple
from .scene import Piece
from .scene._colors import _rgb

RENDERERS = ("webgl", "image")
RENDERER_ENV = "COURSEKIT_VIEW_RENDERER"

__all__ = ["View", "pixels_to_normalized", "make_theme", "DEFAULT_DIRECTION", "DEFAULT_UP"]

VIEW_CSS_CLASS = "coursekit-view"  # the browser tests find the view as .coursekit-view (a div, or an img)


def make_theme(background: Any = "white", anti_aliasing: bool | str = False) -> pv.themes.Theme:
    """The plotter theme of a :class:`View`: pyvista's document theme, anti-aliasing off unless asked.

    A fresh theme (not the global one), so a user's ``pv.global_theme`` settings neither leak into the course
    views nor get changed by them. ``anti_aliasing``: False (fast, the default), True/``"msaa"`` (4 samples),
    ``"fxaa"`` or ``"ssaa"``. MSAA triples the cost of a frame with Mesa's software renderer.
    """
    theme = pv.themes.DocumentTheme()
    theme.background = background
    theme.multi_samples = 0
    theme.anti_aliasing = None
    theme.allow_empty_mesh = True  # an empty trajectory is a normal start
    if anti_aliasing is True or anti_aliasing == "msaa":
        theme.multi_samples = 4
        theme.anti_aliasing = "msaa"
    elif anti_aliasing in ("fxaa", "ssaa"):
        theme.anti_aliasing = anti_aliasing
    elif anti_aliasing not in (False, None):
        raise ValueError(f"anti_aliasing must be False, True, 'msaa', 'fxaa' or 'ssaa', got {anti_aliasing!r}")
    return theme


def pixels_to_normalized(px: float, py: float, width: int, height: int) -> tuple[float, float]:
    """Pixel coordinates (origin top left, y down) → the arcball's normalized coordinates (y up).

    :func:`coursekit.arcball.pixels_to_normalized` for one point: the unit circle is inscribed in the view's
    shorter side, centred on the view, so the ball stays round in a wide view. A square view maps to ``[−1, 1]²``.
    """
    x, y = _arcball.pixels_to_normalized(px, py, width, height)
    return float(x), float(y)


def _size(size: Any) -> tuple[int, int]:
    try:
        w, h = size
        w_i, h_i = int(w), int(h)
    except (TypeError, ValueError):
        raise ValueError(f"size must be (width, height) in pixels, got {size!r}") from None
    if w_i != w or h_i != h or not (16 <= w_i <= 4096 and 16 <= h_i <= 4096):
        raise ValueError(f"size must be two integers between 16 and 4096 (width, height), got {size!r}")
    return w_i, h_i


class View(Renderable):
    """A 3D view for a notebook: pieces, a camera, an image widget, mouse orbit and zoom.

    ``View(*pieces, size=(600, 400))``; show it by ending a cell with ``view`` (or ``display(view.widget)``).
    Change pieces with their ``update(...)`` methods; the view renders once per change on the kernel's main
    thread and sends the frame to the page. :meth:`frame` returns the last frame as an ``(h, w, 3)`` uint8 array
    for assertions.

    Parameters: ``size`` (width, height) in pixels; ``background``; ``quality`` JPEG quality; ``anti_aliasing``
    (see :func:`make_theme`); ``camera`` an initial ``(position, focal_point, up)``, default: frame the scene
    from the lecture's ``gluLookAt(3, 4, 6, …)`` direction on the first render; ``interactive`` mouse orbit/zoom;
    ``loop`` the asyncio loop of the main thread (default: the one running, as in a kernel cell);
    ``renderer`` ``"webgl"`` (the page draws) or ``"image"`` (JPEG frames from the kernel), default from
    ``$COURSEKIT_VIEW_RENDERER`` else ``"webgl"``; ``description`` what the view shows, in words (the start of its
    text alternative; default: a list of its pieces).
    """

    def __init__(
        self,
        *pieces: Piece,
        size: Sequence[int] = (600, 400),
        background: Any = "white",
        quality: int = 85,
        anti_aliasing: bool | str = False,
        camera: Any = None,
        interactive: bool = True,
        loop: asyncio.AbstractEventLoop | None = None,
        static_fallback: bool = True,
        renderer: str | None = None,
        description: str | None = None,
    ) -> None:
        super().__init__(loop)
        self.plotter = None
        self._pieces: list[Piece] = []
        self._dom_events: list = []
        self._closed = True  # until the plotter exists (so a failed __init__ leaves nothing to close)
        # every argument is checked before a GL context is made
        self.size = _size(size)
        if not (isinstance(quality, (int, np.integer)) and 1 <= quality <= 100):
            raise ValueError(f"quality must be an integer JPEG quality between 1 and 100, got {quality!r}")
        _rgb(background, "background")
        start_camera = None if camera is None else _camera_triple(camera)
        mode = os.environ.get(RENDERER_ENV) or "webgl" if renderer is None else renderer
        if mode not in RENDERERS:
            raise ValueError(
                f"renderer must be one of {', '.join(map(repr, RENDERERS))}, got {mode!r}"
                + (f" (from ${RENDERER_ENV})" if renderer is None else "")
            )
        if description is not None and not isinstance(description, str):
            raise TypeError(
                f"description must be a str (what the view shows, in words), got {type(description).__name__}"
            )
        if mode == "webgl" and not _webgl_available():
            import warnings

            warnings.warn(
                "coursekit.viz: anywidget is not installed, so the 3D views are drawn in the kernel "
                "(renderer='image'); `pip install anywidget` lets the page draw them",
                RuntimeWarning,
                stacklevel=2,
            )
            mode = "image"
        self.renderer = mode
        self.description = description
        self._controls_text = ""
        self._tag: Any = None
        theme = make_theme(background, anti_aliasing)
        self.quality = int(quality)
        self.static_fallback = bool(static_fallback)
        self._closed = False
        prepare_offscreen()
        self.plotter = pv.Plotter(off_screen=True, window_size=list(self.size), theme=theme)
        self._render_window = self.plotter.render_window
        self._renderer = self.plotter.renderer
        self._pixels = vtkUnsignedCharArray()
        self._frame: np.ndarray | None = None
        self._jpeg: bytes = b""
        self._pixels_stale = True  # the pyvista frame lags the scene (webgl: rendered only when asked for)
        self._camera_set = False
        self._drag_handler: Callable[[str, float, float], Any] | None = None
        self._orbit_with_shift = True
        self._drag: dict | None = None
        self._events: list[dict] = []
        self._events_scheduled = False
        self._inputs: dict[str, tuple[Any, str]] = {}  # slider model id -> (its Controls, its name): see watch_inputs
        w, h = self.size
        self._sync = None
        self._frame_source: tuple | None = None  # what bound controls say the next frame is a function of
        self._precompute: list = []  # the coursekit.viz.ahead.Precompute of controls bound to this view
        if mode == "webgl":
            from .webview import SceneSync, SceneWidget, corner_texts, scalar_bars

            self._corner_texts, self._scalar_bars = corner_texts, scalar_bars
            self.image = SceneWidget(size=[w, h], layout=widgets.Layout(width=f"{w}px", height=f"{h}px"))
            self._sync = SceneSync(self.image, self._renderer, self._camera_dict, self._overlays, self._main.call)
            self._sync.on_page_message = self._on_page_message
            self._sync.on_hello = self._page_said_hello
        else:
            from .widgets import AltImage

            self.image = AltImage(
                format="jpeg", width=w, height=h, layout=widgets.Layout(width=f"{w}px", height=f"{h}px")
            )
            self.image.add_class(VIEW_CSS_CLASS)
            if interactive:
                self._attach_mouse()
        if start_camera is not None:
            self.camera_position = start_camera
        for piece in pieces:
            self.add(piece)

    # -- pieces -------------------------------------------------------------------------------------------
    def add(self, piece: Piece) -> Piece:
        """Add a piece (returns it, so ``bone = view.add(Bones(...))`` reads well)."""
        if not isinstance(piece, Piece):
            raise TypeError(
                f"piece must be a coursekit.viz piece (Bones, Frames, Mesh, ...), got {type(piece).__name__}"
            )
        self._require_open()
        piece._attach(self)
        self._pieces.append(piece)
        self.invalidate()
        return piece

    def remove(self, piece: Piece) -> None:
        if piece not in self._pieces:
            raise ValueError("piece is not in this view")
        piece._detach()
        self._pieces.remove(piece)
        self.invalidate()

    @property
    def pieces(self) -> tuple[Piece, ...]:
        return tuple(self._pieces)

    # -- camera -------------------------------------------------------------------------------------------
    @property
    def camera_position(self) -> tuple[tuple[float, float, float], ...]:
        """``(position, focal_point, up)`` of the camera; set it to place the camera (no automatic framing then)."""
        cam = self._renderer.GetActiveCamera()
        return tuple(tuple(float(c) for c in v) for v in (cam.GetPosition(), cam.GetFocalPoint(), cam.GetViewUp()))

    @camera_position.setter
    def camera_position(self, value: Any) -> None:
        cam = self._renderer.GetActiveCamera()
        _camera.look_at(cam, *_camera_triple(value))
        cam.OrthogonalizeViewUp()
        self._camera_moved()

    def _camera_moved(self) -> None:
        self._renderer.camera_set = True  # (reading plotter.camera would reset an unset camera)
        self._camera_set = True
        self.invalidate()

    @property
    def view_angle(self) -> float:
        """The camera's vertical field of view in degrees (``gluPerspective``'s ``fovy``; VTK's default is 30)."""
        return float(self._renderer.GetActiveCamera().GetViewAngle())

    @view_angle.setter
    def view_angle(self, degrees: float) -> None:
        a = as_float_array(degrees, "view_angle")
        if a.ndim != 0 or not 0.0 < float(a) < 180.0:
            raise ValueError(f"view_angle must be one angle in degrees between 0 and 180 (exclusive), got {degrees!r}")
        self._renderer.GetActiveCamera().SetViewAngle(float(a))
        self.invalidate()

    def reset_camera(
        self, direction: Any = None, up: Any = None, bounds: Sequence[float] | None = None, zoom: float = 1.2
    ) -> None:
        """Frame the visible pieces (or ``bounds`` = (xmin, xmax, ymin, ymax, zmin, zmax)).

        The camera looks at the centre from ``direction`` (default the lecture's (3, 4, 6)) with ``up`` (default y).
        VTK fits the bounding box's enclosing sphere, which leaves wide margins; ``zoom`` (> 1 closer) tightens it.
        """
        _camera.frame(self._renderer, direction, up, bounds, zoom)
        self._camera_moved()

    def camera_basis(self) -> np.ndarray:
        """The camera's axes in world coordinates, the columns of ``C = [right, up, back]``
        (:func:`coursekit.viz.camera.basis`): ``C @ v`` is the view vector ``v`` in the world."""
        return _camera.basis(self._renderer.GetActiveCamera())

    def orbit(self, R_view: Any) -> None:
        """Turn the scene by the rotation ``R_view`` (3×3 or 4×4, in view coordinates) about the focal point.

        The camera moves by the inverse rotation, so the scene appears to turn by ``R_view`` (what an arcball drag
        asks for); the distance to the focal point is kept.
        """
        R = as_float_array(R_view, "R_view")
        if R.shape == (4, 4):
            R = R[:3, :3]
        if R.shape != (3, 3):
            raise ValueError(f"R_view must have shape (3, 3) or (4, 4), got shape {shape_str(R.shape)}")
        self._orbit_from(self.camera_position, self.camera_basis(), R)

    def _orbit_from(self, start: tuple, C: np.ndarray, R_view: np.ndarray) -> None:
        _camera.orbit(self._renderer.GetActiveCamera(), start, C, R_view)
        self._camera_moved()

    def zoom(self, factor: float) -> None:
        """Move the camera towards the focal point by ``factor`` (> 1 closer, < 1 farther)."""
        _camera.zoom(self._renderer.GetActiveCamera(), factor)
        self._camera_set = True
        self.invalidate()

    # -- rendering ----------------------------------------------------------------------------------------
    def _require_open(self) -> None:
        if self._closed:
            raise RuntimeError("this View is closed")

    def _render_now(self) -> None:
        """Show the current scene: send what changed to the page (webgl), or render, encode and send a JPEG
        (image). Main thread only."""
        if not self._main.is_current():  # never touch the GL context from another thread
            self.invalidate()
            return
        if self._closed:
            return
        if not self._camera_set:
            self.reset_camera()
        self._dirty = False
        self._pixels_stale = True
        if self._sync is not None:
            source, self._frame_source = self._frame_source, None
            self._sync.note_state(*(source or (None,)))
            self._sync.sync(tag=self._tag, alt=self.alt_text())
        else:
            self._render_pixels()
            with self.image.hold_sync():  # one message: the picture and its words arrive together
                self.image.tooltip = self.alt_text()  # the <img>'s title: its text alternative
                self.image.value = self._jpeg
        self.render_count += 1

    def _render_pixels(self) -> None:
        """Render the scene with VTK, read the frame back and JPEG-encode it. Main thread only."""
        self._renderer.ResetCameraClippingRange()
        rw = self._render_window
        rw.Render()
        w, h = rw.GetSize()
        rw.GetPixelData(0, 0, w - 1, h - 1, 1, self._pixels, 0)
        # VTK's rows run bottom-up: flip into a fresh contiguous array (the one copy, ~0.1 ms at 600×400)
        frame = np.ascontiguousarray(vtk_to_numpy(self._pixels).reshape(h, w, 3)[::-1])
        buf = io.BytesIO()
        _PILImage.fromarray(frame).save(buf, format="JPEG", quality=self.quality)
        self._frame = frame
        self._jpeg = buf.getvalue()
        self._pixels_stale = False

    def _fresh_pixels(self) -> None:
        if self._main.is_current() and not self._hold_depth:
            if self._dirty or (self._frame is None and self._sync is None):
                self._render_now()
            if self._pixels_stale or self._frame is None:
                self._render_pixels()

    def frame(self) -> np.ndarray:
        """The current frame as an ``(height, width, 3)`` uint8 RGB array, as pyvista renders the scene
        (rendered first if anything changed).

        Off the main thread it returns the last rendered frame (rendering there is not allowed).
        """
        self._require_open()
        self._fresh_pixels()
        if self._frame is None:
            raise RuntimeError("no frame yet: the view has not rendered (call view.frame() on the main thread)")
        return self._frame.copy()

    @property
    def jpeg(self) -> bytes:
        """The current frame as JPEG bytes (image: as sent to the page; webgl: pyvista's picture of the scene the
        page was sent, rendered when asked for on the main thread)."""
        if not self._closed:
            self._fresh_pixels()
        return self._jpeg

    @property
    def widget(self) -> widgets.DOMWidget:
        """The widget showing the view (put it in an HBox/VBox with controls): a ``SceneWidget`` or an ``Image``."""
        return self.image

    # -- what the view shows, in words ----------------------------------------------------------------------
    def alt_text(self) -> str:
        """The view's text alternative: what it shows (``description``, else its pieces), the texts drawn over it
        and the values of the controls bound to it, as they are now."""
        parts = [self.description or describe_pieces(self._pieces)]
        texts = [p.text for p in self._pieces if getattr(p, "text", "") and p.visible and hasattr(p, "position")]
        parts += [" ".join(t.split()) for t in texts]
        if self._controls_text:
            parts.append(self._controls_text)
        return ". ".join(p.rstrip(". ") for p in parts if p) + "."

    def set_controls_state(self, text: str, tag: Any = None, source: tuple | None = None) -> None:
        """What the bound controls say now (``bind`` calls this before each frame): part of the text alternative;
        ``tag`` travels with the frame (the page records which values each frame shows); ``source`` is what the
        next frame is a function of, for frames ahead (see :meth:`SceneSync.note_state`), else None."""
        self._controls_text = str(text)
        self._tag = tag
        self._frame_source = source

    # -- the page (webgl) -----------------------------------------------------------------------------------
    def _camera_dict(self) -> dict:
        cam = self._renderer.GetActiveCamera()
        return {
            "position": list(cam.GetPosition()),
            "focal": list(cam.GetFocalPoint()),
            "up": list(cam.GetViewUp()),
            "viewAngle": float(cam.GetViewAngle()),
            "parallel": bool(cam.GetParallelProjection()),
            "parallelScale": float(cam.GetParallelScale()),
        }

    def _overlays(self) -> dict:
        return {"texts": self._corner_texts(self._renderer), "bars": self._scalar_bars(self.plotter)}

    def _page_said_hello(self) -> None:
        for p in self._precompute:
            p.schedule()

    def watch_inputs(self, controls: Any, send: bool = True) -> None:
        """Let the page send the values of ``controls``' sliders as they move (webgl only; ``bind`` calls this).

        ipywidgets sends a slider's new value only once the kernel has finished with the last one, so a drag
        reaches the kernel once per round trip (6 values a second on a busy machine). The page also sends each
        value it shows at once, and once more when the drag rests; the kernel draws a frame for it with
        ``controls.preview``, without setting the slider (whose own value still follows ipywidgets' sync).
        With ``send=False`` the page only watches them (to draw frames computed ahead) and another view sends."""
        if self._sync is None:
            return
        if not send:
            self.image.send_inputs = False
        for name, w in controls.sliders.items():
            if controls.previewable(name):
                self._inputs[w.model_id] = (controls, name)
        self.image.inputs = sorted(self._inputs)

    def _on_input(self, values: Any) -> None:
        if not isinstance(values, dict):
            return
        by_controls: dict[int, tuple[Any, dict]] = {}
        for model_id, value in values.items():
            entry = self._inputs.get(model_id)
            if entry is not None:
                controls, name = entry
                by_controls.setdefault(id(controls), (controls, {}))[1][name] = value
        for controls, named in by_controls.values():
            controls.preview(**named)

    def _on_page_message(self, content: dict) -> None:
        """A message from the page, on the main thread: the camera a student turned, a drag for on_drag, or the
        values of sliders as the page shows them (see :meth:`watch_inputs`)."""
        if self._closed:
            return
        if content.get("type") == "input":
            seq = content.get("seq")
            seq = seq if isinstance(seq, int) and not isinstance(seq, bool) and seq > 0 else None
            if seq is not None:
                self._sync.input_seq = max(self._sync.input_seq, seq)
            sent = self._sync.seq
            self._on_input(content.get("values"))
            if seq is not None and self._sync.seq == sent:  # nothing drawn for it (or the frame is owed)
                self._sync.answer_input(seq)
            return
        if content.get("type") == "camera":
            c = content.get("camera") or {}
            try:
                pos, focal, up = _camera_triple((c["position"], c["focal"], c["up"]))
            except (KeyError, ValueError, TypeError):
                return
            cam = self._renderer.GetActiveCamera()
            _camera.look_at(cam, pos, focal, up)
            if c.get("parallelScale"):
                cam.SetParallelScale(float(c["parallelScale"]))
            self._renderer.camera_set = True
            self._camera_set = True
            self._pixels_stale = True
            self._sync.note_camera(self._camera_dict())  # the page shows it already: not sent back
        elif content.get("type") == "pointer" and self._drag_handler is not None:
            phase = content.get("phase")
            if phase not in ("press", "drag", "release"):
                return
            try:
                x, y = float(content["x"]), float(content["y"])
            except (KeyError, TypeError, ValueError):
                return
            with self.hold():
                self._drag_handler(phase, x, y)
                self.request_render()

    # -- mouse --------------------------------------------------------------------------------------------
    def _attach_mouse(self) -> None:
        from ipyevents import Event

        # press/release/wheel unthrottled (a lost mouseup would leave a drag stuck); default actions prevented
        # so the browser neither starts dragging the <img> nor scrolls the page on the wheel.
        buttons = Event(
            source=self.image,
            watched_events=["mousedown", "mouseup", "mouseleave", "wheel"],
            prevent_default_action=True,
        )
        moves = Event(source=self.image, watched_events=["mousemove"], wait=40, throttle_or_debounce="throttle")
        buttons.on_dom_event(self.handle_dom_event)
        moves.on_dom_event(self.handle_dom_event)
        self._dom_events = [buttons, moves]

    def on_drag(self, callback: Callable[[str, float, float], Any] | None, *, orbit_with_shift: bool = True) -> None:
        """Route left-button drags to ``callback(phase, x, y)`` instead of orbiting the camera.

        ``phase`` is ``"press"``, ``"drag"`` or ``"release"``; ``x, y`` are the arcball's normalized coordinates
        (:func:`pixels_to_normalized`: y up, unit circle inscribed in the view). The callback runs on the main
        thread and may update pieces; the view renders once after it. With ``orbit_with_shift`` a shift-drag
        still orbits the camera. ``on_drag(None)`` restores orbiting.
        """
        if callback is not None and not callable(callback):
            raise TypeError(f"callback must be callable(phase, x, y) or None, got {type(callback).__name__}")
        self._drag_handler = callback
        self._orbit_with_shift = bool(orbit_with_shift)
        if self._sync is not None:
            self.image.custom_drag = callback is not None
            self.image.orbit_with_shift = self._orbit_with_shift

    def handle_dom_event(self, event: dict) -> None:
        """Take one ipyevents mouse event (any thread); it is handled on the main thread, moves coalesced."""
        with self._lock:
            self._events.append(dict(event))
            if self._events_scheduled:
                return
            self._events_scheduled = True
        if self._main.is_current():
            self._process_events()
        else:
            self._queue_process()

    def _queue_process(self) -> None:
        if not self._main.call_later_on_main(self._process_events):
            with self._lock:
                self._events_scheduled = False
                self._events.clear()

    def _process_events(self) -> None:
        with self._lock:
            events, self._events = self._events, []
            self._events_scheduled = False
        if self._closed or not events:
            return
        # Only the last of a run of mouse moves matters (an arcball drag depends on the press point and the
        # current point only), so a burst of moves costs one rotation and one render.
        kept = [
            e
            for i, e in enumerate(events)
            if not (e.get("type") == "mousemove" and i + 1 < len(events) and events[i + 1].get("type") == "mousemove")
        ]
        with self.hold():
            for event in kept:
                self._handle_one(event)

    def _event_xy(self, event: dict) -> tuple[float, float]:
        w, h = self.size
        if "dataX" in event and "dataY" in event:  # image pixels (ipyevents scales for a resized <img>)
            px, py = float(event["dataX"]), float(event["dataY"])
        else:
            bw = float(event.get("boundingRectWidth") or w)
            bh = float(event.get("boundingRectHeight") or h)
            px = float(event.get("relativeX", w / 2)) * w / bw
            py = float(event.get("relativeY", h / 2)) * h / bh
        return pixels_to_normalized(px, py, w, h)

    def _handle_one(self, event: dict) -> None:
        kind = event.get("type")
        if kind == "wheel":
            dy = float(event.get("deltaY", 0.0))
            scale = {1: 33.0, 2: 400.0}.get(int(event.get("deltaMode", 0) or 0), 1.0)  # lines, pages → pixels
            self.zoom(float(np.clip(1.1 ** (-dy * scale / 100.0), 0.5, 2.0)))
            return
        if kind == "mousedown":
            if int(event.get("button", 0) or 0) != 0:
                return
            x, y = self._event_xy(event)
            custom = self._drag_handler is not None and not (self._orbit_with_shift and event.get("shiftKey"))
            if custom:
                self._drag = {"mode": "custom"}
                self._drag_handler("press", x, y)
                self.request_render()
            else:
                self._drag = {"mode": "orbit", "p0": (x, y), "start": self.camera_position, "C": self.camera_basis()}
            return
        if self._drag is None:
            return
        if kind == "mousemove" and int(event.get("buttons", 1) or 0) & 1 == 0:
            kind = "mouseup"  # released outside the view: end the drag where the mouse now is
        if kind in ("mousemove", "mouseup", "mouseleave"):
            x, y = self._event_xy(event)
            drag = self._drag
            if drag["mode"] == "custom":
                self._drag_handler("drag" if kind == "mousemove" else "release", x, y)
                self.request_render()
            else:
                self._orbit_drag(drag, x, y)
            if kind != "mousemove":
                self._drag = None

    def _orbit_drag(self, drag: dict, x: float, y: float) -> None:
        p0 = _arcball.project_to_sphere(*drag["p0"])
        p1 = _arcball.project_to_sphere(x, y)
        R_view = _quaternions.to_matrix(_arcball.arcball_rotation(p0, p1))[:3, :3]
        self._orbit_from(drag["start"], drag["C"], R_view)

    # -- display and lifetime -----------------------------------------------------------------------------
    def _repr_mimebundle_(self, include: Any = None, exclude: Any = None) -> dict:
        if not self._closed and self._main.is_current() and (self._dirty or self._frame is None):
            self._render_now()
        data = self.image._repr_mimebundle_(include=include, exclude=exclude) or {}
        if isinstance(data, tuple):  # anywidget answers (data, metadata)
            data = data[0]
        data = dict(data)
        data["text/plain"] = repr(self)
        if self.static_fallback and not self._closed and self._sync is not None:
            self._fresh_pixels()
        if self.static_fallback and self._jpeg:
            # a picture for renderers without the widget manager (nbconvert HTML, GitHub)
            data["image/jpeg"] = base64.b64encode(self._jpeg).decode("ascii")
        return data

    def __repr__(self) -> str:
        state = "closed" if self._closed else f"{len(self._pieces)} pieces"
        return f"View({self.size[0]}x{self.size[1]}, {state})"

    def close(self) -> None:
        """Release the plotter (its GL context) and close the widgets. Safe to call twice."""
        if self._closed:
            return
        self._closed = True
        if self.plotter is None:
            return
        for ev in self._dom_events:
            ev.close()
        self._dom_events = []
        self.image.close()
        plotter, self.plotter = self.plotter, None
        self._render_window = self._renderer = None
        for piece in self._pieces:
            piece._view = None
            piece._actors = []
        self._pieces = []
        if self._main.is_current():
            plotter.close()
        else:  # the GL context must be released on its own thread
            self._main.call_later_on_main(plotter.close)

    def __enter__(self) -> "View":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:  # interpreter shutdown: nothing sensible left to do
            pass


def _webgl_available() -> bool:
    try:
        import anywidget  # noqa: F401
    except ImportError:
        return False
    return True


_PIECE_WORDS = {
    "Bones": ("bone", "bones"),
    "Frames": ("coordinate frame", "coordinate frames"),
    "Targets": ("target", "targets"),
    "Boxes": ("box", "boxes"),
    "Points": ("point", "points"),
    "Lines": ("line segment", "line segments"),
}


def describe_pieces(pieces: Sequence[Piece]) -> str:
    """ "3D view of 2 bones, a gimbal, 1 coordinate frame, ...": the pieces of a view in words."""
    words = []
    for p in pieces:
        kind = type(p).__name__
        if kind == "Text" or not p.visible:
            continue
        n = getattr(p, "n", None)
        if kind in _PIECE_WORDS and isinstance(n, (int, np.integer)) and n >= 0:
            one, many = _PIECE_WORDS[kind]
            words.append(f"{n} {one if n == 1 else many}")
        elif kind == "Mesh":
            words.append(f"a surface of {p.mesh.n_cells} faces")
        elif kind == "Gimbal":
            words.append("a gimbal of three rings")
        elif kind == "Trajectory":
            words.append(f"a path through {len(p.points)} points")
        elif kind == "Arc":
            words.append("an arc on the arcball's sphere")
        elif kind == "Sphere":
            words.append("a sphere")
        else:
            words.append(f"a {kind}")
    return "3D view" + (" of " + ", ".join(words) if words else "")
