"""The tyre of the centramatic report: Pacejka '89 Magic Formula with fixed shape factors.

centramatic Section 2.1.3 ("Tire Model") describes the tyre element of SimulationX: slip
velocities and slips, a Magic Formula for Fx (eight coefficients ``CxP1..8``, shape factor
``Cx = 1.65``), Fy (thirteen coefficients ``CyP1..13`` with camber terms, ``Cy = 1.3``) and
the self-aligning torque, an overturning torque ``Tx = -w^2 kz gamma / 12``, a rolling
resistance torque with a threshold speed, an effective rolling radius of Magic-Formula
type (``Cr1..3``) and a linear 3-D spring-damper for the tyre dynamics.

This is the Magic Formula of Bakker, Nyborg and Pacejka [1]_ [2]_ ("Pacejka '89"): its
coefficients take the vertical load **in kN**, the longitudinal slip **in %** and the
slip and camber angles **in degrees**, and give forces in N and torques in N m. The
public functions of this module take and return SI (slip as a fraction, angles in rad,
loads in N) and convert internally; the coefficients themselves stay in the '89
convention (``data/centramatic/tire.toml``).

Departures from the report's printed formulas (typos read as the '89 formula):

* ``B_x = (C_xP3 Fz^2 + C_xP Fz) / (C_x D_x exp(C_xP Fz))`` and ``E_x = C_xP Fz^2 + C_xP
  Fz + C_xP8`` lack indices: read as ``C_xP4``, ``C_xP5``, ``C_xP6``, ``C_xP7`` (the '89
  coefficients b3..b8);
* ``S_Uy`` is the vertical shift ``S_Vy``;
* the tyre force law "F_z = k_z d_xz + b_z d_yz" is ``F_z = k_z d_z + b_z (dd_z/dt)``;
* the equivalent slips ``X_x = -100 lambda_t / (1 + lambda_t)`` and ``X_y = -(180/pi)
  atan(lambda_t)`` with ``lambda_t = -v_st / (r_e omega)`` equal ``100 v_st / |v_x|`` and
  ``(180/pi) atan(v_st / |v_x|)`` for a driven wheel in free rolling or traction; in
  braking the printed ``X_x`` grows without bound at ``r_e omega = v_x / 2``. The '89
  definitions (slip relative to the forward speed ``|v_x|``) are used for all cases.

References
----------
.. [1] E. Bakker, L. Nyborg, H. B. Pacejka, "Tyre modelling for use in vehicle dynamics
   studies", SAE Technical Paper 870421, 1987, doi:10.4271/870421.
.. [2] E. Bakker, H. B. Pacejka, L. Lidner, "A new tire model with an application in
   vehicle dynamics studies", SAE Technical Paper 890087, 1989, doi:10.4271/890087.
.. [3] H. B. Pacejka, Tire and Vehicle Dynamics, 3rd ed., Butterworth-Heinemann, 2012,
   Section 4.3.2 (MF-Tyre effective rolling radius, the report's ``C_r1..3``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import NamedTuple

import numpy as np
from numba import njit

from chassis_lib.deprecation import renamed_attribute
from chassis_lib.params import (
    ParameterTable,
    bounded,
    data_label,
    in_file_terms,
    read_table,
    read_toml,
    validate_fields,
)
from chassis_lib.paths import data_dir
from chassis_lib.validation import ParameterError, require_finite_array

__all__ = [
    "CX",
    "CY",
    "TYRE_FILE",
    "SimplePacejkaForces",
    "SimplePacejkaTyre",
    "Slips",
    "aligning_torque",
    "lateral_force",
    "load_simple_pacejka_tyre",
    "longitudinal_force",
    "magic_formula_curve",
    "overturning_torque",
    "rolling_radius",
    "rolling_resistance_torque",
    "slip_quantities",
    "tyre_forces",
    "vertical_force",
]

#: Shape factor of Fx, fixed by centramatic Section 2.1.3 ("can not be changed").
CX = 1.65
#: Shape factor of Fy, fixed by centramatic Section 2.1.3.
CY = 1.3

#: Path of the tyre parameters relative to ``data/``.
TYRE_FILE = Path("centramatic") / "tire.toml"

_SECTIONS = ("vertical", "geometry", "rolling", "rolling_radius", "longitudinal", "lateral")
_DEG = 180.0 / math.pi


@dataclass(frozen=True)
class SimplePacejkaTyre:
    """Parameters of the report's tyre (SI, except the '89 coefficients).

    Attributes
    ----------
    radius : float
        Unloaded radius r [m].
    width : float
        Unloaded width w [m] (overturning torque).
    vertical_stiffness, longitudinal_stiffness, lateral_stiffness : float
        k_z, k_x, k_y [N/m]; only k_z enters the quarter truck (steady-state slip).
    vertical_damping, longitudinal_damping, lateral_damping : float
        b_z, b_x, b_y [N s/m].
    rolling_resistance : float
        mu_r [-].
    threshold_speed : float
        v_e [m/s] of the rolling resistance torque.
    nominal_load : float
        F_zN [N] of the effective rolling radius.
    cr1, cr2, cr3 : float
        C_r1..3 [-] of the effective rolling radius.
    cx : float
        Shape factor of Fx [-] (1.65).
    cxp : tuple of 8 float
        C_xP1..8 ('89 units: N, kN, %).
    cy : float
        Shape factor of Fy [-] (1.3).
    cyp : tuple of 13 float
        C_yP1..13 ('89 units: N, kN, deg).
    cn : float
        Shape factor of the aligning torque [-].
    cnp : tuple of 13 float
        C_nP1..13 ('89 units: N m, kN, deg).
    table : dict of ParameterTable
        The sections the set was loaded from, with sources (not compared).
    """

    # Upper bounds: beyond any road-vehicle tyre (a mining-truck tyre has r ~ 2 m, k_z ~
    # 1e7 N/m, F_zN ~ 5e5 N), where the '89 coefficients of the report mean nothing.
    radius: float = bounded(0.0, 3.0, low_open=True, unit="m")
    width: float = bounded(0.0, 2.0, low_open=True, unit="m")
    vertical_stiffness: float = bounded(0.0, 1e8, low_open=True, unit="N/m")
    vertical_damping: float = bounded(0.0, 1e6, unit="N*s/m")
    longitudinal_stiffness: float = bounded(0.0, 1e8, low_open=True, unit="N/m")
    lateral_stiffness: float = bounded(0.0, 1e8, low_open=True, unit="N/m")
    longitudinal_damping: float = bounded(0.0, 1e6, unit="N*s/m")
    lateral_damping: float = bounded(0.0, 1e6, unit="N*s/m")
    rolling_resistance: float = bounded(0.0, 1.0, high_open=True)
    threshold_speed: float = bounded(0.0, 10.0, low_open=True, unit="m/s")
    nominal_load: float = bounded(0.0, 1e6, low_open=True, unit="N")
    cr1: float = bounded(-1e3, 1e3)
    cr2: float = bounded(-1e3, 1e3)
    cr3: float = bounded(-1e3, 1e3)
    cx: float = bounded(0.0, 2.0, low_open=True)
    cxp: tuple[float, ...]
    cy: float = bounded(0.0, 2.0, low_open=True)
    cyp: tuple[float, ...]
    cn: float = bounded(0.0, 3.0, low_open=True)
    cnp: tuple[float, ...]
    table: dict | None = field(default=None, compare=False, repr=False)

    def __post_init__(self) -> None:
        validate_fields(self, "tire.")
        for name, size in (("cxp", 8), ("cyp", 13), ("cnp", 13)):
            values = getattr(self, name)
            if len(values) != size or not all(math.isfinite(v) for v in values):
                raise ParameterError(f"tire.{name}", values, f"{size} finite coefficients")

    @property
    def fx_coefficients(self) -> np.ndarray:
        """``[C_x, C_xP1..8]`` as a float array (the layout of the compiled core)."""
        return np.array((self.cx, *self.cxp), dtype=float)

    def static_deflection(self, load: float) -> float:
        """Vertical deflection [m] that carries ``load`` [N] at rest (``load / k_z``)."""
        return load / self.vertical_stiffness


@cache
def _tire_file() -> dict:
    return read_toml(data_dir() / TYRE_FILE)


def load_simple_pacejka_tyre(path: Path | None = None) -> SimplePacejkaTyre:
    """Load the report's tyre from ``data/centramatic/tire.toml`` (or ``path``).

    Raises
    ------
    ParameterError
        Naming the entry at fault if the file is malformed or a value out of range.
    """
    raw = read_toml(path) if path is not None else _tire_file()
    name = data_label(path) if path is not None else TYRE_FILE.as_posix()
    tables: dict[str, ParameterTable] = {}
    values: dict[str, float] = {}
    for section in (*_SECTIONS, "aligning"):
        tables[section] = read_table(raw.get(section, {}), f"{name}:[{section}]")
        values.update(tables[section].si_values())
    coefficients = {}
    for prefix, size in (("cxp", 8), ("cyp", 13), ("cnp", 13)):
        keys = [f"{prefix}{i}" for i in range(1, size + 1)]
        missing = [k for k in keys if k not in values]
        if missing:
            raise ParameterError(f"{name}.{prefix}", missing, "all of " + ", ".join(keys))
        coefficients[prefix] = tuple(values.pop(k) for k in keys)
    known = {
        "radius",
        "width",
        "vertical_stiffness",
        "vertical_damping",
        "longitudinal_stiffness",
        "lateral_stiffness",
        "longitudinal_damping",
        "lateral_damping",
        "rolling_resistance",
        "threshold_speed",
        "nominal_load",
        "cr1",
        "cr2",
        "cr3",
        "cx",
        "cy",
        "cn",
    }
    unknown = sorted(set(values) - known)
    missing = sorted(known - set(values))
    if unknown or missing:
        raise ParameterError(name, unknown or missing, "exactly the entries " + ", ".join(known))
    with in_file_terms(*tables.values(), cls=SimplePacejkaTyre):
        return SimplePacejkaTyre(**values, **coefficients, table=tables)


# ---------------------------------------------------------------------------------------
# Magic Formula: compiled scalar cores (used by the quarter-truck kernel) and wrappers.
# ---------------------------------------------------------------------------------------


@njit(cache=True)
def _mf(x, b, c, d, e, sh, sv):
    """centramatic Section 2.1.3, the basic Magic Formula ``f_Magic(x)``."""
    bx = b * (x + sh)
    return d * math.sin(c * math.atan(bx * (1.0 - e) + e * math.atan(bx))) + sv


@njit(cache=True)
def fx_magic(slip_percent, fz, coefficients):
    """Y_x [N] at equivalent slip ``slip_percent`` [%] and load ``fz`` [N].

    ``coefficients`` = ``[C_x, C_xP1..8]``. Zero for ``fz <= 0``. No shifts (S_Hx = S_Vx =
    0, centramatic Section 2.1.3).
    """
    if fz <= 0.0:
        return 0.0
    f = fz * 1e-3  # kN: the '89 convention
    cx = coefficients[0]
    d = coefficients[1] * f * f + coefficients[2] * f
    if d <= 0.0:
        return 0.0
    bcd = (coefficients[3] * f * f + coefficients[4] * f) * math.exp(-coefficients[5] * f)
    e = coefficients[6] * f * f + coefficients[7] * f + coefficients[8]
    return _mf(slip_percent, bcd / (cx * d), cx, d, e, 0.0, 0.0)


@njit(cache=True)
def rolling_radius_core(deflection, radius, stiffness, nominal_load, cr1, cr2, cr3):
    """centramatic Section 2.1.3, effective rolling radius r_e [m] at deflection d_z [m]."""
    d = max(deflection, 0.0)
    rho = nominal_load / stiffness
    return radius - rho * (cr2 * math.atan(cr1 * d / rho) + cr3 * d / rho)


def magic_formula_curve(x, b, c, d, e, sh=0.0, sv=0.0) -> np.ndarray:
    """The basic Magic Formula, centramatic Section 2.1.3 (vectorised).

    ``f(x) = D sin(C atan(B (1 - E)(x + S_H) + E atan(B (x + S_H)))) + S_V``

    Parameters
    ----------
    x : array_like
        Input (slip in % or angle in deg in the '89 convention).
    b, c, d, e : array_like
        Stiffness, shape, peak and curvature factors.
    sh, sv : array_like
        Horizontal and vertical shifts.

    Notes
    -----
    The report prints ``B(1-E)(x+S_H) + E atan(B(x+S_H))``; the textbook form
    ``Bx - E(Bx - atan(Bx))`` is the same expression.
    """
    x, b, c, d, e, sh, sv = (
        require_finite_array(name, value)
        for name, value in zip(
            ["x", "b", "c", "d", "e", "sh", "sv"], (x, b, c, d, e, sh, sv), strict=True
        )
    )
    bx = b * (x + sh)
    return d * np.sin(c * np.arctan(bx * (1.0 - e) + e * np.arctan(bx))) + sv


def _kn(fz) -> np.ndarray:
    fz = require_finite_array("fz", fz)
    if np.any(fz < 0.0):
        raise ParameterError("fz", fz, "vertical loads >= 0 N")
    return fz * 1e-3


def longitudinal_force(slip, fz, tire: SimplePacejkaTyre) -> np.ndarray:
    """Pure longitudinal force Fx [N], centramatic Section 2.1.3 ('89 form).

    Parameters
    ----------
    slip : array_like
        Longitudinal slip kappa = v_sx / |v_x| [-] (0.01 = 1 %), signed.
    fz : array_like
        Vertical load [N] >= 0.
    tire : SimplePacejkaTyre

    Returns
    -------
    numpy.ndarray
        Fx [N]: odd in the slip (no shifts), peak D_x = C_xP1 Fz^2 + C_xP2 Fz, slope at 0
        ``B_x C_x D_x`` per % slip.

    Notes
    -----
    With the '89 units (Fz in kN, X_x = 100 kappa in %): ``D_x = C_xP1 Fz^2 + C_xP2 Fz``,
    ``B_x = (C_xP3 Fz^2 + C_xP4 Fz) / (C_x D_x exp(C_xP5 Fz))``, ``C_x = 1.65``, ``E_x =
    C_xP6 Fz^2 + C_xP7 Fz + C_xP8``, ``S_Hx = S_Vx = 0``.
    """
    f = _kn(fz)
    x = 100.0 * require_finite_array("slip", slip)
    c = tire.cxp
    d = c[0] * f * f + c[1] * f
    with np.errstate(divide="ignore", invalid="ignore"):
        b = np.where(d > 0.0, (c[2] * f * f + c[3] * f) * np.exp(-c[4] * f) / (tire.cx * d), 0.0)
    e = c[5] * f * f + c[6] * f + c[7]
    return magic_formula_curve(x, b, tire.cx, np.where(d > 0.0, d, 0.0), e)


def _lateral_factors(f, gamma, tire: SimplePacejkaTyre):
    c = tire.cyp
    d = c[0] * f * f + c[1] * f
    with np.errstate(divide="ignore", invalid="ignore"):
        b = np.where(
            d > 0.0,
            c[2] * np.sin(c[3] * np.arctan(c[4] * f)) / (tire.cy * d) * (1.0 - c[11] * gamma),
            0.0,
        )
    e = (c[5] * f * f + c[6] * f + c[7]) / (1.0 - c[12] * gamma)
    sh = c[8] * gamma
    sv = (c[9] * f * f + c[10] * f) * gamma
    return b, np.where(d > 0.0, d, 0.0), e, sh, np.where(f > 0.0, sv, 0.0)


def lateral_force(slip_angle, fz, tire: SimplePacejkaTyre, camber=0.0) -> np.ndarray:
    """Magic Formula value Y_y [N] of the lateral force, centramatic Section 2.1.3.

    Parameters
    ----------
    slip_angle : array_like
        Equivalent slip angle X_y [rad] (converted to degrees inside).
    fz : array_like
        Vertical load [N] >= 0.
    tire : SimplePacejkaTyre
    camber : array_like
        Camber angle gamma [rad] (converted to degrees inside).

    Returns
    -------
    numpy.ndarray
        Y_y [N]; the force on the tyre is ``F_y = Y_y sin(alpha_lambda)`` (see
        :func:`tyre_forces`): it opposes the lateral slip velocity.

    Notes
    -----
    '89 units (Fz in kN, angles in deg): ``D_y = C_yP1 Fz^2 + C_yP2 Fz``, ``B_y = C_yP3
    sin(C_yP4 atan(C_yP5 Fz)) / (C_y D_y) (1 - C_yP12 gamma)``, ``C_y = 1.3``, ``E_y =
    (C_yP6 Fz^2 + C_yP7 Fz + C_yP8) / (1 - C_yP13 gamma)``, ``S_Hy = C_yP9 gamma``,
    ``S_Vy = (C_yP10 Fz^2 + C_yP11 Fz) gamma`` (printed ``S_Uy``). The camber terms use
    gamma as printed (not |gamma|).
    """
    f = _kn(fz)
    gamma = _DEG * require_finite_array("camber", camber)
    b, d, e, sh, sv = _lateral_factors(f, gamma, tire)
    return magic_formula_curve(
        _DEG * require_finite_array("slip_angle", slip_angle), b, tire.cy, d, e, sh, sv
    )


def aligning_torque(slip_angle, fz, tire: SimplePacejkaTyre, camber=0.0) -> np.ndarray:
    """Magic Formula value Y_n [N m] of the self-aligning torque, centramatic Section 2.1.3.

    The report gives only ``T_z = -Y_n sin(alpha_lambda)`` and says that X_n ... S_Vn are
    computed "in a similar way". The '89 aligning-torque form of Bakker et al. [1]_ is
    used: ``D_n = C_nP1 Fz^2 + C_nP2 Fz``, ``B_n = (C_nP3 Fz^2 + C_nP4 Fz) / (C_n D_n
    exp(C_nP5 Fz)) (1 - C_nP12 gamma)``, ``E_n = (C_nP6 Fz^2 + C_nP7 Fz + C_nP8) / (1 -
    C_nP13 gamma)``, ``S_Hn = C_nP9 gamma``, ``S_Vn = (C_nP10 Fz^2 + C_nP11 Fz) gamma``,
    with X_n the slip angle in degrees and Fz in kN.

    Parameters
    ----------
    slip_angle : array_like
        Equivalent slip angle [rad].
    fz : array_like
        Vertical load [N] >= 0.
    tire : SimplePacejkaTyre
    camber : array_like
        Camber [rad].
    """
    f = _kn(fz)
    gamma = _DEG * require_finite_array("camber", camber)
    c = tire.cnp
    d = c[0] * f * f + c[1] * f
    with np.errstate(divide="ignore", invalid="ignore"):
        b = np.where(
            d > 0.0,
            (c[2] * f * f + c[3] * f) * np.exp(-c[4] * f) / (tire.cn * d) * (1.0 - c[11] * gamma),
            0.0,
        )
    e = (c[5] * f * f + c[6] * f + c[7]) / (1.0 - c[12] * gamma)
    sv = np.where(f > 0.0, (c[9] * f * f + c[10] * f) * gamma, 0.0)
    x = _DEG * require_finite_array("slip_angle", slip_angle)
    return magic_formula_curve(x, b, tire.cn, np.where(d > 0.0, d, 0.0), e, c[8] * gamma, sv)


class Slips(NamedTuple):
    """Slip velocities and slips of centramatic Section 2.1.3 ("Slip Calculation").

    Attributes
    ----------
    vsx, vsy, vst : numpy.ndarray
        Longitudinal ``r_e omega - v_x``, lateral ``v_y`` and total slip velocity [m/s].
    cos_alpha, sin_alpha : numpy.ndarray
        ``cos(alpha_lambda) = v_sx / v_st`` and ``sin(alpha_lambda) = -v_sy / v_st``
        (1 and 0 where ``v_st = 0``).
    lambda_x, lambda_y, lambda_t : numpy.ndarray
        ``-v_sx / (r_e omega)``, ``-v_sy / (r_e omega)``, ``-v_st / (r_e omega)`` [-]
        (as printed; 0 for a wheel at rest).
    longitudinal : numpy.ndarray
        Equivalent longitudinal slip X_x / 100 = ``v_st / |v_x|`` [-] ('89 definition).
    lateral : numpy.ndarray
        Equivalent slip angle X_y = ``atan(v_st / |v_x|)`` [rad].
    """

    vsx: np.ndarray
    vsy: np.ndarray
    vst: np.ndarray
    cos_alpha: np.ndarray
    sin_alpha: np.ndarray
    lambda_x: np.ndarray
    lambda_y: np.ndarray
    lambda_t: np.ndarray
    longitudinal: np.ndarray
    lateral: np.ndarray


def slip_quantities(vx, vy, omega, effective_radius) -> Slips:
    """Slip velocities, slip direction and slips, centramatic Section 2.1.3.

    Parameters
    ----------
    vx, vy : array_like
        Longitudinal and lateral velocity of the wheel over the ground [m/s], TYDEX W
        axes; ``|v_x| > 0`` is required for the equivalent slips.
    omega : array_like
        Wheel angular velocity relative to the carrier, omRel [rad/s].
    effective_radius : array_like
        r_e [m].

    Returns
    -------
    Slips

    Notes
    -----
    ``v_sx = r_e omega - v_x``, ``v_sy = v_y``, ``v_st = sqrt(v_sx^2 + v_sy^2)``. The
    equivalent slips use ``|v_x|`` in the denominator (the '89 definition): for a driven
    wheel they equal the report's ``X_x = -100 lambda_t / (1 + lambda_t)`` and ``X_y =
    -(180/pi) atan(lambda_t)`` (see the module docstring).
    """
    vx = require_finite_array("vx", vx)
    vy = require_finite_array("vy", vy)
    peripheral = require_finite_array("effective_radius", effective_radius) * (
        require_finite_array("omega", omega)
    )
    if np.any(vx == 0.0):
        raise ParameterError("vx", vx, "non-zero forward speeds (the slips divide by |v_x|)")
    vsx = peripheral - vx
    vsy = vy + 0.0 * vsx
    vst = np.hypot(vsx, vsy)
    with np.errstate(divide="ignore", invalid="ignore"):
        cos_alpha = np.where(vst > 0.0, vsx / vst, 1.0)
        sin_alpha = np.where(vst > 0.0, -vsy / vst, 0.0)
        scale = np.where(peripheral != 0.0, 1.0 / peripheral, 0.0)
    longitudinal = vst / np.abs(vx)
    return Slips(
        vsx=vsx,
        vsy=vsy,
        vst=vst,
        cos_alpha=cos_alpha,
        sin_alpha=sin_alpha,
        lambda_x=-vsx * scale,
        lambda_y=-vsy * scale,
        lambda_t=-vst * scale,
        longitudinal=longitudinal,
        lateral=np.arctan(longitudinal),
    )


def rolling_radius(deflection, tire: SimplePacejkaTyre) -> np.ndarray:
    """Effective rolling radius r_e [m], centramatic Section 2.1.3 (its Figure 8).

    ``r_e = r - (F_zN / k_z) (C_r2 atan(C_r1 d_z k_z / F_zN) + C_r3 d_z k_z / F_zN)``

    Parameters
    ----------
    deflection : array_like
        Vertical tyre deflection d_z [m]; negative values (tyre off the ground) count
        as 0.
    tire : SimplePacejkaTyre

    Notes
    -----
    The MF-Tyre form [3]_ with ``C_r1 = BREFF``, ``C_r2 = DREFF``, ``C_r3 = FREFF``.
    Limits: ``r_e(0) = r``; initial slope ``-(C_r1 C_r2 + C_r3)``; for large deflection
    ``r_e -> r - (F_zN / k_z) C_r2 pi / 2 - C_r3 d_z``. With ``C_r1 C_r2 + C_r3 > 1`` (the
    default set: 1.745) r_e lies below the loaded radius ``r - d_z`` at small deflections
    (below 0.038 m for the default set; the static deflection of the study is 0.055-0.077 m).
    """
    d = np.maximum(require_finite_array("deflection", deflection), 0.0)
    rho = tire.nominal_load / tire.vertical_stiffness
    return tire.radius - rho * (tire.cr2 * np.arctan(tire.cr1 * d / rho) + tire.cr3 * d / rho)


def rolling_resistance_torque(vx, fz, tire: SimplePacejkaTyre) -> np.ndarray:
    """Rolling resistance torque T_y [N m], centramatic Section 2.1.3.

    ``T_y = -mu_r r F_z sign(v_x)`` for ``|v_x| > v_e``, ``-mu_r r F_z v_x / v_e`` below.

    Parameters
    ----------
    vx : array_like
        Forward speed [m/s].
    fz : array_like
        Vertical load [N] >= 0.
    tire : SimplePacejkaTyre
    """
    vx = require_finite_array("vx", vx)
    fz = _kn(fz) * 1e3
    ramp = np.where(np.abs(vx) > tire.threshold_speed, np.sign(vx), vx / tire.threshold_speed)
    return -tire.rolling_resistance * tire.radius * fz * ramp


def overturning_torque(camber, tire: SimplePacejkaTyre) -> np.ndarray:
    """Overturning torque T_x = -w^2 k_z gamma / 12 [N m], centramatic Section 2.1.3.

    Parameters
    ----------
    camber : array_like
        Camber angle gamma [rad].
    tire : SimplePacejkaTyre
    """
    gamma = require_finite_array("camber", camber)
    return -(tire.width**2) * tire.vertical_stiffness * gamma / 12.0


def vertical_force(deflection, deflection_rate, tire: SimplePacejkaTyre) -> np.ndarray:
    """Vertical tyre force F_z = k_z d_z + b_z dd_z/dt [N], never pulling (>= 0).

    centramatic Section 2.1.3 ("Tire Dynamics"). Departure: the report's linear law is
    clipped at 0, because a tyre cannot pull the wheel to the road: ``F_z = 0`` when the
    tyre is off the ground (``d_z <= 0``) or the damping part would make it negative.

    Parameters
    ----------
    deflection : array_like
        d_z [m] (positive: compressed).
    deflection_rate : array_like
        dd_z/dt [m/s].
    tire : SimplePacejkaTyre
    """
    d = require_finite_array("deflection", deflection)
    rate = require_finite_array("deflection_rate", deflection_rate)
    force = tire.vertical_stiffness * d + tire.vertical_damping * rate
    return np.where(d > 0.0, np.maximum(force, 0.0), 0.0)


class SimplePacejkaForces(NamedTuple):
    """Forces [N] and torques [N m] of :func:`tyre_forces` (TYDEX W axes), with r_e [m]."""

    fx: np.ndarray
    fy: np.ndarray
    fz: np.ndarray
    tx: np.ndarray
    ty: np.ndarray
    tz: np.ndarray
    effective_radius: np.ndarray
    slips: Slips


def tyre_forces(
    vx, vy, omega, deflection, deflection_rate, tire: SimplePacejkaTyre, camber=0.0
) -> SimplePacejkaForces:
    """All forces and torques of the report's tyre at one state, centramatic Section 2.1.3.

    Parameters
    ----------
    vx, vy : array_like
        Wheel-centre velocity over the ground [m/s] (``v_x != 0``).
    omega : array_like
        Wheel angular velocity [rad/s].
    deflection, deflection_rate : array_like
        Vertical deflection d_z [m] and its rate [m/s].
    tire : SimplePacejkaTyre
    camber : array_like
        Camber [rad].

    Returns
    -------
    SimplePacejkaForces
        ``F_x = Y_x cos(alpha_lambda)``, ``F_y = Y_y sin(alpha_lambda)``, ``T_z = -Y_n
        sin(alpha_lambda)``, with ``Y_x``, ``Y_y``, ``Y_n`` evaluated at the equivalent
        slips of the total slip velocity; F_z, T_x, T_y as in :func:`vertical_force`,
        :func:`overturning_torque`, :func:`rolling_resistance_torque`.
    """
    re = rolling_radius(deflection, tire)
    slips = slip_quantities(vx, vy, omega, re)
    fz = vertical_force(deflection, deflection_rate, tire)
    yx = longitudinal_force(slips.longitudinal, fz, tire)
    yy = lateral_force(slips.lateral, fz, tire, camber)
    yn = aligning_torque(slips.lateral, fz, tire, camber)
    return SimplePacejkaForces(
        fx=yx * slips.cos_alpha,
        fy=yy * slips.sin_alpha,
        fz=fz,
        tx=overturning_torque(camber, tire) * (fz > 0.0),
        ty=rolling_resistance_torque(vx, fz, tire),
        tz=-yn * slips.sin_alpha,
        effective_radius=re,
        slips=slips,
    )


# The old names of RENAMED, for one release (chassis_lib.deprecation).
__getattr__ = renamed_attribute(__name__)
