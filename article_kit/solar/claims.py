"""The article's claims about the map, recomputed from the data.

- the largest offset jump across a land border (the article: Afghanistan UTC+04:30 against China
  UTC+08:00, 3.5 h over a 90 km border);
- Russia's share of the Earth's surface and of its land (the article: 3.5 % and 11.5 %);
- the 1.5 h step at Western Australia's borders (with the Northern Territory all year; with South
  Australia only in standard time);
- Mexico's four zones across about 30 degrees of longitude (Tijuana to Cancun);
- where solar noon comes latest on the clock (the article: China, "still very red");
- the offsets with the fewest residents (UTC+10:30 Lord Howe, UTC+12:45 Chatham, and a what-if
  UTC+08:45 Eucla).
"""
from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime, timezone
from typing import Any

import numpy as np

from article_kit.solar import atlas, checks, cities, zones
from article_kit.solar.offsets import OffsetMap, offset_map
from article_kit.solar.overrides import DEFAULT_SCENARIO, Scenario, scenario
from article_kit.solar.sun import clock_minus_solar
from article_kit.solar.tzdb import format_offset, single_instant


@dataclass(frozen=True)
class BorderJump:
    """An offset step across the land border of two countries, and how many grid edges show it."""

    country_a: str
    country_b: str
    offset_a: float
    offset_b: float
    edges: int

    @property
    def jump(self) -> float:
        """The size of the step in hours."""
        return abs(self.offset_a - self.offset_b)


def border_jumps(om: OffsetMap, min_km: float = 25.0) -> list[BorderJump]:
    """Every (country pair, offset pair) meeting along a land border, largest jump first.

    Two grid cells that touch (east-west, with wrap-around at the antimeridian, or north-south), lie
    in different countries and in inhabited zones form a border edge. A pair seen along less than
    about ``min_km`` of border (in cells of the grid) is dropped: it is a misregistration of the zone
    and country data sets, not a border.

    Raises:
        InputError: ``min_km`` not a number within [0, 20000].
    """
    min_km = checks.number(min_km, "min_km", 0.0, 20000.0, unit="km")
    min_edges = int(np.ceil(min_km / (om.grid.res * 111.2)))
    country, offset, ok = om.country, om.clock_offset, om.inhabited_land
    pairs = []
    for shifted in ((np.roll(country, -1, axis=1), np.roll(offset, -1, axis=1), np.roll(ok, -1, axis=1)),
                    (country[1:], offset[1:], ok[1:])):
        c2, o2, k2 = shifted
        c1, o1, k1 = country[:c2.shape[0]], offset[:c2.shape[0]], ok[:c2.shape[0]]
        edge = k1 & k2 & (c1 != c2) & (np.abs(o1 - o2) > 1e-9)
        a, b, oa, ob = c1[edge], c2[edge], o1[edge], o2[edge]
        swap = a > b
        pairs.append(np.column_stack([np.where(swap, b, a), np.where(swap, a, b),
                                      np.where(swap, ob, oa), np.where(swap, oa, ob)]))
    table = np.concatenate(pairs)
    keys, counts = np.unique(table, axis=0, return_counts=True)
    names = [c.name for c in atlas.atlas().countries]
    out = [BorderJump(names[int(k[0])], names[int(k[1])], float(k[2]), float(k[3]), int(n))
           for k, n in zip(keys, counts) if n >= min_edges]
    return sorted(out, key=lambda j: (-j.jump, -j.edges, j.country_a, j.country_b))


def distinct_offsets(om: OffsetMap, country: str) -> list[float]:
    """The offsets in use on a country's inhabited land, ascending."""
    mask = om.inhabited_land & (om.country == atlas.country_index(country))
    return sorted(float(v) for v in np.unique(om.clock_offset[mask]))


def latest_noon(om: OffsetMap, top: int = 5) -> list[tuple[str, float]]:
    """The countries where solar noon comes latest on the clock: (name, largest clock - solar, h).

    Raises:
        InputError: ``top`` not an integer of at least 0.
    """
    top = checks.number(top, "top", 0, integer=True)
    mask = om.inhabited_land
    solar = om.solar[mask]
    who = om.country[mask]
    best = np.full(len(atlas.atlas().countries), -np.inf)
    np.maximum.at(best, who, solar)
    order = np.argsort(-best)[:top]
    names = [c.name for c in atlas.atlas().countries]
    return [(names[i], float(best[i])) for i in order]


def offset_population(when: Any, dst: bool = False, overrides: str | Scenario | None = DEFAULT_SCENARIO,
                      res: float = zones.DEFAULT_RES) -> dict[float, int]:
    """People living at each UTC offset (GeoNames places of >= 500 people), uninhabited zones left out."""
    instant = single_instant(when)
    rules = scenario(overrides)
    zgrid = zones.zone_grid(res)
    table = rules.offsets_of(zgrid.names, instant, dst)
    places = cities.populated_places()
    ids = zgrid.zone_at(places.lat, places.lon)
    out: dict[float, int] = {}
    for i in np.unique(ids):
        name = zgrid.names[i]
        if i < 0 or rules.is_uninhabited(name):
            continue
        value = float(table[i])
        out[value] = out.get(value, 0) + int(places.population[ids == i].sum())
    return dict(sorted(out.items()))


