"""The steady state of the off-road truck: stefanow2025 Sections 2.2-2.3 solved without
time stepping (the compiled solver of :mod:`chassis_lib.vehicles._truck_steady`), the
maps of its efficiencies over the transfer-case parameters, the locked state and the
optimal torque bias (Eq. 28).
"""

from __future__ import annotations

import inspect
import itertools
import math
from collections.abc import Mapping, Sequence
from concurrent.futures import Executor
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from chassis_lib.differential import (
    TransferCase,
    input_speed,
)
from chassis_lib.ledger import Ledger, RenamedKeys, deprecated
from chassis_lib.soil import Soil, WheelSoilContact
from chassis_lib.sweep import sweep
from chassis_lib.validation import ParameterError, require_real
from chassis_lib.vehicles import _truck_steady as ts
from chassis_lib.vehicles.offroad_truck.case import (
    SteadyStateError,
    TruckCase,
    TruckState,
    exempt_channels,
    truck_case,
    wheel_readings,
)
from chassis_lib.vehicles.offroad_truck.parameters import TruckParameters

__all__ = [
    "LOSS_CHANNELS",
    "MODES",
    "LockedState",
    "SteadyStateError",
    "TruckOperatingPoint",
    "clear_caches",
    "locked_state",
    "optimal_torque_bias",
    "paper_efficiencies",
    "steady_state",
    "steady_state_map",
    "torque_bias_lock_range",
]


#: Operating modes of the transfer case in a steady state. ``"immobilized"`` is the
#: paper's immobilisation (the soil cannot provide the pull at the set speed: a wheel
#: spins up or sinks); ``"no_steady_state"`` a point where the model finds no
#: admissible steady state for another reason (e.g. an idle axle that would have to be
#: braked beyond s = -1); both come with efficiencies 0 and a ``reason``.
MODES = (
    "locked",
    "open",
    "open_equal_speeds",
    "front_wheel_drive",
    "rear_wheel_drive",
    "immobilized",
    "no_steady_state",
)

#: The dissipation channels of a steady state's energy ledger (``TruckOperatingPoint.power``;
#: names of :data:`chassis_lib.ledger.REGISTRY`).
LOSS_CHANNELS = ("compaction", "bulldozing", "shear_slip", "differential")

#: Why there is no steady state, by the solver's reason code (chassis_lib.vehicles._truck_steady).
_REASONS = {
    ts.PULL_NOT_CARRIED: "no state carries the drawbar pull: the wheels spin up (slip 1) or "
    "sink, locked and in open mode",
    ts.ORDER_INCONSISTENT: "the open-mode states that carry the pull have the shaft speeds in "
    "the order opposite to the torque split they assume, and the lock does not hold",
    ts.FRONT_NOT_FREE: "the front wheels have no slip in [-1, 1] with zero torque",
    ts.FWD_PULL: "FWD: no front slip below 1 carries the drawbar pull with the rear wheels "
    "rolling idle in the ruts",
    ts.RWD_FRONT_NOT_FREE: "RWD: the idle front wheels have no slip in [-1, 1] with zero torque",
    ts.RWD_PULL: "RWD: no rear slip below 1 carries the drawbar pull with the front wheels "
    "rolling idle",
    ts.SPINS: "a wheel spins at slip 1",
}


