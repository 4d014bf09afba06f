"""chassis_lib.params and the truck loader: parameter files are validated on load."""

import math
import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from chassis_lib.params import read_table, read_toml
from chassis_lib.validation import ParameterError
from chassis_lib.vehicles.offroad_truck import TruckParameters, load_truck

GOOD = (
    '{ symbol = "r", description = "Wheel radius", value = 0.6, unit = "m", '
    'source = "stefanow2025 Table 1", status = "paper" }'
)


def write(tmp_path: Path, body: str) -> Path:
    path = tmp_path / "table.toml"
    path.write_text(body)
    return path


def test_table1_default_parameters() -> None:
    """stefanow2025 Table 1, converted to SI (percentages become fractions)."""
    truck = load_truck()
    assert truck.vehicle_speed == 2.0
    assert truck.final_drive_ratio == 5.0
    assert truck.wheel_radius == 0.6
    assert truck.time_step == 1e-4
    assert truck.simulation_time == 20.0
    assert truck.front_axle_inertia == truck.rear_axle_inertia == 25.0
    assert truck.wheel_width == 0.3
    assert truck.drawbar_pull == 10_000.0
    assert truck.differential_friction == 0.05
    assert truck.vehicle_weight == 100_000.0
    assert truck.torque_bias == pytest.approx(0.5)
    assert truck.load_ratio == pytest.approx(0.5)
    assert truck.table is not None
    assert all(e.source == "stefanow2025 Table 1" for e in truck.table.entries.values())


def test_truck_is_frozen_and_validated() -> None:
    truck = load_truck()
    with pytest.raises(AttributeError):
        truck.wheel_radius = 1.0  # type: ignore[misc]
    values = {
        name: getattr(truck, name)
        for name in TruckParameters.__dataclass_fields__
        if name != "table"
    }
    with pytest.raises(ParameterError, match=r"'truck.differential_friction' = 1.0.*\[0, 1\)"):
        TruckParameters(**{**values, "differential_friction": 1.0})
    with pytest.raises(ParameterError, match=r"'truck.torque_bias' = 1\.2"):
        TruckParameters(**{**values, "torque_bias": 1.2})


@pytest.mark.parametrize(
    ("entry", "match"),
    [
        (
            '{ symbol = "r", value = 0.6, unit = "m", source = "x", status = "paper" }',
            "description",
        ),
        (GOOD.replace('"m"', '"furlong"'), r"radius\.unit' = 'furlong'"),
        (GOOD.replace('"paper"', '"guessed"'), r"radius\.status' = 'guessed'"),
        (GOOD.replace('"paper"', '"assumed"'), r"radius\.note.*a reason"),
        (GOOD.replace("0.6", '"0.6"'), r"radius\.value' = '0\.6'"),
        (GOOD.replace("status", "colour"), "status"),
    ],
)
def test_malformed_entry_names_file_section_and_key(tmp_path: Path, entry: str, match: str) -> None:
    path = write(tmp_path, f"[values]\nwheel_radius = {entry}\n")
    with pytest.raises(ParameterError, match=match) as info:
        read_table(read_toml(path)["values"], "table.toml:[values]")
    assert "table.toml:[values].wheel_radius" in str(info.value)


def test_invalid_toml_names_the_file(tmp_path: Path) -> None:
    path = write(tmp_path, "[values\n")
    with pytest.raises(ParameterError, match=r"table\.toml"):
        read_toml(path)


def test_truck_file_with_a_missing_entry(tmp_path: Path) -> None:
    path = write(tmp_path, f"[values]\nwheel_radius = {GOOD}\n")
    with pytest.raises(ParameterError, match=r"entries for .*vehicle_speed"):
        load_truck(path)


def test_truck_file_with_an_out_of_range_value(tmp_path: Path) -> None:
    text = (Path(__file__).parents[1] / "data/stefanow2025/truck.toml").read_text()
    path = write(tmp_path, text.replace("value = 0.05", "value = -0.05"))
    with pytest.raises(ParameterError, match=r"differential_friction' = -0\.05"):
        load_truck(path)


