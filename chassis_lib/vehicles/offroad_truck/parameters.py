"""The off-road truck's parameters: stefanow2025 Table 1 (``data/stefanow2025/truck.toml``)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from chassis_lib.params import (
    ParameterTable,
    bounded,
    build,
    read_section,
    validate_fields,
)
from chassis_lib.paths import data_dir

__all__ = ["TRUCK_FILE", "TruckParameters", "load_truck"]

#: Path of stefanow2025 Table 1 relative to ``data/``.
TRUCK_FILE = Path("stefanow2025") / "truck.toml"


@dataclass(frozen=True)
class TruckParameters:
    """Default simulation parameters of stefanow2025 Table 1 (SI units).

    Attributes
    ----------
    vehicle_speed : float
        Set speed V [m/s].
    final_drive_ratio : float
        Reduction ratio i_f of the gears in the wheels [-].
    wheel_radius : float
        Rigid wheel radius r [m].
    time_step : float
        Fixed integration step t_s [s].
    simulation_time : float
        Simulated time t_0 [s].
    front_axle_inertia, rear_axle_inertia : float
        Reduced moments of inertia J_f, J_r of the axles [kg m^2].
    wheel_width : float
        Wheel width w [m].
    drawbar_pull : float
        Drawbar pull (external resistance) R_D [N].
    differential_friction : float
        Open-mode friction coefficient mu_d of the differential [-], in [0, 1).
    vehicle_weight : float
        Vehicle weight Q [N].
    torque_bias : float
        Share beta_tb of the torque sent to the rear axle [-], in [0, 1].
    load_ratio : float
        Share beta_lr of the weight on the rear axle [-], in [0, 1].
    table : ParameterTable
        The entries the set was loaded from, with their sources (not compared).
    """

    vehicle_speed: float = bounded(0.0, low_open=True, unit="m/s")
    final_drive_ratio: float = bounded(0.0, low_open=True)
    wheel_radius: float = bounded(0.0, low_open=True, unit="m")
    time_step: float = bounded(0.0, low_open=True, unit="s")
    simulation_time: float = bounded(0.0, low_open=True, unit="s")
    front_axle_inertia: float = bounded(0.0, low_open=True, unit="kg*m^2")
    rear_axle_inertia: float = bounded(0.0, low_open=True, unit="kg*m^2")
    wheel_width: float = bounded(0.0, low_open=True, unit="m")
    drawbar_pull: float = bounded(0.0, unit="N")
    differential_friction: float = bounded(0.0, 1.0, high_open=True)
    vehicle_weight: float = bounded(0.0, low_open=True, unit="N")
    torque_bias: float = bounded(0.0, 1.0)
    load_ratio: float = bounded(0.0, 1.0)
    table: ParameterTable | None = field(default=None, compare=False, repr=False)

    def __post_init__(self) -> None:
        validate_fields(self, "truck.")


def load_truck(path: Path | None = None) -> TruckParameters:
    """Load the truck's parameters (stefanow2025 Table 1 unless ``path`` is given).

    Parameters
    ----------
    path : pathlib.Path, optional
        A TOML file in the format of ``data/stefanow2025/truck.toml``.

    Raises
    ------
    ParameterError
        Naming the entry at fault if the file is malformed or a value out of range.
    """
    file = path if path is not None else data_dir() / TRUCK_FILE
    table = read_section(file)
    origin = f"{file.name}:[values]"
    return build(TruckParameters, table.si_values(), origin, table=table)
