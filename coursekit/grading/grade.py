"""Grade submissions: run them sandboxed, compare in this process, score, write the reports.

``grade_submission(exercise, path)`` grades one ``.py``/``.ipynb`` file and returns a
:class:`SubmissionResult`; ``grade_batch(exercise, paths, out_dir)`` grades many in parallel and writes

* ``grades.csv`` — one row per student: ``student, exercise, score, max_score, status``, the points of
  every function, ``flags``, ``isolation`` and a compact ``details`` column (``multiply=passed; …``);
* ``<student>.json`` — everything: every case with its status, points and message (no hidden inputs;
  the per-function seeds let an instructor regenerate them);
* ``<student>.md`` — feedback a student can read: scores, each public case with its call, each hidden
  case by number with its message only, hints, what was not run and why;
* with ``gradescope=True``, Gradescope's ``results.json`` contract per student
  (``<student>.gradescope.json``, and ``results.json`` itself when the batch is one submission).

How a case is decided (all here, never in the worker):

* hidden cases are drawn from ``FunctionSpec.hidden_cases(rng)`` with ``rng`` seeded from
  ``(salt, exercise, student, function)``; the expected value of every case is coursekit's reference,
  called here at grading time on the same decoded inputs the student's function gets. If the reference
  *raises*, the case expects the student's function to raise the same exception type. A function with a
  ``driver`` (:mod:`coursekit.grading.drivers`) is called through it on both sides: the worker sends
  ``driver(student_fn, ...)``, the expected value is ``driver(reference, ...)`` (``FunctionSpec.apply``);
* the student's return value comes back as plain data and is compared by the function's ``compare``
  (which knows the math); a non-plain object arrives as the inert dict ``{"__object__": type name, "attrs": {...}}``;
* statuses: ``passed``/``failed`` from the :class:`~coursekit.grading.spec.Verdict`; ``not attempted``
  (``NotImplementedError``, as the released stub raises); ``error`` (any other exception, ``sys.exit``);
  ``timeout`` (the function's time budget ran out); ``crashed`` (the worker died: ``os._exit``, a
  segfault, the memory cap); ``missing`` (no such function).

Scores: each function has ``points``; a case is worth ``points · weight / Σ weights`` over all its cases,
public and hidden, and earns that times the verdict's fraction (partial credit). A function's status
summarizes its cases: all passed → ``passed``; all not attempted → ``not attempted``; otherwise the first
of ``crashed, timeout, error, failed`` present (a stray ``NotImplementedError`` counts as ``error``).
The submission's status is ``passed`` when every function passed, ``missing`` when every function is
missing, else the first of ``crashed, timeout, error, failed, not attempted, missing`` among its functions.

Using coursekit's own implementation of a graded function (an import of it, ``coursekit.x.f(...)``, a
dynamic import of coursekit; found statically in the source and by tripwires in the worker) is **flagged**
in the CSV and in the feedback. With ``reference_policy="flag"`` (the default) the points stand and the
instructor decides; with ``"zero"`` a flagged function scores 0 and is marked ``failed``.
"""

from __future__ import annotations

import csv
import dataclasses
import hashlib
import io
import json
import math
import os
import re
import sys
import threading
import time
import traceback
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Sequence

import numpy as np

from . import codec
from .extract import ModulePlan, SubmissionReadError, build_module, find_reference_uses
from .sandbox import Limits, WorkerProcess, detect_isolation
from .spec import Case, ExerciseSpec, FunctionSpec, Verdict

__all__ = [
    "CaseResult",
    "FunctionResult",
    "SubmissionResult",
    "Raised",
    "grade_submission",
    "grade_batch",
    "collect_submissions",
    "resolve_exercise",
    "seed_for",
    "feedback_markdown",
    "gradescope_results",
    "GRADER_VERSION",
]

GRADER_VERSION = 1
STARTUP_TIMEOUT = 60.0  # seconds for the worker's interpreter, numpy and coursekit to start
STATEMENT_TIMEOUT = 10.0  # seconds for one top-level statement of a submission
OUTPUT_KEEP = 2000  # characters of a case's printed output kept
_SEVERITY = ("crashed", "timeout", "error", "failed", "not attempted", "missing")


# ---------------------------------------------------------------------------------------------- results
@dataclass
class CaseResult:
    """One case of one function: status, points earned of ``max_points``, and what the student sees.

    ``call`` is a short rendering of the call for public cases and empty for hidden ones; ``output`` is
    the start of what the function printed; ``seconds`` its wall time in the worker.
    """

    name: str
    public: bool
    status: str
    points: float
    max_points: float
    message: str = ""
    hint: str = ""
    description: str = ""
    call: str = ""
    seconds: float | None = None
    output: str = ""
    output_bytes: int = 0
    expected: str = ""  # public cases that did not pass: the expected value, in words


@dataclass
class FunctionResult:
    """A graded function: status, points of ``max_points``, its cases, and notes/flags about it."""

    name: str
    status: str
    points: float
    max_points: float
    cases: list[CaseResult] = field(default_factory=list)
    message: str = ""
    flags: list[str] = field(default_factory=list)
    seed: int | None = None


@dataclass
class SubmissionResult:
    """The grade of one submission: one row of ``grades.csv`` and the ``<student>.json`` file."""

    student: str
    exercise: str
    score: float
    max_score: float
    status: str
    functions: dict[str, FunctionResult] = field(default_factory=dict)
    isolation: str = ""
    isolation_level: str = ""
    flags: list[str] = field(default_factory=list)
    messages: list[str] = field(default_factory=list)
    path: str = ""
    sha256: str = ""
    seconds: float = 0.0
    grader_version: int = GRADER_VERSION

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "SubmissionResult":
        d = dict(d)
        funcs = {}
        for name, f in d.pop("functions", {}).items():
            f = dict(f)
            cases = [CaseResult(**c) for c in f.pop("cases", [])]
            funcs[name] = FunctionResult(cases=cases, **f)
        known = {f.name for f in dataclasses.fields(cls)}
        return cls(functions=funcs, **{k: v for k, v in d.items() if k in known})


@dataclass(frozen=True)
class Raised:
    """The reference raised: the case expects the student's function to raise ``type`` too."""

    type: str
    message: str


