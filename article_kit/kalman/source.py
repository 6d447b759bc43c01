"""The algorithm on the page: a function's own source, shown as a code block in the notebook.

The notebook shows the filter's heart from :mod:`.linear` as it runs, so that the page and the code
cannot drift apart. :func:`listing` reads the source with :func:`inspect.getsource`, can drop the
docstrings and replace a named block (a speed path that gives the same numbers) with a one-line comment.
"""
from __future__ import annotations

import inspect
import textwrap
from collections.abc import Callable
from typing import Any

from article_kit.errors import InputError


class Listing:
    """Source text shown as a Python code block (``text/markdown``) with a plain-text fallback."""

    def __init__(self, text: str) -> None:
        self.text = text

    def _repr_mimebundle_(self, include: Any = None, exclude: Any = None) -> dict[str, str]:
        return {"text/markdown": f"```python\n{self.text}\n```", "text/plain": self.text}

    def __repr__(self) -> str:
        return self.text


def _without_docstring(lines: list[str]) -> list[str]:
    """Drop the docstring that follows the ``def`` line(s), if there is one."""
    start = next(i for i, line in enumerate(lines) if line.rstrip().endswith(":")) + 1
    body = lines[start].strip()
    if not body.startswith(('"""', "'''")):
        return lines
    quote = body[:3]
    end = start if body.count(quote) >= 2 and len(body) > 3 else next(
        i for i in range(start + 1, len(lines)) if quote in lines[i])
    return lines[:start] + lines[end + 1:]


def _elide(lines: list[str], marker: str, note: str) -> list[str]:
    """Replace the block whose first line contains ``marker`` (and everything indented under it)."""
    hits = [i for i, line in enumerate(lines) if marker in line]
    if len(hits) != 1:
        raise InputError("the marker must occur on exactly one line of the source", field="elide", value=marker)
    i = hits[0]
    indent = len(lines[i]) - len(lines[i].lstrip())
    j = i + 1
    while j < len(lines) and (not lines[j].strip() or len(lines[j]) - len(lines[j].lstrip()) > indent):
        j += 1
    return lines[:i] + [" " * indent + "# " + note] + lines[j:]


def listing(*functions: Callable[..., Any], docstrings: bool = False,
            elide: dict[str, str] | None = None) -> Listing:
    """The source of ``functions``, one after another; ``elide`` maps a marker line to its replacement comment."""
    if not functions:
        raise InputError("name at least one function to show", field="functions")
    parts = []
    for func in functions:
        lines = textwrap.dedent(inspect.getsource(func)).rstrip("\n").split("\n")
        if not docstrings:
            lines = _without_docstring(lines)
        for marker, note in (elide or {}).items():
            if any(marker in line for line in lines):
                lines = _elide(lines, marker, note)
        parts.append("\n".join(lines))
    return Listing("\n\n".join(parts))


def filter_listing() -> Listing:
    """Eq. 7 (``predict``) and eqs. 18-19 (``update``) exactly as :mod:`.linear` computes them for one filter.

    The batched paths give the same numbers with the same products over leading dimensions; the page
    shows the one-filter path, the plainest.
    """
    from article_kit.kalman import linear

    one = getattr(linear, "_correct_one", linear._correct)
    return listing(linear.predict, linear.update, one,
                   elide={"COLUMNS_FROM:": "(a batch of many filters sharing H and R takes a faster "
                                           "column layout here: the same numbers)"})
