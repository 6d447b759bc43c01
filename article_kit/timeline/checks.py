"""The timeline's one check of call arguments: numbers, arrays, flags, texts, days, paths, sequences.

Every public function of :mod:`article_kit.timeline` that takes a value from its caller checks it
here, once, where it enters, and raises :class:`~article_kit.errors.InputError` naming the argument
and the value. The rules are design decisions, the same for claims, layout, figures and events:

- a number is an ``int`` or ``float`` (or a NumPy one), never a ``bool``: ``True`` passed as a width
  is a mistake, not the number 1; a text such as ``"5"`` is not converted;
- NaN is never accepted; an infinity only where the caller says it means "no bound" (a claim's
  ``low`` and ``high``);
- an array of numbers is one-dimensional, numeric (not bool, text or objects) and finite in every
  element; a count (rows of a label) is an integer or a float with a whole value, never rounded;
- a flag is a ``bool``: the text ``"no"`` is not taken for true;
- a day is a :class:`datetime.date` and not a :class:`datetime.datetime`, whose comparisons with
  dates raise ``TypeError``;
- a sequence of things is any iterable but a single text (``"Linux"`` is not a list of lanes) or a
  single thing, and every item is checked.
"""
from __future__ import annotations

import math
import numbers
import os
from collections.abc import Iterable
from datetime import date, datetime
from itertools import repeat
from pathlib import Path
from typing import Any

import numpy as np

from article_kit.errors import InputError


def number(value: Any, name: str, *, minimum: float | None = None, above: bool = False,
           infinite: bool = False) -> float:
    """``value`` as a float, checked: a real number, finite unless ``infinite``, and at least
    ``minimum`` (strictly above it with ``above``)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise InputError("expected a number", field=name, value=value)
    x = float(value)
    if math.isnan(x) or (math.isinf(x) and not infinite):
        raise InputError("expected a finite number", field=name, value=value)
    if minimum is not None and (x <= minimum if above else x < minimum):
        raise InputError(f"expected a number {'>' if above else '>='} {minimum:g}", field=name, value=value)
    return x


def integer(value: Any, name: str, *, minimum: int | None = None, maximum: int | None = None) -> int:
    """``value`` as an int, checked: an integer (not a bool, not a float) in ``minimum..maximum``."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise InputError("expected a whole number", field=name, value=value)
    n = int(value)
    if (minimum is not None and n < minimum) or (maximum is not None and n > maximum):
        bounds = (f"from {minimum} to {maximum}" if minimum is not None and maximum is not None
                  else f">= {minimum}" if minimum is not None else f"<= {maximum}")
        raise InputError(f"expected a whole number {bounds}", field=name, value=value)
    return n


def flag(value: Any, name: str) -> bool:
    """``value`` as a bool, checked: ``True`` or ``False`` (a NumPy bool too), nothing merely truthy."""
    if not isinstance(value, (bool, np.bool_)):
        raise InputError("expected True or False", field=name, value=value)
    return bool(value)


def text(value: Any, name: str, *, empty: bool = True) -> str:
    """``value`` checked to be a str (non-empty after stripping unless ``empty``)."""
    if not isinstance(value, str):
        raise InputError("expected a text (str)", field=name, value=value)
    if not empty and not value.strip():
        raise InputError("expected a non-empty text", field=name, value=value)
    return value


def day(value: Any, name: str) -> date:
    """``value`` checked to be a :class:`datetime.date` (not a ``datetime``)."""
    if not isinstance(value, date) or isinstance(value, datetime):
        raise InputError("expected a datetime.date", field=name, value=value)
    return value


def path(value: Any, name: str) -> Path:
    """``value`` as a :class:`~pathlib.Path`, checked: a str or an ``os.PathLike``, not empty."""
    if not isinstance(value, (str, os.PathLike)) or not str(value).strip():
        raise InputError("expected a file path (str or pathlib.Path)", field=name, value=value)
    return Path(value)


def sequence_of(value: Any, name: str, kind: type, what: str) -> list:
    """``value`` as a list, checked: an iterable (not a single text) whose every item is a ``kind``
    (``what`` names it in the message, e.g. ``"timeline Event"``)."""
    if isinstance(value, (str, bytes, kind)) or not isinstance(value, Iterable):
        raise InputError(f"expected a sequence of {what}s", field=name, value=value)
    items = list(value)
    if not all(map(isinstance, items, repeat(kind))):  # C-speed on the good path
        i, item = next((i, x) for i, x in enumerate(items) if not isinstance(x, kind))
        raise InputError(f"expected a {what}", field=f"{name}[{i}]", value=item)
    return items


def folder(value: Any, name: str) -> Path:
    """``value`` as a :class:`~pathlib.Path` to a folder that exists or can be made (no file in the way)."""
    found = path(value, name)
    blocked = next((p for p in (found, *found.parents) if p.exists()), None)
    if blocked is not None and not blocked.is_dir():
        raise InputError(f"expected a folder, but {blocked} is a file", field=name, value=str(value))
    return found


def _first_bad(mask: np.ndarray, values: np.ndarray, name: str, reason: str) -> None:
    """Raise for the first element where ``mask`` is True, naming ``name[index]`` and its value."""
    if mask.any():
        i = int(np.flatnonzero(mask)[0])
        raise InputError(reason, field=f"{name}[{i}]", value=values[i].item())


def numbers_1d(value: Any, name: str, *, minimum: float | None = None, above: bool = False,
               maximum: float | None = None, whole: bool = False) -> np.ndarray:
    """``value`` as a 1-D float array (int with ``whole``), checked vectorised: numeric, finite, at
    least ``minimum`` (strictly above with ``above``), at most ``maximum`` and, with ``whole``, of
    whole values."""
    try:
        raw = np.asarray(value)
    except (TypeError, ValueError) as exc:  # ragged nested lists
        raise InputError(f"expected a 1-D array of numbers ({exc})", field=name, value=value) from None
    if raw.dtype.kind not in "iuf":
        raise InputError(f"expected a 1-D array of numbers, got dtype {raw.dtype}", field=name, value=value)
    if raw.ndim != 1:
        raise InputError(f"expected a 1-D array of numbers, got shape {raw.shape}", field=name, value=value)
    arr = raw.astype(float)
    _first_bad(~np.isfinite(arr), raw, name, "expected finite numbers")
    if minimum is not None:
        _first_bad(arr <= minimum if above else arr < minimum, raw, name,
                   f"expected numbers {'>' if above else '>='} {minimum:g}")
    if maximum is not None:
        _first_bad(arr > maximum, raw, name, f"expected numbers <= {maximum:g}")
    if whole:
        _first_bad(arr != np.round(arr), raw, name, "expected whole numbers")
        return arr.astype(int)
    return arr


def same_length(**arrays: np.ndarray) -> int:
    """The common length of the named 1-D arrays; an error naming them all when they differ."""
    lengths = {name: len(a) for name, a in arrays.items()}
    if len(set(lengths.values())) > 1:
        raise InputError(f"{', '.join(lengths)} must have one length", field=", ".join(lengths),
                         value=lengths)
    return next(iter(lengths.values()), 0)
