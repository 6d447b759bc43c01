"""The print edition (issue 12): the six executed notebooks typeset as one book with Typst.

``python -m article_kit print`` (``make print``) writes ``build/print/article_kit.pdf`` (title page,
contents, one chapter per article, sources and licences) and one ``build/print/<article>.pdf`` per
article. It reads the committed, executed notebooks and never runs them:

- markdown cells go through pandoc (markdown -> Typst; TeX math becomes Typst math), all cells of a
  notebook in one pandoc call;
- code cells and their text outputs (stdout, returned values) are set in DejaVu Sans Mono;
- a figure output that carries ``{"article_kit": {"figure": "article/name", "number", "caption"}}``
  metadata (:func:`article_kit.display.figure`) is placed as the exported vector PDF
  ``build/figures/<article>/<name>.pdf`` at its print size, with its number and caption; other
  pictures (control panels, animations, figures without a registry name) are placed from their PNG;
- rendered tables (:func:`article_kit.display.table`, any HTML ``<table>``) become Typst tables with
  the wrong cells marked; an Errata section with no rendered table has its list typeset as a table;
- registered figures that no notebook output names are placed at the end of their chapter, so every
  figure of the collection appears exactly once.

Typst (PyPI ``typst``) embeds its fonts; the book uses Typst's bundled Libertinus Serif, New Computer
Modern Math and DejaVu Sans Mono and matplotlib's DejaVu Sans and Serif, passed by path with system
fonts ignored, so nothing is looked up or fetched and the same notebooks give the same book.
"""
from __future__ import annotations

import base64
import json
import re
from dataclasses import dataclass, field
from html.parser import HTMLParser
from pathlib import Path

from article_kit import ARTICLES, export, files, paths
from article_kit.errors import InputError
from article_kit.nbtools import single_escape

TEMPLATE = paths.ROOT / "print" / "book.typ"
NOTEBOOKS = paths.ROOT / "notebooks"
#: The book's title page.
TITLE = "Hacker Monthly 66, made executable"
SUBTITLE = "Six articles of the November 2015 issue, with their code, figures and errata"
#: A fixed PDF date (seconds since 1970), so the same sources give the same bytes.
TIMESTAMP = 1446336000  # 2015-11-01, the month
#: pandoc's reader: Markdown as Jupyter writes it, without heading ids (labels would clash across chapters).
PANDOC_FROM = "markdown+tex_math_dollars+raw_html-auto_identifiers-implicit_figures"
_SEP = "AKCELLBREAKZQ"
_ANSI = re.compile(r"\x1b\[[0-9;]*[A-Za-z]")
_REPR = re.compile(r"^<[\w.]+ (object at 0x[0-9a-f]+|size \d+x\d+ with \d+ Axes)>$|^<Figure size .*>$")
#: Screen pixels per inch of a display.figure PNG (its ``width`` metadata is in these).
SCREEN_PPI = 120


def font_paths() -> list[str]:
    """The folders Typst may take fonts from besides its own: matplotlib's bundled DejaVu fonts."""
    import matplotlib

    return [str(Path(matplotlib.get_data_path()) / "fonts" / "ttf")]


def tstr(text: str) -> str:
    """``text`` as a Typst string literal."""
    out = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n").replace("\t", "    ")
    out = "".join(ch if ch >= " " or ch == "\n" else "" for ch in out)
    return f'"{out}"'


def tarray(items: list[str]) -> str:
    """Typst array syntax for already-rendered ``items`` (a one-element array needs its trailing comma)."""
    return "(" + ", ".join(items) + ("," if len(items) == 1 else "") + ")"


