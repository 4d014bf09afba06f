"""The quarter-truck imbalance models of centramatic (ESI's report, Sections 2.1-2.2 and 3).

One wheel end of an 80,000 lb class 8 truck (drive, trailer or steer axle) rolls on a flat
road at constant speed with an imbalance mass on the tyre circumference; the work that the
preset wheel speed needs over 2 h at 57.5 mph is compared with and without a Centramatic
balancer (which moves the imbalance to the wheel centre and adds its own mass there).

Model (report Sections 2.1-2.2; :func:`simulate` Notes give the equations):

* reference ``posDrive`` moving at the truck speed; the wheel centre has a longitudinal
  (``dofLongDrive``) and a vertical (``dofVertDrive``) prismatic degree of freedom;
* sprung mass ``wheelLoadDrive`` = quarter axle load on a linear spring (4 in full-load
  compression) and the non-linear damper of :mod:`chassis_lib.suspension` (``dofSpring``);
* unsprung wheel end = tyre + rim + brake disc (+ balancer), the tyre of
  :mod:`chassis_lib.tire.simple_pacejka` between hub and road;
* the wheel turns at a preset angular speed (``presetDrive``); the power it needs is
  integrated to the work (``powerDrive``, ``workDrive``) and multiplied by the number of
  wheel ends (``workAllDriveWheels``);
* the steer wheel end carries half the truck's aerodynamic drag and 0.7 times the damping.

The result follows the contract of :mod:`chassis_lib.ledger` (``series`` indexed by time,
``ledger`` a :class:`~chassis_lib.ledger.Ledger`, ``record_interval``); its migration note
lists the renamed channels, series columns and attributes.

References
----------
.. [1] P. Musunuru, "Energy Savings Using Centramatic Wheel Balancers", ESI North
   America (report with an executive summary by Centramatic), undated.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

from chassis_lib.deprecation import renamed_attribute
from chassis_lib.ledger import (
    Ledger,
    RenamedKeys,
    SecondLawError,
    TimeSeries,
    deprecated,
    time_series,
)
from chassis_lib.params import (
    bounded,
    data_label,
    in_file_terms,
    read_table,
    read_toml,
    validate_fields,
)
from chassis_lib.paths import data_dir
from chassis_lib.progress import SimulationInterrupted, run_chunked
from chassis_lib.suspension import DamperCurve, load_damper_curve, spring_rate
from chassis_lib.tire.simple_pacejka import (
    SimplePacejkaTyre,
    fx_magic,
    load_simple_pacejka_tyre,
    rolling_radius,
)
from chassis_lib.units import STANDARD_GRAVITY, from_si
from chassis_lib.validation import (
    ParameterError,
    require_bool,
    require_choice,
    require_int,
    require_real,
)
from chassis_lib.vehicles import _quarter_truck_kernel as qk

__all__ = [
    "AXLES",
    "CHANNELS",
    "TRUCK_FILE",
    "QuarterTruckParameters",
    "QuarterTruckResult",
    "TruckWork",
    "WheelEnd",
    "load_quarter_truck",
    "savings",
    "simulate",
    "static_work",
    "truck_work",
]

#: The three wheel-end setups of the report (Sections 2.1 and 2.2).
AXLES = ("drive", "trailer", "steer")

#: Ledger channels of :attr:`QuarterTruckResult.ledger` besides ``drive`` (the input work):
#: dissipation, then the change of the stored energies (names of
#: :data:`chassis_lib.ledger.REGISTRY`). Their sum equals the input work.
CHANNELS = (
    "rolling_resistance",
    "tire_longitudinal_slip",
    "tire_damping",
    "dampers",
    "aerodynamic_drag",
    "kinetic",
    "elastic",
    "potential",
)

#: The old names of the renamed channels (:data:`chassis_lib.ledger.RENAMED`), for the
#: deprecated :attr:`QuarterTruckResult.work`.
_OLD_CHANNELS = {"tire_longitudinal_slip": "tire_slip", "dampers": "shock_damper"}

#: Columns of :attr:`QuarterTruckResult.series` by the compiled loop's record fields (the
#: time ``t`` is the index).
SERIES_COLUMNS = {
    "dv": "damper_velocity",
    "damper_force": "damper_force",
    "spring_force": "spring_force",
    "tire_force": "tire_vertical_force",
    "fx": "tire_longitudinal_force",
    "power": "drive_power",
    "z_wheel": "wheel_displacement",
    "z_body": "body_displacement",
    "u": "wheel_centre_speed",
}

#: The old keys of the series dict, read from the new columns (deprecated): as arrays.
_OLD_SERIES = {
    "t": (None, "array"),
    **{old: (new, "array") for old, new in SERIES_COLUMNS.items() if old != new},
}

#: Path of the truck parameters relative to ``data/``.
TRUCK_FILE = Path("centramatic") / "truck.toml"

#: Largest truck speed [m/s] (360 km/h) and driving time [s] (3.2 years, beyond a truck's
#: service life of about 1.5 million km) the model accepts: beyond them the revolution
#: count and the time no longer fit the step arithmetic, and no truck tyre runs there.
MAX_SPEED = 100.0
MAX_DURATION = 1e8
#: Largest eccentric mass, as a share of the wheel end's unsprung mass [-]: a 9 kg
#: imbalance on the drive wheel end (32 times the report's 10 oz) already lifts the tyre
#: off the road every revolution at highway speed; heavier is no longer an imbalance.
MAX_IMBALANCE_SHARE = 0.1
#: Largest |ledger residual| a result may have [-]; beyond it :func:`simulate` raises
#: instead of returning work that does not add up (at low speed the fixed step per
#: revolution grows longer than the stiff damper and slip dynamics allow).
LEDGER_TOLERANCE = 1e-4
#: Times :func:`simulate` halves the step of a run that diverged or did not close its
#: ledger before it gives up with a RuntimeError (up to 64 times the steps requested).
MAX_REFINEMENTS = 6

_KWH = 3.6e6
_MAX_SAMPLES = 2_000_000  # recorded samples per run (10 channels: 160 MB)


@dataclass(frozen=True)
class WheelEnd:
    """One wheel-end setup (SI units).

    Attributes
    ----------
    axle : str
        One of :data:`AXLES`.
    axle_load : float
        Load on the whole (tandem) axle [kg].
    wheel_ends : int
        Wheel ends sharing it; also the factor on the work (4, 4, 2).
    tire_mass, rim_mass, brake_disc_mass : float
        Unsprung masses [kg].
    balancer_mass : float
        Balancer mass at the wheel centre [kg].
    damper_factor : float
        Factor on the damping coefficient [-] (0.7 on the steer axle).
    drag_share : float
        Share of the truck's aerodynamic drag on this wheel end [-] (0.5 steer, else 0).
    """

    axle: str
    axle_load: float = bounded(0.0, 5e4, low_open=True, unit="kg")
    wheel_ends: int
    tire_mass: float = bounded(0.0, 1e3, unit="kg")
    rim_mass: float = bounded(0.0, 1e3, unit="kg")
    brake_disc_mass: float = bounded(0.0, 1e3, unit="kg")
    balancer_mass: float = bounded(0.0, 100.0, unit="kg")
    damper_factor: float = bounded(0.0, 10.0, unit="-")
    drag_share: float = bounded(0.0, 1.0)

    def __post_init__(self) -> None:
        require_choice("axle", self.axle, AXLES)
        validate_fields(self, f"{self.axle}.")
        require_int(f"{self.axle}.wheel_ends", self.wheel_ends, low=1, high=16)

    @property
    def sprung_mass(self) -> float:
        """Quarter axle load on the spring [kg] (``axle_load / wheel_ends``)."""
        return self.axle_load / self.wheel_ends

    @property
    def unsprung_mass(self) -> float:
        """Tyre + rim + brake disc [kg] (without imbalance and balancer)."""
        return self.tire_mass + self.rim_mass + self.brake_disc_mass


@dataclass(frozen=True)
class QuarterTruckParameters:
    """Parameters of the three quarter-truck setups and the study's scenario (SI).

    Attributes
    ----------
    speed : float
        Scenario speed [m/s] (57.5 mph).
    duration : float
        Scenario duration [s] (2 h).
    damper_degradation : float
        Scenario damping degradation [-] (0.3).
    gross_vehicle_weight : float
        GVW [kg] (checked against the sum of the axle loads).
    full_load_compression : float
        Spring compression under the quarter axle load [m] (4 in).
    tire_imbalance, misc_imbalance : float
        Imbalance masses at the circumference [kg] (8 oz, 2 oz).
    drag_coefficient : float
        C_d [-].
    frontal_area : float
        A [m^2].
    air_density : float
        rho [kg/m^3].
    drive, trailer, steer : WheelEnd
    tire : SimplePacejkaTyre
    damper : DamperCurve
    table : dict of ParameterTable
        Sections of the truck file (not compared).
    """

    speed: float = bounded(0.0, MAX_SPEED, low_open=True, unit="m/s")
    duration: float = bounded(0.0, MAX_DURATION, low_open=True, unit="s")
    damper_degradation: float = bounded(0.0, 1.0, high_open=True)
    gross_vehicle_weight: float = bounded(0.0, 2e5, low_open=True, unit="kg")
    full_load_compression: float = bounded(0.0, 0.5, low_open=True, unit="m")
    tire_imbalance: float = bounded(0.0, 5.0, unit="kg")
    misc_imbalance: float = bounded(0.0, 5.0, unit="kg")
    drag_coefficient: float = bounded(0.0, 2.0, unit="-")
    frontal_area: float = bounded(0.0, 20.0, unit="m^2")
    air_density: float = bounded(0.0, 2.0, unit="kg/m^3")
    drive: WheelEnd | None = None
    trailer: WheelEnd | None = None
    steer: WheelEnd | None = None
    tire: SimplePacejkaTyre | None = field(default=None, repr=False)
    damper: DamperCurve | None = field(default=None, repr=False)
    table: dict | None = field(default=None, compare=False, repr=False)

    def __post_init__(self) -> None:
        validate_fields(self, "truck.")
        for axle in AXLES:
            if not isinstance(getattr(self, axle), WheelEnd):
                raise ParameterError(f"truck.{axle}", getattr(self, axle), "a WheelEnd")
        if not isinstance(self.tire, SimplePacejkaTyre):
            raise ParameterError("truck.tire", self.tire, "a SimplePacejkaTyre")
        if not isinstance(self.damper, DamperCurve):
            raise ParameterError("truck.damper", self.damper, "a DamperCurve")
        total = sum(getattr(self, a).axle_load for a in AXLES)
        if abs(total - self.gross_vehicle_weight) > 1e-9 * self.gross_vehicle_weight:
            raise ParameterError(
                "truck.gross_vehicle_weight",
                self.gross_vehicle_weight,
                f"the sum of the axle loads, {total:.6g} kg",
            )

    def wheel_end(self, axle: str) -> WheelEnd:
        """The :class:`WheelEnd` of ``axle`` (one of :data:`AXLES`)."""
        return getattr(self, require_choice("axle", axle, AXLES))

    @property
    def imbalance(self) -> float:
        """The report's imbalance per wheel end, tyre + miscellaneous [kg] (10 oz)."""
        return self.tire_imbalance + self.misc_imbalance


