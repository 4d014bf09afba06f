"""The studies of tum2016. Part 2 runs on the two-track model: the verification
manoeuvres, the drive, the loss distribution (Fig. 12), the saving potentials (Fig. 13),
the gap attribution, the explorer's response surface and the book's own variations (road
classes, driving styles, the assumed parameters). Part 1 sweeps the component sub-models
of Section 3.2 on their own (the last list below).

The drive studies call :func:`chassis_lib.vehicles.two_track.simulate` or
:func:`~chassis_lib.vehicles.two_track.simulate_manoeuvre`; the notebooks only choose
parameters, and :mod:`chassis_lib.viz.tum2016` draws. The functions that
:func:`chassis_lib.sweep.sweep` runs in parallel (:func:`drive_summary`,
:func:`drive_case`, :func:`gap_case_drive`, :func:`lever_drive`) take plain, picklable
arguments and return a :class:`DriveSummary`.

* :data:`GAP_STEPS` and :func:`fig12_numbers`: the chain of assumptions from the book's
  first version to the paper's, one at a time, and the Fig. 12 numbers of each step
  (:func:`waterfall_frame`).
* :func:`stiffness_for_share`: the slip-stiffness scaling at which the tyre-slip share
  reaches a value (the paper's 15 %), by interpolation over a sweep.
* :func:`build_explorer_surface`, :func:`load_explorer_surface`,
  :func:`predict_losses`: the explorer's fast path, a response surface of the chassis
  losses over the levers, built from whole WLTC drives and checked against others
  (``python -m chassis_lib.studies.tum2016`` builds it).
* :func:`variation_band`: Fig. 12 with its range over the one-at-a-time variations of
  the assumed parameters; :func:`surface_check_table`: the response surface against
  whole drives.

The component sub-models of Section 3.2 as the notebooks sweep them (no two-track drive):

* wheel bearing (Fig. 2, Eqs. 7-10): :func:`cornering_load_case`,
  :func:`braking_load_case` (:class:`WheelLoadCase`) and the hub's equilibrium
  :func:`hub_equilibrium_residual`;
* drive shaft (Figs. 3-4, Eqs. 11-15): :func:`articulation_sweeps`
  (:class:`ArticulationSweeps`) and :func:`shift_form_difference`, the parallel against a
  loss-proportional shift of Eqs. 13-14;
* brake caliper (Table 2, Figs. 7-9): :func:`transfer_function_curves`
  (:class:`TransferFunctionCurves`), :func:`disc_rotation_study`
  (:class:`DiscRotationStudy`), :func:`drag_after_application` (:class:`ApplicationDrag`)
  and :func:`play_reset_pressure`.

References
----------
.. [1] tum2016, Sections 3.1 (verification), 3.3 (driving data), 3.4 (potentials),
   4 (results, Figs. 12-13).
.. [2] ISO 4138 (steady-state circular driving) and ISO 7401 (lateral transient
   response), as used in tum2016 Section 3.1 ([7], [8] of the paper).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from dataclasses import dataclass, replace
from functools import cache
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pandas as pd

from chassis_lib.losses.bearing import BearingLoads, WheelBearing, bearing_loads
from chassis_lib.losses.brake import (
    CaliperDrag,
    RotationResult,
    apply_brake,
    caliper_force_on_disc,
    disc_tilt,
    initial_state,
    residual_torque_over_rotation,
    transfer_function,
    upright_torque,
)
from chassis_lib.losses.driveshaft import (
    DriveShaft,
    JointAngles,
    articulation_angles,
    joint_efficiency,
)
from chassis_lib.params import ParameterTable, read_section
from chassis_lib.paths import data_dir
from chassis_lib.road import iso8608_profile, load_cycle, load_lateral_profiles
from chassis_lib.road.iso8608 import ROAD_CLASSES
from chassis_lib.sweep import sweep
from chassis_lib.tire.magic_formula import magic_formula
from chassis_lib.validation import ParameterError, require_choice, require_int, require_real
from chassis_lib.vehicles.manoeuvres import (
    CircularMetrics,
    StepSteerMetrics,
    constant_radius_metrics,
    step_steer_input,
    step_steer_metrics,
)
from chassis_lib.vehicles.two_track import (
    CHASSIS_CHANNELS,
    SimulationResult,
    TwoTrackVehicle,
    battery_consumption,
    load_vehicle,
    simulate,
    simulate_manoeuvre,
)

__all__ = [
    "BRAKE_MODELS",
    "DISTRIBUTION_GROUPS",
    "DRIVING_STYLES",
    "EXPLORER_LEVERS",
    "EXPLORER_SURFACE_FILE",
    "GAP_STEPS",
    "POTENTIALS",
    "SHARE_KEYS",
    "SURFACE_ROADS",
    "ApplicationDrag",
    "ArticulationSweeps",
    "ChassisShares",
    "CircularTest",
    "DiscRotationStudy",
    "DriveSummary",
    "StepSteerTest",
    "TransferFunctionCurves",
    "VariationBand",
    "WheelLoadCase",
    "articulation_sweeps",
    "braking_load_case",
    "build_explorer_surface",
    "chassis_shares",
    "constant_radius_test",
    "cornering_load_case",
    "disc_rotation_study",
    "drag_after_application",
    "drive_case",
    "drive_summary",
    "equal_thirds",
    "fig12_numbers",
    "gap_case_drive",
    "gap_step_drive",
    "hub_equilibrium_residual",
    "lever_drive",
    "load_explorer_surface",
    "load_potentials",
    "loss_distribution",
    "play_reset_pressure",
    "potential_effects",
    "potential_variants",
    "predict_losses",
    "shift_form_difference",
    "step_numbers",
    "step_steer_test",
    "stiffness_for_share",
    "summarise",
    "surface_check_table",
    "transfer_function_curves",
    "variation_band",
    "vehicle_variant",
    "waterfall_frame",
    "with_levers",
]

#: File of the Section 3.4 changes, relative to ``data/``.
POTENTIALS_FILE = Path("tum2016") / "potentials.toml"

#: The potentials of Fig. 13, in the paper's order: name -> (label, the ledger channels
#: whose change is the *primary* effect).
POTENTIALS = {
    "rolling_resistance": ("tyre rolling resistance f_R = 0.004", ("rolling_resistance",)),
    "cornering_stiffness": (
        "tyre slip: cornering stiffness of a 335/30R20",
        ("tire_lateral_slip", "tire_longitudinal_slip"),
    ),
    "damper_recuperation": ("dampers: recuperation, eta 77 %, +10 kg", ("dampers",)),
    "wheel_bearings": ("wheel bearings: friction -30 %", ("bearings",)),
    "drive_shafts": ("drive shafts: loss -30 %, mass -15 %", ("drive_shafts",)),
    "brake_drag": ("brake caliper drag eliminated, +25 kg", ("brake_drag",)),
}

#: The groups of Fig. 12 (right): group -> ledger channels.
DISTRIBUTION_GROUPS = {
    "rolling resistance": ("rolling_resistance",),
    "brake caliper drag": ("brake_drag",),
    "tyre slip": ("tire_lateral_slip", "tire_longitudinal_slip"),
    "tyre camber and toe": ("tire_camber", "tire_toe"),
    "bearings, dampers, steering, drive shafts": (
        "bearings",
        "dampers",
        "power_steering",
        "drive_shafts",
    ),
}

#: Driving styles of the book's variation: name -> (factor on the lateral-acceleration
#: limits of the substitute driver, factor k on the speed trace's time axis). The route is
#: the same: speeds are divided by k and accelerations by k^2 (a brisk driver, k < 1, is
#: faster and accelerates harder; the cap at the top speed still applies). "normal" is the
#: paper's case.
DRIVING_STYLES = {"gentle": (0.6, 1.2), "normal": (1.0, 1.0), "brisk": (1.5, 0.85)}


@cache
def load_potentials(path: Path | None = None) -> ParameterTable:
    """The Section 3.4 changes (``data/tum2016/potentials.toml``), SI values."""
    return read_section(path if path is not None else data_dir() / POTENTIALS_FILE)


def _cornering_scale(vehicle: TwoTrackVehicle, coefficient: float) -> float:
    """LKY that gives the tyre ``coefficient`` = K_ya / F_z [1/rad] at the front wheel's
    static load (the scale is linear in LKY): K_ya of the Magic Formula at that load, zero
    slip and camber, the tyre's nominal speed and inflation pressure."""
    load = vehicle.main.front_axle_load / 2.0
    kya = abs(float(magic_formula(vehicle.tyre, load).cornering_stiffness))
    return vehicle.tyre.parameters["LKY"] * coefficient * load / kya


