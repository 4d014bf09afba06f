"""chassis_lib.tire.magic_formula: MF 5.2 / 6.1 against MFeval 4.3.1, limits and invariants.

The reference CSVs in ``data/tires/reference`` are MFeval 4.3.1 outputs (run in GNU
Octave, see ``data/tires/SOURCES.md``) for three public ``.tir`` files: pure and combined
slip, camber, load, pressure and speed sweeps, use modes 111 (alpha* = alpha) and 121
(alpha* = tan(alpha) sgn(Vx)). Every force and moment column (Fx, Fy, Mx, My, Mz), the
intermediate quantities mux, muy, t, Mzr, Kya, Kxk and the relaxation lengths sigmax,
sigmay must match to 1e-6 relative or 1e-6 absolute (N, N m, m; the CSV prints 12
significant digits).

Columns not compared, on purpose: Re, rho, two_a, omega, Rl, two_b, Cx, Cy, Cz (the
vertical and contact-patch outputs, not part of this force model), inst_Kya (a finite
difference across rows) and the echoed inputs. For PacejkaBook_Defaults (Q_FZ2 = 0)
MFeval's rho = 0, Rl = R0, Cz = inf come from a division by zero in its loaded-radius
quadratic; they do not enter the forces, which match.
"""

from __future__ import annotations

import math
import re
import warnings

import numpy as np
import pandas as pd
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numba import njit
from scipy.optimize import minimize_scalar

from chassis_lib.paths import data_dir
from chassis_lib.tire import (
    InputRangeWarning,
    TirFormatError,
    forces_and_moments,
    load_tyre,
    magic_formula,
    relaxation_lengths,
    steady_state,
    tyre_radii,
)
from chassis_lib.validation import ParameterError

REFERENCE = data_dir() / "tires" / "reference"
FILES = ("MagicFormula61_Parameters", "PacejkaBook_Defaults", "MagicFormula52_Parameters")
COLUMNS = {
    "Fx": "fx",
    "Fy": "fy",
    "Mx": "mx",
    "My": "my",
    "Mz": "mz",
    "mux": "mux",
    "muy": "muy",
    "t": "trail",
    "Mzr": "residual_torque",
    "Kya": "cornering_stiffness",
    "Kxk": "slip_stiffness",
    "sigmax": "sigma_kappa",
    "sigmay": "sigma_alpha",
}
REL, ABS = 1e-6, 1e-6


def _reference(name: str) -> pd.DataFrame:
    return pd.read_csv(REFERENCE / f"mfeval431_octave_{name}.csv")


def _evaluate(name: str, rows: pd.DataFrame, mode: int) -> dict[str, np.ndarray]:
    tyre = load_tyre(name)
    load, camber, pressure = (rows[c].to_numpy() for c in ("in_Fz", "in_gamma", "in_P"))
    with warnings.catch_warnings():
        # the camber sweep goes beyond CAMMIN of MagicFormula61: MFeval saturates too
        warnings.simplefilter("ignore", InputRangeWarning)
        forces = magic_formula(
            tyre,
            load,
            rows.in_kappa.to_numpy(),
            rows.in_alpha.to_numpy(),
            camber,
            rows.in_Vx.to_numpy(),
            pressure,
            alpha_star=mode == 121,
            limits="saturate",
        )
        sigma = relaxation_lengths(tyre, load, camber, pressure, alpha_star=mode == 121)
    return {**vars(forces), "sigma_kappa": sigma[0], "sigma_alpha": sigma[1]}


@pytest.mark.parametrize("mode", [111, 121])
@pytest.mark.parametrize("name", FILES)
def test_matches_mfeval_431(name: str, mode: int) -> None:
    """Every row of every sweep, every force/moment column, to 1e-6 rel or 1e-6 abs."""
    rows = _reference(name)
    rows = rows[rows.useMode == mode]
    assert len(rows) == (435 if mode == 111 else 41)
    result = _evaluate(name, rows, mode)
    for column, attribute in COLUMNS.items():
        expected = rows[column].to_numpy()
        got = result[attribute]
        error = np.abs(got - expected)
        ok = (error <= ABS) | (error <= REL * np.abs(expected))
        assert ok.all(), (
            f"{name} mode {mode} {column}: {np.count_nonzero(~ok)} rows off, e.g. sweep "
            f"{rows.sweep.to_numpy()[~ok][:3]}, got {got[~ok][:3]}, MFeval {expected[~ok][:3]}"
        )


