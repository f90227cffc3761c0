"""What every exercise module shares: tagged case values, comparisons that state their tolerance, hints.

**Case values.** A case's arguments are plain data (numbers, strings, lists, dicts, numpy arrays) plus two
tagged values, as :mod:`coursekit.grading.codec` defines them:

* ``{"__skeleton__": rig_dict}``: a :class:`coursekit.skeleton.Skeleton` (``rig_to_dict`` / ``rig_from_dict``);
* ``{"__callable__": {"recipe": name, "params": {...}}}``: a function built by a trusted factory of
  :data:`coursekit.grading.recipes.RECIPES` (an IK energy, a projection, ...).

:func:`decode` turns them into the real objects (in the grader's process for the reference and the
comparison; in the worker for the student's call). What a student's function returns arrives as plain data
(:func:`to_plain` does the same conversion in-process, for the self-check): arrays, numbers, lists, dicts, and
``{"__object__": type name, "attrs": {...}}`` for any other object. Comparisons here never call a method of
a returned value.

**Comparisons** (:func:`array_compare`, :func:`rotation_compare`) check the shape, then the values against a
:class:`Tolerance` that the message states ("max |got − expected| = 0.5 at [1, 2] > tolerance 1e-09 +
1e-09·|expected|"), and on failure look for a **usual mistake**: each :class:`Mistake` computes what a
typical wrong implementation returns for the same input (degrees for radians, the reversed product, ...); if
that is what came back, its hint goes into the verdict.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, is_dataclass
from typing import Any, Callable, Sequence

import numpy as np

from ..spec import Case, Verdict

__all__ = [
    "SKELETON_TAG",
    "CALLABLE_TAG",
    "OBJECT_TAG",
    "skeleton_arg",
    "callable_arg",
    "decode",
    "decode_case",
    "to_plain",
    "field_of",
    "fmt",
    "Tolerance",
    "Mistake",
    "as_float_array_or_problem",
    "array_compare",
    "rotation_compare",
    "find_hint",
    "within",
    "case",
    "values_equal",
    "cases_equal",
]

SKELETON_TAG = "__skeleton__"
CALLABLE_TAG = "__callable__"
OBJECT_TAG = "__object__"


# --------------------------------------------------------------------------------------------------
# tagged values


def skeleton_arg(skeleton: Any) -> dict:
    """The tagged plain-data form of a skeleton, for a case's arguments."""
    from coursekit.skeleton import rig_to_dict

    return {SKELETON_TAG: rig_to_dict(skeleton)}


def callable_arg(recipe: str, **params: Any) -> dict:
    """The tagged plain-data form of a function built by recipe ``recipe`` of ``RECIPES`` with ``params``."""
    from ..recipes import RECIPES

    if recipe not in RECIPES:
        raise ValueError(f"recipe: no recipe {recipe!r}; the recipes are {sorted(RECIPES)}")
    return {CALLABLE_TAG: {"recipe": recipe, "params": params}}


def decode(value: Any) -> Any:
    """The real value of a case argument: tagged skeletons and callables built, arrays copied, the rest as is.

    Arrays are copied so that a function that writes into its argument cannot change the case.
    """
    if isinstance(value, np.ndarray):
        return value.copy()
    if isinstance(value, dict):
        if len(value) == 1 and SKELETON_TAG in value:
            from coursekit.skeleton import rig_from_dict

            return rig_from_dict(value[SKELETON_TAG], source="case skeleton")
        if len(value) == 1 and CALLABLE_TAG in value:
            from ..recipes import build

            return build(value[CALLABLE_TAG])
        return {k: decode(v) for k, v in value.items()}
    if isinstance(value, list):
        return [decode(v) for v in value]
    if isinstance(value, tuple):
        return tuple(decode(v) for v in value)
    return value


def decode_case(case: Case) -> tuple[tuple, dict]:
    """``(args, kwargs)`` of ``case``, decoded."""
    return tuple(decode(a) for a in case.args), {k: decode(v) for k, v in case.kwargs.items()}


def to_plain(value: Any) -> Any:
    """A returned value as the grader receives it from the worker: plain data only.

    The same round trip as the grader's (:mod:`coursekit.grading.codec`, ``encode(..., objects=True)`` then
    ``decode(..., callables=False)``): arrays stay arrays, tuples tuples, and any other object becomes
    ``{"__object__": type name, "attrs": {public attributes}}``. If the codec refuses the value (too large),
    a simpler conversion of the same shape is used.
    """
    try:
        from .. import codec

        return codec.decode(codec.encode(value, objects=True), callables=False)
    except Exception:
        return _to_plain(value)