@dataclass(frozen=True)
class TruckOperatingPoint(TruckState):
    """A steady operating point of the truck (SI units; forces for the whole truck).

    The four efficiencies are those the paper defines and maps (Eqs. 23-27), with the
    aggregation over the two axles that it leaves open (see Notes). The power-flow
    decomposition of the same point is :attr:`loss_shares`.

    Attributes
    ----------
    mode, locked, immobilized, slip_front, slip_rear, input_torque, input_speed, \
torque_front, torque_rear, omega_front, omega_rear, tractive_force, pull, \
tractive_efficiency, mechanical_efficiency, slip_efficiency, transmission_efficiency
        The state, as :class:`~.case.TruckState` defines it.
    reason : str
        Why there is no steady state (``""`` for a solved point).
    efficiency_product : float
        eta_m eta_s eta_t, which Eq. (25) equates with eta_d; it departs from the true
        eta_d because the wheel torque is not F_T r and the differential's loss is not
        mu_d M_I omega_0 (see the book).
    differential_efficiency : float
        (M_f omega_f + M_r omega_r) / (M_I omega_0): the differential's actual power
        ratio (1 - its loss share), in [0, 1].
    power : dict
        Energy ledger [W]: ``drive`` (the input power M_I omega_0) and the channels
        ``drawbar`` and :data:`LOSS_CHANNELS`, whose sum is the input (all >= 0 with the
        printed bulldozing moment, the default); the old key ``input`` reads with a
        deprecation warning. The same as a :class:`~chassis_lib.ledger.Ledger`:
        :attr:`ledger`.
    front, rear : WheelSoilContact or None
        The contacts of one front and one rear wheel.
    exempt : tuple of str
        Dissipation channels a named non-physical reading books below 0 (``bulldozing``
        with the text's bulldozing moment), which the ledger's second-law check skips.

    Notes
    -----
    Aggregation over the axles: with F_T,i the tractive force of the wheels of axle i
    that pull (F_T,i > 0) and V_t,i = omega_i r = V / (1 - s_i) their theoretical speed,

    .. math::
        \\eta_m = \\frac{R_D}{\\sum_i F_{T,i}}, \\qquad
        \\eta_s = \\frac{V \\sum_i F_{T,i}}{\\sum_i F_{T,i} V_{t,i}}
        = \\frac{\\sum_i F_{T,i}}{\\sum_i F_{T,i} / (1 - s_i)},

    the paper's F_x / F_T and F_T V / (F_T V_t) (Eqs. 24-25) summed over the axles: the
    slip efficiency is the traction-weighted harmonic mean of 1 - s_i, i.e. 1 - s for
    equal slips or one driven axle. An axle that does not pull (the idle axle of FWD
    or RWD, braked by the bulldozing moment) adds its negative F_T to the motion
    resistance, which lowers eta_m. An axle that pulls at s_i < 0, which Wong's form of
    the shear displacement allows (it shears the soil at zero slip), counts with
    V_t,i = V: the paper's eta_s = 1 - s presumes that traction needs slip, as with
    j = s x.
    """

    efficiency_product: float
    differential_efficiency: float
    power: dict = field(compare=False)
    front: WheelSoilContact | None = field(compare=False, repr=False)
    rear: WheelSoilContact | None = field(compare=False, repr=False)
    reason: str = ""
    exempt: tuple[str, ...] = field(default=(), compare=False, repr=False)

    @property
    def ledger(self) -> Ledger:
        """The steady state's ledger in powers [W] (empty when there is no steady state)."""
        return Ledger(dict(self.power), unit="W", exempt=self.exempt)

    @property
    def ledger_residual(self) -> float:
        """Deprecated: ``ledger.relative_residual``."""
        deprecated(
            "TruckOperatingPoint.ledger_residual", "TruckOperatingPoint.ledger.relative_residual"
        )
        return self.ledger.relative_residual

    @property
    def loss_shares(self) -> dict[str, float]:
        """The power-flow decomposition: each loss channel's share of the input power.

        Shares of :data:`LOSS_CHANNELS` in P_in; they sum to 1 - eta_d (the ledger
        closes) and are all >= 0 with the printed bulldozing moment. Empty when there is
        no steady state.
        """
        if not self.power:
            return {}
        return {name: self.power[name] / self.power["drive"] for name in LOSS_CHANNELS}


