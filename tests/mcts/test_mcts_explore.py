"""The MCTS notebook's controls, game buttons and animation, driven as a reader would."""
import numpy as np
import pytest

from article_kit.errors import InputError
from article_kit.mcts import explore


@pytest.fixture(scope="module")
def panel():
    return explore.search_panel(games=20)


def test_the_solver_switch_decides_the_forced_block_at_a_small_budget(panel):
    panel.set(position="Connect Four, X must block column 4", method="UCT", playouts=7, solver=False)
    off = explore.search_root("Connect Four, X must block column 4", "UCT", 7, 1.4, False)
    on = explore.search_root("Connect Four, X must block column 4", "UCT", 7, 1.4, True)
    assert off.chosen != 4 and on.chosen == 4
    root_fig, match_fig = panel.set(solver=True)
    assert "solver on" in root_fig._suptitle.get_text()
    assert len(match_fig.axes[0].lines) >= 1


def test_more_playouts_spread_visits_and_lengthen_the_curve(panel):
    small = explore.search_root("Connect Four, empty board (X to move)", "UCT", 100)
    large = explore.search_root("Connect Four, empty board (X to move)", "UCT", 1000)
    assert sum(small.visits) == 100 and sum(large.visits) == 1000
    assert large.chosen == 3  # the centre, as the known solution says
    assert len(explore.match_curve("UCT", 30, games=10)) == 2  # budgets 10 and 30
    assert len(explore.match_curve("UCT", 300, games=10)) == 4


def test_flat_monte_carlo_spreads_its_playouts_evenly():
    flat = explore.search_root("Connect Four, empty board (X to move)", "flat Monte Carlo", 700)
    assert flat.visits == (100,) * 7
    uct = explore.search_root("Connect Four, empty board (X to move)", "UCT", 700)
    assert max(uct.visits) > 2 * min(uct.visits)


def test_c_zero_exploits_and_a_large_c_explores():
    greedy = explore.search_root("Connect Four, empty board (X to move)", "UCT", 1000, C=0.0)
    wide = explore.search_root("Connect Four, empty board (X to move)", "UCT", 1000, C=4.0)
    assert np.std(greedy.visits) > np.std(wide.visits)


def test_draw_or_lose_position_in_the_panel():
    r = explore.search_root("tic-tac-toe XOX/XOO/.X. (O: 6 draws, 8 loses)", "UCT", 200, solver=False)
    assert r.plays == (6, 8) and r.chosen == 6
    with pytest.raises(InputError, match="field 'position'"):
        explore.search_root("chess")
    with pytest.raises(InputError, match="field 'method'"):
        explore.search_root("Connect Four, empty board (X to move)", "minimax")


def test_game_buttons_play_a_tic_tac_toe_game():
    game = explore.GameWidget("tictactoe", playouts=300)
    assert game.match.to_move == 1
    message = game.press(4)
    assert message.startswith("You played 4; the bot played")
    assert game.match.last is not None and sum(m.plays for m in game.match.last.moves) >= 1
    assert "Not played: field 'cell': cell 4 is taken" in game.press(4)
    html = game._repr_mimebundle_()["text/html"]
    assert "the buttons work when the notebook runs" in html and "win rate (bot)" in html
    game.bot_first.value = True
    game.budget.value = 100
    assert "The bot opened with" in game.new_game()
    assert game.match.human == 2 and game.match.bot.playouts == 100


def test_game_buttons_for_connect_four():
    game = explore.GameWidget("connect4", playouts=100)
    assert len(game.buttons) == 7
    game.buttons[3].click()
    assert game.match.plays[0] == 3 and len(game.match.plays) == 2
    assert explore.board_html(game.match).count("<tr>") == 7  # six rows and the column numbers


def test_tree_growth_adds_one_node_per_playout():
    frames = explore.tree_frames(playouts=40, every=4)
    assert [len(f) for f in frames] == [1 + 4 * (k + 1) for k in range(10)]
    anim = explore.tree_growth(playouts=40, every=8)
    assert len(anim.frames) == 5 and sum(len(f) for f in anim.frames) < 2_000_000


def test_the_live_widget_shows_the_board_after_each_press():
    game = explore.GameWidget("tictactoe", playouts=100)
    box = game.widget
    board = box.children[-1]
    assert "You are X." in board.value
    game.buttons[4].click()
    assert "You played 4; the bot played" in board.value and "win rate (bot)" in board.value
