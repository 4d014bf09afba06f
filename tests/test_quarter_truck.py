"""Tests of chassis_lib.vehicles.quarter_truck: the centramatic quarter-truck models."""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from chassis_lib.suspension import DamperCurve, load_damper_curve, spring_rate
from chassis_lib.units import INCH, MILE, OUNCE_MASS, POUND_MASS
from chassis_lib.validation import ParameterError
from chassis_lib.vehicles import quarter_truck as qt
from chassis_lib.vehicles.quarter_truck import CHANNELS
from tests.interrupt import interrupt_after_start

TRUCK = qt.load_quarter_truck()
SPEED = 57.5 * MILE / 3600.0  # report Section 3
HOURS_2 = 7200.0


def test_report_parameters_sections_2_1_and_2_2():
    assert TRUCK.speed == pytest.approx(SPEED, rel=1e-15)
    assert TRUCK.duration == HOURS_2
    assert TRUCK.damper_degradation == pytest.approx(0.3)
    assert TRUCK.drive.sprung_mass == pytest.approx(8500 * POUND_MASS)
    assert TRUCK.trailer.sprung_mass == pytest.approx(8500 * POUND_MASS)
    assert TRUCK.steer.sprung_mass == pytest.approx(6000 * POUND_MASS)
    assert TRUCK.drive.unsprung_mass == pytest.approx((125.7 + 51 + 22) * POUND_MASS)
    assert TRUCK.imbalance == pytest.approx(10 * OUNCE_MASS)
    assert TRUCK.drive.balancer_mass == pytest.approx(11 * POUND_MASS)
    assert TRUCK.steer.balancer_mass == pytest.approx(6 * POUND_MASS)
    assert TRUCK.steer.damper_factor == 0.7
    assert TRUCK.drive.damper_factor == 1.0
    assert (TRUCK.drive.wheel_ends, TRUCK.trailer.wheel_ends, TRUCK.steer.wheel_ends) == (4, 4, 2)
    assert TRUCK.steer.drag_share == 0.5
    assert TRUCK.drive.drag_share == 0.0
    assert TRUCK.gross_vehicle_weight == pytest.approx(80000 * POUND_MASS)
    assert TRUCK.frontal_area == 7.0
    assert TRUCK.drag_coefficient == 0.51
    for table in TRUCK.table.values():
        for entry in table.entries.values():
            assert entry.status in ("paper", "literature", "assumed")
            if entry.status == "assumed":
                assert entry.note.strip()


@pytest.mark.parametrize("axle", qt.AXLES)
def test_static_equilibrium_closed_form(axle):
    """Balancer (no eccentric mass): no oscillation, work = rolling resistance + drag work."""
    result = qt.simulate(axle, speed=SPEED, duration=HOURS_2, balancer=True)
    closed = qt.static_work(axle, speed=SPEED, duration=HOURS_2, balancer=True)
    assert result.omega == pytest.approx(closed["omega"], rel=1e-15)
    assert result.input_work == pytest.approx(closed["drive"], rel=1e-12)
    for channel in ("rolling_resistance", "aerodynamic_drag", "tire_longitudinal_slip"):
        assert result.ledger.energy[channel] == pytest.approx(closed[channel], rel=1e-9, abs=1e-6)
    for channel in ("dampers", "tire_damping"):
        assert abs(result.ledger.energy[channel]) < 1e-9
    series = result.series
    assert np.max(np.abs(series["damper_velocity"])) < 1e-12
    assert np.max(np.abs(series["wheel_displacement"])) < 1e-12
    assert np.max(np.abs(series["wheel_centre_speed"] - SPEED)) < 1e-9
    # the rolling resistance of a wheel end: mu_r r F_z0 omega with F_z0 its whole weight
    end = TRUCK.wheel_end(axle)
    weight = (end.sprung_mass + end.unsprung_mass + end.balancer_mass + TRUCK.imbalance) * 9.80665
    rolling = TRUCK.tire.rolling_resistance * TRUCK.tire.radius * weight * result.omega
    assert closed["rolling_resistance"] == pytest.approx(rolling * HOURS_2, rel=1e-12)
    drag = 0.5 * 1.225 * 0.51 * 7.0 * SPEED**2 * end.drag_share
    assert closed["aerodynamic_drag"] == pytest.approx(drag * SPEED * HOURS_2, rel=1e-12)


