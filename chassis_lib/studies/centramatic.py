"""The centramatic studies on the quarter truck: ledgers, sweeps and comparisons.

Built on :mod:`chassis_lib.vehicles.quarter_truck` (the time-stepping model of the report's
Sections 2.1-2.2) and :mod:`chassis_lib.vehicles.linear_quarter_car` (the closed-form
check), these functions keep the notebooks free of model code:

* :func:`ledger_table`: the energy ledger of the truck per axle and channel, with and
  without balancers (report Section 2.1.4 bookkeeping, x4 x4 x2);
* :func:`savings_sweep`: W_o, W_n and the saving over one varied input (speed, imbalance,
  damper degradation, damper curve scale, tyre stiffness or damping);
* :func:`truck_variant`: the truck with a scaled damper curve or another tyre stiffness;
* :func:`static_rolling_radius` and :func:`rolling_radius_readings`: the report's rolling
  resistance torque ``T_y = -mu_r r F_z`` (unloaded radius r, the library's reading)
  against the same torque on the effective rolling radius r_e;
* :func:`linear_quarter_car`, :func:`linear_power_curve` and :func:`linear_limit_check`:
  the closed-form linear quarter car of the same wheel end, and the simulation in the
  linear limit beside it;
* :func:`wheel_end_comparison`: one wheel end without and with a balancer, with its time
  series (report Figs. 10-11), drawn by :mod:`chassis_lib.viz.centramatic`;
* :func:`is_report_point`: whether a scenario is the report's operating point (the rows
  against the report's numbers are recorded only there);
* :func:`closed_form_damping_power`, :func:`uncertainty_grid`, :func:`uncertainty_band`,
  :func:`balancer_break_even` and :func:`beyond_table`: the sweeps beyond the report's
  one point (speed, imbalance, degradation, the assumed damper curve and tyre stiffness);
* :func:`damper_law_force` and :func:`damper_law_errors`: the degressive law the assumed
  Fig. 5 curve is sampled from, against the curve and its public source table.

The fleet economics of the executive summary are in
:mod:`chassis_lib.studies.centramatic_fleet`. All inputs and outputs are SI (m/s, kg, N,
J, W) except where a column name says kWh.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd

from chassis_lib.suspension import (
    DamperCurve,
    degressive_damper_force,
    load_damper_curve,
    spring_rate,
)
from chassis_lib.tire.simple_pacejka import rolling_radius
from chassis_lib.units import STANDARD_GRAVITY, from_si
from chassis_lib.validation import (
    ParameterError,
    require_bool,
    require_choice,
    require_finite_array,
    require_real,
)
from chassis_lib.vehicles.linear_quarter_car import (
    LinearQuarterCar,
    QuarterCarModes,
    frequency_response,
    imbalance_force_amplitude,
    imbalance_sweep,
)
from chassis_lib.vehicles.quarter_truck import (
    AXLES,
    CHANNELS,
    QuarterTruckParameters,
    QuarterTruckResult,
    TruckWork,
    load_quarter_truck,
    simulate,
    truck_work,
)

__all__ = [
    "SWEEP_PARAMETERS",
    "BalancerBreakEven",
    "balancer_break_even",
    "beyond_table",
    "closed_form_damping_power",
    "damper_law_errors",
    "damper_law_force",
    "is_report_point",
    "ledger_table",
    "linear_limit_check",
    "linear_power_curve",
    "linear_quarter_car",
    "rolling_radius_readings",
    "savings_sweep",
    "static_rolling_radius",
    "truck_variant",
    "uncertainty_band",
    "uncertainty_grid",
    "wheel_end_comparison",
]

#: Inputs :func:`savings_sweep` can vary, with their SI units.
SWEEP_PARAMETERS = {
    "speed": "m/s",
    "imbalance": "kg",
    "damper_degradation": "-",
    "damper_scale": "-",
    "tire_stiffness": "N/m",
    "tire_damping": "N*s/m",
}

_KWH = 3.6e6


def _truck(truck: QuarterTruckParameters | None) -> QuarterTruckParameters:
    if truck is None:
        return load_quarter_truck()
    if not isinstance(truck, QuarterTruckParameters):
        raise ParameterError("truck", truck, "a QuarterTruckParameters or None")
    return truck


def _pair(without: TruckWork, with_balancer: TruckWork) -> None:
    for name, work, expected in (
        ("without", without, False),
        ("with_balancer", with_balancer, True),
    ):
        if not isinstance(work, TruckWork) or work.balancer is not expected:
            raise ParameterError(name, work, f"a TruckWork with balancer={expected}")


# ---------------------------------------------------------------------------------------
# Ledger
# ---------------------------------------------------------------------------------------


def ledger_table(without: TruckWork, with_balancer: TruckWork) -> pd.DataFrame:
    """Energy ledger of the truck per axle and channel, without and with balancers.

    Parameters
    ----------
    without, with_balancer : TruckWork
        :func:`~chassis_lib.vehicles.quarter_truck.truck_work` results of the same
        scenario with ``balancer=False`` and ``balancer=True``.

    Returns
    -------
    pandas.DataFrame
        Indexed by (``axle``, ``channel``), ``axle`` one of the three axles or
        ``"truck"``, ``channel`` ``"drive"`` (the input work), each of
        :data:`~chassis_lib.vehicles.quarter_truck.CHANNELS` and ``"residual"`` (input
        minus the sum of the channels). Columns: ``without_kWh``, ``with_kWh`` and
        ``change_kWh`` (with - without): the work of all wheel ends of the axle (x4,
        x4, x2, report Section 2.1.4) [kWh]; ``without_W`` and ``with_W``: the mean
        power of one wheel end over the run [W] (truck rows: of the whole truck).
    """
    _pair(without, with_balancer)
    channels = ("drive", *CHANNELS, "residual")
    rows = []
    for axle in (*AXLES, "truck"):
        for channel in channels:
            values = []
            for work in (without, with_balancer):
                if axle == "truck":
                    count = 1
                    ledger = {"drive": work.total, **work.work}
                    duration = work.axles[AXLES[0]].duration
                else:
                    result = work.axles[axle]
                    count = work.wheel_ends[axle]
                    energy = result.ledger.energy
                    ledger = {"drive": result.input_work, **{c: float(energy[c]) for c in CHANNELS}}
                    duration = result.duration
                ledger["residual"] = ledger["drive"] - sum(ledger[c] for c in CHANNELS)
                values.append((count * ledger[channel], ledger[channel] / duration))
            (w_o, p_o), (w_n, p_n) = values
            rows.append(
                {
                    "axle": axle,
                    "channel": channel,
                    "without_kWh": w_o / _KWH,
                    "with_kWh": w_n / _KWH,
                    "change_kWh": (w_n - w_o) / _KWH,
                    "without_W": p_o,
                    "with_W": p_n,
                }
            )
    return pd.DataFrame(rows).set_index(["axle", "channel"])


# ---------------------------------------------------------------------------------------
# Variants and sweeps
# ---------------------------------------------------------------------------------------


def truck_variant(
    truck: QuarterTruckParameters | None = None,
    *,
    damper_scale: float | None = None,
    tire_stiffness: float | None = None,
    tire_damping: float | None = None,
) -> QuarterTruckParameters:
    """The truck with a scaled damper curve or another tyre vertical stiffness or damping.

    Parameters
    ----------
    truck : QuarterTruckParameters, optional
        The base truck; ``None`` loads ``data/centramatic``.
    damper_scale : float, optional
        Factor on the whole damping curve of ``data/centramatic/damper.toml`` [-] >= 0
        (replaces the file's ``curve_scale``).
    tire_stiffness : float, optional
        Tyre vertical stiffness k_z [N/m] > 0 (the report's 500 kN/m). It also moves the
        effective rolling radius, whose formula scales the deflection by F_zN / k_z
        (report Section 2.1.3).
    tire_damping : float, optional
        Tyre vertical damping b_z [N s/m] >= 0 (the report's 261 N s/m).

    Returns
    -------
    QuarterTruckParameters
        A new, validated parameter set; ``truck`` is unchanged.
    """
    truck = _truck(truck)
    changes = {}
    if damper_scale is not None:
        scale = require_real("damper_scale", damper_scale, low=0.0)
        changes["damper"] = load_damper_curve(scale=scale)
    tire_changes = {}
    if tire_stiffness is not None:
        tire_changes["vertical_stiffness"] = require_real(
            "tire_stiffness", tire_stiffness, low=0.0, low_open=True, unit="N/m"
        )
    if tire_damping is not None:
        tire_changes["vertical_damping"] = require_real(
            "tire_damping", tire_damping, low=0.0, unit="N*s/m"
        )
    if tire_changes:
        changes["tire"] = dataclasses.replace(truck.tire, **tire_changes)
    return dataclasses.replace(truck, **changes) if changes else truck


def savings_sweep(
    parameter: str,
    values,
    *,
    truck: QuarterTruckParameters | None = None,
    speed: float | None = None,
    duration: float | None = None,
    imbalance: float | None = None,
    damper_degradation: float | None = None,
) -> pd.DataFrame:
    """W_o, W_n and the saving of the whole truck over one varied input.

    Each value runs :func:`~chassis_lib.vehicles.quarter_truck.truck_work` twice (without
    and with balancers: six wheel-end simulations, about 0.05 s).

    Parameters
    ----------
    parameter : str
        One of :data:`SWEEP_PARAMETERS`: ``"speed"`` [m/s], ``"imbalance"`` [kg],
        ``"damper_degradation"`` [-], ``"damper_scale"`` [-] (factor on the damping
        curve), ``"tire_stiffness"`` [N/m], ``"tire_damping"`` [N s/m].
    values : array_like
        The values of ``parameter``, in its SI unit.
    truck : QuarterTruckParameters, optional
        Base truck; ``None`` loads ``data/centramatic``.
    speed, duration, imbalance, damper_degradation : float, optional
        The scenario inputs that are not swept [m/s, s, kg, -]; ``None`` takes the
        report's (57.5 mph, 2 h, 8 + 2 oz, 30 %).

    Returns
    -------
    pandas.DataFrame
        Indexed by the swept value (named ``parameter``), with columns ``W_o_kWh`` and
        ``W_n_kWh`` (truck work [kWh]), ``saving`` ((W_o - W_n) / W_o [-]),
        ``damping_saved_W`` (shock damper + tyre damping work the balancers save, truck
        mean power [W]), ``slip_saved_W`` (tyre slip, the same way), ``rolling_added_W``
        (rolling-resistance work the balancers add [W]) and ``min_tire_force_N`` (the
        smallest tyre force without balancers over the recorded first 5 s, all axles
        [N]; 0 means a tyre left the road).
    """
    name = require_choice("parameter", parameter, SWEEP_PARAMETERS)
    grid = require_finite_array("values", values)
    if grid.ndim != 1 or grid.size < 1:
        raise ParameterError("values", values, "a one-dimensional sequence of numbers")
    base = _truck(truck)
    scenario = {
        "speed": base.speed if speed is None else speed,
        "duration": base.duration if duration is None else duration,
        "imbalance": imbalance,
        "damper_degradation": (
            base.damper_degradation if damper_degradation is None else damper_degradation
        ),
    }
    rows = []
    for value in grid:
        value = float(value)
        point = dict(scenario)
        model = base
        if name in ("speed", "imbalance", "damper_degradation"):
            point[name] = value
        else:
            model = truck_variant(base, **{name: value})
        without = truck_work(truck=model, balancer=False, **point)
        with_ = truck_work(truck=model, balancer=True, **point)
        saved = {c: (without.work[c] - with_.work[c]) / point["duration"] for c in CHANNELS}
        rows.append(
            {
                name: value,
                "W_o_kWh": without.total / _KWH,
                "W_n_kWh": with_.total / _KWH,
                "saving": (without.total - with_.total) / without.total,
                "damping_saved_W": saved["dampers"] + saved["tire_damping"],
                "slip_saved_W": saved["tire_longitudinal_slip"],
                "rolling_added_W": -saved["rolling_resistance"],
                "min_tire_force_N": min(r.min_tire_force for r in without.axles.values()),
            }
        )
    return pd.DataFrame(rows).set_index(name)


# ---------------------------------------------------------------------------------------
# Rolling radius of the rolling-resistance torque
# ---------------------------------------------------------------------------------------


def static_rolling_radius(
    axle: str,
    *,
    balancer: bool,
    imbalance: float | None = None,
    truck: QuarterTruckParameters | None = None,
) -> float:
    """Effective rolling radius r_e [m] of a wheel end at rest under its whole weight.

    The static tyre load is the weight of the quarter axle load, tyre, rim, brake disc,
    the imbalance and (with ``balancer``) the balancer; the deflection is load / k_z and
    r_e follows the report's Magic-Formula radius (Section 2.1.3, its Fig. 8).

    Parameters
    ----------
    axle : str
        One of :data:`~chassis_lib.vehicles.quarter_truck.AXLES`.
    balancer : bool
        With the balancer's own mass.
    imbalance : float, optional
        Imbalance mass [kg] >= 0; ``None``: the report's 8 + 2 oz.
    truck : QuarterTruckParameters, optional
        ``None`` loads ``data/centramatic``.
    """
    truck = _truck(truck)
    end = truck.wheel_end(axle)
    balancer = require_bool("balancer", balancer)
    mass = truck.imbalance if imbalance is None else imbalance
    mass = require_real("imbalance", mass, low=0.0, unit="kg")
    weight = (
        end.sprung_mass + end.unsprung_mass + mass + (end.balancer_mass if balancer else 0.0)
    ) * STANDARD_GRAVITY
    deflection = truck.tire.static_deflection(weight)
    return float(rolling_radius(deflection, truck.tire))


def rolling_radius_readings(
    without: TruckWork,
    with_balancer: TruckWork,
    *,
    imbalance: float | None = None,
    truck: QuarterTruckParameters | None = None,
) -> pd.DataFrame:
    """W_o, W_n and the saving with the rolling resistance torque on r or on r_e.

    The report prints ``T_y = -mu_r r F_z`` with the unloaded radius r, and the library
    uses it so (:func:`~chassis_lib.vehicles.quarter_truck.simulate` Notes): the wheel
    turns at ``omega = v (1 + kappa_0) / r_e``, so the rolling-resistance power is
    ``mu_r F_z v (1 + kappa_0) r / r_e``, 8-9 % above ``mu_r F_z v``. The alternative
    reading puts the torque on r_e: ``mu_r r_e F_z omega``, i.e. each wheel end's
    rolling-resistance work times ``r_e0 / r``.

    Parameters
    ----------
    without, with_balancer : TruckWork
        The library's results (torque on r) of one scenario.
    imbalance : float, optional
        The imbalance mass the results were run with [kg]; ``None``: the report's.
    truck : QuarterTruckParameters, optional
        The truck the results were run with; ``None`` loads ``data/centramatic``.

    Returns
    -------
    pandas.DataFrame
        Indexed by ``reading`` (``"unloaded radius r"``, ``"effective radius r_e"``),
        columns ``W_o_kWh``, ``W_n_kWh``, ``saving`` [-] and ``rolling_kWh`` (the
        rolling-resistance work with balancers, truck [kWh]).

    Notes
    -----
    With a balancer the wheel end is static and the r_e reading is exact. Without one
    the tyre deflection oscillates by a fraction of a millimetre about d_0; taking
    r_e at d_0 neglects the correlation of r_e(d) and F_z, a second-order term (the
    oscillating part of the rolling-resistance work is below 1e-3 of it).
    """
    _pair(without, with_balancer)
    truck = _truck(truck)
    rows = {"unloaded radius r": [], "effective radius r_e": []}
    for work in (without, with_balancer):
        shift = 0.0
        rolling = 0.0
        for axle in AXLES:
            ratio = (
                static_rolling_radius(
                    axle, balancer=work.balancer, imbalance=imbalance, truck=truck
                )
                / truck.tire.radius
            )
            work_rr = work.wheel_ends[axle] * work.axles[axle].ledger.energy["rolling_resistance"]
            shift += work_rr * (1.0 - ratio)
            rolling += work_rr
        rows["unloaded radius r"].append((work.total, rolling))
        rows["effective radius r_e"].append((work.total - shift, rolling - shift))
    table = []
    for reading, ((w_o, _), (w_n, rolling_n)) in rows.items():
        table.append(
            {
                "reading": reading,
                "W_o_kWh": w_o / _KWH,
                "W_n_kWh": w_n / _KWH,
                "saving": (w_o - w_n) / w_o,
                "rolling_kWh": rolling_n / _KWH,
            }
        )
    return pd.DataFrame(table).set_index("reading")


# ---------------------------------------------------------------------------------------
# The linear check
# ---------------------------------------------------------------------------------------


def linear_quarter_car(
    axle: str,
    *,
    suspension_damping: float | None = None,
    damper_degradation: float | None = None,
    imbalance: float | None = None,
    truck: QuarterTruckParameters | None = None,
) -> LinearQuarterCar:
    """The closed-form linear quarter car of one wheel end of the truck.

    Masses, spring (4 in full-load compression) and tyre (k_z, b_z) are the truck's;
    the imbalance is part of the unsprung mass.

    Parameters
    ----------
    axle : str
        One of :data:`~chassis_lib.vehicles.quarter_truck.AXLES`.
    suspension_damping : float, optional
        Linear damping coefficient c_s [N s/m] >= 0 (after degradation and axle
        factor). ``None``: the small-velocity coefficient of the damper curve b(0)
        times ``(1 - damper_degradation)`` times the axle's damper factor, the
        linearisation of the non-linear damper about dv = 0.
    damper_degradation : float, optional
        [-] in [0, 1), used only when ``suspension_damping`` is None; ``None`` takes the
        report's 30 %.
    imbalance : float, optional
        Imbalance mass [kg]; ``None``: the report's 8 + 2 oz.
    truck : QuarterTruckParameters, optional
        ``None`` loads ``data/centramatic``.
    """
    truck = _truck(truck)
    end = truck.wheel_end(axle)
    mass = truck.imbalance if imbalance is None else imbalance
    mass = require_real("imbalance", mass, low=0.0, unit="kg")
    if suspension_damping is None:
        degradation = truck.damper_degradation if damper_degradation is None else damper_degradation
        degradation = require_real(
            "damper_degradation", degradation, low=0.0, high=1.0, high_open=True
        )
        damping = float(truck.damper.coefficient(0.0)) * (1.0 - degradation) * end.damper_factor
    else:
        damping = require_real("suspension_damping", suspension_damping, low=0.0, unit="N*s/m")
    return LinearQuarterCar(
        sprung_mass=end.sprung_mass,
        unsprung_mass=end.unsprung_mass + mass,
        suspension_stiffness=spring_rate(end.sprung_mass, truck.full_load_compression),
        suspension_damping=damping,
        tyre_stiffness=truck.tire.vertical_stiffness,
        tyre_damping=truck.tire.vertical_damping,
    )


def linear_power_curve(
    dampings,
    *,
    axle: str = "drive",
    speed: float | None = None,
    imbalance: float | None = None,
    angular_speed: float | None = None,
    truck: QuarterTruckParameters | None = None,
) -> pd.DataFrame:
    """Closed-form mean damper powers of the linear quarter car over the damping c_s.

    The wheel turns at ``omega = v / r_e0`` (r_e0 from :func:`static_rolling_radius`
    without balancer: free rolling, exact off the steer axle; the steer wheel end's drag
    share adds a drive slip of 0.16 % to the simulation's omega) unless
    ``angular_speed`` is given, and the imbalance m_i on the tyre circumference
    (radius r) puts ``m_i r omega^2`` on the wheel centre.

    Parameters
    ----------
    dampings : array_like
        Suspension damping coefficients c_s [N s/m] >= 0.
    axle : str
        Wheel end.
    speed : float, optional
        Truck speed [m/s]; ``None``: the report's 57.5 mph.
    imbalance : float, optional
        [kg]; ``None``: the report's 8 + 2 oz.
    angular_speed : float, optional
        Wheel angular speed omega [rad/s] > 0, instead of ``v / r_e0``.
    truck : QuarterTruckParameters, optional
        ``None`` loads ``data/centramatic``.

    Returns
    -------
    pandas.DataFrame
        Indexed by ``suspension_damping`` [N s/m], columns ``shock_damper_W`` and
        ``tire_damping_W`` (mean powers [W]) and ``tire_force_amplitude_N`` (dynamic
        tyre force [N]); ``attrs`` holds ``omega`` [rad/s] and ``force_amplitude`` [N].
    """
    truck = _truck(truck)
    c_values = require_finite_array("dampings", dampings)
    if c_values.ndim != 1 or c_values.size < 1 or np.any(c_values < 0.0):
        raise ParameterError("dampings", dampings, "a sequence of damping coefficients >= 0")
    v = truck.speed if speed is None else require_real("speed", speed, low=0.0, low_open=True)
    mass = truck.imbalance if imbalance is None else imbalance
    if angular_speed is None:
        omega = v / static_rolling_radius(axle, balancer=False, imbalance=mass, truck=truck)
    else:
        omega = require_real("angular_speed", angular_speed, low=0.0, low_open=True)
    force = float(imbalance_force_amplitude(mass, truck.tire.radius, omega))
    rows = []
    for c in c_values:
        car = linear_quarter_car(axle, suspension_damping=float(c), imbalance=mass, truck=truck)
        response = frequency_response(car, omega, force)
        rows.append(
            {
                "suspension_damping": float(c),
                "shock_damper_W": float(response.suspension_damper_power),
                "tire_damping_W": float(response.tyre_damper_power),
                "tire_force_amplitude_N": float(np.abs(response.tyre_force)),
            }
        )
    table = pd.DataFrame(rows).set_index("suspension_damping")
    table.attrs.update(omega=omega, force_amplitude=force)
    return table


def linear_limit_check(
    dampings,
    *,
    axle: str = "drive",
    speed: float | None = None,
    imbalance: float | None = None,
    duration: float = 60.0,
    truck: QuarterTruckParameters | None = None,
) -> pd.DataFrame:
    """The simulation with a linear damper beside the closed-form linear quarter car.

    For each c_s the damper curve is replaced by the constant coefficient c_s (no
    degradation) and one wheel end is simulated for ``duration``; its steady-state mean
    powers (last revolution) are compared with :func:`linear_power_curve` at the
    simulation's wheel speed.

    Parameters
    ----------
    dampings : array_like
        Damping coefficients c_s [N s/m] > 0 (after the axle factor: the simulation's
        curve is ``c_s / damper_factor``).
    axle, speed, imbalance, truck
        As in :func:`linear_power_curve`.
    duration : float
        Simulated time [s] > 0 per point (the steady state comes within ~10 s at 57.5 mph).

    Returns
    -------
    pandas.DataFrame
        Indexed by ``suspension_damping``; columns ``closed_form_W``, ``simulated_W``
        (shock damper), ``closed_form_tire_W``, ``simulated_tire_W`` (tyre damping),
        ``relative_difference`` (shock damper, simulated / closed form - 1), ``settled``
        and ``min_tire_force_N``.
    """
    truck = _truck(truck)
    c_values = require_finite_array("dampings", dampings)
    if c_values.ndim != 1 or c_values.size < 1 or np.any(c_values <= 0.0):
        raise ParameterError("dampings", dampings, "a sequence of damping coefficients > 0")
    factor = truck.wheel_end(axle).damper_factor
    v = truck.speed if speed is None else speed
    rows = []
    for c in c_values:
        level = float(c) / factor
        curve = DamperCurve(np.array([-0.06, 0.06]), np.array([level, level]))
        model = dataclasses.replace(truck, damper=curve)
        result = simulate(
            axle,
            speed=v,
            duration=duration,
            balancer=False,
            imbalance=imbalance,
            damper_degradation=0.0,
            truck=model,
        )
        closed = linear_power_curve(
            [float(c)],
            axle=axle,
            imbalance=imbalance,
            angular_speed=result.omega,
            truck=truck,
        )
        row = closed.iloc[0]
        rows.append(
            {
                "suspension_damping": float(c),
                "closed_form_W": row["shock_damper_W"],
                "simulated_W": result.mean_power["dampers"],
                "closed_form_tire_W": row["tire_damping_W"],
                "simulated_tire_W": result.mean_power["tire_damping"],
                "relative_difference": result.mean_power["dampers"] / row["shock_damper_W"] - 1.0,
                "settled": result.settled,
                "min_tire_force_N": result.min_tire_force,
            }
        )
    return pd.DataFrame(rows).set_index("suspension_damping")


# ---------------------------------------------------------------------------------------
# Figures 10-11
# ---------------------------------------------------------------------------------------


def wheel_end_comparison(
    axle: str = "drive",
    *,
    speed: float | None = None,
    imbalance: float | None = None,
    damper_degradation: float | None = None,
    record_time: float = 10.0,
    truck: QuarterTruckParameters | None = None,
) -> tuple[QuarterTruckResult, QuarterTruckResult]:
    """One wheel end without and with a balancer, with ``record_time`` of time series.

    Parameters
    ----------
    axle : str
        Wheel end.
    speed : float, optional
        [m/s]; ``None``: 57.5 mph.
    imbalance : float, optional
        [kg]; ``None``: the report's 8 + 2 oz.
    damper_degradation : float, optional
        [-]; ``None``: 30 %.
    record_time : float
        Simulated and recorded time [s] > 0 (also the run's duration).
    truck : QuarterTruckParameters, optional
        ``None`` loads ``data/centramatic``.

    Returns
    -------
    tuple of QuarterTruckResult
        ``(without, with_balancer)``.
    """
    truck = _truck(truck)
    duration = require_real("record_time", record_time, low=0.0, low_open=True, unit="s")
    scenario = {
        "speed": truck.speed if speed is None else speed,
        "duration": duration,
        "imbalance": imbalance,
        "damper_degradation": (
            truck.damper_degradation if damper_degradation is None else damper_degradation
        ),
        "truck": truck,
        "record_time": duration,
        "extrapolate": False,
    }
    return (
        simulate(axle, balancer=False, **scenario),
        simulate(axle, balancer=True, **scenario),
    )


# ---------------------------------------------------------------------------------------
# The report's operating point
# ---------------------------------------------------------------------------------------


def is_report_point(
    truck: QuarterTruckParameters | None = None,
    *,
    speed: float,
    imbalance: float,
    damper_degradation: float,
    duration: float | None = None,
) -> bool:
    """Whether a scenario is the report's operating point (Section 3, Table 1).

    The rows that compare a run with the report's own numbers (W_o, W_n, the saving and
    its statements) are recorded only there: 57.5 mph, 8 + 2 oz per wheel end, 30 %
    damping degradation and (when given) 2 h.

    Parameters
    ----------
    truck : QuarterTruckParameters, optional
        The truck whose scenario is the report's; ``None`` loads ``data/centramatic``.
    speed : float
        Truck speed of the run [m/s].
    imbalance : float
        Imbalance mass per wheel end [kg].
    damper_degradation : float
        Damping degradation [-].
    duration : float, optional
        Duration of the run [s]; ``None`` leaves it out of the comparison.

    Returns
    -------
    bool
        True when every given input equals the truck's to a relative 1e-9.
    """
    truck = _truck(truck)
    given = [speed, imbalance, damper_degradation]
    report = [truck.speed, truck.imbalance, truck.damper_degradation]
    if duration is not None:
        given.append(duration)
        report.append(truck.duration)
    return bool(np.allclose(given, report, rtol=1e-9, atol=0.0))


# ---------------------------------------------------------------------------------------
# Beyond the report's point: closed form over speed, uncertainty band, break-even
# ---------------------------------------------------------------------------------------


def closed_form_damping_power(speeds, *, truck: QuarterTruckParameters | None = None):
    """Mean damping power the imbalance puts into the whole truck, in closed form.

    Each wheel end is the linear quarter car of :func:`linear_quarter_car` (the damper
    linearised at dv = 0, degraded, with the axle factor) under the rotating force of
    the report's imbalance on the tyre circumference, the wheel turning at
    ``v / r_e0`` (:func:`static_rolling_radius` without balancer); the shock damper and
    tyre damping powers of each wheel end are summed over the ten wheel ends.

    Parameters
    ----------
    speeds : array_like
        Truck speeds v [m/s] > 0, one-dimensional.
    truck : QuarterTruckParameters, optional
        ``None`` loads ``data/centramatic``.

    Returns
    -------
    numpy.ndarray
        Mean dissipated power of the truck [W] at each speed (shock dampers + tyre
        damping), the closed-form counterpart of ``damping_saved_W`` of
        :func:`savings_sweep`.
    """
    truck = _truck(truck)
    v = require_finite_array("speeds", speeds)
    if v.ndim != 1 or v.size < 1 or np.any(v <= 0.0):
        raise ParameterError("speeds", speeds, "a sequence of speeds > 0 [m/s]")
    power = np.zeros_like(v)
    for axle in AXLES:
        response = imbalance_sweep(
            linear_quarter_car(axle, truck=truck),
            v,
            imbalance_mass=truck.imbalance,
            imbalance_radius=truck.tire.radius,
            rolling_radius=static_rolling_radius(axle, balancer=False, truck=truck),
        )
        power = power + truck.wheel_end(axle).wheel_ends * response.vertical.dissipated_power
    return power


def uncertainty_grid(
    damper_scales, tyre_stiffness_factors, *, truck: QuarterTruckParameters | None = None
) -> pd.DataFrame:
    """The truck's saving at the report's point over the assumed damper curve and k_z.

    Every combination of a factor on the whole damper curve (Fig. 5, assumed) and a
    factor on the tyre vertical stiffness (the report's 500 kN/m, "k/3"), each point a
    :func:`savings_sweep` of the truck without and with balancers.

    Parameters
    ----------
    damper_scales : sequence of float
        Factors on the damping curve [-] >= 0.
    tyre_stiffness_factors : sequence of float
        Factors on the truck's tyre vertical stiffness [-] > 0.
    truck : QuarterTruckParameters, optional
        Base truck; ``None`` loads ``data/centramatic``.

    Returns
    -------
    pandas.DataFrame
        The saving (W_o - W_n) / W_o [-], indexed by the damper scale (index name
        ``"damper curve scale"``), one column per stiffness factor (columns name
        ``"k_z factor"``).
    """
    truck = _truck(truck)
    grid = {}
    for factor in tyre_stiffness_factors:
        variant = truck_variant(truck, tire_stiffness=factor * truck.tire.vertical_stiffness)
        grid[factor] = savings_sweep("damper_scale", list(damper_scales), truck=variant)["saving"]
    grid = pd.DataFrame(grid)
    grid.columns.name = "k_z factor"
    grid.index.name = "damper curve scale"
    return grid


def uncertainty_band(
    speeds,
    damper_scales,
    tyre_stiffness_factors,
    *,
    truck: QuarterTruckParameters | None = None,
) -> pd.DataFrame:
    """The truck's saving over speed, with one assumed input varied at a time.

    Parameters
    ----------
    speeds : array_like
        Truck speeds [m/s] > 0.
    damper_scales : sequence of float
        Factors on the damping curve [-] >= 0 (the tyre stiffness as the report's).
    tyre_stiffness_factors : sequence of float
        Factors on the tyre vertical stiffness [-] > 0 (the damper curve as assumed).
    truck : QuarterTruckParameters, optional
        Base truck; ``None`` loads ``data/centramatic``.

    Returns
    -------
    pandas.DataFrame
        The saving (W_o - W_n) / W_o [-], indexed by speed [m/s], one column per variant,
        columns ``("damper_scale", s)`` then ``("tyre_stiffness_factor", f)``; the band
        is its row-wise minimum and maximum.
    """
    truck = _truck(truck)
    band = [
        savings_sweep("speed", speeds, truck=truck_variant(truck, damper_scale=s))["saving"]
        for s in damper_scales
    ]
    band += [
        savings_sweep(
            "speed",
            speeds,
            truck=truck_variant(truck, tire_stiffness=f * truck.tire.vertical_stiffness),
        )["saving"]
        for f in tyre_stiffness_factors
    ]
    band = pd.concat(band, axis=1)
    band.columns = pd.MultiIndex.from_tuples(
        [("damper_scale", float(s)) for s in damper_scales]
        + [("tyre_stiffness_factor", float(f)) for f in tyre_stiffness_factors],
        names=["input", "factor"],
    )
    return band


@dataclasses.dataclass(frozen=True)
class BalancerBreakEven:
    """Where the balancers start to save energy, from the sweeps of :func:`savings_sweep`.

    Attributes
    ----------
    speed : float
        Speed [m/s] at which the saving crosses zero, interpolated linearly between the
        simulated speeds; NaN if the saving stays <= 0 over them.
    speed_rising : bool
        Whether the saving rises strictly with speed over the simulated speeds (else the
        interpolated crossing may not be the only one).
    imbalance : float
        Imbalance mass per wheel end [kg] at which ``saving = a + b m^2`` (fitted to the
        imbalance sweep, least squares) crosses zero, extrapolated; NaN if the fit does
        not cross zero.
    imbalance_fit : tuple of float
        ``(b, a)``: b [1/kg^2] and a [-] of the fit (the order of ``numpy.polyfit``).
    """

    speed: float
    speed_rising: bool
    imbalance: float
    imbalance_fit: tuple[float, float]

    def saving_at_imbalance(self, mass) -> np.ndarray:
        """The fitted saving ``a + b m^2`` [-] at imbalance masses ``mass`` [kg]."""
        slope, intercept = self.imbalance_fit
        return intercept + slope * np.asarray(mass, dtype=float) ** 2


def balancer_break_even(speed_sweeps, imbalance_sweep_table: pd.DataFrame) -> BalancerBreakEven:
    """Speed and imbalance above which the balancers save energy.

    Parameters
    ----------
    speed_sweeps : sequence of pandas.DataFrame
        :func:`savings_sweep` results over ``"speed"`` (e.g. the simulated range and a
        wider one); they are joined and sorted by speed.
    imbalance_sweep_table : pandas.DataFrame
        A :func:`savings_sweep` result over ``"imbalance"`` [kg], at least two masses.

    Returns
    -------
    BalancerBreakEven
    """
    combined = pd.concat(list(speed_sweeps))["saving"].sort_index()
    saving = combined.to_numpy()
    rising = bool(np.all(np.diff(saving) > 0.0))
    speed = (
        float(np.interp(0.0, saving, combined.index.to_numpy()))
        if combined.max() > 0.0
        else float("nan")
    )
    mass = imbalance_sweep_table.index.to_numpy()
    fit = np.polyfit(mass**2, imbalance_sweep_table["saving"].to_numpy(), 1)
    square = -fit[1] / fit[0] if fit[0] != 0.0 else float("nan")
    imbalance = float(np.sqrt(square)) if square >= 0.0 else float("nan")
    return BalancerBreakEven(
        speed=speed,
        speed_rising=rising,
        imbalance=imbalance,
        imbalance_fit=(float(fit[0]), float(fit[1])),
    )


def beyond_table(
    by_speed: pd.DataFrame,
    by_imbalance: pd.DataFrame,
    by_degradation: pd.DataFrame,
    grid: pd.DataFrame,
    break_even: BalancerBreakEven,
    drive_modes: QuarterCarModes,
) -> pd.DataFrame:
    """What the sweeps find beyond the report's one point, as a table of quantities.

    Parameters
    ----------
    by_speed, by_imbalance, by_degradation : pandas.DataFrame
        :func:`savings_sweep` results over ``"speed"`` [m/s], ``"imbalance"`` [kg] and
        ``"damper_degradation"`` [-]; the quantities name their ranges.
    grid : pandas.DataFrame
        :func:`uncertainty_grid` (saving [-] over damper scale x k_z factor).
    break_even : BalancerBreakEven
        From :func:`balancer_break_even`.
    drive_modes : QuarterCarModes
        Modes of the drive wheel end's linear quarter car (:func:`linear_quarter_car`).

    Returns
    -------
    pandas.DataFrame
        Indexed by ``quantity``, columns ``value``, ``unit`` and ``note``, in the book's
        display units: the largest saving over each sweep and over the band [%], the
        break-even speed [mph] and imbalance [oz], and the drive wheel end's wheel-hop
        natural frequency [Hz].
    """

    def span(values, unit: str) -> str:
        low, high = from_si(np.min(values), unit), from_si(np.max(values), unit)
        return f"{low:g}-{high:g}"

    speeds = by_speed.index.to_numpy()
    masses = by_imbalance.index.to_numpy()
    degradations = 100 * by_degradation.index.to_numpy()
    rows = [
        (
            f"largest saving over {span(speeds, 'mph')} mph",
            100 * by_speed["saving"].max(),
            "%",
            f"at {from_si(by_speed['saving'].idxmax(), 'mph'):g} mph",
        ),
        (
            f"largest saving over {span(masses, 'oz')} oz",
            100 * by_imbalance["saving"].max(),
            "%",
            f"at {from_si(by_imbalance['saving'].idxmax(), 'oz'):g} oz",
        ),
        (
            f"largest saving over {np.min(degradations):g}-{np.max(degradations):g} %"
            " damping degradation",
            100 * by_degradation["saving"].max(),
            "%",
            f"at {100 * by_degradation['saving'].idxmax():g} %",
        ),
        (
            "largest saving over the uncertainty band",
            100 * grid.max().max(),
            "%",
            f"damper scale {min(grid.index):g}-{max(grid.index):g} x k_z factor "
            f"{min(grid.columns):g}-{max(grid.columns):g}",
        ),
        (
            "speed above which the balancers save energy",
            from_si(break_even.speed, "mph"),
            "mph",
            "interpolated between simulated speeds"
            + ("" if break_even.speed_rising else " (the saving is not monotonic!)"),
        ),
        (
            "imbalance above which the balancers save energy",
            from_si(break_even.imbalance, "oz"),
            "oz",
            "saving = a + b m^2 fitted to the imbalance sweep and extrapolated",
        ),
        (
            "wheel-hop natural frequency, drive wheel end (linearised)",
            float(drive_modes.natural_frequencies_hz[1]),
            "Hz",
            f"damping ratio {drive_modes.modal_damping_ratios[1]:.2f}: overdamped,"
            " no resonance at any speed",
        ),
    ]
    return pd.DataFrame(rows, columns=["quantity", "value", "unit", "note"]).set_index("quantity")


# ---------------------------------------------------------------------------------------
# The assumed damper curve of Fig. 5 and its degressive law
# ---------------------------------------------------------------------------------------


def damper_law_force(curve: DamperCurve, velocity, *, scaled: bool = True) -> np.ndarray:
    """Force of the degressive law the assumed Fig. 5 curve is sampled from [N].

    ``F = c_e v / (1 + d_e v)`` in extension, ``c_c v / (1 - d_c v)`` in compression
    (:func:`~chassis_lib.suspension.degressive_damper_force`), with the MAN Kat1
    coefficients of ``data/centramatic/damper.toml`` the curve was loaded with; not
    extrapolated like the curve, and neither degraded nor scaled by an axle factor.

    Parameters
    ----------
    curve : DamperCurve
        From :func:`~chassis_lib.suspension.load_damper_curve` (its ``table`` holds the
        law's coefficients).
    velocity : array_like
        Velocity difference dv [m/s] (> 0: extension).
    scaled : bool
        Multiply by the curve's ``scale`` (True), or give the law as published (False).

    Returns
    -------
    numpy.ndarray
        Damper force [N].
    """
    if not isinstance(curve, DamperCurve) or curve.table is None:
        raise ParameterError("curve", curve, "a DamperCurve loaded with its table")
    scaled = require_bool("scaled", scaled)
    law = {key: entry.value for key, entry in curve.table.entries.items()}
    force = degressive_damper_force(
        velocity,
        law["rebound_coefficient"],
        law["rebound_degressivity"],
        law["bump_coefficient"],
        law["bump_degressivity"],
    )
    return curve.scale * force if scaled else force


def damper_law_errors(curve: DamperCurve, source_table: pd.DataFrame) -> tuple[float, float]:
    """How well the degressive law matches its public table, and the curve the law.

    Parameters
    ----------
    curve : DamperCurve
        The assumed curve (:func:`~chassis_lib.suspension.load_damper_curve`).
    source_table : pandas.DataFrame
        The Project Chrono MAN Kat1 table (``data/centramatic/MAN_Kat1_shock_table.csv``),
        columns ``velocity_m_s`` [m/s] and ``force_N`` [N].

    Returns
    -------
    tuple of float
        ``(law_error, sample_error)`` [-]: the largest relative force error of the law
        (unscaled) against the table (forces below 1 N count as 1 N), and of the curve's
        tabulated forces ``dv b(dv)`` against the law (scaled like the curve).
    """
    velocity = source_table["velocity_m_s"].to_numpy()
    force = source_table["force_N"].to_numpy()
    law_error = np.max(
        np.abs(damper_law_force(curve, velocity, scaled=False) - force)
        / np.maximum(np.abs(force), 1.0)
    )
    table_law = damper_law_force(curve, curve.velocities)
    sample_error = np.max(
        np.abs(curve.coefficients * curve.velocities - table_law) / np.abs(table_law)
    )
    return float(law_error), float(sample_error)
