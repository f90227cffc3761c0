"""Helpers for the real-browser tests: a live JupyterLab, headless Chromium, and frame checks.

Used by tests/test_browser.py.  Three parts:

* ``LabServer``: starts ``python -m jupyter lab`` (this interpreter's) on 127.0.0.1 at a free port with a random
  token, isolated config/data/settings/workspace dirs and a kernelspec ``python3`` pinned to ``sys.executable``;
  waits for ``/api/status``; stops the whole process tree.
* ``LabPage``: drives one notebook through ``window.jupyterapp`` (Lab is started with
  ``--LabApp.expose_app_in_browser=True``): open, wait for an idle kernel, run all cells, collect errors, find the
  3D views (``.coursekit-view``), read their frames, drag a slider handle, wait for a new frame.
* ``frame_problems`` / ``frames_differ``: is a decoded RGB frame a plausible rendering (not black, not uniform,
  not noise, a background dominating the border, some content), and did it change?

Nothing here knows how coursekit.viz renders: the contract is only "the 3D view is an element with the CSS class
coursekit-view: an <img> whose src is the frame, or an element drawn in the page that offers ``el.__ck`` (its
``frames`` drawn, ``snapshot()`` a PNG data URL of what it shows, ``state()``), and sliders are ipywidgets 8
sliders (.widget-slider .noUi-handle)".
"""

from __future__ import annotations

import base64
import io
import json
import os
import secrets
import shutil
import socket
import sys
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import nbformat
import numpy as np
from _process import NOT_YET, ServerProcess, http_json

CHROMIUM = os.environ.get("COURSEKIT_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--headless",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
INSTALL_HINT = "apt-get install -y chromium  (and: pip install playwright; never `playwright install`)"
VIEW_SELECTOR = ".coursekit-view"
SLIDER_HANDLE_SELECTOR = ".widget-slider .noUi-handle"


# --------------------------------------------------------------------------------------------------------------
# Frame checks (pure numpy, unit-tested on synthetic images in test_browser.py)
# --------------------------------------------------------------------------------------------------------------


@dataclass
class FrameStats:
    """Numbers describing one RGB frame; see ``frame_stats``."""

    height: int
    width: int
    mean: float  # mean intensity, 0..255
    std: float  # intensity standard deviation
    dark_fraction: float  # pixels whose brightest channel is < 16
    neighbour_corr: float  # min over x and y of the correlation of neighbouring pixels' intensities
    rough_fraction: float  # max over x and y of the fraction of neighbour steps > 48 in some channel
    stripe_fraction: float  # max over rows and columns of the fraction of lines with > 30% such steps
    border_fraction: float  # border pixels within 24 (per channel) of the border's median colour
    content_fraction: float  # pixels further than 40 (some channel) from that background colour
    background: tuple = field(default=(0, 0, 0))

    def as_dict(self) -> dict:
        return {k: (round(v, 4) if isinstance(v, float) else v) for k, v in self.__dict__.items()}


def decode_image(data: bytes) -> np.ndarray:
    """Decode JPEG/PNG bytes into an (H, W, 3) uint8 array."""
    from PIL import Image

    with Image.open(io.BytesIO(data)) as im:
        return np.asarray(im.convert("RGB"))


def frame_stats(rgb: np.ndarray) -> FrameStats:
    a = np.asarray(rgb, dtype=np.float32)
    if a.ndim != 3 or a.shape[2] < 3 or a.shape[0] < 8 or a.shape[1] < 8:
        raise ValueError(f"frame must be (H>=8, W>=8, 3), got {a.shape}")
    a = a[:, :, :3]
    gray = a @ np.array([0.299, 0.587, 0.114], dtype=np.float32)

    def corr(u, v):
        u = u.ravel() - u.mean()
        v = v.ravel() - v.mean()
        d = float(np.sqrt((u * u).sum() * (v * v).sum()))
        return float((u * v).sum() / d) if d > 0 else 1.0

    dx = np.abs(np.diff(a, axis=1)).max(axis=2)
    dy = np.abs(np.diff(a, axis=0)).max(axis=2)
    rough_x, rough_y = dx > 48, dy > 48  # large steps between horizontal / vertical neighbours
    border = np.concatenate([a[0], a[-1], a[1:-1, 0], a[1:-1, -1]], axis=0)
    bg = np.median(border, axis=0)
    border_fraction = float((np.abs(border - bg).max(axis=1) <= 24).mean())
    content_fraction = float((np.abs(a - bg).max(axis=2) > 40).mean())
    return FrameStats(
        height=int(a.shape[0]),
        width=int(a.shape[1]),
        mean=float(gray.mean()),
        std=float(gray.std()),
        dark_fraction=float((a.max(axis=2) < 16).mean()),
        neighbour_corr=min(corr(gray[:, :-1], gray[:, 1:]), corr(gray[:-1, :], gray[1:, :])),
        rough_fraction=max(float(rough_x.mean()), float(rough_y.mean())),
        stripe_fraction=max(float((rough_x.mean(axis=1) > 0.3).mean()), float((rough_y.mean(axis=0) > 0.3).mean())),
        border_fraction=border_fraction,
        content_fraction=content_fraction,
        background=tuple(int(round(c)) for c in bg),
    )


def frame_problems(rgb: np.ndarray) -> list[str]:
    """Reasons why ``rgb`` does not look like a rendered 3D scene; empty if it does.

    A rendering from a broken GL context comes back uniformly black or as stripe/pixel noise, with no error.
    A real frame has a background colour that dominates the border, smooth regions (neighbouring pixels are
    strongly correlated, few large steps), and some content that differs from the background.
    """
    s = frame_stats(rgb)
    problems = []
    if s.dark_fraction > 0.97:
        problems.append(f"black: {s.dark_fraction:.1%} of the pixels are black")
    if s.std < 2.0:
        problems.append(f"uniform: intensity std {s.std:.2f} < 2")
    if s.neighbour_corr < 0.6:
        problems.append(f"noise: neighbouring pixels correlate only {s.neighbour_corr:.2f} (< 0.6)")
    if s.rough_fraction > 0.08:
        problems.append(f"noise: {s.rough_fraction:.1%} of neighbour steps are > 48 levels (> 8%)")
    if s.stripe_fraction > 0.02:
        problems.append(f"noise: {s.stripe_fraction:.1%} of the rows or columns are stripes of noise (> 2%)")
    if s.border_fraction < 0.45:
        problems.append(f"no background: only {s.border_fraction:.0%} of the border shares one colour (< 45%)")
    if s.content_fraction < 0.002:
        problems.append(f"empty: only {s.content_fraction:.2%} of the pixels differ from the background")
    return problems


def frame_change_problems(before: np.ndarray, after: np.ndarray) -> list[str]:
    """Problems of a new frame relative to the previous, plausible one of the same view: it went dark."""
    b, a = frame_stats(before), frame_stats(after)
    if a.dark_fraction > 0.8 and a.dark_fraction - b.dark_fraction > 0.5:
        return [f"black: {a.dark_fraction:.0%} of the pixels are black, {b.dark_fraction:.0%} were before"]
    return []


def frames_differ(a: np.ndarray, b: np.ndarray) -> tuple[bool, str]:
    """Whether two frames differ visibly: > 0.1% of the pixels changed by more than 24 levels in some channel."""
    if a.shape != b.shape:
        return True, f"shape {a.shape} -> {b.shape}"
    d = np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=2)
    changed = float((d > 24).mean())
    return changed > 0.001, f"{changed:.2%} of the pixels changed by > 24 levels (mean |diff| {d.mean():.2f})"