def vehicle_variant(vehicle: TwoTrackVehicle, name: str) -> TwoTrackVehicle:
    """The vehicle with one Fig. 13 technology (a key of :data:`POTENTIALS`) or
    ``"baseline"`` (unchanged), with its primary change and its mass (Section 3.4)."""
    require_choice("name", name, ("baseline", *POTENTIALS))
    v = load_potentials().si_values()
    if name == "baseline":
        return vehicle
    if name == "rolling_resistance":
        tyre = vehicle.tyre.with_parameters(QSY1=v["rolling_resistance_coefficient"])
        return vehicle.with_changes(tyre=tyre, name=name)
    if name == "cornering_stiffness":
        lky = _cornering_scale(vehicle, v["cornering_coefficient_335_30R20"])
        return vehicle.with_changes(tyre=vehicle.tyre.with_parameters(LKY=lky), name=name)
    if name == "damper_recuperation":
        return vehicle.with_changes(
            damper_recuperation=v["damper_recuperation_efficiency"],
            extra_mass=vehicle.extra_mass + v["damper_recuperation_mass"],
            name=name,
        )
    if name == "wheel_bearings":
        bearing = replace(
            vehicle.bearing,
            friction_coefficient=vehicle.bearing.friction_coefficient
            * (1.0 - v["bearing_friction_reduction"]),
        )
        return vehicle.with_changes(bearing=bearing, name=name)
    if name == "drive_shafts":
        saved = 2.0 * vehicle.chassis.drive_shaft_mass * v["drive_shaft_mass_reduction"]
        return vehicle.with_changes(
            drive_shaft_loss_scale=vehicle.drive_shaft_loss_scale
            * (1.0 - v["drive_shaft_loss_reduction"]),
            extra_mass=vehicle.extra_mass - saved,
            name=name,
        )
    return vehicle.with_changes(
        brake_drag=False, extra_mass=vehicle.extra_mass + v["brake_drag_free_mass"], name=name
    )


def potential_variants(vehicle: TwoTrackVehicle | None = None) -> dict[str, TwoTrackVehicle]:
    """The baseline and every Fig. 13 variant of ``vehicle`` (default the Visio.M)."""
    base = vehicle if vehicle is not None else load_vehicle()
    return {name: vehicle_variant(base, name) for name in ("baseline", *POTENTIALS)}


# --- the drive ------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class DriveSummary:
    """What a drive leaves for the tables (picklable, small).

    Attributes
    ----------
    energy : pandas.Series
        Sources, recovered energy, losses and change of stored energy [J]
        (``SimulationResult.ledger.energy``).
    by_road_type : pandas.DataFrame
        The same per road type (rows), without the stored energy.
    distance : float
        Distance driven [m].
    consumption : float
        :attr:`SimulationResult.consumption` [J]: at the differential outputs.
    battery_consumption : float
        :attr:`SimulationResult.battery_consumption` [J]: at the battery (the paper's
        base).
    relative_residual : float
        The ledger's residual over its sources [-].
    label : str
        What was driven.
    distance_by_road_type : pandas.Series
        Distance driven per road type [m] (from the recorded speeds).
    """

    energy: pd.Series
    by_road_type: pd.DataFrame
    distance: float
    consumption: float
    battery_consumption: float
    relative_residual: float
    label: str
    distance_by_road_type: pd.Series | None = None

    @property
    def chassis_losses(self) -> pd.Series:
        """Chassis channels [J], dampers net of recovered energy."""
        e = self.energy[list(CHASSIS_CHANNELS)].copy()
        e["dampers"] -= self.energy["damper_recovered"]
        return e

    @property
    def chassis_share(self) -> float:
        """Chassis losses over the consumption at the differential outputs [-]."""
        return float(self.chassis_losses.sum() / self.consumption)

    @property
    def battery_share(self) -> float:
        """Chassis losses over the battery's energy [-]: Fig. 12 left on the paper's base
        (its 24 %: "vehicle energy consumption" with the drivetrain)."""
        return float(self.chassis_losses.sum() / self.battery_consumption)

    @property
    def itself(self) -> DriveSummary:
        """The summary itself: the output name that gives a sweep the whole object."""
        return self

    def per_km(self, joules: float | pd.Series) -> float | pd.Series:
        """Energy per distance [Wh/km]."""
        return joules / 3600.0 / (self.distance / 1000.0)


def summarise(result: SimulationResult, label: str = "") -> DriveSummary:
    """The :class:`DriveSummary` of a :func:`simulate` result."""
    table = result.ledger.intervals
    channels = [c for c in table.columns if c not in ("kinetic", "potential")]
    types = result.series["road_type"].to_numpy()
    by_type = table[channels].groupby(types).sum()
    time = pd.Series(result.series.index)
    interval = float(time.diff().median()) if len(result.series) > 1 else 0.0
    driven = (result.series["u"] * interval).groupby(types).sum()
    return DriveSummary(
        energy=result.ledger.energy,
        by_road_type=by_type,
        distance=result.distance,
        consumption=result.consumption,
        battery_consumption=result.battery_consumption,
        relative_residual=result.ledger.relative_residual,
        label=label,
        distance_by_road_type=driven,
    )


def _styled(cycle_name: str, style: str):
    cycle = load_cycle(cycle_name)
    profiles = load_lateral_profiles()
    lateral, stretch = DRIVING_STYLES[style]
    if style != "normal":
        profiles = {
            key: replace(p, lateral_acceleration_limit=p.lateral_acceleration_limit * lateral)
            for key, p in profiles.items()
        }
        # the same route in a different time: speeds / k, accelerations / k^2
        cycle = replace(
            cycle, name=f"{cycle.name} ({style})", time=cycle.time * stretch,
            speed=cycle.speed / stretch,
        )  # fmt: skip
    return cycle, profiles


#: Brake models of the studies: the calibrated off-brake behaviour (the default), or the
#: book's first version, in which the seals returned their whole elastic deflection after
#: a release (piston 250 um, caliper 105 um) and the driver did not brake at standstill.
BRAKE_MODELS = ("calibrated", "first")


def with_levers(
    vehicle: TwoTrackVehicle,
    *,
    regeneration: str = "powertrain",
    brake_model: str = "calibrated",
    brake_clearance: float | None = None,
    finger_clearance: float | None = None,
    tyre_stiffness: float = 1.0,
    rolling_resistance: float | None = None,
    damper_scale: float = 1.0,
) -> TwoTrackVehicle:
    """The vehicle with the levers of the gap attribution and the explorer set.

    Parameters
    ----------
    vehicle : TwoTrackVehicle
    regeneration : str
        A key of :data:`~chassis_lib.vehicles.two_track.REGENERATION_MODES`.
    brake_model : str
        A key of :data:`BRAKE_MODELS`.
    brake_clearance : float, optional
        Running clearance after a release from the calibration pressure [m] (the piston
        retraction is recalibrated to it, :func:`chassis_lib.losses.brake.calibrate_retraction`);
        default the calibrated 0.10 mm. Only with ``brake_model="calibrated"``.
    finger_clearance : float, optional
        The caliper retraction [m], the finger-side pad's own clearance after a release
        (default the data file's 0, no retraction of a floating caliper's finger side), at
        most the guide ring's elastic range (105 um) and the piston retraction. Only with
        ``brake_model="calibrated"``.
    tyre_stiffness : float
        Factor on the tyre's slip stiffnesses, the Magic Formula scaling factors LKX
        (longitudinal) and LKY (cornering) together [-], in [0.05, 5].
    rolling_resistance : float, optional
        Rolling-resistance coefficient, QSY1 of the tyre [-] (default the file's 0.010).
    damper_scale : float
        Factor on both damping rates of Table 1 [-], in [0.1, 5].
    """
    from chassis_lib.losses.brake import calibrate_retraction, load_brake_targets

    require_choice("brake_model", brake_model, BRAKE_MODELS)
    stiffness = require_real("tyre_stiffness", tyre_stiffness, low=0.05, high=5.0)
    scale = require_real("damper_scale", damper_scale, low=0.1, high=5.0)
    car = vehicle.with_changes(regeneration=regeneration)
    brake = car.brake
    if brake_model == "first":
        for name, value in (("brake_clearance", brake_clearance),
                            ("finger_clearance", finger_clearance)):  # fmt: skip
            if value is not None:
                raise ParameterError(name, value, "None with brake_model='first'")
        brake = replace(
            brake,
            piston_retraction=brake.piston_rollback,
            caliper_retraction=brake.caliper_rollback,
        )
        car = car.with_chassis(standstill_brake_pressure=0.0)
    elif brake_clearance is not None:
        clearance = require_real("brake_clearance", brake_clearance, low=0.0, high=1e-3, unit="m")
        pressure = load_brake_targets().si_values()["calibration_pressure"]
        brake = calibrate_retraction(brake, clearance, pressure)
    if brake_model == "calibrated" and finger_clearance is not None:
        finger = require_real("finger_clearance", finger_clearance, low=0.0, high=1e-3, unit="m")
        brake = replace(brake, caliper_retraction=finger)
    tyre = car.tyre
    values = {}
    if stiffness != 1.0:
        values["LKX"] = tyre.parameters["LKX"] * stiffness
        values["LKY"] = tyre.parameters["LKY"] * stiffness
    if rolling_resistance is not None:
        values["QSY1"] = require_real("rolling_resistance", rolling_resistance, low=0.0, high=0.05)
    if values:
        tyre = tyre.with_parameters(**values)
    damper = car.damper
    if scale != 1.0:
        damper = replace(
            damper,
            compression_rate=damper.compression_rate * scale,
            rebound_rate=damper.rebound_rate * scale,
        )
    return car.with_changes(brake=brake, tyre=tyre, damper=damper)


