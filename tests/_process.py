"""What the test servers share (tests/_lab.py's JupyterLab, tests/_hub.py's JupyterHub): a process group of its
own with a log file, started and waited for until it answers, and stopped with everything it started.
"""

from __future__ import annotations

import contextlib
import http.client
import json
import os
import signal
import subprocess
import time
import urllib.error
import urllib.request
from pathlib import Path
from typing import Callable

# What a server that is not up yet answers with: keep polling. An answer that is not HTTP at all
# (http.client.HTTPException) is another process on the port, such as a kernel's zmq socket that took it between
# free_port() and the server's bind: the server then exits, and its start says so (launch_on_free_ports picks
# new ports).
NOT_YET = (OSError, urllib.error.URLError, ValueError, http.client.HTTPException)


def http_json(url: str, method: str = "GET", token: str | None = None, body=None, timeout: float = 10):
    """A JSON request with Jupyter's ``Authorization: token …`` header; the decoded answer, or None if empty."""
    headers = {"Content-Type": "application/json"}
    if token:
        headers["Authorization"] = f"token {token}"
    req = urllib.request.Request(
        url, method=method, headers=headers, data=None if body is None else json.dumps(body).encode()
    )
    with urllib.request.urlopen(req, timeout=timeout) as r:
        raw = r.read()
    return json.loads(raw) if raw else None


class ServerProcess:
    """A server process whose output goes to ``log_path``; subclasses say what ``ready()`` means and what to
    shut down politely first (``before_stop``)."""

    what = "the server"

    def __init__(self, log_path: Path, startup_timeout: float):
        self.log_path = Path(log_path)
        self.startup_timeout = startup_timeout
        self.proc: subprocess.Popen | None = None
        self._log_file = None

    # -- to override -------------------------------------------------------------------------------------------
    def ready(self) -> bool:
        raise NotImplementedError

    def before_stop(self) -> None:
        """Called while the server still runs, before it is signalled (e.g. shut its kernels down)."""

    # -- lifecycle ---------------------------------------------------------------------------------------------
    def launch(self, command: list[str], cwd: Path, env: dict) -> None:
        """Start ``command`` in a session of its own and wait until :meth:`ready`; on any failure, stop what was
        started and raise with the log's tail."""
        offset = self.log_size()
        try:
            self._log_file = open(self.log_path, "ab")
            self.proc = subprocess.Popen(
                command,
                cwd=cwd,
                env=env,
                stdin=subprocess.DEVNULL,
                stdout=self._log_file,
                stderr=subprocess.STDOUT,
                start_new_session=True,
            )  # stop() signals the whole group
            deadline = time.monotonic() + self.startup_timeout
            last = None
            while time.monotonic() < deadline:
                if self.proc.poll() is not None:
                    raise RuntimeError(f"{self.what} exited with {self.proc.returncode}; log:\n{self.log_tail()}")
                if self.port_taken(self.log_since(offset)):  # e.g. the proxy's listen failed but the hub runs on
                    raise RuntimeError(f"{self.what} could not bind a port it was given; log:\n{self.log_tail()}")
                try:
                    if self.ready():
                        return
                except NOT_YET as exc:
                    last = exc
                time.sleep(0.2)  # polling interval for the condition "the server answers"
            raise RuntimeError(
                f"{self.what} did not answer in {self.startup_timeout:.0f} s ({last}); log:\n{self.log_tail()}"
            )
        except BaseException:
            self.stop(polite=False)
            raise

    # what a server (Jupyter, JupyterHub, node's configurable-http-proxy) logs when a port it was given is taken
    PORT_TAKEN = ("is already in use", "Address already in use", "EADDRINUSE")

    def launch_on_free_ports(
        self, prepare: Callable[[], tuple[list[str], Path, dict]], new_ports: Callable[[], None], attempts: int = 3
    ) -> None:
        """:meth:`launch` what ``prepare()`` returns (command, cwd, env); if the server exits because a port it was
        given is taken (another process bound it between ``free_port()`` and the server's bind: a kernel's zmq
        socket, say), ``new_ports()`` picks others and it is started again, at most ``attempts`` times."""
        for attempt in range(attempts):
            offset = self.log_size()
            try:
                self.launch(*prepare())
                return
            except RuntimeError:
                if attempt == attempts - 1 or not self.port_taken(self.log_since(offset)):
                    raise
                new_ports()

    def port_taken(self, log: str) -> bool:
        """Whether ``log`` says a port the server was given is taken."""
        return any(s in log for s in self.PORT_TAKEN)

    @contextlib.contextmanager
    def running(self, keep_log: Path):
        """``with server.running(path):`` start the server, and when the block ends stop it and keep a copy of
        its log at ``path`` (a test's artifacts)."""
        self.start()
        try:
            yield self
        finally:
            self.stop()
            Path(keep_log).parent.mkdir(parents=True, exist_ok=True)
            Path(keep_log).write_text(self.log_path.read_text("utf-8", "replace") if self.log_path.exists() else "")

    def start(self) -> "ServerProcess":
        raise NotImplementedError

    def descendants(self) -> list:
        """Every process the server started (psutil Processes; empty if it is not running)."""
        try:
            import psutil

            return psutil.Process(self.proc.pid).children(recursive=True)
        except Exception:
            return []

    def stop(self, polite: bool = True) -> None:
        """Stop the server, its process group, and every process it started (kernels and single-user servers
        run in sessions of their own, so they are remembered by pid first); ``polite=False`` skips
        :meth:`before_stop` (a server that never answered has nothing to shut down through its API)."""
        if self.proc is None:
            return
        if self.proc.poll() is None:
            if polite:
                self.before_stop()
            children = self.descendants()
            try:
                os.killpg(self.proc.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
            try:
                self.proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                try:
                    os.killpg(self.proc.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                self.proc.wait(timeout=10)
            for child in children:
                try:
                    if child.is_running():
                        child.kill()
                except Exception:
                    pass
        if self._log_file is not None:
            self._log_file.close()
            self._log_file = None
        self.proc = None

    # -- the log -----------------------------------------------------------------------------------------------
    def log_size(self) -> int:
        return self.log_path.stat().st_size if self.log_path.exists() else 0

    def log_since(self, offset: int) -> str:
        with open(self.log_path, "rb") as f:
            f.seek(offset)
            return f.read().decode("utf-8", "replace")

    def log_tail(self, n: int = 80) -> str:
        if not self.log_path.exists():
            return ""
        return "\n".join(self.log_path.read_text("utf-8", "replace").splitlines()[-n:])
