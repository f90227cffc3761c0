"""Real-browser tests: every course notebook, run in a live JupyterLab driven by headless Chromium.

What only a real browser shows: with JupyterLab's setting commsOverSubshells on a subshell mode
(``perCommTarget``, Lab 4.6's default, or ``perComm``) ipykernel 7 delivers widget messages, and so every slider
callback, on a kernel *subshell thread*; a view that renders with VTK on that thread gets black or noise frames
with no error (nbval and nbconvert never show this). Lab 4.7's default (``disabled``) runs them on the main shell.
Students have both, so no test here relies on Lab's default: each server is started with the mode it tests, and
the thread-sensitive checks run under a subshell mode and under ``disabled``.

For each notebook in notebooks/ these tests run all cells in Lab, check that no cell shows an error, check that
each 3D view (``img.coursekit-view``) shows a plausible frame, drag the slider next to it, and check that a new,
different, plausible frame arrives. Lab is started with `make lab`'s own arguments (scripts/lab.py) on a copy of
the course tree (notebooks/ and exercises/), so the tests also prove where `make lab` lands and that 00's links
to the exercises open them.

Run:  .venv/bin/pytest -m browser tests/test_browser.py
Needs Debian's chromium (apt-get install -y chromium) and the playwright package; without them the browser
tests skip, except under CI=true where they fail.  Screenshots: test-artifacts/browser/<notebook>/.

The harness tests itself on notebooks it generates (``DEMO_*``): a correct view (renders on the main thread)
must pass, and the same view rendering on the callback thread must be caught under a subshell mode.
"""

from __future__ import annotations

import json
import os
import sys
import urllib.parse
from pathlib import Path

import _lab
import nbformat
import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[1]
NOTEBOOKS = Path(os.environ.get("COURSEKIT_NOTEBOOKS_DIR", REPO / "notebooks"))  # override: try other notebooks
EXERCISES = REPO / "exercises"
sys.path.insert(0, str(REPO / "scripts"))
from lab import START_NOTEBOOK, lab_arguments  # noqa: E402  (make lab's own arguments)

# The comms modes every course notebook runs under: the two defaults students have, perCommTarget (Lab 4.6: widget
# callbacks on a subshell thread, the trap) and disabled (Lab 4.7: the main shell). The harness's own demos run
# under all three modes Lab offers, and a course notebook under perComm too (the URL-prefix test). perComm gives
# every comm a subshell of its own, with its own zmq sockets: ipykernel 7.4 then runs out of sockets (zmq's
# default limit of 1023) at about 250 comms, and later widgets stop answering; notebook 12 has about 370 comms
# (every slider is three: itself, its layout, its style), so under perComm its second half would not respond.
COMMS_TESTED = ("perCommTarget", "disabled")
ARTIFACTS = REPO / "test-artifacts" / "browser"
NOTEBOOK_GLOB = "[0-9][0-9]_*.ipynb"
# Notebooks that have no 3D view: only "all cells run without error" is checked.  A notebook can also say so
# itself with metadata {"coursekit": {"expect_view": false}}.
NOTEBOOKS_WITHOUT_VIEW = {"00_start_here.ipynb"}
PREFIX = "/user/student/"  # as JupyterHub serves a user's server

COURSE_NOTEBOOKS = sorted(p.name for p in NOTEBOOKS.glob(NOTEBOOK_GLOB))

# ----------------------------------------------------------------------------------------------------------
# The harness's own demo notebooks: an ipywidgets.Image with class coursekit-view showing a pyvista frame of a
# sphere whose x position follows a FloatSlider.  DEMO_GOOD hands rendering to the main thread's event loop;
# DEMO_BROKEN renders in the observer, i.e. on the comm's subshell thread.
# ----------------------------------------------------------------------------------------------------------
DEMO_GOOD = "_harness_demo.ipynb"
DEMO_BROKEN = "_harness_demo_callback_thread.ipynb"
# _lab.LARGE_MESH, a 100k-triangle surface and a slider, flat and smooth-shaded
LARGE_MESHES = {
    "flat": ("_large_mesh.ipynb", _lab.LARGE_MESH),
    "smooth": (
        "_large_mesh_smooth.ipynb",
        _lab.LARGE_MESH.replace('color="#d8c3a5")', 'color="#d8c3a5", smooth=True)'),
    ),
}
assert LARGE_MESHES["smooth"][1] != _lab.LARGE_MESH, "the smooth variant must differ"

_DEMO_SETUP = """\
import os, sys
os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
# The kernel must be the project's interpreter, with coursekit importable.
assert sys.prefix == {prefix!r}, sys.prefix
import coursekit
print("kernel:", sys.executable)
"""

_DEMO_VIEW = """\
import asyncio, io, threading
import ipywidgets as W
import pyvista as pv
from PIL import Image

pv.OFF_SCREEN = True
pv.global_theme.multi_samples = 0
plotter = pv.Plotter(off_screen=True, window_size=(480, 320))
plotter.set_background("white")
plotter.add_mesh(pv.Plane(center=(0, 0, -0.6), i_size=4, j_size=3), color="lightsteelblue")
actor = plotter.add_mesh(pv.Sphere(radius=0.5), color="tomato", smooth_shading=True)
plotter.camera_position = [(0, -5, 2), (0, 0, 0), (0, 0, 1)]

def frame():
    plotter.render()  # screenshot() alone would return the previous frame
    buf = io.BytesIO()
    Image.fromarray(plotter.screenshot(return_img=True)).save(buf, "JPEG", quality=85)
    return buf.getvalue()

view = W.Image(value=frame(), format="jpeg", width=480, height=320)
view.add_class("coursekit-view")
slider = W.FloatSlider(value=0.0, min=-1.2, max=1.2, step=0.01, description="x")
threads = W.Label("callback thread: (slider not moved yet)")
threads.add_class("coursekit-demo-threads")

def update(x):
    actor.position = (x, 0, 0)
    view.value = frame()
    threads.value = (f"callback thread: {{cb}}; rendered on: {{threading.current_thread().name}}")

{observer}
W.VBox([slider, view, threads])
"""

