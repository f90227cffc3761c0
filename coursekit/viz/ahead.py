"""Frames ahead of the hand: every value of a slider drawn before the slider is dragged.

A slider drag that goes to the kernel and back waits for the round trip on every frame (70–110 ms on a 2-core
machine: the page, the Jupyter server and the kernel each wait for a core), which caps it near 25 frames a
second. But a bound ``update_fn`` that is a function of its controls alone (``bind(..., precompute=True)``)
gives the same scene for the same values, and a slider has only so many values: ``min + k·step``. So once the
controls rest, the kernel evaluates ``update_fn`` at every value of each numeric slider in turn (the others
where they are), and sends the page, per slider, a *table*: for the objects that change with that slider, their
fields and arrays at each value (the rest of the scene does not depend on it), with the text alternative and
the overlays. While the student drags that slider, the page draws each value from the table at once, with no
message to the kernel; the kernel still gets the slider's values through ipywidgets and draws the last one,
which is the same frame.

A table holds for one *epoch* of the view (:class:`~coursekit.viz.webview.SceneSync`: a change not made by the
controls starts a new one) and for the other sliders' values it was made at (``others``); the page checks both
before it uses a table, and otherwise sends the values to the kernel as before. The work runs on the main loop
in slices of :data:`SLICE_S` seconds (a message from the page or a cell waits at most that long), only while a
page shows the view, and only after the controls have rested :data:`QUIET_S` seconds; a table larger than
:data:`MAX_BYTES` or with more than :data:`MAX_VALUES` values is not made (that slider goes to the kernel). After
each slice the scene is put back at the controls' values and compared with what it was: an ``update_fn`` that
does not give the same scene for the same values turns precomputation off for its controls, with a warning.
"""

from __future__ import annotations

import collections
import contextlib
import math
import time
import warnings
from typing import Any

import ipywidgets as widgets
import numpy as np

from .webview import _same as _same_array  # two arrays (or Nones) alike: shape, dtype and values

__all__ = ["Precompute", "slider_values", "MAX_VALUES", "MAX_BYTES", "QUIET_S", "SLICE_S"]

MAX_VALUES = 1001  # values of one slider (an angle slider of 1° steps has 361)
MAX_BYTES = 16 * 2**20  # one table's arrays, per view (07's skin: 301 values × 43 kB = 13 MB)
PART_BYTES = 2**20  # a table goes to the page in messages of about this many bytes
QUIET_S = 0.3  # the controls rest this long before tables are made
SLICE_S = 0.025  # main-loop time per slice of work


def slider_values(slider: widgets.ValueWidget) -> list:
    """Every value a numeric slider can take, ``min + k·step`` up to ``max`` (widget units); [] if it has more
    than :data:`MAX_VALUES` or no usable step."""
    lo, hi, step = slider.min, slider.max, slider.step
    if not (isinstance(step, (int, float)) and step > 0 and math.isfinite(step)) or hi < lo:
        return []
    n = int(math.floor((hi - lo) / step + 1e-9)) + 1
    if n > MAX_VALUES:
        return []
    if isinstance(slider, widgets.IntSlider):
        return [int(lo + k * step) for k in range(n)]
    return [float(lo + k * step) for k in range(n)]


class _NotTabulable(Exception):
    """The slider changes more than objects' fields and arrays (the camera, the set of objects, ...)."""


def _same_snapshot(a: dict, b: dict) -> bool:
    if a.keys() != b.keys() or a["objects"].keys() != b["objects"].keys():
        return False
    for k in a:
        if k != "objects" and a[k] != b[k]:
            return False
    for oid, (fa, aa) in a["objects"].items():
        fb, ab = b["objects"][oid]
        if fa != fb or aa.keys() != ab.keys() or not all(_same_array(aa[n], ab[n]) for n in aa):
            return False
    return True


def _differences(ref: dict, now: dict) -> dict:
    """What differs between two snapshots of one view: ``{"objects": {id: (fields, arrays)}, "texts"?, "bars"?}``;
    an object only in ``now`` comes whole, one only in ``ref`` as ``{"visible": False}``."""
    for key in ("camera", "lights", "background"):
        if now[key] != ref[key]:
            raise _NotTabulable(f"the {key} changes with the slider")
    out: dict[str, Any] = {"objects": {}}
    for oid, (fields, arrays) in now["objects"].items():
        if oid not in ref["objects"]:
            out["objects"][oid] = (dict(fields), dict(arrays))
            continue
        f0, a0 = ref["objects"][oid]
        if fields.get("kind") != f0.get("kind") or arrays.keys() != a0.keys():
            raise _NotTabulable("an object changes its kind with the slider")
        df = {k: v for k, v in fields.items() if f0.get(k) != v}
        da = {n: a for n, a in arrays.items() if not _same_array(a0[n], a)}
        if df or da:
            out["objects"][oid] = (df, da)
    for oid in ref["objects"].keys() - now["objects"].keys():
        out["objects"][oid] = ({"visible": False}, {})
    for key in ("texts", "bars"):
        if now[key] != ref[key]:
            out[key] = now[key]
    return out


