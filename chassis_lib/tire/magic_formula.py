"""Steady-state Magic Formula tyre, MF 5.2 and MF 6.1, from TYDEX ``.tir`` files.

Forces and moments of a tyre at given load, longitudinal slip, slip angle, inclination
(camber), speed and inflation pressure, in the ISO-W (TYDEX W) contact-patch axes, SI
units, as in MFeval 4.3.1 (Furlan 2021), whose reference outputs they match to ~1e-11.
The equations, with their numbers in Pacejka's book and the departures that follow
MFeval, are in :mod:`chassis_lib.tire.mf_kernel`. The module is in layers:

:mod:`chassis_lib.tire.mf_coefficients`
    the coefficient names, the defaults a file may leave out, and
    :class:`~chassis_lib.tire.mf_coefficients.MFCoefficients`, the named tuple that
    carries them into compiled code.
:mod:`chassis_lib.tire.mf_kernel`, :mod:`chassis_lib.tire.mf_radii`
    the compiled scalar kernels (:func:`steady_state`, :func:`relaxation_length`,
    :func:`carcass_stiffness`, :func:`effective_rolling_radius`, :func:`loaded_radius`),
    inlined into any compiled caller (a vehicle model's time step), and their batch
    loops. They check nothing.
this module
    :class:`MagicFormulaTyre` and :func:`load_tyre` (the validated parameter set), and
    the vectorised numpy API: :func:`magic_formula`, :func:`relaxation_lengths` and
    :func:`tyre_radii` validate and broadcast their inputs, apply the file's validity
    ranges and call the batch loops once over all points.

Not modelled: turn slip and spin, ``LMUV``, ``TYRESIDE`` mirroring (MFeval ignores it
too), the contact-patch size and the MF 6.2 loaded radius. The transient slips are in
:mod:`chassis_lib.tire.transient`.
"""

from __future__ import annotations

import math
import os
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import MappingProxyType

import numpy as np

from chassis_lib.paths import data_dir
from chassis_lib.tire.mf_coefficients import (
    COEFFICIENT_NAMES,
    MF52_CAMBER_SCALING,
    OPTIONAL_DEFAULTS,
    SECTION_OF,
    MFCoefficients,
    coefficient_tuple,
)
from chassis_lib.tire.mf_kernel import (
    OUTPUTS,
    forces_and_moments,
    steady_state,
    steady_state_batch,
)
from chassis_lib.tire.mf_radii import (
    carcass_stiffness,
    effective_rolling_radius,
    loaded_radius,
    radii_batch,
    relaxation_batch,
    relaxation_length,
)
from chassis_lib.tire.tir import TirFile, TirFormatError, read_tir
from chassis_lib.validation import (
    ParameterError,
    require_bool,
    require_choice,
    require_real,
)

__all__ = [
    "COEFFICIENT_NAMES",
    "LIMIT_MODES",
    "InputRangeWarning",
    "MFCoefficients",
    "MagicFormulaTyre",
    "OperatingPoints",
    "TyreForces",
    "TyreRadii",
    "carcass_stiffness",
    "effective_rolling_radius",
    "forces_and_moments",
    "load_tyre",
    "loaded_radius",
    "magic_formula",
    "operating_points",
    "radii_outputs",
    "real_array",
    "relaxation_length",
    "relaxation_lengths",
    "relaxation_outputs",
    "steady_state",
    "steady_state_batch",
    "steady_state_outputs",
    "tyre_names",
    "tyre_radii",
]

#: ``limits`` choices of :func:`magic_formula` (MFeval use mode 1xx = saturate, 2xx = off).
LIMIT_MODES = ("saturate", "raise", "off")


class InputRangeWarning(UserWarning):
    """Inputs outside the property file's validity ranges were saturated (as MFeval does)."""


# --- the frozen parameter set -----------------------------------------------------------


