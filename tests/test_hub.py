"""A class on JupyterHub, proven on this machine with the real parts.

A real JupyterHub (PyPI) with configurable-http-proxy (npm), the DummyAuthenticator and local-process spawner
(tests/_hub.py), whose servers open deploy/config.yaml's own defaultUrl: the nbgitpuller link, with its repo
pointed at a local clone of the course. Three students log in at once, each in a browser of their own; nbgitpuller
clones the course into their home and opens 00_start_here at /user/<name>/lab; each clicks 00's link to notebook
01, runs all cells, and drags the first slider of the first 3D view, the three at the same time, each to a
different angle. Each student runs a different commsOverSubshells mode (perComm, disabled, perCommTarget), set in their
own Lab settings.

Then, for every student: the view shows a new, plausible frame; the view in the browser shows the
scene of *that student's* kernel (the page's checksum of the arrays it draws is the kernel's, and the frame was
drawn for the slider value that kernel holds); that kernel's slider holds the angle *that student's* browser
shows; and the kernel's scene at its current slider values is the one shown (the last frame shows the last
value). The three frames differ from one another. So every view follows its own student's slider and nobody sees
another's.

It also measures what deploy/config.yaml sizes a student's server by: the peak memory of each student's server
and kernel, and the kernel's CPU time per frame the student saw (test-artifacts/hub/report.json); and checks
that the memory guarantee in deploy/config.yaml covers the peak measured here.
"""

from __future__ import annotations

import hashlib
import json
import re
import threading
import time
import urllib.parse
from pathlib import Path

import _hub
import _lab
import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
ARTIFACTS = REPO / "test-artifacts" / "hub"
NOTEBOOK = "01_euler_angles_gimbal_lock.ipynb"
COURSE_DIR = "coursekit-course"  # where nbgitpuller puts the course in each home
# Each student a different comms mode (set, never Lab's default) and a different drag: distinct final angles.
STUDENTS = {"ada": "perComm", "grace": "disabled", "alan": "perCommTarget"}
DRAG_PX = {"ada": 15.0, "grace": -15.0, "alan": 30.0}  # the slider spans 360° in about 150 px
DRAG_SECONDS = 5.0  # a steady back-and-forth drag, all three at once, ending at DRAG_PX from the start
# deploy/config.yaml's CPU guarantee is sized for a dragging student as measured here; the server's CPU per frame
# moves with the load (more slider messages per frame when frames are slow), so the test holds the guarantee to a
# floor with room for that: it must at least cover the server's part of 10 frames a second and the kernel's own.
FLOOR_FRAMES_PER_S = 10
MOVES_PER_S = 36  # pointer moves a second while dragging, as a hand gives (notes/stack.md)
# What notebook 01 calls its first controls and view (cell 3); the kernel-side checks read them.
# The view is drawn in the page (webgl): the page's checksum of the scene it holds must be the checksum of what
# this kernel last sent, and re-applying the controls at their current values must not change that scene.
KERNEL_CHECK = """
import json as _j, os as _o
_view = bone_controls.view
_before = _view._sync.digest()
_slider = bone_controls.sliders["theta1"]
bone_controls.apply()  # the scene again, at the current slider values
print(_j.dumps({"user": _o.environ.get("JUPYTERHUB_USER"), "description": _slider.description,
                "value": _slider.value, "shown": _before, "rerendered": _view._sync.digest(),
                "renderer": _view.renderer,
                "ahead_s": sum(e[-1] for e in bone_controls._precompute.log
                               if isinstance(e[-1], float) and e[0] >= T0)}))
"""

pytestmark = [pytest.mark.browser, pytest.mark.hub]


CONFIG = yaml.safe_load((REPO / "deploy" / "config.yaml").read_text())


@pytest.fixture(scope="module")
def hub(tmp_path_factory):
    reason = _hub.hub_unavailable_reason() or _lab.browser_unavailable_reason()
    if reason:
        _lab.skip_or_fail(f"the JupyterHub test cannot run: {reason}")
    work = tmp_path_factory.mktemp("hub")
    repo = _hub.make_course_repo(
        work / "course.git", {"notebooks": REPO / "notebooks", "exercises": REPO / "exercises"}
    )
    default_url = _hub.with_repo(CONFIG["singleuser"]["defaultUrl"], f"file://{repo}")
    with _hub.Hub(work / "hub", STUDENTS, default_url=default_url).running(ARTIFACTS / "jupyterhub.log") as server:
        yield server