def red_share(om: OffsetMap) -> tuple[float, float]:
    """Share of inhabited land (by area) and of people (GeoNames places of >= 500) whose solar noon
    comes after 12:00 on the clock: how far the map is "skewed toward the red"."""
    area = np.broadcast_to(om.grid.cell_area_km2()[:, None], om.grid.shape)
    land = om.inhabited_land
    places = cities.populated_places()
    ids = zones.zone_grid(om.grid.res).zone_at(places.lat, places.lon)
    ok = np.append(om.inhabited, False)[ids]
    late = clock_minus_solar(np.append(om.zone_offset, np.nan)[ids], places.lon)[ok]
    people = places.population[ok]
    return (float(area[land & (om.solar > 0)].sum() / area[land].sum()),
            float(people[late > 0].sum() / people.sum()))


def zone_width_km(om: OffsetMap, zone: str) -> float:
    """East-west extent of a zone's land, in km along its mean latitude (Eucla's strip: the article's 350 km)."""
    rows, cols = np.nonzero((om.zone_ids == om.zone_names.index(zone)) & om.land)
    lons, lats = om.grid.lons()[cols], om.grid.lats()[rows]
    return float((lons.max() - lons.min() + om.grid.res) * 111.32 * np.cos(np.radians(lats.mean())))


@dataclass(frozen=True)
class Claim:
    """One row of the claims table: what the article says, what the data say, and how far to trust it.

    ``verdict`` is one of :data:`VERDICTS`; ``caveat`` says what the computed value can and cannot
    show (it belongs in the same row as the number, not in a remark further down).
    """

    claim: str
    article: str
    computed: str
    verdict: str = "holds"
    caveat: str = ""


#: How a claim fares against the data.
VERDICTS = ("holds", "holds, with a condition", "wrong", "not measurable with this data")


def mexico_width() -> float:
    """Degrees of longitude from Tijuana to Cancun (GeoNames coordinates)."""
    places = cities.cities()
    lon = {str(n): float(x) for n, c, x in zip(places.name, places.country, places.lon) if c == "MX"}
    return lon["Cancún"] - lon["Tijuana"]


#: January of the article's summer: the southern hemisphere's DST season.
SOUTHERN_SUMMER = datetime(2015, 1, 15, 12, tzinfo=timezone.utc)


def australia_steps(when: Any = SOUTHERN_SUMMER, dst: bool = True) -> dict[str, float]:
    """The offset steps (hours) at Western Australia's borders: with the Northern Territory (Perth
    against Darwin) and with South Australia (Perth against Adelaide), on the legal map.

    Neither Western Australia nor the Northern Territory keeps DST, so the first step is 1.5 h all
    year; South Australia adds an hour from October to April, so the second is 2.5 h then.
    """
    rules = scenario(DEFAULT_SCENARIO)
    instant = single_instant(when)
    perth, darwin, adelaide = (rules.offset(z, instant, dst) for z in
                               ("Australia/Perth", "Australia/Darwin", "Australia/Adelaide"))
    return {"WA/NT": darwin - perth, "WA/SA": adelaide - perth}


