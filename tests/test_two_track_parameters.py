"""tum2016 Table 1: the Visio.M parameter set of the two-track model."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import pytest

from chassis_lib.units import STANDARD_GRAVITY
from chassis_lib.validation import ParameterError
from chassis_lib.vehicles.two_track import load_main_parameters

# tum2016 Table 1, as printed (SI after the unit conversion of kN/m).
TABLE_1 = {
    "mass": 753.5,
    "yaw_inertia": 717.0,
    "cog_to_front_axle": 1.182,
    "cog_height": 0.462,
    "wheelbase": 2.100,
    "track_front": 1.367,
    "track_rear": 1.426,
    "spring_rate_front": 6229.0,
    "spring_rate_rear": 11951.0,
    "anti_roll_bar_rate_front": 30_000.0,
    "drag_coefficient": 0.24,
    "frontal_area": 1.69,
}


def test_table1_values_as_printed() -> None:
    vehicle = load_main_parameters("visio_m")
    for name, value in TABLE_1.items():
        assert getattr(vehicle, name) == pytest.approx(value, rel=1e-12), name
    assert all(entry.status == "paper" for entry in vehicle.table.entries.values())


def test_static_axle_loads_balance_the_weight_and_the_moment() -> None:
    """Statics: the axle loads carry the weight, and their moment about the centre of
    gravity vanishes."""
    vehicle = load_main_parameters()
    front, rear = vehicle.front_axle_load, vehicle.rear_axle_load
    assert front + rear == pytest.approx(vehicle.mass * STANDARD_GRAVITY, rel=1e-14)
    arm_rear = vehicle.wheelbase - vehicle.cog_to_front_axle
    assert front * vehicle.cog_to_front_axle == pytest.approx(rear * arm_rear, rel=1e-14)
    assert rear > front  # the centre of gravity lies behind the middle of the wheel base


def test_unknown_vehicle_is_named() -> None:
    with pytest.raises(ParameterError, match="'name' = 'golf'"):
        load_main_parameters("golf")


def _write(tmp_path: Path, replace: tuple[str, str]) -> Path:
    text = (Path(__file__).parents[1] / "data/tum2016/visio_m.toml").read_text()
    assert replace[0] in text
    path = tmp_path / "vehicle.toml"
    path.write_text(text.replace(*replace))
    return path


@pytest.mark.parametrize(
    ("replace", "named"),
    [
        (("value = 753.5,", "value = -753.5,"), "vehicle.mass"),
        (("value = 1.182,", "value = 2.5,"), "vehicle.cog_to_front_axle"),
        (('unit = "kN/m"', 'unit = "furlong"'), "unit"),
    ],
)
def test_bad_file_is_rejected_naming_the_entry(
    tmp_path: Path, replace: tuple[str, str], named: str
) -> None:
    with pytest.raises(ParameterError, match=named):
        load_main_parameters(path=_write(tmp_path, replace))


def test_missing_entry_is_named(tmp_path: Path) -> None:
    text = (Path(__file__).parents[1] / "data/tum2016/visio_m.toml").read_text()
    path = tmp_path / "vehicle.toml"
    kept = [line for line in text.splitlines() if not line.startswith("wheelbase")]
    path.write_text("\n".join(kept))
    with pytest.raises(ParameterError, match="wheelbase"):
        load_main_parameters(path=path)


def test_driver_gains_are_data_and_enter_the_packed_loop() -> None:
    """The driver's gains come from [driver] of two_track.toml (assumed), in SI, and are
    what the compiled loop gets (the speed gains per unit mass)."""
    from chassis_lib.vehicles.two_track import _pack, load_driver_gains, load_vehicle

    gains = load_driver_gains()
    assert gains.speed_gain == 1.0
    assert gains.max_steering_wheel_angle == pytest.approx(math.radians(540.0), rel=1e-15)
    assert {e.status for e in gains.table.entries.values()} == {"assumed"}
    vehicle = load_vehicle()
    assert vehicle.driver == gains
    softer = vehicle.with_changes(driver=replace(gains, yaw_rate_gain=0.02))
    for v in (vehicle, softer):
        packed = _pack(v, losses=True, mode=0, dt_in=0.01, n_in=2, road_dx=0.1, road_n=2)
        assert packed.scalars.kp_v == pytest.approx(v.driver.speed_gain * v.mass)
        assert packed.scalars.ki_r == v.driver.yaw_rate_integral_gain
        assert packed.scalars.kp_r == v.driver.yaw_rate_gain


def test_bad_driver_gain_is_named(tmp_path: Path) -> None:
    from chassis_lib.vehicles.two_track import load_driver_gains

    text = (Path(__file__).parents[1] / "data/tum2016/two_track.toml").read_text()
    old = 'value = 0.07, unit = "s"'
    assert old in text
    path = tmp_path / "two_track.toml"
    path.write_text(text.replace(old, 'value = -0.07, unit = "s"'))
    with pytest.raises(ParameterError, match=r"driver\.yaw_rate_gain"):
        load_driver_gains(path)