def drive_summary(
    variant: str = "baseline",
    *,
    road_class: str = "B",
    seed: int = 2016,
    cycle_name: str = "wltc_class3",
    style: str = "normal",
    dt: float | None = None,
    vehicle: TwoTrackVehicle | None = None,
    changes: Mapping[str, float] | None = None,
    regeneration: str = "powertrain",
    brake_model: str = "calibrated",
    brake_clearance: float | None = None,
    finger_clearance: float | None = None,
    tyre_stiffness: float = 1.0,
    rolling_resistance: float | None = None,
    damper_scale: float = 1.0,
    junctions: bool = True,
    lateral: bool = True,
) -> DriveSummary:
    """Drive one case and summarise it (the point function of the studies' sweeps).

    Parameters
    ----------
    variant : str
        ``"baseline"`` or a key of :data:`POTENTIALS`.
    road_class : str
        ISO 8608 class of the road, ``"A"`` to ``"H"``, or ``"smooth"``.
    seed : int
        Seed of the road profile.
    cycle_name : str
        Drive cycle (:func:`chassis_lib.road.load_cycle`).
    style : str
        A key of :data:`DRIVING_STYLES`.
    dt : float, optional
        Integration step [s] (default that of :func:`simulate`).
    vehicle : TwoTrackVehicle, optional
        Default the Visio.M.
    changes : mapping, optional
        Assumed chassis parameters to replace (SI), e.g. ``{"unsprung_mass_front": 25}``:
        the uncertainty study.
    regeneration, brake_model, brake_clearance, finger_clearance, tyre_stiffness,
    rolling_resistance, damper_scale
        The levers of :func:`with_levers` (applied before the variant).
    junctions : bool
        Junction turns in the lateral profile (:func:`chassis_lib.road.lateral_profile`).
    lateral : bool
        ``False``: the cycle driven straight (longitudinal dynamics only).
    """
    require_choice("road_class", road_class, (*ROAD_CLASSES, "smooth"))
    require_choice("style", style, DRIVING_STYLES)
    require_int("seed", seed, low=0)
    base = vehicle if vehicle is not None else load_vehicle()
    if changes:
        base = base.with_chassis(**dict(changes))
    base = with_levers(
        base, regeneration=regeneration, brake_model=brake_model,
        brake_clearance=brake_clearance, finger_clearance=finger_clearance,
        tyre_stiffness=tyre_stiffness,
        rolling_resistance=rolling_resistance, damper_scale=damper_scale,
    )  # fmt: skip
    car = vehicle_variant(base, variant)
    cycle, profiles = _styled(cycle_name, style)
    road = None
    if road_class != "smooth":
        track = 0.5 * (car.main.track_front + car.main.track_rear)
        length = cycle.total_distance + 50.0
        road = iso8608_profile(road_class, length, 0.05, seed, track_width=track)
    result = simulate(
        car, cycle, road, dt=dt, profiles=profiles, record_interval=1.0, progress=False,
        junctions=junctions, lateral=lateral,
    )  # fmt: skip
    label = f"{variant}, class {road_class}, {style}" + (f", {dict(changes)}" if changes else "")
    return summarise(result, label)


def drive_case(case: tuple) -> DriveSummary:
    """:func:`drive_summary` of ``case``, a tuple of (argument name, value) pairs.

    A tuple can index a :func:`chassis_lib.sweep.sweep`, so one sweep runs cases whose
    arguments differ (other steps, roads, styles, changes) where a sweep per argument would
    leave a core idle at the end of each; the drive is the one ``drive_summary(**case)``
    gives.
    """
    return drive_summary(**dict(case))


def equal_thirds(summary: DriveSummary) -> DriveSummary:
    """The drive re-weighted to equal distances of urban, rural and highway driving.

    tum2016's route "involved urban and rural roads as well as highways of equal lengths"
    (Section 3.3); the WLTC splits 33.7 / 30.8 / 35.5 %. Every channel per road type
    (:attr:`DriveSummary.by_road_type`) is scaled by ``(D / 3) / D_t`` and summed: the same
    driving per road type, in the paper's proportions. The stored energy (zero change over
    the WLTC's phases, which start and end at rest) and the route's potential energy are
    taken as zero.
    """
    driven = summary.distance_by_road_type
    if driven is None or summary.by_road_type.empty:
        raise ParameterError("summary", summary.label, "a summary with per-road-type data")
    weight = (driven.sum() / len(driven)) / driven
    energy = summary.by_road_type.mul(weight, axis=0).sum()
    energy["kinetic"] = 0.0
    energy["potential"] = 0.0
    consumption = float(energy["drive"] - energy["damper_recovered"] + energy["steering_supply"])
    return DriveSummary(
        energy=energy,
        by_road_type=summary.by_road_type.mul(weight, axis=0),
        distance=float(driven.sum()),
        consumption=consumption,
        battery_consumption=battery_consumption(energy),
        relative_residual=summary.relative_residual,
        label=summary.label + ", equal thirds",
        distance_by_road_type=driven * 0.0 + driven.sum() / len(driven),
    )


def loss_distribution(chassis_losses: pd.Series) -> pd.Series:
    """Shares of the Fig. 12 groups (:data:`DISTRIBUTION_GROUPS`) in the chassis losses [-]."""
    total = float(chassis_losses.sum())
    if not total > 0.0:
        raise ParameterError("chassis_losses", total, "a positive total")
    return pd.Series(
        {g: float(chassis_losses[list(c)].sum()) / total for g, c in DISTRIBUTION_GROUPS.items()}
    )


def potential_effects(
    summaries: Mapping[str, DriveSummary], base: str = "differential"
) -> pd.DataFrame:
    """Primary and secondary effects of each Fig. 13 variant against ``"baseline"``.

    Primary: the change of the variant's own channels (:data:`POTENTIALS`; for the
    recuperating damper the damper loss net of the recovered energy). Secondary: the
    change of the consumption not explained by it (more braking, more mass ...).
    Negative is a saving. Columns in J and in per cent of the baseline consumption.

    Parameters
    ----------
    summaries : mapping
        ``"baseline"`` and the variants' :class:`DriveSummary`.
    base : str
        ``"differential"``: the consumption at the differential outputs; ``"battery"``:
        at the battery (the paper's base). On the battery a joule saved at the wheels saves
        more: the primary effect is the channels' change times the baseline's ratio of
        battery to output energy, and the secondary effect the rest of the battery's change.
    """
    require_choice("base", base, ("differential", "battery"))
    ref = summaries["baseline"]

    def consumption(s: DriveSummary) -> float:
        return s.battery_consumption if base == "battery" else s.consumption

    factor = consumption(ref) / ref.consumption
    rows = {}
    for name, (label, channels) in POTENTIALS.items():
        if name not in summaries:
            continue
        s = summaries[name]
        primary = factor * float((s.chassis_losses - ref.chassis_losses)[list(channels)].sum())
        total = consumption(s) - consumption(ref)
        rows[name] = {
            "label": label,
            "primary [J]": primary,
            "secondary [J]": total - primary,
            "total [J]": total,
            "primary [%]": 100.0 * primary / consumption(ref),
            "secondary [%]": 100.0 * (total - primary) / consumption(ref),
            "total [%]": 100.0 * total / consumption(ref),
            "total [Wh/km]": ref.per_km(total),
        }
    return pd.DataFrame.from_dict(rows, orient="index")


