"""The errata table keeps errors apart from ambiguities, undecidable claims and design choices."""
from article_kit.timeline import check_claims, load
from article_kit.timeline.errata import ERRATA, KINDS, errata_rows


def test_only_errors_and_misprints_are_marked_wrong():
    header, rows, marked = errata_rows()
    assert header[0] == "kind" and [r[0] for r in rows] == sorted((r[0] for r in rows), key=KINDS.index)
    assert {rows[i][0] for i, _ in marked} == {"error", "misprint"}
    assert sum(e.kind == "error" for e in ERRATA) == 1  # Stallman's MIT years: the one factual error


def test_every_undecidable_claim_in_the_table_is_undecidable_in_the_checker():
    verdicts = {r.claim.key: r.verdict for r in check_claims(load())}
    for key in ("following_week", "sequent_next_year", "half_dozen", "month_before_pc", "hurd_just_created"):
        assert verdicts[key] == "undecidable", key
    assert verdicts["stallman_mit"] == "fails"
    assert sum(e.kind == "undecidable" for e in ERRATA) == 5