def paper_efficiencies(
    *,
    drawbar_pull: float,
    speed: float,
    input_power: float,
    traction_front: float,
    traction_rear: float,
    slip_front: float,
    slip_rear: float,
    friction: float,
    slipping: bool,
) -> tuple[float, float, float, float, float]:
    """eta_d, eta_m, eta_s, eta_t and the traction of the pulling axles (Eqs. 23-27).

    Parameters
    ----------
    drawbar_pull, speed, input_power : float
        R_D [N], V [m/s] and P_in = M_I omega_0 [W] (> 0).
    traction_front, traction_rear : float
        F_T of the two wheels of each axle [N].
    slip_front, slip_rear : float
        Slips of the axles [-].
    friction : float
        mu_d [-] (0 when the differential is bypassed).
    slipping : bool
        Whether the differential's friction slips (open mode, or open at equal speeds).

    Returns
    -------
    tuple of float
        ``(eta_d, eta_m, eta_s, eta_t, F_T)`` with the aggregation of
        :class:`TruckOperatingPoint` (Notes).
    """
    pulling = [
        (f, s) for f, s in ((traction_front, slip_front), (traction_rear, slip_rear)) if f > 0.0
    ]
    traction = math.fsum(f for f, _ in pulling)
    if traction <= 0.0 or input_power <= 0.0:
        return 0.0, 0.0, 0.0, 1.0 - friction if slipping else 1.0, traction
    eta_d = drawbar_pull * speed / input_power  # Eq. (23)
    eta_m = drawbar_pull / traction  # Eq. (25), F_x = R_D in steady state
    # 1 - s (Eq. 25); a pulling axle at s < 0 (Wong's form of j gives traction there)
    # counts with 1: the paper's definition presumes that traction needs slip.
    eta_s = traction / math.fsum(f / (1.0 - max(s, 0.0)) for f, s in pulling)
    eta_t = 1.0 - friction if slipping else 1.0  # Eq. (27)
    return eta_d, eta_m, eta_s, eta_t, traction


#: Group states (locked state, free front) by ``TruckCase.key``, and FWD/RWD states by
#: (key, layout), per process: the maps meet them for every mu_d and beta_tb.
_GROUPS: dict[tuple, ts.Group] = {}
_BYPASSED: dict[tuple, ts.Solution] = {}
_CACHE_SIZE = 20_000


def clear_caches() -> None:
    """Forget the group and FWD/RWD states solved so far (e.g. for a cold benchmark)."""
    _GROUPS.clear()
    _BYPASSED.clear()


def _group(key: tuple) -> ts.Group:
    """The solver's group state of a soil, truck, load ratio, pull and wheel readings
    (``TruckCase.key``), solved once per process."""
    if key not in _GROUPS:
        if len(_GROUPS) >= _CACHE_SIZE:
            _GROUPS.clear()
        model = TruckCase.from_key(key)
        _GROUPS[key] = ts.group(model.wheel.model, model.axles)
    return _GROUPS[key]


def _bypassed(key: tuple, layout: int) -> ts.Solution:
    """The FWD or RWD steady state, once per process (it does not depend on mu_d)."""
    if (key, layout) not in _BYPASSED:
        if len(_BYPASSED) >= _CACHE_SIZE:
            _BYPASSED.clear()
        model = TruckCase.from_key(key)
        _BYPASSED[key, layout] = ts.solve_bypassed(model.wheel.model, model.axles, layout)
    return _BYPASSED[key, layout]


def _solution(model: TruckCase, case: TransferCase) -> ts.Solution:
    """The compiled solver's steady state of the point."""
    drive = case.drive
    if case.bypassed:
        return _bypassed(model.key, drive.layout)
    state = _group(model.key)
    if state.status != ts.SOLVED:
        return ts.Solution(state.status, ts.NO_STEADY_STATE, ts.NO_REASON, 1.0, 1.0, 0.0, 0.0, 0.0)
    return ts.solve(model.wheel.model, model.axles, drive, state)


