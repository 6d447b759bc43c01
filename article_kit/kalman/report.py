"""What the notebook shows besides the figures' drawing: numbered figures, the seed study and the errata.

- :func:`show`: a registered figure as "Figure 3.k" with its registered caption and alt text.
- :func:`seed_table`: the worked run's results for one seed beside their spread over many seeds.
- :data:`ERRATA` and :func:`errata_table`: the article's errata as one table, by kind, with the
  article's wording marked; :func:`beyond_table` keeps what goes beyond the article apart.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from article_kit import display
from article_kit.kalman.gaussian import eq11_as_printed, gaussian_product
from article_kit.kalman.scenario import RobotRun, SeedStudy

#: What each registered figure shows, for readers who cannot see it.
ALT = {
    "gaussian_blobs": "Two shaded Gaussian blobs in the position-velocity plane with 1- and 2-sigma ellipses: "
                      "an upright one (uncorrelated) and one tilted up to the right (correlated).",
    "prediction": "Left: sample states with arrows to where F moves them, and the blob before and after. "
                  "Right: small grey Q ellipses around moved states and the wider predicted ellipse.",
    "sensor_model": "Left: the predicted blob in state space. Right: the same blob mapped into reading space, "
                    "a wider dashed ellipse with sensor noise, and the green blob around the observed reading.",
    "gaussian_product_1d": "Bell curves: a wide pink prediction at 0, a narrow green measurement at 3, their "
                           "small dotted raw product, the tall blue renormalised product at 2.4, and a very "
                           "wide grey curve for the misprinted eq. 11.",
    "gaussian_product_2d": "Three ellipses in reading space: the tilted pink prediction, the dashed green "
                           "reading and the small blue product where they overlap.",
    "information_flow": "Boxes and arrows: previous estimate to predict (eq. 7) to prior, then with the "
                        "measurement into update (eqs. 18-19) to posterior, which loops back as the next step.",
    "robot_run": "Three stacked time plots over 120 s: GPS errors scattered over about plus or minus 20 m "
                 "with the estimate's error near zero; the position and velocity errors inside a shaded "
                 "2-sigma band that narrows over the first 20 s; the acceleration command as a dashed step.",
    "nees": "Two log-scale plots over 120 steps: mean NEES and mean NIS stay in a grey band around 2 and 1 "
            "with the true Q; with Q/100 the NEES climbs to about 100 and the NIS sits just above its band.",
    "landmark_ekf": "Left: the robot's true and estimated paths past a triangle landmark with shaded 2-sigma "
                    "ellipses and dotted range-bearing rays. Right: x and y errors inside shaded bands.",
}


def show(name: str, number: str, **kwargs: Any) -> display.FigureOutput:
    """Draw the registered Kalman figure ``name`` (``kwargs`` override its arguments) as ``number``."""
    return display.registered("kalman", name, number, ALT.get(name, name), **kwargs)


def _pct(x: float) -> str:
    return f"{100 * x:.0f} %"


def seed_table(run: RobotRun, study: SeedStudy, seed: int) -> display.TableOutput:
    """One run's RMS errors and share of steps inside 2 sigma beside the median and 5-95 % range of ``study``."""
    import numpy as np

    s = study.summary()
    settle = study.settle
    one = {"gps_rms": float(np.sqrt(np.mean((run.zs[:, 0] - run.truth[:, 0]) ** 2))),
           "position_rms": float(np.sqrt(np.mean(run.error[settle:, 0] ** 2))),
           "velocity_rms": float(np.sqrt(np.mean(run.error[settle:, 1] ** 2))),
           "position_inside": float(np.mean(np.abs(run.error[:, 0]) <= 2 * run.sigma[:, 0])),
           "velocity_inside": float(np.mean(np.abs(run.error[:, 1]) <= 2 * run.sigma[:, 1]))}
    rows, marked = [], []
    labels = {"gps_rms": ("GPS alone: RMS position error", "m", 2),
              "position_rms": (f"filter: RMS position error after {settle} s", "m", 2),
              "velocity_rms": (f"filter: RMS velocity error after {settle} s", "m/s", 3),
              "position_inside": ("steps with the position error inside 2 sigma", "", 0),
              "velocity_inside": ("steps with the velocity error inside 2 sigma", "", 0)}
    for i, (key, (label, unit, digits)) in enumerate(labels.items()):
        fmt = (lambda v: _pct(v)) if not unit else (lambda v, d=digits, u=unit: f"{v:.{d}f} {u}")
        spread = s[key]
        middle = fmt(spread["median"]) + (f" (mean {fmt(spread['mean'])})" if "mean" in spread else "")
        rows.append([label, fmt(one[key]), middle, f"{fmt(spread['p5'])} to {fmt(spread['p95'])}"])
        if not spread["p5"] <= one[key] <= spread["p95"]:
            marked.append((i, 1))
    return display.table(["result", f"seed {seed}", f"median of {len(study.seeds)} seeds", "5 % to 95 % of seeds"],
                         rows, marked=marked,
                         caption=f"One run against {len(study.seeds)} runs (seeds {study.seeds[0]} to "
                                 f"{study.seeds[-1]}); the filter claims a final 1-sigma of "
                                 f"{study.claimed[0]:.2f} m and {study.claimed[1]:.3f} m/s",
                         notes="A marked cell lies outside the 5-95 % range of the seeds: that run is not typical.")


@dataclass(frozen=True)
class Erratum:
    """One entry of the errata table: what kind, where, the article's words, what is right, what we do."""

    kind: str
    where: str
    article: str
    right: str
    ours: str
    second_pass: bool = False


#: The kinds, in the order the table lists them.
KINDS = ("misprint", "bug in a listing", "ambiguity the article cannot settle", "our design choice")