def markdown_to_typst(chunks: list[str], shift: int = 0) -> list[str]:
    """Convert Markdown ``chunks`` to Typst markup with one pandoc call; one result per chunk."""
    import pypandoc

    if not chunks:
        return []
    joined = f"\n\n{_SEP}\n\n".join(single_escape(c) for c in chunks)
    args = ["--wrap=none"] + ([f"--shift-heading-level-by={shift}"] if shift else [])
    typst = pypandoc.convert_text(joined, "typst", format=PANDOC_FROM, extra_args=args)
    parts = re.split(rf"\n*^{_SEP}$\n*", typst, flags=re.M)
    if len(parts) != len(chunks):
        raise RuntimeError(f"pandoc returned {len(parts)} chunks for {len(chunks)}")
    return [p.strip() for p in parts]


@dataclass
class Table:
    """A table read from HTML: header, rows of cell text, marked cells, caption and notes."""

    header: list[str] = field(default_factory=list)
    rows: list[list[str]] = field(default_factory=list)
    marked: set[tuple[int, int]] = field(default_factory=set)
    caption: str = ""
    notes: str = ""


class _TableParser(HTMLParser):
    """Collects every ``<table>`` of an HTML output (display.table's, or a pandas one)."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.tables: list[Table] = []
        self._cell: list[str] | None = None
        self._row: list[str] | None = None
        self._header_row = False
        self._wrong = False
        self._in = ""  # "caption" or "p" while collecting those

    def handle_starttag(self, tag: str, attrs: list) -> None:
        a = dict(attrs)
        if tag == "table":
            self.tables.append(Table())
        elif not self.tables:
            return
        elif tag == "tr":
            self._row, self._header_row = [], False
        elif tag in ("td", "th"):
            self._cell = []
            self._header_row = self._header_row or tag == "th"
            self._wrong = "ak-wrong" in (a.get("class") or "")
        elif tag == "caption":
            self._in = "caption"
        elif tag == "p":
            self._in = "p"
        elif tag == "br" and self._cell is not None:
            self._cell.append(" ")

    def handle_endtag(self, tag: str) -> None:
        if not self.tables:
            return
        t = self.tables[-1]
        if tag in ("td", "th") and self._cell is not None and self._row is not None:
            text = " ".join("".join(self._cell).split())
            if self._wrong:
                text = text.removesuffix("\u2717").rstrip()
                t.marked.add((len(t.rows), len(self._row)))
            self._row.append(text)
            self._cell = None
        elif tag == "tr" and self._row is not None:
            if self._header_row and not t.rows and not t.header:
                t.header = self._row
            else:
                t.rows.append(self._row)
            self._row = None
        elif tag in ("caption", "p"):
            self._in = ""

    def handle_data(self, data: str) -> None:
        if self._cell is not None:
            self._cell.append(data)
        elif self._in == "caption" and self.tables:
            self.tables[-1].caption += data
        elif self._in == "p" and self.tables:
            self.tables[-1].notes += data


def html_tables(html: str) -> list[Table]:
    """The tables of an HTML output, in order."""
    parser = _TableParser()
    parser.feed(html)
    return [t for t in parser.tables if t.rows or t.header]


#: An identifier long enough to overflow a narrow table column: 20 or more word characters with an underscore.
_IDENTIFIER = re.compile(r"(?=\w*_)\w{20,}")


def breakable(text: str) -> str:
    """``text`` with a break opportunity (U+200B, zero width) after every underscore of a long identifier,
    so that a test or function name wraps in a narrow table column instead of running off the page.

    The cost, a design decision: the PDF's text layer has those zero-width spaces inside such names.
    """
    return _IDENTIFIER.sub(lambda m: m.group().replace("_", "_\u200b"), text)


def table_typst(t: Table) -> str:
    """A :class:`Table` as a call of the template's ``aktable`` (identifiers made :func:`breakable`)."""
    ncols = max([len(t.header)] + [len(r) for r in t.rows])
    header = (t.header + [""] * ncols)[:ncols] if t.header else [""] * ncols
    rows = [tarray([tstr(breakable(c)) for c in (r + [""] * ncols)[:ncols]]) for r in t.rows]
    marked = tarray([f"({i}, {j})" for i, j in sorted(t.marked)])
    args = [f"columns: {ncols}", f"header: {tarray([tstr(h) for h in header])}", f"rows: {tarray(rows)}",
            f"marked: {marked}"]
    if t.caption.strip():
        args.append(f"caption: {tstr(t.caption.strip())}")
    if t.notes.strip():
        args.append(f"notes: {tstr(t.notes.strip())}")
    return f"#aktable({', '.join(args)})"