_OBSERVER_GOOD = """\
loop = asyncio.get_event_loop()  # captured on the main thread

def on_slider(change):
    global cb
    cb = threading.current_thread().name
    loop.call_soon_threadsafe(update, change["new"])  # render on the thread that owns the GL context

slider.observe(on_slider, names="value")"""

_OBSERVER_BROKEN = """\
def on_slider(change):
    global cb
    cb = threading.current_thread().name
    update(change["new"])  # WRONG on purpose: renders on the comm's subshell thread

slider.observe(on_slider, names="value")"""


def demo_notebook(broken: bool) -> nbformat.NotebookNode:
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3 (ipykernel)", "language": "python"}
    nb.metadata["language_info"] = {"name": "python"}
    nb.cells = [
        nbformat.v4.new_markdown_cell("# Harness demo: a pyvista frame in an ipywidgets.Image"),
        nbformat.v4.new_code_cell(_DEMO_SETUP.format(prefix=sys.prefix)),
        nbformat.v4.new_code_cell(_DEMO_VIEW.format(observer=_OBSERVER_BROKEN if broken else _OBSERVER_GOOD)),
        nbformat.v4.new_code_cell('print("after the view")'),
    ]
    return nb


def expects_view(path: Path) -> bool:
    meta = nbformat.read(path, as_version=4).metadata.get("coursekit", {})
    if "expect_view" in meta:
        return bool(meta["expect_view"])
    return path.name not in NOTEBOOKS_WITHOUT_VIEW


# ----------------------------------------------------------------------------------------------------------
# Fixtures
# ----------------------------------------------------------------------------------------------------------
def _require_browser():
    reason = _lab.browser_unavailable_reason()
    if reason is not None:
        _lab.skip_or_fail(f"browser tests cannot run: {reason}")


def _serve(tmp_path_factory, base_url, comms):
    """A JupyterLab started as `make lab` starts it, on a copy of the course tree (notebooks/, exercises/, and
    the harness's demos at the top), in comms mode ``comms``."""
    _require_browser()
    tag = ("prefix-" if base_url != "/" else "") + comms
    root = tmp_path_factory.mktemp(f"lab-{tag}-course")
    _lab.copy_notebooks(NOTEBOOKS, root / "notebooks", NOTEBOOK_GLOB)
    _lab.copy_notebooks(EXERCISES, root / "exercises")
    for name, broken in ((DEMO_GOOD, False), (DEMO_BROKEN, True)):
        nbformat.write(demo_notebook(broken), root / name)
    for name, source in LARGE_MESHES.values():
        nbformat.write(_lab.code_notebook(source), root / name)
    server = _lab.LabServer(
        root, tmp_path_factory.mktemp(f"lab-{tag}-home"), comms=comms, base_url=base_url, extra_args=lab_arguments(root)
    )
    with server.running(ARTIFACTS / f"jupyterlab-{tag}.log"):
        yield server


@pytest.fixture(scope="session")
def lab(request, tmp_path_factory):
    """JupyterLab at / in the comms mode the test asks for (indirect parametrization), else ``perComm``."""
    yield from _serve(tmp_path_factory, "/", getattr(request, "param", "perComm"))


@pytest.fixture(scope="session")
def lab_prefix(tmp_path_factory):
    """The same under JupyterHub's kind of URL prefix /user/student/, comms on subshells."""
    yield from _serve(tmp_path_factory, PREFIX, "perComm")


def _page(chromium, server):
    context = chromium.new_context(viewport={"width": 1280, "height": 1000})
    page = context.new_page()
    try:
        yield page
    finally:
        context.close()
        server.shutdown_kernels()  # free the cores for the next notebook


@pytest.fixture
def page(chromium, lab):
    yield from _page(chromium, lab)


@pytest.fixture
def page_prefix(chromium, lab_prefix):
    yield from _page(chromium, lab_prefix)


# ----------------------------------------------------------------------------------------------------------
# Frame checks on synthetic images (no browser): the plausibility test must be able to fail
# ----------------------------------------------------------------------------------------------------------
def _scene(h=120, w=180, cx=90.0, bg=(255, 255, 255)):
    """A rendered-looking frame: plain background, a shaded disc on a ground band."""
    yy, xx = np.mgrid[0:h, 0:w].astype(float)
    img = np.empty((h, w, 3))
    img[:] = bg
    ground = yy > 0.7 * h
    img[ground & (xx > 0.2 * w) & (xx < 0.8 * w)] = (176, 196, 222)
    r2 = (xx - cx) ** 2 + (yy - 0.5 * h) ** 2
    disc = r2 < (0.2 * h) ** 2
    shade = 1.0 - 0.5 * np.sqrt(r2 / (0.2 * h) ** 2)
    img[disc] = np.array([255, 99, 71]) * shade[disc, None]
    return img.clip(0, 255).astype(np.uint8)