# --------------------------------------------------------------------------------------------------------------
# Chromium
# --------------------------------------------------------------------------------------------------------------


def browser_unavailable_reason() -> str | None:
    """None if headless Chromium can be driven here, else why not."""
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return f"the Python package playwright is not installed ({INSTALL_HINT})"
    if not (os.path.isfile(CHROMIUM) and os.access(CHROMIUM, os.X_OK)):
        return f"no Chromium at {CHROMIUM} ({INSTALL_HINT})"
    return None


def skip_or_fail(reason: str) -> None:
    """Skip a test that needs a missing part, except under CI=true, where a missing part is a failure."""
    import pytest

    if os.environ.get("CI", "").lower() == "true":
        pytest.fail(reason, pytrace=False)
    pytest.skip(reason)


def launch_chromium(playwright):
    return playwright.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)


# --------------------------------------------------------------------------------------------------------------
# JupyterLab server
# --------------------------------------------------------------------------------------------------------------


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


# User settings written into the isolated settings dir: no news/update toasts (they would ask the network and
# could cover widgets).
QUIET_SETTINGS = {
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
        "fetchNews": "false",
        "checkForUpdates": False,
    },
}

# Where widget comm messages (and so every slider callback) run: JupyterLab's setting commsOverSubshells.
# Lab 4.6 defaulted to a subshell thread per comm target (perCommTarget), Lab 4.7 to the main shell (disabled);
# anyone can choose any of the three. No test relies on the default: every server here is started with the mode
# it tests, written as a user setting.
COMMS_SETTING = "@jupyterlab/apputils-extension:kernels-settings"
COMMS_MODES = ("perComm", "perCommTarget", "disabled")
COMMS_ON_SUBSHELLS = ("perComm", "perCommTarget")


def user_settings(comms: str) -> dict:
    """The user settings files (path relative to the settings dir → JSON) for a server in comms mode ``comms``."""
    if comms not in COMMS_MODES:
        raise ValueError(f"comms must be one of {COMMS_MODES}, got {comms!r}")
    plugin, name = COMMS_SETTING.split(":")
    return {**QUIET_SETTINGS, f"{plugin}/{name}.jupyterlab-settings": {"commsOverSubshells": comms}}