@dataclass(frozen=True)
class MagicFormulaTyre:
    """A validated Magic Formula parameter set read from a ``.tir`` file.

    Build it with :func:`load_tyre`. Values are SI (N, m, s, rad, Pa).

    Attributes
    ----------
    name : str
        File stem, e.g. ``"MagicFormula61_Parameters"``.
    version : str
        ``"5.2"`` (FITTYP 6 or 21) or ``"6.1"`` (FITTYP 61; 62 is evaluated as 6.1).
    fittyp : int
        ``FITTYP`` as written in the file.
    parameters : Mapping[str, float]
        Every entry of :data:`COEFFICIENT_NAMES` (except ``MF52``), from the file or the
        documented neutral default.
    defaults_used : tuple of str
        Names not in the file, filled with a neutral default (scaling factors 1, MF 6.1
        terms absent from MF 5.2 set so that the MF 5.2 equations result).
    source : TirFile
        The parsed file (all sections, the file's units).
    modified : tuple of str
        Names changed after loading with :meth:`with_parameters` (empty for a file as
        read), so that a varied tyre is never mistaken for the published one.
    coefficients : MFCoefficients
        The same values as one named tuple (fields :data:`COEFFICIENT_NAMES`, ``MF52``
        first), the argument of the compiled kernels of :mod:`chassis_lib.tire.mf_kernel`.
    """

    name: str
    version: str
    fittyp: int
    parameters: Mapping[str, float]
    defaults_used: tuple[str, ...]
    source: TirFile = field(repr=False)
    coefficients: MFCoefficients = field(repr=False, compare=False)
    modified: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        p, where = self.parameters, self.source.path

        def check(key: str, ok: bool, allowed: str) -> None:
            if not ok:
                section = self.source.section_of(key) if key in self.source else "default"
                raise TirFormatError(f"{where}: [{section}] {key}", p[key], allowed)

        for key in ("FNOMIN", "UNLOADED_RADIUS", "LONGVL", "VXLOW", "LFZO", "LMUX", "LMUY"):
            check(key, p[key] > 0.0, "a positive value")
        check("FZMIN", p["FZMIN"] >= 0.0, "a load >= 0 N")
        for low, high in (("FZMIN", "FZMAX"), ("KPUMIN", "KPUMAX"), ("ALPMIN", "ALPMAX"),
                          ("CAMMIN", "CAMMAX")):  # fmt: skip
            check(high, p[high] > p[low], f"a value above {low} = {p[low]!r}")
        # files write pi/2 rounded up (1.5708, "any slip angle"); the inputs themselves are
        # limited to |alpha| < pi/2 by magic_formula, so such a range never saturates
        check("ALPMAX", max(-p["ALPMIN"], p["ALPMAX"]) < math.pi / 2 + 1e-4, "|slip angle| <= pi/2")
        if self.version == "6.1":
            for key in ("NOMPRES", "INFLPRES", "PRESMIN"):
                check(key, p[key] > 0.0, "a pressure > 0 Pa")
            check("PRESMAX", p["PRESMAX"] > p["PRESMIN"], "a value above PRESMIN")
        if not isinstance(self.coefficients, MFCoefficients):
            raise TypeError("MagicFormulaTyre.coefficients must be an MFCoefficients tuple")

    def with_parameters(self, **values: float) -> MagicFormulaTyre:
        """Return a copy with some coefficients changed (sensitivity studies, scaling).

        Parameters
        ----------
        **values : float
            New SI values by name, e.g. ``QSY1=0.004`` (rolling resistance) or ``LKY=1.5``.

        Raises
        ------
        ParameterError
            For an unknown name or a non-finite value; the copy is validated like a file.
        """
        new = dict(self.parameters)
        for key, value in values.items():
            if key not in new:
                raise ParameterError(key, value, "a name from COEFFICIENT_NAMES")
            new[key] = require_real(key, value)
        return replace(
            self,
            parameters=MappingProxyType(new),
            coefficients=coefficient_tuple(self.version, new),
            modified=tuple(sorted(set(self.modified) | set(values))),
        )

    @property
    def nominal_load(self) -> float:
        """FNOMIN [N]."""
        return self.parameters["FNOMIN"]

    @property
    def unloaded_radius(self) -> float:
        """UNLOADED_RADIUS R0 [m]."""
        return self.parameters["UNLOADED_RADIUS"]

    @property
    def nominal_speed(self) -> float:
        """LONGVL, the reference speed V0 [m/s]."""
        return self.parameters["LONGVL"]

    @property
    def inflation_pressure(self) -> float:
        """INFLPRES [Pa] (0 for MF 5.2, which has no pressure dependence)."""
        return self.parameters["INFLPRES"]

    @property
    def nominal_pressure(self) -> float:
        """NOMPRES [Pa] (0 for MF 5.2)."""
        return self.parameters["NOMPRES"]

    def validity_ranges(self) -> dict[str, tuple[float, float]]:
        """Return the file's validity ranges by argument name of :func:`magic_formula` [SI]."""
        p = self.parameters
        ranges = {
            "vertical_load": (p["FZMIN"], p["FZMAX"]),
            "slip_ratio": (p["KPUMIN"], p["KPUMAX"]),
            "slip_angle": (p["ALPMIN"], p["ALPMAX"]),
            "inclination": (p["CAMMIN"], p["CAMMAX"]),
        }
        if self.version == "6.1":
            ranges["pressure"] = (p["PRESMIN"], p["PRESMAX"])
        return ranges