def test_frame_check_accepts_rendered_scenes(rng):
    assert _lab.frame_problems(_scene()) == []
    assert _lab.frame_problems(_scene(bg=(76, 76, 76))) == []  # pyvista's default dark-grey background
    noisy = (_scene().astype(float) + rng.normal(0, 3, (120, 180, 3))).clip(0, 255).astype(np.uint8)
    assert _lab.frame_problems(noisy) == []  # JPEG-like small noise is fine


@pytest.mark.parametrize(
    "kind, reason",
    [
        ("black", "black"),
        ("nearly_black", "black"),
        ("uniform", "uniform"),
        ("noise", "noise"),
        ("hstripes", "noise"),
        ("vstripes", "noise"),
        ("background_only", "uniform"),
        ("speckled_background", "empty"),
        ("black_with_stripe_rows", "noise"),
    ],
)
def test_frame_check_rejects(kind, reason, rng):
    h, w = 120, 180
    if kind == "black":
        img = np.zeros((h, w, 3), np.uint8)
    elif kind == "nearly_black":
        img = rng.integers(0, 6, (h, w, 3)).astype(np.uint8)
    elif kind == "uniform":
        img = np.full((h, w, 3), 128, np.uint8)
    elif kind == "noise":
        img = rng.integers(0, 256, (h, w, 3)).astype(np.uint8)
    elif kind == "hstripes":
        img = np.repeat(rng.integers(0, 256, (h, 1, 3)), w, axis=1).astype(np.uint8)
    elif kind == "vstripes":
        img = np.repeat(rng.integers(0, 256, (1, w, 3)), h, axis=0).astype(np.uint8)
    elif kind == "background_only":
        img = np.full((h, w, 3), 255, np.uint8)
    elif kind == "speckled_background":  # a few isolated specks on a white background: no object
        img = np.full((h, w, 3), 255, np.uint8)
        img[rng.integers(0, h, 20), rng.integers(0, w, 20)] = 0
    else:  # what a GL context used from the wrong thread gave here: black, a few rows of pixel noise
        img = np.zeros((h, w, 3), np.uint8)
        img[:6] = rng.integers(0, 256, (6, w, 3))
    problems = _lab.frame_problems(img)
    assert any(p.startswith(reason) for p in problems), problems


def test_frame_check_accepts_wireframe_scene():
    img = _scene()
    img[84:, 36:144:6] = 0  # mesh edges drawn every 6 px over the ground band
    img[84::6, 36:144] = 0
    assert _lab.frame_problems(img) == []


DATA = Path(__file__).parent / "data"


def test_frame_check_on_frames_captured_in_lab():
    """Frames the demo view produced in JupyterLab: rendered on the main thread (good) and on the comm's
    subshell thread (black with stripes of noise: the trap this harness exists for)."""
    good = _lab.decode_image((DATA / "frame_rendered_on_main_thread.jpg").read_bytes())
    bad = _lab.decode_image((DATA / "frame_rendered_on_subshell.jpg").read_bytes())
    assert _lab.frame_problems(good) == []
    assert any(p.startswith("noise") for p in _lab.frame_problems(bad))
    assert _lab.frame_change_problems(good, bad)[0].startswith("black")
    assert _lab.frame_change_problems(good, _scene(h=320, w=480)) == []


def test_frames_differ():
    a, b = _scene(cx=90.0), _scene(cx=110.0)
    assert _lab.frames_differ(a, b)[0]
    assert not _lab.frames_differ(a, a.copy())[0]
    assert _lab.frames_differ(a, a[:, :-1])[0]


def test_frame_stats_rejects_bad_shape():
    with pytest.raises(ValueError, match="frame must be"):
        _lab.frame_stats(np.zeros((4, 4)))


# ----------------------------------------------------------------------------------------------------------
# Browser tests
# ----------------------------------------------------------------------------------------------------------
def _on_lab(modes):
    """Parametrize a browser test over the comms modes ``modes`` (one Lab server per mode, shared)."""
    return pytest.mark.parametrize("lab", modes, indirect=True, ids=[f"comms={m}" for m in modes])


@pytest.mark.browser
@_on_lab(_lab.COMMS_MODES)
def test_lab_setup(lab):
    """The server runs the project's interpreter, and Lab applies the comms mode the test set (not a default)."""
    spec = lab.api("GET", "api/kernelspecs")["kernelspecs"]["python3"]["spec"]
    assert spec["argv"][0] == sys.executable
    assert lab.comms_in_force() == lab.comms


def _demo_threads(page) -> tuple[str, str]:
    label = page.locator(".coursekit-demo-threads").inner_text()
    cb, rendered = (part.split(":", 1)[1].strip() for part in label.split(";"))
    return cb, rendered


@pytest.mark.browser
@_on_lab(_lab.COMMS_MODES)
def test_harness_demo_notebook(page, lab):
    """The stack works end to end on the harness's own notebook in every comms mode; the slider callback ran on a
    subshell thread exactly when the mode says so, and the frame was rendered on the main thread."""
    report = _lab.exercise_notebook(
        page, lab, DEMO_GOOD, expect_view=True, artifacts=ARTIFACTS / f"demo-{lab.comms}", mouse=False
    )
    assert report["n_dragged"] == 1
    cb, rendered = _demo_threads(page)
    if lab.comms in _lab.COMMS_ON_SUBSHELLS:
        assert cb != "MainThread", f"comms={lab.comms}, yet the slider callback ran on the main thread"
    else:
        assert cb == "MainThread", f"comms={lab.comms}, yet the slider callback ran on {cb}"
    assert rendered == "MainThread", (cb, rendered)


