"""Tests of chassis_lib.studies.centramatic and chassis_lib.viz.centramatic: ledgers,
sweeps and views of the centramatic quarter truck (report Sections 2.1.4 and 3,
Figs. 10-11)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from chassis_lib.studies import centramatic as studies
from chassis_lib.units import to_si
from chassis_lib.validation import ParameterError
from chassis_lib.vehicles import quarter_truck as qt
from chassis_lib.viz import centramatic as figures

TRUCK = qt.load_quarter_truck()
SHORT = 60.0  # s: the steady state comes after ~9 s


@pytest.fixture(scope="module")
def pair() -> tuple[qt.TruckWork, qt.TruckWork]:
    return (
        qt.truck_work(TRUCK.speed, TRUCK.duration, False),
        qt.truck_work(TRUCK.speed, TRUCK.duration, True),
    )


def test_ledger_table_sums_the_wheel_ends_and_closes(pair) -> None:
    """Section 2.1.4: the truck rows are 4 drive + 4 trailer + 2 steer wheel ends, and
    every ledger closes (residual ~1e-9 of the input)."""
    without, with_ = pair
    table = studies.ledger_table(without, with_)
    assert table.loc[("truck", "drive"), "without_kWh"] == pytest.approx(without.total_kwh)
    assert table.loc[("truck", "drive"), "with_kWh"] == pytest.approx(with_.total_kwh)
    per_axle = sum(table.loc[(a, "drive"), "without_kWh"] for a in qt.AXLES)
    assert per_axle == pytest.approx(without.total_kwh, rel=1e-14)
    drive = without.axles["drive"]
    assert table.loc[("drive", "dampers"), "without_kWh"] == pytest.approx(
        4 * drive.ledger.energy["dampers"] / 3.6e6
    )
    assert table.loc[("drive", "dampers"), "without_W"] == pytest.approx(
        drive.ledger.energy["dampers"] / TRUCK.duration
    )
    residual = table.xs("residual", level="channel")
    inputs = table.xs("drive", level="channel")
    assert (residual["without_kWh"].abs() < 1e-8 * inputs["without_kWh"]).all()
    assert (residual["with_kWh"].abs() < 1e-8 * inputs["with_kWh"]).all()
    change = table["with_kWh"] - table["without_kWh"]
    assert np.allclose(table["change_kWh"], change)


def test_ledger_table_wants_the_two_cases_in_order(pair) -> None:
    without, with_ = pair
    with pytest.raises(ParameterError, match="'without'"):
        studies.ledger_table(with_, with_)
    with pytest.raises(ParameterError, match="'with_balancer'"):
        studies.ledger_table(without, 3.0)


def test_static_rolling_radius_is_the_radius_of_the_preset_speed(pair) -> None:
    """r_e0 omega = v (1 + kappa_0): v off the steer axle (no drag share there)."""
    without, _ = pair
    for work in pair:
        for axle in ("drive", "trailer"):
            radius = studies.static_rolling_radius(axle, balancer=work.balancer)
            assert radius * work.axles[axle].omega == pytest.approx(TRUCK.speed, rel=1e-12)
    steer = studies.static_rolling_radius("steer", balancer=False) * without.axles["steer"].omega
    assert steer > TRUCK.speed  # drive slip of the drag share
    # the balancer's weight deflects the tyre further: a smaller radius
    assert studies.static_rolling_radius("drive", balancer=True) < studies.static_rolling_radius(
        "drive", balancer=False
    )
    with pytest.raises(ParameterError, match="'imbalance'"):
        studies.static_rolling_radius("drive", balancer=False, imbalance=-1.0)


def test_rolling_radius_readings(pair) -> None:
    """On r (the library) the readings give the truck totals; on r_e each wheel end's
    rolling work shrinks by r_e0 / r (about 0.92)."""
    without, with_ = pair
    table = studies.rolling_radius_readings(without, with_)
    library = table.loc["unloaded radius r"]
    assert library["W_o_kWh"] == pytest.approx(without.total_kwh, rel=1e-14)
    assert library["W_n_kWh"] == pytest.approx(with_.total_kwh, rel=1e-14)
    assert library["saving"] == pytest.approx(qt.savings(without, with_), rel=1e-12)
    effective = table.loc["effective radius r_e"]
    ratio = studies.static_rolling_radius("drive", balancer=True) / TRUCK.tire.radius
    drive_rr = 4 * with_.axles["drive"].ledger.energy["rolling_resistance"] / 3.6e6
    assert 0.9 < ratio < 0.95
    assert library["W_n_kWh"] - effective["W_n_kWh"] > (1 - ratio) * drive_rr
    # with a balancer the wheel end is static: the r_e reading is mu_r F_z0 v (1 + kappa_0)
    static = qt.static_work("drive", speed=TRUCK.speed, duration=TRUCK.duration, balancer=True)
    weight = (
        TRUCK.drive.sprung_mass
        + TRUCK.drive.unsprung_mass
        + TRUCK.drive.balancer_mass
        + TRUCK.imbalance
    ) * 9.80665
    assert static["rolling_resistance"] * ratio == pytest.approx(
        TRUCK.tire.rolling_resistance * weight * TRUCK.speed * TRUCK.duration, rel=1e-12
    )


def test_truck_variant_changes_only_what_is_asked() -> None:
    assert studies.truck_variant(TRUCK) is TRUCK
    scaled = studies.truck_variant(TRUCK, damper_scale=2.0)
    assert np.allclose(scaled.damper.coefficients, 2.0 * TRUCK.damper.coefficients)
    assert scaled.tire == TRUCK.tire
    stiff = studies.truck_variant(TRUCK, tire_stiffness=1e6, tire_damping=500.0)
    assert stiff.tire.vertical_stiffness == 1e6
    assert stiff.tire.vertical_damping == 500.0
    assert stiff.tire.radius == TRUCK.tire.radius
    assert TRUCK.tire.vertical_stiffness == 500e3  # unchanged
    with pytest.raises(ParameterError, match="'tire_stiffness'"):
        studies.truck_variant(TRUCK, tire_stiffness=0.0)
    with pytest.raises(ParameterError, match="'damper_scale'"):
        studies.truck_variant(TRUCK, damper_scale=-1.0)


def test_savings_sweep_points_are_truck_work(pair) -> None:
    without, with_ = pair
    table = studies.savings_sweep("imbalance", [0.0, TRUCK.imbalance])
    assert table.index.name == "imbalance"
    row = table.loc[TRUCK.imbalance]
    assert row["W_o_kWh"] == pytest.approx(without.total_kwh, rel=1e-14)
    assert row["W_n_kWh"] == pytest.approx(with_.total_kwh, rel=1e-14)
    assert row["saving"] == pytest.approx(qt.savings(without, with_), rel=1e-12)
    assert row["damping_saved_W"] > 0.0
    assert row["rolling_added_W"] > row["damping_saved_W"]  # the balancer's own weight
    # no imbalance: no oscillation to save, only the balancer's weight to carry
    assert table.loc[0.0, "damping_saved_W"] == pytest.approx(0.0, abs=1e-9)
    assert table.loc[0.0, "saving"] < 0.0
    scaled = studies.savings_sweep("damper_scale", [1.0], duration=SHORT)
    base = studies.savings_sweep("speed", [TRUCK.speed], duration=SHORT)
    assert scaled["W_o_kWh"].iloc[0] == pytest.approx(base["W_o_kWh"].iloc[0], rel=1e-14)


@pytest.mark.parametrize(
    ("parameter", "values", "name"),
    [("mass", [1.0], "parameter"), ("speed", [], "values"), ("speed", [[1.0]], "values")],
)
def test_savings_sweep_bad_input_is_named(parameter, values, name) -> None:
    with pytest.raises(ParameterError, match=f"'{name}'"):
        studies.savings_sweep(parameter, values)


def test_linear_quarter_car_is_the_wheel_end() -> None:
    car = studies.linear_quarter_car("steer")
    assert car.sprung_mass == TRUCK.steer.sprung_mass
    assert car.unsprung_mass == pytest.approx(TRUCK.steer.unsprung_mass + TRUCK.imbalance)
    b0 = float(TRUCK.damper.coefficient(0.0))
    assert car.suspension_damping == pytest.approx(b0 * 0.7 * 0.7)
    assert car.tyre_stiffness == TRUCK.tire.vertical_stiffness
    assert studies.linear_quarter_car("drive", suspension_damping=1e4).suspension_damping == 1e4


def test_linear_power_curve_has_an_interior_maximum_of_a_few_watts() -> None:
    """Under the report's 10 oz at 57.5 mph no linear damper takes more than ~3 W."""
    curve = studies.linear_power_curve(np.geomspace(1e2, 1e7, 101))
    best = curve["shock_damper_W"].idxmax()
    assert 1e3 < best < 1e6
    assert 2.0 < curve["shock_damper_W"].max() < 4.0
    assert curve.attrs["force_amplitude"] == pytest.approx(
        TRUCK.imbalance * TRUCK.tire.radius * curve.attrs["omega"] ** 2
    )


