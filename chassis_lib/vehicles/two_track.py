"""The 22-DOF two-track model of tum2016 Section 3.1 and its energy ledger.

Degrees of freedom (22): the body's longitudinal, lateral and vertical motion, roll, pitch
and yaw (6); the vertical motion of the four wheels (4); the spin of the four wheels (4);
the longitudinal and lateral tyre deflections of the relaxation-length model (8).

Model (the paper describes it in words; the equations are this implementation's, with the
readings stated):

* **Body.** The planar motion (u, v, r) and roll and pitch (p, q) follow from one kinetic
  energy, ``T = 1/2 m_u (u^2 + v^2) + 1/2 m_s [(u + r h phi + h q)^2 + (v + r h theta -
  h p)^2] + 1/2 (I_z r^2 + I_x p^2 + I_y q^2)``: the sprung mass m_s at height h rolls and
  pitches about axes through the ground ("law of conservation of angular momentum"), and
  its offset couples roll and pitch to the lateral and longitudinal accelerations.
  Lagrange's equations in the body frame give a 5x5 momentum balance, solved at each
  step, and conserve energy exactly (continuous time). Heave is a point mass (paper:
  "the body is assumed to be a point mass"). Aerodynamic drag acts on the body, lift at the
  axles.
* **Kinematic support** (anti-dive, anti-squat, anti-roll): the paper's constant roll and
  pitch axes enter as constant kinematic coefficients, the forward and outward motion of
  the contact point per bump travel (``tan(eps)`` and ``2 h_RC / s``). The tyre forces
  therefore act on the wheel travel with the generalised force ``c_x F_x + c_y F_y``
  (the "forces acting on the wheel by kinematic coherences"), and the contact point's
  velocity contains ``c dz/dt``: both halves of one mechanism, so energy is conserved.
* **Suspension:** linear springs with their static preload, asymmetric dampers (Table 1),
  the front anti-roll bar on the travel difference; kinematic toe and camber linear in the
  travel, compliance toe from the tyre forces of the previous step; steering ratio with a
  share of Ackermann per wheel. The toe and camber curves act back on the travel through
  the aligning and overturning moments.
* **Wheels:** vertical motion on a point-contact tyre spring (170 N/mm, no tension), spin
  under drive, brake, bearing and caliper-drag torques, the tyre's Fx at the effective
  rolling radius and its rolling-resistance moment My. The road enters through the
  contact-point heights of each track; its slope gives the normal force a horizontal part
  (``-Fz dz/ds``), so the drive pays for what the road puts into the suspension, and a
  road gradient is the same term.
* **Tyres:** the Magic Formula of :mod:`chassis_lib.tire` fed with the transient slips of
  :mod:`chassis_lib.tire.transient` (relaxation lengths, low-speed damping).
* **Losses** (part 1 of tum2016): tyre Eqs. (1)-(5), dampers Eq. (6), bearings Eqs.
  (7)-(10), drive shafts Eqs. (11)-(15), caliper drag Eq. (16) with Figs. 7-9, power
  steering. They are in the loop, so their secondary effects follow: a drive-shaft loss
  raises the drive torque the controller asks for, a braking application resets the
  caliper play, a heavier part adds mass.
* **Driver** (Section 3.3): speed control (feed-forward of the trace's acceleration and the
  resistances plus PI) and yaw-rate control (steady-state feed-forward plus PI), or an
  open-loop steering-wheel angle (manoeuvres). Small retardation comes from the motor,
  larger from the friction brakes (``coasting_force_limit``). At standstill the vehicle is
  held: its remaining motion is booked to the brakes.
* **Integration:** semi-implicit (symplectic) Euler at a fixed step in numba; the tyre
  deflections advance with the exponential step of the relaxation model. The default step
  comes from the convergence study in the book; a step that drives the state out of its
  physical range raises :class:`IntegrationError`.

Energy ledger: every force's power is its value at the step start times the mean velocity
over the step; the residual ``sources - losses - (change of stored energy)`` measures what
the integration loses and must stay below 0.1 % of the sources. The result follows the
contract of :mod:`chassis_lib.ledger` (``series`` indexed by time, ``ledger`` a
:class:`~chassis_lib.ledger.Ledger` with the per-interval table as ``ledger.intervals``,
``record_interval``); its migration note lists the renamed channels and attributes.

References
----------
.. [1] tum2016: "Potential of an improved energy efficiency in the chassis", Automotive
   and Engine Technology 1(1-4), 15-25, 2016, Section 3.1 and Table 1.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from pathlib import Path

import numpy as np
import pandas as pd

from chassis_lib.ledger import (
    RENAMED,
    Ledger,
    SecondLawError,
    TimeSeries,
    deprecated,
    time_series,
)
from chassis_lib.losses.bearing import WheelBearing, load_bearing
from chassis_lib.losses.brake import (
    CaliperDrag,
    apply_brake,
    initial_state,
    load_brake,
)
from chassis_lib.losses.damper import Damper, load_damper
from chassis_lib.losses.driveshaft import DriveShaft, load_drive_shaft
from chassis_lib.losses.steering import PowerSteering, load_power_steering
from chassis_lib.params import (
    ParameterTable,
    bounded,
    build,
    read_section,
    validate_fields,
)
from chassis_lib.paths import data_dir
from chassis_lib.progress import run_chunked
from chassis_lib.road.cycles import DriveCycle
from chassis_lib.road.iso8608 import RoadProfile
from chassis_lib.road.lateral import CurveSequence, lateral_profile, load_lateral_profiles
from chassis_lib.tire.magic_formula import (
    MagicFormulaTyre,
    effective_rolling_radius,
    load_tyre,
    steady_state,
)
from chassis_lib.tire.mf_coefficients import MFCoefficients
from chassis_lib.tire.scaling import VISIO_M_TIR
from chassis_lib.units import STANDARD_GRAVITY
from chassis_lib.validation import (
    ParameterError,
    require_bool,
    require_choice,
    require_finite_array,
    require_real,
)
from chassis_lib.vehicles import _two_track_kernel as K
from chassis_lib.vehicles.powertrain import FIXED, PT_LIMITED, Powertrain, load_powertrain

__all__ = [
    "CHANNELS",
    "LOSS_CHANNELS",
    "POWERTRAIN_CHANNELS",
    "RECOVERED_CHANNELS",
    "REGENERATION_MODES",
    "SOURCE_CHANNELS",
    "VEHICLES",
    "ChassisParameters",
    "DriverGains",
    "IntegrationError",
    "SimulationResult",
    "TwoTrackVehicle",
    "VehicleParameters",
    "load_main_parameters",
    "load_vehicle",
    "simulate",
    "simulate_manoeuvre",
]

#: Vehicles with parameter files in ``data/``: name -> (Table 1 file, the rest), relative
#: to ``data/``.
VEHICLES = {"visio_m": (Path("tum2016") / "visio_m.toml", Path("tum2016") / "two_track.toml")}

#: Default integration step [s]: the convergence study of the book (notebook
#: tum2016/two_track_convergence) shows the ledger converged at it.
DEFAULT_STEP = 1e-3

#: Largest step accepted [s]; larger steps are refused before the run.
MAX_STEP = 0.05

#: Energy the vehicle receives, per ledger channel [J]: the outputs of the differential
#: (net of the motor's recuperation), the steering work of the driver and of the compliance,
#: the power-steering supply.
SOURCE_CHANNELS = ("drive", "steering_input", "steering_supply")

#: Energy taken out as electricity [J]: the share of the damper work a recuperating damper
#: recovers (it is inside the ``dampers`` loss, not a further source). All channel names
#: are those of :data:`chassis_lib.ledger.REGISTRY`.
RECOVERED_CHANNELS = ("damper_recovered",)

#: Energy dissipated, per ledger channel [J] (the chassis of tum2016, then aerodynamics and
#: the friction brakes, which are outside it).
LOSS_CHANNELS = (
    "rolling_resistance",
    "tire_lateral_slip",
    "tire_longitudinal_slip",
    "tire_camber",
    "tire_toe",
    "dampers",
    "bearings",
    "drive_shafts",
    "brake_drag",
    "power_steering",
    "aerodynamic_drag",
    "brakes",
)

#: The chassis losses of tum2016 Fig. 12 (everything but aerodynamics and the brakes).
CHASSIS_CHANNELS = LOSS_CHANNELS[:10]

#: The powertrain upstream of the differential outputs [J]: the energy drawn from the
#: battery (net of what recuperation puts back) and the losses of the gearbox, the machine
#: with its inverter, and the battery itself; ``battery = drive + the three losses``.
POWERTRAIN_CHANNELS = ("battery", "gearbox", "machine", "battery_internal")

#: Every ledger channel, in the kernel's order: the mechanical ledger, the stored energies,
#: then the powertrain.
CHANNELS = (
    SOURCE_CHANNELS + RECOVERED_CHANNELS + LOSS_CHANNELS + ("kinetic", "potential")
    + POWERTRAIN_CHANNELS
)  # fmt: skip

#: How the motor recuperates: within its envelope and the rear axle's share of the ideal
#: braking distribution (``"powertrain"``, the default), or up to the fixed
#: ``coasting_force_limit`` of the first version (``"fixed"``, for the gap attribution).
REGENERATION_MODES = {"powertrain": PT_LIMITED, "fixed": FIXED}

_RECORD = ("time", "distance", "u", "v", "yaw_rate", "ax", "ay", "steering_wheel_angle",
           "roll", "pitch", "heave", "speed_reference", "lateral_reference", "drive_torque",
           "brake_pressure_fl", "x", "y", "yaw")  # fmt: skip
_WHEEL_RECORD = ("fz", "fx", "fy", "kappa", "alpha", "travel", "omega", "steer", "inclination")
WHEELS = ("fl", "fr", "rl", "rr")


class IntegrationError(RuntimeError):
    """The fixed-step integration left the physical range (a step too large, or a
    parameter set without a stable motion); the message says where."""


@dataclass(frozen=True)
class VehicleParameters:
    """Main parameters of the two-track model (tum2016 Table 1, SI units).

    Attributes
    ----------
    mass : float
        Vehicle mass m [kg].
    yaw_inertia : float
        Moment of inertia about the vertical axis I_z [kg m^2].
    cog_to_front_axle : float
        Horizontal distance x_SP of the centre of gravity behind the front axle [m].
    cog_height : float
        Height z_SP of the centre of gravity above the ground [m].
    wheelbase : float
        Wheel base l [m].
    track_front, track_rear : float
        Track widths s_F, s_R [m].
    spring_rate_front, spring_rate_rear : float
        Spring rates at the wheel c_sF, c_sR [N/m].
    anti_roll_bar_rate_front : float
        Front anti-roll-bar rate c_arbF on the difference of the wheel travels [N/m].
    drag_coefficient : float
        Aerodynamic drag coefficient c_x [-].
    frontal_area : float
        Frontal area A_front [m^2].
    table : ParameterTable
        The entries the set was loaded from, with their sources (not compared).
    """

    mass: float = bounded(0.0, low_open=True, unit="kg")
    yaw_inertia: float = bounded(0.0, low_open=True, unit="kg*m^2")
    cog_to_front_axle: float = bounded(0.0, low_open=True, unit="m")
    cog_height: float = bounded(0.0, low_open=True, unit="m")
    wheelbase: float = bounded(0.0, low_open=True, unit="m")
    track_front: float = bounded(0.0, low_open=True, unit="m")
    track_rear: float = bounded(0.0, low_open=True, unit="m")
    spring_rate_front: float = bounded(0.0, low_open=True, unit="N/m")
    spring_rate_rear: float = bounded(0.0, low_open=True, unit="N/m")
    anti_roll_bar_rate_front: float = bounded(0.0, unit="N/m")
    drag_coefficient: float = bounded(0.0, low_open=True)
    frontal_area: float = bounded(0.0, low_open=True, unit="m^2")
    table: ParameterTable | None = field(default=None, compare=False, repr=False)

    def __post_init__(self) -> None:
        validate_fields(self, "vehicle.")
        if not self.cog_to_front_axle < self.wheelbase:
            raise ParameterError(
                "vehicle.cog_to_front_axle",
                self.cog_to_front_axle,
                f"a centre of gravity between the axles, (0, {self.wheelbase:g}) m",
            )

    @property
    def weight(self) -> float:
        """Vehicle weight m g [N]."""
        return self.mass * STANDARD_GRAVITY

    @property
    def front_axle_load(self) -> float:
        """Static load on the front axle, m g (l - x_SP) / l [N] (moments about the rear
        contact line)."""
        return self.weight * (self.wheelbase - self.cog_to_front_axle) / self.wheelbase

    @property
    def rear_axle_load(self) -> float:
        """Static load on the rear axle, m g x_SP / l [N]."""
        return self.weight * self.cog_to_front_axle / self.wheelbase

    @property
    def drag_area(self) -> float:
        """c_x A_front [m^2]: the drag force is 0.5 rho c_x A v^2."""
        return self.drag_coefficient * self.frontal_area


def load_main_parameters(name: str = "visio_m", *, path: Path | None = None) -> VehicleParameters:
    """Load a vehicle's main parameters (tum2016 Table 1 for ``"visio_m"``).

    Parameters
    ----------
    name : str
        A key of :data:`VEHICLES`.
    path : pathlib.Path, optional
        Another TOML file in the format of ``data/tum2016/visio_m.toml``.

    Raises
    ------
    ParameterError
        If the name is unknown, or an entry of the file is malformed, missing or out of
        range (the message names it).
    """
    require_choice("name", name, VEHICLES)
    file = path if path is not None else data_dir() / VEHICLES[name][0]
    table = read_section(file)
    return build(VehicleParameters, table.si_values(), f"{file.name}:[values]", table=table)


_DEG = math.pi / 180.0


@dataclass(frozen=True)
class ChassisParameters:
    """Parameters of the two-track model that Table 1 lacks (all ``assumed``, SI units).

    See ``data/tum2016/two_track.toml`` for each value's description and reason. Angles
    [rad], gradients [rad/m], compliances [rad/N]; camber top-outboard positive, toe-in
    positive.
    """

    unsprung_mass_front: float = bounded(1.0, 200.0, unit="kg")
    unsprung_mass_rear: float = bounded(1.0, 200.0, unit="kg")
    roll_inertia: float = bounded(1.0, 1e4, unit="kg*m^2")
    pitch_inertia: float = bounded(1.0, 1e4, unit="kg*m^2")
    wheel_inertia: float = bounded(0.01, 20.0, unit="kg*m^2")
    drive_shaft_mass: float = bounded(0.0, 50.0, unit="kg")
    roll_centre_height_front: float = bounded(-0.3, 0.5, unit="m")
    roll_centre_height_rear: float = bounded(-0.3, 0.5, unit="m")
    anti_dive_front: float = bounded(-1.0, 1.0)
    anti_squat_rear: float = bounded(-1.0, 1.0)
    static_toe_front: float = bounded(-5 * _DEG, 5 * _DEG, unit="rad")
    static_toe_rear: float = bounded(-5 * _DEG, 5 * _DEG, unit="rad")
    static_camber_front: float = bounded(-10 * _DEG, 10 * _DEG, unit="rad")
    static_camber_rear: float = bounded(-10 * _DEG, 10 * _DEG, unit="rad")
    toe_gradient_front: float = bounded(-2.0, 2.0, unit="rad/m")
    toe_gradient_rear: float = bounded(-2.0, 2.0, unit="rad/m")
    camber_gradient_front: float = bounded(-5.0, 5.0, unit="rad/m")
    camber_gradient_rear: float = bounded(-5.0, 5.0, unit="rad/m")
    compliance_toe_lateral_front: float = bounded(-1e-4, 1e-4, unit="rad/N")
    compliance_toe_lateral_rear: float = bounded(-1e-4, 1e-4, unit="rad/N")
    compliance_toe_longitudinal: float = bounded(-1e-4, 1e-4, unit="rad/N")
    steering_ratio: float = bounded(1.0, 50.0)
    ackermann_share: float = bounded(0.0, 1.5)
    lift_coefficient_front: float = bounded(-2.0, 2.0)
    lift_coefficient_rear: float = bounded(-2.0, 2.0)
    air_density: float = bounded(0.5, 2.0, unit="kg/m^3")
    brake_balance_front: float = bounded(0.0, 1.0)
    coasting_force_limit: float = bounded(0.0, 1e4, unit="N")
    top_speed: float = bounded(1.0, 150.0, unit="m/s")
    low_speed_damping: float = bounded(0.0, 1e5, unit="N*s/m")
    brake_torque_smoothing: float = bounded(1e-3, 10.0, unit="rad/s")
    standstill_brake_pressure: float = bounded(0.0, 300e5, unit="Pa")
    table: ParameterTable | None = field(default=None, compare=False, repr=False)

    def __post_init__(self) -> None:
        validate_fields(self, "chassis.")


@dataclass(frozen=True)
class TwoTrackVehicle:
    """Everything the two-track model needs: Table 1, the assumed rest, tyre and losses.

    Build it with :func:`load_vehicle`; vary it with :meth:`with_changes` (the Fig. 13
    potentials and the sensitivity studies). The sub-models are those of part 1
    (:mod:`chassis_lib.losses`, :mod:`chassis_lib.tire`), loaded from their files.

    Attributes
    ----------
    main : VehicleParameters
        Table 1.
    chassis : ChassisParameters
        The assumed parameters.
    tyre : MagicFormulaTyre
        The tyre on all four wheels.
    damper, bearing, drive_shaft, brake, steering
        The loss sub-models.
    powertrain : Powertrain
        Motor, inverter, gearbox and battery upstream of the differential outputs.
    driver : DriverGains
        The gains of the driver that follows the traces (assumed).
    regeneration : str
        A key of :data:`REGENERATION_MODES`.
    extra_mass : float
        Mass added to the body by a variant [kg] (e.g. +10 kg for damper recuperation).
    damper_recuperation : float
        Share of the damper energy recovered [-] (0: a conventional damper).
    drive_shaft_loss_scale : float
        Factor on the drive-shaft joint losses [-] (0.7: "+30 % efficiency").
    brake_drag : bool
        ``False`` removes the caliper drag (the play enlarged, Section 3.4.5).
    name : str
        Label of the variant.
    """

    main: VehicleParameters
    chassis: ChassisParameters
    tyre: MagicFormulaTyre = field(repr=False)
    damper: Damper
    bearing: WheelBearing
    drive_shaft: DriveShaft = field(repr=False)
    brake: CaliperDrag = field(repr=False)
    steering: PowerSteering = field(repr=False)
    powertrain: Powertrain = field(repr=False)
    driver: DriverGains = field(repr=False)
    regeneration: str = "powertrain"
    extra_mass: float = 0.0
    damper_recuperation: float = 0.0
    drive_shaft_loss_scale: float = 1.0
    brake_drag: bool = True
    name: str = "visio_m"

    def __post_init__(self) -> None:
        require_real("extra_mass", self.extra_mass, low=-100.0, high=500.0, unit="kg")
        require_real("damper_recuperation", self.damper_recuperation, low=0.0, high=1.0)
        require_real("drive_shaft_loss_scale", self.drive_shaft_loss_scale, low=0.0, high=2.0)
        require_choice("regeneration", self.regeneration, REGENERATION_MODES)
        require_bool("brake_drag", self.brake_drag)

    @property
    def mass(self) -> float:
        """Total mass [kg]: Table 1 plus :attr:`extra_mass`."""
        return self.main.mass + self.extra_mass

    def with_changes(self, **changes: object) -> TwoTrackVehicle:
        """A copy with some attributes replaced (``dataclasses.replace``, validated)."""
        return replace(self, **changes)

    def with_chassis(self, **changes: float) -> TwoTrackVehicle:
        """A copy with some assumed chassis parameters replaced (SI, validated), e.g.
        ``with_chassis(toe_gradient_front=0.0)``.

        Raises
        ------
        ParameterError
            For an unknown name or a value out of its range.
        """
        known = {f.name for f in fields(ChassisParameters)} - {"table"}
        for name in changes:
            if name not in known:
                raise ParameterError(name, changes[name], "a field of ChassisParameters")
        return replace(self, chassis=replace(self.chassis, **changes))


@dataclass(frozen=True)
class DriverGains:
    """Gains of the driver that follows the speed and yaw-rate traces (tum2016 Section 3.3;
    all ``assumed``, ``[driver]`` of ``data/tum2016/two_track.toml``, SI units).

    The drive force asks ``m (speed_gain e_v + speed_integral_gain integral(e_v))`` on top
    of the feed-forward of the cycle's acceleration and the guessed resistances; the
    road-wheel steer angle is the single-track feed-forward plus ``yaw_rate_gain e_r +
    yaw_rate_integral_gain integral(e_r)``, times the steering ratio, clipped at
    ``max_steering_wheel_angle``.
    """

    speed_gain: float = bounded(0.0, 100.0, low_open=True, unit="1/s")
    speed_integral_gain: float = bounded(0.0, 100.0, unit="1/s^2")
    yaw_rate_gain: float = bounded(0.0, 10.0, unit="s")
    yaw_rate_integral_gain: float = bounded(0.0, 100.0)
    max_steering_wheel_angle: float = bounded(0.0, 4.0 * math.pi, low_open=True, unit="rad")
    table: ParameterTable | None = field(default=None, repr=False, compare=False)

    def __post_init__(self) -> None:
        validate_fields(self, "driver.")


def load_driver_gains(path: Path | None = None) -> DriverGains:
    """The driver's gains from ``[driver]`` of ``data/tum2016/two_track.toml`` (or ``path``).

    Raises
    ------
    ParameterError
        If an entry is malformed, missing or out of range (the message names it).
    """
    file = path if path is not None else data_dir() / VEHICLES["visio_m"][1]
    table = read_section(file, "driver")
    return build(DriverGains, table.si_values(), f"{file.name}:[driver]", table=table)


def load_vehicle(name: str = "visio_m") -> TwoTrackVehicle:
    """Load the two-track vehicle ``name`` (Table 1, the assumed parameters, the tyre and the
    loss sub-models of tum2016 for ``"visio_m"``).

    Raises
    ------
    ParameterError
        If the name is unknown or a parameter file is malformed (the message names it).
    """
    require_choice("name", name, VEHICLES)
    file = data_dir() / VEHICLES[name][1]
    table = read_section(file)
    chassis = build(ChassisParameters, table.si_values(), f"{file.name}:[values]", table=table)
    return TwoTrackVehicle(
        main=load_main_parameters(name),
        chassis=chassis,
        tyre=load_tyre(data_dir() / VISIO_M_TIR),
        damper=load_damper(),
        bearing=load_bearing(),
        drive_shaft=load_drive_shaft(),
        brake=load_brake(),
        steering=load_power_steering(),
        powertrain=load_powertrain(),
        driver=load_driver_gains(file),
        name=name,
    )


# --- packing the arrays of the compiled loop ------------------------------------------------


@dataclass(frozen=True)
class _Packed:
    scalars: K.KernelParameters
    wheels: K.WheelParameters
    tyre: MFCoefficients
    bearing: np.ndarray
    tripod: np.ndarray
    ball: np.ndarray
    shaft: np.ndarray
    brake: np.ndarray
    disc: np.ndarray
    eps: np.ndarray
    pt: object


def _tyre_static(vehicle: TwoTrackVehicle, load: float) -> tuple[float, float, float]:
    """Effective rolling radius [m], cornering and slip stiffness at ``load`` [N]."""
    c = vehicle.tyre.coefficients
    p = vehicle.tyre.inflation_pressure
    v = vehicle.tyre.nominal_speed
    radius = effective_rolling_radius(c, load, 0.0, v, p, True)[0]
    out = steady_state(c, load, 0.0, 0.0, 0.0, v, p, False, True)
    return radius, out[9], out[10]


def _pack(vehicle: TwoTrackVehicle, *, losses: bool, mode: int, dt_in: float, n_in: int,
          road_dx: float, road_n: int) -> _Packed:  # fmt: skip
    main, ch = vehicle.main, vehicle.chassis
    tyre = vehicle.tyre
    kt = tyre.parameters["VERTICAL_STIFFNESS"]
    r0 = tyre.unloaded_radius
    m = vehicle.mass
    mu = np.array([ch.unsprung_mass_front] * 2 + [ch.unsprung_mass_rear] * 2)
    m_s = m - mu.sum()
    a = main.cog_to_front_axle
    b = main.wheelbase - a
    # static loads: the sprung mass's centre of gravity where it puts the whole vehicle's
    # at x_SP (Table 1), so that the axle loads are those of Table 1's statics
    l = main.wheelbase  # noqa: E741 - the paper's symbol
    a_s = (m * a - 2.0 * ch.unsprung_mass_rear * l) / m_s
    f0 = np.array([m_s * STANDARD_GRAVITY * (l - a_s) / l / 2] * 2
                  + [m_s * STANDARD_GRAVITY * a_s / l / 2] * 2)  # fmt: skip
    fz0 = f0 + mu * STANDARD_GRAVITY
    zw0 = r0 - fz0 / kt
    h_s = (m * main.cog_height - float(np.sum(mu * zw0))) / m_s
    wheels = {name: np.zeros(4) for name in K.WheelParameters._fields}
    front = np.array([True, True, False, False])
    side = np.array([1.0, -1.0, 1.0, -1.0])
    track = np.where(front, main.track_front, main.track_rear)
    h_rc = np.where(front, ch.roll_centre_height_front, ch.roll_centre_height_rear)
    wheels["x"][:] = np.where(front, a, -b)
    wheels["y"][:] = side * track / 2
    wheels["side"][:] = side
    wheels["mass"][:] = mu
    wheels["k"][:] = np.where(front, main.spring_rate_front, main.spring_rate_rear)
    wheels["comp"][:] = vehicle.damper.compression_rate
    wheels["reb"][:] = vehicle.damper.rebound_rate
    wheels["cx"][:] = np.where(front, ch.anti_dive_front, -ch.anti_squat_rear)
    wheels["cy"][:] = side * 2.0 * h_rc / track
    wheels["toe0"][:] = np.where(front, ch.static_toe_front, ch.static_toe_rear)
    wheels["camber0"][:] = np.where(front, ch.static_camber_front, ch.static_camber_rear)
    wheels["toe_grad"][:] = np.where(front, ch.toe_gradient_front, ch.toe_gradient_rear)
    wheels["camber_grad"][:] = np.where(front, ch.camber_gradient_front, ch.camber_gradient_rear)
    # compliance toe-in per outboard lateral force (understeer: toe-out of the outer front)
    # toe-in = c Fy_outboard: an inboard force toes the outer front wheel out and the outer
    # rear wheel in when the data's (understeering) compliances are positive
    wheels["ctoe_fy"][:] = np.where(
        front, ch.compliance_toe_lateral_front, -ch.compliance_toe_lateral_rear
    )
    wheels["ctoe_fx"][:] = ch.compliance_toe_longitudinal
    wheels["brake_share"][:] = np.where(
        front, ch.brake_balance_front / 2, (1.0 - ch.brake_balance_front) / 2
    )
    wheels["driven"][:] = np.where(front, 0.0, 1.0)  # the Visio.M is rear-wheel driven
    wheels["f0"][:] = f0
    wheels["zw0"][:] = zw0
    stiff = [_tyre_static(vehicle, load) for load in fz0]
    wheels["radius"][:] = [s[0] for s in stiff]
    wheels["j"][:] = ch.wheel_inertia
    kya_f = stiff[0][1]
    kya_r = stiff[2][1]
    # steady-state understeer of the linear single-track model, for the feed-forward
    k_ff = m / l * (b / (2 * abs(kya_f)) - a / (2 * abs(kya_r)))
    scalars: dict[str, float] = {}
    scalars["mass"] = m
    scalars["sprung"] = m_s
    scalars["iz"] = main.yaw_inertia
    scalars["ix"] = ch.roll_inertia
    scalars["iy"] = ch.pitch_inertia
    scalars["hs"] = h_s
    scalars["carb"] = main.anti_roll_bar_rate_front
    scalars["rho"] = ch.air_density
    scalars["drag_area"] = main.drag_area
    scalars["lift_f"] = ch.lift_coefficient_front * main.frontal_area
    scalars["lift_r"] = ch.lift_coefficient_rear * main.frontal_area
    scalars["ratio"] = ch.steering_ratio
    scalars["ack"] = ch.ackermann_share
    scalars["track_f"] = main.track_front
    scalars["wheelbase"] = l
    scalars["kt"] = kt
    scalars["r0"] = r0
    scalars["pressure"] = tyre.inflation_pressure
    scalars["kvlow"] = ch.low_speed_damping
    scalars["vxlow"] = tyre.parameters["VXLOW"]
    scalars["omega_b"] = ch.brake_torque_smoothing
    scalars["f_coast"] = ch.coasting_force_limit
    scalars["brake_gain"] = 2.0 * vehicle.brake.torque_per_force * vehicle.brake.piston_area
    driver = vehicle.driver  # the speed gains are per unit mass in the file
    scalars["kp_v"] = driver.speed_gain * m
    scalars["ki_v"] = driver.speed_integral_gain * m
    scalars["kp_r"] = driver.yaw_rate_gain
    scalars["ki_r"] = driver.yaw_rate_integral_gain
    scalars["k_ff"] = k_ff
    scalars["max_sw"] = driver.max_steering_wheel_angle
    scalars["ds_loss_scale"] = vehicle.drive_shaft_loss_scale
    scalars["brake_drag_on"] = 1.0 if vehicle.brake_drag else 0.0
    scalars["damper_recup"] = vehicle.damper_recuperation
    scalars["losses"] = 1.0 if losses else 0.0
    scalars["mode"] = float(mode)
    scalars["dt_in"] = dt_in
    scalars["n_in"] = float(n_in)
    scalars["road_dx"] = road_dx
    scalars["road_n"] = float(road_n)
    scalars["roll_guess"] = tyre.parameters["QSY1"] * m * STANDARD_GRAVITY
    scalars["eps_on"] = vehicle.steering.enabled
    # the sprung mass's weight acts (a_s - a) ahead of the reference point: the pitch moment
    # that the static spring preloads balance
    scalars["pitch0"] = float(np.sum(wheels["x"] * f0))
    scalars["hold_pressure"] = ch.standstill_brake_pressure
    pt = vehicle.powertrain.as_core(
        mode=REGENERATION_MODES[vehicle.regeneration],
        rear_share=a / l,
        height_ratio=main.cog_height / l,
        fixed_force=ch.coasting_force_limit,
    )
    brake = vehicle.brake
    disc = np.array(
        [brake.effective_radius, brake.caliper_angle, brake.pad_arc, brake.torsional_stiffness,
         brake.disc_runout, brake.thickness_variation]
    )  # fmt: skip
    shaft = vehicle.drive_shaft
    return _Packed(
        scalars=K.KernelParameters(**{name: float(v) for name, v in scalars.items()}),
        wheels=K.WheelParameters(**wheels),
        tyre=tyre.coefficients,
        bearing=vehicle.bearing.as_array(),
        tripod=shaft.joint_parameters("tripod"),
        ball=shaft.joint_parameters("ball"),
        shaft=np.array([shaft.offset_x, shaft.offset_y, shaft.offset_z]),
        brake=brake.as_core(),
        disc=disc,
        eps=vehicle.steering.as_array(),
        pt=pt,
    )


# --- simulation -----------------------------------------------------------------------------


#: The old names of this model's renamed channels (:data:`chassis_lib.ledger.RENAMED`).
_OLD_NAMES = {new: old for old, new in RENAMED.items() if old in ("tire_rolling", "aerodynamics",
                                                                   "steering")}  # fmt: skip


@dataclass(frozen=True, eq=False)
class _IntervalLedger(Ledger):
    """The :class:`~chassis_lib.ledger.Ledger` of a run, which still reads as the
    per-interval DataFrame that ``SimulationResult.ledger`` was (deprecated: use
    ``ledger.intervals``)."""

    def __getitem__(self, key):
        deprecated("SimulationResult.ledger[...]", "SimulationResult.ledger.intervals[...]")
        if isinstance(key, str):
            return self.intervals[RENAMED.get(key, key)]
        if isinstance(key, list):
            return self.intervals[[RENAMED.get(k, k) for k in key]]
        return self.intervals[key]

    def __getattr__(self, name: str):
        if name.startswith("_"):
            raise AttributeError(name)
        table = self.__dict__.get("intervals")
        if table is None or not hasattr(table, name):
            raise AttributeError(name)
        deprecated(f"SimulationResult.ledger.{name}", f"SimulationResult.ledger.intervals.{name}")
        return getattr(table, name)


def _run_ledger(table: pd.DataFrame, initial_stored: tuple[float, float]) -> _IntervalLedger:
    """The ledger of a run from its per-interval table: the flows summed, the change of the
    stored energies from the start, the powertrain channels summed."""
    total = table[list(SOURCE_CHANNELS + RECOVERED_CHANNELS + LOSS_CHANNELS)].sum()
    total["kinetic"] = table["kinetic"].iloc[-1] - initial_stored[0]
    total["potential"] = table["potential"].iloc[-1] - initial_stored[1]
    for channel in POWERTRAIN_CHANNELS:
        total[channel] = table[channel].sum()
    return _IntervalLedger(total, intervals=table)


@dataclass(frozen=True, eq=False)
class SimulationResult:
    """Time series and energy ledger of one run (the contract of :mod:`chassis_lib.ledger`).

    Attributes
    ----------
    series : chassis_lib.ledger.TimeSeries
        Indexed by time [s]: means over each record interval of the body signals (SI: m,
        m/s, rad, rad/s, m/s^2, N m, Pa) and, as ``<signal>_<wheel>``, of the wheel
        signals (``fz``, ``fx``, ``fy`` [N], ``kappa``, ``alpha`` [rad], ``travel`` [m],
        ``omega`` [rad/s], ``steer`` [rad], ``inclination`` [rad]); plus ``road_type`` or
        ``phase`` when the input had them.
    ledger : chassis_lib.ledger.Ledger
        Energy over the run [J] of each source, recovered, loss and powertrain channel
        and the change of the stored ``kinetic`` and ``potential`` energy; its
        ``intervals`` table holds the energy per record interval of each channel and the
        stored energies at the interval's end.
    record_interval : float
        Interval of the recorded rows [s] (a whole number of steps).
    initial_stored : tuple of float
        Kinetic and potential energy at the start [J].
    vehicle : TwoTrackVehicle
    dt : float
        Step [s].
    losses : bool
        Whether the loss models were on.
    elevation_energy : float
        Potential energy of the route's rise, ``m g (h_end - h_start)`` [J] (0 for a level
        route or a manoeuvre).
    """

    series: TimeSeries
    ledger: Ledger
    record_interval: float
    initial_stored: tuple[float, float]
    vehicle: TwoTrackVehicle
    dt: float
    losses: bool
    elevation_energy: float = 0.0

    @property
    def energy(self) -> pd.Series:
        """Deprecated: ``ledger.energy`` (this returns it under the old channel names)."""
        deprecated("SimulationResult.energy", "SimulationResult.ledger.energy")
        return self.ledger.energy.rename(_OLD_NAMES)

    @property
    def residual(self) -> float:
        """Deprecated: ``ledger.residual``."""
        deprecated("SimulationResult.residual", "SimulationResult.ledger.residual")
        return self.ledger.residual

    @property
    def relative_residual(self) -> float:
        """Deprecated: ``ledger.relative_residual``."""
        deprecated(
            "SimulationResult.relative_residual", "SimulationResult.ledger.relative_residual"
        )
        return self.ledger.relative_residual

    @property
    def chassis_losses(self) -> pd.Series:
        """The chassis channels of tum2016 Fig. 12 over the run [J] (damper energy net of
        what a recuperating damper recovers)."""
        energy = self.ledger.energy
        e = energy[list(CHASSIS_CHANNELS)].copy()
        e["dampers"] -= energy["damper_recovered"]
        return e

    @property
    def consumption(self) -> float:
        """Energy the vehicle takes at the outputs of the differential [J], net of the
        motor's recuperation, less recovered damper energy, with the potential energy of
        the route's elevation subtracted ("the resulting additional potential energy, due to
        increasing elevation of the road is subtracted in the interpretation", tum2016
        Section 3.3)."""
        e = self.ledger.energy
        supplied = e["drive"] - e["damper_recovered"] + e["steering_supply"]
        return float(supplied - self.elevation_energy)

    @property
    def battery_consumption(self) -> float:
        """Energy drawn from the battery [J], net of recuperation, with the recovered damper
        energy and the power-steering supply on the battery too and the route's potential
        energy subtracted: the consumption on the paper's base (its "vehicle energy
        consumption" includes the drivetrain, Section 1.2)."""
        return battery_consumption(self.ledger.energy, self.elevation_energy)

    @property
    def distance(self) -> float:
        """Distance driven [m]."""
        return float(self.series["distance"].iloc[-1] - self.series["distance"].iloc[0])