@pytest.mark.browser
@_on_lab(_lab.COMMS_ON_SUBSHELLS)
def test_harness_detects_callback_thread_rendering(page, lab):
    """The same view rendering on the comm's subshell thread must be flagged (black or noise frames)."""
    # Black/noise frames, or none at all if the broken context hangs or kills the render: either is caught.
    caught = r"after moving the slider .* is implausible|showed no new frame"
    with pytest.raises(AssertionError, match=caught) as info:
        _lab.exercise_notebook(
            page, lab, DEMO_BROKEN, expect_view=True, artifacts=ARTIFACTS / f"demo-broken-{lab.comms}", mouse=False
        )
    print(info.value)


@pytest.mark.browser
@_on_lab(["disabled"])
def test_main_shell_comms_hide_the_callback_thread_trap(page, lab):
    """Why both modes are tested: with comms on the main shell, the broken demo's callback runs on the main thread
    and its frames are fine, so a suite run only there could never catch the trap."""
    report = _lab.exercise_notebook(
        page, lab, DEMO_BROKEN, expect_view=True, artifacts=ARTIFACTS / "demo-broken-disabled", mouse=False
    )
    assert report["n_dragged"] == 1
    assert _demo_threads(page) == ("MainThread", "MainThread")


AXE = REPO / "node_modules" / "axe-core" / "axe.min.js"  # npm axe-core@4, locked in package-lock.json


@pytest.mark.browser
@_on_lab(COMMS_TESTED)
@pytest.mark.parametrize("notebook", COURSE_NOTEBOOKS)
def test_notebook_in_lab(notebook, page, lab):
    """Every notebook runs in Lab, its views draw and follow their sliders and the mouse; and (once, under
    perComm) axe-core finds no critical or serious accessibility violation in the notebook's outputs."""
    artifacts = ARTIFACTS / f"{Path(notebook).stem}-{lab.comms}"
    _lab.exercise_notebook(
        page, lab, f"notebooks/{notebook}", expect_view=expects_view(NOTEBOOKS / notebook), artifacts=artifacts
    )
    if lab.comms == "perComm":  # the same page, after its views and sliders were used
        _check_accessibility(page, notebook, artifacts)


def _check_accessibility(page, notebook, artifacts):
    if not AXE.is_file():
        _lab.skip_or_fail(f"axe-core is not installed at {AXE} (make test runs `npm ci`)")
    page.wait_for_timeout(300)  # the control names are given on the next animation frame after a change
    page.add_script_tag(path=str(AXE))
    result = page.evaluate(
        """async () => {
             const r = await axe.run({include: [['.jp-OutputArea-output']]},
                                     {resultTypes: ['violations']});
             return r.violations.map((v) => ({id: v.id, impact: v.impact, help: v.help,
                                             nodes: v.nodes.map((n) => n.target.join(' ') + ': ' + n.failureSummary)}));
           }"""
    )
    (artifacts / "axe.json").write_text(json.dumps(result, indent=1))
    bad = [v for v in result if v["impact"] in ("critical", "serious")]
    assert not bad, f"{notebook}: axe-core finds {len(bad)} critical/serious violation(s):\n" + "\n".join(
        f"- {v['impact']} {v['id']}: {v['help']} ({len(v['nodes'])} nodes, e.g. {v['nodes'][0][:300]})" for v in bad
    )


def _degrees(readout: str) -> float:
    return float(readout.replace("\u2212", "-").replace("°", "").strip())


@pytest.mark.browser
@_on_lab(COMMS_TESTED)
def test_last_frame_shows_the_last_value(page, lab):
    """A steady drag of a slider, back and forth, released at some value: once the view settles it shows that value
    (the frame's own record of the values it was drawn with), and what it shows is the kernel's scene at that value
    (the page's checksum of its arrays is the kernel's, and re-applying the controls changes nothing)."""
    lp = _lab.LabPage(page, lab, "notebooks/01_euler_angles_gimbal_lock.ipynb")
    lp.open()
    assert not lp.errors(lp.run_all())
    lp.wait_widgets_rendered()
    handle = lp.slider_handles_near(0).first
    handle.scroll_into_view_if_needed()
    box = handle.bounding_box()
    x0, y0 = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    m = page.mouse
    m.move(x0, y0)
    m.down()
    for k in range(60):  # ~2 s at 30 moves a second, two sweeps
        m.move(x0 + 50 * np.sin(k / 60 * 4 * np.pi), y0)
        page.wait_for_timeout(33)
    m.move(x0 + 23, y0)
    m.up()
    lp.wait_src_settled(0, quiet_s=1.5, timeout_s=60)
    readout = _degrees(lp.slider_readout(handle))
    state = lp.view_state(0)
    assert state["tag"]["values"]["θ1 twist"] == pytest.approx(readout), (readout, state["tag"])
    assert f"θ1 twist {readout:g}°" in state["alt"], state["alt"]
    k = json.loads(
        lp.kernel_execute(
            "import json as _j\n"
            "_v = bone_controls.view\n"
            "_before = _v._sync.digest()\n"
            "bone_controls.apply()\n"
            "print(_j.dumps({'value': bone_controls.sliders['theta1'].value, 'digest': _before,"
            " 'again': _v._sync.digest()}))"
        )
        .strip()
        .splitlines()[-1]
    )
    assert k["value"] == pytest.approx(readout), (k, readout)
    assert state["digest"] == k["digest"] == k["again"], (state["digest"], k)