_ITEM = re.compile(r"^( {0,3})(\d+[.)]|[-*+])\s+", re.M)


def list_items(markdown: str) -> tuple[str, list[str], str]:
    """Split a Markdown cell into the text before its first top-level list, the items, the text after."""
    lines = markdown.splitlines()
    starts = [i for i, line in enumerate(lines) if _ITEM.match(line) and not line.startswith(" " * 4)]
    if len(starts) < 2:
        return markdown, [], ""
    end = len(lines)
    for i in range(starts[-1] + 1, len(lines)):  # the list ends at a blank line followed by unindented text
        if not lines[i].strip() and i + 1 < len(lines) and lines[i + 1].strip() \
                and not lines[i + 1].startswith(" ") and not _ITEM.match(lines[i + 1]):
            end = i
            break
    items = []
    for k, s in enumerate(starts):
        stop = starts[k + 1] if k + 1 < len(starts) else end
        items.append(_ITEM.sub("", "\n".join(line.strip() for line in lines[s:stop]), count=1).strip())
    return "\n".join(lines[:starts[0]]), items, "\n".join(lines[end:])


def _split_lead(item: str) -> tuple[str, str]:
    """An erratum item "**What.** why..." as (what, why); no bold lead: ("", item)."""
    m = re.match(r"^\*\*(.+?)\*\*[.:]?\s*(.*)$", item, flags=re.S)
    return (m.group(1).strip(), m.group(2).strip()) if m else ("", item)


_TOKEN = re.compile("\x00MD(\\d+)\x00")


class Chapter:
    """One notebook turned into Typst: markup with tokens standing for the Markdown pandoc converts."""

    def __init__(self, article: str, number: int, out: Path, assets: Path) -> None:
        self.article = article
        self.number = number
        self.out = out
        self.assets = assets
        self.parts: list[str] = []
        self.markdown: list[str] = []
        self.placed: set[str] = set()
        self.title = ""

    def ref(self, text: str) -> str:
        """A token for ``text`` (Markdown), replaced by its Typst conversion in :meth:`typst`."""
        self.markdown.append(text)
        return f"\x00MD{len(self.markdown) - 1}\x00"

    def md(self, text: str) -> None:
        self.parts.append(self.ref(text))

    def raw(self, typst: str) -> None:
        self.parts.append(typst)

    def asset(self, b64: str, stem: str) -> str:
        """Write a PNG from a notebook output under ``print/assets/``; return its path from the Typst root."""
        self.assets.mkdir(parents=True, exist_ok=True)
        path = files.write_atomic(self.assets / f"{stem}.png", base64.b64decode(b64))
        return "/" + path.relative_to(self.out).as_posix()

    def typst(self) -> str:
        """The chapter as Typst markup, the Markdown converted (one pandoc call)."""
        converted = markdown_to_typst(self.markdown)
        return _TOKEN.sub(lambda m: converted[int(m.group(1))], "\n\n".join(self.parts)) + "\n"


def _figure_pdf(out: Path, name: str) -> Path:
    path = out / "figures" / f"{name}.pdf"
    if not path.is_file():
        raise InputError("the figure is not exported: export the figures first (make figures)",
                         file=path, field="out", value=str(out))
    return path