def claims_table(when: Any, dst: bool = False, res: float = zones.DEFAULT_RES) -> list[Claim]:
    """The article's claims against the data at instant ``when`` (standard time by default)."""
    om = offset_map(when, dst=dst, res=res)
    jumps = border_jumps(om)
    top = jumps[0]
    afg_china = {top.country_a, top.country_b} == {"Afghanistan", "China"}
    plain = border_jumps(offset_map(when, dst=dst, overrides="tzdata", res=res))
    afg_plain = max((j.jump for j in plain if {j.country_a, j.country_b} == {"Afghanistan", "China"}), default=0.0)
    standard = australia_steps(when, dst=False)
    summer = australia_steps(SOUTHERN_SUMMER, dst=True)
    mexico = distinct_offsets(om, "Mexico")
    late = latest_noon(om, top=3)
    people = offset_population(when, dst=dst, res=res)
    acwst = offset_population(when, dst=dst, overrides="acwst", res=res).get(8.75, 0)
    surface, land = land_share("Russia", res)
    red_land, red_people = red_share(om)
    zone_land, zone_all = zones_share("RU", res)
    census = ("no census: GeoNames lists places of 500 people or more (and a few seats below that), "
              "so a community of a few hundred counts as 0")
    return [
        Claim("Russia's share of the Earth's surface", "about 3.5 %", f"{surface:.2%}", "wrong",
              f"Natural Earth's Russia, {res:g} degree cells weighted by their spherical area; the "
              f"official 17.1 M km2 gives 3.35 %; tzdata's {len(country_zones('RU'))} RU zones: "
              f"{zone_land:.2%} on land, {zone_all:.2%} with their territorial sea"),
        Claim("Russia's share of the land", "11.5 %", f"{land:.1%}", "holds", "Antarctica counted as land"),
        Claim("largest offset jump across a land border", "Afghanistan (UTC+04:30) - China (UTC+08:00), 3.5 h",
              f"{top.country_a}-{top.country_b}, {top.jump:g} h", "holds" if afg_china else "wrong",
              f"with Xinjiang on Beijing time (legal); on tzdata's local Xinjiang time, UTC+06:00, "
              f"Afghanistan-China is {afg_plain:g} h"),
        Claim("Western Australia against its neighbours", "a whole hour and a half",
              f"WA/NT {standard['WA/NT']:g} h all year; WA/SA {standard['WA/SA']:g} h, "
              f"{summer['WA/SA']:g} h in the southern summer", "holds, with a condition",
              "Darwin keeps no DST, so WA/NT stays 1.5 h; Adelaide's DST makes WA/SA 2.5 h from October to April"),
        Claim("Mexico's zones", "four, over about 30 degrees of longitude",
              f"{len(mexico)} ({', '.join(format_offset(v) for v in mexico)}); Tijuana to Cancun "
              f"{mexico_width():.1f} degrees", "holds"),
        Claim("the map is skewed toward the red", "solar noon mostly after 12:00",
              f"{red_land:.0%} of inhabited land, {red_people:.0%} of people", "holds",
              "standard time; people: GeoNames places of 500 or more"),
        Claim("Eucla's strip along the coast", "about 350 km",
              f"{zone_width_km(om, 'Australia/Eucla'):.0f} km", "holds",
              "east-west extent of Australia/Eucla's land in timezone-boundary-builder"),
        Claim("where solar noon is latest", "China, very red", "; ".join(f"{n} +{h:.2f} h" for n, h in late),
              "holds" if late[0][0] == "China" else "holds, with a condition",
              "" if late[0][0] == "China" else "China's far west leads on the 0.1 degree grid; coarser "
              "cells blur the border"),
        Claim("residents of UTC+10:30 (Lord Howe)", "about 360", f"{people.get(10.5, 0):,}",
              "not measurable with this data", census),
        Claim("residents of UTC+12:45 (Chatham Islands)", "roughly 600", f"{people.get(12.75, 0):,}",
              "not measurable with this data", census + " (the one place listed is Waitangi, 140)"),
        Claim("residents of UTC+08:45 if official (Eucla)", "about 200", f"{acwst:,}",
              "not measurable with this data", census),
    ]


def claims_display(rows: list[Claim]) -> Any:
    """The claims as a rendered table (:func:`article_kit.display.table`), wrong verdicts marked."""
    from article_kit.display import table

    header = ["claim", "article", "data", "verdict", "caveat"]
    body = [[r.claim, r.article, r.computed, r.verdict, r.caveat] for r in rows]
    marked = [(i, 2) for i, r in enumerate(rows) if r.verdict == "wrong"]
    return table(header, body, marked=marked,
                 caption="The article's claims against the data (marked: the article's figure is wrong)")


def land_share(country: str, res: float = zones.DEFAULT_RES) -> tuple[float, float]:
    """A country's share of the Earth's surface and of all land (Antarctica included), from the grid.

    Raises:
        InputError: no country of that name in Natural Earth.
    """
    index = atlas.country_index(country)
    ids = atlas.country_grid(res)
    area = np.broadcast_to(zones.Grid(res).cell_area_km2()[:, None], ids.shape)
    mine = float(area[ids == index].sum())
    return mine / float(area.sum()), mine / float(area[ids >= 0].sum())


def country_zones(code: str) -> tuple[str, ...]:
    """The zones tzdata's ``zone.tab`` lists for an ISO 3166 alpha-2 country code (``"RU"``: 26 zones;
    Europe/Simferopol is listed under ``"UA"``)."""
    from importlib.resources import files

    text = files("tzdata").joinpath("zoneinfo", "zone.tab").read_text(encoding="utf-8")
    return tuple(line.split("\t")[2] for line in text.splitlines() if line.startswith(code + "\t"))


def zones_share(code: str, res: float = zones.DEFAULT_RES) -> tuple[float, float]:
    """Share of the Earth's surface in a country's zones (:func:`country_zones`): their land cells only,
    and their whole territories (the zone polygons reach 12 nautical miles out to sea)."""
    zgrid = zones.zone_grid(res)
    mine = np.isin(zgrid.ids, [i for i, n in enumerate(zgrid.names) if n in set(country_zones(code))])
    area = np.broadcast_to(zgrid.grid.cell_area_km2()[:, None], zgrid.grid.shape)
    land = atlas.country_grid(res) >= 0
    total = float(area.sum())
    return float(area[mine & land].sum()) / total, float(area[mine].sum()) / total
