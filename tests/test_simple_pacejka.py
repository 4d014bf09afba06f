"""Tests of chassis_lib.tire.simple_pacejka: the centramatic report's Pacejka '89 tyre."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.optimize import minimize_scalar

from chassis_lib.paths import data_dir
from chassis_lib.tire import simple_pacejka as sp
from chassis_lib.units import INCH
from chassis_lib.validation import ParameterError

TIRE = sp.load_simple_pacejka_tyre()
LOADS = st.floats(1e3, 80e3)


def _d_x(fz):
    f = fz / 1e3
    return TIRE.cxp[0] * f * f + TIRE.cxp[1] * f


def _bcd_x(fz):
    f = fz / 1e3
    return (TIRE.cxp[2] * f * f + TIRE.cxp[3] * f) * math.exp(-TIRE.cxp[4] * f)


def test_report_parameters_section_2_1_3():
    """centramatic Section 2.1.3 Parameterization: mu_r, k_z (k/3), b_z, r_W, w_T, C_x, C_y."""
    assert TIRE.rolling_resistance == 0.005
    assert TIRE.vertical_stiffness == 500e3
    assert TIRE.vertical_damping == 261.0
    assert TIRE.radius == pytest.approx(21.95 * INCH, rel=1e-15)
    assert TIRE.width == pytest.approx(11 * INCH, rel=1e-15)
    assert TIRE.cx == sp.CX == 1.65
    assert TIRE.cy == sp.CY == 1.3
    statuses = {e.status for t in TIRE.table.values() for e in t.entries.values()}
    assert statuses <= {"paper", "literature", "assumed"}
    for table in TIRE.table.values():
        for entry in table.entries.values():
            if entry.status == "assumed":
                assert entry.note.strip()


def _tir_values(path):
    values = {}
    for line in path.read_text().splitlines():
        match = re.match(r"^\s*([A-Z][A-Z0-9_]*)\s*=\s*([-+0-9.eE]+)\s*(\$.*)?$", line)
        if match:
            values[match.group(1)] = float(match.group(2))
    return values


def test_coefficients_are_the_mapping_of_the_public_truck_tyre():
    """tire.toml's Fx/Fy coefficients follow from CityBus_Pac02Tire.tir as SOURCES.md says."""
    p = _tir_values(data_dir() / "centramatic" / "CityBus_Pac02Tire.tir")
    fz0 = p["FNOMIN"] / 1e3
    e = math.exp(-p["PKX3"])
    s = 1.0 - p["PEX4"]
    expected_x = [
        1e3 * p["PDX2"] / fz0,
        1e3 * (p["PDX1"] - p["PDX2"]),
        1e3 * p["PKX2"] * e / fz0 / 100,
        1e3 * (p["PKX1"] - p["PKX2"]) * e / 100,
        -p["PKX3"] / fz0,
        p["PEX3"] / fz0**2 * s,
        (p["PEX2"] - 2 * p["PEX3"]) / fz0 * s,
        (p["PEX1"] - p["PEX2"] + p["PEX3"]) * s,
    ]
    np.testing.assert_allclose(TIRE.cxp, expected_x, rtol=1e-5)
    expected_y = [
        1e3 * p["PDY2"] / fz0,
        1e3 * (p["PDY1"] - p["PDY2"]),
        abs(p["PKY1"]) * fz0 * 1e3 * math.pi / 180,
        2.0,
        1.0 / (p["PKY2"] * fz0),
    ]
    np.testing.assert_allclose(TIRE.cyp[:5], expected_y, rtol=1e-5)
    assert TIRE.nominal_load == p["FNOMIN"]
    assert (TIRE.cr1, TIRE.cr2, TIRE.cr3) == (p["BREFF"], p["DREFF"], p["FREFF"])


def _pac2002_fx(kappa, fz, p):
    """Pure longitudinal MF-Pac2002 force (Pacejka 2012, Eqs. 4.E9-4.E18, no shifts)."""
    dfz = (fz - p["FNOMIN"]) / p["FNOMIN"]
    c = p["PCX1"]
    d = (p["PDX1"] + p["PDX2"] * dfz) * fz
    k = fz * (p["PKX1"] + p["PKX2"] * dfz) * math.exp(p["PKX3"] * dfz)
    e = (p["PEX1"] + p["PEX2"] * dfz + p["PEX3"] * dfz**2) * (1 - p["PEX4"] * np.sign(kappa))
    b = k / (c * d)
    return d * np.sin(c * np.arctan(b * kappa - e * (b * kappa - np.arctan(b * kappa))))


@pytest.mark.parametrize("fz", [10e3, 35e3, 38.7e3, 70e3])
def test_mapping_is_exact_with_the_source_shape_factor(fz):
    """With C_x = PCX1 the '89 Fx equals the Pac2002 pure Fx of the source tyre (kappa > 0)."""
    p = _tir_values(data_dir() / "centramatic" / "CityBus_Pac02Tire.tir")
    kappa = np.linspace(1e-4, 1.0, 200)
    tire = sp.SimplePacejkaTyre(
        **{k: getattr(TIRE, k) for k in TIRE.__dataclass_fields__ if k not in ("cx", "table")},
        cx=p["PCX1"],
    )
    np.testing.assert_allclose(
        sp.longitudinal_force(kappa, fz, tire), _pac2002_fx(kappa, fz, p), rtol=2e-5
    )


