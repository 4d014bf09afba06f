"""The tum2016 study and figure functions that the notebooks' cells call (issue 15 part 5:
no notebook cell longer than a screen): the component sub-models of Section 3.2 (wheel
bearing load cases and the hub's equilibrium, drive-shaft sweeps and the form of the
shift of Eqs. 13-14, the caliper's transfer function, disc rotations and drag after an
application), the band of Fig. 12 over the parameter variations, the explorer's check
against whole drives, and the figures drawn from them.

No two-track drive runs here: the drive-level functions get small tables of the form a
drive gives (or the response surface's predictions), so the module runs in seconds."""

from __future__ import annotations

import math
from types import SimpleNamespace

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from chassis_lib.losses import bearing, brake, driveshaft
from chassis_lib.studies.tum2016 import (
    DISTRIBUTION_GROUPS,
    POTENTIALS,
    ApplicationDrag,
    articulation_sweeps,
    braking_load_case,
    chassis_shares,
    cornering_load_case,
    disc_rotation_study,
    drag_after_application,
    hub_equilibrium_residual,
    load_explorer_surface,
    loss_distribution,
    play_reset_pressure,
    predict_losses,
    shift_form_difference,
    surface_check_table,
    transfer_function_curves,
    variation_band,
)
from chassis_lib.viz.tum2016 import (
    plot_bearing_loads,
    plot_chassis_share_and_groups,
    plot_disc_rotation,
    plot_joint_angles_and_efficiency,
    plot_potentials,
    plot_slip_stiffness_study,
    plot_transfer_function,
    plot_variation_band,
)

HUB = bearing.load_bearing()
CALIPER = brake.load_brake()
SHAFT = driveshaft.load_drive_shaft()
DEG = math.pi / 180


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


# --- wheel bearing ---------------------------------------------------------------------


def _bearing_cases(n_points: int = 33):
    cornering = cornering_load_case(
        HUB,
        static_wheel_load=1848.0,
        lateral_transfer_per_g=1249.0,
        max_acceleration=0.8,
        n_points=n_points,
    )
    braking = braking_load_case(
        HUB,
        CALIPER,
        static_wheel_load=1848.0,
        longitudinal_transfer_per_g=813.0,
        max_acceleration=0.8,
        n_points=n_points,
    )
    return cornering, braking


def test_the_wheel_load_cases_sweep_the_forces_of_the_notebook() -> None:
    """Cornering: a_y from -a to +a, F_z = F_stat - dF a_y clipped at zero, F_y = F_z a_y,
    no braking; braking: a_x from 0 to a, F_x = -F_z a_x and the pad force of the caliper
    carrying -F_x r_stat."""
    cornering, braking = _bearing_cases()
    assert cornering.acceleration[0] == -0.8
    assert cornering.acceleration[-1] == 0.8
    np.testing.assert_allclose(cornering.vertical_force, 1848.0 - 1249.0 * cornering.acceleration)
    np.testing.assert_allclose(
        cornering.lateral_force, cornering.vertical_force * cornering.acceleration
    )
    assert not cornering.brake_force_x.any()
    assert not cornering.longitudinal_force.any()
    np.testing.assert_allclose(
        braking.longitudinal_force, -braking.vertical_force * braking.acceleration
    )
    fbx, fbz = brake.caliper_force_on_disc(
        -braking.longitudinal_force * HUB.static_radius,
        CALIPER.effective_radius,
        CALIPER.caliper_angle,
    )
    np.testing.assert_array_equal(braking.brake_force_x, fbx)
    np.testing.assert_array_equal(braking.brake_force_z, fbz)
    assert braking.loads.drag_torque.shape == (33,)


def test_a_lifted_wheel_carries_no_load() -> None:
    """Beyond the lift-off acceleration the cornering load is clipped at zero, not negative."""
    cornering = cornering_load_case(
        HUB, static_wheel_load=1000.0, lateral_transfer_per_g=2000.0, max_acceleration=1.0,
        n_points=5,
    )  # fmt: skip
    assert cornering.vertical_force.min() == 0.0
    assert cornering.vertical_force[-1] == 0.0


def test_the_row_loads_balance_the_hub_and_a_wrong_load_is_found() -> None:
    """The residual of the equilibrium is rounding for the model's loads; a row load off
    by 1 N shows as about 1 N."""
    cornering, braking = _bearing_cases()
    assert hub_equilibrium_residual(HUB, cornering, braking) < 1e-9
    loads = cornering.loads
    wrong = SimpleNamespace(**{**vars(loads), "radial_outboard_z": loads.radial_outboard_z + 1.0})
    shifted = SimpleNamespace(**{**vars(cornering), "loads": wrong})
    assert hub_equilibrium_residual(HUB, shifted, braking) == pytest.approx(1.0, rel=1e-6)