def _table_messages(ref: dict, entries: list, head: dict) -> list[tuple[dict, list]]:
    """One view's table as messages: the base (every object the slider changes, whole, as at the controls'
    values; one that appears only at other values as where it first appears, hidden) and each value's
    differences from it, in parts of about :data:`PART_BYTES`."""
    base_objects: dict[str, tuple[dict, dict]] = {}
    for e in entries:
        if e is None:
            continue
        for oid, (df, da) in e["objects"].items():
            if oid in base_objects:
                continue
            if oid in ref["objects"]:
                base_objects[oid] = ref["objects"][oid]
            else:  # appears with the slider: hidden where it is not
                base_objects[oid] = (dict(df, visible=False), da)
    buffers: list = []

    def spec(oid: str, fields: dict, arrays: dict) -> dict:
        s: dict[str, Any] = {"id": oid, **fields}
        if arrays:
            s["arrays"] = {}
            for name, a in arrays.items():
                if a is None:
                    s["arrays"][name] = None
                else:
                    s["arrays"][name] = len(buffers)
                    buffers.append(memoryview(np.ascontiguousarray(a)).cast("B"))
        return s

    def relative(oid: str, df: dict, da: dict) -> tuple[dict, dict]:
        if oid in ref["objects"]:
            return df, da
        f0, a0 = base_objects[oid]  # a whole object: only what differs from its base
        if "kind" not in df:  # (hidden here: {"visible": False})
            return ({} if f0.get("visible") is False else {"visible": False}), {}
        return (
            {k: v for k, v in df.items() if f0.get(k) != v},
            {n: a for n, a in da.items() if not _same_array(a0.get(n), a)},
        )

    base = [spec(oid, dict(f), a) for oid, (f, a) in base_objects.items()]
    parts = []
    msg: dict[str, Any] = dict(head, base=base, texts=ref["texts"], bars=ref["bars"], first=0, entries=[])
    size = sum(b.nbytes for b in buffers)
    for i, e in enumerate(entries):
        if size >= PART_BYTES and msg["entries"]:
            parts.append((msg, buffers))
            buffers, size = [], 0
            msg = dict(head, first=i, entries=[])
        if e is None:
            msg["entries"].append(None)
            continue
        n0 = len(buffers)
        objects = []
        for oid, (df, da) in e["objects"].items():
            df, da = relative(oid, df, da)
            if df or da:
                objects.append(spec(oid, df, da))
        item: dict[str, Any] = {"objects": objects, "alt": e["alt"], "tag": e["tag"]}
        for key in ("texts", "bars"):
            if key in e:
                item[key] = e[key]
        size += sum(b.nbytes for b in buffers[n0:])
        msg["entries"].append(item)
    parts.append((msg, buffers))
    for p, (m, _) in enumerate(parts):
        m["part"], m["parts"] = p, len(parts)
    return parts


class _Job:
    """One slider's table in the making, for every view of the controls."""

    def __init__(self, owner: "Precompute", name: str, key: tuple) -> None:
        c = owner.controls
        self.owner, self.name, self.key = owner, name, key
        self.values = slider_values(c.sliders[name])
        self.base = {n: w.value for n, w in c.sliders.items()}
        self.apply_count = c.apply_count
        self.i = 0
        self.refs: list[dict] | None = None
        self.entries: list[list] = [[None] * len(self.values) for _ in owner.views]
        self.bytes = 0
        self.seconds = 0.0

    def _evaluate(self, widget_values: dict) -> bool:
        """The scene at these widget values (views held; the text alternative and tag set as apply would)."""
        c = self.owner.controls
        c._override = widget_values
        try:
            c.update_fn(**c.values())
            c.tell_views()
            return True
        except Exception:  # that value shows its error when the kernel draws it: no entry for it
            return False
        finally:
            c._override = None

    def run(self, until: float) -> bool:
        """Work until ``until`` (perf_counter), then put the scene back; True when the table is complete."""
        t0 = time.thread_time()
        views = self.owner.views
        with contextlib.ExitStack() as stack:
            for v in views:
                stack.enter_context(v.hold())
            try:
                if self.refs is None:
                    self.refs = [v._sync.snapshot() for v in views]
                while self.i < len(self.values):  # at least one value a slice, however short
                    widget_values = dict(self.base, **{self.name: self.values[self.i]})
                    if self._evaluate(widget_values):
                        for j, v in enumerate(views):
                            d = _differences(self.refs[j], v._sync.snapshot())
                            d["alt"], d["tag"] = v.alt_text(), v._tag
                            self.bytes += sum(
                                a.nbytes
                                for _, arrays in d["objects"].values()
                                for a in arrays.values()
                                if a is not None
                            )
                            self.entries[j][self.i] = d
                        if self.bytes > MAX_BYTES:
                            raise _NotTabulable(f"its table would pass {MAX_BYTES >> 20} MB")
                    self.i += 1
                    if time.perf_counter() >= until:
                        break
            finally:
                self._evaluate(self.base)  # the scene as the controls show it, as it was
                again = [v._sync.snapshot() for v in views] if self.refs is not None else None
                for v in views:
                    v._dirty = False  # nothing to send: the scene is back where the page has it
                self.seconds += time.thread_time() - t0  # CPU time of the main thread
            if again is not None and not all(_same_snapshot(a, b) for a, b in zip(self.refs, again)):
                raise _NotPure()
        return self.i >= len(self.values)

    def messages(self, j: int) -> list[tuple[dict, list]]:
        c = self.owner.controls
        w = c.sliders[self.name]
        others = {c.sliders[n].model_id: self.base[n] for n in c.sliders if n != self.name and c.previewable(n)}
        head = {
            "epoch": self.owner.views[j]._sync.epoch,
            "slider": w.model_id,
            "others": others,
            "values": self.values,
        }
        return _table_messages(self.refs[j], self.entries[j], head)


