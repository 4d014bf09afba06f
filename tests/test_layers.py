"""The library's layers, and private names that stay private, checked on the source.

The rule
--------
1. **No import goes up.** Every module of :mod:`chassis_lib` belongs to one layer, from
   the bottom: base -> params -> phenomena -> vehicles -> studies -> viz (``data/`` holds
   no code: it is read through params). A module imports only modules of its own layer or
   of a layer below it. The layer of a module is that of the package or top-level module
   it sits in (:data:`LAYER_OF`, defined once here); a module missing from the map fails,
   so that a new one is placed on purpose.
2. **Private names stay in their module.** A name with a leading underscore (not a dunder)
   is used only in the module that defines it: no ``from m import _name``, no
   ``m._name`` on an imported module. A private *module* (``pkg/_common.py``) is private
   to its package: the modules of that package may import it, no other module may.
3. **One exception**: a model module may use the private names of its compiled-kernel
   companions (:data:`KERNEL_COMPANIONS`): the numba kernels of a model live in a module
   of their own only because numba compiles and caches them by module, so the two files
   are one unit (e.g. ``vehicles/offroad_truck/simulation.py`` and
   ``vehicles/_truck_kernel.py``).

Imports anywhere in a module count, inside functions too (``ast.walk``). Only
``chassis_lib`` is checked: the tests may look inside a module they test.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from chassis_lib.paths import REPOSITORY_ROOT

PACKAGE = REPOSITORY_ROOT / "chassis_lib"

#: The layers, from the bottom.
LAYERS = ("base", "params", "phenomena", "vehicles", "studies", "viz")

#: Package or top-level module of chassis_lib -> its layer.
LAYER_OF = {
    "chassis_lib": "base",  # the package itself: its __init__
    "chassis_lib.cluster": "base",
    "chassis_lib.deprecation": "base",
    "chassis_lib.ledger": "base",
    "chassis_lib.paths": "base",
    "chassis_lib.progress": "base",
    "chassis_lib.sweep": "base",
    "chassis_lib.units": "base",
    "chassis_lib.validation": "base",
    "chassis_lib.params": "params",
    "chassis_lib.published": "params",
    "chassis_lib.differential": "phenomena",
    "chassis_lib.losses": "phenomena",
    "chassis_lib.road": "phenomena",
    "chassis_lib.soil": "phenomena",
    "chassis_lib.suspension": "phenomena",
    "chassis_lib.tire": "phenomena",
    "chassis_lib.vehicles": "vehicles",
    "chassis_lib.notebook": "studies",
    "chassis_lib.notebook_parameters": "studies",
    "chassis_lib.scorecard": "studies",
    "chassis_lib.studies": "studies",
    "chassis_lib.viz": "viz",
}

#: Model module -> the compiled-kernel modules whose private names it may use.
KERNEL_COMPANIONS = {
    "chassis_lib.vehicles.offroad_truck.case": ("chassis_lib.vehicles._truck_steady",),
    "chassis_lib.vehicles.offroad_truck.steady": ("chassis_lib.vehicles._truck_steady",),
    "chassis_lib.vehicles.offroad_truck.simulation": (
        "chassis_lib.vehicles._truck_kernel",
        "chassis_lib.vehicles._truck_steady",
    ),
    "chassis_lib.vehicles.quarter_truck": ("chassis_lib.vehicles._quarter_truck_kernel",),
    "chassis_lib.vehicles.two_track": ("chassis_lib.vehicles._two_track_kernel",),
}


def _module_name(path: Path) -> str:
    parts = path.relative_to(REPOSITORY_ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {
    _module_name(path): path
    for path in sorted(PACKAGE.rglob("*.py"))
    if "__pycache__" not in path.parts
}


def _is_package(module: str) -> bool:
    return MODULES.get(module, Path()).name == "__init__.py"


def _package_of(module: str) -> str:
    """The package a module sits in (a package's own ``__init__`` sits in itself)."""
    return module if _is_package(module) else module.rpartition(".")[0]


def layer(module: str) -> str:
    """The layer of a chassis_lib module (:data:`LAYER_OF` of its top-level entry)."""
    parts = module.split(".")
    key = ".".join(parts[:2])
    if key not in LAYER_OF:
        raise KeyError(f"{module} is in no layer: add {key} to LAYER_OF in {__file__}")
    return LAYER_OF[key]


def _private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _absolute(module: str, node: ast.ImportFrom) -> str:
    if not node.level:
        return node.module or ""
    base = _package_of(module).split(".")
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


class Use:
    """One use of another chassis_lib module: an import, or an attribute of a module."""

    def __init__(self, target: str, name: str | None, line: int, imported: bool = True) -> None:
        self.target = target  # the module imported or used
        self.name = name  # the name taken from it (None: the module itself)
        self.line = line
        self.imported = imported  # an import statement, not an attribute of a module


def uses(module: str) -> list[Use]:
    """Every import of a chassis_lib module in ``module``, and every attribute taken
    from a module it imported (``kernel._x``)."""
    tree = ast.parse(MODULES[module].read_text(), filename=str(MODULES[module]))
    found: list[Use] = []
    aliases: dict[str, str] = {}  # local name -> the chassis_lib module it is bound to
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "chassis_lib":
                    found.append(Use(alias.name, None, node.lineno))
                    if alias.asname:
                        aliases[alias.asname] = alias.name
                    else:
                        aliases[alias.name.split(".")[0]] = "chassis_lib"
        elif isinstance(node, ast.ImportFrom):
            source = _absolute(module, node)
            if source.split(".")[0] != "chassis_lib":
                continue
            for alias in node.names:
                submodule = f"{source}.{alias.name}"
                if submodule in MODULES:  # `from package import module`
                    found.append(Use(submodule, None, node.lineno))
                    aliases[alias.asname or alias.name] = submodule
                else:
                    found.append(Use(source, alias.name, node.lineno))
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute):
            owner = _resolve(node.value, aliases)
            if owner is not None and f"{owner}.{node.attr}" not in MODULES:
                found.append(Use(owner, node.attr, node.lineno, imported=False))
    return found


