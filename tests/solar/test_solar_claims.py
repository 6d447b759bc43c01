"""The article's claims and the change lists, recomputed from the data (0.1 degree grid, cached)."""
from __future__ import annotations

from datetime import datetime, timezone

import pytest

from article_kit.errors import InputError
from article_kit.solar import border_jumps, changes, claims, offset_map
from article_kit.solar.figures import ARTICLE_DATE, RUSSIA_AFTER, RUSSIA_BEFORE

UTC = timezone.utc


@pytest.fixture(scope="module")
def article_map():
    return offset_map(ARTICLE_DATE, dst=False)


def test_largest_land_border_jump_is_afghanistan_china(article_map):
    top = border_jumps(article_map)[0]
    assert {top.country_a, top.country_b} == {"Afghanistan", "China"}
    assert top.jump == 3.5 and {top.offset_a, top.offset_b} == {4.5, 8.0}


def test_without_the_xinjiang_override_the_jump_shrinks():
    plain = offset_map(ARTICLE_DATE, dst=False, overrides="tzdata")
    afg = [j for j in border_jumps(plain) if {j.country_a, j.country_b} == {"Afghanistan", "China"}]
    assert max(j.jump for j in afg) == 1.5   # UTC+04:30 against Xinjiang time, UTC+06:00
    top = border_jumps(plain)[0]
    assert {top.country_a, top.country_b} == {"India", "China"} and top.jump == 2.5


def test_australia_and_mexico(article_map):
    assert claims.distinct_offsets(article_map, "Australia") == [8.0, 9.5, 10.0]
    assert claims.distinct_offsets(article_map, "Mexico") == [-8.0, -7.0, -6.0, -5.0]
    assert claims.mexico_width() == pytest.approx(30.2, abs=0.1)   # Tijuana 117.0 W to Cancun 86.8 W


def test_skewed_toward_the_red_and_euclas_strip(article_map):
    # standard time, mid 2015: 74 % of inhabited land and 70 % of people see solar noon after 12:00
    land, people = claims.red_share(article_map)
    assert land == pytest.approx(0.742, abs=0.005) and people == pytest.approx(0.699, abs=0.005)
    # Eucla's zone runs from 125.55 to 128.95 E (cell centres) at about 31.9 S: 331 km (article: "350km")
    assert claims.zone_width_km(article_map, "Australia/Eucla") == pytest.approx(331, abs=3)


def test_latest_noon_is_western_china(article_map):
    name, hours = claims.latest_noon(article_map, top=1)[0]
    assert name == "China" and hours == pytest.approx(8 - 73.5 / 15, abs=0.05)  # westernmost China 73.5 E


def test_claims_table_rows():
    rows = {r.claim: r for r in claims.claims_table(ARTICLE_DATE, res=0.25)}
    assert rows["Mexico's zones"].computed.startswith("4 (")
    aus = rows["Western Australia against its neighbours"]
    assert aus.computed.startswith("WA/NT 1.5 h all year; WA/SA 1.5 h, 2.5 h")
    # the census caveat sits in the same row as GeoNames' numbers (Chatham 140 and Eucla 0 against
    # the article's 600 and 200), not in a remark further down
    chatham = rows["residents of UTC+12:45 (Chatham Islands)"]
    assert (chatham.article, chatham.computed, chatham.verdict) == ("roughly 600", "140",
                                                                    "not measurable with this data")
    assert "no census" in chatham.caveat and "Waitangi" in chatham.caveat
    eucla = rows["residents of UTC+08:45 if official (Eucla)"]
    assert (eucla.computed, eucla.verdict) == ("0", "not measurable with this data") and "no census" in eucla.caveat
    assert rows["residents of UTC+10:30 (Lord Howe)"].computed == "0"
    assert rows["Russia's share of the Earth's surface"].verdict == "wrong"
    assert all(r.verdict in claims.VERDICTS for r in rows.values())
    shown = claims.claims_display(list(rows.values()))
    assert (0, 2) in shown.marked and "no census" in shown._repr_html_()


def test_australia_steps_by_season():
    # Perth UTC+8, Darwin UTC+9:30 all year (neither keeps DST); Adelaide UTC+9:30, +10:30 in summer
    assert claims.australia_steps(ARTICLE_DATE, dst=False) == {"WA/NT": 1.5, "WA/SA": 1.5}
    assert claims.australia_steps(claims.SOUTHERN_SUMMER, dst=True) == {"WA/NT": 1.5, "WA/SA": 2.5}
    assert claims.australia_steps(ARTICLE_DATE, dst=True) == {"WA/NT": 1.5, "WA/SA": 1.5}   # June: winter


def test_russia_share_of_the_earth():
    # Natural Earth's Russia on the 0.1 degree grid, cells weighted by area: 16.88 M km2 of 510.07 M,
    # 3.31 % (the article: "about 3.5%"; the official 17.10 M km2 give 3.35 %), and 11.5 % of the land
    surface, land = claims.land_share("Russia", res=0.1)
    assert surface == pytest.approx(0.0331, abs=0.0002)
    assert land == pytest.approx(0.1151, abs=0.0005)
    # the same share counted by tzdata's RU zones: 3.30 % on land, 3.57 % with their territorial sea
    ru = claims.country_zones("RU")
    assert len(ru) == 26 and "Europe/Moscow" in ru and "Europe/Simferopol" not in ru
    on_land, with_sea = claims.zones_share("RU", res=0.1)
    assert on_land == pytest.approx(0.0330, abs=0.0002)
    assert with_sea == pytest.approx(0.0357, abs=0.0002)
    # an unweighted cell count would say 4.5 %: the weighting matters, the grid's northern cells are small
    from article_kit.solar import atlas

    assert (atlas.country_grid(0.1) == atlas.country_index("Russia")).mean() == pytest.approx(0.0452, abs=0.0002)


def test_russia_october_2014():
    found = {c.zone: c for c in changes(RUSSIA_BEFORE, RUSSIA_AFTER)}
    assert (found["Europe/Moscow"].old, found["Europe/Moscow"].new) == (4.0, 3.0)
    assert found["Asia/Chita"].delta == -2.0 and found["Asia/Magadan"].delta == -2.0
    assert "Europe/Samara" not in found and "Asia/Kamchatka" not in found   # they kept their offsets
    assert found["Europe/Moscow"].population > 50_000_000
    assert 2.5e6 < found["Europe/Moscow"].area_km2 < 3.5e6
    assert all(c.zone.startswith(("Europe/", "Asia/")) for c in found.values())


def test_changes_since_2015():
    found = {c.zone: c for c in changes(ARTICLE_DATE, datetime(2026, 6, 1, tzinfo=UTC))}
    assert found["Europe/Istanbul"].delta == 1.0
    assert found["Asia/Almaty"].delta == -1.0          # Kazakhstan's single zone, March 2024
    assert found["America/Caracas"].delta == 0.5
    assert "Asia/Pyongyang" not in found               # North Korea went to UTC+08:30 and came back
    between = {c.zone: c for c in changes(ARTICLE_DATE, datetime(2017, 1, 1, tzinfo=UTC))}
    assert between["Asia/Pyongyang"].new == 8.5


def test_changes_need_aware_dates():
    with pytest.raises(InputError, match="field 'when'"):
        changes(datetime(2014, 10, 1), RUSSIA_AFTER)