# --- verification manoeuvres (Section 3.1) --------------------------------------------------


@dataclass(frozen=True, eq=False)
class CircularTest:
    """ISO 4138 constant-radius run and its evaluation."""

    result: SimulationResult
    metrics: CircularMetrics
    sideslip: np.ndarray


def constant_radius_test(
    vehicle: TwoTrackVehicle | None = None,
    *,
    radius: float = 40.0,
    start_speed: float = 4.0,
    acceleration: float = 0.05,
    duration: float = 300.0,
    dt: float | None = None,
) -> CircularTest:
    """Steady-state circular driving at constant radius (ISO 4138, tum2016: r = 40 m).

    The driver follows the yaw rate ``v / R`` while the speed rises slowly (quasi-steady,
    ``acceleration`` [m/s^2]) from ``start_speed`` [m/s] for ``duration`` [s] or until the
    vehicle cannot hold the circle.
    """
    car = vehicle if vehicle is not None else load_vehicle()
    r = require_real("radius", radius, low=5.0, high=1000.0, unit="m")
    v0 = require_real("start_speed", start_speed, low=0.5, high=50.0, unit="m/s")
    acc = require_real("acceleration", acceleration, low=0.0, high=1.0, unit="m/s^2")
    t_end = require_real("duration", duration, low=1.0, high=2000.0, unit="s")
    t = np.arange(0.0, t_end + 1e-9, 0.05)
    speed = v0 + acc * t
    yaw = speed / r * np.clip(t / 2.0, 0.0, 1.0)  # 2 s to turn in
    result = simulate_manoeuvre(
        car, time=t, speed=speed, yaw_rate=yaw, dt=dt, record_interval=0.05, progress=False
    )
    s = result.series
    steady = s.index > 5.0
    # hold the circle: the tracking error stays small (beyond that, the limit is reached)
    holding = steady & (
        np.abs(s.yaw_rate - s.lateral_reference) < 0.02 * np.abs(s.lateral_reference)
    )
    sideslip = np.arctan2(s.v.to_numpy(), s.u.to_numpy())
    metrics = constant_radius_metrics(
        s.ay.to_numpy()[holding],
        s.steering_wheel_angle.to_numpy()[holding],
        sideslip[holding],
        radius=r,
        wheelbase=car.main.wheelbase,
        steering_ratio=car.chassis.steering_ratio,
    )
    return CircularTest(result, metrics, sideslip)


@dataclass(frozen=True, eq=False)
class StepSteerTest:
    """ISO 7401 step-steer run and its evaluation."""

    result: SimulationResult
    steering_amplitude: float
    yaw_rate: StepSteerMetrics
    lateral_acceleration: StepSteerMetrics


def step_steer_test(
    vehicle: TwoTrackVehicle | None = None,
    *,
    speed: float = 80.0 / 3.6,
    lateral_acceleration: float = 4.0,
    rise_time: float = 0.15,
    start: float = 1.0,
    duration: float = 6.0,
    dt: float | None = None,
) -> StepSteerTest:
    """Step steer at constant speed (ISO 7401, tum2016: 80 km/h).

    The steering-wheel amplitude is chosen for a steady ``lateral_acceleration``
    [m/s^2] (ISO 7401 uses 4 m/s^2): runs at a trial angle give the gain, the angle is
    scaled by it until the steady value is within 0.5 % (at most four runs).
    """
    car = vehicle if vehicle is not None else load_vehicle()
    v = require_real("speed", speed, low=5.0, high=60.0, unit="m/s")
    ay = require_real("lateral_acceleration", lateral_acceleration, low=0.1, high=9.0)
    t = np.arange(0.0, duration + 1e-9, 0.001)
    amplitude = math.radians(20.0)
    for _ in range(4):  # fixed-point iteration on the gain; converges to < 0.5 % in 3-4
        steer = step_steer_input(t, amplitude, start=start, rise_time=rise_time)
        result = simulate_manoeuvre(
            car, time=t, speed=np.full_like(t, v), steering_wheel_angle=steer, dt=dt,
            record_interval=0.005, progress=False,
        )  # fmt: skip
        reached = float(result.series.ay.iloc[-200:].mean())
        if abs(reached / ay - 1.0) < 5e-3:
            break
        amplitude *= ay / reached
    s = result.series
    yaw = step_steer_metrics(
        s.index.to_numpy(), s.steering_wheel_angle.to_numpy(), s.yaw_rate.to_numpy()
    )
    lat = step_steer_metrics(s.index.to_numpy(), s.steering_wheel_angle.to_numpy(), s.ay.to_numpy())
    return StepSteerTest(result, float(s.steering_wheel_angle.iloc[-1]), yaw, lat)


# --- the gap attribution (Figs. 12-13) -----------------------------------------------------

#: The Fig. 12 numbers the attribution follows: name -> (published.toml key, label).
SHARE_KEYS = {
    "chassis share": ("fig12_chassis_share", "chassis losses / consumption"),
    "rolling resistance": ("fig12_rolling_share", "rolling resistance share"),
    "brake caliper drag": ("fig12_brake_drag_share", "brake caliper drag share"),
    "tyre slip": ("fig12_slip_share", "tyre slip share"),
    "bearings, dampers, steering, drive shafts": ("fig12_other_share", "other share"),
}

#: The chain of the gap attribution, from the book's first version to the paper's
#: assumptions, one step at a time (cumulative): name -> (label, the drive_summary
#: arguments of the step's drive, whether its drive is re-weighted to equal thirds of
#: urban, rural and highway driving, the consumption base). ``tyre_stiffness`` of the
#: ``soft_tyre`` step is filled in from the stiffness study (the scaling at which the
#: slip share is the paper's 15 %); its drive is the calibrated one with that tyre.
GAP_STEPS = {
    "first_version": (
        "the book's first version",
        {"brake_model": "first", "regeneration": "fixed", "junctions": False},
        False,
        "differential",
    ),
    "junctions": (
        "+ junction turns in town",
        {"brake_model": "first", "regeneration": "fixed", "junctions": True},
        False,
        "differential",
    ),
    "regeneration": (
        "+ regeneration by the powertrain",
        {"brake_model": "first", "regeneration": "powertrain", "junctions": True},
        False,
        "differential",
    ),
    "brake_calibration": (
        "+ caliper drag calibrated",
        {"brake_model": "calibrated", "regeneration": "powertrain", "junctions": True},
        False,
        "differential",
    ),
    "route_mix": (
        "+ equal thirds urban / rural / highway",
        {"brake_model": "calibrated", "regeneration": "powertrain", "junctions": True},
        True,
        "differential",
    ),
    "soft_tyre": (
        "+ a tyre soft enough for 15 % slip",
        {"brake_model": "calibrated", "regeneration": "powertrain", "junctions": True},
        True,
        "differential",
    ),
    "battery_base": (
        "+ the battery as the base",
        {"brake_model": "calibrated", "regeneration": "powertrain", "junctions": True},
        True,
        "battery",
    ),
}


def gap_step_drive(
    step: str,
    *,
    variant: str = "baseline",
    tyre_stiffness: float = 1.0,
    road_class: str = "B",
    seed: int = 2016,
    cycle_name: str = "wltc_class3",
    dt: float | None = None,
) -> DriveSummary:
    """The drive of one step of :data:`GAP_STEPS` (a plain function for
    :func:`chassis_lib.sweep.sweep`), of the baseline or a Fig. 13 ``variant``; the
    ``tyre_stiffness`` scaling applies to the ``soft_tyre`` step and after it."""
    require_choice("step", step, GAP_STEPS)
    _, kwargs, _, _ = GAP_STEPS[step]
    later = list(GAP_STEPS).index(step) >= list(GAP_STEPS).index("soft_tyre")
    return drive_summary(
        variant, road_class=road_class, seed=seed, cycle_name=cycle_name, dt=dt,
        tyre_stiffness=tyre_stiffness if later else 1.0, **kwargs,
    )  # fmt: skip