def test_reference_covers_the_sweeps() -> None:
    sweeps = set(_reference("MagicFormula61_Parameters").sweep)
    assert sweeps == {
        "pure_lat",
        "pure_lon",
        "combined",
        "camber",
        "load",
        "pressure",
        "speed_free_rolling",
        "speed_slip",
        "pure_lat_mode121",
    }


def test_mf62_forces_equal_mf61() -> None:
    """MF 6.2 (FITTYP 62) is evaluated with the MF 6.1 force equations, as in MFeval."""
    k, a = np.meshgrid(np.linspace(-0.3, 0.3, 13), np.linspace(-0.3, 0.3, 13))
    r61 = magic_formula(load_tyre("MagicFormula61_Parameters"), 6000.0, k, a, 0.03)
    r62 = magic_formula(load_tyre("MagicFormula62_Parameters"), 6000.0, k, a, 0.03)
    for name in ("fx", "fy", "mx", "my", "mz"):
        np.testing.assert_array_equal(getattr(r62, name), getattr(r61, name))


# --- limits and symmetries ----------------------------------------------------------------

_SHIFTS = {
    name: 0.0
    for name in (
        "PHX1", "PHX2", "PVX1", "PVX2", "RHX1", "PHY1", "PHY2", "PVY1", "PVY2", "RHY1",
        "RHY2", "RVY1", "RVY2", "RVY3", "QHZ1", "QHZ2", "QSX1", "QDZ6", "QDZ7", "RBY3",
        "QEZ4", "PEY3", "PEX4",
    )
}  # fmt: skip


@pytest.fixture(scope="module")
def mf61():
    return load_tyre("MagicFormula61_Parameters")


@pytest.fixture(scope="module")
def symmetric(mf61):
    """MF 6.1 tyre with every shift and asymmetry coefficient zeroed (camber = 0 used)."""
    return mf61.with_parameters(**_SHIFTS)


def test_fx_at_zero_slip_is_the_vertical_shift(mf61) -> None:
    """Fx(kappa = -SHx) = SVx (4.E9, 4.E10, 4.E18): the Magic Formula's sine is 0 there."""
    p = mf61.parameters
    for fz in (2000.0, 6752.0, 12000.0):
        dfz = (fz - p["FNOMIN"]) / p["FNOMIN"]
        shx = (p["PHX1"] + p["PHX2"] * dfz) * p["LHX"]
        svx = fz * (p["PVX1"] + p["PVX2"] * dfz) * p["LVX"] * p["LMUX"]
        fx = magic_formula(mf61, fz, -shx, 0.0).fx
        assert fx == pytest.approx(svx, rel=1e-12)


@given(
    fz=st.floats(500.0, 17000.0),
    alpha=st.floats(-0.9, 0.9),
    kappa=st.floats(-0.9, 0.9),
)
def test_odd_and_even_symmetry_without_shifts(symmetric, fz, alpha, kappa) -> None:
    """Shifts zero, no camber: Fy, Mz, Mx odd in alpha; Fx, My even in alpha."""
    plus = magic_formula(symmetric, fz, kappa, alpha)
    minus = magic_formula(symmetric, fz, kappa, -alpha)
    scale = symmetric.nominal_load
    assert minus.fy == pytest.approx(-plus.fy, rel=1e-12, abs=1e-9 * scale)
    assert minus.mz == pytest.approx(-plus.mz, rel=1e-12, abs=1e-9 * scale)
    assert minus.mx == pytest.approx(-plus.mx, rel=1e-12, abs=1e-9 * scale)
    assert minus.fx == pytest.approx(plus.fx, rel=1e-12, abs=1e-9 * scale)
    assert minus.my == pytest.approx(plus.my, rel=1e-12, abs=1e-9 * scale)
    if alpha != 0.0:  # ISO-W: the side force opposes the slip angle
        assert np.sign(plus.fy) == -np.sign(alpha)