def tyre_names() -> tuple[str, ...]:
    """Names of the ``.tir`` files shipped in ``data/tires`` (see its SOURCES.md)."""
    return tuple(sorted(path.stem for path in (data_dir() / "tires").glob("*.tir")))


def load_tyre(name_or_path: str | Path) -> MagicFormulaTyre:
    """Read and validate a Magic Formula ``.tir`` file.

    Parameters
    ----------
    name_or_path : str or pathlib.Path
        A name from :func:`tyre_names` (a file in ``data/tires``), a path to a file, or a
        path relative to ``data/`` (``"tum2016/visio_m_115_70R16.tir"``).

    Returns
    -------
    MagicFormulaTyre
        The frozen, validated parameter set with its coefficient tuple.

    Raises
    ------
    TirFormatError
        If the file is malformed (see :func:`~chassis_lib.tire.tir.read_tir`), lacks an
        entry its Magic Formula version needs (the message names the entry and the
        section it belongs in), or holds a value out of range (non-positive FNOMIN,
        UNLOADED_RADIUS, LONGVL, VXLOW, LFZO, LMUX, LMUY or, for MF 6.1, pressures;
        ranges with min >= max; LMUV other than 0 or the MF 5.2 camber scaling
        LGAX/LGAY/LGAZ other than 1, which this implementation, like MFeval, does not
        evaluate).
    FileNotFoundError
        If neither a shipped name nor an existing path.
    ParameterError
        If ``name_or_path`` is neither a string nor a path (e.g. ``None``).
    """
    if not isinstance(name_or_path, str | os.PathLike):
        raise ParameterError(
            "name_or_path", name_or_path, "a tyre name (str) or a path to a .tir file"
        )
    path = Path(name_or_path)
    if not path.suffix and not path.exists():
        path = data_dir() / "tires" / f"{name_or_path}.tir"
    elif not path.exists() and not path.is_absolute() and (data_dir() / path).exists():
        path = data_dir() / path  # e.g. "tum2016/visio_m_115_70R16.tir"
    if not path.exists():
        raise FileNotFoundError(
            f"tyre file {name_or_path!r} not found: give a path or one of {tyre_names()}"
        )
    tir = read_tir(path)
    optional = OPTIONAL_DEFAULTS[tir.version]
    values: dict[str, float] = {}
    defaulted: list[str] = []
    for key in COEFFICIENT_NAMES[1:]:
        if key in tir:
            values[key] = tir.number(key)
        elif key in optional:
            values[key] = optional[key]
            defaulted.append(key)
        else:
            raise TirFormatError(
                f"{tir.path}: [{SECTION_OF.get(key, 'MODEL')}] {key}",
                None,
                f"an entry: MF {tir.version} needs it (file incomplete)",
            )
    # scaling factors this implementation (like MFeval) does not evaluate: a file may
    # carry them only at their neutral value, so none is ignored silently
    unsupported = {"LMUV": 0.0}
    if tir.version == "5.2":
        unsupported.update(dict.fromkeys(MF52_CAMBER_SCALING, 1.0))
    for key, neutral in unsupported.items():
        if key in tir and tir.number(key) != neutral:
            raise TirFormatError(
                f"{tir.path}: [SCALING_COEFFICIENTS] {key}",
                tir.number(key),
                f"{neutral:g} ({key} is not implemented)",
            )
    return MagicFormulaTyre(
        name=path.stem,
        version=tir.version,
        fittyp=tir.fittyp,
        parameters=MappingProxyType(values),
        defaults_used=tuple(defaulted),
        source=tir,
        coefficients=coefficient_tuple(tir.version, values),
    )