def test_zero_imbalance_without_balancer_is_static():
    result = qt.simulate("drive", speed=SPEED, duration=600.0, balancer=False, imbalance=0.0)
    closed = qt.static_work("drive", speed=SPEED, duration=600.0, balancer=False, imbalance=0.0)
    assert result.input_work == pytest.approx(closed["drive"], rel=1e-12)


@pytest.mark.parametrize("axle", qt.AXLES)
@pytest.mark.parametrize("balancer", [False, True])
def test_ledger_closes_over_the_2_h_run(axle, balancer):
    result = qt.simulate(axle, speed=SPEED, duration=HOURS_2, balancer=balancer)
    assert result.duration == HOURS_2
    assert abs(result.ledger.relative_residual) < 1e-8
    assert set(result.ledger.energy.index) == {"drive", *qt.CHANNELS}
    assert all(math.isfinite(v) for v in result.ledger.energy.to_numpy())
    for channel in ("rolling_resistance", "tire_longitudinal_slip", "tire_damping", "dampers"):
        assert result.ledger.energy[channel] >= 0.0


def test_ledger_closes_when_fully_stepped():
    result = qt.simulate("steer", speed=SPEED, duration=120.0, balancer=False, extrapolate=False)
    assert abs(result.ledger.relative_residual) < 1e-10
    assert result.extrapolated_revolutions == 0
    assert "stepped over the whole run" in result.method


def test_extrapolated_work_equals_stepped_work():
    """The periodic-steady-state shortcut gives the fully stepped work (600 s)."""
    fast = qt.simulate("drive", speed=SPEED, duration=600.0, balancer=False)
    slow = qt.simulate("drive", speed=SPEED, duration=600.0, balancer=False, extrapolate=False)
    assert fast.settled
    assert fast.extrapolated_revolutions > 4000
    assert "credited" in fast.method
    assert fast.simulated_time < 30.0
    assert fast.input_work == pytest.approx(slow.input_work, rel=1e-8)
    for channel in qt.CHANNELS[:5]:
        assert fast.ledger.energy[channel] == pytest.approx(
            slow.ledger.energy[channel], rel=1e-8, abs=1e-6
        )


def test_time_step_convergence():
    """RK4 at 64, 128, 256 steps per revolution: the damper power converges (~4th order)."""
    power = [
        qt.simulate(
            "drive", speed=SPEED, duration=30.0, balancer=False, steps_per_revolution=n
        ).mean_power["dampers"]
        for n in (64, 128, 256)
    ]
    assert abs(power[1] - power[2]) < 1e-6 * power[2]  # the default step is converged
    assert abs(power[0] - power[1]) > 8.0 * abs(power[1] - power[2])


def test_balancer_suppresses_the_oscillation_figures_10_11():
    """Figs. 10-11: dv oscillates without the balancer and is flat with it."""
    without = qt.simulate("drive", speed=SPEED, duration=10.0, balancer=False, record_time=10.0)
    with_ = qt.simulate("drive", speed=SPEED, duration=10.0, balancer=True, record_time=10.0)
    late = without.series.index > 5.0
    amplitude = np.max(np.abs(without.series["damper_velocity"][late]))
    assert 1e-3 < amplitude < 0.06  # inside the tabulated damper range
    assert np.max(np.abs(with_.series["damper_velocity"])) < 1e-12
    # the oscillation is at the wheel's rotation frequency
    dv = without.series["damper_velocity"][late]
    t = without.series.index[late]
    spectrum = np.abs(np.fft.rfft(dv - dv.mean()))
    frequency = np.fft.rfftfreq(dv.size, t[1] - t[0])[np.argmax(spectrum)]
    assert frequency == pytest.approx(without.omega / (2 * math.pi), rel=0.05)


