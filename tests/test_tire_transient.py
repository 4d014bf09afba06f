"""chassis_lib.tire.transient: the relaxation-length model of tum2016 Section 3.1."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numba import njit

from chassis_lib.tire import (
    load_tyre,
    low_speed_damping,
    magic_formula,
    relaxation_lengths,
    relaxation_step,
    simulate_transient_slip,
    transient_slip,
)
from chassis_lib.validation import ParameterError


def test_step_response_is_first_order_in_distance() -> None:
    """A slip step builds up as 1 - exp(-s / sigma) over the distance rolled s = V t."""
    speed, sigma, kappa, alpha = 20.0, 0.4, 0.05, 0.04
    t = np.linspace(0.0, 0.2, 201)
    k, a = simulate_transient_slip(t, speed, -kappa * speed, math.tan(alpha) * speed, sigma, 0.6)
    np.testing.assert_allclose(k, kappa * -np.expm1(-speed * t / sigma), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(
        np.tan(a), math.tan(alpha) * -np.expm1(-speed * t / 0.6), rtol=1e-12, atol=1e-15
    )
    one_length = np.argmin(np.abs(speed * t - sigma))  # after rolling one relaxation length
    assert k[one_length] / kappa == pytest.approx(1.0 - math.exp(-1.0), rel=1e-12)
    assert k[-1] == pytest.approx(kappa, rel=1e-4)  # 10 relaxation lengths: steady state
    assert a[-1] == pytest.approx(alpha, rel=2e-3)  # 6.7 lateral relaxation lengths


def test_exact_integrator_does_not_depend_on_the_step() -> None:
    fine = np.linspace(0.0, 1.0, 1001)
    coarse = fine[::100]
    args = (-0.02 * 10.0, 0.01, 0.3, 0.5)
    k_coarse, _ = simulate_transient_slip(coarse, 10.0, *args)
    k_fine, _ = simulate_transient_slip(fine, 10.0, *args)
    np.testing.assert_allclose(k_coarse, k_fine[::100], rtol=1e-12)
    # stiff case: time constant 1e-4 s, step 0.1 s, no overshoot
    k_stiff, _ = simulate_transient_slip(coarse, 3000.0, -0.1 * 3000.0, 0.0, 0.3, 0.3)
    assert np.all(np.abs(k_stiff[1:] - 0.1) < 1e-12)


def test_standstill_deflection_is_a_carcass_spring() -> None:
    """At Vx = 0 the deflection integrates the slip velocity and the linearised force
    Kxk kappa' = Kxk u / sigma equals the MF 6.1 carcass stiffness times u (sigma = K/C)."""
    tyre = load_tyre("MagicFormula61_Parameters")
    fz = tyre.nominal_load
    sigma_kappa, sigma_alpha = (float(s) for s in relaxation_lengths(tyre, fz))
    kxk = float(magic_formula(tyre, fz).slip_stiffness)
    t = np.linspace(0.0, 0.01, 11)
    vsx = 0.1  # contact point creeping forwards at 0.1 m/s
    kappa, _ = simulate_transient_slip(t, 0.0, vsx, 0.0, sigma_kappa, sigma_alpha)
    u = -vsx * t
    np.testing.assert_allclose(kappa * sigma_kappa, u, rtol=1e-12, atol=1e-18)
    np.testing.assert_allclose(
        kxk * kappa, tyre.parameters["LONGITUDINAL_STIFFNESS"] * u, rtol=1e-10, atol=1e-12
    )


def test_low_speed_damping_factor() -> None:
    k0, vxlow = 500.0, 1.0
    assert low_speed_damping(0.0, k0, vxlow) == k0
    assert low_speed_damping(-0.5, k0, vxlow) == pytest.approx(0.5 * k0)
    assert low_speed_damping(vxlow, k0, vxlow) == 0.0
    assert low_speed_damping(0.999999, k0, vxlow) == pytest.approx(0.0, abs=1e-6 * k0)
    assert low_speed_damping(20.0, k0, vxlow) == 0.0


def test_damping_adds_a_force_opposing_the_slip_velocity() -> None:
    kxk, kya, k0 = 1.2e5, -9.0e4, 800.0
    vsx, vsy = 0.2, -0.1
    undamped = transient_slip(0.0, 0.0, vsx, vsy, 0.0, 0.3, 0.5, kxk, kya, 0.0, 1.0)
    damped = transient_slip(0.0, 0.0, vsx, vsy, 0.0, 0.3, 0.5, kxk, kya, k0, 1.0)
    assert undamped == (0.0, 0.0)
    assert kxk * (damped[0] - undamped[0]) == pytest.approx(-k0 * vsx, rel=1e-12)
    assert kya * math.tan(damped[1]) == pytest.approx(-k0 * vsy, rel=1e-12)
    fast = transient_slip(0.0, 0.0, vsx, vsy, 5.0, 0.3, 0.5, kxk, kya, k0, 1.0)
    assert fast == (0.0, 0.0)  # no damping above VXLOW


