"""The option parser of every command line of the package (``python -m article_kit`` and its games).

A user's mistake on a command line is one line on stderr, ``prog: error: ... (see --help)``, and exit
status 2: never argparse's usage block above it, never a traceback.
"""
from __future__ import annotations

import argparse


class Parser(argparse.ArgumentParser):
    """An :class:`argparse.ArgumentParser` whose errors are one line on stderr and exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")
