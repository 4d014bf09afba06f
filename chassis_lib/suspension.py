"""Spring and shock absorber of the centramatic quarter-truck models (Sections 2.1.1-2.1.2).

* The **spring** is linear, ``F = k dx`` (centramatic Section 2.1.1), with ``k`` set by a
  full-load compression of 4 in under the quarter axle load: :func:`spring_rate`.
* The **damper** is non-linear, ``F = dv bCurve(dv)`` (Section 2.1.2), where ``bCurve`` is a
  tabulated damping coefficient, interpolated linearly inside the table and extrapolated
  linearly outside +-0.06 m/s (:func:`damper_curve_force`). The report's curve (its Figure 5) is
  not given numerically; the curve in ``data/centramatic/damper.toml`` is **assumed**: the
  coefficient ``b = F/v`` of the MAN Kat1 heavy-truck damper of Project Chrono (BSD-3,
  ``data/centramatic/MAN_Kat1_shock_table.csv``), see :func:`load_damper_curve`.
* The damping is multiplied by ``(1 - degradation)`` (the study's 30 % damping
  degradation) and by an axle factor (0.7 on the steer axle, Section 2.2).

Sign convention (Chrono's): ``dv > 0`` is extension (rebound), ``dv < 0`` compression
(bump); ``F > 0`` resists extension. :func:`damper_curve_force_core` is the scalar, compiled
(numba) form used by the time-stepping kernels.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

import numpy as np
from numba import njit

from chassis_lib.deprecation import renamed_attribute
from chassis_lib.params import (
    DataFileError,
    ParameterTable,
    data_label,
    in_file_terms,
    read_table,
    read_toml,
)
from chassis_lib.paths import data_dir
from chassis_lib.units import STANDARD_GRAVITY, to_si
from chassis_lib.validation import (
    ParameterError,
    require_finite_array,
    require_real,
    require_real_array,
)

__all__ = [
    "DAMPER_FILE",
    "DamperCurve",
    "damper_curve_force",
    "damper_curve_force_core",
    "damping_coefficient",
    "degressive_damper_force",
    "load_damper_curve",
    "spring_rate",
]

#: Path of the damper curve relative to ``data/``.
DAMPER_FILE = Path("centramatic") / "damper.toml"


def spring_rate(load: float, compression: float) -> float:
    """Spring stiffness k [N/m] that is compressed by ``compression`` under ``load``.

    centramatic Section 2.1.1: "a full load compression of 4 inches is assumed".

    Parameters
    ----------
    load : float
        Sprung mass on the spring [kg] (the quarter axle load, e.g. 8,500 lb).
    compression : float
        Full-load compression [m] > 0.

    Returns
    -------
    float
        ``k = load g / compression`` [N/m] with the standard gravity g.
    """
    mass = require_real("load", load, low=0.0, low_open=True, unit="kg")
    dx = require_real("compression", compression, low=0.0, low_open=True, unit="m")
    return mass * STANDARD_GRAVITY / dx


@dataclass(frozen=True)
class DamperCurve:
    """Tabulated damping coefficient bCurve(dv) of centramatic Section 2.1.2.

    Attributes
    ----------
    velocities : numpy.ndarray
        Strictly increasing table velocities dv [m/s] (at least two).
    coefficients : numpy.ndarray
        Damping coefficients b(dv) [N s/m] >= 0 at the table velocities.
    extrapolation_limit : float
        Half-width of the tabulated range [m/s] (0.06: the table must span it).
    scale : float
        Factor on the whole curve [-] (1: the Chrono MAN curve unscaled).
    table : ParameterTable or None
        Scalar entries the curve was loaded with (not compared).
    """

    velocities: np.ndarray = field(compare=False)
    coefficients: np.ndarray = field(compare=False)
    extrapolation_limit: float = 0.06
    scale: float = 1.0
    table: ParameterTable | None = field(default=None, compare=False, repr=False)

    def __post_init__(self) -> None:
        # Bounds: beyond any road-vehicle damper (|dv| of a few m/s, b ~ 1e5 N s/m).
        v = require_real_array("damper.velocities", self.velocities, low=-10.0, high=10.0)
        b = require_real_array("damper.coefficients", self.coefficients, high=1e9)
        if v.ndim != 1 or v.size < 2 or b.shape != v.shape:
            raise ParameterError(
                "damper.coefficients", b, "one coefficient per velocity, >= 2 of each"
            )
        if np.any(np.diff(v) <= 0.0):
            raise ParameterError("damper.velocities", v, "strictly increasing velocities")
        if np.any(b < 0.0):
            raise ParameterError("damper.coefficients", b, "coefficients >= 0 N*s/m")
        limit = require_real(
            "damper.extrapolation_limit", self.extrapolation_limit, low=0.0, high=10.0
        )
        if v[0] > -limit + 1e-12 or v[-1] < limit - 1e-12:
            raise ParameterError(
                "damper.velocities", v, f"a table spanning at least -{limit:g}..{limit:g} m/s"
            )
        require_real("damper.scale", self.scale, low=0.0, high=1e3)
        object.__setattr__(self, "velocities", v.copy())
        object.__setattr__(self, "coefficients", b * self.scale)

    def coefficient(self, dv) -> np.ndarray:
        """bCurve(dv) [N s/m], see :func:`damping_coefficient`."""
        return damping_coefficient(dv, self)

    def force(self, dv, factor: float = 1.0) -> np.ndarray:
        """Damper force [N], see :func:`damper_curve_force`."""
        return damper_curve_force(dv, self, factor=factor)


@cache
def _damper_file() -> dict:
    return read_toml(data_dir() / DAMPER_FILE)


def load_damper_curve(path: Path | None = None, *, scale: float | None = None) -> DamperCurve:
    """Load the (assumed) damper curve from ``data/centramatic/damper.toml`` (or ``path``).

    Parameters
    ----------
    path : pathlib.Path, optional
        A file in the same format.
    scale : float, optional
        Override the file's ``curve_scale`` (sensitivity studies), >= 0.

    Raises
    ------
    ParameterError
        Naming the entry at fault: the file (relative to ``data/``), section and key, with
        the value as written (:class:`~chassis_lib.params.DataFileError`).
    """
    raw = read_toml(path) if path is not None else _damper_file()
    name = data_label(path) if path is not None else DAMPER_FILE.as_posix()
    table = read_table(raw.get("values", {}), f"{name}:[values]")
    values = table.si_values()
    curve = raw.get("curve", {})
    for key in ("velocities", "coefficients", "velocity_unit", "coefficient_unit", "status"):
        if key not in curve:
            raise ParameterError(f"{name}:[curve].{key}", None, "a value")
    if curve["status"] not in ("paper", "literature", "assumed", "calibrated"):
        raise ParameterError(f"{name}:[curve].status", curve["status"], "a known status")
    columns = {}
    for key, unit_key in (("velocities", "velocity_unit"), ("coefficients", "coefficient_unit")):
        where = f"{name}:[curve].{key}"
        written = require_real_array(where, curve[key], ndim=1, min_size=2)
        unit = curve[unit_key]
        try:
            factor = to_si(1.0, unit) if isinstance(unit, str) else None
        except ParameterError:
            factor = None
        if factor is None:
            raise DataFileError(f"{name}:[curve].{unit_key}", unit, "a unit of chassis_lib.units")
        columns[key] = (written * factor, written, unit)
    with in_file_terms(table, cls=None):
        try:
            return DamperCurve(
                velocities=columns["velocities"][0],
                coefficients=columns["coefficients"][0],
                extrapolation_limit=values["extrapolation_limit"],
                scale=values["curve_scale"] if scale is None else scale,
                table=table,
            )
        except ParameterError as error:
            key = error.name.removeprefix("damper.")
            if key not in columns:
                raise
            _, written, unit = columns[key]
            raise DataFileError(
                f"{name}:[curve].{key}", written.tolist(), error.allowed + " (in SI)", unit=unit
            ) from error


@njit(cache=True)
def damping_coefficient_core(dv, velocities, coefficients):
    """Scalar bCurve(dv) [N s/m]: linear inside the table, linear extrapolation outside
    with the slope of the end segment, floored at 0."""
    n = velocities.shape[0]
    if dv <= velocities[0]:
        i = 0
    elif dv >= velocities[n - 1]:
        i = n - 2
    else:
        lo = 0
        hi = n - 1
        while hi - lo > 1:  # bisection: the table is small but need not be uniform
            mid = (lo + hi) // 2
            if velocities[mid] <= dv:
                lo = mid
            else:
                hi = mid
        i = lo
    v0 = velocities[i]
    v1 = velocities[i + 1]
    b0 = coefficients[i]
    b = b0 + (coefficients[i + 1] - b0) * (dv - v0) / (v1 - v0)
    return b if b > 0.0 else 0.0


@njit(cache=True)
def damper_curve_force_core(dv, velocities, coefficients, factor):
    """Scalar damper force ``factor dv bCurve(dv)`` [N] (compiled; no checks)."""
    return factor * dv * damping_coefficient_core(dv, velocities, coefficients)


def damping_coefficient(dv, curve: DamperCurve) -> np.ndarray:
    """Damping coefficient bCurve(dv) [N s/m], centramatic Section 2.1.2 (vectorised).

    Parameters
    ----------
    dv : array_like
        Velocity difference across the damper [m/s] (> 0: extension).
    curve : DamperCurve

    Returns
    -------
    numpy.ndarray
        Linear interpolation of the table; outside it (beyond +-0.06 m/s for the
        default curve) the linear extrapolation of the report, with the slope of the end
        segment. Departure: the extrapolated coefficient is floored at 0, because a
        negative damping coefficient would make a passive damper deliver energy (with
        the default, degressive curve the floor is reached at dv = +0.32 m/s and
        -0.44 m/s, far outside the velocities of the study).
    """
    dv = require_finite_array("dv", dv)
    v = curve.velocities
    b = curve.coefficients
    i = np.clip(np.searchsorted(v, dv, side="right") - 1, 0, v.size - 2)
    out = b[i] + (b[i + 1] - b[i]) * (dv - v[i]) / (v[i + 1] - v[i])
    return np.maximum(out, 0.0)


def damper_curve_force(dv, curve: DamperCurve, *, factor: float = 1.0) -> np.ndarray:
    """Damping force ``F = factor dv bCurve(dv)`` [N], centramatic Section 2.1.2.

    Parameters
    ----------
    dv : array_like
        Velocity difference [m/s] (> 0: extension).
    curve : DamperCurve
    factor : float
        ``(1 - degradation) x axle factor`` [-] >= 0, e.g. 0.7 x 0.7 on the steer axle
        with the study's 30 % degradation.

    Returns
    -------
    numpy.ndarray
        F [N], positive resisting extension; the power loss is ``F dv >= 0``.
    """
    scale = require_real("factor", factor, low=0.0)
    dv = require_finite_array("dv", dv)
    return scale * dv * damping_coefficient(dv, curve)


def degressive_damper_force(
    dv, rebound_coefficient, rebound_degressivity, bump_coefficient, bump_degressivity
) -> np.ndarray:
    """Chrono's degressive damper ``F = c v / (1 + d |v|)`` per direction [N].

    The formula the assumed curve is sampled from (``utils::DegressiveDamperForce`` of
    Project Chrono, with separate coefficients for extension and compression as in the
    MAN Kat1 C++ model): ``c_e v / (1 + d_e v)`` for ``v >= 0`` and ``c_c v / (1 - d_c
    v)`` for ``v < 0``.

    Parameters
    ----------
    dv : array_like
        Velocity [m/s].
    rebound_coefficient, bump_coefficient : float
        c_e, c_c [N s/m].
    rebound_degressivity, bump_degressivity : float
        d_e, d_c [s/m].
    """
    v = require_finite_array("dv", dv)
    return np.where(
        v >= 0.0,
        rebound_coefficient * v / (1.0 + rebound_degressivity * v),
        bump_coefficient * v / (1.0 - bump_degressivity * v),
    )


# The old names of RENAMED, for one release (chassis_lib.deprecation).
__getattr__ = renamed_attribute(__name__)
