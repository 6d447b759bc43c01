"""The solar article's errata in one table, by kind, with the evidence for each.

Numbers here are the ones the tests assert (``tests/solar``): Russia's share in
``test_solar_claims.py``, the Australian steps there too, the Scoresbysund behaviour in
``test_solar_offsets.py``, the territories of the legal scenario in ``test_solar_overrides.py``.
"""
from __future__ import annotations

from typing import Any

#: The kinds of erratum, in the order the table shows them.
KINDS = ("misprint or wrong figure", "bug in a listing", "ambiguity the data cannot settle", "our design choice")

#: (kind, the article's words, what we found, evidence).
ERRATA: tuple[tuple[str, str, str, str], ...] = (
    ("misprint or wrong figure", "Russia: about 3.5% of the world's area",
     "3.31 % (3.35 % from the official 17.1 M km2); 3.5 % is reached only by counting Russia's "
     "territorial sea (its 26 tzdata zones: 3.30 % on land, 3.57 % with the sea)",
     "Natural Earth's Russia on the 0.1 degree grid, each cell weighted by its spherical area; an "
     "unweighted cell count would give 4.5 %"),
    ("misprint or wrong figure", "Western against Central Australia: a whole hour and a half",
     "Western Australia against the Northern Territory: 1.5 h all year (Darwin keeps no DST); against "
     "South Australia: 1.5 h in standard time, 2.5 h from October to April",
     "tzdata: Perth UTC+08:00, Darwin UTC+09:30 all year; Adelaide UTC+09:30, UTC+10:30 with DST"),
    ("misprint or wrong figure", "UTC+10:30, Lord Howe Island (a timezone of its own)",
     "Lord Howe moves half an hour in summer, to UTC+11:00, which it then shares with other places; "
     "UTC+10:30 is its own only from April to October",
     "tzdata Australia/Lord_Howe: UTC+10:30, UTC+11:00 with DST"),
    ("bug in a listing", "(none)", "The article prints no code; its tool lives in the author's repository",
     "-"),
    ("ambiguity the data cannot settle", "about 200 proud residents; about 360; roughly 600",
     "GeoNames counts 0 at UTC+08:45, 0 at UTC+10:30 and 140 at UTC+12:45 (Waitangi): it is a list of "
     "places of 500 people or more, not a census",
     "the census figures the article quotes are not in any shipped data set"),
    ("ambiguity the data cannot settle",
     "certain territories in Ukraine and Georgia follow Moscow time",
     "Only Crimea is on Moscow time on our map (Europe/Simferopol); Abkhazia, South Ossetia and the "
     "Donbas keep UTC+04:00 and UTC+02:00",
     "timezone-boundary-builder has no territory for them (Sukhumi and Tskhinvali fall in Asia/Tbilisi, "
     "Donetsk in Europe/Kyiv), nor has Natural Earth's admin-0 file; so the legal scenario does not "
     "claim to be the article's map"),
    ("ambiguity the data cannot settle", "The worst offender: Afghanistan (UTC+04:30) against China "
     "(UTC+08:00), 3.5 h",
     "3.5 h on official time (Xinjiang on Beijing time); on tzdata's Xinjiang time, the local usage "
     "UTC+06:00, the step is 1.5 h and the largest becomes India-China, 2.5 h",
     "which clock Xinjiang keeps is a choice between law and usage; the data hold both"),
    ("ambiguity the data cannot settle", "Solar time vs standard time",
     "The article does not say mean or apparent solar time; its map's colours do not change with the "
     "date, so mean solar time; the true Sun differs by up to 16 minutes",
     "Figure 1.4; the map here draws either"),
    ("our design choice", "use GIMP to draw over the final image",
     "Every correction is a line of data/solar/overrides.toml with its reason; nothing is painted",
     "the scenarios table above"),
    ("our design choice", "a good approximation is to draw 24 equispaced meridians",
     "Zone lines come from the zone territories, where the offset changes",
     "Figure 1.1, panel 1"),
    ("our design choice", "I would frame it as an optimization problem",
     "Labels are placed by that optimisation: simulated annealing, no label moved by hand",
     "labels.py; the overlap counts under Figure 1.2"),
    ("our design choice", "shifted the center of the map (after drawing it)",
     "The cut meridian is an argument of the projection (169 W by default)", "Figure 1.8"),
)


def errata_table() -> Any:
    """The errata as a rendered table (:func:`article_kit.display.table`), misprints marked."""
    from article_kit.display import table

    rows = sorted(ERRATA, key=lambda r: KINDS.index(r[0]))
    marked = [(i, 2) for i, r in enumerate(rows) if r[0] == KINDS[0]]
    return table(["kind", "the article says", "what the data say", "evidence"], [list(r) for r in rows],
                 marked=marked, caption="Errata of 'The Time It Takes To Change The Time'")
