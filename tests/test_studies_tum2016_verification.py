"""The tables, scorecards and figures of the tum2016 checks
(chassis_lib.studies.tum2016_verification, chassis_lib.viz.tum2016_verification): each
table is the arithmetic its docstring states, the verification runs see what they are
built for (a symmetric car turns alike both ways, the baseline run is reused), each
scorecard records its rows, each figure draws its panels."""

from __future__ import annotations

import math
from types import SimpleNamespace

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from chassis_lib.road import (
    iso8608_profile,
    lateral_profile,
    load_cycle,
    load_lateral_profiles,
    welch_coherence,
    welch_psd,
)
from chassis_lib.studies.tum2016 import constant_radius_test, step_steer_test
from chassis_lib.studies.tum2016_verification import (
    DRIVE_ENERGY_GROUPS,
    TOE_VARIANTS,
    binned_wheel_loads,
    circle_characteristics,
    convergence_scorecard,
    drive_energy_split,
    left_right_symmetry,
    local_understeer_gradient,
    road_inputs_scorecard,
    run_in_drift,
    samples_on_circle,
    single_track_yaw_gain,
    step_steer_table,
    toe_sensitivity,
    tyre_characteristics_scorecard,
    verification_scorecard,
    visio_m_tyre_scorecard,
)
from chassis_lib.tire import VISIO_M_SCALING, VISIO_M_TIR, load_tir, read_tyre_scaling
from chassis_lib.units import STANDARD_GRAVITY
from chassis_lib.vehicles.two_track import load_vehicle
from chassis_lib.viz.tum2016_verification import (
    DRIVE_ENERGY_COLOURS,
    plot_constant_radius_test,
    plot_drive_energy_split,
    plot_road_inputs,
    plot_step_convergence,
)

BASE = load_vehicle()
# a short ISO 4138 ramp: 4 to 12 m/s on the 40 m circle, a_y up to about 3.6 m/s^2
SHORT_CIRCLE = {"radius": 40.0, "start_speed": 4.0, "acceleration": 0.2, "duration": 40.0}


@pytest.fixture(scope="module")
def circular():
    return constant_radius_test(BASE, **SHORT_CIRCLE)


@pytest.fixture(scope="module")
def step():
    return step_steer_test(BASE, speed=80.0 / 3.6, lateral_acceleration=4.0)


def _metrics(**values):
    defaults = {
        "radius": 40.0,
        "understeer_gradient": 1e-3,
        "understeer_gradient_deg_per_g": math.degrees(1e-3) * STANDARD_GRAVITY,
        "sideslip_gradient": -0.01,
        "steering_wheel_angle_gradient": 0.016,
        "ackermann_steering_wheel_angle": 0.84,
        "steering_intercept": 0.83,
        "characteristic_speed": 45.0,
        "critical_speed": None,
        "max_lateral_acceleration": 7.5,
    }
    return SimpleNamespace(**(defaults | values))


def test_samples_on_circle_keep_the_tracked_samples_after_the_turn_in() -> None:
    time = np.arange(0.0, 10.0, 1.0)
    reference = np.full(time.size, 0.2)
    yaw_rate = reference.copy()
    yaw_rate[7] = 0.25  # 25 % off: not on the circle
    series = pd.DataFrame({"yaw_rate": yaw_rate, "lateral_reference": reference}, index=time)
    kept = samples_on_circle(series)
    assert list(kept.index) == [6.0, 8.0, 9.0]
    assert list(samples_on_circle(series, settle_time=0.0, tolerance=0.5).index) == list(time[1:])


def test_circle_characteristics_convert_to_the_units_of_their_labels() -> None:
    table = circle_characteristics(_metrics())
    assert table.columns.tolist() == ["value"]
    value = table["value"]
    assert value["understeer gradient K_us [rad/(m/s²)]"] == 1e-3
    assert value["side-slip gradient dβ/da_y [deg/(m/s²)]"] == pytest.approx(math.degrees(-0.01))
    assert value["characteristic speed sqrt(l/K_us) [km/h]"] == pytest.approx(162.0)
    assert np.isnan(value["critical speed sqrt(-l/K_us) [km/h]"])
    assert value["largest a_y held on the circle [m/s²]"] == 7.5