def test_balancer_saves_damping_energy_but_its_mass_costs_rolling_resistance():
    """With the balancer the damper and tyre-damping losses vanish; its own weight (11 lb
    per drive wheel end) adds more rolling-resistance work than they were (reproduced,
    against the report's claim of a 2.11 % saving)."""
    without = qt.simulate("drive", speed=SPEED, duration=HOURS_2, balancer=False)
    with_ = qt.simulate("drive", speed=SPEED, duration=HOURS_2, balancer=True)
    assert with_.ledger.energy["dampers"] < 1e-9 < without.ledger.energy["dampers"]
    assert with_.ledger.energy["tire_damping"] < without.ledger.energy["tire_damping"]
    assert with_.ledger.energy["rolling_resistance"] > without.ledger.energy["rolling_resistance"]
    assert with_.input_work > without.input_work
    # a massless balancer: the energy with the balancer is below the energy without
    light = dataclasses.replace(TRUCK, drive=dataclasses.replace(TRUCK.drive, balancer_mass=0.0))
    massless = qt.simulate("drive", speed=SPEED, duration=HOURS_2, balancer=True, truck=light)
    assert massless.input_work < without.input_work
    saved = without.input_work - massless.input_work
    # what the imbalance costs: its damping and slip losses plus the transient's stored energy
    others = (
        "dampers",
        "tire_damping",
        "tire_longitudinal_slip",
        "kinetic",
        "elastic",
        "potential",
    )
    cost = sum(without.ledger.energy[c] - massless.ledger.energy[c] for c in others)
    rolling = (
        without.ledger.energy["rolling_resistance"] - massless.ledger.energy["rolling_resistance"]
    )
    assert saved == pytest.approx(cost + rolling, abs=1e-8 * without.input_work)  # ledger
    assert abs(rolling) < 1e-3 * cost  # the mean tyre load (the weight) is unchanged


def test_limits_and_symmetry():
    short = {"speed": SPEED, "duration": 30.0, "balancer": False}
    drive = qt.simulate("drive", **short)
    trailer = qt.simulate("trailer", **short)
    assert drive.input_work == trailer.input_work  # same setup (Section 2.1)
    # damper power ~ imbalance^2 for a small imbalance (near-linear response)
    small = qt.simulate("drive", **short, imbalance=0.01).mean_power["dampers"]
    double = qt.simulate("drive", **short, imbalance=0.02).mean_power["dampers"]
    assert double / small == pytest.approx(4.0, rel=1e-3)
    # the mean steady-state power does not depend on where the imbalance starts
    shifted = qt.simulate("drive", **short, phase=1.0)
    assert shifted.mean_power["dampers"] == pytest.approx(drive.mean_power["dampers"], rel=1e-6)
    # no degradation: more damping force but smaller motion
    fresh = qt.simulate("drive", **short, damper_degradation=0.0)
    assert fresh.mean_power["dampers"] != drive.mean_power["dampers"]
    assert drive.min_tire_force > 0.0  # the tyre stays on the road