def _to_plain(value: Any, _depth: int = 0) -> Any:
    if _depth > 8:
        return None
    if value is None or isinstance(value, (bool, int, float, str)):
        return value
    if isinstance(value, np.ndarray):
        return np.array(value, copy=True)
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, (list, tuple)):
        return [_to_plain(v, _depth + 1) for v in value]
    if isinstance(value, dict):
        return {str(k): _to_plain(v, _depth + 1) for k, v in value.items()}
    attrs: dict[str, Any] = {}
    if is_dataclass(value) and not isinstance(value, type):
        names = [f.name for f in fields(value)]
    else:
        names = list(getattr(value, "__dict__", {}))
    for name in names:
        if name.startswith("_"):
            continue
        try:
            attrs[name] = _to_plain(object.__getattribute__(value, name), _depth + 1)
        except AttributeError:
            continue
    return {OBJECT_TAG: type(value).__name__, "attrs": attrs}


def field_of(value: Any, name: str) -> Any:
    """Attribute ``name`` of a returned object (plain data ``{"__object__": ..., "attrs": ...}`` or a dict)."""
    if isinstance(value, dict):
        if OBJECT_TAG in value and isinstance(value.get("attrs"), dict):
            return value["attrs"].get(name)
        return value.get(name)
    return None


# --------------------------------------------------------------------------------------------------
# formatting


def fmt(value: Any, *, max_entries: int = 24) -> str:
    """A short readable form of a value for messages (arrays rounded, long arrays summarized)."""
    if isinstance(value, dict):
        if SKELETON_TAG in value and len(value) == 1:
            bones = value[SKELETON_TAG].get("bones", [])
            names = ", ".join(b.get("name", "?") for b in bones[:5]) + (", …" if len(bones) > 5 else "")
            return f"Skeleton({len(bones)} bones: {names})"
        if CALLABLE_TAG in value and len(value) == 1:
            spec = value[CALLABLE_TAG]
            from ..recipes import describe

            return describe(spec)
        if OBJECT_TAG in value:
            attrs = value.get("attrs") or {}
            inner = ", ".join(f"{k}={fmt(v, max_entries=8)}" for k, v in list(attrs.items())[:4])
            return f"{value[OBJECT_TAG]}({inner})"
        return "{" + ", ".join(f"{k!r}: {fmt(v, max_entries=8)}" for k, v in value.items()) + "}"
    if value is None or isinstance(value, (bool, str)):
        return repr(value)
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return f"{float(value):.6g}"
    if isinstance(value, (list, tuple)):
        try:
            arr = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            return "[" + ", ".join(fmt(v, max_entries=8) for v in value[:8]) + (", …" if len(value) > 8 else "") + "]"
        return fmt(arr, max_entries=max_entries)
    if isinstance(value, np.ndarray):
        if value.dtype.kind not in "biuf":
            return f"array of shape {value.shape}, dtype {value.dtype}"
        if value.ndim == 0:
            return fmt(value.item())
        if value.size > max_entries:
            flat = value.reshape(-1)
            head = ", ".join(f"{x:.4g}" for x in flat[:4])
            return f"array of shape {value.shape} ({head}, …)"
        shown = np.where(np.abs(value) < 5e-13, 0.0, value) + 0.0 if value.dtype.kind == "f" else value
        return np.array2string(shown, separator=", ", max_line_width=100,
                               formatter={"float_kind": lambda x: f"{x:.6g}"})
    if is_dataclass(value) and not isinstance(value, type):
        return fmt(to_plain(value), max_entries=max_entries)
    return f"{type(value).__name__} object"


def _index(idx: tuple) -> str:
    return "[" + ", ".join(str(int(i)) for i in idx) + "]"


# --------------------------------------------------------------------------------------------------
# tolerances and comparisons


@dataclass(frozen=True)
class Tolerance:
    """Entry-wise ``|got − expected| ≤ atol + rtol·|expected|``."""

    atol: float
    rtol: float = 0.0

    def describe(self) -> str:
        if self.rtol:
            return f"|got − expected| ≤ {self.atol:.0e} + {self.rtol:.0e}·|expected| per entry"
        return f"|got − expected| ≤ {self.atol:.0e} per entry"

    def scaled(self, factor: float) -> "Tolerance":
        return Tolerance(self.atol * factor, self.rtol)

    def looser(self, atol: float, rtol: float = 0.0) -> "Tolerance":
        return Tolerance(max(self.atol, atol), max(self.rtol, rtol))


