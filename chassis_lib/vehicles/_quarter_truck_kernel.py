"""Compiled time loop of the centramatic quarter truck (Sections 2.1-2.2), numba ``@njit``.

:func:`run` integrates the three degrees of freedom of one wheel end (ground speed u of
the wheel centre and sprung mass, vertical displacement of the wheel centre, vertical
displacement of the sprung mass) with the classical fixed-step Runge-Kutta scheme (RK4).
The wheel turns at a preset angular speed; the imbalance mass rotates with it. The
energy flows (preset input, rolling resistance, tyre slip, tyre vertical damping, shock
damper, aerodynamic drag) are integrated as extra states of the same RK4 scheme, so that
the ledger closes to the scheme's truncation error (far below 1e-6 of the input work).

The excitation is periodic with the period of one wheel revolution, and the step is an
integer fraction of it. Once the state at the end of a revolution repeats the one a
revolution earlier (tolerances ``tol_velocity``, ``tol_position``), the remaining whole
revolutions are not stepped: every energy channel gets the last revolution's work times
their number, and only the last partial revolution is stepped again.

The loop runs in chunks of steps (:func:`advance`, then :func:`finish` for the last
partial revolution) on state kept in arrays between the calls, so that
:func:`chassis_lib.progress.run_chunked` can return to Python between chunks: Ctrl-C
stops a run within a fraction of a second and long runs show progress. The chunking
does not change a single operation of the arithmetic: a run gives the same bits however
it is cut.

The parameters cross into the compiled code as one named structure
(:class:`QuarterTruckModel`). Everything is float or int;
:func:`chassis_lib.vehicles.quarter_truck.simulate` validates the inputs and wraps the
outputs. Nothing is checked here.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from chassis_lib.suspension import damper_curve_force_core
from chassis_lib.tire.simple_pacejka import fx_magic, rolling_radius_core

__all__ = [
    "FAILED",
    "FINISHED",
    "LEDGER_FIELDS",
    "RECORD_FIELDS",
    "STATE_FIELDS",
    "LoopState",
    "QuarterTruckModel",
    "advance",
    "finish",
    "new_state",
    "stored_energy",
]

FINISHED = 0
FAILED = 1  # a non-finite state, the wheel centre stopped, or a runaway displacement


class QuarterTruckModel(NamedTuple):
    """Parameters of one wheel end as the compiled loop reads them (SI units)."""

    sprung_mass: float  # m_s [kg]
    unsprung_mass: float  # m_u, centred (tyre, rim, disc, balancer, centred imbalance) [kg]
    imbalance_mass: float  # m_i, eccentric [kg]
    imbalance_radius: float  # r_i [m]
    spring_rate: float  # k_s [N/m]
    spring_preload: float  # static compression s_0 [m]
    tire_stiffness: float  # k_z [N/m]
    tire_damping: float  # b_z [N s/m]
    tire_preload: float  # static deflection d_0 [m]
    radius: float  # unloaded radius r [m]
    rolling: float  # mu_r [-]
    threshold: float  # v_e [m/s]
    omega: float  # preset angular speed [rad/s]
    drag: float  # 0.5 rho C_d A x share [N s^2/m^2]
    gravity: float  # g [m/s^2]
    nominal_load: float  # F_zN [N]
    cr1: float
    cr2: float
    cr3: float
    damper_factor: float  # (1 - degradation) x axle factor [-]
    phase: float  # initial angle of the imbalance phi_0 [rad]


STATE_FIELDS = ("u", "z_wheel", "w_wheel", "z_body", "w_body")
LEDGER_FIELDS = (
    "drive",
    "rolling_resistance",
    "tire_longitudinal_slip",
    "tire_damping",
    "dampers",
    "aerodynamic_drag",
)
RECORD_FIELDS = (
    "t",
    "dv",
    "damper_force",
    "spring_force",
    "tire_force",
    "fx",
    "power",
    "z_wheel",
    "z_body",
    "u",
)
_N_STATE = 5
_N_LEDGER = 6
_N_Y = _N_STATE + _N_LEDGER


@njit(cache=True)
def _forces(tau, y, p, cfx, dvel, dcoef, out):
    """Derivatives of ``y`` at time ``tau`` into the revolution; extra outputs in ``out``.

    ``out`` = (du, dz_u, dw_u, dz_s, dw_s, P_in, P_rr, P_slip, P_tyre, P_damper, P_drag,
    dv, F_damper, F_spring, F_z, F_x). Returns False if the wheel centre stopped.
    """
    u = y[0]
    z_u = y[1]
    w_u = y[2]
    z_s = y[3]
    w_s = y[4]
    m_s = p.sprung_mass
    m_u = p.unsprung_mass
    m_i = p.imbalance_mass
    g = p.gravity
    omega = p.omega
    kz = p.tire_stiffness
    if u <= 0.0:
        return False

    # Tyre, centramatic Section 2.1.3: vertical spring-damper (never pulling), effective
    # rolling radius, slip and the '89 longitudinal force on the total slip magnitude.
    d = p.tire_preload - z_u
    d_rate = -w_u
    fz = 0.0
    if d > 0.0:
        fz = kz * d + p.tire_damping * d_rate
        if fz < 0.0:
            fz = 0.0
    re = rolling_radius_core(d, p.radius, kz, p.nominal_load, p.cr1, p.cr2, p.cr3)
    vsx = re * omega - u
    fx = fx_magic(100.0 * abs(vsx) / u, fz, cfx)
    if vsx < 0.0:
        fx = -fx
    # Rolling resistance torque (Section 2.1.3), |T_y| = mu_r r F_z sign(v_x).
    ramp = 1.0 if u > p.threshold else u / p.threshold
    t_rr = p.rolling * p.radius * fz * ramp

    # Spring (Section 2.1.1) and damper (Section 2.1.2); dv > 0 is extension.
    s = p.spring_preload - (z_s - z_u)
    f_spring = p.spring_rate * s
    dv = w_s - w_u
    f_damper = damper_curve_force_core(dv, dvel, dcoef, p.damper_factor)

    # Imbalance on the wheel circumference, turning forwards (clockwise seen with x
    # forward and z up): rho = r_i (cos phi, sin phi), phi = phi_0 - omega t.
    phi = p.phase - omega * tau
    rho_x = p.imbalance_radius * math.cos(phi)
    rho_z = p.imbalance_radius * math.sin(phi)
    centrifugal = m_i * omega * omega
    f_drag = p.drag * u * u

    du = (fx - f_drag + centrifugal * rho_x) / (m_s + m_u + m_i)
    dw_u = (fz - f_spring + f_damper - (m_u + m_i) * g + centrifugal * rho_z) / (m_u + m_i)
    dw_s = (f_spring - f_damper - m_s * g) / m_s

    # Preset torque that holds omega (moments about the wheel centre on the turning
    # wheel: F_x on the arm r_e, rolling resistance, gravity and inertia of the imbalance).
    torque = re * fx + t_rr - m_i * (rho_x * (g + dw_u) - rho_z * du)

    out[0] = du
    out[1] = w_u
    out[2] = dw_u
    out[3] = w_s
    out[4] = dw_s
    out[5] = torque * omega
    out[6] = t_rr * omega
    out[7] = fx * vsx
    d_plus = d if d > 0.0 else 0.0
    out[8] = (fz - kz * d_plus) * d_rate
    out[9] = f_damper * dv
    out[10] = f_drag * u
    out[11] = dv
    out[12] = f_damper
    out[13] = f_spring
    out[14] = fz
    out[15] = fx
    return True


@njit(cache=True)
def _step(tau, y, h, p, cfx, dvel, dcoef, k1, k2, k3, k4, tmp, out):
    """One RK4 step of length ``h`` from ``tau``; ``y`` updated in place."""
    ok = _forces(tau, y, p, cfx, dvel, dcoef, out)
    for i in range(_N_Y):
        k1[i] = out[i]
        tmp[i] = y[i] + 0.5 * h * k1[i]
    ok = ok and _forces(tau + 0.5 * h, tmp, p, cfx, dvel, dcoef, out)
    for i in range(_N_Y):
        k2[i] = out[i]
        tmp[i] = y[i] + 0.5 * h * k2[i]
    ok = ok and _forces(tau + 0.5 * h, tmp, p, cfx, dvel, dcoef, out)
    for i in range(_N_Y):
        k3[i] = out[i]
        tmp[i] = y[i] + h * k3[i]
    ok = ok and _forces(tau + h, tmp, p, cfx, dvel, dcoef, out)
    for i in range(_N_Y):
        k4[i] = out[i]
        y[i] += h * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) / 6.0
    return ok


@njit(cache=True)
def stored_energy(y, tau, p):
    """Kinetic, elastic and potential energy [J] at state ``y`` and time ``tau`` into the
    revolution, relative to the static position (potential) and unloaded springs
    (elastic). The constant rotational energy of the wheel is left out."""
    m_s = p.sprung_mass
    m_u = p.unsprung_mass
    m_i = p.imbalance_mass
    omega = p.omega
    phi = p.phase - omega * tau
    rho_x = p.imbalance_radius * math.cos(phi)
    rho_z = p.imbalance_radius * math.sin(phi)
    u = y[0]
    w_u = y[2]
    w_s = y[4]
    kinetic = (
        0.5 * (m_s + m_u + m_i) * u * u
        + 0.5 * (m_u + m_i) * w_u * w_u
        + 0.5 * m_s * w_s * w_s
        + m_i * omega * (rho_z * u - rho_x * w_u)
    )
    s = p.spring_preload - (y[3] - y[1])
    d = p.tire_preload - y[1]
    d_plus = d if d > 0.0 else 0.0
    elastic = 0.5 * p.spring_rate * s * s + 0.5 * p.tire_stiffness * d_plus * d_plus
    potential = p.gravity * (m_s * y[3] + (m_u + m_i) * y[1] + m_i * rho_z)
    return kinetic, elastic, potential


@njit(cache=True)
def _record(records, n_rec, t, y, out):
    records[n_rec, 0] = t
    records[n_rec, 1] = out[11]
    records[n_rec, 2] = out[12]
    records[n_rec, 3] = out[13]
    records[n_rec, 4] = out[14]
    records[n_rec, 5] = out[15]
    records[n_rec, 6] = out[5]
    records[n_rec, 7] = y[1]
    records[n_rec, 8] = y[3]
    records[n_rec, 9] = y[0]


# Integer and float bookkeeping of a run between chunks (indices into LoopState arrays).
_STATUS, _N_REC, _STEPS, _SETTLED, _SKIPPED = 0, 1, 2, 3, 4
_FAILED_TIME, _END_TAU = 0, 1


class LoopState(NamedTuple):
    """What the loop carries between chunks (arrays, updated in place).

    ``y``: state and ledger works (11); ``previous``: ``y`` at the last revolution end;
    ``last``: the ledger works of the last stepped revolution (6); ``records``: the
    recorded samples; ``counters``: status, samples recorded, steps stepped, revolution
    of the periodic steady state (-1 if none), revolutions extrapolated; ``times``: time
    of a failure (-1 if none) and the time into the revolution where the run ended.
    """

    y: np.ndarray
    previous: np.ndarray
    last: np.ndarray
    records: np.ndarray
    counters: np.ndarray
    times: np.ndarray


def new_state(state0: np.ndarray, record_steps: int, record_stride: int) -> LoopState:
    """The state of a run at t = 0 from ``state0`` (``u, z_wheel, w_wheel, z_body,
    w_body``), with room for the records of the first ``record_steps`` steps."""
    y = np.zeros(_N_Y)
    y[:_N_STATE] = state0
    counters = np.zeros(5, dtype=np.int64)
    counters[_SETTLED] = -1
    return LoopState(
        y=y,
        previous=y.copy(),
        last=np.zeros(_N_LEDGER),
        records=np.zeros((record_steps // record_stride + 2, len(RECORD_FIELDS))),
        counters=counters,
        times=np.array([-1.0, 0.0]),
    )


@njit(cache=True)
def advance(
    state,
    p,
    cfx,
    dvel,
    dcoef,
    steps_per_revolution,
    n_revolutions,
    extrapolate,
    tol_velocity,
    tol_position,
    min_revolutions,
    record_stride,
    record_steps,
    start,
    stop,
):
    """Step the whole revolutions' steps ``start <= k < stop`` (k = revolution x n + j).

    Parameters
    ----------
    state : LoopState
        Updated in place.
    p : QuarterTruckModel
    cfx : float64[9]
        ``[C_x, C_xP1..8]``.
    dvel, dcoef : float64[n]
        Damper table (velocities [m/s], coefficients [N s/m]).
    steps_per_revolution : int
        Steps per wheel revolution (the step is ``2 pi / (omega n)``).
    n_revolutions : int
        Whole revolutions of the run.
    extrapolate : bool
        Skip whole revolutions once the state is periodic.
    tol_velocity, tol_position : float
        Periodicity tolerances [m/s], [m] on the state change over one revolution.
    min_revolutions : int
        Revolutions stepped before periodicity is tested.
    record_stride, record_steps : int
        Record every ``record_stride``-th step among the first ``record_steps``.
    start, stop : int
        Steps of this chunk.

    Returns
    -------
    bool
        False if the run failed (a non-finite state, the wheel centre stopping or a
        displacement beyond 1 m); once the state is periodic the remaining revolutions
        are credited and later calls return at once.
    """
    y = state.y
    previous = state.previous
    last = state.last
    counters = state.counters
    if counters[_STATUS] != FINISHED:
        return False
    if counters[_SETTLED] >= 0:
        return True
    omega = p.omega
    period = 2.0 * math.pi / omega
    n = steps_per_revolution
    h = period / n
    k1 = np.zeros(_N_Y)
    k2 = np.zeros(_N_Y)
    k3 = np.zeros(_N_Y)
    k4 = np.zeros(_N_Y)
    tmp = np.zeros(_N_Y)
    out = np.zeros(16)
    for k in range(start, stop):
        revolution = k // n
        j = k - revolution * n
        tau = j * h
        steps = counters[_STEPS]
        if steps < record_steps and steps % record_stride == 0:
            _forces(tau, y, p, cfx, dvel, dcoef, out)
            _record(state.records, counters[_N_REC], (revolution * n + j) * h, y, out)
            counters[_N_REC] += 1
        ok = _step(tau, y, h, p, cfx, dvel, dcoef, k1, k2, k3, k4, tmp, out)
        counters[_STEPS] += 1
        if not ok:
            counters[_STATUS] = FAILED
            state.times[_FAILED_TIME] = revolution * period
            return False
        if j < n - 1:
            continue
        # End of a revolution: divergence, then the periodic steady state.
        finite = True
        for i in range(_N_Y):
            if not math.isfinite(y[i]):
                finite = False
        if not finite or abs(y[1]) > 1.0 or abs(y[3]) > 1.0:
            counters[_STATUS] = FAILED
            state.times[_FAILED_TIME] = (revolution + 1) * period
            return False
        done = revolution + 1
        for i in range(_N_LEDGER):
            last[i] = y[_N_STATE + i] - previous[_N_STATE + i]
        if extrapolate and done >= min_revolutions and done < n_revolutions:
            dv_max = max(abs(y[0] - previous[0]), abs(y[2] - previous[2]), abs(y[4] - previous[4]))
            dz_max = max(abs(y[1] - previous[1]), abs(y[3] - previous[3]))
            if dv_max <= tol_velocity and dz_max <= tol_position:
                counters[_SETTLED] = done
                counters[_SKIPPED] = n_revolutions - done
                for i in range(_N_LEDGER):
                    y[_N_STATE + i] += counters[_SKIPPED] * last[i]
                previous[:] = y
                return True
        previous[:] = y
    return True


@njit(cache=True)
def finish(
    state,
    p,
    cfx,
    dvel,
    dcoef,
    steps_per_revolution,
    n_revolutions,
    duration,
    record_stride,
    record_steps,
):
    """Step the last partial revolution (up to ``duration``) and record the end state.

    Returns False if the run failed.
    """
    y = state.y
    counters = state.counters
    omega = p.omega
    period = 2.0 * math.pi / omega
    n = steps_per_revolution
    h = period / n
    rest = duration - n_revolutions * period
    if rest < 0.0:
        rest = 0.0
    k1 = np.zeros(_N_Y)
    k2 = np.zeros(_N_Y)
    k3 = np.zeros(_N_Y)
    k4 = np.zeros(_N_Y)
    tmp = np.zeros(_N_Y)
    out = np.zeros(16)
    end_tau = 0.0
    if counters[_STATUS] == FINISHED and rest > 0.0:
        n_tail = math.floor(rest / h)
        for j in range(n_tail + 1):
            tau = j * h
            step = h if j < n_tail else rest - n_tail * h
            if step <= 0.0:
                break
            steps = counters[_STEPS]
            if steps < record_steps and steps % record_stride == 0:
                _forces(tau, y, p, cfx, dvel, dcoef, out)
                _record(state.records, counters[_N_REC], n_revolutions * period + tau, y, out)
                counters[_N_REC] += 1
            if not _step(tau, y, step, p, cfx, dvel, dcoef, k1, k2, k3, k4, tmp, out):
                counters[_STATUS] = FAILED
                state.times[_FAILED_TIME] = n_revolutions * period + tau
                break
            counters[_STEPS] += 1
            end_tau = tau + step
    state.times[_END_TAU] = end_tau
    n_rec = counters[_N_REC]
    if (
        counters[_STATUS] == FINISHED
        and n_rec < state.records.shape[0]
        and counters[_STEPS] <= record_steps
    ):
        _forces(end_tau, y, p, cfx, dvel, dcoef, out)
        _record(state.records, n_rec, duration, y, out)
        counters[_N_REC] += 1
    return counters[_STATUS] == FINISHED