def test_linear_limit_matches_the_closed_form_quarter_car():
    """Linear damper, tyre on the road, report imbalance: the steady-state damper and tyre
    powers equal linear_quarter_car's closed-form frequency response."""
    lq = pytest.importorskip("chassis_lib.vehicles.linear_quarter_car")
    damping = 30e3
    linear = DamperCurve(np.array([-0.06, 0.06]), np.array([damping, damping]))
    truck = dataclasses.replace(TRUCK, damper=linear)
    result = qt.simulate(
        "drive", speed=SPEED, duration=60.0, balancer=False, truck=truck, damper_degradation=0.0
    )
    assert result.settled
    assert result.min_tire_force > 0.0
    end = TRUCK.drive
    car = lq.LinearQuarterCar(
        sprung_mass=end.sprung_mass,
        unsprung_mass=end.unsprung_mass + TRUCK.imbalance,
        suspension_stiffness=spring_rate(end.sprung_mass, TRUCK.full_load_compression),
        suspension_damping=damping,
        tyre_stiffness=TRUCK.tire.vertical_stiffness,
        tyre_damping=TRUCK.tire.vertical_damping,
    )
    force = lq.imbalance_force_amplitude(TRUCK.imbalance, TRUCK.tire.radius, result.omega)
    response = lq.frequency_response(car, result.omega, force)
    assert result.mean_power["dampers"] == pytest.approx(
        float(response.suspension_damper_power), rel=1e-6
    )
    assert result.mean_power["tire_damping"] == pytest.approx(
        float(response.tyre_damper_power), rel=1e-6
    )


def test_truck_work_sums_the_wheel_ends_and_savings():
    """Section 2.1.4: 4 drive + 4 trailer + 2 steer; savings = (W_o - W_n) / W_o."""
    without = qt.truck_work(SPEED, HOURS_2, False)
    with_ = qt.truck_work(SPEED, HOURS_2, True)
    total = sum(without.wheel_ends[a] * without.axles[a].input_work for a in qt.AXLES)
    assert without.total == pytest.approx(total, rel=1e-15)
    assert without.total_kwh == pytest.approx(without.total / 3.6e6)
    assert sum(without.work.values()) == pytest.approx(without.total, rel=1e-8)
    saving = qt.savings(without, with_)
    assert saving == pytest.approx((without.total - with_.total) / without.total, rel=1e-15)
    assert qt.savings(2.0, 1.0) == 0.5
    # Reproduced (not the report's): W_o ~ 176.5 kWh, W_n ~ 176.6 kWh, saving ~ -0.05 %
    # against the report's 170.833 kWh, 167.222 kWh and 2.11 % (Table 1).
    assert without.total_kwh == pytest.approx(176.489, rel=1e-4)
    assert with_.total_kwh == pytest.approx(176.580, rel=1e-4)
    assert saving == pytest.approx(-5.15e-4, rel=1e-2)


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"axle": "front"}, "axle"),
        ({"speed": -1.0}, "speed"),
        ({"speed": 0.0}, "speed"),
        ({"duration": -5.0}, "duration"),
        ({"duration": 0.0}, "duration"),
        ({"damper_degradation": 1.0}, "damper_degradation"),
        ({"damper_degradation": -0.1}, "damper_degradation"),
        ({"imbalance": -0.1}, "imbalance"),
        ({"balancer": 1}, "balancer"),
        ({"truck": "big"}, "truck"),
        ({"steps_per_revolution": 8}, "steps_per_revolution"),
    ],
)
def test_bad_input_names_parameter_value_and_range(kwargs, name):
    arguments = {"axle": "drive", "speed": SPEED, "duration": 10.0, "balancer": False}
    arguments.update(kwargs)
    axle = arguments.pop("axle")
    with pytest.raises(ParameterError) as error:
        qt.simulate(axle, **arguments)
    assert error.value.name == name
    assert "expected" in str(error.value)
    assert repr(error.value.value) in str(error.value)


def test_degradation_message_gives_the_range():
    with pytest.raises(ParameterError, match=r"\[0, 1\)"):
        qt.simulate("drive", speed=SPEED, duration=1.0, balancer=False, damper_degradation=1.5)


def test_diverging_solver_raises_with_where_it_failed():
    """A damper 1000x too stiff for the step: RK4 blows up or its ledger stops closing even
    with 64 times the steps; an error that says when, not NaN or work that does not add up."""
    stiff = qt.load_quarter_truck(damper=load_damper_curve(scale=1000.0))
    with pytest.raises(
        RuntimeError,
        match=r"(diverged at t = .* state|ledger does not close .* at t = ).*"
        r"refined 6 times \(from 128 to 8192 steps per revolution\)",
    ):
        qt.simulate("drive", speed=SPEED, duration=10.0, balancer=False, truck=stiff)


