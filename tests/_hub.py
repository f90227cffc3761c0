"""A real JupyterHub on this machine for the multi-user test (tests/test_hub.py).

The parts a class runs, from the registries: ``jupyterhub`` (PyPI) with ``configurable-http-proxy`` (npm, locked
in package-lock.json, installed by `make test` into node_modules/), the ``DummyAuthenticator`` (any password for
the allowed students) and ``SimpleLocalProcessSpawner`` (one single-user server per student as a local process,
home under the hub's work dir): no system users, no containers. Each student's server is the real
``jupyterhub-singleuser`` of this environment with nbgitpuller enabled, exactly what deploy/Dockerfile's image
runs, so a student gets the course through an nbgitpuller link as on Zero to JupyterHub.

``HubUser`` stands in for tests/_lab.py's ``LabServer`` (``url``, ``base_url``, ``notebook_url``, ``api``,
``log_size``/``log_since``), so ``_lab.LabPage`` drives a student's notebook unchanged, and it finds the
student's processes (server and kernels) for memory and CPU figures.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import subprocess
import sys
import textwrap
import urllib.parse
from pathlib import Path

import _lab
from _process import NOT_YET, ServerProcess, http_json

REPO = Path(__file__).resolve().parents[1]
CHP = REPO / "node_modules" / ".bin" / "configurable-http-proxy"
BIN = Path(sys.executable).parent


def hub_unavailable_reason() -> str | None:
    """None if a hub can run here, else why not (the test skips, or fails under CI=true)."""
    try:
        import jupyterhub  # noqa: F401
        import nbgitpuller  # noqa: F401
    except ImportError as exc:
        return f"{exc.name} is not installed (make test installs the locked test set)"
    if not (BIN / "jupyterhub-singleuser").exists():
        return f"no jupyterhub-singleuser in {BIN}"
    if not CHP.exists():
        return f"configurable-http-proxy is not installed at {CHP} (make test runs `npm ci`; it needs Node.js 20+)"
    if shutil.which("node") is None:
        return "node is not on PATH (configurable-http-proxy needs Node.js 20+)"
    if shutil.which("git") is None:
        return "git is not on PATH (nbgitpuller clones the course with git)"
    return None


def with_repo(default_url: str, repo: str) -> str:
    """An nbgitpuller URL (``/git-pull?repo=…&…``) with its ``repo`` replaced, everything else as it was."""
    path, _, query = default_url.partition("?")
    params = urllib.parse.parse_qsl(query, keep_blank_values=True)
    if path.rstrip("/").split("/")[-1] != "git-pull" or "repo" not in dict(params):
        raise ValueError(f"not an nbgitpuller link: {default_url!r}")
    return path + "?" + urllib.parse.urlencode([(k, repo if k == "repo" else v) for k, v in params])


def make_course_repo(dst: Path, parts: dict[str, Path]) -> Path:
    """A git repository at ``dst`` holding a copy of ``parts`` ({name in repo: source dir}), one commit on
    branch main: the course as an instructor publishes it for nbgitpuller."""
    dst.mkdir(parents=True)
    for name, src in parts.items():
        shutil.copytree(src, dst / name, ignore=shutil.ignore_patterns(".ipynb_checkpoints", "__pycache__"))
    git = [
        "git",
        "-C",
        str(dst),
        "-c",
        "user.name=instructor",
        "-c",
        "user.email=instructor@example.org",
        "-c",
        "init.defaultBranch=main",
        "-c",
        "commit.gpgsign=false",
    ]
    for args in (["init", "-q"], ["add", "-A"], ["commit", "-q", "-m", "the course"]):
        subprocess.run(git + args, check=True, capture_output=True)
    return dst


class Hub(ServerProcess):
    """JupyterHub on 127.0.0.1 at a free port, with its proxy, database and students' homes under ``work_dir``.

    ``students``: {name: commsOverSubshells mode}; each student's Lab user settings are written into their home
    before the hub starts, so every student runs a mode the test chose (never a default).
    """

    def __init__(
        self, work_dir: Path, students: dict[str, str], default_url: str = "/lab", startup_timeout: float = 120.0
    ):
        self.work_dir = Path(work_dir)
        super().__init__(self.work_dir / "jupyterhub.log", startup_timeout)
        self.students = dict(students)
        self.default_url = default_url  # where a student's server opens (deploy/config.yaml: nbgitpuller)
        self._pick_ports()
        self.token = secrets.token_hex(24)  # a service's token with the scopes the test needs

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}/"

    def home(self, name: str) -> Path:
        return self.work_dir / "home" / name

    # -- configuration ----------------------------------------------------------------------------------------
    def config(self) -> str:
        """jupyterhub_config.py: every setting the test depends on is written here, none is left to a default
        that could change under it."""
        allow_root = ["--allow-root"] if hasattr(os, "geteuid") and os.geteuid() == 0 else []
        args = [
            "--LabApp.expose_app_in_browser=True",
            "--LabApp.news_url=",
            "--LabApp.extension_manager=readonly",
            *allow_root,
        ]
        environment = {
            # The image's PATH: its python (and the kernelspec's `python`) is this environment's.
            "PATH": os.pathsep.join([str(BIN), os.environ.get("PATH", "/usr/bin:/bin")]),
            "VTK_DEFAULT_OPENGL_WINDOW": os.environ.get("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow"),
            "PYVISTA_OFF_SCREEN": "true",
            "PYTHONUNBUFFERED": "1",
        }
        w = self.work_dir
        return textwrap.dedent(f"""\
            c = get_config()  # noqa
            c.JupyterHub.bind_url = {self.url!r}
            c.JupyterHub.hub_ip = "127.0.0.1"
            c.JupyterHub.hub_port = {self.hub_port}
            c.ConfigurableHTTPProxy.command = [{str(CHP)!r}]
            c.ConfigurableHTTPProxy.api_url = "http://127.0.0.1:{self.proxy_api_port}"
            c.ConfigurableHTTPProxy.auth_token = {secrets.token_hex(24)!r}
            c.ConfigurableHTTPProxy.should_start = True
            c.JupyterHub.db_url = "sqlite:///{w / "jupyterhub.sqlite"}"
            c.JupyterHub.cookie_secret_file = {str(w / "cookie_secret")!r}
            c.JupyterHub.pid_file = {str(w / "jupyterhub.pid")!r}
            c.JupyterHub.cleanup_servers = True
            c.JupyterHub.cleanup_proxy = True

            c.JupyterHub.authenticator_class = "dummy"
            c.Authenticator.allowed_users = {set(self.students)!r}
            c.JupyterHub.spawner_class = "simple"
            c.SimpleLocalProcessSpawner.home_dir_template = {str(w / "home" / "{username}")!r}
            c.Spawner.cmd = [{str(BIN / "jupyterhub-singleuser")!r}]
            c.Spawner.default_url = {self.default_url!r}
            c.Spawner.args = {args!r}
            c.Spawner.environment = {environment!r}
            c.Spawner.start_timeout = 180
            c.Spawner.http_timeout = 180

            c.JupyterHub.services = [{{"name": "coursekit-test", "api_token": {self.token!r}}}]
            c.JupyterHub.load_roles = [{{
                "name": "coursekit-test",
                "services": ["coursekit-test"],
                "scopes": ["admin:users", "admin:servers", "access:servers", "read:users"],
            }}]
            """)

    def _write_user_settings(self) -> None:
        for name, comms in self.students.items():
            settings = self.home(name) / ".jupyter" / "lab" / "user-settings"
            for rel, content in _lab.user_settings(comms).items():
                p = settings / rel
                p.parent.mkdir(parents=True, exist_ok=True)
                p.write_text(json.dumps(content))

    # -- lifecycle --------------------------------------------------------------------------------------------
    what = "jupyterhub"

    def start(self) -> "Hub":
        """Write the config and the students' settings, start the hub, wait until its API answers through the
        proxy; on any failure, stop what was started."""
        self.work_dir.mkdir(parents=True, exist_ok=True)
        self._write_user_settings()
        cfg = self.work_dir / "jupyterhub_config.py"
        env = {k: v for k, v in os.environ.items() if not k.startswith(("JUPYTER", "JPY_", "CONFIGPROXY"))}
        env["PATH"] = os.pathsep.join([str(BIN), str(CHP.parent), env.get("PATH", "/usr/bin:/bin")])

        def prepare() -> tuple[list[str], Path, dict]:
            cfg.write_text(self.config())  # with the ports of this attempt
            return [sys.executable, "-m", "jupyterhub", "-f", str(cfg)], self.work_dir, env

        self.launch_on_free_ports(prepare, self._pick_ports)
        return self

    def _pick_ports(self) -> None:
        self.port, self.hub_port, self.proxy_api_port = (_lab.free_port() for _ in range(3))

    def ready(self) -> bool:
        return "version" in self.api("GET", "", timeout=2)

    def before_stop(self) -> None:
        for name in self.students:  # each student's server, through the hub, before the hub itself
            try:
                self.api("DELETE", f"users/{name}/server", timeout=30)
            except NOT_YET:
                pass

    def api(self, method: str, path: str, body=None, timeout: float = 30):
        """The hub's REST API (``hub/api/<path>``) with the test service's token."""
        return http_json(self.url + "hub/api/" + path, method, self.token, body, timeout)

    def user(self, name: str) -> "HubUser":
        if name not in self.students:
            raise ValueError(f"{name!r} is not one of this hub's students {sorted(self.students)}")
        return HubUser(self, name)


class HubUser:
    """One student's single-user server behind the hub, shaped like ``_lab.LabServer`` for ``_lab.LabPage``."""

    def __init__(self, hub: Hub, name: str):
        self.hub = hub
        self.name = name
        self.base_url = f"/user/{name}/"
        self.url = hub.url.rstrip("/") + self.base_url

    def notebook_url(self, path: str) -> str:
        return f"{self.url}lab/tree/{urllib.parse.quote(path)}"  # the browser is logged in: no token in it

    def api(self, method: str, path: str, body=None, timeout: float = 30):
        """The student's server's REST API (``/user/<name>/<path>``), with the test service's token."""
        return http_json(self.url + path, method, self.hub.token, body, timeout)

    def log_size(self) -> int:
        return self.hub.log_size()

    def log_since(self, offset: int) -> str:
        return self.hub.log_since(offset)

    def processes(self) -> list:
        """This student's single-user server and everything it started (kernels): psutil Processes."""
        import psutil

        servers = []
        for p in psutil.process_iter(["cmdline"]):
            try:
                if (
                    any("jupyterhub-singleuser" in a for a in (p.info["cmdline"] or []))
                    and p.environ().get("JUPYTERHUB_USER") == self.name
                ):
                    servers.append(p)
            except (psutil.NoSuchProcess, psutil.AccessDenied):
                continue
        out = []
        for s in servers:
            out.append(s)
            try:
                out += s.children(recursive=True)
            except psutil.NoSuchProcess:
                pass
        return out
