"""Where the energy goes, three vehicles side by side: one ledger vocabulary for all three.

Every vehicle of the library books its energy under the names of
:data:`chassis_lib.ledger.REGISTRY`, so the three papers' vehicles can be read on one
ledger: the Visio.M over the WLTC (tum2016, :func:`visio_m_wltc`), the class 8 truck at
57.5 mph (centramatic, :func:`class8_truck`) and the off-road truck on each soil at its
best torque bias (stefanow2025, :func:`offroad_truck`). Each is a :class:`VehicleLedger`:
the run's :class:`~chassis_lib.ledger.Ledger` in J with the distance and the mass, so
that :func:`comparison_table` gives each channel group (:data:`COMPARISON_GROUPS`) as a
share of the energy put in, per km and per tonne-km.

The three models draw their boundaries at different places, and the shares are of what
each puts in (the ledger's sources): the Visio.M's drive is the mechanical work at the
differential outputs net of recuperation (its drive shafts and everything downstream are
in the ledger, its battery, machine and gearbox are not), the class 8 truck's is the
torque that holds its ten wheel ends at the preset speed (no drivetrain, no bearings, the
whole truck's aerodynamic drag carried by the steer axle as in the report), and the
off-road truck's is the transfer case's input M_I omega_0 (its differential is in the
ledger). :data:`BOUNDARIES` says so in words, for the tables.

:func:`rolling_resistance_lever` carries one lever over, the one whose physics is the same
on two vehicles: tum2016's rolling-resistance coefficient of future tyres (Section 3.4.1,
``data/tum2016/potentials.toml``) on the Visio.M (the Fig. 13 variant) and on the class 8
truck (its tyres' mu_r set to the same coefficient).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

import pandas as pd

from chassis_lib.ledger import Ledger
from chassis_lib.paths import REPOSITORY_ROOT
from chassis_lib.scorecard import SCORECARD_SUFFIX, read_scorecard
from chassis_lib.soil import Soil, load_soil
from chassis_lib.studies.tum2016 import drive_summary, load_potentials
from chassis_lib.units import STANDARD_GRAVITY
from chassis_lib.validation import ParameterError, require_choice, require_real
from chassis_lib.vehicles import offroad_truck as _offroad
from chassis_lib.vehicles import quarter_truck as _quarter
from chassis_lib.vehicles.two_track import load_vehicle

__all__ = [
    "BOUNDARIES",
    "COMPARISON_GROUPS",
    "MEASURES",
    "VehicleLedger",
    "class8_truck",
    "committed_result",
    "comparison_table",
    "group_energy",
    "offroad_truck",
    "rolling_resistance_lever",
    "run_table",
    "visio_m_wltc",
]

#: The channel groups of the comparison, each a tuple of registry names. Physically alike
#: channels of the three vehicles share a group: the soil's compaction and bulldozing are
#: the off-road wheel's motion resistance (the tyre's rolling resistance on a road), the
#: soil's shear slip is its slip. Every source-free channel of the three vehicles is in
#: exactly one group (a test checks it).
COMPARISON_GROUPS: Mapping[str, tuple[str, ...]] = {
    "rolling resistance (tyre)": ("rolling_resistance",),
    "motion resistance (soil compaction, bulldozing)": ("compaction", "bulldozing"),
    "slip (tyre, soil shear)": ("tire_longitudinal_slip", "tire_lateral_slip", "shear_slip"),
    "tyre camber, toe, vertical damping": ("tire_camber", "tire_toe", "tire_damping"),
    "dampers": ("dampers",),
    "bearings, drive shafts, caliper drag, steering": (
        "bearings",
        "drive_shafts",
        "brake_drag",
        "power_steering",
    ),
    "transfer-case differential": ("differential",),
    "aerodynamic drag": ("aerodynamic_drag",),
    "friction brakes": ("brakes",),
    "drawbar work (delivered)": ("drawbar",),
    "stored energy (change)": (
        "kinetic",
        "kinetic_vehicle",
        "kinetic_axles",
        "potential",
        "elastic",
    ),
}

#: Where each vehicle's model puts in its energy (the base of the shares).
BOUNDARIES: Mapping[str, str] = {
    "Visio.M": "mechanical work at the differential outputs, net of recuperation, with the "
    "steering work (tum2016)",
    "class 8 truck": "torque at the ten wheel ends that holds the preset speed (centramatic)",
    "off-road truck": "transfer-case input M_I omega_0 (stefanow2025 Eq. 23)",
}

#: What :func:`comparison_table` can show.
MEASURES = ("share", "Wh/km", "Wh/(t km)")

_WH = 3600.0


@dataclass(frozen=True, eq=False)
class VehicleLedger:
    """One vehicle's run on the shared ledger.

    Attributes
    ----------
    vehicle : str
        A key of :data:`BOUNDARIES`, with a qualifier after a comma (``"off-road truck,
        sand"``).
    ledger : Ledger
        Energy per channel over the run [J].
    distance : float
        Distance covered [m] > 0.
    mass : float
        Vehicle mass [kg] > 0 (the test mass of the run).
    source : str
        The notebook or paper item the run restates.
    """

    vehicle: str
    ledger: Ledger
    distance: float
    mass: float
    source: str

    def __post_init__(self) -> None:
        if not isinstance(self.ledger, Ledger) or self.ledger.unit != "J":
            raise ParameterError("ledger", self.ledger, "a Ledger in J (a run)")
        require_real("distance", self.distance, low=0.0, low_open=True, unit="m")
        require_real("mass", self.mass, low=0.0, low_open=True, unit="kg")

    def per_km(self, joules: float | pd.Series) -> float | pd.Series:
        """Energy per distance of the run [Wh/km]."""
        return joules / _WH / (self.distance / 1000.0)

    def per_tonne_km(self, joules: float | pd.Series) -> float | pd.Series:
        """Energy per tonne of the vehicle and km of the run [Wh/(t km)]."""
        return self.per_km(joules) / (self.mass / 1000.0)

    @property
    def boundary(self) -> str:
        """Where the model puts in its energy (:data:`BOUNDARIES`)."""
        return BOUNDARIES[self.vehicle.split(",")[0]]


def committed_result(paper: str, notebook: str, key: str) -> float:
    """The reproduced value of the row ``key`` in a paper notebook's committed scorecard
    (``notebooks/<paper>/<notebook>.scorecard.json``): what this chapter restates.

    Raises
    ------
    ParameterError
        If the file has no row of that key, or more than one.
    """
    path = REPOSITORY_ROOT / "notebooks" / paper / f"{notebook}{SCORECARD_SUFFIX}"
    rows = [r for r in read_scorecard(path) if r.key == key]
    if len(rows) != 1:
        raise ParameterError("key", key, f"the key of one row of {path.name}")
    return float(rows[0].reproduced)


def visio_m_wltc(**drive_options) -> VehicleLedger:
    """The Visio.M over the WLTC class 3, as Fig. 12 drives it (tum2016 Section 3.3).

    Parameters
    ----------
    **drive_options
        Passed on to :func:`chassis_lib.studies.tum2016.drive_summary` (default: the
        book's Fig. 12 drive, class B, normal driving, the calibrated caliper, 1 ms).
    """
    summary = drive_summary(**drive_options)
    mass = load_vehicle().main.mass
    return VehicleLedger(
        "Visio.M",
        Ledger(summary.energy),
        summary.distance,
        mass,
        "tum2016 Fig. 12 (fig12_loss_distribution)",
    )


def class8_truck(
    *,
    speed: float | None = None,
    duration: float | None = None,
    rolling_resistance: float | None = None,
    truck: _quarter.QuarterTruckParameters | None = None,
) -> VehicleLedger:
    """The class 8 truck without balancers at its speed, all ten wheel ends (centramatic
    Table 1's W_o run, report Section 2.1.4).

    Parameters
    ----------
    speed, duration : float, optional
        [m/s], [s]; default the report's 57.5 mph for 2 h (``data/centramatic``).
    rolling_resistance : float, optional
        The tyres' rolling-resistance coefficient mu_r [-] (the report's 0.005).
    truck : QuarterTruckParameters, optional
        Default ``data/centramatic``.
    """
    truck = _quarter.load_quarter_truck() if truck is None else truck
    if rolling_resistance is not None:
        mu_r = require_real("rolling_resistance", rolling_resistance, low=0.0, high=0.1)
        truck = replace(truck, tire=replace(truck.tire, rolling_resistance=mu_r))
    speed = truck.speed if speed is None else speed
    duration = truck.duration if duration is None else duration
    work = _quarter.truck_work(speed, duration, False, truck=truck, progress=False)
    energy = {"drive": work.total, **{c: work.work[c] for c in _quarter.CHANNELS}}
    return VehicleLedger(
        "class 8 truck",
        Ledger(energy),
        speed * duration,
        truck.gross_vehicle_weight,
        "centramatic Table 1, W_o (table1_work_savings)",
    )


def offroad_truck(
    soil: Soil | str,
    *,
    load_ratio: float = 0.5,
    drawbar_pull: float = 10000.0,
    mu_d: float = 0.1,
    distance: float = 1000.0,
    truck: _offroad.TruckParameters | None = None,
) -> VehicleLedger:
    """The off-road truck at its best torque bias beta_tb_opt (Eq. 28: locked), as a run of
    ``distance`` at the steady state (stefanow2025 Sections 2-3).

    Parameters
    ----------
    soil : Soil or str
        The soil (Table 2).
    load_ratio, drawbar_pull : float
        beta_lr [-] and R_D [N] of the operating point (default Fig. 9's 0.5 and 10 kN).
    mu_d : float
        Friction of the differential [-]; at beta_tb_opt the differential is locked and
        mu_d > 0 changes nothing.
    distance : float
        Distance over which the steady powers are booked [m].
    truck : TruckParameters, optional
        Default Table 1.

    Raises
    ------
    ParameterError
        If the soil does not carry the pull (no locked state).
    """
    soil = load_soil(soil) if isinstance(soil, str) else soil
    truck = _offroad.load_truck() if truck is None else truck
    distance = require_real("distance", distance, low=0.0, low_open=True, unit="m")
    locked = _offroad.locked_state(
        soil, load_ratio=load_ratio, drawbar_pull=drawbar_pull, truck=truck
    )
    if not locked.carried:
        raise ParameterError(
            "drawbar_pull", drawbar_pull, f"a pull that {soil.name} carries at beta_lr {load_ratio}"
        )
    point = _offroad.steady_state(
        soil,
        mu_d=mu_d,
        torque_bias=locked.optimal_torque_bias,
        load_ratio=load_ratio,
        drawbar_pull=drawbar_pull,
        truck=truck,
    )
    seconds = distance / truck.vehicle_speed
    energy = {n: float(p) * seconds for n, p in point.ledger.energy.items()}
    return VehicleLedger(
        f"off-road truck, {soil.name}",
        Ledger(energy),
        distance,
        truck.vehicle_weight / STANDARD_GRAVITY,
        f"stefanow2025 Eq. 28 at beta_lr {load_ratio:g}, R_D {drawbar_pull / 1e3:g} kN",
    )


def run_table(runs: Sequence[VehicleLedger]) -> pd.DataFrame:
    """What each run is: where its model puts in its energy, the distance [km], the mass
    [t], the energy put in [Wh/km] and the paper item it restates."""
    return pd.DataFrame(
        {
            "energy put in": [run.boundary for run in runs],
            "distance [km]": [run.distance / 1000.0 for run in runs],
            "mass [t]": [run.mass / 1000.0 for run in runs],
            "put in [Wh/km]": [run.per_km(run.ledger.sources) for run in runs],
            "restates": [run.source for run in runs],
        },
        index=pd.Index([run.vehicle for run in runs], name="vehicle"),
    )


def group_energy(run: VehicleLedger) -> pd.Series:
    """Energy of each :data:`COMPARISON_GROUPS` group and the ledger's residual [J].

    The groups and the residual sum to the sources (the ledger's closure).
    """
    energy = run.ledger.energy
    grouped = {
        group: math.fsum(float(energy.get(n, 0.0)) for n in names)
        for group, names in COMPARISON_GROUPS.items()
    }
    grouped["residual"] = run.ledger.residual
    return pd.Series(grouped, name=run.vehicle)


def comparison_table(runs: Sequence[VehicleLedger], measure: str = "share") -> pd.DataFrame:
    """Groups (rows) by vehicle (columns) in one :data:`MEASURES` measure.

    ``"share"``: of the energy put in (the ledger's sources) [-]; ``"Wh/km"``: per distance;
    ``"Wh/(t km)"``: per tonne-km. Groups that no vehicle books are dropped.
    """
    require_choice("measure", measure, MEASURES)
    columns = {}
    for run in runs:
        energy = group_energy(run)
        if measure == "share":
            columns[run.vehicle] = energy / run.ledger.sources
        elif measure == "Wh/km":
            columns[run.vehicle] = run.per_km(energy)
        else:
            columns[run.vehicle] = run.per_tonne_km(energy)
    table = pd.DataFrame(columns)
    booked = [g for g in table.index if g == "residual" or (table.loc[g] != 0.0).any()]
    return table.loc[booked]


def rolling_resistance_lever(
    visio_m: VehicleLedger,
    truck: VehicleLedger,
    *,
    drive_options: Mapping | None = None,
    truck_options: Mapping | None = None,
) -> pd.DataFrame:
    """tum2016's future-tyre coefficient (Section 3.4.1) on the Visio.M and the truck.

    The Visio.M is driven again with its tyre's QSY1 set to the coefficient (the Fig. 13
    variant ``rolling_resistance``, without its other changes: the variant has none), the
    truck with its tyres' mu_r set to it; both against the given baseline runs, which must
    have been made with the same ``drive_options`` (of :func:`visio_m_wltc`) and
    ``truck_options`` (of :func:`class8_truck`).

    Returns
    -------
    pandas.DataFrame
        Per vehicle: the coefficient before and after [-], the energy put in before and
        after [Wh/km], the rolling resistance before and after [Wh/km], and the saving of
        the energy put in [-].
    """
    coefficient = load_potentials().si_values()["rolling_resistance_coefficient"]
    base_truck = _quarter.load_quarter_truck()
    before = {
        "Visio.M": float(load_vehicle().tyre.parameters["QSY1"]),
        "class 8 truck": float(base_truck.tire.rolling_resistance),
    }
    after = {
        "Visio.M": visio_m_wltc(**{**dict(drive_options or {}), "variant": "rolling_resistance"}),
        "class 8 truck": class8_truck(rolling_resistance=coefficient, **dict(truck_options or {})),
    }
    rows = []
    for base in (visio_m, truck):
        new = after[base.vehicle]
        put_in, put_in_new = base.per_km(base.ledger.sources), new.per_km(new.ledger.sources)
        rolling = base.per_km(base.ledger.energy["rolling_resistance"])
        rolling_new = new.per_km(new.ledger.energy["rolling_resistance"])
        rows.append(
            {
                "vehicle": base.vehicle,
                "coefficient before": before[base.vehicle],
                "coefficient after": coefficient,
                "put in before [Wh/km]": put_in,
                "put in after [Wh/km]": put_in_new,
                "rolling resistance before [Wh/km]": rolling,
                "rolling resistance after [Wh/km]": rolling_new,
                "saving": 1.0 - put_in_new / put_in,
            }
        )
    return pd.DataFrame(rows).set_index("vehicle")