class _NotPure(Exception):
    """``update_fn`` gave a different scene for the same values."""


class Precompute:
    """Makes and sends the tables of frames ahead for one :class:`~coursekit.viz.Controls` (see the module)."""

    def __init__(self, controls: Any) -> None:
        self.controls = controls
        self.views = [v for v in controls.views if getattr(v, "_sync", None) is not None]
        self.disabled: str | None = None if self.views else "no view drawn by the page"
        self._timer: Any = None
        self._job: _Job | None = None
        # slider name -> (the key its table was made for, whether the page has it: False if none could be made)
        self._done: dict[str, tuple[tuple, bool]] = {}
        self.tables_sent = 0
        # (time.monotonic(), slider, values, bytes, CPU seconds of work or the reason there is no table): for tests
        self.log: collections.deque = collections.deque(maxlen=256)
        for v in self.views:
            v._precompute.append(self)

    def _key(self, name: str) -> tuple:
        c = self.controls
        return (
            tuple(v._sync.epoch for v in self.views),
            tuple((n, repr(w.value)) for n, w in c.sliders.items() if n != name),
        )

    def covers(self, name: str, value: Any) -> bool:
        """Whether the page holds a table for slider ``name`` as the controls are now, with ``value`` in it."""
        if self.disabled or self._done.get(name) != (self._key(name), True):
            return False
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return False
        tol = 1e-9 * max(1.0, abs(value))
        return any(abs(v - value) <= tol for v in slider_values(self.controls.sliders[name]))

    def schedule(self, delay: float = QUIET_S) -> None:
        """(Re)start the countdown to making tables: the controls changed, or a page appeared (main thread)."""
        if self.disabled:
            return
        self._job = None
        if self._timer is not None:
            self._timer.cancel()
        self._timer = self.controls._main.loop.call_later(delay, self._step)

    def _wanted(self) -> str | None:
        c = self.controls
        for name in c.sliders:
            if c.previewable(name) and self._done.get(name, (None,))[0] != self._key(name):
                return name
        return None

    def _step(self) -> None:
        self._timer = None
        c = self.controls
        if self.disabled or any(v._closed for v in self.views):
            return
        if not all(v._sync.live for v in self.views):
            return  # no page: nothing would use a table (a new page's hello schedules again)
        if any(v._dirty or v._hold_depth for v in self.views) or c._applied != {
            n: w.value for n, w in c.sliders.items()
        }:
            self.schedule()  # not at rest yet
            return
        job = self._job
        if job is not None and (job.apply_count != c.apply_count or job.key != self._key(job.name)):
            job = None
        if job is None:
            name = self._wanted()
            if name is None:
                return
            job = self._job = _Job(self, name, self._key(name))
            if not job.values:
                self._finish(job, "too many values")
                return
        try:
            complete = job.run(time.perf_counter() + SLICE_S)
        except _NotTabulable as exc:
            self._finish(job, str(exc))
            return
        except _NotPure:
            self.disabled = "update_fn gave a different scene for the same values"
            self._job = None
            for v in self.views:
                v.invalidate()  # send the page the scene as it now is
            warnings.warn(
                f"coursekit.viz.bind(precompute=True): {self.disabled}, so no frames are computed ahead for "
                f"{c!r}; bind it without precompute (its update depends on more than its controls)",
                RuntimeWarning,
                stacklevel=1,
            )
            return
        if complete:
            sent = 0
            for j, v in enumerate(self.views):
                sent += v._sync.send_ahead(job.messages(j))
            self.tables_sent += 1
            self._finish(job, None, sent)
            return
        self._timer = c._main.loop.call_later(0.0, self._step)

    def _finish(self, job: _Job, reason: str | None, sent: int = 0) -> None:
        self._done[job.name] = (job.key, reason is None)
        self._job = None
        self.log.append((time.monotonic(), job.name, len(job.values), sent, reason or round(job.seconds, 3)))
        self._timer = self.controls._main.loop.call_later(0.0, self._step)  # the next slider, if any
