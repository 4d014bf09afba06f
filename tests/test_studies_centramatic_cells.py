"""Tests of the functions the centramatic notebooks call instead of long code cells.

chassis_lib.studies.centramatic: the report's operating point (is_report_point), the
sweeps beyond it (closed_form_damping_power, uncertainty_grid, uncertainty_band,
balancer_break_even, beyond_table) and the degressive law of the assumed Fig. 5 curve
(damper_law_force, damper_law_errors); chassis_lib.studies.centramatic_fleet:
summary_published_keys; chassis_lib.viz.centramatic: plot_damper_curve and
plot_saving_sweeps.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import dataclasses

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from chassis_lib.paths import data_dir
from chassis_lib.published import load_published
from chassis_lib.studies import centramatic as studies
from chassis_lib.studies.centramatic_fleet import summary_check, summary_published_keys
from chassis_lib.suspension import DamperCurve, load_damper_curve
from chassis_lib.units import to_si
from chassis_lib.validation import ParameterError
from chassis_lib.vehicles import quarter_truck as qt
from chassis_lib.vehicles.linear_quarter_car import quarter_car_modes
from chassis_lib.viz import centramatic as figures

TRUCK = qt.load_quarter_truck()
CHRONO = pd.read_csv(data_dir() / "centramatic" / "MAN_Kat1_shock_table.csv")


def _sweep(name: str, values, saving) -> pd.DataFrame:
    """A savings_sweep-shaped table with a given saving [-] (other columns filled)."""
    values = np.asarray(values, dtype=float)
    saving = np.asarray(saving, dtype=float)
    return pd.DataFrame(
        {
            "W_o_kWh": np.full(values.size, 170.0),
            "W_n_kWh": 170.0 * (1.0 - saving),
            "saving": saving,
            "damping_saved_W": np.linspace(1.0, 50.0, values.size),
            "slip_saved_W": np.full(values.size, 0.5),
            "rolling_added_W": np.linspace(20.0, 60.0, values.size),
            "min_tire_force_N": np.full(values.size, 27000.0),
        },
        index=pd.Index(values, name=name),
    )


# ---------------------------------------------------------------------------------------
# The report's operating point
# ---------------------------------------------------------------------------------------


def test_is_report_point_at_the_reports_inputs_only() -> None:
    """57.5 mph, 8 + 2 oz, 30 % (and 2 h when given) is the point; any input off it is not."""
    point = {
        "speed": TRUCK.speed,
        "imbalance": TRUCK.imbalance,
        "damper_degradation": TRUCK.damper_degradation,
    }
    assert studies.is_report_point(TRUCK, **point)
    assert studies.is_report_point(**point)  # the truck of data/centramatic by default
    assert studies.is_report_point(TRUCK, duration=TRUCK.duration, **point)
    assert studies.is_report_point(TRUCK, **{**point, "speed": TRUCK.speed * (1 + 1e-12)})
    assert not studies.is_report_point(TRUCK, duration=0.5 * TRUCK.duration, **point)
    for key in point:
        assert not studies.is_report_point(TRUCK, **{**point, key: 1.01 * point[key]})
    with pytest.raises(ParameterError):
        studies.is_report_point("truck", **point)


# ---------------------------------------------------------------------------------------
# Closed form over speed
# ---------------------------------------------------------------------------------------


def test_closed_form_damping_power_sums_the_wheel_ends_of_the_linear_power_curve() -> None:
    """At each speed: sum over the axles of wheel ends x (shock damper + tyre damping
    power) of linear_power_curve at the linearised damper, an independent path."""
    speeds = to_si(np.array([30.0, 57.5, 90.0]), "mph")
    power = studies.closed_form_damping_power(speeds, truck=TRUCK)
    assert power.shape == speeds.shape
    for v, p in zip(speeds, power, strict=True):
        expected = 0.0
        for axle in qt.AXLES:
            c_lin = studies.linear_quarter_car(axle, truck=TRUCK).suspension_damping
            curve = studies.linear_power_curve([c_lin], axle=axle, speed=float(v), truck=TRUCK)
            row = curve.iloc[0]
            expected += TRUCK.wheel_end(axle).wheel_ends * (
                row["shock_damper_W"] + row["tire_damping_W"]
            )
        assert p == pytest.approx(expected, rel=1e-9)
    assert np.all(np.diff(power) > 0.0)  # far below the wheel-hop mode: ~omega^4


def test_closed_form_damping_power_refuses_non_positive_speeds() -> None:
    for speeds in ([0.0, 10.0], [[10.0, 20.0]], [], [-5.0]):
        with pytest.raises(ParameterError):
            studies.closed_form_damping_power(speeds, truck=TRUCK)


# ---------------------------------------------------------------------------------------
# Uncertainty grid and band
# ---------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def report_saving() -> float:
    without = qt.truck_work(TRUCK.speed, TRUCK.duration, False, truck=TRUCK)
    with_ = qt.truck_work(TRUCK.speed, TRUCK.duration, True, truck=TRUCK)
    return qt.savings(without, with_)


def test_uncertainty_grid_is_the_saving_over_damper_scale_and_tyre_stiffness(
    report_saving,
) -> None:
    """Unit factors give the report point's saving; the labels name the two inputs."""
    grid = studies.uncertainty_grid([1.0, 2.0], [1.0, 0.5], truck=TRUCK)
    assert grid.index.name == "damper curve scale"
    assert grid.columns.name == "k_z factor"
    assert list(grid.index) == [1.0, 2.0]
    assert list(grid.columns) == [1.0, 0.5]
    assert grid.loc[1.0, 1.0] == pytest.approx(report_saving, rel=1e-12)
    stiffer_damper = studies.savings_sweep("damper_scale", [2.0], truck=TRUCK)["saving"].iloc[0]
    assert grid.loc[2.0, 1.0] == pytest.approx(stiffer_damper, rel=1e-12)
    assert np.all(np.abs(grid.to_numpy()) < 0.01)  # fractions, not percent