# --- the vectorised numpy API -----------------------------------------------------------


def real_array(name: str, value: object) -> np.ndarray:
    """Return ``value`` as a float array if it holds finite real numbers only.

    Accepted: a Python ``int`` or ``float``, a numpy integer or floating scalar or array,
    or a (nested) list or tuple of such numbers. Refused, with a ParameterError naming
    ``name``: strings and bytes (which numpy would parse), booleans (which it would take
    as 0 and 1), complex numbers, objects, NaN and infinities.
    """
    allowed = "finite real numbers (an int, a float or an array of them; no str or bool)"
    try:
        array = np.asarray(value)
    except (TypeError, ValueError):
        raise ParameterError(name, value, allowed) from None
    if array.dtype.kind not in "iuf":
        raise ParameterError(name, value, allowed)
    array = array.astype(float, copy=False)
    if not np.all(np.isfinite(array)):
        raise ParameterError(name, value, allowed + ", not NaN or inf")
    return array


@dataclass(frozen=True)
class OperatingPoints:
    """Validated, broadcast operating points of one call, flattened for the batch loops.

    Attributes
    ----------
    shape : tuple of int
        Broadcast shape of the inputs (the shape of every output).
    fz, kappa, alpha, gamma, vx, p : numpy.ndarray
        Contiguous 1-D float arrays [N, -, rad, rad, m/s, Pa] of ``prod(shape)`` points:
        the inputs as given (the kernels apply the file's ranges themselves).
    """

    shape: tuple[int, ...]
    fz: np.ndarray
    kappa: np.ndarray
    alpha: np.ndarray
    gamma: np.ndarray
    vx: np.ndarray
    p: np.ndarray

    def with_values(self, **values: float) -> OperatingPoints:
        """Return a copy with some inputs set to one value at every point (e.g. ``kappa=0``)."""
        return replace(self, **{k: np.full(self.fz.size, v) for k, v in values.items()})


_ARGUMENTS = ("vertical_load", "slip_ratio", "slip_angle", "inclination", "speed", "pressure")


def operating_points(
    tyre: MagicFormulaTyre,
    vertical_load: object,
    slip_ratio: object = 0.0,
    slip_angle: object = 0.0,
    inclination: object = 0.0,
    speed: object = None,
    pressure: object = None,
    *,
    limits: str = "saturate",
    names: Mapping[str, str] | None = None,
) -> OperatingPoints:
    """Validate the inputs of :func:`magic_formula` and broadcast them once.

    ``names`` renames the arguments in error messages (``{"vertical_load": "fz", ...}``
    for :meth:`~chassis_lib.tire.TirTyre.evaluate`). Checks, in this order: the types
    (:func:`real_array`), loads >= 0, |slip angle| < pi/2, pressures > 0 (MF 6.1 or a
    given pressure), and with ``limits`` ``"raise"`` or ``"saturate"`` the file's validity
    ranges (:class:`InputRangeWarning` when saturating).

    Raises
    ------
    ParameterError
        Naming the argument, for any of the checks above or inputs that do not broadcast.
    """
    if not isinstance(tyre, MagicFormulaTyre):
        raise ParameterError("tyre", tyre, "a MagicFormulaTyre from load_tyre()")
    require_choice("limits", limits, LIMIT_MODES)
    name = {key: key for key in _ARGUMENTS} | dict(names or {})
    p = tyre.parameters
    given = (vertical_load, slip_ratio, slip_angle, inclination, speed, pressure)
    defaults = {"speed": p["LONGVL"], "pressure": p["INFLPRES"]}
    inputs = {
        key: real_array(name[key], defaults[key] if value is None else value)
        for key, value in zip(_ARGUMENTS, given, strict=True)
    }
    _check_bounds(inputs["vertical_load"], name["vertical_load"], 0.0, None, "loads >= 0 N")
    _check_bounds(
        np.abs(inputs["slip_angle"]), name["slip_angle"], None, math.pi / 2, "|angles| < pi/2 rad"
    )
    if tyre.version == "6.1" or pressure is not None:
        _check_bounds(
            inputs["pressure"], name["pressure"], 0.0, None, "pressures > 0 Pa", open_=True
        )
    if limits != "off":
        _check_ranges(tyre, inputs, limits, name)
    try:
        arrays = np.broadcast_arrays(*inputs.values())
    except ValueError:
        shapes = {name[k]: np.shape(v) for k, v in inputs.items()}
        raise ParameterError("input shapes", shapes, "shapes that broadcast together") from None
    # C-contiguous, writable copies: numba compiles the kernels anew for each array type it
    # meets, and a read-only input would be one (up to 2**6 of them)
    flat = [np.array(a, dtype=float, order="C").ravel() for a in arrays]
    return OperatingPoints(arrays[0].shape, *flat)


