// The print edition's look: page, type, headings, code, outputs, figures and tables.
// `article_kit.print_edition` writes the chapters as calls to the functions below and compiles
// the book with Typst (fonts: Typst's embedded Libertinus Serif, New Computer Modern Math and
// DejaVu Sans Mono, plus matplotlib's DejaVu Sans and Serif for glyphs those lack; nothing is fetched).

#let serif = ("Libertinus Serif", "DejaVu Serif", "DejaVu Sans")
#let sans = ("DejaVu Sans",)
#let mono = ("DejaVu Sans Mono", "DejaVu Sans")
#let rule-grey = luma(170)

// The text block is 6.9 in wide, the width of a two-column figure, so every figure is placed at its
// print size (scale 1), and tall enough (9.8 in) for a page-size figure and its caption.
#let book(title: "", subtitle: "", date: "", toc: true, body) = {
  set document(title: title, author: "article_kit")
  set page(paper: "us-letter", margin: (x: 0.8in, top: 0.55in, bottom: 0.65in),
           footer: context {
             let n = counter(page).get().first()
             if n > 1 { align(center, text(size: 8pt, font: sans, str(n))) }
           })
  set text(font: serif, size: 10pt, lang: "en", hyphenate: true)
  set par(justify: true, leading: 0.58em, spacing: 0.9em)
  show math.equation: set text(font: ("New Computer Modern Math",))
  // Chapters are numbered (the chapter heading is written with numbering: "1"); sections carry the
  // notebooks' own numbers, if any.
  show heading.where(level: 1): it => {
    pagebreak(weak: true)
    set text(font: sans, hyphenate: false)
    v(0.6in)
    if it.numbering != none { text(size: 11pt, fill: luma(90), [Chapter #counter(heading).display(it.numbering)]); linebreak() }
    block(text(size: 20pt, weight: "bold", it.body), below: 1.2em)
  }
  show heading.where(level: 2): set text(font: sans, size: 12.5pt, weight: "bold")
  show heading.where(level: 3): set text(font: sans, size: 10.5pt, weight: "bold")
  show heading.where(level: 4): set text(font: sans, size: 10pt, weight: "bold", style: "italic")
  show heading: set block(above: 1.4em, below: 0.7em)
  show heading: set text(hyphenate: false)
  show heading: set par(justify: false)
  show raw: set text(font: mono, size: 7.6pt)
  show link: set text(fill: rgb("#0b4f8a"))
  set table(stroke: none, inset: (x: 4pt, y: 2.6pt))
  show table: set text(size: 8.4pt)
  show table: set par(justify: false)
  show figure.caption: set text(size: 8.6pt)
  show figure: set block(breakable: false)

  // Title page.
  page(footer: none, {
    set text(font: sans, hyphenate: false)
    set par(justify: false)
    v(2.2in)
    text(size: 30pt, weight: "bold", title)
    v(0.4em)
    text(size: 14pt, subtitle)
    v(1fr)
    text(size: 10pt, date)
    v(0.4in)
  })
  if toc {
    block(below: 1.2em, text(font: sans, size: 20pt, weight: "bold", "Contents"))
    show outline.entry.where(level: 1): it => { v(0.6em); strong(it) }
    outline(title: none, depth: 2, indent: 1.4em)
  }
  body
}

// A byline under the chapter heading: which article the chapter makes executable.
#let byline(author, title) = block(below: 1.4em, text(size: 9.5pt,
  [After the article #emph(title) by #author, Hacker Monthly issue 66, November 2015.]))

// A code cell: its source in monospace on a light ground.
#let code(src) = block(width: 100%, fill: luma(244), inset: (x: 6pt, y: 5pt), radius: 2pt,
                       above: 0.9em, below: 0.5em, breakable: true,
                       raw(src, lang: "python", block: true))

// A cell's text output, printed or returned: monospace, marked by a rule on the left.
#let output(src) = block(width: 100%, inset: (left: 7pt, y: 2pt), stroke: (left: 0.6pt + rule-grey),
                         above: 0.4em, below: 0.9em, breakable: true,
                         text(size: 7.2pt, raw(src, block: true)))

// A figure: the vector PDF (or a picture) at its print width, with its number and caption.
#let akfigure(path, width: 100%, number: none, caption: []) = figure(
  image(path, width: width),
  numbering: none,
  caption: figure.caption(position: bottom,
    align(left, if number != none [*Figure #number.* #caption] else [#caption])),
)

// A picture the notebook shows that is no registered figure (a control panel's default view, the
// first frame of an animation), with what it is.
#let picture(path, width: 60%, note: none) = figure(
  image(path, width: width), numbering: none,
  caption: if note != none { figure.caption(position: bottom, align(left, note)) },
)

// A rendered table: header, rows of content, the (row, column) cells that are wrong marked.
#let aktable(columns: 1, header: (), rows: (), marked: (), caption: none, notes: none) = {
  let body = ()
  for (i, row) in rows.enumerate() {
    for (j, cell) in row.enumerate() {
      if marked.contains((i, j)) { body.push(table.cell(fill: rgb("#fde0d0"), [*#cell* ✗])) }
      else { body.push(cell) }
    }
  }
  block(above: 1em, below: 1em, breakable: true, {
    if caption != none { block(below: 0.5em, text(font: sans, size: 8.6pt, weight: "bold", caption)) }
    table(columns: columns, align: left + top,
      table.hline(stroke: 0.6pt),
      table.header(..header.map(h => text(weight: "bold", h))),
      table.hline(stroke: 0.4pt),
      ..body,
      table.hline(stroke: 0.6pt))
    if notes != none { block(above: 0.4em, text(size: 8pt, notes)) }
  })
}
