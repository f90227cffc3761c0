"""The view in the browser: the scene's pieces described to a three.js front end, and the widget that carries it.

The pieces keep their geometry in pyvista datasets and VTK actors (so the pyvista renderer still draws the very
same scene for :meth:`View.frame`, screenshots and static export). :class:`SceneSync` reads those actors and
sends the page only what changed since the last frame: vertex arrays as binary buffers (float32, uint8 colours
already mapped through the colour map by VTK's own lookup table), 4×4 matrices, visibility and material, the
camera, the text overlays and colour bars, and a text alternative for screen readers. The page (``static/
view.js``, built from ``js/view.js``) draws it with WebGL, turns the camera itself and acknowledges each frame it
has drawn; the kernel keeps at most :data:`MAX_IN_FLIGHT` frames unacknowledged and otherwise only remembers that
the scene changed (back-pressure: the page is never sent more than it draws, and the last state always goes out).

The wire format is plain: nothing in the page needs VTK, only these arrays.
"""

from __future__ import annotations

import collections
import pathlib
import threading
import time
from typing import Any, Callable

import anywidget
import numpy as np
import traitlets
from vtkmodules.util.numpy_support import vtk_to_numpy

__all__ = ["SceneWidget", "SceneSync", "digest_words", "MAX_IN_FLIGHT"]

STATIC = pathlib.Path(__file__).parent / "static"
MAX_IN_FLIGHT = 6  # frames sent but not yet acknowledged by any page (a round trip here: 100-300 ms when busy)
ACK_TIMEOUT_S = 2.0  # a page that stops acknowledging (closed, hidden tab) does not stall the kernel


class SceneWidget(anywidget.AnyWidget):
    """The browser side of a :class:`~coursekit.viz.View`: a WebGL canvas, its overlays and its text alternative."""

    _esm = STATIC / "view.js"
    size = traitlets.List(traitlets.Int(), default_value=[600, 400]).tag(sync=True)
    custom_drag = traitlets.Bool(False).tag(sync=True)
    orbit_with_shift = traitlets.Bool(True).tag(sync=True)
    role = traitlets.Unicode("view").tag(sync=True)
    uid = traitlets.Unicode().tag(sync=True)  # the page keeps one scene per widget, found by this
    # model ids of the sliders bound to this view: the page sends their values as they move ("input"), without
    # waiting for ipywidgets' one-message-at-a-time sync, so a drag shows as many frames as the round trip allows
    inputs = traitlets.List(traitlets.Unicode()).tag(sync=True)
    send_inputs = traitlets.Bool(True).tag(sync=True)  # False: another view of the same controls sends them

    @traitlets.default("uid")
    def _uid(self) -> str:
        import uuid

        return uuid.uuid4().hex

    alt = traitlets.Unicode("")  # the text alternative as last sent (it travels with each frame, not as state)


class ControlNames(anywidget.AnyWidget):
    """An empty widget whose script gives ipywidgets' sliders and Play buttons accessible names in the page.

    ipywidgets 8 draws a slider handle with ``role=slider`` but no name, and a Play button with an icon only;
    :func:`~coursekit.viz.bind` puts one of these (invisible) beside the controls it makes.
    """

    _esm = STATIC / "view.js"
    role = traitlets.Unicode("names").tag(sync=True)


# ----------------------------------------------------------------------------------------------------------
# VTK actors -> plain arrays
# ----------------------------------------------------------------------------------------------------------

_CORNERS = (
    "lower_left",
    "lower_right",
    "upper_left",
    "upper_right",
    "lower_edge",
    "right_edge",
    "upper_edge",
    "left_edge",
)


def _f32(a) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float32)


def _cells(cell_array) -> tuple[np.ndarray, np.ndarray]:
    """A vtkCellArray as (offsets, connectivity) numpy arrays."""
    off = vtk_to_numpy(cell_array.GetOffsetsArray())
    conn = vtk_to_numpy(cell_array.GetConnectivityArray())
    return off, conn


