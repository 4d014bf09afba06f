"""The notebooks' parameters are declared once, as data (data/notebooks/<paper>.toml), and
every validation cell is the one call generated from the declarations: the declarations
match the parameters cells, the defaults pass them, each kind stops a bad value naming it
and its range, and a declaration file that says something unknown is refused, named."""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from chassis_lib.notebook_parameters import (
    CHOICE_LISTS,
    KINDS,
    NAMED_LIMITS,
    DeclaredParameter,
    _parse_tables,
    declared_parameters,
    validate_declared,
)
from chassis_lib.params import DataFileError
from chassis_lib.paths import REPOSITORY_ROOT
from chassis_lib.validation import ParameterError
from tests.conftest import NOTEBOOKS, load_notebook
from tests.test_notebooks import parameter_defaults, parameters_index, source

DECLARATIONS = REPOSITORY_ROOT / "data" / "notebooks"


def key(path: Path) -> str:
    return f"{path.parent.name}/{path.stem}"


def generated_call(path: Path) -> str:
    return f'notebook_run = check_parameters("{key(path)}", globals())'


@pytest.mark.parametrize("path", NOTEBOOKS, ids=key)
def test_declarations_are_the_parameters_cell_in_its_order(path: Path) -> None:
    assert list(declared_parameters(key(path))) == list(parameter_defaults(load_notebook(path)))


@pytest.mark.parametrize("path", NOTEBOOKS, ids=key)
def test_the_defaults_pass_their_declarations(path: Path) -> None:
    defaults = parameter_defaults(load_notebook(path))
    namespace = dict(defaults)
    validated = validate_declared(key(path), namespace)
    assert namespace == validated
    for name, value in defaults.items():  # validation converts (int to float, list to tuple)
        assert validated[name] == (tuple(value) if isinstance(value, list) else value)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=key)
def test_the_validation_cell_is_the_generated_call_not_written_out(path: Path) -> None:
    notebook = load_notebook(path)
    cell = source(notebook["cells"][parameters_index(notebook) + 1])
    lines = [line for line in cell.splitlines() if line and not line.startswith("#")]
    assert lines[0] == generated_call(path)
    written_out = "a check written out in the validation cell: declare it in data/notebooks/"
    assert "require_" not in cell, written_out
    assert "ParameterError" not in cell, written_out


def test_every_declared_notebook_exists() -> None:
    notebooks = {key(path) for path in NOTEBOOKS}
    for file in sorted(DECLARATIONS.glob("*.toml")):
        for stem in tomllib.loads(file.read_text()):
            assert f"{file.stem}/{stem}" in notebooks, f"{file.name}: [{stem}] has no notebook"


def test_named_lists_and_limits_resolve() -> None:
    for name, values in CHOICE_LISTS.items():
        resolved = values()
        assert resolved, name
        assert all(isinstance(v, str) for v in resolved), name
        assert len(set(resolved)) == len(resolved), f"{name} repeats an entry"
    for name, limit in NAMED_LIMITS.items():
        assert isinstance(limit(), float), name
        assert math.isfinite(limit()), name


def test_kinds_cover_the_validation_helpers() -> None:
    assert set(KINDS) == {"real", "int", "bool", "choice", "choices", "reals", "scheduler"}


# --- each kind stops a bad value, naming it and the range --------------------------------

TABLE = {
    "speed_min": {"kind": "real", "low": 0.0, "high": 50.0, "low_open": True, "unit": "m/s"},
    "speed_max": {"kind": "real", "low": "speed_min", "high": 60.0, "unit": "m/s"},
    "points": {"kind": "int", "low": 2, "high": 100},
    "flag": {"kind": "bool"},
    "soil": {"kind": "choice", "choices": "soils"},
    "axis": {"kind": "choice", "choices": ["x", "y"]},
    "roads": {"kind": "choices", "choices": "road_classes", "must_contain": ["B"]},
    "speeds": {"kind": "reals", "low": 0.0, "high": "speed_max", "min_length": 2},
    "step": {"kind": "real", "low": 0.0, "high": "two_track_max_step", "low_open": True},
    "scheduler": {"kind": "scheduler"},
}
GOOD = {
    "speed_min": 10,
    "speed_max": 20.0,
    "points": 5,
    "flag": True,
    "soil": "sand",
    "axis": "y",
    "roads": ["A", "B"],
    "speeds": [1.0, 15.0],
    "step": 0.001,
    "scheduler": "",
}


