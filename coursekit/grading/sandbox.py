"""Run one submission's worker in its own resource-limited process, isolated as far as the machine allows.

Every worker is a fresh ``python -I -S -B`` (no site, no user site, no ``PYTHON*`` variables) whose
``sys.path`` is given explicitly (the standard library, the site-packages with numpy, coursekit's parent
folder), started with ``start_new_session=True`` (its own session and process group, killed as a whole)
and a stripped environment (``PATH``, ``LANG``, ``HOME`` = its working directory, one BLAS/OpenMP thread).
Its stdin is the job file (opened by the grader; the path is not visible to it), its stdout and stderr go
to one pipe the grader drains and caps, and its results come back as JSON lines on a separate pipe
(fd 3) — plain data only, parsed and size-capped here.

The worker lowers its own resource limits before it runs any student code (the address space, CPU
seconds, processes, file size, open files, no core files). When the grader runs as root the worker also
switches to an unprivileged uid of its own (one per concurrent worker, so the process cap counts only its
processes — ``RLIMIT_NPROC`` is not enforced for root) wherever that uid can still read Python.

Isolation levels (:func:`detect_isolation`, recorded in every result):

``"bubblewrap"``
    ``bwrap`` (Debian package ``bubblewrap``) is installed and verified to work here: new network, pid,
    ipc and uts namespaces (no network at all, only its own processes visible, all of them killed with
    it), a private filesystem (read-only: ``/usr``, the Python installation, its site-packages and the
    coursekit package; a small private tmpfs for ``/tmp`` and for the working directory ``/home/student``;
    nothing else — no other submission, no grader output, no home directory).
``"rlimits"``
    no usable ``bwrap``: resource limits, a private temporary working directory, a stripped environment
    and the process group only. Student code then can see the file system (as the uid it runs as).
"""

from __future__ import annotations

import collections
import errno
import json
import os
import selectors
import shutil
import signal
import subprocess
import sys
import sysconfig
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

__all__ = ["Limits", "Isolation", "detect_isolation", "WorkerProcess", "worker_paths"]

_MAX_EVENT_BYTES = 48 * 1024 * 1024  # one JSON line from the worker
_MAX_TOTAL_BYTES = 256 * 1024 * 1024  # everything one worker may send back
_MAX_EVENTS = 200_000  # messages from one worker (a case sends three)
_OUTPUT_KEEP = 64 * 1024  # raw stdout/stderr bytes kept for diagnostics (the rest is drained and dropped)


@dataclass(frozen=True)
class Limits:
    """Resource limits of one worker process.

    ``memory_mb``: address space (``RLIMIT_AS``); ``cpu_seconds``: CPU time of the whole worker
    (``RLIMIT_CPU``, a backstop: the grader enforces wall-clock budgets per function); ``processes``:
    ``RLIMIT_NPROC`` (effective when the worker does not run as root); ``file_mb``: largest file it may
    write (``RLIMIT_FSIZE``); ``open_files``: ``RLIMIT_NOFILE``; ``tmp_mb``: size of each private tmpfs
    (``/tmp`` and the working directory) under bubblewrap.
    """

    memory_mb: int = 1024
    cpu_seconds: float = 120.0
    processes: int = 16
    file_mb: int = 16
    open_files: int = 64
    tmp_mb: int = 64

    def to_json(self) -> dict:
        return {
            "memory_bytes": int(self.memory_mb) * 1024 * 1024,
            "cpu_seconds": max(1, int(self.cpu_seconds + 0.999)),
            "processes": int(self.processes),
            "file_bytes": int(self.file_mb) * 1024 * 1024,
            "open_files": int(self.open_files),
        }


@dataclass(frozen=True)
class Isolation:
    """What confines a worker: ``level`` (``"bubblewrap"`` or ``"rlimits"``), a sentence for the results,
    whether it runs as its own unprivileged uid (``drop_uid``), and why a stronger level is unavailable."""

    level: str
    bwrap: str | None = None
    drop_uid: bool = False
    root: bool = False
    reason: str = ""

    def describe(self, limits: Limits | None = None, *, uid: int | None = None) -> str:
        if self.level == "bubblewrap":
            s = "bubblewrap: no network, private filesystem, own pid namespace"
        else:
            s = "rlimits only: no network or filesystem isolation"
            if self.reason:
                s += f" ({self.reason})"
        parts = []
        if limits is not None:
            parts.append(f"{limits.memory_mb} MB memory")
            if uid not in (None, 0):
                parts.append(f"{limits.processes} processes")
            parts.append(f"{limits.file_mb} MB files")
        s += "; rlimits" + (" (" + ", ".join(parts) + ")" if parts else "")
        if uid not in (None, 0) and self.root:
            s += f"; unprivileged uid {uid}"
        elif uid == 0:
            s += "; runs as root, so the process cap is not enforced"
        return s


