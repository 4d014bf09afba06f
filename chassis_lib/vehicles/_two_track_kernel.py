"""Compiled fixed-step loop of the tum2016 two-track model (see :mod:`.two_track`).

Everything here is plain numba; :mod:`chassis_lib.vehicles.two_track` builds the inputs
from the validated parameter objects and explains the model. The vehicle crosses into
the loop as named structures (:class:`KernelParameters`, the scalars;
:class:`WheelParameters`, the four wheels); the state and the outputs are float arrays
indexed by module constants (``B_*`` body state, ``S_*`` wheel state, ``R_*`` / ``RW_*``
recorded signals, ``E_*`` ledger channels), which numba freezes as compile-time
constants.

:func:`run` is one loop whose step is written in phases, each under a ``# ---`` heading:
the standstill hold, the road, the suspension, the driver, toe and camber, the tyres,
the wheel torques (drivetrain, brakes, bearings, caliper drag), the body's momentum
balance, the integrator, the energy ledger, the record and the range check. (One
function per phase was measured: 1.8x slower per drive as numba calls, 1.3x with numba's
``inline="always"``, so the phases share one function's locals.)

Wheel order: 0 front left, 1 front right, 2 rear left, 3 rear right. Body axes x
forward, y left, z up (ISO 8855); tyre forces in the ISO-W axes of
:mod:`chassis_lib.tire`.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from chassis_lib.losses.bearing import bearing_drag_core
from chassis_lib.losses.brake import apply_brake_core, caliper_drag_step, disc_intrusions_core
from chassis_lib.losses.damper import damper_force_core
from chassis_lib.losses.driveshaft import articulation_core, drive_shaft_core
from chassis_lib.losses.steering import power_steering_loss_core
from chassis_lib.tire.mf_kernel import steady_state
from chassis_lib.tire.mf_radii import relaxation_length
from chassis_lib.tire.transient import relaxation_step, transient_slip
from chassis_lib.vehicles.powertrain import force_limits_core, powertrain_step_core

GRAVITY = 9.80665

# --- the parameters, as named structures (built by chassis_lib.vehicles.two_track._pack) ---


class KernelParameters(NamedTuple):
    """The vehicle's scalar parameters in the compiled loop (SI; flags as 0.0/1.0)."""

    mass: float  # total mass m [kg]
    sprung: float  # sprung mass [kg]
    iz: float  # yaw inertia [kg m^2]
    ix: float  # roll inertia of the sprung mass [kg m^2]
    iy: float  # pitch inertia of the sprung mass [kg m^2]
    hs: float  # centre-of-gravity height of the sprung mass [m]
    carb: float  # anti-roll bar rate, front [N/m]
    rho: float  # air density [kg/m^3]
    drag_area: float  # c_w A [m^2]
    lift_f: float  # front lift c_zF A [m^2]
    lift_r: float  # rear lift c_zR A [m^2]
    ratio: float  # steering ratio [-]
    ack: float  # Ackermann share [-]
    track_f: float  # front track [m]
    wheelbase: float  # wheelbase l [m]
    kt: float  # tyre vertical stiffness [N/m]
    r0: float  # unloaded tyre radius [m]
    pressure: float  # inflation pressure [Pa]
    kvlow: float  # low-speed damping of the transient slips [-]
    vxlow: float  # the tyre's VXLOW [m/s]
    omega_b: float  # wheel speed over which the brake torque builds up [rad/s]
    f_coast: float  # largest retarding force while coasting [N]
    brake_gain: float  # brake torque per line pressure [N m/Pa]
    kp_v: float  # speed controller, proportional [N s/m] (DriverGains x mass)
    ki_v: float  # speed controller, integral [N/m] (DriverGains x mass)
    kp_r: float  # yaw-rate controller, proportional [s]
    ki_r: float  # yaw-rate controller, integral [-]
    k_ff: float  # understeer gradient of the steering feed-forward [s^2/m]
    max_sw: float  # largest steering-wheel angle [rad]
    ds_loss_scale: float  # factor on the drive-shaft losses [-]
    brake_drag_on: float  # 1.0: caliper drag on
    damper_recup: float  # share of the damper work recovered [-]
    losses: float  # 1.0: the loss sub-models on
    mode: float  # 0.0: follow a yaw-rate trace, 1.0: steering-wheel angle
    dt_in: float  # sample interval of the input traces [s]
    n_in: float  # number of input samples
    road_dx: float  # road grid spacing [m]
    road_n: float  # number of road samples
    roll_guess: float  # rolling resistance guessed by the driver's feed-forward [N]
    eps_on: float  # 1.0: power steering on
    pitch0: float  # static pitch moment of the spring preloads [N m]
    hold_pressure: float  # brake pressure that holds the vehicle at standstill [Pa]