def test_a_step_too_long_for_the_damper_is_refined_until_the_ledger_closes():
    """At 20 mph with the damper curve x4 the fixed 128 steps per revolution are longer
    than the damper's time constant on the unsprung mass: the ledger used to be off by 95 %
    of the input work; the step is now halved until it closes, and the method says so."""
    from chassis_lib.studies.centramatic import truck_variant

    stiff = truck_variant(TRUCK, damper_scale=4.0)
    result = qt.simulate(
        "drive", speed=20 * MILE / 3600, duration=600.0, balancer=False, truck=stiff
    )
    assert abs(result.ledger.relative_residual) < 1e-8
    assert "512 steps per revolution (refined from 128" in result.method
    assert result.time_step == pytest.approx(2 * math.pi / result.omega / 512)
    # the records keep the requested sample times
    nominal = qt.simulate("drive", speed=20 * MILE / 3600, duration=600.0, balancer=False)
    np.testing.assert_allclose(result.series.index, nominal.series.index, rtol=1e-12)
    # at low speed the plain truck needs it too, and its ledger closes as well
    slow = qt.simulate("drive", speed=1.0, duration=10.0, balancer=False, damper_degradation=0.0)
    assert abs(slow.ledger.relative_residual) < 1e-4
    assert "refined from 128" in slow.method


def test_gross_vehicle_weight_must_match_the_axle_loads():
    heavy = dataclasses.replace(TRUCK.steer, axle_load=TRUCK.steer.axle_load * 2)
    with pytest.raises(ParameterError, match="gross_vehicle_weight"):
        dataclasses.replace(TRUCK, steer=heavy)


def test_spring_is_compressed_4_in_at_rest():
    end = TRUCK.drive
    k = spring_rate(end.sprung_mass, TRUCK.full_load_compression)
    assert end.sprung_mass * 9.80665 / k == pytest.approx(4 * INCH)


def test_shorter_than_one_revolution_and_record_limits():
    tiny = qt.simulate("drive", speed=SPEED, duration=0.05, balancer=False)
    assert tiny.extrapolated_revolutions == 0
    assert tiny.series.index[-1] == pytest.approx(0.05)
    assert abs(tiny.ledger.relative_residual) < 1e-8
    with pytest.raises(ParameterError, match="record_time"):
        qt.simulate("drive", speed=SPEED, duration=10.0, balancer=False, record_time=1e5)
    with pytest.raises(ParameterError) as error:
        qt.simulate("steer", speed=300.0, duration=1.0, balancer=False)
    assert error.value.name == "speed"
    assert error.value.value == 300.0


# --- No garbage, interruptible, visible (issue 13) ---------------------------------------


@pytest.mark.parametrize(
    ("kwargs", "name", "allowed"),
    [
        # garbage out before: 0 J of input work for a positive duration
        ({"duration": 1e20}, "duration", r"\(0, 1e\+08\] s"),
        ({"duration": 1e300}, "duration", r"\(0, 1e\+08\] s"),
        ({"duration": math.inf}, "duration", "finite"),
        # -8.6e10 J of input work
        ({"imbalance": 1e300}, "imbalance", r"\[0, 9\.01\d*\] kg"),
        ({"imbalance": 20.0}, "imbalance", r"\[0, 9\.01\d*\] kg"),
        # NaN / inf
        ({"record_time": 0.0}, "record_time", r"\(0, 1e\+08\] s"),
        ({"speed": 1e3}, "speed", r"\(0, 100\] m/s"),
        ({"speed": math.nan}, "speed", "finite"),
        ({"phase": 1e300}, "phase", r"\[-1000, 1000\] rad"),
        ({"steps_per_revolution": 2**30}, "steps_per_revolution", r"\[16, 1048576\]"),
        # booleans are booleans, numbers are numbers
        ({"speed": "25.7"}, "speed", "real number"),
        ({"balancer": "no"}, "balancer", "True or False"),
        ({"extrapolate": "no"}, "extrapolate", "True or False"),
        ({"progress": "no"}, "progress", "True or False"),
        ({"imbalance": True}, "imbalance", "real number"),
    ],
)
def test_inputs_outside_the_model_range_are_named(kwargs, name, allowed):
    arguments = {"speed": SPEED, "duration": 10.0, "balancer": False, **kwargs}
    with pytest.raises(ParameterError, match=allowed) as error:
        qt.simulate("drive", **arguments)
    assert error.value.name == name