# ---------------------------------------------------------------------------------------------- helpers
def resolve_exercise(exercise: str | ExerciseSpec) -> ExerciseSpec:
    """An :class:`ExerciseSpec` as given, or looked up by id with ``coursekit.grading.exercises``."""
    if isinstance(exercise, ExerciseSpec):
        return exercise
    if not isinstance(exercise, str):
        raise TypeError(f"exercise must be an exercise id or an ExerciseSpec, got {type(exercise).__name__}")
    try:
        from .exercises import get_exercise
    except ImportError as exc:  # pragma: no cover - the exercises module ships with coursekit
        raise ValueError(f"unknown exercise {exercise!r}: the exercises are not available ({exc})") from None
    return get_exercise(exercise)


def seed_for(salt: str, exercise: str, student: str, function: str) -> int:
    """The seed of a student's hidden cases for one function (64 bits of SHA-256)."""
    h = hashlib.sha256("\x00".join([str(salt), exercise, student, function]).encode("utf-8")).digest()
    return int.from_bytes(h[:8], "little")


def _sha256(path: Path) -> str:
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError:
        return ""


def _fmt_num(x: float) -> str:
    if x == int(x):
        return str(int(x))
    return f"{x:.2f}".rstrip("0").rstrip(".")


def summarize(value: Any, limit: int = 160) -> str:
    """A short, readable rendering of a case argument or a returned value for feedback."""
    s = _summ(value, 0)
    return s if len(s) <= limit else s[: limit - 3] + "..."


def _summ(v: Any, depth: int) -> str:
    if isinstance(v, np.ndarray):
        if v.size <= 16:
            body = np.array2string(v, precision=4, separator=", ", suppress_small=True).replace("\n", "")
            body = re.sub(r"\s+", " ", body)
            return f"array({body})"
        return f"<array of shape {tuple(v.shape)}>"
    if isinstance(v, np.generic):
        return repr(v.item())
    if isinstance(v, float):
        return repr(round(v, 6))
    if isinstance(v, (list, tuple)):
        if depth > 2:
            return "[...]"
        inner = ", ".join(_summ(x, depth + 1) for x in list(v)[:8]) + (", ..." if len(v) > 8 else "")
        return f"({inner}{',' if len(v) == 1 else ''})" if isinstance(v, tuple) else f"[{inner}]"
    if isinstance(v, dict):
        if codec.is_object(v):
            names = ", ".join(sorted(v["attrs"])[:6])
            return f"<{v[codec.OBJECT_TAG]} object" + (f" with {names}" if names else "") + ">"
        if len(v) == 1 and codec.SKELETON_TAG in v:
            bones = v[codec.SKELETON_TAG].get("bones", []) if isinstance(v[codec.SKELETON_TAG], dict) else []
            return f"<skeleton of {len(bones)} bones>"
        if len(v) == 1 and codec.CALLABLE_TAG in v:
            body = v[codec.CALLABLE_TAG] if isinstance(v[codec.CALLABLE_TAG], dict) else {}
            return f"<function: {body.get('recipe', '?')}>"
        if depth > 2:
            return "{...}"
        return "{" + ", ".join(f"{k!r}: {_summ(x, depth + 1)}" for k, x in list(v.items())[:6]) + "}"
    if callable(v):
        return f"<function {getattr(v, '__name__', 'f')}>"
    name = type(v).__name__
    if name == "Skeleton":
        return f"<skeleton of {getattr(v, 'n_bones', '?')} bones>"
    r = repr(v)
    return r


def _call_text(fn: str, case: Case, driver: str | None = None) -> str:
    args = [summarize(a, 100) for a in case.args]
    args += [f"{k}={summarize(v, 100)}" for k, v in case.kwargs.items()]
    if driver is not None:  # the case is the driver's call, with the function as its first argument
        return f"{driver}({', '.join([fn] + args)})"
    return f"{fn}({', '.join(args)})"