class WheelParameters(NamedTuple):
    """Per-wheel parameters in the compiled loop: each field holds the four wheels (front
    left, front right, rear left, rear right) as a float array."""

    x: np.ndarray  # longitudinal position ahead of the centre of gravity [m]
    y: np.ndarray  # lateral position, left positive [m]
    side: np.ndarray  # +1 left, -1 right
    mass: np.ndarray  # unsprung mass [kg]
    k: np.ndarray  # spring rate [N/m]
    comp: np.ndarray  # damper compression rate [N s/m]
    reb: np.ndarray  # damper rebound rate [N s/m]
    cx: np.ndarray  # anti-dive/anti-squat: contact-point motion per bump travel [-]
    cy: np.ndarray  # roll-centre support per bump travel [-]
    toe0: np.ndarray  # static toe-in [rad]
    camber0: np.ndarray  # static camber [rad]
    toe_grad: np.ndarray  # toe change per bump travel [rad/m]
    camber_grad: np.ndarray  # camber change per bump travel [rad/m]
    ctoe_fy: np.ndarray  # toe compliance, lateral force [rad/N]
    ctoe_fx: np.ndarray  # toe compliance, longitudinal force [rad/N]
    brake_share: np.ndarray  # share of the friction-brake force [-]
    driven: np.ndarray  # 1.0: driven wheel
    f0: np.ndarray  # static spring preload [N]
    zw0: np.ndarray  # static wheel-centre height [m]
    radius: np.ndarray  # static effective rolling radius [m]
    j: np.ndarray  # spin inertia [kg m^2]


# --- body state b[...] ---------------------------------------------------------------------
(B_X, B_Y, B_PSI, B_U, B_V, B_R, B_P, B_Q, B_PHI, B_THETA, B_Z, B_W, B_DIST, B_IV, B_IR,
 B_SW, B_TIME, B_PARKED, B_SIZE) = range(19)  # fmt: skip

# --- wheel state ws[i, ...] ----------------------------------------------------------------
(S_ZW, S_VW, S_OM, S_ANG, S_DU, S_DV, S_DELTA, S_FX, S_FY, S_KXK, S_KYA, S_PEAK, S_GAMMA,
 S_SIZE) = range(14)  # fmt: skip

# --- recorded signals (means over a record interval, wheel signals per wheel) ----------
(R_TIME, R_DIST, R_U, R_V, R_R, R_AX, R_AY, R_SW, R_PHI, R_THETA, R_Z, R_VREF, R_RREF,
 R_DRIVE_TORQUE, R_BRAKE_PRESSURE, R_X, R_Y, R_PSI, R_SIZE) = range(19)  # fmt: skip
RW_FZ, RW_FX, RW_FY, RW_KAPPA, RW_ALPHA, RW_TRAVEL, RW_OMEGA, RW_DELTA, RW_GAMMA, RW_SIZE = range(
    10
)

# --- energy ledger channels [J] per record interval ----------------------------------------
# The mechanical ledger (sources, recovered, losses, then the stored kinetic and potential
# energy at the interval's end), then the powertrain upstream of the differential outputs:
# the battery's energy and the gearbox, machine-and-inverter and battery losses, with
# battery = drive + gearbox + machine + battery internal (step by step).
(E_DRIVE, E_STEER_INPUT, E_EPS_SUPPLY, E_DAMPER_RECOVERED, E_TIRE_ROLLING, E_TIRE_LAT,
 E_TIRE_LONG, E_TIRE_CAMBER, E_TIRE_TOE, E_DAMPERS, E_BEARINGS, E_DRIVE_SHAFTS, E_BRAKE_DRAG,
 E_STEERING, E_AERO, E_BRAKES, E_KINETIC, E_POTENTIAL, E_BATTERY, E_GEARBOX, E_MACHINE,
 E_BATTERY_INTERNAL, E_SIZE) = range(23)  # fmt: skip

STATUS_OK, STATUS_UNSTABLE = 0, 1


@njit(cache=True)
def _interp_input(series, t, dt_in, n_in):
    """Linear interpolation of an input sampled every ``dt_in`` from t = 0 (clamped)."""
    x = t / dt_in
    if x <= 0.0:
        return series[0]
    k = int(x)
    if k >= n_in - 1:
        return series[n_in - 1]
    f = x - k
    return series[k] * (1.0 - f) + series[k + 1] * f


@njit(cache=True)
def _road(track, s, dx, n):
    """Height [m] and slope dz/ds [-] of a periodic sampled track at distance ``s``."""
    period = dx * (n - 1)
    x = s if 0.0 <= s < period else s % period  # the same x; fmod is a library call
    k = int(x / dx)
    if k >= n - 1:
        k = n - 2
    f = x / dx - k
    slope = (track[k + 1] - track[k]) / dx
    return track[k] + slope * f * dx, slope


@njit(cache=True)
def _solve5(a, b):
    """Solve the 5x5 system a x = b in place (Gaussian elimination, partial pivoting)."""
    n = 5
    for col in range(n):
        piv = col
        for row in range(col + 1, n):
            if abs(a[row, col]) > abs(a[piv, col]):
                piv = row
        if piv != col:
            for k in range(n):
                a[col, k], a[piv, k] = a[piv, k], a[col, k]
            b[col], b[piv] = b[piv], b[col]
        for row in range(col + 1, n):
            f = a[row, col] / a[col, col]
            for k in range(col, n):
                a[row, k] -= f * a[col, k]
            b[row] -= f * b[col]
    for row in range(n - 1, -1, -1):
        acc = b[row]
        for k in range(row + 1, n):
            acc -= a[row, k] * b[k]
        b[row] = acc / a[row, row]


@njit(cache=True)
def _mass_matrix(vehicle, phi, theta, out):
    """Configuration-dependent mass matrix of (u, v, r, p, q) from the kinetic energy
    T = 1/2 m_u (u^2+v^2) + 1/2 m_s [(u + r h phi + h q)^2 + (v + r h theta - h p)^2]
    + 1/2 (I_z r^2 + I_x p^2 + I_y q^2)."""
    m = vehicle.mass
    ms = vehicle.sprung
    h = vehicle.hs
    out[:, :] = 0.0
    out[0, 0] = m
    out[1, 1] = m
    out[0, 2] = out[2, 0] = ms * h * phi
    out[0, 4] = out[4, 0] = ms * h
    out[1, 2] = out[2, 1] = ms * h * theta
    out[1, 3] = out[3, 1] = -ms * h
    out[2, 2] = vehicle.iz + ms * h * h * (phi * phi + theta * theta)
    out[2, 3] = out[3, 2] = -ms * h * h * theta
    out[2, 4] = out[4, 2] = ms * h * h * phi
    out[3, 3] = vehicle.ix + ms * h * h
    out[4, 4] = vehicle.iy + ms * h * h


