"""Checks at the public boundary, and the broadcasting helper every closed form uses.

Every public function converts its numeric arguments with :func:`as_real` and the
check functions below, so that a bad argument fails with a message that names it,
says what was expected and shows what arrived.
"""

from __future__ import annotations

import numbers

import numpy as np

__all__: list[str] = []  # private module


def _show(value: np.ndarray) -> str:
    """A short text for an offending value: the value itself, or where it sits."""
    if value.ndim == 0:
        return repr(float(value))
    return f"array of shape {value.shape}"


def as_real(value, name: str) -> np.ndarray:
    """``value`` as a float array; ``TypeError`` naming ``name`` for non-real input."""
    if isinstance(value, (str, bytes)) or value is None:
        raise TypeError(f"{name} must be a real number or array of real numbers; got {value!r}")
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be a real number, not a boolean; got {value!r}")
    if isinstance(value, numbers.Complex) and not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be real; got complex value {value!r}")
    try:
        arr = np.asarray(value)
    except ValueError:  # a ragged nesting of sequences
        raise ValueError(f"{name} must be a real number or a (rectangular) array of real "
                         f"numbers; got a ragged sequence") from None
    if arr.dtype.kind == "c":
        raise TypeError(f"{name} must be real; got a complex array")
    if arr.dtype.kind == "b":
        raise TypeError(f"{name} must be real numbers, not booleans; got an array of booleans")
    if arr.dtype.kind not in "iuf":
        raise TypeError(
            f"{name} must be a real number or array of real numbers; got {type(value).__name__}"
        )
    return arr.astype(float, copy=False)


def _first_bad(arr: np.ndarray, bad: np.ndarray) -> str:
    if arr.ndim == 0:
        return repr(float(arr))
    index = tuple(int(i) for i in np.argwhere(bad)[0])
    if len(index) == 1:
        index = index[0]
    return f"{float(arr[bad][0])!r} at index {index}"


def check_finite(arr: np.ndarray, name: str) -> np.ndarray:
    bad = ~np.isfinite(arr)
    if bad.any():
        raise ValueError(f"{name} must be finite; got {_first_bad(arr, bad)}")
    return arr


def check_positive(arr: np.ndarray, name: str) -> np.ndarray:
    bad = ~(np.isfinite(arr) & (arr > 0))
    if bad.any():
        raise ValueError(f"{name} must be finite and > 0; got {_first_bad(arr, bad)}")
    return arr


def check_nonnegative(arr: np.ndarray, name: str) -> np.ndarray:
    bad = ~(np.isfinite(arr) & (arr >= 0))
    if bad.any():
        raise ValueError(f"{name} must be finite and >= 0; got {_first_bad(arr, bad)}")
    return arr


def real(value, name: str) -> np.ndarray:
    """A finite real array."""
    return check_finite(as_real(value, name), name)


def positive(value, name: str) -> np.ndarray:
    """A finite, strictly positive real array."""
    return check_positive(as_real(value, name), name)


def nonnegative(value, name: str) -> np.ndarray:
    """A finite, non-negative real array."""
    return check_nonnegative(as_real(value, name), name)


def scalar(value, name: str, check=real) -> float:
    """A single real number, validated by ``check``."""
    arr = check(value, name)
    if arr.ndim != 0:
        raise ValueError(f"{name} must be a scalar; got {_show(arr)}")
    return float(arr)


def broadcast(**arrays: np.ndarray) -> tuple[np.ndarray, ...]:
    """Broadcast named arrays together, naming them all if their shapes do not fit."""
    try:
        return tuple(np.broadcast_arrays(*arrays.values()))
    except ValueError:
        shapes = ", ".join(f"{k} {np.shape(v)}" for k, v in arrays.items())
        raise ValueError(f"arguments cannot be broadcast together: {shapes}") from None


def in_range(what: str, compute, **named: np.ndarray) -> np.ndarray:
    """``compute(*named.values())`` with floating-point warnings silenced, refusing a result that
    leaves the float64 range: the ``ValueError`` names ``what`` and the first offending inputs."""
    with np.errstate(all="ignore"):
        result = np.asarray(compute(*named.values()), dtype=float)
    refuse_out_of_range(~np.isfinite(result), what, **named)
    return result


def refuse_out_of_range(bad: np.ndarray, what: str, **named: np.ndarray) -> None:
    """``ValueError`` naming ``what`` and the inputs at the first ``True`` of ``bad``."""
    bad = np.asarray(bad)
    if bad.any():
        at = np.unravel_index(int(np.argmax(bad)), bad.shape)
        args = ", ".join(f"{k}={float(np.broadcast_to(v, bad.shape)[at])!r}"
                         for k, v in named.items())
        raise ValueError(f"{what} is outside the float64 range (about 1.8e308) for {args}")


def representable(what: str, compute, hint: str):
    """``compute()`` with floating-point warnings silenced, refusing a result (an array or a
    tuple of arrays and None) with an entry that is not a finite number: the ``ValueError``
    says that ``what`` left the float64 range and gives ``hint``, which names the arguments
    to change."""
    with np.errstate(all="ignore"):
        result = compute()
    for part in (result if isinstance(result, tuple) else (result,)):
        if part is not None and not np.all(np.isfinite(np.asarray(part))):
            raise ValueError(f"{what} is outside the float64 range (about 1.8e308): {hint}")
    return result


def uniform_step(t: np.ndarray, reason: str, rtol: float) -> float:
    """The step of the increasing 1-D times ``t``, refusing steps that differ from their
    median by more than ``rtol`` of it; the ``ValueError`` gives ``reason`` and the range."""
    h = np.diff(t)
    med = float(np.median(h))
    dev = np.abs(h - med)
    if np.any(h <= 0) or float(np.max(dev)) > rtol * med:
        i = int(np.argmax(dev))
        raise ValueError(f"t must be uniformly sampled ({reason}); got steps from "
                         f"{float(h.min())!r} to {float(h.max())!r} s (worst at index {i})")
    return med


def finish(result: np.ndarray, *inputs: np.ndarray):
    """Return a Python float when every input was a scalar, else the array."""
    if all(np.ndim(x) == 0 for x in inputs) and np.ndim(result) == 0:
        return float(result)
    return result
