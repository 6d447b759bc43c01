"""What notebook 05 shows besides the figures' drawing: numbered figures and rendered tables.

- :func:`show`: a registered figure as "Figure 5.k" with its caption and alt text.
- :func:`summary_table`: the run's totals, each with the rule that makes it (after the notebook has
  explained BOM, COGS, fixed and amortised costs).
- :func:`printed_table`: one of the article's tables as printed, the cells the model does not
  reproduce marked and showing "printed | ours".
- :func:`cell_errata_table`, :func:`errata_table`, :func:`beyond_table`: the errata, cell by cell and by
  kind, and what goes beyond the article.
- :func:`cash_table`: when the cash runs lowest for each channel and CM payment term, and why.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from article_kit import display

from .cashflow import key_months
from .model import Product
from .printed import errata, side_by_side
from .tables import money

ALT = {
    "cost_waterfall": "Bar chart climbing from a 32 dollar BOM bar through small orange steps for each COGS line "
                      "to 47 dollars, then fixed costs to 66 dollars and development to 138 dollars, above a "
                      "dashed line at the 99 dollar MSRP.",
    "channel_profit": "Paired bars per channel: gross profit positive for direct and online, negative for retail; "
                      "hatched net-of-development bars all well below zero.",
    "break_even": "Net profit in millions against run size on a log axis, one marker shape per channel, solid "
                  "for fixed inputs and dashed for the scale model; each curve crosses zero between about "
                  "10,000 and 70,000 units.",
    "cost_stack": "Stacked, hatched bands of cost per retail unit from 5,000 to 1 million units: development and "
                  "fixed costs shrink from about 90 dollars to almost nothing, the BOM band narrows slowly and "
                  "marketing widens.",
    "tornado": "Horizontal bars around the direct channel's net loss: development months and salaries swing it "
               "most, unit costs less.",
    "monte_carlo": "Three overlapping hatched histograms of net profit, all below zero, retail furthest left.",
    "cash_flow": "Cumulative cash by month for three CM payment terms: all fall through nine months of "
                 "development, dip lowest around months 11 to 13, then climb with sales to the same end.",
}


def show(name: str, number: str, **kwargs: Any) -> display.FigureOutput:
    """Draw the registered hardware figure ``name`` (``kwargs`` override its arguments) as ``number``."""
    return display.registered("hardware", name, number, ALT.get(name, name), **kwargs)


#: The rule behind each number of :meth:`.Product.summary`.
SUMMARY_RULES = {
    "volume": ("units in the first run", None),
    "msrp": ("list price (MSRP)", None),
    "development_cost": ("development: salaries x months/12 x (1 + overhead), plus prototypes", None),
    "development_per_unit": ("development amortised: development cost / volume", None),
    "bom_per_unit": ("BOM: sum of quantity x part cost", None),
    "cogs_per_unit": ("COGS per unit: BOM + assembly, CM margin, scrap, duties, freight, 3PL, returns", None),
    "cogs_total": ("COGS of the run: COGS per unit x volume", None),
    "fixed_total": ("fixed costs: NRE, EVT/DVT builds, tools, certifications, paid once", None),
    "fixed_per_unit": ("fixed costs amortised: fixed total / volume", None),
    "cogs_plus_fixed": ("what the run costs to make: COGS of the run + fixed costs", None),
    "fully_loaded_unit_cost": ("fully loaded unit cost: COGS per unit + amortised fixed (no development)", None),
    "spent_before_sales": ("spent before the first sale: development + COGS + fixed", None),
}


def summary_table(model: Product) -> display.TableOutput:
    """:meth:`.Product.summary` with the rule of each line, in dollars to the cent (volume in units)."""
    rows = []
    for key, value in model.summary().items():
        rule = SUMMARY_RULES.get(key, (key, None))[0]
        shown = f"{int(value):,d}" if key == "volume" else money(value)
        rows.append([key, rule, shown])
    return display.table(["name", "what it is", "value"], rows, caption=f"{model.name}: the run's totals")


def _rendered(t: Any, caption: str | None = None) -> display.TableOutput:
    """A :class:`.tables.Table` of "printed | ours" cells as a rendered table, the differing cells marked."""
    rows, marked = [], []
    for i, (label, cells) in enumerate(t.rows):
        rows.append([label, *cells])
        marked += [(i, j + 1) for j, c in enumerate(cells) if " | " in c]
    return display.table(["", *t.columns], rows, marked=marked, caption=caption or t.title)


def printed_table(name: str, model: Product | None = None, columns: tuple[str, ...] | None = None) -> display.TableOutput:
    """The article's table ``name`` as printed; a marked cell reads "printed | ours" (``columns``: a subset)."""
    t = side_by_side(name, model)
    if columns is not None:
        from .tables import Table
        t = Table.build(t.title, columns, [(r, [t.cell(r, c) for c in columns]) for r, _ in t.rows])
    return _rendered(t)