@njit(cache=True)
def _kinetic(vehicle, wheels, b, ws, mm):
    """Kinetic energy [J]: body (from the mass matrix), heave, wheel hop and wheel spin."""
    _mass_matrix(vehicle, b[B_PHI], b[B_THETA], mm)
    w0, w1, w2, w3, w4 = b[B_U], b[B_V], b[B_R], b[B_P], b[B_Q]
    vec = (w0, w1, w2, w3, w4)
    t = 0.0
    for i in range(5):
        for j in range(5):
            t += 0.5 * vec[i] * mm[i, j] * vec[j]
    t += 0.5 * vehicle.sprung * b[B_W] ** 2
    for i in range(4):
        t += 0.5 * wheels.mass[i] * ws[i, S_VW] ** 2 + 0.5 * wheels.j[i] * ws[i, S_OM] ** 2
    return t


@njit(cache=True)
def _potential(vehicle, wheels, b, ws, zr):
    """Potential energy [J]: springs (with their static preload), anti-roll bar, tyres,
    gravity (heave, wheels, and the roll and pitch of the sprung mass about the ground)."""
    v = 0.0
    trav = np.empty(4)
    for i in range(4):
        zb = b[B_Z] - wheels.x[i] * b[B_THETA] + wheels.y[i] * b[B_PHI]
        trav[i] = (ws[i, S_ZW] - wheels.zw0[i]) - zb
        v += 0.5 * wheels.k[i] * trav[i] ** 2 + wheels.f0[i] * trav[i]
        defl = vehicle.r0 - (ws[i, S_ZW] - zr[i])
        if defl > 0.0:
            v += 0.5 * vehicle.kt * defl * defl
        v += wheels.mass[i] * GRAVITY * ws[i, S_ZW]
    v += 0.5 * vehicle.carb * (trav[0] - trav[1]) ** 2
    h = vehicle.hs
    ms = vehicle.sprung
    v += ms * GRAVITY * b[B_Z]
    v += ms * GRAVITY * h * (math.cos(b[B_PHI]) - 1.0 + math.cos(b[B_THETA]) - 1.0)
    v -= vehicle.pitch0 * b[B_THETA]  # the sprung weight ahead of the reference point
    return v


@njit(cache=True)
def _steer_map(vehicle, sw):
    """Road-wheel steer angles of the front wheels [rad] from the steering-wheel angle:
    mean ratio i_s, with a share of Ackermann (inner wheel more)."""
    mean = sw / vehicle.ratio
    # Ackermann difference for the mean angle: delta_in - delta_out = s delta^2 / l
    diff = vehicle.ack * vehicle.track_f * mean * abs(mean) / vehicle.wheelbase
    return mean + 0.5 * diff, mean - 0.5 * diff  # left, right (left is inner in a left turn)


@njit(cache=True)
def _wheel_plane_velocity(wheels, i, u, v, r, travel_rate, cd, sd):
    """Velocity of wheel i's contact point in its wheel plane [m/s], (along, across):
    the body's motion at the contact point plus the kinematic support's motion per travel
    rate, turned by the wheel's steer angle (cosine ``cd``, sine ``sd``)."""
    vcx = u - r * wheels.y[i] + wheels.cx[i] * travel_rate
    vcy = v + r * wheels.x[i] + wheels.cy[i] * travel_rate
    return vcx * cd + vcy * sd, -vcx * sd + vcy * cd


