"""The old import paths of the modules that moved and the old names of renamed functions
and classes (chassis_lib.deprecation): they work for one release with a DeprecationWarning
naming the new path or name, and nothing of the project's own uses them any more."""

from __future__ import annotations

import ast
import importlib
import json
import sys
import warnings
from pathlib import Path

import pytest

from chassis_lib.deprecation import MOVED, RENAMED, new_path
from chassis_lib.paths import REPOSITORY_ROOT

OLD_NAMES = [(old, name) for old, groups in MOVED.items() for names in groups.values()
             for name in names]  # fmt: skip


def _fresh_import(module: str) -> None:
    """Import ``module`` as an import statement does, as if for the first time."""
    sys.modules.pop(module, None)
    parent, _, child = module.rpartition(".")
    if parent in sys.modules and child in vars(sys.modules[parent]):
        delattr(sys.modules[parent], child)
    __import__(module)


@pytest.mark.parametrize("old", sorted(MOVED))
def test_importing_an_old_module_warns_with_the_new_path(old: str) -> None:
    with pytest.warns(DeprecationWarning, match=rf"^{old} is deprecated: it moved to ") as caught:
        _fresh_import(old)
    ours = [w for w in caught if str(w.message).startswith(f"{old} is deprecated")]
    assert all(new in str(ours[0].message) for new in MOVED[old])
    assert ours[0].filename == __file__  # the warning points at the import, not importlib


@pytest.mark.parametrize(("old", "name"), OLD_NAMES)
def test_an_old_name_is_the_new_object_with_a_warning(old: str, name: str) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        module = importlib.import_module(old)
    new = importlib.import_module(new_path(old, name))
    with pytest.warns(DeprecationWarning, match=rf"{old}\.{name} is deprecated: import it "
                      rf"from {new.__name__}$"):  # fmt: skip
        value = getattr(module, name)
    assert value is getattr(new, name)


def test_from_import_and_star_import_of_an_old_path() -> None:
    with pytest.warns(DeprecationWarning, match="chassis_lib.studies.centramatic"):
        from chassis_lib.vehicles.quarter_truck_views import savings_sweep
    from chassis_lib.studies.centramatic import savings_sweep as new

    assert savings_sweep is new
    namespace: dict = {}
    with pytest.warns(DeprecationWarning, match="import it from chassis_lib.viz.maps"):
        exec("from chassis_lib.plotting import *", namespace)
    assert {"efficiency_map", "lock_area"} <= set(namespace)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        old = importlib.import_module("chassis_lib.explorer")
        with pytest.raises(AttributeError, match="no attribute 'missing'"):
            old.missing  # noqa: B018 - the attribute access is the test
        assert "image_explorer" in dir(old)


RENAMED_NAMES = [(module, old, new) for module, names in RENAMED.items()
                 for old, new in names.items()]  # fmt: skip


@pytest.mark.parametrize(("module", "old", "new"), RENAMED_NAMES)
def test_a_renamed_name_is_the_new_object_with_a_warning(module: str, old: str, new: str) -> None:
    imported = importlib.import_module(module)
    assert old not in vars(imported), f"{module}.{old} is still defined: it must only resolve"
    with pytest.warns(DeprecationWarning, match=rf"^{module}\.{old} is deprecated and will be "
                      rf"removed in the next release: use {module}\.{new}$") as caught:  # fmt: skip
        value = getattr(imported, old)
    assert value is getattr(imported, new)
    assert caught[0].filename == __file__  # the warning points at the user's line
    namespace: dict = {}
    with pytest.warns(DeprecationWarning, match=rf"use {module}\.{new}$"):
        exec(f"from {module} import {old}", namespace)
    assert namespace[old] is value


def test_a_renamed_module_still_says_what_it_does_not_have() -> None:
    from chassis_lib.tire import simple_pacejka

    with pytest.raises(AttributeError, match="has no attribute 'load_tires'"):
        simple_pacejka.load_tires  # noqa: B018 - the attribute access is the test


def test_the_old_names_still_load_what_they_loaded() -> None:
    from chassis_lib.tire import simple_pacejka
    from chassis_lib.vehicles import quarter_truck

    with pytest.warns(DeprecationWarning, match="use .*load_quarter_truck"):
        old = quarter_truck.load_truck()
    assert old == quarter_truck.load_quarter_truck()
    with pytest.warns(DeprecationWarning, match="use .*rolling_radius"):
        radius = simple_pacejka.effective_rolling_radius(0.02, old.tire)
    assert radius == simple_pacejka.rolling_radius(0.02, old.tire)


def test_every_name_of_the_table_lives_at_its_new_path() -> None:
    for old, groups in MOVED.items():
        for module, names in groups.items():
            new = importlib.import_module(module)
            for name in names:
                assert hasattr(new, name), f"{old}.{name} is not in {module}"


# --- nothing of the project uses the old paths -----------------------------------------------


def _imports_of_moved(source: str) -> list[str]:
    """Imports of a moved module and uses of a renamed name (imported, or as an attribute
    of a name the module was imported as)."""
    found = []
    tree = ast.parse(source)
    aliases = {}  # local name -> renamed module
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            aliases.update({a.asname or a.name: a.name for a in node.names if a.name in RENAMED})
        elif isinstance(node, ast.ImportFrom) and node.module:
            aliases.update({a.asname or a.name: f"{node.module}.{a.name}" for a in node.names
                            if f"{node.module}.{a.name}" in RENAMED})  # fmt: skip
            found += [f"{node.module}.{a.name}" for a in node.names
                      if a.name in RENAMED.get(node.module, {})]  # fmt: skip
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name):
            module = aliases.get(node.value.id)
            if module is not None and node.attr in RENAMED[module]:
                found.append(f"{module}.{node.attr}")
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [a.name for a in node.names if a.name in MOVED]
        elif isinstance(node, ast.ImportFrom) and node.module:
            if node.module in MOVED:
                found.append(node.module)
            found += [f"{node.module}.{a.name}" for a in node.names
                      if f"{node.module}.{a.name}" in MOVED]  # fmt: skip
    return found


def _code_cells(path: Path) -> str:
    cells = json.loads(path.read_text())["cells"]
    return "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")


def _project_sources() -> list[Path]:
    folders = ("chassis_lib", "tests", "tools", "benchmarks", "notebooks")
    return [
        path
        for folder in folders
        for path in sorted((REPOSITORY_ROOT / folder).rglob("*"))
        if path.suffix in (".py", ".ipynb")
        and ".ipynb_checkpoints" not in path.parts
        and path != Path(__file__)
    ]


def test_no_module_test_tool_benchmark_or_notebook_imports_an_old_path() -> None:
    users = {}
    for path in _project_sources():
        source = _code_cells(path) if path.suffix == ".ipynb" else path.read_text()
        # papermill/IPython magics are not Python: leave those lines out
        source = "\n".join(line for line in source.splitlines() if not line.startswith("%"))
        found = _imports_of_moved(source)
        if found:
            users[str(path.relative_to(REPOSITORY_ROOT))] = found
    assert users == {}


def test_no_stored_notebook_output_holds_a_deprecation_warning() -> None:
    warned = []
    for path in sorted((REPOSITORY_ROOT / "notebooks").glob("*/*.ipynb")):
        for cell in json.loads(path.read_text())["cells"]:
            if "DeprecationWarning" in json.dumps(cell.get("outputs", [])):
                warned.append(path.name)
    assert warned == []