def _landing_path() -> str:
    """The notebook deploy/config.yaml's nbgitpuller link opens, relative to the student's home."""
    query = dict(urllib.parse.parse_qsl(CONFIG["singleuser"]["defaultUrl"].partition("?")[2]))
    assert query["urlpath"].startswith("lab/tree/"), query
    return query["urlpath"][len("lab/tree/") :]


def _cpu_seconds(procs) -> dict:
    out = {"server": 0.0, "kernel": 0.0}
    for p in procs:
        try:
            t = p.cpu_times()
            kind = "kernel" if any("ipykernel" in a for a in p.cmdline()) else "server"
            out[kind] += t.user + t.system
        except Exception:
            continue
    return out


def _rss_bytes(procs) -> int:
    total = 0
    for p in procs:
        try:
            total += p.memory_info().rss
        except Exception:
            continue
    return total


class _MemorySampler(threading.Thread):
    """Samples each student's server + kernel resident memory every 0.2 s; keeps the peak."""

    def __init__(self, users):
        super().__init__(daemon=True)
        self.users = users
        self.peak = {u.name: 0 for u in users}
        self.stop_event = threading.Event()

    def run(self):
        while not self.stop_event.is_set():
            for u in self.users:
                self.peak[u.name] = max(self.peak[u.name], _rss_bytes(u.processes()))
            self.stop_event.wait(0.2)


def _degrees(readout: str) -> float:
    """A slider readout ("−173", "30°") as a number: ipywidgets prints a Unicode minus."""
    return float(readout.replace("\u2212", "-").replace("°", "").strip())


def _parse_quantity(q: str) -> int:
    m = re.fullmatch(r"([0-9.]+)([KMG])", str(q))
    assert m, f"not a memory quantity: {q!r}"
    return int(float(m.group(1)) * {"K": 2**10, "M": 2**20, "G": 2**30}[m.group(2)])


