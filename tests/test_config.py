"""The workflow configuration is refused before any job, one line naming key, value, range."""

import copy
from pathlib import Path

import pytest
import yaml

from swimgeom.workflow.config import ConfigError, check

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "config" / "schema.yaml"
BASE = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


def with_value(path: str, value):
    config = copy.deepcopy(BASE)
    *parents, last = path.split(".")
    node = config
    for p in parents:
        node = node[p]
    node[last] = value
    return config


def test_shipped_configs_pass():
    check(BASE, SCHEMA, [ROOT / "config" / "config.yaml"])
    ci = yaml.safe_load((ROOT / "config" / "ci.yaml").read_text())
    check({**BASE, **ci}, SCHEMA, [ROOT / "config" / "ci.yaml"])


@pytest.mark.parametrize(
    "path,value,message",
    [
        ("regimes.low_re.length", float("nan"), "regimes.low_re: parameter length=nan must be"),
        ("regimes.high_re.length", float("inf"), "length = inf: inf is greater than the maximum"),
        ("purcell.amplitudes", "0:2.25:0", "must be START:STOP:STEP (step > 0)"),
        ("purcell.amplitudes", "...:.:.", "must be START:STOP:STEP"),
        ("purcell.amplitudes", "0:2:0.0000001", "give 2e+07 amplitudes, more than 10000"),
        ("purcell.amplitudes", "0:4:0.5", "must lie in [0, 3.14159] rad"),
        ("purcell.tolerance", 1.0e-300, "tolerance = 1e-300: 1e-300 is less than the minimum of"),
        ("strokes.tolerance", 0.5, "strokes.tolerance = 0.5: 0.5 is greater than the maximum"),
        ("figures.shapes", ["9.9,9.9", "0,0"], "shapes[0]: shape '9.9,9.9' lies outside"),
        ("figures.shapes", ["1;2", "0,0"], "figures.shapes[0] = '1;2': '1;2' does not match"),
        ("strokes.joint_limit", 3.2, "strokes.joint_limit = 3.2: 3.2 is greater than the maximum"),
        ("grid.optimization_points", 2, "grid.optimization_points = 2: 2 is less than the minimum"),
        ("grid.colour", "red", "config grid: Additional properties are not allowed ('colour'"),
    ],
)
def test_bad_values_are_one_line_naming_the_key(path, value, message):
    with pytest.raises(ConfigError) as e:
        check(with_value(path, value), SCHEMA)
    assert message in str(e.value) and "\n" not in str(e.value)
    assert len(str(e.value)) < 200  # never the schema


def test_grid_narrower_than_the_shapes_is_refused():
    config = with_value("grid.half_width", 1.0)
    with pytest.raises(ConfigError, match=r"purcell.amplitudes: .* must lie in \[0, 1\] rad"):
        check(config, SCHEMA)


def test_duplicate_keys_are_refused(tmp_path):
    f = tmp_path / "dup.yaml"
    f.write_text("grid:\n  half_width: 3\n  half_width: 2\n")
    with pytest.raises(ConfigError, match=r"dup.yaml: key 'half_width' appears twice \(line 3\)"):
        check(BASE, SCHEMA, [f])


def test_schema_bounds_are_the_model_parameters():
    """One source: the schema's bounds are filled in from derivation/parameters.py."""
    from swimgeom.derivation.parameters import PARAMETERS
    from swimgeom.workflow.config import with_parameter_bounds

    raw = yaml.safe_load(SCHEMA.read_text())
    assert (
        "exclusiveMinimum"
        not in raw["properties"]["regimes"]["properties"]["high_re"]["properties"]["aspect_ratio"]
    )
    schema = with_parameter_bounds(raw)
    prop = schema["properties"]["regimes"]["properties"]["high_re"]["properties"]["aspect_ratio"]
    p = PARAMETERS["high_re"]["aspect_ratio"]
    assert (prop["exclusiveMinimum"], prop["minimum"], prop["maximum"]) == (p.minimum, *p.span)
    with pytest.raises(ConfigError, match="aspect_ratio = 1: 1 is less than or equal to"):
        check(with_value("regimes.high_re.aspect_ratio", 1), SCHEMA)