def steady_state(
    soil: Soil | str,
    *,
    mu_d: float,
    torque_bias: float,
    load_ratio: float,
    drawbar_pull: float,
    bulldozing: bool = True,
    truck: TruckParameters | None = None,
    shear_displacement: str = "linear",
    bulldozing_moment: str = "printed",
    vertical_balance: str = "tractions",
    reloading: str = "rut_surface",
) -> TruckOperatingPoint:
    """Steady operating point of the truck at the set speed, solved directly.

    Parameters
    ----------
    soil : Soil or str
        A :class:`~chassis_lib.soil.Soil` or the name of one (``load_soil``).
    mu_d : float
        Open-mode friction coefficient of the differential [-], in [0, 1).
    torque_bias : float
        Share beta_tb of the torque to the rear axle [-], in [0, 1].
    load_ratio : float
        Share beta_lr of the weight on the rear axle [-], in (0, 1).
    drawbar_pull : float
        Drawbar pull R_D >= 0 [N].
    bulldozing : bool
        Include the bulldozing resistance.
    truck : TruckParameters, optional
        Vehicle parameters; ``None`` means stefanow2025 Table 1.
    shear_displacement : str
        Form of j, see :data:`chassis_lib.soil.SHEAR_DISPLACEMENTS`.
    bulldozing_moment : str
        Reading of the bulldozing moment in Eq. (17), see
        :data:`chassis_lib.soil.BULLDOZING_MOMENTS`: ``"printed"`` (default,
        energy-consistent) or ``"text"`` (the text on Fig. 15).
    vertical_balance, reloading : str
        Readings of the vertical balance (Eqs. 4, 13) and of the reloading of the rut
        (Eq. 14), see :data:`chassis_lib.soil.wheel.VERTICAL_BALANCES` and
        :data:`~chassis_lib.soil.wheel.RELOADINGS`; the defaults are the model's, the
        printed forms sensitivity cases.

    Returns
    -------
    TruckOperatingPoint
        Mode ``"immobilized"`` or ``"no_steady_state"`` (efficiencies 0, a ``reason``)
        where no steady state exists.

    Raises
    ------
    ParameterError
        For an input out of range, naming it.

    Notes
    -----
    The unknowns are the two slips and M_I. Horizontal balance (Eq. 18 with R_I = 0):
    2 F_x,f + 2 F_x,r = R_D. Each axle's shaft torque drives its two wheels through the
    wheel reduction i_f. The transfer case (Eqs. 19-21, :mod:`chassis_lib.differential`)
    fixes the ratio of the shaft torques in open mode; in locked mode the slips are equal
    and the lock holds while the rear torque stays in the band of
    :func:`~chassis_lib.differential.lock_torque_band`. The rear wheels run in the ruts
    of the front ones. Modes are tried in the order locked, open at equal speeds (just
    outside the lock band, see the comment in the code), open (rear faster), open
    (front faster): the first consistent one is the steady state (the lock holds where
    it can). FWD and RWD (beta_tb = 0 or 1) bypass the differential; the other axle
    rolls with zero wheel torque, braked (s < 0) where the printed bulldozing moment
    resists its rotation.
    """
    case = TransferCase(
        friction=require_real("mu_d", mu_d, low=0.0, high=1.0, high_open=True),
        torque_bias=require_real("torque_bias", torque_bias, low=0.0, high=1.0),
    )
    model = truck_case(
        soil,
        load_ratio,
        drawbar_pull,
        truck,
        wheel_readings(
            shear_displacement, bulldozing, bulldozing_moment, vertical_balance, reloading
        ),
    )
    return _point(model, case, _solution(model, case))


