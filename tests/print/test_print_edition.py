"""The print edition (issue 12): the book opens, embeds its fonts, lists its chapters, shows every
figure, leaves no raw TeX or Markdown in its text; and the pieces that build it.

The book is built once per session into a temporary folder from the committed notebooks. It places
the figure PDFs of ``build/figures`` (``make figures``); a figure not exported there is drawn fresh.
"""
from __future__ import annotations

import json
import re
import shutil

import pymupdf
import pytest

from article_kit import ARTICLES, display, export, paths, print_edition

MONO = "DejaVuSansMono"


@pytest.fixture(scope="session")
def book(tmp_path_factory):
    out = tmp_path_factory.mktemp("edition")
    for e in export.figures():
        built = paths.BUILD / "figures" / e.article / f"{e.name}.pdf"
        target = out / "figures" / e.article / f"{e.name}.pdf"
        target.parent.mkdir(parents=True, exist_ok=True)
        if built.is_file():
            shutil.copyfile(built, target)
        else:
            export.save(e.draw(), target.with_suffix(""), formats=("pdf",))
    written = print_edition.build(out)
    assert [p.name for p in written] == ["article_kit.pdf"] + [f"{a}.pdf" for a in ARTICLES]
    return out


def _titles() -> list[str]:
    """Each notebook's first top-level heading, read here independently of the builder."""
    titles = []
    for a in ARTICLES.values():
        nb = json.loads((paths.ROOT / "notebooks" / a.notebook).read_text(encoding="utf-8"))
        src = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
        titles.append(re.search(r"^# (.+)$", src, flags=re.M).group(1).strip())
    return titles


def _prose(doc) -> str:
    """The text layer without the monospace code and outputs, one line per text line."""
    lines = []
    for page in doc:
        for block in page.get_text("dict")["blocks"]:
            for line in block.get("lines", ()):
                text = "".join(s["text"] for s in line["spans"] if MONO not in s["font"])
                if text.strip():
                    lines.append(text)
    return "\n".join(lines)


def test_the_book_opens_and_every_font_is_embedded_and_none_is_type3(book):
    for pdf in sorted((book / "print").glob("*.pdf")):
        with pymupdf.open(pdf) as doc:
            assert doc.page_count > 5, pdf.name
            fonts = {f[:4] for page in doc for f in page.get_fonts(full=True)}
            assert fonts and all(ext != "n/a" for _, ext, _, _ in fonts), pdf.name
            assert not [f for f in fonts if f[2] == "Type3"], pdf.name
            names = {base.split("+")[-1] for _, _, _, base in fonts}
            assert any(n.startswith("LibertinusSerif") for n in names) and MONO in names


def test_the_contents_match_the_chapters(book):
    with pymupdf.open(book / "print" / "article_kit.pdf") as doc:
        chapters = [(title, page) for level, title, page in doc.get_toc() if level == 1]
        contents = doc[1].get_text()
    want = [f"{k} {t}" for k, t in enumerate(_titles(), start=1)] + ["Sources and licences"]
    assert [" ".join(t.split()) for t, _ in chapters] == want
    pages = [p for _, p in chapters]
    assert pages == sorted(pages) and len(set(pages)) == len(pages)
    assert "Contents" in contents and _titles()[0].split(":")[0] in " ".join(contents.split())
    with pymupdf.open(book / "print" / "kalman.pdf") as doc:  # an article's own PDF keeps its number
        assert [t for level, t, _ in doc.get_toc() if level == 1] == [f"3 {_titles()[2]}", "Sources and licences"]


def test_the_same_notebooks_give_the_same_bytes(book):
    before = (book / "print" / "kalman.pdf").read_bytes()
    assert print_edition.build(book, "kalman") == [book / "print" / "kalman.pdf"]
    assert (book / "print" / "kalman.pdf").read_bytes() == before


