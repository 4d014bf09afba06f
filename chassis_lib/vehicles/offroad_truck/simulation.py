"""The time-stepping simulation of the off-road truck: stefanow2025 Sections 2.2-2.4
(the compiled loop of :mod:`chassis_lib.vehicles._truck_kernel`), with its speed
controller. The result follows the contract of :mod:`chassis_lib.ledger`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from chassis_lib.differential import (
    MODE_LOCKED,
    MODE_OPEN,
    MODE_SLIPPING,
    TransferCase,
    input_speed,
)
from chassis_lib.ledger import Ledger, TimeSeries, deprecated, time_series
from chassis_lib.params import (
    bounded,
    validate_fields,
)
from chassis_lib.progress import run_chunked
from chassis_lib.soil import Soil
from chassis_lib.units import STANDARD_GRAVITY
from chassis_lib.validation import ParameterError, require_bool, require_real
from chassis_lib.vehicles import _truck_kernel as tk
from chassis_lib.vehicles.offroad_truck.case import (
    TruckState,
    exempt_channels,
    truck_case,
    wheel_readings,
)
from chassis_lib.vehicles.offroad_truck.parameters import TruckParameters
from chassis_lib.vehicles.offroad_truck.steady import paper_efficiencies

__all__ = ["DEFAULT_CONTROLLER", "SpeedController", "TruckSimulation", "simulate"]


@dataclass(frozen=True)
class SpeedController:
    """Gains of the PID speed controller on the input torque M_I (stefanow2025 Section 2.3).

    ``M_I = max(0, k_p e + k_i int(e) dt - k_d a_f)`` with the speed error
    ``e = V_set - V`` and the measured acceleration dV/dt passed through a first-order
    filter of time constant ``filter_time``, ``a_f' = (dV/dt - a_f) / filter_time``
    (derivative on the measurement: no derivative kick; the filter keeps the
    acceleration feedback away from the fast wheel dynamics). The integral is frozen
    while M_I is held at 0 by a negative demand (anti-windup).

    The paper does not give the gains: the defaults are **assumed**, chosen for a
    well-damped settling at the default operating point (Table 1 on sand; closed loop
    ``m s^2 + c k_p s + c k_i`` with ``c ~ i_f / r``, natural frequency about 2.5 rad/s):
    the speed is within 1e-4 of the set value after about 6-9 s at the operating points
    of the tests. The acceleration feedback ``k_d`` acts as a load feed-forward: without
    it the torque overshoot after the initial speed drop can push the wheels of a soil
    with a pull peak (clayey loam, high pull) past the peak, so that they spin up and
    the truck is immobilised although a steady state exists. The final steady state does
    not depend on the gains (the integral action removes the speed error) as long as the
    run reaches it.

    Attributes
    ----------
    k_p : float
        Proportional gain [N m / (m/s)] >= 0.
    k_i : float
        Integral gain [N m / m] > 0 (needed for a zero steady speed error).
    k_d : float
        Derivative gain on the acceleration [N m / (m/s^2)] >= 0.
    filter_time : float
        Time constant of the acceleration filter [s] > 0.
    """

    k_p: float = field(default=6000.0, metadata=bounded(0.0).metadata)
    k_i: float = field(default=8000.0, metadata=bounded(0.0, low_open=True).metadata)
    k_d: float = field(default=1000.0, metadata=bounded(0.0).metadata)
    filter_time: float = field(default=0.05, metadata=bounded(0.0, low_open=True).metadata)

    def __post_init__(self) -> None:
        validate_fields(self, "controller.")


#: Slip above which a wheel whose slip still grows over the last second of a run is
#: taken as spinning up (immobilisation by slip, see :func:`simulate`).
_SPIN_UP_SLIP = 0.9

#: Assumed default gains of the speed controller (not given by the paper).
DEFAULT_CONTROLLER = SpeedController()


@dataclass(frozen=True)
class TruckSimulation(TruckState):
    """Result of :func:`simulate` (SI units; forces for the whole truck).

    The state (:class:`~.case.TruckState`) is that at the end of the run (the last step's
    torques, the end speeds); all efficiencies are 0 and ``immobilized`` is True if the
    run stopped because the vehicle speed dropped to 0 (or the soil could not carry a
    wheel). ``mode`` is ``"open_equal_speeds"`` for the slipping state held at equal
    speeds.

    Attributes
    ----------
    mode, locked, immobilized, slip_front, slip_rear, input_torque, input_speed, \
