"""The worker: runs one submission's functions on the cases, inside the sandbox, and reports plain data.

Started by :class:`coursekit.grading.sandbox.WorkerProcess` as ``python -I -S -B -c <boot> <sys.path>``;
never imported by the grader itself. It

1. reads the job (JSON) from stdin, imports numpy, coursekit and the modules the cases need;
2. sets its own resource limits (and, started as root, switches to the unprivileged uid it was given)
   — all before any student code runs;
3. runs the submission's kept top-level statements one by one (a failing one is reported and skipped; a
   ``def``/``class`` whose decorator fails is retried without its decorators; display-only imports are
   bound to inert stand-ins), with its output captured;
4. calls each function on each case, with fresh inputs decoded from the job, its stdout/stderr captured
   and capped, and reports the encoded return value or the exception. A function with a ``driver`` (a name
   of ``coursekit.grading.drivers.DRIVERS``, resolved before any student code runs) is called through it:
   the case's value is ``driver(fn, *args, **kwargs)``, plain data built by trusted code;
5. writes one JSON line per event to its result fd (``COURSEKIT_RESULT_FD``) and leaves with ``os._exit``.

Job: ``{"module": {"filename", "source", "statements": [{"code", "line", "kind", "names"}], "future": [...],
"skip": [index, ...]}, "preload": [module, ...], "tripwires": ["coursekit.mod.name", ...], "functions":
[{"name", "driver": name | None, "cases": [{"index", "args", "kwargs"}]}], "output_keep": int, "limits": {...},
"uid": int | None}``.

Events: ``ready``, ``stmt`` (about to run statement *index*), ``stmt_error``, ``loaded``, ``function``
(found or not), ``case_start``, ``case`` (``ok`` with ``value``, or ``error``), ``reference_call``,
``cpu_limit``, ``done``. Nothing the worker sends is trusted beyond being data: the grader decodes it with
:mod:`coursekit.grading.codec` and compares it with the reference in its own process.
"""

from __future__ import annotations

import json
import os
import sys
import time

_RESULT_FD = int(os.environ.get("COURSEKIT_RESULT_FD", "3"))
_write = os.write  # bound now: student code may monkeypatch os
_dumps = json.dumps
_exit = os._exit
_FILENAME = "<submission>"


def _send(event: dict) -> None:
    try:
        data = _dumps(event, separators=(",", ":"), allow_nan=True, ensure_ascii=True).encode("ascii") + b"\n"
    except (TypeError, ValueError) as exc:  # pragma: no cover - events are built from encoded data
        data = _dumps({"event": "worker_error", "message": f"unencodable event: {exc}"}).encode() + b"\n"
    view = memoryview(data)
    while view:
        try:
            n = _write(_RESULT_FD, view)
        except InterruptedError:  # pragma: no cover
            continue
        except OSError:
            _exit(70)
        view = view[n:]


class _Sink:
    """A text stream that keeps the first ``keep`` characters and counts the rest (never blocks, never grows)."""

    encoding = "utf-8"
    errors = "replace"

    def __init__(self, keep: int) -> None:
        self.keep = keep
        self.parts: list[str] = []
        self.kept = 0
        self.total = 0

    def write(self, s) -> int:
        if not isinstance(s, str):
            s = str(s)
        n = len(s)
        self.total += n
        if self.kept < self.keep:
            piece = s[: self.keep - self.kept]
            self.parts.append(piece)
            self.kept += len(piece)
        return n

    def writelines(self, lines) -> None:
        for ln in lines:
            self.write(ln)

    def flush(self) -> None:
        pass

    def isatty(self) -> bool:
        return False

    def readable(self) -> bool:
        return False

    def writable(self) -> bool:
        return True

    def fileno(self) -> int:
        import io

        raise io.UnsupportedOperation("output is captured while grading")

    def text(self) -> str:
        return "".join(self.parts)