def _fan(off: np.ndarray, conn: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Polygons (offsets, connectivity) as triangles ``(t, 3)`` by fans, and for each triangle its cell number."""
    sizes = np.diff(off)
    if sizes.size == 0:
        return np.zeros((0, 3), np.uint32), np.zeros(0, np.int64)
    if np.all(sizes == 3):
        return conn.reshape(-1, 3).astype(np.uint32), np.arange(sizes.size)
    n_tri = np.maximum(sizes - 2, 0)
    cell = np.repeat(np.arange(sizes.size), n_tri)
    k = np.arange(n_tri.sum()) - np.repeat(np.cumsum(n_tri) - n_tri, n_tri)  # triangle number within its cell
    start = off[:-1][cell]
    tri = np.stack([conn[start], conn[start + k + 1], conn[start + k + 2]], axis=1)
    return tri.astype(np.uint32), cell


def _segments(off: np.ndarray, conn: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Polylines as segments ``(s, 2)`` of point indices, and each segment's cell number."""
    sizes = np.diff(off)
    n_seg = np.maximum(sizes - 1, 0)
    if n_seg.sum() == 0:
        return np.zeros((0, 2), np.int64), np.zeros(0, np.int64)
    cell = np.repeat(np.arange(sizes.size), n_seg)
    k = np.arange(n_seg.sum()) - np.repeat(np.cumsum(n_seg) - n_seg, n_seg)
    start = off[:-1][cell] + k
    return np.stack([conn[start], conn[start + 1]], axis=1), cell


def _edges(tri_or_poly_off: np.ndarray, conn: np.ndarray) -> np.ndarray:
    """The unique edges ``(e, 2)`` of polygons (offsets, connectivity)."""
    sizes = np.diff(tri_or_poly_off)
    if sizes.size == 0:
        return np.zeros((0, 2), np.int64)
    cell = np.repeat(np.arange(sizes.size), sizes)
    pos = np.arange(conn.size)
    start = tri_or_poly_off[:-1][cell]
    nxt = np.where(pos + 1 < tri_or_poly_off[1:][cell], pos + 1, start)
    e = np.sort(np.stack([conn, conn[nxt]], axis=1), axis=1)
    return np.unique(e, axis=0)


def _colors(mapper, data) -> tuple[np.ndarray | None, str | None]:
    """Colours VTK would draw, ``(n, 3)`` uint8 (mapped by the mapper's own lookup table), and whether they
    belong to the points or the cells."""
    if not mapper.GetScalarVisibility():
        return None, None
    mode = mapper.GetScalarMode()  # 0 default (points, then cells), 1/3 point data, 2/4 cell data
    name = mapper.GetArrayName()
    candidates = []
    if mode in (0, 1, 3):
        candidates.append(("point", data.GetPointData()))
    if mode in (0, 2, 4):
        candidates.append(("cell", data.GetCellData()))
    for where, fields in candidates:
        arr = fields.GetArray(name) if name else fields.GetScalars()
        if arr is None or arr.GetNumberOfTuples() == 0:
            continue
        lut = mapper.GetLookupTable()
        if not mapper.GetUseLookupTableScalarRange() and tuple(lut.GetRange()) != tuple(mapper.GetScalarRange()):
            lut.SetRange(mapper.GetScalarRange())
        colors = lut.MapScalars(arr, mapper.GetColorMode(), -1 if arr.GetNumberOfComponents() > 1 else 0)
        rgba = vtk_to_numpy(colors).reshape(-1, 4)
        return np.ascontiguousarray(rgba[:, :3]), where
    return None, None


_IDENTITY = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]


def _matrix(actor) -> list[float] | None:
    """The actor's model matrix (user matrix composed with position, orientation, scale), rows first; None for
    the identity."""
    vals = list(actor.GetMatrix().GetData())
    return None if vals == _IDENTITY else vals


