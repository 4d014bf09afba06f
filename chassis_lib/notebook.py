"""Guards for a notebook run with new parameters: no unknown name, no file in the repository.

Every notebook's validation cell (the first code cell after its ``parameters`` cell)
opens with one line::

    notebook_run = check_parameters("tum2016/fig13_potentials", globals())

It checks every parameter against its declared type and range
(``data/notebooks/<paper>.toml``, :mod:`chassis_lib.notebook_parameters`), in the order
of the parameters cell, and writes the validated values back into the notebook's
namespace: a bad value stops the run there, naming the parameter, its value and what is
allowed. (The result is assigned so that the cell shows nothing: a cell's last value
would be displayed, and nbval compares what a cell displays.) Besides, when the
notebook runs in a kernel:

1. **Unknown names stop the run.** papermill injects the values of ``-p``/``-y``/``-r``
   in a cell of its own right after the ``parameters`` cell, and only warns about a name
   the notebook does not have (a misspelt ``-p mu_D 0.1`` runs the defaults and exits
   0). :func:`check_parameters` reads the two cells from the kernel's input history
   (IPython's ``In``: the cell before the current one is papermill's, which starts with
   ``# Parameters``; the one before it is the notebook's parameters cell), parses their
   assignments with :mod:`ast`, and raises a :class:`~chassis_lib.validation.ParameterError`
   naming every injected name the notebook does not assign, with the list of its
   parameters. Besides the notebook's own parameters every notebook accepts the run
   options :data:`RUN_OPTIONS`.
2. **The scorecard goes beside the output notebook.** A notebook writes its scorecard
   with ``card.write()``, into the working directory by default. That is right for
   ``make notebooks`` and nbval (they run each notebook in its own folder,
   ``notebooks/<paper>/``, and inject nothing), but a papermill run started from the
   repository without ``--cwd`` would leave ``<notebook>.scorecard.json`` in the
   repository root. :func:`check_parameters` sets the scorecard's default directory
   (:func:`chassis_lib.scorecard.set_default_directory`), in this order:

   a. the run option ``scorecard_dir`` (``-p scorecard_dir DIR``), created if missing;
   b. the working directory, for a run of the notebook's defaults in its own folder:
      ``make notebooks`` (which writes the output into a hidden ``.papermill-<notebook>/`` copy
      beside the notebook and renames it over the notebook afterwards), nbval and
      JupyterLab, so that the committed scorecard beside the notebook is rewritten;
   c. the folder of papermill's output notebook: given by ``--inject-paths``
      (``PAPERMILL_OUTPUT_PATH``), or read from the command line of the papermill
      process that started the kernel (Linux ``/proc``; relative paths are resolved
      where papermill was started);
   d. otherwise the working directory (``--cwd``);

   except that a run with new parameters whose scorecard would land in the repository
   without being asked for (case d with a working directory inside the repository)
   stops in the validation cell, saying to pass ``--cwd`` or ``scorecard_dir``. An
   output notebook written into the repository counts as asked.

Outside a kernel (the cells run with :func:`exec`, as some tests do) there is no input
history: nothing was injected, and the working directory is used; the values are still
checked. The names are checked before the values, so that a misspelt name is reported as
such, not through the default it left in place.
"""

from __future__ import annotations

import ast
import os
from collections.abc import MutableMapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from chassis_lib.notebook_parameters import validate_declared
from chassis_lib.paths import REPOSITORY_ROOT
from chassis_lib.scorecard import set_default_directory
from chassis_lib.validation import ParameterError

__all__ = ["PAPERMILL_MARKER", "RUN_OPTIONS", "NotebookRun", "check_parameters"]

#: The first line of the cell papermill injects (its Python translator's comment).
PAPERMILL_MARKER = "# Parameters"

#: Names every notebook accepts besides its own parameters: what they do.
RUN_OPTIONS = {
    "scorecard_dir": "folder the scorecard file is written to",
    "PAPERMILL_INPUT_PATH": "papermill --inject-input-path",
    "PAPERMILL_OUTPUT_PATH": "papermill --inject-output-path (the scorecard goes beside it)",
}


