"""The grids, tables, scorecard claims and figure of the stefanow2025 notebooks, moved
from their cells into chassis_lib.studies.stefanow2025 and chassis_lib.viz.stefanow2025.

The claim functions are tested on small hand-made tables whose answer is known: each
adds its rows in the order the notebook's scorecard lists them, with the verdict the
table implies (the notebooks themselves check, through their committed scorecards, that
the rows are those the cells used to write). The tables and grids that call the model
are tested on a few cheap operating points.
"""

from __future__ import annotations

from types import SimpleNamespace

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from chassis_lib.scorecard import RowKind, Scorecard
from chassis_lib.soil import load_soil, soil_names
from chassis_lib.studies.stefanow2025 import (
    EFFICIENCY_MAP_OUTPUTS,
    SOIL_PARAMETERS,
    WHEEL_PARAMETERS,
    bulldozing_bias_shift,
    claim_appendix_maps,
    claim_efficiency_maps,
    claim_friction_pull_maps,
    claim_optimal_bias_over_pull,
    claim_optimal_bias_position,
    claim_reading_cases,
    claim_rigid_wheel,
    claim_simulation_run,
    claim_zoomed_maps,
    graded_values,
    optimal_bias_where_locked,
    reading_cases_table,
    sensitivity_base_values,
    sensitivity_case,
)
from chassis_lib.validation import ParameterError
from chassis_lib.vehicles.offroad_truck import (
    TruckOperatingPoint,
    load_truck,
    locked_state,
    optimal_torque_bias,
)
from chassis_lib.viz.stefanow2025 import plot_pressure_sinkage_paths

SOILS = [load_soil(name) for name in soil_names()]  # sand, sandy loam, clayey loam


def card() -> Scorecard:
    return Scorecard("stefanow2025", "test")


def verdicts(scorecard: Scorecard) -> list[tuple[str, float]]:
    """(key, reproduced) of the claim and result rows, in order."""
    return [(r.key, r.reproduced) for r in scorecard.rows if r.kind != RowKind.CHECK]


# --- grids and base values --------------------------------------------------------------


def test_graded_values_include_the_end_and_are_exact_grid_floats() -> None:
    values = graded_values(0.0, 0.4, 0.1)
    assert values.tolist() == [0.0, 0.1, 0.2, 0.3, 0.4]  # 0.3, not 0.30000000000000004
    assert graded_values(0.45, 0.75, 0.01)[-1] == 0.75
    assert len(graded_values(0.0, 50_000.0, 1_250.0)) == 41


def test_graded_values_refuse_a_step_that_is_not_positive() -> None:
    with pytest.raises(ParameterError, match="step"):
        graded_values(0.0, 1.0, 0.0)


def test_efficiency_map_outputs_are_fields_of_an_operating_point() -> None:
    fields = set(TruckOperatingPoint.__dataclass_fields__) | {
        name for name in dir(TruckOperatingPoint) if not name.startswith("_")
    }
    assert set(EFFICIENCY_MAP_OUTPUTS) <= fields
    assert len(set(EFFICIENCY_MAP_OUTPUTS)) == len(EFFICIENCY_MAP_OUTPUTS)


def test_sensitivity_base_values_give_back_the_base_soil_and_truck() -> None:
    sand, truck = load_soil("sand"), load_truck()
    base = sensitivity_base_values(sand, truck)
    assert list(base) == [*SOIL_PARAMETERS, *WHEEL_PARAMETERS]
    assert base["k_e_ratio"] == pytest.approx(sand.k_e / sand.k_phi)
    assert base["wheel_diameter"] == 2 * truck.wheel_radius
    for name, value in base.items():
        case = sensitivity_case(name, value, soil=sand, truck=truck)
        assert case.soil.k_e == pytest.approx(sand.k_e)
        assert case.truck.wheel_radius == pytest.approx(truck.wheel_radius)
        assert getattr(case.soil, name, value) == pytest.approx(getattr(sand, name, value))


# --- tables that call the model ---------------------------------------------------------