torque_front, torque_rear, omega_front, omega_rear, tractive_force, pull, \
tractive_efficiency, mechanical_efficiency, slip_efficiency, transmission_efficiency
        The state at the end of the run, as :class:`~.case.TruckState` defines it.
    speed : float
        The vehicle speed V at the end [m/s].
    end_time : float
        Time at which the run ended [s] (t_end unless immobilised).
    settled : bool
        The paper's steady-state criterion over the last second: speed change less than
        0.0005 % of the set value (evaluated on the recorded samples).
    ledger : chassis_lib.ledger.Ledger
        Work over the run [J]: ``drive`` (the input work) = ``drawbar`` +
        ``compaction`` + ``bulldozing`` + ``shear_slip`` + ``differential`` +
        ``kinetic_vehicle`` + ``kinetic_axles``.
    series : chassis_lib.ledger.TimeSeries
        The downsampled time series, indexed by time [s] (one sample every
        ``record_every`` and one at the end of the run): ``speed`` V [m/s],
        ``omega_front``, ``omega_rear`` (output-shaft speeds [rad/s]), ``input_torque``
        M_I [N m] (the torque applied over the step that starts at the sample's time),
        ``slip_front``, ``slip_rear`` (Eq. 12, not clamped: negative for a braked
        wheel) and ``locked`` (bool). The old keys ``t``, ``V``, ``M_I`` read as arrays
        with a deprecation warning.
    record_interval : float
        Interval of the recorded samples [s] (a whole number of steps).
    """

    speed: float
    end_time: float
    settled: bool
    ledger: Ledger = field(compare=False)
    series: TimeSeries = field(compare=False, repr=False)
    record_interval: float

    @property
    def energy(self) -> dict:
        """Deprecated: ``ledger.energy`` (this returns the old dict, ``input`` for
        ``drive``)."""
        deprecated("TruckSimulation.energy", "TruckSimulation.ledger.energy")
        return {"input" if k == "drive" else k: float(v) for k, v in self.ledger.energy.items()}

    @property
    def ledger_residual(self) -> float:
        """Deprecated: ``ledger.relative_residual``."""
        deprecated("TruckSimulation.ledger_residual", "TruckSimulation.ledger.relative_residual")
        return self.ledger.relative_residual


def simulate(
    soil: Soil | str,
    *,
    mu_d: float,
    torque_bias: float,
    load_ratio: float,
    drawbar_pull: float,
    bulldozing: bool = True,
    truck: TruckParameters | None = None,
    dt: float = 1e-4,
    t_end: float = 20.0,
    shear_displacement: str = "linear",
    controller: SpeedController | None = None,
    record_every: float = 0.01,
    progress: bool = True,
    bulldozing_moment: str = "printed",
    vertical_balance: str = "tractions",
    reloading: str = "rut_surface",
) -> TruckSimulation:
    """Time-stepping simulation of the truck with a PID speed controller (Section 2.3).

    Parameters
    ----------
    soil, mu_d, torque_bias, load_ratio, drawbar_pull, bulldozing, truck, \
shear_displacement, bulldozing_moment, vertical_balance, reloading
        As in :func:`steady_state`.
    dt : float
        Fixed time step [s], in (0, 0.01] (the paper's t_s = 1e-4 s).
    t_end : float
        Simulated time [s] > 0 (the paper's 20 s).
    controller : SpeedController, optional
        Gains of the speed controller; ``None`` means the assumed
        :data:`DEFAULT_CONTROLLER`.
    record_every : float
        Sampling interval of the recorded time series [s] (rounded to whole steps,
        at least one).
    progress : bool
        Show a progress bar for a run that takes more than a few seconds
        (:func:`chassis_lib.progress.run_chunked`).

    Returns
    -------
    TruckSimulation

    Raises
    ------
    ParameterError
        For an input out of range (naming it), including a ``t_end``/``dt`` whose
        number of steps overflows or whose recorded series would not fit in memory.
    RuntimeError
        If the sinkage solver fails inside the loop (naming the time and the state).
    chassis_lib.progress.SimulationInterrupted
        On Ctrl-C (or a Jupyter interrupt), within about a tenth of a second (chunks of
        0.1 s), saying how far the run got (a ``KeyboardInterrupt``).

    Notes
    -----
    State: vehicle speed V (mass m = Q/g), output-shaft speeds omega_f, omega_r, PID
    integral. Initial conditions: V = V_set, wheels rolling at zero slip, M_I = 0 (the
    paper's "same initial conditions, hence the sudden drop in speed").

    Each step (explicit in the wheel forces, semi-implicit in the shafts as
    :func:`chassis_lib.differential.step_axles`):

    1. slips from Eq. (12), clamped to the wheel model's range [-1, 1] for the wheel
       forces (a braked wheel below s = -1 gets the forces at -1: transients only);
    2. vertical equilibrium of one front wheel on virgin soil (load Q (1 - beta_lr)/2)
       and one rear wheel (load Q beta_lr/2) in the rut the front wheel leaves at this
       step (multipass, Eq. 13), warm-started from the previous step's sinkage;
    3. PID: M_I from the speed error;
    4. shafts: the differential of Eqs. (19)-(21) with the lock logic of
       ``step_axles`` (its compiled core); each shaft's resistance is ``2 M_W / i_f`` and
       its inertia ``J / i_f^2``, i.e. at the wheel axis ``J dω/dt = i_f M - 2 M_W``;
    5. vehicle, Eq. (18): ``m dV/dt = 2 F_x,f + 2 F_x,r - R_D``.

    The run stops with efficiencies 0 (``immobilized=True``, a result, not an error)
    when V drops to 0 or the soil cannot carry a wheel. A run that ends with a wheel
    spinning up (slip above 0.9 and still growing over the last second, e.g. an open
    differential without friction whose lightly loaded axle cannot take the torque
    the other one needs) is also reported as immobilised, with efficiencies 0, as
    :func:`steady_state` does, although V may still be held at the set speed.

    The scheme is explicit in the wheel forces: it is stable only for steps well below
    the time constant of the wheel-soil torque on the axle inertia (a few ms); with
    dt >= 2e-3 s the wheel speeds oscillate and the run does not settle (``settled``
    is False). The paper's dt = 1e-4 s is well inside the stable range.

    Assumptions: the reduced inertias J_f, J_r of Table 1 are taken at the **wheel axis
    of the axle, both wheels together**; the controller gains are assumed (see
    :class:`SpeedController`). The energy ledger takes every power at the step's mean
    speeds, so it closes to round-off except on steps where the shaft speeds cross
    (O(dt^2) each).
    """
    case = TransferCase(
        friction=require_real("mu_d", mu_d, low=0.0, high=1.0, high_open=True),
        torque_bias=require_real("torque_bias", torque_bias, low=0.0, high=1.0),
    )
    if truck is not None and not isinstance(truck, TruckParameters):
        raise ParameterError("truck", truck, "a TruckParameters or None")
    model = truck_case(
        soil,
        load_ratio,
        drawbar_pull,
        truck,
        wheel_readings(
            shear_displacement, bulldozing, bulldozing_moment, vertical_balance, reloading
        ),
    )
    truck = model.truck
    step = require_real("dt", dt, low=0.0, high=0.01, low_open=True, unit="s")
    duration = require_real("t_end", t_end, low=0.0, low_open=True, unit="s")
    sample = require_real("record_every", record_every, low=0.0, low_open=True, unit="s")
    show = require_bool("progress", progress)
    controller = DEFAULT_CONTROLLER if controller is None else controller
    if not isinstance(controller, SpeedController):
        raise ParameterError("controller", controller, "a SpeedController or None")
    n_steps, every, n_records = _run_size(duration, step, sample)

    wheel = model.wheel.model
    drive = case.drive
    truck_model = tk.TruckModel(
        load_front=model.load_front,
        load_rear=model.load_rear,
        mass=truck.vehicle_weight / STANDARD_GRAVITY,
        ratio=float(truck.final_drive_ratio),
        inertia_front=float(truck.front_axle_inertia),
        inertia_rear=float(truck.rear_axle_inertia),
        drawbar_pull=model.drawbar_pull,
        set_speed=float(truck.vehicle_speed),
    )
    gains = tk.Gains(controller.k_p, controller.k_i, controller.k_d, controller.filter_time)
    records = tk.new_records(n_records)
    start = tk.initial_state(wheel, truck_model, drive)
    run = {"state": start, "ledger": tk.Ledger(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)}

    def advance(first: int, stop: int) -> bool:
        state, ledger = tk.advance(
            wheel,
            truck_model,
            drive,
            gains,
            step,
            n_steps,
            every,
            run["state"],
            run["ledger"],
            records,
            stop,
        )
        run["state"], run["ledger"] = state, ledger
        return state.status == tk.RUNNING

    advance(0, 0)  # compile or load the loop first, so that the first chunk times the steps
    run_chunked(advance, n_steps, description="simulate", progress=show, chunk_seconds=0.1)
    final, ledger = run["state"], run["ledger"]
    if n_steps == 0 or (final.status == tk.RUNNING and final.step < n_steps):
        raise RuntimeError("simulate: the run ended before its last step")  # never expected
    return _simulation_result(
        model, case, truck, truck_model, step, start, final, ledger, records, every * step
    )


#: Largest number of recorded samples of one run (8 series of float64: 3.2 GB).
_MAX_RECORDS = 50_000_000
#: Largest number of steps of one run (a bound far beyond any useful run, which keeps the
#: step counter of the compiled loop away from overflow).
_MAX_STEPS = 2**53


def _run_size(duration: float, step: float, sample: float) -> tuple[int, int, int]:
    """Steps, steps per sample and samples of a run, or a ParameterError if too large."""
    ratio = duration / step
    if not math.isfinite(ratio) or ratio > _MAX_STEPS:
        raise ParameterError(
            "t_end",
            duration,
            f"at most {_MAX_STEPS:.3g} steps of dt = {step:g} s (t_end / dt = {ratio:.3g})",
        )
    n_steps = round(ratio)
    if n_steps < 1:
        raise ParameterError("t_end", duration, f"at least one step dt = {step:g} s")
    every = max(1, min(n_steps, round(sample / step)))
    n_records = n_steps // every + 2
    if n_records > _MAX_RECORDS:
        raise ParameterError(
            "t_end",
            duration,
            f"a run whose {n_records:.3g} recorded samples fit in memory (at most "
            f"{_MAX_RECORDS:.3g}: raise record_every or shorten t_end)",
        )
    return n_steps, every, n_records


#: Columns of :attr:`TruckSimulation.series` by the compiled loop's record fields (the time
#: ``t`` is the index; the others keep their names).
_SERIES_COLUMNS = {"V": "speed", "M_I": "input_torque"}
#: The old keys of the series dict, read from the new columns (deprecated): as arrays.
_OLD_SERIES = {"t": (None, "array"), **{o: (n, "array") for o, n in _SERIES_COLUMNS.items()}}


def _simulation_result(model, case, truck, truck_model, dt, start, final, ledger, records,
                       every_seconds):  # fmt: skip
    """Wrap the end of a run into a :class:`TruckSimulation`."""
    t = final.step * dt
    speed, wf, wr = final.speed, final.omega_front, final.omega_rear
    mi, mf, mr = final.input_torque, final.torque_front, final.torque_rear
    if final.status == tk.FAILED:
        raise RuntimeError(
            f"simulate: the sinkage solver failed (or the state became non-finite) at "
            f"t = {t:.6g} s (step {final.step}) with V = {speed:.9g} m/s, omega_front = "
            f"{wf:.9g} rad/s, omega_rear = {wr:.9g} rad/s, M_I = {mi:.9g} N m, sinkages "
            f"{final.sinkage_front:.6g} / {final.sinkage_rear:.6g} m, on soil "
            f"'{model.soil.name}' (mu_d {case.friction:g}, torque_bias {case.torque_bias:g}, "
            f"load_ratio {model.load_ratio:g}, drawbar_pull {model.drawbar_pull:g} N)"
        )
    series = {name: getattr(records, name)[: final.records].copy() for name in tk.Records._fields}
    series["locked"] = series["locked"] > 0.5
    energy = dict(ledger._asdict())
    energy["drive"] = energy.pop("input")
    mass, ratio = truck_model.mass, truck_model.ratio
    jf, jr = truck_model.inertia_front / ratio**2, truck_model.inertia_rear / ratio**2
    v0, wf0, wr0 = start.speed, start.omega_front, start.omega_rear
    energy["kinetic_vehicle"] = 0.5 * mass * speed * speed - 0.5 * mass * v0 * v0
    energy["kinetic_axles"] = 0.5 * (jf * wf * wf + jr * wr * wr) - 0.5 * (
        jf * wf0 * wf0 + jr * wr0 * wr0
    )
    immobilized = final.status in (tk.IMMOBILIZED, tk.OVERLOADED)
    radius = truck.wheel_radius
    slip_f = 1.0 - speed / (radius * wf / ratio) if wf > 0.0 else 1.0
    slip_r = 1.0 - speed / (radius * wr / ratio) if wr > 0.0 else 1.0
    w0 = float(input_speed(wf, wr, case=case))
    power_in = mi * w0
    power_wheels = mf * wf + mr * wr
    mode = {
        MODE_LOCKED: "locked",
        MODE_SLIPPING: "open_equal_speeds",
        MODE_OPEN: "open",
    }.get(final.mode, "front_wheel_drive" if case.torque_bias == 0.0 else "rear_wheel_drive")
    window = series["t"] >= series["t"][-1] - 1.0 - 1e-12
    speeds = series["V"][window]
    settled = (
        not immobilized
        and series["t"][-1] >= 1.0
        and float(speeds.max() - speeds.min()) < 5e-6 * truck.vehicle_speed
    )
    if not immobilized and series["t"][-1] >= 1.0:
        # A wheel spinning up (its torque demand above the peak of its torque-slip
        # curve): the slip creeps towards 1 while V may hold; no steady state exists,
        # which steady_state calls immobilisation by slip.
        for name in ("slip_front", "slip_rear"):
            history = series[name]
            if history[-1] > _SPIN_UP_SLIP and history[-1] - history[window][0] > 1e-6:
                immobilized = True
    eta_d, eta_m, eta_s, eta_t, traction = paper_efficiencies(
        drawbar_pull=model.drawbar_pull,
        speed=speed,
        input_power=power_in,
        traction_front=final.traction_front,
        traction_rear=final.traction_rear,
        slip_front=slip_f,
        slip_rear=slip_r,
        friction=0.0 if case.bypassed else case.friction,
        slipping=mode in ("open", "open_equal_speeds"),
    )
    efficiencies = (eta_d, eta_m, eta_s, eta_t)
    if immobilized or power_in <= 0.0 or traction <= 0.0 or power_wheels <= 0.0:
        efficiencies = (0.0, 0.0, 0.0, 0.0)
        if immobilized:
            mode = "immobilized"
            slip_f = slip_r = 1.0
    return TruckSimulation(
        tractive_efficiency=efficiencies[0],
        mechanical_efficiency=efficiencies[1],
        slip_efficiency=efficiencies[2],
        transmission_efficiency=efficiencies[3],
        slip_front=slip_f,
        slip_rear=slip_r,
        locked=mode == "locked",
        immobilized=immobilized,
        mode=mode,
        speed=speed,
        input_torque=mi,
        input_speed=w0,
        torque_front=mf,
        torque_rear=mr,
        omega_front=wf,
        omega_rear=wr,
        tractive_force=traction,
        pull=final.pull,
        end_time=t,
        settled=bool(settled) and not immobilized,
        ledger=Ledger(
            {"drive": energy["drive"], **{k: v for k, v in energy.items() if k != "drive"}},
            exempt=exempt_channels(model),
        ),
        series=time_series(
            {_SERIES_COLUMNS.get(k, k): v for k, v in series.items() if k != "t"},
            series["t"],
            _OLD_SERIES,
        ),
        record_interval=every_seconds,
    )