_COMMON = (
    "gross_vehicle_weight",
    "full_load_compression",
    "tire_imbalance",
    "misc_imbalance",
    "drag_coefficient",
    "frontal_area",
    "air_density",
)
_WHEEL_END = (
    "axle_load",
    "wheel_ends",
    "tire_mass",
    "rim_mass",
    "brake_disc_mass",
    "balancer_mass",
    "damper_factor",
    "drag_share",
)


def _exactly(values: dict, keys: tuple[str, ...], origin: str) -> dict:
    missing = sorted(set(keys) - set(values))
    unknown = sorted(set(values) - set(keys))
    if missing:
        raise ParameterError(origin, sorted(values), "entries for " + ", ".join(missing))
    if unknown:
        raise ParameterError(f"{origin}.{unknown[0]}", values[unknown[0]], "a known parameter")
    return {k: values[k] for k in keys}


@cache
def _truck_file() -> dict:
    return read_toml(data_dir() / TRUCK_FILE)


def load_quarter_truck(
    path: Path | None = None,
    *,
    tire: SimplePacejkaTyre | None = None,
    damper: DamperCurve | None = None,
) -> QuarterTruckParameters:
    """Load the quarter-truck parameters (``data/centramatic/truck.toml`` unless ``path``).

    Parameters
    ----------
    path : pathlib.Path, optional
        A file in the format of ``data/centramatic/truck.toml``.
    tire : SimplePacejkaTyre, optional
        Tyre; ``None`` loads ``data/centramatic/tire.toml``.
    damper : DamperCurve, optional
        Damper curve; ``None`` loads ``data/centramatic/damper.toml``.

    Raises
    ------
    ParameterError
        Naming the entry at fault: the file (relative to ``data/``), section and key, with
        the value as written (:class:`~chassis_lib.params.DataFileError`).
    """
    raw = read_toml(path) if path is not None else _truck_file()
    name = data_label(path) if path is not None else TRUCK_FILE.as_posix()
    tables = {s: read_table(raw.get(s, {}), f"{name}:[{s}]") for s in ("scenario", "common")}
    scenario = _exactly(
        tables["scenario"].si_values(),
        ("speed", "duration", "damper_degradation"),
        f"{name}:[scenario]",
    )
    common = _exactly(tables["common"].si_values(), _COMMON, f"{name}:[common]")
    ends = {}
    for axle in AXLES:
        tables[axle] = read_table(raw.get(axle, {}), f"{name}:[{axle}]")
        values = _exactly(tables[axle].si_values(), _WHEEL_END, f"{name}:[{axle}]")
        count = values.pop("wheel_ends")
        if count != round(count):
            raise ParameterError(f"{name}:[{axle}].wheel_ends", count, "a whole number")
        with in_file_terms(tables[axle], cls=WheelEnd):
            ends[axle] = WheelEnd(axle=axle, wheel_ends=round(count), **values)
    with in_file_terms(tables["scenario"], tables["common"], cls=QuarterTruckParameters):
        return QuarterTruckParameters(
            **scenario,
            **common,
            **ends,
            tire=tire if tire is not None else load_simple_pacejka_tyre(),
            damper=damper if damper is not None else load_damper_curve(),
            table=tables,
        )


