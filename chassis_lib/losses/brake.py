"""Sliding-caliper drag of tum2016 Section 3.2.6: residual brake torque (Eq. 16, Figs. 5-9).

Model (the paper's description, with the readings this implementation makes)
-----------------------------------------------------------------------------
* **Overlap.** The disc is rigid. At three points of each pad (in-run, middle, out-run;
  Fig. 6) its faces sit ``u -+ h/2`` from their nominal planes: ``u`` the lateral
  position (first-order run-out plus the tilt of the disc under the torque on the upright,
  Eq. (16), through a linear torsional stiffness) and ``h`` the thickness variation
  (second order). A pad is rigid, so its *intrusion* is the largest of its three points;
  the **overlap** is the intrusion minus the current play of that pad.
* **Transfer function overlap -> residual torque (Fig. 7, Table 2).** Piston side, loaded
  from zero overlap: caliper and piston seals deform elastically in series up to 127 um
  (0.95 N m); then the caliper slides on its guide (Coulomb friction: torque constant)
  up to its end stop at 1 mm; then the piston seal alone deforms, up to 10.63 N m at
  1228 um; then the piston slides in its seal (constant torque) up to its end stop at
  6228 um; beyond, the housing stiffness (assumed). Reading: the Table 2 lengths are
  overlaps on the abscissa of Fig. 7, so the piston seal deforms by 1228 - 1000 um more
  than at the caliper's slip, and the caliper and the piston travel 873 um and 5000 um.
  From these the three seal stiffnesses follow in torque per overlap:
  ``k_cp = T_c/e_c`` (series), ``k_p = (T_p - T_c)/(e_p - s_c)``, ``1/k_c = 1/k_cp - 1/k_p``.
  The finger side "follows equivalent effects": the guide ring alone deforms (``k_c``) up
  to the same guide friction (0.95 N m, reached at ``T_c/k_c``), the caliper slides to its
  outboard end stop (the same travel, assumed), then the housing stiffness.
* **State and hysteresis.** Sliding is a change of play: a caliper slide moves both pads
  (the play grows on the pushing side and shrinks on the other), a piston slide changes the
  piston-side play only. The sliders are Coulomb elements; the elastic part is reversible.
  :func:`caliper_drag_step` updates the state for one disc position (compiled, for the
  vehicle loop); :func:`residual_torque_over_rotation` drives it over disc rotations.
  When both pads touch, the caliper slides when the difference of their torques exceeds
  the guide friction (a quasi-static reading of the floating caliper).
* **Brake application** (:func:`apply_brake`): if the piston force of the brake pressure
  exceeds the piston-seal friction, the pads are clamped onto the disc (the play is "taken
  into account"), and on release the piston seal rolls the piston back by the
  *piston retraction* and the guide ring the caliper by the *caliper retraction*, while
  the housing, spread by ``F/c_housing`` under pressure, closes the gap by as much. Higher
  pressure therefore leaves less play and more drag (the trend of Fig. 9). The two
  retractions are the off-brake behaviour the paper "fitted to meet the state of art's
  amount of residual brake torque": they are ``calibrated`` in ``data/tum2016/brake.toml``
  (:func:`calibrate_retractions`, targets in its ``[targets]`` section), bounded by the
  elastic deflection of each seal at slip (``T_p/k_p`` and ``T_c/k_c``), which a seal
  cannot return more than.
* Torque and force: ``T = mu_pad r_eff N`` per pad; residual torque = sum of both pads.

The lateral-acceleration effects the paper quantifies and then neglects (pad inertia
0.08 N m, caliper mass 0.2 N m) are :func:`lateral_acceleration_torque`, not part of the
state model, as in the paper.

References
----------
.. [1] tum2016, Section 3.2.6, Eq. (16), Table 2, Figs. 5-9.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import NamedTuple

import numpy as np
from numba import njit

from chassis_lib.losses._common import load_parameters, read_tum2016_section
from chassis_lib.params import ParameterTable, bounded, validate_fields
from chassis_lib.validation import (
    ParameterError,
    require_choice,
    require_finite_array,
    require_int,
    require_real,
)

__all__ = [
    "BRAKE_FILE",
    "CHANNEL",
    "SIDES",
    "STATE_SIZE",
    "CaliperCore",
    "CaliperDrag",
    "RotationResult",
    "apply_brake",
    "apply_brake_core",
    "brake_drag_loss",
    "calibrate_brake",
    "calibrate_retraction",
    "caliper_drag_step",
    "caliper_force_on_disc",
    "contact_point_angles",
    "disc_intrusions_core",
    "disc_tilt",
    "initial_state",
    "lateral_acceleration_torque",
    "load_brake",
    "load_brake_targets",
    "residual_torque_over_rotation",
    "transfer_function",
    "upright_torque",
    "workshop_drag_check",
]

#: Ledger channel of the caliper drag.
CHANNEL = "brake_drag"
#: Parameter file in ``data/tum2016/``.
BRAKE_FILE = "brake.toml"
#: Pad sides: the piston side (inboard) and the finger side (outboard).
SIDES = ("piston", "finger")
#: Length of the state vector: play inner, play outer [m], caliper position (outboard
#: positive) and piston position (extended towards the disc positive) [m].
STATE_SIZE = 4
_OPEN = 1.0  # [m] a play that no disc reaches: the other side "open"


@dataclass(frozen=True)
class CaliperDrag:
    """Parameters of the sliding-caliper drag model (SI units).

    Attributes
    ----------
    caliper_seal_deformation, caliper_seal_torque : float
        Table 2: 127 um, 0.95 N m [m, N m].
    caliper_end_stop : float
        Table 2: 1 mm [m] (overlap).
    piston_seal_deformation, piston_seal_torque : float
        Table 2: 1228 um, 10.63 N m [m, N m].
    piston_end_stop : float
        Table 2: 6228 um [m] (overlap).
    housing_stiffness : float
        c_housing [N/m] (assumed).
    pad_friction : float
        mu_pad [-] (assumed).
    effective_radius : float
        r_eff [m] (assumed).
    caliper_angle, pad_arc : float
        alpha_b and alpha_b,pad [rad] (assumed).
    piston_diameter : float
        [m] (assumed).
    torsional_stiffness : float
        Of hub, bearing and flange [N m/rad] (assumed).
    disc_runout, thickness_variation : float
        Amplitudes [m] (assumed).
    pad_mass, caliper_mass : float
        [kg] (calibrated to the paper's Delta T_rbt).
    max_lateral_acceleration : float
        [m/s^2] (assumed).
    piston_retraction : float
        Rollback of the piston by its seal after a brake release [m] (calibrated).
    caliper_retraction : float
        Return of the caliper by its guide ring after a release [m] (calibrated): the
        clearance of the finger-side pad.
    table : ParameterTable or None
        Entries the model was loaded from (not compared).
    """

    caliper_seal_deformation: float = bounded(0.0, 0.01, low_open=True, unit="m")
    caliper_seal_torque: float = bounded(0.0, 100.0, low_open=True, unit="N*m")
    caliper_end_stop: float = bounded(0.0, 0.05, low_open=True, unit="m")
    piston_seal_deformation: float = bounded(0.0, 0.05, low_open=True, unit="m")
    piston_seal_torque: float = bounded(0.0, 1000.0, low_open=True, unit="N*m")
    piston_end_stop: float = bounded(0.0, 0.1, low_open=True, unit="m")
    housing_stiffness: float = bounded(0.0, 1e11, low_open=True, unit="N/m")
    pad_friction: float = bounded(0.0, 1.0, low_open=True)
    effective_radius: float = bounded(0.0, 1.0, low_open=True, unit="m")
    caliper_angle: float = bounded(-2 * math.pi, 2 * math.pi, unit="rad")
    pad_arc: float = bounded(0.0, math.pi, unit="rad")
    piston_diameter: float = bounded(0.0, 0.2, low_open=True, unit="m")
    torsional_stiffness: float = bounded(0.0, 1e12, low_open=True, unit="N*m/rad")
    disc_runout: float = bounded(0.0, 0.01, unit="m")
    thickness_variation: float = bounded(0.0, 0.01, unit="m")
    pad_mass: float = bounded(0.0, 10.0, unit="kg")
    caliper_mass: float = bounded(0.0, 50.0, unit="kg")
    max_lateral_acceleration: float = bounded(0.0, 50.0, unit="m/s^2")
    piston_retraction: float = bounded(0.0, 0.01, unit="m")
    caliper_retraction: float = bounded(0.0, 0.01, unit="m")
    table: ParameterTable | None = field(default=None, compare=False, repr=False)

    def __post_init__(self) -> None:
        validate_fields(self, "brake.")
        order = (
            ("caliper_seal_deformation", "caliper_end_stop"),
            ("caliper_end_stop", "piston_seal_deformation"),
            ("piston_seal_deformation", "piston_end_stop"),
        )
        for low, high in order:
            if not getattr(self, low) < getattr(self, high):
                raise ParameterError(
                    f"brake.{high}", getattr(self, high), f"a value above brake.{low}"
                )
        if not self.piston_seal_torque > self.caliper_seal_torque:
            raise ParameterError(
                "brake.piston_seal_torque",
                self.piston_seal_torque,
                "a torque above the caliper seal torque (the caliper slides first)",
            )
        if not self.piston_stiffness > self.series_stiffness:
            raise ParameterError(
                "brake.piston_seal_deformation",
                self.piston_seal_deformation,
                "a piston-seal range stiffer than the series elastic range (else the "
                "guide ring would need a negative stiffness)",
            )
        limits = (
            ("piston_retraction", self.piston_rollback, "the piston seal's elastic deflection"),
            ("caliper_retraction", self.caliper_rollback, "the guide ring's elastic deflection"),
        )
        for name, limit, what in limits:
            if not getattr(self, name) <= limit * (1.0 + 1e-12):
                raise ParameterError(
                    f"brake.{name}", getattr(self, name), f"<= {limit:.6g} m ({what} at slip)"
                )
        if not self.caliper_retraction <= self.piston_retraction:
            raise ParameterError(
                "brake.caliper_retraction",
                self.caliper_retraction,
                f"<= brake.piston_retraction = {self.piston_retraction:.6g} m (the finger-side "
                "clearance is part of the total)",
            )

    @property
    def torque_per_force(self) -> float:
        """``mu_pad r_eff`` [m]: residual torque per pad normal force."""
        return self.pad_friction * self.effective_radius

    @property
    def series_stiffness(self) -> float:
        """k_cp: caliper and piston seals in series [N m per m of overlap]."""
        return self.caliper_seal_torque / self.caliper_seal_deformation

    @property
    def piston_stiffness(self) -> float:
        """k_p: piston seal alone, from the third segment of Fig. 7 [N m/m]."""
        return (self.piston_seal_torque - self.caliper_seal_torque) / (
            self.piston_seal_deformation - self.caliper_end_stop
        )

    @property
    def caliper_stiffness(self) -> float:
        """k_c: guide ring alone, ``1/k_c = 1/k_cp - 1/k_p`` [N m/m]."""
        return 1.0 / (1.0 / self.series_stiffness - 1.0 / self.piston_stiffness)

    @property
    def housing_torque_stiffness(self) -> float:
        """k_H = mu_pad r_eff c_housing [N m/m]."""
        return self.torque_per_force * self.housing_stiffness

    @property
    def caliper_travel(self) -> float:
        """Sliding travel of the caliper from the reference state to either end stop [m]."""
        return self.caliper_end_stop - self.caliper_seal_deformation

    @property
    def piston_travel(self) -> float:
        """Sliding travel of the piston into the housing to its end stop [m]."""
        return self.piston_end_stop - self.piston_seal_deformation

    @property
    def piston_rollback(self) -> float:
        """Elastic deflection of the piston seal at slip, ``T_p/k_p`` [m]."""
        return self.piston_seal_torque / self.piston_stiffness

    @property
    def caliper_rollback(self) -> float:
        """Elastic deflection of the guide ring at slip, ``T_c/k_c`` [m]."""
        return self.caliper_seal_torque / self.caliper_stiffness

    @property
    def piston_area(self) -> float:
        """Piston area [m^2]."""
        return math.pi * self.piston_diameter**2 / 4.0

    def as_core(self) -> CaliperCore:
        """The parameters as the compiled cores take them (:class:`CaliperCore`)."""
        return CaliperCore(
            series_range=self.caliper_seal_deformation,
            guide_friction=self.caliper_seal_torque,
            series_stiffness=self.series_stiffness,
            piston_stiffness=self.piston_stiffness,
            caliper_stiffness=self.caliper_stiffness,
            housing_torque_stiffness=self.housing_torque_stiffness,
            finger_elastic_range=self.caliper_rollback,
            piston_range=self.piston_seal_deformation - self.caliper_end_stop,
            piston_friction=self.piston_seal_torque,
            caliper_travel=self.caliper_travel,
            piston_travel=self.piston_travel,
            torque_per_force=self.torque_per_force,
            housing_stiffness=self.housing_stiffness,
            piston_area=self.piston_area,
            piston_retraction=self.piston_retraction,
            caliper_retraction=self.caliper_retraction,
        )

    def running_clearance(self, pressure: float) -> tuple[float, float]:
        """Plays of the piston-side and the finger-side pad after a release from
        ``pressure`` [Pa] with the disc at its nominal position [m] (negative: the pad
        is left pressed on the disc)."""
        pa = require_real("pressure", pressure, low=0.0, high=300e5, unit="Pa")
        state = apply_brake(self, initial_state(_OPEN, _OPEN), pa)
        return float(state[0]), float(state[1])


class CaliperCore(NamedTuple):
    """Parameters of the compiled caliper cores, SI (from :meth:`CaliperDrag.as_core`).

    Torques are residual torques [N m], lengths overlaps or travels [m], stiffnesses in
    torque per overlap [N m/m] unless named otherwise.
    """

    series_range: float  # e_c: elastic range of both seals in series
    guide_friction: float  # T_c: torque at which the caliper slides on its guide
    series_stiffness: float  # k_cp
    piston_stiffness: float  # k_p
    caliper_stiffness: float  # k_c
    housing_torque_stiffness: float  # k_H = mu_pad r_eff c_housing
    finger_elastic_range: float  # T_c / k_c: elastic range of the finger side
    piston_range: float  # elastic range of the piston seal alone, e_p - s_c
    piston_friction: float  # T_p: torque at which the piston slides in its seal
    caliper_travel: float  # sliding travel of the caliper to either end stop
    piston_travel: float  # sliding travel of the piston to its end stop
    torque_per_force: float  # mu_pad r_eff [m]
    housing_stiffness: float  # c_housing [N/m]
    piston_area: float  # [m^2]
    piston_retraction: float  # rollback of the piston after a release
    caliper_retraction: float  # return of the caliper after a release


def load_brake(path: Path | None = None, **overrides: float) -> CaliperDrag:
    """Load the caliper drag model of ``data/tum2016/brake.toml`` (or ``path``)."""
    return load_parameters(CaliperDrag, BRAKE_FILE, path, **overrides)


def load_brake_targets(path: Path | None = None) -> ParameterTable:
    """The literature targets of the off-brake behaviour (``[targets]`` of
    ``data/tum2016/brake.toml``): running clearance, its pressure, the workshop limit of
    the residual torque and the knock-back ratio, each with its (secondary) source."""
    return read_tum2016_section(BRAKE_FILE, "targets", path)


def initial_state(play_inner: float = 0.0, play_outer: float = 0.0) -> np.ndarray:
    """State of the reference position (caliper and piston mid-travel) with given plays [m].

    Returns
    -------
    numpy.ndarray
        ``[play_inner, play_outer, caliper_position, piston_position]`` (see
        :data:`STATE_SIZE`).
    """
    gi = require_real("play_inner", play_inner, low=-0.01, high=_OPEN, unit="m")
    go = require_real("play_outer", play_outer, low=-0.01, high=_OPEN, unit="m")
    return np.array([gi, go, 0.0, 0.0])


# --- compiled cores ----------------------------------------------------------------------


@njit(cache=True)
def _piston_side_torque(overlap, p):
    """Elastic backbone of the piston side [N m] (segments 1, 3 and 5 of Fig. 7)."""
    if overlap <= 0.0:
        return 0.0
    if overlap <= p.series_range:
        return p.series_stiffness * overlap
    if overlap <= p.series_range + p.piston_range:
        return p.guide_friction + p.piston_stiffness * (overlap - p.series_range)
    return p.piston_friction + p.housing_torque_stiffness * (
        overlap - p.series_range - p.piston_range
    )


@njit(cache=True)
def _finger_side_torque(overlap, p):
    """Elastic backbone of the finger side [N m]: guide ring, then the housing."""
    if overlap <= 0.0:
        return 0.0
    if overlap <= p.finger_elastic_range:
        return p.caliper_stiffness * overlap
    return p.guide_friction + p.housing_torque_stiffness * (overlap - p.finger_elastic_range)


@njit(cache=True)
def _slide(o_i, o_o, direction, limit, target, p):
    """Caliper slide ``0 <= d <= limit`` with ``B_i(o_i - s d) - B_o(o_o + s d) = target``
    (``s = direction``), by bisection on the monotone difference."""
    lo = 0.0
    hi = limit
    s = direction
    f_hi = _piston_side_torque(o_i - s * hi, p) - _finger_side_torque(o_o + s * hi, p)
    if s * (f_hi - target) >= 0.0:
        return hi
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        f = _piston_side_torque(o_i - s * mid, p) - _finger_side_torque(o_o + s * mid, p)
        if s * (f - target) > 0.0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


@njit(cache=True)
def caliper_drag_step(state, intrusion_inner, intrusion_outer, params):
    """One quasi-static update of the caliper state; returns the residual torque [N m].

    Parameters
    ----------
    state : numpy.ndarray
        ``[play_inner, play_outer, caliper_position, piston_position]`` [m], updated in
        place (plays grow by sliding; the positions keep the end stops).
    intrusion_inner, intrusion_outer : float
        How far the disc face reaches past its nominal plane towards the piston pad and
        towards the finger pad [m] (the largest of the pad's contact points).
    params : CaliperCore
        :meth:`CaliperDrag.as_core`.

    Returns
    -------
    tuple of 2 floats
        Residual torque of the piston-side pad and of the finger-side pad [N m].
    """
    p = params
    for _ in range(3):
        o_i = intrusion_inner - state[0]
        o_o = intrusion_outer - state[1]
        net = _piston_side_torque(o_i, p) - _finger_side_torque(o_o, p)
        moved = False
        if net > p.guide_friction and state[2] > -p.caliper_travel:  # the caliper slides inboard
            d = _slide(o_i, o_o, 1.0, state[2] + p.caliper_travel, p.guide_friction, p)
            state[0] += d
            state[1] -= d
            state[2] -= d
            moved = d > 0.0
        elif net < -p.guide_friction and state[2] < p.caliper_travel:  # the caliper slides outboard
            d = _slide(o_i, o_o, -1.0, p.caliper_travel - state[2], -p.guide_friction, p)
            state[0] -= d
            state[1] += d
            state[2] += d
            moved = d > 0.0
        o_i = intrusion_inner - state[0]
        if (
            o_i > p.series_range + p.piston_range and state[3] > -p.piston_travel
        ):  # the piston slides into the housing
            d = min(o_i - p.series_range - p.piston_range, state[3] + p.piston_travel)
            state[0] += d
            state[3] -= d
            moved = moved or d > 0.0
        if not moved:
            break
    o_i = intrusion_inner - state[0]
    o_o = intrusion_outer - state[1]
    return _piston_side_torque(o_i, p), _finger_side_torque(o_o, p)


@njit(cache=True)
def apply_brake_core(state, pressure, intrusion_inner, intrusion_outer, params):
    """Brake application and release at ``pressure`` [Pa]: resets the plays in place.

    If the piston force ``pressure x area`` does not exceed the piston-seal friction,
    nothing changes. Otherwise the pads clamp the disc where it is and, on release, the
    play left is ``piston retraction - housing recovery`` in total, of which the finger
    side gets the caliper retraction (less half the housing recovery) and the piston side
    the rest. ``params`` is a :class:`CaliperCore`.
    """
    p = params
    force = pressure * p.piston_area
    if force * p.torque_per_force <= p.piston_friction:  # below the seal friction: no change
        return
    recovery = force / p.housing_stiffness
    play_outer = p.caliper_retraction - 0.5 * recovery
    play_inner = p.piston_retraction - p.caliper_retraction - 0.5 * recovery
    new_inner = intrusion_inner + play_inner
    new_outer = intrusion_outer + play_outer
    shift = new_outer - state[1]  # caliper moves outboard by the finger-side play change
    caliper = min(max(state[2] + shift, -p.caliper_travel), p.caliper_travel)
    piston = state[3] + (state[0] - new_inner) - (caliper - state[2])
    state[0] = new_inner
    state[1] = new_outer
    state[2] = caliper
    state[3] = piston


# --- public, vectorised functions ----------------------------------------------------------


def transfer_function(brake: CaliperDrag, overlap, *, side: str = "piston") -> np.ndarray:
    """Residual torque along a path of overlaps of one pad, the other open (Fig. 7) [N m].

    Parameters
    ----------
    brake : CaliperDrag
    overlap : array_like
        Overlap of the disc with the pad from the reference state (zero play), in the order
        it is applied [m]; a path that rises and falls shows the hysteresis.
    side : str
        ``"piston"`` or ``"finger"``.

    Returns
    -------
    numpy.ndarray
        Torque of that pad at each point of the path [N m]. Loaded monotonically from zero,
        the piston side passes the Table 2 points.
    """
    require_choice("side", side, SIDES)
    path = require_finite_array("overlap", overlap).ravel()
    params = brake.as_core()
    state = initial_state(0.0, _OPEN) if side == "piston" else initial_state(_OPEN, 0.0)
    out = np.empty(path.size)
    for k, o in enumerate(path):
        if side == "piston":
            out[k] = caliper_drag_step(state, float(o), 0.0, params)[0]
        else:
            out[k] = caliper_drag_step(state, 0.0, float(o), params)[1]
    return out


def upright_torque(
    *,
    vertical_force,
    lateral_force=0.0,
    longitudinal_force=0.0,
    overturning_moment=0.0,
    aligning_moment=0.0,
    camber=0.0,
    static_radius: float,
    bearing_offset: float,
):
    """Torque acting on the upright, Eq. (16) in tum2016 [N m].

    ``T_res = ((Fy cos(g) - Fz sin(g)) r_stat + (Fz cos(g) + Fy sin(g)) s_bear + Tx, 0,
    -Fx s_bear + Tz)``, in the hub frame of :mod:`chassis_lib.losses.bearing`.

    Returns
    -------
    tuple of 2 numpy.ndarray
        The x- and z-components [N m] (the y-component is zero).
    """
    fz = require_finite_array("vertical_force", vertical_force)
    fy = require_finite_array("lateral_force", lateral_force)
    fx = require_finite_array("longitudinal_force", longitudinal_force)
    tx = require_finite_array("overturning_moment", overturning_moment)
    tz = require_finite_array("aligning_moment", aligning_moment)
    g = require_finite_array("camber", camber)
    r = require_real("static_radius", static_radius, low=0.0, low_open=True, unit="m")
    s = require_real("bearing_offset", bearing_offset, low=-1.0, high=1.0, unit="m")
    c, si = np.cos(g), np.sin(g)
    return (fy * c - fz * si) * r + (fz * c + fy * si) * s + tx, -fx * s + tz


def disc_tilt(brake: CaliperDrag, torque_x, torque_z):
    """Tilt of the disc under the upright torque, ``T_res / c_tilt`` [rad] (x, z)."""
    tx = require_finite_array("torque_x", torque_x)
    tz = require_finite_array("torque_z", torque_z)
    return tx / brake.torsional_stiffness, tz / brake.torsional_stiffness


def contact_point_angles(brake: CaliperDrag) -> np.ndarray:
    """Angles of the in-run, middle and out-run contact points in the disc plane [rad].

    Measured from the forward axis towards up; with the wheel rolling forward the disc
    material moves towards smaller angles, so it enters the pad at ``alpha_b + arc/2``.
    """
    half = 0.5 * brake.pad_arc
    return np.array([brake.caliper_angle + half, brake.caliper_angle, brake.caliper_angle - half])


@dataclass(frozen=True)
class RotationResult:
    """Result of :func:`residual_torque_over_rotation`, one entry per disc angle.

    Attributes
    ----------
    disc_angle : ndarray
        Rotation of the disc [rad].
    torque : ndarray
        Residual torque of both pads [N m].
    torque_piston, torque_finger : ndarray
        Per pad [N m].
    play_inner, play_outer : ndarray
        Plays after the update [m].
    intrusion_inner, intrusion_outer : ndarray
        Disc intrusions towards the pads [m].
    lateral_position : ndarray
        Lateral disc position at the (in-run, middle, out-run) points, shape (n, 3) [m].
    state : ndarray
        Final state (to continue a run).
    """

    disc_angle: np.ndarray
    torque: np.ndarray
    torque_piston: np.ndarray
    torque_finger: np.ndarray
    play_inner: np.ndarray
    play_outer: np.ndarray
    intrusion_inner: np.ndarray
    intrusion_outer: np.ndarray
    lateral_position: np.ndarray
    state: np.ndarray


@njit(cache=True)
def disc_lateral_position_core(angle, psi, offset, runout):
    """Lateral position of the disc's mid-plane at one pad contact point [m]: first-order
    run-out at disc rotation ``angle`` plus the tilt ``offset`` (compiled)."""
    return runout * math.cos(psi + angle) + offset


@njit(cache=True)
def disc_intrusions_core(angle, psi, offsets, runout, dtv):
    """Intrusions of the disc faces towards the piston pad and the finger pad [m].

    The largest over the pad's three contact points (angles ``psi``, tilt ``offsets``) of
    ``h/2 - u`` and ``u + h/2``, with the lateral position ``u`` and the second-order
    thickness variation ``h`` (compiled; shared by the rotation runs and the vehicle loop).
    """
    intr_i = -1e9
    intr_o = -1e9
    for j in range(3):
        u = disc_lateral_position_core(angle, psi[j], offsets[j], runout)
        h = dtv * math.cos(2.0 * (psi[j] + angle))
        intr_i = max(intr_i, 0.5 * h - u)
        intr_o = max(intr_o, u + 0.5 * h)
    return intr_i, intr_o


@njit(cache=True)
def _rotation_kernel(angles, psi, offsets, runout, dtv, state, params, out):
    for k in range(angles.shape[0]):
        for j in range(3):
            out[k, 6 + j] = disc_lateral_position_core(angles[k], psi[j], offsets[j], runout)
        intr_i, intr_o = disc_intrusions_core(angles[k], psi, offsets, runout, dtv)
        t_i, t_o = caliper_drag_step(state, intr_i, intr_o, params)
        out[k, 0] = t_i
        out[k, 1] = t_o
        out[k, 2] = state[0]
        out[k, 3] = state[1]
        out[k, 4] = intr_i
        out[k, 5] = intr_o


def residual_torque_over_rotation(
    brake: CaliperDrag,
    disc_angle,
    *,
    state=None,
    tilt_x: float = 0.0,
    tilt_z: float = 0.0,
    disc_runout: float | None = None,
    thickness_variation: float | None = None,
) -> RotationResult:
    """Residual brake torque while the disc turns through ``disc_angle`` (Fig. 8).

    Parameters
    ----------
    brake : CaliperDrag
    disc_angle : array_like
        Increasing disc rotation angles [rad] (several turns to let the state settle).
    state : array_like, optional
        Initial state (:func:`initial_state`, or the state after :func:`apply_brake`);
        default zero plays at the reference position. Not modified.
    tilt_x, tilt_z : float
        Tilt of the disc [rad] from :func:`disc_tilt` (constant over the run). A point of
        the disc plane at ``(x, z) = r_eff (cos psi, sin psi)`` moves laterally by
        ``tilt_z x - tilt_x z`` (rotation ``tilt x r``).
    disc_runout, thickness_variation : float, optional
        Amplitudes [m]; default the values of the parameter file.

    Returns
    -------
    RotationResult
    """
    angles = require_finite_array("disc_angle", disc_angle).ravel()
    if angles.size > 1 and np.any(np.diff(angles) < 0.0):
        raise ParameterError("disc_angle", disc_angle, "increasing angles")
    runout = brake.disc_runout if disc_runout is None else disc_runout
    runout = require_real("disc_runout", runout, low=0.0, high=0.01, unit="m")
    dtv = brake.thickness_variation if thickness_variation is None else thickness_variation
    dtv = require_real("thickness_variation", dtv, low=0.0, high=0.01, unit="m")
    tx = require_real("tilt_x", tilt_x, low=-0.1, high=0.1, unit="rad")
    tz = require_real("tilt_z", tilt_z, low=-0.1, high=0.1, unit="rad")
    start = initial_state() if state is None else require_finite_array("state", state)
    if start.shape != (STATE_SIZE,):
        raise ParameterError("state", state, f"a vector of {STATE_SIZE} numbers")
    work = start.astype(float).copy()
    psi = contact_point_angles(brake)
    r = brake.effective_radius
    offsets = tz * r * np.cos(psi) - tx * r * np.sin(psi)
    out = np.empty((angles.size, 9))
    _rotation_kernel(angles, psi, offsets, runout, dtv, work, brake.as_core(), out)
    return RotationResult(
        disc_angle=angles,
        torque=out[:, 0] + out[:, 1],
        torque_piston=out[:, 0],
        torque_finger=out[:, 1],
        play_inner=out[:, 2],
        play_outer=out[:, 3],
        intrusion_inner=out[:, 4],
        intrusion_outer=out[:, 5],
        lateral_position=out[:, 6:9],
        state=work,
    )


def apply_brake(
    brake: CaliperDrag,
    state,
    pressure: float,
    *,
    intrusion_inner: float = 0.0,
    intrusion_outer: float = 0.0,
) -> np.ndarray:
    """State after applying and releasing the brake at ``pressure`` [Pa] (Fig. 9).

    Parameters
    ----------
    brake : CaliperDrag
    state : array_like
        State before (not modified).
    pressure : float
        Brake pressure [Pa] in [0, 300e5].
    intrusion_inner, intrusion_outer : float
        Disc position at the pads when the brake clamps it [m].

    Returns
    -------
    numpy.ndarray
        The new state (see :func:`apply_brake_core` for the rule).
    """
    work = require_finite_array("state", state).astype(float).copy()
    if work.shape != (STATE_SIZE,):
        raise ParameterError("state", state, f"a vector of {STATE_SIZE} numbers")
    pa = require_real("pressure", pressure, low=0.0, high=300e5, unit="Pa")
    ii = require_real("intrusion_inner", intrusion_inner, low=-0.01, high=0.01, unit="m")
    io = require_real("intrusion_outer", intrusion_outer, low=-0.01, high=0.01, unit="m")
    apply_brake_core(work, pa, ii, io, brake.as_core())
    return work


def calibrate_retraction(
    brake: CaliperDrag, running_clearance: float, pressure: float
) -> CaliperDrag:
    """The brake with the piston retraction that leaves ``running_clearance`` [m] after a
    release from ``pressure`` [Pa] (closed form, the caliper retraction kept).

    The total play after a release is ``x_p,ret - F/c_housing`` (:func:`apply_brake_core`)
    with ``F = pressure x piston area``, so ``x_p,ret = clearance + F/c_housing``.

    Raises
    ------
    ParameterError
        If the clearance or the pressure is out of range, or the retraction it needs
        exceeds the piston seal's elastic deflection at slip (the seal cannot return more).
    """
    clearance = require_real("running_clearance", running_clearance, low=0.0, high=1e-3)
    pa = require_real("pressure", pressure, low=0.0, high=300e5, unit="Pa")
    if not pa * brake.piston_area * brake.torque_per_force > brake.piston_seal_torque:
        raise ParameterError(
            "pressure", pa, "a pressure whose piston force exceeds the piston-seal friction"
        )
    retraction = clearance + pa * brake.piston_area / brake.housing_stiffness
    return replace(brake, piston_retraction=retraction)


def calibrate_brake(brake: CaliperDrag, targets: ParameterTable | None = None) -> CaliperDrag:
    """The brake calibrated to the literature targets of ``[targets]`` (default the file's).

    Two values, solved together: the housing stiffness at which the workshop drag check
    after a firm application (``check_pressure``) reads the workshop limit
    (``residual_torque_limit``) after 10 revolutions, and, for each housing stiffness,
    the piston retraction that leaves the ``running_clearance`` after the
    ``calibration_pressure`` (:func:`calibrate_retraction`). The reading falls as the
    housing stiffens (less spring-back onto the disc after the release), so the
    stiffness is found by bisection on its logarithm.

    Raises
    ------
    ParameterError
        If no housing stiffness up to 500 kN/mm meets the limit.
    """
    t = (targets if targets is not None else load_brake_targets()).si_values()

    def reading(stiffness: float) -> tuple[float, CaliperDrag]:
        trial = calibrate_retraction(
            replace(brake, housing_stiffness=stiffness),
            t["running_clearance"],
            t["calibration_pressure"],
        )
        return workshop_drag_check(trial, t["check_pressure"]).after_revolutions, trial

    # the softest housing with which the seal can still return the clearance
    softest = (
        t["calibration_pressure"]
        * brake.piston_area
        / (brake.piston_rollback - t["running_clearance"])
    )
    low, high = math.log(1.001 * max(softest, 1e6)), math.log(5e8)
    if reading(math.exp(high))[0] > t["residual_torque_limit"]:
        raise ParameterError("housing_stiffness", math.exp(high), "a housing that meets the limit")
    if reading(math.exp(low))[0] <= t["residual_torque_limit"]:
        return reading(math.exp(low))[1]
    for _ in range(50):
        mid = 0.5 * (low + high)
        if reading(math.exp(mid))[0] > t["residual_torque_limit"]:
            low = mid
        else:
            high = mid
    return reading(math.exp(high))[1]


@dataclass(frozen=True)
class WorkshopCheck:
    """Residual torque of one brake in the manner of a workshop drag check.

    Attributes
    ----------
    pressure : float
        Pressure of the application [Pa].
    at_release : float
        Residual torque with the disc still, right after the release [N m].
    revolutions : ndarray
        Mean residual torque over each disc revolution after the release [N m].
    clearance : tuple of float
        Plays of the piston-side and finger-side pad at the release [m].
    """

    pressure: float
    at_release: float
    revolutions: np.ndarray
    clearance: tuple[float, float]

    @property
    def after_revolutions(self) -> float:
        """Mean residual torque over the last revolution [N m] (the check's reading)."""
        return float(self.revolutions[-1])

    @property
    def knockback_ratio(self) -> float:
        """Last revolution's mean over the torque at release [-] (``nan`` without drag at
        release)."""
        return self.after_revolutions / self.at_release if self.at_release > 0.0 else math.nan


def workshop_drag_check(
    brake: CaliperDrag,
    pressure: float,
    *,
    revolutions: int = 10,
    points_per_revolution: int = 360,
    play: float = 300e-6,
) -> WorkshopCheck:
    """Apply the brake at ``pressure`` [Pa] from ``play`` [m] on each pad, release, and turn
    the disc ``revolutions`` times (the workshop manuals' drag check, with the model's
    run-out and thickness variation, no disc tilt).

    Returns
    -------
    WorkshopCheck
    """
    pa = require_real("pressure", pressure, low=0.0, high=300e5, unit="Pa")
    turns = require_int("revolutions", revolutions, low=1, high=1000)
    points = require_int("points_per_revolution", points_per_revolution, low=12, high=3600)
    start = apply_brake(brake, initial_state(play, play), pa)
    angles = np.linspace(0.0, 2.0 * math.pi * turns, turns * points, endpoint=False)
    run = residual_torque_over_rotation(brake, angles, state=start)
    still = residual_torque_over_rotation(brake, np.zeros(1), state=start)
    return WorkshopCheck(
        pressure=pa,
        at_release=float(still.torque[0]),
        revolutions=run.torque.reshape(turns, points).mean(axis=1),
        clearance=(float(start[0]), float(start[1])),
    )


def caliper_force_on_disc(brake_torque, effective_radius: float, caliper_angle: float):
    """Force of the pads on the disc in the hub frame [N] (x, z), for the bearing loads.

    For a wheel rolling forward (spin positive about the outboard axis), a braking torque
    ``T_b >= 0`` at the caliper angle ``psi`` gives the tangential friction force
    ``(T_b/r_eff) (-sin(psi), cos(psi))``: at a caliper behind the axle it pushes the disc
    down.
    """
    tb = require_finite_array("brake_torque", brake_torque)
    r = require_real("effective_radius", effective_radius, low=0.0, low_open=True, unit="m")
    psi = require_real("caliper_angle", caliper_angle, low=-2 * math.pi, high=2 * math.pi)
    return -tb / r * math.sin(psi), tb / r * math.cos(psi)


def lateral_acceleration_torque(
    brake: CaliperDrag, mass: float, lateral_acceleration: float
) -> float:
    """Additional residual torque of a mass pressed on a pad by lateral acceleration [N m].

    ``Delta T_rbt = mu_pad r_eff m a_y`` (tum2016 Section 3.2.6 quantifies it for the pad
    inertia, 0.08 N m, and the caliper mass, 0.2 N m, and neglects it).
    """
    m = require_real("mass", mass, low=0.0, high=100.0, unit="kg")
    a = require_real("lateral_acceleration", lateral_acceleration, low=0.0, high=50.0)
    return brake.torque_per_force * m * a


def brake_drag_loss(residual_torque, wheel_speed) -> np.ndarray:
    """Power lost to caliper drag, ``T_rbt |omega|`` [W] >= 0."""
    t = require_finite_array("residual_torque", residual_torque)
    if np.any(t < 0.0):
        raise ParameterError("residual_torque", residual_torque, "torques >= 0 N*m")
    return t * np.abs(require_finite_array("wheel_speed", wheel_speed))