def _input_data(mapper):
    """The dataset the piece wrote into: past the algorithms pyvista puts in front of the mapper (active scalars,
    normals for smooth shading), whose outputs are only brought up to date by a VTK render."""
    obj = None
    alg = mapper.GetInputAlgorithm()
    for _ in range(8):
        if alg is None:
            break
        if alg.GetClassName() == "vtkTrivialProducer" or alg.GetNumberOfInputPorts() == 0:
            obj = alg.GetOutputDataObject(0)
            break
        if alg.GetNumberOfInputConnections(0) == 0:
            obj = alg.GetInputDataObject(0, 0)
            break
        alg = alg.GetInputAlgorithm(0, 0)
    return obj if obj is not None else mapper.GetInput()


class _Exported:
    """What was last sent for one actor: its fields and the modification times of what it was made from."""

    __slots__ = ("mtime", "ids", "cache")

    def __init__(self) -> None:
        self.mtime: tuple = ()
        self.ids: list[str] = []
        self.cache: dict = {}  # what can be kept between frames: the dataset's topology, the material


def _is_closed(tri: np.ndarray) -> bool:
    """Whether triangles ``(t, 3)`` bound a closed surface: every edge is shared by exactly two of them."""
    if tri.size == 0:
        return False
    e = np.sort(np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]]), axis=1).astype(np.int64)
    key = e[:, 0] * (int(tri.max()) + 1) + e[:, 1]
    _, counts = np.unique(key, return_counts=True)
    return bool(np.all(counts == 2))


def _topology(data, cache: dict) -> dict:
    """Triangles, segments, edges and closedness of a dataset's cells, recomputed only when its cells change."""
    polys_vtk, lines_vtk = data.GetPolys(), data.GetLines()
    key = (
        polys_vtk.GetMTime(),
        lines_vtk.GetMTime(),
        data.GetNumberOfVerts(),
        polys_vtk.GetNumberOfCells(),
        lines_vtk.GetNumberOfCells(),
    )
    if cache.get("topology_key") == key:
        return cache["topology"]
    t: dict[str, Any] = {"verts": data.GetNumberOfVerts(), "n_lines": lines_vtk.GetNumberOfCells()}
    if polys_vtk.GetNumberOfCells():
        off, conn = _cells(polys_vtk)
        t["tri"], t["tri_cell"] = _fan(off, conn)
        t["edges"] = _edges(off, conn)
        t["closed"] = _is_closed(t["tri"])
    if lines_vtk.GetNumberOfCells():
        t["seg"], t["seg_cell"] = _segments(*_cells(lines_vtk))
    cache["topology_key"], cache["topology"] = key, t
    return t


def _material(actor, cache: dict) -> dict:
    """The actor's property as the page's fields, re-read only when the property changed."""
    prop = actor.GetProperty()
    key = prop.GetMTime()
    if cache.get("material_key") != key:
        cache["material_key"] = key
        cache["material"] = dict(
            opacity=float(prop.GetOpacity()),
            color=[float(c) for c in prop.GetColor()],
            lighting=bool(prop.GetLighting()),
            ambient=float(prop.GetAmbient()),
            diffuse=float(prop.GetDiffuse()),
            specular=float(prop.GetSpecular()),
            specularPower=float(prop.GetSpecularPower()),
            representation=int(prop.GetRepresentation()),
            smooth=prop.GetInterpolation() != 0,
            edges=bool(prop.GetEdgeVisibility()),
            edgeColor=[float(c) for c in prop.GetEdgeColor()],
            lineWidth=float(prop.GetLineWidth()),
            pointSize=float(prop.GetPointSize()),
            spheres=bool(prop.GetRenderPointsAsSpheres()),
            culled=bool(prop.GetBackfaceCulling()),
        )
    return cache["material"]


_SURFACE_KEYS = ("opacity", "color", "lighting", "ambient", "diffuse", "specular", "specularPower")