def test_optimal_bias_where_locked_only_where_a_point_of_the_window_locks() -> None:
    sand = load_soil("sand")
    index = pd.MultiIndex.from_product(
        [["sand"], [10_000.0, 20_000.0], [0.0, 0.05]], names=["soil", "drawbar_pull", "mu_d"]
    )
    maps = pd.DataFrame({"mode": ["open", "locked", "open", "open"]}, index=index)
    optimal = optimal_bias_where_locked(
        maps, [sand], [10_000.0, 20_000.0], load_ratio=0.6, bulldozing=True
    )
    assert optimal.name == "beta_tb_opt"
    assert optimal["sand", 10_000.0] == optimal_torque_bias(
        sand, load_ratio=0.6, drawbar_pull=10_000.0, bulldozing=True
    )
    assert np.isnan(optimal["sand", 20_000.0])


def test_bulldozing_bias_shift_has_both_readings_and_one_without_bulldozing() -> None:
    shift = bulldozing_bias_shift(SOILS[:2], load_ratio=0.6, drawbar_pull=10_000.0)
    assert list(shift.columns) == [
        ("printed", True),
        ("printed", False),
        ("text", True),
        ("text", False),
    ]
    assert list(shift.index) == ["sand", "sandy_loam"]
    # without bulldozing there is no bulldozing moment to read two ways
    assert shift[("printed", False)].tolist() == shift[("text", False)].tolist()
    expected = locked_state(
        SOILS[0], load_ratio=0.6, drawbar_pull=10_000.0, bulldozing_moment="text"
    ).optimal_torque_bias
    assert shift.loc["sand", ("text", True)] == expected


def test_reading_cases_table_skips_the_printed_k_c_on_other_soils() -> None:
    cases = {"the model": {}, "k_c as printed (sandy loam)": {"as_printed": True}}
    table = reading_cases_table(
        cases,
        ["sandy_loam", "clayey_loam"],
        drawbar_pulls=[10_000.0],
        mu_values=[0.05],
        bias_values=[0.6],
        pulls=[0.0, 10_000.0, 20_000.0],
        load_ratio=0.6,
    )
    assert list(table.index) == [
        ("sandy_loam", "the model"),
        ("sandy_loam", "k_c as printed (sandy loam)"),
        ("clayey_loam", "the model"),
    ]
    assert list(table.columns) == [
        "largest R_D carried locked [kN]",
        "locked points 10 kN",
        "max eta_d 10 kN",
        "immobilised share, heaviest",
    ]
    carried = [
        p
        for p in (0.0, 10_000.0, 20_000.0)
        if locked_state("clayey_loam", load_ratio=0.6, drawbar_pull=p).carried
    ]
    assert table.loc[("clayey_loam", "the model"), "largest R_D carried locked [kN]"] == (
        max(carried, default=0.0) / 1e3
    )
    assert table["immobilised share, heaviest"].between(0.0, 1.0).all()


# --- scorecard claims -------------------------------------------------------------------


def test_claim_simulation_run() -> None:
    series = pd.DataFrame({"speed": [5.0, 4.9, 5.0]}, index=[0.0, 1.0, 2.0])
    run = SimpleNamespace(
        series=series,
        settled=True,
        tractive_efficiency=0.53,
        ledger=SimpleNamespace(relative_residual=1e-14),
    )
    errors = pd.Series([1e-11, 1e-12], index=[2e-4, 1e-4])
    scorecard = card()
    claim_simulation_run(
        scorecard,
        run,
        SimpleNamespace(tractive_efficiency=0.53),
        errors,
        set_speed=5.0,
        t_end=2.0,
        floor=1e-9,
    )
    assert verdicts(scorecard) == [
        ("fig03_speed_drops_then_settles", 1.0),
        ("fig04_time_step_error", 1e-9),  # below the floor: the floor as a bound
        ("fig04_error_decreases_with_step", 0.0),
    ]
    checks = [r for r in scorecard.rows if r.kind == RowKind.CHECK]
    assert [r.reproduced for r in checks] == [0.53, 1e-14]
    assert "lowest speed 4.9000 m/s" in scorecard.rows[0].note