@cache
def _default_truck() -> QuarterTruckParameters:
    return load_quarter_truck()


# ---------------------------------------------------------------------------------------
# Simulation
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class QuarterTruckResult:
    """Result of :func:`simulate` for one wheel end (SI units).

    Attributes
    ----------
    axle : str
    balancer : bool
    speed : float
        Truck speed [m/s] (the reference's speed).
    duration : float
        Time the work is given for [s] (the full requested duration).
    omega : float
        Preset angular speed of the wheel [rad/s].
    imbalance : float
        Eccentric mass on the circumference [kg] (0 with the balancer).
    centred_mass : float
        Unsprung mass at the wheel centre [kg] (tyre, rim, disc, balancer and, with the
        balancer, the imbalance).
    input_work : float
        Work of the preset wheel speed [J] (``presetDrive`` power integrated; the
        ledger's ``drive``).
    ledger : chassis_lib.ledger.Ledger
        Ledger [J]: the source ``drive`` (the input work), the dissipation channels
        ``rolling_resistance``, ``tire_longitudinal_slip``, ``tire_damping``,
        ``dampers``, ``aerodynamic_drag`` and the changes of the stored ``kinetic``,
        ``elastic``, ``potential`` energy (:data:`CHANNELS`); their sum is the input.
    mean_power : dict
        Mean power [W] per dissipation channel and ``drive`` over the last revolution
        stepped (the periodic steady state when ``settled``); the old channel names read
        with a deprecation warning.
    method : str
        What was done: stepped throughout, or stepped to the periodic steady state with
        the remaining whole revolutions extrapolated.
    time_step : float
        Fixed RK4 step [s].
    simulated_time : float
        Time actually stepped [s].
    extrapolated_revolutions : int
        Whole revolutions whose work was taken as that of the last stepped revolution.
    settled : bool
        Whether the periodic steady state was detected.
    min_tire_force : float
        Smallest tyre force in the recorded series [N] (0: the tyre left the ground).
    series : chassis_lib.ledger.TimeSeries
        Recorded time series, indexed by time [s] (the first ``record_time`` seconds, one
        sample every ``record_every`` steps): ``damper_velocity`` (damper velocity
        difference, > 0 extension) [m/s], ``damper_force``, ``spring_force``,
        ``tire_vertical_force``, ``tire_longitudinal_force`` [N], ``drive_power`` (preset
        input) [W], ``wheel_displacement``, ``body_displacement`` (from the static
        position) [m], ``wheel_centre_speed`` (its ground speed) [m/s]. The old keys
        (``t``, ``dv``, ``fx``, ...) read as arrays with a deprecation warning.
    record_interval : float
        Interval of the recorded samples [s].
    """

    axle: str
    balancer: bool
    speed: float
    duration: float
    omega: float
    imbalance: float
    centred_mass: float
    input_work: float
    ledger: Ledger = field(compare=False)
    mean_power: dict = field(compare=False)
    method: str = ""
    time_step: float = 0.0
    simulated_time: float = 0.0
    extrapolated_revolutions: int = 0
    settled: bool = False
    min_tire_force: float = 0.0
    series: TimeSeries | None = field(default=None, compare=False, repr=False)
    record_interval: float = 0.0

    @property
    def work(self) -> dict:
        """Deprecated: ``ledger.energy`` (this returns the old dict: the channels of
        :data:`CHANNELS` under their old names, without the input)."""
        deprecated("QuarterTruckResult.work", "QuarterTruckResult.ledger.energy")
        energy = self.ledger.energy
        return {_OLD_CHANNELS.get(c, c): float(energy[c]) for c in CHANNELS}

    @property
    def ledger_residual(self) -> float:
        """Deprecated: ``ledger.relative_residual``."""
        deprecated(
            "QuarterTruckResult.ledger_residual", "QuarterTruckResult.ledger.relative_residual"
        )
        return self.ledger.relative_residual

    @property
    def input_kwh(self) -> float:
        """Input work in kWh."""
        return self.input_work / _KWH