def cell_errata_table(model: Product | None = None) -> display.TableOutput:
    """Every printed cell the model does not reproduce: the printed value marked, ours beside it, and why."""
    rows, marked = [], []
    for i, e in enumerate(errata(model)):
        rows.append([e.table, e.row, e.column, e.printed, e.recomputed, e.kind, e.why])
        marked.append((i, 3))
    return display.table(["table", "row", "column", "printed", "ours", "kind", "where the printed number comes from"],
                         rows, marked=marked, caption="Printed cells the model does not reproduce")


@dataclass(frozen=True)
class TextErratum:
    """An erratum of the article's text or layout, by kind; ``second_pass`` if found on the second reading."""

    kind: str
    where: str
    article: str
    right: str
    evidence: str
    second_pass: bool = False


KINDS = ("misprint", "bug in a listing", "ambiguity the article cannot settle", "our design choice")

TEXT_ERRATA: tuple[TextErratum, ...] = (
    TextErratum("misprint", "fixed-cost table", "the amortised column: COGS blank, CM NRE $47.28, EVT/DVT $5.00",
                "COGS $47.28, CM NRE $5.00, EVT/DVT $3.22: the column slid down one row",
                "the printed column adds to $63.28, not its (right) total $66.49"),
    TextErratum("misprint", "scale table, sale price", "$99.00, $81.18, $61.88, $64.35, $67.32",
                "$59.40, $61.88, $64.35, $67.32, $69.30 (40 % to 30 % off $99)",
                "the first two are the direct and online prices; from 50k each cell is one tier late"),
    TextErratum("misprint", "scale table, unit cost", "$66.49 at every volume",
                "falls with volume: $56.88 at 10k from the fixed costs alone",
                "contradicts the article's own 'amortized fixed costs go to zero'"),
    TextErratum("misprint", "scale table, profit at 5k and 10k", "$25.19 and $11.69 per unit",
                "these are the direct and online profits at 5,000 units", "the same digits as the distribution table"),
    TextErratum("misprint", "COGS text", "duties, scrap and return rates are 'all calculated as a percentage "
                "of the BOM cost'", "returns are 5 % of the landed cost before returns ($44.07) plus $20 per return",
                "5 % of the BOM is $1.61; the table prints $3.20, which only the landed-cost rule gives", True),
    TextErratum("misprint", "scale table, 5k column", "a Marketing/Sales line of -$0.10 at 5,000 units",
                "the distribution table's retail column, the same 5,000 units, has no marketing line: the two "
                "retail profits at 5k cannot both be right ($12.59 vs $12.69 lost per unit)",
                "table 6 lists the line, table 5 does not", True),
    TextErratum("misprint", "BOM", "'Lythium', 'Pannasonic', 'Daughtier', 'Thrid'",
                "Lithium, Panasonic, Daughter, Third", "spelling only; no number changes"),
    TextErratum("bug in a listing", "(none)", "the article prints tables, no code",
                "nothing to run as printed", "the cost rules are shown from the package's source"),
    TextErratum("ambiguity the article cannot settle", "scale table, profit at 50k-1M",
                "$15.11, $23.92, $35.68 per unit",
                "no combination of the printed inputs gives them; they imply unit costs of $43.69, $37.90, $28.27",
                "probably from a chart or spreadsheet the magazine did not reprint"),
    TextErratum("ambiguity the article cannot settle", "development table", "$60k/yr becomes $56,250",
                "9 of 12 months plus 25 % overhead: neither the proration nor the overhead is stated",
                "the only rule that reproduces all five salaries"),
    TextErratum("ambiguity the article cannot settle", "distribution table", "order fulfilment -$2.36",
                "5 % of COGS ($47.28), not stated", "a flat $2.36 would give $125,993 gross, not the printed $125,974"),
    TextErratum("ambiguity the article cannot settle", "trends at scale", "marketing 'tends to increase'",
                "the table keeps it at $0.10", "we audit the printed $0.10 and model a rising curve (assumption)"),
    TextErratum("our design choice", "every table", "rounded dollars and cents",
                "exact fractions of the decimal inputs; rounding only when printing", "model = bolt_o_phones(exact=True)"),
    TextErratum("our design choice", "scale model, cash flow", "no numbers for most scale effects or timing",
                "explicit curves and a month-by-month schedule in the TOML, each marked as an assumption",
                "data/hardware/bolt_o_phones.toml"),
)