def steady_state_map(
    grid: Mapping[str, Sequence],
    *,
    outputs: Sequence[str],
    fixed: Mapping[str, object] | None = None,
    executor: Executor | None = None,
) -> pd.DataFrame:
    """:func:`steady_state` over a grid of operating points, in this process on all cores.

    The call of :func:`chassis_lib.sweep.sweep` with ``steady_state`` (same ``grid``,
    ``outputs`` and ``fixed``, same table), solved without a process pool: the points
    that share a soil, truck, load ratio, drawbar pull and wheel readings share their
    locked state, free-rolling front slip and FWD/RWD states, and their other points are
    solved in parallel by the compiled solver (``numba.prange``). The results equal
    those of single ``steady_state`` calls.

    Parameters
    ----------
    grid : Mapping[str, Sequence]
        Argument name of :func:`steady_state` -> its values; the points are the
        Cartesian product, in order (the values index the result, so they must be
        hashable).
    outputs : Sequence[str]
        Attributes of :class:`TruckOperatingPoint` to keep, one column each.
    fixed : Mapping, optional
        Arguments shared by all points.
    executor : concurrent.futures.Executor, optional
        ``None`` solves here, on all cores. An executor (a dask.distributed cluster's,
        :func:`chassis_lib.cluster.sweep_executor`) runs the same points there instead,
        through :func:`chassis_lib.sweep.sweep`, with the same table.

    Returns
    -------
    pandas.DataFrame
        One row per point, indexed by the grid parameters, with the columns ``outputs``.

    Raises
    ------
    ParameterError
        For an empty grid, an argument that is not one of :func:`steady_state`'s, in
        both ``grid`` and ``fixed``, an unknown output, or a bad value (naming it).
    """
    if executor is not None:
        return sweep(
            steady_state, grid, outputs=outputs, fixed=fixed, executor=executor, progress=False
        )
    fixed = dict(fixed or {})
    names = list(grid)
    known = set(inspect.signature(steady_state).parameters)
    if not names or any(len(grid[name]) == 0 for name in names):
        raise ParameterError("grid", dict(grid), "at least one parameter with values")
    for name in [*names, *fixed]:
        if name not in known:
            raise ParameterError("grid", name, "arguments of steady_state: " + ", ".join(known))
    clash = sorted(set(names) & set(fixed))
    if clash:
        raise ParameterError("fixed", clash, "parameters that are not also in the grid")
    outputs = tuple(outputs)
    attributes = set(TruckOperatingPoint.__dataclass_fields__) | {
        name for name, value in vars(TruckOperatingPoint).items() if isinstance(value, property)
    }
    unknown = [o for o in outputs if o not in attributes]
    if unknown:
        raise ParameterError("outputs", unknown, "attributes of TruckOperatingPoint")
    points = list(itertools.product(*(grid[name] for name in names)))
    defaults = {"bulldozing": True, "truck": None, "shear_displacement": "linear"}
    defaults.update(
        bulldozing_moment="printed", vertical_balance="tractions", reloading="rut_surface"
    )
    models: dict[tuple, TruckCase] = {}
    cases: list[TransferCase] = []
    owners: list[TruckCase] = []
    for values in points:
        arguments = {**defaults, **fixed, **dict(zip(names, values, strict=True))}
        cases.append(
            TransferCase(
                friction=require_real("mu_d", arguments["mu_d"], low=0.0, high=1.0, high_open=True),
                torque_bias=require_real(
                    "torque_bias", arguments["torque_bias"], low=0.0, high=1.0
                ),
            )
        )
        setup = tuple(
            arguments[k] for k in ("soil", "load_ratio", "drawbar_pull", "truck", *_READING_NAMES)
        )
        model = models.get(setup)
        if model is None:
            readings = wheel_readings(*(arguments[k] for k in _READING_NAMES))
            model = models[setup] = truck_case(*setup[:4], readings)
        owners.append(model)
    solutions = _solve_batch(owners, cases)
    rows = []
    for model, case, solution in zip(owners, cases, solutions, strict=True):
        point = _point(model, case, solution)
        rows.append({name: getattr(point, name) for name in outputs})
    index = pd.MultiIndex.from_tuples(points, names=names)
    return pd.DataFrame(rows, index=index, columns=list(outputs))


_READING_NAMES = (
    "shear_displacement",
    "bulldozing",
    "bulldozing_moment",
    "vertical_balance",
    "reloading",
)


def _solve_batch(models: list[TruckCase], cases: list[TransferCase]) -> list[ts.Solution]:
    """The solver's solutions of many points, the work of each phase on all cores: the
    group states (locked state, free front) of the new groups, then the FWD/RWD states,
    then the other points; batched by wheel model and truck (one compiled call each)."""
    solutions: list[ts.Solution | None] = [None] * len(cases)
    batches: dict[tuple, list[int]] = {}
    for i, model in enumerate(models):
        batches.setdefault((model.key[0], model.key[1], model.key[4]), []).append(i)
    for members in batches.values():
        first = models[members[0]]
        wheel, axles = first.wheel.model, first.axles

        def columns(indices, models=models):
            return (
                [models[i].axles.load_front for i in indices],
                [models[i].axles.load_rear for i in indices],
                [models[i].axles.drawbar_pull for i in indices],
            )

        # group states not cached yet, once per (loads, pull)
        keys = {models[i].key: i for i in members if not cases[i].bypassed}
        new = [k for k in keys if k not in _GROUPS]
        if new:
            states = ts.groups_many(
                wheel, axles.ratio, axles.speed, *columns([keys[k] for k in new])
            )
            _GROUPS.update(zip(new, states, strict=True))
        bypassed = {(models[i].key, cases[i].drive.layout): i for i in members if cases[i].bypassed}
        todo = [k for k in bypassed if k not in _BYPASSED]
        if todo:
            table = ts.bypassed_many(
                wheel,
                axles.ratio,
                axles.speed,
                *columns([bypassed[k] for k in todo]),
                [layout for _, layout in todo],
            )
            _BYPASSED.update((k, ts.solution_of(row)) for k, row in zip(todo, table, strict=True))
        others = [i for i in members if not cases[i].bypassed]
        for i in members:
            if cases[i].bypassed:
                solutions[i] = _BYPASSED[models[i].key, cases[i].drive.layout]
        if others:
            table = ts.points_many(
                wheel,
                axles.ratio,
                axles.speed,
                *columns(others),
                [cases[i].friction for i in others],
                [cases[i].torque_bias for i in others],
                [_GROUPS[models[i].key] for i in others],
            )
            for i, row in zip(others, table, strict=True):
                solutions[i] = ts.solution_of(row)
    return solutions