def _drag_factor(truck: QuarterTruckParameters, end: WheelEnd) -> float:
    """0.5 rho C_d A x share [N s^2/m^2]: centramatic Section 2.2, F_d = 0.5 C_d rho A v^2,
    divided by 2 for one steer wheel end."""
    return 0.5 * truck.air_density * truck.drag_coefficient * truck.frontal_area * end.drag_share


def _static_state(truck: QuarterTruckParameters, end: WheelEnd, balancer: bool, imbalance: float):
    tire = truck.tire
    centred = end.unsprung_mass + (end.balancer_mass + imbalance if balancer else 0.0)
    eccentric = 0.0 if balancer else imbalance
    load = (end.sprung_mass + centred + eccentric) * STANDARD_GRAVITY
    deflection = load / tire.vertical_stiffness
    radius = float(rolling_radius(deflection, tire))
    return centred, eccentric, load, deflection, radius


def _drive_slip(force: float, load: float, tire: SimplePacejkaTyre, speed: float) -> float:
    """Longitudinal slip [-] at which the tyre carries ``force`` [N] under ``load`` [N]."""
    if force <= 0.0:
        return 0.0
    cfx = tire.fx_coefficients
    grid = np.linspace(0.0, 0.5, 2001)
    values = np.array([fx_magic(100.0 * s, load, cfx) for s in grid])
    above = np.nonzero(values >= force)[0]
    if above.size == 0:
        raise ParameterError(
            "speed", speed, f"a speed whose drag share ({force:.6g} N) the tyre can carry"
        )
    high = grid[above[0]]
    return float(
        brentq(lambda s: fx_magic(100.0 * s, load, cfx) - force, 0.0, high, xtol=1e-17, rtol=1e-15)
    )


def _resolve(truck, axle, speed, duration, damper_degradation, imbalance):
    if truck is None:
        truck = _default_truck()
    elif not isinstance(truck, QuarterTruckParameters):
        raise ParameterError("truck", truck, "a QuarterTruckParameters or None")
    end = truck.wheel_end(axle)
    speed = require_real("speed", speed, low=0.0, high=MAX_SPEED, low_open=True, unit="m/s")
    duration = require_real(
        "duration", duration, low=0.0, high=MAX_DURATION, low_open=True, unit="s"
    )
    degradation = require_real(
        "damper_degradation", damper_degradation, low=0.0, high=1.0, high_open=True
    )
    if imbalance is None:
        imbalance = truck.imbalance
    limit = MAX_IMBALANCE_SHARE * end.unsprung_mass
    imbalance = require_real("imbalance", imbalance, low=0.0, high=limit, unit="kg")
    return truck, end, speed, duration, degradation, imbalance


def static_work(
    axle: str,
    *,
    speed: float,
    duration: float,
    balancer: bool,
    imbalance: float | None = None,
    truck: QuarterTruckParameters | None = None,
) -> dict:
    """Closed-form work of a wheel end without any oscillation [J].

    With no eccentric mass (``balancer=True``, or ``imbalance=0``) the quarter truck stays
    in its static equilibrium: constant tyre load ``F_z0`` (whole wheel-end weight),
    ``u = v``, the preset speed ``omega = v (1 + kappa_0) / r_e(d_0)`` with the slip
    ``kappa_0`` at which the tyre carries the drag share ``F_d``. Then

    ``P_in = (r_e F_d + mu_r r F_z0) omega``, rolling resistance ``mu_r r F_z0 omega``,
    drag ``F_d v``, tyre slip ``F_d kappa_0 v``, everything else 0.

    Parameters
    ----------
    axle, speed, duration, balancer, imbalance, truck
        As in :func:`simulate` (the imbalance only adds weight with the balancer).

    Returns
    -------
    dict
        ``drive`` (the input work), ``rolling_resistance``, ``aerodynamic_drag``,
        ``tire_longitudinal_slip`` [J] and ``omega`` [rad/s] (the old keys ``input``,
        ``tire_slip`` read with a deprecation warning).
    """
    truck, end, speed, duration, _, imbalance = _resolve(
        truck, axle, speed, duration, 0.0, imbalance
    )
    balancer = require_bool("balancer", balancer)
    if not balancer and imbalance > 0.0:
        raise ParameterError("imbalance", imbalance, "0 kg without a balancer (else it oscillates)")
    tire = truck.tire
    _, _, load, _, radius = _static_state(truck, end, balancer, imbalance)
    drag = _drag_factor(truck, end) * speed * speed
    slip = _drive_slip(drag, load, tire, speed)
    omega = speed * (1.0 + slip) / radius
    rolling = tire.rolling_resistance * tire.radius * load * omega
    return RenamedKeys(
        {
            "drive": (radius * drag * omega + rolling) * duration,
            "rolling_resistance": rolling * duration,
            "aerodynamic_drag": drag * speed * duration,
            "tire_longitudinal_slip": drag * slip * speed * duration,
            "omega": omega,
        }
    )