def efficiency_maps() -> pd.DataFrame:
    """Fig. 9 on a 3 x 5 grid: FWD/RWD flat, a lock band widening with mu_d, one open column."""
    mu, bias = [0.0, 0.1, 0.2], [0.0, 0.4, 0.6, 0.8, 1.0]
    mode = {
        0.0: ["front_wheel_drive"] * 3,
        0.4: ["open", "locked", "locked"],
        0.6: ["open", "open", "locked"],
        0.8: ["open", "open", "open"],
        1.0: ["rear_wheel_drive"] * 3,
    }
    eta = {
        0.0: [0.3] * 3,
        0.4: [0.6, 0.55, 0.55],
        0.6: [0.51, 0.5, 0.55],
        0.8: [0.5, 0.45, 0.4],
        1.0: [0.35] * 3,
    }
    rows = []
    for b in bias:
        for i, m in enumerate(mu):
            rows.append({"mu_d": m, "torque_bias": b, "mode": mode[b][i], "eta": eta[b][i]})
    fine = pd.DataFrame(rows).set_index(["mu_d", "torque_bias"]).sort_index()
    fine["tractive_efficiency"] = fine.pop("eta")
    fine["transmission_efficiency"] = np.where(fine["mode"] == "locked", 1.0, 0.9)
    fine["mechanical_efficiency"] = fine["tractive_efficiency"] + 0.3
    fine["slip_efficiency"] = 1.0 - fine["tractive_efficiency"]
    fine["input_torque"] = 1.0
    fine["product_minus_eta_d"] = 0.01
    fine["differential_efficiency"] = 0.9
    fine["eq22_loss_share"] = 1.0
    fine.loc[(0.1, 0.6), "eq22_loss_share"] = -1.0
    return fine


def test_claim_efficiency_maps() -> None:
    scorecard = card()
    claim_efficiency_maps(scorecard, efficiency_maps(), optimal_bias=0.43, load_ratio=0.5)
    assert verdicts(scorecard) == [
        ("fig09_single_axle_independent_of_mu_d", 1.0),
        ("fig09_lock_area_triangular", 1.0),
        ("fig09_open_area_decreases_with_mu_d", 1.0),
        ("fig09_highest_open_at_zero_friction", 1.0),
        ("fig09_best_mode_locked", 1.0),
        ("fig09_mechanical_slip_reversed", 1.0),
        ("fig09_beta_opt_differs_from_beta_lr", 1.0),
        ("eq25_product_is_eta_d", 0.0),
    ]
    locked_eta_t, negative_losses = (r for r in scorecard.rows if r.kind == RowKind.CHECK)
    assert locked_eta_t.reproduced == 1.0
    assert negative_losses.reproduced == 0.0
    assert negative_losses.note.endswith("it would be 1")
    assert scorecard.rows[1].note.endswith("0, 1, 2")


def lock_tables() -> tuple[pd.DataFrame, pd.DataFrame, pd.Series, pd.Series]:
    """beta_tb_opt moving left with R_D, bulldozing shifting it rearward, on every soil."""
    pulls = [0.0, 10_000.0, 20_000.0, 30_000.0]
    with_dozing = [0.7, 0.62, 0.60, np.nan]
    without = [0.6, 0.58, 0.57, np.nan]
    text = [0.7, 0.64, 0.61, np.nan]
    rows, text_rows = [], []
    for soil in SOILS:
        for pull, a, b, t in zip(pulls, with_dozing, without, text, strict=True):
            rows.append((soil.name, True, 0.6, pull, bool(np.isfinite(a)), a))
            rows.append((soil.name, False, 0.6, pull, bool(np.isfinite(b)), b))
            text_rows.append((soil.name, 0.6, pull, bool(np.isfinite(t)), t))
    columns = ["carried", "optimal_torque_bias"]
    lock = pd.DataFrame(
        rows, columns=["soil", "bulldozing", "load_ratio", "drawbar_pull", *columns]
    ).set_index(["soil", "bulldozing", "load_ratio", "drawbar_pull"])
    text_lock = pd.DataFrame(
        text_rows, columns=["soil", "load_ratio", "drawbar_pull", *columns]
    ).set_index(["soil", "load_ratio", "drawbar_pull"])
    carried_max = pd.Series(
        20_000.0,
        index=pd.MultiIndex.from_tuples(
            [(s.name, d, 0.6) for s in SOILS for d in (True, False)],
            names=["soil", "bulldozing", "load_ratio"],
        ),
    )
    off_optimum = pd.Series(
        {
            (s.name, pull, offset): value
            for s in SOILS
            for pull in (10_000.0, 20_000.0)
            for offset, value in ((-0.05, 0.1), (0.0, 0.5), (0.05, 0.2))
        }
    ).rename_axis(["soil", "drawbar_pull", "offset"])
    return lock.sort_index(), text_lock.sort_index(), carried_max, off_optimum


