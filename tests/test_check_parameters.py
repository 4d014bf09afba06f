"""chassis_lib.notebook.check_parameters: a papermill run with a parameter name the
notebook does not have stops in the validation cell, naming it and listing the
notebook's parameters; the scorecard of a papermill run goes beside the output notebook
(or where scorecard_dir says) and never into the repository unasked.

The runs go through papermill, its API and its command line, on the small notebook
tests/notebooks/parameter_check.ipynb (parameters speed and label). The rules that need
no kernel are tested on input histories directly."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import papermill
import pytest

from chassis_lib import scorecard
from chassis_lib.notebook import PAPERMILL_MARKER, RUN_OPTIONS, check_parameters
from chassis_lib.paths import REPOSITORY_ROOT
from chassis_lib.validation import ParameterError
from tests.conftest import NOTEBOOKS, load_notebook
from tests.test_notebooks import parameters_index, source

NOTEBOOK = Path(__file__).parent / "notebooks" / "parameter_check.ipynb"
SCORECARD = "parameter_check.scorecard.json"
PAPERMILL = Path(sys.executable).parent / "papermill"
VALIDATION_CELL = parameters_index(load_notebook(NOTEBOOK)) + 2  # after papermill's cell


@pytest.fixture(autouse=True)
def _reset_default_directory():
    yield
    scorecard.set_default_directory(None)


def run_api(tmp_path: Path, parameters: dict, cwd: Path | None = None) -> Path:
    out = tmp_path / "out" / "out.ipynb"
    out.parent.mkdir(exist_ok=True)
    papermill.execute_notebook(
        str(NOTEBOOK),
        str(out),
        parameters=parameters,
        kernel_name="python3",
        cwd=str(tmp_path if cwd is None else cwd),
        progress_bar=False,
    )
    return out


def run_cli(*arguments: str, cwd: Path = REPOSITORY_ROOT) -> subprocess.CompletedProcess:
    """papermill from a shell in ``cwd`` (which sets PWD, as a shell does)."""
    return subprocess.run(
        [str(PAPERMILL), "--kernel", "python3", "--no-progress-bar", *arguments],
        cwd=cwd,
        env={**os.environ, "PWD": str(cwd)},
        capture_output=True,
        text=True,
        timeout=300,
    )


def test_unknown_name_stops_in_the_validation_cell_and_lists_the_parameters(
    tmp_path: Path,
) -> None:
    with pytest.raises(papermill.PapermillExecutionError) as info:
        run_api(tmp_path, {"sped": 12.0})
    error = info.value
    assert error.cell_index == VALIDATION_CELL
    assert error.ename == "ParameterError"
    assert "parameter 'sped' = 12.0" in error.evalue
    assert "a parameter of this notebook: speed, label" in error.evalue
    assert "scorecard_dir" in error.evalue
    assert not (tmp_path / SCORECARD).exists()


def test_every_unknown_name_is_named(tmp_path: Path) -> None:
    with pytest.raises(papermill.PapermillExecutionError) as info:
        run_api(tmp_path, {"speed": 1.0, "lable": "b", "colour": "red"})
    assert "parameter 'lable, colour' = ['b', 'red']" in info.value.evalue


def test_known_names_run_and_the_scorecard_goes_to_the_working_directory(
    tmp_path: Path,
) -> None:
    """Through the API (no papermill command line to read) with cwd outside the
    repository: the working directory, as --cwd says."""
    run_api(tmp_path, {"speed": 12.0, "label": "b"})
    assert (tmp_path / SCORECARD).exists()
    assert not (tmp_path / "out" / SCORECARD).exists()


def test_command_line_run_from_the_repository_writes_beside_the_output(tmp_path: Path) -> None:
    """The issue's case: papermill from the repository root without --cwd. The scorecard
    goes beside the output notebook, not into the repository root."""
    out = tmp_path / "run" / "out.ipynb"
    out.parent.mkdir()
    before = set(REPOSITORY_ROOT.iterdir())
    done = run_cli(str(NOTEBOOK.relative_to(REPOSITORY_ROOT)), str(out), "-p", "speed", "3.0")
    assert done.returncode == 0, done.stderr[-2000:]
    assert (out.parent / SCORECARD).exists()
    assert set(REPOSITORY_ROOT.iterdir()) == before


def test_command_line_relative_output_and_cwd(tmp_path: Path) -> None:
    """A relative output path is resolved where papermill was started (the shell's PWD),
    also when --cwd moves papermill and the kernel elsewhere."""
    (tmp_path / "work").mkdir()
    (tmp_path / "results").mkdir()
    done = run_cli(
        str(NOTEBOOK), "results/out.ipynb", "--cwd", "work", "-p", "label", "b", cwd=tmp_path
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert (tmp_path / "results" / SCORECARD).exists()
    assert not (tmp_path / "work" / SCORECARD).exists()


def test_make_notebooks_writes_beside_the_notebook_not_its_hidden_copy(tmp_path: Path) -> None:
    """make notebooks runs each notebook's defaults in its own folder into a hidden
    .papermill-<notebook>/ copy, renamed over the notebook afterwards: the scorecard must go
    beside the notebook (the committed one), not into the copy's folder."""
    home = tmp_path / "paper"
    (home / ".papermill-parameter_check").mkdir(parents=True)
    shutil.copy2(NOTEBOOK, home)
    done = run_cli(
        "--cwd",
        "paper",
        "paper/parameter_check.ipynb",
        "paper/.papermill-parameter_check/parameter_check.ipynb",
        cwd=tmp_path,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert (home / SCORECARD).exists()
    assert not (home / ".papermill-parameter_check" / SCORECARD).exists()


def test_defaults_run_from_elsewhere_write_beside_the_output(tmp_path: Path) -> None:
    out = tmp_path / "out.ipynb"
    before = set(REPOSITORY_ROOT.iterdir())
    done = run_cli(str(NOTEBOOK.relative_to(REPOSITORY_ROOT)), str(out))
    assert done.returncode == 0, done.stderr[-2000:]
    assert (tmp_path / SCORECARD).exists()
    assert set(REPOSITORY_ROOT.iterdir()) == before


def test_command_line_unknown_name_fails_with_the_list(tmp_path: Path) -> None:
    done = run_cli(str(NOTEBOOK), str(tmp_path / "out.ipynb"), "-p", "speeed", "3.0")
    assert done.returncode != 0
    assert "parameter 'speeed' = 3.0" in done.stderr + done.stdout
    assert "speed, label" in done.stderr + done.stdout


def test_scorecard_dir_says_where(tmp_path: Path) -> None:
    target = tmp_path / "cards" / "new"
    run_api(tmp_path, {"scorecard_dir": str(target)})
    assert (target / SCORECARD).exists()
    assert not (tmp_path / SCORECARD).exists()


def test_injected_output_path_is_used(tmp_path: Path) -> None:
    beside = tmp_path / "elsewhere"
    beside.mkdir()
    run_api(tmp_path, {"PAPERMILL_OUTPUT_PATH": str(beside / "x.ipynb")})
    assert (beside / SCORECARD).exists()


def test_new_parameters_in_the_repository_unasked_stop(tmp_path: Path) -> None:
    """An API run with parameters whose working directory is in the repository and whose
    output notebook is unknown would leave a scorecard there: it stops, saying how."""
    with pytest.raises(papermill.PapermillExecutionError) as info:
        run_api(tmp_path, {"speed": 2.0}, cwd=REPOSITORY_ROOT)
    assert info.value.cell_index == VALIDATION_CELL
    assert "--cwd DIR, or -p scorecard_dir DIR" in info.value.evalue
    assert not (REPOSITORY_ROOT / SCORECARD).exists()


# --- the rules on input histories, without a kernel --------------------------------------

PARAMETERS = "# A speed [m/s] and a label\nspeed = 10.0\nlabel = 'a'\n"
VALIDATION = "check_parameters()\nspeed = require_real('speed', speed)\n"


def injected(**values: object) -> str:
    return PAPERMILL_MARKER + "\n" + "".join(f"{k} = {v!r}\n" for k, v in values.items())


def test_history_without_injection_checks_nothing_and_keeps_the_working_directory() -> None:
    run = check_parameters(history=["import x", PARAMETERS, VALIDATION])
    assert run.parameters == ("speed", "label")
    assert run.injected == {}
    assert run.scorecard_directory is None


def test_history_with_injection_reads_values_and_names_the_unknown() -> None:
    with pytest.raises(ParameterError) as info:
        check_parameters(history=[PARAMETERS, injected(speed=1.0, mu_D=0.1), VALIDATION])
    assert info.value.name == "mu_D"
    assert info.value.value == 0.1


def test_history_where_the_parameters_cell_is_missing_says_so() -> None:
    with pytest.raises(ParameterError, match="parameters cell"):
        check_parameters(history=["print(1)", injected(speed=1.0), VALIDATION])


def test_outside_a_kernel_nothing_is_checked() -> None:
    assert check_parameters() == check_parameters(history=[])


def test_scorecard_dir_must_be_a_folder_name() -> None:
    with pytest.raises(ParameterError, match="scorecard_dir"):
        check_parameters(history=[PARAMETERS, injected(scorecard_dir=3), VALIDATION])


def test_default_directory_hook_of_the_scorecard(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    card = scorecard.Scorecard("test", "hook")
    card.check("-", "x", 1.0, 1.0, "-", reference="itself")
    assert card.write() == Path("hook.scorecard.json")  # relative, as notebooks print it
    scorecard.set_default_directory(tmp_path / "cards")
    (tmp_path / "cards").mkdir()
    assert card.write() == tmp_path / "cards" / "hook.scorecard.json"
    assert card.write(".") == Path("hook.scorecard.json")


def test_run_options_are_not_notebook_parameters() -> None:
    """No notebook may declare a run option as its own parameter, nor start its
    parameters cell with papermill's marker (it would be taken for papermill's cell)."""
    for path in NOTEBOOKS:
        notebook = load_notebook(path)
        cell = source(notebook["cells"][parameters_index(notebook)])
        assert not cell.lstrip().startswith(PAPERMILL_MARKER), path
        for name in RUN_OPTIONS:
            assert f"{name} =" not in cell, path