#: Revolutions stepped, while looking for the periodic steady state, before a run shows
#: progress: a run that settles (most do within a hundred) is over in a fraction of a
#: second, and its bar would be judged by the whole run's step count.
_SETTLING_REVOLUTIONS = 2000


def _step_revolutions(
    advance, loop, total: int, n: int, extrapolate: bool, axle: str, balancer: bool, show: bool
) -> None:
    """Run ``advance`` over the ``total`` steps of the whole revolutions in timed chunks
    (:func:`chassis_lib.progress.run_chunked`): Ctrl-C stops within a chunk, and a run
    still stepping after the settling revolutions shows progress."""
    description = f"quarter truck {axle}" + (" with balancer" if balancer else "")
    first = min(total, _SETTLING_REVOLUTIONS * n) if extrapolate else 0
    done = run_chunked(advance, first, description=description, progress=False)
    if done < first or first == total or loop.counters[3] >= 0:
        return  # failed (finish() and the caller say where), done, or periodic
    try:
        run_chunked(
            lambda start, stop: advance(first + start, first + stop),
            total - first,
            description=description,
            progress=show,
        )
    except SimulationInterrupted as interrupted:
        raise SimulationInterrupted(description, first + interrupted.steps_done, total) from None


def simulate(
    axle: str,
    *,
    speed: float,
    duration: float,
    balancer: bool,
    imbalance: float | None = None,
    damper_degradation: float = 0.3,
    truck: QuarterTruckParameters | None = None,
    steps_per_revolution: int = 128,
    extrapolate: bool = True,
    record_time: float = 5.0,
    record_every: int = 1,
    phase: float = 0.0,
    progress: bool = True,
) -> QuarterTruckResult:
    """Simulate one wheel end of the centramatic quarter truck (report Sections 2.1-2.2).

    Parameters
    ----------
    axle : str
        ``"drive"``, ``"trailer"`` or ``"steer"``.
    speed : float
        Truck speed v [m/s] in (0, :data:`MAX_SPEED`] (the report's 57.5 mph = 25.705 m/s).
    duration : float
        Driving time [s] in (0, :data:`MAX_DURATION`] (the report's 2 h = 7200 s).
    balancer : bool
        With a Centramatic balancer: the imbalance mass sits at the wheel centre together
        with the balancer's own mass (11 lb drive/trailer, 6 lb steer).
    imbalance : float, optional
        Eccentric mass on the tyre circumference [kg], from 0 to
        :data:`MAX_IMBALANCE_SHARE` of the wheel end's unsprung mass (9.0 kg on the drive
        axle); ``None`` means the report's 8 oz + 2 oz.
    damper_degradation : float
        Damping degradation in [0, 1): the damping coefficient is multiplied by
        ``1 - damper_degradation`` (the report's 30 %).
    truck : QuarterTruckParameters, optional
        ``None`` means :func:`load_quarter_truck` (``data/centramatic``).
    steps_per_revolution : int
        RK4 steps per wheel revolution, from 16 to 2**20 (default 128, i.e. about 1 ms at
        57.5 mph; see the convergence test in ``tests/test_quarter_truck.py``).
    extrapolate : bool
        Once the state is periodic, take the remaining whole revolutions' work as
        ``n x`` that of the last revolution instead of stepping them.
    record_time : float
        Length of the recorded time series [s] > 0 (from t = 0; at least the sample at
        t = 0 is recorded).
    record_every : int
        Record one sample every this many steps, >= 1.
    phase : float
        Initial angle of the imbalance from the forward horizontal [rad], |phase| <= 1000.
    progress : bool
        Show a progress bar (tqdm) when the stepping is expected to take more than a few
        seconds (:func:`chassis_lib.progress.run_chunked`).

    Returns
    -------
    QuarterTruckResult

    Raises
    ------
    ParameterError
        For an input outside the model's range, naming the parameter, its value and the
        range: an unknown axle, a speed outside (0, 100] m/s or a duration outside
        (0, 1e8] s, a degradation outside [0, 1), an imbalance outside [0, 10 % of the
        unsprung mass], a record time that is not positive, a wrong type (a string, a
        bool for a number, a number for a flag).
    RuntimeError
        If the integration diverges (a non-finite state, the wheel centre stopping or a
        displacement beyond 1 m), naming the time and the state, or if its ledger does
        not close to :data:`LEDGER_TOLERANCE` (a step too long for the stiff damper and
        slip dynamics at low speed: raise ``steps_per_revolution``); never a NaN result
        or work that does not add up.
    chassis_lib.progress.SimulationInterrupted
        On Ctrl-C or a Jupyter interrupt (within a fraction of a second; a
        ``KeyboardInterrupt``), saying how many steps were done.

    Notes
    -----
    **Degrees of freedom.** The reference ``posDrive`` moves at the truck speed v. The
    wheel centre has a longitudinal and a vertical prismatic DOF relative to it
    (``dofLongDrive``, ``dofVertDrive``); the sprung mass ``wheelLoadDrive`` (quarter axle
    load, 34,000/4 lb drive and trailer, 12,000/2 lb steer) sits on the wheel centre
    through the vertical spring-damper joint ``dofSpringDrive``, so it shares the
    wheel centre's longitudinal motion. States: ground speed u of wheel centre and sprung
    mass, wheel-centre height z_u, sprung-mass height z_s (from the static position).

    **Longitudinal coupling (a modelling decision; the report does not say).** Nothing
    holds the longitudinal DOF but the tyre: the tyre force F_x acts on the wheel centre
    and, through the rigid longitudinal link of the sprung mass, accelerates wheel end and
    sprung mass together, ``(m_s + m_u + m_i) du/dt = F_x - F_d + m_i r_i omega^2 cos(phi)``.
    The preset wheel speed is set so that the static state moves exactly at v:
    ``omega = v (1 + kappa_0) / r_e(d_0)`` (``kappa_0`` carries the drag share, 0 off the
    steer axle). Each wheel end thus propels its own share of the truck, as the report's
    sum of the preset works over all wheel ends implies. F_x acts on the wheel with the
    arm r_e (the effective rolling radius that defines the slip), so that the tyre-slip
    power ``F_x (r_e omega - u)`` is the slip loss and is never negative.

    **Vertical.** Tyre ``F_z = max(k_z d + b_z dd/dt, 0)``, ``d = d_0 - z_u``; spring
    ``k (s_0 - z_s + z_u)`` with k from the 4 in full-load compression; damper
    ``F(dv)``, ``dv = dz_s/dt - dz_u/dt`` (> 0 extension), times ``(1 - degradation) x
    axle factor``. ``(m_u + m_i) d2z_u/dt2 = F_z - F_spring + F_damper - (m_u + m_i) g +
    m_i r_i omega^2 sin(phi)``; ``m_s d2z_s/dt2 = F_spring - F_damper - m_s g``.

    **Imbalance** (report Section 2.1.3): the point mass m_i on the circumference turns
    with the wheel (``phi = phi_0 - omega t``); its centrifugal force acts vertically and
    longitudinally, its weight and inertia load the preset torque.

    **Preset torque** ``T = r_e F_x + mu_r r F_z - m_i (rho_x (g + d2z_u/dt2) - rho_z
    du/dt)`` and input power ``T omega`` (report Section 2.1.4).

    **Ledger** (work [J]): input = rolling resistance (``mu_r r F_z omega``) + tyre slip +
    tyre vertical damping (``(F_z - k_z d) dd/dt``) + shock damper (``F dv``) +
    aerodynamic drag (``F_d u``) + changes of kinetic, elastic and potential energy. All
    powers are integrated with the states by the same RK4 scheme, so the ledger closes to
    the truncation error (about 1e-9 of the input over the 2-h runs, tested < 1e-8). With
    a large imbalance the tyre leaves the road every revolution and the kinks of contact
    loss and of the damper table cost accuracy: about 1e-5 at 10 kg (tested < 1e-4 over
    the valid inputs); more ``steps_per_revolution`` close it further.

    **Step and steady state.** Fixed RK4 step ``2 pi / (omega n)``, n =
    ``steps_per_revolution``. The excitation is periodic with one wheel revolution: once
    the state repeats over a revolution (velocities within 1e-10 m/s, positions within
    1e-12 m), the remaining whole revolutions are credited with the last revolution's work
    per channel (``method`` and ``extrapolated_revolutions`` say so) and only the final
    partial revolution is stepped. The work returned is always that of the full
    ``duration``.

    **Rolling resistance** uses the unloaded radius r, as the report's ``T_y = -mu_r r F_z``:
    its power ``mu_r r F_z omega = mu_r F_z v r / r_e`` is 9 % above ``mu_r F_z v`` at the
    static deflection of the drive wheel end (r / r_e = 1.09).

    **Simplifications.** Flat road, straight running (no lateral slip, camber 0: F_y, T_x,
    T_z vanish). The tyre's longitudinal carcass compliance k_x is not simulated
    (steady-state slip); the tyre's longitudinal slip channel is orders of magnitude below
    the others, so its relaxation does not matter here. One tyre per wheel end, as the
    report (class 8 drive and trailer axles usually carry twin tyres).
    """
    truck, end, speed, duration, degradation, imbalance = _resolve(
        truck, axle, speed, duration, damper_degradation, imbalance
    )
    balancer = require_bool("balancer", balancer)
    extrapolate = require_bool("extrapolate", extrapolate)
    n = require_int("steps_per_revolution", steps_per_revolution, low=16, high=2**20)
    record_time = require_real(
        "record_time", record_time, low=0.0, high=MAX_DURATION, low_open=True, unit="s"
    )
    stride = require_int("record_every", record_every, low=1, high=2**31)
    phase = require_real("phase", phase, low=-1e3, high=1e3, unit="rad")
    show = require_bool("progress", progress)

    tire = truck.tire
    centred, eccentric, load, deflection, radius = _static_state(truck, end, balancer, imbalance)
    drag_factor = _drag_factor(truck, end)
    slip = _drive_slip(drag_factor * speed * speed, load, tire, speed)
    omega = speed * (1.0 + slip) / radius
    spring = spring_rate(end.sprung_mass, truck.full_load_compression)

    model = qk.QuarterTruckModel(
        sprung_mass=end.sprung_mass,
        unsprung_mass=centred,
        imbalance_mass=eccentric,
        imbalance_radius=tire.radius,
        spring_rate=spring,
        spring_preload=truck.full_load_compression,
        tire_stiffness=tire.vertical_stiffness,
        tire_damping=tire.vertical_damping,
        tire_preload=deflection,
        radius=tire.radius,
        rolling=tire.rolling_resistance,
        threshold=tire.threshold_speed,
        omega=omega,
        drag=drag_factor,
        gravity=STANDARD_GRAVITY,
        nominal_load=tire.nominal_load,
        cr1=tire.cr1,
        cr2=tire.cr2,
        cr3=tire.cr3,
        damper_factor=(1.0 - degradation) * end.damper_factor,
        phase=phase,
    )

    context = _Integration(
        axle, balancer, speed, duration, omega, centred, eccentric, model, truck, extrapolate,
        record_time, stride, show,
    )  # fmt: skip
    failures = []
    for refinement in range(MAX_REFINEMENTS + 1):
        steps = n * 2**refinement
        if steps > 2**20:
            break
        try:
            return _integrate(context, steps, refinement)
        except _StepTooLong as error:
            failures.append(str(error))
    raise RuntimeError(
        f"{failures[-1]}; the step was refined {len(failures) - 1} times (from {n} to "
        f"{n * 2 ** (len(failures) - 1)} steps per revolution) without success"
    )


