"""Connect Four (7 columns x 6 rows) on bitboards, so random playouts are cheap.

Layout (the usual one for Connect Four engines): column ``c`` owns bits ``7c .. 7c+5`` from the bottom
up and bit ``7c+6`` is an always-empty guard, so shifting a stone by 1 (vertical), 7 (horizontal), 6 and
8 (diagonals) never wraps into a neighbouring column. A state is ``(stones of player 1, stones of
player 2)``; the player to move follows from the number of stones (player 1 starts).

:meth:`ConnectFour.check_state` is the one validator of states from outside (see :mod:`.board` for where
it is called): two Python ints >= 0, no bit outside the 42 cells (guard bits included), no stone on a
stone, every column filled from the bottom up (gravity), player 1 with as many stones as player 2 or one
more, at most one player with four in a row, and that player the last to move with a stone of that last
move in the four (so the game did not go on after it was won).
"""
from __future__ import annotations

import random
from collections.abc import Sequence

from article_kit.errors import InputError
from article_kit.mcts.board import TIE, Board, Unchecked, last_state

WIDTH, HEIGHT = 7, 6
H1 = HEIGHT + 1
BOTTOM = sum(1 << (c * H1) for c in range(WIDTH))
BOARD = BOTTOM * ((1 << HEIGHT) - 1)
TOPS = tuple(1 << (c * H1 + HEIGHT - 1) for c in range(WIDTH))
CELLS = WIDTH * HEIGHT
_COLUMNS = tuple(((1 << H1) - 1) << (c * H1) for c in range(WIDTH)) + (0,)  # + an eighth, empty "column"
_COLUMN_OF_BYTE = bytes(x % WIDTH if x < 252 else WIDTH for x in range(256))  # 252 = 36 * 7; 7: draw again

C4State = tuple[int, int]
assert H1 == 7  # the literal shifts in has_four, winning_cells and spread assume this layout


def has_four(stones: int) -> bool:
    """True if ``stones`` contain four in a row in any direction (shifts 1, 7, 6, 8 as in winning_cells)."""
    m = stones & (stones >> 1)
    if m & (m >> 2):
        return True
    m = stones & (stones >> 7)
    if m & (m >> 14):
        return True
    m = stones & (stones >> 6)
    if m & (m >> 12):
        return True
    m = stones & (stones >> 8)
    return bool(m & (m >> 16))


def winning_cells(stones: int, mask: int) -> int:
    """Empty cells (bitmask) that would complete a four for the owner of ``stones``.

    For each direction ``d`` a cell wins if the three cells on one side of it, or two on one side and
    one on the other, are the owner's (the vertical direction needs only the three below). The shifts
    are written as literals (1 vertical, 7 horizontal, 6 and 8 diagonal: ``H1 = 7``) so Python folds them.
    """
    r = (stones << 1) & (stones << 2) & (stones << 3)
    p = (stones << 7) & (stones << 14)
    r |= p & ((stones << 21) | (stones >> 7))
    p = (stones >> 7) & (stones >> 14)
    r |= p & ((stones << 7) | (stones >> 21))
    p = (stones << 6) & (stones << 12)
    r |= p & ((stones << 18) | (stones >> 6))
    p = (stones >> 6) & (stones >> 12)
    r |= p & ((stones << 6) | (stones >> 18))
    p = (stones << 8) & (stones << 16)
    r |= p & ((stones << 24) | (stones >> 8))
    p = (stones >> 8) & (stones >> 16)
    r |= p & ((stones << 8) | (stones >> 24))
    return r & BOARD & ~mask


def _lines_through(cell: int) -> tuple[int, ...]:
    """Bitmasks of the four-cell lines (vertical, horizontal, both diagonals) that contain ``cell``."""
    col, row = divmod(cell, H1)
    lines = []
    for dc, dr in ((0, 1), (1, 0), (1, 1), (1, -1)):
        for back in range(4):
            cells = [(col + (i - back) * dc, row + (i - back) * dr) for i in range(4)]
            if all(0 <= c < WIDTH and 0 <= r < HEIGHT for c, r in cells):
                lines.append(sum(1 << (c * H1 + r) for c, r in cells))
    return tuple(lines)


LINES_THROUGH: tuple[tuple[int, ...], ...] = tuple(
    _lines_through(i) if i % H1 < HEIGHT else () for i in range(WIDTH * H1)
)
"""For each bit index, the winning lines through that cell (3 to 13; none for guard bits). A new stone can
only complete one of these, so testing them is cheaper than :func:`has_four` on the whole board."""

