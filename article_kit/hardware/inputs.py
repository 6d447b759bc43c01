"""Reading a product's TOML file into a :class:`~article_kit.hardware.model.Product`, checked once.

The file layout is documented in ``data/hardware/bolt_o_phones.toml`` and declared, with every
type and range, in :data:`.schema.PRODUCT`. Reading is three steps at the boundary: the bytes must be
UTF-8, the text TOML, and the data must fit the schema (unknown keys at any level, missing keys,
types, ranges, duplicate entry keys); then the section readers check what needs the model (scale and
uncertainty patterns that match no parameter, references to unknown lines or channels). Every problem
is an :class:`~article_kit.errors.InputError` naming the file, the line, the table and the field.
"""
from __future__ import annotations

from dataclasses import replace
from fractions import Fraction
from pathlib import Path
from typing import Any

from article_kit.errors import InputError
from article_kit.paths import DATA, relative

from .cashflow import read_cashflow
from .model import BomLine, Channel, CogsLine, Fee, FixedCost, Product, Prototype, Role, parameter_names_for
from .scale import read_scale
from .schema import Checker, parse_toml, read_text
from .uncertainty import read_uncertainty

BOLT_O_PHONES = DATA / "hardware" / "bolt_o_phones.toml"


def bolt_o_phones(exact: bool = False) -> Product:
    """The article's Bolt-o-Phones (``data/hardware/bolt_o_phones.toml``); see :func:`load`."""
    return load(BOLT_O_PHONES, exact=exact)


def load(path: str | Path, exact: bool = False) -> Product:
    """Read and check a product file.

    With ``exact=True`` every number becomes a :class:`fractions.Fraction` of its decimal text, so
    the model's results are exact rationals (``0.18`` is 18/100, not the nearest binary float);
    otherwise they are floats. The scale, uncertainty and cash-flow sections are optional.
    """
    if not isinstance(path, (str, Path)):
        raise InputError("must be a path to a product file", field="path", value=path)
    path = Path(path)
    text = read_text(path, "product file")
    checker = Checker(path, text, parse_toml(text, path))
    params = checker.run()
    return _build(checker, params, Fraction if exact else float)


def _build(checker: Checker, params: dict[str, Any], number: type) -> Product:
    """The model from a file that fits the schema; the section readers add the optional parts."""
    raw = checker.raw
    dev = raw["development"]
    _distinct_development_keys(checker, dev)
    roles = tuple(Role(r["key"], r["title"], r["duties"]) for r in dev["role"])
    prototypes = tuple(Prototype(p["key"], p["title"], p["duties"]) for p in dev["prototype"])
    bom = tuple(BomLine(b["part_number"], b["category"], b["description"], b["supplier"],
                        float(b["lead_time_weeks"]), b["sourcing"]) for b in raw["bom"])
    cogs = tuple(CogsLine(c["key"], c["title"], c["what"], c["rule"], tuple(c.get("amounts", ())))
                 for c in raw["cogs"])
    fixed = tuple(FixedCost(f["key"], f["title"], f["what"], f["rule"]) for f in raw["fixed"])
    channels = {name: Channel(name, ch["title"], tuple(Fee(f["key"], f["title"], f["kind"]) for f in ch["fees"]))
                for name, ch in raw["channel"].items()}
    names = parameter_names_for(roles, prototypes, bom, cogs, fixed, channels)
    model = Product(raw["product"]["name"], relative(checker.path), roles, prototypes, bom, cogs, fixed, channels,
                    {n: number(params[n]) for n in names})
    return replace(model, scale=read_scale(checker, model), uncertainty=read_uncertainty(checker, model),
                   cashflow=read_cashflow(checker, model))


def _distinct_development_keys(checker: Checker, dev: dict[str, Any]) -> None:
    """Roles and prototypes are lines of one development table: their keys must differ."""
    roles = {r["key"] for r in dev["role"]}
    for i, p in enumerate(dev["prototype"]):
        if p["key"] in roles:
            raise checker.fail("key already used by a [[development.role]]", ("development", "prototype", i, "key"),
                               "development.prototype.key", value=p["key"])