@given(LOADS)
def test_fx_zero_at_zero_slip(fz):
    """No shifts (S_Hx = S_Vx = 0): Fx(0) = 0."""
    assert sp.longitudinal_force(0.0, fz, TIRE) == 0.0


@given(st.floats(-1.0, 1.0), LOADS)
def test_fx_odd_symmetry(slip, fz):
    left = sp.longitudinal_force(-slip, fz, TIRE)
    right = sp.longitudinal_force(slip, fz, TIRE)
    assert left == pytest.approx(-right, rel=1e-14, abs=1e-9)


@pytest.mark.parametrize("fz", [5e3, 20e3, 38.7e3, 60e3])
def test_fx_peak_is_d_and_slope_is_bcd(fz):
    """Peak value D_x and slope at zero B_x C_x D_x (per % slip) of the magic formula."""
    result = minimize_scalar(
        lambda s: -float(sp.longitudinal_force(s, fz, TIRE)),
        bounds=(0.0, 0.5),
        method="bounded",
        options={"xatol": 1e-10},
    )
    assert -result.fun == pytest.approx(_d_x(fz), rel=1e-9)
    h = 1e-7
    slope = (sp.longitudinal_force(h, fz, TIRE) - sp.longitudinal_force(-h, fz, TIRE)) / (2 * h)
    assert slope == pytest.approx(100.0 * _bcd_x(fz), rel=1e-6)


@pytest.mark.parametrize("fz", [10e3, 38.7e3, 60e3])
def test_sliding_force_below_peak_figure_7(fz):
    """Fig. 7: linear for small slip, a maximum F_Max, then F_Slip < F_Max as slip -> 1."""
    slip = np.linspace(0.0, 1.0, 20001)
    force = sp.longitudinal_force(slip, fz, TIRE)
    peak = force.max()
    assert 0.0 < force[-1] < 0.95 * peak
    small = sp.longitudinal_force(1e-4, fz, TIRE)
    assert small == pytest.approx(1e-2 * _bcd_x(fz), rel=1e-3)  # linear region
    assert slip[np.argmax(force)] < 0.3  # the peak lies well before full sliding


def test_fx_kernel_core_matches_vectorised():
    cfx = TIRE.fx_coefficients
    for fz in (0.0, 1e3, 38.7e3, 75e3):
        for slip in (0.0, 0.001, 0.05, 0.3, 1.0):
            assert sp.fx_magic(100 * slip, fz, cfx) == pytest.approx(
                float(sp.longitudinal_force(slip, fz, TIRE)), rel=1e-13, abs=1e-12
            )


@given(st.floats(-0.3, 0.3), LOADS)
def test_fy_odd_without_camber(angle, fz):
    left = sp.lateral_force(-angle, fz, TIRE)
    right = sp.lateral_force(angle, fz, TIRE)
    assert left == pytest.approx(-right, rel=1e-13, abs=1e-9)
    assert sp.lateral_force(0.0, fz, TIRE) == 0.0
    assert sp.aligning_torque(0.0, fz, TIRE) == 0.0


def test_fy_camber_shifts():
    """S_Hy = C_yP9 gamma, S_Vy = (C_yP10 Fz^2 + C_yP11 Fz) gamma (gamma in deg, Fz in kN)."""
    fz, gamma = 30e3, math.radians(2.0)
    c = TIRE.cyp
    f, g = 30.0, 2.0
    at_zero = sp.lateral_force(math.radians(-c[8] * g), fz, TIRE, camber=gamma)
    assert at_zero == pytest.approx((c[9] * f * f + c[10] * f) * g, rel=1e-12)


def test_fy_peak_is_dy():
    fz = 38.7e3
    f = fz / 1e3
    angles = np.radians(np.linspace(0, 40, 40001))
    assert sp.lateral_force(angles, fz, TIRE).max() == pytest.approx(
        TIRE.cyp[0] * f * f + TIRE.cyp[1] * f, rel=1e-6
    )


def test_slips_match_the_report_for_a_driven_wheel():
    """X_x = -100 lambda_t / (1 + lambda_t), X_y = -(180/pi) atan(lambda_t) (Section 2.1.3)."""
    vx, omega, re_ = 20.0, 41.0, 0.5
    s = sp.slip_quantities(vx, 0.0, omega, re_)
    assert s.vsx == pytest.approx(re_ * omega - vx)
    assert s.lambda_t == pytest.approx(-s.vst / (re_ * omega))
    assert 100 * s.longitudinal == pytest.approx(-100 * s.lambda_t / (1 + s.lambda_t), rel=1e-12)
    assert s.cos_alpha == 1.0
    assert s.sin_alpha == 0.0
    lateral = sp.slip_quantities(vx, 1.5, vx / re_, re_)
    assert math.degrees(lateral.lateral) == pytest.approx(
        -180 / math.pi * math.atan(lateral.lambda_t), rel=1e-12
    )
    assert lateral.sin_alpha == pytest.approx(-1.0)