def worker_paths() -> list[str]:
    """The ``sys.path`` the worker gets: the standard library, site-packages, coursekit's parent folder."""
    paths: list[str] = []
    for p in sys.path:
        if p and os.path.isdir(p) and (p.endswith(("site-packages", "dist-packages", "lib-dynload")) or "/lib/python" in p):
            paths.append(os.path.realpath(p))
    for key in ("stdlib", "platstdlib", "purelib", "platlib"):
        p = sysconfig.get_paths().get(key)
        if p and os.path.isdir(p):
            paths.append(os.path.realpath(p))
    import coursekit

    pkg_parent = os.path.dirname(os.path.dirname(os.path.realpath(coursekit.__file__)))
    out = [pkg_parent]
    for p in paths:
        if p not in out:
            out.append(p)
    return out


def _python() -> str:
    return os.path.realpath(sys.executable)


def _coursekit_dir() -> str:
    import coursekit

    return os.path.dirname(os.path.realpath(coursekit.__file__))


def _readable_by_others(path: str) -> bool:
    """Could an unprivileged uid read ``path`` (every ancestor searchable by 'other', the file readable)?"""
    p = Path(path).resolve()
    try:
        for anc in list(p.parents)[::-1] + [p]:
            st = anc.stat()
            if anc.is_dir():
                if not st.st_mode & 0o001:
                    return False
            elif not st.st_mode & 0o004:
                return False
    except OSError:
        return False
    return True


def _bind_roots() -> list[str]:
    """Host folders the worker needs read-only: the Python installation, site-packages, coursekit."""
    # The base installation (not a virtualenv's own folder: its site-packages come from worker_paths()).
    roots = {os.path.realpath(sys.base_prefix), os.path.dirname(_python())}
    for p in worker_paths():
        roots.add(p)
    roots.discard(os.path.dirname(_coursekit_dir()))
    roots.add(_coursekit_dir())
    # Drop anything inside another root, and system folders /usr already covers.
    out = []
    for r in sorted(roots, key=len):
        if r.startswith("/usr/") or r == "/usr":
            continue
        if any(r == o or r.startswith(o + "/") for o in out):
            continue
        out.append(r)
    return out


WORKDIR = "/home/student"  # the worker's working directory (and HOME) inside bubblewrap


def _bwrap_args(limits: Limits, cwd_inside: str = WORKDIR) -> list[str]:
    """The bubblewrap command prefix (everything up to the command)."""
    args = ["--unshare-net", "--unshare-pid", "--unshare-ipc", "--unshare-uts", "--unshare-cgroup-try"]
    if os.geteuid() != 0:
        args.append("--unshare-user")
    args += ["--die-with-parent", "--new-session", "--hostname", "sandbox"]
    size = str(int(limits.tmp_mb) * 1024 * 1024)
    # The private tmpfs first, so that read-only binds below (a venv under /tmp, say) stay visible.
    args += ["--perms", "1777", "--size", size, "--tmpfs", "/tmp"]
    args += ["--perms", "0755", "--dir", "/home"]
    args += ["--perms", "0777", "--size", size, "--tmpfs", cwd_inside]
    args += ["--ro-bind", "/usr", "/usr"]
    for d in ("/lib", "/lib64", "/lib32", "/libx32", "/bin", "/sbin"):
        if os.path.islink(d):
            args += ["--symlink", os.readlink(d), d]
        elif os.path.isdir(d):
            args += ["--ro-bind", d, d]
    made: set[str] = {"/", "/usr", "/tmp", "/home", cwd_inside}
    for root in _bind_roots():
        # Parents created by bwrap would be 0700 for an unprivileged uid: make them 0755 first.
        parts = Path(root).parts
        for k in range(2, len(parts)):
            anc = str(Path(*parts[:k]))
            if anc not in made:
                args += ["--perms", "0755", "--dir", anc]
                made.add(anc)
        args += ["--ro-bind", root, root]
        made.add(root)
    args += ["--proc", "/proc", "--dev", "/dev", "--chdir", cwd_inside]
    return args