def as_float_array_or_problem(got: Any, what: str = "the result") -> tuple[np.ndarray | None, str]:
    """``(array, "")`` if ``got`` is numbers (an array, a number or nested lists), else ``(None, problem)``."""
    if got is None:
        return None, f"{what} is None: did the function forget to return its value?"
    if isinstance(got, dict):
        kind = got.get(OBJECT_TAG, "dict")
        return None, f"{what} is a {kind}, expected numbers (an array)"
    if isinstance(got, str):
        return None, f"{what} is a string {got[:40]!r}, expected numbers"
    try:
        arr = np.asarray(got, dtype=float)
    except (TypeError, ValueError):
        return None, f"{what} could not be read as an array of numbers (ragged lists or non-numbers)"
    return arr, ""


def within(got: np.ndarray, expected: np.ndarray, tol: Tolerance) -> tuple[bool, str]:
    """Compare arrays of the same shape entry-wise; the message gives the worst entry and the tolerance."""
    exp = np.asarray(expected, dtype=float)
    if got.size == 0:
        return True, "empty result, as expected"
    bad_nan = np.isnan(got) & ~np.isnan(exp)
    if bad_nan.any():
        idx = np.unravel_index(int(np.argmax(bad_nan.reshape(-1))), got.shape)
        return False, f"NaN at {_index(idx)} (expected {exp[idx]:.6g}); tolerance: {tol.describe()}"
    with np.errstate(invalid="ignore"):
        err = np.abs(got - exp)
        err = np.where(np.isnan(exp) & np.isnan(got), 0.0, err)
        err = np.where(np.isinf(exp) & (got == exp), 0.0, err)
        limit = tol.atol + tol.rtol * np.abs(np.where(np.isfinite(exp), exp, 0.0))
        excess = np.where(np.isnan(err), np.inf, err - limit)
    i = int(np.argmax(excess.reshape(-1)))
    idx = np.unravel_index(i, got.shape) if got.ndim else ()
    worst = float(err.reshape(-1)[i])
    where = f" at {_index(idx)}" if got.ndim else ""
    if excess.reshape(-1)[i] <= 0:
        return True, f"max |got − expected| = {float(np.nanmax(err)):.2g}; tolerance: {tol.describe()}"
    detail = f"got {float(got.reshape(-1)[i]):.6g}, expected {float(exp.reshape(-1)[i]):.6g}"
    n_bad = int((excess > 0).sum())
    many = f"; {n_bad} of {got.size} entries are off" if got.size > 1 else ""
    return False, f"|got − expected| = {worst:.3g}{where} ({detail}){many}; tolerance: {tol.describe()}"


@dataclass(frozen=True)
class Mistake:
    """A usual mistake: ``wrong(*args, **kwargs)`` is what such an implementation returns for the case.

    ``applies(args, kwargs)`` may restrict it to cases where it can be told apart. The hint is shown when
    the returned value matches ``wrong`` (within the comparison's tolerance, loosened a little for rounding)
    and ``wrong`` differs from the expected value.
    """

    hint: str
    wrong: Callable[..., Any]
    applies: Callable[[tuple, dict], bool] | None = None


def find_hint(
    got: np.ndarray,
    expected: np.ndarray,
    case: Case,
    mistakes: Sequence[Mistake],
    matches: Callable[[np.ndarray, np.ndarray], bool],
    decoded: tuple[tuple, dict] | None = None,
) -> str:
    """The hint of the first mistake whose wrong value is what came back (``matches(got, wrong)``)."""
    if not mistakes:
        return ""
    try:
        args, kwargs = decoded if decoded is not None else decode_case(case)
    except Exception:  # a case the decoder cannot read has no hints; the comparison already failed
        return ""
    for m in mistakes:
        try:
            if m.applies is not None and not m.applies(args, kwargs):
                continue
            with np.errstate(all="ignore"):
                wrong = np.asarray(m.wrong(*decode(args), **decode(kwargs)), dtype=float)
        except Exception:
            continue
        if wrong.shape != got.shape:
            continue
        if matches(expected, wrong):  # this mistake would not show on this input
            continue
        if matches(got, wrong):
            return m.hint
    return ""