def _point(model: TruckCase, case: TransferCase, solution: ts.Solution) -> TruckOperatingPoint:
    """The TruckOperatingPoint of a solver solution (raising for a failed solve)."""
    if solution.status == ts.K_E_TOO_LOW:
        soil = model.soil
        raise ParameterError(
            f"{soil.name}.k_e",
            soil.k_e,
            "a secondary stiffness of at least p(z_C)/z_C at the sinkages the truck meets, "
            "or the unloading soil returns more work than its loading took",
        )
    if solution.status != ts.SOLVED:
        raise SteadyStateError(
            f"steady_state: a wheel solve or Brent's method failed at mu_d "
            f"{case.friction:g}, torque_bias {case.torque_bias:g}, {model.describe()}"
        )
    mode = MODES[solution.mode]
    if mode in ("immobilized", "no_steady_state"):
        return _no_state(case, mode, _REASONS.get(solution.reason, "the solver found none"))
    return _result(
        model,
        case,
        mode,
        solution.slip_front,
        solution.slip_rear,
        solution.torque_front,
        solution.torque_rear,
        solution.input_torque,
    )


def _no_state(case: TransferCase, mode: str, reason: str) -> TruckOperatingPoint:
    """No steady state at the set speed: the paper's immobilisation (efficiency 0), or
    (``mode="no_steady_state"``) no admissible state for another ``reason``."""
    return TruckOperatingPoint(
        mode=mode,
        locked=False,
        immobilized=mode == "immobilized",
        slip_front=1.0 if mode == "immobilized" else math.nan,
        slip_rear=1.0 if mode == "immobilized" else math.nan,
        input_torque=0.0,
        input_speed=0.0,
        torque_front=0.0,
        torque_rear=0.0,
        omega_front=0.0,
        omega_rear=0.0,
        tractive_force=0.0,
        pull=0.0,
        tractive_efficiency=0.0,
        mechanical_efficiency=0.0,
        slip_efficiency=0.0,
        transmission_efficiency=0.0,
        efficiency_product=0.0,
        differential_efficiency=0.0,
        power={},
        front=None,
        rear=None,
        reason=reason,
    )