def errata_table() -> display.TableOutput:
    """The errata by kind (misprints first); the article's wording is marked where it is wrong."""
    rows, marked = [], []
    for kind in KINDS:
        for e in (e for e in TEXT_ERRATA if e.kind == kind):
            if kind == "misprint":
                marked.append((len(rows), 2))
            rows.append([kind, e.where, e.article, e.right, e.evidence, "yes" if e.second_pass else ""])
    return display.table(["kind", "where", "the article says", "what is right", "evidence", "second pass"], rows,
                         marked=marked, caption="Errata of 'Will Your Hardware Startup Make Money?'",
                         notes="Marked: printed text that is wrong. 'Second pass': found on a second reading "
                               "of the article, after the first version of this notebook.")


BEYOND = (
    ("break-even volumes", "how many units each channel needs, with and without scale effects"),
    ("scale model", "every force the article names as an explicit, sourced curve over volume"),
    ("tornado and Monte Carlo", "which inputs matter, and the spread of outcomes under stated ranges"),
    ("cash flow", "month by month: how the CM's payment terms change the money to raise, not the result"),
)


def beyond_table() -> display.TableOutput:
    """What goes beyond the article, kept apart from the errata."""
    return display.table(["beyond the article", "what and why"], [list(b) for b in BEYOND],
                         caption="Beyond the article (not errata)")


def cash_table(model: Product, terms: tuple[int, ...] = (0, 90, 120)) -> display.TableOutput:
    """For each channel and CM term: invoice month, first receipt, trough month, peak need, receipts by the invoice."""
    rows = []
    for ch in model.channel_specs:
        for days in terms:
            k = key_months(model, ch, days)
            rows.append([ch, "on delivery" if days == 0 else f"net {days}", k.cm_paid, k.first_receipt,
                         money(k.receipts_by_cm, 1), k.trough, money(-k.low, 1)])
    return display.table(["channel", "CM paid", "invoice month", "first money in", "net sales cash by the invoice's month",
                          "lowest month", "peak funding"], rows,
                         caption=f"When the cash runs lowest (CM invoice {money(key_months(model, 'direct').cm_invoice, 1)})")


def footings_table() -> display.TableOutput:
    """The printed tables checked against themselves: each total that does not foot exactly, marked."""
    from .printed import footings

    rows, marked = [], []
    for f in footings():
        if f.verdict == "exact":
            continue
        if f.verdict != "rounding":
            marked.append((len(rows), 3))
        step = 1 if abs(f.printed_total) >= 1000 else Fraction(1, 100)
        rows.append([f.table, f.column, f.total_row, money(f.printed_total, step), f.relation.rstrip(":"),
                     money(f.expected, step), f.verdict])
    return display.table(["table", "column", "total", "printed", "checked as", "gives", "verdict"], rows,
                         marked=marked, caption="Printed totals against the printed lines")


def scale_model_table(model: Product, channel: str = "retail") -> display.TableOutput:
    """Physical retail at the article's five tiers under the scale model of the product file."""
    from .scale import scale_table
    from .tables import percent

    tiers = scale_table(model, channel)
    rows = [["Margin (off MSRP)", *[percent(t["margin"]) for t in tiers.values()]],
            ["Gross Unit Sale Price", *[money(t["gross_unit_sale_price"]) for t in tiers.values()]],
            ["Fully-loaded Unit Cost", *[money(-t["fully_loaded_unit_cost"]) for t in tiers.values()]]]
    rows += [[f.title, *[money(-t["fees"][f.key]) for t in tiers.values()]] for f in model.channel_specs[channel].fees]
    rows += [["Gross Profit/Loss Per Unit", *[money(t["profit_per_unit"]) for t in tiers.values()]],
             ["Gross Profit/Loss", *[money(t["gross_profit"], 1) for t in tiers.values()]],
             ["Net Profit/Loss", *[money(t["net_profit"], 1) for t in tiers.values()]]]
    return display.table(["", *[f"{int(v):,d}" for v in tiers]], rows,
                         caption="Physical retail at scale, our scale model")


def implied_cost_table() -> display.TableOutput:
    """The fully loaded unit cost each printed scale-table profit implies (5k and 10k cells are copies)."""
    from .printed import implied_unit_cost

    rows = [[f"{int(float(v)):,d}", money(c), "a copied cell: meaningless" if float(v) < 50000 else ""]
            for v, c in implied_unit_cost().items()]
    return display.table(["units", "implied unit cost", ""], rows,
                         caption="Unit costs the printed scale-table profits imply")