# ---------------------------------------------------------------------------------------------- grading
class _Context:
    """Caches shared by the students of one batch: public cases and their expected values."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.public: dict[tuple[int, str], list[tuple[Case, dict, Any]]] = {}


class _Lazy:
    """The reference's value for one case, computed on first use (a stub's case never needs it)."""

    _UNSET = object()

    def __init__(self, spec: FunctionSpec, encoded: dict) -> None:
        self.spec, self.encoded = spec, encoded
        self._value: Any = self._UNSET
        self._lock = threading.Lock()

    def get(self) -> Any:
        with self._lock:
            if self._value is self._UNSET:
                self._value = _expected(self.spec, self.encoded)
            return self._value


@dataclass
class _PreparedCase:
    case: Case
    index: int
    encoded: dict  # {"args": ..., "kwargs": ...}
    lazy: _Lazy
    max_points: float
    result: CaseResult | None = None

    @property
    def expected(self) -> Any:
        return self.lazy.get()


def _expected(spec: FunctionSpec, encoded: dict) -> Any:
    args = codec.decode(encoded["args"], callables=True)
    kwargs = codec.decode(encoded["kwargs"], callables=True)
    try:
        return spec.apply(spec.reference, *args, **kwargs)
    except Exception as exc:  # noqa: BLE001 - the case expects this exception
        return Raised(type(exc).__name__, str(exc))


def _encode_case(case: Case) -> dict:
    return {"args": codec.encode(list(case.args)), "kwargs": codec.encode(dict(case.kwargs))}


def _prepare(spec: FunctionSpec, ex: ExerciseSpec, student: str, salt: str, ctx: _Context) -> tuple[list[_PreparedCase], int]:
    key = (id(spec), spec.name)
    with ctx.lock:
        public = ctx.public.get(key)
    if public is None:
        public = []
        for case in spec.public_cases():
            case = dataclasses.replace(case, public=True)
            enc = _encode_case(case)
            public.append((case, enc, _Lazy(spec, enc)))
        with ctx.lock:
            ctx.public[key] = public
    seed = seed_for(salt, ex.id, student, spec.name)
    hidden = []
    for case in spec.hidden_cases(np.random.default_rng(seed)):
        case = dataclasses.replace(case, public=False)
        enc = _encode_case(case)
        hidden.append((case, enc, _Lazy(spec, enc)))
    everything = public + hidden
    total_w = sum(max(0.0, float(c.weight)) for c, _, _ in everything) or 1.0
    prepared = [
        _PreparedCase(c, i, enc, exp, float(spec.points) * max(0.0, float(c.weight)) / total_w)
        for i, (c, enc, exp) in enumerate(everything)
    ]
    return prepared, seed


_MATH_MODULES = ("rotations", "quaternions", "arcball", "matrix_stack", "skeleton", "splines", "ik", "morph", "skinning",
                 "physics")


def _reference_targets(spec: FunctionSpec) -> list[str]:
    """Dotted names of coursekit's implementation of a graded function (for flags and tripwires):
    the reference itself if it is a coursekit function, and any coursekit math function of the same name."""
    import importlib

    out = []
    ref = spec.reference
    mod = getattr(ref, "__module__", "") or ""
    name = getattr(ref, "__name__", "") or ""
    if mod.startswith("coursekit.") and not mod.startswith("coursekit.grading") and name.isidentifier():
        out.append(f"{mod}.{name}")
    for m in _MATH_MODULES:
        try:
            mm = importlib.import_module(f"coursekit.{m}")
        except ImportError:  # pragma: no cover
            continue
        if callable(getattr(mm, spec.name, None)):
            out.append(f"coursekit.{m}.{spec.name}")
    return list(dict.fromkeys(out))


def _has_callable(x: Any) -> bool:
    if isinstance(x, dict):
        return codec.CALLABLE_TAG in x or any(_has_callable(v) for k, v in x.items() if k != "__ndarray__")
    if isinstance(x, list):
        return any(_has_callable(v) for v in x)
    return False


def _error_text(err: dict, plan: ModulePlan | None, fn: str | None = None) -> str:
    msg = f"{err.get('type', 'Exception')}: {err.get('message', '')}".rstrip(": ")
    tb = err.get("traceback") or []
    if tb:
        line, func, text = tb[-1]
        where = plan.where(line) if plan else f"line {line}"
        msg += f" ({where}, in {func}" + (f": `{text.strip()}`" if text.strip() else "") + ")"
    elif err.get("raised_in"):
        msg += f" (raised in {err['raised_in']})"
    return msg


def _case_from_event(ev: dict, pc: _PreparedCase, spec: FunctionSpec, plan: ModulePlan, limits: Limits) -> CaseResult:
    case = pc.case
    base = dict(
        name=case.name or f"case {pc.index + 1}",
        public=case.public,
        max_points=pc.max_points,
        description=case.description if case.public else "",
        call=_call_text(spec.name, case, spec.driver) if case.public else "",
        seconds=float(ev.get("seconds", 0.0)) if isinstance(ev.get("seconds"), (int, float)) else None,
        output=str(ev.get("output", ""))[:OUTPUT_KEEP],
        output_bytes=int(ev.get("output_bytes", 0)) if isinstance(ev.get("output_bytes"), int) else 0,
    )
    if not ev.get("ok"):
        err = ev.get("error") if isinstance(ev.get("error"), dict) else {}
        text = _error_text(err, plan)
        if ev.get("input_error"):
            return CaseResult(status="error", points=0.0, message=f"the grader could not build this case's inputs in the sandbox ({text}); please tell your instructor", **base)
        if ev.get("return_error"):
            return CaseResult(status="error", points=0.0, message=f"the returned value could not be sent back: {text}", **base)
        if err.get("not_implemented"):
            return CaseResult(status="not attempted", points=0.0, message="raises NotImplementedError (not written yet)", **base)
        if err.get("memory"):
            return CaseResult(status="crashed", points=0.0, message=f"ran out of memory (the cap is {limits.memory_mb} MB): {text}", **base)
        if isinstance(pc.expected, Raised):
            mro = err.get("mro") or [err.get("type")]
            if pc.expected.type in mro:
                return CaseResult(status="passed", points=pc.max_points, message=f"raised {pc.expected.type}, as it should", **base)
        if err.get("exit"):
            return CaseResult(status="error", points=0.0, message=f"{err.get('message') or 'sys.exit() was called'} — a graded function must return, not exit", **base)
        return CaseResult(status="error", points=0.0, message=text, **base)
    try:
        got = codec.decode(ev.get("value"), callables=False)
    except codec.CodecError as exc:
        return CaseResult(status="error", points=0.0, message=f"the returned value could not be read: {exc}", **base)
    if isinstance(pc.expected, Raised):
        return CaseResult(
            status="failed", points=0.0,
            message=f"should raise {pc.expected.type} ({pc.expected.message[:200]}), but returned {summarize(got, 80)}",
            **base,
        )
    try:
        verdict = spec.compare(got, pc.expected, case)
        if not isinstance(verdict, Verdict):
            raise TypeError(f"compare returned {type(verdict).__name__}, not a Verdict")
    except Exception as exc:  # noqa: BLE001 - a value the comparison cannot handle is a wrong value
        desc = f"an object of type {got[codec.OBJECT_TAG]}" if codec.is_object(got) else summarize(got, 80)
        verdict = Verdict(False, f"returned {desc}, which could not be compared with the expected value ({type(exc).__name__}: {exc})")
    frac = verdict.score_fraction
    status = "passed" if verdict.passed else "failed"
    if not verdict.passed and case.public:
        base["expected"] = _describe_expected(spec, pc.expected, case)
    msg = verdict.message or ("correct" if verdict.passed else "wrong value")
    if codec.is_object(got) and not verdict.passed and got[codec.OBJECT_TAG] not in msg:
        msg = f"returned an object of type {got[codec.OBJECT_TAG]}: {msg}"
    return CaseResult(status=status, points=pc.max_points * frac, message=msg, hint=verdict.hint if not verdict.passed else "", **base)


def _describe_expected(spec: FunctionSpec, expected: Any, case: Case) -> str:
    describe = getattr(spec.compare, "describe_expected", None)
    try:
        return str(describe(expected, case))[:300] if callable(describe) else summarize(expected, 160)
    except Exception:  # noqa: BLE001 - a description must not fail the case
        return ""


def _missing_case(pc: _PreparedCase, spec: FunctionSpec, status: str, message: str) -> CaseResult:
    c = pc.case
    return CaseResult(
        name=c.name or f"case {pc.index + 1}", public=c.public, status=status, points=0.0, max_points=pc.max_points,
        message=message, description=c.description if c.public else "", call=_call_text(spec.name, c, spec.driver) if c.public else "",
    )


def _function_status(cases: Sequence[CaseResult]) -> str:
    statuses = [c.status for c in cases]
    if not statuses:
        return "passed"
    if all(s == "passed" for s in statuses):
        return "passed"
    if all(s == "not attempted" for s in statuses):
        return "not attempted"
    if all(s == "missing" for s in statuses):
        return "missing"
    mapped = {"error" if s == "not attempted" else s for s in statuses}
    for s in ("crashed", "timeout", "error", "failed"):
        if s in mapped:
            return s
    return "failed"


def _submission_status(funcs: Iterable[FunctionResult]) -> str:
    st = [f.status for f in funcs]
    if not st or all(s == "passed" for s in st):
        return "passed"
    if all(s == "missing" for s in st):
        return "missing"
    for s in _SEVERITY:
        if s in st:
            return s
    return "failed"  # pragma: no cover


class _Run:
    """The worker loop for one submission: starts workers, resumes after crashes and timeouts."""

    def __init__(self, ex, specs, prepared, plan, limits_base, iso, timeouts, tripwires, preload, messages, stmt_timeout):
        self.stmt_timeout = stmt_timeout
        self.ex = ex
        self.specs = specs
        self.prepared = prepared
        self.plan = plan
        self.limits_base = limits_base
        self.iso = iso
        self.timeouts = timeouts
        self.tripwires = tripwires
        self.preload = preload
        self.messages = messages
        self.skip: set[int] = set()
        self.used = {s.name: 0.0 for s in specs}
        self.crashes = {s.name: 0 for s in specs}
        self.missing: dict[str, str] = {}
        self.ref_calls: dict[str, set[str]] = {}
        self.stmt_errors: dict[int, dict] = {}
        self.uid: int | None = None
        self.load_output = ""

    def pending(self) -> list[tuple[FunctionSpec, list[_PreparedCase]]]:
        out = []
        for s in self.specs:
            if s.name in self.missing:
                continue
            rest = [pc for pc in self.prepared[s.name] if pc.result is None]
            if rest:
                out.append((s, rest))
        return out

    def _job(self, pending) -> dict:
        statements = [{"code": st.code, "line": st.line, "kind": st.kind, "names": list(st.names)} for st in self.plan.statements]
        return {
            "module": {"filename": "<submission>", "source": self.plan.source, "statements": statements,
                       "future": list(self.plan.future_flags), "skip": sorted(self.skip)},
            "preload": self.preload,
            "tripwires": self.tripwires,
            "functions": [{"name": s.name, "driver": s.driver, "cases": [{"index": pc.index, **pc.encoded} for pc in rest]}
                          for s, rest in pending],
            "output_keep": OUTPUT_KEEP,
        }

    def _mark_rest(self, name: str, status: str, message: str) -> None:
        spec = next(s for s in self.specs if s.name == name)
        for pc in self.prepared[name]:
            if pc.result is None:
                pc.result = _missing_case(pc, spec, status, message)

    def run(self) -> None:
        max_starts = 2 * len(self.specs) + 4
        starts = 0
        # The whole submission's wall-clock budget, whatever its code does (restarts included).
        self.deadline = time.monotonic() + STARTUP_TIMEOUT + 2 * sum(self.timeouts[s.name] for s in self.specs) + \
            self.stmt_timeout * (len(self.plan.statements) + 2) + 10.0
        while True:
            pending = self.pending()
            if not pending:
                return
            if time.monotonic() >= self.deadline:
                self.messages.append("the submission used up its total time budget")
                for s, _ in pending:
                    self._mark_rest(s.name, "timeout", "not run: the submission used up its total time budget")
                return
            if starts >= max_starts:
                for s, _ in pending:
                    self._mark_rest(s.name, "crashed", "not run: the worker died too often on this submission")
                return
            starts += 1
            budget = sum(max(0.0, self.timeouts[s.name] - self.used[s.name]) for s, _ in pending)
            limits = dataclasses.replace(self.limits_base, cpu_seconds=budget + self.stmt_timeout * 2 + 10)
            if not self._one_worker(pending, limits):
                return

    def _one_worker(self, pending, limits: Limits) -> bool:
        """Run one worker until it finishes or dies; False if restarting cannot help."""
        by_name = {s.name: s for s, _ in pending}
        cases = {s.name: {pc.index: pc for pc in rest} for s, rest in pending}
        # Everything the worker says is checked against what can happen next: phases only move forward
        # (start → load → run), each function starts once and in order, and the worker as a whole has an
        # absolute deadline — so code that writes fake progress messages cannot buy itself more time.
        order = [s.name for s, _ in pending]
        n_stmts = len(self.plan.statements) - len(self.skip)
        hard_deadline = time.monotonic() + STARTUP_TIMEOUT + self.stmt_timeout * (n_stmts + 1) + sum(
            max(0.0, self.timeouts[s.name] - self.used[s.name]) for s, _ in pending) + 5.0
        hard_deadline = min(hard_deadline, self.deadline)
        with WorkerProcess(self._job(pending), limits=limits, isolation=self.iso) as w:
            phase = "start"
            t_phase = time.monotonic()
            stmt: int | None = None
            current: str | None = None
            started: set[str] = set()
            fn_started = 0.0
            case_idx: int | None = None
            case_started = 0.0
            while True:
                now = time.monotonic()
                if phase == "start":
                    deadline = t_phase + STARTUP_TIMEOUT
                elif phase == "load":
                    deadline = t_phase + self.stmt_timeout
                elif current is not None:
                    deadline = fn_started + max(0.0, self.timeouts[current] - self.used[current])
                else:
                    deadline = t_phase + self.stmt_timeout
                ev = w.next_event(min(deadline, hard_deadline))
                kind = ev.get("event")
                now = time.monotonic()
                if kind == "deadline" and now >= hard_deadline and current is None:
                    self.messages.append("the worker ran past its overall time limit")
                    w.kill()
                    for s, _ in pending:
                        self._mark_rest(s.name, "timeout", "not run: the worker ran past its overall time limit")
                    return False
                if kind == "ready":
                    if phase != "start":
                        continue
                    self.uid = ev.get("uid") if isinstance(ev.get("uid"), int) else None
                    phase, t_phase = "load", now
                elif kind == "stmt":
                    if phase != "load" or not isinstance(ev.get("index"), int) or (stmt is not None and ev["index"] <= stmt):
                        continue
                    stmt = ev["index"]
                    t_phase = now
                elif kind == "stmt_error":
                    i = ev.get("index")
                    if phase == "load" and i == stmt and isinstance(ev.get("error"), dict):
                        self.stmt_errors[i] = dict(ev["error"], retried=bool(ev.get("retried_without_decorators")))
                elif kind == "loaded":
                    if phase != "load":
                        continue
                    phase, stmt, t_phase = "run", None, now
                    self.load_output = str(ev.get("output", ""))[:OUTPUT_KEEP]
                elif kind == "function":
                    name = ev.get("name")
                    if phase != "run" or name not in by_name or name in started:
                        continue
                    if any(n not in started for n in order[: order.index(name)]):
                        continue  # out of order: not the worker's doing
                    started.add(name)
                    case_idx = None
                    if not ev.get("found"):
                        self.missing[name] = str(ev.get("detail", "not defined"))[:200]
                        current, t_phase = None, now
                    else:
                        current, fn_started = name, now
                elif kind == "case_start":
                    if current is None or ev.get("function") != current or ev.get("index") not in cases[current]:
                        continue
                    case_idx, case_started = ev.get("index"), now
                elif kind == "case":
                    name, idx = ev.get("function"), ev.get("index")
                    if name != current or idx != case_idx:
                        continue
                    pc = cases.get(name, {}).get(idx) if isinstance(idx, int) else None
                    if pc is None or pc.result is not None:
                        continue
                    self.used[name] += now - case_started
                    pc.result = _case_from_event(ev, pc, by_name[name], self.plan, limits)
                    case_idx = None
                elif kind == "reference_call":
                    t = ev.get("target")
                    f = ev.get("function")
                    if isinstance(t, str) and isinstance(f, str):
                        self.ref_calls.setdefault(f, set()).add(t[:200])
                elif kind == "done":
                    if phase == "run" and case_idx is None and all(n in started for n in order):
                        return True
                elif kind in ("deadline", "cpu_limit"):
                    w.kill()
                    if phase == "start":
                        self.messages.append(f"the grading worker did not start within {STARTUP_TIMEOUT:.0f} s")
                        for s, _ in pending:
                            self._mark_rest(s.name, "crashed", "not run: the grading worker did not start")
                        return False
                    if phase == "load":
                        self._skip_statement(stmt, f"did not finish within {self.stmt_timeout:g} s")
                        return True
                    if current is not None:
                        if case_idx is not None and case_idx in cases[current]:
                            pc = cases[current][case_idx]
                            if pc.result is None:
                                why = "the CPU limit was reached" if kind == "cpu_limit" else f"it ran past the time limit of {self.timeouts[current]:g} s"
                                pc.result = _missing_case(pc, by_name[current], "timeout", f"timeout: {why}")
                        self.used[current] = self.timeouts[current]
                        self._mark_rest(current, "timeout", f"not run: {current} used up its time budget of {self.timeouts[current]:g} s on an earlier case")
                        return True
                    self.messages.append("the worker stopped responding between functions")
                    return True
                elif kind == "exit":
                    rc = ev.get("returncode")
                    out = w.output().strip()
                    if w.overflow:
                        why = w.overflow
                    else:
                        why = _death(rc, out)
                    if phase == "start":
                        self.messages.append(f"the grading worker failed to start ({why})" + (f": {out[-500:]}" if out else ""))
                        for s, _ in pending:
                            self._mark_rest(s.name, "crashed", f"not run: the grading worker failed to start ({why})")
                        return False
                    if phase == "load":
                        if stmt is None:
                            self.messages.append(f"the worker died before running the submission ({why})")
                            for s, _ in pending:
                                self._mark_rest(s.name, "crashed", f"not run: the worker died ({why})")
                            return False
                        self._skip_statement(stmt, f"killed the worker ({why})")
                        return True
                    if current is not None:
                        self.crashes[current] += 1
                        if case_idx is not None and case_idx in cases[current] and cases[current][case_idx].result is None:
                            pc = cases[current][case_idx]
                            self.used[current] += now - case_started
                            pc.result = _missing_case(pc, by_name[current], "crashed", f"crashed: the worker process died ({why})")
                        if self.crashes[current] >= 2:
                            self._mark_rest(current, "crashed", f"not run: {current} crashed the worker twice")
                        return True
                    self.messages.append(f"the worker died between functions ({why})")
                    return True
                elif kind in ("garbage", "worker_error"):
                    if kind == "worker_error":
                        self.messages.append(f"worker: {str(ev.get('message', ''))[:300]}")

    def _skip_statement(self, stmt: int | None, why: str) -> None:
        if stmt is None or stmt in self.skip:
            return
        self.skip.add(stmt)
        st = self.plan.statements[stmt]
        first = st.code.strip().splitlines()[0] if st.code.strip() else ""
        self.messages.append(f"{self.plan.where(st.line)}: `{first[:60]}` {why}; it was skipped")
        self.stmt_errors[stmt] = {"type": "Skipped", "message": why, "traceback": []}


def _death(rc: int | None, out: str) -> str:
    if rc is None:
        return "unknown"
    if rc < 0:
        sig = -rc
    elif rc > 128:
        sig = rc - 128
    elif rc == 0:
        return "it exited with code 0 before returning: os._exit(0)?"
    else:
        return f"exit code {rc}: os._exit({rc}) or a crash"
    import signal as _signal

    try:
        name = _signal.Signals(sig).name
    except ValueError:
        name = f"signal {sig}"
    if name == "SIGKILL":
        return "killed (SIGKILL: the memory cap, or os.kill)"
    if name == "SIGSEGV":
        return "segmentation fault"
    if name == "SIGXCPU":
        return "CPU limit"
    return f"killed by {name}"


def grade_submission(
    exercise: str | ExerciseSpec,
    path: str | os.PathLike,
    *,
    student: str | None = None,
    salt: str = "",
    timeout: float | None = None,
    memory_mb: int = 1024,
    isolation: str = "auto",
    reference_policy: str = "flag",
    _context: _Context | None = None,
) -> SubmissionResult:
    """Grade one submission (``.py`` or ``.ipynb``); never raises for anything the submission does.

    ``student`` defaults to the file's stem; ``salt`` enters the hidden cases' seeds (keep it secret to
    make them unpredictable); ``timeout`` overrides every function's time budget (wall-clock seconds for
    all its cases); ``memory_mb`` caps the worker's address space; ``isolation`` is ``"auto"``,
    ``"bubblewrap"`` or ``"rlimits"`` (:func:`coursekit.grading.sandbox.detect_isolation`);
    ``reference_policy`` is ``"flag"`` or ``"zero"`` (see the module docstring).
    """
    t0 = time.monotonic()
    ex = resolve_exercise(exercise)
    if reference_policy not in ("flag", "zero"):
        raise ValueError(f"reference_policy must be 'flag' or 'zero', got {reference_policy!r}")
    if timeout is not None and not (isinstance(timeout, (int, float)) and timeout > 0 and math.isfinite(timeout)):
        raise ValueError(f"timeout must be a positive number of seconds, got {timeout!r}")
    if not (isinstance(memory_mb, int) and memory_mb >= 64):
        raise ValueError(f"memory_mb must be an integer of at least 64, got {memory_mb!r}")
    p = Path(path)
    student = student if student is not None else p.stem
    ctx = _context or _Context()
    iso = detect_isolation(isolation)
    limits = Limits(memory_mb=memory_mb)
    messages: list[str] = []
    result = SubmissionResult(
        student=student, exercise=ex.id, score=0.0, max_score=ex.max_score, status="missing",
        isolation=iso.describe(limits), isolation_level=iso.level, path=str(p), sha256=_sha256(p),
    )
    prepared: dict[str, list[_PreparedCase]] = {}
    seeds: dict[str, int] = {}
    for spec in ex.functions:
        prepared[spec.name], seeds[spec.name] = _prepare(spec, ex, student, salt, ctx)
    try:
        if not p.is_file():
            raise SubmissionReadError(f"{p.name}: no such file")
        if p.suffix.lower() not in (".py", ".ipynb"):
            raise SubmissionReadError(f"{p.name}: not a .py or .ipynb file")
        plan = build_module(p)
    except SubmissionReadError as exc:
        for spec in ex.functions:
            cases = [_missing_case(pc, spec, "missing", "not graded: the submission could not be read") for pc in prepared[spec.name]]
            result.functions[spec.name] = FunctionResult(spec.name, "missing", 0.0, float(spec.points), cases, str(exc), seed=seeds[spec.name])
        result.messages = [str(exc)]
        result.seconds = time.monotonic() - t0
        return result

    messages.extend(plan.problems)
    if plan.dropped:
        shown = plan.dropped[:8]
        more = f" (and {len(plan.dropped) - 8} more)" if len(plan.dropped) > 8 else ""
        messages.append("not run while grading (only imports, definitions and simple constants are): " + "; ".join(shown) + more)
    timeouts = {s.name: float(timeout if timeout is not None else s.timeout) for s in ex.functions}
    targets = {s.name: _reference_targets(s) for s in ex.functions}
    tripwires = sorted({t for ts in targets.values() for t in ts})
    preload = sorted({t.rsplit(".", 1)[0] for t in tripwires} | {"coursekit.skeleton"})
    if any(_has_callable(pc.encoded) for pcs in prepared.values() for pc in pcs):
        preload.append("coursekit.grading.recipes")
    if any(s.driver is not None for s in ex.functions):
        preload.append("coursekit.grading.drivers")
    # Functions that are not defined at all need no worker.
    run_specs = []
    for spec in ex.functions:
        if spec.name in plan.functions or any(spec.name in st.names for st in plan.statements):
            run_specs.append(spec)
    stmt_timeout = min(STATEMENT_TIMEOUT, max(timeouts.values(), default=STATEMENT_TIMEOUT))
    run = _Run(ex, run_specs, prepared, plan, limits, iso, timeouts, tripwires, preload, messages, stmt_timeout)
    if run_specs:
        run.run()
    if run.uid is not None:
        result.isolation = iso.describe(limits, uid=run.uid)
    # Statement errors at load time, in words.
    for i, err in sorted(run.stmt_errors.items()):
        st = plan.statements[i]
        first = st.code.strip().splitlines()[0] if st.code.strip() else ""
        if err.get("type") == "Skipped":
            continue
        extra = " (defined again without its decorators)" if err.get("retried") else ""
        messages.append(f"{plan.where(st.line)}: `{first[:60]}` raised {_error_text(err, plan)}{extra}")
    if run.load_output:
        messages.append(f"top-level code printed: {run.load_output[:300]!r}")
    static_flags, _ = find_reference_uses(plan, targets)
    # Assemble functions.
    run_names = {s.name for s in run_specs}
    for spec in ex.functions:
        name = spec.name
        cases_pc = prepared[name]
        fn_msg, fstatus = "", None
        if name not in run_names or name in run.missing:
            if name in plan.broken:
                fstatus, fn_msg = "error", f"not graded: {plan.broken[name]}"
            else:
                defined_by = [i for i, st in enumerate(plan.statements) if name in st.names]
                failed = [i for i in defined_by if i in run.stmt_errors and not run.stmt_errors[i].get("retried")]
                if failed:
                    err = run.stmt_errors[failed[-1]]
                    why = err.get("message") if err.get("type") == "Skipped" else _error_text(err, plan)
                    fstatus, fn_msg = "error", f"its definition could not be run: {why}"
                else:
                    detail = run.missing.get(name, "not defined")
                    fn_msg = f"no function named {name} was found" if detail == "not defined" else f"{name} is {detail}"
                    fstatus = "missing"
        for pc in cases_pc:
            if pc.result is None:
                pc.result = _missing_case(pc, spec, fstatus or "crashed", fn_msg or "not run")
        cases = [pc.result for pc in cases_pc if pc.result is not None]
        earned = round(float(sum(c.points for c in cases)), 9)
        for c in cases:
            c.points, c.max_points = round(c.points, 9), round(c.max_points, 9)
        fr = FunctionResult(name, fstatus or _function_status(cases), earned, float(spec.points), cases, fn_msg, seed=seeds[name])
        flags = list(static_flags.get(name, []))
        for t in sorted(run.ref_calls.get(name, ())):
            if not any(t in f for f in flags):
                flags.append(f"called {t} while being graded")
        if flags:
            fr.flags = flags
            if reference_policy == "zero" and fr.points > 0:
                fr.points = 0.0
                fr.status = "failed"
                for c in cases:
                    c.points = 0.0
                fr.message = (fr.message + "; " if fr.message else "") + "0 points: it uses coursekit's own implementation"
        result.functions[name] = fr
        result.flags.extend(f"{name}: {f}" for f in flags)
    result.score = round(float(sum(f.points for f in result.functions.values())), 9)
    result.status = _submission_status(result.functions.values())
    result.messages = messages
    result.seconds = time.monotonic() - t0
    return result


# ---------------------------------------------------------------------------------------------- reports
_ICON = {"passed": "✅", "failed": "❌", "error": "⚠️", "timeout": "⏱️", "crashed": "💥", "not attempted": "⬜", "missing": "❔"}


def feedback_markdown(r: SubmissionResult, title: str | None = None) -> str:
    """Feedback a student can read: no hidden case's inputs, only its number, status and message."""
    out = io.StringIO()
    w = out.write
    w(f"# {title or r.exercise}: feedback for {r.student}\n\n")
    w(f"**Score: {_fmt_num(round(r.score, 2))} / {_fmt_num(r.max_score)}** — {r.status}\n\n")
    w("| function | points | status |\n|---|---:|---|\n")
    for f in r.functions.values():
        w(f"| `{f.name}` | {_fmt_num(round(f.points, 2))} / {_fmt_num(f.max_points)} | {_ICON.get(f.status, '')} {f.status} |\n")
    w("\n")
    if r.flags:
        w("## Flagged for review\n\n")
        for fl in r.flags:
            w(f"- {fl}\n")
        w("\nThe exercise asks for your own implementation; using coursekit's is flagged for your instructor.\n\n")
    for f in r.functions.values():
        w(f"## `{f.name}` — {_fmt_num(round(f.points, 2))} / {_fmt_num(f.max_points)}, {f.status}\n\n")
        if f.message:
            w(f"{f.message}\n\n")
        same = f.message and all(c.message == f.message for c in f.cases)
        if same or (f.status in ("missing", "not attempted") and all(c.status == f.status for c in f.cases)):
            w(f"({len(f.cases)} cases, none passed.)\n\n")
            continue
        hidden_n = 0
        for c in f.cases:
            pts = f"{_fmt_num(round(c.points, 2))}/{_fmt_num(round(c.max_points, 2))}"
            if c.public:
                label = f"`{c.name}`" + (f" ({c.description})" if c.description else "")
                w(f"- {_ICON.get(c.status, '')} {label}: **{c.status}** ({pts})")
                if c.status != "passed":
                    w(f" — {c.message}")
                w("\n")
                if c.call and c.status != "passed":
                    w(f"  - call: `{c.call}`\n")
                if c.expected:
                    w(f"  - expected: {c.expected}\n")
            else:
                hidden_n += 1
                w(f"- {_ICON.get(c.status, '')} hidden case {hidden_n}: **{c.status}** ({pts})")
                if c.status != "passed":
                    w(f" — {c.message}")
                w("\n")
            if c.hint:
                w(f"  - hint: {c.hint}\n")
            if c.output_bytes and c.public and c.status != "passed":
                shown = c.output.strip()[:300].replace("`", "'")
                w(f"  - printed {c.output_bytes} characters: `{shown}`\n")
        w("\n")
    if r.messages:
        w("## Notes\n\n")
        for m in r.messages:
            w(f"- {m}\n")
        w("\n")
    w(f"<sub>Graded with coursekit (grader {r.grader_version}); sandbox: {r.isolation}.</sub>\n")
    return out.getvalue()