def steady_state_outputs(
    tyre: MagicFormulaTyre, points: OperatingPoints, *, alpha_star: bool, limits: str
) -> np.ndarray:
    """The 11 outputs of :func:`steady_state` at every point, an array ``(11, n)``.

    Rows in the order of :data:`~chassis_lib.tire.mf_kernel.OUTPUTS`. One compiled pass
    over the points (:func:`steady_state_batch`).

    Raises
    ------
    ParameterError
        If an output is not finite, naming the first such operating point.
    """
    out = np.empty((len(OUTPUTS), points.fz.size))
    steady_state_batch(
        tyre.coefficients,
        points.fz,
        points.kappa,
        points.alpha,
        points.gamma,
        points.vx,
        points.p,
        alpha_star,
        limits != "off",
        out,
    )
    _require_finite(out, points, "one where the Magic Formula is finite")
    return out


def _require_finite(out: np.ndarray, points: OperatingPoints, allowed: str) -> None:
    if not np.all(np.isfinite(out)):
        bad = int(np.flatnonzero(~np.all(np.isfinite(out), axis=0))[0])
        values = (points.fz, points.kappa, points.alpha, points.gamma, points.vx, points.p)
        point = {key: float(a[bad]) for key, a in zip(_ARGUMENTS, values, strict=True)}
        raise ParameterError("operating point", point, allowed)


@dataclass(frozen=True)
class TyreForces:
    """Steady-state outputs of :func:`magic_formula`, each an array of the broadcast shape.

    Attributes
    ----------
    fx, fy : numpy.ndarray
        Longitudinal and lateral force [N] (ISO-W axes).
    mx, my, mz : numpy.ndarray
        Overturning, rolling-resistance and aligning moments [N m].
    mux, muy : numpy.ndarray
        Peak friction coefficients [-].
    trail : numpy.ndarray
        Pneumatic trail t [m].
    residual_torque : numpy.ndarray
        Residual aligning torque Mzr [N m].
    cornering_stiffness : numpy.ndarray
        Kya = By Cy Dy [N/rad] (negative in ISO axes: Fy opposes alpha).
    slip_stiffness : numpy.ndarray
        Kxk = Bx Cx Dx [N] (per unit slip ratio).
    """

    fx: np.ndarray
    fy: np.ndarray
    mx: np.ndarray
    my: np.ndarray
    mz: np.ndarray
    mux: np.ndarray
    muy: np.ndarray
    trail: np.ndarray
    residual_torque: np.ndarray
    cornering_stiffness: np.ndarray
    slip_stiffness: np.ndarray


