"""Frames ahead (coursekit.viz.ahead): the tables a page draws a slider drag from, checked against the frames the
kernel itself sends for the same values.

A fake page keeps the scene as the kernel's messages describe it (as js/view.js does) and draws a table's entry as
the page does; the oracle for every entry is the kernel's ordinary frame for that value (``controls.set``), a
different path through the kernel (diffs against what was sent). The page itself is tested in Chromium in
test_browser.py.
"""

from __future__ import annotations

import warnings

import ipywidgets as widgets
import numpy as np
import pytest

import coursekit.viz as viz
import coursekit.viz.ahead as ahead
from coursekit.rotations import rot_z

SIZE = (200, 150)


class Page:
    """The page's store: objects (fields and arrays), texts, alt, tag, state and tables, from the kernel's messages."""

    def __init__(self, view):
        self.view = view
        self.objects: dict[str, dict] = {}
        self.texts, self.alt, self.tag, self.state = [], "", None, None
        self.tables: dict[str, dict] = {}
        self.messages: list[dict] = []
        view.image.send = self._receive
        view._sync._on_msg(view.image, {"type": "hello"}, [])

    @staticmethod
    def _arrays(spec, buffers):
        kinds = {"positions": np.float32, "index": np.uint32, "colors": np.uint8}
        return {
            n: None if i is None else np.frombuffer(bytes(buffers[i]), kinds[n])
            for n, i in spec.get("arrays", {}).items()
        }

    def _receive(self, msg, buffers=None):
        buffers = list(buffers or [])
        self.messages.append(msg)
        if msg["type"] == "scene":
            if msg["full"]:
                self.objects.clear()
            for oid in msg["remove"]:
                self.objects.pop(oid, None)
            for spec in msg["objects"]:
                o = self.objects.setdefault(spec["id"], {"fields": {}, "arrays": {}})
                o["fields"].update({k: v for k, v in spec.items() if k not in ("id", "arrays")})
                o["arrays"].update(self._arrays(spec, buffers))
            self.texts = msg.get("texts", self.texts)
            self.alt, self.tag = msg["alt"], msg["tag"]
            if self.state is None or msg["state"]["epoch"] != self.state["epoch"]:
                self.tables.clear()
            self.state = msg["state"]
            self.drawn = msg["seq"]
        elif msg["type"] == "ahead":
            if msg["epoch"] != self.state["epoch"]:
                return
            if msg["part"] == 0:
                self.tables[msg["slider"]] = dict(
                    msg,
                    base={s["id"]: (s, self._arrays(s, buffers)) for s in msg["base"]},
                    entries=[None] * len(msg["values"]),
                )
            t = self.tables[msg["slider"]]
            for i, e in enumerate(msg["entries"]):
                if e is not None:
                    t["entries"][msg["first"] + i] = dict(
                        e, objects={s["id"]: (s, self._arrays(s, buffers)) for s in e["objects"]}
                    )

    def ack(self) -> None:
        """Say that the last frame is drawn (the kernel keeps only a few unacknowledged)."""
        self.view._sync._on_msg(self.view.image, {"type": "ack", "seq": self.drawn}, [])

    def draw_entry(self, slider_id: str, k: int) -> None:
        """What js/view.js's applyEntry does."""
        t = self.tables[slider_id]
        e = t["entries"][k]
        for oid, (b, b_arrays) in t["base"].items():
            o = self.objects.setdefault(oid, {"fields": {}, "arrays": {}})
            d, d_arrays = e["objects"].get(oid, ({}, {}))
            o["fields"].update({k: v for k, v in b.items() if k not in ("id", "arrays")})
            o["fields"].update({k: v for k, v in d.items() if k not in ("id", "arrays")})
            o["arrays"].update(b_arrays)
            o["arrays"].update(d_arrays)
        self.texts = e.get("texts", t["texts"])
        self.alt, self.tag = e["alt"], e["tag"]

    def shown(self) -> dict:
        """What is drawn: the visible objects' fields that show and their arrays."""
        out = {}
        for oid, o in self.objects.items():
            f = o["fields"]
            if f.get("visible") is False:
                continue
            out[oid] = (
                {k: f.get(k) for k in ("kind", "matrix", "color", "opacity", "lineWidth")},
                {n: None if a is None else a.tobytes() for n, a in o["arrays"].items()},
            )
        return out


def run_until_done(controls, limit: int = 10_000) -> None:
    """Make every table now (what the main loop does in slices once the controls rest)."""
    pc = controls._precompute
    for _ in range(limit):
        if pc._wanted() is None or pc.disabled:
            return
        pc._step()
    raise AssertionError("tables not done")


@pytest.fixture
def view():
    v = viz.View(size=SIZE, renderer="webgl")
    yield v
    v.close()