def battery_consumption(energy: pd.Series, elevation_energy: float = 0.0) -> float:
    """Consumption at the battery [J] from a run's energies (``SimulationResult.ledger.energy``):
    ``battery - damper_recovered + steering_supply - elevation_energy``."""
    supplied = energy["battery"] - energy["damper_recovered"] + energy["steering_supply"]
    return float(supplied - elevation_energy)


#: Largest |relative residual| of the ledger a run may return; beyond it the integration
#: has gone wrong (a step near the stability limit) and the run raises.
LEDGER_TOLERANCE = 1e-2


def _checked(result: SimulationResult) -> SimulationResult:
    residual = result.ledger.relative_residual
    if not abs(residual) <= LEDGER_TOLERANCE:
        raise IntegrationError(
            f"the energy ledger does not close with dt = {result.dt:g} s: the residual is "
            f"{100 * residual:.3g} % of the sources (allowed {100 * LEDGER_TOLERANCE:g} %); "
            f"use a smaller step (the book's study converges at {DEFAULT_STEP:g} s)"
        )
    return result


def _check_step(dt: float | None) -> float:
    if dt is None:
        return DEFAULT_STEP
    return require_real("dt", dt, low=1e-5, high=MAX_STEP, unit="s")


def _road_arrays(road: RoadProfile | None, length: float, dx: float,
                 elevation: tuple[np.ndarray, np.ndarray] | None):  # fmt: skip
    """Left and right track heights on a grid 0..length [m] (the road wraps beyond)."""
    n = math.ceil(length / dx) + 2
    s = np.arange(n) * dx
    if road is None:
        left = np.zeros(n)
        right = np.zeros(n)
    else:
        left, right = road.elevation(s)
    if elevation is not None:
        rise = np.interp(s, elevation[0], elevation[1])
        left = left + rise
        right = right + rise
    return np.ascontiguousarray(left, dtype=float), np.ascontiguousarray(right, dtype=float)


