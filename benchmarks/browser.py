"""Frames a student sees: a real JupyterLab in headless Chromium, a steady drag, and what the page shows.

Run:  make benchmark   (or  .venv/bin/python benchmarks/browser.py [--seconds 5] [--json out.json] [case ...])

For each case the notebook is opened and run in Lab; once the kernel has made its tables of frames ahead
(``bind(precompute=True)``, coursekit.viz.ahead) the first slider next to its first 3D view is dragged steadily
back and forth about the middle of its track (36 pointer moves a second, as a hand gives, far enough that every
move passes a value) for a few seconds, and then the view itself (a camera drag). Measured in the page: the
frames the view shows per second beside the values the slider passed per second, and for each frame the latency
from the input it shows (the moment the slider's readout first showed that value, or the pointer move of a camera
drag) to the frame; in the kernel: its CPU time per frame shown; and the share of frames drawn from a mesh's
coarse copy (the page draws a mesh of more than 40k triangles coarse while the hand moves, whole once it rests).
Cases: notebooks 01, 03 and 07 (their first view) and one view of a 100k-triangle surface, each with coursekit's
two renderers, ``webgl`` (the page draws; the default) and ``image`` (JPEG frames from the kernel: the design
before), beside a plain pyvista + ``ipywidgets.Image`` notebook, the baseline, measured in the same run.

Goals (issue 13): with the webgl renderer the slider and camera drags of 01, 03 and 07 show >= 30 frames a
second, the median latency is <= 50 ms, and the last frame of each drag shows the last value. The script prints
medians and exits 1 if a goal is missed; the 100k surface is measured beside them (a stress case: its slider goes
to the kernel, whose round trip shows about 20 frames a second here whatever a frame carries) and a case of it
short of the goal is named, not failed. The machine is shared: the figures are noisy, compare them within one run.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import sys
import tempfile
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

import _lab  # noqa: E402  (the browser tests' harness: LabServer, LabPage)

MOVES_PER_S = 36
AMPLITUDE_PX = 60.0
GOAL_FPS = 30.0
GOAL_LATENCY_MS = 50.0
GOAL_CASES = ("01", "03", "07")  # the cases issue 13's goal names; the others are measured beside them
NOTEBOOKS = {
    "01": "01_euler_angles_gimbal_lock.ipynb",
    "03": "03_robot_arm_matrix_stack.ipynb",
    "07": "07_linear_blend_skinning.ipynb",
}


# The baseline: pyvista renders, the frame goes as JPEG into an ipywidgets.Image, the slider's callback hands the
# render to the main thread (else a subshell thread would render: black frames). Its title carries the value
# shown (set with the picture in one message), so the page can tell which input each frame shows (an Image with
# an empty description: ipywidgets' page code fails to draw an Image with a tooltip otherwise).
_BASELINE = """\
import asyncio, io
import ipywidgets as W
import pyvista as pv
import traitlets
from PIL import Image


class TaggedImage(W.Image):
    description = traitlets.Unicode("").tag(sync=True)


pv.global_theme.multi_samples = 0
plotter = pv.Plotter(off_screen=True, window_size=(600, 400))
plotter.set_background("white")
plotter.add_mesh(pv.Plane(center=(0, 0, -0.6), i_size=4, j_size=3), color="lightsteelblue")
actor = plotter.add_mesh(pv.Sphere(radius=0.5), color="tomato", smooth_shading=True)
plotter.camera_position = [(0, -5, 2), (0, 0, 0), (0, 0, 1)]


def frame():
    plotter.render()
    buf = io.BytesIO()
    Image.fromarray(plotter.screenshot(return_img=True)).save(buf, "JPEG", quality=85)
    return buf.getvalue()


view = TaggedImage(value=frame(), format="jpeg", width=600, height=400)
view.add_class("coursekit-view")
slider = W.FloatSlider(value=0.0, min=-1.2, max=1.2, step=0.01, description="x")
loop = asyncio.get_event_loop()
pending = []


def render():
    if not pending:  # a burst of slider changes: rendered once, at the last value
        return
    x = pending.pop()
    pending.clear()
    actor.position = (x, 0, 0)
    with view.hold_sync():
        view.tooltip = f"x {x:.2f}"
        view.value = frame()


