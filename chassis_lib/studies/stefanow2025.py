"""The stefanow2025 studies on the off-road truck: the one-at-a-time sensitivity of
Fig. 5 and the cut over the torque bias that the explorer draws.

:func:`one_at_a_time` changes one parameter of the soil or of the wheel from its base
value and solves the steady state (:func:`chassis_lib.vehicles.offroad_truck.steady_state`);
the other parameters keep their base values. Parameters are named as the fields of
:class:`~chassis_lib.soil.Soil` and
:class:`~chassis_lib.vehicles.offroad_truck.TruckParameters`, plus ``k_e_ratio``, the
secondary stiffness as a multiple of k_phi (the paper's way of varying k_E) and
``wheel_diameter``.

:func:`torque_bias_curves` solves the steady states of one operating point over the
whole torque-bias range (a cut through the maps of Figs. 9-15 at fixed mu_d), which
:mod:`chassis_lib.viz.stefanow2025` draws and explores.

The rest keeps the notebooks' cells short: :func:`graded_values` (the graded axes of the
maps), the tables some notebooks show (:func:`sensitivity_base_values`,
:func:`optimal_bias_where_locked`, :func:`bulldozing_bias_shift`,
:func:`reading_cases_table`), and one ``claim_*`` function per notebook or paper item
that adds the notebook's scorecard rows, each of the paper's statements tested on the
notebook's results (:func:`claim_simulation_run` for Figs. 3-4,
:func:`claim_rigid_wheel` for Figs. 6-8, :func:`claim_efficiency_maps` for Fig. 9,
:func:`claim_zoomed_maps` for Figs. 10-12, :func:`claim_friction_pull_maps` for Fig. 14,
:func:`claim_appendix_maps` for Figs. A1-A6, and :func:`claim_optimal_bias_over_pull`,
:func:`claim_optimal_bias_position` and :func:`claim_reading_cases` for the book's
studies beyond the paper).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from concurrent.futures import Executor
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from chassis_lib.scorecard import Scorecard
from chassis_lib.soil import Soil, as_soil, load_soil
from chassis_lib.sweep import sweep
from chassis_lib.validation import (
    ParameterError,
    require_int,
    require_real,
    require_real_sequence,
)
from chassis_lib.vehicles.offroad_truck import (
    LockedState,
    TruckParameters,
    load_truck,
    locked_state,
    optimal_torque_bias,
    steady_state,
    steady_state_map,
)

__all__ = [
    "EFFICIENCY_COLUMNS",
    "EFFICIENCY_MAP_OUTPUTS",
    "SOIL_PARAMETERS",
    "WHEEL_PARAMETERS",
    "SensitivityCase",
    "bulldozing_bias_shift",
    "claim_appendix_maps",
    "claim_efficiency_maps",
    "claim_friction_pull_maps",
    "claim_optimal_bias_over_pull",
    "claim_optimal_bias_position",
    "claim_reading_cases",
    "claim_rigid_wheel",
    "claim_simulation_run",
    "claim_zoomed_maps",
    "graded_values",
    "one_at_a_time",
    "optimal_bias_where_locked",
    "reading_cases_table",
    "sensitivity_base_values",
    "sensitivity_case",
    "torque_bias_curves",
]

#: Soil parameters that can be varied (fields of Soil, and k_E as a multiple of k_phi).
SOIL_PARAMETERS = (
    "k_c",
    "k_phi",
    "n",
    "k_e_ratio",
    "cohesion",
    "friction_angle",
    "shear_deformation_modulus",
    "density",
)
#: Wheel parameters that can be varied [m].
WHEEL_PARAMETERS = ("wheel_diameter", "wheel_width")


@dataclass(frozen=True)
class SensitivityCase:
    """One varied parameter set: its label and the soil and truck it makes."""

    parameter: str
    value: float
    soil: Soil
    truck: TruckParameters


def _case(parameter: str, value: float, soil: Soil, truck: TruckParameters) -> SensitivityCase:
    if parameter == "k_e_ratio":
        return SensitivityCase(parameter, value, replace(soil, k_e=value * soil.k_phi), truck)
    if parameter == "wheel_diameter":
        return SensitivityCase(parameter, value, soil, replace(truck, wheel_radius=value / 2))
    if parameter == "wheel_width":
        return SensitivityCase(parameter, value, soil, replace(truck, wheel_width=value))
    if parameter in SOIL_PARAMETERS:
        return SensitivityCase(parameter, value, replace(soil, **{parameter: value}), truck)
    raise ParameterError(
        "parameter", parameter, "one of " + ", ".join(SOIL_PARAMETERS + WHEEL_PARAMETERS)
    )


def sensitivity_case(
    parameter: str,
    value: float,
    *,
    soil: Soil | str = "sand",
    truck: TruckParameters | None = None,
) -> SensitivityCase:
    """The soil and truck with one parameter set to ``value`` (the others as given).

    Parameters
    ----------
    parameter : str
        One of :data:`SOIL_PARAMETERS` or :data:`WHEEL_PARAMETERS`.
    value : float
        Its value, in SI units (``k_e_ratio``: k_E / k_phi).
    soil : Soil or str
        Base soil (stefanow2025 Table 2 by name).
    truck : TruckParameters, optional
        Base truck; ``None`` means Table 1.

    Raises
    ------
    ParameterError
        For an unknown parameter, or a value the varied soil or truck rejects.
    """
    base_soil = as_soil(soil)
    base_truck = load_truck() if truck is None else truck
    return _case(parameter, require_real_sequence(parameter, [value])[0], base_soil, base_truck)


def _solve_case(case: SensitivityCase, **operating_point):
    """Steady state of one case (module level, so that process pools can run it)."""
    return steady_state(case.soil, truck=case.truck, **operating_point)


def one_at_a_time(
    values: Mapping[str, Sequence[float]],
    *,
    soil: Soil | str = "sand",
    truck: TruckParameters | None = None,
    operating_point: Mapping[str, float | bool],
    executor: Executor | None = None,
    progress: bool = True,
) -> pd.DataFrame:
    """Steady states with one parameter at a time set to each of its ``values``.

    Parameters
    ----------
    values : Mapping[str, Sequence[float]]
        Parameter name (see :data:`SOIL_PARAMETERS`, :data:`WHEEL_PARAMETERS`) -> the
        values it takes, in SI units (``friction_angle`` in rad, ``k_e_ratio`` in -).
    soil : Soil or str
        Base soil (stefanow2025 Table 2 by name).
    truck : TruckParameters, optional
        Base truck; ``None`` means Table 1.
    operating_point : Mapping
        The other arguments of ``steady_state``: ``mu_d``, ``torque_bias``,
        ``load_ratio``, ``drawbar_pull`` and optionally ``bulldozing``.
    executor, progress
        As in :func:`chassis_lib.sweep.sweep`.

    Returns
    -------
    pandas.DataFrame
        Indexed by (parameter, value), with ``tractive_efficiency``, ``mode``,
        ``slip_front`` and ``slip_rear``.

    Raises
    ------
    ParameterError
        For an unknown parameter or a value outside the parameter's range (the varied
        soil or truck is validated like a loaded one).
    """
    base_soil = as_soil(soil)
    base_truck = load_truck() if truck is None else truck
    cases = [
        _case(name, value, base_soil, base_truck)
        for name, sequence in values.items()
        for value in require_real_sequence(name, sequence)
    ]
    table = sweep(
        _solve_case,
        {"case": cases},
        outputs=["tractive_efficiency", "mode", "slip_front", "slip_rear"],
        fixed=dict(operating_point),
        executor=executor,
        progress=progress,
    )
    table.index = pd.MultiIndex.from_tuples(
        [(c.parameter, c.value) for c in cases], names=["parameter", "value"]
    )
    return table


#: The efficiencies of a steady state (stefanow2025 Eqs. 23-27) that
#: :func:`torque_bias_curves` tabulates.
EFFICIENCY_COLUMNS = (
    "tractive_efficiency",
    "mechanical_efficiency",
    "slip_efficiency",
    "transmission_efficiency",
)


def torque_bias_curves(
    soil: Soil | str,
    *,
    load_ratio: float,
    drawbar_pull: float,
    mu_d: float,
    points: int = 81,
    bulldozing: bool = True,
    biases: Sequence[float] | None = None,
) -> tuple[pd.DataFrame, LockedState]:
    """Steady states over the torque bias beta_tb in [0, 1] at one operating point.

    Parameters
    ----------
    soil : Soil or str
        The soil or its name.
    load_ratio, drawbar_pull, mu_d, bulldozing
        As in :func:`~chassis_lib.vehicles.offroad_truck.steady_state` (beta_lr [-],
        R_D [N], mu_d [-]).
    points : int
        Number of torque biases, evenly spaced from 0 to 1 (>= 2).
    biases : sequence of float, optional
        The torque biases to solve, each in [0, 1], instead of ``points`` evenly spaced
        ones (the explorer solves a coarse subset first).

    Returns
    -------
    table : pandas.DataFrame
        Indexed by ``torque_bias``, with the four efficiencies, ``mode`` and the slips.
    lock : LockedState
        The locked state (beta_tb_opt) of the same operating point.
    """
    soil = load_soil(soil) if isinstance(soil, str) else soil
    count = require_int("points", points, low=2, high=10_001)
    require_real("mu_d", mu_d, low=0.0, high=1.0, high_open=True)
    if biases is None:
        grid = np.linspace(0.0, 1.0, count)
    else:
        grid = sorted(set(require_real_sequence("biases", biases, low=0.0, high=1.0)))
    rows = []
    for bias in grid:
        point = steady_state(
            soil,
            mu_d=mu_d,
            torque_bias=float(bias),
            load_ratio=load_ratio,
            drawbar_pull=drawbar_pull,
            bulldozing=bulldozing,
        )
        rows.append(
            {
                "torque_bias": float(bias),
                **{name: getattr(point, name) for name in EFFICIENCY_COLUMNS},
                "mode": point.mode,
                "slip_front": point.slip_front,
                "slip_rear": point.slip_rear,
            }
        )
    lock = locked_state(
        soil, load_ratio=load_ratio, drawbar_pull=drawbar_pull, bulldozing=bulldozing
    )
    return pd.DataFrame(rows).set_index("torque_bias"), lock


# --- Grids, tables and scorecard claims of the stefanow2025 notebooks ----------------------
#
# The notebooks call these so that each of their cells is a few lines: the grids of the
# maps, the tables a notebook shows, and the rows each adds to its scorecard (the paper's
# statements tested on the notebook's own results, in the order the scorecard lists them).


def graded_values(start: float, stop: float, step: float) -> np.ndarray:
    """The values ``start, start + step, ...`` up to ``stop`` (included when on the grading).

    Parameters
    ----------
    start, stop : float
        First and largest value, in the axis's SI unit (e.g. mu_d [-], R_D [N]).
    step : float
        Grading (> 0), same unit.

    Returns
    -------
    numpy.ndarray
        The values, rounded to 6 decimals so that a grid point such as 0.3 is exactly the
        float a notebook selects it by.
    """
    step = require_real("step", step, low=0.0, low_open=True)
    return np.round(np.arange(start, stop + step / 2, step), 6)


#: The steady-state outputs of the Fig. 9 maps (:func:`~chassis_lib.vehicles.offroad_truck.
#: steady_state_map`): the efficiencies of Eqs. 23-27, the mode, the torques [N m] and
#: speeds [rad/s] of the transfer case, and the ledger's loss shares.
EFFICIENCY_MAP_OUTPUTS = (
    "tractive_efficiency",
    "mechanical_efficiency",
    "slip_efficiency",
    "transmission_efficiency",
    "efficiency_product",
    "differential_efficiency",
    "mode",
    "input_torque",
    "torque_front",
    "torque_rear",
    "omega_front",
    "omega_rear",
    "input_speed",
    "loss_shares",
)


def claim_efficiency_maps(
    card: Scorecard, fine: pd.DataFrame, *, optimal_bias: float, load_ratio: float
) -> None:
    """Add the rows of Fig. 9 and Eqs. (22), (25), (27) to ``card``, tested on the maps.

    Parameters
    ----------
    card : Scorecard
        The notebook's scorecard; rows are appended in the order of Section 3.
    fine : pandas.DataFrame
        The maps indexed by (mu_d, torque_bias), with the columns of
        :data:`EFFICIENCY_MAP_OUTPUTS` and two more the notebook derives:
        ``product_minus_eta_d`` (eta_m eta_s eta_t - eta_d [-]) and ``eq22_loss_share``
        (the differential's loss with Eq. 22's input speed, in % of P_in).
    optimal_bias : float
        beta_tb_opt of the operating point (Eq. 28) [-].
    load_ratio : float
        beta_lr of the maps [-].
    """
    eta = fine["tractive_efficiency"].unstack()
    mode = fine["mode"].unstack()
    card.claim(
        "fig09_single_axle_independent_of_mu_d",
        bool(eta[0.0].nunique() == 1 and eta[1.0].nunique() == 1),
    )
    locked_width = (mode == "locked").sum(axis=1)
    card.claim(
        "fig09_lock_area_triangular",
        bool(
            np.all(np.diff(locked_width.to_numpy()[1:]) >= 0)
            and locked_width.iloc[-1] > locked_width.iloc[1] > 0
        ),
        note="locked grid points per mu_d row: " + ", ".join(str(int(n)) for n in locked_width),
    )
    open_columns = [b for b in eta.columns if (mode[b] == "open").all()]
    card.claim(
        "fig09_open_area_decreases_with_mu_d",
        bool(open_columns) and all(np.all(np.diff(eta[b].to_numpy()) < 0) for b in open_columns),
        note=f"checked on the {len(open_columns)} torque biases that stay open for every mu_d",
    )
    best = fine["tractive_efficiency"].idxmax()
    card.claim(
        "fig09_highest_open_at_zero_friction",
        bool(best[0] == 0.0 and fine.loc[best, "mode"] == "open"),
        note=f"maximum {fine['tractive_efficiency'].max():.4f} at mu_d = {best[0]:g}, "
        f"beta_tb = {best[1]:g} ({fine.loc[best, 'mode']})",
    )
    rows_with_friction = eta.index[eta.index > 0]
    best_modes = [mode.loc[m, eta.loc[m].idxmax()] for m in rows_with_friction]
    card.claim(
        "fig09_best_mode_locked",
        all(m == "locked" for m in best_modes),
        note="best mode per mu_d > 0: " + ", ".join(best_modes),
    )
    locked = fine[fine["mode"] == "locked"]
    card.check(
        "Fig. 9 / Eq. (27)",
        "eta_t in the lock area (locked grid points)",
        1.0,
        float(locked["transmission_efficiency"].mean()) if len(locked) else 1.0,
        "-",
        reference="Eq. (27): a locked differential dissipates nothing (true by construction)",
    )
    correlation = np.corrcoef(fine["mechanical_efficiency"], fine["slip_efficiency"])[0, 1]
    card.claim(
        "fig09_mechanical_slip_reversed",
        bool(correlation < 0.0),
        note=(
            f"correlation of the two maps over the grid {correlation:.3f}; "
            f"eta_m = R_D / F_T spans {fine['mechanical_efficiency'].min():.4f}"
            f"-{fine['mechanical_efficiency'].max():.4f} here"
        ),
    )
    card.claim(
        "fig09_beta_opt_differs_from_beta_lr",
        bool(abs(optimal_bias - load_ratio) > 0.01),
        note=f"beta_tb_opt = {optimal_bias:.4f} vs beta_lr = {load_ratio:g}",
    )
    driven = fine[fine["input_torque"] > 0.0]
    card.claim(
        "eq25_product_is_eta_d",
        bool((driven["product_minus_eta_d"].abs() < 1e-3).all()),
        note=(
            f"the product exceeds the true eta_d by {driven['product_minus_eta_d'].min():.4f} to "
            f"{driven['product_minus_eta_d'].max():.4f}: the wheel torque is not F_T r and the "
            "differential's loss is not mu_d P_in"
        ),
    )
    card.check(
        "Eq. (22) / Section 2.2",
        "driven points where the differential's loss (Willis input speed) is negative",
        0.0,
        float((driven["differential_efficiency"] > 1.0 + 1e-12).sum()),
        "points",
        reference="second law",
        note=f"with the paper's Eq. (22) it would be {int((fine['eq22_loss_share'] < 0).sum())}",
    )


def _carried_curve(series: pd.Series) -> pd.Series:
    """beta_tb_opt over R_D where a locked state carries the pull, R_D > 0 only."""
    curve = series.dropna()
    return curve[curve.index > 0]


def claim_optimal_bias_over_pull(
    card: Scorecard,
    lock: pd.DataFrame,
    text_lock: pd.DataFrame,
    carried_max: pd.Series,
    *,
    soils: Sequence[Soil],
    load_ratio: float,
) -> None:
    """Add the rows of Figs. 10-13 on beta_tb_opt over the drawbar pull to ``card``.

    Parameters
    ----------
    card : Scorecard
        The notebook's scorecard.
    lock : pandas.DataFrame
        Locked states indexed by (soil name, bulldozing, beta_lr, R_D [N]), with
        ``optimal_torque_bias`` (NaN where no locked state carries the pull).
    text_lock : pandas.DataFrame
        The same with the text's bulldozing moment, indexed by (soil name, beta_lr, R_D).
    carried_max : pandas.Series
        Largest R_D carried locked [N] by (soil name, bulldozing, beta_lr).
    soils : sequence of Soil
        The soils, in the order of the rows.
    load_ratio : float
        beta_lr of the curves [-].
    """
    for soil in soils:
        curve = _carried_curve(lock.loc[(soil.name, True, load_ratio), "optimal_torque_bias"])
        monotone = bool(np.all(np.diff(curve.to_numpy()) <= 1e-9))
        card.claim(
            "fig10_12_beta_opt_right_at_small_pull",
            bool(curve.iloc[0] > load_ratio),
            note=f"{soil.display_name}, beta_lr = {load_ratio:g}: beta_tb_opt "
            f"{curve.iloc[0]:.4f} at {curve.index[0] / 1e3:g} kN",
        )
        card.claim(
            "fig10_12_beta_opt_shifts_left",
            bool(curve.iloc[-1] < curve.iloc[0] and monotone),
            note=(
                f"{soil.display_name}: {curve.iloc[0]:.4f} at {curve.index[0] / 1e3:g} kN, "
                f"{curve.iloc[-1]:.4f} at {curve.index[-1] / 1e3:g} kN (largest pull carried "
                f"locked); monotone: {monotone}"
            ),
        )
        text_curve = _carried_curve(text_lock.loc[(soil.name, load_ratio), "optimal_torque_bias"])
        card.claim(
            "fig10_12_beta_opt_right_at_small_pull",
            bool(text_curve.iloc[0] > load_ratio),
            note=f"the text's moment, {soil.display_name}: beta_tb_opt "
            f"{text_curve.iloc[0]:.4f} at {text_curve.index[0] / 1e3:g} kN",
        )
        card.claim(
            "fig10_12_beta_opt_shifts_left",
            bool(text_curve.iloc[-1] < text_curve.iloc[0]),
            note=(
                f"the text's moment, {soil.display_name}: {text_curve.iloc[0]:.4f} at "
                f"{text_curve.index[0] / 1e3:g} kN, {text_curve.iloc[-1]:.4f} at "
                f"{text_curve.index[-1] / 1e3:g} kN"
            ),
        )
    sand = _carried_curve(lock.loc[("sand", True, load_ratio), "optimal_torque_bias"])
    card.claim(
        "fig13_beta_opt_approaches_beta_lr",
        bool(
            abs(sand.iloc[-1] - load_ratio) < abs(sand.iloc[0] - load_ratio)
            and sand.iloc[0] > load_ratio
        ),
        note=f"sand: beta_tb_opt - beta_lr = {sand.iloc[0] - load_ratio:+.4f} at "
        f"{sand.index[0] / 1e3:g} kN, {sand.iloc[-1] - load_ratio:+.4f} at "
        f"{sand.index[-1] / 1e3:g} kN",
    )
    card.claim(
        "fig13_beta_opt_half_beyond_capacity",
        False,
        note=(
            "no locked steady state exists beyond the largest pull carried "
            f"({carried_max.loc[('sand', True, load_ratio)] / 1e3:g} kN on sand here), so "
            "beta_tb_opt is undefined there; the paper's 50 % is the split of two wheels "
            "spinning at slip 1"
        ),
    )


def claim_optimal_bias_position(
    card: Scorecard,
    lock: pd.DataFrame,
    text_lock: pd.DataFrame,
    off_optimum: pd.Series,
    *,
    soils: Sequence[Soil],
    bias_deviation: float,
    mu_d: float,
) -> None:
    """Add the rows of Fig. 15 and Section 4 on where beta_tb_opt lies to ``card``.

    Parameters
    ----------
    card : Scorecard
        The notebook's scorecard.
    lock, text_lock : pandas.DataFrame
        As in :func:`claim_optimal_bias_over_pull`, with ``carried`` (bool).
    off_optimum : pandas.Series
        eta_d [-] by (soil name, R_D [N], offset [-]) at beta_tb_opt + offset, offsets
        ``-bias_deviation``, 0 and ``bias_deviation``.
    soils : sequence of Soil
        The soils.
    bias_deviation : float
        The offset from beta_tb_opt of the off-optimum check [-].
    mu_d : float
        The friction of the off-optimum check [-].
    """
    beta = lock["optimal_torque_bias"]
    both = lock["carried"].unstack("bulldozing").all(axis=1)
    without = beta.xs(False, level="bulldozing")
    shift = (beta.xs(True, level="bulldozing") - without)[both]
    text_shift = (text_lock["optimal_torque_bias"] - without)[both & text_lock["carried"]]
    for name, values in (
        ("the printed moment (the model)", shift),
        ("the text's moment", text_shift),
    ):
        card.claim(
            "fig15_bulldozing_shifts_rearward",
            bool((values > 0).mean() > 0.5),
            note=f"{name}: beta_tb_opt with minus without bulldozing > 0 at "
            f"{100 * (values > 0).mean():.1f} % of the {len(values)} (soil, beta_lr, R_D) "
            f"points carried both ways; median {values.median():+.4f}",
        )
    for bulldozing in (True, False):
        sub = lock.xs(bulldozing, level="bulldozing")
        sub = sub[sub["carried"] & (sub.index.get_level_values("drawbar_pull") > 0)]
        forward = (sub["optimal_torque_bias"] < sub.index.get_level_values("load_ratio")).mean()
        card.claim(
            "section4_bias_forward_of_weight",
            bool(forward > 0.5),
            note=f"beta_tb_opt < beta_lr at {100 * forward:.1f} % of the carried points "
            f"{'with' if bulldozing else 'without'} bulldozing"
            + (" (the printed moment)" if bulldozing else ""),
        )
    text_sub = text_lock[
        text_lock["carried"] & (text_lock.index.get_level_values("drawbar_pull") > 0)
    ]
    text_forward = (
        text_sub["optimal_torque_bias"] < text_sub.index.get_level_values("load_ratio")
    ).mean()
    card.claim(
        "section4_bias_forward_of_weight",
        bool(text_forward > 0.5),
        note=f"the text's moment: beta_tb_opt < beta_lr at {100 * text_forward:.1f} % of the "
        "carried points",
    )
    drops = []
    for soil in soils:
        heavy = off_optimum.loc[soil.name].unstack("offset").iloc[-1]
        drops.append(1.0 - min(heavy[-bias_deviation], heavy[bias_deviation]) / heavy[0.0])
    card.claim(
        "section4_deviation_drastic_drop",
        bool(min(drops) > 0.5),
        note=f"at the largest pull carried, beta_tb_opt +/- {bias_deviation:g} (mu_d = "
        f"{mu_d:g}) loses "
        + ", ".join(f"{s.display_name} {100 * d:.0f} %" for s, d in zip(soils, drops, strict=True))
        + " of eta_d",
    )


def sensitivity_base_values(soil: Soil, truck: TruckParameters) -> dict[str, float]:
    """The base value of every parameter :func:`one_at_a_time` can vary.

    Parameters
    ----------
    soil : Soil
        The base soil.
    truck : TruckParameters
        The base truck.

    Returns
    -------
    dict
        Parameter name (:data:`SOIL_PARAMETERS`, then :data:`WHEEL_PARAMETERS`) -> its
        value in SI units (``friction_angle`` in rad, ``k_e_ratio`` = k_E / k_phi [-],
        ``wheel_diameter`` and ``wheel_width`` in m).
    """
    values = {
        name: soil.k_e / soil.k_phi if name == "k_e_ratio" else getattr(soil, name)
        for name in SOIL_PARAMETERS
    }
    return {**values, "wheel_diameter": 2 * truck.wheel_radius, "wheel_width": truck.wheel_width}


def claim_rigid_wheel(
    card: Scorecard,
    curves: Mapping[str, pd.DataFrame],
    by_load: Mapping[tuple[str, float], pd.DataFrame],
    contacts: Mapping[str, tuple],
    ruts: pd.DataFrame,
    *,
    soils: Sequence[Soil],
    loads: Sequence[float],
    k_e_factors: Sequence[float],
    shear_displacement: str,
) -> None:
    """Add the rows of Figs. 6-8 and Section 2.1 (the single rigid wheel) to ``card``.

    Parameters
    ----------
    card : Scorecard
        The notebook's scorecard.
    curves : Mapping[str, pandas.DataFrame]
        Soil name -> pull-slip curve of the front wheel (``pull`` [N], indexed by slip).
    by_load : Mapping
        (soil name, wheel load [N]) -> pull-slip curve (Fig. 8).
    contacts : Mapping
        Soil name -> (front, rear) rigid-wheel contacts (``sinkage``, ``rut_depth`` [m]).
    ruts : pandas.DataFrame
        Rut depth [m] by k_E factor (rows) and soil display name (columns).
    soils : sequence of Soil
        The soils, sand and sandy loam first (the Janosi-Hanamoto soils).
    loads : sequence of float
        The wheel loads of Fig. 8 [N], increasing.
    k_e_factors : sequence of float
        The multiples of k_E of ``ruts`` [-].
    shear_displacement : str
        The form of j used (``"linear"``: Eq. 11 as printed).
    """
    pull_at_zero = [curves[s.name]["pull"].iloc[0] for s in soils]
    card.claim(
        "fig07_pull_positive_only_above_zero_slip",
        bool(all(p < 0.0 for p in pull_at_zero) and shear_displacement == "linear"),
        note="holds for j = s x (Eq. 11); Wong's form of j gives traction at s = 0",
    )
    for soil in soils[:2]:
        pull = curves[soil.name]["pull"].to_numpy()
        card.claim(
            "fig07_janosi_hanamoto_asymptotic",
            bool(
                np.all(np.diff(pull) > 0.0)
                and pull[-1] - pull[len(pull) // 2] < 0.25 * (pull[-1] - pull[0])
            ),
            note=f"{soil.display_name}: monotone, and the second half of the slip range adds "
            "less than a quarter of the rise",
        )
    clay = curves["clayey_loam"]["pull"]
    card.claim(
        "fig07_clayey_loam_peak",
        bool(clay.idxmax() < 0.3 and clay.iloc[-1] < 0.95 * clay.max()),
        note=f"peak at s = {clay.idxmax():.3g}",
    )
    rises = {
        s.name: [
            by_load[s.name, q]["pull"].max() - by_load[s.name, q]["pull"].iloc[0] for q in loads
        ]
        for s in soils
    }
    card.claim(
        "fig08_slip_effect_grows_with_load",
        bool(all(np.all(np.diff(r) > 0.0) for r in rises.values())),
        note="rise of the pull from s = 0 to its maximum, for increasing loads",
    )
    sinkages = {name: front.sinkage for name, (front, rear) in contacts.items()}
    card.claim(
        "fig06_sinkage_follows_stiffness",
        min(sinkages, key=sinkages.get) == "sand",
        note=", ".join(f"{name} {100 * z:.1f} cm" for name, z in sinkages.items()),
    )
    card.claim(
        "section21_multipass_rear_sinks_less",
        all(rear.sinkage - front.rut_depth < front.sinkage for front, rear in contacts.values()),
        note="the rear wheel's sinkage below the rut against the front wheel's, on all three soils",
    )
    growth = ruts.iloc[-1] / ruts.iloc[0]  # rut ratio over the k_E range
    span = k_e_factors[-1] / k_e_factors[0]
    card.claim(
        "fig06_rut_proportional_to_k_e",
        bool(np.all(np.abs(growth / span - 1.0) < 0.1)),
        note=(
            f"the rut deepens with k_E but is not proportional to it: k_E x{span:g} makes it "
            + ", ".join(f"{name} x{g:.2f}" for name, g in growth.items())
            + " (Eq. 16: z_D = z_C - p(z_C)/k_E tends to z_C)"
        ),
    )


def optimal_bias_where_locked(
    maps: pd.DataFrame,
    soils: Sequence[Soil],
    drawbar_pulls: Sequence[float],
    *,
    load_ratio: float,
    bulldozing: bool,
) -> pd.Series:
    """beta_tb_opt (Eq. 28) of each (soil, R_D) whose map window has a locked point.

    Parameters
    ----------
    maps : pandas.DataFrame
        Steady-state maps indexed by (soil name, R_D [N], ...), with ``mode``.
    soils : sequence of Soil
        The soils of the maps.
    drawbar_pulls : sequence of float
        The drawbar pulls of the maps [N].
    load_ratio : float
        beta_lr [-].
    bulldozing : bool
        Whether the bulldozing resistance is included.

    Returns
    -------
    pandas.Series
        ``beta_tb_opt`` [-] by (soil name, R_D); NaN where no point of the window locks.
    """
    return pd.Series(
        {
            (soil.name, pull): optimal_torque_bias(
                soil, load_ratio=load_ratio, drawbar_pull=pull, bulldozing=bulldozing
            )
            if (maps.loc[(soil.name, pull), "mode"] == "locked").any()
            else np.nan
            for soil in soils
            for pull in drawbar_pulls
        },
        name="beta_tb_opt",
    )


def bulldozing_bias_shift(
    soils: Sequence[Soil], *, load_ratio: float, drawbar_pull: float
) -> pd.DataFrame:
    """beta_tb_opt with and without bulldozing, under both readings of Eq. (17)'s moment.

    Parameters
    ----------
    soils : sequence of Soil
        The soils (rows, by name).
    load_ratio : float
        beta_lr [-].
    drawbar_pull : float
        R_D [N].

    Returns
    -------
    pandas.DataFrame
        beta_tb_opt [-], columns (moment ``"printed"`` or ``"text"``, bulldozing).
    """
    return pd.DataFrame(
        {
            (moment, dozing): {
                soil.name: locked_state(
                    soil,
                    load_ratio=load_ratio,
                    drawbar_pull=drawbar_pull,
                    bulldozing=dozing,
                    bulldozing_moment=moment,
                ).optimal_torque_bias
                for soil in soils
            }
            for moment in ("printed", "text")
            for dozing in (True, False)
        }
    )


def claim_zoomed_maps(
    card: Scorecard,
    maps: pd.DataFrame,
    optimal: pd.Series,
    shift: pd.DataFrame,
    *,
    soils: Sequence[Soil],
    drawbar_pulls: Sequence[float],
    load_ratio: float,
) -> None:
    """Add the rows of Figs. 10-12 (the maps zoomed around beta_tb_opt) to ``card``.

    Parameters
    ----------
    card : Scorecard
        The notebook's scorecard.
    maps : pandas.DataFrame
        Maps indexed by (soil name, R_D [N], mu_d, torque_bias), with
        ``tractive_efficiency`` and ``mode``.
    optimal : pandas.Series
        :func:`optimal_bias_where_locked` of the maps.
    shift : pandas.DataFrame
        :func:`bulldozing_bias_shift` at the lightest pull.
    soils : sequence of Soil
        Sand, sandy loam, clayey loam (Figs. 10, 11, 12).
    drawbar_pulls : sequence of float
        The pulls of the panels [N], increasing.
    load_ratio : float
        beta_lr [-].
    """
    light, heavy = min(drawbar_pulls), max(drawbar_pulls)
    levels = ["soil", "drawbar_pull"]
    locked = maps["mode"].eq("locked").groupby(level=levels).any()
    immobile = maps["mode"].eq("immobilized").groupby(level=levels).all()
    best = maps["tractive_efficiency"].groupby(level=levels).max()
    for soil in soils:
        shifts = optimal.loc[soil.name].to_numpy()
        card.claim(
            "fig10_12_beta_opt_right_at_small_pull",
            bool(shifts[0] > load_ratio),
            note=f"{soil.display_name}: beta_tb_opt = {shifts[0]:.4f} at R_D = {light / 1e3:g} "
            f"kN (beta_lr = {load_ratio:g})",
        )
        card.claim(
            "fig10_12_beta_opt_shifts_left",
            bool(np.all(np.diff(shifts[np.isfinite(shifts)]) < 0)),
            note=f"{soil.display_name}: "
            + ", ".join(
                f"{p / 1e3:g} kN: {b:.4f}" for p, b in zip(drawbar_pulls, shifts, strict=True)
            ),
        )
        for moment in ("printed", "text"):
            card.claim(
                "fig10_12_bulldozing_shifts_rear_small_pull",
                bool(shift.loc[soil.name, (moment, True)] > shift.loc[soil.name, (moment, False)]),
                note=(
                    f"{soil.display_name}, the bulldozing moment of Eq. (17) {moment}"
                    f"{' (the model)' if moment == 'printed' else ' (the text on Fig. 15)'}: "
                    f"beta_tb_opt {shift.loc[soil.name, (moment, True)]:.4f} with, "
                    f"{shift.loc[soil.name, (moment, False)]:.4f} without bulldozing at "
                    f"{light / 1e3:g} kN"
                ),
            )
    card.claim("fig10_sand_lock_area_all_pulls", bool(locked.loc["sand"].all()))
    heavy_locked = int(maps.loc[("sandy_loam", heavy), "mode"].eq("locked").sum())
    card.claim(
        "fig11_sandy_loam_lock_disappears_30kN",
        not bool(locked.loc[("sandy_loam", heavy)])
        and bool(best.loc[("sandy_loam", heavy)] < best.loc["sandy_loam"].max()),
        note=(
            f"locked grid points at {heavy / 1e3:g} kN: {heavy_locked}; max eta_d per R_D: "
            + ", ".join(f"{p / 1e3:g} kN {best.loc[('sandy_loam', p)]:.3f}" for p in drawbar_pulls)
        ),
    )
    middle = sorted(drawbar_pulls)[len(drawbar_pulls) // 2]
    card.claim(
        "fig12_clayey_loam_noticeable_20kN",
        bool(
            not locked.loc[("clayey_loam", middle)]
            or best.loc[("clayey_loam", middle)] < best.loc[("clayey_loam", light)]
        ),
        note="max eta_d per R_D: "
        + ", ".join(f"{p / 1e3:g} kN {best.loc[('clayey_loam', p)]:.3f}" for p in drawbar_pulls),
    )
    card.claim(
        "fig12_clayey_loam_immobilised_30kN",
        bool(immobile.loc[("clayey_loam", heavy)]),
        note=f"max eta_d at {heavy / 1e3:g} kN: {best.loc[('clayey_loam', heavy)]:.3f} (the "
        "readings behind this: beyond_sandy_loam_kc)",
    )


def claim_friction_pull_maps(
    card: Scorecard,
    maps: pd.DataFrame,
    first_locked: Mapping[str, float],
    first_equal: Mapping[str, float],
    *,
    soils: Sequence[Soil],
    mu_d_max: float,
    load_ratio: float,
    torque_bias: float,
) -> None:
    """Add the rows of Fig. 14 (eta_d over mu_d and R_D) to ``card``.

    Parameters
    ----------
    card : Scorecard
        The notebook's scorecard.
    maps : pandas.DataFrame
        Maps indexed by (soil name, mu_d, R_D [N]), with ``tractive_efficiency`` and ``mode``.
    first_locked, first_equal : Mapping[str, float]
        Soil name -> the smallest mu_d [-] at which some R_D is locked, resp. slips at
        equal shaft speeds (NaN if none).
    soils : sequence of Soil
        The soils; sand and sandy loam are tested for a higher and wider second zone,
        the others for one that ends earlier.
    mu_d_max : float
        Largest mu_d of the maps [-] (the lock friction reported when none locks).
    load_ratio, torque_bias : float
        beta_lr and beta_tb of the maps [-].
    """
    eta = maps["tractive_efficiency"]
    reach = eta[eta > 0].reset_index().groupby(["soil", "mu_d"])["drawbar_pull"].max()
    is_locked = maps["mode"].eq("locked")
    for soil in soils:
        name = soil.name
        threshold = first_locked[name]
        card.result(
            "fig14_lock_friction",
            threshold if np.isfinite(threshold) else float(mu_d_max),
            abs_tol=0.05,
            quantity=f"{soil.display_name}: first mu_d with the differential locked "
            f"(beta_lr {load_ratio:g}, beta_tb {torque_bias:g})",
            note="the shafts first keep one speed (locked or slipping) from mu_d = "
            f"{min(threshold, first_equal[name]):g}",
        )
        open_rows = reach.loc[name][reach.loc[name].index < threshold]
        card.claim(
            "fig14_friction_extends_pull",
            bool(len(open_rows) > 1 and open_rows.iloc[-1] >= open_rows.iloc[0]),
            note=f"{soil.display_name}: largest mobile R_D {open_rows.iloc[0] / 1e3:g} kN at "
            f"mu_d = 0, {open_rows.iloc[-1] / 1e3:g} kN at mu_d = {open_rows.index[-1]:g}",
        )
        small = eta.loc[name].unstack("drawbar_pull")
        column = small.columns[1]
        open_part = small.loc[small.index < threshold, column]
        card.claim(
            "fig14_open_zone_best_at_low_friction",
            bool(open_part.idxmax() == 0.0),
            note=f"{soil.display_name}, at R_D = {column / 1e3:g} kN",
        )
        zone = eta.loc[name][is_locked.loc[name]].unstack("mu_d")  # R_D x mu_d, locked only
        same = bool(((zone.max(axis=1) - zone.min(axis=1)).fillna(0.0) < 1e-9).all())
        card.claim(
            "fig14_second_zone_same_shape",
            same if len(zone) else False,
            note=f"{soil.display_name}: locked points at one R_D have one eta_d whatever mu_d "
            "(the locked state does not depend on mu_d)",
        )
        open_zone = eta.loc[name][~is_locked.loc[name] & (eta.loc[name] > 0)]
        locked_zone = eta.loc[name][is_locked.loc[name] & (eta.loc[name] > 0)]
        locked_reach = locked_zone.index.get_level_values("drawbar_pull")
        open_reach = open_zone.index.get_level_values("drawbar_pull")
        any_locked = bool(len(locked_zone))
        higher = bool(any_locked and locked_zone.max() > open_zone.max())
        wider = bool(any_locked and np.ptp(locked_reach) > np.ptp(open_reach))
        summary = (
            f"{soil.display_name}: max eta_d locked "
            f"{locked_zone.max() if any_locked else 0:.3f}, open {open_zone.max():.3f}; "
            f"R_D carried locked {locked_reach.min() / 1e3 if any_locked else 0:g}-"
            f"{locked_reach.max() / 1e3 if any_locked else 0:g} kN, "
            f"open {open_reach.min() / 1e3:g}-{open_reach.max() / 1e3:g} kN"
        )
        if name in ("sand", "sandy_loam"):
            card.claim("fig14_second_zone_higher_wider", higher and wider, note=summary)
        else:
            ends_earlier = bool(any_locked and locked_reach.max() < open_reach.max())
            card.claim(
                "fig14_clayey_loam_second_zone_ends_earlier", higher and ends_earlier, note=summary
            )


def claim_appendix_maps(
    card: Scorecard,
    friction: pd.DataFrame,
    single: pd.DataFrame,
    drive: pd.DataFrame,
    optimal: Mapping[tuple[str, float], float],
    *,
    soils: Sequence[Soil],
    load_ratios: Sequence[float],
) -> None:
    """Add the rows of Figs. A1-A6 and Section 4 (one driven axle) to ``card``.

    Parameters
    ----------
    card : Scorecard
        The notebook's scorecard.
    friction : pandas.DataFrame
        The maps of Figs. A1-A3 indexed by (soil name, beta_lr, mu_d, torque_bias), with
        ``tractive_efficiency`` and ``mode``.
    single : pandas.DataFrame
        One driven axle, indexed by (bulldozing moment, bulldozing, soil name, beta_lr,
        torque_bias 0 or 1), with ``tractive_efficiency``, ``mode`` and ``slip_rear``.
    drive : pandas.DataFrame
        eta_d [-] of ``single`` with columns ``FWD``, ``RWD`` and ``RWD >= FWD``.
    optimal : Mapping
        (soil name, beta_lr) -> beta_tb_opt [-], for the maps with a locked point.
    soils : sequence of Soil
        The soils.
    load_ratios : sequence of float
        The load ratios beta_lr [-], increasing.
    """
    card.claim(
        "figA_lock_area_moves_with_load_ratio",
        all(
            np.all(np.diff([optimal[s.name, r] for r in load_ratios if (s.name, r) in optimal]) > 0)
            for s in soils
        ),
        note="beta_tb_opt per beta_lr: "
        + "; ".join(
            f"{s.display_name}: "
            + ", ".join(f"{optimal[s.name, r]:.3f}" for r in load_ratios if (s.name, r) in optimal)
            for s in soils
        ),
    )
    front_heavy, rear_heavy = min(load_ratios), max(load_ratios)
    readings = (("FWD", "as the text says"), ("RWD", "as its next sentence implies"))
    for moment in ("printed", "text"):
        values = drive.loc[(moment, True, "sand")]
        for column, reading in readings:
            card.result(
                "figA1_sand_front_load_one_axle_eta",
                float(values.loc[front_heavy, column]),
                abs_tol=0.05,
                quantity=f"sand, beta_lr = {front_heavy:g} (load on the front), {column} "
                f"({reading}), bulldozing moment {moment}: eta_d",
                note=f"{column} read {reading}; bulldozing moment of Eq. (17) {moment}"
                + (" (the model)" if moment == "printed" else " (the text's reading)")
                + "; without bulldozing "
                f"{drive.loc[('printed', False, 'sand', front_heavy), column]:.3f}",
            )
        card.claim(
            "figA1_sand_front_load_rwd_moves",
            bool(values.loc[front_heavy, "RWD"] > 0.0),
            note=f"bulldozing moment {moment}: eta_d = {values.loc[front_heavy, 'RWD']:.3f} at "
            f"beta_lr = {front_heavy:g}, RWD "
            f"({single.loc[(moment, True, 'sand', front_heavy, 1.0), 'mode']})",
        )
    for moment in ("printed", "text"):
        point = single.loc[(moment, True, "sand", rear_heavy, 0.0)]
        idle = (
            f", idle rear slip {point['slip_rear']:+.4f}: the soil drives the idle wheels"
            if point["mode"] != "immobilized"
            else ": the idle rear wheels, braked by the bulldozing moment, drag"
        )
        card.claim(
            "figA1_sand_rear_load_fwd_immobilised",
            bool(point["tractive_efficiency"] == 0.0),
            note=f"bulldozing moment {moment}: eta_d = {point['tractive_efficiency']:.3f} at "
            f"beta_lr = {rear_heavy:g}, FWD ({point['mode']}{idle})",
        )
    opposite = []
    for name in (s.name for s in soils if s.name != "sand"):
        for ratio in load_ratios:
            if ratio == 0.5:
                continue
            loaded, unloaded = ("FWD", "RWD") if ratio < 0.5 else ("RWD", "FWD")
            row = drive.loc[("printed", True, name, ratio)]
            opposite.append(row[unloaded] < 0.8 * row[loaded])
    card.claim(
        "figA2_A3_torque_to_unloaded_axle_drops",
        bool(all(opposite)),
        note=f"driving the unloaded axle costs more than 20 % of eta_d in {sum(opposite)} of "
        f"{len(opposite)} soil and load-ratio cases (sandy loam, clayey loam)",
    )
    counts = (
        drive["RWD >= FWD"].groupby(level=["bulldozing_moment", "bulldozing"]).agg(["sum", "size"])
    )
    for (moment, dozing), (better, total) in counts.iterrows():
        reading = f"bulldozing moment {moment}" if dozing else "no bulldozing"
        card.claim(
            "section4_rwd_better_than_fwd",
            bool(better > total / 2),
            note=f"{reading}: RWD at least as good as FWD in {int(better)} of {int(total)} soil "
            "and load-ratio cases",
        )
    best_mode = friction.groupby(level=["soil", "load_ratio"])["tractive_efficiency"].idxmax()
    locked_best = [friction.loc[i, "mode"] == "locked" or i[2] == 0.0 for i in best_mode]
    card.claim(
        "fig09_best_mode_locked",
        bool(np.mean(locked_best) >= 0.5),
        note=f"the best point of {sum(locked_best)} of {len(locked_best)} maps is locked (or at "
        "mu_d = 0)",
    )


def reading_cases_table(
    cases: Mapping[str, Mapping[str, object]],
    soil_names: Sequence[str],
    *,
    drawbar_pulls: Sequence[float],
    mu_values: Sequence[float],
    bias_values: Sequence[float],
    pulls: Sequence[float],
    load_ratio: float,
    executor: Executor | None = None,
) -> pd.DataFrame:
    """The Figs. 11-12 windows under each reading of the paper, one row per soil and reading.

    Parameters
    ----------
    cases : Mapping[str, Mapping]
        Reading label -> the keyword arguments of ``steady_state`` it sets
        (``vertical_balance``, ``reloading``, ``bulldozing_moment``,
        ``shear_displacement``), or ``as_printed=True`` for the soil's k_c as printed
        (sandy loam only: the case is skipped on other soils).
    soil_names : sequence of str
        The soils (Table 2 names).
    drawbar_pulls : sequence of float
        The pulls of the windows [N]; the heaviest is the one the immobilised share is of.
    mu_values, bias_values : sequence of float
        The window's grid of mu_d and beta_tb [-].
    pulls : sequence of float
        The pulls [N] at which a locked state is tried (for the largest one carried).
    load_ratio : float
        beta_lr [-].
    executor : Executor, optional
        As in :func:`chassis_lib.sweep.sweep`.

    Returns
    -------
    pandas.DataFrame
        Indexed by (soil, reading): the largest R_D carried locked [kN], per pull the
        locked grid points and the largest eta_d [-], and the immobilised share of the
        heaviest pull's window [-].
    """
    rows = []
    for name in soil_names:
        for case, options in cases.items():
            printed_kc = bool(options.get("as_printed", False))
            if printed_kc and name != "sandy_loam":
                continue
            soil = load_soil(name, as_printed=printed_kc)
            readings = {k: v for k, v in options.items() if k != "as_printed"}
            table = steady_state_map(
                {
                    "drawbar_pull": list(drawbar_pulls),
                    "mu_d": mu_values,
                    "torque_bias": bias_values,
                },
                outputs=["tractive_efficiency", "mode"],
                fixed={"soil": soil, "load_ratio": load_ratio, **readings},
                executor=executor,
            )
            carried = [
                p
                for p in pulls
                if locked_state(soil, load_ratio=load_ratio, drawbar_pull=p, **readings).carried
            ]
            row = {
                "soil": name,
                "reading": case,
                "largest R_D carried locked [kN]": max(carried, default=0.0) / 1e3,
            }
            for pull in drawbar_pulls:
                part = table.loc[pull]
                row[f"locked points {pull / 1e3:g} kN"] = int(part["mode"].eq("locked").sum())
                row[f"max eta_d {pull / 1e3:g} kN"] = float(part["tractive_efficiency"].max())
            row["immobilised share, heaviest"] = float(
                table.loc[max(drawbar_pulls), "mode"].eq("immobilized").mean()
            )
            rows.append(row)
    return pd.DataFrame(rows).set_index(["soil", "reading"])


def _time_stepping_note(runs: pd.DataFrame) -> str:
    return "time stepping (the paper's method): " + ", ".join(
        f"beta_tb {b:g}: {m}, eta_d {e:.3f}"
        for b, m, e in zip(runs.index, runs["mode"], runs["eta_d"], strict=True)
    )


def claim_reading_cases(
    card: Scorecard, readings: pd.DataFrame, runs: pd.DataFrame, *, drawbar_pulls: Sequence[float]
) -> None:
    """Add the rows of Figs. 11 and 12 at the heaviest pull, under each reading, to ``card``.

    Parameters
    ----------
    card : Scorecard
        The notebook's scorecard.
    readings : pandas.DataFrame
        :func:`reading_cases_table` for sandy loam and clayey loam.
    runs : pandas.DataFrame
        Time-stepping runs at the heaviest pull, indexed by (soil name, torque_bias), with
        ``mode`` and ``eta_d``.
    drawbar_pulls : sequence of float
        The pulls of the windows [N].
    """
    heavy = max(drawbar_pulls)
    middle = sorted(drawbar_pulls)[len(drawbar_pulls) // 2]
    heavy_kn, middle_kn = f"{heavy / 1e3:g} kN", f"{middle / 1e3:g} kN"
    for case, row in readings.loc["sandy_loam"].iterrows():
        lost = (
            row[f"locked points {heavy_kn}"] == 0
            and row[f"max eta_d {heavy_kn}"] < row[f"max eta_d {middle_kn}"]
        )
        card.claim(
            "fig11_sandy_loam_lock_disappears_30kN",
            bool(lost),
            note=(
                f"{case}: {row[f'locked points {heavy_kn}']} locked points at {heavy_kn}, max "
                f"eta_d {row[f'max eta_d {middle_kn}']:.3f} at {middle_kn} and "
                f"{row[f'max eta_d {heavy_kn}']:.3f} at {heavy_kn}; carried locked up to "
                f"{row['largest R_D carried locked [kN]']:g} kN"
            ),
        )
    for case, row in readings.loc["clayey_loam"].iterrows():
        card.claim(
            "fig12_clayey_loam_immobilised_30kN",
            bool(row["immobilised share, heaviest"] == 1.0),
            note=(
                f"{case}: {100 * row['immobilised share, heaviest']:.0f} % of the Fig. 12 window "
                f"immobilised at {heavy_kn}, max eta_d {row[f'max eta_d {heavy_kn}']:.3f}; "
                f"carried locked up to {row['largest R_D carried locked [kN]']:g} kN"
            ),
        )
    clay = runs.loc["clayey_loam"]
    card.claim(
        "fig12_clayey_loam_immobilised_30kN",
        bool((clay["mode"] == "immobilized").all()),
        note=_time_stepping_note(clay),
    )
    sandy = runs.loc["sandy_loam"]
    card.claim(
        "fig11_sandy_loam_lock_disappears_30kN",
        bool(not (sandy["mode"] == "locked").any()),
        note=_time_stepping_note(sandy),
    )


def claim_simulation_run(
    card: Scorecard,
    run,
    steady,
    errors: pd.Series,
    *,
    set_speed: float,
    t_end: float,
    floor: float,
) -> None:
    """Add the rows of Section 2.3 and Figs. 3-4 (the time-stepping run) to ``card``.

    Parameters
    ----------
    card : Scorecard
        The notebook's scorecard.
    run : SimulationResult
        The run of Fig. 3 (``series`` with ``speed`` [m/s], ``settled``,
        ``tractive_efficiency`` and ``ledger``).
    steady : SteadyState
        The steady state of the same operating point, solved directly.
    errors : pandas.Series
        e_ts [%] by time step [s] (Fig. 4), from the longest step.
    set_speed : float
        The speed controller's set value [m/s].
    t_end : float
        Simulated time [s].
    floor : float
        The round-off floor of e_ts [%] below which differences are not resolved.
    """
    speed = run.series["speed"]
    card.claim(
        "fig03_speed_drops_then_settles",
        bool(speed.min() < set_speed and run.settled),
        note=f"lowest speed {speed.min():.4f} m/s; settled by t = {t_end:g} s: {run.settled}",
    )
    card.check(
        "Section 2.3",
        "eta_d at the end of the run vs the steady state solved directly",
        steady.tractive_efficiency,
        run.tractive_efficiency,
        "-",
        reference="steady_state (the same model, solved without time stepping)",
        abs_tol=1e-6,
        note="the two solutions of one model; they agree to the solvers' tolerances",
    )
    card.check(
        "Section 2.3",
        "energy ledger of the run: input - sum of the channels, relative",
        0.0,
        run.ledger.relative_residual,
        "-",
        reference="energy conservation",
        abs_tol=1e-9,
    )
    error_at_paper_step = float(errors[1e-4]) if 1e-4 in errors.index else float(errors.iloc[-1])
    card.result(
        "fig04_time_step_error",
        max(error_at_paper_step, floor),
        note=(
            "ours is an upper bound at the round-off floor of the comparison: a settled run "
            "ends in the steady state whatever the step; both far below any physical effect"
        ),
    )
    card.claim(
        "fig04_error_decreases_with_step",
        bool(np.all(np.diff(errors.to_numpy()) < 0) and errors.min() > floor),
        note=(
            f"not borne out: once the step is stable every e_ts is below {floor:g} %, the "
            "round-off floor, since each settled run ends in the same steady state"
        ),
    )