_ISOLATION_LOCK = threading.Lock()
_ISOLATION_CACHE: dict[str, Isolation] = {}


def detect_isolation(mode: str = "auto") -> Isolation:
    """The strongest isolation that works here (verified once per process and cached).

    ``mode``: ``"auto"`` (bubblewrap if it works, else rlimits), ``"bubblewrap"`` (required; raises
    ``RuntimeError`` if it does not work) or ``"rlimits"``. The bubblewrap probe runs the real Python in
    the real sandbox and checks that the network is down, that a file of the grader's is invisible and
    that the sandbox is writable where it should be.
    """
    if mode not in ("auto", "bubblewrap", "rlimits"):
        raise ValueError(f"isolation must be 'auto', 'bubblewrap' or 'rlimits', got {mode!r}")
    with _ISOLATION_LOCK:
        if mode in _ISOLATION_CACHE:
            return _ISOLATION_CACHE[mode]
        root = os.geteuid() == 0
        drop = root and all(_readable_by_others(p) for p in [_python()] + worker_paths())
        rl = Isolation("rlimits", drop_uid=drop, root=root)
        if mode == "rlimits":
            iso = rl
        else:
            bwrap = shutil.which("bwrap")
            why = ""
            if bwrap is None:
                why = "bwrap is not installed (Debian: apt-get install bubblewrap)"
            else:
                why = _probe_bwrap(bwrap)
            if not why:
                iso = Isolation("bubblewrap", bwrap=bwrap, drop_uid=root, root=root)
            elif mode == "bubblewrap":
                raise RuntimeError(f"bubblewrap isolation is not available: {why}")
            else:
                iso = Isolation("rlimits", drop_uid=drop, root=root, reason=why)
        _ISOLATION_CACHE[mode] = iso
        return iso


_PROBE = r"""
import os, socket, sys
out = {}
try:
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM); s.settimeout(1)
    out["net"] = s.connect_ex(("1.1.1.1", 80))
except OSError as e:
    out["net"] = e.errno
out["secret_visible"] = os.path.exists(sys.argv[1])
open("probe.txt", "w").write("ok")
out["cwd"] = os.getcwd()
print(repr(out))
"""


def _probe_bwrap(bwrap: str) -> str:
    """Empty if bubblewrap confines the real Python as intended here, else why not."""
    with tempfile.TemporaryDirectory(prefix="coursekit-probe-") as d:
        secret = os.path.join(d, "grader-only")
        Path(secret).write_text("x")
        cmd = [bwrap] + _bwrap_args(Limits()) + [_python(), "-I", "-S", "-B", "-c", _PROBE, secret]
        try:
            r = subprocess.run(cmd, capture_output=True, text=True, timeout=30, env=_env(WORKDIR), stdin=subprocess.DEVNULL)
        except (OSError, subprocess.TimeoutExpired) as exc:
            return f"bwrap does not start here: {exc}"
        if r.returncode != 0:
            return f"bwrap does not run here (exit {r.returncode}: {r.stderr.strip()[:200]})"
        try:
            import ast

            res = ast.literal_eval(r.stdout.strip().splitlines()[-1])
        except (ValueError, SyntaxError, IndexError):
            return f"bwrap probe printed {r.stdout[:100]!r}"
        if res.get("secret_visible"):
            return "bwrap did not hide the grader's files"
        if res.get("net") == 0:
            return "bwrap did not cut the network"
        if res.get("cwd") != WORKDIR:
            return "bwrap did not set the working directory"
    return ""


def _env(home: str) -> dict[str, str]:
    env = {
        "PATH": "/usr/bin:/bin",
        "LANG": "C.UTF-8",
        "LC_ALL": "C.UTF-8",
        "HOME": home,
        "TMPDIR": "/tmp",
        "OPENBLAS_NUM_THREADS": "1",
        "OMP_NUM_THREADS": "1",
        "MKL_NUM_THREADS": "1",
        "NUMEXPR_NUM_THREADS": "1",
        "VECLIB_MAXIMUM_THREADS": "1",
        "MPLBACKEND": "Agg",
        "PYTHONHASHSEED": "0",
        "PYTHONDONTWRITEBYTECODE": "1",
        "PYTHONIOENCODING": "utf-8",
    }
    return env


