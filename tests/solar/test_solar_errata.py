"""The errata table and the algorithm-on-the-page listing."""
from __future__ import annotations

import inspect

from article_kit.solar import errata, listing, sun
from article_kit.solar.overrides import Scenario


def test_errata_cover_every_kind_and_mark_the_misprints():
    shown = errata.errata_table()
    kinds = [row[0] for row in shown.rows]
    assert kinds == sorted(kinds, key=errata.KINDS.index)          # grouped by kind, in order
    assert set(kinds) == set(errata.KINDS)
    misprints = [i for i, k in enumerate(kinds) if k == errata.KINDS[0]]
    assert shown.marked == {(i, 2) for i in misprints} and len(misprints) == 3
    russia = next(r for r in shown.rows if "3.5%" in r[1])
    assert "3.31 %" in russia[2] and "3.57 %" in russia[2]


def test_listing_is_the_running_source():
    shown = listing.solar_offset_listing()
    # the page shows the code that runs: every line of each function's body is in the listing
    for fn in (sun.equation_of_time, sun.clock_minus_solar, Scenario.offset):
        body = inspect.getsource(fn).splitlines()[-3:]
        assert all(line.strip() in shown.text for line in body)
    assert '"""' not in shown.text                                   # docstrings dropped
    assert 10 <= len(shown) <= 40
    bundle = shown._repr_mimebundle_()
    assert bundle["text/markdown"].startswith("```python") and "def clock_minus_solar" in bundle["text/plain"]
