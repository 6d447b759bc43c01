"""Controller input, the movement parameters (with units) and the named feel presets.

The article's "General Considerations" (acceleration, jump control, smoother movement) are the knobs
here; :mod:`article_kit.platformer.feel` implements them. Defaults are for 16-px tiles: a 16 x 32 px
hitbox (1 x 2 tiles, like Mega Man or big Mario in the article), a top speed of 96 px/s (6 tiles/s) and
a held jump rising about 4 tiles. :func:`default_params` scales every length to another tile size.
"""
from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass, fields, replace
from typing import NamedTuple

from article_kit.errors import InputError

FPS = 60
DT = 1.0 / FPS


class Input(NamedTuple):
    """The buttons held during one frame."""

    left: bool = False
    right: bool = False
    up: bool = False
    down: bool = False
    jump: bool = False

    @classmethod
    def parse(cls, text: str) -> Input:
        """``"RJ"`` -> right and jump held (letters L R U D J in any order/case; ``"."`` or ``""`` = none)."""
        t = text.upper()
        bad = set(t) - set("LRUDJ. ")
        if bad:
            raise InputError("inputs are letters L R U D J", field="inputs", value=text)
        return cls("L" in t, "R" in t, "U" in t, "D" in t, "J" in t)


def as_inputs(inputs: Iterable[Input | str | Sequence[bool]]) -> list[Input]:
    """One :class:`Input` per frame from Inputs, letter strings or 5-tuples of booleans."""
    out = []
    for i, item in enumerate(inputs):
        if isinstance(item, Input):
            out.append(item)
        elif isinstance(item, str):
            try:
                out.append(Input.parse(item))
            except InputError as e:
                raise InputError(e.reason + f" (frame {i})", field="inputs", value=item) from None
        elif isinstance(item, Sequence) and len(item) == 5:
            out.append(Input(*(bool(v) for v in item)))
        else:
            raise InputError(f"frame {i}: an input is an Input, a string of L R U D J or 5 booleans",
                             field="inputs", value=item)
    return out


def script(*parts: tuple[str, int]) -> list[Input]:
    """An input script from (letters, frames) pairs: ``script(("R", 30), ("RJ", 10))``."""
    return as_inputs([letters for letters, n in parts for _ in range(int(n))])


def _letters(inp: Input) -> str:
    return "".join(ch for ch, on in zip("LRUDJ", inp) if on) or "."


def input_text(inputs: Iterable[Input | str | Sequence[bool]]) -> str:
    """Inputs as run-length text: ``"R*58 RJ*18 .*30"`` (letters held, ``*`` frames; ``.`` = none;
    a token without ``*`` is one frame). :func:`parse_input_text` reads it back exactly."""
    tokens: list[str] = []
    last, n = None, 0
    for inp in as_inputs(inputs):
        if inp == last:
            n += 1
            continue
        if last is not None:
            tokens.append(_letters(last) + (f"*{n}" if n > 1 else ""))
        last, n = inp, 1
    if last is not None:
        tokens.append(_letters(last) + (f"*{n}" if n > 1 else ""))
    return " ".join(tokens)


def parse_input_text(text: str, source: str = "inputs") -> list[Input]:
    """The frames of run-length input text (see :func:`input_text`); errors name the token."""
    out: list[Input] = []
    for k, token in enumerate(text.split(), start=1):
        letters, star, count = token.partition("*")
        if star and not (count.isdigit() and int(count) > 0):
            raise InputError(f"token {k}: a repeat count is a whole number > 0", file=source, field="inputs",
                             value=token)
        try:
            inp = Input.parse(letters)
        except InputError:
            raise InputError(f"token {k}: inputs are letters L R U D J or '.'", file=source, field="inputs",
                             value=token) from None
        out.extend([inp] * (int(count) if star else 1))
    return out


ACCEL_METHODS = ("average", "add")
INTEGRATORS = ("float", "fixed", "remainder")
ASCENT_MODES = ("gravity", "impulse")