def gradescope_results(r: SubmissionResult) -> dict:
    """Gradescope's ``results.json`` for one submission: one test per function's public and hidden cases.

    Hidden cases are ``"after_published"`` and show only their number, status and message.
    """
    tests = []
    for f in r.functions.values():
        for public in (True, False):
            cs = [c for c in f.cases if c.public == public]
            if not cs:
                continue
            lines = []
            k = 0
            for c in cs:
                k += 1
                label = c.name if public else f"hidden case {k}"
                line = f"{label}: {c.status}"
                if c.status != "passed" or (public and c.message not in ("", "correct")):
                    line += f" — {c.message}"
                if c.hint:
                    line += f" (hint: {c.hint})"
                lines.append(line)
            if f.flags:
                lines.append("flagged: " + "; ".join(f.flags))
            if f.message:
                lines.insert(0, f.message)
            score = sum(c.points for c in cs)
            mx = sum(c.max_points for c in cs)
            tests.append({
                "name": f"{f.name} ({'public' if public else 'hidden'} cases)",
                "score": round(float(score), 4),
                "max_score": round(float(mx), 4),
                "status": "passed" if all(c.status == "passed" for c in cs) else "failed",
                "visibility": "visible" if public else "after_published",
                "output": "\n".join(lines),
            })
    summary = [f"{r.exercise}: {_fmt_num(round(r.score, 2))} / {_fmt_num(r.max_score)} ({r.status})"] + list(r.messages)
    return {
        "score": round(float(r.score), 4),
        "execution_time": round(float(r.seconds), 2),
        "output": "\n".join(summary),
        "visibility": "visible",
        "stdout_visibility": "hidden",
        "tests": tests,
        "extra_data": {"status": r.status, "flags": r.flags, "isolation": r.isolation},
    }