def test_straight_running_splits_the_load_by_the_offset() -> None:
    """At a_y = 0 the row loads differ by 2 F_z s_bearing / a_bearing (the closed form)."""
    cornering, _ = _bearing_cases()
    middle = cornering.acceleration.size // 2
    loads = cornering.loads
    difference = loads.radial_outboard[middle] - loads.radial_inboard[middle]
    expected = 2 * 1848.0 * HUB.bearing_offset / HUB.pressure_centre_distance
    assert difference == pytest.approx(expected, rel=1e-9)


def test_the_bearing_figure_has_three_panels_and_a_power_axis() -> None:
    cornering, braking = _bearing_cases(9)
    fig, axes = plt.subplots(1, 3)
    plot_bearing_loads(axes, cornering, braking, wheel_speed=50.0, friction_coefficient=0.002,
                       speed_kmh=50.0)  # fmt: skip
    assert len(fig.axes) == 4  # the power axis twinned on the third panel
    assert [len(ax.lines) for ax in axes] == [4, 3, 2]
    assert fig.axes[3].get_ylim() == pytest.approx(np.array(axes[2].get_ylim()) * 50.0)
    assert "mu_L = 0.002" in axes[2].get_title()


# --- drive shaft -----------------------------------------------------------------------


def test_the_articulation_sweeps_cover_travel_and_steer() -> None:
    sweeps = articulation_sweeps(SHAFT, max_wheel_travel=0.08, max_steer=30 * DEG, n_points=41)
    assert sweeps.travel[0] == -0.08
    assert sweeps.travel[-1] == 0.08
    assert sweeps.travel[sweeps.design] == pytest.approx(0.0, abs=1e-15)
    np.testing.assert_allclose(sweeps.levels, [-0.04, 0.0, 0.04])
    assert sweeps.over_travel.inner.shape == (41,)
    assert sweeps.over_steer.outer.shape == (3, 41)
    # without steer the two joints articulate alike (Fig. 3)
    np.testing.assert_allclose(sweeps.over_travel.inner, sweeps.over_travel.outer, atol=1e-3)
    # steering articulates the outer joint more than straight ahead
    assert sweeps.over_steer.outer[1].max() > sweeps.over_steer.outer[1, 20]


@pytest.mark.parametrize("joint", driveshaft.JOINTS)
def test_both_forms_of_the_shift_agree_at_the_measured_angle(joint: str) -> None:
    """The loss-proportional shift is defined to agree with the paper's parallel one at
    the angle of the measurements: there the difference is rounding, away from it not."""
    reference = 7 * DEG
    assert shift_form_difference(SHAFT, joint, [reference], reference) < 1e-12
    away = shift_form_difference(SHAFT, joint, np.array([0.0, 15 * DEG]), reference)
    assert 0.0 < away < 0.05


def test_the_driveshaft_figure_draws_both_joints_at_both_points() -> None:
    sweeps = articulation_sweeps(SHAFT, max_wheel_travel=0.08, max_steer=30 * DEG, n_points=11)
    angles = np.linspace(0.0, 20.0, 21) * DEG
    _fig, axes = plt.subplots(1, 3)
    point = {"drive_torque": 150.0, "shaft_speed": 50.0, "speed_kmh": 50.0, "measured_at": 7 * DEG}
    plot_joint_angles_and_efficiency(axes, SHAFT, sweeps, angles, **point)
    assert [len(ax.lines) for ax in axes] == [2, 3, 5]  # 4 efficiency curves + the 7 deg line
    np.testing.assert_allclose(axes[2].lines[0].get_xdata(), np.linspace(0.0, 20.0, 21))


# --- brake caliper ---------------------------------------------------------------------


def test_the_transfer_function_passes_table2_and_dissipates_in_a_loop() -> None:
    curves = transfer_function_curves(CALIPER, loop_peak=400e-6)
    assert curves.overlap[-1] == pytest.approx(7e-3)
    assert curves.loop_points == 500
    assert curves.loop_overlap.size == 1500
    for overlap, torque in zip(curves.table2_overlap, curves.table2_torque, strict=True):
        assert np.interp(overlap, curves.overlap, curves.piston_side) == pytest.approx(
            torque, rel=1e-3
        )
    assert curves.loop_area > 0.0
    # inside the elastic range the loop closes on itself: no area
    elastic = transfer_function_curves(CALIPER, loop_peak=0.5 * CALIPER.caliper_rollback)
    assert abs(elastic.loop_area) < 1e-3 * curves.loop_area


def _rotation_study(n_rotations: int = 2, points: int = 90):
    return disc_rotation_study(
        CALIPER, HUB, vertical_force=2500.0, lateral_force=-1500.0, pressure=40e5,
        disc_runout=25e-6, thickness_variation=5e-6, n_rotations=n_rotations,
        points_per_rotation=points,
    )  # fmt: skip