def test_uncertainty_band_varies_one_input_at_a_time() -> None:
    speeds = to_si(np.array([40.0, 57.5]), "mph")
    band = studies.uncertainty_band(speeds, [1.0], [1.0, 2.0], truck=TRUCK)
    assert band.columns.names == ["input", "factor"]
    assert list(band.columns) == [
        ("damper_scale", 1.0),
        ("tyre_stiffness_factor", 1.0),
        ("tyre_stiffness_factor", 2.0),
    ]
    np.testing.assert_allclose(band.index.to_numpy(), speeds)
    base = studies.savings_sweep("speed", speeds, truck=TRUCK)["saving"].to_numpy()
    np.testing.assert_allclose(band[("damper_scale", 1.0)].to_numpy(), base, rtol=1e-12)
    np.testing.assert_allclose(band[("tyre_stiffness_factor", 1.0)].to_numpy(), base, rtol=1e-12)
    assert not np.allclose(band[("tyre_stiffness_factor", 2.0)].to_numpy(), base, rtol=1e-6)


# ---------------------------------------------------------------------------------------
# Break-even and the table beyond the report
# ---------------------------------------------------------------------------------------


def test_balancer_break_even_interpolates_the_speed_and_solves_the_fit() -> None:
    """saving = (v - 40) / 1000 crosses zero at 40 m/s; saving = -0.002 + 5 m^2 at
    m = 0.02 kg exactly."""
    low = _sweep("speed", [20.0, 30.0], [-0.02, -0.01])
    high = _sweep("speed", [50.0, 45.0], [0.01, 0.005])  # joined and sorted by speed
    masses = np.array([0.0, 0.1, 0.2, 0.3]) * 0.1
    imbalance = _sweep("imbalance", masses, -0.002 + 5.0 * masses**2)
    found = studies.balancer_break_even([low, high], imbalance)
    assert found.speed == pytest.approx(40.0, rel=1e-12)
    assert found.speed_rising
    assert found.imbalance == pytest.approx(0.02, rel=1e-9)
    slope, intercept = found.imbalance_fit
    assert slope == pytest.approx(5.0, rel=1e-9)
    assert intercept == pytest.approx(-0.002, rel=1e-9)
    np.testing.assert_allclose(found.saving_at_imbalance([0.0, 0.02]), [-0.002, 0.0], atol=1e-12)
    with pytest.raises(dataclasses.FrozenInstanceError):
        found.speed = 1.0


def test_balancer_break_even_without_a_crossing_is_nan() -> None:
    """A saving that stays negative has no break-even speed; a fit whose saving falls
    with the imbalance has no break-even mass; a saving that dips is not rising."""
    speeds = _sweep("speed", [20.0, 30.0, 40.0], [-0.02, -0.03, -0.01])
    masses = np.array([0.0, 0.1, 0.2])
    imbalance = _sweep("imbalance", masses, -0.001 - 2.0 * masses**2)
    found = studies.balancer_break_even([speeds], imbalance)
    assert np.isnan(found.speed)
    assert not found.speed_rising
    assert np.isnan(found.imbalance)


