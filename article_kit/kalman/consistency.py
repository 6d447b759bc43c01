"""Is the filter honest about its uncertainty? NEES, NIS and their chi-square bounds.

A filter whose model matches the world produces errors ``e = x_true - x`` whose normalised squared
size ``e^T P^-1 e`` (NEES, normalised estimation error squared) is chi-square distributed with ``n``
degrees of freedom, and innovations ``y`` with ``y^T S^-1 y`` (NIS, normalised innovation squared)
chi-square with ``m``. Averaged over ``N`` Monte-Carlo runs, ``N`` times the mean is chi-square with
``N n`` degrees of freedom, which gives the two-sided acceptance interval of :func:`chi2_bounds`
(Bar-Shalom, Li and Kirubarajan, *Estimation with Applications to Tracking and Navigation*, 2001, sec. 5.4).
The article does not discuss these checks; they are how one finds a wrong ``Q`` or ``R`` in practice.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import stats

from article_kit.errors import InputError
from article_kit.kalman import checks


def _quadratic(v: np.ndarray, A_inv: np.ndarray) -> np.ndarray:
    """``v^T A^-1 v`` over the batch, given ``A^-1``."""
    return np.einsum("...i,...ij,...j->...", v, A_inv, v)


def _logdet(S: np.ndarray) -> np.ndarray:
    m = S.shape[-1]
    if m == 1:
        return np.log(S[..., 0, 0])
    if m == 2:  # log a + log of the pivot d - b^2 / a: no product of two entries to overflow (see inv_spd)
        a, b = S[..., 0, 0], S[..., 0, 1]
        return np.log(a) + np.log(S[..., 1, 1] - b * (b / a))
    return np.linalg.slogdet(S)[1]


def _vector_and_cov(v: Any, C: Any, vname: str, cname: str) -> tuple[np.ndarray, np.ndarray]:
    v = checks.vector(v, vname)
    C = checks.covariance(C, cname, v.shape[-1], f"{v.shape[-1]} entries in {vname} of shape {v.shape}", definite=True)
    checks.batch_shape(**{vname: v.shape[:-1], cname: C.shape[:-2]})
    return v, C


def nees(error: Any, P: Any) -> np.ndarray:
    """Normalised estimation error squared ``e^T P^-1 e`` of errors ``(..., n)`` and covariances ``(..., n, n)``."""
    e, P = _vector_and_cov(error, P, "error", "P")
    return np.einsum("...i,...i->...", e, np.linalg.solve(P, e[..., None])[..., 0])


def nis(y: Any, S: Any, S_inv: np.ndarray | None = None) -> np.ndarray:
    """Normalised innovation squared ``y^T S^-1 y`` of innovations ``(..., m)`` and covariances ``(..., m, m)``.

    ``S_inv`` (the inverse of ``S``, trusted without checks) is for filters that already have it.
    """
    if S_inv is None:
        y, S = _vector_and_cov(y, S, "y", "S")
        return np.einsum("...i,...i->...", y, np.linalg.solve(S, y[..., None])[..., 0])
    return _quadratic(y, S_inv)


def log_likelihood(y: Any, S: Any, S_inv: np.ndarray | None = None) -> np.ndarray:
    """``log N(y; 0, S)``: the log-density of a measurement under its prediction ``N(H x, S)``.

    This is also the logarithm of the normalising factor the article drops when it multiplies the
    predicted and measured Gaussians (see :func:`article_kit.kalman.gaussian.product_scale`).
    """
    if S_inv is None:
        y, S = _vector_and_cov(y, S, "y", "S")
        q = nis(y, S)
    else:
        q = _quadratic(y, S_inv)
    m = y.shape[-1]
    return -0.5 * (m * np.log(2.0 * np.pi) + _logdet(S) + q)


def chi2_bounds(dof: int, runs: int = 1, confidence: float = 0.95) -> tuple[float, float]:
    """Two-sided ``confidence`` interval for the mean of ``runs`` independent chi-square(``dof``) values."""
    dof = checks.count(dof, "dof", "degrees of freedom must be a positive integer")
    runs = checks.count(runs, "runs", "the number of runs must be a positive integer")
    if not 0.0 < checks.real(confidence, "confidence") < 1.0:
        raise InputError("confidence must lie strictly between 0 and 1", field="confidence", value=confidence)
    k = dof * runs
    alpha = 1.0 - confidence
    return float(stats.chi2.ppf(alpha / 2, k) / runs), float(stats.chi2.ppf(1 - alpha / 2, k) / runs)


@dataclass(frozen=True)
class Consistency:
    """Result of :func:`consistency` for a statistic of shape ``(T, runs)``.

    Attributes:
        mean: the statistic averaged over runs, per time step ``(T,)``.
        bounds: acceptance interval for one entry of ``mean``.
        inside: fraction of time steps whose mean lies inside ``bounds`` (about ``confidence`` if consistent).
        overall: the statistic averaged over all steps and runs.
        overall_bounds: acceptance interval for ``overall`` (treating all ``T * runs`` values as independent).
        dof, confidence: as passed.
    """

    mean: np.ndarray
    bounds: tuple[float, float]
    inside: float
    overall: float
    overall_bounds: tuple[float, float]
    dof: int
    confidence: float

    @property
    def passed(self) -> bool:
        """Whether the overall average lies inside its bounds."""
        return self.overall_bounds[0] <= self.overall <= self.overall_bounds[1]


def consistency(values: Any, dof: int, confidence: float = 0.95) -> Consistency:
    """Chi-square test of NEES or NIS values ``(T, runs)`` (or ``(T,)`` for one run) with ``dof`` degrees of freedom."""
    v = checks.finite(checks.array(values, "values"), "values")
    if v.ndim == 1:
        v = v[:, None]
    if v.ndim != 2 or v.size == 0:
        raise InputError(f"expected shape (T, runs) or (T,), got {np.shape(values)}", field="values")
    T, runs = v.shape
    mean = v.mean(axis=1)
    lo, hi = chi2_bounds(dof, runs, confidence)
    return Consistency(mean=mean, bounds=(lo, hi), inside=float(np.mean((mean >= lo) & (mean <= hi))),
                       overall=float(v.mean()), overall_bounds=chi2_bounds(dof, T * runs, confidence),
                       dof=int(dof), confidence=float(confidence))