class _StepTooLong(RuntimeError):
    """One integration diverged or did not close its ledger (a step to be refined)."""


@dataclass(frozen=True)
class _Integration:
    """What :func:`_integrate` needs besides the step count (validated by simulate)."""

    axle: str
    balancer: bool
    speed: float
    duration: float
    omega: float
    centred: float
    eccentric: float
    model: qk.QuarterTruckModel
    truck: QuarterTruckParameters
    extrapolate: bool
    record_time: float
    stride: int
    show: bool


def _integrate(c: _Integration, n: int, refinement: int) -> QuarterTruckResult:
    """Step one wheel end with ``n`` steps per revolution (``refinement`` doublings of the
    requested count; the records keep the requested sample times)."""
    axle, balancer, speed, duration, omega = c.axle, c.balancer, c.speed, c.duration, c.omega
    model, truck, extrapolate, show = c.model, c.truck, c.extrapolate, c.show
    centred, eccentric, record_time = c.centred, c.eccentric, c.record_time
    stride = c.stride * 2**refinement
    tire = truck.tire

    state0 = np.array([speed, 0.0, 0.0, 0.0, 0.0])
    period = 2.0 * math.pi / omega
    step = period / n
    record_steps = math.floor(record_time / step) + 1
    if record_steps // stride > _MAX_SAMPLES:
        raise ParameterError(
            "record_time",
            record_time,
            f"at most {_MAX_SAMPLES:,} samples: record_time <= "
            f"{_MAX_SAMPLES * stride * step:.4g} s at record_every = {c.stride}",
        )
    n_revolutions = math.floor(duration / period)
    loop = qk.new_state(state0, record_steps, stride)
    tables = (tire.fx_coefficients, truck.damper.velocities, truck.damper.coefficients)

    stored0 = sum(qk.stored_energy(np.append(state0, np.zeros(6)), 0.0, model))
    open_ledger = []

    def advance(start: int, stop: int) -> bool:
        carry_on = qk.advance(
            loop, model, *tables, n, n_revolutions, extrapolate, 1e-10, 1e-12, 3, stride,
            record_steps, start, stop,
        )  # fmt: skip
        if carry_on and stop > start and loop.counters[3] < 0:
            # The ledger so far: a step too long for the run shows here long before the end.
            y = loop.y
            stored = sum(qk.stored_energy(y, (stop % n) * step, model))
            residual = (y[5] - y[6:11].sum() - (stored - stored0)) / y[5]
            if not abs(residual) <= LEDGER_TOLERANCE:
                open_ledger.append((stop * step, residual))
                return False
        return carry_on

    advance(0, 0)  # compile (or load the compiled cache) before the first timed chunk
    _step_revolutions(advance, loop, n_revolutions * n, n, extrapolate, axle, balancer, show)
    if open_ledger:
        when, residual = open_ledger[0]
        raise _StepTooLong(
            f"quarter truck ({axle}, balancer={balancer}) at {speed:.6g} m/s: the energy "
            f"ledger does not close (residual {residual:.3g} of the input work at t = "
            f"{when:.4g} s, tolerance {LEDGER_TOLERANCE:g}): the RK4 step of {step:.3g} s "
            "is too long for the stiffest dynamics at this speed (the damper on the unsprung "
            "mass, the tyre slip)"
        )
    qk.finish(loop, model, *tables, n, n_revolutions, duration, stride, record_steps)
    y, records = loop.y, loop.records
    status, n_rec, steps, settled, skipped = (int(c) for c in loop.counters)
    failed_time, end_tau = (float(t) for t in loop.times)
    if status != qk.FINISHED or not np.all(np.isfinite(y)):
        state = dict(zip(qk.STATE_FIELDS, (float(v) for v in y[:5]), strict=True))
        raise _StepTooLong(
            f"quarter truck ({axle}, balancer={balancer}) diverged at t = {failed_time:.6g} s "
            f"(time step {step:.3g} s); state: {state}"
        )
    k0, e0, p0 = qk.stored_energy(np.append(state0, np.zeros(6)), 0.0, model)
    k1, e1, p1 = qk.stored_energy(y, end_tau, model)
    works = dict(zip(qk.LEDGER_FIELDS, (float(v) for v in y[5:]), strict=True))
    work = {c: works[c] for c in CHANNELS[:5]}
    work.update(kinetic=k1 - k0, elastic=e1 - e0, potential=p1 - p0)
    mean_power = RenamedKeys(
        {
            name: float(value) / period
            for name, value in zip(qk.LEDGER_FIELDS, loop.last, strict=True)
        }
    )
    try:
        ledger = Ledger({"drive": works["drive"], **work})
    except SecondLawError as error:  # a step too long for the fastest dynamics
        raise _StepTooLong(f"quarter truck ({axle}, balancer={balancer}): {error}") from None
    residual = ledger.relative_residual
    if not abs(residual) <= LEDGER_TOLERANCE:  # a step too long for the fastest dynamics
        raise _StepTooLong(
            f"quarter truck ({axle}, balancer={balancer}) at {speed:.6g} m/s: the energy "
            f"ledger does not close (residual {residual:.3g} of the input work, tolerance "
            f"{LEDGER_TOLERANCE:g}): the RK4 step of {step:.3g} s is too long for the "
            "stiffest dynamics at this speed (the damper on the unsprung mass, the tyre slip)"
        )
    recorded = {name: records[:n_rec, i].copy() for i, name in enumerate(qk.RECORD_FIELDS)}
    series = time_series(
        {new: recorded[old] for old, new in SERIES_COLUMNS.items()}, recorded["t"], _OLD_SERIES
    )
    simulated = steps * step if settled >= 0 else duration
    refined = ""
    if refinement:
        refined = (
            f" (refined from {n // 2**refinement}: the ledger did not close to "
            f"{LEDGER_TOLERANCE:g} or the run diverged with longer steps)"
        )
    if settled >= 0:
        method = (
            f"RK4, {n} steps per revolution{refined} (dt = {step:.4g} s); periodic steady state "
            f"after {settled} revolutions ({settled * period:.4g} s); the remaining {skipped} "
            f"whole revolutions credited with the last revolution's work per channel; the final "
            f"{duration - (settled + skipped) * period:.4g} s stepped"
        )
    else:
        method = (
            f"RK4, {n} steps per revolution{refined} (dt = {step:.4g} s), stepped over the "
            "whole run"
        )
    return QuarterTruckResult(
        axle=axle,
        balancer=balancer,
        speed=speed,
        duration=duration,
        omega=omega,
        imbalance=eccentric,
        centred_mass=centred,
        input_work=works["drive"],
        ledger=ledger,
        mean_power=mean_power,
        method=method,
        time_step=step,
        simulated_time=simulated,
        extrapolated_revolutions=int(skipped),
        settled=settled >= 0,
        min_tire_force=float(recorded["tire_force"].min()),
        series=series,
        record_interval=stride * step,
    )


