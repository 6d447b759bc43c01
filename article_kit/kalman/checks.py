"""Input checks at the boundary of the Kalman library.

Every public function converts its arguments here once: to float arrays, with the trailing
(matrix) dimensions the state size demands, finite, and for covariances symmetric and positive
(semi-)definite. Leading dimensions are batch dimensions and must broadcast against each other.
A failed check raises :class:`article_kit.errors.InputError` (a ``ValueError``) naming the argument,
the shape it should have had and the shape it had.

Design decisions: an array argument is real numbers, given as a numpy array or (nested) sequence of
integers or floats; booleans, complex numbers (numpy would drop the imaginary part), strings (numpy
would parse ``"1.5"``), Python objects (``None``, ``Fraction``...) and ragged nested lists are
errors, not converted. A scalar parameter (a count, a standard deviation, a confidence) is a real
Python or numpy number, not a string, a bool or an array; a count may be an integral float (``3.0``).
"""
from __future__ import annotations

import math
import numbers
import reprlib
from typing import Any

import numpy as np

from article_kit.errors import InputError

#: Relative tolerance for the symmetry of a covariance matrix.
SYMMETRY_RTOL = 1e-9
#: Eigenvalues above ``-PSD_RTOL * largest |eigenvalue|`` count as non-negative.
PSD_RTOL = 1e-9


def _shape_text(dims: tuple[int, ...]) -> str:
    return "(..., " + ", ".join(str(d) for d in dims) + ")" if dims else "(...)"


#: What a numpy dtype kind that is not a real number holds, for the message.
_NOT_REAL = {"b": "booleans", "c": "complex numbers", "U": "strings", "S": "bytes", "O": "Python objects",
             "M": "dates", "m": "time spans", "V": "records"}


_REPR = reprlib.Repr()
_REPR.maxstring = _REPR.maxother = 40
_REPR.maxlist = _REPR.maxtuple = 4


class _Shown:
    """A value shown abridged (``reprlib``) in an error message: a long list is not printed whole."""

    __slots__ = ("text",)

    def __init__(self, value: Any) -> None:
        self.text = _REPR.repr(value)

    def __repr__(self) -> str:
        return self.text


def _short(value: Any) -> _Shown:
    return _Shown(value)


def array(value: Any, name: str) -> np.ndarray:
    """``value`` as a float64 array; anything but real numbers is an error naming ``name``."""
    if type(value) is np.ndarray and value.dtype == np.float64:
        return value
    try:
        a = np.asarray(value)
    except (TypeError, ValueError):
        raise InputError("not a numeric array: a ragged nested sequence (its rows differ in length or depth); "
                         "expected a rectangular array of real numbers", field=name, value=_short(value)) from None
    if a.dtype.kind not in "fiu":
        what = _NOT_REAL.get(a.dtype.kind, f"dtype {a.dtype}")
        raise InputError(f"not a numeric array: expected real numbers, got {what} (dtype {a.dtype})",
                         field=name, value=_short(value))
    return a.astype(np.float64, copy=False)


def real(value: Any, name: str) -> float:
    """A finite real number: a Python or numpy int or float (not a bool, a string or an array)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise InputError(f"expected a real number, got {type(value).__name__}", field=name, value=value)
    v = float(value)
    if not math.isfinite(v):
        raise InputError("must be a finite number", field=name, value=value)
    return v


def positive(value: Any, name: str) -> float:
    """A positive finite real number (see :func:`real`)."""
    v = real(value, name)
    if v <= 0.0:
        raise InputError("must be a positive finite number", field=name, value=value)
    return v


def count(value: Any, name: str, what: str = "must be a positive integer", least: int = 1) -> int:
    """An integer of at least ``least`` (an integral float such as ``3.0`` counts); ``what`` is the message."""
    v = real(value, name) if not isinstance(value, numbers.Integral) or isinstance(value, (bool, np.bool_)) else value
    if int(v) != v or v < least:
        raise InputError(what, field=name, value=value)
    return int(v)


def finite(a: np.ndarray, name: str) -> np.ndarray:
    """Raise unless every entry of ``a`` is finite; the message gives the first bad index."""
    if not np.isfinite(a).all():
        bad = tuple(int(i) for i in np.argwhere(~np.isfinite(a))[0])
        raise InputError(f"contains {float(a[bad])} at index {bad}; every entry must be finite", field=name)
    return a


def trailing(value: Any, name: str, dims: tuple[int, ...], why: str = "") -> np.ndarray:
    """``value`` as a finite float array whose last ``len(dims)`` dimensions equal ``dims``.

    ``why`` explains where the expected sizes come from (e.g. ``"n = 2 from x of shape (2,)"``).
    """
    a = finite(array(value, name), name)
    if a.ndim < len(dims) or a.shape[a.ndim - len(dims):] != dims:
        hint = f" ({why})" if why else ""
        raise InputError(f"expected shape {_shape_text(dims)}{hint}, got {a.shape}", field=name)
    return a


def vector(value: Any, name: str, size: int | None = None, why: str = "") -> np.ndarray:
    """A finite ``(..., size)`` array; a 0-d value counts as a vector of length one."""
    a = array(value, name)
    if a.ndim == 0:
        a = a.reshape(1)
    if size is None:
        return finite(a, name)
    return trailing(a, name, (size,), why)


def covariance(value: Any, name: str, size: int, why: str = "", *, definite: bool) -> np.ndarray:
    """A ``(..., size, size)`` symmetric positive definite (``definite``) or semi-definite matrix.

    A 0-d value ``s`` stands for ``s`` times the identity.
    """
    a = array(value, name)
    if a.ndim == 0:
        a = a * np.eye(size)
    a = trailing(a, name, (size, size), why)
    scale = np.abs(a).max(initial=0.0)
    asym = np.abs(a - np.swapaxes(a, -1, -2)).max(initial=0.0)
    if asym > SYMMETRY_RTOL * max(scale, np.finfo(float).tiny):
        raise InputError(f"not symmetric (largest |{name} - {name}^T| entry is {asym:.3g})", field=name)
    if definite:
        try:
            np.linalg.cholesky(a)
        except np.linalg.LinAlgError:
            raise InputError("not positive definite (Cholesky factorisation failed)", field=name) from None
    else:
        eig = np.linalg.eigvalsh(a)
        lowest = eig.min(initial=0.0)
        if lowest < -PSD_RTOL * max(np.abs(eig).max(initial=0.0), np.finfo(float).tiny):
            raise InputError(f"not positive semi-definite (smallest eigenvalue {lowest:.3g})", field=name)
    return a


def batch_shape(**shapes: tuple[int, ...]) -> tuple[int, ...]:
    """The broadcast of the named batch shapes; incompatible ones are an error listing them all."""
    try:
        return np.broadcast_shapes(*shapes.values())
    except ValueError:
        listing = ", ".join(f"{k}: {v}" for k, v in shapes.items())
        raise InputError(f"leading (batch) dimensions do not broadcast: {listing}", field=", ".join(shapes)) from None