def _shape_hint(got_shape: tuple, exp_shape: tuple) -> str:
    if len(got_shape) == len(exp_shape) and sorted(got_shape) == sorted(exp_shape) and got_shape != exp_shape:
        return "the axes are in another order (transposed?)"
    if got_shape[-2:] == (3, 3) and exp_shape[-2:] == (4, 4):
        return "return 4×4 homogeneous matrices (a 3×3 rotation padded with the row and column of the identity)"
    lead_g, lead_e = got_shape[: len(got_shape) - 2], exp_shape[: len(exp_shape) - 2]
    if got_shape[-2:] == exp_shape[-2:] and lead_g != lead_e:
        return (f"the leading (batch) axes differ: the input had batch shape {lead_e}, so the result must be "
                f"{exp_shape}; build it with np.zeros(batch_shape + {exp_shape[len(lead_e):]}) and the `...` index")
    if len(got_shape) > 0 and got_shape[1:] == exp_shape and got_shape[0] == 1:
        return "there is an extra axis of length 1 in front"
    return ""


def array_compare(
    tol: Tolerance | Callable[[tuple, dict], Tolerance],
    mistakes: Sequence[Mistake] = (),
    *,
    what: str = "the result",
    extra: Callable[[np.ndarray, np.ndarray, Case, tuple, dict], str] | None = None,
) -> Callable[[Any, Any, Case], Verdict]:
    """A comparison of arrays entry-wise within ``tol`` (a Tolerance, or a function of the decoded args).

    ``extra(got, expected, case, args, kwargs)`` may return a hint for mistakes that are not one function
    of the input (e.g. "the result is off by a factor").
    """

    def compare(got: Any, expected: Any, case: Case) -> Verdict:
        arr, problem = as_float_array_or_problem(got, what)
        exp = np.asarray(expected, dtype=float)
        if arr is None:
            return Verdict(False, problem)
        decoded = None
        try:
            decoded = decode_case(case)
        except Exception:
            pass
        if callable(tol):
            t = tol(*decoded[0], **decoded[1]) if decoded is not None else Tolerance(1e-9)
        else:
            t = tol
        if arr.shape != exp.shape:
            msg = f"{what} has shape {arr.shape}, expected shape {exp.shape}"
            hint = _shape_hint(arr.shape, exp.shape)
            if not hint and len(arr.shape) == len(exp.shape) and arr.shape[::-1] == exp.shape:
                hint = "it looks transposed"
            if not hint and arr.size == exp.size:
                hint = "the right number of entries, in the wrong shape: reshape it"
            return Verdict(False, msg, hint=hint)
        ok, msg = within(arr, exp, t)
        if ok:
            return Verdict(True, msg)
        loose = t.looser(1e-7 * max(1.0, float(np.nanmax(np.abs(exp))) if exp.size else 1.0), 1e-7)

        def matches(a: np.ndarray, b: np.ndarray) -> bool:
            return within(np.asarray(a, float), np.asarray(b, float), loose)[0]

        hint = find_hint(arr, exp, case, mistakes, matches, decoded)
        if not hint and extra is not None and decoded is not None:
            try:
                hint = extra(arr, exp, case, *decoded[0], **decoded[1]) or ""
            except Exception:
                hint = ""
        if not hint:
            hint = _generic_hint(arr, exp, t)
        return Verdict(False, msg, hint=hint)

    return compare


def _generic_hint(got: np.ndarray, exp: np.ndarray, tol: Tolerance) -> str:
    if got.size == 0:
        return ""
    if np.isnan(got).any():
        return "there are NaNs in the result: a division by zero (0/0) somewhere?"
    if within(got, -exp, tol)[0] and not within(exp, -exp, tol)[0]:
        return "the result has the opposite sign everywhere"
    if np.all(np.abs(exp) > 1e-12):
        with np.errstate(all="ignore"):
            ratio = got / exp
        r = float(np.median(ratio))
        if np.isfinite(r) and abs(r - 1) > 1e-3 and np.allclose(ratio, r, rtol=1e-6, atol=1e-9):
            for value, text in ((math.pi / 180, "π/180: degrees for radians?"), (180 / math.pi, "180/π: degrees for radians?"),
                                (2.0, "2"), (0.5, "½")):
                if abs(r - value) < 1e-6 * value:
                    return f"the result is the expected one times {text}"
            return f"the result is the expected one times {r:.4g}"
    return ""