_AHEAD_PENDING = (
    "p = bone_controls._precompute\n"
    "print(int(p._job is not None or p._wanted() is not None), p.tables_sent, p.disabled is None)"
)


@pytest.mark.browser
@_on_lab(COMMS_TESTED)
def test_a_drag_drawn_ahead_shows_the_kernels_scene_at_every_value(page, lab):
    """Notebook 01 binds its first view with precompute=True: once the controls rest, the page holds a table per
    slider and draws a drag of θ1 from it, without a round trip; every frame it draws so is the kernel's own scene
    at that value (the page's checksum of its arrays is the kernel's after the kernel is set to the value), and
    the drag ends on the kernel's frame of the last value."""
    lp = _lab.LabPage(page, lab, "notebooks/01_euler_angles_gimbal_lock.ipynb")
    lp.open()
    assert not lp.errors(lp.run_all())
    lp.wait_widgets_rendered()
    view = lp.views().nth(0)
    for _ in range(240):
        pending, made, enabled = lp.kernel_execute(_AHEAD_PENDING).split()[-3:]
        if pending == "0":
            break
        page.wait_for_timeout(250)
    assert pending == "0" and enabled == "True", (pending, made, enabled)
    assert int(made) == 4  # θ1, θ2, θ3 and L
    page.wait_for_function("(v) => v.__ck.ahead().tables === 4", arg=view.element_handle(), timeout=30_000)
    # every 45th value of θ1, drawn from the table in the page
    theta1 = lp.kernel_execute("print(bone_controls.sliders['theta1'].model_id)").split()[-1]
    seen = {}
    for x in [-180.0, -135.0, -90.0, -45.0, 0.0, 45.0, 90.0, 135.0, 180.0]:
        s = view.evaluate(
            "(v, [id, x]) => { const ok = v.__ck.drawAhead({[id]: x}); const st = v.__ck.state();"
            " return {ok, fromTable: v.__ck.ahead().fromTable, value: v.__ck.copy.store.tag.values['θ1 twist'],"
            " digest: st.digest, alt: v.__ck.copy.store.alt}; }",
            [theta1, x],
        )
        assert s["ok"] and s["fromTable"] and s["value"] == x, (x, s)
        seen[x] = s
    code = (
        "import json as _j\n_v = bone_controls.view\n_out = []\n"
        f"for _x in {sorted(seen)!r}:\n"
        "    bone_controls.set(theta1=_x)\n"
        "    _out.append([_x, _v._sync.digest(_v._sync.snapshot()), _v.alt_text()])\n"
        "bone_controls.set(theta1=30.0)\n"
        "print(_j.dumps(_out))"
    )
    kernel = json.loads(lp.kernel_execute(code).strip().splitlines()[-1])
    for x, digest, alt in kernel:
        assert seen[x]["digest"] == digest, f"θ1 = {x}: the table's frame is not the kernel's scene"
        assert seen[x]["alt"] == alt, (seen[x]["alt"], alt)
    lp.wait_src_settled(0, quiet_s=1.0, timeout_s=60)
    # a real drag: drawn from the table as the slider moves, and ending on the kernel's frame of the last value
    handle = lp.slider_handles_near(0).first
    handle.scroll_into_view_if_needed()
    box = handle.bounding_box()
    x0, y0 = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    drawn0 = view.evaluate("(v) => v.__ck.ahead().drawn")
    m = page.mouse
    m.move(x0, y0)
    m.down()
    for k in range(40):
        m.move(x0 + 45 * np.sin(k / 40 * 2 * np.pi), y0)
        page.wait_for_timeout(20)
    m.move(x0 + 17, y0)
    m.up()
    lp.wait_src_settled(0, quiet_s=1.5, timeout_s=60)
    drawn = view.evaluate("(v) => v.__ck.ahead().drawn") - drawn0
    assert drawn >= 5, f"only {drawn} frames of the drag were drawn from the table"
    readout = _degrees(lp.slider_readout(handle))
    state = lp.view_state(0)
    assert state["tag"]["values"]["θ1 twist"] == pytest.approx(readout), (readout, state["tag"])
    k = json.loads(
        lp.kernel_execute(
            "import json as _j\n_v = bone_controls.view\n"
            "print(_j.dumps({'value': bone_controls.sliders['theta1'].value, 'digest': _v._sync.digest()}))"
        )
        .strip()
        .splitlines()[-1]
    )
    assert k["value"] == pytest.approx(readout) and state["digest"] == k["digest"], (k, readout, state["digest"])


def _first_view_settled(page, lab, path):
    """Open ``path`` in Lab, run it (no errors), and wait until its first view has drawn and rests."""
    lp = _lab.LabPage(page, lab, path)
    lp.open()
    assert not lp.errors(lp.run_all())
    lp.wait_widgets_rendered()
    lp.wait_src_settled(0, quiet_s=1.0, timeout_s=60)
    view = lp.views().nth(0)
    view.scroll_into_view_if_needed()
    return lp, view