def on_slider(change):
    pending.append(change["new"])
    loop.call_soon_threadsafe(render)


slider.observe(on_slider, names="value")
W.VBox([slider, view])
"""


# ----------------------------------------------------------------------------------------------------------
# In the page
# ----------------------------------------------------------------------------------------------------------

# Record, from now on: every readout the dragged slider shows (with its time), and every frame the view shows
# (its time and, for an <img>, its title; a drawn view keeps its own frame log).
_JS_RECORD = r"""
([view, handle]) => {
  const slider = handle.closest('.widget-slider');
  const readout = slider.querySelector('.widget-readout');
  const read = () => (readout.value !== undefined && readout.value !== '' ? readout.value : readout.textContent);
  window.__bench = {inputs: [[performance.now(), read()]], frames: [], from: view.__ck ? view.__ck.frames.length : 0,
                    label: (slider.querySelector('.widget-label') || {}).textContent || ''};
  if (window.__benchObs) window.__benchObs.forEach((o) => o.disconnect());
  const inputs = new MutationObserver(() => {
    const v = read(), last = window.__bench.inputs[window.__bench.inputs.length - 1];
    if (!last || last[1] !== v) window.__bench.inputs.push([performance.now(), v]);
  });
  inputs.observe(readout, {childList: true, characterData: true, subtree: true, attributes: true});
  const obs = [inputs];
  if (!view.__ck) {
    const frames = new MutationObserver((records) => {
      if (records.some((r) => r.attributeName === 'src'))
        window.__bench.frames.push({t: performance.now(), title: view.getAttribute('title') || ''});
    });
    frames.observe(view, {attributes: true, attributeFilter: ['src', 'title']});
    obs.push(frames);
  }
  window.__bench.longTasks = [0, 0];  // main-thread tasks over 50 ms: count, total ms
  try {
    const lt = new PerformanceObserver((list) => { for (const e of list.getEntries()) {
      window.__bench.longTasks[0]++; window.__bench.longTasks[1] += e.duration; } });
    lt.observe({entryTypes: ['longtask']});
    obs.push(lt);
  } catch (e) {}
  window.__benchObs = obs;
  return window.__bench.label;
}
"""

_JS_COLLECT = r"""
(view) => {
  const b = window.__bench;
  const frames = view.__ck ? view.__ck.frames.slice(b.from).map((f) => ({t: f.t, tag: f.tag, input: f.input,
                                                                       scene: f.scene, coarse: !!f.coarse}))
                           : b.frames;
  return {inputs: b.inputs, frames, now: performance.now(), busy: view.__ck ? view.__ck.busy() : null,
          longTasks: b.longTasks};
}
"""


def _number(text) -> float | None:
    if text is None:
        return None
    m = re.search(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", str(text).replace("\u2212", "-"))
    return float(m.group(0)) if m else None


def _shown_value(frame: dict, label: str) -> float | None:
    """The value of the dragged slider that a frame shows: a drawn view's tag, or an <img>'s title."""
    tag = frame.get("tag")
    if isinstance(tag, dict):
        values = tag.get("values") or {}
        if label in values:
            v = values[label]
            return float(v) if isinstance(v, (int, float)) else _number(v)
        return None
    title = frame.get("title") or ""
    m = re.search(re.escape(label) + r"\s+(-?\d+(?:\.\d+)?)", title.replace("\u2212", "-"))
    return float(m.group(1)) if m else None


def _kernel_cpu_s(server) -> float:
    total = 0.0
    for p in server.descendants():
        try:
            if any("ipykernel" in a for a in p.cmdline()):
                t = p.cpu_times()
                total += t.user + t.system
        except Exception:
            continue
    return total


# A hand's steady drag, played inside the page: pointer events at MOVES_PER_S a second on the page's own clock
# (as a mouse delivers them, whatever the test driver's speed), two sweeps back and forth, released between.
_JS_DRAG = r"""
async ([x0, y0, dx, dy, seconds, rate, xc, yc]) => {
  let captured = null;  // as the browser does during a drag: moves go to where the press was
  const fire = (type, x, y) => {
    const el = captured || document.elementFromPoint(x, y) || document.body;
    const init = {clientX: x, clientY: y, bubbles: true, cancelable: true, composed: true, view: window,
                  button: 0, buttons: type === 'pointerup' ? 0 : 1};
    el.dispatchEvent(new PointerEvent(type, {...init, pointerId: 1, pointerType: 'mouse', isPrimary: true}));
    el.dispatchEvent(new MouseEvent(type.replace('pointer', 'mouse'), init));  // then the mouse event, as a browser
    return el;
  };
  captured = fire('pointerdown', x0, y0);
  const t0 = performance.now();
  let moves = 0;
  await new Promise((resolve) => {
    const step = () => {
      const phase = (performance.now() - t0) / (seconds * 1000);
      if (phase >= 1) { resolve(); return; }
      const reach = Math.abs(((4 * phase + 0.5) % 2) - 1) * 2 - 1;
      fire('pointermove', xc + dx * reach, yc + dy * reach);
      moves++;
      setTimeout(step, Math.max(0, t0 + (moves * 1000) / rate - performance.now()));
    };
    step();
  });
  fire('pointermove', xc + 0.37 * dx, yc + 0.37 * dy);
  fire('pointerup', xc + 0.37 * dx, yc + 0.37 * dy);
  return {moves: moves + 1, seconds: (performance.now() - t0) / 1000};
}
"""


def _drag(
    page, x0: float, y0: float, seconds: float, dx: float, dy: float, centre: tuple[float, float] | None = None
) -> tuple[float, int]:
    """A steady back-and-forth drag pressed at (x0, y0), by ±(dx, dy) about ``centre`` (default the press point;
    see ``_JS_DRAG``); returns its length and its pointer moves."""
    xc, yc = centre if centre is not None else (x0, y0)
    r = page.evaluate(_JS_DRAG, [x0, y0, dx, dy, seconds, MOVES_PER_S, xc, yc])
    return r["seconds"], r["moves"]


def _stats(frames: list[dict], t_start: float, t_end: float, latencies: list[float]) -> dict:
    during = [f for f in frames if t_start <= f["t"] <= t_end]
    n = len(during)
    lat = sorted(latencies)
    return {
        "frames": n,
        # drawn from a mesh's coarse copy (a mesh over 40k triangles while the hand moves; js/view.js LOD_*)
        "coarse_share": round(sum(bool(f.get("coarse")) for f in during) / n, 2) if n else 0.0,
        "fps": round(n / ((t_end - t_start) / 1000.0), 1),
        "latency_median_ms": round(statistics.median(lat), 1) if lat else None,
        "latency_p95_ms": round(lat[min(len(lat) - 1, int(0.95 * len(lat)))], 1) if lat else None,
    }


_KERNEL_LOG = """
import json as _json, time as _time
from coursekit.viz.widgets import all_controls as _all
_c = [c for c in _all() if c.views and hasattr(c.views[0], "_sync")]
_now = _time.monotonic()
_out = {}
if _c:
    _arr = [t for t, _ in _c[0].arrivals if _now - t < WINDOW]
    _out["changes_per_s"] = round(len(_arr) / SECONDS, 1)
    _s = getattr(_c[0].views[0], "_sync", None)
    if _s is not None:
        _log = [e for e in _s.log if _now - e[0] < WINDOW]
        for _k in ("sent", "ack", "held"):
            _out[_k + "_per_s"] = round(len([e for e in _log if e[1] == _k]) / SECONDS, 1)