class LabServer(ServerProcess):
    """A JupyterLab serving ``root_dir`` from this interpreter, isolated from the user's Jupyter settings.

    The kernelspec ``python3`` is written into the isolated data dir with ``argv[0] = sys.executable``, so
    notebooks run in this (the project's) environment whatever other kernelspecs the machine has.
    """

    def __init__(
        self,
        root_dir: Path,
        work_dir: Path,
        *,
        comms: str,
        base_url: str = "/",
        extra_args: list[str] = (),
        startup_timeout: float = 120.0,
    ):
        if not base_url.startswith("/") or not base_url.endswith("/"):
            raise ValueError(f"base_url must start and end with '/', got {base_url!r}")
        self.settings = user_settings(comms)
        self.comms = comms
        self.extra_args = list(extra_args)
        self.root_dir = Path(root_dir)
        self.work_dir = Path(work_dir)
        super().__init__(self.work_dir / "jupyterlab.log", startup_timeout)
        self.base_url = base_url
        self.token = secrets.token_hex(24)
        self.port = free_port()

    @property
    def url(self) -> str:
        """Base URL of the server, ending with '/', e.g. http://127.0.0.1:8888/user/student/."""
        return f"http://127.0.0.1:{self.port}{self.base_url}"

    def notebook_url(self, path: str) -> str:
        # ?reset: start from an empty workspace, so earlier tests' tabs (and kernels) are not restored.
        return f"{self.url}lab/tree/{path}?reset&token={self.token}"

    # -- environment ------------------------------------------------------------------------------------------
    def _prepare(self) -> dict:
        w = self.work_dir
        dirs = {name: w / name for name in ("config", "data", "runtime", "settings", "workspaces", "ipython")}
        for d in dirs.values():
            d.mkdir(parents=True, exist_ok=True)
        kdir = dirs["data"] / "kernels" / "python3"
        kdir.mkdir(parents=True, exist_ok=True)
        (kdir / "kernel.json").write_text(
            json.dumps(
                {
                    "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
                    "display_name": "Python 3 (ipykernel)",
                    "language": "python",
                    "metadata": {"debugger": True},
                },
                indent=1,
            )
        )
        for rel, content in self.settings.items():
            p = dirs["settings"] / rel
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_text(json.dumps(content))
        env = {k: v for k, v in os.environ.items() if not k.startswith(("JUPYTER", "JPY_"))}
        env.pop("IPYTHONDIR", None)
        env.update(
            JUPYTER_CONFIG_DIR=str(dirs["config"]),
            JUPYTER_DATA_DIR=str(dirs["data"]),
            # JUPYTER_PATH comes first even where the env's share/jupyter is preferred over the user's data
            # dir (jupyter_core does so inside a venv): our python3 kernelspec wins over every other one.
            JUPYTER_PATH=str(dirs["data"]),
            JUPYTER_RUNTIME_DIR=str(dirs["runtime"]),
            JUPYTERLAB_SETTINGS_DIR=str(dirs["settings"]),
            JUPYTERLAB_WORKSPACES_DIR=str(dirs["workspaces"]),
            IPYTHONDIR=str(dirs["ipython"]),
            PYTHONUNBUFFERED="1",
        )
        self._dirs = dirs
        return env

    def command(self) -> list[str]:
        """``jupyter lab`` with this server's options; ``extra_args`` replace any option they name again."""
        named = {a.split("=", 1)[0] for a in self.extra_args if a.startswith("--")}
        own = [a for a in self._own_options() if a.split("=", 1)[0] not in named]
        return [sys.executable, "-m", "jupyter", "lab", *own, *self.extra_args]

    def _own_options(self) -> list[str]:
        return [
            "--no-browser",
            "--ServerApp.ip=127.0.0.1",
            f"--ServerApp.port={self.port}",
            "--ServerApp.port_retries=0",
            f"--ServerApp.base_url={self.base_url}",
            f"--IdentityProvider.token={self.token}",
            f"--ServerApp.root_dir={self.root_dir}",
            "--LabApp.expose_app_in_browser=True",
            f"--LabApp.user_settings_dir={self._dirs['settings']}",
            f"--LabApp.workspaces_dir={self._dirs['workspaces']}",
            "--LabApp.news_url=",
            "--LabApp.extension_manager=readonly",  # no extension listing queries
        ] + (["--allow-root"] if hasattr(os, "geteuid") and os.geteuid() == 0 else [])  # fmt: skip

    def comms_in_force(self) -> str:
        """commsOverSubshells as this server's Lab applies it: the user's value, else the schema's default."""
        settings = self.api("GET", f"lab/api/settings/{COMMS_SETTING}")
        default = settings["schema"]["properties"]["commsOverSubshells"]["default"]
        return settings["settings"].get("commsOverSubshells", default)

    # -- lifecycle --------------------------------------------------------------------------------------------
    what = "jupyter lab"

    def start(self) -> "LabServer":
        """Start the server and wait until /api/status answers; on any failure, stop what was started.

        A free port can be taken by another process (a kernel's zmq socket, say) between :func:`free_port` and the
        server's bind; the server, started with ``port_retries=0``, then exits saying so, and it is started again
        on a new port (at most three times)."""
        env = self._prepare()

        def new_port() -> None:
            self.port = free_port()

        self.launch_on_free_ports(lambda: (self.command(), self.root_dir, env), new_port)
        return self

    def ready(self) -> bool:
        return isinstance(self.api("GET", "api/status", timeout=2), dict)

    def before_stop(self) -> None:
        self.shutdown_kernels()

    def api(self, method: str, path: str, body=None, timeout: float = 10):
        return http_json(self.url + path, method, self.token, body, timeout)

    def shutdown_kernels(self) -> None:
        """Shut down every session and kernel (between notebooks, to free the 2 cores)."""
        try:
            for s in self.api("GET", "api/sessions"):
                self.api("DELETE", f"api/sessions/{s['id']}", timeout=30)
            for k in self.api("GET", "api/kernels"):
                self.api("DELETE", f"api/kernels/{k['id']}", timeout=30)
        except NOT_YET:
            pass

    def kernel_rss_mib(self) -> float:
        """Resident memory of this server's kernels (MiB), e.g. after a notebook ran: what one notebook costs."""
        total = 0
        for p in self.descendants():
            try:
                if any("ipykernel" in a for a in p.cmdline()):
                    total += p.memory_info().rss
            except Exception:
                continue
        return round(total / 2**20, 1)


# A view of a 100k-triangle surface whose phase a slider moves (the benchmark's large case, and the browser test of
# drawing large meshes coarse while the hand moves).
LARGE_MESH = """\
import numpy as np
import ipywidgets as widgets
import coursekit.viz as viz
from coursekit.viz.benchmark import wavy_sheet

poses, faces = wavy_sheet(100_000, n_frames=1)
X, Y = poses[0][:, 0], poses[0][:, 1]


def sheet(phase):
    return np.column_stack([X, Y, 0.15 * np.sin(4 * X + phase) * np.cos(3 * Y - phase)])


surface = viz.Mesh(sheet(0.0), faces, color="#d8c3a5")
view = viz.View(surface, size=(600, 400), camera=[(1.6, -2.2, 2.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)])
print(surface)
controls = viz.bind(view, lambda phase: surface.update(points=sheet(phase)),
         phase=widgets.FloatSlider(value=0.0, min=0.0, max=6.28, step=0.01, description="phase"))
controls
"""


