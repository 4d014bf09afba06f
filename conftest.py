"""Test distribution over the cores (pytest-xdist; ``make test`` runs a worker more than
there are cores).

nbval executes a notebook's cells in order on one kernel, so all the cells of one
notebook must run on the same worker: each notebook is one ``xdist_group``. A test
module is one group too (its module-scoped fixtures are computed once), except the
modules listed in ``SPLIT_MODULES``, whose many independent cases are spread over the
workers one by one.

The groups are collected longest first (the longest-processing-time rule), from the
durations recorded in ``tests/durations.json`` by ``make durations``; a group not
recorded there counts as a minute, so a new notebook starts early rather than last.
Stale durations only change the order, never what runs.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent
DURATIONS = ROOT / "tests" / "durations.json"
SPLIT_MODULES = {"tests/test_notebook_parameters.py"}
UNKNOWN_SECONDS = 60.0


def _group(item: pytest.Item) -> str | None:
    path = Path(str(item.fspath)).resolve()
    try:
        relative = path.relative_to(ROOT).as_posix()
    except ValueError:  # an item outside the repository (a tmp_path notebook)
        return None
    return None if relative in SPLIT_MODULES else relative


def _recorded() -> dict[str, float]:
    try:
        return {str(k): float(v) for k, v in json.loads(DURATIONS.read_text()).items()}
    except (OSError, ValueError):
        return {}


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    durations = _recorded()
    for item in items:
        group = _group(item)
        if group is not None:
            item.add_marker(pytest.mark.xdist_group(name=group))

    def weight(item: pytest.Item) -> float:
        group = _group(item)
        if group is None:  # split modules: their cases fill the gaps at the end
            return 0.0
        return durations.get(group, UNKNOWN_SECONDS)

    # A stable sort keeps each group's items (a notebook's cells) in their order.
    items.sort(key=weight, reverse=True)


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption(
        "--record-durations",
        action="store_true",
        help="write the seconds each test group took to tests/durations.json (make durations)",
    )


_SPENT: dict[str, float] = {}


def pytest_runtest_logreport(report: pytest.TestReport) -> None:
    # Runs in the controller under xdist too, so the sums cover every worker.
    path = report.nodeid.split("::", 1)[0]
    if path not in SPLIT_MODULES:
        _SPENT[path] = _SPENT.get(path, 0.0) + report.duration


def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    if not session.config.getoption("--record-durations") or hasattr(session.config, "workerinput"):
        return
    recorded = {path: round(seconds, 1) for path, seconds in sorted(_SPENT.items())}
    DURATIONS.write_text(json.dumps(recorded, indent=1) + "\n")