@dataclass(frozen=True)
class NotebookRun:
    """What :func:`check_parameters` found out about the run.

    Attributes
    ----------
    parameters : tuple of str
        The names the notebook's ``parameters`` cell assigns (empty if not found).
    injected : dict
        The names and values papermill injected (empty without injection).
    output_notebook : Path or None
        papermill's output notebook, when known.
    scorecard_directory : Path or None
        Where ``card.write()`` writes (``None``: the working directory).
    """

    parameters: tuple[str, ...] = ()
    injected: dict = field(default_factory=dict)
    output_notebook: Path | None = None
    scorecard_directory: Path | None = None


def check_parameters(
    notebook: str | None = None,
    namespace: MutableMapping[str, object] | None = None,
    history: Sequence[str] | None = None,
) -> NotebookRun:
    """Stop on a parameter the notebook does not have; choose where its scorecard goes.

    It is the notebook's validation cell: ``notebook_run =
    check_parameters("<paper>/<notebook>", globals())`` (see the module docstring for
    what it checks and decides).

    Parameters
    ----------
    notebook : str, optional
        ``"<paper>/<notebook>"``: its parameters are validated against their declared
        types and ranges (``data/notebooks/<paper>.toml``,
        :func:`chassis_lib.notebook_parameters.validate_declared`), and the validated
        values written back into ``namespace``. Without it only the names are checked.
    namespace : dict, optional
        The notebook's global namespace (``globals()``); required with ``notebook``.
    history : sequence of str, optional
        The sources of the cells run so far, the current (validation) cell last. By
        default the kernel's input history (IPython's ``In``); outside IPython there
        is none, and nothing is checked.

    Returns
    -------
    NotebookRun

    Raises
    ------
    ParameterError
        If papermill injected a name that is neither one of the notebook's parameters
        nor a run option (the message names it and lists the parameters), if a declared
        parameter's value is not allowed (naming it, its value and the range), if
        ``scorecard_dir`` is not a folder name, or if the scorecard of a run with new
        parameters would land in the repository unasked.
    """
    set_default_directory(None)
    cells = _kernel_history() if history is None else list(history)
    injected, parameters = _injected_and_parameters(cells)
    unknown = [name for name in injected if name not in parameters and name not in RUN_OPTIONS]
    if unknown:
        raise ParameterError(
            ", ".join(unknown),
            injected[unknown[0]] if len(unknown) == 1 else [injected[n] for n in unknown],
            "a parameter of this notebook: "
            + ", ".join(parameters)
            + " (or a run option: "
            + ", ".join(RUN_OPTIONS)
            + ")",
        )
    if notebook is not None:
        if namespace is None:
            raise ParameterError("namespace", None, "the notebook's globals() with a notebook name")
        validate_declared(notebook, namespace)
    source, output = _papermill_paths(injected)
    directory = _scorecard_directory(injected, source, output)
    set_default_directory(directory)
    return NotebookRun(tuple(parameters), injected, output, directory)


def _kernel_history() -> list[str]:
    try:
        from IPython import get_ipython
    except ImportError:
        return []
    shell = get_ipython()
    if shell is None:
        return []
    return [str(source) for source in shell.user_ns.get("In", [])]


def _assignments(source: str) -> dict | None:
    """Name -> value of a cell made only of ``name = literal`` lines (else ``None``)."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return None
    values = {}
    for node in tree.body:
        if not (
            isinstance(node, ast.Assign)
            and len(node.targets) == 1
            and isinstance(node.targets[0], ast.Name)
        ):
            return None
        try:
            values[node.targets[0].id] = ast.literal_eval(node.value)
        except ValueError:
            values[node.targets[0].id] = ast.unparse(node.value)
    return values


def _injected_and_parameters(cells: list[str]) -> tuple[dict, list[str]]:
    """papermill's injected values and the notebook's parameter names, from the history.

    ``cells[-1]`` is the validation cell; papermill's cell, if any, runs just before it
    and the notebook's parameters cell before that.
    """
    if len(cells) < 2:
        return {}, []
    before = cells[-2]
    injected = _assignments(before) if before.lstrip().startswith(PAPERMILL_MARKER) else None
    if injected is None:  # nothing injected: the cell before is the parameters cell
        return {}, list(_assignments(before) or {})
    parameters = _assignments(cells[-3]) if len(cells) >= 3 else None
    if parameters is None:
        raise ParameterError(
            "parameters cell",
            cells[-3][:80] if len(cells) >= 3 else None,
            "the notebook's parameters cell (name = value lines) right before papermill's "
            "injected cell: is check_parameters(...) in the first code cell after it?",
        )
    return injected, list(parameters)


def _papermill_paths(injected: dict) -> tuple[Path | None, Path | None]:
    """papermill's input and output notebooks: injected, or from its command line."""
    given = [injected.get(f"PAPERMILL_{which}_PATH") for which in ("INPUT", "OUTPUT")]
    if isinstance(given[1], str) and _is_local(given[1]):
        source = Path(given[0]).expanduser().resolve() if isinstance(given[0], str) else None
        return source, Path(given[1]).expanduser().resolve()
    return _papermill_command_paths(os.getppid())