ERRATA: tuple[Erratum, ...] = (
    Erratum("misprint", "eq. 11", "σ² = σ₀² · σ₀⁴ / (σ₀² + σ₁²)",
            f"σ² = σ₀² − σ₀⁴ / (σ₀² + σ₁²), as eq. 13. As printed it scales as a variance squared "
            f"(all variances × c gives × c²) and may grow or shrink: 4 and 1 give "
            f"{eq11_as_printed(4.0, 1.0):.1f}, 0.49 and 1.21 give {eq11_as_printed(0.49, 1.21):.3f} "
            f"(right: {gaussian_product(0, 4.0, 0, 1.0)[1]:.1f} and {gaussian_product(0, 0.49, 0, 1.21)[1]:.3f})",
            "gaussian_product uses eq. 13; checked against quadrature; eq11_as_printed keeps the misprint for tests"),
    Erratum("misprint", "eqs. 16, 18", "the reading enters as z_kᵀ",
            "with column-vector states the reading is a column z_k", "z is a vector of length m"),
    Erratum("misprint", "eqs. 16, 18", "H x̂_k = H x̂_k + K(...), x̂_k = x̂_k + K(...): no primes",
            "the left-hand sides are the updated x̂′_k, P′_k the text then names (eq. 16 as printed is "
            "an equation only when K(...) = 0)",
            "History keeps x_prior and x_post apart; the diagram prints the primes", True),
    Erratum("bug in a listing", "(none)", "the article prints equations, no code",
            "nothing to run as printed", "the package is the listing; the algorithm is shown from its source"),
    Erratum("ambiguity the article cannot settle", "eq. 7", "Q_k is left open",
            "Q must be modelled from what pushes the system", "robot() derives Q = B Bᵀ σ_a² from a random acceleration"),
    Erratum("ambiguity the article cannot settle", "eqs. 14, 17, 19", "one symbol K, called the Kalman gain in eq. 14",
            "three matrices: Σ₀(Σ₀+Σ₁)⁻¹ (eq. 14), the reading-space H P Hᵀ S⁻¹ (eq. 17) and the state-space "
            "P Hᵀ S⁻¹ (eq. 19), which alone is the Kalman gain", "only eq. 19's gain, as KalmanFilter.K", True),
    Erratum("ambiguity the article cannot settle", "eq. 10", "the product of two Gaussians '=' a Gaussian",
            "only up to the factor N(μ₀; μ₁, σ₀² + σ₁²)", "product_scale returns it: the measurement likelihood"),
    Erratum("ambiguity the article cannot settle", "covariance, before eq. 1",
            "each Σ_ij is 'the degree of correlation' of variables i and j",
            "Σ_ij is their covariance; the correlation is Σ_ij / √(Σ_ii Σ_jj), between −1 and 1",
            "Figure 3.1 prints both Σ and ρ", True),
    Erratum("ambiguity the article cannot settle", "before eq. 10",
            "two probabilities: to know that both are true 'we just multiply them'",
            "only because the sensor noise is independent of the prediction's error", "simulate() draws them independently", True),
    Erratum("ambiguity the article cannot settle", "wrapping up",
            "eqs. 7, 18, 19 'model any linear system accurately'",
            "optimal when the noises are Gaussian and Q, R are right; otherwise only the best linear estimate, "
            "and a wrong Q or R makes the claimed uncertainty dishonest (section 7: NEES)",
            "NEES and NIS check it; the panel lets Q and R be wrong on purpose", True),
    Erratum("our design choice", "eq. 18", "P_k − K H_k P_k",
            "right in exact arithmetic, fragile in floating point", "the Joseph form by default (joseph=False: the article's)"),
    Erratum("our design choice", "the robot", "'a GPS accurate to about 10 meters', no other numbers",
            "the run needs a noise level for the unknown forces",
            "σ_a = 0.2 m/s² for the one-step picture of eq. 7 (Q visible in two decimals), 0.05 m/s² for the run"),
)

#: What the notebook adds that the article does not discuss.
BEYOND: tuple[tuple[str, str], ...] = (
    ("results over many seeds", "one run proves little: section 6 reports the spread over 60 seeds"),
    ("NEES and NIS", "is the filter's claimed uncertainty honest? (Bar-Shalom, Li and Kirubarajan 2001)"),
    ("Joseph form", "keeps P symmetric positive semi-definite; tested over 100,000 steps"),
    ("batched filters", "leading dimensions run many independent filters in one call"),
    ("filterpy 2.0.0", "update(z, R=R, H=H) with a 1-D z of m ≥ 2 readings gives an (n, m) state; m = 1 is fine"),
    ("extended filter", "the article's last paragraph, worked for range and bearing to a landmark"),
)


def errata_table() -> display.TableOutput:
    """The errata as one table, grouped by kind; the article's wording is marked where it is wrong."""
    rows, marked = [], []
    for kind in KINDS:
        for e in (e for e in ERRATA if e.kind == kind):
            if kind in ("misprint",):
                marked.append((len(rows), 2))
            rows.append([kind, e.where, e.article, e.right, e.ours, "yes" if e.second_pass else ""])
    return display.table(["kind", "where", "the article says", "what is right", "what we do", "second pass"], rows,
                         marked=marked, caption="Errata of 'How a Kalman Filter Works, in Pictures'",
                         notes="Marked: printed text that is wrong. 'Second pass': found on a second reading "
                               "of the article, after the first version of this notebook.")


def beyond_table() -> display.TableOutput:
    """What goes beyond the article, kept apart from the errata."""
    return display.table(["beyond the article", "what and why"], [list(b) for b in BEYOND],
                         caption="Beyond the article (not errata)")
