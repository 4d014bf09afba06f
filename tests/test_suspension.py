"""Tests of chassis_lib.suspension: the centramatic spring and non-linear damper."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from chassis_lib import suspension as su
from chassis_lib.paths import data_dir
from chassis_lib.units import INCH, POUND_MASS, STANDARD_GRAVITY
from chassis_lib.validation import ParameterError

CURVE = su.load_damper_curve()
VALUES = CURVE.table.si_values()


def _degressive(v):
    return su.degressive_damper_force(
        v,
        VALUES["rebound_coefficient"],
        VALUES["rebound_degressivity"],
        VALUES["bump_coefficient"],
        VALUES["bump_degressivity"],
    )


def test_spring_rate_from_full_load_compression_section_2_1_1():
    """k = 8,500 lb g / 4 in for the drive quarter."""
    k = su.spring_rate(8500 * POUND_MASS, 4 * INCH)
    assert k == pytest.approx(8500 * POUND_MASS * STANDARD_GRAVITY / (4 * INCH), rel=1e-15)
    assert k == pytest.approx(372.2e3, rel=1e-3)
    with pytest.raises(ParameterError, match="compression"):
        su.spring_rate(100.0, 0.0)
    with pytest.raises(ParameterError, match="load"):
        su.spring_rate(-1.0, 0.1)


def test_copied_chrono_table_matches_the_degressive_law():
    """The MAN Kat1 table (copied with its licence) is the degressive law to 5e-6."""
    folder = data_dir() / "centramatic"
    table = np.loadtxt(folder / "MAN_Kat1_shock_table.csv", delimiter=",", skiprows=1)
    assert (folder / "LICENSE-chrono.txt").read_text().startswith("Copyright (c) 2016, Project")
    force = _degressive(table[:, 0])
    np.testing.assert_allclose(force, table[:, 1], rtol=1e-5, atol=1e-9)


def test_tabulated_coefficients_are_the_chrono_curve():
    """bCurve at the table points is F/v of the MAN curve; the table spans +-0.06 m/s."""
    v = CURVE.velocities
    np.testing.assert_allclose(CURVE.coefficients, _degressive(v) / v, rtol=2e-6)
    assert v[0] == -0.06
    assert v[-1] == 0.06
    assert CURVE.extrapolation_limit == 0.06
    assert CURVE.scale == 1.0


def test_interpolation_and_linear_extrapolation():
    v, b = CURVE.velocities, CURVE.coefficients
    np.testing.assert_allclose(su.damping_coefficient(v, CURVE), b, rtol=1e-15)
    middle = 0.5 * (v[2] + v[3])
    assert su.damping_coefficient(middle, CURVE) == pytest.approx(0.5 * (b[2] + b[3]))
    assert su.damping_coefficient(0.0, CURVE) == pytest.approx(0.5 * (b[5] + b[6]))
    slope = (b[-1] - b[-2]) / (v[-1] - v[-2])
    assert su.damping_coefficient(0.08, CURVE) == pytest.approx(b[-1] + slope * 0.02)
    slope = (b[1] - b[0]) / (v[1] - v[0])
    assert su.damping_coefficient(-0.1, CURVE) == pytest.approx(b[0] - slope * 0.04)
    # the extrapolated degressive coefficient is floored at zero, never negative
    assert su.damping_coefficient(5.0, CURVE) == 0.0
    assert su.damping_coefficient(-5.0, CURVE) == 0.0


@given(st.floats(-1.0, 1.0), st.floats(0.0, 2.0))
def test_damper_force_dissipates_and_core_matches(dv, factor):
    force = su.damper_curve_force(dv, CURVE, factor=factor)
    assert force * dv >= 0.0
    core = su.damper_curve_force_core(dv, CURVE.velocities, CURVE.coefficients, factor)
    assert core == pytest.approx(float(force), rel=1e-13, abs=1e-12)


def test_force_continuous_through_zero_and_rebound_stronger():
    dv = np.linspace(-0.02, 0.02, 4001)
    force = su.damper_curve_force(dv, CURVE)
    assert su.damper_curve_force(0.0, CURVE) == 0.0
    assert np.max(np.abs(np.diff(force))) < 2.0 * CURVE.coefficients.max() * (dv[1] - dv[0])
    assert su.damper_curve_force(0.05, CURVE) > -su.damper_curve_force(
        -0.05, CURVE
    )  # rebound > bump


def test_degradation_and_axle_factor():
    """30 % degradation and the steer axle's 0.7 (centramatic Sections 2.2 and 3)."""
    dv = np.array([-0.05, 0.03])
    base = su.damper_curve_force(dv, CURVE)
    np.testing.assert_allclose(su.damper_curve_force(dv, CURVE, factor=0.7 * 0.7), 0.49 * base)
    scaled = su.load_damper_curve(scale=2.0)
    np.testing.assert_allclose(su.damper_curve_force(dv, scaled), 2.0 * base)
    with pytest.raises(ParameterError, match="factor"):
        su.damper_curve_force(dv, CURVE, factor=-0.1)


def test_bad_curves_are_rejected():
    with pytest.raises(ParameterError, match="increasing"):
        su.DamperCurve(np.array([-0.06, 0.06, 0.0]), np.array([1.0, 1.0, 1.0]))
    with pytest.raises(ParameterError, match=">= 0"):
        su.DamperCurve(np.array([-0.06, 0.06]), np.array([1.0, -1.0]))
    with pytest.raises(ParameterError, match="spanning"):
        su.DamperCurve(np.array([-0.01, 0.01]), np.array([1.0, 1.0]))
    with pytest.raises(ParameterError, match="dv"):
        su.damper_curve_force(np.nan, CURVE)