def test_claim_optimal_bias_over_pull() -> None:
    lock, text_lock, carried_max, _ = lock_tables()
    scorecard = card()
    claim_optimal_bias_over_pull(
        scorecard, lock, text_lock, carried_max, soils=SOILS, load_ratio=0.6
    )
    per_soil = [
        ("fig10_12_beta_opt_right_at_small_pull", 1.0),
        ("fig10_12_beta_opt_shifts_left", 1.0),
    ] * 2
    assert verdicts(scorecard) == [
        *per_soil * 3,
        ("fig13_beta_opt_approaches_beta_lr", 1.0),
        ("fig13_beta_opt_half_beyond_capacity", 0.0),
    ]
    assert scorecard.rows[0].note == "Sand, beta_lr = 0.6: beta_tb_opt 0.6200 at 10 kN"
    assert "(20 kN on sand here)" in scorecard.rows[-1].note


def test_claim_optimal_bias_position() -> None:
    lock, text_lock, _, off_optimum = lock_tables()
    scorecard = card()
    claim_optimal_bias_position(
        scorecard, lock, text_lock, off_optimum, soils=SOILS, bias_deviation=0.05, mu_d=0.05
    )
    assert verdicts(scorecard) == [
        ("fig15_bulldozing_shifts_rearward", 1.0),
        ("fig15_bulldozing_shifts_rearward", 1.0),
        ("section4_bias_forward_of_weight", 0.0),  # with bulldozing: 0.62, 0.60 >= 0.6
        ("section4_bias_forward_of_weight", 1.0),  # without: 0.58, 0.57 < 0.6
        ("section4_bias_forward_of_weight", 0.0),
        ("section4_deviation_drastic_drop", 1.0),  # 1 - 0.1 / 0.5 = 80 %
    ]
    assert "> 0 at 100.0 % of the 9 (soil, beta_lr, R_D)" in scorecard.rows[0].note
    assert scorecard.rows[0].note.endswith("median +0.0400")  # 0.1, 0.04, 0.03 per soil
    assert "Sand 80 %" in scorecard.rows[-1].note


def test_claim_rigid_wheel() -> None:
    slips = np.linspace(0.0, 1.0, 5)
    rising = pd.DataFrame({"pull": [-1.0, 6.0, 8.0, 8.5, 8.7]}, index=slips)
    peaked = pd.DataFrame({"pull": [-1.0, 9.0, 8.0, 7.0, 6.0]}, index=slips)
    curves = {"sand": rising, "sandy_loam": rising, "clayey_loam": peaked}
    loads = [5_000.0, 25_000.0]
    by_load = {
        (s.name, q): pd.DataFrame({"pull": np.array([0.0, 1.0]) * q}) for s in SOILS for q in loads
    }
    contact = SimpleNamespace
    contacts = {
        "sand": (contact(sinkage=0.05, rut_depth=0.04), contact(sinkage=0.06)),
        "sandy_loam": (contact(sinkage=0.08, rut_depth=0.07), contact(sinkage=0.09)),
        "clayey_loam": (contact(sinkage=0.07, rut_depth=0.06), contact(sinkage=0.08)),
    }
    ruts = pd.DataFrame({"Sand": [0.01, 0.015]}, index=[1.0, 4.0])
    scorecard = card()
    claim_rigid_wheel(
        scorecard,
        curves,
        by_load,
        contacts,
        ruts,
        soils=SOILS,
        loads=loads,
        k_e_factors=[1.0, 4.0],
        shear_displacement="linear",
    )
    assert verdicts(scorecard) == [
        ("fig07_pull_positive_only_above_zero_slip", 1.0),
        ("fig07_janosi_hanamoto_asymptotic", 1.0),
        ("fig07_janosi_hanamoto_asymptotic", 1.0),
        ("fig07_clayey_loam_peak", 1.0),
        ("fig08_slip_effect_grows_with_load", 1.0),
        ("fig06_sinkage_follows_stiffness", 1.0),
        ("section21_multipass_rear_sinks_less", 1.0),
        ("fig06_rut_proportional_to_k_e", 0.0),  # x1.5 for x4
    ]
    assert scorecard.rows[-1].note.startswith("the rut deepens with k_E but is not proportional")
    assert "Sand x1.50" in scorecard.rows[-1].note


