"""make notebooks writes each re-executed notebook to a temporary copy and renames it into
place: an interrupted run leaves the committed notebook as it was (issue 13)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import time
from pathlib import Path

import nbformat
import pytest

from chassis_lib.paths import REPOSITORY_ROOT


def _notebook(path: Path, *sources: str) -> bytes:
    notebook = nbformat.v4.new_notebook()
    notebook.cells = [nbformat.v4.new_code_cell(source) for source in sources]
    notebook.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3"}
    nbformat.write(notebook, path)
    return path.read_bytes()


def _make(notebook: Path) -> subprocess.Popen:
    """``make notebooks`` on one notebook, without re-checking the environment."""
    return subprocess.Popen(
        ["make", "--no-print-directory", "-o", ".venv/.installed", "notebooks",
         f"NOTEBOOKS={notebook}"],
        cwd=REPOSITORY_ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,
    )  # fmt: skip


@pytest.mark.skipif(not (REPOSITORY_ROOT / ".venv" / "bin" / "papermill").exists(),
                    reason="needs the project's .venv (make venv)")  # fmt: skip
def test_an_interrupted_re_execution_leaves_the_notebook_as_it_was(tmp_path: Path) -> None:
    notebook = tmp_path / "slow.ipynb"
    before = _notebook(notebook, "print('fresh output')", "import time\ntime.sleep(120)")
    process = _make(notebook)
    copy = tmp_path / ".papermill-slow" / "slow.ipynb"
    deadline = time.monotonic() + 120.0
    while time.monotonic() < deadline:  # until the first cell has run in the copy
        if copy.exists() and "fresh output" in copy.read_text(errors="replace"):
            break
        time.sleep(0.2)
    else:
        process.kill()
        pytest.fail(f"papermill did not start: {process.communicate()[0]}")
    os.killpg(process.pid, signal.SIGINT)  # Ctrl-C in the terminal: the whole group
    process.communicate(timeout=60)
    assert process.returncode != 0
    assert notebook.read_bytes() == before  # not truncated, outputs not cleared
    assert not (tmp_path / ".papermill-slow").exists()


@pytest.mark.skipif(not (REPOSITORY_ROOT / ".venv" / "bin" / "papermill").exists(),
                    reason="needs the project's .venv (make venv)")  # fmt: skip
def test_a_finished_re_execution_replaces_the_notebook(tmp_path: Path) -> None:
    notebook = tmp_path / "quick.ipynb"
    _notebook(notebook, "print('fresh output')")
    failing = tmp_path / "failing.ipynb"
    before = _notebook(failing, "raise ValueError('a cell that fails')")
    process = _make(notebook)
    output, _ = process.communicate(timeout=180)
    assert process.returncode == 0, output
    cell = json.loads(notebook.read_text())["cells"][0]
    assert "".join(cell["outputs"][0]["text"]) == "fresh output\n"
    assert not (tmp_path / ".papermill-quick").exists()
    process = _make(failing)
    output, _ = process.communicate(timeout=180)
    assert process.returncode != 0
    assert failing.read_bytes() == before  # a failed run is not written over it either