# In the page: each lines object of the first view drawn alone, with the page's flat segments and with three.js's
# instanced LineSegmentsGeometry (maxFlatSegments = 0), read back; the pixels that differ, and how far each lies
# from the nearest segment end on screen.
_JS_LINES_FLAT_VS_INSTANCED = """(v) => {
  const c = v.__ck.copy;
  const gl = c.renderer.getContext();
  const W = gl.drawingBufferWidth, H = gl.drawingBufferHeight;
  const things = [...c.things.entries()];
  const resync = (limit) => {
    c.maxFlatSegments = limit;
    for (const [, t] of things) { t.version = -1; t.geometryVersion = -1; }
    c.drawnVersion = null;
  };
  const read = () => v.__ck.readBack();
  const limit = c.maxFlatSegments;
  const out = [];
  for (const [id, t] of things) {
    if (t.kind !== 'lines' || !t.object3d.visible) continue;
    const shown = things.map(([, u]) => u.object3d.visible);
    resync(limit); c.draw();
    for (const [j, u] of things) u.object3d.visible = j === id;
    const flatGeometry = t.object3d.geometry.userData.flat;
    const flat = read();
    resync(0); c.draw();
    for (const [j, u] of things) u.object3d.visible = j === id;
    const instanced = read();
    const isInstanced = !!t.object3d.geometry.isInstancedBufferGeometry;
    resync(limit); c.draw();
    things.forEach(([, u], i) => { u.object3d.visible = shown[i]; });
    // the segment ends on screen, in read-back pixels (origin bottom left)
    const cam = c.applyCamera(c.w, c.h);
    cam.updateMatrixWorld();
    const o = c.store.objects.get(id);
    const m = t.object3d.matrixWorld.elements, vi = cam.matrixWorldInverse.elements, pr = cam.projectionMatrix.elements;
    const mul = (e, p) => [0, 1, 2, 3].map((r) => e[r] * p[0] + e[4 + r] * p[1] + e[8 + r] * p[2] + e[12 + r] * p[3]);
    const ends = [];
    for (let i = 0; i < o.positions.length; i += 3) {
      const q = mul(pr, mul(vi, mul(m, [o.positions[i], o.positions[i + 1], o.positions[i + 2], 1])));
      ends.push([((q[0] / q[3] + 1) / 2) * W, ((q[1] / q[3] + 1) / 2) * H]);
    }
    let differ = 0, drawn = 0, far = 0;
    for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) {
      const k = 4 * (y * W + x);
      const bg = flat[k] === flat[0] && flat[k + 1] === flat[1] && flat[k + 2] === flat[2];
      if (!bg) drawn++;
      if (flat[k] === instanced[k] && flat[k + 1] === instanced[k + 1] && flat[k + 2] === instanced[k + 2]) continue;
      differ++;
      let d = Infinity;
      for (const [ex, ey] of ends) d = Math.min(d, Math.hypot(x + 0.5 - ex, y + 0.5 - ey));
      if (d > 2) far++;
    }
    out.push({id, template: flatGeometry ? flatGeometry.template : null, isInstanced, width: o.lineWidth || 1,
              segments: o.positions.length / 6, drawn, differ, far});
  }
  return out;
}"""


@pytest.mark.browser
@_on_lab(["disabled"])
@pytest.mark.parametrize(
    "notebook", ["01_euler_angles_gimbal_lock.ipynb", "07_linear_blend_skinning.ipynb"], ids=["01", "07"]
)
def test_lines_drawn_without_instancing_look_as_three_js_instanced_lines(notebook, page, lab):
    """The page draws line segments as one plain draw (SwiftShader pays per instance) with three.js's own
    LineMaterial: a line wider than a device pixel gives the very pixels of three.js's instanced
    LineSegmentsGeometry; a one-pixel line, drawn without the round caps that reach half a pixel past its ends,
    differs only next to segment ends. 01 has both (the bone's edges, the axis lines 4 px wide); 07 the skin's
    1500 translucent edges."""
    _, view = _first_view_settled(page, lab, f"notebooks/{notebook}")
    lines = view.evaluate(_JS_LINES_FLAT_VS_INSTANCED)
    assert lines, "the view has no lines to compare"
    for r in lines:
        assert r["template"] is not None and r["isInstanced"], r  # the two paths really were the two geometries
        assert r["drawn"] > 20 * r["width"], r  # the line is on screen
        if r["width"] > 1:
            assert r["template"] == "capped" and r["differ"] == 0, r
        else:
            assert r["template"] == "thin" and r["far"] == 0, r
            assert r["differ"] <= 9 * 2 * r["segments"], r  # at most a few pixels at each end
    if notebook.startswith("01"):
        assert {r["template"] for r in lines} == {"thin", "capped"}, lines
    else:
        assert max(r["segments"] for r in lines) >= 1000, lines


# In the page: the view drawn coarse (as while the hand moves) and whole, each read back; how many pixels differ
# between the two in what they show (background or surface) and their mean colour difference where both show it.
_JS_COARSE_VS_WHOLE = """(v) => {
  const c = v.__ck.copy;
  const gl = c.renderer.getContext();
  const W = gl.drawingBufferWidth, H = gl.drawingBufferHeight;
  const read = (coarse) => {
    c.store.lastInput = coarse ? performance.now() : -Infinity;
    const px = v.__ck.readBack();
    return [px, c.drawnCoarse];
  };
  const [coarse, wasCoarse] = read(true);
  const [whole, wasWhole] = read(false);
  c.invalidate();
  let shown = 0, disagree = 0, both = 0, diff = 0;
  for (let k = 0; k < W * H * 4; k += 4) {
    const a = coarse[k] !== coarse[0] || coarse[k + 1] !== coarse[1] || coarse[k + 2] !== coarse[2];
    const b = whole[k] !== whole[0] || whole[k + 1] !== whole[1] || whole[k + 2] !== whole[2];
    if (b) shown++;
    if (a !== b) disagree++;
    else if (a) { both++; diff += (Math.abs(coarse[k] - whole[k]) + Math.abs(coarse[k + 1] - whole[k + 1])
                                  + Math.abs(coarse[k + 2] - whole[k + 2])) / 3; }
  }
  return {wasCoarse, wasWhole, shown, disagree, meanDiff: diff / Math.max(both, 1)};
}"""


