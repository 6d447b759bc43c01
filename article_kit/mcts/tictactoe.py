"""Tic-tac-toe on two 9-bit masks: the article's first example of a perfect-information game.

:meth:`TicTacToe.check_state` is the one validator of states from outside (see :mod:`.board` for where it
is called): a tuple of two Python ints within 9 bits and a player 1 or 2, no cell taken twice, X with as
many marks as O or one more and the player to move the one those counts give, at most one side with a
line, and that side the last to move with a mark of that last move in every line (so the game did not go
on after it was won).
"""
from __future__ import annotations

import random
from collections.abc import Sequence

from article_kit.errors import InputError
from article_kit.mcts.board import TIE, Board, Unchecked, last_state

LINES: tuple[int, ...] = tuple(
    sum(1 << i for i in cells)
    for cells in (
        (0, 1, 2), (3, 4, 5), (6, 7, 8),  # rows
        (0, 3, 6), (1, 4, 7), (2, 5, 8),  # columns
        (0, 4, 8), (2, 4, 6),  # diagonals
    )
)
FULL = 0x1FF

TTTState = tuple[int, int, int]
"""``(cells of X, cells of O, player to move)``; cell ``3 * row + column`` is bit ``3 * row + column``."""


def _has_line(cells: int) -> bool:
    for line in LINES:
        if cells & line == line:
            return True
    return False