@njit(cache=True)
def run(vehicle, wheels, tyre, bearing, tripod, ball, shaft, brake, disc, eps, pt, road_l, road_r,
        v_ref, a_ref, lat_ref, b, ws, bs, step_start, step_stop, dt, record_every, rec, rec_w,
        led):  # fmt: skip
    """Advance the state ``b``, ``ws``, ``bs`` over the steps ``step_start <= k <
    step_stop`` of ``dt`` [s] (a chunk of the run: :func:`chassis_lib.progress.run_chunked`
    calls it for consecutive ranges from 0).

    Fills ``rec`` (recorded body signals), ``rec_w`` (per-wheel signals) and ``led``
    (ledger energies [J] per record interval; the stored kinetic and potential energy at
    the interval's end); every ``record_every`` steps make one row, step ``k`` adds to row
    ``k // record_every``. ``shaft`` is the drive-shaft geometry (differential output
    relative to the outer joint [m]), ``disc`` the brake disc ``r_eff, caliper angle, pad
    arc, c_tilt, run-out, DTV``, ``brake`` a
    :class:`~chassis_lib.losses.brake.CaliperCore`, ``pt`` a
    :class:`~chassis_lib.vehicles.powertrain.PowertrainCore`, ``tyre`` the tyre's
    :class:`~chassis_lib.tire.mf_coefficients.MFCoefficients` (whose Magic Formula
    ``steady_state`` and ``relaxation_length`` are inlined). Returns ``(status, step)``:
    ``STATUS_UNSTABLE`` with the step at which the state left its physical range (the
    caller raises), else ``STATUS_OK`` and ``step_stop``.
    """
    mm = np.empty((5, 5))
    rhs = np.empty(5)
    zr = np.empty(4)
    slope = np.empty(4)
    fz = np.empty(4)
    trav = np.empty(4)
    trav_rate = np.empty(4)
    fsusp = np.empty(4)
    fdamp = np.empty(4)
    qd = np.empty(4)
    delta = np.empty(4)
    gamma_iso = np.empty(4)
    fxw = np.empty(4)
    fyw = np.empty(4)
    mxw = np.empty(4)
    myw = np.empty(4)
    mzw = np.empty(4)
    fxb = np.empty(4)
    fyb = np.empty(4)
    kap = np.empty(4)
    alp = np.empty(4)
    t_shaft = np.empty(4)
    t_wheel = np.empty(4)
    t_brake = np.empty(4)
    t_bear = np.empty(4)
    t_drag = np.empty(4)
    om_old = np.empty(4)
    vw_old = np.empty(4)
    press = np.empty(4)
    ddelta = np.empty(4)
    sig_kappa = np.empty(4)
    sig_alpha = np.empty(4)
    cos_d = np.empty(4)
    sin_d = np.empty(4)
    psi_pts = np.empty(3)
    offsets = np.empty(3)
    n_in = int(vehicle.n_in)
    dt_in = vehicle.dt_in
    road_n = int(vehicle.road_n)
    road_dx = vehicle.road_dx
    ms = vehicle.sprung
    h = vehicle.hs
    losses = vehicle.losses != 0.0
    r_eff_brake = disc[0]
    caliper_angle = disc[1]
    half_arc = 0.5 * disc[2]
    psi_pts[0] = caliper_angle + half_arc
    psi_pts[1] = caliper_angle
    psi_pts[2] = caliper_angle - half_arc
    c_tilt = disc[3]
    runout = disc[4]
    dtv = disc[5]
    row = step_start // record_every
    for step in range(step_start, step_stop):
        t = b[B_TIME]
        vr = _interp_input(v_ref, t, dt_in, n_in)
        ar = _interp_input(a_ref, t, dt_in, n_in)
        lr = _interp_input(lat_ref, t, dt_in, n_in)
        u, v, r, p, q = b[B_U], b[B_V], b[B_R], b[B_P], b[B_Q]
        phi, theta = b[B_PHI], b[B_THETA]

        # --- standstill: the vehicle is held; its remaining motion goes to the brakes --
        if vr <= 1e-6 and abs(u) < 0.3 and ar <= 0.0:
            e_before = _kinetic(vehicle, wheels, b, ws, mm)
            b[B_U] = 0.0
            b[B_V] = 0.0
            b[B_R] = 0.0
            b[B_IV] = 0.0
            b[B_IR] = 0.0
            for i in range(4):
                ws[i, S_OM] = 0.0
                ws[i, S_DU] = 0.0
                ws[i, S_DV] = 0.0
            led[row, E_BRAKES] += e_before - _kinetic(vehicle, wheels, b, ws, mm)
            u = 0.0
            v = 0.0
            r = 0.0
            b[B_PARKED] = 1.0
        else:
            b[B_PARKED] = 0.0
        parked = b[B_PARKED] != 0.0

        # --- road under the four contact points ------------------------------------------
        for i in range(4):
            track = road_l if wheels.side[i] > 0.0 else road_r
            zr[i], slope[i] = _road(track, b[B_DIST] + wheels.x[i], road_dx, road_n)

        # --- suspension ----------------------------------------------------------------
        for i in range(4):
            zb = b[B_Z] - wheels.x[i] * theta + wheels.y[i] * phi
            zb_rate = b[B_W] - wheels.x[i] * q + wheels.y[i] * p
            trav[i] = (ws[i, S_ZW] - wheels.zw0[i]) - zb
            trav_rate[i] = ws[i, S_VW] - zb_rate
            fsusp[i] = wheels.f0[i] + wheels.k[i] * trav[i]
            fdamp[i] = damper_force_core(trav_rate[i], wheels.comp[i], wheels.reb[i])
            defl = vehicle.r0 - (ws[i, S_ZW] - zr[i])
            fz[i] = vehicle.kt * defl if defl > 0.0 else 0.0
        f_arb = vehicle.carb * (trav[0] - trav[1])
        fsusp[0] += f_arb
        fsusp[1] -= f_arb

        # --- driver: speed and yaw-rate (or steering-wheel) control, Section 3.3 --------
        speed_err = vr - u
        drag = 0.5 * vehicle.rho * vehicle.drag_area * u * abs(u)
        f_req = vehicle.mass * ar + drag + vehicle.roll_guess + vehicle.kp_v * speed_err
        f_req += vehicle.ki_v * b[B_IV]
        if not parked:
            b[B_IV] += speed_err * dt
        if vehicle.mode == 0.0:  # follow a yaw-rate trace
            u_c = max(abs(u), 1.0)
            ff = (vehicle.wheelbase + vehicle.k_ff * u_c * u_c) * lr / u_c
            yaw_err = lr - r
            sw = vehicle.ratio * (ff + vehicle.kp_r * yaw_err + vehicle.ki_r * b[B_IR])
            if not parked:
                b[B_IR] += yaw_err * dt
        else:  # open-loop steering-wheel angle
            sw = lr
        sw = min(max(sw, -vehicle.max_sw), vehicle.max_sw)
        sw_rate = (sw - b[B_SW]) / dt if b[B_TIME] > 0.0 else 0.0
        b[B_SW] = sw
        d_left, d_right = _steer_map(vehicle, sw)
        # the motor drives and recuperates within its envelope (and, recuperating, within
        # the rear axle's share of the ideal braking distribution); the friction brakes
        # take the rest of a deceleration
        f_drive_max, f_regen_max = force_limits_core(
            u, wheels.radius[2], -f_req / vehicle.mass, vehicle.mass, pt
        )
        drive_total = 0.0
        brake_force = 0.0
        if f_req >= 0.0:
            drive_total = min(f_req, f_drive_max) * wheels.radius[2]
            if f_req > f_drive_max and speed_err > 0.0 and not parked:
                b[B_IV] -= speed_err * dt  # anti-windup at the motor's limit
        elif -f_req <= f_regen_max:
            drive_total = f_req * wheels.radius[2]
        else:
            drive_total = -f_regen_max * wheels.radius[2]
            brake_force = -f_req - f_regen_max
        if parked:
            drive_total = 0.0
            brake_force = 0.0

        # --- kinematics and compliance: toe, camber ---------------------------------------
        for i in range(4):
            steer = 0.0
            if i == 0:
                steer = d_left
            elif i == 1:
                steer = d_right
            # toe-in is positive on either side; as a steer angle (positive to the left) it
            # is -toe on a left wheel and +toe on a right one
            toe = wheels.toe0[i] + wheels.toe_grad[i] * trav[i]
            toe += wheels.ctoe_fy[i] * ws[i, S_FY]  # S_FY is already outboard positive
            toe += wheels.ctoe_fx[i] * ws[i, S_FX]
            delta[i] = steer - wheels.side[i] * toe
            ddelta[i] = (delta[i] - ws[i, S_DELTA]) / dt if b[B_TIME] > 0.0 else 0.0
            ws[i, S_DELTA] = delta[i]
            gamma_geo = wheels.camber0[i] + wheels.camber_grad[i] * trav[i]
            gamma_iso[i] = -wheels.side[i] * gamma_geo  # ISO-W inclination (top to the right +)

        # --- tyres: transient slips (relaxation lengths) and the Magic Formula ----------
        for i in range(4):
            cos_d[i] = math.cos(delta[i])
            sin_d[i] = math.sin(delta[i])
            cd = cos_d[i]
            sd = sin_d[i]
            vxw, vyw = _wheel_plane_velocity(wheels, i, u, v, r, trav_rate[i], cd, sd)
            vsx = vxw - wheels.radius[i] * ws[i, S_OM]
            vsy = vyw
            sig_k, sig_a = relaxation_length(
                tyre, fz[i], gamma_iso[i], vehicle.pressure, ws[i, S_KXK], ws[i, S_KYA], True
            )
            sig_k = max(sig_k, 1e-3)
            sig_a = max(sig_a, 1e-3)
            kappa, alpha = transient_slip(
                ws[i, S_DU], ws[i, S_DV], vsx, vsy, vxw, sig_k, sig_a,
                ws[i, S_KXK], ws[i, S_KYA], vehicle.kvlow, vehicle.vxlow,
            )  # fmt: skip
            alpha = min(max(alpha, -1.5), 1.5)
            # the transient slips already carry the low-speed behaviour: the steady-state
            # low-speed model of MFeval (slip scaled by |Vx|/VXLOW) is kept out of it by
            # evaluating at no less than VXLOW; the rolling-resistance moment is then made
            # to vanish with the wheel speed (tanh over 0.1 m/s of rim speed). The transient
            # slips carry their sign (kappa > 0 drives), so the speed passed is positive:
            # MFeval's reverse-driving convention (Fx flipped for Vx < 0) must not apply
            vx_mf = max(abs(vxw), vehicle.vxlow)
            res = steady_state(tyre, fz[i], kappa, alpha, gamma_iso[i], vx_mf, vehicle.pressure,
                               False, True)  # fmt: skip
            fxw[i] = res[0]
            fyw[i] = res[1]
            mxw[i] = res[2]
            rim = wheels.radius[i] * ws[i, S_OM]
            myw[i] = -abs(res[3]) * math.tanh(rim / 0.1) if losses else 0.0
            mzw[i] = res[4]
            if abs(res[10]) > 1.0:
                ws[i, S_KXK] = res[10]
            if abs(res[9]) > 1.0:
                ws[i, S_KYA] = res[9]
            if parked:  # held by the brakes: the hold carries the horizontal forces
                fxw[i] = 0.0
                fyw[i] = 0.0
                mxw[i] = 0.0
                mzw[i] = 0.0
            kap[i] = kappa
            alp[i] = alpha
            sig_kappa[i] = sig_k
            sig_alpha[i] = sig_a
            fxb[i] = fxw[i] * cd - fyw[i] * sd
            fyb[i] = fxw[i] * sd + fyw[i] * cd
            ws[i, S_FX] = fxw[i]
            ws[i, S_FY] = fyw[i] * wheels.side[i]  # outboard positive, for the compliance
            # kinematic support (anti-dive/squat, roll centre) and the toe and camber
            # curves: the generalised force of the tyre on the wheel travel
            qd[i] = wheels.cx[i] * fxb[i] + wheels.cy[i] * fyb[i]
            qd[i] += mzw[i] * (-wheels.side[i] * wheels.toe_grad[i])
            qd[i] += mxw[i] * (-wheels.side[i] * wheels.camber_grad[i])

        # --- drivetrain, brakes, bearings, caliper drag --------------------------------
        for i in range(4):
            om = ws[i, S_OM]
            t_shaft[i] = 0.0
            t_wheel[i] = 0.0
            if wheels.driven[i] > 0.0:
                t_shaft[i] = 0.5 * drive_total
                if losses:
                    # left-wheel frame of Eqs. (11)-(12); a right wheel is its mirror image
                    inner, outer = articulation_core(
                        shaft[0], shaft[1], shaft[2], 0.0, 0.0, trav[i],
                        -wheels.side[i] * delta[i],
                        wheels.camber0[i] + wheels.camber_grad[i] * trav[i],
                    )  # fmt: skip
                    tw, _ = drive_shaft_core(t_shaft[i], om, inner, outer, tripod, ball)
                    t_wheel[i] = t_shaft[i] - vehicle.ds_loss_scale * (t_shaft[i] - tw)
                else:
                    t_wheel[i] = t_shaft[i]
            tb = brake_force * wheels.brake_share[i] * wheels.radius[i]
            press[i] = tb / vehicle.brake_gain
            t_brake[i] = tb
            sgn = math.tanh(om / vehicle.omega_b)
            t_bear[i] = 0.0
            t_drag[i] = 0.0
            if losses:
                # caliper force on the disc while braking (bearing loads), hub frame
                fbx = -tb / r_eff_brake * math.sin(caliper_angle)
                fbz = tb / r_eff_brake * math.cos(caliper_angle)
                side = wheels.side[i]
                gamma_geo = wheels.camber0[i] + wheels.camber_grad[i] * trav[i]
                t_bear[i] = bearing_drag_core(
                    fxw[i], side * fyw[i], fz[i], side * mxw[i], side * mzw[i], gamma_geo,
                    fbx, fbz, bearing,
                )  # fmt: skip
                if vehicle.brake_drag_on != 0.0:
                    if parked:  # the driver holds the car on the brake pedal
                        ws[i, S_PEAK] = max(ws[i, S_PEAK], vehicle.hold_pressure)
                    elif tb > 0.0:
                        ws[i, S_PEAK] = max(ws[i, S_PEAK], press[i])
                    else:
                        # Eq. (16): the torque on the upright tilts the disc
                        cg = math.cos(gamma_geo)
                        sg = math.sin(gamma_geo)
                        fy_out = side * fyw[i]
                        tx_up = (
                            (fy_out * cg - fz[i] * sg) * bearing[5]
                            + (fz[i] * cg + fy_out * sg) * bearing[3]
                            + side * mxw[i]
                        )
                        tz_up = -fxw[i] * bearing[3] + side * mzw[i]
                        for j in range(3):
                            offsets[j] = (tz_up / c_tilt) * r_eff_brake * math.cos(psi_pts[j]) - (
                                tx_up / c_tilt
                            ) * r_eff_brake * math.sin(psi_pts[j])
                        intr_i, intr_o = disc_intrusions_core(
                            ws[i, S_ANG], psi_pts, offsets, runout, dtv
                        )
                        if ws[i, S_PEAK] > 0.0:  # release after an application
                            apply_brake_core(bs[i], ws[i, S_PEAK], intr_i, intr_o, brake)
                            ws[i, S_PEAK] = 0.0
                        t_i, t_o = caliper_drag_step(bs[i], intr_i, intr_o, brake)
                        t_drag[i] = t_i + t_o
            t_bear[i] *= sgn
            t_drag[i] *= sgn
            t_brake[i] *= sgn

        # --- body: generalised forces and the 5x5 momentum balance ----------------------
        # lift on the body at the axles, F = 1/2 rho (c_z A) u^2 (lift_f and lift_r hold c_z A)
        f_lift_f = 0.5 * vehicle.rho * vehicle.lift_f * u * u
        f_lift_r = 0.5 * vehicle.rho * vehicle.lift_r * u * u
        fx_tot = -drag
        fy_tot = 0.0
        mz_tot = 0.0
        for i in range(4):
            # the road normal on a slope has a horizontal part. The road is a function of
            # the distance driven, which advances at u under every wheel, so the road
            # lifts the tyre at the rate slope u: the slope force acts along the body's
            # x axis at its centre line (no yaw moment), so that its power is -Fz slope u
            # and the two cancel exactly. (At the contact point it would add the power
            # -Fz slope (-r y_i) that no stored energy takes up: the ledger floor of
            # about 1e-4 the book's first version had on rough roads in curves.)
            fslope = -fz[i] * slope[i]
            fx_tot += fxb[i] + fslope
            fy_tot += fyb[i]
            mz_tot += wheels.x[i] * fyb[i] - wheels.y[i] * fxb[i] + mzw[i]
        q_z = -ms * GRAVITY + f_lift_f + f_lift_r
        q_phi = ms * GRAVITY * h * math.sin(phi)
        q_theta = ms * GRAVITY * h * math.sin(theta) - (
            wheels.x[0] * f_lift_f + wheels.x[2] * f_lift_r
        )
        q_theta += vehicle.pitch0
        for i in range(4):
            fb = fsusp[i] + fdamp[i] - qd[i]
            q_z += fb
            q_phi += wheels.y[i] * fb
            q_theta -= wheels.x[i] * fb
        _mass_matrix(vehicle, phi, theta, mm)
        pu = mm[0, 0] * u + mm[0, 2] * r + mm[0, 4] * q
        pv = mm[1, 1] * v + mm[1, 2] * r + mm[1, 3] * p
        big_a = u + r * h * phi + h * q
        big_b = v + r * h * theta - h * p
        # dM/dt w (phi' = p, theta' = q)
        md0 = ms * h * p * r
        md1 = ms * h * q * r
        md2 = ms * h * p * u + ms * h * q * v + 2.0 * ms * h * h * (phi * p + theta * q) * r
        md3 = -ms * h * h * q * r
        md4 = ms * h * h * p * r
        rhs[0] = fx_tot - md0 + r * pv
        rhs[1] = fy_tot - md1 - r * pu
        rhs[2] = mz_tot - md2 - (u * pv - v * pu)
        rhs[3] = q_phi - md3 + ms * big_a * r * h
        rhs[4] = q_theta - md4 + ms * big_b * r * h
        if parked:  # held: u, v, r constrained to 0, roll and pitch free (2x2 system)
            det = mm[3, 3] * mm[4, 4] - mm[3, 4] * mm[4, 3]
            dp = (rhs[3] * mm[4, 4] - mm[3, 4] * rhs[4]) / det
            dq = (mm[3, 3] * rhs[4] - mm[4, 3] * rhs[3]) / det
            du = 0.0
            dv = 0.0
            dr = 0.0
        else:
            _solve5(mm, rhs)
            du, dv, dr, dp, dq = rhs[0], rhs[1], rhs[2], rhs[3], rhs[4]
        dw = q_z / ms

        # --- integrate (semi-implicit Euler) -------------------------------------------
        u_new = u + du * dt
        v_new = v + dv * dt
        r_new = r + dr * dt
        p_new = p + dp * dt
        q_new = q + dq * dt
        w_old = b[B_W]
        w_new = w_old + dw * dt
        for i in range(4):
            om_old[i] = ws[i, S_OM]
            vw_old[i] = ws[i, S_VW]
            fw = fz[i] - (fsusp[i] + fdamp[i]) + qd[i] - wheels.mass[i] * GRAVITY
            ws[i, S_VW] += fw / wheels.mass[i] * dt
            if not parked:
                spin = (
                    t_wheel[i]
                    - t_brake[i]
                    - t_bear[i]
                    - t_drag[i]
                    - wheels.radius[i] * fxw[i]
                    + myw[i]
                )
                ws[i, S_OM] += spin / wheels.j[i] * dt
        b[B_U] = u_new
        b[B_V] = v_new
        b[B_R] = r_new
        b[B_P] = p_new
        b[B_Q] = q_new
        b[B_W] = w_new
        b[B_PHI] += p_new * dt
        b[B_THETA] += q_new * dt
        b[B_Z] += w_new * dt
        cpsi = math.cos(b[B_PSI])
        spsi = math.sin(b[B_PSI])
        b[B_X] += (u_new * cpsi - v_new * spsi) * dt
        b[B_Y] += (u_new * spsi + v_new * cpsi) * dt
        b[B_PSI] += r_new * dt
        b[B_DIST] += u_new * dt
        b[B_TIME] = t + dt
        for i in range(4):
            ws[i, S_ZW] += ws[i, S_VW] * dt
            ws[i, S_ANG] += ws[i, S_OM] * dt
        # tyre deflections from the slip velocities of the *new* wheel and body speeds:
        # with the old ones the carcass-spring / wheel-spin pair would be stepped by
        # explicit Euler, which grows at low speed (little relaxation damping)
        if not parked:
            for i in range(4):
                zb_rate = w_new - wheels.x[i] * q_new + wheels.y[i] * p_new
                tr_rate = ws[i, S_VW] - zb_rate
                vxw, vyw = _wheel_plane_velocity(
                    wheels, i, u_new, v_new, r_new, tr_rate, cos_d[i], sin_d[i]
                )
                vsx = vxw - wheels.radius[i] * ws[i, S_OM]
                ws[i, S_DU], ws[i, S_DV] = relaxation_step(
                    ws[i, S_DU], ws[i, S_DV], vsx, vyw, vxw, sig_kappa[i], sig_alpha[i], dt
                )

        # --- energy ledger: forces at the step start times mean velocities -------------
        ua = 0.5 * (u + u_new)
        va = 0.5 * (v + v_new)
        ra = 0.5 * (r + r_new)
        pa = 0.5 * (p + p_new)
        qa = 0.5 * (q + q_new)
        wa = 0.5 * (w_old + w_new)
        e_drive = 0.0
        e_ds = 0.0
        e_br = 0.0
        e_bear = 0.0
        e_drag = 0.0
        e_roll = 0.0
        e_lat = 0.0
        e_long = 0.0
        e_camber = 0.0
        e_toe = 0.0
        e_steer = 0.0
        e_damp = 0.0
        for i in range(4):
            oma = 0.5 * (om_old[i] + ws[i, S_OM])
            zb_rate = wa - wheels.x[i] * qa + wheels.y[i] * pa
            tr_rate = 0.5 * (vw_old[i] + ws[i, S_VW]) - zb_rate
            vxw, vyw = _wheel_plane_velocity(wheels, i, ua, va, ra, tr_rate, cos_d[i], sin_d[i])
            e_drive += t_shaft[i] * oma
            e_ds += (t_shaft[i] - t_wheel[i]) * oma
            e_br += t_brake[i] * oma
            e_bear += t_bear[i] * oma
            e_drag += t_drag[i] * oma
            e_roll += -myw[i] * oma
            e_long += -fxw[i] * (vxw - wheels.radius[i] * oma)
            e_lat += -fyw[i] * vyw - mzw[i] * ra
            # ddelta is the whole toe rate; the kinematic part of it is paid by the wheel
            # travel (qd), the rest (steering and compliance) is work from outside
            toe_kin = -wheels.side[i] * wheels.toe_grad[i] * tr_rate
            e_toe += -mzw[i] * ddelta[i]
            e_steer += -mzw[i] * (ddelta[i] - toe_kin)
            e_camber += -mxw[i] * (-wheels.side[i] * wheels.camber_grad[i] * tr_rate)
            e_damp += fdamp[i] * tr_rate
        # the slope forces need no channel: their power -Fz slope u is the rate at which
        # the rising road stores energy in the tyres, both inside the mechanical balance
        eps_loss = 0.0
        if losses and vehicle.eps_on != 0.0:
            column_torque = -(mzw[0] + mzw[1]) / vehicle.ratio
            eps_loss = power_steering_loss_core(column_torque, sw_rate, eps)
        e_aero = drag * ua - (f_lift_f + f_lift_r) * wa
        e_aero += (wheels.x[0] * f_lift_f + wheels.x[2] * f_lift_r) * qa
        recup = vehicle.damper_recup * e_damp
        # powertrain upstream of the differential outputs (not part of the mechanical
        # balance): from the same power at the outputs, so battery = drive + losses exactly
        om_diff = 0.25 * (om_old[2] + ws[2, S_OM] + om_old[3] + ws[3, S_OM])
        p_batt, p_gear, p_machine, p_internal = powertrain_step_core(
            e_drive, drive_total, om_diff, not parked, pt
        )
        led[row, E_BATTERY] += p_batt * dt
        led[row, E_GEARBOX] += p_gear * dt
        led[row, E_MACHINE] += p_machine * dt
        led[row, E_BATTERY_INTERNAL] += p_internal * dt
        led[row, E_DRIVE] += e_drive * dt
        led[row, E_STEER_INPUT] += e_steer * dt
        led[row, E_EPS_SUPPLY] += eps_loss * dt
        led[row, E_DAMPER_RECOVERED] += recup * dt
        led[row, E_TIRE_ROLLING] += e_roll * dt
        led[row, E_TIRE_LAT] += e_lat * dt
        led[row, E_TIRE_LONG] += e_long * dt
        led[row, E_TIRE_CAMBER] += e_camber * dt
        led[row, E_TIRE_TOE] += e_toe * dt
        led[row, E_DAMPERS] += e_damp * dt
        led[row, E_BEARINGS] += e_bear * dt
        led[row, E_BRAKE_DRAG] += e_drag * dt
        led[row, E_DRIVE_SHAFTS] += e_ds * dt
        led[row, E_STEERING] += eps_loss * dt
        led[row, E_AERO] += e_aero * dt
        led[row, E_BRAKES] += e_br * dt

        # --- record and check -----------------------------------------------------------
        rec[row, R_TIME] += b[B_TIME]
        rec[row, R_DIST] += b[B_DIST]
        rec[row, R_U] += u_new
        rec[row, R_V] += v_new
        rec[row, R_R] += r_new
        rec[row, R_AX] += du - v * r
        rec[row, R_AY] += dv + u * r
        rec[row, R_SW] += sw
        rec[row, R_PHI] += b[B_PHI]
        rec[row, R_THETA] += b[B_THETA]
        rec[row, R_Z] += b[B_Z]
        rec[row, R_VREF] += vr
        rec[row, R_RREF] += lr
        rec[row, R_DRIVE_TORQUE] += drive_total
        rec[row, R_BRAKE_PRESSURE] += press[0]
        rec[row, R_X] += b[B_X]
        rec[row, R_Y] += b[B_Y]
        rec[row, R_PSI] += b[B_PSI]
        for i in range(4):
            rec_w[row, i, RW_FZ] += fz[i]
            rec_w[row, i, RW_FX] += fxw[i]
            rec_w[row, i, RW_FY] += fyw[i]
            rec_w[row, i, RW_KAPPA] += kap[i]
            rec_w[row, i, RW_ALPHA] += alp[i]
            rec_w[row, i, RW_TRAVEL] += trav[i]
            rec_w[row, i, RW_OMEGA] += ws[i, S_OM]
            rec_w[row, i, RW_DELTA] += delta[i]
            rec_w[row, i, RW_GAMMA] += gamma_iso[i]
        # the body follows the road (a climb raises it), so its range is checked through
        # the wheel travels, not its height
        bad = not (abs(b[B_PHI]) < 0.35 and abs(b[B_THETA]) < 0.35)
        for i in range(4):
            bad = bad or not abs(trav[i]) < 0.3
        bad = bad or not (abs(b[B_V]) < 30.0 and abs(b[B_R]) < 5.0 and abs(b[B_U]) < 100.0)
        for i in range(4):
            bad = bad or not abs(ws[i, S_VW]) < 50.0 or not abs(ws[i, S_OM]) < 1000.0
        if bad:
            return STATUS_UNSTABLE, step
        if (step + 1) % record_every == 0:
            for i in range(4):
                track = road_l if wheels.side[i] > 0.0 else road_r
                zr[i], _ = _road(track, b[B_DIST] + wheels.x[i], road_dx, road_n)
            led[row, E_KINETIC] = _kinetic(vehicle, wheels, b, ws, mm)
            led[row, E_POTENTIAL] = _potential(vehicle, wheels, b, ws, zr)
            for k in range(R_SIZE):
                rec[row, k] /= record_every
            for i in range(4):
                for k in range(RW_SIZE):
                    rec_w[row, i, k] /= record_every
            row += 1
            if row >= rec.shape[0]:
                return STATUS_OK, step + 1
    return STATUS_OK, step_stop
