"""One interface for the four movement types (article, "Four ways of implementing"): :class:`Run`, one
frame per call, and :func:`simulate`, a whole input script at once, built on it."""
from __future__ import annotations

from collections.abc import Iterable, Sequence
from pathlib import Path

from article_kit.errors import InputError
from article_kit.platformer.bitmask import Bitmask, BitmaskSim
from article_kit.platformer.level import Level, as_level
from article_kit.platformer.params import Input, Params, as_inputs, default_params, input_text, parse_input_text
from article_kit.platformer.smooth import SmoothSim
from article_kit.platformer.tile import TileSim
from article_kit.platformer.trajectory import Trajectory, build
from article_kit.platformer.vector import VectorSim

KINDS = ("tile", "smooth", "bitmask", "vector")
#: The article's numbering of the four types.
TYPE_NUMBER = {"tile": 1, "smooth": 2, "bitmask": 3, "vector": 4}


def make_sim(kind: str, level: Level, params: Params, mask: Bitmask | None = None) -> object:
    """The stepper of type ``kind`` (each has ``step(Input)`` and ``row()``)."""
    if kind == "tile":
        return TileSim(level, params)
    if kind == "smooth":
        return SmoothSim(level, params)
    if kind == "bitmask":
        return BitmaskSim(mask if mask is not None else Bitmask.from_level(level), params, level.spawn, level)
    if kind == "vector":
        return VectorSim(level, params)
    raise InputError(f"unknown movement type; types: {', '.join(KINDS)}", field="kind", value=kind)


class Run:
    """One character of type ``kind`` on ``level``, stepped one 1/60 s frame per :meth:`step` call.

    This is the incremental form of :func:`simulate` (which is a loop over :meth:`step`), for callers
    that learn the input one frame at a time, such as the game window of :mod:`.play`. Arguments are
    those of :func:`simulate`. Every row and input is kept: :meth:`trajectory` gives what
    :func:`simulate` would return for :attr:`inputs`, and :meth:`input_text` the inputs as a string
    that :func:`simulate` (or :func:`~article_kit.platformer.params.parse_input_text`) replays.

    Attributes:
        kind, level, params: what is simulated. frame: frames stepped so far.
        inputs: the input of every frame so far. sim: the type's own stepper.
    """

    def __init__(self, kind: str, level: Level | str | Path, params: Params | None = None,
                 mask: Bitmask | None = None) -> None:
        if kind not in KINDS:
            raise InputError(f"unknown movement type; types: {', '.join(KINDS)}", field="kind", value=kind)
        lv = as_level(level)
        p = default_params(lv.tile_size) if params is None else params
        if not isinstance(p, Params):
            raise InputError("params must be a Params", field="params", value=type(p).__name__)
        if mask is not None and mask.shape != (lv.height_px, lv.width_px):
            raise InputError("the mask must be the level's size in px", field="mask", value=mask.shape)
        self.kind, self.level, self.params = kind, lv, p
        self.sim = make_sim(kind, lv, p, mask)
        self.frame = 0
        self.inputs: list[Input] = []
        self._rows = [self.sim.row()]
        self._plats = [[pl.position(0) for pl in lv.platforms]]

    @property
    def width(self) -> int:
        """Hitbox width in px."""
        return self.params.tile_cols * self.level.tile_size if self.kind == "tile" else self.params.width

    @property
    def height(self) -> int:
        """Hitbox height in px."""
        return self.params.tile_rows * self.level.tile_size if self.kind == "tile" else self.params.height

    @property
    def row(self) -> tuple:
        """The current (x, y, vx, vy, grounded, state): bottom-centre in px, speeds in px/s."""
        return self._rows[-1]

    def platforms(self) -> list[tuple[int, int]]:
        """Top-left corners of the moving platforms at the current frame."""
        return self._plats[-1]

    def step(self, inp: Input | str | Sequence[bool]) -> tuple:
        """Advance one frame with the buttons ``inp`` and return the new :attr:`row`."""
        i = inp if isinstance(inp, Input) else as_inputs([inp])[0]
        self.sim.step(i)
        self.frame += 1
        self.inputs.append(i)
        self._rows.append(self.sim.row())
        self._plats.append([pl.position(self.frame) for pl in self.level.platforms])
        return self._rows[-1]

    def trajectory(self) -> Trajectory:
        """Every frame so far as a :class:`Trajectory` (the initial state first)."""
        return build(self.kind, self._rows, self.width, self.height, self.level,
                     self._plats if self.level.platforms else None)

    def input_text(self) -> str:
        """The inputs so far as run-length text (``"R*58 RJ*18 .*30"``)."""
        return input_text(self.inputs)


def simulate(kind: str, level: Level | str | Path, inputs: Iterable[Input | str | Sequence[bool]] | str,
             params: Params | None = None, mask: Bitmask | None = None) -> Trajectory:
    """Run ``inputs`` (one per 1/60 s frame) through movement type ``kind`` on ``level``.

    ``kind`` is ``"tile"`` (type 1), ``"smooth"`` (2), ``"bitmask"`` (3) or ``"vector"`` (4, pymunk).
    ``level`` is a :class:`Level`, a level file or level text. ``inputs`` is a sequence of frames
    (Inputs, letter strings such as ``"RJ"`` or 5-tuples of booleans) or one run-length string such as
    ``"R*58 RJ*18 .*30"`` (what :meth:`Run.input_text` and a saved play session hold). ``params``
    defaults to :func:`default_params` for the level's tile size. For type 3, ``mask`` replaces the
    level's own collision mask (e.g. one loaded from an image or carved by explosions; it is used, not
    copied). The result has one row per frame plus the initial state; equal inputs give equal
    trajectories. This is a loop over :meth:`Run.step`.
    """
    frames = parse_input_text(inputs) if isinstance(inputs, str) else as_inputs(inputs)
    run = Run(kind, level, params, mask)
    for inp in frames:
        run.step(inp)
    return run.trajectory()