def declared(table: dict = TABLE) -> dict[str, DeclaredParameter]:
    return _parse_tables({"example": table}, "notebooks/example.toml")["example"]


def validate(**changes: object) -> dict:
    validated = {}
    for name, declaration in declared().items():
        validated[name] = declaration.validate({**GOOD, **changes}[name], validated)
    return validated


def test_a_good_set_is_validated_and_converted() -> None:
    validated = validate()
    assert validated["speed_min"] == 10.0
    assert isinstance(validated["speed_min"], float)
    assert validated["roads"] == ("A", "B")
    assert validated["speeds"] == (1.0, 15.0)


@pytest.mark.parametrize(
    ("name", "value", "allowed"),
    [
        ("speed_min", 0.0, "(0, 50] m/s"),
        ("speed_max", 5.0, "[10, 60] m/s"),  # the bound is the earlier parameter's value
        ("points", 1, "[2, 100]"),
        ("points", 2.0, "an integer"),
        ("flag", 1, "True or False"),
        ("soil", "peat", "one of 'clayey_loam', 'sand', 'sandy_loam'"),
        ("axis", "z", "one of 'x', 'y'"),
        ("roads", ["A"], "a list that contains 'B'"),
        ("roads", ["A", "Q"], "unknown entry 'Q'"),
        ("speeds", [1.0], "at least 2"),
        ("speeds", [1.0, 25.0], "[0, 20]"),
        ("step", 1.0, "(0, 0.05]"),
        ("scheduler", "localhost:8786", "tcp://host:port"),
    ],
)
def test_a_bad_value_stops_naming_the_parameter_and_the_range(
    name: str, value: object, allowed: str
) -> None:
    with pytest.raises(ParameterError) as info:
        validate(**{name: value})
    assert info.value.name == name
    assert allowed in str(info.value)


@given(st.floats(allow_nan=True, allow_infinity=True))
def test_a_real_is_accepted_exactly_inside_its_declared_interval(value: float) -> None:
    declaration = declared()["speed_min"]  # (0, 50]
    inside = math.isfinite(value) and 0.0 < value <= 50.0
    if inside:
        assert declaration.validate(value, {}) == value
    else:
        with pytest.raises(ParameterError):
            declaration.validate(value, {})


def test_a_missing_parameter_is_named() -> None:
    with pytest.raises(ParameterError, match=r"'cycle_name' = None .* a value assigned"):
        validate_declared("tum2016/fig13_potentials", {"road_class": "B", "seed": 1})


@pytest.mark.parametrize(
    ("notebook", "allowed"),
    [
        ("tum2016", "'<paper>/<notebook>'"),
        ("nopaper/x", "'<paper>/<notebook>'"),
        ("tum2016/fig99", "one of the notebooks of data/notebooks/tum2016.toml"),
    ],
)
def test_an_unknown_notebook_is_named(notebook: str, allowed: str) -> None:
    with pytest.raises(ParameterError) as info:
        declared_parameters(notebook)
    assert allowed in str(info.value)


# --- a declaration file that says something unknown is refused, named --------------------


@pytest.mark.parametrize(
    ("entry", "where", "allowed"),
    [
        ({"kind": "float"}, "x", "kind = one of real"),
        ("real", "x", "kind = one of real"),
        ({"kind": "real", "step": 1.0}, "x.step", "one of: low, high"),
        ({"kind": "real", "high": "nothing"}, "x.high", "an earlier parameter"),
        ({"kind": "real", "low": True}, "x.low", "a number or a name"),
        ({"kind": "choice", "choices": "planets"}, "x.choices", "one of soils"),
        ({"kind": "choice", "choices": []}, "x.choices", "a non-empty list"),
        ({"kind": "choice"}, "x.choices", "a non-empty list"),
        ({"kind": "reals", "low_open": "yes"}, "x.low_open", "true or false"),
        ({"kind": "reals", "must_contain": 57.5}, "x.must_contain", "a list of values"),
    ],
)
def test_a_bad_declaration_is_refused_naming_file_table_and_entry(
    entry: object, where: str, allowed: str
) -> None:
    with pytest.raises(DataFileError) as info:
        declared({"x": entry})
    assert info.value.name == f"notebooks/example.toml:[example].{where}"
    assert allowed in str(info.value)


def test_a_bound_may_only_name_an_earlier_parameter() -> None:
    later = {"a": {"kind": "real", "high": "b"}, "b": {"kind": "real"}}
    with pytest.raises(DataFileError, match=r"\[example\]\.a\.high"):
        declared(later)
