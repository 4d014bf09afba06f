"""Shared test helpers: where the notebooks are, and hypothesis settings."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import settings

from chassis_lib.paths import REPOSITORY_ROOT

# Deterministic, CI-sized property tests.
settings.register_profile("book", max_examples=200, deadline=None, derandomize=True)
settings.load_profile("book")

NOTEBOOK_DIR = REPOSITORY_ROOT / "notebooks"
# Hidden folders are left out: .ipynb_checkpoints, and make notebooks' .papermill-*/
# copies of a run in progress.
NOTEBOOKS = sorted(
    p
    for p in NOTEBOOK_DIR.rglob("*.ipynb")
    if not any(part.startswith(".") for part in p.relative_to(NOTEBOOK_DIR).parts)
)


def load_notebook(path: Path) -> dict:
    """Return a notebook's JSON document."""
    return json.loads(path.read_text())


@pytest.fixture(params=NOTEBOOKS, ids=[str(p.relative_to(NOTEBOOK_DIR)) for p in NOTEBOOKS])
def notebook_path(request: pytest.FixtureRequest) -> Path:
    """Each committed notebook in turn."""
    return request.param