def _rig(view, **bind_kwargs):
    """Two bones turned by an angle slider and a count slider, a label, and a colour choice."""
    bones = view.add(viz.Bones([1.0, 0.5]))
    label = view.add(viz.Text(font_size=10))
    dots = view.add(viz.Trajectory())  # its line appears with the second point
    calls = []

    def pose(theta, n, color):
        calls.append((theta, n, color))
        bones.update(np.stack([rot_z(theta), rot_z(theta * n)]))
        bones.color = color
        label.update(f"θ = {np.degrees(theta):.0f}°, n = {n}")
        dots.update(np.array([[0.0, 0.0, 0.0], [1.0, n * 0.1, 0.0]])[: 1 + (theta > 0)])

    angle = viz.angle_slider("θ", value=0.0, min=-30.0, max=30.0)
    count = widgets.IntSlider(value=1, min=1, max=4, description="n")
    color = widgets.Dropdown(options=["#1f5fd6", "#d62728"], value="#1f5fd6", description="colour")
    controls = viz.bind(view, pose, precompute=True, theta=angle, n=count, color=color, **bind_kwargs)
    return controls, calls, angle, count, color


def test_every_entry_draws_what_the_kernel_draws_for_that_value(view):
    controls, _, angle, count, _ = _rig(view)
    page = Page(view)
    run_until_done(controls)
    assert set(page.tables) == {angle.model_id, count.model_id}
    for slider, name in ((angle, "theta"), (count, "n")):
        t = page.tables[slider.model_id]
        assert t["values"] == ahead.slider_values(slider)
        other = count if slider is angle else angle
        assert t["others"] == {other.model_id: other.value}
        for k in range(0, len(t["values"]), 7 if slider is angle else 1):
            page.draw_entry(slider.model_id, k)
            from_table = (page.shown(), page.texts, page.alt, page.tag["values"])
            page.ack()
            controls.set(**{name: t["values"][k]})  # the kernel's own frame for that value
            assert page.state["values"][slider.model_id] == t["values"][k]
            assert (page.shown(), page.texts, page.alt, page.tag["values"]) == from_table
        controls.set(**{name: t["values"][0] if slider is count else 0.0})  # back where the other table was made


def test_no_page_no_work(view):
    controls, calls, *_ = _rig(view)
    n = len(calls)
    controls._precompute._step()  # a page has not said hello: nothing would use a table
    assert len(calls) == n and controls._precompute.tables_sent == 0


def test_a_change_outside_the_controls_starts_a_new_epoch_and_tables_are_made_again(view):
    controls, _, angle, _, color = _rig(view)
    page = Page(view)
    run_until_done(controls)
    epoch = page.state["epoch"]
    view.pieces[0].color = "#2ca02c"  # a cell edits a piece: no table shows that
    view.update()
    assert page.state["epoch"] == epoch + 1 and page.state["values"] is None and not page.tables
    run_until_done(controls)
    assert page.tables[angle.model_id]["epoch"] == epoch + 1
    color.value = "#d62728"  # another control the page does not watch: a new epoch too
    assert page.state["epoch"] == epoch + 2 and page.state["values"] is not None and not page.tables


def test_moving_a_slider_keeps_its_own_table_and_remakes_the_others(view):
    controls, _, angle, count, _ = _rig(view)
    page = Page(view)
    run_until_done(controls)
    sent = controls._precompute.tables_sent
    angle.value = 20.0
    run_until_done(controls)
    assert controls._precompute.tables_sent == sent + 1  # only n's table was made again
    assert page.tables[count.model_id]["others"] == {angle.model_id: 20.0}
    assert page.tables[angle.model_id]["others"] == {count.model_id: 1}


def test_work_in_slices_is_dropped_when_the_controls_move(view, monkeypatch):
    controls, _, angle, count, _ = _rig(view)
    page = Page(view)
    monkeypatch.setattr(ahead, "SLICE_S", 0.0)  # one value per slice
    pc = controls._precompute
    pc._step()
    assert pc._job is not None and 0 < pc._job.i < len(pc._job.values)
    count.value = 3  # between slices
    assert pc._job is None
    run_until_done(controls)
    assert page.tables[angle.model_id]["others"] == {count.model_id: 3}


def test_after_each_slice_the_scene_is_where_the_controls_are(view):
    controls, _, angle, *_ = _rig(view)
    Page(view)
    before = view._sync.snapshot()
    frame = view.frame()
    run_until_done(controls)
    after = view._sync.snapshot()
    assert ahead._same_snapshot(before, after)
    assert np.array_equal(view.frame(), frame)
    assert not view._dirty