def magic_formula(
    tyre: MagicFormulaTyre,
    vertical_load: np.ndarray | float,
    slip_ratio: np.ndarray | float = 0.0,
    slip_angle: np.ndarray | float = 0.0,
    inclination: np.ndarray | float = 0.0,
    speed: np.ndarray | float | None = None,
    pressure: np.ndarray | float | None = None,
    *,
    alpha_star: bool = False,
    limits: str = "saturate",
) -> TyreForces:
    """Steady-state Magic Formula forces and moments, pure and combined slip.

    Parameters
    ----------
    tyre : MagicFormulaTyre
        Parameter set from :func:`load_tyre`.
    vertical_load : array_like
        Vertical load Fz >= 0 [N].
    slip_ratio : array_like
        Longitudinal slip kappa = -Vsx/|Vx| [-] (-1 = locked wheel, > 0 driving).
    slip_angle : array_like
        Slip angle alpha [rad], |alpha| < pi/2 (ISO: positive alpha gives negative Fy).
    inclination : array_like
        Inclination (camber) angle gamma [rad].
    speed : array_like or None
        Longitudinal speed of the wheel centre Vx [m/s]; ``None`` = LONGVL. Negative
        speeds (rolling backwards) are allowed.
    pressure : array_like or None
        Inflation pressure [Pa] > 0; ``None`` = INFLPRES. MF 5.2 ignores it.
    alpha_star : bool
        ``True`` uses alpha* = tan(alpha) sgn(Vx), gamma* = sin(gamma) (4.E3)-(4.E4), the
        book's form (MFeval use mode 121); ``False`` uses alpha and gamma directly, as the
        TNO solver does (use mode 111).
    limits : {"saturate", "raise", "off"}
        Out-of-range inputs (the file's FZMIN..FZMAX, KPUMIN..KPUMAX, ALPMIN..ALPMAX,
        CAMMIN..CAMMAX, PRESMIN..PRESMAX): ``"saturate"`` clips them as MFeval does (use
        mode 1xx) and warns with :class:`InputRangeWarning`; ``"raise"`` raises
        :class:`~chassis_lib.validation.ParameterError` instead; both use MFeval's
        low-speed model below VXLOW and cap the curvature factors E at 1. ``"off"``
        evaluates the bare equations (use mode 2xx). A load below FZMIN is not clipped
        for the forces (MFeval uses FZMIN only in Mz, Mx and My).

    Returns
    -------
    TyreForces
        Fx, Fy, Mx, My, Mz and the intermediate quantities, broadcast shape of the inputs.

    Raises
    ------
    ParameterError
        For inputs that are not real numbers (strings, booleans), NaN or infinite
        inputs, a negative load, |slip angle| >= pi/2, a non-positive pressure, an
        unknown ``limits``, with ``limits="raise"`` an input outside the file's range, and
        (a guard) if any output is not finite.

    Notes
    -----
    Pure slip (Pacejka 2012, Section 4.3.2): ``Fx0 = Dx sin(Cx atan(Bx kx - Ex(Bx kx -
    atan(Bx kx)))) + SVx`` (4.E9), ``Fy0`` likewise (4.E19), ``Mz0 = -t Fy0 + Mzr``.
    Combined slip weights them with the cosine functions Gxa (4.E51) and Gyk (4.E59) and
    adds the slip-ratio-induced side force SVyk (4.E66). Departures from the book, all
    following MFeval 4.3.1 so that the reference data of ``data/tires/reference`` match,
    are listed in :mod:`chassis_lib.tire.mf_kernel`. The rolling-resistance moment My is
    negative for forward rolling (ISO-W).
    """
    require_bool("alpha_star", alpha_star)
    points = operating_points(
        tyre, vertical_load, slip_ratio, slip_angle, inclination, speed, pressure, limits=limits
    )
    out = steady_state_outputs(tyre, points, alpha_star=alpha_star, limits=limits)
    return TyreForces(*(row.reshape(points.shape) for row in out))