def gap_case_drive(case: tuple[str, str], **kwargs) -> DriveSummary:
    """:func:`gap_step_drive` of ``case = (step, variant)`` (one grid value of a sweep over
    chosen pairs, where a grid of steps times variants would run every combination)."""
    step, variant = case
    return gap_step_drive(step, variant=variant, **kwargs)


def step_numbers(step: str, summary: DriveSummary) -> pd.Series:
    """The Fig. 12 numbers of ``summary`` as the step reads them (re-weighted to equal
    thirds and on the battery's base where the step says so)."""
    require_choice("step", step, GAP_STEPS)
    _, _, thirds, base = GAP_STEPS[step]
    return fig12_numbers(equal_thirds(summary) if thirds else summary, base)


def fig12_numbers(summary: DriveSummary, base: str = "differential") -> pd.Series:
    """The Fig. 12 numbers of a drive [-]: the chassis share of the consumption on
    ``base`` (``"differential"`` outputs or ``"battery"``) and the groups' shares of the
    chassis losses (:data:`SHARE_KEYS`)."""
    require_choice("base", base, ("differential", "battery"))
    share = summary.battery_share if base == "battery" else summary.chassis_share
    groups = loss_distribution(summary.chassis_losses)
    return pd.Series({"chassis share": share, **{k: groups[k] for k in list(SHARE_KEYS)[1:]}})


def waterfall_frame(numbers: Mapping[str, pd.Series], paper: Mapping[str, float]) -> pd.DataFrame:
    """The attribution table: for each Fig. 12 number (rows) its value after every step
    (columns in the order of ``numbers``), the paper's value and the gap each step closes.

    Returns
    -------
    pandas.DataFrame
        Columns ``<step>`` (value after the step), ``paper``, ``gap first``, ``gap
        last``, ``closed by <step>`` (the part of the first gap the step closes: the
        change it makes towards the paper, negative when it widens the gap).
    """
    steps = list(numbers)
    table = pd.DataFrame({s: numbers[s] for s in steps})
    table["paper"] = pd.Series(paper)
    table["gap first"] = table[steps[0]] - table["paper"]
    table["gap last"] = table[steps[-1]] - table["paper"]
    for before, after in itertools.pairwise(steps):
        change = table[after] - table[before]
        table[f"closed by {after}"] = -change * np.sign(table["gap first"])
    return table


def stiffness_for_share(scales, shares, target: float) -> float:
    """The slip-stiffness scaling at which the slip share is ``target`` [-]: linear
    interpolation of the share over log(scaling), between the two sweep points that
    bracket it (the share falls as the stiffness rises).

    Raises
    ------
    ParameterError
        If the sweep does not bracket the target.
    """
    s = np.asarray(scales, dtype=float)
    y = np.asarray(shares, dtype=float)
    order = np.argsort(s)
    s, y = s[order], y[order]
    t = require_real("target", target, low=0.0, high=1.0)
    for k in range(s.size - 1):
        low, high = sorted((y[k], y[k + 1]))
        if low <= t <= high and y[k] != y[k + 1]:
            f = (t - y[k]) / (y[k + 1] - y[k])
            return float(math.exp(math.log(s[k]) + f * (math.log(s[k + 1]) - math.log(s[k]))))
    raise ParameterError("target", t, f"a share between {y.min():.3g} and {y.max():.3g}")


# --- the explorer's response surface ---------------------------------------------------------

#: File of the explorer's response surface, relative to ``data/``.
EXPLORER_SURFACE_FILE = Path("tum2016") / "explorer_surface.csv"

#: The continuous levers of the explorer: name -> (the default, the values the surface
#: holds besides it, unit label). Road class and driving style are the categorical
#: levers (every combination of ROAD_CLASSES A-D and DRIVING_STYLES is run).
EXPLORER_LEVERS = {
    "rolling_resistance": (0.010, (0.004, 0.007, 0.013, 0.016), "f_R [-]"),
    "finger_clearance": (0.0, (0.01e-3, 0.02e-3, 0.04e-3, 0.08e-3), "finger-pad clearance [m]"),
    "tyre_stiffness": (1.0, (0.35, 0.5, 0.7, 1.4), "slip stiffness x"),
    "damper_scale": (1.0, (0.5, 0.75, 1.5, 2.0), "damping x"),
}
#: The road classes of the response surface (with every driving style).
SURFACE_ROADS = ("A", "B", "C", "D")
_ENERGY = (*CHASSIS_CHANNELS, "damper_recovered", "aerodynamic_drag", "brakes", "drive", "battery")


def _surface_points() -> list[dict]:
    points = [
        {"road_class": r, "style": s, "lever": "", "value": math.nan}
        for r in SURFACE_ROADS
        for s in DRIVING_STYLES
    ]
    for lever, (_, values, _) in EXPLORER_LEVERS.items():
        points += [
            {"road_class": "B", "style": "normal", "lever": lever, "value": v} for v in values
        ]
    return points


def build_explorer_surface(
    path: Path | None = None, *, dt: float = 0.002, executor=None, only: tuple = ()
) -> pd.DataFrame:
    """Run the drives of the response surface and write them to ``path`` (default
    ``data/tum2016/explorer_surface.csv``).

    Every combination of road class (A-D) and driving style at the default levers, and
    each continuous lever of :data:`EXPLORER_LEVERS` at its values on class B, normal
    style: 28 whole WLTC drives (seed 2016) at ``dt`` [s], through
    :func:`chassis_lib.sweep.sweep` (``executor``: any ``concurrent.futures`` executor;
    default one process per core). Run it with ``python -m
    chassis_lib.studies.tum2016``. ``only``: levers to run again, keeping the
    other rows of the existing file (the drives are deterministic).

    Returns
    -------
    pandas.DataFrame
        One row per drive: the point and the energies of :data:`_ENERGY` [J].
    """
    out = path if path is not None else data_dir() / EXPLORER_SURFACE_FILE
    points = _surface_points()
    kept = pd.DataFrame()
    if only:
        old = load_explorer_surface(out)
        keep = old["lever"].isin([k for k in EXPLORER_LEVERS if k not in only]) | (
            old["lever"] == ""
        )
        kept = old[keep]
        points = [p for p in points if p["lever"] in only]
    cases = [tuple(sorted(_point_kwargs(p).items())) for p in points]
    table = sweep(
        lever_drive, {"case": cases}, outputs=["energy"], fixed={"dt": dt},
        executor=executor, progress=False,
    )  # fmt: skip
    rows = []
    for point, energy in zip(points, table["energy"], strict=True):
        rows.append({**point, **{c: float(energy[c]) for c in _ENERGY}})
    frame = pd.concat([kept, pd.DataFrame(rows)], ignore_index=True)
    header = (
        "# tum2016 explorer response surface: whole WLTC class 3 drives (capped at 120 km/h,\n"
        "# seed 2016) of the two-track model, energies in J per channel. Built by\n"
        "# chassis_lib.studies.tum2016.build_explorer_surface "
        f"(python -m chassis_lib.studies.tum2016), dt = {dt:g} s.\n"
    )
    out.write_text(header + frame.to_csv(index=False, float_format="%.9g"))
    return frame


def _point_kwargs(point: Mapping) -> dict:
    kwargs = {"road_class": point["road_class"], "style": point["style"]}
    if point["lever"]:
        kwargs[point["lever"]] = float(point["value"])
    return kwargs


def lever_drive(case: tuple, dt: float) -> DriveSummary:
    """The whole drive of one explorer point: ``case`` is a tuple of (name, value) pairs of
    :func:`drive_summary` arguments (hashable, for
    :func:`chassis_lib.sweep.sweep`)."""
    return drive_summary(dt=dt, **dict(case))


def load_explorer_surface(path: Path | None = None) -> pd.DataFrame:
    """The committed response surface (:func:`build_explorer_surface`)."""
    file = path if path is not None else data_dir() / EXPLORER_SURFACE_FILE
    if not file.is_file():
        raise ParameterError("path", str(file), "the response-surface file (build it first)")
    frame = pd.read_csv(file, comment="#")
    frame["lever"] = frame["lever"].fillna("")
    return frame


