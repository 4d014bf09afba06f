"""The notebook conventions of the book, enforced on every committed notebook.

Each notebook in ``notebooks/<paper>/``: opens with a title naming the paper item; has
exactly one cell tagged ``parameters`` and validates every parameter in the next code
cell; imports only ``chassis_lib`` and the plotting/array stack; defines no function or
class (model code belongs in the library); is committed executed, top to bottom, with no
error; shows at least one figure and a paper-vs-reproduced table.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

from tests.conftest import load_notebook

PAPERS = {"stefanow2025", "centramatic", "tum2016", "comparison"}
ALLOWED_IMPORTS = {"chassis_lib", "numpy", "matplotlib", "pandas", "IPython"}
PAPER_ITEM = re.compile(
    r"\b(Table|Tables|Fig\.|Figs\.|Figure|Figures|Section|Eq\.|Eqs\.)\s*[A-Z]?\d"
)


def code_cells(notebook: dict) -> list[dict]:
    return [
        c for c in notebook["cells"] if c["cell_type"] == "code" and "".join(c["source"]).strip()
    ]


def source(cell: dict) -> str:
    return "".join(cell["source"])


def parameters_index(notebook: dict) -> int:
    tagged = [
        i for i, c in enumerate(notebook["cells"]) if "parameters" in c["metadata"].get("tags", [])
    ]
    assert len(tagged) == 1, f"expected one cell tagged 'parameters', found {len(tagged)}"
    return tagged[0]


def parameter_defaults(notebook: dict) -> dict[str, object]:
    """Names and literal default values assigned in the parameters cell."""
    cell = notebook["cells"][parameters_index(notebook)]
    tree = ast.parse(source(cell))
    defaults = {}
    for node in tree.body:
        assert isinstance(node, ast.Assign), "the parameters cell holds only assignments"
        assert len(node.targets) == 1, "one name per assignment in the parameters cell"
        assert isinstance(node.targets[0], ast.Name), "one name per assignment (no unpacking)"
        defaults[node.targets[0].id] = ast.literal_eval(node.value)
    assert defaults, "the parameters cell assigns no parameter"
    return defaults


def test_notebook_lives_in_a_paper_folder(notebook_path: Path) -> None:
    assert notebook_path.parent.name in PAPERS


def test_title_cell_names_the_paper_item(notebook_path: Path) -> None:
    first = load_notebook(notebook_path)["cells"][0]
    title = source(first).splitlines()[0]
    assert first["cell_type"] == "markdown", "the first cell is the title"
    assert title.startswith("# "), "the first cell opens with '# title'"
    assert notebook_path.parent.name in title, "the title names the paper"
    assert PAPER_ITEM.search(title), "the title names the paper item (Table N, Fig. N, ...)"
    # The title is also the page's entry in every page's navigation, and pages without
    # math of their own load no MathJax: math there would stay untypeset.
    assert "$" not in title, "no math in the title (write k_c, not $k_c$)"


def test_one_parameters_cell_validated_in_the_next_code_cell(notebook_path: Path) -> None:
    notebook = load_notebook(notebook_path)
    index = parameters_index(notebook)
    assert notebook["cells"][index]["cell_type"] == "code"
    following = notebook["cells"][index + 1]
    assert following["cell_type"] == "code", "the cell after the parameters validates them"
    # what it holds (the generated call, nothing written out) and that the declarations
    # (data/notebooks/<paper>.toml) name every parameter: tests/test_declared_parameters.py


#: Longest code cell a notebook may have: about a screen. Longer code is a study or a
#: figure of the library (chassis_lib.studies, chassis_lib.viz), where it is tested.
MAX_CELL_LINES = 40


def test_no_code_cell_longer_than_a_screen(notebook_path: Path) -> None:
    for number, cell in enumerate(load_notebook(notebook_path)["cells"]):
        if cell["cell_type"] == "code":
            lines = len(source(cell).splitlines())
            assert lines <= MAX_CELL_LINES, f"cell {number} has {lines} lines"


def test_no_function_or_class_definitions(notebook_path: Path) -> None:
    for cell in code_cells(load_notebook(notebook_path)):
        for node in ast.walk(ast.parse(source(cell))):
            assert not isinstance(
                node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef | ast.Lambda
            ), f"model code in a notebook (line {node.lineno}): move it to chassis_lib"


def test_imports_only_the_library_and_the_plotting_stack(notebook_path: Path) -> None:
    for cell in code_cells(load_notebook(notebook_path)):
        for node in ast.walk(ast.parse(source(cell))):
            if isinstance(node, ast.Import):
                modules = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom):
                modules = [node.module or ""]
            else:
                continue
            for module in modules:
                assert module.split(".")[0] in ALLOWED_IMPORTS, f"import of {module}"


def test_committed_executed_in_order_without_errors(notebook_path: Path) -> None:
    cells = code_cells(load_notebook(notebook_path))
    counts = [c["execution_count"] for c in cells]
    assert None not in counts, "unexecuted code cells: run `make notebooks` and commit"
    assert counts == list(range(1, len(cells) + 1)), "cells not executed top to bottom once"
    for cell in cells:
        assert all(o["output_type"] != "error" for o in cell["outputs"]), "a cell failed"


def test_shows_a_figure_and_a_paper_vs_reproduced_table(notebook_path: Path) -> None:
    outputs = [o for c in code_cells(load_notebook(notebook_path)) for o in c["outputs"]]
    assert any("image/png" in o.get("data", {}) for o in outputs), "no figure"
    tables = ["".join(o.get("data", {}).get("text/html", "")) for o in outputs]
    assert any(
        all(col in html for col in ("paper value", "reproduced", "verdict")) for html in tables
    ), "no paper-vs-reproduced table (display(card) or card.to_frame())"


@pytest.mark.parametrize("name", ["tests", "notebooks"])
def test_pytest_collects_tests_and_notebooks_only(name: str) -> None:
    import tomllib

    from chassis_lib.paths import REPOSITORY_ROOT

    config = tomllib.loads((REPOSITORY_ROOT / "pyproject.toml").read_text())
    options = config["tool"]["pytest"]["ini_options"]
    assert options["testpaths"] == ["tests", "notebooks"]
    assert name in options["testpaths"]
    assert "_build" in options["norecursedirs"]


def test_widget_cells_are_excluded_from_output_comparison(notebook_path: Path) -> None:
    """Widget outputs carry random model ids: such cells are tagged nbval-ignore-output."""
    for cell in code_cells(load_notebook(notebook_path)):
        has_widget = any(
            "application/vnd.jupyter.widget-view+json" in o.get("data", {}) for o in cell["outputs"]
        )
        if has_widget:
            assert "nbval-ignore-output" in cell["metadata"].get("tags", []), (
                f"widget cell {cell['execution_count']} lacks the tag nbval-ignore-output"
            )
