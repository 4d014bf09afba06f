"""The checks of tum2016 part 2 that are not the drives of Figs. 12-13: the verification
manoeuvres of the two-track model, its integration step, the Fig. 11 inputs and the tyre
characteristics, as the tables and scorecards their notebooks show.

The manoeuvres themselves (:func:`~chassis_lib.studies.tum2016.constant_radius_test`,
:func:`~chassis_lib.studies.tum2016.step_steer_test`) and the drives
(:func:`~chassis_lib.studies.tum2016.drive_summary`) are in :mod:`chassis_lib.studies.tum2016`;
this module evaluates them, and :mod:`chassis_lib.viz.tum2016_verification` draws them.

* ISO 4138 and ISO 7401 (``two_track_verification``): :func:`samples_on_circle`,
  :func:`circle_characteristics`, :func:`local_understeer_gradient`,
  :func:`binned_wheel_loads`, :func:`toe_sensitivity`, :func:`left_right_symmetry`,
  :func:`run_in_drift`, :func:`single_track_yaw_gain`, :func:`step_steer_table` and
  :func:`verification_scorecard`.
* The integration step and the ledger of the whole drive (``two_track_convergence``):
  :func:`drive_energy_split` (the groups of :data:`DRIVE_ENERGY_GROUPS`) and
  :func:`convergence_scorecard`.
* The Fig. 11 inputs (``fig11_road_inputs``): :func:`road_inputs_scorecard`.
* The tyre (``tire_characteristics``, ``tire_visio_m``):
  :func:`tyre_characteristics_scorecard` and :func:`visio_m_tyre_scorecard`.

Angles are in radians and energies in joules inside; the tables give the units of their
columns (degrees, kJ, Wh/km where the notebooks show them).

References
----------
.. [1] tum2016, Sections 3.1 (verification), 3.2.2 (tyre losses), 3.3 (driving data),
   3.4.1 (rolling resistance) and 5 (the tyre's stiffness).
.. [2] ISO 4138 (steady-state circular driving) and ISO 7401 (lateral transient
   response), as used in tum2016 Section 3.1.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import NamedTuple

import numpy as np
import pandas as pd

from chassis_lib.road import class_psd_level
from chassis_lib.scorecard import Scorecard
from chassis_lib.studies.tum2016 import CircularTest, StepSteerTest, constant_radius_test
from chassis_lib.units import STANDARD_GRAVITY
from chassis_lib.vehicles.manoeuvres import CircularMetrics
from chassis_lib.vehicles.two_track import TwoTrackVehicle, load_vehicle, simulate_manoeuvre

__all__ = [
    "DRIVE_ENERGY_GROUPS",
    "PLAUSIBILITY_REFERENCE",
    "TOE_VARIANTS",
    "DriveEnergySplit",
    "LeftRightSymmetry",
    "binned_wheel_loads",
    "circle_characteristics",
    "convergence_scorecard",
    "drive_energy_split",
    "left_right_symmetry",
    "local_understeer_gradient",
    "road_inputs_scorecard",
    "run_in_drift",
    "samples_on_circle",
    "single_track_yaw_gain",
    "step_steer_table",
    "toe_sensitivity",
    "tyre_characteristics_scorecard",
    "verification_scorecard",
    "visio_m_tyre_scorecard",
]

# --- ISO 4138 and ISO 7401 (Section 3.1) ----------------------------------------------------

#: The reference of the verification rows: tum2016 gives no number for its verification.
PLAUSIBILITY_REFERENCE = (
    "plausibility: typical passenger-car values or the model's own symmetry and ledger"
)

#: The toe kinematics and compliance switched off in the sensitivity of the ISO 4138 run:
#: label -> the chassis parameters set to zero (``TwoTrackVehicle.with_chassis``).
TOE_VARIANTS: dict[str, dict[str, float]] = {
    "baseline (assumed K&C)": {},
    "no kinematic toe": {"toe_gradient_front": 0.0, "toe_gradient_rear": 0.0},
    "no compliance toe": {
        "compliance_toe_lateral_front": 0.0,
        "compliance_toe_lateral_rear": 0.0,
        "compliance_toe_longitudinal": 0.0,
    },
}
TOE_VARIANTS["no kinematic and no compliance toe"] = {
    **TOE_VARIANTS["no kinematic toe"],
    **TOE_VARIANTS["no compliance toe"],
}


def samples_on_circle(
    series: pd.DataFrame, *, settle_time: float = 5.0, tolerance: float = 0.02
) -> pd.DataFrame:
    """The recorded samples of an ISO 4138 run at which the vehicle holds the circle.

    Parameters
    ----------
    series : pandas.DataFrame
        ``SimulationResult.series`` of :func:`~chassis_lib.studies.tum2016.constant_radius_test`
        (index: time [s]; columns ``yaw_rate`` and ``lateral_reference`` [rad/s]).
    settle_time : float
        Samples up to this time [s] are the turn-in and left out.
    tolerance : float
        Largest relative deviation of the yaw rate from the reference ``v / R`` [-].

    Returns
    -------
    pandas.DataFrame
        The rows of ``series`` after ``settle_time`` whose yaw rate is within
        ``tolerance`` of ``v / R``; the last one is the limit the vehicle holds.
    """
    tracking = (series.yaw_rate - series.lateral_reference).abs() < tolerance * (
        series.lateral_reference.abs()
    )
    return series[(series.index > settle_time) & tracking]


def circle_characteristics(metrics: CircularMetrics) -> pd.DataFrame:
    """The ISO 4138 characteristic values as a one-column table (column ``value``).

    Parameters
    ----------
    metrics : CircularMetrics
        The evaluation of the run (``CircularTest.metrics``).

    Returns
    -------
    pandas.DataFrame
        Understeer gradient [deg/g and rad/(m/s^2)], side-slip and steering-wheel angle
        gradients [deg/(m/s^2)], Ackermann and fitted zero-a_y steering-wheel angles
        [deg], characteristic and critical speeds [km/h] (NaN where they do not exist)
        and the largest a_y held [m/s^2]; the unit is in each row's label.
    """
    m = metrics
    values = [
        m.understeer_gradient_deg_per_g,
        m.understeer_gradient,
        np.degrees(m.sideslip_gradient),
        np.degrees(m.steering_wheel_angle_gradient),
        np.degrees(m.ackermann_steering_wheel_angle),
        np.degrees(m.steering_intercept),
        3.6 * m.characteristic_speed if m.characteristic_speed is not None else np.nan,
        3.6 * m.critical_speed if m.critical_speed is not None else np.nan,
        m.max_lateral_acceleration,
    ]
    labels = [
        "understeer gradient K_us [deg/g]",
        "understeer gradient K_us [rad/(m/s²)]",
        "side-slip gradient dβ/da_y [deg/(m/s²)]",
        "steering-wheel angle gradient [deg/(m/s²)]",
        "Ackermann steering-wheel angle i_s l/R [deg]",
        "fitted steering-wheel angle at a_y = 0 [deg]",
        "characteristic speed sqrt(l/K_us) [km/h]",
        "critical speed sqrt(-l/K_us) [km/h]",
        "largest a_y held on the circle [m/s²]",
    ]
    return pd.DataFrame({"value": values}, index=labels)


def local_understeer_gradient(metrics: CircularMetrics, steering_ratio: float) -> np.ndarray:
    """The local understeer gradient ``d(delta_sw / i_s)/d(a_y)`` of the binned ISO 4138
    curve [deg/g], one value per bin of ``metrics.lateral_acceleration``.

    Parameters
    ----------
    metrics : CircularMetrics
        The evaluation of the run, with the binned curves.
    steering_ratio : float
        Steering ratio i_s [-].
    """
    slope = np.gradient(metrics.steering_wheel_angle / steering_ratio, metrics.lateral_acceleration)
    return np.degrees(slope) * STANDARD_GRAVITY


def binned_wheel_loads(samples: pd.DataFrame, bin_width: float = 0.25) -> pd.DataFrame:
    """Mean wheel loads F_z [N] of the samples on the circle over bins of a_y.

    Parameters
    ----------
    samples : pandas.DataFrame
        Recorded samples (:func:`samples_on_circle`), columns ``ay`` [m/s^2] and
        ``fz_fl``, ``fz_fr``, ``fz_rl``, ``fz_rr`` [N].
    bin_width : float
        Width of the a_y bins [m/s^2].

    Returns
    -------
    pandas.DataFrame
        Index: the bin centre [m/s^2]; columns: the four wheel loads [N].
    """
    bins = (samples.ay / bin_width).round() * bin_width
    return samples.groupby(bins)[["fz_fl", "fz_fr", "fz_rl", "fz_rr"]].mean()


def toe_sensitivity(
    vehicle: TwoTrackVehicle,
    *,
    baseline: CircularTest | None = None,
    variants: Mapping[str, Mapping[str, float]] | None = None,
    **circle: float,
) -> pd.DataFrame:
    """The ISO 4138 run repeated with the assumed toe terms switched off.

    Parameters
    ----------
    vehicle : TwoTrackVehicle
        The vehicle with its assumed kinematics and compliance.
    baseline : CircularTest, optional
        The run of ``vehicle`` itself, if already done (the variant without changes).
    variants : mapping, optional
        Label -> chassis parameters to replace (default :data:`TOE_VARIANTS`).
    **circle
        The arguments of :func:`~chassis_lib.studies.tum2016.constant_radius_test`
        (``radius`` [m], ``start_speed`` [m/s], ``acceleration`` [m/s^2], ``duration``
        [s], ``dt`` [s]).

    Returns
    -------
    pandas.DataFrame
        One row per variant: K_us [deg/g], dβ/da_y [deg/(m/s^2)], the largest a_y held
        [m/s^2] and the ledger's relative residual [-].
    """
    rows = {}
    for label, changes in (TOE_VARIANTS if variants is None else variants).items():
        if not changes and baseline is not None:
            run = baseline
        else:
            car = vehicle.with_chassis(**changes) if changes else vehicle
            run = constant_radius_test(car, **circle)
        rows[label] = {
            "K_us [deg/g]": run.metrics.understeer_gradient_deg_per_g,
            "dβ/da_y [deg/(m/s²)]": np.degrees(run.metrics.sideslip_gradient),
            "largest a_y held [m/s²]": run.metrics.max_lateral_acceleration,
            "ledger residual [-]": run.result.ledger.relative_residual,
        }
    return pd.DataFrame.from_dict(rows, orient="index")


class LeftRightSymmetry(NamedTuple):
    """Left and right turns on the circle at the same a_y (:func:`left_right_symmetry`).

    Attributes
    ----------
    table : pandas.DataFrame
        Index (vehicle, turn); columns ``|a_y| [m/s²]`` and ``|steering-wheel angle|
        [deg]``, means over the end of each run.
    asymmetry_deg : float
        Right minus left steering-wheel angle with the assumed K&C [deg].
    asymmetry_without_compliance_deg : float
        The same without the lateral compliance toe [deg].
    mean_angle_deg : float
        Mean of the left and right steering-wheel angle with the assumed K&C [deg].
    lateral_acceleration : float
        The a_y of the runs [m/s^2].
    """

    table: pd.DataFrame
    asymmetry_deg: float
    asymmetry_without_compliance_deg: float
    mean_angle_deg: float
    lateral_acceleration: float


def left_right_symmetry(
    vehicle: TwoTrackVehicle,
    *,
    radius: float,
    lateral_acceleration: float,
    dt: float | None = None,
    duration: float = 40.0,
    average_from: float = 30.0,
) -> LeftRightSymmetry:
    """Drive a left and a right circle at constant speed ``sqrt(a_y R)``, with the assumed
    K&C and without the lateral compliance toe, and compare the steering-wheel angles.

    Parameters
    ----------
    vehicle : TwoTrackVehicle
        The vehicle with its assumed kinematics and compliance.
    radius : float
        Circle radius R [m].
    lateral_acceleration : float
        Steady lateral acceleration of the runs [m/s^2].
    dt : float, optional
        Integration step [s].
    duration : float
        Length of each run [s]; the yaw rate is ramped in over the first 2 s.
    average_from : float
        The table's means are over the samples after this time [s].
    """
    time = np.arange(0.0, duration + 1e-9, 0.05)
    speed = np.full_like(time, np.sqrt(lateral_acceleration * radius))
    compliance_off = vehicle.with_chassis(
        compliance_toe_lateral_front=0.0, compliance_toe_lateral_rear=0.0
    )
    rows = {}
    for car_label, car in (("assumed K&C", vehicle), ("no lateral compliance toe", compliance_off)):
        for turn, sign in (("left", 1.0), ("right", -1.0)):
            run = simulate_manoeuvre(
                car,
                time=time,
                speed=speed,
                yaw_rate=sign * speed / radius * np.clip(time / 2.0, 0.0, 1.0),
                dt=dt,
                record_interval=0.05,
                progress=False,
            )
            tail = run.series[run.series.index > average_from]
            rows[(car_label, turn)] = {
                "|a_y| [m/s²]": abs(tail.ay.mean()),
                "|steering-wheel angle| [deg]": abs(np.degrees(tail.steering_wheel_angle.mean())),
            }
    table = pd.DataFrame.from_dict(rows, orient="index")
    angles = table["|steering-wheel angle| [deg]"]
    left_right = angles.xs("assumed K&C", level=0)
    without = angles.xs("no lateral compliance toe", level=0)
    return LeftRightSymmetry(
        table,
        float(left_right["right"] - left_right["left"]),
        float(without["right"] - without["left"]),
        float(left_right.mean()),
        lateral_acceleration,
    )


def run_in_drift(step: StepSteerTest, window: tuple[float, float] = (0.4, 0.1)) -> pd.Series:
    """Mean yaw rate [rad/s] and lateral acceleration [m/s^2] of the straight run-in of a
    step steer, with the steering wheel centred.

    Parameters
    ----------
    step : StepSteerTest
        The step-steer run.
    window : tuple of float
        The run-in averaged: from ``window[0]`` to ``window[1]`` seconds before the time
        origin t0 of the step.

    Returns
    -------
    pandas.Series
        ``yaw_rate`` [rad/s] and ``ay`` [m/s^2].
    """
    t0 = step.yaw_rate.time_origin
    run_in = step.result.series.loc[t0 - window[0] : t0 - window[1]]
    return pd.Series({"yaw_rate": run_in.yaw_rate.mean(), "ay": run_in.ay.mean()})


def single_track_yaw_gain(
    speed: float, steering_ratio: float, wheelbase: float, understeer_gradient: float = 0.0
) -> float:
    """Steady yaw-rate gain of the linear single-track model per steering-wheel angle,
    ``v / (i_s (l + K_us v^2))`` [1/s].

    Parameters
    ----------
    speed : float
        Speed v [m/s].
    steering_ratio : float
        Steering ratio i_s [-].
    wheelbase : float
        Wheel base l [m].
    understeer_gradient : float
        K_us [rad/(m/s^2)]; 0 gives the neutral-steer gain ``v / (i_s l)``.
    """
    if understeer_gradient == 0.0:
        return speed / (steering_ratio * wheelbase)
    return speed / (steering_ratio * (wheelbase + understeer_gradient * speed**2))


def step_steer_table(step: StepSteerTest) -> pd.DataFrame:
    """The ISO 7401 characteristic values of the yaw rate and the lateral acceleration.

    Parameters
    ----------
    step : StepSteerTest
        The step-steer run.

    Returns
    -------
    pandas.DataFrame
        Columns ``yaw rate`` and ``lateral acceleration``; rows: response time T_90 and
        peak response time from t0 [s], 10-90 % rise time [s], overshoot [%], steady and
        peak increments [deg/s | m/s^2] and the steady gain per rad of steering-wheel
        angle [1/s | m/s^2 per rad].
    """
    yaw, lat = step.yaw_rate, step.lateral_acceleration
    return pd.DataFrame(
        {
            "yaw rate": [
                yaw.response_time,
                yaw.rise_time,
                yaw.peak_response_time,
                100 * yaw.overshoot,
                np.degrees(yaw.steady_state_response),
                np.degrees(yaw.peak_response),
                yaw.steady_state_gain,
            ],
            "lateral acceleration": [
                lat.response_time,
                lat.rise_time,
                lat.peak_response_time,
                100 * lat.overshoot,
                lat.steady_state_response,
                lat.peak_response,
                lat.steady_state_gain,
            ],
        },
        index=[
            "response time T_90 (from t0) [s]",
            "rise time 10-90 % [s]",
            "peak response time (from t0) [s]",
            "overshoot [%]",
            "steady-state response, increment [deg/s | m/s²]",
            "peak response, increment [deg/s | m/s²]",
            "steady-state gain per rad steering-wheel angle [1/s | m/s² per rad]",
        ],
    )


def verification_scorecard(
    vehicle: TwoTrackVehicle,
    circular: CircularTest,
    step: StepSteerTest,
    *,
    step_speed: float,
    sensitivity: pd.DataFrame,
    symmetry: LeftRightSymmetry,
    understeer_range: Sequence[float],
    yaw_response_time_range: Sequence[float],
) -> Scorecard:
    """The scorecard of the two-track verification (tum2016 Section 3.1), not yet written.

    tum2016 reports no numbers for its verification, so every row is a plausibility
    check (:data:`PLAUSIBILITY_REFERENCE`) or a value recorded as an input.

    Parameters
    ----------
    vehicle : TwoTrackVehicle
        The vehicle of the runs.
    circular : CircularTest
        The ISO 4138 run of ``vehicle``.
    step : StepSteerTest
        The ISO 7401 run of ``vehicle``.
    step_speed : float
        Speed of the step steer [m/s].
    sensitivity : pandas.DataFrame
        :func:`toe_sensitivity` (first row the baseline, last all toe terms off).
    symmetry : LeftRightSymmetry
        :func:`left_right_symmetry`.
    understeer_range : sequence of float
        Commonly cited understeer gradients of passenger cars, low and high [deg/g].
    yaw_response_time_range : sequence of float
        Commonly cited yaw-rate response times of a step steer, low and high [s].
    """
    m, yaw = circular.metrics, step.yaw_rate
    main, chassis = vehicle.main, vehicle.chassis
    rear_share = main.rear_axle_load / main.weight
    last_held = samples_on_circle(circular.result.series).iloc[-1]
    k_change = sensitivity["K_us [deg/g]"].iloc[-1] - sensitivity["K_us [deg/g]"].iloc[0]
    drift_yaw = np.degrees(run_in_drift(step)["yaw_rate"])
    single_track_gain = single_track_yaw_gain(
        step_speed, chassis.steering_ratio, main.wheelbase, m.understeer_gradient
    )
    neutral_gain = single_track_yaw_gain(step_speed, chassis.steering_ratio, main.wheelbase)
    residuals = {
        "ISO 4138 circle": circular.result.ledger.relative_residual,
        "ISO 7401 step steer": step.result.ledger.relative_residual,
    }
    low, high = understeer_range[0], understeer_range[1]
    t_low, t_high = yaw_response_time_range[0], yaw_response_time_range[1]
    card = Scorecard("tum2016", "two_track_verification")
    item, reference = "Section 3.1", PLAUSIBILITY_REFERENCE
    card.check(
        item,
        "the model is stable and holds the 40 m circle up to a_y >= 6 m/s^2",
        1.0,
        float(m.max_lateral_acceleration >= 6.0),
        "-",
        reference=reference,
        must_match=True,
        note=(
            f"ISO 4138 speed ramp: the yaw rate tracks v/R within 2 % up to "
            f"a_y = {m.max_lateral_acceleration:.2f} m/s^2 (v = {3.6 * last_held.u:.1f} km/h)"
        ),
    )
    card.add(
        item,
        "ISO 4138 understeer gradient K_us (fit over |a_y| <= 4 m/s^2)",
        None,
        m.understeer_gradient_deg_per_g,
        "deg/g",
        kind="input",
        note="the paper gives no number; depends mostly on the assumed K&C (see the sensitivity)",
    )
    card.check(
        item,
        f"the understeer gradient is in the range of passenger cars "
        f"({low:g}-{high:g} deg/g, as commonly cited)",
        1.0,
        float(low <= m.understeer_gradient_deg_per_g <= high),
        "-",
        reference=reference,
        must_match=False,
        note=(
            f"K_us = {m.understeer_gradient_deg_per_g:.3f} deg/g, near neutral: rear-heavy car "
            f"({100 * rear_share:.0f} % rear), same tyre front and rear, assumed K&C; switching "
            f"all toe K&C off changes it by {k_change:+.3f} deg/g"
        ),
    )
    card.add(
        item,
        "ISO 4138 side-slip gradient (fit over |a_y| <= 4 m/s^2)",
        None,
        np.degrees(m.sideslip_gradient),
        "deg/(m/s^2)",
        kind="input",
        note="the paper gives no number",
    )
    card.check(
        item,
        "the steady-state steering-wheel angle on the circle is the same for left and right turns "
        "(within 0.5 %)",
        1.0,
        float(abs(symmetry.asymmetry_deg) <= 0.005 * symmetry.mean_angle_deg),
        "-",
        reference=reference,
        must_match=False,
        note=(
            f"at a_y = {symmetry.lateral_acceleration:g} m/s^2: right minus left "
            f"{symmetry.asymmetry_deg:+.3f} deg, without the lateral compliance toe "
            f"{symmetry.asymmetry_without_compliance_deg:+.3f} deg; "
            f"straight run-in of the step steer: yaw rate {drift_yaw:+.3f} deg/s"
        ),
    )
    card.add(
        item,
        "ISO 7401 yaw-rate response time (80 km/h, 4 m/s^2)",
        None,
        yaw.response_time,
        "s",
        kind="input",
        note="the paper gives no number",
    )
    card.check(
        item,
        f"the yaw rate responds to a step steer within {t_low:g}-{t_high:g} s "
        "(typical passenger-car range)",
        1.0,
        float(t_low <= yaw.response_time <= t_high),
        "-",
        reference=reference,
        must_match=False,
        note=(
            f"T_90 = {yaw.response_time:.3f} s, peak after {yaw.peak_response_time:.3f} s, "
            f"overshoot {100 * yaw.overshoot:.1f} %"
        ),
    )
    card.check(
        item,
        "the steady yaw-rate gain of the step steer agrees with the linear single-track value "
        "v/(i_s (l + K_us v^2)) within 5 %",
        1.0,
        float(abs(yaw.steady_state_gain / single_track_gain - 1.0) <= 0.05),
        "-",
        reference=reference,
        must_match=False,
        note=(
            f"{yaw.steady_state_gain:.4f} vs {single_track_gain:.4f} 1/s with the ISO 4138 K_us "
            f"(neutral steer {neutral_gain:.4f} 1/s): a consistency check between the manoeuvres"
        ),
    )
    card.check(
        item,
        "the energy ledger of both manoeuvres closes to 0.1 %",
        1.0,
        float(max(abs(v) for v in residuals.values()) <= 1e-3),
        "-",
        reference=reference,
        must_match=True,
        note=", ".join(f"{k}: {v:.1e}" for k, v in residuals.items()),
    )
    return card


# --- the integration step and the ledger of the whole drive ---------------------------------

#: The groups of the drive-energy bars: group -> ledger channels (the dampers net of any
#: recovered energy). The chassis groups are all but aerodynamics and the friction brakes.
DRIVE_ENERGY_GROUPS: dict[str, list[str]] = {
    "tyre rolling resistance": ["rolling_resistance"],
    "tyre slip (lateral + longitudinal)": ["tire_lateral_slip", "tire_longitudinal_slip"],
    "dampers": ["dampers"],
    "wheel bearings": ["bearings"],
    "drive shafts": ["drive_shafts"],
    "brake drag, camber, toe, steering": [
        "brake_drag",
        "tire_camber",
        "tire_toe",
        "power_steering",
    ],
    "aerodynamics": ["aerodynamic_drag"],
    "friction brakes": ["brakes"],
}


class DriveEnergySplit(NamedTuple):
    """Where the drive energy goes, per road type (:func:`drive_energy_split`).

    Attributes
    ----------
    energy : pandas.DataFrame
        Rows: the groups of :data:`DRIVE_ENERGY_GROUPS` and ``stored + residual``;
        columns: the road types and ``whole drive`` [J].
    per_km : pandas.DataFrame
        The same per distance [Wh/km].
    shares : pandas.DataFrame
        The same in per cent of each column's sum [%].
    """

    energy: pd.DataFrame
    per_km: pd.DataFrame
    shares: pd.DataFrame


def drive_energy_split(by_type: pd.DataFrame, type_distance: pd.Series) -> DriveEnergySplit:
    """Group the ledger channels of a drive per road type for the stacked bars.

    Parameters
    ----------
    by_type : pandas.DataFrame
        Ledger channels (rows, with ``damper_recovered`` and ``sources - losses``) per
        road type and ``whole drive`` (columns) [J].
    type_distance : pandas.Series
        Distance per column of ``by_type`` [m].
    """
    columns = list(by_type.columns)
    split = pd.DataFrame(
        {
            g: by_type.loc[c].sum() - (by_type.loc["damper_recovered"] if g == "dampers" else 0.0)
            for g, c in DRIVE_ENERGY_GROUPS.items()
        }
    ).T[columns]
    split.loc["stored + residual"] = by_type.loc["sources - losses"]
    per_km = split / 3.6 / type_distance[columns]
    shares = 100 * split / split.sum()
    return DriveEnergySplit(split, per_km, shares)


def convergence_scorecard(
    change: pd.DataFrame,
    residual: pd.Series,
    relative_residual: pd.Series,
    sources: pd.Series,
    *,
    default_step: float,
) -> Scorecard:
    """The scorecard of the step study and the ledger of the whole drive, not yet written.

    Parameters
    ----------
    change : pandas.DataFrame
        Relative change of each channel (rows) against the finest step, per step
        (columns [s]) [-]; rows ``chassis total`` and ``dampers`` are used.
    residual : pandas.Series
        Ledger residual per step [J].
    relative_residual : pandas.Series
        Residual over the sources per step [-]; its index is the steps run [s].
    sources : pandas.Series
        Sources of the ledger per step [J].
    default_step : float
        The model's default step [s] (one of the steps run).
    """
    run_steps = sorted(relative_residual.index)
    finest = min(run_steps)
    chassis_change = float(change.loc["chassis total", default_step])
    damper_change = float(change.loc["dampers", default_step])
    energy_reference = "energy conservation (the book's criterion: 0.1 % of the sources)"
    step_reference = "step convergence (the finest step of the study)"
    card = Scorecard("tum2016", "two_track_convergence")
    card.check(
        "Section 3.2",
        "energy ledger of the whole drive: residual / sources at the default step",
        0.0,
        relative_residual[default_step],
        "-",
        reference=energy_reference,
        abs_tol=1e-3,
        note=(
            "the paper shows no energy balance; the book requires the ledger (sources - losses - "
            f"stored) to close to 0.1 % of the sources. Residual {residual[default_step]:.0f} J "
            f"of {sources[default_step] / 1e6:.3f} MJ at {1e3 * default_step:g} ms"
        ),
    )
    card.check(
        "Section 3.1",
        f"chassis losses at the default step {1e3 * default_step:g} ms over those at the finest "
        f"step {1e3 * finest:g} ms",
        1.0,
        1.0 + chassis_change,
        "-",
        reference=step_reference,
        abs_tol=0.01,
        note=(
            "the paper gives no solver or step; reference is the book's finest step. The default "
            "step of chassis_lib.vehicles.two_track rests on this row (within 1 %)"
        ),
    )
    card.check(
        "Section 3.1",
        f"damper energy at the default step {1e3 * default_step:g} ms over that at the finest step",
        1.0,
        1.0 + damper_change,
        "-",
        reference=step_reference,
        abs_tol=0.01,
        must_match=False,
        note=(
            "the most step-sensitive channel (road-excited wheel hop); converges faster than "
            "first order"
        ),
    )
    for h in run_steps:
        card.check(
            "Section 3.2",
            f"ledger residual / sources at the step {1e3 * h:g} ms",
            0.0,
            relative_residual[h],
            "-",
            reference=energy_reference,
            abs_tol=1e-3,
            must_match=False,
            note=f"residual {residual[h]:.0f} J; the book's criterion is 0.1 % of the sources",
        )
    return card


# --- the Fig. 11 inputs (Section 3.3) -------------------------------------------------------


def road_inputs_scorecard(
    cycle,
    road,
    lateral,
    *,
    fit_left: Sequence[float],
    fit_right: Sequence[float],
    fit_band: Sequence[float],
) -> Scorecard:
    """The scorecard of the Fig. 11 inputs (tum2016 Section 3.3), not yet written.

    Parameters
    ----------
    cycle : DriveCycle
        The substitute drive (:func:`chassis_lib.road.load_cycle`).
    road : RoadProfile
        The ISO 8608 profile of the two tracks (:func:`chassis_lib.road.iso8608_profile`).
    lateral : LateralProfile
        The lateral profile of the drive (:func:`chassis_lib.road.lateral_profile`).
    fit_left, fit_right : sequence of float
        G_d(n_0) [m^3] and waviness w [-] fitted to the left and right track's Welch PSD
        (:func:`chassis_lib.road.fit_psd`).
    fit_band : sequence of float
        Band of the fits, low and high [cycles/m].
    """
    distance_by_type = cycle.distance_by("road_type")
    card = Scorecard("tum2016", "fig11_road_inputs")
    iso_reference = "ISO 8608 class B (the paper's road, its ref. [19])"
    card.check(
        "Section 3.3",
        "ISO 8608 class B G_d(n0), fit to the generated left track",
        class_psd_level("B"),
        fit_left[0],
        "m^3",
        reference=iso_reference,
        rel_tol=0.05,
        note=(
            "the paper names class B [19]; 64e-6 m^3 is ISO 8608's mean of class B. Reproduced: "
            f"least squares of the Welch PSD over {fit_band[0]:g}-{fit_band[1]:g} cycles/m"
        ),
    )
    card.check(
        "Section 3.3",
        "ISO 8608 class B G_d(n0), fit to the generated right track",
        class_psd_level("B"),
        fit_right[0],
        "m^3",
        reference=iso_reference,
        rel_tol=0.05,
        note=(
            "right track correlated with the isotropic coherence, track width "
            f"{road.track_width:g} m"
        ),
    )
    card.check(
        "Section 3.3",
        "ISO 8608 waviness w, fit to the generated left track",
        2.0,
        fit_left[1],
        "-",
        reference="ISO 8608 (w = 2)",
        abs_tol=0.05,
        note="ISO 8608 classifies with w = 2; the paper uses its class B",
    )
    for road_type in ("urban", "rural", "highway"):
        card.check(
            card.published["sec33_equal_lengths"].where,
            f"share of the substitute route on {road_type} roads (an input, not a model output)",
            card.published.value("sec33_equal_lengths"),
            distance_by_type.get(road_type, 0.0) / cycle.total_distance,
            "-",
            reference="tum2016 Section 3.3: road types of equal lengths",
            abs_tol=0.03,
            must_match=False,
            note=(
                "paper: 'urban and rural roads as well as highways of equal lengths'; substitute: "
                f"{cycle.name} phases mapped in data/cycles/road_types.toml (not tuned)"
            ),
        )
    inputs = (
        ("Section 3.3", "length of the route", cycle.total_distance / 1e3, "km",
         "the paper does not give its route's length"),
        ("Section 3.3", "duration of the drive", cycle.duration, "s",
         "the paper does not give the duration"),
        ("Section 3.3", "net rise of the route (its potential energy is subtracted)",
         float(cycle.elevation[-1] + road.left[-1] - road.left[0]), "m",
         "WLTC has zero grade and the road profile is periodic: 0 J to subtract"),
        ("Fig. 11", "peak lateral acceleration of the substitute drive",
         float(np.abs(lateral.lateral_acceleration).max()), "m/s^2",
         "the paper plots the measured yaw rate without numbers; here capped per road type"),
    )  # fmt: skip
    for item, quantity, value, unit, note in inputs:
        card.add(item, quantity, None, value, unit, kind="input", note=note)
    return card


# --- the tyre (Sections 3.1, 3.2.2 and 5) ---------------------------------------------------


def tyre_characteristics_scorecard(
    tyre, *, alpha: np.ndarray, pure_lateral, free_rolling, load_sweep: np.ndarray,
    rolling_coefficient: np.ndarray,
) -> Scorecard:  # fmt: skip
    """The scorecard of the tyre characteristics (tum2016 Sections 3.1 and 3.2.2), not yet
    written: the characteristic values of the file (the paper prints none) and the sign
    conventions the loss equations rely on.

    Parameters
    ----------
    tyre : Tyre
        The tyre (:func:`chassis_lib.tire.load_tir`).
    alpha : numpy.ndarray
        Slip angles of ``pure_lateral`` [rad].
    pure_lateral : TyreOutputs
        Pure lateral slip over ``alpha`` at several loads (rows).
    free_rolling : TyreOutputs
        Free rolling over speed at several loads (``My`` [N m]).
    load_sweep : numpy.ndarray
        Loads of ``rolling_coefficient`` [N].
    rolling_coefficient : numpy.ndarray
        Rolling-resistance coefficient ``-My / (Fz R_l)`` over ``load_sweep`` at the file's
        reference speed [-].
    """
    p = tyre.model.parameters
    fz0, v0 = p["FNOMIN"], p["LONGVL"]
    nominal = tyre.evaluate(fz0, 0.0, 0.0, vx=v0)
    card = Scorecard("tum2016", "tire_characteristics")
    item = "Section 3.1"
    card.add(item, f"{tyre.name}: cornering stiffness |Kya| at FNOMIN", None,
             abs(float(nominal.kya)), "N/rad", kind="input")  # fmt: skip
    card.add(item, f"{tyre.name}: slip stiffness Kxk at FNOMIN", None, float(nominal.kxk), "N",
             kind="input")  # fmt: skip
    card.add(item, f"{tyre.name}: peak friction mu_x at FNOMIN", None, float(nominal.mux), "-",
             kind="input")  # fmt: skip
    card.add(item, f"{tyre.name}: peak friction mu_y at FNOMIN", None, float(nominal.muy), "-",
             kind="input")  # fmt: skip
    f_r_nominal = float(np.interp(fz0, load_sweep, rolling_coefficient))
    card.add("Section 3.2.2, Eq. (3)",
             f"{tyre.name}: rolling-resistance coefficient at FNOMIN, LONGVL", None, f_r_nominal,
             "-", kind="input")  # fmt: skip
    card.check_that(
        "Section 3.2.2, Eq. (3)",
        "the rolling-resistance moment My < 0 over the whole speed sweep (ISO-W, rolling forward)",
        bool(np.all(free_rolling.my < 0.0)),
        reference="the ISO-W sign convention: T_y = -My opposes forward rolling",
        note=(
            f"largest My {float(free_rolling.my.max()):.3f} N m; "
            "so P_tire,roll = T_y omega is a loss"
        ),
    )
    fy = pure_lateral.fy
    card.check(
        "Section 3.2.2, Eq. (1)",
        "share of slip angles |alpha| > 0.02 rad at which the side force opposes the slip",
        1.0,
        float(
            np.mean(np.concatenate([fy[:, alpha > 0.02].ravel() < 0.0,
                                    fy[:, alpha < -0.02].ravel() > 0.0]))
        ),
        "-",
        reference="the ISO-W sign convention: Fy < 0 for alpha > 0, so v_y F_y is a loss",
    )  # fmt: skip
    future = card.published.value("sec341_future_rr")
    card.check(
        card.published["sec341_future_rr"].where,
        "the tyre's rolling-resistance coefficient at FNOMIN against the paper's future "
        f"{future:g}",
        future,
        f_r_nominal,
        "-",
        reference="tum2016 Section 3.4.1 (a future tyre; today's tyres are above it)",
        must_match=False,
        note=(
            f"f_r = {f_r_nominal:.4f} (QSY1 = {p['QSY1']:g}): above {future:g}, "
            "as a present-day tyre should be"
        ),
    )
    return card


def visio_m_tyre_scorecard(
    scaling,
    visio,
    source,
    *,
    static_loads: Mapping[str, float],
    speed: float,
    radial_low_end: float,
) -> Scorecard:
    """The scorecard of the Visio.M substitute tyre (tum2016 Table 1 and Section 5), not
    yet written.

    Parameters
    ----------
    scaling : TyreScaling
        The scaling of the substitute (:func:`chassis_lib.tire.read_tyre_scaling`).
    visio, source : Tyre
        The substitute 115/70R16 and its 185/80R14 source file.
    static_loads : mapping
        Static wheel load of the ``front`` and ``rear`` wheels [N].
    speed : float
        Speed of the comparison [m/s].
    radial_low_end : float
        Lower end of the cornering stiffness of radial car tyres, per degree as a share of
        the load [-]; below it a tyre counts as low (the paper's Section 5 claim).
    """
    vehicle = scaling.tables["vehicle"].si_values()
    front_load = static_loads["front"]
    front = visio.evaluate(front_load, 0.0, 0.0, vx=speed)
    front_source = source.evaluate(front_load, 0.0, 0.0, vx=speed)
    card = Scorecard("tum2016", "tire_visio_m")
    card.add(
        "Table 1",
        "vehicle mass m",
        load_vehicle().main.mass,
        vehicle["mass"],
        "kg",
        rel_tol=1e-12,
        kind="input",
        note="the tyre scaling's mass against Table 1 (data/tum2016/visio_m.toml)",
    )
    stiffness = card.published.value("sec5_tyre_vertical_stiffness")
    card.check(
        card.published["sec5_tyre_vertical_stiffness"].where,
        f"tyre vertical stiffness of the substitute (the paper's {stiffness:g} N/mm, "
        "set in the file)",
        stiffness,
        float(front.cz) / 1e3,
        "N/mm",
        reference=(
            f"tum2016 Section 5: {stiffness:g} N/mm, written into the substitute's "
            "VERTICAL_STIFFNESS"
        ),
        rel_tol=1e-9,
        note="secant Fz / rho of the substitute at the front static load (linear: Q_FZ2 = 0)",
    )
    card.add("Table 1", "unloaded radius of a 115/70R16 (8 in + 0.70 x 115 mm)", None,
             scaling.entries["UNLOADED_RADIUS"], "m", kind="input")  # fmt: skip
    card.add("Table 1", "substitute FNOMIN = m g / 4 (assumed)", None, scaling.entries["FNOMIN"],
             "N", kind="input")  # fmt: skip
    card.add(
        "Table 1",
        "substitute |Kya| at the front static load",
        None,
        abs(float(front.kya)),
        "N/rad",
        kind="input",
        note=f"source file at the same load: {abs(float(front_source.kya)):.0f} N/rad",
    )
    card.add(
        "Table 1",
        "substitute Kxk at the front static load",
        None,
        float(front.kxk),
        "N",
        kind="input",
        note=f"source file at the same load: {float(front_source.kxk):.0f} N",
    )
    card.add("Section 3.2.2", "substitute rolling-resistance coefficient -My/(Fz R_l), front",
             None, float(-front.my / (front_load * front.rl)), "-", kind="input")  # fmt: skip
    # the paper's terms: "low" against passenger-car tyres, not against the substitute's own
    # source file. Gillespie (Fundamentals of Vehicle Dynamics, SAE, pp. 347-355, as quoted by
    # McHenry Software's SMAC manual): radial car tyres have a cornering stiffness of about 15 %
    # of the load per degree, 11-19 %; below 11 % per degree is low for a radial tyre
    per_degree = abs(float(front.kya)) * np.pi / 180.0 / front_load
    card.claim(
        "sec5_low_stiffness",
        bool(per_degree < radial_low_end),
        must_match=False,
        note=(
            f"the substitute's cornering stiffness is {100 * per_degree:.1f} % of the load per "
            f"degree at the front static load, against {100 * radial_low_end:.0f}-19 % of radial "
            "car tyres (Gillespie, secondary): not low. Its slip stiffness Kxk/Fz is "
            f"{float(front.kxk) / front_load:.1f} (the paper gives no number for its tyre)"
        ),
    )
    return card