def test_effective_rolling_radius_figure_8_limits():
    """r_e(0) = r, slope -(C_r1 C_r2 + C_r3) at 0, asymptote r - (F_zN/k_z) C_r2 pi/2 - C_r3 d."""
    r = TIRE.radius
    rho = TIRE.nominal_load / TIRE.vertical_stiffness
    assert sp.rolling_radius(0.0, TIRE) == r
    assert sp.rolling_radius(-0.01, TIRE) == r  # off the ground
    h = 1e-8
    slope = (sp.rolling_radius(h, TIRE) - r) / h
    assert slope == pytest.approx(-(TIRE.cr1 * TIRE.cr2 + TIRE.cr3), rel=1e-6)
    d = 50.0
    asymptote = r - rho * TIRE.cr2 * math.pi / 2 - TIRE.cr3 * d
    gap = rho * TIRE.cr2 * rho / (TIRE.cr1 * d)  # pi/2 - atan(x) ~ 1/x
    assert sp.rolling_radius(d, TIRE) - asymptote == pytest.approx(gap, rel=1e-6)
    d = np.linspace(0, 0.2, 201)
    re_ = sp.rolling_radius(d, TIRE)
    assert np.all(np.diff(re_) < 0.0)  # C_r3 small: decreasing in the working range
    # between loaded and unloaded radius at working loads (the static deflection is 0.077
    # m); with C_r1 C_r2 + C_r3 = 1.745 > 1 it dips below r - d for d < 0.038 m
    working = d >= 0.05
    assert np.all((re_[working] > r - d[working]) & (re_[working] < r))
    core = [
        sp.rolling_radius_core(
            x, r, TIRE.vertical_stiffness, TIRE.nominal_load, TIRE.cr1, TIRE.cr2, TIRE.cr3
        )
        for x in d
    ]
    np.testing.assert_allclose(core, re_, rtol=1e-15)


def test_rolling_resistance_torque():
    fz = 38e3
    full = TIRE.rolling_resistance * TIRE.radius * fz
    assert sp.rolling_resistance_torque(25.0, fz, TIRE) == pytest.approx(-full)
    assert sp.rolling_resistance_torque(-25.0, fz, TIRE) == pytest.approx(full)
    ve = TIRE.threshold_speed
    assert sp.rolling_resistance_torque(ve / 2, fz, TIRE) == pytest.approx(-full / 2)
    assert sp.rolling_resistance_torque(ve, fz, TIRE) == pytest.approx(-full)  # continuous
    assert sp.rolling_resistance_torque(0.0, fz, TIRE) == 0.0


def test_overturning_torque():
    gamma = math.radians(1.0)
    assert sp.overturning_torque(gamma, TIRE) == pytest.approx(
        -(TIRE.width**2) * TIRE.vertical_stiffness * gamma / 12
    )


def test_vertical_force_never_pulls():
    assert sp.vertical_force(0.01, 0.0, TIRE) == pytest.approx(5000.0)
    assert sp.vertical_force(0.01, 1.0, TIRE) == pytest.approx(5261.0)
    assert sp.vertical_force(-0.01, 0.0, TIRE) == 0.0
    assert sp.vertical_force(0.001, -10.0, TIRE) == 0.0


def test_tyre_forces_straight_running():
    """No lateral slip and no camber: F_y = T_x = T_z = 0; F_x from the longitudinal slip."""
    d = 0.0774
    re_ = float(sp.rolling_radius(d, TIRE))
    out = sp.tyre_forces(25.0, 0.0, 25.0 * 1.001 / re_, d, 0.0, TIRE)
    assert out.fy == 0.0
    assert out.tz == 0.0
    assert out.tx == 0.0
    assert out.fz == pytest.approx(500e3 * d)
    assert out.fx == pytest.approx(float(sp.longitudinal_force(0.001, out.fz, TIRE)), rel=1e-9)
    braking = sp.tyre_forces(25.0, 0.0, 25.0 * 0.999 / re_, d, 0.0, TIRE)
    assert braking.fx == pytest.approx(-out.fx, rel=1e-9)


def test_bad_input_is_rejected():
    with pytest.raises(ParameterError, match="fz"):
        sp.longitudinal_force(0.01, -1.0, TIRE)
    with pytest.raises(ParameterError, match="slip"):
        sp.longitudinal_force(np.nan, 1e3, TIRE)
    with pytest.raises(ParameterError, match="vx"):
        sp.slip_quantities(0.0, 0.0, 10.0, 0.5)
    with pytest.raises(ParameterError, match="cxp"):
        sp.SimplePacejkaTyre(
            **{k: getattr(TIRE, k) for k in TIRE.__dataclass_fields__ if k not in ("cxp", "table")},
            cxp=(1.0, 2.0),
        )
    with pytest.raises(ParameterError, match="rolling_resistance"):
        sp.SimplePacejkaTyre(
            **{
                k: getattr(TIRE, k)
                for k in TIRE.__dataclass_fields__
                if k not in ("rolling_resistance", "table")
            },
            rolling_resistance=-0.1,
        )
