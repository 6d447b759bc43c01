"""Every worked solution of notebook 03 runs and gives the numbers the notebook states."""
from __future__ import annotations

import pytest

from article_kit.kalman import solutions


def test_a_second_reading_of_velocity_sharpens_both_estimates():
    r = solutions.two_readings()
    assert r.gps_only[0] == pytest.approx(3.08, abs=0.01)
    assert r.with_odometer[0] == pytest.approx(1.31, abs=0.01)
    assert r.with_odometer[1] == pytest.approx(0.062, abs=0.001)
    assert r.with_odometer[1] < 0.3 * r.gps_only[1]


def test_the_misprinted_eq_11_explodes_or_collapses():
    right, wrong = solutions.misprinted_filter(4.0, 1.0)
    assert right[1:] == pytest.approx([0.8, 4 / 9, 4 / 13, 4 / 17])   # 1/var adds 1 per reading
    assert wrong[1] == pytest.approx(12.8) and wrong[-1] > 1e8
    right, wrong = solutions.misprinted_filter(1.0, 1.0)
    assert right[-1] == pytest.approx(0.2)
    assert wrong[-1] < 1e-9                                          # certain of nothing it knows