def relaxation_lengths(
    tyre: MagicFormulaTyre,
    vertical_load: np.ndarray | float,
    inclination: np.ndarray | float = 0.0,
    pressure: np.ndarray | float | None = None,
    *,
    alpha_star: bool = False,
    limits: str = "saturate",
) -> tuple[np.ndarray, np.ndarray]:
    """Relaxation lengths of the tyre for the transient slip model [m].

    Parameters
    ----------
    tyre : MagicFormulaTyre
        Parameter set; MF 6.1 needs ``[STRUCTURAL] LONGITUDINAL_STIFFNESS`` and
        ``LATERAL_STIFFNESS``, MF 5.2 needs ``PTX1`` and ``PTY1``, ``PTY2``.
    vertical_load, inclination, pressure, alpha_star, limits
        As in :func:`magic_formula` [N, rad, Pa].

    Returns
    -------
    sigma_kappa, sigma_alpha : numpy.ndarray
        Longitudinal and lateral relaxation lengths [m], broadcast shape of the inputs.
        MF 6.1: sigma = |K / C|, slip or cornering stiffness over the load- and
        pressure-dependent carcass stiffness (Besselink et al. 2010 [2]_, Eqs. 17-19);
        MF 5.2: sigma_kappa = (PTX1 + PTX2 dfz) exp(-PTX3 dfz) R0 Fz / Fz0,
        sigma_alpha = PTY1 sin(2 atan(Fz / (PTY2 Fz0'))) (1 - PKY3 |gamma|) R0 (MF-Tyre 5.2).

    Raises
    ------
    TirFormatError
        If the file lacks the entries above.
    ParameterError
        For bad inputs, as :func:`magic_formula`.
    """
    needed = (
        ("PTX1", "PTY1", "PTY2")
        if tyre.version == "5.2"
        else ("LONGITUDINAL_STIFFNESS", "LATERAL_STIFFNESS")
    )
    for key in needed:
        if tyre.parameters[key] == 0.0:
            raise TirFormatError(
                f"{tyre.source.path}: [{SECTION_OF[key]}] {key}",
                0.0 if key in tyre.source else None,
                "a non-zero entry (needed for the relaxation lengths)",
            )
    require_bool("alpha_star", alpha_star)
    points = operating_points(
        tyre, vertical_load, 0.0, 0.0, inclination, None, pressure, limits=limits
    )
    forces = steady_state_outputs(tyre, points, alpha_star=alpha_star, limits=limits)
    out = relaxation_outputs(tyre, points, forces, limits=limits)
    return out[0].reshape(points.shape), out[1].reshape(points.shape)


def relaxation_outputs(
    tyre: MagicFormulaTyre, points: OperatingPoints, forces: np.ndarray, *, limits: str
) -> np.ndarray:
    """Relaxation lengths and carcass stiffness at every point, an array ``(4, n)``.

    Rows sigma_kappa, sigma_alpha [m], Cx, Cy [N/m] (:func:`~chassis_lib.tire.mf_radii.
    relaxation_batch`); ``forces`` is :func:`steady_state_outputs` at the same loads,
    inclinations and pressures (its slip and cornering stiffness do not depend on the
    slips or the speed). The file's entries are not checked here.
    """
    out = np.empty((4, points.fz.size))
    relaxation_batch(
        tyre.coefficients,
        points.fz,
        points.gamma,
        points.p,
        np.ascontiguousarray(forces[OUTPUTS.index("slip_stiffness")]),
        np.ascontiguousarray(forces[OUTPUTS.index("cornering_stiffness")]),
        limits != "off",
        out,
    )
    return out


@dataclass(frozen=True)
class TyreRadii:
    """Outputs of :func:`tyre_radii`, arrays of the broadcast input shape.

    Attributes
    ----------
    effective_radius : numpy.ndarray
        Effective rolling radius Re [m] (Vx = Re omega at zero slip).
    angular_speed : numpy.ndarray
        Wheel spin speed omega = Vx (1 + kappa) / Re [rad/s].
    deflection : numpy.ndarray
        Vertical tyre deflection rho [m].
    loaded_radius : numpy.ndarray
        Loaded radius Rl = R_omega - rho [m].
    vertical_stiffness : numpy.ndarray
        Secant vertical stiffness Cz = Fz / rho [N/m].
    """

    effective_radius: np.ndarray
    angular_speed: np.ndarray
    deflection: np.ndarray
    loaded_radius: np.ndarray
    vertical_stiffness: np.ndarray