def test_read_section_names_the_file_and_section_of_a_bad_entry(tmp_path: Path) -> None:
    """The shared loader step of every parameter file: the entry at fault is named as
    <file>:[<section>].<key>."""
    from chassis_lib.params import read_section

    path = tmp_path / "set.toml"
    path.write_text(
        '[values]\nmass = { symbol = "m", description = "Mass", value = "heavy", unit = "kg", '
        'source = "test", status = "assumed" }\n'
    )
    with pytest.raises(ParameterError, match=r"set\.toml:\[values\]\.mass"):
        read_section(path)


# --- Files that are not what they claim (issue 13) --------------------------------------


@pytest.fixture
def data_copy(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A copy of data/ that the library reads instead (CHASSIS_DATA_DIR)."""
    import shutil

    folder = tmp_path / "data"
    shutil.copytree(Path(__file__).parents[1] / "data", folder)
    monkeypatch.setenv("CHASSIS_DATA_DIR", str(folder))
    return folder


def _replace_value(path: Path, key: str, value: str) -> None:
    import re

    text = path.read_text()
    edited, count = re.subn(
        rf"^({key} = \{{[^}}]*value = )[^,]+,", rf"\g<1>{value},", text, flags=re.M
    )
    assert count >= 1, key
    path.write_text(edited)


def test_the_two_papers_truck_files_are_told_apart(data_copy: Path) -> None:
    """Both papers have a truck.toml: messages name the file relative to data/."""
    from chassis_lib.vehicles import quarter_truck

    stefanow = data_copy / "stefanow2025" / "truck.toml"
    _replace_value(stefanow, "vehicle_weight", "-5")
    with pytest.raises(
        ParameterError,
        match=r"'stefanow2025/truck\.toml:\[values\]\.vehicle_weight' = -5\.0 N .*\(0, inf\) N",
    ):
        load_truck(stefanow)
    centramatic = data_copy / "centramatic" / "truck.toml"
    _replace_value(centramatic, "axle_load", "-34000")
    with pytest.raises(
        ParameterError, match=r"'centramatic/truck\.toml:\[drive\]\.axle_load' = -34000\.0 lb"
    ):
        quarter_truck.load_quarter_truck(centramatic)


@pytest.mark.parametrize(
    ("key", "value", "match"),
    [
        # the value as written, in the file's unit, not the SI value
        ("vehicle_weight", "1e300", r"vehicle_weight' = 1e\+300 N .*at most 1e\+08 N"),
        ("wheel_radius", "2e20", r"wheel_radius' = 2e\+20 m .*at most"),
        ("vehicle_weight", "nan", r"vehicle_weight\.value' = nan"),
        ("vehicle_weight", "inf", r"vehicle_weight\.value' = inf"),
        ("vehicle_weight", '"heavy"', r"vehicle_weight\.value' = 'heavy'"),
        ("vehicle_weight", "true", r"vehicle_weight\.value' = True"),
    ],
)
def test_impossible_values_are_refused_at_load_time(
    data_copy: Path, key: str, value: str, match: str
) -> None:
    path = data_copy / "stefanow2025" / "truck.toml"
    _replace_value(path, key, value)
    with pytest.raises(ParameterError, match=match) as info:
        load_truck(path)
    assert "stefanow2025/truck.toml" in str(info.value)


def test_a_percent_entry_out_of_range_is_said_in_percent(data_copy: Path) -> None:
    from chassis_lib.vehicles import quarter_truck

    path = data_copy / "centramatic" / "truck.toml"
    _replace_value(path, "damper_degradation", "130")
    with pytest.raises(
        ParameterError,
        match=r"'centramatic/truck\.toml:\[scenario\]\.damper_degradation' = 130\.0 % .*"
        r"\[0, 100\) %",
    ):
        quarter_truck.load_quarter_truck(path)


def test_bytes_that_are_not_utf8_name_the_file_and_line(tmp_path: Path) -> None:
    from chassis_lib.params import DataFileError

    path = tmp_path / "latin1.toml"
    path.write_bytes(f"[values]\nwheel_radius = {GOOD}\n# r\xe9sum\xe9\n".encode("latin-1"))
    with pytest.raises(DataFileError, match=r"latin1\.toml.*UTF-8.*0xe9 on line 3"):
        read_toml(path)


def test_truncated_file_names_the_file(tmp_path: Path) -> None:
    text = (Path(__file__).parents[1] / "data/stefanow2025/truck.toml").read_text()
    path = write(tmp_path, text[: len(text) // 2])
    with pytest.raises(ParameterError, match=r"table\.toml.*valid TOML"):
        load_truck(path)
    # cut at a line end: valid TOML, but entries are missing
    path = write(tmp_path, text[: text.index("vehicle_weight")])
    with pytest.raises(ParameterError, match=r"table\.toml:\[values\].*entries for"):
        load_truck(path)
    path = write(tmp_path, "")
    with pytest.raises(ParameterError, match=r"table\.toml:\[values\].*non-empty table"):
        load_truck(path)


def test_a_directory_or_no_path_is_named(tmp_path: Path) -> None:
    with pytest.raises(ParameterError, match=r"directory.*a TOML file, not a directory"):
        load_truck(tmp_path)
    with pytest.raises(ParameterError, match=r"'path' = None"):
        read_toml(None)  # type: ignore[arg-type]
    with pytest.raises(FileNotFoundError, match=r"missing\.toml not found"):
        read_toml(tmp_path / "missing.toml")


def test_as_printed_is_a_flag_not_a_truthy_string() -> None:
    """load_soil(as_printed="no") loaded the soil table with the paper's typo."""
    from chassis_lib.soil import load_soil

    with pytest.raises(ParameterError, match=r"'as_printed' = 'no'.*True or False"):
        load_soil("sandy_loam", as_printed="no")  # type: ignore[arg-type]
    assert load_soil("sandy_loam", as_printed=True).k_c == 527_000.0


def test_every_shipped_value_is_inside_the_plausibility_bounds() -> None:
    """MAGNITUDE_LIMITS refuses no value of data/: every parameter table reads."""
    from chassis_lib.paths import data_dir

    tables = 0

    def walk(node: dict, origin: str) -> None:
        nonlocal tables
        entries = {k: v for k, v in node.items() if isinstance(v, dict) and "value" in v}
        if entries:
            read_table(entries, origin)
            tables += 1
        for key, value in node.items():
            if isinstance(value, dict) and "value" not in value:
                walk(value, f"{origin}.{key}")

    for path in sorted(data_dir().rglob("*.toml")):
        if path.name != "published.toml":
            walk(read_toml(path), path.name)
    assert tables >= 20


NUMBERS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 1e300, -1e300, 5e-324, 1e20, 1e8]),
)


