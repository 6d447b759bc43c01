"""Reversi (Othello rules, 8x8) on 64-bit masks: the board with the larger branching factor.

Square ``8 * row + column`` is bit ``8 * row + column`` (row 0 at the top, column 0 = file "a"). A state
is ``(discs of player 1 = black, discs of player 2 = white, player to move)``. When the player to move
has no legal play the turn passes automatically inside :meth:`Reversi.next_state` (so ``legal_plays``
is never empty in an unfinished game, as our search requires); the game ends when neither side can
move, and the side with more discs wins.

:meth:`Reversi.check_state` is the one validator of states from outside (see :mod:`.board` for where it
is called): a tuple of two Python ints within 64 bits and a player 1 or 2, no square held by both, the
four centre squares occupied (they start so and a disc is never removed), and the player to move able to
play unless neither side can (the turn passes automatically, so a side without a move is never to move
in an unfinished game). Disc counts say nothing about whose turn it is (passes, flips), so unlike the
other boards there is no parity check.
"""
from __future__ import annotations

import random
from collections.abc import Sequence

from article_kit.errors import InputError
from article_kit.mcts.board import TIE, Board, Unchecked, last_state

FULL = (1 << 64) - 1
NOT_A = 0xFEFEFEFEFEFEFEFE  # every square except column 0
NOT_H = 0x7F7F7F7F7F7F7F7F  # every square except column 7
CENTRE = (1 << 27) | (1 << 28) | (1 << 35) | (1 << 36)  # d4, e4, d5, e5: occupied from the start
# (shift, mask applied after the shift): east, west, south, north, and the four diagonals
_DIRECTIONS = ((1, NOT_A), (-1, NOT_H), (8, FULL), (-8, FULL), (9, NOT_A), (7, NOT_H), (-7, NOT_A), (-9, NOT_H))

RState = tuple[int, int, int]


def _shift(x: int, s: int, m: int) -> int:
    return ((x << s) if s > 0 else (x >> -s)) & m


def legal_mask(me: int, opp: int) -> int:
    """Squares where ``me`` may play: each outflanks at least one line of ``opp`` discs."""
    empty = FULL & ~(me | opp)
    moves = 0
    for s, m in _DIRECTIONS:
        x = _shift(me, s, m) & opp
        for _ in range(5):
            x |= _shift(x, s, m) & opp
        moves |= _shift(x, s, m) & empty
    return moves


def flips(me: int, opp: int, square: int) -> int:
    """Discs of ``opp`` turned over when ``me`` plays on ``square`` (0 if the play is illegal)."""
    start = 1 << square
    turned = 0
    for s, m in _DIRECTIONS:
        line = 0
        x = _shift(start, s, m)
        while x & opp:
            line |= x
            x = _shift(x, s, m)
        if x & me:
            turned |= line
    return turned


def _squares(mask: int) -> list[int]:
    out = []
    while mask:
        low = mask & -mask
        out.append(low.bit_length() - 1)
        mask ^= low
    return out


def _outcome(black: int, white: int) -> int:
    nb, nw = black.bit_count(), white.bit_count()
    return 1 if nb > nw else 2 if nw > nb else TIE