print(_json.dumps(_out))
"""


def _kernel_log(lp, seconds: float) -> dict:
    try:
        out = lp.kernel_execute(_KERNEL_LOG.replace("WINDOW", str(seconds + 2.5)).replace("SECONDS", str(seconds)))
        return json.loads(out.strip().splitlines()[-1])
    except Exception as exc:  # a notebook without bound controls
        return {"error": str(exc)[:200]}


_STEPS = """
import ipywidgets as _w
from coursekit.viz.widgets import all_controls as _all
_c = [c for c in _all() if c.views and hasattr(c.views[0], "_sync")]
_s = [w for w in _c[0].sliders.values() if isinstance(w, (_w.FloatSlider, _w.IntSlider))] if _c else []
print(int(round((_s[0].max - _s[0].min) / _s[0].step)) + 1 if _s else 0)
"""


def _slider_steps(lp) -> int:
    """How many values the dragged slider has (the first numeric slider of the notebook's first controls)."""
    try:
        return int(lp.kernel_execute(_STEPS).split()[-1]) or 361
    except Exception:  # a plain notebook without coursekit's controls (the baseline): its one slider
        return 361


def measure_slider(lp, server, seconds: float) -> dict:
    page = lp.page
    view = lp.views().nth(0)
    handle = lp.slider_handles_near(0).first
    handle.scroll_into_view_if_needed()
    view.scroll_into_view_if_needed()
    label = page.evaluate(_JS_RECORD, [view.element_handle(), handle.element_handle()]).strip()
    box = handle.bounding_box()
    x0, y0 = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    # about the middle of the track, far enough that every pointer move passes a value (a slider of few steps
    # moves its value only every few pixels), and never past the ends
    track = handle.evaluate(
        "(h) => { const t = h.closest('.noUi-target') || h.parentElement; const r = t.getBoundingClientRect();"
        " return {x: r.x, width: r.width}; }"
    )
    n_values = _slider_steps(lp)
    per_value = track["width"] / max(n_values - 1, 1)
    amplitude = min(max(AMPLITUDE_PX, 1.1 * per_value * MOVES_PER_S * seconds / 8.0), 0.45 * track["width"])
    centre = (track["x"] + track["width"] / 2, y0)
    cpu0 = _kernel_cpu_s(server)
    t_start = page.evaluate("() => performance.now()")
    duration, moves = _drag(page, x0, y0, seconds, amplitude, 0.0, centre)
    t_end = page.evaluate("() => performance.now()")
    lp.wait_src_settled(0, quiet_s=1.0, timeout_s=120)
    cpu1 = _kernel_cpu_s(server)
    data = view.evaluate(_JS_COLLECT)
    frames = [f for f in data["frames"] if f.get("scene", True)]
    inputs = [(t, _number(v)) for t, v in data["inputs"]]
    latencies = []
    for f in frames:
        v = _shown_value(f, label)
        if v is None:
            continue
        times = [t for t, x in inputs if x is not None and abs(x - v) < 1e-6 and t <= f["t"]]
        if times:
            latencies.append(f["t"] - times[-1])
    out = _stats(frames, t_start, t_end, latencies)
    # the most frames the drag can show: how often the slider's readout changed (a slider of few steps changes
    # its value only every few pixels)
    out["values_per_s"] = round(len([t for t, _ in inputs if t_start <= t <= t_end]) / ((t_end - t_start) / 1000.0), 1)
    out["kernel"] = _kernel_log(lp, seconds)
    out["drawn_ahead"] = view.evaluate("(v) => v.__ck && v.__ck.ahead ? v.__ck.ahead().drawn : 0")
    out["long_tasks"] = data.get("longTasks")
    if data.get("busy"):
        out["page_busy"] = {k: round(v, 1) for k, v in data["busy"].items()}
    final_input = inputs[-1][1] if inputs else None
    final_shown = _shown_value(frames[-1], label) if frames else None
    out.update(
        moves_per_s=round(moves / duration, 1),
        slider=label,
        amplitude_px=round(amplitude, 1),
        final_value=final_input,
        final_shown=final_shown,
        final_ok=final_input is not None and final_shown is not None and abs(final_input - final_shown) < 1e-6,
    )
    shown = len([f for f in frames if f["t"] >= t_start])
    out["kernel_cpu_ms_per_frame"] = round(1000 * (cpu1 - cpu0) / max(shown, 1), 1)
    return out


def measure_camera(lp, server, seconds: float) -> dict:
    page = lp.page
    view = lp.views().nth(0)
    view.scroll_into_view_if_needed()
    handle = lp.slider_handles_near(0).first
    page.evaluate(_JS_RECORD, [view.element_handle(), handle.element_handle()])
    box = view.bounding_box()
    x0, y0 = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    cpu0 = _kernel_cpu_s(server)
    t_start = page.evaluate("() => performance.now()")
    _drag(page, x0, y0, seconds, 0.25 * box["width"], 0.1 * box["height"])
    t_end = page.evaluate("() => performance.now()")
    lp.wait_src_settled(0, quiet_s=1.0, timeout_s=120)
    cpu1 = _kernel_cpu_s(server)
    data = view.evaluate(_JS_COLLECT)
    frames = data["frames"]
    latencies = [f["t"] - f["input"] for f in frames if f.get("input") is not None]
    out = _stats(frames, t_start, t_end, latencies)
    shown = len([f for f in frames if f["t"] >= t_start])
    out["kernel_cpu_ms_per_frame"] = round(1000 * (cpu1 - cpu0) / max(shown, 1), 1)
    return out


_AHEAD_PENDING = """
from coursekit.viz.widgets import all_controls as _all
_p = [c._precompute for c in _all() if getattr(c, "_precompute", None) is not None and not c._precompute.disabled]
print(sum(1 for p in _p if p._job is not None or p._wanted() is not None), sum(p.tables_sent for p in _p))
"""


def _wait_ahead(lp, timeout_s: float = 60.0) -> dict:
    """Wait until the kernel has made the tables of frames ahead (bind(precompute=True)), as a student reading the
    cell gives it time to; returns how many it made and how long that took."""
    import time

    t0 = time.monotonic()
    while True:
        pending, made = (int(x) for x in lp.kernel_execute(_AHEAD_PENDING).split()[-2:])
        if pending == 0 or time.monotonic() - t0 > timeout_s:
            break
        lp.page.wait_for_timeout(250)
    lp.page.wait_for_timeout(500)  # the last table's messages reach the page
    tables = lp.views().nth(0).evaluate("(v) => v.__ck && v.__ck.ahead ? v.__ck.ahead().tables : 0")
    return {"tables_made": made, "tables_in_page": tables, "wait_s": round(time.monotonic() - t0, 1)}


def run_case(chromium, server, path: str, seconds: float, camera: bool) -> dict:
    context = chromium.new_context(viewport={"width": 1280, "height": 1000})
    page = context.new_page()
    try:
        lp = _lab.LabPage(page, server, path)
        lp.open()
        cells = lp.run_all()
        errors = lp.errors(cells)
        if errors:
            raise RuntimeError(f"{path}: " + "\n".join(errors))
        lp.wait_widgets_rendered()
        lp.wait_src_settled(0, quiet_s=1.0, timeout_s=120)
        ahead = _wait_ahead(lp)
        result = {"slider": measure_slider(lp, server, seconds)}
        result["slider"]["ahead"] = ahead
        if camera:
            result["camera"] = measure_camera(lp, server, seconds)
        return result
    finally:
        context.close()
        server.shutdown_kernels()


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seconds", type=float, default=5.0, help="length of each drag (default 5 s)")
    parser.add_argument("--json", type=Path, help="write every figure here")
    parser.add_argument(
        "--comms",
        default="perComm",
        choices=_lab.COMMS_MODES,
        help="JupyterLab's commsOverSubshells for the run (default perComm)",
    )
    parser.add_argument(
        "--renderers", default="webgl,image", help="which of coursekit's renderers to measure (default webgl,image)"
    )
    parser.add_argument("cases", nargs="*", help="of 01 03 07 100k baseline (default: all)")
    args = parser.parse_args(argv)
    reason = _lab.browser_unavailable_reason()
    if reason:
        print(f"benchmarks/browser.py: skipped: {reason}")
        return 0
    from playwright.sync_api import sync_playwright

    wanted = args.cases or ["01", "03", "07", "100k", "baseline"]
    results: dict = {}
    with tempfile.TemporaryDirectory(prefix="coursekit-browser-bench-") as tmp:
        tmp = Path(tmp)
        root = tmp / "course"
        _lab.copy_notebooks(ROOT / "notebooks", root / "notebooks")
        nbformat.write(_lab.code_notebook(_lab.LARGE_MESH), root / "mesh_100k.ipynb")
        nbformat.write(_lab.code_notebook(_BASELINE), root / "baseline.ipynb")
        paths = {k: f"notebooks/{v}" for k, v in NOTEBOOKS.items()} | {"100k": "mesh_100k.ipynb"}
        with sync_playwright() as p:
            chromium = _lab.launch_chromium(p)
            try:
                for renderer in [r for r in ("webgl", "image") if r in args.renderers.split(",")]:
                    cases = [c for c in wanted if c in paths]
                    if renderer == "image" and "baseline" in wanted:
                        cases.append("baseline")  # measured beside the old design, in the same server
                    if not cases:
                        continue
                    os.environ["COURSEKIT_VIEW_RENDERER"] = renderer  # the kernels inherit it
                    server = _lab.LabServer(root, tmp / f"home-{renderer}", comms=args.comms)
                    server.start()
                    try:
                        for case in cases:
                            path = "baseline.ipynb" if case == "baseline" else paths[case]
                            key = "baseline" if case == "baseline" else f"{case}/{renderer}"
                            print(f"==> {key}: {path}", flush=True)
                            try:
                                results[key] = run_case(chromium, server, path, args.seconds, camera=case != "baseline")
                            except Exception as exc:  # one broken case must not hide the others' figures
                                results[key] = {"error": f"{type(exc).__name__}: {str(exc)[:500]}"}
                            print("    ", json.dumps(results[key]), flush=True)
                    finally:
                        server.stop()
                        os.environ.pop("COURSEKIT_VIEW_RENDERER", None)
            finally:
                chromium.close()
    return report(results, args.json)


def report(results: dict, json_path: Path | None) -> int:
    print()
    print("Frames a student sees (real JupyterLab, headless Chromium, 36 pointer moves/s; medians, busy machine)")
    head = (
        f"{'case':<16} {'drag':<7} {'fps (of values/s)':<12} {'latency ms (median / p95)':>27} "
        f"{'kernel CPU ms/frame':>20} {'last value shown':>17} {'coarse':>7}"
    )
    print(head)
    print("-" * len(head))
    ok = True
    short = []  # drags of the other cases short of the goal
    for key, r in results.items():
        if "error" in r:
            print(f"{key:<16} error: {r['error']}")
            ok = ok and not key.endswith("/webgl")
            continue
        for drag in ("slider", "camera"):
            if drag not in r:
                continue
            m = r[drag]
            lat = (
                f"{m['latency_median_ms']:.0f} / {m['latency_p95_ms']:.0f}"
                if m["latency_median_ms"] is not None
                else "n/a"
            )
            final = (
                ""
                if drag == "camera"
                else ("yes" if m.get("final_ok") else f"NO ({m.get('final_shown')} for {m.get('final_value')})")
            )
            values = f" of {m['values_per_s']:.0f}" if drag == "slider" and m.get("values_per_s") is not None else ""
            print(
                f"{key:<16} {drag:<7} {m['fps']:>6.1f}{values:<6} {lat:>21} {m['kernel_cpu_ms_per_frame']:>20.1f} "
                f"{final:>17} {100 * m.get('coarse_share', 0):>6.0f}%"
            )
            if key.endswith("/webgl"):
                goal = m["fps"] >= GOAL_FPS and (m["latency_median_ms"] or 1e9) <= GOAL_LATENCY_MS
                if drag == "slider":
                    goal = goal and m.get("final_ok")
                if key.split("/")[0] in GOAL_CASES:
                    ok = ok and bool(goal)
                elif not goal:
                    short.append(f"{key} {drag}")
    base = results.get("baseline", {}).get("slider", {}).get("fps")
    if base:
        print()
        for key, r in results.items():
            if key != "baseline" and "slider" in r:
                print(f"{key:<16} slider fps / baseline's: {r['slider']['fps'] / base:.1f}x")
    print()
    print(
        f"goals (webgl, {' '.join(GOAL_CASES)}): >= {GOAL_FPS:.0f} fps, median latency <= {GOAL_LATENCY_MS:.0f} ms, "
        "last value shown: " + ("met" if ok else "MISSED")
    )
    if short:
        print("short of the goal, beside it: " + ", ".join(short))
    if json_path:
        json_path.write_text(json.dumps(results, indent=1))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
