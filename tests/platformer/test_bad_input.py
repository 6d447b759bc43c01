"""Bad inputs to the platformer's public API: each is an InputError that names the place (the field or
argument, or the level file's line and column) and the bad value, never a bare TypeError, a codec
traceback, a silent clamp or a run that starts inside a wall or tunnels."""
import math

import numpy as np
import pytest

from article_kit.errors import InputError
from article_kit.paths import DATA
from article_kit.platformer import (Bitmask, Params, Run, default_params, load_level, parse_level, preset, script,
                                    simulate)
from article_kit.platformer.params import SPEC
from article_kit.platformer.simulate import KINDS, speed_limit

DEMO = DATA / "levels" / "demo.txt"
FLAT = "......\n......\n.@....\n######\n"


def raises(fn, *args, **kwargs):
    with pytest.raises(InputError) as err:
        fn(*args, **kwargs)
    return err.value


# -- Params: one validation layer, every field ------------------------------------------------------------
@pytest.mark.parametrize("field, value, expected", [
    ("max_speed", math.inf, "finite number >= 0"),
    ("max_speed", math.nan, "finite number >= 0"),
    ("gravity", -1, "finite number >= 0"),
    ("coyote_frames", 2.5, "whole number >= 0"),
    ("buffer_frames", True, "whole number >= 0"),
    ("air_control", "yes", "True or False"),
    ("air_control", 1, "True or False"),
    ("max_speed", "96", "finite number >= 0"),
    ("integrator", "double", "one of float, fixed, remainder"),
    ("ascent_mode", None, "one of gravity, impulse"),
    ("ground_blend", 1.5, "between 0 and 1"),
    ("fixed_bits", 17, "between 0 and 16"),
    ("width", 1, "whole number >= 2"),
    ("tile_step_frames", 0, "whole number >= 1"),
    ("stair_frames", 0, "whole number >= 1"),
    ("max_jumps", -1, "whole number >= 0"),
])
def test_params_field_names_value_and_expectation(field, value, expected):
    e = raises(Params, **{field: value})
    assert e.field == field and str(e).startswith(f"field {field!r}: expected") and expected in str(e)
    assert str(e).endswith(f"(got {value!r})")


def test_every_params_field_has_a_spec():
    assert set(SPEC) == set(Params().as_dict())


def test_unknown_params_field_is_not_a_type_error():
    e = raises(Params, speed=3)
    assert e.field == "speed" and "unknown parameter" in str(e) and str(e).endswith("(got 3)")


def test_unknown_field_in_with_():
    e = raises(Params().with_, jump=3)
    assert e.field == "jump" and "max_speed" in str(e)


def test_too_many_positional_params():
    e = raises(Params, *range(40))
    assert e.field == "params" and "at most 29" in str(e) and str(e).endswith("(got 40)")


def test_unknown_preset_name():
    e = raises(preset, "turbo")
    assert e.field == "preset" and "low, mid, high" in str(e) and str(e).endswith("(got 'turbo')")


def test_unhashable_preset_name():
    e = raises(preset, ["mid"])
    assert e.field == "preset" and str(e).endswith("(got ['mid'])")


@pytest.mark.parametrize("ts", [10, 2.5, 0, True])
def test_tile_size_of_default_params(ts):
    e = raises(default_params, ts)
    assert e.field == "tile_size" and "multiple of 4" in str(e) and str(e).endswith(f"(got {ts!r})")


def test_a_valid_int_for_a_float_field_becomes_a_float():
    p = Params(max_speed=100, coyote_frames=np.int64(3))
    assert (p.max_speed, type(p.max_speed), p.coyote_frames, type(p.coyote_frames)) == (100.0, float, 3, int)


# -- speeds a movement type cannot honour ----------------------------------------------------------------
@pytest.mark.parametrize("kind, field", [("vector", "max_speed"), ("smooth", "terminal_speed"),
                                         ("bitmask", "jump_speed"), ("vector", "climb_speed")])
def test_speed_above_the_types_limit(kind, field):
    limit = speed_limit(kind, 16)
    e = raises(simulate, kind, DEMO, "R", Params(**{field: limit + 1}))
    assert e.field == field and f"up to {limit:g} px/s" in str(e) and str(e).endswith(f"(got {limit + 1!r})")
    simulate(kind, DEMO, "R", Params(**{field: limit}))          # the limit itself is honoured


def test_impulse_ascent_peak_above_the_limit():
    p = Params(ascent_mode="impulse", ascent_impulse=100_000.0)
    e = raises(simulate, "vector", DEMO, "J", p)
    assert e.field == "ascent_impulse" and "would rise at" in str(e) and str(e).endswith("(got 100000.0)")


def test_vector_hitbox_too_small_for_its_shapes():
    e = raises(simulate, "vector", DEMO, "R", Params(width=2, height=2))
    assert e.field == "width" and "4 x 8" in str(e) and str(e).endswith("(got (2, 2))")


# -- the other arguments ---------------------------------------------------------------------------------
def test_unknown_movement_type():
    e = raises(simulate, "physics", DEMO, "R")
    assert e.field == "kind" and ", ".join(KINDS) in str(e) and str(e).endswith("(got 'physics')")


def test_params_of_the_wrong_type():
    e = raises(simulate, "smooth", DEMO, "R", {"max_speed": 3})
    assert e.field == "params" and str(e).endswith("(got 'dict')")


def test_mask_for_a_type_without_one():
    mask = Bitmask.from_level(load_level(DEMO))
    e = raises(Run, "smooth", DEMO, mask=mask)
    assert e.field == "mask" and "'bitmask' only" in str(e) and str(e).endswith("(got 'Bitmask')")


