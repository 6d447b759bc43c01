"""The UCT on the page is the readable search's four phase methods, as they run."""
from __future__ import annotations

import inspect

from article_kit.mcts.search import MonteCarlo
from article_kit.mcts.source import uct_listing


def test_uct_listing_shows_the_four_phases_in_at_most_forty_lines():
    shown = uct_listing()
    for phase in ("select", "expand", "simulate", "backpropagate"):
        assert f"def {phase}(" in shown.text
        last = inspect.getsource(getattr(MonteCarlo, phase)).rstrip().splitlines()[-1].strip()
        assert last in shown.text  # the running source, to its last line
    assert '"""' not in shown.text and len(shown) <= 40
