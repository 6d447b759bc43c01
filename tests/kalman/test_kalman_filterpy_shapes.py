"""filterpy 2.0.0's shape pitfall with a 1-D measurement, pinned down for each measurement size.

``filterpy.kalman.KalmanFilter.update(z, R=R, H=H)`` skips its reshaping of ``z`` when ``H`` is passed,
so ``y = z - H x`` subtracts an ``(m, 1)`` column from an ``(m,)`` row. For m = 1 broadcasting gives the
right ``(1, 1)`` residual; from m = 2 on it gives an ``(m, m)`` matrix and a state of shape ``(n, m)``.
Our ``update`` takes the same 1-D ``z`` and is right for every m.
"""
from __future__ import annotations

import numpy as np
import pytest
from filterpy.kalman import KalmanFilter as FilterpyKF

from article_kit.kalman import update

N = 3


def _peer(m: int) -> FilterpyKF:
    f = FilterpyKF(dim_x=N, dim_z=m)
    f.x, f.P = np.zeros((N, 1)), np.eye(N)
    return f


@pytest.mark.parametrize("m", [1, 2, 3])
def test_one_dimensional_z_with_explicit_H(m):
    H, R, z = np.eye(m, N), np.eye(m), np.arange(1.0, m + 1)
    x, P = update(np.zeros(N), np.eye(N), z, H, R)
    # prior variance 1, reading variance 1: the estimate moves half way to each reading
    assert x == pytest.approx(np.r_[z / 2, np.zeros(N - m)])
    peer = _peer(m)
    peer.update(z, R=R, H=H)
    if m == 1:
        assert peer.x.shape == (N, 1)
        assert peer.x.ravel() == pytest.approx(x)
        assert peer.P == pytest.approx(P)
    else:
        assert peer.x.shape == (N, m)
        assert peer.y.shape == (m, m)
        # every measured state entry i holds a row z_j / 2 for all j: only its diagonal entry is right
        assert peer.x[:m] == pytest.approx(np.tile(z / 2, (m, 1)))
        assert np.diag(peer.x[:m]) == pytest.approx(x[:m])
        assert peer.x[0, 1] == pytest.approx(1.0) != x[0]


@pytest.mark.parametrize("m", [1, 2, 3])
def test_one_dimensional_z_is_fine_when_H_is_an_attribute(m):
    H, R, z = np.eye(m, N), np.eye(m), np.arange(1.0, m + 1)
    x, _ = update(np.zeros(N), np.eye(N), z, H, R)
    peer = _peer(m)
    peer.H, peer.R = H, R
    peer.update(z)
    assert peer.x.shape == (N, 1)
    assert peer.x.ravel() == pytest.approx(x)