@given(
    speed=st.floats(0.5, 60.0),
    sigma=st.floats(0.05, 1.5),
    kappa=st.floats(-0.5, 0.5),
    duration=st.floats(0.01, 2.0),
)
def test_response_is_monotone_and_bounded(speed, sigma, kappa, duration) -> None:
    t = np.linspace(0.0, duration, 50)
    k, _ = simulate_transient_slip(t, speed, -kappa * speed, 0.0, sigma, sigma)
    progress = k * np.sign(kappa) if kappa != 0.0 else np.abs(k)
    assert np.all(np.diff(progress) >= -1e-15)
    assert np.all(progress <= abs(kappa) * (1.0 + 1e-12) + 1e-15)
    assert np.all(np.isfinite(k))


def test_transient_forces_settle_on_the_steady_state() -> None:
    """Fed to the Magic Formula, the relaxed slips give the steady-state forces."""
    tyre = load_tyre("MagicFormula61_Parameters")
    fz, speed, kappa, alpha = 5000.0, 15.0, 0.04, 0.03
    sigma_kappa, sigma_alpha = (float(s) for s in relaxation_lengths(tyre, fz))
    t = np.linspace(0.0, 30.0 * max(sigma_kappa, sigma_alpha) / speed, 300)
    k, a = simulate_transient_slip(
        t, speed, -kappa * speed, math.tan(alpha) * speed, sigma_kappa, sigma_alpha
    )
    transient = magic_formula(tyre, fz, k, a, 0.0, speed)
    steady = magic_formula(tyre, fz, kappa, alpha, 0.0, speed)
    assert transient.fx[0] == pytest.approx(float(magic_formula(tyre, fz, 0.0).fx), rel=1e-12)
    assert transient.fx[-1] == pytest.approx(float(steady.fx), rel=1e-9)
    assert transient.fy[-1] == pytest.approx(float(steady.fy), rel=1e-9)


def test_kernels_callable_from_compiled_code() -> None:
    @njit
    def roll(n, dt):
        u, v = 0.0, 0.0
        for _ in range(n):
            u, v = relaxation_step(u, v, -0.5, 0.2, 10.0, 0.4, 0.5, dt)
        return transient_slip(u, v, -0.5, 0.2, 10.0, 0.4, 0.5, 1e5, -1e5, 0.0, 1.0)

    kappa, alpha = roll(1000, 0.01)
    assert kappa == pytest.approx(0.05, rel=1e-12)
    assert alpha == pytest.approx(math.atan(0.02), rel=1e-12)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"time": np.array([0.0, 0.1, 0.1])}, "'time'"),
        ({"sigma_kappa": 0.0}, "'sigma_kappa' = 0.0.*> 0 m"),
        ({"sigma_alpha": np.array([0.3, -0.3, 0.3])}, "'sigma_alpha'"),
        ({"speed": np.array([1.0, 2.0])}, r"'speed'.*shape \(3,\)"),
        ({"longitudinal_slip_velocity": np.nan}, "'longitudinal_slip_velocity'"),
        ({"k_vlow0": -1.0}, "'k_vlow0'"),
        ({"vxlow": 0.0}, "'vxlow'"),
        ({"k_vlow0": 100.0, "slip_stiffness": 0.0}, "'slip_stiffness'.*non-zero"),
    ],
)
def test_bad_input_is_rejected(kwargs, match) -> None:
    args = {
        "time": np.array([0.0, 0.1, 0.2]),
        "speed": 10.0,
        "longitudinal_slip_velocity": -0.1,
        "lateral_slip_velocity": 0.0,
        "sigma_kappa": 0.3,
        "sigma_alpha": 0.5,
        **kwargs,
    }
    with pytest.raises(ParameterError, match=match):
        simulate_transient_slip(**args)


def test_scalar_and_array_inputs_share_one_compiled_kernel() -> None:
    """Scalars (broadcast copies) and arrays (read-only views of numpy's broadcast_to)
    reach the kernel as one array type, so numba compiles it once."""
    from chassis_lib.tire import transient

    time = np.linspace(0.0, 1.0, 11)
    strided = np.linspace(0.0, 2.0, 21)[::2]  # a non-contiguous time axis
    for t, speed in ((time, 10.0), (strided, np.full(11, 10.0))):
        transient.simulate_transient_slip(
            t, speed=speed, longitudinal_slip_velocity=0.1, lateral_slip_velocity=0.0,
            sigma_kappa=0.3, sigma_alpha=0.5, slip_stiffness=1e5, cornering_stiffness=-8e4,
        )  # fmt: skip
    assert len(transient._simulate.signatures) == 1
