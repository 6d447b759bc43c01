"""Live controls and the animation of notebook 03: Q against R, and the run in motion.

:func:`q_r_panel` is a :class:`~article_kit.controls.Panel` over the world's noise (the unknown
acceleration ``sigma_a`` and the GPS ``gps_std``) and what the filter assumes about it (``q_scale`` times
the true Q, ``r_scale`` times the true R). Each redraw (:func:`q_r`) filters one run (seed 2015) and 100
runs as a batch, and draws the run's errors with the 2-sigma band the filter claims and the mean NEES
with its 95 % chi-square band, beside a table of the numbers. :func:`run_animation` plays the run.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import FuncFormatter

from article_kit import style
from article_kit.animate import AnimationOutput, animation
from article_kit.controls import Panel
from article_kit.display import TableOutput, table
from article_kit.kalman.consistency import chi2_bounds, consistency
from article_kit.kalman.gaussian import ellipse
from article_kit.kalman.scenario import ACCEL_STD, GPS_STD, RobotRun, robot_monte_carlo, robot_run

BLUE, GREEN, RED, GREY = style.COLORS["blue"], style.COLORS["green"], style.COLORS["red"], style.COLORS["grey"]
#: The choices of the two scale controls: how wrong the filter's Q and R may be.
SCALES = (0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0)
#: Runs in the NEES batch of each redraw.
RUNS = 100


@dataclass(frozen=True)
class QR:
    """One setting of the controls: the run (seed 2015) and the batch's mean NEES per step ``(T,)``.

    ``rms`` is the run's RMS position error after 20 s; ``inside`` its share of steps inside 2 sigma
    (position); ``nees`` the batch's mean NEES over all steps and runs; ``bounds`` its 95 % interval.
    """

    run: RobotRun
    nees_per_step: np.ndarray
    rms: float
    inside: float
    nees: float
    bounds: tuple[float, float]
    passed: bool


def q_r(sigma_a: float = ACCEL_STD, gps_std: float = GPS_STD, q_scale: float = 1.0, r_scale: float = 1.0) -> QR:
    """Filter the robot with the world's ``sigma_a``, ``gps_std`` and the filter's ``q_scale``, ``r_scale``."""
    run = robot_run(accel_std=sigma_a, gps_std=gps_std, q_scale=q_scale, r_scale=r_scale)
    mc = robot_monte_carlo(RUNS, accel_std=sigma_a, gps_std=gps_std, q_scale=q_scale, r_scale=r_scale)
    c = consistency(mc.nees, dof=2)
    return QR(run=run, nees_per_step=mc.nees.mean(axis=1),
              rms=float(np.sqrt(np.mean(run.error[20:, 0] ** 2))),
              inside=float(np.mean(np.abs(run.error[:, 0]) <= 2 * run.sigma[:, 0])),
              nees=float(c.overall), bounds=tuple(map(float, c.overall_bounds)), passed=bool(c.passed))


def draw_q_r(result: QR) -> Figure:
    """The run's position and velocity errors in the claimed 2-sigma band, and the batch's mean NEES."""
    run, t = result.run, result.run.t
    fig, (pos, vel, nees) = style.figure("two_column_tall", 3, 1, sharex=True)
    pos.plot(t, run.zs[:, 0] - run.truth[:, 0], ".", color=GREEN, markersize=3, label="GPS reading")
    for ax, i, unit in ((pos, 0, "m"), (vel, 1, "m/s")):
        s = run.sigma[:, i]
        ax.fill_between(t, -2 * s, 2 * s, color=BLUE, alpha=0.2, linewidth=0, label="±2σ the filter claims")
        ax.plot(t, run.error[:, i], color=BLUE, linewidth=1.2, label="estimate's error")
        ax.axhline(0.0, color="black", linewidth=0.5)
        ax.set_ylabel(f"{'position' if i == 0 else 'velocity'} error ({unit})")
    span = 3 * max(np.abs(run.error[:, 0]).max(), 2 * run.sigma[20:, 0].max())
    pos.set_ylim(-span, span)
    pos.legend(loc="upper right", ncols=3)
    lo, hi = chi2_bounds(2, RUNS)
    nees.axhspan(lo, hi, color=GREY, alpha=0.3, linewidth=0, label="95 % band of one step")
    nees.plot(np.arange(1, len(result.nees_per_step) + 1), result.nees_per_step, color=RED, linestyle="--",
              label=f"mean NEES of {RUNS} runs")
    nees.axhline(2.0, color="black", linewidth=0.5, linestyle=":")
    nees.set_yscale("log")
    nees.yaxis.set_major_formatter(FuncFormatter(lambda v, _pos: f"{v:g}"))
    nees.set_ylabel("NEES (2 states)")
    nees.set_xlabel("time (s)")
    nees.legend(loc="upper left", ncols=2)
    return fig


def q_r_table(result: QR) -> TableOutput:
    """The numbers of one setting; the NEES cell is marked when the filter fails the consistency test."""
    lo, hi = result.bounds
    rows = [["RMS position error after 20 s (seed 2015)", f"{result.rms:.2f} m"],
            ["filter's final 1-sigma (position)", f"{result.run.sigma[-1, 0]:.2f} m"],
            ["steps inside ±2σ (position, seed 2015)", f"{100 * result.inside:.0f} %"],
            [f"mean NEES over {RUNS} runs (95 % band {lo:.2f} to {hi:.2f})",
             f"{result.nees:.2f}: {'consistent' if result.passed else 'inconsistent'}"]]
    return table(["result", "value"], rows, marked=[] if result.passed else [(3, 1)])


def _draw(sigma_a: float, gps_std: float, q_scale: float, r_scale: float) -> list:
    result = q_r(sigma_a, gps_std, q_scale, r_scale)
    return [draw_q_r(result), q_r_table(result)]


def q_r_panel() -> Panel:
    """Sliders for the world's noise and the filter's beliefs about it; see the module docstring."""
    import ipywidgets as w

    controls = {
        "sigma_a": w.FloatSlider(value=ACCEL_STD, min=0.01, max=0.5, step=0.01, description="σ_a (m/s²)"),
        "gps_std": w.FloatSlider(value=GPS_STD, min=1.0, max=30.0, step=0.5, description="GPS σ (m)"),
        "q_scale": w.SelectionSlider(options=list(SCALES), value=1.0, description="Q scale"),
        "r_scale": w.SelectionSlider(options=list(SCALES), value=1.0, description="R scale"),
    }
    return Panel(_draw, controls, title="Q against R: the world's noise and what the filter believes",
                 alt="Three stacked plots over 120 s: the position error with GPS dots and the claimed 2-sigma "
                     "band, the velocity error with its band, and the mean NEES of 100 runs against its "
                     "chi-square band; a table of RMS error, claimed sigma and NEES beside it.")


def run_animation(frames: int = 40, seed: int = 2015) -> AnimationOutput:
    """The worked run in motion: the blob in the plane of the errors (position - truth, velocity - truth),
    centred on the truth, and the position errors so far."""
    run = robot_run(seed=seed)
    h, t = run.history, run.t
    steps = np.unique(np.linspace(0, len(t) - 1, int(frames)).round().astype(int))
    fig, (blob, err) = style.figure("two_column", 1, 2, width_ratios=[1.0, 1.6])
    blob.set_xlim(-25, 25)
    blob.set_ylim(-3.0, 3.0)
    blob.set_xlabel("position - truth (m)")
    blob.set_ylabel("velocity - truth (m/s)")
    shape, = blob.plot([], [], color=BLUE, linewidth=1.2, label="2σ ellipse of the estimate")
    est, = blob.plot([], [], "o", color=BLUE, markersize=5, label="estimate")
    true, = blob.plot([], [], "x", color="black", markersize=7, label="truth")
    gps = blob.axvline(0.0, color=GREEN, linestyle="--", linewidth=1.0, label="GPS reading")
    blob.legend(loc="lower left", fontsize=6.5)
    title = blob.set_title("")
    err.set_xlim(0, t[-1])
    err.set_ylim(-30, 30)
    err.set_xlabel("time (s)")
    err.set_ylabel("error (m)")
    band = [None]
    gdots, = err.plot([], [], ".", color=GREEN, markersize=3, label="GPS reading")
    eline, = err.plot([], [], color=BLUE, linewidth=1.2, label="estimate")
    err.axhline(0.0, color="black", linewidth=0.5)
    err.legend(loc="upper right", ncols=2, fontsize=6.5)

    def update(k: int) -> None:
        i = steps[k]
        x, P, truth = h.x_post[i], h.P_post[i], run.truth[i]
        pts = ellipse(x - truth, P)
        shape.set_data(pts[:, 0], pts[:, 1])
        est.set_data([x[0] - truth[0]], [x[1] - truth[1]])
        true.set_data([0.0], [0.0])
        gps.set_xdata([run.zs[i, 0] - truth[0]] * 2)
        title.set_text(f"t = {t[i]:.0f} s")
        gdots.set_data(t[:i + 1], run.zs[:i + 1, 0] - run.truth[:i + 1, 0])
        eline.set_data(t[:i + 1], run.error[:i + 1, 0])
        if band[0] is not None:
            band[0].remove()
        band[0] = err.fill_between(t[:i + 1], -2 * run.sigma[:i + 1, 0], 2 * run.sigma[:i + 1, 0],
                                   color=BLUE, alpha=0.2, linewidth=0)

    update(len(steps) - 1)
    FigureCanvasAgg(fig).draw()
    fig.set_layout_engine("none")  # lay out once, with the widest labels, then keep the axes still
    return animation(fig, update, len(steps), fps=6, dpi=60,
                     alt="The robot run in motion: on the left, centred on the truth, the estimate's 2-sigma ellipse shrinking from a "
                         "wide blob to a narrow one around the truth, the GPS reading a dashed line jumping "
                         "about; on the right the GPS and estimate errors drawn step by step in the 2-sigma band.")
