"""The MCTS article's errata as data: what the article says, what is wrong with it, what we do instead.

Four kinds, in this order: misprints in the text, bugs in the listings, ambiguities that the article
leaves open, and our design choices where the article's choice is defensible but not ours. What the
package does beyond the article is listed separately in :data:`BEYOND`. Each numeric claim below has a
test (named in ``evidence``).
"""
from __future__ import annotations

from dataclasses import dataclass

KINDS = ("misprint", "bug in a listing", "ambiguity", "design choice")


@dataclass(frozen=True)
class Erratum:
    kind: str
    article: str  # the article's words (quoted short) or the listing line at issue
    problem: str  # what is wrong, with the evidence
    ours: str  # what the package does


ERRATA: tuple[Erratum, ...] = (
    Erratum("misprint", "\"UCT works by doing many multi-phase payouts\"; \"a number of payouts have already "
            "been run\"", "payouts (slot machines) for playouts (simulated games), twice",
            "the notebook says playouts"),
    Erratum("misprint", "\"you regret the difference ... grows only as O(ln n)\"", "the sentence has lost its subject: it is the regret, that difference, which grows "
            "as O(ln n)", "Figure 4.1 measures the regret itself"),
    Erratum("misprint", "\"the first new one ... and, if not, adds the state\"", "the code adds the state when it is the first new one, not when it is not",
            "expansion adds exactly one node per playout (test_phase_snapshot_follows_ucb1_then_adds_one_node)"),
    Erratum("misprint", "\"Import datetime\", xrange, print statements, \"states_ / copy\"",
            "Python 2, a capitalised import and identifiers split by the magazine's layout: no listing "
            "runs as printed", "Python 3; ArticleMonteCarlo is a runnable port of the design"),
    Erratum("bug in a listing", "the first run_simulation listing: \"if winner: break\" after the ply loop",
            "break outside a loop is a SyntaxError", "the end of the game is tested after every ply"),
    Erratum("bug in a listing", "the second run_simulation listing: the end-of-game test, visited_states.add "
            "and the player update indented under \"if expand ...\"",
            "a playout notices the end of the game only on the ply it expands and back-propagates at every "
            "ply", "one back-propagation per playout, at the end of the game"),
    Erratum("bug in a listing", "\"if player == winner\": a tie credits nobody",
            "a safe draw scores like a loss. In XOX/XOO/.X. with O to move (cell 6 draws, cell 8 loses) "
            "both plays score 0 % and max((win rate, play)) picks 8, the loss, at every budget and seed "
            "tried (test_the_articles_tie_as_loss_picks_the_losing_move)",
            "a draw is worth half a win to both players; ours plays 6"),
    Erratum("bug in a listing", "\"if not legal: return\" in get_play; random.choice(legal) in a playout",
            "get_play silently returns None, and a board with no legal play crashes in choice([])",
            "an InputError naming the board and the state"),
    Erratum("bug in a listing", "self.max_depth = 0 is first set in get_play; calculation_time defaults to "
            "30 s; datetime.utcnow() as the clock", "calling run_simulation first raises AttributeError; "
            "utcnow is not monotonic", "every attribute set in __init__; a playout or perf_counter budget"),
    Erratum("ambiguity", "the chosen move \"will converge towards the actual optimal play\"", "not for the listed code in a game with draws: the tie-as-loss rule above makes a lost "
            "move and a drawn one look alike for ever", "true for ours on tic-tac-toe: 0 losses in 200 "
            "games against perfect play at 1,000 playouts (Figure 4.5)"),
    Erratum("ambiguity", "the UCB1 interval x_i +- sqrt(2 ln n / n_i); the code's C * sqrt(ln N / n) "
            "with C = 1.4", "only the upper end is used; C = 1.4 stands for sqrt 2 = 1.414; in the tree N is "
            "the sum of the children's plays, not the parent's count", "C is a control; N is the parent's "
            "visits (the same number in a tree without transpositions)"),
    Erratum("ambiguity", "max_depth tracks \"the maximum depth searched\" in selection",
            "the listing records the depth of the node added in expansion, one ply below selection's end",
            "max_depth is the deepest node added, as the code does"),
    Erratum("ambiguity", "the text: run_simulation \"selects a move using UCB1\" or a random one", "the listing it describes only chooses at random; UCB1 comes two listings "
            "later", "the notebook shows the finished phases"),
    Erratum("design choice", "pick \"the move with the highest percentage of wins\"",
            "favours a move tried once and won once over one tried thousands of times",
            "the most visited move (final='visits'); final='win_rate' keeps the article's rule"),
    Erratum("design choice", "wins and plays dicts keyed by (player, state), kept for the object's life",
            "transpositions share statistics (defensible) but nothing is ever freed",
            "a tree re-rooted after each move; the rest is freed"),
)

BEYOND: tuple[tuple[str, str], ...] = (
    ("MCTS-solver", "positions with a winning play or a finished game are proven as they enter the tree and "
     "the proofs are backed up; an immediate win is always taken and a threat always blocked (the forced "
     "block is the solver's doing, not the listing fixes': Figure 4.4)"),
    ("tree reuse", "after each move the subtree of the position reached becomes the root"),
    ("budgets", "a playout count (with a seed: exactly reproducible) or seconds on a monotonic clock"),
    ("statistics as data", "last_search holds each root move's wins, plays, win rate and proof, the playout "
     "count and the maximum depth (the article prints and forgets them)"),
    ("flat Monte Carlo", "the article's 'standard Monte Carlo process' as a baseline player"),
    ("confidence intervals", "every rate in the notebook comes with its 95 % Wilson interval"),
)


def errata_rows() -> tuple[list[str], list[list[str]], set[tuple[int, int]]]:
    """Header, rows and the cells to mark as wrong (the article's words of each misprint and bug)."""
    header = ["kind", "the article", "what is wrong", "what we do"]
    ordered = sorted(ERRATA, key=lambda e: KINDS.index(e.kind))
    rows = [[e.kind, e.article, e.problem, e.ours] for e in ordered]
    marked = {(i, 1) for i, e in enumerate(ordered) if e.kind in ("misprint", "bug in a listing")}
    return header, rows, marked