def _output(ch: Chapter, output: dict, key: str, entries: dict[str, export.FigureEntry]) -> None:
    kind = output.get("output_type")
    if kind == "stream":
        if output.get("name") == "stdout":
            text = _ANSI.sub("", "".join(output.get("text", ""))).rstrip()
            if text:
                ch.raw(f"#output({tstr(text)})")
        return
    if kind not in ("execute_result", "display_data"):
        return  # errors: an executed notebook has none worth printing
    data = output.get("data", {})
    meta = (output.get("metadata") or {}).get("article_kit") or {}
    plain = _ANSI.sub("", "".join(data.get("text/plain", ""))).rstrip()
    if meta.get("number"):
        number = str(meta["number"])
        caption = ch.ref(meta.get("caption", ""))
        name = meta.get("figure")
        if name and name in entries:
            entry = entries[name]
            path = "/" + _figure_pdf(ch.out, name).relative_to(ch.out).as_posix()
            width = f"{export.style.size(entry.size)[0]}in"
            ch.placed.add(name)
        elif "image/png" in data or "base64," in "".join(data.get("text/html", "")):
            png = data.get("image/png") or "".join(data["text/html"]).split("base64,", 1)[1].split('"', 1)[0]
            path = ch.asset(png, f"{ch.article}-fig-{number.replace('.', '-')}")
            css = meta.get("width") or ((output.get("metadata") or {}).get("image/png") or {}).get("width")
            width = f"{min(6.9, css / SCREEN_PPI):.2f}in" if css else "100%"
        else:
            return
        ch.raw(f'#akfigure({tstr(path)}, width: {width}, number: {tstr(number)}, caption: [{caption}])')
        return
    html = "".join(data.get("text/html", ""))
    tables = html_tables(html) if "<table" in html else []
    if "image/png" in data:  # a control panel's default view, an animation's first frame, a plain figure
        css = ((output.get("metadata") or {}).get("image/png") or {}).get("width")
        width = f"{min(6.9, css / SCREEN_PPI):.2f}in" if css else "70%"
        path = ch.asset(data["image/png"], key)
        note = f"note: {tstr(plain)}" if plain.startswith(("Animation", "Panel")) else "note: none"
        ch.raw(f"#picture({tstr(path)}, width: {width}, {note})")
    for t in tables:  # a rendered table, or the tables of a panel's default view
        ch.raw(table_typst(t))
    if tables or "image/png" in data:
        return
    if "text/markdown" in data:
        ch.md("".join(data["text/markdown"]))
        return
    if plain and not _REPR.match(plain):
        ch.raw(f"#output({tstr(plain)})")


def _errata_sections(cells: list) -> set[int]:
    """Indices of the cells in an "Errata" section that has no rendered table (their lists become tables)."""
    sections: list[tuple[bool, list[int], bool]] = []  # (is errata, cells, has a table)
    for i, cell in enumerate(cells):
        src = "".join(cell.get("source", ""))
        head = re.match(r"^(#{2,6})\s+(.*)$", src.lstrip(), flags=re.M)
        if cell.get("cell_type") == "markdown" and head and src.lstrip().startswith("#"):
            sections.append(("errata" in head.group(2).lower(), [], False))
        if not sections:
            continue
        is_errata, members, has_table = sections[-1]
        members.append(i)
        tabled = any("<table" in "".join(o.get("data", {}).get("text/html", "")) for o in cell.get("outputs", []))
        sections[-1] = (is_errata, members, has_table or tabled)
    return {i for is_errata, members, has_table in sections if is_errata and not has_table for i in members}


def package_errata(article: str) -> Table | None:
    """The article's errata table from its package, for a notebook whose Errata section shows none.

    Looks for ``errata_rows()`` (header, rows, marked) or ``errata_table()`` (a display.table) in
    ``article_kit.<article>.errata`` and ``article_kit.<article>.report``.
    """
    import importlib

    for module, func in (("errata", "errata_rows"), ("errata", "errata_table"), ("report", "errata_table")):
        try:
            found = getattr(importlib.import_module(f"article_kit.{article}.{module}"), func, None)
        except ImportError:
            continue
        if found is None:
            continue
        got = found()
        if isinstance(got, tuple):
            header, rows, marked = got
            return Table(list(header), [list(map(str, r)) for r in rows], set(marked),
                         f"Errata of '{ARTICLES[article].title}'")
        return Table(got.header, got.rows, set(got.marked), got.caption or "", got.notes or "")
    return None