def _is_local(path: str) -> bool:
    return bool(path) and path != "-" and "://" not in path and "{" not in path


def _papermill_command_paths(pid: int) -> tuple[Path | None, Path | None]:
    """Input and output notebook of the papermill process ``pid``, if it is one (Linux)."""
    proc = Path("/proc") / str(pid)
    try:
        argv = [a.decode(errors="replace") for a in (proc / "cmdline").read_bytes().split(b"\0")]
    except OSError:
        return None, None
    arguments = _papermill_arguments([a for a in argv if a])
    if arguments is None:
        return None, None
    try:
        from papermill.cli import papermill as command

        context = command.make_context("papermill", arguments, resilient_parsing=True)
    except Exception:  # not papermill's command line after all, or another papermill
        return None, None
    if context.params.get("cwd") is None:  # papermill still runs where it was started
        try:
            started = Path(os.readlink(proc / "cwd"))
        except OSError:
            return None, None
    else:  # papermill moved to --cwd; it was started in the shell's PWD
        started = Path(_environment_variable(proc, "PWD") or "/nonexistent")
    paths = []
    for name in ("notebook_path", "output_path"):
        value = context.params.get(name)
        path = Path(value).expanduser() if isinstance(value, str) and _is_local(value) else None
        if path is not None and not path.is_absolute():
            path = started / path
        # papermill writes the output notebook before the first cell runs: both exist
        paths.append(path.resolve() if path is not None and path.is_file() else None)
    return paths[0], paths[1]


def _papermill_arguments(argv: list[str]) -> list[str] | None:
    """The arguments after ``papermill`` in ``.../papermill ...`` or ``python -m papermill``."""
    for index, argument in enumerate(argv[:3]):
        if Path(argument).name == "papermill":
            return argv[index + 1 :]
        if argument == "-m" and argv[index + 1 : index + 2] == ["papermill"]:
            return argv[index + 2 :]
    return None


def _environment_variable(proc: Path, name: str) -> str | None:
    try:
        entries = (proc / "environ").read_bytes().split(b"\0")
    except OSError:
        return None
    prefix = name.encode() + b"="
    return next((e[len(prefix) :].decode() for e in entries if e.startswith(prefix)), None)


def _inside_repository(path: Path) -> bool:
    return path.resolve().is_relative_to(REPOSITORY_ROOT)


def _scorecard_directory(injected: dict, source: Path | None, output: Path | None) -> Path | None:
    """Where the scorecard goes (``None``: the working directory); see the module."""
    working = Path.cwd()
    parameters = [name for name in injected if not name.startswith("PAPERMILL_")]
    at_home = source is not None and source.parent == working.resolve()
    if "scorecard_dir" in injected:
        folder = injected["scorecard_dir"]
        if not isinstance(folder, str) or not folder.strip():
            raise ParameterError("scorecard_dir", folder, "a folder name")
        directory = Path(folder).expanduser()
        directory.mkdir(parents=True, exist_ok=True)
    elif at_home and not parameters:  # the notebook's defaults in its own folder
        return None
    elif output is not None:
        directory = output.parent
    elif parameters and _inside_repository(working):
        raise ParameterError(
            "scorecard_dir",
            None,
            f"a folder for the scorecard of this run: the working directory {working} is in "
            "the repository, and a run with new parameters writes nothing there unless "
            "asked. Run papermill with --cwd DIR, or -p scorecard_dir DIR",
        )
    else:
        return None
    return None if directory.resolve() == working.resolve() else directory