def rotation_compare(
    tol_rad: float,
    mistakes: Sequence[Mistake] = (),
    *,
    what: str = "the quaternion",
    unit_tol: float = 1e-6,
) -> Callable[[Any, Any, Case], Verdict]:
    """A comparison of unit quaternions ``(..., 4)`` as rotations: ``q`` and ``−q`` count as the same.

    Passes when every returned quaternion has norm 1 (within ``unit_tol``) and is within ``tol_rad`` radians
    of the expected rotation (the angle of ``q_got q_expected⁻¹``).
    """
    from coursekit import quaternions as qt

    def angles(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        na = np.linalg.norm(a, axis=-1, keepdims=True)
        nb = np.linalg.norm(b, axis=-1, keepdims=True)
        if np.any(na < 1e-12) or np.any(nb < 1e-12):
            return np.full(a.shape[:-1], np.inf)
        return qt.angle_between(a / na, b / nb)

    def matches(a: np.ndarray, b: np.ndarray) -> bool:
        a, b = np.asarray(a, float), np.asarray(b, float)
        if a.shape != b.shape or not np.all(np.isfinite(a)) or not np.all(np.isfinite(b)):
            return False
        close = np.all(angles(a, b) <= max(tol_rad, 1e-6))
        return bool(close and np.allclose(np.linalg.norm(a, axis=-1), np.linalg.norm(b, axis=-1), atol=1e-6))

    def compare(got: Any, expected: Any, case: Case) -> Verdict:
        arr, problem = as_float_array_or_problem(got, what)
        exp = np.asarray(expected, dtype=float)
        if arr is None:
            return Verdict(False, problem)
        tolerance = (f"the rotation angle between got and expected ≤ {tol_rad:.0e} rad, norm 1 within "
                     f"{unit_tol:.0e} (q and −q are the same rotation)")
        if arr.shape != exp.shape:
            hint = _shape_hint(arr.shape, exp.shape)
            if arr.shape[-1:] == (3,) or (arr.ndim >= 2 and arr.shape[-2:] == (4, 4)):
                hint = "return quaternions (w, x, y, z) of shape (..., 4), not vectors or matrices"
            return Verdict(False, f"{what} has shape {arr.shape}, expected shape {exp.shape}", hint=hint)
        if not np.all(np.isfinite(arr)):
            return Verdict(False, f"{what} has NaN or infinite entries; tolerance: {tolerance}",
                           hint="a division by zero? (sin Ω = 0 when the two rotations are the same)")
        decoded = None
        try:
            decoded = decode_case(case)
        except Exception:
            pass
        norms = np.linalg.norm(arr, axis=-1)
        if np.any(np.abs(norms - 1.0) > unit_tol):
            i = int(np.argmax(np.abs(norms - 1.0).reshape(-1)))
            hint = find_hint(arr, exp, case, mistakes, matches, decoded)
            return Verdict(False, f"{what} is not a unit quaternion: norm {norms.reshape(-1)[i]:.6g}; "
                                  f"tolerance: {tolerance}",
                           hint=hint or "a rotation is a unit quaternion: normalize (or check the formula)")
        ang = angles(arr, exp)
        worst = float(np.max(ang)) if ang.size else 0.0
        if worst <= tol_rad:
            sign = ""
            if arr.size and np.any(np.sum(arr * exp, axis=-1) < 0):
                sign = " (some came back as −q: the same rotation)"
            return Verdict(True, f"rotation angle between got and expected {worst:.2g} rad{sign}; tolerance: {tolerance}")
        i = int(np.argmax(ang.reshape(-1))) if ang.ndim else 0
        where = f" at {_index(np.unravel_index(i, ang.shape))}" if ang.ndim else ""
        hint = find_hint(arr, exp, case, mistakes, matches, decoded)
        return Verdict(False, f"the rotations differ by {worst:.3g} rad ({math.degrees(worst):.3g}°){where}; "
                              f"tolerance: {tolerance}", hint=hint)

    return compare


def case(name: str, *args: Any, description: str = "", public: bool = True, weight: float = 1.0,
         **kwargs: Any) -> Case:
    """A :class:`Case` in one line: ``case("quarter_turn", np.pi / 2, description="a quarter turn")``."""
    return Case(name=name, args=tuple(args), kwargs=dict(kwargs), public=public, weight=weight,
                description=description)


def values_equal(a: Any, b: Any) -> bool:
    """Deep equality of case values (arrays compared exactly, dtype and shape included)."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return (isinstance(a, np.ndarray) and isinstance(b, np.ndarray) and a.shape == b.shape
                and a.dtype == b.dtype and bool(np.array_equal(a, b, equal_nan=True)))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(values_equal(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return type(a) is type(b) and len(a) == len(b) and all(values_equal(x, y) for x, y in zip(a, b))
    return type(a) is type(b) and a == b


def cases_equal(a: Sequence[Case], b: Sequence[Case]) -> bool:
    """Are two lists of cases the same (names, arguments, visibility, weights)?"""
    return len(a) == len(b) and all(
        x.name == y.name and x.public == y.public and x.weight == y.weight
        and values_equal(x.args, y.args) and values_equal(x.kwargs, y.kwargs)
        for x, y in zip(a, b)
    )
