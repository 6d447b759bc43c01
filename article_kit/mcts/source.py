"""The algorithm on the page: UCT's four phases shown from the package's own source.

The notebook prints :func:`uct_listing` instead of a copy of the code, so the page and the search that
produced every number in it cannot drift apart.
"""
from __future__ import annotations

import inspect
import textwrap
from collections.abc import Callable
from typing import Any

from article_kit.errors import InputError

#: The readable search's four phases, by the method names of :class:`~article_kit.mcts.search.MonteCarlo`.
PHASES = ("select", "expand", "simulate", "backpropagate")


class Listing:
    """Source text shown as a Python code block (``text/markdown``) with a plain-text fallback."""

    def __init__(self, text: str) -> None:
        self.text = text

    def _repr_mimebundle_(self, include: Any = None, exclude: Any = None) -> dict[str, str]:
        return {"text/markdown": f"```python\n{self.text}\n```", "text/plain": self.text}

    def __repr__(self) -> str:
        return self.text


def _without_docstring(lines: list[str]) -> list[str]:
    start = next(i for i, line in enumerate(lines) if line.rstrip().endswith(":")) + 1
    body = lines[start].strip()
    if not body.startswith(('"""', "'''")):
        return lines
    quote = body[:3]
    end = start if body.count(quote) >= 2 and len(body) > 3 else next(
        i for i in range(start + 1, len(lines)) if quote in lines[i])
    return lines[:start] + lines[end + 1:]


def listing(*functions: Callable[..., Any], docstrings: bool = False) -> Listing:
    """The source of ``functions``, one after another (docstrings dropped unless asked for)."""
    if not functions:
        raise InputError("name at least one function to show", field="functions", value=functions)
    parts = []
    for func in functions:
        lines = textwrap.dedent(inspect.getsource(func)).rstrip("\n").split("\n")
        parts.append("\n".join(lines if docstrings else _without_docstring(lines)))
    return Listing("\n\n".join(parts))


def uct_listing() -> Listing:
    """Selection, expansion, simulation and back-propagation as :class:`MonteCarlo` runs them: its four
    phase methods when the search has them, else the one-function playout and the solver's back-up."""
    from article_kit.mcts.search import MonteCarlo

    if all(hasattr(MonteCarlo, name) for name in PHASES):
        return listing(*(getattr(MonteCarlo, name) for name in PHASES))
    return listing(MonteCarlo._simulate, MonteCarlo._prove)