class _Stub:
    """Stands in for display-only modules (matplotlib, pyvista, ipywidgets…): every use does nothing."""

    def __init__(self, name: str = "stub") -> None:
        object.__setattr__(self, "_name", name)

    def __getattr__(self, name: str) -> "_Stub":
        if name.startswith("__") and name.endswith("__"):
            raise AttributeError(name)
        return _Stub(f"{self._name}.{name}")

    def __setattr__(self, name, value) -> None:
        pass

    def __call__(self, *args, **kwargs):
        # Used as a decorator (@interact, @widgets.interact(...)): hand the function back.
        if len(args) == 1 and not kwargs and callable(args[0]) and not isinstance(args[0], _Stub):
            return args[0]
        return _Stub(self._name + "()")

    def __iter__(self):
        return iter(())

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> bool:
        return False

    def __getitem__(self, key) -> "_Stub":
        return _Stub(self._name + "[]")

    def __bool__(self) -> bool:
        return False

    def __repr__(self) -> str:
        return f"<{self._name}: display disabled while grading>"


def _error(exc: BaseException, *, limit: int = 8) -> dict:
    import traceback

    try:
        msg = str(exc)
    except BaseException:  # noqa: BLE001 - a student's __str__ may raise
        msg = "<message could not be read>"
    if isinstance(exc, SystemExit):
        msg = f"sys.exit({exc.code!r}) was called" if not msg or msg == str(exc.code) else msg
    try:
        frames = traceback.extract_tb(exc.__traceback__)
    except BaseException:  # noqa: BLE001
        frames = []
    student = [[f.lineno or 0, str(f.name), (f.line or "")[:200]] for f in frames if f.filename == _FILENAME]
    outside = ""
    if frames and frames[-1].filename != _FILENAME:
        fn = frames[-1].filename.replace("\\", "/")
        for marker in ("site-packages/", "/lib/python3"):
            if marker in fn:
                fn = fn.split(marker, 1)[1]
                break
        outside = fn
    try:
        mro = [k.__name__ for k in type(exc).__mro__ if isinstance(getattr(k, "__name__", None), str)][:12]
    except BaseException:  # noqa: BLE001
        mro = []
    try:  # notes (a driver's "at step 3 of 10") belong to the message
        notes = getattr(exc, "__notes__", None)
        if type(notes) is list:
            extra = [n[:200] for n in notes[:3] if type(n) is str and n]
            if extra:
                msg = f"{msg} ({'; '.join(extra)})" if msg else "; ".join(extra)
    except BaseException:  # noqa: BLE001
        pass
    return {
        "type": type(exc).__name__ if isinstance(type(exc).__name__, str) else "Exception",
        "mro": mro,
        "message": msg[:2000],
        "traceback": student[-limit:],
        "raised_in": outside,
        "not_implemented": isinstance(exc, NotImplementedError),
        "memory": isinstance(exc, MemoryError),
        "exit": isinstance(exc, SystemExit),
    }


def _set_limits(limits: dict, uid: int | None) -> dict:
    import resource
    import signal

    done = {}
    if uid is not None and os.getuid() == 0:
        try:
            os.setgroups([])
            os.setresgid(uid, uid, uid)
            os.setresuid(uid, uid, uid)
        except OSError as exc:
            _send({"event": "worker_error", "message": f"could not switch to uid {uid}: {exc}"})
            _exit(71)
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(38, 1, 0, 0, 0)  # PR_SET_NO_NEW_PRIVS: no new privileges through setuid programs
        libc.prctl(1, signal.SIGKILL, 0, 0, 0)  # PR_SET_PDEATHSIG (after the uid switch, which clears it)
    except Exception:  # noqa: BLE001
        pass
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # an oversized write fails instead of killing us

    def _cpu(signum, frame):
        _send({"event": "cpu_limit"})
        _exit(72)

    signal.signal(signal.SIGXCPU, _cpu)

    def setl(name: str, soft: int, hard: int | None = None) -> None:
        res = getattr(resource, name, None)
        if res is None:
            return
        try:
            resource.setrlimit(res, (soft, soft if hard is None else hard))
            done[name] = soft
        except (ValueError, OSError):
            pass

    if "memory_bytes" in limits:
        setl("RLIMIT_AS", limits["memory_bytes"])
    if "cpu_seconds" in limits:
        setl("RLIMIT_CPU", limits["cpu_seconds"], limits["cpu_seconds"] + 2)
    if "file_bytes" in limits:
        setl("RLIMIT_FSIZE", limits["file_bytes"])
    if "open_files" in limits:
        setl("RLIMIT_NOFILE", max(limits["open_files"], 16))
    setl("RLIMIT_CORE", 0)
    if "processes" in limits:
        setl("RLIMIT_NPROC", limits["processes"])
    return done