def test_a_disc_rotation_study_runs_tilted_and_flat() -> None:
    study = _rotation_study()
    assert study.n_rotations == 2
    assert study.angles.size == 180
    assert study.settled.shape == (90,)
    assert study.first.shape == (90,)
    np.testing.assert_array_equal(study.settled, study.run.torque[-90:])
    assert 0 <= study.rise_points < 90
    # the tilt of Eq. 16 changes the torque; the study's own rotation reproduces its run
    assert not np.array_equal(study.run.torque, study.flat.torque)
    np.testing.assert_array_equal(study.rotation(study.state).torque, study.run.torque)
    t_x, _ = brake.upright_torque(
        vertical_force=2500.0,
        lateral_force=-1500.0,
        static_radius=HUB.static_radius,
        bearing_offset=HUB.bearing_offset,
    )
    assert study.upright_torque_x == pytest.approx(float(t_x))


def test_drag_after_application_repeats_the_study_at_its_own_pressure() -> None:
    study = _rotation_study()
    drag = drag_after_application(study, [0.0, 40e5])
    assert isinstance(drag, ApplicationDrag)
    assert drag.settled[1] == pytest.approx(study.settled.mean(), rel=1e-12)
    assert drag.first_rotation[1] == pytest.approx(study.first.mean(), rel=1e-12)
    assert drag.settled.shape == (2,)


def test_the_play_is_reset_where_the_piston_force_meets_the_seal_friction() -> None:
    pressure = play_reset_pressure(CALIPER)
    force = pressure * CALIPER.piston_area
    assert force * CALIPER.torque_per_force == pytest.approx(CALIPER.piston_seal_torque)


def test_the_brake_figures_draw_their_curves() -> None:
    _fig, axes = plt.subplots(1, 2)
    plot_transfer_function(axes, transfer_function_curves(CALIPER, n_points=701, loop_points=50))
    assert [len(ax.lines) for ax in axes] == [3, 3]
    assert axes[0].get_yscale() == "symlog"
    _fig, axes = plt.subplots(1, 2)
    study = _rotation_study()
    plot_disc_rotation(axes, study, pressure_bar=40.0)
    assert [len(ax.lines) for ax in axes] == [5, 5]
    assert "after 40 bar" in axes[0].get_title()
    turn = axes[0].lines[1].get_xdata()
    assert turn[0] == pytest.approx(0.0, abs=1e-9)
    assert turn[-1] < 360.0


# --- drive-level tables and figures ----------------------------------------------------


def _runs_table() -> pd.DataFrame:
    groups = list(DISTRIBUTION_GROUPS)
    rows = []
    for study, offset, share in (("baseline", 0.0, 29.0), ("parameter", 1.0, 30.0),
                                 ("parameter", -2.0, 28.0), ("style", 9.0, 40.0)):  # fmt: skip
        row = {"study": study, "share, battery [%]": share}
        row.update({f"{g} [%]": 10.0 * (k + 1) + offset for k, g in enumerate(groups)})
        rows.append(row)
    return pd.DataFrame(rows)


def test_the_variation_band_spans_the_baseline_and_the_variations_only() -> None:
    band = variation_band(_runs_table(), {"rolling resistance": 0.65})
    groups = band.groups
    assert list(groups.index) == list(DISTRIBUTION_GROUPS)
    np.testing.assert_allclose(groups["baseline [%]"], [10, 20, 30, 40, 50])
    np.testing.assert_allclose(groups["min [%]"], [8, 18, 28, 38, 48])
    np.testing.assert_allclose(groups["max [%]"], [11, 21, 31, 41, 51])  # the style row left out
    assert groups.loc["rolling resistance", "paper [%]"] == 65.0
    assert groups["paper [%]"].isna().sum() == 4
    assert (band.share_low, band.share_high) == (28.0, 30.0)


def test_the_band_figure_marks_what_the_paper_does_not_give() -> None:
    _fig, (left, right) = plt.subplots(1, 2)
    band = variation_band(_runs_table(), {"rolling resistance": 0.65})
    plot_variation_band(left, right, band, baseline_share=29.0, straight_share=27.0,
                        paper_share=24.0, expected=(17.0, 21.0))  # fmt: skip
    texts = [t.get_text() for t in right.texts]
    assert texts.count("no value\nin the paper") == 4
    assert len(right.patches) == 2 * len(DISTRIBUTION_GROUPS)