def predict_losses(
    surface: pd.DataFrame,
    *,
    road_class: str = "B",
    style: str = "normal",
    **levers: float,
) -> pd.Series:
    """Energies of a drive predicted from the response surface [J].

    ``E_c = E_c(road, style) x prod_k E_c(B, normal, lever_k) / E_c(B, normal)``: the
    channel's energy of the road-and-style drive at the default levers, times the ratio
    each continuous lever makes on class B with the normal style (linear interpolation
    between the surface's values, constant beyond them). A channel below 1 J in the
    reference drive is not scaled (camber, toe, steering are near zero).
    """
    require_choice("road_class", road_class, SURFACE_ROADS)
    require_choice("style", style, DRIVING_STYLES)
    plain = surface[surface["lever"] == ""]
    pick = plain[(plain["road_class"] == road_class) & (plain["style"] == style)]
    ref = plain[(plain["road_class"] == "B") & (plain["style"] == "normal")]
    if pick.empty or ref.empty:
        raise ParameterError("surface", "incomplete", "every road class and style at defaults")
    energy = pick.iloc[0][list(_ENERGY)].astype(float)
    base = ref.iloc[0][list(_ENERGY)].astype(float)
    for lever, value in levers.items():
        if lever not in EXPLORER_LEVERS:
            raise ParameterError(lever, value, "one of " + ", ".join(EXPLORER_LEVERS))
        default, _, _ = EXPLORER_LEVERS[lever]
        v = require_real(lever, value, low=0.0)
        rows = surface[surface["lever"] == lever].sort_values("value")
        xs = np.concatenate([rows["value"].to_numpy(float), [default]])
        ys = pd.concat([rows[list(_ENERGY)].astype(float), base.to_frame().T])
        order = np.argsort(xs)
        ratio = {}
        for c in _ENERGY:
            curve = ys[c].to_numpy(float)[order]
            ratio[c] = np.interp(v, xs[order], curve) / base[c] if abs(base[c]) >= 1.0 else 1.0
        energy = energy * pd.Series(ratio)
    return energy


class ChassisShares(NamedTuple):
    """The chassis losses of a set of energies and their shares of the consumption.

    Attributes
    ----------
    losses : pandas.Series
        The chassis channels (:data:`~chassis_lib.vehicles.two_track.CHASSIS_CHANNELS`),
        the dampers net of the recovered energy [J].
    differential : float
        Their sum over the energy at the differential outputs, net of the recovered
        energy [-].
    battery : float
        Their sum over the battery's energy, net of the recovered energy [-] (the paper's
        base).
    total : float
        Their sum [J].
    """

    losses: pd.Series
    differential: float
    battery: float
    total: float


def chassis_shares(energy: pd.Series) -> ChassisShares:
    """The chassis losses (dampers net of recovery) of ``energy`` [J] (the form of
    :func:`predict_losses` or :attr:`DriveSummary.energy`), their share at the differential
    outputs and at the battery, and their total (Fig. 12 left)."""
    chassis = energy[list(CHASSIS_CHANNELS)].copy()
    chassis["dampers"] -= energy["damper_recovered"]
    total = float(chassis.sum())
    diff = total / float(energy["drive"] - energy["damper_recovered"])
    batt = total / float(energy["battery"] - energy["damper_recovered"])
    return ChassisShares(chassis, diff, batt, total)


class VariationBand(NamedTuple):
    """Fig. 12 with the range over the one-at-a-time variations of the assumed parameters.

    Attributes
    ----------
    groups : pandas.DataFrame
        One row per group of :data:`DISTRIBUTION_GROUPS`: ``baseline [%]``, ``min [%]``,
        ``max [%]`` (the range over the baseline and the variations) and ``paper [%]``
        (NaN where the paper gives no value), shares of the chassis losses.
    share_low, share_high : float
        Range of the chassis share of the battery's energy over the baseline and the
        variations [%].
    """

    groups: pd.DataFrame
    share_low: float
    share_high: float


def variation_band(runs: pd.DataFrame, paper: Mapping[str, float]) -> VariationBand:
    """The range of Fig. 12 over the parameter variations of a drive table.

    Parameters
    ----------
    runs : pandas.DataFrame
        One row per drive, with the columns ``study`` (``"baseline"`` for the one
        baseline row, ``"parameter"`` for the variations), ``share, battery [%]`` and
        ``<group> [%]`` for every group of :data:`DISTRIBUTION_GROUPS`.
    paper : mapping
        The paper's share of each group it gives [-].
    """
    variation = runs[runs["study"] == "parameter"]
    base_row = runs[runs["study"] == "baseline"].iloc[0]
    groups = list(DISTRIBUTION_GROUPS)
    band = pd.DataFrame({
        "baseline [%]": [base_row[f"{g} [%]"] for g in groups],
        "min [%]": [min(base_row[f"{g} [%]"], variation[f"{g} [%]"].min()) for g in groups],
        "max [%]": [max(base_row[f"{g} [%]"], variation[f"{g} [%]"].max()) for g in groups],
        "paper [%]": [100 * paper[g] if g in paper else np.nan for g in groups],
    }, index=pd.Index(groups, name="group"))  # fmt: skip
    share_low = min(base_row["share, battery [%]"], variation["share, battery [%]"].min())
    share_high = max(base_row["share, battery [%]"], variation["share, battery [%]"].max())
    return VariationBand(band, share_low, share_high)


def surface_check_table(
    surface: pd.DataFrame, combinations: list[Mapping], drives: list[DriveSummary]
) -> pd.DataFrame:
    """The response surface of the explorer against whole drives.

    Parameters
    ----------
    surface : pandas.DataFrame
        The response surface (:func:`load_explorer_surface`).
    combinations : list of mapping
        Each with ``road_class``, ``style`` and any of :data:`EXPLORER_LEVERS` (SI).
    drives : list of DriveSummary
        The whole drive of each combination (:func:`lever_drive`).

    Returns
    -------
    pandas.DataFrame
        One row per combination, indexed by its settings: the chassis share of the
        battery's energy driven and predicted by the surface [%], and for every group of
        :data:`DISTRIBUTION_GROUPS` the driven minus the predicted share [percentage
        points].
    """
    rows = []
    for combo, drive in zip(combinations, drives, strict=True):
        kwargs = {k: v for k, v in combo.items() if k in EXPLORER_LEVERS}
        predicted = predict_losses(
            surface, road_class=combo["road_class"], style=combo["style"], **kwargs
        )
        chassis = predicted[[*drive.chassis_losses.index]].copy()
        chassis["dampers"] -= predicted["damper_recovered"]
        row = {
            "case": ", ".join(
                f"{k}={v:g}" if not isinstance(v, str) else f"{k}={v}" for k, v in combo.items()
            )
        }
        row["battery share, driven [%]"] = 100 * drive.battery_share
        row["battery share, surface [%]"] = (
            100 * chassis.sum() / (predicted["battery"] - predicted["damper_recovered"])
        )
        driven, surfaced = loss_distribution(drive.chassis_losses), loss_distribution(chassis)
        for g in driven.index:
            row[f"{g}: driven - surface [points]"] = 100 * (driven[g] - surfaced[g])
        rows.append(row)
    return pd.DataFrame(rows).set_index("case")


# --- The component sub-models of Section 3.2: wheel bearing, drive shaft, brake caliper ---


@dataclass(frozen=True)
class WheelLoadCase:
    """A sweep of the forces on one front-left wheel and the loads they put on its
    bearing (Fig. 2, Eqs. 8-10).

    Attributes
    ----------
    acceleration : ndarray
        The swept acceleration [g] (lateral: < 0 the left wheel is the outer wheel;
        longitudinal: the deceleration, >= 0).
    vertical_force, lateral_force, longitudinal_force : ndarray
        Wheel forces of the road on the tyre [N] (ISO-W; lateral outboard positive).
    brake_force_x, brake_force_z : ndarray
        Force of the pads on the disc in the hub frame [N] (zero when not braking).
    loads : BearingLoads
        The row loads and the drag torque of the bearing
        (:func:`chassis_lib.losses.bearing.bearing_loads`).
    """

    acceleration: np.ndarray
    vertical_force: np.ndarray
    lateral_force: np.ndarray
    longitudinal_force: np.ndarray
    brake_force_x: np.ndarray
    brake_force_z: np.ndarray
    loads: BearingLoads