@pytest.mark.browser
@_on_lab(["disabled"])
@pytest.mark.parametrize("shading", sorted(LARGE_MESHES))
def test_a_large_mesh_is_drawn_coarse_while_the_hand_moves_and_whole_when_it_rests(shading, page, lab):
    """A 100k-triangle surface: frames of a camera drag and of a slider drag are drawn from a clustered copy of
    about 10k triangles; the frame after the hand rests is the whole mesh, showing the last value. The coarse
    copy follows the mesh (after the slider moved the wave, coarse and whole frames agree) and looks like it:
    under 0.5% of the pixels change between surface and background (the border is kept: frayed inwards, 1.5%
    did), and the colours differ by under 2 of 255. Smooth-shaded, the coarse copy has normals of its own, and the
    whole mesh's are made when it is drawn (not in every frame of a drag)."""
    lp, view = _first_view_settled(page, lab, LARGE_MESHES[shading][0])
    before = view.evaluate("(v) => v.__ck.copy.frames.map((f) => f.coarse)")
    assert before and not any(before), before  # nothing is drawn coarse before the hand moves
    m = page.mouse

    def drag(box, dx, steps=30):
        x0, y0 = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        n0 = view.evaluate("(v) => v.__ck.count()")
        m.move(x0, y0)
        m.down()
        for k in range(steps):
            m.move(x0 + dx * np.sin(k / steps * 2 * np.pi), y0 + (0 if dx < 100 else 10 * np.cos(k / steps)))
            page.wait_for_timeout(30)
        m.move(x0 + dx / 3, y0)
        m.up()
        lp.wait_src_settled(0, quiet_s=1.0, timeout_s=60)
        return view.evaluate("(v, n0) => v.__ck.copy.frames.slice(n0).map((f) => f.coarse)", n0)

    # a camera drag
    camera = drag(view.bounding_box(), 120)
    assert len(camera) >= 5 and sum(camera[:-1]) >= 0.8 * (len(camera) - 1), camera
    assert camera[-1] is False, "the frame after the drag is not the whole mesh"
    (stats,) = view.evaluate("(v) => v.__ck.coarse()")
    assert stats["triangles"] == 100352 and 5_000 <= stats["coarse"] <= 20_000, stats
    # a slider drag (its frames come from the kernel)
    handle = lp.slider_handles_near(0).first
    handle.scroll_into_view_if_needed()
    slider = drag(handle.bounding_box(), 40)
    assert sum(slider[:-1]) >= 1 and slider[-1] is False, slider
    readout = float(lp.slider_readout(handle))
    kernel = lp.kernel_execute("print(controls.sliders['phase'].value)").split()[-1]
    assert float(kernel) == pytest.approx(readout) and readout != 0.0, (kernel, readout)
    assert lp.view_state(0)["tag"]["values"]["phase"] == pytest.approx(readout)
    # the coarse copy follows the moved wave, and looks like the whole
    view.scroll_into_view_if_needed()
    r = view.evaluate(_JS_COARSE_VS_WHOLE)
    assert r["wasCoarse"] and not r["wasWhole"], r
    assert r["shown"] > 20_000 and r["disagree"] <= 0.005 * r["shown"] and r["meanDiff"] <= 2.0, r


@pytest.mark.browser
@_on_lab(["perComm"])
def test_a_view_turns_and_zooms_from_the_keyboard(page, lab):
    """Keyboard only: from the slider beside it, Shift+Tab reaches the view; arrow keys turn it and + zooms, in the
    page at once and in the kernel's camera soon after; its text alternative and help are announced."""
    lp = _lab.LabPage(page, lab, "notebooks/01_euler_angles_gimbal_lock.ipynb")
    lp.open()
    assert not lp.errors(lp.run_all())
    lp.wait_widgets_rendered()
    lp.slider_handles_near(0).first.focus()
    view = lp.views().nth(0)
    for _ in range(12):  # back through the controls to the view
        if view.evaluate("(v) => document.activeElement === v"):
            break
        page.keyboard.press("Shift+Tab")
    assert view.evaluate("(v) => document.activeElement === v"), "Shift+Tab never reached the view"
    name = view.get_attribute("aria-label")
    assert name.startswith("3D view of 1 bone") and "θ1 twist 30°" in name, name
    assert "arrow keys turn it" in page.locator("#" + view.get_attribute("aria-describedby")).inner_text()
    cam0 = lp.view_state(0)["camera"]
    before = lp.read_view(0)
    for key in ("ArrowLeft", "ArrowLeft", "ArrowUp", "+"):
        page.keyboard.press(key)
    lp.wait_src_settled(0, quiet_s=0.5, timeout_s=30)
    after = lp.read_view(0)
    cam1 = lp.view_state(0)["camera"]
    assert not np.allclose(cam0["position"], cam1["position"]), "the keys did not move the camera"
    d0 = np.linalg.norm(np.subtract(cam0["position"], cam0["focal"]))
    d1 = np.linalg.norm(np.subtract(cam1["position"], cam1["focal"]))
    assert d1 == pytest.approx(d0 / 1.1, rel=1e-6), "+ zooms in by 1.1"
    assert _lab.frames_differ(before["rgb"], after["rgb"])[0] and not _lab.frame_problems(after["rgb"])
    page.wait_for_timeout(600)  # the page tells the kernel where the camera went (debounced)
    kernel = json.loads(
        lp.kernel_execute("import json as _j\nprint(_j.dumps(bone_controls.view.camera_position))")
        .strip()
        .splitlines()[-1]
    )
    assert np.allclose(kernel[0], cam1["position"], atol=1e-9), (kernel, cam1)