def code_notebook(*sources: str) -> nbformat.NotebookNode:
    """A notebook of these code cells, for the python3 kernel."""
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3 (ipykernel)", "language": "python"}
    nb.cells = [nbformat.v4.new_code_cell(src) for src in sources]
    return nb


def copy_notebooks(src: Path, dst: Path, pattern: str = "[0-9][0-9]_*.ipynb") -> list[str]:
    """Copy the notebooks dir (its notebooks and any data beside them) to ``dst``; return the notebook names."""
    dst.mkdir(parents=True, exist_ok=True)
    if src.is_dir():
        shutil.copytree(src, dst, dirs_exist_ok=True, ignore=shutil.ignore_patterns(".ipynb_checkpoints"))
    return sorted(p.name for p in dst.glob(pattern))


# --------------------------------------------------------------------------------------------------------------
# Driving one notebook in the page
# --------------------------------------------------------------------------------------------------------------

# JS helpers installed into the page once Lab has started; they find the notebook panel by its path.
_JS_HELPERS = r"""
() => {
  if (window.__ck) return true;
  const app = window.jupyterapp;
  const panelFor = (path) => {
    for (const w of app.shell.widgets('main')) {
      if (w.context && w.context.path === path && w.content && w.sessionContext) return w;
    }
    return null;
  };
  const cellInfo = (panel) => panel.content.widgets.map((cell, i) => {
    const m = cell.model;
    const info = {index: i, type: m.type, source: m.sharedModel.getSource(),
                  executionCount: null, prompt: '', outputs: []};
    if (m.type === 'code') {
      info.executionCount = m.executionCount;
      const p = cell.node.querySelector('.jp-InputPrompt');
      info.prompt = p ? p.textContent.trim() : '';
      for (let k = 0; k < m.outputs.length; k++) info.outputs.push(m.outputs.get(k).toJSON());
    }
    return info;
  });
  window.__ck = {
    panelFor,
    state(path) {
      const panel = panelFor(path);
      if (!panel) return {found: false};
      const s = panel.sessionContext;
      const kernel = s.session && s.session.kernel;
      return {
        found: true,
        ready: panel.context.isReady && s.isReady,
        kernel: kernel ? kernel.status : null,
        kernelName: kernel ? kernel.name : null,
        dialog: !!document.querySelector('.jp-Dialog'),
        dialogText: (document.querySelector('.jp-Dialog') || {}).innerText || '',
        cells: panel.content.widgets.length,
      };
    },
    cells(path) { return cellInfo(panelFor(path)); },
    // '' while all is well, else what went wrong: a dialog (kernel died, kernel choice) or a dead kernel.
    trouble(path) {
      const d = document.querySelector('.jp-Dialog');
      if (d) return 'JupyterLab shows a dialog: ' + d.innerText.replace(/\s+/g, ' ').trim();
      const s = window.__ck.state(path);
      if (s.found && ['dead', 'autorestarting', 'restarting', 'terminating'].includes(s.kernel))
        return `the kernel is ${s.kernel} (did it crash, e.g. a segfault in VTK without EGL/OSMesa?)`;
      return '';
    },
    // Record every error and stderr message the kernel publishes, whatever it answers: a widget callback's
    // traceback goes out with the comm message as parent, and no cell output shows it.
    watch(path) {
      const kernel = panelFor(path).sessionContext.session.kernel;
      if (window.__ck_watched === kernel) return true;
      window.__ck_watched = kernel;
      window.__ck_iopub = window.__ck_iopub || [];
      kernel.iopubMessage.connect((_, msg) => {
        const t = msg.header.msg_type, c = msg.content || {};
        if (t === 'error' || (t === 'stream' && c.name === 'stderr')) {
          window.__ck_iopub.push({type: t, parent: (msg.parent_header || {}).msg_type || '',
                                  text: t === 'error'
                                    ? `${c.ename}: ${c.evalue}\n${(c.traceback || []).join('\n')}` : c.text});
        }
      });
      return true;
    },
    runAll(path) {
      const panel = panelFor(path);
      app.shell.activateById(panel.id);
      window.__ck_run = undefined;
      app.commands.execute('notebook:run-all-cells').then(
        (r) => { window.__ck_run = {ok: true, result: r === undefined ? null : r}; },
        (e) => { window.__ck_run = {ok: false, error: String(e)}; });
      return true;
    },
  };
  return true;
}
"""

_JS_READ_IMG = r"""
async (img) => {
  if (img.__ck) {  // drawn in the page: what it shows now, as a JPEG of the quality the kernel's frames had
    const src = img.__ck.snapshot('image/jpeg', 0.85);
    return {src: 'frames:' + img.__ck.count(), data: src.split(',')[1], naturalWidth: img.clientWidth,
            naturalHeight: img.clientHeight, type: 'image/jpeg'};
  }
  if (!img.complete) await new Promise((res) => { img.addEventListener('load', res, {once: true});
                                                   img.addEventListener('error', res, {once: true}); });
  const src = img.src;
  const r = await fetch(src);
  const b = new Uint8Array(await r.arrayBuffer());
  let s = '';
  for (let i = 0; i < b.length; i += 0x8000) s += String.fromCharCode.apply(null, b.subarray(i, i + 0x8000));
  return {src, data: btoa(s), naturalWidth: img.naturalWidth, naturalHeight: img.naturalHeight,
          type: r.headers.get('content-type') || ''};
}
"""


