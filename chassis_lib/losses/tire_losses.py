"""Tyre power losses of tum2016 Section 3.2.2, Eqs. (1)-(5).

All forces and moments are those the road exerts on the tyre, in the ISO-W (TYDEX W)
contact-patch axes of :mod:`chassis_lib.tire` (x forward, y left, z up). In these axes a
tyre force or moment does the power ``F v`` on the wheel, so the power the tyre
*dissipates* is its negative. The paper writes the products without signs; the functions
below return them with the sign that makes a dissipated power positive:

=================  ===============================  ===========================  ======
channel            tum2016                          here                         >= 0
=================  ===============================  ===========================  ======
lateral slip       Eq. (1) ``P = v_y F_y``          ``-v_y F_y``                 yes
longitudinal slip  Eq. (2) ``P = F_x v_x kappa``    ``F_x |v_x| kappa``          yes
rolling            Eq. (3) ``P = T_y omega``        ``-T_y omega``               yes
camber             Eq. (4) ``P = T_x dgamma/dt``    ``-T_x dgamma/dt``           no
toe                Eq. (5) ``P = T_z ddelta/dt``    ``-T_z ddelta/dt``           no
=================  ===============================  ===========================  ======

* ``v_y`` is the lateral slip velocity of the contact patch; with the Magic Formula of
  :mod:`chassis_lib.tire` (``tan(alpha) = v_y/|v_x|``, ISO: a positive slip angle gives a
  negative ``F_y``) it is ``|v_x| tan(alpha)``, and ``-v_y F_y >= 0`` because the lateral
  force opposes the lateral slip.
* ``kappa = -v_sx/|v_x|`` (positive when driving), so the longitudinal slip velocity is
  ``v_sx = -kappa |v_x|`` and the loss ``-F_x v_sx = F_x |v_x| kappa`` is >= 0 whenever
  ``F_x`` has the sign of ``kappa``, as on the rising branch of every tyre characteristic.
  The paper's ``v_x`` is read as ``|v_x|`` so that the loss keeps its sign when reversing.
* ``T_y`` (the rolling resistance moment ``My``) opposes the spin ``omega``, so
  ``-T_y omega >= 0``.
* Eqs. (4)-(5) are computed "in the same way as the rolling resistance" (paper), but the
  overturning and aligning moments are mostly restoring, elastic moments: the products
  are signed powers that change sign over a steering or camber cycle and cancel over a
  closed cycle of a quasi-static moment. They are returned signed (positive: energy flows
  from the chassis into the tyre), not clipped, so that a ledger sums them honestly.

Each ``*_core`` function is the scalar, compiled (numba) form that a vehicle model's
compiled loop calls; the public functions are vectorised and validate their input.

References
----------
.. [1] tum2016: "Potential of an improved energy efficiency in the chassis", Automotive
   and Engine Technology 1(1-4), 15-25, 2016, Section 3.2.2.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from chassis_lib.deprecation import renamed_attribute
from chassis_lib.validation import require_finite_array

__all__ = [
    "CHANNELS",
    "camber_loss",
    "camber_loss_core",
    "lateral_slip_loss",
    "lateral_slip_loss_core",
    "longitudinal_slip_loss",
    "longitudinal_slip_loss_core",
    "rolling_loss",
    "rolling_loss_core",
    "toe_loss",
    "toe_loss_core",
    "tyre_losses",
]

#: The ledger channels of this module, in the order :func:`tyre_losses` returns them.
CHANNELS = (
    "tire_lateral_slip",
    "tire_longitudinal_slip",
    "rolling_resistance",
    "tire_camber",
    "tire_toe",
)


@njit(cache=True)
def lateral_slip_loss_core(lateral_slip_velocity, lateral_force):
    """Scalar Eq. (1): ``-v_y F_y`` [W] (compiled; no checks)."""
    return -lateral_slip_velocity * lateral_force


@njit(cache=True)
def longitudinal_slip_loss_core(longitudinal_force, longitudinal_velocity, slip_ratio):
    """Scalar Eq. (2): ``F_x |v_x| kappa`` [W] (compiled; no checks)."""
    return longitudinal_force * abs(longitudinal_velocity) * slip_ratio


@njit(cache=True)
def rolling_loss_core(rolling_resistance_moment, wheel_speed):
    """Scalar Eq. (3): ``-T_y omega`` [W] (compiled; no checks)."""
    return -rolling_resistance_moment * wheel_speed


@njit(cache=True)
def camber_loss_core(overturning_moment, camber_rate):
    """Scalar Eq. (4): ``-T_x dgamma/dt`` [W], signed (compiled; no checks)."""
    return -overturning_moment * camber_rate


@njit(cache=True)
def toe_loss_core(aligning_moment, steer_rate):
    """Scalar Eq. (5): ``-T_z ddelta/dt`` [W], signed (compiled; no checks)."""
    return -aligning_moment * steer_rate


def _arrays(**named) -> list[np.ndarray]:
    arrays = [require_finite_array(name, value) for name, value in named.items()]
    return list(np.broadcast_arrays(*arrays))


def lateral_slip_loss(lateral_slip_velocity, lateral_force) -> np.ndarray:
    """Power lost to lateral slip, Eq. (1) in tum2016 [W].

    Parameters
    ----------
    lateral_slip_velocity : array_like
        Lateral slip velocity v_y of the contact patch [m/s] (ISO-W;
        ``|v_x| tan(alpha)`` with the slip angle of :mod:`chassis_lib.tire`).
    lateral_force : array_like
        Lateral force F_y of the road on the tyre [N] (ISO-W).

    Returns
    -------
    numpy.ndarray
        ``P = -v_y F_y`` [W], >= 0 when the force opposes the slip (see the module notes).
    """
    v, f = _arrays(lateral_slip_velocity=lateral_slip_velocity, lateral_force=lateral_force)
    return -v * f


def longitudinal_slip_loss(longitudinal_force, longitudinal_velocity, slip_ratio) -> np.ndarray:
    """Power lost to longitudinal slip, Eq. (2) in tum2016 [W].

    Parameters
    ----------
    longitudinal_force : array_like
        F_x [N] (ISO-W, > 0 driving).
    longitudinal_velocity : array_like
        Speed v_x of the wheel centre along the wheel heading [m/s]; its magnitude is used.
    slip_ratio : array_like
        kappa = -v_sx/|v_x| [-] (> 0 driving, -1 locked wheel).

    Returns
    -------
    numpy.ndarray
        ``P = F_x |v_x| kappa`` [W].
    """
    f, v, k = _arrays(
        longitudinal_force=longitudinal_force,
        longitudinal_velocity=longitudinal_velocity,
        slip_ratio=slip_ratio,
    )
    return f * np.abs(v) * k


def rolling_loss(rolling_resistance_moment, wheel_speed) -> np.ndarray:
    """Power lost to rolling resistance, Eq. (3) in tum2016 [W].

    Parameters
    ----------
    rolling_resistance_moment : array_like
        T_y = My of the tyre model [N m] (ISO-W: negative when rolling forward).
    wheel_speed : array_like
        Spin omega of the wheel [rad/s] (ISO-W: positive rolling forward).

    Returns
    -------
    numpy.ndarray
        ``P = -T_y omega`` [W].
    """
    t, w = _arrays(rolling_resistance_moment=rolling_resistance_moment, wheel_speed=wheel_speed)
    return -t * w


def camber_loss(overturning_moment, camber_rate) -> np.ndarray:
    """Power of the overturning moment on the camber motion, Eq. (4) in tum2016 [W].

    Parameters
    ----------
    overturning_moment : array_like
        T_x = Mx [N m] (ISO-W).
    camber_rate : array_like
        d(gamma)/dt [rad/s].

    Returns
    -------
    numpy.ndarray
        ``P = -T_x dgamma/dt`` [W], signed: not a dissipation at every instant (see the
        module notes).
    """
    t, r = _arrays(overturning_moment=overturning_moment, camber_rate=camber_rate)
    return -t * r


def toe_loss(aligning_moment, steer_rate) -> np.ndarray:
    """Power of the aligning moment on the steer (toe) motion, Eq. (5) in tum2016 [W].

    Parameters
    ----------
    aligning_moment : array_like
        T_z = Mz [N m] (ISO-W).
    steer_rate : array_like
        d(delta)/dt of the wheel's steer angle (steering plus toe) [rad/s].

    Returns
    -------
    numpy.ndarray
        ``P = -T_z ddelta/dt`` [W], signed (see the module notes).
    """
    t, r = _arrays(aligning_moment=aligning_moment, steer_rate=steer_rate)
    return -t * r


def tyre_losses(
    *,
    lateral_slip_velocity,
    lateral_force,
    longitudinal_force,
    longitudinal_velocity,
    slip_ratio,
    rolling_resistance_moment,
    wheel_speed,
    overturning_moment=0.0,
    camber_rate=0.0,
    aligning_moment=0.0,
    steer_rate=0.0,
) -> dict[str, np.ndarray]:
    """All five tyre losses of tum2016 Eqs. (1)-(5) under their ledger channels [W].

    Returns
    -------
    dict
        ``{channel: power}`` for the channels of :data:`CHANNELS`, each an array [W].
    """
    return {
        "tire_lateral_slip": lateral_slip_loss(lateral_slip_velocity, lateral_force),
        "tire_longitudinal_slip": longitudinal_slip_loss(
            longitudinal_force, longitudinal_velocity, slip_ratio
        ),
        "rolling_resistance": rolling_loss(rolling_resistance_moment, wheel_speed),
        "tire_camber": camber_loss(overturning_moment, camber_rate),
        "tire_toe": toe_loss(aligning_moment, steer_rate),
    }


# The old names of RENAMED, for one release (chassis_lib.deprecation).
__getattr__ = renamed_attribute(__name__)