# Under the URL prefix: the first course notebook with a 3D view, or the demo while there is none.
_PREFIX_NOTEBOOK = next((f"notebooks/{n}" for n in COURSE_NOTEBOOKS if expects_view(NOTEBOOKS / n)), DEMO_GOOD)


@pytest.mark.browser
def test_notebook_under_url_prefix(page_prefix, lab_prefix):
    assert lab_prefix.url.endswith(PREFIX)
    _lab.exercise_notebook(
        page_prefix,
        lab_prefix,
        _PREFIX_NOTEBOOK,
        expect_view=True,
        artifacts=ARTIFACTS / (Path(_PREFIX_NOTEBOOK).stem + "-prefix"),
        mouse=_PREFIX_NOTEBOOK != DEMO_GOOD,
    )
    assert page_prefix.url.startswith(lab_prefix.url), page_prefix.url


@pytest.mark.browser
@_on_lab(["perComm"])
def test_make_lab_lands_on_start_here_and_its_links_open_the_exercises(page, lab):
    """`make lab`'s server, opened at its printed address, shows 00_start_here; the file browser reaches
    exercises/; clicking an exercise link in 00 opens that exercise's notebook in Lab."""
    artifacts = ARTIFACTS / "make-lab"
    artifacts.mkdir(parents=True, exist_ok=True)
    page.goto(f"{lab.url}?token={lab.token}", wait_until="domcontentloaded", timeout=120_000)
    page.wait_for_function("() => window.jupyterapp && window.jupyterapp.shell", timeout=120_000)
    page.evaluate("() => window.jupyterapp.restored")
    current = "() => { const w = window.jupyterapp.shell.currentWidget; return w && w.context && w.context.path; }"
    page.wait_for_function(f"({current})() === {START_NOTEBOOK!r}", timeout=60_000)
    assert "/lab/tree/" + START_NOTEBOOK in page.url, page.url

    listing = lab.api("GET", "api/contents/exercises")
    assert {c["name"] for c in listing["content"]} >= {p.name for p in EXERCISES.glob("[0-9][0-9]_*")}

    link = page.locator(".jp-Notebook .jp-RenderedMarkdown a[href*='exercises/']").first
    link.wait_for(timeout=60_000)
    href = link.get_attribute("href")  # Lab resolves the notebook's relative link to the file's own address
    prefix = f"{lab.url}files/"
    assert href.startswith(prefix), f"00's exercise link resolves to {href!r}, not to a file under {prefix}"
    target = urllib.parse.unquote(urllib.parse.urlsplit(href).path[len(urllib.parse.urlsplit(prefix).path) :])
    assert target.startswith("exercises/") and (EXERCISES.parent / target).is_file(), target
    link.scroll_into_view_if_needed()
    link.click()
    try:
        page.wait_for_function(f"({current})() === {target!r}", timeout=60_000)
    finally:
        page.screenshot(path=str(artifacts / "after-click.png"))
    assert not page.locator(".jp-Dialog").count(), page.locator(".jp-Dialog").inner_text()


@pytest.mark.browser
def test_a_lab_whose_port_was_taken_after_it_was_chosen_starts_on_another(tmp_path, monkeypatch):
    """free_port() closes its socket, so another process can take the port before Lab binds it (a kernel's zmq
    socket did, in a CI run: its greeting is not HTTP). The harness must not read that as Lab's answer: Lab, with
    port_retries=0, exits saying the port is in use, and the harness starts it again on a new port."""
    import socket
    import threading

    squatter = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    squatter.bind(("127.0.0.1", 0))
    squatter.listen(8)
    taken = squatter.getsockname()[1]
    stop = threading.Event()

    def greet() -> None:  # answer every connection as a zmq socket does: ZMTP's signature, not HTTP
        squatter.settimeout(0.2)
        while not stop.is_set():
            try:
                conn, _ = squatter.accept()
            except OSError:
                continue
            with conn:
                conn.sendall(b"\xff" + b"\x00" * 8 + b"\x7f")

    thread = threading.Thread(target=greet, daemon=True)
    thread.start()
    ports = iter([taken])
    real_free_port = _lab.free_port
    monkeypatch.setattr(_lab, "free_port", lambda: next(ports, None) or real_free_port())
    (tmp_path / "root").mkdir()
    try:
        server = _lab.LabServer(tmp_path / "root", tmp_path / "home", comms="disabled", startup_timeout=90)
        assert server.port == taken
        with server.running(tmp_path / "jupyterlab.log"):
            assert server.port != taken and isinstance(server.api("GET", "api/status"), dict)
        assert f"The port {taken} is already in use" in (tmp_path / "jupyterlab.log").read_text()
    finally:
        stop.set()
        thread.join(timeout=5)
        squatter.close()