_JS_FRAME_KEY = "(v) => v.__ck ? 'frames:' + v.__ck.count() : v.src"


class LabPage:
    """One notebook opened in a Playwright page."""

    def __init__(self, page, server: LabServer, path: str, timeout_s: float = 180.0):
        self.page = page
        self.server = server
        self.path = path
        self.timeout_ms = int(timeout_s * 1000)

    # -- opening and running ----------------------------------------------------------------------------------
    def open(self) -> dict:
        """Load Lab at the notebook's URL and wait for its kernel to be idle; return timings (s)."""
        t0 = time.monotonic()
        self.page.goto(self.server.notebook_url(self.path), wait_until="domcontentloaded", timeout=self.timeout_ms)
        return {"page_loaded": round(time.monotonic() - t0, 2), **self.attach(t0)}

    def attach(self, t0: float | None = None) -> dict:
        """In a page that already shows Lab with this notebook (e.g. after an nbgitpuller link), wait for Lab,
        install the helpers, wait for the notebook's kernel to be idle; return timings (s)."""
        t = {}
        t0 = time.monotonic() if t0 is None else t0
        self.page.wait_for_function("() => window.jupyterapp && window.jupyterapp.shell", timeout=self.timeout_ms)
        self.page.evaluate("() => window.jupyterapp.restored")
        t["lab_restored"] = round(time.monotonic() - t0, 2)
        self.page.evaluate(_JS_HELPERS)
        self.wait_kernel_idle()
        self.page.evaluate("(p) => window.__ck.watch(p)", self.path)
        t["kernel_idle"] = round(time.monotonic() - t0, 2)
        return t

    def state(self) -> dict:
        return self.page.evaluate("(p) => window.__ck.state(p)", self.path)

    def _wait(self, condition_js: str, what: str, timeout_ms: int | None = None, arg=None):
        """Wait until ``condition_js`` (a JS expression of ``p``, the path, and ``a``, ``arg``) is truthy; stop
        early with an AssertionError if Lab shows a dialog or the kernel died."""
        handle = self.page.wait_for_function(
            f"""([p, a]) => {{ const t = window.__ck.trouble(p); if (t) return {{trouble: t}};
                               const r = ({condition_js}); return r ? {{ok: r}} : false; }}""",
            arg=[self.path, arg],
            timeout=self.timeout_ms if timeout_ms is None else timeout_ms,
            polling=100,
        )
        result = handle.json_value()
        if "trouble" in result:
            raise AssertionError(f"{self.path}: while waiting for {what}, {result['trouble']}")
        return result["ok"]

    def wait_kernel_idle(self) -> dict:
        """Wait until the notebook is open, its kernel started and idle."""
        return self._wait(
            "(() => { const s = window.__ck.state(p); return s.found && s.ready && s.kernel === 'idle' && s; })()",
            "an idle kernel",
        )

    def run_all(self) -> list[dict]:
        """Run all cells; wait until the run finished, no cell shows [*] and the kernel is idle. Return cells."""
        self.start_run_all()
        return self.wait_run_all()

    def start_run_all(self) -> None:
        """Start running all cells and return at once (several pages can run at the same time)."""
        self.page.evaluate("(p) => window.__ck.runAll(p)", self.path)

    def wait_run_all(self) -> list[dict]:
        """Wait for the run that :meth:`start_run_all` started; return the cells."""
        self._wait(
            "window.__ck_run !== undefined && window.__ck.state(p).kernel === 'idle' && "
            "window.__ck.cells(p).every((c) => c.type !== 'code' || !c.prompt.includes('*'))",
            "all cells to run",
        )
        run = self.page.evaluate("() => window.__ck_run")
        if not run.get("ok"):
            raise AssertionError(f"{self.path}: notebook:run-all-cells failed: {run.get('error')}")
        return self.cells()

    def cells(self) -> list[dict]:
        return self.page.evaluate("(p) => window.__ck.cells(p)", self.path)

    # -- errors -----------------------------------------------------------------------------------------------
    def errors(self, cells: list[dict] | None = None) -> list[str]:
        """Every error this notebook shows: error outputs, stderr tracebacks (model and DOM, Output widgets
        included), and code cells that were not executed (a run stops at the first failing cell)."""
        cells = self.cells() if cells is None else cells
        found = []
        for c in cells:
            if c["type"] != "code":
                continue
            first_line = c["source"].strip().splitlines()[0][:60] if c["source"].strip() else ""
            where = f"cell {c['index']} ({first_line})"
            if c["source"].strip() and c["executionCount"] is None:
                found.append(f"{where}: not executed")
            for o in c["outputs"]:
                if o.get("output_type") == "error":
                    tb = "\n".join(o.get("traceback", []))
                    found.append(f"{where}: {o.get('ename')}: {o.get('evalue')}\n{_strip_ansi(tb)}")
                elif o.get("output_type") == "stream" and o.get("name") == "stderr":
                    text = o.get("text", "")
                    text = "".join(text) if isinstance(text, list) else text
                    if "Traceback" in text or "Error" in text:
                        found.append(f"{where}: stderr:\n{text}")
        dom = self.page.evaluate(
            """() => Array.from(document.querySelectorAll(
                   ".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.stderr'],"
                   + " .jp-OutputArea-output[data-mime-type='application/vnd.jupyter.error']"))
                 .map((e) => ({mime: e.getAttribute('data-mime-type'), text: e.innerText}))"""
        )
        dom += self.page.evaluate(
            """() => Array.from(document.querySelectorAll(
                   ".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.widget-view+json']"))
                 .filter((e) => e.innerText.includes('Error displaying widget'))
                 .map((e) => ({mime: 'widget', text: e.innerText}))"""
        )
        for d in dom:
            if d["mime"] in ("widget", "application/vnd.jupyter.error") or "Traceback" in d["text"]:
                text = d["text"].strip()
                if not any(text[:200] in f for f in found):
                    found.append(f"page output ({d['mime']}):\n{text}")
        return found

    def kernel_errors(self) -> list[str]:
        """Errors and stderr tracebacks the kernel sent in answer to anything but a cell's execution (widget
        callbacks, comm messages): they appear in no cell output, so a student would never see them."""
        msgs = self.page.evaluate("() => window.__ck_iopub || []")
        out = []
        for m in msgs:
            text = m.get("text") or ""
            text = "".join(text) if isinstance(text, list) else text
            if m.get("parent") == "execute_request":
                continue  # shown in the cell's output: errors() reports it
            if m["type"] == "error" or any(w in text for w in ("Traceback", "Error", "Exception")):
                text = _strip_ansi(text)
                text = text if len(text) < 3000 else text[:1000] + "\n[...]\n" + text[-2000:]
                out.append(f"kernel {m['type']} (in answer to {m.get('parent') or 'no request'}):\n{text}")
        return out[:3] + ([f"[{len(out) - 3} more]"] if len(out) > 3 else [])

    def stderr_outputs(self, cells: list[dict]) -> list[str]:
        out = []
        for c in cells:
            for o in c.get("outputs", []):
                if o.get("output_type") == "stream" and o.get("name") == "stderr":
                    t = o.get("text", "")
                    out.append(f"cell {c['index']}: " + ("".join(t) if isinstance(t, list) else t))
        return out

    # -- 3D views ---------------------------------------------------------------------------------------------
    def wait_widgets_rendered(self) -> None:
        """Wait until every widget output in the notebook has rendered (its view is attached)."""
        self._wait(
            """Array.from(document.querySelectorAll(
                 ".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.widget-view+json']"))
               .every((o) => o.querySelector('.jupyter-widgets, .widget-image, img, .lm-Widget')
                             || o.innerText.includes('Error displaying widget'))""",
            "the widgets to render",
        )

    def views(self):
        return self.page.locator(f".jp-Notebook {VIEW_SELECTOR}")

    def read_view(self, index: int) -> dict:
        """The frame shown by view ``index``: src, bytes and decoded RGB (retried if the blob was replaced)."""
        view = self.views().nth(index)
        last_exc = None
        for _ in range(20):
            try:
                r = view.evaluate(_JS_READ_IMG)
                r["bytes"] = base64.b64decode(r["data"])
                r["rgb"] = decode_image(r["bytes"])
                return r
            except Exception as exc:  # a blob URL revoked between reading src and fetching it: read again
                last_exc = exc
                self.page.wait_for_timeout(100)
        raise AssertionError(f"could not read the pixels of view {index}: {last_exc}")

    def view_src(self, index: int) -> str:
        """What identifies the frame view ``index`` shows: an <img>'s src, or a drawn view's frame count."""
        return self.views().nth(index).evaluate(_JS_FRAME_KEY)

    def view_state(self, index: int) -> dict:
        """A drawn view's own account of what it shows (``el.__ck.state()``: seq, tag, alt, digest, camera)."""
        return self.views().nth(index).evaluate("(v) => v.__ck ? v.__ck.state() : null")

    def slider_handles_near(self, index: int):
        """The slider handles in the same cell as view ``index``, else every slider handle in the notebook."""
        cell = (
            self.views()
            .nth(index)
            .locator("xpath=ancestor::div[contains(concat(' ', normalize-space(@class), ' '), ' jp-Cell ')][1]")
        )
        handles = cell.locator(SLIDER_HANDLE_SELECTOR)
        if handles.count() == 0:
            handles = self.page.locator(f".jp-Notebook {SLIDER_HANDLE_SELECTOR}")
        return handles

    def drag(self, handle, distance: float) -> None:
        """Drag a slider handle by ``distance`` px towards larger values (right, or up for vertical sliders)."""
        handle.scroll_into_view_if_needed(timeout=self.timeout_ms)
        box = handle.bounding_box()
        if box is None:
            raise AssertionError("slider handle has no bounding box (not displayed)")
        vertical = handle.evaluate("(h) => !!h.closest('.widget-vslider')")
        x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        m = self.page.mouse
        m.move(x, y)
        m.down()
        if vertical:
            m.move(x, y - distance, steps=8)
        else:
            m.move(x + distance, y, steps=8)
        m.up()

    def drag_view(self, index: int, dx: float, dy: float) -> None:
        """Press the mouse in the middle of view ``index`` and drag by ``(dx, dy)`` px, as a student rotates it."""
        view = self.views().nth(index)
        view.scroll_into_view_if_needed(timeout=self.timeout_ms)
        box = view.bounding_box()
        if box is None:
            raise AssertionError(f"view {index} has no bounding box (not displayed)")
        x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        m = self.page.mouse
        m.move(x, y)
        m.down()
        m.move(x + dx, y + dy, steps=10)
        m.up()

    def slider_readout(self, handle) -> str:
        return handle.evaluate(
            """(h) => { const s = h.closest('.widget-slider');
                        const r = s && s.querySelector('.widget-readout');
                        return r ? (r.value !== undefined && r.value !== '' ? r.value : r.textContent) : ''; }"""
        )

    def count_frames(self, index: int) -> None:
        """From now on, record the time of every new frame view ``index`` shows (see :meth:`frames_seen`)."""
        self.views().nth(index).evaluate(
            """(img) => { if (img.__ck) { img.__ck_from = img.__ck.frames.length; return; }
                         img.__ck_frames = []; if (img.__ck_observer) img.__ck_observer.disconnect();
                         img.__ck_observer = new MutationObserver(() => img.__ck_frames.push(performance.now()));
                         img.__ck_observer.observe(img, {attributes: true, attributeFilter: ['src']}); }"""
        )

    def frames_seen(self, index: int) -> list[float]:
        """The times (ms, page clock) of the frames view ``index`` showed since :meth:`count_frames`."""
        return (
            self.views()
            .nth(index)
            .evaluate(
                "(img) => img.__ck ? img.__ck.frames.slice(img.__ck_from || 0).map((f) => f.t)"
                " : (img.__ck_frames || [])"
            )
        )

    def kernel_execute(self, code: str, timeout_s: float = 60.0) -> str:
        """Run ``code`` in this notebook's kernel (not in a cell) and return what it printed to stdout; an error
        in the kernel raises AssertionError with its traceback."""
        r = self.page.evaluate(
            """async ([p, code, ms]) => {
                 const kernel = window.__ck.panelFor(p).sessionContext.session.kernel;
                 const future = kernel.requestExecute({code, silent: false, store_history: false});
                 let out = '', err = '';
                 future.onIOPub = (msg) => {
                   const t = msg.header.msg_type, c = msg.content;
                   if (t === 'stream' && c.name === 'stdout') out += c.text;
                   if (t === 'error') err += `${c.ename}: ${c.evalue}\\n${(c.traceback || []).join('\\n')}`;
                 };
                 const timer = new Promise((_, rej) => setTimeout(() => rej(new Error('timed out')), ms));
                 await Promise.race([future.done, timer]);
                 return {out, err};
               }""",
            [self.path, code, int(timeout_s * 1000)],
        )
        if r["err"]:
            raise AssertionError(f"{self.path}: the kernel raised:\n{_strip_ansi(r['err'])}")
        return r["out"]

    def wait_src_change(self, index: int, old_src: str, timeout_s: float) -> None:
        """Wait until view ``index`` shows a new src, or stop early when the kernel reports an error outside
        cell outputs (a failing callback would otherwise only show as a time-out)."""
        self._wait(
            """(() => { const [sel, i, old] = a; const v = document.querySelectorAll('.jp-Notebook ' + sel)[i];
                        if (v && v.__ck && 'frames:' + v.__ck.count() !== old) return true;
                        if (v && v.src && v.src !== old && v.complete) return true;
                        return (window.__ck_iopub || []).some((m) => m.parent !== 'execute_request'
                          && (m.type === 'error' || /Traceback|Error|Exception/.test(m.text || ''))); })()""",
            "a new frame",
            timeout_ms=int(timeout_s * 1000),
            arg=[VIEW_SELECTOR, index, old_src],
        )
        if self.view_src(index) == old_src:
            raise AssertionError("no new frame")

    def wait_src_settled(self, index: int, quiet_s: float = 1.0, timeout_s: float = 60.0) -> None:
        """Wait until view ``index`` has shown the same src for ``quiet_s`` (the last queued frame arrived)."""
        self._wait(
            """(() => { const [sel, i, quietMs] = a; const v = document.querySelectorAll('.jp-Notebook ' + sel)[i];
                        if (!v) return false;
                        const now = performance.now();
                        const key = v.__ck ? 'frames:' + v.__ck.count() : v.src;
                        if (window.__ck_src !== key) {
                          window.__ck_src = key; window.__ck_since = now; return false;
                        }
                        return (v.__ck || v.complete) && now - window.__ck_since >= quietMs; })()""",
            "the view to settle",
            timeout_ms=int(timeout_s * 1000),
            arg=[VIEW_SELECTOR, index, quiet_s * 1000],
        )