def _tables(ch: Chapter) -> int:
    return sum(p.startswith("#aktable(") for p in ch.parts)


def chapter(article: str, out: Path) -> Chapter:
    """The Typst chapter of one article, from its executed notebook."""
    meta = ARTICLES[article]
    number = list(ARTICLES).index(article) + 1
    nb = json.loads((NOTEBOOKS / meta.notebook).read_text(encoding="utf-8"))
    entries = {f"{e.article}/{e.name}": e for e in export.figures(article)}
    ch = Chapter(article, number, out, out / "print" / "assets")
    errata = _errata_sections(nb["cells"])
    titled = False
    in_errata, tables_before = False, 0

    def close_errata() -> None:  # an Errata section that typeset no table gets the package's
        if in_errata and _tables(ch) == tables_before:
            t = package_errata(article)
            if t is not None:
                ch.raw(table_typst(t))

    for i, cell in enumerate(nb["cells"]):
        tags = set((cell.get("metadata") or {}).get("tags", []))
        if "remove-cell" in tags:
            continue
        src = "".join(cell.get("source", ""))
        if cell["cell_type"] == "markdown" and re.match(r"^\s*#{1,6}\s", src):
            close_errata()
            heading = re.match(r"^\s*#{1,6}\s+(.*)$", src, flags=re.M).group(1)
            in_errata, tables_before = "errata" in heading.lower(), _tables(ch)
        if cell["cell_type"] == "markdown":
            if not titled:
                m = re.match(r"^\s*#\s+(.+)$", src, flags=re.M)
                if m:
                    titled = True
                    ch.title = m.group(1).strip()
                    before, after = src[:m.start()], src[m.end():]
                    if before.strip():
                        ch.md(before)
                    ch.raw(f'#heading(level: 1, numbering: "1")[{ch.ref(ch.title)}]')
                    ch.raw(f"#byline({tstr(meta.author)}, {tstr(meta.title)})")
                    src = after
            src = re.sub(r"^#(\s)", r"##\1", src, flags=re.M)  # any further top-level heading is a section
            before, items, after = list_items(src) if i in errata else (src, [], "")
            if before.strip():
                ch.md(before)
            if items:
                rows = []
                for k, item in enumerate(items, start=1):
                    what, why = _split_lead(item)
                    rows.append(f"({tstr(str(k))}, [{ch.ref(what) if what else ''}], [{ch.ref(why)}])")
                ch.raw(f'#aktable(columns: 3, header: ("", "Erratum", "What is right, and what we do"), '
                       f"rows: {tarray(rows)})")
            if after.strip():
                ch.md(after)
        elif cell["cell_type"] == "code":
            if src.strip() and not tags & {"remove-input", "hide-input"}:
                ch.raw(f"#code({tstr(src.rstrip())})")
            if "remove-output" not in tags:
                for k, output in enumerate(cell.get("outputs", [])):
                    _output(ch, output, f"{article}-{i:03d}-{k}", entries)
    close_errata()
    rest = [e for name, e in entries.items() if name not in ch.placed]
    if rest:
        ch.raw("== Figures for print")
        ch.md("The registered figures of this chapter that the notebook does not show as numbered "
              "figures, at their print size.")
        for e in rest:
            path = "/" + _figure_pdf(out, f"{e.article}/{e.name}").relative_to(out).as_posix()
            caption = ch.ref(f"`{e.article}/{e.name}`. {e.caption}")
            ch.raw(f"#akfigure({tstr(path)}, width: {export.style.size(e.size)[0]}in, caption: [{caption}])")
    return ch


