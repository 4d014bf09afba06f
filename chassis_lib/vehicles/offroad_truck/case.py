"""One operating point of the off-road truck, validated: its soil, truck, weight split,
drawbar pull and wheel readings, with the rigid-wheel solver of both axles
(stefanow2025 Sections 2.1-2.2). Shared by the steady state (:mod:`.steady`) and the
time loop (:mod:`.simulation`), so that both check an operating point the same way.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from chassis_lib.paths import data_dir
from chassis_lib.soil import UNDISTURBED, Soil, WheelSoilContact, load_soil
from chassis_lib.soil.wheel import (
    BULLDOZING_MOMENTS,
    RELOADINGS,
    SHEAR_DISPLACEMENTS,
    VERTICAL_BALANCES,
)
from chassis_lib.soil.wheel import wheel_solver as _wheel_solver
from chassis_lib.validation import ParameterError, require_bool, require_choice, require_real
from chassis_lib.vehicles import _truck_steady as ts
from chassis_lib.vehicles.offroad_truck.parameters import TruckParameters, load_truck

__all__ = [
    "SteadyStateError",
    "TruckCase",
    "TruckState",
    "exempt_channels",
    "truck_case",
    "wheel_readings",
]


class SteadyStateError(RuntimeError):
    """The steady-state solver failed at an operating point (a defect; the message names
    the point). Not raised for a point without a steady state: that is a result."""


@dataclass(frozen=True)
class TruckState:
    """The truck's state as both solvers report it (SI units; forces for the whole truck).

    The steady state (:class:`~.steady.TruckOperatingPoint`) and the end of a time-domain
    run (:class:`~.simulation.TruckSimulation`) extend it with what only they have.

    Attributes
    ----------
    mode : str
        One of :data:`~.steady.MODES`.
    locked, immobilized : bool
        Whether the differential is locked; whether the truck is immobilised (the
        paper's immobilisation by slip or sinkage: all efficiencies are then 0).
    slip_front, slip_rear : float
        Wheel slips s_f, s_r (Eq. 12) [-]; negative for a braked (idle) axle; 1 when
        immobilised, NaN when there is no steady state (``mode`` says so).
    input_torque : float
        Transfer-case input torque M_I [N m].
    input_speed : float
        Transfer-case input speed omega_0 [rad/s]: ``(1 - beta_tb) omega_f + beta_tb
        omega_r`` (the Willis kinematics of the bias gear set,
        :func:`chassis_lib.differential.input_speed`), the driven shaft's speed for FWD
        or RWD.
    torque_front, torque_rear : float
        Output-shaft torques M_f, M_r [N m].
    omega_front, omega_rear : float
        Output-shaft speeds [rad/s] (wheel speed times the final drive ratio).
    tractive_force : float
        F_T of the axles that pull, summed over their wheels [N] (a braked axle's
        negative F_T counts as a motion resistance).
    pull : float
        Sum of F_x over the four wheels [N] (= the drawbar pull in steady state).
    tractive_efficiency : float
        eta_d = P_d / P_in = R_D V / (M_I omega_0) (Eq. 23), the true power ratio.
    mechanical_efficiency : float
        eta_m = F_x / F_T (Eq. 25) = R_D / F_T.
    slip_efficiency : float
        eta_s = 1 - s (Eq. 25) for the axles that pull (aggregated over the axles as the
        Notes of :class:`~.steady.TruckOperatingPoint` say).
    transmission_efficiency : float
        eta_t = 1 - mu_d in open mode (also while slipping at equal speeds), 1 locked
        or for FWD/RWD (Eq. 27, Section 3).
    """

    mode: str
    locked: bool
    immobilized: bool
    slip_front: float
    slip_rear: float
    input_torque: float
    input_speed: float
    torque_front: float
    torque_rear: float
    omega_front: float
    omega_rear: float
    tractive_force: float
    pull: float
    tractive_efficiency: float
    mechanical_efficiency: float
    slip_efficiency: float
    transmission_efficiency: float


class TruckCase:
    """One operating point's truck and wheels, validated (built by :func:`truck_case`)."""

    def __init__(
        self,
        soil: Soil,
        truck: TruckParameters,
        load_ratio: float,
        drawbar_pull: float,
        options: dict,
    ):
        self.soil = soil
        self.truck = truck
        self.load_ratio = load_ratio
        self.drawbar_pull = drawbar_pull
        self.bulldozing = options["bulldozing"]
        self.options = options
        self.wheel = _wheel_solver(soil, truck.wheel_radius, truck.wheel_width, **options)
        self.load_front = truck.vehicle_weight * (1.0 - load_ratio) / 2.0  # per wheel
        self.load_rear = truck.vehicle_weight * load_ratio / 2.0
        self.axles = ts.Axles(
            load_front=self.load_front,
            load_rear=self.load_rear,
            ratio=float(truck.final_drive_ratio),
            speed=float(truck.vehicle_speed),
            drawbar_pull=float(drawbar_pull),
        )
        self.key = (soil, truck, load_ratio, drawbar_pull, tuple(sorted(options.items())))

    @classmethod
    def from_key(cls, key: tuple) -> TruckCase:
        soil, truck, load_ratio, drawbar_pull, options = key
        return cls(soil, truck, load_ratio, drawbar_pull, dict(options))

    def front(self, slip: float) -> WheelSoilContact:
        contact = self.wheel.solve(self.load_front, float(slip), UNDISTURBED)
        if contact is None:  # the solver found this wheel carried: a defect if not
            raise SteadyStateError(f"steady_state: the front wheel sinks at slip {slip!r}")
        return contact

    def rear(self, slip: float, slip_front: float) -> WheelSoilContact:
        track = self.front(slip_front).track_behind
        contact = self.wheel.solve(self.load_rear, float(slip), track)
        if contact is None:
            raise SteadyStateError(f"steady_state: the rear wheel sinks at slip {slip!r}")
        return contact

    def describe(self) -> str:
        return (
            f"soil '{self.soil.name}', load_ratio {self.load_ratio:g}, drawbar_pull "
            f"{self.drawbar_pull:g} N, {self.options}"
        )


def exempt_channels(model: TruckCase) -> tuple[str, ...]:
    """The ledger channels the model's readings book below 0: bulldozing with the text's
    moment (the soil drives the wheel)."""
    return ("bulldozing",) if model.options["bulldozing_moment"] == "text" else ()


@lru_cache(maxsize=8)
def _named_soil(name: str, folder: str) -> Soil:
    """``load_soil(name)``, read once per data folder (Soil is frozen)."""
    return load_soil(name)


@lru_cache(maxsize=2)
def _table_1_truck(folder: str) -> TruckParameters:
    """``load_truck()``, read once per data folder (TruckParameters is frozen)."""
    return load_truck()


def wheel_readings(
    shear_displacement: str,
    bulldozing: bool,
    bulldozing_moment: str,
    vertical_balance: str,
    reloading: str,
) -> dict:
    """The wheel model's options, validated (naming any that is out of range)."""
    return {
        "shear_displacement": require_choice(
            "shear_displacement", shear_displacement, SHEAR_DISPLACEMENTS
        ),
        "bulldozing": require_bool("bulldozing", bulldozing),
        "bulldozing_moment": require_choice(
            "bulldozing_moment", bulldozing_moment, BULLDOZING_MOMENTS
        ),
        "vertical_balance": require_choice("vertical_balance", vertical_balance, VERTICAL_BALANCES),
        "reloading": require_choice("reloading", reloading, RELOADINGS),
    }


def truck_case(soil, load_ratio, drawbar_pull, truck, options):
    """Validate the operating point shared by the solvers; return its :class:`TruckCase`."""
    soil = _named_soil(soil, str(data_dir())) if isinstance(soil, str) else soil
    if not isinstance(soil, Soil):
        raise ParameterError("soil", soil, "a Soil or a soil name")
    load_ratio = require_real(
        "load_ratio", load_ratio, low=0.0, high=1.0, low_open=True, high_open=True
    )
    drawbar_pull = require_real("drawbar_pull", drawbar_pull, low=0.0, unit="N")
    truck = _table_1_truck(str(data_dir())) if truck is None else truck
    if not isinstance(truck, TruckParameters):
        raise ParameterError("truck", truck, "a TruckParameters (load_truck) or None")
    return TruckCase(soil, truck, load_ratio, drawbar_pull, options)