def _actor_objects(actor, base_id: str, cache: dict) -> list[tuple[str, dict, dict]]:
    """The objects (id, fields, arrays) that draw one VTK actor in the page."""
    mapper = actor.GetMapper()
    data = _input_data(mapper)
    mat = _material(actor, cache)
    common = {k: mat[k] for k in _SURFACE_KEYS}
    common.update(visible=bool(actor.GetVisibility()), matrix=_matrix(actor))
    if data is None or data.GetNumberOfPoints() == 0:
        return [(base_id, dict(common, kind="mesh", visible=False), {"positions": np.zeros(0, np.float32)})]
    pts = vtk_to_numpy(data.GetPoints().GetData()).reshape(-1, 3)
    colors, where = _colors(mapper, data)
    rep = mat["representation"]  # 0 points, 1 wireframe, 2 surface
    if rep == 0:  # every point as a point (a particle cloud)
        return [
            (
                base_id,
                dict(common, kind="points", pointSize=mat["pointSize"], spheres=mat["spheres"]),
                {"positions": _f32(pts), "colors": colors if where == "point" else None},
            )
        ]
    topo = _topology(data, cache)
    out = []
    cell_offset = topo["verts"]  # VTK numbers cells verts, lines, polys, strips
    if "seg" in topo:
        seg, cell = topo["seg"], topo["seg_cell"]
        arrays = {"positions": _f32(pts[seg.reshape(-1)]), "colors": None}
        if colors is not None:
            arrays["colors"] = (
                colors[seg.reshape(-1)] if where == "point" else np.repeat(colors[cell_offset + cell], 2, axis=0)
            )
        out.append((base_id + ":l", dict(common, kind="lines", lineWidth=mat["lineWidth"]), arrays))
    cell_offset += topo["n_lines"]
    if "tri" in topo and rep == 1:  # a wireframe surface: its polygons' edges
        e = topo["edges"]
        out.append(
            (
                base_id + ":w",
                dict(common, kind="lines", lineWidth=mat["lineWidth"]),
                {
                    "positions": _f32(pts[e.reshape(-1)]),
                    "colors": colors[e.reshape(-1)] if where == "point" and colors is not None else None,
                },
            )
        )
    elif "tri" in topo:
        tri, cell = topo["tri"], topo["tri_cell"]
        # a closed opaque surface shows no back face: the page may skip them (half the work without a GPU)
        fields = dict(
            common,
            kind="mesh",
            smooth=mat["smooth"],
            polygonOffset=mat["edges"],
            closed=bool(mat["culled"] or (mat["opacity"] >= 1.0 and topo["closed"])),
        )
        if where == "cell" and colors is not None:  # one colour per face: the triangles as a soup
            arrays = {
                "positions": _f32(pts[tri.reshape(-1)]),
                "index": None,
                "colors": np.repeat(colors[cell_offset + cell], 3, axis=0),
            }
        else:
            if cache.get("index_of") is not tri:
                cache["index_of"], cache["index"] = tri, np.ascontiguousarray(tri.reshape(-1), dtype=np.uint32)
            arrays = {"positions": _f32(pts), "index": cache["index"], "colors": colors if where == "point" else None}
        out.append((base_id, fields, arrays))
        if mat["edges"]:
            e = topo["edges"]
            out.append(
                (
                    base_id + ":e",
                    dict(common, kind="lines", lineWidth=mat["lineWidth"], color=mat["edgeColor"], lighting=False),
                    {"positions": _f32(pts[e.reshape(-1)]), "colors": None},
                )
            )
    if not out:
        out.append((base_id, dict(common, kind="mesh", visible=False), {"positions": np.zeros(0, np.float32)}))
    return out


def digest_words(*arrays: np.ndarray) -> int:
    """The page's checksum of a sequence of byte arrays (``js/view.js``'s ``digest``): Σ wᵢ·(2654435761·i + 1)
    mod 2³², over the little-endian 32-bit words of the bytes, each padded to a multiple of 4, i counting on across
    the arrays."""
    acc = 0
    k = 0
    for a in arrays:
        b = np.ascontiguousarray(a).view(np.uint8).reshape(-1)
        pad = (-b.size) % 4
        if pad:
            b = np.concatenate([b, np.zeros(pad, np.uint8)])
        w = b.view("<u4").astype(np.uint64)
        i = np.arange(k, k + w.size, dtype=np.uint64)
        weight = (i * np.uint64(2654435761) + np.uint64(1)) % np.uint64(2**32)
        acc = (acc + int(((w * weight) % np.uint64(2**32)).sum())) % 2**32
        k += w.size
    return acc


