"""The rerun recording of a search: the root moves' statistics as playouts accumulate, and the
principal variation on the board.

Timeline ``playouts`` (a sequence: one step per sample, every 50 playouts of a 5,000-playout search
from the empty Connect Four board). Entities:

- ``root/visits/column_<c>`` and ``root/win_rate/column_<c>``: scalar series per root move (the
  article's ``plays`` and win percentage, draws counting half);
- ``board/grid`` (static): the 7x6 cells; ``board/pv``: the stones of the principal variation, labelled
  with their order, X blue and O orange;
- ``log``: the principal variation as text at every sample.

``board`` carries a static ``Transform3D`` that flips y, so the 2D view shows row 0 at the bottom
(rerun's 2D views point y down). The blueprint (:func:`layout`) puts the two series plots on the
left, the board and the log on the right.
"""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from article_kit import recording
from article_kit.export import register_recording
from article_kit.mcts.connect_four import HEIGHT, WIDTH, ConnectFour
from article_kit.mcts.experiments import RootHistory, root_history

if TYPE_CHECKING:
    import rerun.blueprint as rrb

VISITS_VIEW = "Visits of each root move (the article's plays)"
WIN_RATE_VIEW = "Win rate of each root move (draws count half)"
BOARD_VIEW = "Principal variation on the board (X blue, O orange, in order)"
LOG_VIEW = "Principal variation"

PLAYER_RGB = {1: (0, 114, 178), 2: (230, 159, 0)}
COLUMN_RGB = [(0, 114, 178), (230, 159, 0), (0, 158, 115), (213, 94, 0), (204, 121, 167), (86, 180, 233),
              (153, 153, 153)]


def pv_stones(line: tuple[int, ...]) -> tuple[np.ndarray, list[int]]:
    """Cell centres (x = column, y = row from the bottom) of the stones a line of plays drops from the
    empty board, and the player of each."""
    heights = [0] * WIDTH
    cells, players = [], []
    for k, column in enumerate(line):
        cells.append((column, heights[column]))
        players.append(1 + k % 2)
        heights[column] += 1
    return np.array(cells, dtype=float).reshape(-1, 2), players


def layout() -> rrb.Blueprint:
    """The search recording's layout: visits and win rates on the left, board and log on the right."""
    import rerun.blueprint as rrb

    return recording.blueprint(rrb.Horizontal(
        rrb.Vertical(rrb.TimeSeriesView(origin="/root/visits", name=VISITS_VIEW),
                     rrb.TimeSeriesView(origin="/root/win_rate", name=WIN_RATE_VIEW,
                                        axis_y=rrb.ScalarAxis(range=(0.0, 1.0)))),
        rrb.Vertical(rrb.Spatial2DView(origin="/", contents="/board/**", name=BOARD_VIEW,
                                       visual_bounds=rrb.VisualBounds2D(x_range=[-0.6, WIDTH - 0.4],
                                                                        y_range=[-HEIGHT + 0.4, 0.6])),
                     rrb.TextLogView(origin="/log", name=LOG_VIEW), row_shares=[3, 1]),
        column_shares=[3, 2]), timeline="playouts", fps=10)


def log_history(rec, history: RootHistory) -> None:
    """Log a :class:`RootHistory` (from the empty Connect Four board) into an open recording ``rec``."""
    import rerun as rr

    for j, play in enumerate(history.plays):
        rgb = COLUMN_RGB[j % len(COLUMN_RGB)]
        rec.log(f"root/visits/column_{play}", rr.SeriesLines(colors=[rgb], names=[f"column {play}"]), static=True)
        rec.log(f"root/win_rate/column_{play}", rr.SeriesLines(colors=[rgb], names=[f"column {play}"]), static=True)
    rec.log("board", rr.Transform3D(scale=[1.0, -1.0, 1.0]), static=True)
    centres = [(c, r) for c in range(WIDTH) for r in range(HEIGHT)]
    rec.log("board/grid", rr.Boxes2D(centers=centres, half_sizes=[(0.5, 0.5)] * len(centres),
                                     colors=[(200, 200, 200)] * len(centres)), static=True)
    for i, n in enumerate(history.playouts):
        rec.set_time("playouts", sequence=int(n))
        for j, play in enumerate(history.plays):
            rec.log(f"root/visits/column_{play}", rr.Scalars(float(history.visits[i, j])))
            rate = history.win_rate[i, j]
            if np.isfinite(rate):
                rec.log(f"root/win_rate/column_{play}", rr.Scalars(float(rate)))
        line = history.principal_variation[i]
        cells, players = pv_stones(line)
        rec.log("board/pv", rr.Points2D(cells, radii=0.4, colors=[PLAYER_RGB[p] for p in players],
                                        labels=[str(k + 1) for k in range(len(line))]))
        rec.log("log", rr.TextLog(f"after {int(n)} playouts: principal variation (columns) "
                                  f"{' '.join(map(str, line))}", level="INFO"))


@register_recording("mcts", "mcts_search",
                    caption="A 5,000-playout search from the empty Connect Four board: visits and win rates "
                            "of the seven root moves as playouts accumulate, and the principal variation.")
def record_search(path: Path, playouts: int = 5000, every: int = 50, seed: int = 1) -> Path:
    """Write the search recording to ``path`` (an ``.rrd`` file) and return the path."""
    board = ConnectFour()
    history = root_history(board, board.start(), playouts, every, seed)
    with recording.open_recording(path, "article_kit/mcts_search", layout()) as rec:
        log_history(rec, history)
    return path