def test_numpy_numbers_and_booleans_are_accepted():
    plain = qt.simulate("drive", speed=SPEED, duration=5.0, balancer=False)
    numpy = qt.simulate(
        "drive", speed=np.float64(SPEED), duration=np.int64(5), balancer=np.bool_(False)
    )
    assert numpy.input_work == plain.input_work


def test_the_largest_imbalance_still_closes_its_ledger():
    """At the bound (10 % of the unsprung mass) the tyre lifts off every revolution; the
    ledger still closes (to the documented 1e-4)."""
    heavy = qt.MAX_IMBALANCE_SHARE * TRUCK.drive.unsprung_mass
    result = qt.simulate("drive", speed=SPEED, duration=60.0, balancer=False, imbalance=heavy)
    assert result.min_tire_force == 0.0 or result.min_tire_force > 0.0
    assert abs(result.ledger.relative_residual) < 1e-4


def test_chunks_do_not_change_a_bit():
    """The compiled loop gives the same state however it is cut into chunks."""
    from chassis_lib.vehicles import _quarter_truck_kernel as qk

    whole = qt.simulate("drive", speed=SPEED, duration=30.0, balancer=False, extrapolate=False)
    end = TRUCK.drive
    centred, eccentric, _load, deflection, _radius = qt._static_state(
        TRUCK, end, False, TRUCK.imbalance
    )
    model = qk.QuarterTruckModel(
        end.sprung_mass, centred, eccentric, TRUCK.tire.radius,
        spring_rate(end.sprung_mass, TRUCK.full_load_compression), TRUCK.full_load_compression,
        TRUCK.tire.vertical_stiffness, TRUCK.tire.vertical_damping, deflection, TRUCK.tire.radius,
        TRUCK.tire.rolling_resistance, TRUCK.tire.threshold_speed, whole.omega, 0.0, 9.80665,
        TRUCK.tire.nominal_load, TRUCK.tire.cr1, TRUCK.tire.cr2, TRUCK.tire.cr3,
        (1.0 - 0.3) * end.damper_factor, 0.0,
    )  # fmt: skip
    tables = (TRUCK.tire.fx_coefficients, TRUCK.damper.velocities, TRUCK.damper.coefficients)
    period = 2.0 * math.pi / whole.omega
    revolutions = math.floor(30.0 / period)
    total = revolutions * 128
    record_steps = math.floor(5.0 / (period / 128)) + 1
    results = []
    for cuts in (
        [0, total],
        [0, 1, 7, 128, 129, 5000, total],
        [*list(range(0, total, 997)), total],
    ):
        loop = qk.new_state(np.array([SPEED, 0.0, 0.0, 0.0, 0.0]), record_steps, 1)
        for start, stop in itertools.pairwise(cuts):
            qk.advance(loop, model, *tables, 128, revolutions, False, 1e-10, 1e-12, 3, 1,
                       record_steps, start, stop)  # fmt: skip
        qk.finish(loop, model, *tables, 128, revolutions, 30.0, 1, record_steps)
        results.append(loop)
    for loop in results[1:]:
        assert loop.y.tobytes() == results[0].y.tobytes()
        assert loop.records.tobytes() == results[0].records.tobytes()
    assert float(results[0].y[5]) == whole.input_work  # the same as simulate's