class SceneSync:
    """Sends a view's VTK scene to its :class:`SceneWidget`: all of it to a page that says hello, then what changed.

    ``sync(force_full=False)`` (main thread) sends one frame if the page has room for it (back-pressure), else
    remembers that a frame is owed; an acknowledgement makes room and sends what is owed. Returns True if sent.
    """

    def __init__(
        self,
        widget: SceneWidget,
        renderer,
        camera_fn: Callable[[], dict],
        overlays_fn: Callable[[], dict],
        call_on_main: Callable[[Callable[[], None]], None],
    ) -> None:
        self.widget = widget
        self.renderer = renderer
        self.camera_fn = camera_fn
        self.overlays_fn = overlays_fn
        self.call_on_main = call_on_main
        self._ids: dict[Any, str] = {}
        self._next = 0
        self._sent: dict[str, _Exported] = {}
        self._objects: dict[str, dict] = {}  # object id -> its current fields and arrays (as sent)
        self._camera: dict | None = None
        self._overlays: dict | None = None
        self._lights: list | None = None
        self._background: list | None = None
        self.seq = 0
        self.acked = 0
        self._in_flight: dict[int, float] = {}
        self._owed = False
        self._owed_full = False
        self._live = False  # a page has said hello: from then on, wait for acknowledgements
        self._lock = threading.Lock()
        self.tag: Any = None
        self.alt = ""
        self.input_seq = 0  # the last slider input from the page that the kernel has handled (sent with frames)
        # What the scene is a function of, sent with each frame: ``epoch`` counts changes that did not come from
        # bound controls (a cell editing a piece), ``values`` are the slider values (by model id) the scene shows
        # when it came from controls, else None. Frames ahead (see coursekit.viz.ahead) are valid for one epoch.
        self.epoch = 1
        self.state_values: dict | None = None
        self._fixed: Any = None
        self.on_hello: Callable[[], None] | None = None  # main thread, after the full frame a new page gets
        self.frames_sent = 0
        self.bytes_sent = 0
        # (time.monotonic(), what, seq) of the last frames sent, acknowledged and held back: for benchmarks
        self.log: collections.deque = collections.deque(maxlen=4096)
        widget.on_msg(self._on_msg)

    # -- messages from the page (any thread) --------------------------------------------------------------
    def _on_msg(self, _widget, content, buffers) -> None:
        kind = content.get("type") if isinstance(content, dict) else None
        if kind == "ack":
            with self._lock:
                seq = int(content.get("seq", 0))
                self.log.append((time.monotonic(), "ack", seq))
                self.acked = max(self.acked, seq)
                for s in [s for s in self._in_flight if s <= seq]:
                    del self._in_flight[s]
                owed = self._owed
            if owed:
                self.call_on_main(lambda: self.sync())
        elif kind == "hello":
            with self._lock:
                self._live = True
                self._in_flight.clear()
            self.call_on_main(self._hello)
        elif kind in ("camera", "pointer", "input") and self.on_page_message is not None:
            self.call_on_main(lambda: self.on_page_message(content))

    on_page_message: Callable[[dict], None] | None = None

    def _hello(self) -> None:
        self.sync(force_full=True)
        if self.on_hello is not None:
            self.on_hello()

    @property
    def live(self) -> bool:
        """Whether a page has said hello (is drawing this scene)."""
        return self._live

    def note_state(self, values: dict | None, fixed: Any = None) -> None:
        """What the scene about to be sent is a function of: the bound controls' slider ``values`` (model id ->
        widget value) and ``fixed`` (the values of the other controls), or ``values=None`` for a change made
        elsewhere, which starts a new epoch (no frame computed ahead shows it)."""
        if values is None or fixed != self._fixed:
            self.epoch += 1
        self._fixed = fixed if values is not None else None
        self.state_values = None if values is None else dict(values)

    # -- kernel -> page --------------------------------------------------------------------------------------
    def _room(self) -> bool:
        if not self._live:
            return True
        now = time.monotonic()
        for s, t in list(self._in_flight.items()):
            if now - t > ACK_TIMEOUT_S:
                del self._in_flight[s]
        return len(self._in_flight) < MAX_IN_FLIGHT

    def _id(self, actor) -> str:
        key = actor.GetAddressAsString("vtkObject") if hasattr(actor, "GetAddressAsString") else id(actor)
        i = self._ids.get(key)
        if i is None:
            i = self._ids[key] = f"a{self._next}"
            self._next += 1
        return i

    def _actors(self) -> list:
        out = []
        actors = self.renderer.GetActors()
        actors.InitTraversal()
        for _ in range(actors.GetNumberOfItems()):
            a = actors.GetNextActor()
            if a is not None:
                out.append(a)
        return out

    def sync(self, force_full: bool = False, tag: Any = None, alt: str | None = None) -> bool:
        if tag is not None:  # what the scene shows now, sent with this frame or the one owed
            self.tag = tag
        if alt is not None:
            self.alt = alt
        with self._lock:
            if force_full:
                self._owed_full = True
            if not self._room():
                self._owed = True
                self.log.append((time.monotonic(), "held", self.seq))
                return False
            full = self._owed_full
            self._owed = self._owed_full = False
        objects, buffers, present = [], [], set()
        for actor in self._actors():
            base = self._id(actor)
            mapper = actor.GetMapper()
            if mapper is None:
                continue
            prev = self._sent.get(base)
            m_time = mapper.GetMTime()
            if prev is not None and prev.cache.get("mapper_key") == m_time:
                data, lut = prev.cache["data"], prev.cache["lut"]
            else:
                data = _input_data(mapper)
                lut = mapper.GetLookupTable() if mapper.GetScalarVisibility() else None
                if prev is not None:
                    prev.cache.update(mapper_key=m_time, data=data, lut=lut)
            mtime = (
                data.GetMTime() if data is not None else 0,
                m_time,
                lut.GetMTime() if lut else 0,
                actor.GetProperty().GetMTime(),
            )
            geometry_new = full or prev is None or prev.mtime != mtime
            exp = prev if prev is not None else _Exported()
            if geometry_new:
                parts = _actor_objects(actor, base, exp.cache)
            else:  # only the actor's own fields (matrix, visibility) may have changed: cheap to read
                parts = [
                    (
                        oid,
                        dict(self._objects[oid]["fields"], visible=bool(actor.GetVisibility()), matrix=_matrix(actor)),
                        None,
                    )
                    for oid in prev.ids
                ]
            ids = []
            for oid, fields, arrays in parts:
                ids.append(oid)
                present.add(oid)
                last = self._objects.get(oid)
                spec: dict[str, Any] = {"id": oid}
                changed_fields = {k: v for k, v in fields.items() if full or last is None or last["fields"].get(k) != v}
                spec.update(changed_fields)
                if arrays is not None:
                    spec_arrays = {}
                    for name, arr in arrays.items():
                        old = None if last is None else last["arrays"].get(name)
                        if not full and last is not None and _same(old, arr):
                            continue
                        if arr is None:
                            spec_arrays[name] = None
                        else:
                            spec_arrays[name] = len(buffers)
                            buffers.append(memoryview(np.ascontiguousarray(arr)).cast("B"))
                    if spec_arrays:
                        spec["arrays"] = spec_arrays
                    merged = dict(last["arrays"]) if last is not None else {}
                    merged.update(arrays)
                else:
                    merged = last["arrays"]
                self._objects[oid] = {"fields": fields, "arrays": merged}
                if len(spec) > 1:
                    if "kind" not in spec:
                        spec["kind"] = fields["kind"]
                    objects.append(spec)
            exp.ids, exp.mtime = ids, mtime
            self._sent[base] = exp
        removed = [oid for oid in self._objects if oid not in present]
        for oid in removed:
            del self._objects[oid]
        live_bases = {oid.split(":")[0] for oid in present}
        for base in [b for b in self._sent if b not in live_bases]:
            del self._sent[base]
        msg: dict[str, Any] = {
            "type": "scene",
            "seq": self.seq + 1,
            "full": full,
            "objects": objects,
            "remove": removed,
            "tag": self.tag,
            "alt": self.alt,
            "input": self.input_seq,
            "state": {"epoch": self.epoch, "values": self.state_values},
        }
        camera = self.camera_fn()
        if full or camera != self._camera:
            msg["camera"] = self._camera = camera
        overlays = self.overlays_fn()
        if full or overlays != self._overlays:
            self._overlays = overlays
            msg.update(overlays)
        lights, background = self._lights_now()
        if full or lights != self._lights:
            msg["lights"] = self._lights = lights
        if full or background != self._background:
            msg["background"] = self._background = background
        if full:
            msg["size"] = list(self.widget.size)
        self.seq += 1
        with self._lock:
            if self._live:
                self._in_flight[self.seq] = time.monotonic()
        self.widget.send(msg, buffers=buffers)
        self.log.append((time.monotonic(), "sent", self.seq))
        if self.widget.alt != self.alt:
            self.widget.alt = self.alt
        self.frames_sent += 1
        self.bytes_sent += sum(b.nbytes for b in buffers)
        return True

    def answer_input(self, seq: int) -> None:
        """Tell the page its input ``seq`` was handled, when no frame says so: it keeps at most a couple of inputs
        unanswered (a frame sent, or owed and sent on the next acknowledgement, carries ``input_seq``)."""
        with self._lock:
            owed = self._owed
        if not owed:
            self.widget.send({"type": "input", "seq": int(seq)})

    def _lights_now(self) -> tuple[list, list]:
        ren = self.renderer
        lights = ren.GetLights()
        items = []
        lights.InitTraversal()
        for _ in range(lights.GetNumberOfItems()):
            items.append(lights.GetNextItem())
        key = (ren.GetMTime(), tuple(light.GetMTime() for light in items if light is not None))
        if getattr(self, "_lights_key", None) != key:
            self._lights_key, self._lights_value = key, self._read_lights(items)
        return self._lights_value, [float(c) for c in ren.GetBackground()]

    @staticmethod
    def _read_lights(items) -> list:
        out = []
        for light in items:
            if light is None or not light.GetSwitch():
                continue
            pos, focal = np.array(light.GetPosition()), np.array(light.GetFocalPoint())
            kind = light.GetLightType()  # 1 headlight, 2 camera light, 3 scene light
            if kind == 1:
                d, world = np.array([0.0, 0.0, 1.0]), False
            else:
                d = pos - focal
                world = kind == 3
            n = np.linalg.norm(d)
            if n < 1e-12:
                continue
            color = np.array(light.GetDiffuseColor()) * light.GetIntensity()
            out.append({"dir": (d / n).tolist(), "color": color.tolist(), "world": world})
        return out

    def note_camera(self, camera: dict) -> None:
        """The page moved the camera there itself: remember it as sent (a later frame does not send it back)."""
        self._camera = camera

    # -- the scene as the page would be sent it, without sending (frames ahead) --------------------------------
    def snapshot(self) -> dict:
        """The scene now, as the page's objects: ``{"objects": {id: (fields, arrays)}, "texts", "bars", "camera",
        "lights", "background"}`` (what a full frame would carry; nothing is sent or remembered as sent)."""
        objects = {}
        for actor in self._actors():
            if actor.GetMapper() is None:
                continue
            base = self._id(actor)
            prev = self._sent.get(base)
            cache = prev.cache if prev is not None else {}
            for oid, fields, arrays in _actor_objects(actor, base, cache):
                objects[oid] = (fields, arrays)
        lights, background = self._lights_now()
        return dict(
            objects=objects, camera=self.camera_fn(), lights=lights, background=background, **self.overlays_fn()
        )

    def send_ahead(self, parts: list[tuple[dict, list]]) -> int:
        """Send a table of frames ahead (its messages, each with its buffers); returns the bytes sent."""
        n = 0
        for msg, buffers in parts:
            self.widget.send(dict(msg, type="ahead"), buffers=buffers)
            n += sum(memoryview(b).nbytes for b in buffers)
        self.bytes_sent += n
        self.log.append((time.monotonic(), "ahead", self.seq))
        return n

    # -- what the page should be showing ---------------------------------------------------------------------
    def digest(self, snapshot: dict | None = None) -> int:
        """The checksum of the scene as last sent (what a page that acknowledged it shows; see ``digest_words``),
        or of a :meth:`snapshot` of it."""
        objects = (
            self._objects
            if snapshot is None
            else {oid: {"fields": f, "arrays": a} for oid, (f, a) in snapshot["objects"].items()}
        )
        parts = []
        for oid in sorted(objects):
            o = objects[oid]
            if o["fields"].get("visible") is False:
                continue
            for name in ("positions", "colors"):
                a = o["arrays"].get(name)
                if a is not None and np.size(a):
                    parts.append(np.ascontiguousarray(a))
            m = o["fields"].get("matrix")
            if m is not None:
                parts.append(np.asarray(m, dtype=np.float32))
        return digest_words(*parts)


