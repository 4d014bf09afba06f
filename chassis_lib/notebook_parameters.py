"""The declared types and ranges of the notebooks' parameters, and the check made from them.

Every notebook's parameters are declared once, as data, in ``data/notebooks/<paper>.toml``:
a table per notebook (its file name without ``.ipynb``), one line per parameter, in the
order of the notebook's ``parameters`` cell::

    [fig13_potentials]
    road_class = { kind = "choice", choices = "road_classes_or_smooth" }
    seed = { kind = "int", low = 0 }
    dt = { kind = "real", low = 1e-4, high = "two_track_max_step", unit = "s" }
    co2_equivalent = { kind = "real", low = 0.0, high = 500.0, low_open = true, unit = "g/MJ" }
    scheduler = { kind = "scheduler" }

The notebook's validation cell (the first code cell after its ``parameters`` cell) is
generated from it: one call,
``notebook_run = check_parameters("tum2016/fig13_potentials", globals())``
(:func:`chassis_lib.notebook.check_parameters`), which validates every declared parameter
in the notebook's namespace with the matching :mod:`chassis_lib.validation` helper and
writes the validated value back (a ``float`` for a real, a tuple for a list).

Kinds (:data:`KINDS`) and their keys:

``real``
    ``low``, ``high``, ``low_open``, ``high_open``, ``unit``;
``int``
    ``low``, ``high`` (closed);
``bool``
    none;
``choice``
    ``choices``: a list of strings or the name of a list of :data:`CHOICE_LISTS`;
``choices``
    a list of names from ``choices``; ``min_length`` (default 1), ``must_contain``;
``reals``
    a list of reals: the keys of ``real``, ``min_length`` (default 1), ``must_contain``;
``scheduler``
    ``""`` or a dask scheduler address (:func:`chassis_lib.cluster.require_scheduler`).

A bound (``low``, ``high``) is a number, the name of a parameter declared before it in the
same notebook (e.g. ``high = "drawbar_pull_max"``: the bound is that parameter's validated
value), or the name of a library constant of :data:`NAMED_LIMITS`. ``must_contain`` lists
values a list must hold because the notebook's comparison with the paper reads them (e.g.
the paper's speed 57.5 mph).

A file that does not say what it should (an unknown kind or key, a bound naming nothing
known, a choice list of no strings) is refused with a
:class:`~chassis_lib.params.DataFileError` naming the file and the entry.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, MutableMapping
from dataclasses import dataclass
from functools import cache
from numbers import Real

from chassis_lib.cluster import require_scheduler
from chassis_lib.params import DataFileError, read_toml
from chassis_lib.paths import data_dir
from chassis_lib.validation import (
    ParameterError,
    require_bool,
    require_choice,
    require_int,
    require_real,
    require_real_sequence,
    require_sequence_of_choices,
)

__all__ = [
    "CHOICE_LISTS",
    "KINDS",
    "NAMED_LIMITS",
    "DeclaredParameter",
    "declared_parameters",
    "validate_declared",
]

#: Kind -> the keys a declaration of that kind may have besides ``kind``.
KINDS = {
    "real": ("low", "high", "low_open", "high_open", "unit"),
    "int": ("low", "high"),
    "bool": (),
    "choice": ("choices",),
    "choices": ("choices", "min_length", "must_contain"),
    "reals": ("low", "high", "low_open", "high_open", "unit", "min_length", "must_contain"),
    "scheduler": (),
}


def _soils() -> tuple[str, ...]:
    from chassis_lib.soil import soil_names

    return tuple(soil_names())


def _drive_cycles() -> tuple[str, ...]:
    from chassis_lib.road import cycle_names

    return tuple(cycle_names())


def _road_classes() -> tuple[str, ...]:
    from chassis_lib.road.iso8608 import ROAD_CLASSES

    return tuple(ROAD_CLASSES)


def _driving_styles() -> tuple[str, ...]:
    from chassis_lib.studies.tum2016 import DRIVING_STYLES

    return tuple(DRIVING_STYLES)


def _quarter_truck_axles() -> tuple[str, ...]:
    from chassis_lib.vehicles.quarter_truck import AXLES

    return tuple(AXLES)


def _shear_displacement_models() -> tuple[str, ...]:
    from chassis_lib.soil.wheel import SHEAR_DISPLACEMENTS

    return tuple(SHEAR_DISPLACEMENTS)


def _two_track_vehicles() -> tuple[str, ...]:
    from chassis_lib.vehicles.two_track import VEHICLES

    return tuple(VEHICLES)


def _tyre_files() -> tuple[str, ...]:
    from chassis_lib.tire import tyre_names

    return (*tyre_names(), "visio_m_115_70R16")


def _reference_tyres() -> tuple[str, ...]:
    from chassis_lib.tire import REFERENCE_TYRES

    return tuple(REFERENCE_TYRES)


def _two_track_channels_and_total() -> tuple[str, ...]:
    from chassis_lib.vehicles.two_track import LOSS_CHANNELS

    return (*LOSS_CHANNELS, "chassis total")


def _two_track_chassis_parameters() -> tuple[str, ...]:
    from chassis_lib.vehicles.two_track import load_vehicle

    return tuple(load_vehicle().chassis.table.entries)


#: Name -> the list of choices it stands for, computed when a notebook declares it (so a
#: notebook imports only what its own parameters need).
CHOICE_LISTS: dict[str, Callable[[], tuple[str, ...]]] = {
    "soils": _soils,
    "drive_cycles": _drive_cycles,
    "road_classes": _road_classes,
    "road_classes_or_smooth": lambda: (*_road_classes(), "smooth"),
    "driving_styles": _driving_styles,
    "quarter_truck_axles": _quarter_truck_axles,
    "shear_displacement_models": _shear_displacement_models,
    "two_track_vehicles": _two_track_vehicles,
    "tyre_files": _tyre_files,
    "reference_tyres": _reference_tyres,
    "two_track_channels_and_total": _two_track_channels_and_total,
    "two_track_chassis_parameters": _two_track_chassis_parameters,
}


def _two_track_max_step() -> float:
    from chassis_lib.vehicles.two_track import MAX_STEP

    return MAX_STEP


#: Name -> a library constant a bound may name (the model's own limit, not a copy of it).
NAMED_LIMITS: dict[str, Callable[[], float]] = {"two_track_max_step": _two_track_max_step}


@dataclass(frozen=True)
class DeclaredParameter:
    """One notebook parameter as declared in ``data/notebooks/<paper>.toml``.

    Attributes
    ----------
    name : str
        The parameter's name in the notebook.
    kind : str
        One of :data:`KINDS`.
    low, high : float, str or None
        Bounds: a number, an earlier parameter's name or a :data:`NAMED_LIMITS` name.
    low_open, high_open : bool
        Whether the bound is excluded (``real`` and ``reals``).
    unit : str
        Unit shown in an error message (the notebook's unit, e.g. ``mph``).
    choices : tuple of str or str
        The allowed names, or the name of a :data:`CHOICE_LISTS` list.
    min_length : int
        Least number of entries of a list.
    must_contain : tuple
        Values a list must hold.
    """

    name: str
    kind: str
    low: float | str | None = None
    high: float | str | None = None
    low_open: bool = False
    high_open: bool = False
    unit: str = ""
    choices: tuple[str, ...] | str = ()
    min_length: int = 1
    must_contain: tuple = ()

    def validate(self, value: object, earlier: Mapping[str, object]) -> object:
        """The validated ``value`` (raises :class:`ParameterError` naming the parameter).

        ``earlier`` holds the validated values of the parameters declared before this one
        (for a bound that names one of them).
        """
        name = self.name
        if self.kind == "bool":
            return require_bool(name, value)
        if self.kind == "scheduler":
            return require_scheduler(name, value)
        if self.kind in ("choice", "choices"):
            choices = (
                CHOICE_LISTS[self.choices]() if isinstance(self.choices, str) else self.choices
            )
            if self.kind == "choice":
                return require_choice(name, value, choices)
            validated = require_sequence_of_choices(
                name, value, choices, min_length=self.min_length
            )
            return self._containing(validated)
        low, high = self._bound(self.low, earlier), self._bound(self.high, earlier)
        if self.kind == "int":
            return require_int(name, value, low=low, high=high)
        interval = {"low": low, "high": high, "low_open": self.low_open}
        interval |= {"high_open": self.high_open, "unit": self.unit}
        if self.kind == "real":
            return require_real(name, value, **interval)
        return self._containing(
            require_real_sequence(name, value, min_length=self.min_length, **interval)
        )

    def _bound(self, bound: float | str | None, earlier: Mapping[str, object]):
        if not isinstance(bound, str):
            return bound
        return earlier[bound] if bound in earlier else NAMED_LIMITS[bound]()

    def _containing(self, values: tuple) -> tuple:
        missing = [item for item in self.must_contain if item not in values]
        if missing:
            needed = ", ".join(repr(item) for item in self.must_contain)
            raise ParameterError(self.name, list(values), f"a list that contains {needed}")
        return values


#: Keys of a declaration that are not bounds or choices: their type and its description.
_FLAG_TYPES = (
    ("low_open", bool, "true or false"),
    ("high_open", bool, "true or false"),
    ("unit", str, "a unit name"),
    ("min_length", int, "an integer"),
    ("must_contain", list, "a list of values"),
)


def _declaration(origin: str, name: str, raw: object, earlier: tuple[str, ...]):
    where = f"{origin}.{name}"
    if not isinstance(raw, Mapping) or raw.get("kind") not in KINDS:
        raise DataFileError(where, raw, "{ kind = one of " + ", ".join(KINDS) + ", ... }")
    keys = KINDS[raw["kind"]]
    unknown = [key for key in raw if key != "kind" and key not in keys]
    if unknown:
        raise DataFileError(f"{where}.{unknown[0]}", raw[unknown[0]], "one of: " + ", ".join(keys))
    for side in ("low", "high"):
        bound = raw.get(side)
        known = bound in earlier or bound in NAMED_LIMITS
        if isinstance(bound, str) and not known:
            raise DataFileError(
                f"{where}.{side}",
                bound,
                "a number, an earlier parameter of the notebook or one of "
                + ", ".join(NAMED_LIMITS),
            )
        if not (bound is None or isinstance(bound, str | Real)) or isinstance(bound, bool):
            raise DataFileError(f"{where}.{side}", bound, "a number or a name")
    choices = raw.get("choices", ())
    if "choices" not in keys:
        choices = ()
    elif isinstance(choices, str):
        if choices not in CHOICE_LISTS:
            raise DataFileError(f"{where}.choices", choices, "one of " + ", ".join(CHOICE_LISTS))
    elif isinstance(choices, list) and choices and all(isinstance(c, str) for c in choices):
        choices = tuple(choices)
    else:
        raise DataFileError(
            f"{where}.choices", choices, "a non-empty list of names, or the name of a list"
        )
    for key, allowed, described in _FLAG_TYPES:
        if key in raw and not isinstance(raw[key], allowed):
            raise DataFileError(f"{where}.{key}", raw[key], described)
    fields = {key: value for key, value in raw.items() if key not in ("kind", "choices")}
    if "must_contain" in fields:
        fields["must_contain"] = tuple(fields["must_contain"])
    return DeclaredParameter(name=name, kind=raw["kind"], choices=choices, **fields)


def _parse_tables(tables: Mapping[str, object], origin: str):
    """Notebook -> name -> DeclaredParameter, from a declaration file's tables."""
    declarations = {}
    for notebook, table in tables.items():
        if not isinstance(table, Mapping):
            raise DataFileError(f"{origin}:[{notebook}]", table, "a table of parameters")
        declared: dict[str, DeclaredParameter] = {}
        for name, raw in table.items():
            declared[name] = _declaration(f"{origin}:[{notebook}]", name, raw, tuple(declared))
        declarations[notebook] = declared
    return declarations


@cache
def _paper_declarations(paper: str) -> dict[str, dict[str, DeclaredParameter]]:
    return _parse_tables(
        read_toml(data_dir() / "notebooks" / f"{paper}.toml"), f"notebooks/{paper}.toml"
    )


def declared_parameters(notebook: str) -> dict[str, DeclaredParameter]:
    """The declared parameters of a notebook, in the order of its parameters cell.

    Parameters
    ----------
    notebook : str
        ``"<paper>/<notebook file name without .ipynb>"``, e.g. ``"tum2016/fig13_potentials"``.

    Returns
    -------
    dict of str to DeclaredParameter

    Raises
    ------
    ParameterError
        If the paper has no declaration file or the file no table for the notebook.
    """
    paper, _, stem = notebook.partition("/")
    if not stem or not (data_dir() / "notebooks" / f"{paper}.toml").is_file():
        raise ParameterError(
            "notebook", notebook, "'<paper>/<notebook>' of a paper in data/notebooks/"
        )
    declarations = _paper_declarations(paper)
    if stem not in declarations:
        raise ParameterError(
            "notebook",
            notebook,
            f"one of the notebooks of data/notebooks/{paper}.toml: " + ", ".join(declarations),
        )
    return declarations[stem]


def validate_declared(notebook: str, namespace: MutableMapping[str, object]) -> dict[str, object]:
    """Validate a notebook's declared parameters in ``namespace`` and write them back.

    Parameters
    ----------
    notebook : str
        As for :func:`declared_parameters`.
    namespace : dict
        The notebook's global namespace (``globals()``), holding the parameters.

    Returns
    -------
    dict
        Name -> validated value, in declaration order.

    Raises
    ------
    ParameterError
        For the first parameter whose value is not allowed (naming it, its value and the
        allowed range), or for a declared parameter the namespace does not hold.
    """
    validated: dict[str, object] = {}
    for name, declaration in declared_parameters(notebook).items():
        if name not in namespace:
            raise ParameterError(
                name,
                None,
                f"a value assigned in the parameters cell of {notebook} (declared in "
                f"data/notebooks/{notebook.partition('/')[0]}.toml)",
            )
        validated[name] = declaration.validate(namespace[name], validated)
    namespace.update(validated)
    return validated