def test_local_understeer_gradient_of_a_straight_curve_is_its_slope_in_deg_per_g() -> None:
    ay = np.linspace(0.5, 6.0, 12)
    k_us = 2e-3  # rad/(m/s^2) at the wheels
    metrics = SimpleNamespace(
        lateral_acceleration=ay, steering_wheel_angle=16.0 * (0.8 + k_us * ay)
    )
    gradient = local_understeer_gradient(metrics, 16.0)
    assert gradient == pytest.approx(np.full(ay.size, math.degrees(k_us) * STANDARD_GRAVITY))


def test_binned_wheel_loads_are_means_per_bin() -> None:
    samples = pd.DataFrame(
        {"ay": [0.1, 0.2, 0.9, 1.1]}
        | {f"fz_{w}": [100.0, 200.0, 300.0, 500.0] for w in ("fl", "fr", "rl", "rr")}
    )
    loads = binned_wheel_loads(samples, bin_width=0.5)
    assert loads.index.tolist() == [0.0, 1.0]
    assert loads["fz_fl"].tolist() == [150.0, 400.0]


def test_single_track_gain_is_neutral_without_understeer() -> None:
    assert single_track_yaw_gain(20.0, 16.0, 2.1) == pytest.approx(20.0 / (16.0 * 2.1))
    gain = single_track_yaw_gain(20.0, 16.0, 2.1, 1e-3)
    assert gain == pytest.approx(20.0 / (16.0 * (2.1 + 1e-3 * 400.0)))
    assert gain < single_track_yaw_gain(20.0, 16.0, 2.1)  # understeer lowers the gain


def test_step_steer_table_and_run_in_of_a_synthetic_step() -> None:
    yaw = SimpleNamespace(
        response_time=0.2, rise_time=0.19, peak_response_time=0.4, overshoot=0.1,
        steady_state_response=0.2, peak_response=0.22, steady_state_gain=0.6, time_origin=1.0,
    )  # fmt: skip
    lat = SimpleNamespace(**(vars(yaw) | {"steady_state_response": 4.0, "peak_response": 4.2}))
    time = np.arange(0.0, 2.0, 0.1)
    series = pd.DataFrame({"yaw_rate": np.where(time < 1.0, 0.01, 0.2), "ay": 0.05}, index=time)
    result = SimpleNamespace(series=series)
    step = SimpleNamespace(yaw_rate=yaw, lateral_acceleration=lat, result=result)
    table = step_steer_table(step)
    assert table.loc["overshoot [%]", "yaw rate"] == pytest.approx(10.0)
    steady = table.loc["steady-state response, increment [deg/s | m/s²]"]
    assert steady["yaw rate"] == pytest.approx(math.degrees(0.2))
    assert steady["lateral acceleration"] == 4.0
    drift = run_in_drift(step)
    assert drift["yaw_rate"] == pytest.approx(0.01)
    assert drift["ay"] == pytest.approx(0.05)


def test_toe_sensitivity_reuses_the_baseline_and_runs_the_variants(circular) -> None:
    variants = {"baseline": {}, "no kinematic toe": TOE_VARIANTS["no kinematic toe"]}
    table = toe_sensitivity(BASE, baseline=circular, variants=variants, **SHORT_CIRCLE)
    assert table.index.tolist() == ["baseline", "no kinematic toe"]
    baseline = table.loc["baseline"]
    assert baseline["K_us [deg/g]"] == circular.metrics.understeer_gradient_deg_per_g
    assert baseline["ledger residual [-]"] == circular.result.ledger.relative_residual
    # the assumed kinematic toe acts towards understeer (the notebook's sensitivity)
    assert table.loc["no kinematic toe", "K_us [deg/g]"] < baseline["K_us [deg/g]"]
    assert set(TOE_VARIANTS["no kinematic and no compliance toe"]) == (
        set(TOE_VARIANTS["no kinematic toe"]) | set(TOE_VARIANTS["no compliance toe"])
    )


