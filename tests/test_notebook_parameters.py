"""Bad notebook parameters: the run stops in the first code cell after the parameters with a
ParameterError naming the parameter, its value and what is allowed. A good set of new
parameters runs through.

For one notebook of each paper a wrong parameter goes the user's way, through papermill
(its injected cell, a kernel, the stop in the right cell). The wrong type of every
parameter of every notebook is checked by running the notebook's own cells up to the
validation cell in this process, with the value injected after the parameters cell as
papermill does: the same code and the same cell, without a kernel start per case (a
papermill run of a notebook that stops in its validation cell costs 4-6 s of CPU, its
imports and the kernel, 41 of them a sixth of the suite's CPU time beside the nbval
runs; what papermill adds to the in-process run, the injection after the tagged cell and
the kernel, is the same machinery for every notebook)."""

from __future__ import annotations

from pathlib import Path

import papermill
import pytest

from chassis_lib.validation import ParameterError
from tests.conftest import NOTEBOOKS, load_notebook
from tests.test_notebooks import parameter_defaults, parameters_index, source

TABLES = Path(__file__).parents[1] / "notebooks/stefanow2025/tables_1_2_parameters.ipynb"


def wrong_type(default: object) -> object:
    """A value of another type than the default: a string for numbers and flags, a number
    for strings and lists."""
    return 3.5 if isinstance(default, str | list) else "not-a-number"


def run(path: Path, tmp_path: Path, parameters: dict) -> None:
    papermill.execute_notebook(
        str(path),
        str(tmp_path / "out.ipynb"),
        parameters=parameters,
        kernel_name="python3",
        cwd=str(tmp_path),
        progress_bar=False,
    )


def expect_stop(path: Path, tmp_path: Path, name: str, value: object, allowed: str) -> None:
    with pytest.raises(papermill.PapermillExecutionError) as info:
        run(path, tmp_path, {name: value})
    error = info.value
    # papermill inserts the injected-parameters cell right after the parameters cell.
    assert error.cell_index == parameters_index(load_notebook(path)) + 2, (
        f"stopped in cell {error.cell_index}, not in the cell after the parameters"
    )
    assert error.ename == "ParameterError"
    assert f"parameter '{name}' = {value!r}" in error.evalue
    assert allowed in error.evalue


def run_to_validation(path: Path, name: str, value: object) -> None:
    """Execute the notebook's code cells up to its validation cell, with ``name = value``
    injected after the parameters cell (in-process, in a fresh namespace)."""
    notebook = load_notebook(path)
    index = parameters_index(notebook)
    namespace: dict = {"__name__": "__notebook__"}
    for cell in notebook["cells"][: index + 2]:
        if cell["cell_type"] != "code":
            continue
        exec(compile(source(cell), f"{path.name} cell", "exec"), namespace)
        if cell is notebook["cells"][index]:
            namespace[name] = value


def _label(path: Path) -> str:
    return f"{path.parent.name}/{path.stem}"


#: One notebook of each paper (the first of its folder) and its first parameter.
THROUGH_PAPERMILL = {path.parent: path for path in sorted(NOTEBOOKS, reverse=True)}.values()
FIRST = [
    (path, *next(iter(parameter_defaults(load_notebook(path)).items())))
    for path in sorted(THROUGH_PAPERMILL)
]
CASES = [
    (path, name, default)
    for path in NOTEBOOKS
    for name, default in parameter_defaults(load_notebook(path)).items()
]


@pytest.mark.parametrize(
    ("path", "name", "default"), FIRST, ids=[f"{_label(p)}:{n}" for p, n, _ in FIRST]
)
def test_wrong_type_stops_after_the_parameters_through_papermill(
    path: Path, name: str, default: object, tmp_path: Path
) -> None:
    expect_stop(path, tmp_path, name, wrong_type(default), "expected")


@pytest.mark.parametrize(
    ("path", "name", "default"), CASES, ids=[f"{_label(p)}:{n}" for p, n, _ in CASES]
)
def test_wrong_type_of_every_parameter_stops_in_the_validation_cell(
    path: Path, name: str, default: object, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)  # as papermill's --cwd: nothing is written beside the notebook
    value = wrong_type(default)
    with pytest.raises(ParameterError) as info:
        run_to_validation(path, name, value)
    assert info.value.name == name
    assert f"parameter '{name}' = {value!r}" in str(info.value)
    assert "expected" in str(info.value)


@pytest.mark.parametrize(
    ("name", "value", "allowed"),
    [
        ("max_sinkage", -0.1, "(0, 5] m"),
        ("plate_width", 0.0, "(0, 10] m"),
        ("n_points", 1, "[2, 100000]"),
        ("soils_to_plot", ["sand", "peat"], "unknown entry 'peat'"),
    ],
)
def test_out_of_range_or_unknown_entry_stops_in_the_validation_cell(
    name: str, value: object, allowed: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ParameterError) as info:
        run_to_validation(TABLES, name, value)
    assert f"parameter '{name}' = {value!r}" in str(info.value)
    assert allowed in str(info.value)


def test_a_list_with_an_unknown_entry_stops_through_papermill(tmp_path: Path) -> None:
    expect_stop(TABLES, tmp_path, "soils_to_plot", ["sand", "peat"], "unknown entry 'peat'")


def test_new_parameters_run_through(tmp_path: Path) -> None:
    run(TABLES, tmp_path, {"plate_width": 0.5, "soils_to_plot": ["clayey_loam"]})
    assert (tmp_path / "tables_1_2_parameters.scorecard.json").exists()
    assert (tmp_path / "out.ipynb").exists()
