"""Linear first-order relaxation-length model of the transient tyre slips, low-speed damped.

tum2016 Section 3.1: "To represent the transient tire behavior via relaxation lengths, the
linear model implementation was selected with a damping factor at low speeds varied by
the longitudinal velocity." This module is that model, in the form of Pacejka's book [1]_
(Chapter 7, the single-contact-point relaxation model, and the low-speed damping of the
MF-Tyre transient models). The contact point's deflections u (longitudinal) and v
(lateral) [m] relax towards the steady state over the relaxation lengths:

.. math::

    \\frac{du}{dt} = -V_{sx} - \\frac{|V_x|}{\\sigma_\\kappa} u, \\qquad
    \\frac{dv}{dt} = V_{sy} - \\frac{|V_x|}{\\sigma_\\alpha} v, \\qquad
    \\kappa' = \\frac{u}{\\sigma_\\kappa}, \\quad \\tan\\alpha' = \\frac{v}{\\sigma_\\alpha},

with the slip velocities of the ISO-W steady-state model (MFeval's sign convention):
V_sx = -kappa |Vx|, V_sy = tan(alpha) |Vx|. In steady state kappa' = kappa and
alpha' = alpha; at standstill u and v are the carcass deflections (a spring). Below
VXLOW the damped slips

.. math::

    \\kappa'' = \\kappa' - \\frac{k_{Vlow} V_{sx}}{K_{x\\kappa}}, \\quad
    \\tan\\alpha'' = \\tan\\alpha' - \\frac{k_{Vlow} V_{sy}}{K_{y\\alpha}}, \\quad
    k_{Vlow} = \\tfrac12 k_{Vlow,0} \\left(1 + \\cos\\frac{\\pi |V_x|}{V_{xlow}}\\right)

add a force -k_Vlow V_s opposing the slip velocity, which damps the undamped
carcass-spring oscillation of a wheel near standstill; above VXLOW k_Vlow = 0. The
transient slips are then fed to :func:`~chassis_lib.tire.magic_formula.steady_state` in
place of kappa and alpha. k_Vlow0 [N s/m] is not a ``.tir`` entry and tum2016 gives no
value: callers must choose it and say so (no default is invented here).

The relaxation lengths sigma_kappa, sigma_alpha come from
:func:`~chassis_lib.tire.magic_formula.relaxation_lengths` (load dependent) or
:func:`~chassis_lib.tire.magic_formula.relaxation_length` inside compiled code.
Departure: the book's equation numbers for the low-speed damping term could not be
checked here; the form above is the one of the MF-Tyre linear transient model.

References
----------
.. [1] H. B. Pacejka, Tire and Vehicle Dynamics, 3rd ed., Butterworth-Heinemann, 2012,
   Chapter 7 (non-steady-state out-of-plane string-based tyre models, the relaxation
   length) and Section 4.3.2 (the steady-state model the slips feed).
.. [2] tum2016 (see ``book/``), Section 3.1.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from chassis_lib.validation import ParameterError, require_finite_array, require_real

__all__ = [
    "low_speed_damping",
    "relaxation_step",
    "simulate_transient_slip",
    "transient_slip",
]


@njit(cache=True)
def low_speed_damping(speed, k_vlow0, vxlow):
    """k_Vlow = k_Vlow0 (1 + cos(pi |Vx| / VXLOW)) / 2 below VXLOW, else 0 [N s/m]."""
    if abs(speed) >= vxlow:
        return 0.0
    return 0.5 * k_vlow0 * (1.0 + math.cos(math.pi * abs(speed) / vxlow))


@njit(cache=True)
def relaxation_step(u, v, vsx, vsy, speed, sigma_kappa, sigma_alpha, dt):
    """Advance the deflections (u, v) [m] by ``dt`` [s], inputs held constant over the step.

    The linear ODEs are solved exactly (exponential integrator), so the step is stable
    for any ``dt``, also when the time constant sigma/|Vx| is much shorter than ``dt``.
    Arguments are plain floats: slip velocities ``vsx``, ``vsy`` and speed [m/s],
    relaxation lengths [m] (> 0). Returns ``(u_new, v_new)``.
    """
    rate_x = abs(speed) / sigma_kappa
    rate_y = abs(speed) / sigma_alpha
    # phi = (1 - exp(-rate dt)) / rate, -> dt at standstill (pure integration)
    phi_x = -math.expm1(-rate_x * dt) / rate_x if rate_x > 0.0 else dt
    phi_y = -math.expm1(-rate_y * dt) / rate_y if rate_y > 0.0 else dt
    u_new = u * math.exp(-rate_x * dt) - vsx * phi_x
    v_new = v * math.exp(-rate_y * dt) + vsy * phi_y
    return u_new, v_new


@njit(cache=True)
def transient_slip(u, v, vsx, vsy, speed, sigma_kappa, sigma_alpha, kxk, kya, k_vlow0, vxlow):
    """Transient slip ratio kappa'' [-] and slip angle alpha'' [rad] from the deflections.

    ``kxk`` [N] and ``kya`` [N/rad] are the slip and cornering stiffnesses (non-zero
    when ``k_vlow0`` > 0); ``k_vlow0`` [N s/m] and ``vxlow`` [m/s] set the low-speed
    damping. Returns ``(kappa, alpha)`` to feed the steady-state Magic Formula.
    """
    kappa = u / sigma_kappa
    tan_alpha = v / sigma_alpha
    k_vlow = low_speed_damping(speed, k_vlow0, vxlow)
    if k_vlow > 0.0:
        kappa -= k_vlow * vsx / kxk
        tan_alpha -= k_vlow * vsy / kya
    return kappa, math.atan(tan_alpha)


@njit(cache=True)
def _simulate(time, speed, vsx, vsy, sigma_kappa, sigma_alpha, kxk, kya, k_vlow0, vxlow, u, v):
    n = time.shape[0]
    kappa = np.empty(n)
    alpha = np.empty(n)
    for i in range(n):
        if i > 0:  # inputs of the previous sample held over the step (zero-order hold)
            u, v = relaxation_step(
                u,
                v,
                vsx[i - 1],
                vsy[i - 1],
                speed[i - 1],
                sigma_kappa[i - 1],
                sigma_alpha[i - 1],
                time[i] - time[i - 1],
            )
        kappa[i], alpha[i] = transient_slip(
            u, v, vsx[i], vsy[i], speed[i], sigma_kappa[i], sigma_alpha[i], kxk[i], kya[i],
            k_vlow0, vxlow,
        )  # fmt: skip
    return kappa, alpha


def simulate_transient_slip(
    time: np.ndarray,
    speed: np.ndarray | float,
    longitudinal_slip_velocity: np.ndarray | float,
    lateral_slip_velocity: np.ndarray | float,
    sigma_kappa: np.ndarray | float,
    sigma_alpha: np.ndarray | float,
    *,
    slip_stiffness: np.ndarray | float = 1.0,
    cornering_stiffness: np.ndarray | float = -1.0,
    k_vlow0: float = 0.0,
    vxlow: float = 1.0,
    initial_deflection: tuple[float, float] = (0.0, 0.0),
) -> tuple[np.ndarray, np.ndarray]:
    """Transient slip ratio and slip angle along a time series (tum2016 Section 3.1).

    Parameters
    ----------
    time : array_like
        Sample times [s], strictly increasing.
    speed : array_like
        Longitudinal speed of the wheel centre Vx [m/s].
    longitudinal_slip_velocity : array_like
        V_sx = Vx - Omega Re [m/s] (= -kappa |Vx|).
    lateral_slip_velocity : array_like
        V_sy = tan(alpha) |Vx| [m/s] (ISO-W, positive for positive slip angle).
    sigma_kappa, sigma_alpha : array_like
        Relaxation lengths [m], > 0 (e.g. from ``relaxation_lengths``).
    slip_stiffness, cornering_stiffness : array_like
        Kxk [N] and Kya [N/rad] for the low-speed damping (non-zero; Kya < 0 in ISO-W).
        Unused when ``k_vlow0`` is 0.
    k_vlow0 : float
        Low-speed damping constant [N s/m], >= 0; 0 switches the damping off.
    vxlow : float
        Speed below which the damping acts [m/s], > 0 (VXLOW of the ``.tir`` file).
    initial_deflection : tuple of float
        (u, v) at ``time[0]`` [m].

    Returns
    -------
    kappa, alpha : numpy.ndarray
        Transient slip ratio [-] and slip angle [rad] at each sample.

    Raises
    ------
    ParameterError
        For non-finite inputs, times not strictly increasing, non-positive relaxation
        lengths or ``vxlow``, a negative ``k_vlow0``, zero stiffness with damping on.
    """
    t = require_finite_array("time", time)
    if t.ndim != 1 or t.size < 1 or np.any(np.diff(t) <= 0.0):
        raise ParameterError("time", time, "a 1-D array of strictly increasing times [s]")
    k0 = require_real("k_vlow0", k_vlow0, low=0.0, unit="N s/m")
    low = require_real("vxlow", vxlow, low=0.0, low_open=True, unit="m/s")
    named = {
        "speed": speed,
        "longitudinal_slip_velocity": longitudinal_slip_velocity,
        "lateral_slip_velocity": lateral_slip_velocity,
        "sigma_kappa": sigma_kappa,
        "sigma_alpha": sigma_alpha,
        "slip_stiffness": slip_stiffness,
        "cornering_stiffness": cornering_stiffness,
    }
    arrays = {}
    for name, value in named.items():
        array = require_finite_array(name, value)
        try:
            # a C copy: broadcast_to gives a read-only view, which numba would compile apart
            arrays[name] = np.array(np.broadcast_to(array, t.shape), dtype=float, order="C")
        except ValueError:
            raise ParameterError(name, value, f"a scalar or an array of shape {t.shape}") from None
    for name in ("sigma_kappa", "sigma_alpha"):
        if np.any(arrays[name] <= 0.0):
            raise ParameterError(name, float(arrays[name].min()), "relaxation lengths > 0 m")
    if k0 > 0.0:
        for name in ("slip_stiffness", "cornering_stiffness"):
            if np.any(arrays[name] == 0.0):
                raise ParameterError(name, 0.0, "a non-zero stiffness when k_vlow0 > 0")
    u0 = require_real("initial_deflection[0]", initial_deflection[0], unit="m")
    v0 = require_real("initial_deflection[1]", initial_deflection[1], unit="m")
    return _simulate(
        np.array(t, dtype=float, order="C"),  # one array type (a C copy): one compile
        arrays["speed"],
        arrays["longitudinal_slip_velocity"],
        arrays["lateral_slip_velocity"],
        arrays["sigma_kappa"],
        arrays["sigma_alpha"],
        arrays["slip_stiffness"],
        arrays["cornering_stiffness"],
        k0,
        low,
        u0,
        v0,
    )