def test_a_symmetric_car_turns_alike_left_and_right() -> None:
    symmetry = left_right_symmetry(
        BASE, radius=40.0, lateral_acceleration=3.0, duration=8.0, average_from=6.0
    )
    assert symmetry.table.shape == (4, 2)
    assert symmetry.table["|a_y| [m/s²]"].to_numpy() == pytest.approx(3.0, rel=0.02)
    assert abs(symmetry.asymmetry_deg) < 0.005 * symmetry.mean_angle_deg
    assert symmetry.lateral_acceleration == 3.0


def test_verification_scorecard_records_every_check(circular, step) -> None:
    sensitivity = pd.DataFrame({"K_us [deg/g]": [0.44, 0.09]})
    symmetry = SimpleNamespace(
        asymmetry_deg=0.02, asymmetry_without_compliance_deg=0.04, mean_angle_deg=51.0,
        lateral_acceleration=4.0,
    )  # fmt: skip
    card = verification_scorecard(
        BASE, circular, step, step_speed=80.0 / 3.6, sensitivity=sensitivity, symmetry=symmetry,
        understeer_range=[0.5, 4.0], yaw_response_time_range=[0.1, 0.5],
    )  # fmt: skip
    assert card.notebook == "two_track_verification"
    rows = {row.quantity: row for row in card.rows}
    assert len(rows) == 9
    symmetric = rows[
        "the steady-state steering-wheel angle on the circle is the same for left and right turns "
        "(within 0.5 %)"
    ]
    assert symmetric.reproduced == 1.0
    assert "-0.350 deg/g" in rows[next(q for q in rows if "range of passenger cars" in q)].note
    assert rows["the energy ledger of both manoeuvres closes to 0.1 %"].reproduced == 1.0


def _step_study():
    steps = [0.0005, 0.001, 0.002]
    change = pd.DataFrame(
        {0.0005: [0.0, 0.0], 0.001: [-1e-4, -1e-3], 0.002: [-3e-4, -4e-3]},
        index=["chassis total", "dampers"],
    )
    residual = pd.Series([30.0, 50.0, 300.0], index=steps)
    sources = pd.Series(5.6e6, index=steps)
    return change, residual, residual / sources, sources


def test_convergence_scorecard_has_the_default_step_and_one_row_per_step() -> None:
    change, residual, relative, sources = _step_study()
    card = convergence_scorecard(change, residual, relative, sources, default_step=0.001)
    assert card.notebook == "two_track_convergence"
    assert len(card.rows) == 3 + 3
    assert card.rows[0].reproduced == pytest.approx(50.0 / 5.6e6)
    assert card.rows[1].reproduced == pytest.approx(1.0 - 1e-4)
    assert card.rows[2].reproduced == pytest.approx(1.0 - 1e-3)
    assert [row.quantity.rsplit("step ", 1)[1] for row in card.rows[3:]] == [
        "0.5 ms",
        "1 ms",
        "2 ms",
    ]


def test_plot_step_convergence_draws_both_panels() -> None:
    change, residual, relative, _ = _step_study()
    fig = plot_step_convergence(
        change, residual, relative, channels=["dampers", "chassis total", "bearings"],
        default_step=0.001, title="study",
    )  # fmt: skip
    conv, res = fig.axes
    assert [line.get_label() for line in conv.get_lines()][:2] == ["dampers", "chassis total"]
    assert res.get_lines()[0].get_ydata() == pytest.approx(1e4 * relative.to_numpy())
    assert fig.get_suptitle() == "study"
    plt.close(fig)


def test_drive_energy_split_groups_the_channels_and_nets_the_dampers() -> None:
    channels = [c for group in DRIVE_ENERGY_GROUPS.values() for c in group]
    by_type = pd.DataFrame(
        1000.0, index=[*channels, "damper_recovered", "sources - losses"], columns=["urban", "all"]
    )
    by_type.loc["damper_recovered"] = 400.0
    by_type.loc["sources - losses"] = 0.0
    split = drive_energy_split(by_type, pd.Series({"urban": 1000.0, "all": 2000.0}))
    assert split.energy.index.tolist() == [*DRIVE_ENERGY_GROUPS, "stored + residual"]
    assert split.energy.loc["dampers", "urban"] == 600.0
    assert split.energy.loc["tyre slip (lateral + longitudinal)", "urban"] == 2000.0
    assert split.per_km.loc["dampers", "all"] == pytest.approx(600.0 / 3.6 / 2000.0)
    assert split.shares.sum().to_numpy() == pytest.approx([100.0, 100.0])
    fig = plot_drive_energy_split(split, title="bars")
    assert len(fig.axes[0].patches) == 2 * len(DRIVE_ENERGY_COLOURS)
    plt.close(fig)


