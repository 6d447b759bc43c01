"""The timeline article's errata, sorted by what they are.

Murdock's essay is a memoir, so most of what needed a decision is not an error: a date given the way
memory gives it, or a phrase the data cannot settle. Only the first group below says the article is
wrong. The others are kept apart: ambiguities with two readings (we check both), claims the data
cannot settle (reported as undecidable, never as a result), and our own choices in turning the text
into data. :data:`BEYOND` lists what the notebook adds.
"""
from __future__ import annotations

from dataclasses import dataclass

from article_kit.errors import InputError
from article_kit.timeline import checks

KINDS = ("error", "misprint", "ambiguity", "undecidable", "design choice")


@dataclass(frozen=True)
class Erratum:
    """One finding: its kind (one of :data:`KINDS`, checked), the article's words, what the record
    says and what we do (non-empty texts)."""

    kind: str
    article: str  # the article's words
    finding: str  # what the record and the data say
    ours: str  # what the dataset and the checker do

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise InputError(f"unknown erratum kind; valid: {', '.join(KINDS)}", field="kind", value=self.kind)
        for name in ("article", "finding", "ours"):
            checks.text(getattr(self, name), name, empty=False)


ERRATA: tuple[Erratum, ...] = (
    Erratum("error", "Stallman a systems programmer \"at MIT from 1971 to 1983\"",
            "he resigned from MIT in January 1984 (Stallman, \"The GNU Project\"), so that MIT could not "
            "claim GNU", "stallman_leaves_mit is January 1984; the claim 'until 1983' fails"),
    Erratum("misprint", "\"Tanenbaum was loathe to include many of the patches\"",
            "the adjective is loath (unwilling); loathe is the verb", "our text says reluctant"),
    Erratum("misprint", "\"a Commodore Vic-20\"", "the machine is the VIC-20", "the dataset writes VIC-20"),
    Erratum("ambiguity", "his first Sun workstation, \"in the winter of 1992\"",
            "January-February 1992 would come before the fall-1992 course that, in the same paragraph, had "
            "just revived his interest", "the winter that begins in December 1992 (December 1992 to "
            "February 1993), written in the row's note"),
    Erratum("ambiguity", "Torvalds, \"a twenty-one-year-old\"", "21 when he released 0.01 (September "
            "1991), 23 in February 1993, the time the paragraph speaks from", "both readings checked: "
            "holds, fails"),
    Erratum("ambiguity", "Linux created \"about a year and a half before\"",
            "17-18 months from the 25 August 1991 post or 0.01, 21-23 months from the start of the work in "
            "April 1991", "three readings checked: holds, holds, fails"),
    Erratum("undecidable", "\"The following week, I was the proud owner of an account\"",
            "request and account both fall 'when the course ended', December 1992 or January 1993: the data "
            "allow -61 to 61 days", "verdict undecidable, drawn as no result (Figure 6.5)"),
    Erratum("undecidable", "the Sequent \"I would discover the following year\" (1992)",
            "true only if the account came before the new year", "verdict undecidable"),
    Erratum("undecidable", "the Apple lay dormant \"the next half-dozen years\"",
            "5.6 to 9 years, depending on where 'the mid-1980s' falls", "verdict undecidable"),
    Erratum("undecidable", "\"another month before I could afford an actual computer\"",
            "the floppies are dated January-February 1993, the PC March 1993: 0 to 2.9 months",
            "verdict undecidable, no result"),
    Erratum("undecidable", "a kernel team \"had just been created\" by mid-1991",
            "the Hurd was begun in 1990 (year precision): 0.3 to 1.7 years before mid-1991",
            "verdict undecidable"),
    Erratum("design choice", "seasons (\"the winter\", \"the fall of 1991\")",
            "the article does not say whose seasons", "meteorological seasons (fall = September to "
            "November; winter of Y = December Y to February Y+1)"),
    Erratum("design choice", "vague words (\"ten years or so\", \"about a year and a half\", \"the "
            "following week\")", "they have no exact meaning", "each becomes a written bound next to its "
            "claim: 8-12 years, 15-21 months, 7-13 days"),
    Erratum("design choice", "public-record dates that sources give differently (Linux 0.12, 0.99, the first "
            "GNU Emacs)", "one history says 5 January 1992 for 0.12, others mid-January",
            "kept at month precision; the source cell says what is and is not confirmed"),
    Erratum("design choice", "Murdock's relative dates (\"not long after\", \"before long\", \"a few weeks "
            "later\")", "no day can be recovered", "approximate windows, each explained in its note"),
)

BEYOND: tuple[tuple[str, str], ...] = (
    ("what 'created' means", "the gap from each Linux milestone to the February 1993 install"),
    ("from finding Linux to Debian", "about seven months; Slackware 1.00 came a month before Debian"),
    ("how well the story is dated", "precision counted by lane: the memoir's own lane holds the vague dates"),
    ("the name", "Linux was named by Ari Lemmke's directory on ftp.funet.fi (Torvalds wanted Freax): the "
     "essay's 'would be dubbed' in the fall of 1991 holds but does not say by whom"),
)


def errata_rows() -> tuple[list[str], list[list[str]], set[tuple[int, int]]]:
    """Header, rows (sorted by kind) and the cells to mark as wrong (the article's words of each error
    and misprint)."""
    header = ["kind", "the article", "what the record and the data say", "what we do"]
    ordered = sorted(ERRATA, key=lambda e: KINDS.index(e.kind))
    rows = [[e.kind, e.article, e.finding, e.ours] for e in ordered]
    marked = {(i, 1) for i, e in enumerate(ordered) if e.kind in ("error", "misprint")}
    return header, rows, marked
