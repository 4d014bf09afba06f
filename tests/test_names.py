"""One name for one thing (issue 15): no public function or class name is defined in two
public modules of :mod:`chassis_lib`, and the library spells the word *tyre* one way.

A name defined in two modules means two things under one name (``load_truck`` of the
off-road truck beside that of the quarter truck, ``magic_formula`` of MF 6.1 beside the
bare sine-arctan curve): a reader who finds one cannot tell which the notebook calls.
The exceptions are the verbs of the model contract, which mean the same thing for each
model they belong to (:data:`CONTRACT_VERBS`). Private modules (``_truck_kernel``) are a
model's own; their names are not part of the public vocabulary.

Checked on the imported modules, so compiled (numba) functions count too.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import re
from collections import defaultdict

import chassis_lib
from chassis_lib.deprecation import RENAMED

#: Names that every model may define, with one meaning: run the model in time and return
#: the shared result contract (``simulate``, see chassis_lib.ledger), or give its steady
#: state (``steady_state``: the Magic Formula's forces, the off-road truck's operating point).
CONTRACT_VERBS = frozenset({"simulate", "steady_state"})

#: Package and module names keep the folder's spelling (``chassis_lib.tire``).
SPELLING = re.compile(r"(^|_)tire($|_)|Tire", re.IGNORECASE)


def _public_modules() -> list[str]:
    names = ["chassis_lib"]
    for info in pkgutil.walk_packages(chassis_lib.__path__, "chassis_lib."):
        if not any(part.startswith("_") for part in info.name.split(".")):
            names.append(info.name)
    return names


def _defined_here(module) -> dict[str, object]:
    """Public functions and classes (compiled ones included) that ``module`` defines."""
    found = {}
    for name, value in vars(module).items():
        if name.startswith("_"):
            continue
        original = getattr(value, "py_func", value)  # a numba dispatcher's Python function
        if not (inspect.isfunction(original) or inspect.isclass(original)):
            continue
        if getattr(original, "__module__", None) == module.__name__:
            found[name] = value
    return found


DEFINITIONS: dict[str, list[str]] = defaultdict(list)
for _module in _public_modules():
    for _name in _defined_here(importlib.import_module(_module)):
        DEFINITIONS[_name].append(_module)


def test_the_walk_sees_the_library() -> None:
    # the check is only as good as what it walks: models, phenomena and compiled cores
    assert "chassis_lib.vehicles.quarter_truck" in DEFINITIONS["load_quarter_truck"]
    assert "chassis_lib.tire.mf_kernel" in DEFINITIONS["steady_state"]
    assert "chassis_lib.suspension" in DEFINITIONS["damper_curve_force_core"]
    assert len(DEFINITIONS) > 300


def test_no_public_name_is_defined_in_two_modules() -> None:
    twice = {
        name: modules
        for name, modules in sorted(DEFINITIONS.items())
        if len(modules) > 1 and name not in CONTRACT_VERBS
    }
    assert twice == {}


def test_the_contract_verbs_are_defined_by_models() -> None:
    for verb in CONTRACT_VERBS:
        assert len(DEFINITIONS[verb]) >= 2, f"{verb} is no longer shared: take it off the list"


def test_public_names_spell_tyre_one_way() -> None:
    # modules keep their file names; every function, class and constant says tyre
    offending = []
    for module in _public_modules():
        imported = importlib.import_module(module)
        for name in getattr(imported, "__all__", ()):
            if SPELLING.search(name) and not inspect.ismodule(getattr(imported, name)):
                offending.append(f"{module}.{name}")
    assert offending == []


def test_the_old_names_are_not_defined_any_more() -> None:
    for module, names in RENAMED.items():
        defined = vars(importlib.import_module(module))
        assert not set(names) & set(defined), module
        assert set(names.values()) <= set(defined), module