def test_level_of_the_wrong_type():
    e = raises(simulate, "smooth", 42, "R")
    assert e.field == "level" and str(e).endswith("(got 'int')")


def test_missing_level_file(tmp_path):
    e = raises(simulate, "smooth", tmp_path / "nope.txt", "R")
    assert str(e.file).endswith("nope.txt") and "no such level file" in str(e)


@pytest.mark.parametrize("inputs, value", [
    ("R*0", "R*0"), ("R*x", "R*x"), ("R*²", "R*²"), (["R", "Q"], "Q"), ([(1, 0, 0, 0, "no")], (1, 0, 0, 0, "no")),
    ([(2, 0, 0, 0, 0)], (2, 0, 0, 0, 0)), ([None], None),
])
def test_bad_inputs_name_the_frame_or_token(inputs, value):
    e = raises(simulate, "smooth", FLAT, inputs)
    assert e.field == "inputs" and str(e).endswith(f"(got {value!r})")


def test_inputs_that_are_not_a_sequence():
    e = raises(simulate, "smooth", FLAT, 5)
    assert e.field == "inputs" and str(e).endswith("(got 'int')")


def test_run_length_text_too_long():
    e = raises(simulate, "smooth", FLAT, "R*99999999999")
    assert e.field == "inputs" and "1,000,000 frames" in str(e) and str(e).endswith("(got 'R*99999999999')")


@pytest.mark.parametrize("part", [("R", 2.5), ("R", True), ("R", -1), ("R",)])
def test_script_part_counts(part):
    e = raises(script, part)
    assert e.field == "script" and "whole number of frames" in str(e) and str(e).endswith(f"(got {part!r})")


def test_bitmask_must_be_two_dimensional():
    e = raises(Bitmask, np.zeros(5))
    assert e.field == "solid" and str(e).endswith("(got (5,))")


# -- level files: file, line, column ---------------------------------------------------------------------
def level_error(tmp_path, content, name="bad.txt"):
    path = tmp_path / name
    path.write_bytes(content if isinstance(content, bytes) else content.encode())
    return raises(load_level, path)


@pytest.mark.parametrize("text, line, col, field, what, value", [
    ("; c\n@.\n#x\n", 3, 2, "tile", "unknown character", "'x'"),
    ("@..\n##\n", 2, 3, "row", "ragged row", "2"),
    ("...\n###\n", 1, 1, "tile", "no spawn", None),
    ("@.@\n###\n", 1, 3, "tile", "second spawn", "'@'"),
    ("@.\n..\n", 1, 1, "spawn", "no floor", "'@'"),
    (".@.\n#.#\n", 1, 2, "spawn", "no floor", "'@'"),
    ("tile_size: 16\ntile_size: 8\n@.\n##\n", 2, 1, "tile_size", "given twice", "'8'"),
    ("tile_size: 10\n@.\n##\n", 1, None, "tile_size", "multiple of 4", "10"),
    ("speed: 3\n@.\n##\n", 1, 1, "header", "unknown header key", "'speed'"),
    ("platform 1: path=5,0\n@1.\n###\n", 1, None, "path", "outside the 3 x 2 tile map", "'5,0'"),
    ("platform 1: path=1,0 speed=nan\n@1.\n###\n", 1, None, "speed", "finite", "nan"),
    ("platform 1: path=1,0\nplatform 1: path=1,0\n@1.\n###\n", 2, 1, "platform", "declared twice", "'platform 1'"),
])
def test_bad_level_files(tmp_path, text, line, col, field, what, value):
    e = level_error(tmp_path, text)
    place = f"bad.txt:{line}" + (f":{col}" if col else "")
    assert (e.line, e.column, e.field) == (line, col, field)
    assert str(e).startswith(place + f": field {field!r}:") and what in str(e)
    if value is not None:
        assert str(e).endswith(f"(got {value})")


def test_empty_level_file(tmp_path):
    e = level_error(tmp_path, "; only a comment\n\n")
    assert str(e).startswith("bad.txt: ") or str(e.file).endswith("bad.txt")
    assert "no grid" in str(e)


def test_level_file_that_is_not_utf8(tmp_path):
    e = level_error(tmp_path, b"name: x\n.@\xff.\n####\n")
    assert (e.line, e.column) == (2, 3) and "UTF-8" in str(e) and str(e).endswith("(got b'\\xff')")


def test_level_file_with_a_byte_order_mark_reads(tmp_path):
    path = tmp_path / "bom.txt"
    path.write_bytes("\ufeff; c\n@.\n##\n".encode())
    assert load_level(path).spawn_tile == (0, 0)


@pytest.mark.parametrize("kind", KINDS)
def test_spawn_under_a_solid_tile(tmp_path, kind):
    path = tmp_path / "low.txt"
    path.write_text("; a ceiling over the spawn\n...\n.#.\n.@.\n###\n")
    e = raises(simulate, kind, path, "R")
    assert str(e).startswith(f"{path}:4:2: field 'spawn': the ") and "does not fit at the spawn" in str(e)
    assert "overlaps solid" in str(e) and "row 2" in str(e) and str(e).endswith("(got (24, 48))")


def test_spawn_with_the_head_outside_the_map():
    e = raises(simulate, "smooth", parse_level(".@.\n###\n", source="top.txt"), "R")
    assert str(e).startswith("top.txt:1:2: field 'spawn':") and "outside the 48 x 32 px map" in str(e)


def test_spawn_too_narrow_for_a_wide_hitbox():
    e = raises(simulate, "bitmask", parse_level("....\n#@.#\n#..#\n####\n", source="w.txt"), "R", Params(width=40))
    assert str(e).startswith("w.txt:2:2: field 'spawn': the 40 x 32 px hitbox") and "overlaps solid" in str(e)