def test_plot_constant_radius_test_draws_four_panels(circular) -> None:
    gradient = local_understeer_gradient(circular.metrics, BASE.chassis.steering_ratio)
    fig = plot_constant_radius_test(circular, gradient, understeer_range=[0.5, 4.0])
    assert len(fig.axes) == 4
    assert fig.axes[3].get_lines()[0].get_label() == "F_z,fl"
    plt.close(fig)


@pytest.fixture(scope="module")
def road_inputs():
    cycle = load_cycle("wltc_class3")
    fine = cycle.resample(0.1)
    lateral = lateral_profile(fine, load_lateral_profiles())
    road = iso8608_profile("B", cycle.total_distance, 0.05, 2016, track_width=1.367)
    return cycle, fine, lateral, road


def test_road_inputs_scorecard_and_figure(road_inputs) -> None:
    cycle, fine, lateral, road = road_inputs
    card = road_inputs_scorecard(
        cycle, road, lateral, fit_left=(64e-6, 2.0), fit_right=(65e-6, 2.0), fit_band=(0.05, 2.0)
    )
    assert card.notebook == "fig11_road_inputs"
    assert len(card.rows) == 3 + 3 + 4
    shares = [row.reproduced for row in card.rows[3:6]]
    assert sum(shares) == pytest.approx(1.0)
    assert card.rows[-1].reproduced == pytest.approx(np.abs(lateral.lateral_acceleration).max())
    n, left = welch_psd(road.left[:-1], 0.05, 200.0)
    _, right = welch_psd(road.right[:-1], 0.05, 200.0)
    _, coherence = welch_coherence(road.left[:-1], road.right[:-1], 0.05, 200.0)
    share = pd.Series({"urban": 34.0, "rural": 31.0, "highway": 35.0})
    fig = plot_road_inputs(
        cycle, fine, lateral, road, spatial_frequency=n, psd={"left": left, "right": right},
        coherence=coherence, fit_band=(0.05, 2.0), share=share, equal_share=1 / 3,
    )  # fmt: skip
    assert len(fig.axes) == 6
    assert len(fig.axes[5].patches) == 3
    plt.close(fig)


def test_tyre_scorecards_record_the_files_values() -> None:
    tyre = load_tir(VISIO_M_TIR)
    fz0, v0 = tyre.model.parameters["FNOMIN"], tyre.model.parameters["LONGVL"]
    alpha = np.linspace(-0.25, 0.25, 51)
    loads = np.array([0.5, 1.0])[:, None] * fz0
    pure_lat = tyre.evaluate(loads, 0.0, alpha, combined=False)
    free_v = tyre.evaluate(loads, 0.0, 0.0, vx=np.linspace(1.0, 45.0, 10))
    load_sweep = np.linspace(0.1, 2.0, 20) * fz0
    free_f = tyre.evaluate(load_sweep, 0.0, 0.0, vx=v0)
    f_r = -free_f.my / (load_sweep * free_f.rl)
    card = tyre_characteristics_scorecard(
        tyre, alpha=alpha, pure_lateral=pure_lat, free_rolling=free_v, load_sweep=load_sweep,
        rolling_coefficient=f_r,
    )  # fmt: skip
    assert card.notebook == "tire_characteristics"
    assert len(card.rows) == 8
    assert card.rows[4].reproduced == pytest.approx(np.interp(fz0, load_sweep, f_r))
    assert card.rows[6].reproduced == 1.0  # the side force opposes the slip
    scaling = read_tyre_scaling(VISIO_M_SCALING)
    visio = visio_m_tyre_scorecard(
        scaling, tyre, load_tir(scaling.source_tir), static_loads={"front": 1615.0, "rear": 2080.0},
        speed=50.0 / 3.6, radial_low_end=0.11,
    )  # fmt: skip
    assert visio.notebook == "tire_visio_m"
    assert len(visio.rows) == 8
    assert visio.rows[1].reproduced == pytest.approx(170.0)  # N/mm, written into the file