@dataclass(frozen=True)
class Params:
    """Movement parameters. Lengths in px, speeds in px/s, accelerations in px/s², times in frames (60 Hz).

    Hitbox: ``width`` x ``height`` px, positioned by its bottom-centre.
    Horizontal (article, "Acceleration"): target speed ``max_speed``; ``accel_method`` ``"add"`` adds
    ``ground_accel`` (air: ``air_accel``) px/s² towards the target with the overshoot check;
    ``"average"`` blends ``ground_blend`` (air: ``air_blend``) of the target into the speed each frame
    (0 = never changes, 1 = instant) and snaps speeds below ``blend_threshold`` px/s to zero.
    Vertical: ``gravity`` px/s² towards ``terminal_speed`` px/s (always the "add" method).
    Jump (article, "Jump control"): impulse ``jump_speed`` px/s; ``air_control`` False keeps the
    take-off momentum (pure impulse); ascent control for up to ``ascent_frames`` frames while the button
    is held, either suppressing gravity (``ascent_mode="gravity"``) or adding a decreasing extra impulse
    of up to ``ascent_impulse`` px/s² (``"impulse"``); ``max_jumps`` jumps before landing again
    (0 = unlimited), later ones with ``air_jump_speed`` px/s; ``coyote_frames`` grace frames after leaving
    the ground; a press is remembered for ``buffer_frames`` frames (jump buffer).
    ``integrator``: ``"float"``, ``"fixed"`` (``fixed_bits`` fractional bits) or ``"remainder"``
    (article, "Smoother movement"); types 2 and 3 only, type 4 keeps the physics engine's float position.
    ``climb_speed`` px/s on ladders; ``stair_frames`` frames per half-tile
    stair step. ``ground_frames`` (type 3): frames since the last floor contact still counted as ground.
    Type 1 only: the character is ``tile_cols`` x ``tile_rows`` tiles, takes one single-tile step every
    ``tile_step_frames`` frames (10 frames = 6 tiles/s) and jumps straight up ``tile_jump`` tiles.
    """

    width: int = 16
    height: int = 32
    max_speed: float = 96.0
    accel_method: str = "add"
    ground_accel: float = 720.0
    air_accel: float = 360.0
    ground_blend: float = 0.2
    air_blend: float = 0.1
    blend_threshold: float = 2.0
    gravity: float = 1800.0
    terminal_speed: float = 480.0
    jump_speed: float = 270.0
    air_control: bool = True
    ascent_frames: int = 10
    ascent_mode: str = "gravity"
    ascent_impulse: float = 1800.0
    max_jumps: int = 1
    air_jump_speed: float = 240.0
    coyote_frames: int = 4
    buffer_frames: int = 4
    integrator: str = "remainder"
    fixed_bits: int = 8
    climb_speed: float = 60.0
    stair_frames: int = 8
    ground_frames: int = 10
    tile_cols: int = 1
    tile_rows: int = 2
    tile_step_frames: int = 10
    tile_jump: int = 3

    def __post_init__(self) -> None:
        choices = {"accel_method": ACCEL_METHODS, "integrator": INTEGRATORS, "ascent_mode": ASCENT_MODES}
        for name, allowed in choices.items():
            if getattr(self, name) not in allowed:
                raise InputError(f"must be one of {', '.join(allowed)}", field=name, value=getattr(self, name))
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, (int, float)) and not isinstance(v, bool) and not v >= 0:
                raise InputError("must be a number >= 0", field=f.name, value=v)
        if self.width < 2 or self.height < 2:
            raise InputError("the hitbox must be at least 2 x 2 px", field="width", value=(self.width, self.height))
        for name in ("ground_blend", "air_blend"):
            if getattr(self, name) > 1:
                raise InputError("a blend factor is between 0 and 1", field=name, value=getattr(self, name))
        if not 0 <= self.fixed_bits <= 16:
            raise InputError("fixed_bits is between 0 and 16", field="fixed_bits", value=self.fixed_bits)

    def with_(self, **changes: object) -> Params:
        """A copy with some fields changed (unknown names are an error)."""
        names = {f.name for f in fields(self)}
        for k in changes:
            if k not in names:
                raise InputError("unknown parameter", field=k, value=changes[k])
        return replace(self, **changes)  # type: ignore[arg-type]

    def as_dict(self) -> dict[str, object]:
        return asdict(self)


_LENGTHS = ("width", "height", "max_speed", "ground_accel", "air_accel", "blend_threshold", "gravity",
            "terminal_speed", "jump_speed", "ascent_impulse", "air_jump_speed", "climb_speed")


def default_params(tile_size: int = 16, **changes: object) -> Params:
    """The default :class:`Params` scaled to ``tile_size`` (every px quantity scales with TS/16)."""
    p = Params()
    if tile_size != 16:
        k = tile_size / 16
        p = replace(p, **{n: (round(getattr(p, n) * k) if n in ("width", "height") else getattr(p, n) * k)
                          for n in _LENGTHS})
    return p.with_(**changes)


#: Feel presets after the article's three examples of acceleration (low: Super Mario World, mid: Super
#: Metroid, high: Mega Man 7, whose acceleration the article believes is infinite).
PRESETS: dict[str, Params] = {
    "low": Params(ground_accel=240.0, air_accel=120.0, ground_blend=0.05, air_blend=0.03, max_jumps=1),
    "mid": Params(ground_accel=720.0, air_accel=360.0, ground_blend=0.2, air_blend=0.1),
    "high": Params(ground_accel=1e9, air_accel=1e9, ground_blend=1.0, air_blend=1.0),
}


def preset(name: str, tile_size: int = 16, **changes: object) -> Params:
    """A named preset (``"low"``, ``"mid"``, ``"high"``) scaled to ``tile_size``, with changes."""
    if name not in PRESETS:
        raise InputError(f"unknown preset; presets: {', '.join(PRESETS)}", field="preset", value=name)
    base = default_params(tile_size)
    p = PRESETS[name]
    k = tile_size / 16
    accel = {n: getattr(p, n) * k for n in ("ground_accel", "air_accel")}
    blend = {n: getattr(p, n) for n in ("ground_blend", "air_blend", "max_jumps")}
    return base.with_(**accel, **blend, **changes)
