"""chassis_lib.losses.tire_losses (tum2016 Eqs. 1-5) and .damper (Eq. 6, Table 1)."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from chassis_lib.losses import CHANNELS, channel_index
from chassis_lib.losses import damper as dmp
from chassis_lib.losses import tire_losses as tl
from chassis_lib.validation import ParameterError

finite = st.floats(-1e4, 1e4)


def test_channels_are_unique_and_cover_the_modules() -> None:
    assert len(set(CHANNELS)) == len(CHANNELS)
    for name in tl.CHANNELS:
        assert name in CHANNELS
    assert channel_index("dampers") == CHANNELS.index(dmp.CHANNEL)


def test_closed_forms() -> None:
    assert tl.lateral_slip_loss(0.5, -2000.0) == 1000.0  # Eq. (1), -v_y F_y
    assert tl.longitudinal_slip_loss(1000.0, 20.0, 0.02) == pytest.approx(400.0)  # Eq. (2)
    assert tl.rolling_loss(-5.0, 50.0) == 250.0  # Eq. (3)
    assert tl.camber_loss(10.0, -0.1) == 1.0  # Eq. (4)
    assert tl.toe_loss(20.0, 0.5) == -10.0  # Eq. (5): signed


@given(st.floats(0.1, 50.0), st.floats(-0.3, 0.3), st.floats(1e3, 1e5))
def test_lateral_slip_loss_is_nonnegative_for_a_force_opposing_slip(vx, alpha, stiffness) -> None:
    """ISO-W: v_y = |v_x| tan(alpha), F_y = -C alpha (a positive slip angle gives -F_y)."""
    vy = abs(vx) * math.tan(alpha)
    assert tl.lateral_slip_loss(vy, -stiffness * alpha) >= 0.0


@given(st.floats(-50.0, 50.0), st.floats(-1.0, 1.0), st.floats(1e3, 1e5))
def test_longitudinal_slip_loss_is_nonnegative_driving_braking_and_reversing(vx, kappa, c) -> None:
    assert tl.longitudinal_slip_loss(c * kappa, vx, kappa) >= 0.0


@given(st.floats(0.0, 500.0), st.floats(-200.0, 200.0))
def test_rolling_loss_is_nonnegative_when_the_moment_opposes_the_spin(fr, omega) -> None:
    assert tl.rolling_loss(-math.copysign(fr, omega) * 0.01, omega) >= 0.0


def test_camber_and_toe_powers_of_an_elastic_moment_cancel_over_a_cycle() -> None:
    t = np.linspace(0.0, 1.0, 2001)
    angle = 0.05 * np.sin(2 * np.pi * t)
    rate = 0.05 * 2 * np.pi * np.cos(2 * np.pi * t)
    moment = -300.0 * angle  # restoring, quasi-static
    for f in (tl.camber_loss, tl.toe_loss):
        power = f(moment, rate)
        assert np.trapezoid(power, t) == pytest.approx(0.0, abs=1e-9)
        assert power.min() < 0.0 < power.max()


def test_tire_losses_returns_every_channel() -> None:
    out = tl.tyre_losses(
        lateral_slip_velocity=0.1,
        lateral_force=-500.0,
        longitudinal_force=200.0,
        longitudinal_velocity=10.0,
        slip_ratio=0.01,
        rolling_resistance_moment=-3.0,
        wheel_speed=35.0,
    )
    assert tuple(out) == tl.CHANNELS
    assert out["rolling_resistance"] == 105.0
    assert out["tire_toe"] == 0.0


def test_scalar_cores_agree_with_the_vectorised_functions() -> None:
    assert tl.lateral_slip_loss_core(0.5, -2000.0) == tl.lateral_slip_loss(0.5, -2000.0)
    assert tl.longitudinal_slip_loss_core(-800.0, -3.0, -0.1) == tl.longitudinal_slip_loss(
        -800.0, -3.0, -0.1
    )
    assert tl.rolling_loss_core(-5.0, 50.0) == 250.0
    assert tl.camber_loss_core(10.0, -0.1) == 1.0
    assert tl.toe_loss_core(20.0, 0.5) == -10.0


def test_tire_bad_input_is_named() -> None:
    with pytest.raises(ParameterError, match="lateral_force"):
        tl.lateral_slip_loss(1.0, math.nan)
    with pytest.raises(ParameterError, match="slip_ratio"):
        tl.longitudinal_slip_loss(1.0, 1.0, [0.1, math.inf])


# Dampers, Eq. (6) with Table 1


def test_table1_damper_rates() -> None:
    d = dmp.load_damper()
    assert (d.compression_rate, d.rebound_rate) == (1060.0, 1260.0)
    assert d.table.entries["rebound_rate"].source == "tum2016 Table 1 (construction data)"


def test_damper_closed_form() -> None:
    d = dmp.load_damper()
    np.testing.assert_allclose(d.force([0.1, -0.1, 0.0]), [106.0, -126.0, 0.0])
    np.testing.assert_allclose(d.loss([0.1, -0.1]), [10.6, 12.6])
    assert dmp.damper_loss_core(-0.1, 1060.0, 1260.0) == pytest.approx(12.6)


@given(finite)
def test_damper_loss_is_nonnegative(v) -> None:
    assert dmp.damper_loss(v / 1e3, dmp.load_damper()) >= 0.0


def test_damper_bad_input() -> None:
    with pytest.raises(ParameterError, match=r"damper.rebound_rate.*-1"):
        dmp.load_damper(rebound_rate=-1.0)
    with pytest.raises(ParameterError, match="velocity"):
        dmp.damper_loss([math.nan], dmp.load_damper())


def test_every_scalar_core_is_callable_from_compiled_code() -> None:
    """The part-2 vehicle loop is compiled: every sub-model's core must work inside njit,
    writing into a loss vector ordered by CHANNELS."""
    from numba import njit

    from chassis_lib.losses import bearing, brake, driveshaft, steering

    brg = bearing.load_bearing().as_array()
    shaft = driveshaft.load_drive_shaft()
    tripod, ball = shaft.joint_parameters("tripod"), shaft.joint_parameters("ball")
    cal = brake.load_brake().as_core()
    eps = steering.load_power_steering(enabled=1.0).as_array()
    idx = np.array([channel_index(c) for c in CHANNELS])

    @njit
    def loop(losses, state):
        for _ in range(3):
            losses[idx[0]] += tl.lateral_slip_loss_core(0.1, -500.0)
            losses[idx[1]] += tl.longitudinal_slip_loss_core(200.0, 10.0, 0.01)
            losses[idx[2]] += tl.rolling_loss_core(-3.0, 35.0)
            losses[idx[3]] += tl.camber_loss_core(1.0, 0.1)
            losses[idx[4]] += tl.toe_loss_core(1.0, 0.1)
            losses[idx[5]] += dmp.damper_loss_core(0.2, 1060.0, 1260.0)
            losses[idx[6]] += (
                bearing.bearing_drag_core(0.0, 100.0, 1800.0, 0.0, 0.0, 0.0, 0.0, 0.0, brg) * 35.0
            )
            _, p = driveshaft.drive_shaft_core(100.0, 35.0, 0.05, 0.05, tripod, ball)
            losses[idx[7]] += p
            brake.apply_brake_core(state, 50e5, 0.0, 0.0, cal)
            t_i, t_o = brake.caliper_drag_step(state, 20e-6, 20e-6, cal)
            losses[idx[8]] += (t_i + t_o) * 35.0
            losses[idx[9]] += steering.power_steering_loss_core(2.0, 1.0, eps)
        return losses

    out = loop(np.zeros(len(CHANNELS)), brake.initial_state(1e-4, 1e-4))
    assert np.all(np.isfinite(out))
    assert out[channel_index("dampers")] == pytest.approx(3 * 1060.0 * 0.04)
    assert np.all(np.delete(out, [channel_index("tire_camber"), channel_index("tire_toe")]) > 0.0)