def _spread_table() -> tuple[int, ...]:
    """Build :data:`SPREAD`: every maximal line of length >= 4 in each direction gets consecutive bits,
    followed by a zero bit; the board's own columns (7 bits with the guard) are the first lane."""
    table = [1 << i if i % H1 < HEIGHT else 0 for i in range(WIDTH * H1)]
    offset = WIDTH * H1
    for dc, dr in ((1, 0), (1, 1), (1, -1)):  # rows, up-right and down-right diagonals
        starts = [(c, r) for c in range(WIDTH) for r in range(HEIGHT)
                  if not (0 <= c - dc < WIDTH and 0 <= r - dr < HEIGHT)]
        for c, r in sorted(starts, key=lambda cr: (cr[1], cr[0]) if dr >= 0 else (-cr[1], cr[0])):
            line = []
            while 0 <= c < WIDTH and 0 <= r < HEIGHT:
                line.append(c * H1 + r)
                c, r = c + dc, r + dr
            if len(line) >= 4:
                for k, cell in enumerate(line):
                    table[cell] |= 1 << (offset + k)
                offset += len(line) + 1
    return tuple(table)


SPREAD: tuple[int, ...] = _spread_table()
"""Each cell of the bitboard spread into one 168-bit integer with four lanes, one per direction, where
every line of the board (column, row, diagonal) is a run of consecutive bits with a zero after it. A
player's stones in this layout hold four in a row, in any direction, exactly when ``x & (x >> 1)``
has two set bits two apart: one shift-and test instead of four, which is what makes playouts cheap."""


_SPREAD_OF_COLUMN = tuple(
    tuple(sum(SPREAD[c * H1 + r] for r in range(HEIGHT) if v >> r & 1) for v in range(1 << HEIGHT))
    for c in range(WIDTH)
)
"""``_SPREAD_OF_COLUMN[c][v]``: the stones ``v`` (6 bits, bottom up) of column ``c`` in the layout of :data:`SPREAD`."""


def spread(stones: int) -> int:
    """``stones`` (a bitboard) in the four-lane layout of :data:`SPREAD`: one table lookup per column."""
    t0, t1, t2, t3, t4, t5, t6 = _SPREAD_OF_COLUMN
    return (t0[stones & 63] | t1[stones >> 7 & 63] | t2[stones >> 14 & 63] | t3[stones >> 21 & 63]
            | t4[stones >> 28 & 63] | t5[stones >> 35 & 63] | t6[stones >> 42 & 63])


_SPREAD_BY_TOP = (0,) + SPREAD  # indexed by 1 + bit index, as the rollout's column tops are; 0 for guards

_ROLLOUT_BLOCKS = 8 * CELLS
"""Most blocks of 48 random bytes one rollout may draw. A valid position has a free cell whenever the
playout goes on, so each byte places a stone with probability at least 36/256: needing more than 336
blocks (16,128 bytes) for at most 42 stones does not happen (the chance is below 1e-1000), while a state
whose columns are all full before its stone count says so (one that slipped past the checks) would
otherwise draw forever."""

_TOP_ROW = sum(TOPS)
_LEGAL: dict[int, tuple[int, ...]] = {
    full: tuple(c for c in range(WIDTH) if not full & TOPS[c])
    for full in (sum(TOPS[c] for c in range(WIDTH) if k >> c & 1) for k in range(1 << WIDTH))
}
"""The non-full columns, by the set of top cells already taken (``mask & _TOP_ROW``)."""


