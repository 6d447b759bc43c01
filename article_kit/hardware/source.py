"""The hardware cost rules on the page: the model's own source, shown in notebook 05.

This module names the functions that are the heart of the article's tables; :func:`article_kit.display.source`
reads them as they run.
"""
from __future__ import annotations

from article_kit.display import Listing, source

from .model import Product


def cost_rules() -> Listing:
    """Development, COGS, fixed costs and the channel economics, exactly as :class:`.Product` computes them."""
    return source(Product.development_lines, Product.cogs_lines, Product.fixed_costs, Product.channel,
                   elide={"if spec is None:": "(an unknown channel name is an error naming the known ones)"})