def test_pure_slip_peaks_equal_d(symmetric) -> None:
    """Without shifts the peak of Fx0 is Dx = mux Fz and of |Fy0| is Dy = muy Fz (4.E12, 4.E22)."""
    for fz in (3000.0, 6752.0, 10000.0):
        fx = minimize_scalar(
            lambda k, fz=fz: -magic_formula(symmetric, fz, k, 0.0).fx,
            bounds=(0.0, 0.6),
            method="bounded",
            options={"xatol": 1e-10},
        )
        fy = minimize_scalar(
            lambda a, fz=fz: magic_formula(symmetric, fz, 0.0, a).fy,
            bounds=(0.0, 0.6),
            method="bounded",
            options={"xatol": 1e-10},
        )
        at = magic_formula(symmetric, fz, 0.0, 0.0)
        assert -fx.fun == pytest.approx(float(at.mux) * fz, rel=1e-9)
        assert -fy.fun == pytest.approx(float(at.muy) * fz, rel=1e-9)


@pytest.mark.parametrize("name", FILES)
def test_slip_and_cornering_stiffness_are_bcd(name) -> None:
    """dFx/dkappa and dFy/dalpha at the origin of the shifted curve equal Kxk and Kya."""
    tyre = load_tyre(name).with_parameters(**_SHIFTS)
    h = 1e-6
    for fz in (0.5 * tyre.nominal_load, tyre.nominal_load, 1.5 * tyre.nominal_load):
        lon = magic_formula(tyre, fz, np.array([-h, 0.0, h]), 0.0)
        lat = magic_formula(tyre, fz, 0.0, np.array([-h, 0.0, h]))
        assert (lon.fx[2] - lon.fx[0]) / (2 * h) == pytest.approx(lon.slip_stiffness[1], rel=1e-6)
        assert (lat.fy[2] - lat.fy[0]) / (2 * h) == pytest.approx(
            lat.cornering_stiffness[1], rel=1e-6
        )
        assert lat.cornering_stiffness[1] < 0.0  # ISO-W sign


@given(
    fz=st.floats(0.0, 17000.0),
    kappa=st.floats(-1.0, 1.0),
    alpha=st.floats(-0.9, 0.9),
    gamma=st.floats(-0.08, 0.1),
    speed=st.floats(-40.0, 40.0),
    pressure=st.floats(2.0e5, 4.0e5),
)
def test_kernel_equals_wrapper_and_is_finite(mf61, fz, kappa, alpha, gamma, speed, pressure):
    """Over the file's ranges: finite outputs, wrapper == scalar kernel, |Fx| <= ~mux Fz."""
    result = magic_formula(mf61, fz, kappa, alpha, gamma, speed, pressure)
    kernel = steady_state(mf61.coefficients, fz, kappa, alpha, gamma, speed, pressure, False, True)
    for j, name in enumerate(("fx", "fy", "mx", "my", "mz", "mux", "muy")):
        value = float(getattr(result, name))
        assert math.isfinite(value)
        assert value == kernel[j]
    # friction ellipse bound with headroom for the shifts and the combined-slip weights
    assert abs(result.fx) <= 1.2 * float(result.mux) * fz + 1e-9
    assert abs(result.fy) <= 1.2 * float(result.muy) * fz + 1e-9


def test_zero_load_gives_zero_forces(mf61) -> None:
    for limits in ("saturate", "off"):
        r = magic_formula(mf61, 0.0, 0.1, 0.1, 0.02, limits=limits)
        assert (r.fx, r.fy, r.mz, r.my) == (0.0, 0.0, 0.0, 0.0)
        assert math.isfinite(r.mx)


def test_low_speed_and_reverse(mf61) -> None:
    """Vx = 0 is finite with My = 0 (MFeval); rolling backwards flips Fx and My."""
    at_rest = magic_formula(mf61, 6000.0, 0.1, 0.05, 0.0, 0.0)
    assert at_rest.my == 0.0
    assert all(math.isfinite(float(v)) for v in vars(at_rest).values())
    forward = magic_formula(mf61, 6000.0, 0.1, 0.0, 0.0, 10.0)
    backward = magic_formula(mf61, 6000.0, 0.1, 0.0, 0.0, -10.0)
    assert backward.fx == pytest.approx(-forward.fx, rel=1e-12)
    assert backward.my == pytest.approx(-forward.my, rel=1e-12)
    assert forward.my < 0.0  # rolling resistance opposes forward rolling (ISO-W)


