"""Fleet economics of the centramatic executive summary: fuel, money and emissions saved.

The executive summary turns the 2.11 % energy saving of the report's Table 1 into fuel,
dollars and greenhouse gases for one truck and for the US class 8 fleet. This module
redoes that arithmetic from its stated inputs (``data/centramatic/economics.toml``,
section ``[inputs]``) and lists each stated figure (section ``[stated]``) beside the value
its inputs give, so that a figure which does not follow from them is flagged.

The arithmetic, with savings fraction :math:`f`:

* annual fuel use :math:`V_{yr} = s_{yr} / FE` (annual mileage over fuel economy);
* fuel saved per driving day :math:`f V_{day}`, per year :math:`f V_{yr}`;
* money saved: fuel saved times the fuel price;
* fleet fuel saved :math:`N f V_{yr}`; CO2 saved: fleet fuel times the CO2 factor per
  gallon; CH4 and N2O (per-mile factors): fleet fuel times fuel economy (the miles' worth
  of the fuel saved) times the factor per mile.

Departures and readings, stated rather than hidden:

* The summary equates the energy saved at the wheels (report Table 1) with the fuel
  saved; that holds only if the engine and driveline efficiency is the same with and
  without balancers. It is taken over as the summary's assumption.
* The summary gives both 71.5 gal per day and 125,000 mi / 6.5 mpg = 19,231 gal per
  year; together they imply 269 driving days a year, a number it never states. The
  annual figures here follow the mileage (as the summary's 406 gal does).
* EPA gives CH4 and N2O per vehicle-mile; a fuel saving does not shorten the miles
  driven. The factors are turned into per-gallon factors with the fuel economy, i.e.
  CH4 and N2O are assumed to scale with the fuel burned.
* "TONS" of CO2 is read both as short tons and as metric tonnes, and "NO2" both as
  N2O and as NOx (see :func:`summary_check`).

All quantities are SI inside (m, m^3, kg, s, J); money is in US dollars. Tables convert
to the summary's units (gal, mi, lb, short tons) at the edge.

References
----------
.. [1] Executive Summary of the Centramatic dynamic wheel balancer fuel savings, and
   P. Musunuru (ESI North America), "Energy Savings Using Centramatic Wheel Balancers".
.. [2] U.S. EPA Center for Corporate Climate Leadership, "GHG Emission Factors Hub",
   last modified 15 January 2025, Tables 2 and 4.
.. [3] 40 CFR Part 98, Subpart C, Table C-1 (default CO2 emission factors and high heat
   values).
.. [4] FHWA, Freight Facts and Figures 2004, Table 5-10, "Estimated National Average
   Vehicle Emissions Rates of Heavy-duty Vehicles".
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

import numpy as np
import pandas as pd

from chassis_lib.params import (
    ParameterTable,
    bounded,
    build,
    read_table,
    read_toml,
    validate_fields,
)
from chassis_lib.paths import data_dir
from chassis_lib.published import PublishedSet
from chassis_lib.units import from_si, to_si
from chassis_lib.validation import ParameterError, require_real

__all__ = [
    "ECONOMICS_FILE",
    "FleetEconomics",
    "FleetEconomicsParameters",
    "fleet_economics",
    "load_economics_parameters",
    "load_stated_figures",
    "summary_check",
    "summary_implied_inputs",
    "summary_published_keys",
]

#: Path of the economics table relative to ``data/``.
ECONOMICS_FILE = Path("centramatic") / "economics.toml"

_CALENDAR_DAYS = 365.0  # days in a (non-leap) year, for the "daily x 365" reading


@dataclass(frozen=True)
class FleetEconomicsParameters:
    """Inputs of the summary's fleet economics, with cited emission factors (SI units).

    Attributes
    ----------
    annual_mileage : float
        Distance driven by one truck per year [m] (125,000 mi).
    fuel_economy : float
        Distance per volume of fuel [m/m^3] (6.5 mpg).
    fuel_price : float
        Price of fuel [USD/m^3] ($3.25/gal).
    daily_fuel_use : float
        Fuel used by one truck per driving day [m^3] (71.5 gal).
    average_speed : float
        Average speed of the rig [m/s] (57.6 mph).
    fleet_size : float
        Number of class 8 trucks [-] (3,522,485).
    work_without_balancers, work_with_balancers : float
        Work done at all wheels in the report's 2 h scenario [J] (Table 1).
    co2_per_fuel : float
        CO2 emitted per volume of diesel burned [kg/m^3] (EPA 10.21 kg/gal).
    ch4_per_distance, n2o_per_distance : float
        CH4 and N2O emitted per vehicle distance [kg/m] (EPA, heavy-duty diesel).
    nox_per_distance : float
        NOx (as NO2) emitted per vehicle distance [kg/m] (FHWA 2003 average), only to
        test the "NO2" reading.
    table : ParameterTable or None
        The entries the set was loaded from, with their sources (not compared).
    """

    # Upper bounds: far beyond any truck (1.6e9 m = 1 million miles a year, 1 mpg = 4.3e5
    # m/m^3 at the low end, diesel is about 850 kg/m^3, so no fuel emits 1e4 kg/m^3 of CO2).
    annual_mileage: float = bounded(0.0, 1.6e9, low_open=True, unit="m")
    fuel_economy: float = bounded(0.0, 1e8, low_open=True, unit="m/m^3")
    fuel_price: float = bounded(0.0, 1e5, unit="USD/m^3")
    daily_fuel_use: float = bounded(0.0, 10.0, low_open=True, unit="m^3")
    average_speed: float = bounded(0.0, 100.0, low_open=True, unit="m/s")
    fleet_size: float = bounded(0.0, 1e9, unit="-")
    work_without_balancers: float = bounded(0.0, 1e12, low_open=True, unit="J")
    work_with_balancers: float = bounded(0.0, 1e12, unit="J")
    co2_per_fuel: float = bounded(0.0, 1e4, unit="kg/m^3")
    ch4_per_distance: float = bounded(0.0, 1.0, unit="kg/m")
    n2o_per_distance: float = bounded(0.0, 1.0, unit="kg/m")
    nox_per_distance: float = bounded(0.0, 1.0, unit="kg/m")
    table: ParameterTable | None = field(default=None, compare=False, repr=False)

    def __post_init__(self) -> None:
        validate_fields(self, "economics.")

    @property
    def annual_fuel_use(self) -> float:
        """Fuel used by one truck per year, annual mileage over fuel economy [m^3]."""
        return self.annual_mileage / self.fuel_economy

    @property
    def table_savings_fraction(self) -> float:
        """Energy saving of report Table 1, (W_o - W_n) / W_o [-]."""
        wo, wn = self.work_without_balancers, self.work_with_balancers
        return (wo - wn) / wo


@cache
def _economics_file() -> dict:
    return read_toml(data_dir() / ECONOMICS_FILE)


def load_economics_parameters() -> FleetEconomicsParameters:
    """Load the summary's inputs from ``data/centramatic/economics.toml`` (``[inputs]``).

    Returns
    -------
    FleetEconomicsParameters
        The validated, frozen set in SI units, carrying its parameter table.

    Raises
    ------
    ParameterError
        If an entry of the file is malformed or out of range (the message names it).
    """
    origin = f"{ECONOMICS_FILE.as_posix()}:[inputs]"
    table = read_table(_economics_file().get("inputs", {}), origin)
    return build(FleetEconomicsParameters, table.si_values(), origin, table=table)


def load_stated_figures() -> ParameterTable:
    """Load the figures the summary states (``[stated]`` of the economics file), in SI."""
    return read_table(_economics_file().get("stated", {}), f"{ECONOMICS_FILE.as_posix()}:[stated]")


@dataclass(frozen=True)
class FleetEconomics:
    """Fuel, money and emissions saved by a given fuel-saving fraction (SI units).

    Attributes
    ----------
    savings_fraction : float
        Fraction of the fuel saved [-].
    parameters : FleetEconomicsParameters
        The inputs used.
    annual_fuel_use : float
        Fuel used by one truck per year [m^3].
    implied_driving_days : float
        Annual fuel use over daily fuel use [-]: the driving days a year that the
        summary's 71.5 gal/day and 125,000 mi / 6.5 mpg imply together.
    fuel_saved_per_day, fuel_saved_per_year : float
        Fuel saved by one truck per driving day and per year [m^3].
    money_saved_per_day, money_saved_per_year : float
        Money saved by one truck per driving day and per year [USD].
    fleet_fuel_saved_per_year : float
        Fuel saved per year by the whole fleet [m^3].
    fleet_distance_equivalent : float
        Distance the fleet's saved fuel would drive at the fuel economy [m]; the
        activity the per-mile CH4, N2O and NOx factors are applied to.
    fleet_co2_saved_per_year, fleet_ch4_saved_per_year, fleet_n2o_saved_per_year : float
        Greenhouse gases not emitted per year by the fleet [kg].
    fleet_nox_saved_per_year : float
        NOx (as NO2) not emitted per year by the fleet [kg] (comparison only).
    """

    savings_fraction: float
    parameters: FleetEconomicsParameters = field(repr=False)
    annual_fuel_use: float
    implied_driving_days: float
    fuel_saved_per_day: float
    fuel_saved_per_year: float
    money_saved_per_day: float
    money_saved_per_year: float
    fleet_fuel_saved_per_year: float
    fleet_distance_equivalent: float
    fleet_co2_saved_per_year: float
    fleet_ch4_saved_per_year: float
    fleet_n2o_saved_per_year: float
    fleet_nox_saved_per_year: float

    def to_frame(self) -> pd.DataFrame:
        """Return every derived quantity in SI and in the summary's units.

        Returns
        -------
        pandas.DataFrame
            Indexed by quantity, with columns ``si_value``, ``si_unit``, ``value`` and
            ``unit`` (the summary's unit); CO2 appears once in short tons and once in
            metric tonnes.
        """
        rows = [
            ("annual fuel use per truck", self.annual_fuel_use, "m^3", "gal"),
            ("implied driving days per year", self.implied_driving_days, "-", "-"),
            ("fuel saved per truck per day", self.fuel_saved_per_day, "m^3", "gal"),
            ("fuel saved per truck per year", self.fuel_saved_per_year, "m^3", "gal"),
            ("money saved per truck per day", self.money_saved_per_day, "USD", "USD"),
            ("money saved per truck per year", self.money_saved_per_year, "USD", "USD"),
            ("fleet fuel saved per year", self.fleet_fuel_saved_per_year, "m^3", "gal"),
            ("fleet distance equivalent", self.fleet_distance_equivalent, "m", "mi"),
            ("fleet CO2 saved per year", self.fleet_co2_saved_per_year, "kg", "short_ton"),
            ("fleet CO2 saved per year (tonnes)", self.fleet_co2_saved_per_year, "kg", "t"),
            ("fleet CH4 saved per year", self.fleet_ch4_saved_per_year, "kg", "lb"),
            ("fleet N2O saved per year", self.fleet_n2o_saved_per_year, "kg", "lb"),
            ("fleet NOx saved per year", self.fleet_nox_saved_per_year, "kg", "lb"),
        ]
        return pd.DataFrame(
            {
                "si_value": [r[1] for r in rows],
                "si_unit": [r[2] for r in rows],
                "value": [from_si(r[1], r[3]) for r in rows],
                "unit": [r[3] for r in rows],
            },
            index=pd.Index([r[0] for r in rows], name="quantity"),
        )


def fleet_economics(
    savings_fraction: float, *, parameters: FleetEconomicsParameters | None = None
) -> FleetEconomics:
    """Fuel, money and emissions saved per truck and by the fleet, as in the summary.

    Parameters
    ----------
    savings_fraction : float
        Fraction of the fuel saved [-], in [0, 1); the summary's 2.11 % is 0.0211.
    parameters : FleetEconomicsParameters, optional
        Inputs; by default :func:`load_economics_parameters` (the summary's values and
        the cited EPA factors).

    Returns
    -------
    FleetEconomics
        Every derived quantity in SI (m^3, m, kg) and US dollars.

    Raises
    ------
    ParameterError
        If ``savings_fraction`` is not a finite number in [0, 1), or ``parameters`` is not
        a :class:`FleetEconomicsParameters`.

    Notes
    -----
    Annual quantities follow the annual mileage (125,000 mi / 6.5 mpg), daily ones the
    stated daily fuel use (71.5 gal); see the module docstring for why they disagree.
    CH4, N2O and NOx use per-mile factors applied to the miles' worth of fuel saved
    (fuel saved times fuel economy).
    """
    fraction = require_real("savings_fraction", savings_fraction, low=0.0, high=1.0, high_open=True)
    if parameters is None:
        parameters = load_economics_parameters()
    elif not isinstance(parameters, FleetEconomicsParameters):
        raise ParameterError("parameters", parameters, "a FleetEconomicsParameters or None")
    p = parameters
    annual = p.annual_fuel_use
    saved_day = fraction * p.daily_fuel_use
    saved_year = fraction * annual
    fleet_fuel = p.fleet_size * saved_year
    fleet_distance = fleet_fuel * p.fuel_economy
    return FleetEconomics(
        savings_fraction=fraction,
        parameters=p,
        annual_fuel_use=annual,
        implied_driving_days=annual / p.daily_fuel_use,
        fuel_saved_per_day=saved_day,
        fuel_saved_per_year=saved_year,
        money_saved_per_day=saved_day * p.fuel_price,
        money_saved_per_year=saved_year * p.fuel_price,
        fleet_fuel_saved_per_year=fleet_fuel,
        fleet_distance_equivalent=fleet_distance,
        fleet_co2_saved_per_year=fleet_fuel * p.co2_per_fuel,
        fleet_ch4_saved_per_year=fleet_distance * p.ch4_per_distance,
        fleet_n2o_saved_per_year=fleet_distance * p.n2o_per_distance,
        fleet_nox_saved_per_year=fleet_distance * p.nox_per_distance,
    )


# --- the summary's figures beside their inputs --------------------------------------------

_Values = dict[str, float]


@dataclass(frozen=True)
class _Check:
    """One stated figure, how to recompute it (in SI) and the gap allowed (display units)."""

    figure: str  # the summary's words
    stated_key: str  # entry of [stated]
    unit: str  # display unit of the row
    recompute: Callable[[FleetEconomicsParameters, _Values], float]
    inputs: str
    allowed: tuple[float, float]  # (lowest, highest) allowed gap recomputed - stated
    tolerance: str  # why that gap is allowed
    stated_unit: str | None = None  # reading of the stated number, if not its file unit
    note: str = ""


def _fleet_gallons(p: FleetEconomicsParameters, s: _Values) -> float:
    """The summary's chain: the stated 406 gal times the stated fleet size [m^3]."""
    return s["annual_fuel_saved"] * p.fleet_size


def _half_unit(value: float) -> tuple[float, float]:
    return (-value, value)


_CHECKS: tuple[_Check, ...] = (
    _Check(
        "2.11 % less fuel",
        "savings_fraction",
        "%",
        lambda p, s: p.table_savings_fraction,
        "(W_o - W_n) / W_o with W_o = 170.833 kWh, W_n = 167.222 kWh (report Table 1)",
        _half_unit(0.005),
        "rounding of the printed 2.11",
        note="Energy saved at the wheels, taken as fuel saved (constant engine efficiency).",
    ),
    _Check(
        "about 2,170 hours per year",
        "driving_hours",
        "h",
        lambda p, s: p.annual_mileage / p.average_speed,
        "125,000 mi / 57.6 mph",
        _half_unit(5.0),
        "'about' and a round ten: +-5 h",
        note="At the report's 57.5 mph the same mileage takes 2,174 h.",
    ),
    _Check(
        "a 2.11% savings equals 1.5 gallons daily",
        "daily_fuel_saved",
        "gal",
        lambda p, s: s["savings_fraction"] * p.daily_fuel_use,
        "2.11 % x 71.5 gal/day",
        _half_unit(0.05),
        "rounding of the printed 1.5",
    ),
    _Check(
        "roughly $5.00 every day",
        "daily_money_saved",
        "USD",
        lambda p, s: s["daily_fuel_saved"] * p.fuel_price,
        "1.5 gal/day x $3.25/gal",
        _half_unit(0.25),
        "'roughly': +-5 % of $5.00",
        note="Unrounded, 2.11 % x 71.5 gal x $3.25 = $4.90.",
    ),
    _Check(
        "annualized fuel savings is 406 gallons (from the mileage)",
        "annual_fuel_saved",
        "gal",
        lambda p, s: s["savings_fraction"] * p.annual_fuel_use,
        "2.11 % x 125,000 mi / 6.5 mpg (= 19,231 gal/yr)",
        _half_unit(0.5),
        "rounding of the printed 406",
    ),
    _Check(
        "annualized fuel savings is 406 gallons (daily use x 365 days)",
        "annual_fuel_saved",
        "gal",
        lambda p, s: s["savings_fraction"] * p.daily_fuel_use * _CALENDAR_DAYS,
        "2.11 % x 71.5 gal/day x 365 days",
        _half_unit(0.5),
        "rounding of the printed 406",
        note="406 gal follows from the mileage, not from 71.5 gal/day over a calendar year: "
        "the two inputs imply 269 driving days a year.",
    ),
    _Check(
        "about $1,312 per year, per truck",
        "annual_money_saved",
        "USD",
        lambda p, s: s["annual_fuel_saved"] * p.fuel_price,
        "406 gal x $3.25/gal",
        _half_unit(0.5),
        "rounding of the printed 1,312 (four figures: 'about' read as rounding)",
        note="$1,312 is what the rounded 1.5 gal/day gives over 269 days "
        "(1.5 x 3.25 x 269 = $1,311); 406 gal x $3.25 = $1,319.50.",
    ),
    _Check(
        "over 10,754,546 TONS of CO2 (short tons)",
        "fleet_co2_saved",
        "short_ton",
        lambda p, s: _fleet_gallons(p, s) * p.co2_per_fuel,
        "406 gal x 3,522,485 trucks x 10.21 kg CO2/gal (EPA)",
        _half_unit(0.5),
        "rounding of the printed figure",
        note="Implies 6.82 kg CO2/gal (15.0 lb/gal) instead of EPA's 10.21 kg/gal.",
    ),
    _Check(
        "over 10,754,546 TONS of CO2 (metric tonnes)",
        "fleet_co2_saved",
        "t",
        lambda p, s: _fleet_gallons(p, s) * p.co2_per_fuel,
        "406 gal x 3,522,485 trucks x 10.21 kg CO2/gal (EPA)",
        _half_unit(0.5),
        "rounding of the printed figure",
        stated_unit="t",
        note="Implies 7.52 kg CO2/gal instead of EPA's 10.21 kg/gal; 7.52 / 10.21 = 0.737 is "
        "within 0.1 % of 269 / 365, as if the 406 gal had been scaled once more by the "
        "implied driving days over a calendar year (the summary shows no working).",
    ),
    _Check(
        "294,934 lbs of CH4",
        "fleet_ch4_saved",
        "lb",
        lambda p, s: _fleet_gallons(p, s) * p.fuel_economy * p.ch4_per_distance,
        "406 gal x 3,522,485 trucks x 6.5 mpg x 0.0095 g CH4/mi (EPA, MY 2007-2022)",
        _half_unit(0.5),
        "rounding of the printed figure",
        note="Implies 0.0144 g/mi (0.094 g/gal); EPA's older-truck (1960-2006) factor is "
        "0.0051 g/mi.",
    ),
    _Check(
        "168,533,533 lbs of NO2, read as N2O",
        "fleet_no2_saved",
        "lb",
        lambda p, s: _fleet_gallons(p, s) * p.fuel_economy * p.n2o_per_distance,
        "406 gal x 3,522,485 trucks x 6.5 mpg x 0.0431 g N2O/mi (EPA, MY 2007-2022)",
        _half_unit(0.5),
        "rounding of the printed figure",
        note="Implies 8.2 g/mi (53 g/gal), 190 times EPA's N2O factor.",
    ),
    _Check(
        "168,533,533 lbs of NO2, read as NOx (as NO2)",
        "fleet_no2_saved",
        "lb",
        lambda p, s: _fleet_gallons(p, s) * p.fuel_economy * p.nox_per_distance,
        "406 gal x 3,522,485 trucks x 6.5 mpg x 13.92 g NOx/mi (FHWA, 2003 average)",
        _half_unit(0.5),
        "rounding of the printed figure",
        note="The implied 8.2 g/mi is of the order of heavy-duty diesel NOx rates, not N2O.",
    ),
    _Check(
        "more than 240 billion miles logged by heavy semi-trucks",
        "heavy_truck_miles",
        "mi",
        lambda p, s: p.fleet_size * p.annual_mileage,
        "3,522,485 trucks x 125,000 mi",
        (0.0, math.inf),
        "'more than': any excess",
        note="Satisfied as a bound, but 240 billion mi over 3,522,485 trucks is 68,000 mi "
        "per truck, not 125,000: the fleet figures assume every class 8 truck is a "
        "long-haul truck.",
    ),
)


def _inputs(
    parameters: FleetEconomicsParameters | None, stated: ParameterTable | None
) -> tuple[FleetEconomicsParameters, _Values, ParameterTable]:
    if parameters is None:
        parameters = load_economics_parameters()
    elif not isinstance(parameters, FleetEconomicsParameters):
        raise ParameterError("parameters", parameters, "a FleetEconomicsParameters or None")
    if stated is None:
        stated = load_stated_figures()
    elif not isinstance(stated, ParameterTable):
        raise ParameterError("stated", stated, "a ParameterTable of stated figures or None")
    values = stated.si_values()
    missing = sorted({c.stated_key for c in _CHECKS} - set(values))
    if missing:
        raise ParameterError("stated", sorted(values), "entries for " + ", ".join(missing))
    return parameters, values, stated


def summary_check(
    *, parameters: FleetEconomicsParameters | None = None, stated: ParameterTable | None = None
) -> pd.DataFrame:
    """List each figure of the executive summary beside the value its stated inputs give.

    Each row recomputes one figure the way the summary's text chains it (a figure built
    on an earlier stated figure uses that figure as printed, e.g. 406 gal for the
    money), with the cited emission factors where the summary names none.

    Parameters
    ----------
    parameters : FleetEconomicsParameters, optional
        Inputs; by default :func:`load_economics_parameters`.
    stated : ParameterTable, optional
        The stated figures; by default :func:`load_stated_figures`.

    Returns
    -------
    pandas.DataFrame
        One row per figure (and per reading, where the figure is ambiguous), with
        columns ``figure`` (the summary's words), ``unit``, ``stated``, ``recomputed``,
        ``gap`` (recomputed - stated, in ``unit``), ``relative_gap`` (gap / stated),
        ``follows`` (the gap is within ``tolerance``), ``flag`` (``not follows``),
        ``allowed_low`` and ``allowed_high`` (the gap the wording allows, in ``unit``),
        ``inputs`` (how it was recomputed), ``tolerance`` and ``note``.

    Raises
    ------
    ParameterError
        If an argument has the wrong type or a stated figure is missing.
    """
    p, s, table = _inputs(parameters, stated)
    rows = []
    for check in _CHECKS:
        stated_si = s[check.stated_key]
        if check.stated_unit is not None:  # the printed number read in another unit
            entry_unit = table.entries[check.stated_key].file_unit
            stated_si = to_si(from_si(stated_si, entry_unit), check.stated_unit)
        stated_value = from_si(stated_si, check.unit)
        recomputed = from_si(check.recompute(p, s), check.unit)
        gap = recomputed - stated_value
        low, high = check.allowed
        follows = bool(low <= gap <= high)
        rows.append(
            {
                "figure": check.figure,
                "unit": check.unit,
                "stated": stated_value,
                "recomputed": recomputed,
                "gap": gap,
                "relative_gap": gap / stated_value if stated_value else math.nan,
                "follows": follows,
                "flag": not follows,
                "allowed_low": low,
                "allowed_high": high,
                "inputs": check.inputs,
                "tolerance": check.tolerance,
                "note": check.note,
            }
        )
    return pd.DataFrame(rows)


def summary_implied_inputs(
    *, parameters: FleetEconomicsParameters | None = None, stated: ParameterTable | None = None
) -> pd.DataFrame:
    """Inputs the summary's figures imply but never state, beside the values they should be.

    Parameters
    ----------
    parameters : FleetEconomicsParameters, optional
        Inputs; by default :func:`load_economics_parameters`.
    stated : ParameterTable, optional
        The stated figures; by default :func:`load_stated_figures`.

    Returns
    -------
    pandas.DataFrame
        Columns ``quantity``, ``implied``, ``unit``, ``implied_by`` (the figures used),
        ``reference`` (the value to compare with, in ``unit``), ``reference_source`` and
        ``ratio`` (implied / reference).
    """
    p, s, _ = _inputs(parameters, stated)
    fleet_gallons = _fleet_gallons(p, s)
    fleet_distance = fleet_gallons * p.fuel_economy
    co2 = s["fleet_co2_saved"]
    co2_tonnes = to_si(from_si(co2, "short_ton"), "t")
    rows = [
        (
            "driving days per year",
            p.annual_fuel_use / p.daily_fuel_use,
            "-",
            "(125,000 mi / 6.5 mpg) / 71.5 gal/day",
            _CALENDAR_DAYS,
            "a calendar year",
        ),
        (
            "driving days per year",
            s["annual_fuel_saved"] / s["daily_fuel_saved"],
            "-",
            "406 gal/yr / 1.5 gal/day",
            _CALENDAR_DAYS,
            "a calendar year",
        ),
        (
            "driving hours per driving day",
            s["driving_hours"] / (p.annual_fuel_use / p.daily_fuel_use),
            "h",
            "2,170 h / 269 days",
            to_si(11.0, "h"),
            "FMCSA hours-of-service limit: 11 h driving per day (49 CFR 395.3)",
        ),
        (
            "average speed",
            p.annual_mileage / s["driving_hours"],
            "mph",
            "125,000 mi / 2,170 h",
            to_si(57.5, "mph"),
            "the report's scenario speed, 57.5 mph",
        ),
        (
            "fuel price",
            s["annual_money_saved"] / s["annual_fuel_saved"],
            "USD/gal",
            "$1,312 / 406 gal",
            p.fuel_price,
            "the summary's $3.25/gal",
        ),
        (
            "CO2 per gallon ('TONS' = short tons)",
            co2 / fleet_gallons,
            "kg/gal",
            "10,754,546 short tons / (406 gal x 3,522,485)",
            p.co2_per_fuel,
            "EPA GHG Emission Factors Hub 2025, Table 2",
        ),
        (
            "CO2 per gallon ('TONS' = metric tonnes)",
            co2_tonnes / fleet_gallons,
            "kg/gal",
            "10,754,546 t / (406 gal x 3,522,485)",
            p.co2_per_fuel,
            "EPA GHG Emission Factors Hub 2025, Table 2",
        ),
        (
            "CH4 per mile",
            s["fleet_ch4_saved"] / fleet_distance,
            "g/mi",
            "294,934 lb / (406 gal x 6.5 mpg x 3,522,485)",
            p.ch4_per_distance,
            "EPA GHG Emission Factors Hub 2025, Table 4 (MY 2007-2022)",
        ),
        (
            "'NO2' per mile, against N2O",
            s["fleet_no2_saved"] / fleet_distance,
            "g/mi",
            "168,533,533 lb / (406 gal x 6.5 mpg x 3,522,485)",
            p.n2o_per_distance,
            "EPA GHG Emission Factors Hub 2025, Table 4 (MY 2007-2022)",
        ),
        (
            "'NO2' per mile, against NOx",
            s["fleet_no2_saved"] / fleet_distance,
            "g/mi",
            "168,533,533 lb / (406 gal x 6.5 mpg x 3,522,485)",
            p.nox_per_distance,
            "FHWA Freight Facts and Figures 2004, Table 5-10 (2003 average)",
        ),
        (
            "annual mileage per truck",
            s["heavy_truck_miles"] / p.fleet_size,
            "mi",
            "240 billion mi / 3,522,485 trucks",
            p.annual_mileage,
            "the summary's 125,000 mi per truck",
        ),
    ]
    implied = [from_si(r[1], r[2]) if r[2] not in ("-",) else r[1] for r in rows]
    reference = [from_si(r[4], r[2]) if r[2] not in ("-",) else r[4] for r in rows]
    return pd.DataFrame(
        {
            "quantity": [r[0] for r in rows],
            "implied": implied,
            "unit": [r[2] if r[2] != "-" else "days" for r in rows],
            "implied_by": [r[3] for r in rows],
            "reference": reference,
            "reference_source": [r[5] for r in rows],
            "ratio": [i / ref for i, ref in zip(implied, reference, strict=True)],
        }
    )


def summary_published_keys(check: pd.DataFrame, published: PublishedSet) -> list[str]:
    """The ``published.toml`` key of each figure of :func:`summary_check`, by its value.

    A figure is matched to the executive summary's entry (a key starting ``summary_``,
    not a statement) whose value equals the figure as stated (``numpy.isclose`` with a
    relative 1e-9), so that the scorecard compares each figure with the entry the book
    quotes; ``economics.toml [stated]``, which :func:`summary_check` reads, holds the
    same numbers under its own keys.

    Parameters
    ----------
    check : pandas.DataFrame
        :func:`summary_check` (its ``stated`` and ``unit`` columns).
    published : PublishedSet
        ``load_published("centramatic")`` (or a scorecard's ``published``).

    Returns
    -------
    list of str
        One key per row of ``check``, in order; a figure no number entry states gets
        ``"(none stating <value> <unit>)"``, which no scorecard row accepts, so that the
        missing entry stops the notebook naming its value. So does the bound "more than
        240 billion miles", which ``published.toml`` holds as a statement
        (``summary_heavy_truck_miles``).
    """
    if not isinstance(check, pd.DataFrame) or not {"stated", "unit"} <= set(check.columns):
        raise ParameterError("check", check, "a summary_check table (stated and unit columns)")
    stated = {
        key: entry.value
        for key, entry in published.items()
        if key.startswith("summary_") and not entry.is_statement
    }
    keys = []
    for value, unit in zip(check["stated"], check["unit"], strict=True):
        matching = [k for k, v in stated.items() if np.isclose(v, value, rtol=1e-9)]
        keys.append(matching[0] if matching else f"(none stating {value:g} {unit})")
    return keys
