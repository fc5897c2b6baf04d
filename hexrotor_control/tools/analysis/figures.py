"""The figures of recorded runs (:class:`~hexrotor_control.tools.analysis.bag_metrics.BagRun`), as the paper's Figs. 5-18.

PNG files, one per figure, several runs side by side (one per controller pair):

============================  ==========================================================
``tracking.png``              position per axis vs reference (Figs. 5, 12)
``error_box.png``             box plots of the position error per axis, whole run (Figs. 6-8)
``attitude_error_box.png``    box plots of the attitude error per axis, whole run (Figs. 11-13)
``attitude.png``              roll / pitch / yaw vs setpoint (Figs. 10, 15)
``gains.png``                 GA-STSMC gains k1, k2 per axis (Fig. 9)
``position_input.png``        position-law output u - g e3 per axis (Fig. 17)
``attitude_input.png``        attitude-law output tau / I per axis (Fig. 18)
``trajectory_3d.png``         3-D path vs reference (Fig. 14)
``rotors.png``                the six rotor speed commands
``disturbance.png``           TA-SMRC's disturbance estimate d_hat vs the scenario's d_v
============================  ==========================================================
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from hexrotor_control.tools.analysis.bag_metrics import BagRun
from hexrotor_sim import paper_statistics as ps
from hexrotor_sim.plant.vehicle import nominal_airframe, true_airframe

AXES = ("x", "y", "z")
ATT = ("roll", "pitch", "yaw")


def box_figure(plt, runs: list[BagRun], key: str, axes: tuple[str, ...], scale: float, unit: str, title: str) -> None:  # noqa: ANN001
    """Box plots of one error series per axis, a box per run, as the paper's Figs. 6-8 and 11-13 (a new current figure).

    Drawn from :func:`hexrotor_sim.metrics.box_stats` (the numbers the report prints): median,
    quartiles as MATLAB's ``prctile``, whiskers at the last samples within 1.5 IQR, the samples
    beyond drawn as outliers; the whole run.
    """
    fig, ax = plt.subplots(1, len(axes), figsize=(12, 4.2))
    for j, a in enumerate(axes):
        stats = []
        for r in runs:
            e = r.series[key][:, j] * scale
            st = ps.box_stats(e[np.isfinite(e)])
            st["label"] = r.label
            stats.append(st)
        ax[j].bxp(stats, showfliers=True, flierprops={"marker": "+", "markersize": 4, "markeredgecolor": "tab:red", "alpha": 0.5})
        ax[j].set_title(f"{a} ({unit})", fontsize=10)
        ax[j].tick_params(axis="x", labelrotation=20, labelsize=8)
        ax[j].grid(alpha=0.3)
    fig.suptitle(f"{title}; whiskers at 1.5 IQR (Tukey), + outliers", fontsize=10)


#: Every figure :func:`figures` draws (the table in the module docstring)
FIGURES = (
    "tracking.png",
    "error_box.png",
    "trajectory_3d.png",
    "position_input.png",
    "disturbance.png",
    "attitude.png",
    "attitude_error_box.png",
    "attitude_input.png",
    "gains.png",
    "rotors.png",
)


#: The figures ``hexrotor-bringup --record`` draws (what the README's main job shows: position, attitude,
#: rotor speeds, adaptive gains, 3-D path); ``hexrotor-analyze`` draws them all, the same PNGs
MAIN_JOB_FIGURES = ("trajectory_3d.png", "tracking.png", "attitude.png", "gains.png", "rotors.png")


def figures(runs: list[BagRun], out: Path, names: tuple[str, ...] | list[str] = FIGURES) -> list[Path]:
    """Write the PNG figures among ``names`` (of :data:`FIGURES`; those the runs have data for); returns their paths.

    Each figure is drawn alone (a figure of its own, closed once saved), so a subset gives the
    same PNGs as the whole set.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    unknown = set(names) - set(FIGURES)
    if unknown:
        raise ValueError(f"no such figure: {', '.join(sorted(unknown))} (figures: {', '.join(FIGURES)})")
    want = set(names).__contains__
    paths: list[Path] = []
    position = [r for r in runs if np.isfinite(r.series["ref_position"]).any()]

    def save(fig, name: str) -> None:  # noqa: ANN001
        fig.tight_layout()
        p = out / name
        fig.savefig(p, dpi=110)
        plt.close(fig)
        paths.append(p)

    r0 = position[0] if position else None
    if position and want("tracking.png"):
        fig, ax = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
        for j, a in enumerate(AXES):
            ax[j].plot(r0.series["t"], r0.series["ref_position"][:, j], "k--", lw=1.5, label="reference")
            for r in position:
                ax[j].plot(r.series["t"], r.series["position"][:, j], lw=1.1, label=r.label)
            ax[j].set_ylabel(f"{a} (m)")
            ax[j].grid(alpha=0.3)
        ax[0].legend(loc="best", fontsize=8)
        ax[-1].set_xlabel("t (s)")
        fig.suptitle(f"Position tracking: {r0.scenario}")
        save(fig, "tracking.png")

    if position and want("error_box.png"):
        box_figure(plt, position, "pos_error", AXES, 1.0, "m", "Position error, whole run (Figs. 6-8)")
        save(plt.gcf(), "error_box.png")

    if position and want("trajectory_3d.png"):
        fig = plt.figure(figsize=(7, 6))
        ax3 = fig.add_subplot(projection="3d")
        ax3.plot(*r0.series["ref_position"].T, "k--", lw=1.5, label="reference")
        for r in position:
            ax3.plot(*r.series["position"].T, lw=1.1, label=r.label)
        ax3.set_xlabel("x (m)")
        ax3.set_ylabel("y (m)")
        ax3.set_zlabel("z (m)")
        ax3.legend(fontsize=8)
        save(fig, "trajectory_3d.png")

    if position and want("position_input.png"):
        fig, ax = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
        for j, a in enumerate(AXES):
            for r in position:
                ax[j].plot(r.series["t"], r.series["force"][:, j] - (9.8 if j == 2 else 0.0), lw=1.0, label=r.label)
            ax[j].set_ylabel(f"u{a} (m/s$^2$)")
            ax[j].grid(alpha=0.3)
        ax[0].legend(fontsize=8)
        ax[-1].set_xlabel("t (s)")
        fig.suptitle("Position control input u - g e3")
        save(fig, "position_input.png")

    if position and want("disturbance.png"):
        smrc = [r for r in position if np.isfinite(r.series["disturbance_estimate"]).any()]
        if smrc:
            spec = smrc[0].scenario_spec
            sc = spec.compile()
            # what the plant adds to the acceleration: d_v, or d_v / m when the scenario reads it as a force
            per_mass = 1.0 / true_airframe(spec).mass if spec.disturbance.divide_by_mass else 1.0
            fig, ax = plt.subplots(3, 1, figsize=(9, 6), sharex=True)
            for j, a in enumerate(AXES):
                t = smrc[0].series["t"]
                ax[j].plot(t, per_mass * sc.acceleration.sample(t)[:, j], "k--", lw=1.3, label="d_v (scenario)" if per_mass == 1.0 else "d_v / m (scenario)")
                for r in smrc:
                    ax[j].plot(r.series["t"], r.series["disturbance_estimate"][:, j], lw=1.1, label=f"d_hat {r.label}")
                ax[j].set_ylabel(f"{a} (m/s$^2$)")
                ax[j].grid(alpha=0.3)
            ax[0].legend(fontsize=8)
            ax[-1].set_xlabel("t (s)")
            fig.suptitle("Disturbance estimate of TA-SMRC")
            save(fig, "disturbance.png")

    if want("attitude.png"):
        fig, ax = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
        for j, a in enumerate(ATT):
            for r in runs:
                line = ax[j].plot(r.series["t"], np.degrees(r.series["euler"][:, j]), lw=1.1, label=r.label)[0]
                ax[j].plot(r.series["t"], np.degrees(r.series["setpoint"][:, j]), "--", lw=0.8, color=line.get_color())
            ax[j].set_ylabel(f"{a} (deg)")
            ax[j].grid(alpha=0.3)
        ax[0].legend(fontsize=8, title="solid: attitude, dashed: setpoint")
        ax[-1].set_xlabel("t (s)")
        save(fig, "attitude.png")

    if want("attitude_error_box.png"):
        box_figure(plt, runs, "att_error", ATT, 180.0 / math.pi, "deg", "Attitude error, whole run (Figs. 11-13)")
        save(plt.gcf(), "attitude_error_box.png")

    if want("attitude_input.png"):
        inertia = np.asarray(nominal_airframe().inertia)
        fig, ax = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
        for j, a in enumerate(ATT):
            for r in runs:
                ax[j].plot(r.series["t"], r.series["torque"][:, j] / inertia[j], lw=1.0, label=r.label)
            ax[j].set_ylabel(f"{a} (rad/s$^2$)")
            ax[j].grid(alpha=0.3)
        ax[0].legend(fontsize=8)
        ax[-1].set_xlabel("t (s)")
        fig.suptitle("Attitude control input tau / I")
        save(fig, "attitude_input.png")

    adaptive = [r for r in runs if "k1" in r.series]
    if adaptive and want("gains.png"):
        fig, ax = plt.subplots(1, 2, figsize=(11, 3.8))
        for r in adaptive:
            for j, a in enumerate(ATT):
                ax[0].plot(r.series["t"], r.series["k1"][:, j], lw=1.1, label=f"{r.label} {a}")
                ax[1].plot(r.series["t"], r.series["k2"][:, j], lw=1.1, label=f"{r.label} {a}")
        for a_, name in zip(ax, ("k1", "k2")):
            a_.set_title(f"GA-STSMC gain {name}")
            a_.set_xlabel("t (s)")
            a_.grid(alpha=0.3)
        ax[0].legend(fontsize=7)
        save(fig, "gains.png")

    if want("rotors.png"):
        fig, ax = plt.subplots(len(runs), 1, figsize=(9, 2.6 * len(runs)), sharex=True, squeeze=False)
        for i, r in enumerate(runs):
            ax[i, 0].plot(r.series["t"], r.series["rotor_cmd"], lw=0.8)
            ax[i, 0].set_ylabel("rad/s")
            ax[i, 0].set_title(f"rotor speed commands: {r.label}", fontsize=9)
            ax[i, 0].grid(alpha=0.3)
        ax[-1, 0].set_xlabel("t (s)")
        save(fig, "rotors.png")
    return paths
