"""The numbers behind the Kalman errata and the notebook's claims, each asserted."""
from __future__ import annotations

import numpy as np
import pytest

from article_kit.errors import InputError
from article_kit.kalman import gaussian_product
from article_kit.kalman.gaussian import eq11_as_printed
from article_kit.kalman.scenario import robot_run, robot_seeds


def test_printed_eq_11_scales_as_a_variance_squared():
    for c in (0.5, 3.0, 10.0):
        assert eq11_as_printed(4.0 * c, 1.0 * c) == pytest.approx(c**2 * eq11_as_printed(4.0, 1.0))
    # the correct variance scales like a variance
    assert gaussian_product(0, 12.0, 0, 3.0)[1] == pytest.approx(3 * gaussian_product(0, 4.0, 0, 1.0)[1])


def test_printed_eq_11_does_not_always_grow():
    assert eq11_as_printed(4.0, 1.0) == pytest.approx(12.8)           # grows past var0 = 4
    assert eq11_as_printed(0.49, 1.21) == pytest.approx(0.49**3 / 1.7)  # 0.0692: shrinks below 0.49
    assert eq11_as_printed(0.49, 1.21) == pytest.approx(0.0692, abs=5e-5)
    assert eq11_as_printed(0.49, 1.21) < 0.49
    # it grows exactly when var0**2 > var0 + var1, e.g. at the boundary 2, 2 it returns var0 itself
    assert eq11_as_printed(2.0, 2.0) == pytest.approx(2.0)
    with pytest.raises(InputError):
        eq11_as_printed(-1.0, 1.0)


def test_seed_2015_is_a_lucky_draw():
    r = robot_run()
    assert np.sqrt(np.mean(r.error[20:, 0] ** 2)) == pytest.approx(1.873, abs=1e-3)
    assert np.mean(np.abs(r.error) <= 2 * r.sigma, axis=0) == pytest.approx([1.0, 1.0])


def test_over_sixty_seeds_the_rms_is_about_3_m_and_95_percent_are_inside():
    s = robot_seeds(range(60))
    summ = s.summary()
    assert summ["position_rms"]["median"] == pytest.approx(3.080, abs=1e-3)
    assert summ["position_rms"]["p5"] == pytest.approx(1.919, abs=1e-3)
    assert summ["position_rms"]["p95"] == pytest.approx(4.584, abs=1e-3)
    assert summ["position_inside"]["mean"] == pytest.approx(0.9536, abs=1e-4)
    assert summ["velocity_inside"]["mean"] == pytest.approx(0.9599, abs=1e-4)
    assert summ["gps_rms"]["median"] == pytest.approx(9.86, abs=0.01)
    # the filter's own claim matches the typical error: a 1-sigma of 3.08 m against a median RMS of 3.08 m
    assert s.claimed[0] == pytest.approx(3.085, abs=1e-3)
    # seed 2015 sits below the 5th percentile of the spread
    assert np.sqrt(np.mean(robot_run().error[20:, 0] ** 2)) < summ["position_rms"]["p5"]


def test_seed_study_checks_its_arguments_and_passes_run_options():
    with pytest.raises(InputError):
        robot_seeds([1])
    with pytest.raises(InputError):
        robot_seeds(range(3), settle=500)
    calm = robot_seeds(range(20), gps_std=1.0)
    noisy = robot_seeds(range(20), gps_std=10.0)
    assert np.median(calm.rms[:, 0]) < 0.5 * np.median(noisy.rms[:, 0])


def test_filter_that_trusts_a_calm_world_is_overconfident():
    honest = robot_seeds(range(30))
    smug = robot_seeds(range(30), q_scale=0.01)
    assert smug.claimed[0] < honest.claimed[0]
    assert np.mean(smug.inside[:, 0]) < 0.8 < np.mean(honest.inside[:, 0])