class Reversi(Board):
    """8x8 Reversi; plays are square numbers 0..63, player 1 (black) moves first."""

    name = "reversi"

    def start(self) -> RState:
        # d4 and e5 white, d5 and e4 black (rows from the top: row 3 = rank 4 when counted from white's side)
        return ((1 << 28) | (1 << 35), (1 << 27) | (1 << 36), 1)

    def check_state(self, state: object, field: str = "state") -> RState:
        """``state`` if it can arise by legal play as far as the module's docstring says, else an
        InputError naming ``field`` and saying what is wrong."""
        if not (type(state) is tuple and len(state) == 3 and all(type(v) is int for v in state)):
            raise InputError("a Reversi state is a tuple (discs of black, discs of white, player to move) of three "
                             "Python ints", field=field, value=state)
        black, white, player = state
        if not (0 <= black <= FULL and 0 <= white <= FULL):
            raise InputError("the discs of each side are a 64-bit mask, an int from 0 to 2**64 - 1", field=field,
                             value=state)
        if player not in (1, 2):
            raise InputError(f"there is no player {player}: the player to move is 1 (black) or 2 (white)",
                             field=field, value=state)
        if black & white:
            raise InputError(f"square(s) {_squares(black & white)} hold a black and a white disc", field=field,
                             value=state)
        if (black | white) & CENTRE != CENTRE:
            raise InputError(f"centre square(s) {_squares(CENTRE & ~(black | white))} are empty, but the four centre "
                             "squares are occupied from the start and discs are never removed", field=field, value=state)
        me, opp = (black, white) if player == 1 else (white, black)
        if not legal_mask(me, opp) and legal_mask(opp, me):
            raise InputError(f"player {player} has no legal play, so the turn has passed: player {3 - player} is to "
                             "move", field=field, value=state)
        return state

    def unchecked(self) -> Unchecked:
        """The five methods without :meth:`check_state` (what the searches call inside a playout)."""
        return Unchecked(self)

    def current_player(self, state: RState) -> int:
        return self.check_state(state)[2]

    def next_state(self, state: RState, play: int) -> RState:
        return self._next_state(self.check_state(state), play)

    def legal_plays(self, state_history: Sequence[RState]) -> list[int]:
        return self._legal_plays([last_state(self, state_history)])

    def winner(self, state_history: Sequence[RState]) -> int:
        return self._winner([last_state(self, state_history)])

    def _current_player(self, state: RState) -> int:
        return state[2]

    def _next_state(self, state: RState, play: int) -> RState:
        black, white, player = state
        me, opp = (black, white) if player == 1 else (white, black)
        turned = flips(me, opp, play) if type(play) is int and 0 <= play < 64 else 0
        if not turned or (me | opp) >> play & 1:
            raise InputError("not a legal Reversi play (an empty square 0..63 that outflanks)", field="play", value=play)
        me |= turned | (1 << play)
        opp &= ~turned
        # the opponent moves next unless they cannot, in which case the turn passes back
        nxt = 3 - player if legal_mask(opp, me) or not legal_mask(me, opp) else player
        return (me, opp, nxt) if player == 1 else (opp, me, nxt)

    def _legal_plays(self, state_history: Sequence[RState]) -> list[int]:
        black, white, player = state_history[-1]
        me, opp = (black, white) if player == 1 else (white, black)
        return _squares(legal_mask(me, opp))

    def _winner(self, state_history: Sequence[RState]) -> int:
        black, white, player = state_history[-1]
        me, opp = (black, white) if player == 1 else (white, black)
        if legal_mask(me, opp):
            return 0
        return _outcome(black, white)

    def rollout(self, state_history: Sequence[RState], rng: random.Random, max_moves: int) -> int:
        """Random playout on the bitboards, passing when a side cannot move (at most ``max_moves`` plies)."""
        black, white, player = state_history[-1]
        me, opp = (black, white) if player == 1 else (white, black)
        rand = rng.random
        for _ in range(max_moves):
            moves = legal_mask(me, opp)
            if not moves:
                if not legal_mask(opp, me):
                    return _outcome(me, opp) if player == 1 else _outcome(opp, me)
                me, opp, player = opp, me, 3 - player
                continue
            squares = _squares(moves)
            sq = squares[int(rand() * len(squares))]
            turned = flips(me, opp, sq)
            me, opp = opp & ~turned, me | turned | (1 << sq)
            player = 3 - player
        return 0

    def render(self, state: RState) -> str:
        black, white, _ = self.check_state(state)
        return "\n".join(
            "".join("X" if black >> (8 * r + c) & 1 else "O" if white >> (8 * r + c) & 1 else "." for c in range(8))
            for r in range(8)
        )