def test_every_figure_of_the_collection_appears_once_as_vector_pdf(book):
    with pymupdf.open(book / "print" / "article_kit.pdf") as doc:
        text = " ".join(" ".join(page.get_text().split()) for page in doc)
        forms = sum(len(page.get_xobjects()) for page in doc)
    source = "\n".join((book / "print" / "src" / f"{a}.typ").read_text() for a in ARTICLES)
    placed = re.findall(r'#akfigure\("/figures/([a-z_]+/[a-z0-9_]+)\.pdf"', source)
    assert sorted(placed) == sorted(f"{e.article}/{e.name}" for e in export.figures())  # each once
    assert forms >= len(placed)  # each placed PDF is a form XObject
    numbers = re.findall(r'#akfigure\("/figures/[^"]+", width: [^,]+, number: "(\d+\.\d+)"', source)
    for number in numbers:
        assert f"Figure {number}." in text
    for name in set(placed) - set(re.findall(r'#akfigure\("/figures/([^"]+)\.pdf", width: [^,]+, number:', source)):
        assert name in text  # a figure no output names is captioned with its registry name


def test_no_raw_tex_or_markdown_in_the_text(book):
    with pymupdf.open(book / "print" / "article_kit.pdf") as doc:
        prose = _prose(doc)
    assert not re.findall(r"\\(?:frac|hat|mathrm|mathcal|sigma|mu|sqrt|left|right|begin|cdot|text)\b", prose)
    assert "**" not in prose and "```" not in prose
    assert not re.findall(r"^#{1,6} ", prose, flags=re.M)
    assert not re.findall(r"\$[^$\n]*[\\^_{}][^$\n]*\$", prose)  # TeX math left between dollars


#: The template's side margins (print/book.typ: 0.8 in) and the slack a glyph's box may take past them.
MARGIN_X, SLACK = 0.8 * 72, 6.0


def test_no_text_runs_past_the_side_margins(book):
    # long identifiers in narrow table columns used to run off the page (test names in the errata)
    with pymupdf.open(book / "print" / "article_kit.pdf") as doc:
        width = doc[0].rect.width
        over = [(page.number + 1, span["text"]) for page in doc
                for block in page.get_text("dict")["blocks"] for line in block.get("lines", ())
                for span in line["spans"] if span["text"].strip()
                and not MARGIN_X - SLACK <= span["bbox"][0] <= span["bbox"][2] <= width - MARGIN_X + SLACK]
    assert not over, over[:10]


def test_breakable_lets_identifiers_wrap_and_leaves_words_alone():
    assert print_edition.breakable("see test_a_long_identifier and x_y") == "see test_\u200ba_\u200blong_\u200bidentifier and x_y"
    assert print_edition.breakable("no identifiers here, 0.25 pt") == "no identifiers here, 0.25 pt"


def test_each_chapter_has_its_errata_as_a_table(book):
    for a in ARTICLES:
        source = (book / "print" / "src" / f"{a}.typ").read_text()
        m = re.search(r"^==+ [^\n]*Errata[^\n]*$(.*?)(?=^== |\Z)", source, flags=re.M | re.S)
        assert m, f"{a}: no Errata section"
        assert "#aktable(" in m.group(1), f"{a}: errata not typeset as a table"


def test_html_tables_read_display_tables_with_their_marked_cells():
    t = display.table(["item", "printed", "ours"], [["BOM", "$47.28", "$5.00"], ["NRE", "5 < 6", "3.22"]],
                      caption="Errata & more", marked={(0, 1)}, notes="Marked: printed wrong.")
    [got] = print_edition.html_tables(t._repr_html_())
    assert got.header == ["item", "printed", "ours"]
    assert got.rows == [["BOM", "$47.28", "$5.00"], ["NRE", "5 < 6", "3.22"]]
    assert got.marked == {(0, 1)}
    assert (got.caption, got.notes) == ("Errata & more", "Marked: printed wrong.")
    typst = print_edition.table_typst(got)
    assert 'marked: ((0, 1),)' in typst and '"$47.28"' in typst


def test_list_items_split_an_errata_list():
    before, items, after = print_edition.list_items(
        "Where the article is wrong:\n\n1. **One.** first\n   continued\n2. **Two.** second\n\nAfter the list.")
    assert before.strip() == "Where the article is wrong:"
    assert items == ["**One.** first\ncontinued", "**Two.** second"]
    assert after.strip() == "After the list."
    assert print_edition._split_lead(items[0]) == ("One.", "first\ncontinued")


def test_markdown_becomes_typst_math_and_strong_text():
    [got] = print_edition.markdown_to_typst([r"**Bold** and $\frac{a}{b} + \hat x_k$ for \$99"])
    assert got == r"#strong[Bold] and $a / b + hat(x)_k$ for \$99"  # inline fractions become slashes