def test_a_long_run_shows_progress_unless_told_not_to(monkeypatch, capsys):
    import chassis_lib.progress

    monkeypatch.setattr(chassis_lib.progress, "PROGRESS_AFTER_SECONDS", 0.0)
    monkeypatch.delenv(chassis_lib.progress.PROGRESS_ENVIRONMENT, raising=False)
    qt.simulate("drive", speed=SPEED, duration=20.0, balancer=False, extrapolate=False)
    assert "quarter truck drive" in capsys.readouterr().err
    qt.simulate(
        "drive", speed=SPEED, duration=20.0, balancer=False, extrapolate=False, progress=False
    )
    assert capsys.readouterr().err == ""


def test_sigint_stops_a_long_run_within_two_seconds():
    """Ctrl-C during a 28-hour stepped run (about 2 minutes of computing): the run stops
    between two chunks and says how far it got."""
    returncode, output = interrupt_after_start(
        """
        import sys
        from chassis_lib.progress import SimulationInterrupted
        from chassis_lib.vehicles import quarter_truck as qt
        qt.simulate("drive", speed=25.7, duration=1.0, balancer=False)  # load the compiled code
        print("started", flush=True)
        try:
            qt.simulate("drive", speed=25.7, duration=1e5, balancer=False, extrapolate=False,
                        progress=False)
        except SimulationInterrupted as error:
            print("interrupted", error.steps_done, error.total_steps, flush=True)
            sys.exit(3)
        """
    )
    assert returncode == 3
    words = output.split()
    assert words[0] == "interrupted"
    assert 0 < int(words[1]) < int(words[2])


FINITE_OR_NOT = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(min_value=-10.0, max_value=100.0),
)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    axle=st.sampled_from(qt.AXLES),
    balancer=st.booleans(),
    speed=st.one_of(FINITE_OR_NOT, st.floats(min_value=1.0, max_value=100.0)),
    duration=st.one_of(FINITE_OR_NOT, st.floats(min_value=0.01, max_value=20.0)),
    imbalance=st.one_of(FINITE_OR_NOT, st.floats(min_value=0.0, max_value=9.0)),
    degradation=st.one_of(FINITE_OR_NOT, st.floats(min_value=0.0, max_value=0.99)),
    phase=st.one_of(FINITE_OR_NOT, st.floats(min_value=-7.0, max_value=7.0)),
    record_time=st.one_of(FINITE_OR_NOT, st.floats(min_value=0.01, max_value=2.0)),
)
def test_hypothesis_simulate_gives_a_named_error_or_a_closed_ledger(
    axle, balancer, speed, duration, imbalance, degradation, phase, record_time
):
    """Random finite and non-finite inputs: a ParameterError naming the input, a
    RuntimeError saying where the run diverged, or a finite result whose ledger closes and
    whose dissipation channels are not negative (second law)."""
    names = ("speed", "duration", "imbalance", "damper_degradation", "phase", "record_time")
    if duration > 20.0 and duration <= qt.MAX_DURATION:
        duration = 20.0  # keep the examples short; the long ones are tested above
    try:
        result = qt.simulate(
            axle, speed=speed, duration=duration, balancer=balancer, imbalance=imbalance,
            damper_degradation=degradation, phase=phase, record_time=record_time,
            progress=False,
        )  # fmt: skip
    except ParameterError as error:
        outcome = ("named", error.name)
    except RuntimeError as error:
        outcome = ("diverged", str(error))
    else:
        outcome = ("result", result)
    kind, value = outcome
    if kind == "named":
        assert value in names
    elif kind == "diverged":
        assert "diverged at t =" in value
    else:
        assert math.isfinite(value.input_work)
        assert value.input_work > 0.0
        assert all(math.isfinite(w) for w in value.ledger.energy.to_numpy())
        assert abs(value.ledger.relative_residual) < 1e-4
        for channel in CHANNELS[:5]:
            assert value.ledger.energy[channel] >= -1e-9 * value.input_work, channel
