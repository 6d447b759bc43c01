"""Where "The Guide To Implementing 2D Platformers" is wrong, vague or decided by us, as one table.

Each entry names the article's words (quoted short), what holds instead, and the test that shows it.
Kinds: ``misprint``, ``bug in a listing`` (the article's code or step list does not do what it says),
``ambiguity`` (the text allows readings that behave differently), ``design choice`` (ours, where the
article leaves the decision open). :data:`BEYOND` lists what the package adds beyond the article.
"""
from __future__ import annotations

from article_kit.display import TableOutput, table

KINDS = ("misprint", "bug in a listing", "ambiguity", "design choice")

#: (kind, topic, the article says, what holds / what we do, evidence)
ERRATA: list[tuple[str, str, str, str, str]] = [
    ("misprint", "Names", "\"Toki Toki\" (twice, beside \"Toki Tori\")", "The game is Toki Tori.",
     "the article's own second spelling"),
    ("misprint", "Type 2's basic sweep", "assuming \"no slopes and only one-way platforms\"", "Read: no slopes "
     "and no one-way platforms. The five steps that follow have no one-way rule; the one-way section then "
     "says how the algorithm changes for them.", "the article's one-way section; SmoothSim._sweep_down"),
    ("bug in a listing", "Weighted averaging, as C++", "the blend is written as a declaration, vector2f curSpeed = ..., whose right side reads curSpeed",
     "As a declaration, the curSpeed on the right is the new, uninitialised variable (in C++ a name is in "
     "scope from the end of its declarator, before its initialiser). It must assign to the existing speed.",
     "C++ standard, [basic.scope.pdecl]; feel.accelerate_average"),
    ("bug in a listing", "Slope heights", "4:1 tiles {0, 3} {4, 7} {8, 11} {12, 15}, 2:1 {0, 7} {8, 15}, "
     "interpolated with t = (centerX - tileX) / tileSize",
     "Those are floor rows of the first and last pixel column; as edge heights they leave a 1-px step at every "
     "joint, and t never reaches 1. We store edge heights {0, 4} ... {8, 16} and take t at the pixel centre.",
     "test_platformer_level, Figure 2.1"),
    ("bug in a listing", "Weighted averaging", "curSpeed = a * targetSpeed + (1-a) * curSpeed; snap to 0 "
     "below a threshold", "The blend never reaches a non-zero target; we also snap to the target within the "
     "threshold (96 px/s is reached after 18 frames with a = 0.2).", "test_platformer_feel, test_platformer_explore"),
    ("bug in a listing", "Talbot's 3-px lift", "raise the box \"by 3 pixels\" before the scan ahead",
     "A box raised by a fixed 3 px cannot walk through a corridor less than 3 px taller than itself, "
     "nor enter one from open ground (the raised box hits the corridor's ceiling ahead). We lift by at most "
     "the room above the head and, when the raised box is stopped, rescan with 0-2 px: corridors 32-34 px "
     "tall (hitbox 32 px) are entered; 31 px stays closed.", "test_enters_a_low_corridor_from_open_ground"),
    ("ambiguity", "One-way pixels", "one-way platforms in a bitmask \"dealt in the exact same way as for "
     "tiled\"", "A one-way region several pixels thick catches the feet of a character that jumped half way "
     "into it; only the top pixel of each one-way run acts as the surface.", "test_platformer_bitmask"),
    ("ambiguity", "Fixed point", "fixed point is \"less precise than float\"", "Only near the origin: 8 "
     "fractional bits (1/256 px) match a 32-bit float's spacing at x = 2^15 = 32768 px and beat it beyond; a "
     "float32 position at 2^24 px cannot move at 37 px/s at all.", "test_float_sums_of_37_60_depend_on_where"
     "_they_start, test_fixed_point_beats_float32_beyond_2_15"),
    ("ambiguity", "Remainder", "move by the \"integer part\" of delta plus remainder", "For a negative "
     "move the integer part can be truncated (-0.6 -> 0, remainder -0.6) or floored (-1, remainder 0.4); "
     "both keep every fraction. We truncate, so the remainder carries the move's sign.",
     "test_remainder_integrator_never_loses_sub_pixel_movement"),
    ("ambiguity", "Multiple jumps", "a counter that \"decreases when you're on the ground\"", "Decreasing "
     "one per frame on the ground would give back jumps one at a time; we reset it on landing and count the "
     "ground jump as spent once the grace frames after walking off a ledge are over.", "test_platformer_feel"),
    ("design choice", "Gravity", "accelerate each axis toward its target (yTargetSpeed = terminal speed) "
     "\"using either weighted averaging or adding acceleration\"", "Averaging on the vertical axis would make "
     "falls approach terminal speed exponentially, with no parabolic arc; gravity always adds.",
     "Params docstring, Figure 2.3"),
    ("design choice", "Downhill in a bitmask", "let gravity pull the character down slopes", "At walking speed "
     "that is a string of tiny falls; a grounded character follows the floor down by up to 3 px.",
     "test_slope_up_and_down_stays_on_the_ground"),
    ("design choice", "Feet beside a ramp", "the slope under the centre wins over its row, the character "
     "\"sinking\" into the solid tile next to it", "No frame ends with the box inside a solid tile: the floor "
     "of the feet's row is the higher of the ramp under the centre and any solid tile under the box, and a step "
     "that would sink the centre below a ramp lifts the box onto it.",
     "test_smooth_stays_out_of_the_solid_beside_the_ramp_top; SmoothSim._row_floor"),
    ("design choice", "Tapered feet", "body polygons \"tapered to avoid getting caught\"", "A flat foot as wide "
     "as the hitbox still catches a polygon vertex at the top of a ramp; the feet are a wheel no wider than the "
     "hitbox and each straight ramp is one polygon.", "test_platformer_vector"),
]

#: What the package adds beyond the article.
BEYOND: list[tuple[str, str]] = [
    ("Property tests", "hypothesis over random levels, inputs and speeds up to 4000 px/s: types 1-3 never end a "
                       "frame overlapping a solid tile or pixel; type 4 stays within the engine's contact slop."),
    ("Summed-area tables", "type 3's scans cost four look-ups per rectangle instead of a loop over pixels."),
    ("Stepping API and game", "Run steps one frame per call; simulate() is a loop over it; the pygame window "
                              "steps the same Run, and a session replays exactly."),
    ("Benchmark", "benchmarks/bench_platformer.py: frames simulated per second per type."),
]


def errata_table() -> TableOutput:
    """The errata as one table, grouped by kind; the article's words are marked where they are wrong."""
    rows = sorted(ERRATA, key=lambda e: KINDS.index(e[0]))
    marked = [(i, 2) for i, e in enumerate(rows) if e[0] in ("misprint", "bug in a listing")]
    return table(["kind", "topic", "the article says", "what holds / what we do", "evidence"], rows,
                 caption="Errata of chapter 2", marked=marked,
                 notes="Marked: the article's words are wrong as printed. Ambiguities allow readings that "
                       "behave differently; design choices are ours where the article leaves the decision open.")


def beyond_table() -> TableOutput:
    return table(["addition", "what it does"], BEYOND, caption="Beyond the article")
