"""The algorithm on the page: the package's own source of the solar offset, for the notebook to show.

:func:`solar_offset_listing` returns the functions that compute clock minus solar time, read with
:func:`inspect.getsource` at run time (so the page shows the code that ran, never a copy that can
drift), docstrings dropped to keep the listing short; the notebook explains it step by step.
"""
from __future__ import annotations

import ast
import inspect
import textwrap
from collections.abc import Callable
from typing import Any


def _without_docstring(source: str) -> str:
    """``source`` of one function with its docstring removed (the lines that hold it)."""
    tree = ast.parse(source)
    node = tree.body[0]
    body = getattr(node, "body", [])
    if body and isinstance(body[0], ast.Expr) and isinstance(getattr(body[0], "value", None), ast.Constant) \
            and isinstance(body[0].value.value, str):
        lines = source.splitlines()
        first, last = body[0].lineno - 1, body[0].end_lineno
        return "\n".join(lines[:first] + lines[last:])
    return source


class Listing:
    """Source code as a notebook output: a Python code block (markdown) with a plain-text fallback."""

    def __init__(self, code: str, origin: str) -> None:
        self.code = code
        self.origin = origin

    def _repr_mimebundle_(self, include: Any = None, exclude: Any = None) -> dict[str, str]:
        return {"text/markdown": f"```python\n# {self.origin}\n{self.code}\n```",
                "text/plain": f"# {self.origin}\n{self.code}"}

    def __len__(self) -> int:
        return len(self.code.splitlines())


def listing(*functions: Callable[..., Any]) -> Listing:
    """The source of ``functions`` (docstrings dropped), one after the other, as a :class:`Listing`."""
    parts, origin = [], []
    for fn in functions:
        parts.append(_without_docstring(textwrap.dedent(inspect.getsource(fn))).rstrip())
        origin.append(f"{fn.__module__}.{fn.__qualname__}")
    return Listing("\n\n".join(parts), "from " + ", ".join(origin))


def solar_offset_listing() -> Listing:
    """The heart of the article, 40-odd lines: the equation of time, the offset of a zone under a
    scenario's corrections, and clock minus solar time."""
    from article_kit.solar.overrides import Scenario
    from article_kit.solar.sun import clock_minus_solar, equation_of_time

    return listing(equation_of_time, Scenario.offset, clock_minus_solar)