def cornering_load_case(
    hub: WheelBearing,
    *,
    static_wheel_load: float,
    lateral_transfer_per_g: float,
    max_acceleration: float,
    n_points: int,
) -> WheelLoadCase:
    """Steady cornering of the front-left wheel over a lateral acceleration sweep.

    Parameters
    ----------
    hub : WheelBearing
    static_wheel_load : float
        Static load of the wheel [N].
    lateral_transfer_per_g : float
        Lateral load transfer of the wheel per g of lateral acceleration [N].
    max_acceleration : float
        The sweep runs from ``-max_acceleration`` to ``+max_acceleration`` [g].
    n_points : int
        Points of the sweep.

    Returns
    -------
    WheelLoadCase
        In a right turn (``a_y < 0``) the left wheel is the outer wheel and carries more;
        its load is clipped at zero (lift-off). The lateral force is proportional to the
        wheel's load, ``F_y = F_z a_y`` (outboard positive).
    """
    a_y = np.linspace(-max_acceleration, max_acceleration, n_points)
    fz = np.clip(static_wheel_load - lateral_transfer_per_g * a_y, 0.0, None)
    fy = fz * a_y
    zero = np.zeros_like(a_y)
    loads = bearing_loads(hub, vertical_force=fz, lateral_force=fy)
    return WheelLoadCase(a_y, fz, fy, zero, zero, zero, loads)


def braking_load_case(
    hub: WheelBearing,
    caliper: CaliperDrag,
    *,
    static_wheel_load: float,
    longitudinal_transfer_per_g: float,
    max_acceleration: float,
    n_points: int,
) -> WheelLoadCase:
    """Straight braking of the front-left wheel over a deceleration sweep.

    Parameters
    ----------
    hub : WheelBearing
    caliper : CaliperDrag
        The brake whose pads carry the braking torque (effective radius, caliper angle).
    static_wheel_load : float
        Static load of the wheel [N].
    longitudinal_transfer_per_g : float
        Longitudinal load transfer to the front wheel per g of deceleration [N].
    max_acceleration : float
        The sweep runs from 0 to ``max_acceleration`` of deceleration [g].
    n_points : int
        Points of the sweep.

    Returns
    -------
    WheelLoadCase
        ``F_x = -F_z a_x``; the braking torque ``-F_x r_stat`` acts at the caliper
        (:func:`chassis_lib.losses.brake.caliper_force_on_disc`).
    """
    a_x = np.linspace(0.0, max_acceleration, n_points)
    fz = static_wheel_load + longitudinal_transfer_per_g * a_x
    fx = -fz * a_x
    fbx, fbz = caliper_force_on_disc(
        -fx * hub.static_radius, caliper.effective_radius, caliper.caliper_angle
    )
    loads = bearing_loads(
        hub, vertical_force=fz, longitudinal_force=fx, brake_force_x=fbx, brake_force_z=fbz
    )
    return WheelLoadCase(a_x, fz, np.zeros_like(a_x), fx, fbx, fbz, loads)


def hub_equilibrium_residual(
    hub: WheelBearing, cornering: WheelLoadCase, braking: WheelLoadCase
) -> float:
    """The largest force [N] the row loads leave unbalanced on the hub over both sweeps:
    the forces along z' (cornering) and x' (braking), and the moments about the bearing
    centre c (Eqs. 8-9) divided by the row spacing ``a_bearing``. Zero up to rounding
    when the row loads are right."""
    a, s, r = hub.pressure_centre_distance, hub.bearing_offset, hub.static_radius
    sb = hub.brake_offset
    corner, fz, fy = cornering.loads, cornering.vertical_force, cornering.lateral_force
    brake, fx, fbx = braking.loads, braking.longitudinal_force, braking.brake_force_x
    force_z = corner.radial_outboard_z + corner.radial_inboard_z + fz
    moment_x = fy * r + fz * s + (corner.radial_outboard_z - corner.radial_inboard_z) * a / 2
    force_x = brake.radial_outboard_x + brake.radial_inboard_x + fx + fbx
    moment_z = -fx * s - fbx * sb - (brake.radial_outboard_x - brake.radial_inboard_x) * a / 2
    return float(
        max(
            np.abs(force_z).max(),
            np.abs(moment_x).max() / a,
            np.abs(force_x).max(),
            np.abs(moment_z).max() / a,
        )
    )


@dataclass(frozen=True)
class ArticulationSweeps:
    """The joint angles of the drive shaft over the wheel travel and over the steer
    (Fig. 3, Eqs. 11-12).

    Attributes
    ----------
    travel : ndarray
        Vertical wheel travel of the first sweep [m], bump positive (no steer).
    over_travel : JointAngles
        The angles over ``travel``.
    steer : ndarray
        Wheel steer angle of the second sweep [rad].
    levels : ndarray
        The three wheel travels of the steer sweep [m]: -1/2, 0 and +1/2 of the largest.
    over_steer : JointAngles
        The angles over ``steer`` (columns) at each of ``levels`` (rows).
    """

    travel: np.ndarray
    over_travel: JointAngles
    steer: np.ndarray
    levels: np.ndarray
    over_steer: JointAngles

    @property
    def design(self) -> int:
        """Index of the design position (zero travel) in ``travel`` (odd ``n_points``)."""
        return self.travel.size // 2


def articulation_sweeps(
    shaft: DriveShaft, *, max_wheel_travel: float, max_steer: float, n_points: int
) -> ArticulationSweeps:
    """The articulation angles of both joints over the wheel travel (no steer) and over
    the steer at three wheel travels.

    Parameters
    ----------
    shaft : DriveShaft
    max_wheel_travel : float
        The travel sweep runs from ``-max_wheel_travel`` to ``+max_wheel_travel`` [m].
    max_steer : float
        The steer sweep runs from ``-max_steer`` to ``+max_steer`` [rad].
    n_points : int
        Points of each sweep.
    """
    travel = np.linspace(-max_wheel_travel, max_wheel_travel, n_points)
    steer = np.linspace(-max_steer, max_steer, n_points)
    levels = np.array([-0.5, 0.0, 0.5]) * max_wheel_travel
    return ArticulationSweeps(
        travel=travel,
        over_travel=articulation_angles(shaft, wheel_travel=travel),
        steer=steer,
        levels=levels,
        over_steer=articulation_angles(shaft, wheel_travel=levels[:, None], steer=steer[None, :]),
    )


def shift_form_difference(
    shaft: DriveShaft, joint: str, angles, reference_angle: float, *, n_grid: int = 15
) -> float:
    """The largest difference [-] of a joint's efficiency between the paper's *parallel*
    shift with speed and torque (Eqs. 13-14) and a shift *proportional to the loss*
    that agrees with it at ``reference_angle``.

    Parameters
    ----------
    shaft : DriveShaft
    joint : str
        ``"tripod"`` or ``"ball"``.
    angles : array_like
        Articulation angles [rad] over which the difference is taken.
    reference_angle : float
        Angle of the measurements behind the shift (ref. [14] of tum2016: 7 deg) [rad].
    n_grid : int
        Points of the speed and of the torque grid over the shaft's assumed range of
        Eqs. 13-14 (``min_speed``-``max_speed``, ``min_torque``-``max_torque``).
    """
    speeds = np.linspace(shaft.min_speed, shaft.max_speed, n_grid)
    torques = np.linspace(shaft.min_torque, shaft.max_torque, n_grid)
    phi = np.asarray(angles)[:, None, None]
    base = joint_efficiency(shaft, joint, phi)
    parallel = joint_efficiency(shaft, joint, phi, torques[None, None, :], speeds[None, :, None])
    at_reference = joint_efficiency(shaft, joint, reference_angle)
    shifted = joint_efficiency(
        shaft, joint, reference_angle, torques[None, None, :], speeds[None, :, None]
    )
    proportional = 1 - (1 - base) * (1 - shifted) / (1 - at_reference)
    return float(np.abs(parallel - proportional).max())


@dataclass(frozen=True)
class TransferFunctionCurves:
    """The transfer function of the caliper (Table 2, Fig. 7): overlap of disc and pad to
    residual torque, loaded from zero on both sides, and a load-unload-reload loop.

    Attributes
    ----------
    overlap : ndarray
        Overlap of the monotonic loading [m].
    piston_side, finger_side : ndarray
        Residual torque along it [N m], piston-side and finger-side pad.
    loop_overlap : ndarray
        The loop's path [m]: up to the peak, back to zero, up again (three equal parts).
    loop_torque : ndarray
        Piston-side residual torque along the loop [N m].
    table2_overlap, table2_torque : ndarray
        The four points of Table 2 [m, N m]: the ends of the caliper seal's and of the
        piston seal's elastic range and end stop.
    """

    overlap: np.ndarray
    piston_side: np.ndarray
    finger_side: np.ndarray
    loop_overlap: np.ndarray
    loop_torque: np.ndarray
    table2_overlap: np.ndarray
    table2_torque: np.ndarray

    @property
    def loop_points(self) -> int:
        """Points of each part of the loop (loading, unloading, reloading)."""
        return self.loop_overlap.size // 3

    @property
    def loop_area(self) -> float:
        """Area of the load-unload loop [N m x m] (trapezoids): the work of the sliding
        seals, in torque times overlap (over ``torque_per_force``: joules)."""
        n = self.loop_points
        loop, path = self.loop_torque, self.loop_overlap
        return float(np.sum(0.5 * (loop[1 : 2 * n] + loop[: 2 * n - 1]) * np.diff(path[: 2 * n])))