def test_linear_limit_check_matches_the_closed_form() -> None:
    table = studies.linear_limit_check([2e4, 2e5], duration=SHORT)
    assert table["settled"].all()
    assert (table["relative_difference"].abs() < 1e-5).all()
    assert np.allclose(table["simulated_tire_W"], table["closed_form_tire_W"], rtol=1e-5)
    steer = studies.linear_limit_check([2e4], axle="steer", duration=SHORT)
    assert abs(steer["relative_difference"].iloc[0]) < 1e-5
    with pytest.raises(ParameterError, match="'dampings'"):
        studies.linear_limit_check([0.0])


def test_wheel_end_comparison_and_plot() -> None:
    """Figs. 10-11: the velocity difference oscillates without and is flat with the
    balancer."""
    without, with_ = studies.wheel_end_comparison(record_time=3.0, imbalance=to_si(8.0, "oz"))
    assert np.max(np.abs(without.series["damper_velocity"])) > 1e-3
    assert np.max(np.abs(with_.series["damper_velocity"])) < 1e-12
    assert without.series.index[-1] == pytest.approx(3.0, abs=2e-3)
    _, axes = plt.subplots(1, 2)
    figures.plot_wheel_end_comparison(axes, without, with_, window=0.5)
    assert len(axes[0].get_lines()) == 3  # two cases and the zero line
    assert axes[1].get_lines()[0].get_xdata()[0] >= 2.5 - 2e-3
    _, axes2 = plt.subplots(1, 2)
    figures.plot_wheel_end_comparison(axes2, without)
    assert len(axes2[0].get_lines()) == 2
    plt.close("all")
    with pytest.raises(ParameterError, match="'window'"):
        figures.plot_wheel_end_comparison(axes, without, with_, window=0.0)