def _run(vehicle: TwoTrackVehicle, *, time_in: np.ndarray, v_ref: np.ndarray,
         a_ref: np.ndarray, lat_ref: np.ndarray, mode: int, road: RoadProfile | None,
         elevation, dt: float, losses: bool, record_interval: float, initial_speed: float,
         length: float, progress: bool, description: str) -> tuple:  # fmt: skip
    dt_in = float(time_in[1] - time_in[0])
    if not np.allclose(np.diff(time_in), dt_in, rtol=1e-9, atol=1e-12):
        raise ParameterError("time", "non-uniform", "a uniform input grid")
    record_every = max(1, round(record_interval / dt))
    duration = float(time_in[-1] - time_in[0])
    n_steps = round(duration / dt)
    rows = n_steps // record_every
    if rows < 1:
        raise ParameterError("record_interval", record_interval, f"<= the duration {duration} s")
    n_steps = rows * record_every
    road_dx = road.dx if road is not None else 0.05
    start = vehicle.main.wheelbase + 2.0  # the rear wheels start on the road, not before it
    if elevation is not None:  # the route's distance 0 is where the vehicle starts
        elevation = (elevation[0] + start, elevation[1])
    left, right = _road_arrays(road, start + length + 10.0, road_dx, elevation)
    pk = _pack(vehicle, losses=losses, mode=mode, dt_in=dt_in, n_in=time_in.size,
               road_dx=road_dx, road_n=left.size)  # fmt: skip
    b = np.zeros(K.B_SIZE)
    b[K.B_DIST] = start
    b[K.B_U] = initial_speed
    ws = np.zeros((4, K.S_SIZE))
    for i in range(4):
        track = left if pk.wheels.side[i] > 0 else right
        ws[i, K.S_ZW] = pk.wheels.zw0[i] + np.interp(
            start + pk.wheels.x[i], np.arange(left.size) * road_dx, track
        )
        ws[i, K.S_OM] = initial_speed / pk.wheels.radius[i]
        _, kya, kxk = _tyre_static(vehicle, pk.wheels.f0[i] + pk.wheels.mass[i] * 9.80665)
        ws[i, K.S_KYA] = kya
        ws[i, K.S_KXK] = kxk
    # the drive starts as after the driver held the car on the brake pedal
    released = apply_brake(
        vehicle.brake, initial_state(1e-3, 1e-3), vehicle.chassis.standstill_brake_pressure
    )
    bs = np.zeros((4, 4))
    for i in range(4):
        bs[i] = released
    rec = np.zeros((rows, K.R_SIZE))
    rec_w = np.zeros((rows, 4, K.RW_SIZE))
    led = np.zeros((rows, K.E_SIZE))
    mm = np.empty((5, 5))
    grid = np.arange(left.size) * road_dx
    zr0 = np.array(
        [np.interp(start + pk.wheels.x[i], grid, left if pk.wheels.side[i] > 0 else right)
         for i in range(4)]
    )  # fmt: skip
    initial = (
        K._kinetic(pk.scalars, pk.wheels, b, ws, mm),
        K._potential(pk.scalars, pk.wheels, b, ws, zr0),
    )
    # C-contiguous, writable copies, whatever the caller gave: numba types a read-only array
    # apart, and each array type would compile the whole loop again (~40 CPU s): a drive
    # cycle's speeds are read-only (DriveCycle freezes its arrays), a manoeuvre's are the
    # caller's
    left, right, *inputs = (
        np.array(x, dtype=float, order="C") for x in (left, right, v_ref, a_ref, lat_ref)
    )
    outcome = [K.STATUS_OK, 0]

    def advance(start: int, stop: int) -> bool:
        outcome[:] = K.run(
            pk.scalars, pk.wheels, pk.tyre, pk.bearing, pk.tripod, pk.ball, pk.shaft, pk.brake,
            pk.disc, pk.eps, pk.pt, left, right, *inputs, b, ws, bs, start, stop, dt, record_every,
            rec, rec_w, led,
        )  # fmt: skip
        return outcome[0] == K.STATUS_OK

    run_chunked(advance, n_steps, description=description, progress=progress)
    status, step = outcome
    if status != K.STATUS_OK:
        raise IntegrationError(
            f"the two-track state left its physical range at t = {step * dt:.3f} s "
            f"(step {step}) with dt = {dt:g} s: roll {b[K.B_PHI]:.3g} rad, pitch "
            f"{b[K.B_THETA]:.3g} rad, lateral speed {b[K.B_V]:.3g} m/s, yaw rate "
            f"{b[K.B_R]:.3g} rad/s; use a smaller step (the book's study converges at "
            f"{DEFAULT_STEP:g} s)"
        )
    series = pd.DataFrame(rec, columns=list(_RECORD))
    series["time"] = series["time"] + float(time_in[0])
    series["distance"] -= start
    for j, name in enumerate(_WHEEL_RECORD):
        for i, wheel in enumerate(WHEELS):
            series[f"{name}_{wheel}"] = rec_w[:, i, j]
    ledger = pd.DataFrame(led, columns=list(CHANNELS))
    return series, ledger, initial, record_every * dt