def test_claim_zoomed_maps() -> None:
    pulls = [10_000.0, 20_000.0, 30_000.0]
    modes = {  # per soil and pull, the modes of a two-point window
        "sand": [["locked", "open"]] * 3,
        "sandy_loam": [["locked", "open"], ["locked", "open"], ["open", "open"]],
        "clayey_loam": [["locked", "open"], ["open", "open"], ["immobilized"] * 2],
    }
    etas = {"sand": [0.6, 0.55, 0.5], "sandy_loam": [0.6, 0.55, 0.4], "clayey_loam": [0.5, 0.4, 0]}
    rows = []
    for soil in SOILS:
        for pull, mode, eta in zip(pulls, modes[soil.name], etas[soil.name], strict=True):
            for bias, m in zip((0.55, 0.65), mode, strict=True):
                rows.append((soil.name, pull, 0.05, bias, m, eta))
    maps = (
        pd.DataFrame(
            rows,
            columns=["soil", "drawbar_pull", "mu_d", "torque_bias", "mode", "tractive_efficiency"],
        )
        .set_index(["soil", "drawbar_pull", "mu_d", "torque_bias"])
        .sort_index()
    )
    optimal = pd.Series(
        {(s.name, p): b for s in SOILS for p, b in zip(pulls, (0.62, 0.61, 0.6), strict=True)}
    )
    optimal["sandy_loam", 30_000.0] = np.nan
    shift = pd.DataFrame(
        {("printed", True): 0.62, ("printed", False): 0.58, ("text", True): 0.64},
        index=[s.name for s in SOILS],
    )
    shift[("text", False)] = 0.58
    scorecard = card()
    claim_zoomed_maps(
        scorecard, maps, optimal, shift, soils=SOILS, drawbar_pulls=pulls, load_ratio=0.6
    )
    per_soil = [
        ("fig10_12_beta_opt_right_at_small_pull", 1.0),
        ("fig10_12_beta_opt_shifts_left", 1.0),
        ("fig10_12_bulldozing_shifts_rear_small_pull", 1.0),
        ("fig10_12_bulldozing_shifts_rear_small_pull", 1.0),
    ]
    assert verdicts(scorecard) == [
        *per_soil * 3,
        ("fig10_sand_lock_area_all_pulls", 1.0),
        ("fig11_sandy_loam_lock_disappears_30kN", 1.0),
        ("fig12_clayey_loam_noticeable_20kN", 1.0),
        ("fig12_clayey_loam_immobilised_30kN", 1.0),
    ]
    assert scorecard.rows[1].note == "Sand: 10 kN: 0.6200, 20 kN: 0.6100, 30 kN: 0.6000"
    assert scorecard.rows[13].note.startswith("locked grid points at 30 kN: 0; max eta_d")


def test_claim_friction_pull_maps() -> None:
    mus, pulls = [0.0, 0.2, 0.4, 0.6], [0.0, 10_000.0, 20_000.0, 30_000.0]
    rows = []
    for soil in SOILS:
        for mu in mus:
            for pull in pulls:
                locked = mu >= 0.4 and (pull <= 20_000.0 or soil.name != "clayey_loam")
                if locked:
                    eta = 0.7 if pull > 0 else 0.0
                else:  # open: lower with friction, mobile up to a pull growing with mu_d
                    eta = 0.0 if pull == 0 or pull > 10_000.0 + 50_000.0 * mu else 0.6 - mu
                rows.append((soil.name, mu, pull, "locked" if locked else "open", eta))
    maps = pd.DataFrame(
        rows, columns=["soil", "mu_d", "drawbar_pull", "mode", "tractive_efficiency"]
    ).set_index(["soil", "mu_d", "drawbar_pull"])
    first = {s.name: 0.4 for s in SOILS}
    scorecard = card()
    claim_friction_pull_maps(
        scorecard,
        maps,
        first,
        {s.name: 0.35 for s in SOILS},
        soils=SOILS,
        mu_d_max=0.6,
        load_ratio=0.4,
        torque_bias=0.66,
    )
    per_soil = [
        ("fig14_lock_friction", 0.4),
        ("fig14_friction_extends_pull", 1.0),
        ("fig14_open_zone_best_at_low_friction", 1.0),
        ("fig14_second_zone_same_shape", 1.0),
    ]
    assert verdicts(scorecard) == [
        *per_soil,
        ("fig14_second_zone_higher_wider", 1.0),
        *per_soil,
        ("fig14_second_zone_higher_wider", 1.0),
        *per_soil,
        ("fig14_clayey_loam_second_zone_ends_earlier", 1.0),  # locked to 20 kN, open to 30
    ]
    assert scorecard.rows[0].note.endswith("from mu_d = 0.35")
    assert scorecard.rows[0].quantity == (
        "Sand: first mu_d with the differential locked (beta_lr 0.4, beta_tb 0.66)"
    )