def test_plot_fits_a_balanced_wheel_end_without_blowing_up_round_off() -> None:
    """At zero imbalance dv is round-off (~1e-16 m/s): the axis keeps its smallest span
    instead of autoscaling to the noise; with an imbalance it fits the oscillation."""
    balanced, _ = studies.wheel_end_comparison(record_time=1.0, imbalance=0.0)
    assert np.max(np.abs(balanced.series["damper_velocity"])) < 1e-12
    _, axes = plt.subplots(1, 2)
    artists = figures.plot_wheel_end_comparison(axes, balanced, window=0.5)
    low, high = axes[0].get_ylim()
    assert figures.DV_MIN_SPAN <= high - low <= 2 * figures.DV_MIN_SPAN
    assert low < 0.0 < high
    loose, _tight = studies.wheel_end_comparison(record_time=1.0, imbalance=to_si(16.0, "oz"))
    artists.update(loose)
    dv = loose.series["damper_velocity"]
    low, high = axes[0].get_ylim()
    assert low <= dv.min()
    assert dv.max() <= high
    assert high - low < 1.5 * np.ptp(dv)  # fitted, rounded to tick values
    plt.close("all")


def test_plot_update_hides_and_shows_the_balancer_curve() -> None:
    without, with_ = studies.wheel_end_comparison(record_time=1.0)
    _, axes = plt.subplots(1, 2)
    artists = figures.plot_wheel_end_comparison(axes, without, with_, window=0.5)
    line = artists.lines[("with_balancer", "whole")]
    artists.update(without, None)
    assert not line.get_visible()
    assert len(axes[0].get_legend().get_texts()) == 1
    artists.update(without, with_)
    assert line.get_visible()
    assert artists.lines[("with_balancer", "whole")] is line
    assert len(axes[0].get_legend().get_texts()) == 2
    plt.close("all")


def test_explorer_redraws_when_a_control_changes() -> None:
    """Four controls above a PNG image: drawn when made, and again on every change."""
    widget = figures.quarter_truck_explorer(record_time=1.0)
    controls, image, status = widget.children
    assert [c.description for c in controls.children] == [
        "speed [mph]",
        "imbalance [oz]",
        "degradation",
        "balancer",
    ]
    first = bytes(image.value)
    assert first.startswith(b"\x89PNG")
    controls.children[1].value = 0.0
    assert bytes(image.value).startswith(b"\x89PNG")
    assert bytes(image.value) != first
    second = bytes(image.value)
    controls.children[3].value = False  # the balancer box: shows or hides its curve
    assert bytes(image.value) != second
    assert status.value == ""