def test_beyond_table_lists_the_maxima_break_even_and_wheel_hop() -> None:
    by_speed = _sweep("speed", to_si(np.array([20.0, 47.5, 75.0]), "mph"), [-0.3, -0.2, -0.1])
    by_imbalance = _sweep("imbalance", to_si(np.array([0.0, 8.0, 16.0]), "oz"), [-0.4, -0.5, -0.2])
    by_degradation = _sweep("damper_degradation", [0.0, 0.25, 0.5], [-0.5, -0.6, -0.45])
    grid = pd.DataFrame(
        [[0.001, -0.002], [-0.003, -0.004]],
        index=pd.Index([0.25, 4.0], name="damper curve scale"),
        columns=pd.Index([0.5, 2.0], name="k_z factor"),
    )
    break_even = studies.BalancerBreakEven(
        speed=to_si(88.0, "mph"),
        speed_rising=False,
        imbalance=to_si(19.0, "oz"),
        imbalance_fit=(1.0, -0.1),
    )
    modes = quarter_car_modes(studies.linear_quarter_car("drive", truck=TRUCK))
    table = studies.beyond_table(by_speed, by_imbalance, by_degradation, grid, break_even, modes)
    assert list(table.columns) == ["value", "unit", "note"]
    assert list(table.index) == [
        "largest saving over 20-75 mph",
        "largest saving over 0-16 oz",
        "largest saving over 0-50 % damping degradation",
        "largest saving over the uncertainty band",
        "speed above which the balancers save energy",
        "imbalance above which the balancers save energy",
        "wheel-hop natural frequency, drive wheel end (linearised)",
    ]
    np.testing.assert_allclose(
        table["value"].to_numpy()[:6], [-10.0, -20.0, -45.0, 0.1, 88.0, 19.0], rtol=1e-12
    )
    assert table["value"].iloc[6] == pytest.approx(modes.natural_frequencies_hz[1])
    assert list(table["unit"]) == ["%", "%", "%", "%", "mph", "oz", "Hz"]
    assert list(table["note"])[:4] == [
        "at 75 mph",
        "at 16 oz",
        "at 50 %",
        "damper scale 0.25-4 x k_z factor 0.5-2",
    ]
    assert table["note"].iloc[4].endswith("(the saving is not monotonic!)")
    assert "overdamped" in table["note"].iloc[6]


# ---------------------------------------------------------------------------------------
# The degressive law of the assumed Fig. 5 curve
# ---------------------------------------------------------------------------------------


def test_damper_law_force_is_the_sampled_law_scaled_like_the_curve() -> None:
    """At the table velocities the law is dv b(dv) of the table (it was sampled from it);
    scaled=True multiplies by the curve's scale, scaled=False does not."""
    curve = load_damper_curve()
    law = studies.damper_law_force(curve, curve.velocities)
    np.testing.assert_allclose(law, curve.velocities * curve.coefficients, rtol=1e-5)
    assert np.all(np.sign(law) == np.sign(curve.velocities))  # > 0 in extension
    doubled = load_damper_curve(scale=2.0)
    v = np.array([-0.3, -0.01, 0.02, 0.4])
    np.testing.assert_allclose(
        studies.damper_law_force(doubled, v), 2.0 * studies.damper_law_force(curve, v)
    )
    np.testing.assert_array_equal(
        studies.damper_law_force(doubled, v, scaled=False), studies.damper_law_force(curve, v)
    )
    bare = DamperCurve(np.array([-0.06, 0.06]), np.array([1e4, 1e4]))
    with pytest.raises(ParameterError):
        studies.damper_law_force(bare, v)
    with pytest.raises(ParameterError):
        studies.damper_law_force(curve, v, scaled="yes")


def test_damper_law_errors_against_the_chrono_table() -> None:
    """The law reproduces Chrono's MAN Kat1 table to 5e-6 and the curve the law to ~1e-6;
    a perturbed table shows as its perturbation."""
    law_error, sample_error = studies.damper_law_errors(load_damper_curve(), CHRONO)
    assert 0.0 < law_error < 1e-5
    assert 0.0 < sample_error < 1e-5
    perturbed = CHRONO.copy()
    perturbed.loc[perturbed.index[-1], "force_N"] *= 1.01
    assert studies.damper_law_errors(load_damper_curve(), perturbed)[0] == pytest.approx(
        0.01 / 1.01, rel=1e-3
    )
    # the scale moves the curve and the law together: the sample error stays
    assert studies.damper_law_errors(load_damper_curve(scale=3.0), CHRONO)[1] == pytest.approx(
        sample_error, rel=1e-6
    )


# ---------------------------------------------------------------------------------------
# The executive summary's published keys
# ---------------------------------------------------------------------------------------


def test_summary_published_keys_match_each_figure_by_its_value() -> None:
    check = summary_check()
    published = load_published("centramatic")
    keys = summary_published_keys(check, published)
    assert len(keys) == len(check)
    numbers = ~check["figure"].str.startswith("more than")
    for key, stated in zip(np.array(keys)[numbers], check["stated"][numbers], strict=True):
        assert key.startswith("summary_")
        assert published[key].value == pytest.approx(stated, rel=1e-9)
    assert keys[0] == "summary_fuel_saving"
    # the bound "more than 240 billion miles" is a statement, not a number, in published.toml
    assert published["summary_heavy_truck_miles"].is_statement
    assert keys[-1] == "(none stating 2.4e+11 mi)"
    # both readings of a figure ("TONS", "NO2") go to the one entry that states it
    assert len(set(keys)) < len(keys)
    odd = check.iloc[:1].assign(stated=[123.456])
    assert summary_published_keys(odd, published) == ["(none stating 123.456 %)"]
    with pytest.raises(ParameterError):
        summary_published_keys(check[["figure"]], published)