def test_an_update_that_is_not_a_function_of_its_controls_turns_precompute_off(view):
    bones = view.add(viz.Bones([1.0]))
    history = []

    def drift(theta):
        history.append(theta)  # the pose depends on every call so far
        bones.update(rot_z(sum(history))[None])

    controls = viz.bind(view, drift, precompute=True, theta=viz.angle_slider("θ", value=10.0))
    page = Page(view)
    with pytest.warns(RuntimeWarning, match="different scene for the same values"):
        run_until_done(controls)
    assert controls._precompute.disabled and not page.tables
    view.request_render()
    assert page.state["values"] is None  # what the kernel now shows went to the page, as a new epoch


def test_a_table_too_large_is_not_made(view, monkeypatch):
    controls, _, angle, count, _ = _rig(view)
    page = Page(view)
    monkeypatch.setattr(ahead, "MAX_BYTES", 1000)
    run_until_done(controls)
    assert angle.model_id not in page.tables
    assert any("would pass" in str(e[-1]) for e in controls._precompute.log)


def test_precompute_is_checked(view):
    with pytest.raises(TypeError, match="precompute must be True or False"):
        viz.bind(view, lambda theta: None, precompute="yes", theta=viz.angle_slider("θ"))
    plot = viz.PlotView()
    with pytest.raises(ValueError, match="PlotView bound beside them would lag"):
        viz.bind([view, plot], lambda theta: None, precompute=True, theta=viz.angle_slider("θ"))
    plot.close()
    image = viz.View(viz.Bones([1.0]), size=SIZE, renderer="image")
    c = viz.bind(image, lambda theta: None, precompute=True, theta=viz.angle_slider("θ"))
    assert c._precompute is None  # the kernel draws every frame of an image view: nothing to compute ahead
    image.close()


def test_slider_values_are_every_step():
    assert ahead.slider_values(widgets.IntSlider(min=2, max=11, step=3)) == [2, 5, 8, 11]
    assert ahead.slider_values(widgets.FloatSlider(min=0.0, max=1.0, step=0.25)) == [0.0, 0.25, 0.5, 0.75, 1.0]
    assert len(ahead.slider_values(viz.angle_slider("θ"))) == 361
    assert ahead.slider_values(widgets.FloatSlider(min=0.0, max=1.0, step=1e-4)) == []  # past MAX_VALUES


def test_the_views_of_one_controls_each_get_tables_and_one_sends_inputs():
    a, b = viz.View(size=SIZE, renderer="webgl"), viz.View(size=SIZE, renderer="webgl")
    try:
        ba, bb = a.add(viz.Bones([1.0])), b.add(viz.Bones([1.0]))

        def pose(theta):
            ba.update(rot_z(theta)[None])
            bb.update(rot_z(-theta)[None])

        slider = viz.angle_slider("θ", -10, 10, 0)
        controls = viz.bind([a, b], pose, precompute=True, theta=slider)
        pa, pb = Page(a), Page(b)
        run_until_done(controls)
        assert slider.model_id in pa.tables and slider.model_id in pb.tables
        assert a.image.send_inputs and not b.image.send_inputs
        pb.draw_entry(slider.model_id, 0)
        shown = pb.shown()
        slider.value = -10.0
        assert pb.shown() == shown
    finally:
        a.close()
        b.close()


def test_no_warning_for_a_pure_update(view):
    controls, *_ = _rig(view)
    Page(view)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        run_until_done(controls)
    assert controls._precompute.disabled is None


def test_values_from_a_page_with_the_table_are_drawn_once_they_rest(view, monkeypatch):
    """A value the page drew from its table reaches the kernel through ipywidgets (the slider's own sync, with
    the property lock held as when the page sets it): the kernel applies the last one when they rest, instead of
    sending a frame per value the page has drawn already; values set in the kernel draw at once."""
    controls, calls, angle, count, _ = _rig(view)
    page = Page(view)
    run_until_done(controls)
    later = []
    monkeypatch.setattr(controls._main.loop, "call_later", lambda delay, fn: later.append(fn) or _Timer())
    n, frames = len(calls), len(page.messages)
    for x in (5.0, 6.0, 7.0):
        angle.set_state({"value": x})  # what ipywidgets does with a value from the page
    assert len(calls) == n and len(page.messages) == frames  # nothing yet: the page shows these itself
    later[-1]()  # the values rest
    assert calls[-1][0] == pytest.approx(np.radians(7.0)) and page.tag["values"]["θ"] == 7.0
    angle.value = 8.0  # set in the kernel (a cell, a test): drawn at once
    assert page.tag["values"]["θ"] == 8.0
    count.set_state({"value": 3})  # the page had no table for these others: drawn at once
    assert page.tag["values"]["n"] == 3


class _Timer:
    def cancel(self):
        pass