def _toml_number(value: float) -> str:
    if math.isnan(value):
        return "nan"
    if math.isinf(value):
        return "inf" if value > 0 else "-inf"
    return repr(value)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_hypothesis_loaders_give_a_named_error_or_finite_parameters(data: st.DataObject) -> None:
    """Random finite and non-finite values in random entries of the truck files: the
    loaders either name the entry (file, section, key) or return finite parameters."""
    import tempfile
    from dataclasses import fields

    from chassis_lib.vehicles import quarter_truck

    loaders = {
        "stefanow2025/truck.toml": load_truck,
        "centramatic/truck.toml": quarter_truck.load_quarter_truck,
    }
    name = data.draw(st.sampled_from(sorted(loaders)))
    original = (Path(__file__).parents[1] / "data" / name).read_text()
    keys = re.findall(r"^(\w+) = \{", original, flags=re.M)
    key = data.draw(st.sampled_from(keys))
    value = data.draw(NUMBERS)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "truck.toml"
        path.write_text(original)
        _replace_value(path, key, _toml_number(value))
        try:
            loaded, named = loaders[name](path), None
        except ParameterError as error:
            loaded, named = None, error.name
    if named is not None:
        assert key in named
        assert "truck.toml" in named
        return
    for item in fields(loaded):
        field_value = getattr(loaded, item.name)
        if isinstance(field_value, float):
            assert math.isfinite(field_value), item.name