def _install_tripwires(targets: list[str], state: dict) -> None:
    """Wrap coursekit's reference functions so calls *from the submission* are reported."""
    import functools
    import importlib

    for dotted in targets:
        mod_name, _, attr = dotted.rpartition(".")
        try:
            mod = importlib.import_module(mod_name)
            orig = getattr(mod, attr)
        except Exception:  # noqa: BLE001
            continue
        if not callable(orig):
            continue

        def make(orig=orig, dotted=dotted):
            @functools.wraps(orig)
            def wrapper(*args, **kwargs):
                try:
                    caller = sys._getframe(1).f_code.co_filename
                except Exception:  # noqa: BLE001
                    caller = ""
                if caller == _FILENAME:
                    key = (state.get("function"), dotted)
                    if key not in state["reported"]:
                        state["reported"].add(key)
                        _send({"event": "reference_call", "function": state.get("function"), "target": dotted})
                return orig(*args, **kwargs)

            del wrapper.__wrapped__  # the original must not be one attribute away from the submission
            return wrapper

        w = make()
        for name, m in list(sys.modules.items()):
            if (name == "coursekit" or name.startswith("coursekit.")) and not name.startswith("coursekit.grading"):
                try:
                    if getattr(m, attr, None) is orig:
                        setattr(m, attr, w)
                except Exception:  # noqa: BLE001
                    pass


def _compile(code: str, line: int, flags: int, *, strip_decorators: bool = False):
    import ast
    import warnings

    src = "\n" * (line - 1) + code
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if strip_decorators:
            tree = ast.parse(src)
            for node in tree.body:
                if hasattr(node, "decorator_list"):
                    node.decorator_list = []
            return compile(tree, _FILENAME, "exec", flags=flags, dont_inherit=True)
        return compile(src, _FILENAME, "exec", flags=flags, dont_inherit=True)


