"""The 22-DOF two-track model of tum2016 (chassis_lib.vehicles.two_track).

Checks: closed forms (statics of Table 1, aerodynamic drag power), limits and
invariants (rest, straight running, mirror symmetry, the energy ledger closing over
random manoeuvres), step convergence, the compiled cores against their vectorised twins,
and the errors of bad input.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from chassis_lib.losses.driveshaft import articulation_angles, articulation_core
from chassis_lib.road import iso8608_profile, load_cycle
from chassis_lib.road.cycles import DriveCycle
from chassis_lib.units import STANDARD_GRAVITY
from chassis_lib.validation import ParameterError
from chassis_lib.vehicles.two_track import (
    CHASSIS_CHANNELS,
    LOSS_CHANNELS,
    SOURCE_CHANNELS,
    IntegrationError,
    load_vehicle,
    simulate,
    simulate_manoeuvre,
)
from tests.interrupt import interrupt_after_start

VEHICLE = load_vehicle("visio_m")
ROAD_B = iso8608_profile("B", 500.0, 0.05, 3, track_width=1.4)


def _straight(speed: float, duration: float, **kwargs):
    t = np.arange(0.0, duration + 1e-9, 0.01)
    return simulate_manoeuvre(
        VEHICLE, time=t, speed=np.full_like(t, speed), yaw_rate=np.zeros_like(t), **kwargs
    )


def test_at_rest_the_wheel_loads_are_the_statics_of_table_1() -> None:
    result = _straight(0.0, 2.0, record_interval=0.1)
    last = result.series.iloc[-1]
    fz = [last[f"fz_{w}"] for w in ("fl", "fr", "rl", "rr")]
    weight = VEHICLE.mass * STANDARD_GRAVITY
    assert sum(fz) == pytest.approx(weight, rel=1e-5)  # up to the settling heave
    # front axle load m g (l - x_SP) / l; the unsprung masses shift it by < 0.5 %
    assert fz[0] + fz[1] == pytest.approx(VEHICLE.main.front_axle_load, rel=5e-3)
    assert fz[0] == pytest.approx(fz[1], rel=1e-9)
    assert abs(last["u"]) == 0.0
    assert abs(last["pitch"]) < 1e-4


def test_straight_running_is_symmetric_and_the_drag_power_is_the_closed_form() -> None:
    speed = 20.0
    result = _straight(speed, 6.0, record_interval=0.1)
    s = result.series.iloc[20:]
    assert np.allclose(s.fz_fl, s.fz_fr, rtol=2e-3)
    assert np.abs(s.yaw_rate).max() < 1e-3
    assert np.abs(s.u - speed).max() < 0.02
    rows = result.ledger.intervals.iloc[20:]
    drag = 0.5 * VEHICLE.chassis.air_density * VEHICLE.main.drag_area * (s.u**3) * 0.1
    assert rows["aerodynamic_drag"].sum() == pytest.approx(drag.sum(), rel=2e-3)


def test_mirror_symmetry_of_left_and_right_turns() -> None:
    t = np.arange(0.0, 6.0 + 1e-9, 0.01)
    speed = np.full_like(t, 15.0)
    yaw = 0.2 * np.clip((t - 1.0) / 1.0, 0.0, 1.0)
    # after the start-up transient (0.5 s), which is the same for both
    left = simulate_manoeuvre(VEHICLE, time=t, speed=speed, yaw_rate=yaw).series.iloc[50:]
    right = simulate_manoeuvre(VEHICLE, time=t, speed=speed, yaw_rate=-yaw).series.iloc[50:]
    # the vehicle is mirror symmetric; the tyre is not quite (its file has ply-steer and
    # conicity shifts, which push both turns the same way), hence the tolerances
    assert np.allclose(left.yaw_rate, -right.yaw_rate, atol=2e-3)
    assert np.allclose(left.ay, -right.ay, atol=5e-2)
    assert np.allclose(left.fz_fl, right.fz_fr, rtol=1e-2)
    # steady cornering: a_y = u r and the outer wheels carry more
    end = left.iloc[-50:]
    assert np.allclose(end.ay, end.u * end.yaw_rate, rtol=2e-2)
    assert (end.fz_fr > end.fz_fl).all()
    assert (end.fz_rr > end.fz_rl).all()


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    speed=st.floats(3.0, 30.0),
    yaw_rate=st.floats(-0.4, 0.4),
    accel=st.floats(-2.0, 1.5),
    losses=st.booleans(),
)
def test_the_energy_ledger_closes_over_random_manoeuvres(speed, yaw_rate, accel, losses):
    t = np.arange(0.0, 4.0 + 1e-9, 0.01)
    v = np.maximum(speed + accel * np.clip(t - 1.0, 0.0, None), 1.0)
    yaw = np.clip(yaw_rate, -6.0 / speed, 6.0 / speed) * np.clip(t - 0.5, 0.0, 1.0)
    result = simulate_manoeuvre(
        VEHICLE, time=t, speed=v, yaw_rate=yaw, road=ROAD_B, losses=losses, record_interval=0.1
    )
    # first order in the step on a rough road (see the convergence study), 0.1 % at most
    assert abs(result.ledger.relative_residual) < 1e-3
    losses_now = result.ledger.energy[list(LOSS_CHANNELS)]
    # dissipation is dissipation (camber and toe powers are signed, see tire_losses)
    for channel in (
        "rolling_resistance",
        "tire_lateral_slip",
        "dampers",
        "bearings",
        "aerodynamic_drag",
    ):
        assert losses_now[channel] >= -1e-9, channel


def test_losses_off_leaves_only_slip_dampers_aero_and_brakes() -> None:
    result = _straight(15.0, 3.0, road=ROAD_B, losses=False)
    e = result.ledger.energy
    for channel in (
        "rolling_resistance",
        "bearings",
        "drive_shafts",
        "brake_drag",
        "power_steering",
    ):
        assert e[channel] == 0.0, channel
    assert e["dampers"] > 0.0
    assert abs(result.ledger.relative_residual) < 1e-3


def test_the_step_converges() -> None:
    t = np.arange(0.0, 5.0 + 1e-9, 0.01)
    v = 10.0 + t
    yaw = 0.15 * np.sin(0.8 * t)
    runs = [
        simulate_manoeuvre(VEHICLE, time=t, speed=v, yaw_rate=yaw, road=ROAD_B, dt=dt)
        for dt in (2e-3, 1e-3, 5e-4)
    ]
    chassis = [r.ledger.energy[list(CHASSIS_CHANNELS)].sum() for r in runs]
    # first order: halving the step halves the change
    assert abs(chassis[1] - chassis[2]) < 0.6 * abs(chassis[0] - chassis[1]) + 1e-6 * chassis[2]
    assert chassis[1] == pytest.approx(chassis[2], rel=5e-3)


def test_a_drive_cycle_run_closes_its_ledger_and_follows_the_trace() -> None:
    cycle = load_cycle("wltc_class3")
    low = cycle.split("phase")["low"]
    result = simulate(VEHICLE, low, ROAD_B, record_interval=0.5)
    assert abs(result.ledger.relative_residual) < 1e-3
    s = result.series
    assert np.abs(s.u - s.speed_reference).max() < 0.5
    assert result.distance == pytest.approx(low.total_distance, rel=5e-3)
    assert set(result.ledger.energy.index) >= set(SOURCE_CHANNELS + LOSS_CHANNELS)
    assert result.chassis_losses.sum() > 0.0
    assert (s.road_type == "urban").all()


def test_articulation_core_matches_the_vectorised_form() -> None:
    shaft = VEHICLE.drive_shaft
    for travel, steer, camber in ((0.0, 0.0, 0.0), (0.05, 0.1, -0.02), (-0.07, -0.3, 0.03)):
        angles = articulation_angles(shaft, wheel_travel=travel, steer=steer, camber=camber)
        inner, outer = articulation_core(
            shaft.offset_x, shaft.offset_y, shaft.offset_z, 0.0, 0.0, travel, steer, camber
        )
        assert inner == pytest.approx(float(angles.inner), abs=1e-12)
        assert outer == pytest.approx(float(angles.outer), abs=1e-12)


def test_variants_change_what_they_should() -> None:
    base = _straight(20.0, 3.0)
    lighter_drag = _straight(20.0, 3.0).ledger.energy  # same run twice is the same
    assert base.ledger.energy.equals(lighter_drag)
    no_drag = VEHICLE.with_changes(brake_drag=False)
    t = np.arange(0.0, 3.0 + 1e-9, 0.01)
    run = simulate_manoeuvre(no_drag, time=t, speed=np.full_like(t, 20.0), yaw_rate=0 * t)
    assert run.ledger.energy["brake_drag"] == 0.0
    assert base.ledger.energy["brake_drag"] > 0.0
    recup = VEHICLE.with_changes(damper_recuperation=0.77)
    run = simulate_manoeuvre(
        recup, time=t, speed=np.full_like(t, 20.0), yaw_rate=0 * t, road=ROAD_B
    )
    assert run.ledger.energy["damper_recovered"] == pytest.approx(
        0.77 * run.ledger.energy["dampers"]
    )


# --- bad input ------------------------------------------------------------------------------


def test_unknown_vehicle_is_refused() -> None:
    with pytest.raises(ParameterError, match="name"):
        load_vehicle("golf")


@pytest.mark.parametrize("dt", [0.0, -1e-3, 0.06, math.nan])
def test_a_step_outside_the_range_is_refused(dt) -> None:
    with pytest.raises(ParameterError, match="dt"):
        _straight(10.0, 1.0, dt=dt)


@pytest.mark.parametrize(("dt", "match"), [(0.03, "physical range"), (0.016, "ledger")])
def test_an_unstable_step_raises_instead_of_returning_garbage(dt, match) -> None:
    # 0.03 s throws the body over at once; 0.016 s stays in range but makes energy
    t = np.arange(0.0, 3.0 + 1e-9, 0.01)
    with pytest.raises(IntegrationError, match=match):
        simulate_manoeuvre(
            VEHICLE, time=t, speed=np.full_like(t, 2.0), yaw_rate=0.1 + 0 * t, dt=dt,
            record_interval=0.06,
            road=ROAD_B,
        )  # fmt: skip


def test_bad_manoeuvre_inputs_are_refused() -> None:
    t = np.arange(0.0, 1.0, 0.01)
    with pytest.raises(ParameterError, match="speed"):
        simulate_manoeuvre(VEHICLE, time=t, speed=-np.ones_like(t), yaw_rate=0 * t)
    with pytest.raises(ParameterError, match="exactly one"):
        simulate_manoeuvre(VEHICLE, time=t, speed=np.ones_like(t))
    with pytest.raises(ParameterError, match="time"):
        simulate_manoeuvre(VEHICLE, time=t[::-1], speed=np.ones_like(t), yaw_rate=0 * t)


def test_a_cycle_with_negative_speed_or_non_monotonic_time_is_refused() -> None:
    with pytest.raises(ParameterError):
        DriveCycle("bad", [0.0, 1.0, 1.0], [0.0, 1.0, 0.0], [0.0] * 3, ["a"] * 3, ("a",))
    with pytest.raises(ParameterError):
        DriveCycle("bad", [0.0, 1.0, 2.0], [0.0, -1.0, 0.0], [0.0] * 3, ["a"] * 3, ("a",))


def test_simulate_refuses_wrong_types() -> None:
    cycle = load_cycle("wltc_class3")
    with pytest.raises(ParameterError, match="vehicle"):
        simulate(VEHICLE.main, cycle, None)
    with pytest.raises(ParameterError, match="road"):
        simulate(VEHICLE, cycle, "B")
    with pytest.raises(ParameterError, match="road_class"):
        iso8608_profile("J", 100.0, 0.05, 1)


def test_a_road_gradient_stores_m_g_h_and_is_subtracted_from_the_consumption() -> None:
    # a 3 % climb at 10 m/s for 60 s, from and to rest: the road's rise comes from the
    # cycle's grade, enters through the slope of the contact points, and is stored
    time = np.arange(0.0, 81.0)
    speed = np.clip(np.minimum(time, 80.0 - time), 0.0, 10.0)
    cycle = DriveCycle(
        "climb", time, speed, np.full_like(time, 0.03), ["a"] * time.size, ("a",),
        road_type_of_phase={"a": "rural"},
    )  # fmt: skip
    result = simulate(VEHICLE, cycle, None, record_interval=1.0)
    rise = VEHICLE.mass * STANDARD_GRAVITY * float(cycle.elevation[-1])
    assert rise > 1e5
    assert result.elevation_energy == pytest.approx(rise)
    # the stored potential energy is m g times the rise at the distance driven (the
    # vehicle ends 1.6 m short of the trace's 700 m: speed tracking, hold at standstill)
    reached = np.interp(result.distance, cycle.distance, cycle.elevation)
    assert result.ledger.energy["potential"] == pytest.approx(
        VEHICLE.mass * STANDARD_GRAVITY * reached, rel=1e-3
    )
    assert result.distance == pytest.approx(cycle.total_distance, rel=5e-3)
    e = result.ledger.energy
    assert result.consumption == pytest.approx(e["drive"] - rise)
    assert abs(result.ledger.relative_residual) < 1e-3


# --- the powertrain, the regeneration limit (issue 12) -----------------------------------


def test_the_battery_ledger_is_the_outputs_plus_the_powertrain_losses() -> None:
    cycle = load_cycle("wltc_class3").split("phase")["low"]
    result = simulate(VEHICLE, cycle, None, record_interval=1.0, progress=False)
    e = result.ledger.energy
    losses = e["gearbox"] + e["machine"] + e["battery_internal"]
    assert e["battery"] == pytest.approx(e["drive"] + losses, rel=1e-12)
    assert min(e["gearbox"], e["machine"], e["battery_internal"]) > 0.0
    assert result.battery_consumption > result.consumption > 0.0
    assert result.battery_consumption == pytest.approx(e["battery"])
    # every ledger row too (battery = drive + losses per record interval)
    ledger = result.ledger.intervals
    rows = ledger["drive"] + ledger["gearbox"] + ledger["machine"] + ledger["battery_internal"]
    assert np.allclose(ledger["battery"], rows, rtol=1e-10, atol=1e-9)


def test_the_fixed_regeneration_limit_sends_more_to_the_friction_brakes() -> None:
    cycle = load_cycle("wltc_class3").split("phase")["low"]
    limited = simulate(VEHICLE, cycle, None, record_interval=1.0, progress=False)
    fixed = simulate(
        VEHICLE.with_changes(regeneration="fixed"), cycle, None, record_interval=1.0,
        progress=False,
    )  # fmt: skip
    assert fixed.ledger.energy["brakes"] > limited.ledger.energy["brakes"]
    assert fixed.consumption > limited.consumption
    with pytest.raises(ParameterError, match="regeneration"):
        VEHICLE.with_changes(regeneration="none")


def test_booleans_are_booleans_and_a_road_is_a_road() -> None:
    cycle = load_cycle("wltc_class3").split("phase")["low"]
    t = np.arange(0.0, 1.0, 0.01)
    for name in ("losses", "cap_speed", "progress"):
        with pytest.raises(ParameterError, match=name):
            simulate(VEHICLE, cycle, None, **{name: "no"})
    for name in ("losses", "progress"):
        with pytest.raises(ParameterError, match=name):
            simulate_manoeuvre(VEHICLE, time=t, speed=1 + 0 * t, yaw_rate=0 * t, **{name: 1})
    with pytest.raises(ParameterError, match="road"):
        simulate_manoeuvre(VEHICLE, time=t, speed=1 + 0 * t, yaw_rate=0 * t, road=5)
    with pytest.raises(ParameterError, match="vehicle"):
        simulate_manoeuvre("visio_m", time=t, speed=1 + 0 * t, yaw_rate=0 * t)


def test_sigint_stops_a_drive_within_two_seconds() -> None:
    """Ctrl-C (a real SIGINT) during a whole-WLTC drive: the chunked compiled loop returns
    to Python every ~0.25 s, so the run raises SimulationInterrupted at once."""

    returncode, output = interrupt_after_start(
        """
        import sys
        import numpy as np
        from chassis_lib.progress import SimulationInterrupted
        from chassis_lib.road import load_cycle
        from chassis_lib.vehicles.two_track import load_vehicle, simulate, simulate_manoeuvre
        vehicle = load_vehicle()
        t = np.arange(0.0, 0.2, 0.01)
        simulate_manoeuvre(vehicle, time=t, speed=5 + 0 * t, yaw_rate=0 * t)  # compile
        cycle = load_cycle("wltc_class3")
        print("started", flush=True)
        try:
            simulate(vehicle, cycle, None, progress=False)
        except SimulationInterrupted as error:
            print("interrupted", error.steps_done, error.total_steps, flush=True)
            sys.exit(3)
        print("finished", flush=True)
        """,
        timeout=30.0,
    )
    assert returncode == 3
    words = output.split()
    assert words[0] == "interrupted"
    assert 0 < int(words[1]) < int(words[2])


def test_the_ledger_residual_is_the_road_input_and_shrinks_with_the_step() -> None:
    """Where the ledger's residual comes from (issue 12): on a smooth road it is the plain
    first-order integration error (halves with the step, about 1e-7 of the sources); the
    road's vertical input adds a larger part that is not monotone in the step at 1-2 ms
    but vanishes as the step resolves the road input (0.25 ms); the sample spacing of the
    road is not its cause (the same residual order at 5 cm and 1 cm)."""
    t = np.arange(0.0, 20.0 + 1e-9, 0.01)
    yaw = 0.1 * np.clip(t / 3.0, 0.0, 1.0)

    def residual(road, dt):
        run = simulate_manoeuvre(VEHICLE, time=t, speed=15.0 + 0 * t, yaw_rate=yaw, road=road,
                                 dt=dt, record_interval=0.1, progress=False)  # fmt: skip
        return run.ledger.relative_residual

    smooth = [residual(None, dt) for dt in (2e-3, 1e-3)]
    assert abs(smooth[1]) < 1e-6
    assert 1.7 < smooth[0] / smooth[1] < 2.3
    rough = iso8608_profile("B", 400.0, 0.05, 7, track_width=1.4)
    finer = iso8608_profile("B", 400.0, 0.01, 7, track_width=1.4)
    at_1ms = abs(residual(rough, 1e-3))
    assert at_1ms < 1e-4
    assert abs(residual(rough, 2.5e-4)) < max(0.5 * at_1ms, 1e-6)
    assert abs(residual(finer, 1e-3)) > 0.1 * at_1ms  # not the 5 cm grid


def test_read_only_and_writable_inputs_share_one_compiled_loop() -> None:
    """A drive cycle's speeds are a read-only array, a manoeuvre's are the caller's (here
    writable): the loop gets both as the same array type, so numba compiles it once (a
    second signature would cost every new process ~40 CPU s; tools/compile_kernels.py)."""
    from chassis_lib.vehicles import _two_track_kernel as kernel

    time = np.arange(0.0, 21.0)
    speed = np.clip(np.minimum(time, 20.0 - time), 0.0, 5.0)
    cycle = DriveCycle(
        "short", time, speed, np.zeros_like(time), ["a"] * time.size, ("a",),
        road_type_of_phase={"a": "urban"},
    )  # fmt: skip
    simulate(VEHICLE, cycle, None, record_interval=1.0, progress=False)
    _straight(5.0, 1.0)
    assert len(kernel.run.signatures) == 1
