"""Unit conversion at the edges of the library.

Parameter files in ``data/`` state the unit of every value in the form the source
prints it (``%``, ``deg``, ``kN``, ``lb``, ``mph`` ...). :func:`to_si` converts such a
value once, at load time, so that everything inside :mod:`chassis_lib` is SI
(N, m, s, rad, kg, Pa, W, J). Plot labels convert back with :func:`from_si`.

The table is explicit on purpose: an unknown unit is an error, never a guess.
"""

from __future__ import annotations

import math

from chassis_lib.validation import ParameterError

__all__ = ["SI_UNITS", "from_si", "si_unit", "to_si"]

POUND_MASS = 0.45359237  # kg, exact by definition (international pound, 1959)
INCH = 0.0254  # m, exact
MILE = 1609.344  # m, exact
OUNCE_MASS = POUND_MASS / 16.0  # kg
STANDARD_GRAVITY = 9.80665  # m/s^2, exact (CGPM 1901)
US_GALLON = 3.785411784e-3  # m^3, exact

# unit as printed -> (factor to SI, SI unit). Bekker moduli keep their exponent in
# the unit text because n is soil dependent: N/m^(n+1) and N/m^(n+2).
_UNITS: dict[str, tuple[float, str]] = {
    "-": (1.0, "-"),
    "%": (0.01, "-"),
    "m": (1.0, "m"),
    "mm": (1e-3, "m"),
    "in": (INCH, "m"),
    "mi": (MILE, "m"),
    "s": (1.0, "s"),
    "h": (3600.0, "s"),
    "m/s": (1.0, "m/s"),
    "km/h": (1.0 / 3.6, "m/s"),
    "mph": (MILE / 3600.0, "m/s"),
    "kg": (1.0, "kg"),
    "lb": (POUND_MASS, "kg"),
    "oz": (OUNCE_MASS, "kg"),
    "N": (1.0, "N"),
    "kN": (1e3, "N"),
    "lbf": (POUND_MASS * STANDARD_GRAVITY, "N"),
    "N*m": (1.0, "N*m"),
    "kg*m^2": (1.0, "kg*m^2"),
    "Pa": (1.0, "Pa"),
    "N/m^2": (1.0, "Pa"),
    "kPa": (1e3, "Pa"),
    "N/m": (1.0, "N/m"),
    "kN/m": (1e3, "N/m"),
    "N/m^3": (1.0, "N/m^3"),
    "N/m^(n+1)": (1.0, "N/m^(n+1)"),
    "kN/m^(n+1)": (1e3, "N/m^(n+1)"),
    "N/m^(n+2)": (1.0, "N/m^(n+2)"),
    "kN/m^(n+2)": (1e3, "N/m^(n+2)"),
    "kg/m^3": (1.0, "kg/m^3"),
    "rad": (1.0, "rad"),
    "deg": (math.pi / 180.0, "rad"),
    "gal": (US_GALLON, "m^3"),
    # fleet economics of the centramatic executive summary
    # (chassis_lib.studies.centramatic_fleet); money stays in US dollars, the one non-SI
    # "unit" of the library
    "mpg": (MILE / US_GALLON, "m/m^3"),
    "USD": (1.0, "USD"),
    "USD/gal": (1.0 / US_GALLON, "USD/m^3"),
    "kg/gal": (1.0 / US_GALLON, "kg/m^3"),
    "lb/gal": (POUND_MASS / US_GALLON, "kg/m^3"),
    "g/gal": (1e-3 / US_GALLON, "kg/m^3"),
    "g/mi": (1e-3 / MILE, "kg/m"),
    "short_ton": (2000.0 * POUND_MASS, "kg"),
    "t": (1000.0, "kg"),
    "kWh": (3.6e6, "J"),
    # quarter-truck model of centramatic (chassis_lib.vehicles.quarter_truck, suspension)
    "N*s/m": (1.0, "N*s/m"),
    "1/s": (1.0, "1/s"),
    "1/s^2": (1.0, "1/s^2"),
    "kN*s/m": (1e3, "N*s/m"),
    "m^2": (1.0, "m^2"),
    "ft^2": ((12.0 * INCH) ** 2, "m^2"),
    "s/m": (1.0, "s/m"),
    # chassis loss sub-models of tum2016 (chassis_lib.losses)
    "um": (1e-6, "m"),
    "rpm": (2.0 * math.pi / 60.0, "rad/s"),
    "rad/s": (1.0, "rad/s"),
    "m/s^2": (1.0, "m/s^2"),
    "W": (1.0, "W"),
    "N*m/rad": (1.0, "N*m/rad"),
    "N/mm": (1e3, "N/m"),
    "N*m/sqrt(W)": (1.0, "N*m/sqrt(W)"),
    # kinematics and compliance of the tum2016 two-track model (chassis_lib.vehicles.two_track)
    "deg/m": (math.pi / 180.0, "rad/m"),
    "deg/kN": (math.pi / 180.0 / 1e3, "rad/N"),
    "1/deg": (180.0 / math.pi, "1/rad"),
}

#: The SI units the library works in (values of the conversion table).
SI_UNITS = frozenset(si for _, si in _UNITS.values())


def _lookup(unit: str) -> tuple[float, str]:
    try:
        return _UNITS[unit]
    except (KeyError, TypeError):  # an unknown unit, or no string at all
        raise ParameterError("unit", unit, "one of " + ", ".join(sorted(_UNITS))) from None


def _number(value: object) -> object:
    """Refuse what is no number or array of numbers ("12" would be repeated, not scaled)."""
    if isinstance(value, str | bytes | bool) or value is None:
        raise ParameterError("value", value, "a real number or an array of real numbers")
    return value


def to_si(value: float, unit: str) -> float:
    """Convert ``value`` given in ``unit`` to the library's SI unit.

    Parameters
    ----------
    value : float
        Value in the unit as printed by its source.
    unit : str
        Unit text, e.g. ``"%"``, ``"deg"``, ``"kN/m"``; see the table in this module.

    Returns
    -------
    float
        The value in SI (percentages become fractions, degrees radians).
    """
    factor, _ = _lookup(unit)
    return _number(value) * factor


def from_si(value: float, unit: str) -> float:
    """Convert an SI ``value`` back to ``unit`` (labels, tables): the inverse of :func:`to_si`."""
    factor, _ = _lookup(unit)
    return _number(value) / factor


def si_unit(unit: str) -> str:
    """Return the SI unit that ``unit`` converts to, e.g. ``si_unit("deg") == "rad"``."""
    return _lookup(unit)[1]
