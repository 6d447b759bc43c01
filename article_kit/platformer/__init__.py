"""The Guide To Implementing 2D Platformers (Rodrigo Monteiro, Hacker Monthly #66, November 2015).

The four ways of moving a platformer character, headless and deterministic at 60 Hz:
``simulate(kind, level, inputs, params)``, or :class:`Run` one frame per call, with ``kind`` one of
``"tile"`` (type 1, :mod:`.tile`), ``"smooth"`` (type 2, :mod:`.smooth`), ``"bitmask"`` (type 3,
:mod:`.bitmask`) and ``"vector"`` (type 4, pymunk, :mod:`.vector`). :mod:`.play` is the game window.
Levels are text (:mod:`.level`); the feel controls shared by types 2-4 are in :mod:`.feel` and
:mod:`.params`.
"""
from article_kit.platformer.bitmask import Bitmask
from article_kit.platformer.feel import Controller, accelerate_add, accelerate_average
from article_kit.platformer.level import LEGEND, SLOPES, Level, MovingPlatform, load_level, parse_level
from article_kit.platformer.params import (DT, FPS, PRESETS, Input, Params, as_inputs, default_params, input_text,
                                          parse_input_text, preset, script)
from article_kit.platformer.simulate import KINDS, Run, simulate
from article_kit.platformer.trajectory import Trajectory

__all__ = ["Bitmask", "Controller", "DT", "FPS", "Input", "KINDS", "LEGEND", "Level", "MovingPlatform", "PRESETS",
           "Params", "Run", "SLOPES", "Trajectory", "accelerate_add", "accelerate_average", "as_inputs",
           "default_params", "input_text", "load_level", "parse_input_text", "parse_level", "preset", "script",
           "simulate"]
