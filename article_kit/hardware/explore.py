"""Live controls of notebook 05: price, volume, channel margins and any input of the product file.

:func:`economics_panel` is a :class:`~article_kit.controls.Panel`; each redraw (:func:`economics`) changes
the Bolt-o-Phones' inputs and draws the per-unit cost waterfall and the channel profits, beside a table
of break-even volumes and the article's distribution table as printed next to the recomputed one
(cells that now differ read "printed | ours" and are marked).
"""
from __future__ import annotations

from dataclasses import dataclass

from article_kit.controls import Panel
from article_kit.display import TableOutput, table
from article_kit.errors import InputError

from .breakeven import break_even_volume
from .figures import CHANNEL_LABELS, plot_channel_profit, plot_cost_waterfall
from .inputs import bolt_o_phones
from .model import Product
from .report import printed_table
from .schema import NON_NEGATIVE, number, parameter_range, suggest
from .tables import money

#: The ``parameter`` control's "no extra change" choice.
NONE = "(none)"


@dataclass(frozen=True)
class Economics:
    """One setting of the controls: the changed model and each channel's net profit and break-even volume."""

    model: Product
    net_profit: dict[str, float]
    break_even: dict[str, float | None]


def economics(msrp: float = 99.0, volume: int = 5000, online_margin: float = 0.18, retail_margin: float = 0.40,
              parameter: str = NONE, factor: float = 1.0) -> Economics:
    """The Bolt-o-Phones with these inputs; ``parameter`` (any name of the product file) is multiplied by ``factor``.

    Each argument is checked against the range of the parameter it sets (an InputError names the argument).
    """
    base = bolt_o_phones()
    for arg, value, name in (("msrp", msrp, "product.msrp"), ("volume", volume, "product.volume"),
                             ("online_margin", online_margin, "channel.online.margin"),
                             ("retail_margin", retail_margin, "channel.retail.margin")):
        number(value, arg, parameter_range(name))
    number(factor, "factor", NON_NEGATIVE)
    if parameter != NONE and (not isinstance(parameter, str) or parameter not in base.values):
        raise InputError(suggest(parameter, base.values, "parameter"), field="parameter", value=parameter)
    changes = {"product.msrp": float(msrp), "product.volume": float(volume),
               "channel.online.margin": float(online_margin), "channel.retail.margin": float(retail_margin)}
    if parameter != NONE:
        changes[parameter] = changes.get(parameter, float(base.values[parameter])) * float(factor)
    m = base.with_parameters(changes)
    return Economics(model=m, net_profit={ch: float(m.net_profit(ch)) for ch in m.channel_specs},
                     break_even={ch: break_even_volume(m, ch) for ch in m.channel_specs})


def economics_table(result: Economics) -> TableOutput:
    """Net profit of the run and break-even volume per channel."""
    rows = []
    for ch, net in result.net_profit.items():
        v = result.break_even[ch]
        rows.append([CHANNEL_LABELS.get(ch, ch), money(net, 1), "never" if v is None else f"{v:,.0f} units"])
    return table(["channel", "net profit of the run", "break-even volume"], rows,
                 caption=f"{int(result.model.volume):,d} units at {money(result.model.msrp)}")


def _draw(msrp: float, volume: int, online_margin: float, retail_margin: float, parameter: str,
          factor: float) -> list:
    try:
        r = economics(msrp, volume, online_margin, retail_margin, parameter, factor)
    except InputError as err:  # e.g. a margin pushed past 100 %: say so instead of failing the widget
        return [table(["this setting is not allowed"], [[str(err)]])]
    return [plot_cost_waterfall(r.model), plot_channel_profit(r.model), economics_table(r),
            printed_table("distribution", r.model)]


def economics_panel() -> Panel:
    """Sliders for price, volume and margins, and a chooser for any other input with a factor."""
    import ipywidgets as w

    names = [NONE] + sorted(bolt_o_phones().values)
    controls = {
        "msrp": w.FloatSlider(value=99.0, min=49.0, max=199.0, step=1.0, description="MSRP ($)"),
        "volume": w.IntSlider(value=5000, min=1000, max=100000, step=1000, description="volume"),
        "online_margin": w.FloatSlider(value=0.18, min=0.0, max=0.5, step=0.01, description="online margin"),
        "retail_margin": w.FloatSlider(value=0.40, min=0.2, max=0.6, step=0.01, description="retail margin"),
        "parameter": w.Dropdown(options=names, value=NONE, description="any input"),
        "factor": w.FloatSlider(value=1.0, min=0.0, max=3.0, step=0.05, description="x factor"),
    }
    return Panel(_draw, controls, title="Price, volume, margins and any input of the product file",
                 alt="The per-unit cost waterfall from BOM to all-in cost against the MSRP line, the gross and net "
                     "profit bars per channel, a table of net profit and break-even volume per channel, and the "
                     "article's distribution table with the cells that now differ marked.")