class ConnectFour(Board):
    """7x6 Connect Four; plays are column numbers 0..6, player 1 moves first."""

    name = "connect_four"

    def start(self) -> C4State:
        return (0, 0)

    def check_state(self, state: object, field: str = "state") -> C4State:
        """``state`` if it can arise by legal play (see the module's docstring), else an InputError naming
        ``field`` and saying what is wrong."""
        if not (type(state) is tuple and len(state) == 2 and all(_is_bitboard(v) for v in state)):
            raise InputError("a Connect Four state is a tuple (stones of player 1, stones of player 2) of two "
                             "Python ints >= 0 (bitboards)", field=field, value=state)
        a, b = state
        mask = a | b
        if mask & ~BOARD:
            raise InputError(f"bit(s) {_bits(mask & ~BOARD)} lie outside the 7x6 board (column c owns bits 7c to "
                             "7c+5; bit 7c+6 is its always-empty guard)", field=field, value=state)
        if a & b:
            raise InputError(f"both players have a stone on bit(s) {_bits(a & b)}", field=field, value=state)
        floating = (mask + BOTTOM) & mask
        if floating:
            raise InputError(f"a stone floats in column {(floating.bit_length() - 1) // H1}: stones fill a column "
                             "from the bottom up", field=field, value=state)
        _check_turns(a, b, field, state)
        return state

    def unchecked(self) -> Unchecked:
        """The five methods without :meth:`check_state` (what the searches call inside a playout)."""
        return Unchecked(self)

    def current_player(self, state: C4State) -> int:
        return self._current_player(self.check_state(state))

    def next_state(self, state: C4State, play: int) -> C4State:
        """The state after ``play``; a finished game, like a full column, has no legal play."""
        if self._winner([self.check_state(state)]):
            raise InputError("not a legal Connect Four play: the game is over", field="play", value=play)
        return self._next_state(state, play)

    def legal_plays(self, state_history: Sequence[C4State]) -> list[int]:
        return self._legal_plays([last_state(self, state_history)])

    def winner(self, state_history: Sequence[C4State]) -> int:
        return self._winner([last_state(self, state_history)])

    def _current_player(self, state: C4State) -> int:
        return 1 + ((state[0] | state[1]).bit_count() & 1)

    def _next_state(self, state: C4State, play: int) -> C4State:
        a, b = state
        mask = a | b
        if type(play) is not int or not 0 <= play < WIDTH or mask & TOPS[play]:
            raise InputError("not a legal Connect Four play (a non-full column 0..6)", field="play", value=play)
        stone = (mask + (1 << play * H1)) & ~mask & BOARD
        if mask.bit_count() & 1:
            return (a, b | stone)
        return (a | stone, b)

    def _legal_plays(self, state_history: Sequence[C4State]) -> list[int]:
        if self._winner(state_history):
            return []
        mask = state_history[-1][0] | state_history[-1][1]
        return list(_LEGAL[mask & _TOP_ROW])

    def _winner(self, state_history: Sequence[C4State]) -> int:
        a, b = state_history[-1]
        if has_four(a):
            return 1
        if has_four(b):
            return 2
        return TIE if (a | b).bit_count() == CELLS else 0

    def position_info(self, state_history: Sequence[C4State]) -> tuple[int, Sequence[int], int | None]:
        """Winner, legal columns and a winning column in one pass (states must come from legal play:
        only the player who moved last is checked for a four)."""
        a, b = state_history[-1]
        mask = a | b
        n = mask.bit_count()
        if n & 1:
            if has_four(a):
                return 1, [], None
            mine = b
        else:
            if n and has_four(b):
                return 2, [], None
            mine = a
        if n == CELLS:
            return TIE, [], None
        hits = winning_cells(mine, mask) & (mask + BOTTOM)
        return 0, _LEGAL[mask & _TOP_ROW], ((hits & -hits).bit_length() - 1) // H1 if hits else None

    def expand(self, state_history: Sequence[C4State],
               play: int) -> tuple[C4State, int, int, Sequence[int], int | None]:
        """:meth:`Board.expand` on the bitboards: the state after the legal column ``play``, the player to
        move, the winner (only the new stone can have made a four), the legal columns and a winning column."""
        a, b = state_history[-1]
        mask = a | b
        stone = (mask + (1 << play * H1)) & ~mask
        mask |= stone
        n = mask.bit_count()
        if n & 1:  # the n-th stone is player 1's when n is odd
            a |= stone
            mover, mine, to_move = a, b, 2
        else:
            b |= stone
            mover, mine, to_move = b, a, 1
        if n > 6:
            for line in LINES_THROUGH[stone.bit_length() - 1]:
                if mover & line == line:
                    return (a, b), to_move, 3 - to_move, (), None
        if n == CELLS:
            return (a, b), to_move, TIE, (), None
        if n < 6:  # the player to move has fewer than three stones: no winning column yet
            return (a, b), to_move, 0, _LEGAL[mask & _TOP_ROW], None
        hits = winning_cells(mine, mask) & (mask + BOTTOM)
        return (a, b), to_move, 0, _LEGAL[mask & _TOP_ROW], ((hits & -hits).bit_length() - 1) // H1 if hits else None

    def rollout(self, state_history: Sequence[C4State], rng: random.Random, max_moves: int) -> int:
        """Uniformly random playout on the bitboards; returns the winner (TIE, or 0 if cut off).

        Random bytes are drawn 48 at a time and translated to columns: a byte below 252 names column
        ``byte % 7`` (uniform), and a draw is skipped if its byte is 252 or more or its column is full,
        which is the same as drawing uniformly among the non-full columns. Both players' stones are kept
        in the four-lane layout of :data:`SPREAD`, so a stone is one OR and the test for four in a row in
        any direction is one shift-and test. The state is not checked (see :mod:`.board`), but the playout
        is bounded: after :data:`_ROLLOUT_BLOCKS` blocks of random bytes it is an InputError.
        """
        a, b = state_history[-1]
        mask = a | b
        n = mask.bit_count()
        pa, pb = spread(a), spread(b)
        for player, x in ((1, pa), (2, pb)):
            m = x & (x >> 1)
            if m & (m >> 2):
                return player
        end = min(CELLS, n + max_moves)
        if n >= end:
            return TIE if n == CELLS else 0
        mover, other = (pb, pa) if n & 1 else (pa, pb)
        # tops[c] is 1 + the bit index of column c's lowest empty cell (its guard bit when full), as the
        # bit length of that column's share of mask + BOTTOM; the eighth "column" is always 0, i.e. full
        tops = list(map(int.bit_length, map((mask + BOTTOM).__and__, _COLUMNS)))
        cell, columns, draw = _SPREAD_BY_TOP, _COLUMN_OF_BYTE, rng.randbytes
        for _ in range(_ROLLOUT_BLOCKS):
            for c in draw(48).translate(columns):
                t = tops[c]
                stone = cell[t]
                if not stone:  # a full column (t is 1 + its guard bit) or no column (t is 0)
                    continue
                tops[c] = t + 1
                mover |= stone
                n += 1
                m = mover & (mover >> 1)
                if m & (m >> 2):
                    return 2 - (n & 1)  # the n-th stone is player 1's when n is odd
                if n == end:
                    return TIE if n == CELLS else 0
                mover, other = other, mover
        raise InputError(f"the random playout found no free cell for {_ROLLOUT_BLOCKS * 48} random columns: not a "
                         "position reached by legal play (use check_state)", field="state_history[-1]",
                         value=state_history[-1])

    def render(self, state: C4State) -> str:
        a, b = self.check_state(state)
        rows = []
        for r in range(HEIGHT - 1, -1, -1):
            row = ""
            for c in range(WIDTH):
                bit = 1 << (c * H1 + r)
                row += "X" if a & bit else "O" if b & bit else "."
            rows.append(row)
        return "\n".join(rows)

    def from_plays(self, plays: Sequence[int]) -> C4State:
        """The state after playing the given columns from the empty board (e.g. ``[3, 3, 4]``)."""
        if not isinstance(plays, (list, tuple, range)):
            raise InputError("plays must be a list of column numbers 0..6", field="plays", value=plays)
        state = self.start()
        for play in plays:
            if self._winner([state]):
                raise InputError("the game is already over", field="plays", value=list(plays))
            state = self._next_state(state, play)
        return state