class TicTacToe(Board):
    """3x3 tic-tac-toe. Player 1 is X and moves first; plays are cell numbers 0..8 (row-major)."""

    name = "tictactoe"

    def start(self) -> TTTState:
        return (0, 0, 1)

    def check_state(self, state: object, field: str = "state") -> TTTState:
        """``state`` if it can arise by legal play (see the module's docstring), else an InputError naming
        ``field`` and saying what is wrong."""
        if not (type(state) is tuple and len(state) == 3 and all(type(v) is int for v in state)):
            raise InputError("a tic-tac-toe state is a tuple (cells of X, cells of O, player to move) of three "
                             "Python ints", field=field, value=state)
        x, o, player = state
        if not (0 <= x <= FULL and 0 <= o <= FULL):
            raise InputError("the cells of X and of O are 9-bit masks, ints from 0 to 511", field=field, value=state)
        if player not in (1, 2):
            raise InputError(f"there is no player {player}: the player to move is 1 (X) or 2 (O)", field=field,
                             value=state)
        if x & o:
            raise InputError(f"cell(s) {_cells(x & o)} hold both an X and an O", field=field, value=state)
        nx, no = x.bit_count(), o.bit_count()
        if nx - no not in (0, 1):
            raise InputError(f"X has {nx} marks and O has {no}: X moves first and the players alternate, so X has as "
                             "many marks as O or one more", field=field, value=state)
        if player != (1 if nx == no else 2):
            raise InputError(f"player {player} cannot be to move after {nx} X and {no} O: it is player "
                             f"{3 - player}'s turn", field=field, value=state)
        _check_lines(x, o, field, state)
        return state

    def unchecked(self) -> Unchecked:
        """The five methods without :meth:`check_state` (what the searches call inside a playout)."""
        return Unchecked(self)

    def current_player(self, state: TTTState) -> int:
        return self.check_state(state)[2]

    def next_state(self, state: TTTState, play: int) -> TTTState:
        """The state after ``play``; a finished game, like a taken cell, has no legal play."""
        if self._winner([self.check_state(state)]):
            raise InputError("not a legal tic-tac-toe play: the game is over", field="play", value=play)
        return self._next_state(state, play)

    def legal_plays(self, state_history: Sequence[TTTState]) -> list[int]:
        return self._legal_plays([last_state(self, state_history)])

    def winner(self, state_history: Sequence[TTTState]) -> int:
        return self._winner([last_state(self, state_history)])

    def _current_player(self, state: TTTState) -> int:
        return state[2]

    def _next_state(self, state: TTTState, play: int) -> TTTState:
        x, o, player = state
        if type(play) is not int or not 0 <= play < 9 or (x | o) >> play & 1:
            raise InputError("not a legal tic-tac-toe play (an empty cell 0..8)", field="play", value=play)
        if player == 1:
            return (x | 1 << play, o, 2)
        return (x, o | 1 << play, 1)

    def _legal_plays(self, state_history: Sequence[TTTState]) -> list[int]:
        if self._winner(state_history):
            return []
        x, o, _ = state_history[-1]
        taken = x | o
        return [i for i in range(9) if not taken >> i & 1]

    def _winner(self, state_history: Sequence[TTTState]) -> int:
        x, o, _ = state_history[-1]
        if _has_line(x):
            return 1
        if _has_line(o):
            return 2
        return TIE if x | o == FULL else 0

    def position_info(self, state_history: Sequence[TTTState]) -> tuple[int, list[int], int | None]:
        """Winner, empty cells, and a cell completing a line for the player to move (if any)."""
        outcome = self._winner(state_history)
        if outcome:
            return outcome, [], None
        x, o, player = state_history[-1]
        mine, empty = (x, o)[player - 1], FULL & ~(x | o)
        legal = [i for i in range(9) if empty >> i & 1]
        for line in LINES:
            gap = line & ~mine
            if gap & empty == gap and gap.bit_count() == 1:
                return 0, legal, gap.bit_length() - 1
        return 0, legal, None

    def rollout(self, state_history: Sequence[TTTState], rng: random.Random, max_moves: int) -> int:
        """Random playout: a random order of the empty cells is a uniformly random sequence of plays (at
        most 9 plies, whatever the state)."""
        outcome = self._winner(state_history)
        if outcome:
            return outcome
        x, o, player = state_history[-1]
        taken = x | o
        cells = [i for i in range(9) if not taken >> i & 1]
        rng.shuffle(cells)
        boards = [x, o]
        side = player - 1
        for n, cell in enumerate(cells):
            if n >= max_moves:
                return 0
            boards[side] |= 1 << cell
            if _has_line(boards[side]):
                return side + 1
            side ^= 1
        return TIE

    def render(self, state: TTTState) -> str:
        x, o, _ = self.check_state(state)
        marks = ["X" if x >> i & 1 else "O" if o >> i & 1 else "." for i in range(9)]
        return "\n".join("".join(marks[r * 3 : r * 3 + 3]) for r in range(3))

    def from_text(self, text: str) -> TTTState:
        """Parse three rows of ``X``/``O``/``.`` (whitespace ignored); the player to move follows from the counts."""
        if not isinstance(text, str):
            raise InputError("a tic-tac-toe position is text: three rows of 'X', 'O' or '.'", field="text", value=text)
        cells = "".join(text.split())
        if len(cells) != 9 or set(cells) - set("XO."):
            raise InputError("a tic-tac-toe position is 9 cells of 'X', 'O' or '.'", field="text", value=text)
        x = sum(1 << i for i, c in enumerate(cells) if c == "X")
        o = sum(1 << i for i, c in enumerate(cells) if c == "O")
        nx, no = x.bit_count(), o.bit_count()
        if nx - no not in (0, 1):
            raise InputError("X moves first, so X has as many marks as O or one more", field="text", value=text)
        try:
            return self.check_state((x, o, 1 if nx == no else 2), "text")
        except InputError as exc:
            raise InputError(exc.reason, field="text", value=text) from None


def _cells(mask: int) -> list[int]:
    return [i for i in range(9) if mask >> i & 1]


def _check_lines(x: int, o: int, field: str, state: TTTState) -> None:
    """At most one side has a line, the side that moved last, and one of its marks lies in all its lines
    (that mark was the last play; a line without it means the game went on after a win)."""
    if _has_line(x) and _has_line(o):
        raise InputError("both X and O have a line: the game ends at the first", field=field, value=state)
    for mark, mine, last in (("X", x, x.bit_count() > o.bit_count()), ("O", o, x.bit_count() == o.bit_count())):
        if _has_line(mine) and not (last and any(not _has_line(mine & ~(1 << i)) for i in _cells(mine))):
            raise InputError(f"{mark} has a line but the game went on after it", field=field, value=state)