def _result(
    model: TruckCase,
    case: TransferCase,
    mode: str,
    slip_front: float,
    slip_rear: float,
    torque_front: float,
    torque_rear: float,
    input_torque: float,
) -> TruckOperatingPoint:
    """Assemble speeds, efficiencies and the energy ledger of a solved operating point."""
    if max(slip_front, slip_rear) >= 1.0 - 1e-9:
        return _no_state(case, "immobilized", "a wheel spins at slip 1")
    truck = model.truck
    speed = truck.vehicle_speed
    front, rear = model.front(slip_front), model.rear(slip_rear, slip_front)
    wheel_speed_front = speed / (truck.wheel_radius * (1.0 - slip_front))  # Eq. (12)
    wheel_speed_rear = speed / (truck.wheel_radius * (1.0 - slip_rear))
    omega_front = truck.final_drive_ratio * wheel_speed_front
    omega_rear = truck.final_drive_ratio * wheel_speed_rear
    omega_input = float(input_speed(omega_front, omega_rear, case=case))  # Willis
    power_input = input_torque * omega_input
    power_wheels = torque_front * omega_front + torque_rear * omega_rear
    pull = 2.0 * (front.pull + rear.pull)
    moment_sign = model.wheel.model.bulldozing_moment

    def wheel_channels(contact: WheelSoilContact, wheel_speed: float) -> dict[str, float]:
        r_b, arm = contact.bulldozing_resistance, contact.bulldozing_arm
        shear_moment = contact.torque - moment_sign * r_b * arm
        return {
            "compaction": 2.0 * contact.compaction_resistance * speed,
            "bulldozing": 2.0 * r_b * (speed + moment_sign * arm * wheel_speed),
            "shear_slip": 2.0 * (shear_moment * wheel_speed - contact.tractive_force * speed),
        }

    front_power = wheel_channels(front, wheel_speed_front)
    rear_power = wheel_channels(rear, wheel_speed_rear)
    power = RenamedKeys({"drive": power_input, "drawbar": model.drawbar_pull * speed})
    for key in front_power:
        power[key] = front_power[key] + rear_power[key]
    power["differential"] = power_input - power_wheels
    slipping = mode in ("open", "open_equal_speeds")
    friction = 0.0 if case.bypassed else case.friction
    eta_d, eta_m, eta_s, eta_t, traction = paper_efficiencies(
        drawbar_pull=model.drawbar_pull,
        speed=speed,
        input_power=power_input,
        traction_front=2.0 * front.tractive_force,
        traction_rear=2.0 * rear.tractive_force,
        slip_front=slip_front,
        slip_rear=slip_rear,
        friction=friction,
        slipping=slipping,
    )
    return TruckOperatingPoint(
        mode=mode,
        locked=mode == "locked",
        immobilized=False,
        slip_front=slip_front,
        slip_rear=slip_rear,
        input_torque=input_torque,
        input_speed=omega_input,
        torque_front=torque_front,
        torque_rear=torque_rear,
        omega_front=omega_front,
        omega_rear=omega_rear,
        tractive_force=traction,
        pull=pull,
        tractive_efficiency=eta_d,
        mechanical_efficiency=eta_m,
        slip_efficiency=eta_s,
        transmission_efficiency=eta_t,
        efficiency_product=eta_m * eta_s * eta_t,
        differential_efficiency=power_wheels / power_input,
        power=power,
        front=front,
        rear=rear,
        exempt=exempt_channels(model),
    )


@dataclass(frozen=True)
class LockedState:
    """The truck with both output shafts at one speed (the lock of Eq. 28).

    Attributes
    ----------
    carried : bool
        Whether a locked steady state carries the drawbar pull. If not, the other
        fields are NaN (stated here, so the NaN of a map's cell means "not carried").
    optimal_torque_bias : float
        beta_tb_opt = M_r / M_I of the locked state [-].
    slip : float
        Slip of all four wheels [-].
    tractive_efficiency : float
        eta_d of the locked truck [-]: the efficiency on the lock line of the maps,
        the same for every mu_d > 0 since a locked differential dissipates nothing.
    """

    carried: bool
    optimal_torque_bias: float
    slip: float
    tractive_efficiency: float


def locked_state(
    soil: Soil | str,
    *,
    load_ratio: float,
    drawbar_pull: float,
    bulldozing: bool = True,
    truck: TruckParameters | None = None,
    shear_displacement: str = "linear",
    bulldozing_moment: str = "printed",
    vertical_balance: str = "tractions",
    reloading: str = "rut_surface",
) -> LockedState:
    """The locked operating point and beta_tb_opt (Eq. 28), solved directly.

    With both shafts at one speed the state of the truck does not depend on the torque
    bias: the slips are equal and the shaft torques follow the resistances. The lock
    holds while ``|M_r - beta_tb M_I| <= mu_d M_I / 2``
    (:func:`~chassis_lib.differential.lock_torque_band`), i.e. for
    ``|beta_tb - beta_tb_opt| <= mu_d / 2`` with ``beta_tb_opt = M_r / M_I``, the rear
    share of the torque in the locked state: the centre line of the lock area of the
    maps, whose width grows in proportion to mu_d (the paper's "triangular" area).
    So beta_tb_opt depends on the soil, the load ratio, the drawbar pull and the
    bulldozing model, but not on mu_d.

    Parameters
    ----------
    soil, load_ratio, drawbar_pull, bulldozing, truck, shear_displacement, \
bulldozing_moment, vertical_balance, reloading
        As in :func:`steady_state`.

    Returns
    -------
    LockedState
        ``carried=False`` (and NaN fields) if no locked state carries the pull.
    """
    model = truck_case(
        soil,
        load_ratio,
        drawbar_pull,
        truck,
        wheel_readings(
            shear_displacement, bulldozing, bulldozing_moment, vertical_balance, reloading
        ),
    )
    state = _group(model.key)
    if state.status != ts.SOLVED:
        _point(model, TransferCase(0.0, 0.5), ts.Solution(state.status, 0, 0, 0, 0, 0, 0, 0))
    if not state.locked:
        return LockedState(False, math.nan, math.nan, math.nan)
    slip, torque_front, torque_rear = state.locked_slip, state.locked_front, state.locked_rear
    input_torque = torque_front + torque_rear
    bias = torque_rear / input_torque
    point = _result(
        model,
        TransferCase(friction=0.0, torque_bias=bias),
        "locked",
        slip,
        slip,
        torque_front,
        torque_rear,
        input_torque,
    )
    return LockedState(True, bias, slip, point.tractive_efficiency)