def _result(series: pd.DataFrame, table: pd.DataFrame, initial: tuple[float, float],
            interval: float, vehicle: TwoTrackVehicle, step: float, losses: bool,
            rise: float) -> SimulationResult:  # fmt: skip
    """The :class:`SimulationResult` of a run: the series indexed by its time column."""
    time = series["time"].to_numpy()
    series = time_series(series.drop(columns="time"), time, legacy={"time": (None, "series")})
    table.index = series.index
    try:
        ledger = _run_ledger(table, initial)
    except SecondLawError as error:  # an unstable step that makes energy
        raise IntegrationError(
            f"the energy ledger breaks the second law with dt = {step:g} s ({error}); use a "
            f"smaller step (the book's study converges at {DEFAULT_STEP:g} s)"
        ) from None
    return SimulationResult(
        series=series, ledger=ledger, record_interval=interval,
        initial_stored=initial, vehicle=vehicle, dt=step, losses=losses, elevation_energy=rise,
    )  # fmt: skip


def simulate(
    vehicle: TwoTrackVehicle,
    cycle: DriveCycle,
    road: RoadProfile | None,
    *,
    dt: float | None = None,
    losses: bool = True,
    profiles: dict[str, CurveSequence] | None = None,
    record_interval: float = 0.1,
    cap_speed: bool = True,
    input_step: float = 0.1,
    progress: bool = True,
    junctions: bool = True,
    lateral: bool = True,
) -> SimulationResult:
    """Drive ``vehicle`` through ``cycle`` on ``road`` (tum2016 Sections 3.1-3.3).

    Parameters
    ----------
    vehicle : TwoTrackVehicle
        :func:`load_vehicle`, possibly varied.
    cycle : DriveCycle
        Speed trace with road types (:func:`chassis_lib.road.load_cycle`); its grade
        becomes the road's elevation.
    road : RoadProfile or None
        Unevenness of the two tracks (:func:`chassis_lib.road.iso8608_profile`, seeded);
        ``None`` is a smooth road.
    dt : float, optional
        Integration step [s], in [1e-5, 0.05]; default :data:`DEFAULT_STEP`.
    losses : bool
        ``False`` switches the loss models off (no rolling resistance moment, bearing,
        caliper or joint losses) for the comparison runs.
    profiles : dict, optional
        The lateral profile per road type (default :func:`load_lateral_profiles`): the
        yaw-rate trace the driver follows.
    record_interval : float
        Interval of the recorded means and ledger rows [s].
    cap_speed : bool
        Cap the cycle at the vehicle's top speed (GTR 15 capped-speed procedure).
    input_step : float
        Step the cycle is resampled to before the lateral profile is laid over it [s].
    progress : bool
        Show a progress bar for a run that takes more than a few seconds. The compiled
        loop runs in chunks of about 0.25 s, so Ctrl-C (or Jupyter's interrupt) stops it
        within about that time, raising
        :class:`~chassis_lib.progress.SimulationInterrupted`.
    junctions : bool
        Turn at junctions after the starts from rest (:func:`chassis_lib.road.lateral_profile`).
    lateral : bool
        ``False`` drives the cycle straight (zero yaw rate): longitudinal dynamics only.

    Returns
    -------
    SimulationResult

    Raises
    ------
    ParameterError
        For a bad step, record interval or input.
    IntegrationError
        If the state leaves its physical range, or the energy ledger does not close to
        :data:`LEDGER_TOLERANCE` or breaks the second law (the step is too large).
    """
    if not isinstance(vehicle, TwoTrackVehicle):
        raise ParameterError("vehicle", type(vehicle).__name__, "a TwoTrackVehicle")
    if not isinstance(cycle, DriveCycle):
        raise ParameterError("cycle", type(cycle).__name__, "a DriveCycle")
    if road is not None and not isinstance(road, RoadProfile):
        raise ParameterError("road", type(road).__name__, "a RoadProfile or None")
    losses = require_bool("losses", losses)
    cap_speed = require_bool("cap_speed", cap_speed)
    progress = require_bool("progress", progress)
    lateral = require_bool("lateral", lateral)
    step = _check_step(dt)
    require_real("record_interval", record_interval, low=step, high=100.0, unit="s")
    require_real("input_step", input_step, low=1e-3, high=1.0, unit="s")
    if cap_speed:
        cycle = cycle.capped(vehicle.chassis.top_speed)
    fine = cycle.resample(input_step)
    path = lateral_profile(
        fine, profiles if profiles is not None else load_lateral_profiles(), junctions=junctions
    )
    yaw_rate = path.yaw_rate if lateral else np.zeros_like(path.yaw_rate)
    elevation = (fine.distance, fine.elevation)
    series, ledger, initial, interval = _run(
        vehicle, time_in=fine.time - fine.time[0], v_ref=fine.speed,
        a_ref=fine.acceleration(), lat_ref=yaw_rate, mode=0, road=road,
        elevation=elevation, dt=step, losses=losses, record_interval=record_interval,
        initial_speed=float(fine.speed[0]), length=fine.total_distance, progress=progress,
        description=f"two-track: {cycle.name}",
    )  # fmt: skip
    at = np.clip(np.searchsorted(fine.time - fine.time[0], series["time"]), 0, fine.time.size - 1)
    series["road_type"] = fine.road_type[at]
    series["phase"] = fine.phase[at]
    rise = vehicle.mass * STANDARD_GRAVITY * float(fine.elevation[-1] - fine.elevation[0])
    return _checked(_result(series, ledger, initial, interval, vehicle, step, losses, rise))