def test_claim_appendix_maps() -> None:
    ratios = [0.3, 0.5, 0.7]
    soils = [s.name for s in SOILS]
    index = pd.MultiIndex.from_tuples(
        [
            (moment, dozing, soil, ratio, bias)
            for moment, dozing in (("printed", False), ("printed", True), ("text", True))
            for soil in soils
            for ratio in ratios
            for bias in (0.0, 1.0)
        ],
        names=["bulldozing_moment", "bulldozing", "soil", "load_ratio", "torque_bias"],
    )
    single = pd.DataFrame(index=index)
    ratio_of = single.index.get_level_values("load_ratio")
    bias_of = single.index.get_level_values("torque_bias")
    # the loaded axle drives well, the unloaded one poorly; FWD on sand at 0.7 immobilised
    single["tractive_efficiency"] = np.where((ratio_of < 0.5) == (bias_of == 0.0), 0.5, 0.3)
    single.loc[(ratio_of == 0.5) & (bias_of == 1.0), "tractive_efficiency"] = 0.55
    single["mode"] = "rear_wheel_drive"
    single.loc[bias_of == 0.0, "mode"] = "front_wheel_drive"
    single["slip_rear"] = -0.01
    for moment in ("printed", "text"):
        single.loc[(moment, True, "sand", 0.7, 0.0), ["tractive_efficiency", "mode"]] = [
            0.0,
            "immobilized",
        ]
    drive = (
        single["tractive_efficiency"]
        .unstack("torque_bias")
        .rename(columns={0.0: "FWD", 1.0: "RWD"})
    )
    drive["RWD >= FWD"] = drive["RWD"] >= drive["FWD"]
    optimal = {(s, r): 0.2 + 0.5 * r for s in soils for r in ratios}
    friction = pd.DataFrame(
        {
            "tractive_efficiency": [0.5, 0.6] * len(soils) * len(ratios),
            "mode": ["open", "locked"] * len(soils) * len(ratios),
        },
        index=pd.MultiIndex.from_tuples(
            [(s, r, mu, 0.5) for s in soils for r in ratios for mu in (0.0, 0.1)],
            names=["soil", "load_ratio", "mu_d", "torque_bias"],
        ),
    )
    scorecard = card()
    claim_appendix_maps(
        scorecard, friction, single, drive, optimal, soils=SOILS, load_ratios=ratios
    )
    assert verdicts(scorecard) == [
        ("figA_lock_area_moves_with_load_ratio", 1.0),
        ("figA1_sand_front_load_one_axle_eta", 0.5),  # FWD at beta_lr 0.3, printed moment
        ("figA1_sand_front_load_one_axle_eta", 0.3),  # RWD
        ("figA1_sand_front_load_rwd_moves", 1.0),
        ("figA1_sand_front_load_one_axle_eta", 0.5),  # the text's moment
        ("figA1_sand_front_load_one_axle_eta", 0.3),
        ("figA1_sand_front_load_rwd_moves", 1.0),
        ("figA1_sand_rear_load_fwd_immobilised", 1.0),
        ("figA1_sand_rear_load_fwd_immobilised", 1.0),
        ("figA2_A3_torque_to_unloaded_axle_drops", 1.0),  # 0.3 < 0.8 x 0.5
        ("section4_rwd_better_than_fwd", 1.0),  # no bulldozing: 6 of 9
        ("section4_rwd_better_than_fwd", 1.0),  # printed: 7 of 9
        ("section4_rwd_better_than_fwd", 1.0),
        ("fig09_best_mode_locked", 1.0),
    ]
    assert scorecard.rows[7].note.endswith("braked by the bulldozing moment, drag)")
    assert scorecard.rows[10].note == (
        "no bulldozing: RWD at least as good as FWD in 6 of 9 soil and load-ratio cases"
    )
    assert scorecard.rows[9].note.startswith("driving the unloaded axle costs more than 20 %")
    assert " in 4 of 4 soil" in scorecard.rows[9].note