@dataclass(frozen=True)
class TruckWork:
    """Work of the whole truck: 4 drive + 4 trailer + 2 steer wheel ends (report 2.1.4).

    Attributes
    ----------
    balancer : bool
    total : float
        Total input work [J] (``sum_axle wheel_ends x input_work``).
    work : dict
        The ledger channels (:data:`CHANNELS`) summed the same way [J]; the old channel
        names read with a deprecation warning.
    axles : dict
        The :class:`QuarterTruckResult` of each axle.
    wheel_ends : dict
        Number of wheel ends per axle.
    """

    balancer: bool
    total: float
    work: dict = field(compare=False)
    axles: dict = field(compare=False, repr=False)
    wheel_ends: dict = field(compare=False)

    @property
    def total_kwh(self) -> float:
        """Total input work in kWh (the report's Table 1 unit)."""
        return from_si(self.total, "kWh")


def truck_work(
    speed: float,
    duration: float,
    balancer: bool,
    *,
    imbalance: float | None = None,
    damper_degradation: float = 0.3,
    truck: QuarterTruckParameters | None = None,
    **options,
) -> TruckWork:
    """Work of the truck's ten wheel ends with or without balancers (report Section 2.1.4).

    Parameters
    ----------
    speed, duration, balancer, imbalance, damper_degradation, truck
        As in :func:`simulate`.
    **options
        Passed on to :func:`simulate` (``steps_per_revolution``, ``extrapolate``, ...).

    Returns
    -------
    TruckWork
    """
    truck = _default_truck() if truck is None else truck
    results = {}
    counts = {}
    for axle in AXLES:
        results[axle] = simulate(
            axle,
            speed=speed,
            duration=duration,
            balancer=balancer,
            imbalance=imbalance,
            damper_degradation=damper_degradation,
            truck=truck,
            **options,
        )
        counts[axle] = truck.wheel_end(axle).wheel_ends
    total = sum(counts[a] * results[a].input_work for a in AXLES)
    work = RenamedKeys(
        {c: sum(counts[a] * float(results[a].ledger.energy[c]) for a in AXLES) for c in CHANNELS}
    )
    return TruckWork(
        balancer=bool(balancer), total=total, work=work, axles=results, wheel_ends=counts
    )


def savings(without: TruckWork | float, with_balancer: TruckWork | float) -> float:
    """Energy saving ``(W_o - W_n) / W_o`` [-] (report Section 2.1.4, as a fraction).

    Parameters
    ----------
    without, with_balancer : TruckWork or float
        Work without (W_o) and with (W_n) balancers, as :class:`TruckWork` or in J.
    """
    w_o = without.total if isinstance(without, TruckWork) else without
    w_n = with_balancer.total if isinstance(with_balancer, TruckWork) else with_balancer
    w_o = require_real("without", w_o, low=0.0, low_open=True, unit="J")
    w_n = require_real("with_balancer", w_n, low=0.0, unit="J")
    saving = (w_o - w_n) / w_o
    if not math.isfinite(saving):  # e.g. 1e-171 J against 1e137 J overflows
        raise ParameterError(
            "with_balancer", w_n, f"a work whose saving against without = {w_o!r} J is finite"
        )
    return saving


# The old names of RENAMED, for one release (chassis_lib.deprecation).
__getattr__ = renamed_attribute(__name__)