def simulate_manoeuvre(
    vehicle: TwoTrackVehicle,
    *,
    time: np.ndarray,
    speed: np.ndarray,
    yaw_rate: np.ndarray | None = None,
    steering_wheel_angle: np.ndarray | None = None,
    road: RoadProfile | None = None,
    dt: float | None = None,
    losses: bool = True,
    record_interval: float = 0.01,
    progress: bool = True,
) -> SimulationResult:
    """Drive a manoeuvre: a speed trace with a yaw-rate trace or an open-loop steering-wheel
    angle (ISO 4138 and ISO 7401 in the book's verification, tum2016 Section 3.1).

    Parameters
    ----------
    vehicle : TwoTrackVehicle
    time : array_like
        Uniform input grid [s] from 0.
    speed : array_like
        Speed the driver holds [m/s] (the run starts at ``speed[0]``, wheels rolling).
    yaw_rate, steering_wheel_angle : array_like
        Exactly one of them [rad/s] / [rad] on the same grid.
    road, dt, losses, record_interval, progress
        As :func:`simulate`.

    Raises
    ------
    ParameterError
        For inputs of the wrong type or out of range (the message names them).
    """
    if not isinstance(vehicle, TwoTrackVehicle):
        raise ParameterError("vehicle", type(vehicle).__name__, "a TwoTrackVehicle")
    if road is not None and not isinstance(road, RoadProfile):
        raise ParameterError("road", type(road).__name__, "a RoadProfile or None")
    losses = require_bool("losses", losses)
    progress = require_bool("progress", progress)
    t = require_finite_array("time", time).astype(float)
    if t.ndim != 1 or t.size < 2 or np.any(np.diff(t) <= 0.0) or t[0] != 0.0:
        raise ParameterError("time", t, "an increasing uniform grid from 0 s")
    v = require_finite_array("speed", speed).astype(float)
    if v.shape != t.shape or np.any(v < 0.0):
        raise ParameterError("speed", v, f"{t.size} speeds >= 0 m/s")
    if (yaw_rate is None) == (steering_wheel_angle is None):
        raise ParameterError("yaw_rate, steering_wheel_angle", "both or none", "exactly one")
    lat = yaw_rate if yaw_rate is not None else steering_wheel_angle
    name = "yaw_rate" if yaw_rate is not None else "steering_wheel_angle"
    lat = require_finite_array(name, lat).astype(float)
    if lat.shape != t.shape:
        raise ParameterError(name, lat.shape, f"one value per time sample {t.shape}")
    step = _check_step(dt)
    require_real("record_interval", record_interval, low=step, high=100.0, unit="s")
    distance = float(np.sum(0.5 * (v[1:] + v[:-1]) * np.diff(t)))
    series, ledger, initial, interval = _run(
        vehicle, time_in=t, v_ref=v, a_ref=np.gradient(v, t), lat_ref=lat,
        mode=0 if yaw_rate is not None else 1, road=road, elevation=None, dt=step,
        losses=losses, record_interval=record_interval, initial_speed=float(v[0]),
        length=distance, progress=progress, description="two-track manoeuvre",
    )  # fmt: skip
    return _checked(_result(series, ledger, initial, interval, vehicle, step, losses, 0.0))