def test_claim_reading_cases() -> None:
    columns = {
        "largest R_D carried locked [kN]": [40.0, 49.0, 40.0],
        "locked points 10 kN": [5, 5, 3],
        "max eta_d 10 kN": [0.6, 0.6, 0.5],
        "locked points 20 kN": [4, 4, 0],
        "max eta_d 20 kN": [0.55, 0.56, 0.3],
        "locked points 30 kN": [0, 2, 0],
        "max eta_d 30 kN": [0.4, 0.6, 0.0],
        "immobilised share, heaviest": [0.0, 0.0, 1.0],
    }
    readings = pd.DataFrame(
        columns,
        index=pd.MultiIndex.from_tuples(
            [
                ("sandy_loam", "the model"),
                ("sandy_loam", "k_c as printed"),
                ("clayey_loam", "the model"),
            ],
            names=["soil", "reading"],
        ),
    )
    runs = pd.DataFrame(
        {
            "mode": ["open", "open", "immobilized", "immobilized"],
            "eta_d": [0.3, 0.35, 0.0, 0.0],
        },
        index=pd.MultiIndex.from_tuples(
            [
                ("sandy_loam", 0.55),
                ("sandy_loam", 0.6),
                ("clayey_loam", 0.55),
                ("clayey_loam", 0.6),
            ],
            names=["soil", "torque_bias"],
        ),
    )
    scorecard = card()
    claim_reading_cases(scorecard, readings, runs, drawbar_pulls=[10_000.0, 20_000.0, 30_000.0])
    assert verdicts(scorecard) == [
        ("fig11_sandy_loam_lock_disappears_30kN", 1.0),
        ("fig11_sandy_loam_lock_disappears_30kN", 0.0),  # k_c as printed: still locks
        ("fig12_clayey_loam_immobilised_30kN", 1.0),
        ("fig12_clayey_loam_immobilised_30kN", 1.0),
        ("fig11_sandy_loam_lock_disappears_30kN", 1.0),
    ]
    assert scorecard.rows[0].note == (
        "the model: 0.0 locked points at 30 kN, max eta_d 0.550 at 20 kN and 0.400 at 30 kN; "
        "carried locked up to 40 kN"
    )
    assert scorecard.rows[3].note == (
        "time stepping (the paper's method): beta_tb 0.55: immobilized, eta_d 0.000, "
        "beta_tb 0.6: immobilized, eta_d 0.000"
    )


# --- figure -----------------------------------------------------------------------------


def test_plot_pressure_sinkage_paths_draws_every_branch_and_the_primary_curve() -> None:
    sand = load_soil("sand")

    def path(depth: float) -> pd.DataFrame:
        z = np.linspace(0.0, depth, 5)
        return pd.DataFrame(
            {
                "branch": ["loading"] * 5 + ["unloading"] * 5,
                "sinkage": np.concatenate([z, z[::-1]]),
                "pressure": np.concatenate([1e4 * z, 5e3 * z[::-1]]),
            }
        )

    paths = {"front wheel": path(0.08), "rear wheel, in the rut": path(0.1)}
    fig, ax = plt.subplots()
    plot_pressure_sinkage_paths(
        ax, paths, path(0.1), sand, width=0.4, front_sinkage=0.08, rear_sinkage=0.1
    )
    labels = [line.get_label() for line in ax.get_lines()]
    assert labels == [
        "front wheel, loading",
        "front wheel, unloading",
        "rear wheel, in the rut, loading",
        "rear wheel, in the rut, unloading",
        "Eq. (14) as printed, k_E z",
        "primary curve (Eq. 1)",
    ]
    printed = ax.get_lines()[4]
    assert printed.get_xdata().max() == pytest.approx(7.5)  # the last point <= 8 cm
    primary = ax.get_lines()[5]
    assert primary.get_ydata()[-1] == pytest.approx(1e-3 * sand.pressure(0.1, 0.4))
    assert ax.get_xlabel() == "sinkage z [cm]"
    plt.close(fig)