def _resolve(expression: ast.expr, aliases: dict[str, str]) -> str | None:
    """The chassis_lib module an expression names (``wk``, ``chassis_lib.soil``), if any."""
    if isinstance(expression, ast.Name):
        return aliases.get(expression.id)
    if isinstance(expression, ast.Attribute):
        owner = _resolve(expression.value, aliases)
        if owner is not None and f"{owner}.{expression.attr}" in MODULES:
            return f"{owner}.{expression.attr}"
    return None


def layer_violations(module: str) -> list[str]:
    """The imports of ``module`` that go to a higher layer."""
    own = LAYERS.index(layer(module))
    upward = {
        (use.line, use.target)
        for use in uses(module)
        if use.imported and LAYERS.index(layer(use.target)) > own
    }
    return [
        f"{module}:{line} imports {target} ({layer(target)} is above {layer(module)})"
        for line, target in sorted(upward)
    ]


def _private_owner(target: str) -> str | None:
    """The package a private module in ``target``'s path is private to (None: none is)."""
    parts = target.split(".")
    for k, part in enumerate(parts):
        if _private(part):
            return ".".join(parts[:k])
    return None


def private_violations(module: str) -> list[str]:
    """The private names ``module`` takes from other modules (rules 2 and 3)."""
    companions = KERNEL_COMPANIONS.get(module, ())
    problems = []
    for use in uses(module):
        if use.target in companions:
            continue
        owner = _private_owner(use.target)
        outside = owner is not None and not (module == owner or module.startswith(owner + "."))
        if use.imported and outside:
            problems.append(f"{module}:{use.line} uses {use.target}, private to {owner}")
        if use.name is not None and _private(use.name) and use.target != module:
            problems.append(f"{module}:{use.line} uses {use.target}.{use.name}")
    return problems


def test_every_module_is_in_a_layer_and_every_entry_exists() -> None:
    for module in MODULES:
        assert layer(module) in LAYERS
    for entry in LAYER_OF:
        assert entry in MODULES, f"{entry} of LAYER_OF is no module"
    for model, kernels in KERNEL_COMPANIONS.items():
        assert all(m in MODULES for m in (model, *kernels)), model


@pytest.mark.parametrize("module", sorted(MODULES))
def test_no_module_imports_a_higher_layer(module: str) -> None:
    assert layer_violations(module) == []


@pytest.mark.parametrize("module", sorted(MODULES))
def test_no_module_uses_a_private_name_of_another(module: str) -> None:
    assert private_violations(module) == []


def test_the_checks_catch_what_they_are_for(monkeypatch: pytest.MonkeyPatch, tmp_path) -> None:
    """A model module importing a study, a private function of another module, a private
    module of another package, or a private name of a module through its alias, fails;
    a package's own private module and a model's kernel companion pass."""
    source = tmp_path / "probe.py"
    source.write_text(
        "from chassis_lib.studies.tum2016 import drive_summary\n"
        "from chassis_lib.validation import _hidden\n"
        "from chassis_lib.losses._common import load_parameters\n"
        "from chassis_lib.vehicles import _truck_kernel as tk\n"
        "from chassis_lib.soil import wheel as w\n"
        "\n"
        "def f():\n"
        "    import chassis_lib.viz.maps\n"
        "    return w._named_soil, tk._private\n"
    )
    monkeypatch.setitem(MODULES, "chassis_lib.vehicles.probe", source)
    assert [p.split(" imports ")[1] for p in layer_violations("chassis_lib.vehicles.probe")] == [
        "chassis_lib.studies.tum2016 (studies is above vehicles)",
        "chassis_lib.viz.maps (viz is above vehicles)",
    ]
    problems = [p.split(" uses ")[1] for p in private_violations("chassis_lib.vehicles.probe")]
    assert sorted(problems) == [
        "chassis_lib.losses._common, private to chassis_lib.losses",
        "chassis_lib.soil.wheel._named_soil",
        "chassis_lib.validation._hidden",
        "chassis_lib.vehicles._truck_kernel._private",
    ]
    monkeypatch.setitem(MODULES, "chassis_lib.vehicles.offroad_truck.simulation", source)
    problems = private_violations("chassis_lib.vehicles.offroad_truck.simulation")
    assert not any("_truck_kernel" in p for p in problems)  # its own companion