def transfer_function_curves(
    caliper: CaliperDrag,
    *,
    max_overlap: float = 7e-3,
    n_points: int = 7001,
    loop_peak: float = 400e-6,
    loop_points: int = 500,
) -> TransferFunctionCurves:
    """The transfer function of Fig. 7 on both sides and a hysteresis loop of the
    piston side (:func:`chassis_lib.losses.brake.transfer_function`).

    Parameters
    ----------
    caliper : CaliperDrag
    max_overlap : float
        Largest overlap of the monotonic loading [m].
    n_points : int
        Points of the monotonic loading.
    loop_peak : float
        Peak overlap of the loop [m].
    loop_points : int
        Points of each part of the loop.
    """
    path = np.linspace(0.0, max_overlap, n_points)
    up = np.linspace(0.0, loop_peak, loop_points)
    loop_path = np.concatenate([up, up[::-1], up])
    return TransferFunctionCurves(
        overlap=path,
        piston_side=transfer_function(caliper, path),
        finger_side=transfer_function(caliper, path, side="finger"),
        loop_overlap=loop_path,
        loop_torque=transfer_function(caliper, loop_path),
        table2_overlap=np.array([caliper.caliper_seal_deformation, caliper.caliper_end_stop,
                                 caliper.piston_seal_deformation, caliper.piston_end_stop]),
        table2_torque=np.array([caliper.caliper_seal_torque, caliper.caliper_seal_torque,
                                caliper.piston_seal_torque, caliper.piston_seal_torque]),
    )  # fmt: skip


@dataclass(frozen=True)
class DiscRotationStudy:
    """Disc rotations after a brake application (Fig. 8), with the disc tilted by the
    torque on the upright (Eq. 16) and without.

    Attributes
    ----------
    caliper : CaliperDrag
        The brake.
    upright_torque_x, upright_torque_z : float
        Torques on the upright [N m] (:func:`chassis_lib.losses.brake.upright_torque`).
    tilt_x, tilt_z : float
        Tilt of the disc [rad] (:func:`chassis_lib.losses.brake.disc_tilt`).
    angles : ndarray
        Disc rotation of the run [rad], ``n_rotations`` turns.
    points_per_rotation : int
    start : ndarray
        Caliper state before the application.
    state : ndarray
        Caliper state after the application and release.
    disc_runout, thickness_variation : float
        Amplitudes of the disc's run-out and thickness variation [m].
    run, flat : RotationResult
        The rotations with the tilt and without it.
    """

    caliper: CaliperDrag
    upright_torque_x: float
    upright_torque_z: float
    tilt_x: float
    tilt_z: float
    angles: np.ndarray
    points_per_rotation: int
    start: np.ndarray
    state: np.ndarray
    disc_runout: float
    thickness_variation: float
    run: RotationResult
    flat: RotationResult

    @property
    def n_rotations(self) -> int:
        """Disc rotations of the run."""
        return self.angles.size // self.points_per_rotation

    @property
    def last(self) -> slice:
        """The points of the last (settled) rotation."""
        return slice(-self.points_per_rotation, None)

    @property
    def settled(self) -> np.ndarray:
        """Residual torque over the last rotation [N m]."""
        return self.run.torque[self.last]

    @property
    def first(self) -> np.ndarray:
        """Residual torque over the first rotation [N m]."""
        return self.run.torque[: self.points_per_rotation]

    @property
    def rise_points(self) -> int:
        """Points of the settled rotation from its lowest to its highest torque (the
        rise; the fall takes the rest of the turn)."""
        settled = self.settled
        return (int(np.argmax(settled)) - int(np.argmin(settled))) % self.points_per_rotation

    def rotation(self, state) -> RotationResult:
        """The rotation of this study (same angles, tilt, run-out and thickness
        variation) from another caliper ``state``."""
        return residual_torque_over_rotation(
            self.caliper, self.angles, state=state, tilt_x=self.tilt_x, tilt_z=self.tilt_z,
            disc_runout=self.disc_runout, thickness_variation=self.thickness_variation,
        )  # fmt: skip


def disc_rotation_study(
    caliper: CaliperDrag,
    hub: WheelBearing,
    *,
    vertical_force: float,
    lateral_force: float,
    pressure: float,
    disc_runout: float,
    thickness_variation: float,
    n_rotations: int,
    points_per_rotation: int,
    initial_play: float = 300e-6,
) -> DiscRotationStudy:
    """The residual torque over ``n_rotations`` disc turns after a brake application at
    ``pressure`` (Fig. 8), the disc tilted by the wheel forces (Eq. 16) and untilted.

    Parameters
    ----------
    caliper : CaliperDrag
    hub : WheelBearing
        Static radius and bearing offset of the lever arms of Eq. 16.
    vertical_force, lateral_force : float
        Wheel forces [N] (cornering, outer wheel: lateral force inboard, negative).
    pressure : float
        Brake pressure of the application [Pa].
    disc_runout, thickness_variation : float
        Amplitudes of the disc's lateral run-out and thickness variation [m].
    n_rotations, points_per_rotation : int
        Disc turns of the run and points per turn.
    initial_play : float
        Play of both pads before the application [m].
    """
    t_x, t_z = upright_torque(
        vertical_force=vertical_force,
        lateral_force=lateral_force,
        static_radius=hub.static_radius,
        bearing_offset=hub.bearing_offset,
    )
    tilt_x, tilt_z = disc_tilt(caliper, t_x, t_z)
    angles = np.linspace(
        0.0, 2 * np.pi * n_rotations, points_per_rotation * n_rotations, endpoint=False
    )
    start = initial_state(initial_play, initial_play)
    after = apply_brake(caliper, start, pressure)
    surface = {"disc_runout": disc_runout, "thickness_variation": thickness_variation}
    run = residual_torque_over_rotation(
        caliper, angles, state=after, tilt_x=float(tilt_x), tilt_z=float(tilt_z), **surface
    )
    flat = residual_torque_over_rotation(caliper, angles, state=after, **surface)
    return DiscRotationStudy(
        caliper=caliper, upright_torque_x=float(t_x), upright_torque_z=float(t_z),
        tilt_x=float(tilt_x), tilt_z=float(tilt_z), angles=angles,
        points_per_rotation=points_per_rotation, start=start, state=after,
        disc_runout=disc_runout, thickness_variation=thickness_variation,
        run=run, flat=flat,
    )  # fmt: skip


class ApplicationDrag(NamedTuple):
    """Mean residual torque after brake applications at increasing pressure (Fig. 9).

    Attributes
    ----------
    pressure : ndarray
        Application pressures [Pa].
    first_rotation : ndarray
        Mean residual torque over the first disc turn after the release [N m].
    settled : ndarray
        Mean residual torque over the last turn of the run [N m].
    """

    pressure: np.ndarray
    first_rotation: np.ndarray
    settled: np.ndarray


def drag_after_application(study: DiscRotationStudy, pressures) -> ApplicationDrag:
    """The residual torque after applying the brake at each of ``pressures`` [Pa] from
    the study's state before its application, over the study's rotations (tilt,
    run-out and thickness variation of Fig. 8)."""
    caliper = study.caliper
    pressures = np.asarray(pressures, dtype=float)
    settled = np.empty_like(pressures)
    first = np.empty_like(pressures)
    for k, pressure in enumerate(pressures):
        result = study.rotation(apply_brake(caliper, study.start, pressure))
        settled[k] = result.torque[study.last].mean()
        first[k] = result.torque[: study.points_per_rotation].mean()
    return ApplicationDrag(pressures, first, settled)


def play_reset_pressure(caliper: CaliperDrag) -> float:
    """Brake pressure [Pa] above which an application resets the play: the piston force
    exceeds the piston seal's friction (Fig. 9)."""
    return caliper.piston_seal_torque / caliper.torque_per_force / caliper.piston_area


if __name__ == "__main__":  # pragma: no cover - the surface is built by hand
    build_explorer_surface()
    print(f"wrote {data_dir() / EXPLORER_SURFACE_FILE}")