def test_scaling_factors_and_rolling_resistance(mf61) -> None:
    base = magic_formula(mf61, 6752.0, 0.05, 0.05)
    grip = magic_formula(mf61.with_parameters(LMUX=0.5, LMUY=0.5), 6752.0, 0.05, 0.05)
    assert grip.mux == pytest.approx(0.5 * base.mux, rel=1e-14)
    assert grip.muy == pytest.approx(0.5 * base.muy, rel=1e-14)
    stiff = magic_formula(mf61.with_parameters(LKY=1.5, LKX=2.0), 6752.0, 0.05, 0.05)
    assert stiff.cornering_stiffness == pytest.approx(1.5 * base.cornering_stiffness, rel=1e-14)
    assert stiff.slip_stiffness == pytest.approx(2.0 * base.slip_stiffness, rel=1e-14)
    free = magic_formula(mf61, 6752.0, 0.0, 0.0, 0.0, mf61.nominal_speed)
    my_scaled = magic_formula(mf61.with_parameters(LMY=2.0), 6752.0, 0.0, 0.0)
    assert my_scaled.my == pytest.approx(2.0 * free.my, rel=1e-14)
    # at Fz = Fz0, p = p0, V = V0, no camber and Fx = 0: My = -R0 Fz0 (QSY1 + QSY3 + QSY4)
    p = mf61.parameters
    expected = -p["UNLOADED_RADIUS"] * p["FNOMIN"] * (p["QSY1"] + p["QSY3"] + p["QSY4"])
    fx_term = -p["UNLOADED_RADIUS"] * p["QSY2"] * float(free.fx)
    assert free.my == pytest.approx(expected + fx_term, rel=1e-12)


def test_pressure_enters_mf61_only() -> None:
    mf61, mf52 = load_tyre("MagicFormula61_Parameters"), load_tyre("MagicFormula52_Parameters")
    p61 = magic_formula(mf61, 6000.0, 0.05, 0.05, 0.0, None, np.array([2.2e5, 3.0e5]))
    p52 = magic_formula(mf52, 9000.0, 0.05, 0.05, 0.0, None, np.array([2.2e5, 3.0e5]))
    assert p61.fy[0] != p61.fy[1]
    assert p52.fy[0] == p52.fy[1]
    assert p52.fx[0] == p52.fx[1]


def test_broadcasting(mf61) -> None:
    scalar = magic_formula(mf61, 6000.0, 0.1)
    assert scalar.fx.shape == ()
    grid = magic_formula(mf61, np.array([[3000.0], [6000.0], [9000.0]]), np.linspace(0, 0.2, 4))
    assert grid.fy.shape == (3, 4)
    assert grid.fx[1, 2] == magic_formula(mf61, 6000.0, np.linspace(0, 0.2, 4)[2]).fx


def test_kernel_is_callable_from_compiled_code(mf61) -> None:
    @njit
    def total_longitudinal_force(c, loads, slip):
        total = 0.0
        for fz in loads:
            total += forces_and_moments(c, fz, slip, 0.0, 0.0, 16.6, 2.6e5)[0]
        return total

    loads = np.array([3000.0, 6000.0, 9000.0])
    expected = magic_formula(mf61, loads, 0.05, speed=16.6, pressure=2.6e5).fx.sum()
    assert total_longitudinal_force(mf61.coefficients, loads, 0.05) == pytest.approx(
        expected, rel=1e-14
    )


# --- bad input ------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"vertical_load": -1.0}, r"'vertical_load' = -1\.0.*>= 0 N"),
        ({"vertical_load": np.nan}, r"'vertical_load'.*finite"),
        ({"slip_ratio": np.array([0.0, np.inf])}, r"'slip_ratio'.*finite"),
        ({"slip_angle": 1.6}, r"'slip_angle' = 1\.6.*pi/2"),
        ({"inclination": np.nan}, r"'inclination'"),
        ({"speed": np.nan}, r"'speed'"),
        ({"pressure": 0.0}, r"'pressure' = 0\.0.*> 0 Pa"),
    ],
)
def test_bad_input_is_rejected(mf61, kwargs, match) -> None:
    args = {"vertical_load": 5000.0, **kwargs}
    with pytest.raises(ParameterError, match=match):
        magic_formula(mf61, **args)


def test_non_finite_output_is_an_error_not_a_nan(mf61) -> None:
    overflowing = mf61.with_parameters(PKX1=1e308)  # Kxk overflows to inf
    with pytest.raises(ParameterError, match=r"'operating point'.*'slip_ratio': 0\.0"):
        magic_formula(overflowing, 5000.0, [0.0, 0.1], 0.1)


def test_huge_slip_without_limits_stays_finite(mf61) -> None:
    result = magic_formula(mf61, 5000.0, np.array([1e3, 1e300]), 0.1, limits="off")
    assert np.all(np.isfinite(result.fx))
    assert result.fx[1] == pytest.approx(result.fx[0], rel=1e-3)  # sliding: Fx -> constant