def _safe_name(student: str) -> str:
    s = re.sub(r"[^\w.@+-]", "_", student).strip(".")
    return s or "student"


def _atomic_write(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}.{threading.get_ident()}.tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


def _csv_text(ex: ExerciseSpec, results: Sequence[SubmissionResult]) -> str:
    buf = io.StringIO()
    names = [f.name for f in ex.functions]
    wr = csv.writer(buf, lineterminator="\n")
    wr.writerow(["student", "exercise", "score", "max_score", "status", *names, "flags", "isolation", "details"])
    for r in sorted(results, key=lambda r: r.student):
        pts = [_fmt_num(round(r.functions[n].points, 4)) if n in r.functions else "0" for n in names]
        details = "; ".join(f"{n}={r.functions[n].status}" for n in names if n in r.functions)
        wr.writerow([r.student, r.exercise, _fmt_num(round(r.score, 4)), _fmt_num(r.max_score), r.status, *pts,
                     " | ".join(r.flags), r.isolation_level, details])
    return buf.getvalue()


def collect_submissions(paths: Iterable[str | os.PathLike]) -> list[tuple[str, Path]]:
    """``(student id, file)`` for every submission: files as given, folders searched for ``.py``/``.ipynb``.

    The student id is the file's stem; a repeated stem gets ``-2``, ``-3``… A path that does not exist is
    kept (it will be graded as ``missing``), so every student named on the command line gets a row.
    """
    files: list[Path] = []
    for raw in paths:
        p = Path(raw)
        if p.is_dir():
            found = []
            for q in sorted(p.rglob("*")):
                rel = q.relative_to(p).parts
                if any(part.startswith(".") or part in ("__pycache__", ".ipynb_checkpoints") for part in rel):
                    continue
                if q.is_file() and q.suffix.lower() in (".py", ".ipynb"):
                    found.append(q)
            files.extend(found)
        else:
            files.append(p)
    out: list[tuple[str, Path]] = []
    seen: dict[str, int] = {}
    for f in files:
        sid = f.stem
        if sid in seen:
            seen[sid] += 1
            sid = f"{sid}-{seen[sid]}"
        else:
            seen[sid] = 1
        out.append((sid, f))
    return out