def _same(a, b) -> bool:
    if a is None or b is None:
        return a is None and b is None
    return a.shape == b.shape and a.dtype == b.dtype and np.array_equal(a, b)


def corner_texts(renderer) -> list[dict]:
    """Text overlays of the renderer's corner annotations (and text actors), as the page draws them."""
    out = []
    props = renderer.GetViewProps()
    props.InitTraversal()
    for _ in range(props.GetNumberOfItems()):
        a = props.GetNextProp()
        if a is None or not a.GetVisibility():
            continue
        if a.IsA("vtkCornerAnnotation"):
            prop = a.GetTextProperty()
            for i, name in enumerate(_CORNERS):
                t = a.GetText(i)
                if t:
                    out.append(
                        {
                            "text": t,
                            "position": name,
                            "color": [float(c) for c in prop.GetColor()],
                            "linear": float(a.GetLinearFontScaleFactor()),
                            "nonlinear": float(a.GetNonlinearFontScaleFactor()),
                            "maxSize": int(a.GetMaximumFontSize()),
                            "minSize": int(a.GetMinimumFontSize()),
                        }
                    )
    return out


def scalar_bars(plotter) -> list[dict]:
    """The plotter's colour bars (pyvista's ``scalar_bar_args``) as the page draws them: colours, labels, title."""
    out = []
    for bar in list(getattr(plotter, "scalar_bars", {}).values()):
        if not bar.GetVisibility():
            continue
        lut = bar.GetLookupTable()
        lo, hi = lut.GetRange()
        samples = np.linspace(lo, hi, 64)
        colors = []
        for v in samples:
            rgb = [0.0, 0.0, 0.0]
            lut.GetColor(float(v), rgb)
            colors.append(rgb)
        n = max(2, int(bar.GetNumberOfLabels()))
        fmt = bar.GetLabelFormat() or "%.2f"
        labels = []
        for k in range(n):
            v = lo + (hi - lo) * k / (n - 1)
            try:
                text = fmt % v
            except (TypeError, ValueError):
                text = f"{v:.2f}"
            labels.append({"text": text, "at": k / (n - 1)})
        pos = bar.GetPositionCoordinate().GetValue()
        size = bar.GetPosition2Coordinate().GetValue()
        tp, lp = bar.GetTitleTextProperty(), bar.GetLabelTextProperty()
        out.append(
            {
                "title": bar.GetTitle() or "",
                "colors": colors,
                "labels": labels,
                "position": [float(pos[0]), float(pos[1])],
                "size": [float(size[0]), float(size[1])],
                "color": [float(c) for c in lp.GetColor()],
                "titleSize": int(tp.GetFontSize()),
                "labelSize": int(lp.GetFontSize()),
            }
        )
    return out
