"""Argument checks shared by every math module.

Each check turns bad input into a ``ValueError`` (or ``TypeError``) whose message names the
argument and what is wrong with it, so a student never meets a traceback from deep inside numpy.
The checks return a float64 array (a fresh one when they had to convert), never modify the input.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = [
    "as_float_array",
    "check_last_axis",
    "check_vectors",
    "check_matrices",
    "check_quaternions",
    "check_finite",
    "check_scalar",
    "check_angles",
    "check_rigid",
    "check_affine",
    "broadcast_shapes",
    "shape_str",
]


def shape_str(shape: tuple[int, ...]) -> str:
    """Format a shape the way the docs write it: ``(2, 3)``, ``(3,)``, ``()``."""
    return "(" + ", ".join(str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"


def as_float_array(x: Any, name: str, *, finite: bool = True) -> np.ndarray:
    """``x`` as a float64 ndarray; ``TypeError`` if it is not numeric, ``ValueError`` if not finite."""
    if isinstance(x, (str, bytes)) or x is None:
        raise TypeError(f"{name} must be a number or an array of numbers, got {type(x).__name__}")
    try:
        arr = np.asarray(x)
    except (ValueError, TypeError) as exc:  # ragged nested lists and the like
        raise ValueError(f"{name} must be a rectangular array of numbers: {exc}") from None
    if arr.dtype == object:
        raise ValueError(f"{name} must be a rectangular array of numbers (it is ragged or holds non-numbers)")
    if arr.dtype.kind == "c":
        raise TypeError(f"{name} must be real, got complex values")
    if arr.dtype.kind not in "biuf":
        raise TypeError(f"{name} must hold numbers, got dtype {arr.dtype}")
    arr = arr.astype(np.float64, copy=False)
    if finite:
        check_finite(arr, name)
    return arr


def check_finite(arr: np.ndarray, name: str) -> None:
    """``ValueError`` naming how many entries of ``arr`` are NaN or infinite."""
    if arr.size and not np.isfinite(arr).all():
        bad = ~np.isfinite(arr)
        n_nan = int(np.isnan(arr).sum())
        n_inf = int(bad.sum()) - n_nan
        parts = []
        if n_nan:
            parts.append(f"{n_nan} NaN")
        if n_inf:
            parts.append(f"{n_inf} infinite")
        raise ValueError(f"{name} must be finite, but it has {' and '.join(parts)} value(s)")


def check_scalar(x: Any, name: str, *, positive: bool = False, nonnegative: bool = False) -> float:
    """A single finite number as a Python float; with ``positive`` it must be ``> 0``, with ``nonnegative`` ``≥ 0``."""
    arr = as_float_array(x, name)
    if arr.ndim != 0:
        raise ValueError(f"{name} must be a single number, got an array of shape {shape_str(arr.shape)}")
    value = float(arr)
    if positive and not value > 0:
        raise ValueError(f"{name} must be positive, got {value:g}")
    if nonnegative and value < 0:
        raise ValueError(f"{name} must be non-negative, got {value:g}")
    return value


def check_last_axis(x: Any, name: str, size: int, *, what: str = "", finite: bool = True) -> np.ndarray:
    """An array whose last axis has ``size`` entries, shape ``(..., size)``."""
    arr = as_float_array(x, name, finite=finite)
    if arr.ndim == 0 or arr.shape[-1] != size:
        desc = f" ({what})" if what else ""
        raise ValueError(
            f"{name} must have shape (..., {size}){desc}, got shape {shape_str(arr.shape)}"
        )
    return arr


def check_vectors(x: Any, name: str = "points", *, finite: bool = True) -> np.ndarray:
    """Points or vectors, shape ``(..., 3)``."""
    return check_last_axis(x, name, 3, what="3D points or vectors on the last axis", finite=finite)


def check_quaternions(q: Any, name: str = "q", *, nonzero: bool = True) -> np.ndarray:
    """Quaternions ``(w, x, y, z)``, shape ``(..., 4)``; a zero quaternion is an error if ``nonzero``."""
    arr = check_last_axis(q, name, 4, what="quaternions (w, x, y, z) on the last axis")
    if nonzero and arr.size:
        norms = np.linalg.norm(arr, axis=-1)
        n_zero = int((norms < 1e-12).sum())
        if n_zero:
            raise ValueError(
                f"{name} has {n_zero} zero quaternion(s): a zero quaternion has no inverse and is no rotation"
            )
    return arr


def check_matrices(
    m: Any, name: str, *, sizes: tuple[int, ...] = (4,), finite: bool = True
) -> np.ndarray:
    """Square matrices ``(..., n, n)`` with ``n`` in ``sizes``."""
    arr = as_float_array(m, name, finite=finite)
    if arr.ndim < 2 or arr.shape[-1] != arr.shape[-2] or arr.shape[-1] not in sizes:
        want = " or ".join(f"(..., {n}, {n})" for n in sizes)
        raise ValueError(f"{name} must have shape {want}, got shape {shape_str(arr.shape)}")
    return arr


def check_angles(theta: Any, name: str = "theta") -> np.ndarray:
    """Angles in radians, any shape, finite."""
    return as_float_array(theta, name)


def check_rigid(m: Any, name: str, *, atol: float = 1e-6) -> np.ndarray:
    """4×4 rigid transforms: orthonormal rotation block with det +1 and bottom row ``(0, 0, 0, 1)``."""
    arr = check_matrices(m, name, sizes=(4,))
    R = arr[..., :3, :3]
    eye = np.eye(3)
    ortho_err = np.abs(np.swapaxes(R, -1, -2) @ R - eye).max(axis=(-2, -1)) if arr.size else np.zeros(0)
    det = np.linalg.det(R) if arr.size else np.zeros(0)
    bottom_err = np.abs(arr[..., 3, :] - np.array([0.0, 0.0, 0.0, 1.0])).max(axis=-1) if arr.size else np.zeros(0)
    if np.any(bottom_err > atol):
        raise ValueError(f"{name} must have bottom row (0, 0, 0, 1): it is not a rigid 4x4 transform")
    if np.any(ortho_err > atol):
        raise ValueError(
            f"{name} is not rigid: its 3x3 block is not orthonormal (R^T R differs from I by up to "
            f"{float(np.max(ortho_err)):.3g}); a scale or shear is not allowed here"
        )
    if np.any(det < 0):
        raise ValueError(f"{name} is not rigid: its 3x3 block has determinant -1 (a reflection)")
    return arr


def check_affine(m: Any, name: str, *, atol: float = 1e-9) -> np.ndarray:
    """4×4 homogeneous transforms ``(..., 4, 4)`` with bottom row ``(0, 0, 0, 1)`` (scale and shear allowed)."""
    arr = check_matrices(m, name, sizes=(4,))
    if arr.size and np.any(np.abs(arr[..., 3, :] - np.array([0.0, 0.0, 0.0, 1.0])) > atol):
        raise ValueError(
            f"{name} must have bottom row (0, 0, 0, 1): it is not an affine 4x4 transform "
            "(x = T @ [x, 1] with column vectors)"
        )
    return arr


def broadcast_shapes(name_shapes: dict[str, tuple[int, ...]]) -> tuple[int, ...]:
    """Broadcast the leading shapes of several arguments, naming them when they do not fit together."""
    try:
        return np.broadcast_shapes(*name_shapes.values())
    except ValueError:
        desc = ", ".join(f"{n} {shape_str(s)}" for n, s in name_shapes.items())
        raise ValueError(f"the leading (batch) shapes do not broadcast together: {desc}") from None