class _Student(threading.Thread):
    """One student: a browser of their own (their own Playwright and Chromium, so the three drive their pages
    truly at the same time), in step with the others and the test at each ``barrier``."""

    def __init__(self, hub, name: str, barrier: threading.Barrier):
        super().__init__(name=f"student-{name}", daemon=True)
        self.hub, self.name, self.barrier = hub, name, barrier
        self.user = hub.user(name)
        self.result: dict = {}
        self.error: BaseException | None = None

    def run(self):
        from playwright.sync_api import sync_playwright

        try:
            with sync_playwright() as p:
                browser = _lab.launch_chromium(p)
                try:
                    self._run(browser.new_page(viewport={"width": 1280, "height": 1000}))
                finally:
                    browser.close()
        except BaseException as exc:  # report it, and release the others from the barrier
            self.error = exc
            self.barrier.abort()

    def _run(self, page):
        r, name, user = self.result, self.name, self.user
        # 1. log in: the server opens deploy/config.yaml's nbgitpuller link, which pulls the course and opens 00
        page.goto(self.hub.url + "hub/login", wait_until="domcontentloaded", timeout=120_000)
        page.fill("#username_input", name)
        page.fill("#password_input", "any password: the dummy authenticator")
        page.click("#login_submit")
        landing = _landing_path()
        page.wait_for_url(re.compile(re.escape(user.url) + r"lab/tree/"), timeout=240_000)
        start = _lab.LabPage(page, user, landing)
        start.attach()
        assert (self.hub.home(name) / COURSE_DIR / "notebooks" / NOTEBOOK).is_file(), "nbgitpuller pulled nothing"
        # then, as a student does, 00's link to notebook 01
        path = f"{COURSE_DIR}/notebooks/{NOTEBOOK}"
        page.locator(f".jp-RenderedMarkdown a[href*='{NOTEBOOK}']").first.click()
        lp = _lab.LabPage(page, user, path)
        lp.attach()
        settings = user.api("GET", f"lab/api/settings/{_lab.COMMS_SETTING}")["settings"]
        assert settings.get("commsOverSubshells") == STUDENTS[name], (name, settings)
        self.barrier.wait()

        # 2. run all cells, the three at the same time
        lp.start_run_all()
        cells = lp.wait_run_all()
        errors = lp.errors(cells)
        assert not errors, f"{name}: notebook 01 shows errors:\n" + "\n\n".join(errors)
        lp.wait_widgets_rendered()
        before = lp.read_view(0)
        problems = _lab.frame_problems(before["rgb"])
        assert not problems, f"{name}: the first frame is implausible: {problems}"
        handle = lp.slider_handles_near(0).first
        handle.scroll_into_view_if_needed()
        r["readout0"] = lp.slider_readout(handle)
        box = handle.bounding_box()
        x0, y0 = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        lp.count_frames(0)
        kernel_t0 = lp.kernel_execute("import time as _t\nprint(_t.monotonic())").split()[-1]
        self.barrier.wait()  # the test reads CPU counters now

        # 3. drag, the three at the same time: out and back twice, ending DRAG_PX from the start
        page.mouse.move(x0, y0)
        page.mouse.down()
        t0, moves = time.monotonic(), 0
        while (elapsed := time.monotonic() - t0) < DRAG_SECONDS:
            phase = elapsed / DRAG_SECONDS
            reach = abs(((2 * phase + 0.5) % 2) - 1) if phase < 0.75 else (phase - 0.75) / 0.25
            page.mouse.move(x0 + DRAG_PX[name] * reach, y0)
            moves += 1
            time.sleep(max(0.0, t0 + moves / MOVES_PER_S - time.monotonic()))  # pace: a hand, not a machine
        page.mouse.move(x0 + DRAG_PX[name], y0)
        page.mouse.up()
        r["drag_s"] = time.monotonic() - t0
        r["moves"] = moves
        lp.wait_src_settled(0, timeout_s=90)
        r["settled_s"] = time.monotonic() - t0
        self.barrier.wait()  # the test reads CPU counters again

        # 4. what the student sees, and what their kernel holds
        after = lp.read_view(0)
        r["readout"] = lp.slider_readout(handle)
        r["frames"] = len(lp.frames_seen(0))
        _lab._save_frame(ARTIFACTS, f"{name}-after", after, lp.views().nth(0))
        page.screenshot(path=str(ARTIFACTS / f"{name}-page.png"))
        problems = _lab.frame_problems(after["rgb"]) + _lab.frame_change_problems(before["rgb"], after["rgb"])
        assert not problems, f"{name}: the frame after the drag is implausible: {problems}"
        changed, how = _lab.frames_differ(before["rgb"], after["rgb"])
        assert changed, f"{name}: the view did not change after the drag: {how}"
        assert r["readout"] != r["readout0"], f"{name}: the slider did not move"
        k = json.loads(lp.kernel_execute(KERNEL_CHECK.replace("T0", kernel_t0)).strip().splitlines()[-1])
        state = lp.view_state(0)
        r["kernel"], r["rgb"], r["sha"] = k, after["rgb"], hashlib.sha256(after["bytes"]).hexdigest()
        assert k["renderer"] == "webgl" and state is not None, (k, state)
        assert k["user"] == name, f"{name}'s page runs the kernel of {k['user']!r}"
        assert k["description"].startswith("θ1"), k
        assert _degrees(r["readout"]) == pytest.approx(k["value"], abs=0.51), (
            f"{name}: the browser shows {r['readout']!r}, the kernel's slider holds {k['value']}"
        )
        assert state["digest"] == k["shown"], f"{name}: the browser shows a scene that is not its kernel's current one"
        assert state["tag"]["values"]["θ1 twist"] == pytest.approx(k["value"]), (
            f"{name}: the browser's frame was drawn for {state['tag']}, the kernel's slider holds {k['value']}"
        )
        assert k["rerendered"] == k["shown"], (
            f"{name}: the scene at the slider's values is another one: the last frame is stale"
        )


