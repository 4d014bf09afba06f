"""Old import paths and old names, kept working for one release with a warning.

The studies and the figures left the model layer (issue 15): the sweeps, tables and
comparisons the notebooks call are in :mod:`chassis_lib.studies`, the plots and
explorers in :mod:`chassis_lib.viz`. A script that still imports an old path keeps
working: importing the old module, or a name from it, gives a :class:`DeprecationWarning`
naming the new path, and the name is the same object as at the new path.

The old files are gone (so that git follows each move); :class:`MovedModuleFinder`, put
on ``sys.meta_path`` when :mod:`chassis_lib` is imported, makes each old module on demand
from :data:`MOVED`. Remove an entry, and this module with the last one, in the release
after.

Names that were renamed within their module (one name for one thing, issue 15: two
``load_truck``, two ``load_damper``, two ``magic_formula``, ``load_tire`` beside
``load_tyre``, ...) are in :data:`RENAMED`; such a module ends with
``__getattr__ = renamed_attribute(__name__)``, so that the old name gives a
:class:`DeprecationWarning` naming the new one and returns the same object.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys
import types
import warnings

__all__ = ["MOVED", "RENAMED", "MovedModuleFinder", "install", "new_path", "renamed_attribute"]

_TUM2016 = "chassis_lib.studies.tum2016"
_TUM2016_VIZ = "chassis_lib.viz.tum2016"
_CENTRAMATIC = "chassis_lib.studies.centramatic"
_CENTRAMATIC_VIZ = "chassis_lib.viz.centramatic"
_STEFANOW2025 = "chassis_lib.studies.stefanow2025"
_STEFANOW2025_VIZ = "chassis_lib.viz.stefanow2025"

#: Old module -> {new module: the public names of the old module that live there}.
MOVED: dict[str, dict[str, tuple[str, ...]]] = {
    "chassis_lib.vehicles.two_track_studies": {
        _TUM2016: (
            "BRAKE_MODELS",
            "DISTRIBUTION_GROUPS",
            "DRIVING_STYLES",
            "POTENTIALS",
            "POTENTIALS_FILE",
            "CircularTest",
            "DriveSummary",
            "StepSteerTest",
            "constant_radius_test",
            "drive_case",
            "drive_summary",
            "equal_thirds",
            "load_potentials",
            "loss_distribution",
            "potential_effects",
            "potential_variants",
            "step_steer_test",
            "summarise",
            "vehicle_variant",
            "with_levers",
        ),
    },
    "chassis_lib.vehicles.two_track_views": {
        _TUM2016: (
            "EXPLORER_LEVERS",
            "EXPLORER_SURFACE_FILE",
            "GAP_STEPS",
            "SHARE_KEYS",
            "build_explorer_surface",
            "fig12_numbers",
            "gap_case_drive",
            "gap_step_drive",
            "lever_drive",
            "load_explorer_surface",
            "predict_losses",
            "step_numbers",
            "stiffness_for_share",
            "waterfall_frame",
        ),
        _TUM2016_VIZ: (
            "BASE_FIT",
            "INVISIBLE_SHARE",
            "LossDistributionArtists",
            "StackedBars",
            "loss_explorer",
            "plot_loss_distribution",
            "plot_waterfall",
            "stacked_bars",
        ),
    },
    "chassis_lib.vehicles.quarter_truck_views": {
        _CENTRAMATIC: (
            "SWEEP_PARAMETERS",
            "ledger_table",
            "linear_limit_check",
            "linear_power_curve",
            "linear_quarter_car",
            "rolling_radius_readings",
            "savings_sweep",
            "static_rolling_radius",
            "truck_variant",
            "wheel_end_comparison",
        ),
        _CENTRAMATIC_VIZ: (
            "DV_MIN_SPAN",
            "WheelEndArtists",
            "plot_wheel_end_comparison",
            "quarter_truck_explorer",
        ),
    },
    "chassis_lib.fleet": {
        "chassis_lib.studies.centramatic_fleet": (
            "ECONOMICS_FILE",
            "FleetEconomics",
            "FleetEconomicsParameters",
            "fleet_economics",
            "load_economics_parameters",
            "load_stated_figures",
            "summary_check",
            "summary_implied_inputs",
        ),
    },
    "chassis_lib.sensitivity": {
        _STEFANOW2025: (
            "SOIL_PARAMETERS",
            "WHEEL_PARAMETERS",
            "SensitivityCase",
            "one_at_a_time",
            "sensitivity_case",
        ),
    },
    "chassis_lib.explorer": {
        _STEFANOW2025: ("torque_bias_curves",),
        _STEFANOW2025_VIZ: (
            "COARSE_STRIDE",
            "EFFICIENCIES",
            "SLIPS",
            "Y_FIT",
            "TorqueBiasArtists",
            "plot_torque_bias_curves",
            "truck_explorer",
        ),
        "chassis_lib.viz.explorer": ("image_explorer",),
    },
    "chassis_lib.plotting": {
        "chassis_lib.viz.maps": ("efficiency_map", "lock_area"),
    },
}


#: Module -> {old public name: its new name in the same module}.
RENAMED: dict[str, dict[str, str]] = {
    "chassis_lib.losses.tire_losses": {"tire_losses": "tyre_losses"},
    "chassis_lib.suspension": {
        # the truck's tabulated damper curve, apart from the Visio.M damper of losses.damper
        "load_damper": "load_damper_curve",
        "damper_force": "damper_curve_force",
        "damper_force_core": "damper_curve_force_core",
    },
    "chassis_lib.tire.simple_pacejka": {
        # the library spells it tyre; the Magic Formula 6.1 has load_tyre and TyreForces
        "SimplePacejkaTire": "SimplePacejkaTyre",
        "TIRE_FILE": "TYRE_FILE",
        "TireForces": "SimplePacejkaForces",
        "tire_forces": "tyre_forces",
        "load_tire": "load_simple_pacejka_tyre",
        # the bare sine-arctan curve, apart from tire.magic_formula.magic_formula (MF 6.1)
        "magic_formula": "magic_formula_curve",
        # the numpy form of rolling_radius_core, apart from the MF's compiled core
        "effective_rolling_radius": "rolling_radius",
    },
    "chassis_lib.vehicles.quarter_truck": {
        # apart from offroad_truck.load_truck (stefanow2025)
        "load_truck": "load_quarter_truck",
    },
}


def renamed_attribute(module: str):
    """The module-level ``__getattr__`` of ``module``: its old names (:data:`RENAMED`)
    resolve to the new ones, each with a :class:`DeprecationWarning`."""
    renames = RENAMED[module]

    def __getattr__(name: str):
        if name not in renames:
            raise AttributeError(f"module {module!r} has no attribute {name!r}")
        new = renames[name]
        warnings.warn(
            f"{module}.{name} is deprecated and will be removed in the next release: "
            f"use {module}.{new}",
            DeprecationWarning,
            stacklevel=2,
        )
        return getattr(sys.modules[module], new)

    return __getattr__


def new_path(old_module: str, name: str) -> str:
    """The module ``name`` of ``old_module`` lives in now.

    Raises
    ------
    AttributeError
        If ``old_module`` did not move or ``name`` was not one of its public names.
    """
    for module, names in MOVED.get(old_module, {}).items():
        if name in names:
            return module
    raise AttributeError(f"module {old_module!r} has no attribute {name!r}")


def _targets(old_module: str) -> str:
    return " and ".join(MOVED[old_module])


def _moved_module(old_module: str) -> types.ModuleType:
    """The stand-in for ``old_module``: its names resolve lazily, each with a warning."""
    module = types.ModuleType(old_module, f"Moved to {_targets(old_module)} (deprecated path).")
    names = sorted(n for group in MOVED[old_module].values() for n in group)

    def __getattr__(name: str):
        if name == "__all__":
            return names
        target = new_path(old_module, name)
        warnings.warn(
            f"{old_module}.{name} is deprecated: import it from {target}",
            DeprecationWarning,
            stacklevel=2,
        )
        return getattr(importlib.import_module(target), name)

    def __dir__() -> list[str]:
        return names

    module.__getattr__ = __getattr__
    module.__dir__ = __dir__
    return module


class _MovedModuleLoader(importlib.abc.Loader):
    def create_module(self, spec: importlib.machinery.ModuleSpec) -> types.ModuleType:
        return _moved_module(spec.name)

    def exec_module(self, module: types.ModuleType) -> None:
        # stacklevel 2 is the import statement: the import system's own frames are skipped
        warnings.warn(
            f"{module.__name__} is deprecated: it moved to {_targets(module.__name__)}",
            DeprecationWarning,
            stacklevel=2,
        )


class MovedModuleFinder(importlib.abc.MetaPathFinder):
    """Finds the old modules of :data:`MOVED` (after every other finder found nothing)."""

    def find_spec(self, fullname: str, path=None, target=None):
        if fullname not in MOVED:
            return None
        return importlib.machinery.ModuleSpec(fullname, _MovedModuleLoader())


def install() -> None:
    """Put a :class:`MovedModuleFinder` at the end of ``sys.meta_path`` (once)."""
    if not any(isinstance(finder, MovedModuleFinder) for finder in sys.meta_path):
        sys.meta_path.append(MovedModuleFinder())