def _is_bitboard(value: object) -> bool:
    return type(value) is int and value >= 0


def _bits(mask: int) -> list[int]:
    """The indices of the set bits of ``mask`` (for error messages)."""
    return [i for i in range(mask.bit_length()) if mask >> i & 1]


def _check_turns(a: int, b: int, field: str, state: C4State) -> None:
    """Alternating play from player 1: the stone counts, and a four only for the last mover, made by a
    stone that is on top of its column (their last stone; else the game went on after the win)."""
    na, nb = a.bit_count(), b.bit_count()
    if na - nb not in (0, 1):
        raise InputError(f"player 1 has {na} stones and player 2 has {nb}: player 1 moves first and the players "
                         "alternate, so player 1 has as many stones as player 2 or one more", field=field, value=state)
    fours = [p for p, stones in ((1, a), (2, b)) if has_four(stones)]
    if len(fours) == 2:
        raise InputError("both players have four in a row: the game ends at the first", field=field, value=state)
    if not fours:
        return
    winner, stones = (1, a) if fours == [1] else (2, b)
    last = 1 if na > nb else 2
    mask = a | b
    tops = stones & ~(mask >> 1)  # the winner's stones with no stone above them
    if winner != last or not any(not has_four(stones & ~(1 << i)) for i in _bits(tops)):
        raise InputError(f"player {winner} has four in a row but the game went on after it", field=field,
                         value=state)