# A pool of uids for workers when the grader is root: one per concurrent worker, so that each worker's
# process cap counts only its own processes.
_UID_LOCK = threading.Lock()
_UID_BASE = 200_000 + (os.getpid() % 20_000) * 64
_UIDS_FREE = list(range(_UID_BASE + 63, _UID_BASE - 1, -1))


def _take_uid() -> int:
    with _UID_LOCK:
        return _UIDS_FREE.pop() if _UIDS_FREE else _UID_BASE + 63


def _give_uid(uid: int) -> None:
    with _UID_LOCK:
        if uid not in _UIDS_FREE and _UID_BASE <= uid < _UID_BASE + 64:
            _UIDS_FREE.append(uid)


_BOOT = (
    "import sys, json; sys.path[:0] = json.loads(sys.argv[1]); "
    "from coursekit.grading.worker import main; main()"
)


class WorkerProcess:
    """One running worker. Use as a context manager; read events with :meth:`next_event`.

    ``job`` is the JSON-ready job (see :mod:`coursekit.grading.worker`); limits and the uid are added
    here. Events are dicts parsed from the worker's JSON lines; :meth:`next_event` also returns
    ``{"event": "deadline"}`` when ``deadline`` (a ``time.monotonic()`` value) passes and
    ``{"event": "exit", "returncode": rc}`` once the worker is gone and everything it sent was read.
    """

    def __init__(self, job: dict, *, limits: Limits, isolation: Isolation) -> None:
        self.isolation = isolation
        self.limits = limits
        self.uid: int | None = _take_uid() if isolation.drop_uid else None
        self._host_dir = tempfile.mkdtemp(prefix="coursekit-worker-")
        os.chmod(self._host_dir, 0o700)
        job = dict(job)
        job["limits"] = limits.to_json()
        job["uid"] = self.uid
        job_path = os.path.join(self._host_dir, "job.json")
        with open(job_path, "w", encoding="utf-8") as f:
            json.dump(job, f, separators=(",", ":"), allow_nan=True)
        if isolation.level == "bubblewrap":
            workdir = WORKDIR
            prefix = [isolation.bwrap or "bwrap"] + _bwrap_args(limits, workdir)
            cwd = None
        else:
            workdir = os.path.join(self._host_dir, "work")
            os.mkdir(workdir)
            if self.uid is not None:
                os.chown(workdir, self.uid, self.uid)
            os.chmod(workdir, 0o700)
            prefix = []
            cwd = workdir
        cmd = prefix + [_python(), "-I", "-S", "-B", "-c", _BOOT, json.dumps(worker_paths())]
        r_res, w_res = os.pipe()
        r_out, w_out = os.pipe()
        self._stdin = open(job_path, "rb")
        try:
            self.proc = self._spawn(cmd, w_res, w_out, cwd, workdir)
        finally:
            os.close(w_res)
            os.close(w_out)
            self._stdin.close()
        self.started = time.monotonic()
        self._res = r_res
        self._out = r_out
        os.set_blocking(r_res, False)
        os.set_blocking(r_out, False)
        self._sel = selectors.DefaultSelector()
        self._sel.register(r_res, selectors.EVENT_READ, "res")
        self._sel.register(r_out, selectors.EVENT_READ, "out")
        self._buf = bytearray()
        self._events: collections.deque[dict] = collections.deque()
        self._n_events = 0
        self._total = 0
        self._output = bytearray()
        self.output_bytes = 0
        self._res_open = True
        self._out_open = True
        self.returncode: int | None = None
        self.killed = False
        self.overflow: str | None = None

    def _spawn(self, cmd: list[str], w_res: int, w_out: int, cwd: str | None, workdir: str) -> subprocess.Popen:
        # No preexec_fn (unsafe with threads): the worker learns its result fd from the environment and
        # sets its own limits before running student code.
        env = _env(workdir)
        env["COURSEKIT_RESULT_FD"] = str(w_res)
        return subprocess.Popen(
            cmd,
            stdin=self._stdin,
            stdout=w_out,
            stderr=w_out,
            cwd=cwd,
            env=env,
            start_new_session=True,
            close_fds=True,
            pass_fds=(w_res,),
        )

    # ------------------------------------------------------------------ reading
    def _read_available(self, timeout: float) -> None:
        if not (self._res_open or self._out_open):
            if timeout > 0:
                time.sleep(min(timeout, 0.05))
            return
        for key, _ in self._sel.select(max(0.0, timeout)):
            fd = key.fileobj
            try:
                chunk = os.read(fd, 1 << 20)
            except BlockingIOError:
                continue
            except OSError:
                chunk = b""
            if key.data == "out":
                if not chunk:
                    self._close("out")
                    continue
                self.output_bytes += len(chunk)
                room = _OUTPUT_KEEP - len(self._output)
                if room > 0:
                    self._output += chunk[:room]
                continue
            if not chunk:
                self._close("res")
                continue
            self._total += len(chunk)
            if self._total > _MAX_TOTAL_BYTES:
                self.overflow = f"the worker sent more than {_MAX_TOTAL_BYTES // (1024 * 1024)} MB of results"
                self.kill()
                self._close("res")
                continue
            self._buf += chunk
            while True:
                nl = self._buf.find(b"\n")
                if nl < 0:
                    if len(self._buf) > _MAX_EVENT_BYTES:
                        self.overflow = f"a result larger than {_MAX_EVENT_BYTES // (1024 * 1024)} MB"
                        self.kill()
                        self._close("res")
                        self._buf.clear()
                    break
                line = bytes(self._buf[:nl])
                del self._buf[: nl + 1]
                if not line.strip():
                    continue
                try:
                    ev = json.loads(line)
                except (ValueError, RecursionError):
                    ev = {"event": "garbage", "bytes": len(line)}
                if not isinstance(ev, dict) or not isinstance(ev.get("event"), str):
                    ev = {"event": "garbage", "bytes": len(line)}
                self._n_events += 1
                if self._n_events > _MAX_EVENTS:
                    self.overflow = f"the worker sent more than {_MAX_EVENTS} messages"
                    self.kill()
                    self._close("res")
                    self._buf.clear()
                    break
                self._events.append(ev)

    def _close(self, which: str) -> None:
        fd = self._res if which == "res" else self._out
        if (self._res_open if which == "res" else self._out_open):
            try:
                self._sel.unregister(fd)
            except (KeyError, ValueError):
                pass
            if which == "res":
                self._res_open = False
            else:
                self._out_open = False

    def next_event(self, deadline: float) -> dict:
        """The next event, ``{"event": "deadline"}`` once ``deadline`` passes, or ``{"event": "exit"}``."""
        while True:
            if self._events:
                return self._events.popleft()
            if self.returncode is not None and not self._res_open:
                return {"event": "exit", "returncode": self.returncode}
            now = time.monotonic()
            if now >= deadline:
                return {"event": "deadline"}
            if self.returncode is None:
                rc = self.proc.poll()
                if rc is not None:
                    self._finish(rc)
                    continue
            self._read_available(min(0.05, deadline - now))

    def _finish(self, rc: int) -> None:
        """The main process is gone: kill what is left of its group, read what it already sent."""
        self.returncode = rc
        self._killpg()
        end = time.monotonic() + 0.5
        while self._res_open and time.monotonic() < end:
            self._read_available(0.02)
        self._close("res")
        end = time.monotonic() + 0.1
        while self._out_open and time.monotonic() < end:
            self._read_available(0.02)

    def _killpg(self) -> None:
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
        except OSError as exc:  # pragma: no cover
            if exc.errno != errno.ESRCH:
                raise

    def kill(self) -> None:
        """Kill the worker's whole process group (and with bubblewrap, its pid namespace)."""
        self.killed = True
        self._killpg()
        try:
            self.proc.kill()
        except OSError:
            pass

    def output(self) -> str:
        """The first bytes the worker wrote to its raw stdout/stderr (interpreter crashes, faulthandler)."""
        return self._output.decode("utf-8", "replace")

    def close(self) -> None:
        if self.returncode is None:
            self.kill()
            try:
                rc = self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:  # pragma: no cover - SIGKILL does not wait
                rc = -9
            self.returncode = rc
        self._killpg()
        for fd in (self._res, self._out):
            try:
                self._sel.unregister(fd)
            except (KeyError, ValueError):
                pass
            try:
                os.close(fd)
            except OSError:
                pass
        self._sel.close()
        shutil.rmtree(self._host_dir, ignore_errors=True)
        if self.uid is not None:
            _give_uid(self.uid)
            self.uid = None

    def __enter__(self) -> "WorkerProcess":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()
