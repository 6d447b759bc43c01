"""The hardware cost rules on the page: the model's own source, shown in notebook 05.

The listing helper is the Kalman package's (:func:`article_kit.kalman.source.listing`); this module
names the functions that are the heart of the article's tables.
"""
from __future__ import annotations

from article_kit.kalman.source import Listing, listing

from .model import Product


def cost_rules() -> Listing:
    """Development, COGS, fixed costs and the channel economics, exactly as :class:`.Product` computes them."""
    return listing(Product.development_lines, Product.cogs_lines, Product.fixed_costs, Product.channel,
                   elide={"if spec is None:": "(an unknown channel name is an error naming the known ones)"})