def _strip_ansi(s: str) -> str:
    import re

    return re.sub(r"\x1b\[[0-9;]*m", "", s)


# --------------------------------------------------------------------------------------------------------------
# The whole per-notebook check
# --------------------------------------------------------------------------------------------------------------

# Text in the server log that means something broke on the server side or a kernel died there (the kernels'
# own Python tracebacks go to the page over iopub, see LabPage.kernel_errors).
LOG_ERROR_MARKERS = ("Traceback (most recent call last)", "Exception in comm", "Segmentation fault")


def exercise_notebook(
    page,
    server: LabServer,
    path: str,
    expect_view: bool,
    artifacts: Path,
    drag_px: float = 40.0,
    frame_timeout_s: float = 30.0,
    mouse: bool = True,
) -> dict:
    """Open ``path``, run all cells, check for errors, check every 3D view before and after dragging a slider.

    With ``mouse``, a drag on the first view must rotate it (coursekit views; the harness's own demos are bare
    image widgets with no mouse handling, so they pass ``mouse=False``).

    Raises AssertionError with the reason on the first failed check.  Screenshots and frames go to
    ``artifacts``; the returned dict (also written as report.json there) has the timings and frame stats.
    """
    shutil.rmtree(artifacts, ignore_errors=True)  # no stale screenshots from an earlier run
    artifacts.mkdir(parents=True)
    t0 = time.monotonic()
    log0 = server.log_size()
    lp = LabPage(page, server, path)
    report: dict = {"notebook": path, "base_url": server.base_url, "views": []}

    def lap(name):
        report[name] = round(time.monotonic() - t0, 2)

    def shot(name):
        try:
            page.screenshot(path=str(artifacts / name), full_page=True)
        except Exception:
            pass

    try:
        report["open"] = lp.open()
        lap("open_s")
        cells = lp.run_all()
        lap("run_all_s")
        lp.wait_widgets_rendered()
        report["stderr"] = lp.stderr_outputs(cells)
        for text in report["stderr"]:  # not an error, but students see it: say so in pytest's summary
            warnings.warn(f"{path}: stderr output in {text[:500]}", UserWarning, stacklevel=2)
        errors = lp.errors(cells)
        assert not errors, f"{path}: cells show errors:\n" + "\n\n".join(errors)

        n = lp.views().count()
        report["n_views"] = n
        if expect_view:
            assert n >= 1, f"{path}: no 3D view ({VIEW_SELECTOR}) in the outputs after running all cells"
        shot("page-before.png")
        dragged = 0
        for i in range(n):
            v: dict = {"index": i}
            report["views"].append(v)
            view = lp.views().nth(i)
            view.scroll_into_view_if_needed(timeout=lp.timeout_ms)
            box = view.bounding_box()
            assert box and box["width"] >= 32 and box["height"] >= 32, f"{path}: view {i} is not displayed: {box}"
            before = lp.read_view(i)
            _save_frame(artifacts, f"view{i}-before", before, view)
            v["before"] = frame_stats(before["rgb"]).as_dict()
            problems = frame_problems(before["rgb"])
            assert not problems, f"{path}: view {i}'s first frame is implausible: {problems}; stats {v['before']}"

            handles = lp.slider_handles_near(i)
            if handles.count() == 0:
                continue
            handle = handles.first
            readout0 = lp.slider_readout(handle)
            lp.drag(handle, drag_px)
            if lp.slider_readout(handle) == readout0:  # handle was at its maximum: drag the other way
                lp.drag(handle, -drag_px)
            readout1 = lp.slider_readout(handle)
            v["slider"] = [readout0, readout1]
            assert readout1 != readout0, f"{path}: dragging the slider by ±{drag_px} px did not change its value"
            t_drag = time.monotonic()
            try:
                lp.wait_src_change(i, before["src"], frame_timeout_s)
            except Exception as exc:
                said = "\n".join(lp.kernel_errors())
                said = f"; the kernel said:\n{said}" if said else ""
                raise AssertionError(
                    f"{path}: view {i} showed no new frame within {frame_timeout_s:.0f} s "
                    f"after the slider moved {readout0} -> {readout1} ({exc}){said}"
                ) from exc
            v["first_new_frame_s"] = round(time.monotonic() - t_drag, 3)
            lp.wait_src_settled(i, timeout_s=frame_timeout_s)
            after = lp.read_view(i)
            _save_frame(artifacts, f"view{i}-after", after, view)
            v["after"] = frame_stats(after["rgb"]).as_dict()
            problems = frame_problems(after["rgb"]) + frame_change_problems(before["rgb"], after["rgb"])
            assert not problems, (
                f"{path}: view {i}'s frame after moving the slider {readout0} -> {readout1} "
                f"is implausible: {problems}; stats {v['after']}"
            )
            changed, how = frames_differ(before["rgb"], after["rgb"])
            v["change"] = how
            assert changed, f"{path}: view {i} did not change visibly after the slider moved: {how}"
            dragged += 1
            if (
                mouse and i == 0
            ):  # the mouse: a drag on the picture rotates the camera (or, where a notebook says so, the object)
                src0 = after["src"]
                lp.drag_view(i, 60, 30)
                try:
                    lp.wait_src_change(i, src0, frame_timeout_s)
                except Exception as exc:
                    raise AssertionError(
                        f"{path}: view {i} showed no new frame within {frame_timeout_s:.0f} s "
                        f"after a mouse drag on it ({exc})"
                    ) from exc
                lp.wait_src_settled(i, timeout_s=frame_timeout_s)
                rotated = lp.read_view(i)
                _save_frame(artifacts, f"view{i}-mouse", rotated, view)
                problems = frame_problems(rotated["rgb"]) + frame_change_problems(after["rgb"], rotated["rgb"])
                assert not problems, f"{path}: view {i}'s frame after a mouse drag is implausible: {problems}"
                changed, how = frames_differ(after["rgb"], rotated["rgb"])
                v["mouse_change"] = how
                assert changed, f"{path}: view {i} did not change after a mouse drag on it: {how}"
        if expect_view:
            assert dragged >= 1, f"{path}: no slider next to any 3D view, so no view could be exercised"
        report["n_dragged"] = dragged
        lap("views_s")
        shot("page-after.png")

        errors = lp.errors()
        assert not errors, f"{path}: errors shown after moving the sliders:\n" + "\n\n".join(errors)
        errors = lp.kernel_errors()
        assert not errors, f"{path}: the kernel reported errors outside cell outputs:\n" + "\n\n".join(errors)
        log = server.log_since(log0)
        bad = [m for m in LOG_ERROR_MARKERS if m in log]
        assert not bad, f"{path}: the kernel/server log shows {bad}:\n{log[-4000:]}"
        rss = getattr(server, "kernel_rss_mib", None)
        report["kernel_rss_mib"] = rss() if rss else None  # what the notebook's kernel holds, for deploy/ sizing
        report["ok"] = True
        return report
    except BaseException as exc:
        report["ok"] = False
        report["failure"] = str(exc)[:4000]
        shot("page-failure.png")
        raise
    finally:
        lap("total_s")
        (artifacts / "report.json").write_text(json.dumps(report, indent=1, default=str))


def _save_frame(artifacts: Path, stem: str, frame: dict, view) -> None:
    ext = "png" if frame["bytes"][:4] == b"\x89PNG" else "jpg"
    (artifacts / f"{stem}.{ext}").write_bytes(frame["bytes"])  # the frame as the kernel sent it
    try:
        view.screenshot(path=str(artifacts / f"{stem}-screen.png"))  # as the browser shows it
    except Exception:
        pass