def tyre_radii(
    tyre: MagicFormulaTyre,
    vertical_load: np.ndarray | float,
    slip_ratio: np.ndarray | float = 0.0,
    slip_angle: np.ndarray | float = 0.0,
    inclination: np.ndarray | float = 0.0,
    speed: np.ndarray | float | None = None,
    pressure: np.ndarray | float | None = None,
    *,
    alpha_star: bool = False,
    limits: str = "saturate",
) -> TyreRadii:
    """Effective rolling radius, wheel speed and loaded radius of an MF 6.1 / 5.2 tyre.

    Parameters are those of :func:`magic_formula` (the combined-slip forces enter the
    loaded radius through Q_FCX, Q_FCY). For ``P_roll = My omega`` (tum2016 Section 3.2.2)
    use :attr:`TyreRadii.angular_speed`.

    Returns
    -------
    TyreRadii
        Re, omega, rho, Rl, Cz; see :func:`effective_rolling_radius` and
        :func:`loaded_radius` for the equations and the departures from MFeval.

    Raises
    ------
    TirFormatError
        If the file lacks VERTICAL_STIFFNESS, BREFF, DREFF or FREFF, or is MF 6.2
        (FITTYP 62: its loaded-radius model, with camber terms, is not implemented).
    ParameterError
        For bad inputs, as :func:`magic_formula`.

    Notes
    -----
    MF 5.2 files hold no Q_FZ2; it defaults to 0 (linear Fz = Cz rho), where MFeval uses
    readTIR's 1e-4: on MagicFormula52_Parameters the two differ by < 5e-7 relative.
    """
    for key in ("VERTICAL_STIFFNESS", "BREFF", "DREFF", "FREFF"):
        if key not in tyre.source:
            raise TirFormatError(
                f"{tyre.source.path}: [VERTICAL] {key}", None, "an entry (needed for the radii)"
            )
    if tyre.fittyp == 62:
        raise TirFormatError(
            f"{tyre.source.path}: [MODEL] FITTYP", 62, "61, 6 or 21 (MF 6.2 radii not implemented)"
        )
    require_bool("alpha_star", alpha_star)
    points = operating_points(
        tyre, vertical_load, slip_ratio, slip_angle, inclination, speed, pressure, limits=limits
    )
    forces = steady_state_outputs(tyre, points, alpha_star=alpha_star, limits=limits)
    out = radii_outputs(tyre, points, forces, limits=limits)
    return TyreRadii(*(row.reshape(points.shape) for row in out))


def radii_outputs(
    tyre: MagicFormulaTyre, points: OperatingPoints, forces: np.ndarray, *, limits: str
) -> np.ndarray:
    """Re, omega, rho, Rl, Cz at every point, an array ``(5, n)``.

    ``forces`` is :func:`steady_state_outputs` at the same (combined-slip) points, whose
    Fx and Fy enter the loaded radius. The file's entries are not checked here.

    Raises
    ------
    ParameterError
        If a radius is not finite, naming the first such operating point.
    """
    out = np.empty((5, points.fz.size))
    radii_batch(
        tyre.coefficients,
        points.fz,
        points.kappa,
        points.vx,
        points.p,
        np.ascontiguousarray(forces[OUTPUTS.index("fx")]),
        np.ascontiguousarray(forces[OUTPUTS.index("fy")]),
        limits != "off",
        out,
    )
    _require_finite(out, points, "one where the tyre radii are finite")
    return out


def _check_bounds(values, name, low, high, allowed, *, open_=False) -> None:
    bad = np.zeros(values.shape, dtype=bool)
    if low is not None:
        bad |= values <= low if open_ else values < low
    if high is not None:
        bad |= values >= high
    if np.any(bad):
        raise ParameterError(name, float(values[bad].flat[0]), allowed)


def _check_ranges(
    tyre: MagicFormulaTyre,
    inputs: Mapping[str, np.ndarray],
    limits: str,
    names: Mapping[str, str],
) -> None:
    # the high load limit and the angle, slip and pressure ranges of the file
    outside = []
    for key, (low, high) in tyre.validity_ranges().items():
        values, name = inputs[key], names[key]
        if key == "vertical_load":
            low = 0.0  # below FZMIN MFeval keeps the load for the forces
        mask = (values < low) | (values > high)
        if np.any(mask):
            if limits == "raise":
                raise ParameterError(
                    name,
                    float(values[mask].flat[0]),
                    f"a value in [{low:g}, {high:g}] (validity range of {tyre.name})",
                )
            outside.append(f"{name} outside [{low:g}, {high:g}]")
    if outside:
        warnings.warn(
            f"{tyre.name}: saturated to the file's ranges: " + "; ".join(outside),
            InputRangeWarning,
            stacklevel=4,
        )