# ---------------------------------------------------------------------------------------
# Figures
# ---------------------------------------------------------------------------------------


def test_plot_damper_curve_draws_the_curve_its_law_and_the_study_range() -> None:
    curve = load_damper_curve()
    fig, axes = plt.subplots(1, 2)
    try:
        figures.plot_damper_curve(
            axes,
            curve,
            source_table=CHRONO,
            study_velocity=0.013,
            plot_velocity=0.4,
            damper_degradation=0.3,
            steer_factor=0.7,
        )
        ax, bx = axes
        labels = [line.get_label() for line in bx.get_lines()]
        assert "drive/trailer, 30 % degraded" in labels
        assert "steer (x 0.7), degraded" in labels
        assert "Chrono MAN Kat1 table" in labels
        legend = [t.get_text() for t in ax.get_legend().get_texts()]
        assert "linear extrapolation" in legend
        assert "|dv| of the study" in legend
        assert ax.get_xlim()[0] <= -0.4
        assert ax.get_xlim()[1] >= 0.4
        chrono_line = bx.get_lines()[-1]
        assert np.all(np.abs(chrono_line.get_xdata()) <= 0.4)
        with pytest.raises(ParameterError):
            figures.plot_damper_curve(
                axes,
                curve,
                source_table=CHRONO,
                study_velocity=0.013,
                plot_velocity=0.0,
                damper_degradation=0.3,
                steer_factor=0.7,
            )
    finally:
        plt.close(fig)


def test_plot_saving_sweeps_draws_four_panels_in_mph_and_oz() -> None:
    speeds = to_si(np.array([20.0, 47.5, 75.0]), "mph")
    by_speed = _sweep("speed", speeds, [-0.003, -0.002, -0.001])
    by_wide_speed = _sweep("speed", to_si(np.array([80.0, 100.0]), "mph"), [-0.0005, 0.001])
    masses = to_si(np.array([0.0, 8.0, 16.0]), "oz")
    by_imbalance = _sweep("imbalance", masses, [-0.003, -0.0025, -0.002])
    by_degradation = _sweep("damper_degradation", [0.0, 0.25, 0.5], [-0.0005, -0.0006, -0.0004])
    band = pd.DataFrame(
        np.array([[-0.003, -0.004, -0.002], [-0.001, -0.0015, -0.0008]]),
        index=pd.Index(to_si(np.array([20.0, 70.0]), "mph"), name="speed"),
        columns=pd.MultiIndex.from_tuples(
            [("damper_scale", 0.25), ("damper_scale", 4.0), ("tyre_stiffness_factor", 0.5)],
            names=["input", "factor"],
        ),
    )
    break_even = studies.balancer_break_even([by_speed, by_wide_speed], by_imbalance)
    closed = to_si(np.linspace(2.0, 130.0, 5), "mph")
    fig, axes = plt.subplots(2, 2)
    try:
        figures.plot_saving_sweeps(
            axes,
            by_speed=by_speed,
            by_wide_speed=by_wide_speed,
            by_imbalance=by_imbalance,
            by_degradation=by_degradation,
            band=band,
            closed_speeds=closed,
            closed_power=np.linspace(0.1, 400.0, 5),
            break_even=break_even,
            report_saving=2.11,
            report_truck_power=1805.5,
            truck=TRUCK,
        )
        ax, bx, cx, dx = axes.flat
        assert ax.get_title() == "over speed (report: +2.11 % at 57.5 mph, off scale)"
        legend = [t.get_text() for t in ax.get_legend().get_texts()]
        assert legend[0] == "damper x0.25-4, k_z x0.5-0.5"
        assert "beyond 75 mph" in legend
        np.testing.assert_allclose(ax.get_lines()[0].get_xdata(), [20.0, 47.5, 75.0])
        np.testing.assert_allclose(ax.get_lines()[0].get_ydata(), [-0.3, -0.2, -0.1])
        np.testing.assert_allclose(bx.get_lines()[0].get_xdata(), [0.0, 8.0, 16.0])
        fit = bx.get_lines()[1]  # the fit, extrapolated past its zero
        assert fit.get_xdata()[-1] >= 16.0
        assert cx.get_title() == "over the damper degradation (57.5 mph, 10 oz)"
        assert dx.get_yscale() == "log"
        assert "report's saving, 1,806 W" in [t.get_text() for t in dx.get_legend().get_texts()]
    finally:
        plt.close(fig)