def sources_typst() -> str:
    """The closing chapter: the README's credits and licences, and data/README.md."""
    readme = (paths.ROOT / "README.md").read_text(encoding="utf-8")
    m = re.search(r"^## Credits and licences\s*$(.*?)(?=^## |\Z)", readme, flags=re.M | re.S)
    credits = m.group(1).strip() if m else ""
    data = (paths.DATA / "README.md").read_text(encoding="utf-8")
    data = re.sub(r"^# .*$", "", data, count=1, flags=re.M)
    credits_t, data_t = markdown_to_typst([credits, data], shift=0)
    data_t = re.sub(r"^(=+) ", r"=\1 ", data_t, flags=re.M)  # data/README's sections under "Data"
    return ("#heading(level: 1, numbering: none)[Sources and licences]\n\n"
            f"== Credits\n\n{credits_t}\n\n== Data, its sources and licences\n\n{data_t}\n")


def _document(chapters: list[str], title: str, subtitle: str, first: int = 1) -> str:
    """The main Typst file: the template, the title page and contents, the chapters from number ``first``."""
    return (f'#import "book.typ": *\n'
            f"#show: book.with(title: {tstr(title)}, subtitle: {tstr(subtitle)}, "
            f"date: {tstr('Hacker Monthly issue 66, November 2015 · the article_kit print edition')})\n\n"
            f"#counter(heading).update({first - 1})\n"
            + "".join(f'#include {tstr(c)}\n' for c in chapters))


def compile_pdf(source: Path, pdf: Path, root: Path) -> Path:
    """Compile a Typst file to ``pdf`` (atomically), with the fonts of :func:`font_paths` only."""
    import typst

    with files.atomic_write(pdf) as tmp:
        typst.compile(str(source), output=str(tmp), root=str(root), font_paths=font_paths(),
                      ignore_system_fonts=True, timestamp=TIMESTAMP)
    return pdf


def build(out: Path, article: str | None = None) -> list[Path]:
    """Write the book (all articles) and the per-article PDFs under ``out/print/``; return the PDFs.

    With ``article``, only that article's PDF. The figures must have been exported under ``out/figures``
    (checked first, :func:`article_kit.export.exported_figures`); every file is written atomically,
    the folders written to are swept of stale temporary files, and an OSError writing under ``out`` is
    an InputError naming the file.
    """
    out = export.exported_figures(out)
    names = list(ARTICLES) if article is None else [export.check_article(article)]
    folder = out / "print"
    src = folder / "src"
    with files.writing_into(out):
        files.prepare(folder, src, folder / "assets")
        for name in names:  # pictures of a previous build of these articles
            for old in (folder / "assets").glob(f"{name}-*.png"):
                old.unlink(missing_ok=True)
        files.write_atomic(folder / "book.typ", TEMPLATE.read_bytes())
        files.write_atomic(src / "sources.typ", '#import "../book.typ": *\n\n' + sources_typst())
        written = [_article_pdf(name, out) for name in names]
        if article is None:
            main = files.write_atomic(folder / "article_kit.typ", _document(
                [f"src/{n}.typ" for n in names] + ["src/sources.typ"], TITLE, SUBTITLE))
            written.insert(0, compile_pdf(main, folder / "article_kit.pdf", out))
    return written


def _article_pdf(name: str, out: Path) -> Path:
    """Typeset the chapter of article ``name`` and its own PDF ``out/print/<name>.pdf``."""
    folder = out / "print"
    ch = chapter(name, out)
    files.write_atomic(folder / "src" / f"{name}.typ", '#import "../book.typ": *\n\n' + ch.typst())
    main = files.write_atomic(folder / f"{name}.typ", _document(
        [f"src/{name}.typ", "src/sources.typ"], ARTICLES[name].title,
        f"After the article by {ARTICLES[name].author}: {ARTICLES[name].summary}", first=ch.number))
    return compile_pdf(main, folder / f"{name}.pdf", out)