def main() -> None:
    raw = sys.stdin.buffer.read()
    try:
        os.close(0)
    except OSError:
        pass
    job = json.loads(raw)
    del raw
    keep = int(job.get("output_keep", 2000))

    import builtins
    import importlib
    import linecache

    import numpy  # noqa: F401 - preloaded for speed

    for name in job.get("preload", []):
        try:
            importlib.import_module(name)
        except Exception as exc:  # noqa: BLE001
            _send({"event": "worker_error", "message": f"could not import {name}: {exc}"})
    from coursekit.grading import codec

    encode, decode = codec.encode, codec.decode
    state: dict = {"function": None, "reported": set()}
    _install_tripwires(job.get("tripwires", []), state)
    # Drivers are looked up now, before the submission runs: it cannot swap them for its own.
    drivers: dict = {}
    wanted = sorted({f["driver"] for f in job.get("functions", []) if isinstance(f.get("driver"), str)})
    if wanted:
        try:
            from coursekit.grading.drivers import DRIVERS

            drivers = {name: DRIVERS[name] for name in wanted if name in DRIVERS}
        except Exception as exc:  # noqa: BLE001
            _send({"event": "worker_error", "message": f"could not load the drivers: {exc}"})

    mod = job["module"]
    source = mod.get("source", "")
    linecache.cache[_FILENAME] = (len(source), None, source.splitlines(True), _FILENAME)
    flags = 0
    import __future__

    for feat in mod.get("future", []):
        f = getattr(__future__, feat, None)
        if f is not None:
            flags |= f.compiler_flag

    done = _set_limits(job.get("limits", {}), job.get("uid"))
    _send({"event": "ready", "uid": os.getuid(), "limits": sorted(done), "pid": os.getpid()})

    real_stdout, real_stderr = sys.stdout, sys.stderr
    ns: dict = {"__name__": "submission", "__builtins__": builtins, "__file__": _FILENAME}
    sys.modules["submission"] = type(sys)("submission")
    sys.modules["submission"].__dict__.update(ns)
    ns = sys.modules["submission"].__dict__
    skip = set(job["module"].get("skip", []))
    sink = _Sink(keep)
    sys.stdout = sys.stderr = sink
    for i, st in enumerate(mod.get("statements", [])):
        if i in skip:
            continue
        _send({"event": "stmt", "index": i})
        if st.get("kind") == "display-import":
            for name in st.get("names", []):
                ns[name] = _Stub(name)
            continue
        try:
            exec(_compile(st["code"], st["line"], flags), ns)
        except BaseException as exc:  # noqa: BLE001 - anything a top-level statement does is reported
            err = _error(exc)
            retried = False
            if st.get("kind") in ("def", "class") and "@" in st["code"]:
                try:
                    exec(_compile(st["code"], st["line"], flags, strip_decorators=True), ns)
                    retried = True
                except BaseException:  # noqa: BLE001
                    pass
            _send({"event": "stmt_error", "index": i, "error": err, "retried_without_decorators": retried})
        sys.stdout = sys.stderr = sink
    sys.stdout, sys.stderr = real_stdout, real_stderr
    _send({"event": "loaded", "output": sink.text(), "output_bytes": sink.total})

    for fn in job.get("functions", []):
        name = fn["name"]
        obj = ns.get(name, None)
        if obj is None or not callable(obj):
            detail = "not defined" if name not in ns else f"defined, but as {type(obj).__name__}, not a function"
            _send({"event": "function", "name": name, "found": False, "detail": detail})
            continue
        _send({"event": "function", "name": name, "found": True})
        state["function"] = name
        driver_name = fn.get("driver")
        driver = drivers.get(driver_name) if isinstance(driver_name, str) else None
        for case in fn.get("cases", []):
            idx = case["index"]
            _send({"event": "case_start", "function": name, "index": idx})
            try:
                if driver_name is not None and driver is None:
                    raise LookupError(f"unknown driver {driver_name!r}")
                args = decode(case.get("args", []), callables=True)
                kwargs = decode(case.get("kwargs", {}), callables=True)
            except BaseException as exc:  # noqa: BLE001
                _send({"event": "case", "function": name, "index": idx, "ok": False, "input_error": True, "error": _error(exc)})
                continue
            sink = _Sink(keep)
            sys.stdout = sys.stderr = sink
            t0, c0 = time.perf_counter(), time.process_time()
            try:
                value = obj(*args, **dict(kwargs)) if driver is None else driver(obj, *args, **dict(kwargs))
                ok = True
            except BaseException as exc:  # noqa: BLE001 - SystemExit, KeyboardInterrupt, MemoryError...
                ok = False
                err = _error(exc)
                value = None
            t1, c1 = time.perf_counter(), time.process_time()
            sys.stdout, sys.stderr = real_stdout, real_stderr
            ev = {"event": "case", "function": name, "index": idx, "ok": ok, "seconds": t1 - t0, "cpu": c1 - c0,
                  "output": sink.text(), "output_bytes": sink.total}
            if ok:
                try:
                    ev["value"] = encode(value, objects=True)
                except BaseException as exc:  # noqa: BLE001 - too large, or a student object misbehaving
                    ev["ok"] = False
                    ev["return_error"] = True
                    ev["error"] = _error(exc)
            else:
                ev["error"] = err
            del value, args, kwargs
            _send(ev)
        state["function"] = None
    _send({"event": "done"})
    _exit(0)


if __name__ == "__main__":  # pragma: no cover
    main()