def test_three_students_at_once_each_see_their_own_view(hub):
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    barrier = threading.Barrier(len(STUDENTS) + 1, timeout=600)
    students = {n: _Student(hub, n, barrier) for n in STUDENTS}
    report: dict = {"students": {}}
    try:
        for s in students.values():
            s.start()
        barrier.wait()  # all three logged in, course pulled, notebook 01 open
        t_run = time.monotonic()
        barrier.wait()  # all three ran every cell and are about to press the mouse
        report["run_all_three_s"] = round(time.monotonic() - t_run, 1)
        procs = {n: s.user.processes() for n, s in students.items()}
        for n, ps in procs.items():
            assert any("ipykernel" in " ".join(p.cmdline()) for p in ps), f"{n}: no kernel process found"
        sampler = _MemorySampler([s.user for s in students.values()])
        sampler.start()
        cpu0 = {n: _cpu_seconds(procs[n]) for n in STUDENTS}
        barrier.wait()  # all three dragged and their views settled
        cpu1 = {n: _cpu_seconds(procs[n]) for n in STUDENTS}
        sampler.stop_event.set()
        sampler.join()
    except threading.BrokenBarrierError:
        pass  # a student failed: their error is raised below
    finally:
        for s in students.values():
            s.join(timeout=600)
    errors = [f"{n}: {type(s.error).__name__}: {s.error}" for n, s in students.items() if s.error]
    if errors:
        raise AssertionError("\n\n".join(errors)) from next(s.error for s in students.values() if s.error)

    for n, s in students.items():
        r = s.result
        cpu = {kind: cpu1[n][kind] - cpu0[n][kind] for kind in cpu0[n]}
        report["students"][n] = {
            "comms": STUDENTS[n],
            "readout": [r["readout0"], r["readout"]],
            "mouse_moves_per_s": round(r["moves"] / r["drag_s"], 1),
            "frames_seen": r["frames"],
            "fps_seen": round(r["frames"] / r["drag_s"], 1),
            "kernel_cpu_s": round(cpu["kernel"], 2),
            "server_cpu_s": round(cpu["server"], 2),
            # the kernel's CPU time on tables of frames ahead (bind(precompute=True)) finished since the drag began
            "kernel_ahead_s": round(r["kernel"]["ahead_s"], 2),
            "kernel_cpu_ms_per_frame": round(1000 * cpu["kernel"] / max(r["frames"], 1), 1),
            "server_cpu_ms_per_frame": round(1000 * cpu["server"] / max(r["frames"], 1), 1),
            "cores_while_dragging": round((cpu["kernel"] + cpu["server"]) / r["settled_s"], 2),
            "peak_rss_mib": round(sampler.peak[n] / 2**20, 1),
        }
    (ARTIFACTS / "report.json").write_text(json.dumps(report, indent=1))

    for n, s in students.items():
        assert s.result["frames"] >= 3, f"{n}: only {s.result['frames']} frames during the drag"
    values = {n: s.result["kernel"]["value"] for n, s in students.items()}
    assert len(set(values.values())) == len(STUDENTS), f"the students' angles coincide: {values}"
    names = list(STUDENTS)
    for i, a in enumerate(names):
        for b in names[i + 1 :]:
            assert students[a].result["sha"] != students[b].result["sha"], f"{a} and {b} see the same frame"
            assert _lab.frames_differ(students[a].result["rgb"], students[b].result["rgb"])[0], (a, b)

    # deploy/config.yaml sizes a student's server by these figures: its guarantees must cover what was measured.
    guarantee = _parse_quantity(CONFIG["singleuser"]["memory"]["guarantee"])
    peak = max(st["peak_rss_mib"] for st in report["students"].values()) * 2**20
    assert peak < guarantee, (
        f"a student peaked at {peak / 2**20:.0f} MiB, above the guarantee {guarantee / 2**20:.0f} MiB"
    )
    # CPU: the server relays each value of a drag (per frame seen, at the floor's rate); the kernel draws the values
    # the page could not draw from its tables and makes the tables again once the controls rest (bind(precompute=
    # True)): its whole CPU time over the time the drag took to settle
    for n, st in report["students"].items():
        kernel = st["kernel_cpu_s"] / students[n].result["settled_s"]
        needed = st["server_cpu_ms_per_frame"] / 1000 * FLOOR_FRAMES_PER_S + kernel
        assert needed <= float(CONFIG["singleuser"]["cpu"]["guarantee"]), (
            f"{n}: {FLOOR_FRAMES_PER_S} frames/s at {st['server_cpu_ms_per_frame']:.1f} ms of the server's CPU each "
            f"and the kernel's {kernel:.2f} CPU need {needed:.2f} CPU, above the guarantee"
        )


def test_a_hub_whose_port_was_taken_after_it_was_chosen_starts_on_others(tmp_path, monkeypatch):
    """free_port() closes its socket, so another process can take the port before the proxy binds it: the proxy
    then fails with EADDRINUSE, the hub exits, and the harness starts it again on new ports (as LabServer does)."""
    import socket

    reason = _hub.hub_unavailable_reason()
    if reason:
        _lab.skip_or_fail(f"the JupyterHub test cannot run: {reason}")
    squatter = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    squatter.bind(("127.0.0.1", 0))
    squatter.listen(8)
    taken = squatter.getsockname()[1]
    ports = iter([taken])
    real_free_port = _lab.free_port
    monkeypatch.setattr(_lab, "free_port", lambda: next(ports, None) or real_free_port())
    try:
        hub = _hub.Hub(tmp_path / "hub", {"ada": "disabled"}, startup_timeout=90)
        assert hub.port == taken
        with hub.running(tmp_path / "jupyterhub.log"):
            assert hub.port != taken and "version" in hub.api("GET", "")
        log = (tmp_path / "jupyterhub.log").read_text()
        assert any(s in log for s in hub.PORT_TAKEN), log[-2000:]
    finally:
        squatter.close()
