"""Figures of the tum2016 checks of :mod:`chassis_lib.studies.tum2016_verification`: the
verification manoeuvres, the integration step, the drive energy and the Fig. 11 inputs.

* :func:`plot_constant_radius_test`: the ISO 4138 curves (steering-wheel angle, side
  slip, local understeer gradient, wheel loads).
* :func:`plot_step_convergence`: each loss channel's deviation from the finest step and
  the ledger residual over the step.
* :func:`plot_drive_energy_split`: where the drive energy goes, stacked per road type.
* :func:`plot_road_inputs`: the Fig. 11 inputs (speed, yaw rate, ISO 8608 profile, its PSD
  and coherence, the distance per road type).

Each function draws a new figure and returns it; the notebook shows it. Values are SI
inside and converted for the axes (ms, km/h, deg, mm, Wh/km).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from chassis_lib.road import class_limits
from chassis_lib.studies.tum2016 import CircularTest
from chassis_lib.studies.tum2016_verification import (
    DriveEnergySplit,
    binned_wheel_loads,
    samples_on_circle,
)

__all__ = [
    "DRIVE_ENERGY_COLOURS",
    "ROAD_TYPE_COLOURS",
    "plot_constant_radius_test",
    "plot_drive_energy_split",
    "plot_road_inputs",
    "plot_step_convergence",
]

#: Colours of the road types in the Fig. 11 inputs (others are grey).
ROAD_TYPE_COLOURS = {"urban": "tab:orange", "rural": "tab:green", "highway": "tab:blue"}

#: Colours of the groups of the drive-energy bars, in the order of
#: :data:`~chassis_lib.studies.tum2016_verification.DRIVE_ENERGY_GROUPS`, then
#: ``stored + residual``.
DRIVE_ENERGY_COLOURS = (
    "#4c72b0",
    "#8172b3",
    "#55a868",
    "#64b5cd",
    "#ccb974",
    "#937860",
    "#c44e52",
    "#dd8452",
    "0.7",
)


def plot_constant_radius_test(
    circular: CircularTest, local_gradient: np.ndarray, *, understeer_range: Sequence[float]
):
    """The ISO 4138 figure of a constant-radius run, on a new 2 x 2 figure.

    Top left: the steering-wheel angle over a_y with the Ackermann angle and the linear
    fit; top right: the side-slip angle; bottom left: the local understeer gradient on a
    symmetric-log axis (linear within +-1 deg/g) with the commonly cited range; bottom
    right: the four wheel loads over bins of 0.25 m/s^2 of the samples on the circle.

    Parameters
    ----------
    circular : CircularTest
        The run (:func:`chassis_lib.studies.tum2016.constant_radius_test`).
    local_gradient : numpy.ndarray
        Local understeer gradient per bin of the metrics [deg/g]
        (:func:`~chassis_lib.studies.tum2016_verification.local_understeer_gradient`).
    understeer_range : sequence of float
        Commonly cited understeer gradients of passenger cars, low and high [deg/g].

    Returns
    -------
    matplotlib.figure.Figure
    """
    m, deg = circular.metrics, np.degrees
    fit_ay = np.linspace(0.0, 4.0, 20)
    wheel_loads = binned_wheel_loads(samples_on_circle(circular.result.series))
    fig, axes = plt.subplots(2, 2, figsize=(12, 9), layout="constrained")
    (steer_ax, slip_ax), (gradient_ax, load_ax) = axes
    steer_ax.plot(m.lateral_acceleration, deg(m.steering_wheel_angle), "o", ms=3, label="model")
    steer_ax.axhline(
        deg(m.ackermann_steering_wheel_angle),
        color="k",
        ls="--",
        lw=1,
        label=f"Ackermann i_s l/R = {deg(m.ackermann_steering_wheel_angle):.1f} deg",
    )
    steer_ax.plot(
        fit_ay,
        deg(m.steering_intercept + m.steering_wheel_angle_gradient * fit_ay),
        "r-",
        lw=1.5,
        label=f"linear fit, K_us = {m.understeer_gradient_deg_per_g:.2f} deg/g",
    )
    steer_ax.set(
        xlabel="lateral acceleration a_y [m/s²]",
        ylabel="steering-wheel angle [deg]",
        title=f"ISO 4138, R = {m.radius:g} m: steering-wheel angle",
    )
    slip_ax.plot(m.lateral_acceleration, deg(m.sideslip), "o", ms=3, label="model")
    slip_ax.plot(
        fit_ay,
        deg(m.sideslip[0] + m.sideslip_gradient * (fit_ay - m.lateral_acceleration[0])),
        "r-",
        lw=1.5,
        label=f"slope {deg(m.sideslip_gradient):.2f} deg/(m/s²)",
    )
    slip_ax.axhline(0.0, color="0.5", lw=0.8)
    slip_ax.set(
        xlabel="lateral acceleration a_y [m/s²]",
        ylabel="side-slip angle β [deg]",
        title="side-slip angle at the centre of gravity",
    )
    gradient_ax.plot(m.lateral_acceleration, local_gradient, "o-", ms=3, label="local slope")
    gradient_ax.axhline(0.0, color="k", lw=0.8)
    gradient_ax.axhspan(
        *understeer_range,
        color="tab:green",
        alpha=0.15,
        label=f"commonly cited for cars, {understeer_range[0]:g}-{understeer_range[1]:g} deg/g",
    )
    gradient_ax.set_yscale("symlog", linthresh=1.0, linscale=0.8)  # linear within +-1 deg/g
    gradient_ax.set(
        ylim=(min(-1.0, 1.2 * np.nanmin(local_gradient)), 1.5 * np.nanmax(local_gradient)),
        xlabel="lateral acceleration a_y [m/s²]",
        ylabel="d(δ_sw/i_s)/da_y [deg/g]",
        title="local understeer gradient",
    )
    for wheel, style in (("fl", "b-"), ("fr", "b--"), ("rl", "r-"), ("rr", "r--")):
        load_ax.plot(wheel_loads.index, wheel_loads[f"fz_{wheel}"], style, label=f"F_z,{wheel}")
    load_ax.set(
        xlabel="lateral acceleration a_y [m/s²]",
        ylabel="wheel load F_z [N]",
        title="wheel loads on the circle (left turn: fl, rl inner)",
    )
    for axes_ in axes.flat:
        axes_.grid(True, alpha=0.3)
        axes_.legend(fontsize=8)
    fig.suptitle("ISO 4138 constant-radius cornering of the two-track model (Visio.M)")
    return fig


def plot_step_convergence(
    change: pd.DataFrame,
    residual: pd.Series,
    relative_residual: pd.Series,
    *,
    channels: Sequence[str],
    default_step: float,
    title: str,
):
    """The convergence figure of the step study, on a new figure of two panels.

    Left: ``|E(h) - E(h_min)| / E(h_min)`` per channel on log-log axes, with a first-order
    slope guide through the dampers' coarsest point; right: the ledger residual over the
    sources per step, each point labelled with the residual in joules.

    Parameters
    ----------
    change : pandas.DataFrame
        Relative change against the finest step [-]: channels (rows) by step [s].
    residual : pandas.Series
        Ledger residual per step [J].
    relative_residual : pandas.Series
        Residual over the sources per step [-]; its index is the steps run [s].
    channels : sequence of str
        Rows of ``change`` to draw (``chassis total`` in black); others are skipped.
    default_step : float
        The model's default step [s], marked by a dashed line.
    title : str
        Title of the figure.

    Returns
    -------
    matplotlib.figure.Figure
    """
    run_steps = sorted(relative_residual.index)
    finest = min(run_steps)
    fig, (conv_ax, res_ax) = plt.subplots(1, 2, figsize=(13, 6.2), layout="constrained")
    coarse = [h for h in run_steps if h > finest]
    for channel in channels:
        deviation = (
            np.abs(change.loc[channel, coarse].to_numpy()) if channel in change.index else []
        )
        if len(deviation) and (deviation > 0).any():
            style = "k-o" if channel == "chassis total" else "-o"
            conv_ax.loglog(np.array(coarse) * 1e3, deviation, style, ms=4, label=channel)
    guide_h = np.array([min(coarse), max(coarse)]) * 1e3
    guide_level = (
        float(np.abs(change.loc["dampers", max(coarse)])) if "dampers" in change.index else 1e-3
    )
    conv_ax.loglog(
        guide_h, guide_level * guide_h / guide_h[-1], "k:", lw=1.5, label="slope 1 (first order)"
    )
    conv_ax.axvline(default_step * 1e3, color="0.5", ls="--", lw=1)
    conv_ax.text(default_step * 1e3, 1.5e-7, " default step", color="0.3", fontsize=8)
    conv_ax.set(
        xlabel="integration step h [ms]",
        ylabel="|E(h) - E(h_min)| / E(h_min) [-]",
        title=f"deviation from the finest step ({1e3 * finest:g} ms)",
    )
    conv_ax.grid(True, which="both", alpha=0.3)
    conv_ax.legend(fontsize=8, ncol=3, loc="upper center", bbox_to_anchor=(0.5, -0.14))
    res_ax.semilogx(
        np.array(run_steps) * 1e3,
        1e4 * relative_residual[run_steps].to_numpy(),
        "o-",
        color="tab:red",
    )
    res_ax.axhline(0.0, color="k", lw=0.8)
    res_ax.axvline(default_step * 1e3, color="0.5", ls="--", lw=1)
    for h in run_steps:
        res_ax.annotate(
            f"{residual[h]:.0f} J",
            (h * 1e3, 1e4 * relative_residual[h]),
            textcoords="offset points",
            xytext=(4, 6),
            fontsize=8,
        )
    res_ax.set(
        xlabel="integration step h [ms]",
        ylabel="ledger residual / sources [1e-4]",
        title="ledger residual (criterion: |residual| <= 1e-3 of the sources)",
    )
    res_ax.grid(True, which="both", alpha=0.3)
    step_ticks = np.array(run_steps) * 1e3
    for axis in (conv_ax, res_ax):
        axis.set_xscale("log")
        axis.set_xticks(step_ticks, labels=[f"{h:g}" for h in step_ticks])
        axis.minorticks_off()
    fig.suptitle(title)
    return fig


def plot_drive_energy_split(split: DriveEnergySplit, *, title: str, min_share: float = 3.0):
    """Stacked bars of the drive energy per distance, one bar per column of the split.

    Parameters
    ----------
    split : DriveEnergySplit
        :func:`~chassis_lib.studies.tum2016_verification.drive_energy_split`.
    title : str
        Title of the axes.
    min_share : float
        Segments above this share of their bar [%] are labelled with it.

    Returns
    -------
    matplotlib.figure.Figure
    """
    per_km, shares = split.per_km, split.shares
    columns = list(per_km.columns)
    fig, ax = plt.subplots(figsize=(11, 5.5), layout="constrained")
    bottom = np.zeros(len(columns))
    for (name, row), colour in zip(per_km.iterrows(), DRIVE_ENERGY_COLOURS, strict=True):
        ax.bar(columns, row.to_numpy(), bottom=bottom, color=colour, label=name, width=0.6)
        for i, column in enumerate(columns):
            if shares.loc[name, column] > min_share:
                ax.text(
                    i,
                    bottom[i] + row[column] / 2,
                    f"{shares.loc[name, column]:.1f} %",
                    ha="center",
                    va="center",
                    fontsize=8,
                    color="white",
                )
        bottom = bottom + row.to_numpy()
    ax.set(ylabel="energy at the differential outputs [Wh/km]", title=title)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    ax.grid(True, axis="y", alpha=0.3)
    return fig


def plot_road_inputs(
    cycle,
    fine,
    lateral,
    road,
    *,
    spatial_frequency: np.ndarray,
    psd: Mapping[str, np.ndarray],
    coherence: np.ndarray,
    fit_band: Sequence[float],
    share: pd.Series,
    equal_share: float,
):
    """The Fig. 11 inputs of the substitute drive, on a new 3 x 2 figure.

    Speed over time and yaw rate over distance by road type; the first 100 m of the left
    and right track; their Welch PSD against G_d(n) and the ISO 8608 bands of classes A to
    C; the left/right coherence against the isotropic model; the share of the distance
    per road type against the paper's equal lengths.

    Parameters
    ----------
    cycle : DriveCycle
        The drive cycle (phases and name).
    fine : DriveCycle
        The cycle resampled for the lateral profile (time [s], speed [m/s]).
    lateral : LateralProfile
        The lateral profile of ``fine`` (distance [m], yaw rate [rad/s], road type).
    road : RoadProfile
        The ISO 8608 profile (distance, left and right elevation [m]).
    spatial_frequency : numpy.ndarray
        Frequencies of the Welch estimates [cycles/m].
    psd : mapping
        ``left`` and ``right`` Welch PSD estimates [m^3].
    coherence : numpy.ndarray
        Magnitude-squared coherence estimate of the two tracks [-].
    fit_band : sequence of float
        Band of the PSD fits, low and high [cycles/m], drawn dotted.
    share : pandas.Series
        Share of the distance per road type [%].
    equal_share : float
        The paper's share of each road type [-].

    Returns
    -------
    matplotlib.figure.Figure
    """
    n, psd_left, psd_right = spatial_frequency, psd["left"], psd["right"]
    colours = ROAD_TYPE_COLOURS
    fig, axes = plt.subplots(3, 2, figsize=(12, 11), layout="constrained")
    (speed_ax, yaw_ax), (profile_ax, psd_ax), (coherence_ax, share_ax) = axes
    for road_type in cycle.road_type_names:
        mask = lateral.road_type == road_type
        colour = colours.get(road_type, "0.3")
        speed_ax.plot(
            np.where(mask, fine.time, np.nan), 3.6 * fine.speed, color=colour, lw=0.9,
            label=road_type,
        )  # fmt: skip
        yaw_ax.plot(
            np.where(mask, lateral.distance / 1e3, np.nan), np.degrees(lateral.yaw_rate),
            color=colour, lw=0.7, label=road_type,
        )  # fmt: skip
    for phase in cycle.phase_names[1:]:
        speed_ax.axvline(cycle.time[cycle.phase == phase][0], color="0.5", lw=0.6, ls=":")
    speed_ax.set(
        xlabel="time [s]", ylabel="speed [km/h]", title=f"{cycle.name}: speed by road type"
    )
    yaw_ax.set(xlabel="distance [km]", ylabel="yaw rate [deg/s]", title="synthetic yaw rate v·κ(s)")
    excerpt = road.distance <= 100.0
    profile_ax.plot(road.distance[excerpt], 1e3 * road.left[excerpt], label="left track")
    profile_ax.plot(road.distance[excerpt], 1e3 * road.right[excerpt], label="right track")
    profile_ax.set(
        xlabel="distance [m]",
        ylabel="elevation [mm]",
        title=f"ISO 8608 class {road.road_class}, first 100 m (track width {road.track_width:g} m)",
    )
    band_n = np.geomspace(road.band[0], road.band[1], 200)
    for band_class, shade in (("A", "tab:blue"), ("B", "tab:green"), ("C", "tab:red")):
        low, high = class_limits(band_class)
        psd_ax.fill_between(
            band_n, low * (band_n / 0.1) ** -2.0, high * (band_n / 0.1) ** -2.0, color=shade,
            alpha=0.3 if band_class == "B" else 0.12, lw=0, label=f"class {band_class} band",
        )  # fmt: skip
    generated = (n >= road.band[0]) & (n <= road.band[1])
    inside = (n >= fit_band[0]) & (n <= fit_band[1])
    # the estimates lie on G_d: log-spaced points as open markers (left and right alternate)
    band_index = np.flatnonzero(generated)
    shown = np.unique(np.geomspace(band_index[0], band_index[-1], 60).round().astype(int))
    left_ratio = psd_left[inside] / road.psd(n[inside])
    right_ratio = psd_right[inside] / road.psd(n[inside])
    for track, ratio, marker, points in (
        ("left", left_ratio, "o", shown[::2]),
        ("right", right_ratio, "s", shown[1::2]),
    ):
        psd_ax.loglog(
            n[points],
            psd[track][points],
            marker,
            ms=4,
            mfc="none",
            label=f"Welch, {track} (/G_d {ratio.min():.2f}-{ratio.max():.2f})",
        )
    psd_ax.loglog(band_n, road.psd(band_n), "k-", lw=0.8, label=f"G_d(n), class {road.road_class}")
    psd_ax.axvspan(*fit_band, color="none", ec="0.4", ls=":", lw=0.8)
    psd_ax.set(
        xlim=(0.005, 5),
        ylim=(1e-9, 1e-2),
        xlabel="spatial frequency n [cycles/m]",
        ylabel="displacement PSD G_d [m³]",
        title="PSD against the ISO 8608 class bands",
    )
    psd_ax.legend(fontsize=8)
    coherence_ax.semilogx(n[generated], coherence[generated], lw=0.8, label="Welch estimate")
    coherence_ax.semilogx(
        n[generated], road.coherence(n[generated]) ** 2, "k--", label="isotropic model γ²"
    )
    coherence_ax.set(
        xlim=(0.005, 5),
        xlabel="spatial frequency n [cycles/m]",
        ylabel="magnitude-squared coherence [-]",
        title=f"left/right coherence in the generated band (track width {road.track_width:g} m)",
    )
    share_ax.bar(share.index, share, color=[colours.get(t, "0.3") for t in share.index])
    share_ax.axhline(100 * equal_share, color="k", ls="--", lw=1, label="paper: equal lengths")
    share_ax.set(ylabel="share of the distance [%]", title=f"distance per road type ({cycle.name})")
    for axes_ in (speed_ax, yaw_ax, profile_ax, coherence_ax, share_ax):
        axes_.legend(fontsize=8)
        axes_.grid(True, alpha=0.3)
    psd_ax.grid(True, which="both", alpha=0.2)
    fig.suptitle("tum2016 Fig. 11 inputs with the public substitute (WLTC class 3, ISO 8608)")
    return fig