def _progress_printer(total: int, stream=None) -> Callable[[int, SubmissionResult | None, bool], None]:
    stream = stream or sys.stderr
    tty = hasattr(stream, "isatty") and stream.isatty()
    t0 = time.monotonic()
    lock = threading.Lock()

    def report(done: int, r: SubmissionResult | None, skipped: bool) -> None:
        with lock:
            el = time.monotonic() - t0
            if tty:
                width = 30
                fill = int(width * done / max(total, 1))
                who = f" {r.student}" if r else ""
                stream.write(f"\r[{'#' * fill}{'.' * (width - fill)}] {done}/{total} {el:5.1f} s{who[:30]:<31}")
                if done == total:
                    stream.write("\n")
            elif r is not None:
                tag = "skipped (already graded)" if skipped else f"{_fmt_num(round(r.score, 2))}/{_fmt_num(r.max_score)} {r.status}"
                stream.write(f"[{done}/{total}] {r.student}: {tag} ({r.seconds:.1f} s)\n")
            stream.flush()

    return report


def grade_batch(
    exercise: str | ExerciseSpec,
    paths: Iterable[str | os.PathLike],
    out_dir: str | os.PathLike,
    *,
    jobs: int = 1,
    redo: bool = False,
    gradescope: bool = False,
    progress: bool | Callable[[int, SubmissionResult | None, bool], None] | None = None,
    salt: str = "",
    timeout: float | None = None,
    memory_mb: int = 1024,
    isolation: str = "auto",
    reference_policy: str = "flag",
) -> list[SubmissionResult]:
    """Grade every submission in ``paths`` into ``out_dir`` with ``jobs`` workers in parallel.

    A student whose ``<student>.json`` already holds a result for this exercise and this exact file
    (same SHA-256) is skipped unless ``redo``. ``progress``: ``True`` for a bar on a terminal (plain
    lines otherwise), a callable ``(done, result, skipped)``, or ``None``/``False`` for silence. Every
    student gets a row, whatever their submission does; a grader failure on one student becomes that
    student's ``error`` row with the traceback in its messages. Returns the results, sorted by student.
    """
    ex = resolve_exercise(exercise)
    if not (isinstance(jobs, int) and jobs >= 1):
        raise ValueError(f"jobs must be a positive integer, got {jobs!r}")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    subs = collect_submissions(paths)
    detect_isolation(isolation)  # probe once, before the threads start
    report = _progress_printer(len(subs)) if progress is True else (progress or None)
    if progress is True and report is not None:
        report(0, None, False)
    ctx = _Context()
    results: dict[str, SubmissionResult] = {}
    done = 0
    lock = threading.Lock()

    def previous(sid: str, path: Path) -> SubmissionResult | None:
        f = out / f"{_safe_name(sid)}.json"
        if redo or not f.is_file():
            return None
        try:
            r = SubmissionResult.from_dict(json.loads(f.read_text(encoding="utf-8")))
        except (ValueError, TypeError, KeyError):
            return None
        if r.exercise != ex.id or r.student != sid or r.sha256 != _sha256(path) or r.grader_version != GRADER_VERSION:
            return None
        return r

    def work(sid: str, path: Path) -> tuple[SubmissionResult, bool]:
        prev = previous(sid, path)
        if prev is not None:
            return prev, True
        try:
            r = grade_submission(ex, path, student=sid, salt=salt, timeout=timeout, memory_mb=memory_mb,
                                 isolation=isolation, reference_policy=reference_policy, _context=ctx)
        except Exception as exc:  # noqa: BLE001 - a grader bug must not lose the student's row
            tb = traceback.format_exc(limit=6)
            r = SubmissionResult(sid, ex.id, 0.0, ex.max_score, "error", path=str(path), sha256=_sha256(path),
                                 messages=[f"grader error: {type(exc).__name__}: {exc}", tb])
        _write_student(out, ex, r, gradescope)
        return r, False

    if jobs == 1:
        iterator = (work(sid, p) for sid, p in subs)
        for r, skipped in iterator:
            results[r.student] = r
            done += 1
            if report:
                report(done, r, skipped)
    else:
        with ThreadPoolExecutor(max_workers=jobs, thread_name_prefix="coursekit-grade") as pool:
            futs = [pool.submit(work, sid, p) for sid, p in subs]
            for fut in as_completed(futs):
                r, skipped = fut.result()
                with lock:
                    results[r.student] = r
                    done += 1
                if report:
                    report(done, r, skipped)
    ordered = [results[sid] for sid, _ in subs if sid in results]
    # Written again now that no worker runs: whatever a submission managed to write meanwhile (only
    # possible without bubblewrap) is overwritten with the grader's own results.
    for r in ordered:
        _write_student(out, ex, r, gradescope)
    _atomic_write(out / "grades.csv", _csv_text(ex, ordered))
    if gradescope and len(ordered) == 1:
        _atomic_write(out / "results.json", json.dumps(gradescope_results(ordered[0]), indent=2))
    return sorted(ordered, key=lambda r: r.student)


def _write_student(out: Path, ex: ExerciseSpec, r: SubmissionResult, gradescope: bool) -> None:
    name = _safe_name(r.student)
    _atomic_write(out / f"{name}.json", json.dumps(r.to_dict(), indent=1, allow_nan=True, default=str))
    _atomic_write(out / f"{name}.md", feedback_markdown(r, ex.title))
    if gradescope:
        _atomic_write(out / f"{name}.gradescope.json", json.dumps(gradescope_results(r), indent=2))