def test_the_surface_check_of_a_drive_against_itself_is_zero() -> None:
    """A 'drive' whose energies are the surface's own prediction differs from it by
    nothing: the check compares like with like."""
    surface = load_explorer_surface()
    combos = [{"road_class": "C", "style": "brisk", "rolling_resistance": 0.007},
              {"road_class": "A", "style": "gentle", "damper_scale": 1.5}]  # fmt: skip
    drives = []
    for combo in combos:
        levers = {k: v for k, v in combo.items() if k not in ("road_class", "style")}
        energy = predict_losses(
            surface, road_class=combo["road_class"], style=combo["style"], **levers
        )
        shares = chassis_shares(energy)
        drives.append(SimpleNamespace(chassis_losses=shares.losses, battery_share=shares.battery))
    checks = surface_check_table(surface, combos, drives)
    assert list(checks.index) == ["road_class=C, style=brisk, rolling_resistance=0.007",
                                  "road_class=A, style=gentle, damper_scale=1.5"]  # fmt: skip
    np.testing.assert_allclose(
        checks["battery share, driven [%]"], checks["battery share, surface [%]"], rtol=1e-12
    )
    points = checks.filter(like="points").to_numpy()
    assert points.shape == (2, len(DISTRIBUTION_GROUPS))
    np.testing.assert_allclose(points, 0.0, atol=1e-12)


def _effects(scale: float) -> pd.DataFrame:
    names = list(POTENTIALS)
    primary = -scale * np.arange(1, len(names) + 1, dtype=float)
    secondary = np.array([0.5, -0.2, 2.0, 0.1, -0.1, 1.5]) * scale
    return pd.DataFrame({"label": [POTENTIALS[n][0] for n in names], "primary [%]": primary,
                         "secondary [%]": secondary, "total [%]": primary + secondary},
                        index=names)  # fmt: skip


def test_the_potentials_figure_stacks_a_secondary_effect_of_the_same_sign() -> None:
    effects = {"battery": _effects(1.0), "differential": _effects(0.8)}
    order = pd.DataFrame(
        {"share": np.arange(6.0), "saving": np.arange(6.0)}, index=list(POTENTIALS)
    )
    _fig, (top, bottom) = plt.subplots(2, 1)
    plot_potentials(top, bottom, effects, order, ordered_alike=True)
    bars = top.containers
    assert len(bars) == 2
    secondary = effects["battery"]["secondary [%]"].to_numpy()
    primary = effects["battery"]["primary [%]"].to_numpy()
    starts = np.array([b.get_x() for b in bars[1]])
    np.testing.assert_allclose(starts, np.where(np.sign(secondary) == np.sign(primary), primary, 0))
    assert bottom.get_title() == "order alike"
    assert bottom.get_xscale() == "symlog"
    assert [t.get_text() for t in top.get_yticklabels()] == effects["battery"]["label"].tolist()


def test_the_fig12_figure_labels_both_bases_and_every_group() -> None:
    energy = predict_losses(load_explorer_surface())
    shares = chassis_shares(energy)
    groups = loss_distribution(shares.losses)
    paper = pd.Series({"rolling resistance": 0.65, "tyre slip": 0.15}).reindex(groups.index)
    _fig, (left, right) = plt.subplots(1, 2)
    plot_chassis_share_and_groups(
        left, right, shares_by_base={"battery": shares.battery, "outputs": shares.differential},
        groups=groups, paper=paper, paper_share=24.0, expected=(17.0, 21.0), chassis_per_km=25.2,
    )  # fmt: skip
    assert [t.get_text() for t in left.texts] == [
        f"{100 * shares.battery:.1f} %",
        f"{100 * shares.differential:.1f} %",
    ]
    assert len(right.texts) == len(groups)
    assert sum("no value in the paper" in t.get_text() for t in right.texts) == 3
    assert "25.2 Wh/km" in right.get_title()


def test_the_tyre_study_figure_marks_the_target_and_the_radial_range() -> None:
    scales = [0.3, 0.55, 1.0]
    spread = pd.DataFrame(
        {g: [0.1 * (k + 1)] * 3 for k, g in enumerate(DISTRIBUTION_GROUPS)}, index=scales
    )
    spread["tyre slip"] = [0.2, 0.12, 0.07]
    thirds = spread.copy()
    thirds["tyre slip"] = [0.21, 0.125, 0.071]
    _fig, (ax, slip_ax) = plt.subplots(1, 2)
    plot_slip_stiffness_study(ax, slip_ax, spread, thirds, per_degree=0.226, target=0.15,
                              stiffness_at_target=0.364, radial_range=(0.11, 0.19))  # fmt: skip
    assert slip_ax.get_xscale() == "log"
    labels = [line.get_label() for line in slip_ax.lines]
    assert "15 % at x 0.36" in labels
    assert "equal thirds (on the WLTC curve: at most 1.00 points apart)" in labels
    assert next(t.get_text() for t in ax.get_xticklabels()) == "x 0.3\n6.8 %/deg"