def optimal_torque_bias(
    soil: Soil | str,
    *,
    load_ratio: float,
    drawbar_pull: float,
    bulldozing: bool = True,
    truck: TruckParameters | None = None,
    shear_displacement: str = "linear",
    bulldozing_moment: str = "printed",
    vertical_balance: str = "tractions",
    reloading: str = "rut_surface",
) -> float:
    """The torque bias beta_tb_opt at which the differential locks (Eq. 28), solved directly.

    See :func:`locked_state`, which also returns the locked slip and efficiency.

    Parameters
    ----------
    soil, load_ratio, drawbar_pull, bulldozing, truck, shear_displacement, \
bulldozing_moment, vertical_balance, reloading
        As in :func:`steady_state`.

    Returns
    -------
    float
        beta_tb_opt [-].

    Raises
    ------
    ParameterError
        If no locked steady state carries the drawbar pull (the truck is immobilised
        with the shafts locked), naming the operating point.
    """
    state = locked_state(
        soil,
        load_ratio=load_ratio,
        drawbar_pull=drawbar_pull,
        bulldozing=bulldozing,
        truck=truck,
        shear_displacement=shear_displacement,
        bulldozing_moment=bulldozing_moment,
        vertical_balance=vertical_balance,
        reloading=reloading,
    )
    if not state.carried:
        name = soil if isinstance(soil, str) else soil.name
        raise ParameterError(
            "drawbar_pull",
            drawbar_pull,
            f"a pull the truck carries with the shafts locked on {name} "
            f"at load_ratio {load_ratio:g}",
        )
    return state.optimal_torque_bias


def torque_bias_lock_range(
    optimal_bias: float, mu_d: np.ndarray | float, *, equal_speeds: bool = False
) -> tuple[np.ndarray, np.ndarray]:
    """Torque biases at which the differential locks, around beta_tb_opt [-].

    Parameters
    ----------
    optimal_bias : float
        beta_tb_opt from :func:`optimal_torque_bias`.
    mu_d : array_like
        Friction coefficients of the differential [-].
    equal_speeds : bool
        Return instead the wider range in which the shafts keep one speed (locked, or
        slipping at equal speeds): ``mu_d / (2 (1 - mu_d))`` on either side.

    Returns
    -------
    low, high : numpy.ndarray
        ``beta_tb_opt -/+ mu_d / 2`` (the lock band of
        :func:`~chassis_lib.differential.lock_torque_band` divided by M_I), clipped to
        [0, 1]: the triangle of the paper's maps.
    """
    beta = require_real("optimal_bias", optimal_bias, low=0.0, high=1.0)
    mu = np.asarray(mu_d, dtype=float)
    if np.any((mu < 0.0) | (mu >= 1.0)) or not np.all(np.isfinite(mu)):
        raise ParameterError("mu_d", mu_d, "friction coefficients in [0, 1)")
    half = mu / (2.0 * (1.0 - mu)) if equal_speeds else mu / 2.0
    return np.clip(beta - half, 0.0, 1.0), np.clip(beta + half, 0.0, 1.0)
