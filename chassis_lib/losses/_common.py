"""Shared pieces of the tum2016 loss sub-models: ledger channels and the data loader."""

from __future__ import annotations

from pathlib import Path

from chassis_lib.params import ParameterTable, build, read_section
from chassis_lib.paths import data_dir

__all__ = ["CHANNELS", "DATA_FOLDER", "channel_index", "load_parameters", "read_tum2016_section"]

#: Ledger channels of the loss sub-models (names of :data:`chassis_lib.ledger.REGISTRY`), in
#: the order of a compiled vehicle loop's loss vector (tum2016 Section 3.2; Fig. 12 groups
#: them as tyre rolling resistance, tyre slip, brake caliper drag, wheel bearings, dampers,
#: power steering, drive shafts).
CHANNELS = (
    "tire_lateral_slip",
    "tire_longitudinal_slip",
    "rolling_resistance",
    "tire_camber",
    "tire_toe",
    "dampers",
    "bearings",
    "drive_shafts",
    "brake_drag",
    "power_steering",
)

#: Folder of the tum2016 parameter files, relative to ``data/``.
DATA_FOLDER = Path("tum2016")


def channel_index(channel: str) -> int:
    """Position of ``channel`` in :data:`CHANNELS` (for a compiled loop's loss vector)."""
    return CHANNELS.index(channel)


def read_tum2016_section(
    name: str, section: str = "values", path: Path | None = None
) -> ParameterTable:
    """Read and validate ``[section]`` of ``data/tum2016/<name>`` (or of ``path``)."""
    return read_section(path if path is not None else data_dir() / DATA_FOLDER / name, section)


def load_parameters(cls: type, name: str, path: Path | None = None, **overrides: float):
    """Build the frozen parameter set ``cls`` from ``data/tum2016/<name>``.

    ``overrides`` replace file values (SI) for sensitivity cases; the result is validated
    by the dataclass, so an out-of-range override raises a ``ParameterError``.
    """
    table = read_tum2016_section(name, path=path)
    values = {**table.si_values(), **overrides}
    return build(cls, values, f"{name}:[values]", table=table)