def test_limit_modes(mf61) -> None:
    with pytest.raises(ParameterError, match=r"'slip_ratio' = 1\.5.*\[-1, 1\]"):
        magic_formula(mf61, 5000.0, 1.5, limits="raise")
    with pytest.raises(ParameterError, match=r"'inclination'.*\[-0\.0873, 0\.105\]"):
        magic_formula(mf61, 5000.0, 0.0, 0.0, -0.2, limits="raise")
    with pytest.warns(InputRangeWarning, match="slip_ratio outside"):
        saturated = magic_formula(mf61, 5000.0, 1.5)
    assert saturated.fx == magic_formula(mf61, 5000.0, 1.0).fx  # clipped to KPUMAX
    unlimited = magic_formula(mf61, 5000.0, 1.5, limits="off")
    assert unlimited.fx != saturated.fx
    with pytest.raises(ParameterError, match="'limits'"):
        magic_formula(mf61, 5000.0, limits="clip")
    with pytest.raises(ParameterError, match="'alpha_star'"):
        magic_formula(mf61, 5000.0, alpha_star=1)
    with pytest.raises(ParameterError, match="'tyre'"):
        magic_formula("MagicFormula61_Parameters", 5000.0)


def test_relaxation_lengths_need_the_carcass_stiffness(tmp_path) -> None:
    text = (data_dir() / "tires" / "MagicFormula61_Parameters.tir").read_text()
    path = tmp_path / "no_stiffness.tir"
    path.write_text(re.sub(r"(?m)^LATERAL_STIFFNESS.*$", "", text))
    tyre = load_tyre(path)
    assert "LATERAL_STIFFNESS" in tyre.defaults_used
    assert math.isfinite(float(magic_formula(tyre, 5000.0, 0.1, 0.1).fy))  # forces unaffected
    with pytest.raises(TirFormatError, match=r"\[STRUCTURAL\] LATERAL_STIFFNESS"):
        relaxation_lengths(tyre, 5000.0)


# --- rolling and loaded radius -------------------------------------------------------------


def _radii(name: str, rows: pd.DataFrame):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", InputRangeWarning)
        return tyre_radii(
            load_tyre(name),
            *(rows[c].to_numpy() for c in ("in_Fz", "in_kappa", "in_alpha", "in_gamma")),
            rows.in_Vx.to_numpy(),
            rows.in_P.to_numpy(),
            alpha_star=False,
        )


@pytest.mark.parametrize("name", ["MagicFormula61_Parameters", "MagicFormula52_Parameters"])
def test_radii_against_mfeval(name: str) -> None:
    """Re, omega, rho, Rl, Cz against MFeval, mode 111.

    Deliberate differences, with their size: omega to 5e-6 and Re to 1e-7 relative,
    because MFeval stops its vectorised Re iteration when the first point of a call
    converges (see the next test), while every point is converged here; for MF 5.2,
    Q_FZ2 = 0 (linear load-deflection) where MFeval's readTIR invents 1e-4: < 1e-6 in rho.
    """
    rows = _reference(name)
    rows = rows[rows.useMode == 111]
    radii = _radii(name, rows)
    checks = {
        "Re": ("effective_radius", 1e-7),
        "omega": ("angular_speed", 5e-6),
        "rho": ("deflection", 1e-6),
        "Rl": ("loaded_radius", 1e-6),
        "Cz": ("vertical_stiffness", 1e-6),
    }
    for column, (attribute, rel) in checks.items():
        np.testing.assert_allclose(getattr(radii, attribute), rows[column], rtol=rel, atol=0.0)


def test_mfeval_rolling_radius_gap_is_its_stopping_rule() -> None:
    """MFeval iterates Re on whole vectors with MATLAB's ``while all(|dRe| > 1e-9)``: it
    stops when any point has converged. Replaying that rule per MFeval call (one call per
    sweep) reproduces its Re and omega to 1e-10, so the gap above is the iteration only."""
    tyre = load_tyre("MagicFormula61_Parameters")
    p = tyre.parameters
    r0, fz0, v0 = p["UNLOADED_RADIUS"], p["FNOMIN"], p["LONGVL"]
    rows = _reference("MagicFormula61_Parameters")
    for _, call in rows.groupby("sweep"):
        fz, kappa, vx = (call[c].to_numpy() for c in ("in_Fz", "in_kappa", "in_Vx"))
        dpi = (np.clip(call.in_P.to_numpy(), p["PRESMIN"], p["PRESMAX"]) - p["NOMPRES"]) / p[
            "NOMPRES"
        ]
        cz = p["VERTICAL_STIFFNESS"] * (1 + p["PFZ1"] * dpi)
        squash = (fz0 / cz) * (
            p["DREFF"] * np.arctan(p["BREFF"] * fz / fz0) + p["FREFF"] * fz / fz0
        )
        re, re_old = np.full(fz.shape, 0.965 * r0), np.full(fz.shape, r0)
        while np.all(np.abs(re_old - re) > 1e-9):
            re_old = re
            omega = (kappa * vx + vx) / re
            re = r0 * (p["Q_RE0"] + p["Q_V1"] * (omega * r0 / v0) ** 2) - squash
        np.testing.assert_allclose(re, call.Re, rtol=1e-10)
        np.testing.assert_allclose(omega, call.omega, rtol=1e-10)


def test_linear_vertical_stiffness_when_q_fz2_is_zero() -> None:
    """PacejkaBook_Defaults has Q_FZ2 = 0: MFeval's quadratic root divides by zero (its
    output: rho = 0, Rl = R0, Cz = inf); here the linear root gives Cz = Cz0 (1 + PFZ1 dpi)."""
    name = "PacejkaBook_Defaults"
    rows = _reference(name)
    rows = rows[rows.useMode == 111]
    assert np.all(rows.rho == 0.0)  # MFeval's division by zero ...
    assert np.all(np.isinf(rows.Cz))  # ... gives rho = 0, Cz = inf
    tyre = load_tyre(name)
    p = tyre.parameters
    assert (p["Q_FZ2"], p["Q_V2"], p["Q_FCX"], p["Q_FCY"]) == (0.0, 0.0, 0.0, 0.0)
    radii = _radii(name, rows)
    dpi = (rows.in_P.to_numpy() - p["NOMPRES"]) / p["NOMPRES"]
    cz = p["VERTICAL_STIFFNESS"] * (1 + p["PFZ1"] * dpi)
    np.testing.assert_allclose(radii.vertical_stiffness, cz, rtol=1e-12)
    load = np.clip(rows.in_Fz.to_numpy(), p["FZMIN"], p["FZMAX"])
    np.testing.assert_allclose(radii.loaded_radius, p["UNLOADED_RADIUS"] - load / cz, rtol=1e-12)
    np.testing.assert_allclose(radii.effective_radius, rows.Re, rtol=1e-10)  # Q_V1 = 0


def test_free_rolling_kinematics_and_unsupported_radii(tmp_path) -> None:
    tyre = load_tyre("MagicFormula61_Parameters")
    radii = tyre_radii(tyre, 6000.0, 0.0, 0.0, 0.0, np.array([5.0, 30.0]))
    np.testing.assert_allclose(radii.angular_speed * radii.effective_radius, [5.0, 30.0])
    with pytest.raises(TirFormatError, match=r"FITTYP.*MF 6\.2 radii"):
        tyre_radii(load_tyre("MagicFormula62_Parameters"), 6000.0)
    text = (data_dir() / "tires" / "MagicFormula61_Parameters.tir").read_text()
    path = tmp_path / "no_cz.tir"
    path.write_text(re.sub(r"(?m)^VERTICAL_STIFFNESS.*$", "", text))
    with pytest.raises(TirFormatError, match=r"\[VERTICAL\] VERTICAL_STIFFNESS"):
        tyre_radii(load_tyre(path), 6000.0)


def test_read_only_and_broadcast_inputs_share_one_compiled_kernel() -> None:
    """Read-only, broadcast and list inputs reach the batch kernels as one array type, so
    numba compiles each of them once (tools/compile_kernels.py), without the warning numpy
    gives for writing to a broadcast view."""
    from chassis_lib.tire import mf_kernel

    tyre = load_tyre("MagicFormula61_Parameters")
    frozen = np.full(3, 4000.0)
    frozen.flags.writeable = False
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for load in (frozen, [4000.0, 5000.0, 6000.0], 4000.0):
            magic_formula(tyre, load, np.zeros(3), np.broadcast_to(0.01, (3,)))
    assert len(mf_kernel.steady_state_batch.signatures) == 1
