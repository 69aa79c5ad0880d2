"""The model stage's commands (`swimgeom optimize | fields | …`, model/cli.py) as an adapter:
each passes what it is given to its step unchanged, checks what it can before any work, and
defaults to the settings the workflow runs (config/config.yaml, the default study). The steps
themselves are tested against the physics elsewhere; here they are recorded, not run."""

import argparse
import io
import json
import os
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import yaml

from swimgeom.cli import main, parser
from swimgeom.derivation.parameters import canonical
from swimgeom.model import analysis, cli, explorer_data, study
from swimgeom.model.fields import Grid

ROOT = Path(__file__).resolve().parents[1]
LOW = canonical("low_re", drag_ratio=3.0)
DECOUPLED = {"hydrodynamics": "decoupled"}
STEPS = {  # the functions the commands hand their work to
    "optimize": (analysis, "run_optimize"),
    "fields": (analysis, "run_fields"),
    "shapes": (analysis, "run_shapes"),
    "sweep": (analysis, "run_sweep"),
    "strokes": (analysis, "run_optimal_strokes"),
    "study-point": (study, "run_point"),
    "study-table": (study, "run_table"),
}


@pytest.fixture(scope="module")
def coords(tmp_path_factory):
    """Optimized coordinates of the drag-ratio-3 swimmer on a 9-node grid of ±2 rad."""
    path = tmp_path_factory.mktemp("coords") / "oc.npz"
    argv = ["optimize", "low_re", "--param", "drag_ratio=3", "--points", "9"]
    assert main([*argv, "--half-width", "2", "--out", str(path)]) == 0
    return path


@pytest.fixture
def calls(monkeypatch):
    """The steps' calls, recorded as (command, positional arguments) instead of run."""
    made = []
    for command, (module, name) in STEPS.items():

        def record(*args, command=command):
            made.append((command, args))

        monkeypatch.setattr(module, name, record)
    return made


def _run(argv, capsys) -> tuple[int, str, str]:
    status = main(argv)
    out, err = capsys.readouterr()
    return status, out, err


def test_defaults_are_the_workflows():
    """Each command run without options does what the workflow runs by default."""
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    default_study = yaml.safe_load((ROOT / "config" / "studies" / "default.yaml").read_text())
    grid, purcell, strokes = config["grid"], config["purcell"], config["strokes"]
    c, o = ["--coordinates", "c.npz"], ["--out", "o"]

    def parsed(*argv):
        return vars(parser().parse_args(list(argv)))

    got = parsed("optimize", "low_re", *o)
    assert (got["points"], got["half_width"]) == (grid["optimization_points"], None)
    assert parsed("fields", "low_re", *c, *o)["points"] == grid["evaluation_points"]
    got = parsed("sweep", "low_re", *c, *o, "--summary", "s")
    assert (got["amplitudes"], got["tolerance"]) == (purcell["amplitudes"], purcell["tolerance"])
    assert got["within_grid"] is False
    got = parsed("strokes", "low_re", *c, *o)
    want = (strokes["order"], strokes["joint_limit"], strokes["tolerance"], False)
    assert (got["order"], got["joint_limit"], got["tolerance"], got["within_grid"]) == want
    got = parsed("explorer-data", "low_re", *c, *o, "--name", "n")
    assert (got["points"], got["strokes"]) == (grid["evaluation_points"], None)
    got = parsed("study-point", "low_re", *o)
    names = {
        "points": "optimization_points",
        "half_width": "half_width",
        "amplitudes": "amplitudes",
        "tolerance": "tolerance",
        "order": "stroke_order",
        "joint_limit": "joint_limit",
        "height_points": "height_points",
        "table_points": "table_points",
    }
    assert {k: got[k] for k in names} == {k: default_study["settings"][v] for k, v in names.items()}
    assert got["quantities"].split(",") == list(study.QUANTITIES) == default_study["quantities"]
    assert (got["varied"], got["param"], got["table"]) == ([], [], None)


REQUIRED = {  # each command's required options, given as the workflow gives them
    "optimize": ["low_re", "--out", "o"],
    "fields": ["low_re", "--coordinates", "c", "--out", "o"],
    "shapes": ["low_re", "--coordinates", "c", "--shape", "0,0", "--out", "o"],
    "strokes": ["low_re", "--coordinates", "c", "--out", "o"],
    "sweep": ["low_re", "--coordinates", "c", "--out", "o", "--summary", "s"],
    "explorer-data": ["low_re", "--coordinates", "c", "--name", "n", "--out", "o"],
    "study-point": ["low_re", "--out", "o"],
    "study-table": ["p.json", "--out", "o", "--meta", "m"],
}


@pytest.mark.parametrize("command", REQUIRED)
def test_a_command_without_a_required_option_is_refused(command, capsys):
    """Leaving out any one of them is refused by the parser, naming it; with all, it parses."""
    argv = REQUIRED[command]
    parser().parse_args([command, *argv])
    for k, item in enumerate(argv):
        if item.startswith("--"):
            with pytest.raises(SystemExit) as e:
                parser().parse_args([command, *argv[:k], *argv[k + 2 :]])
            assert e.value.code == 2
            assert f"the following arguments are required: {item}" in capsys.readouterr().err


def test_stated_defaults_are_the_parsers():
    """Where an option's help, as --help prints it, states its default, the parser has that
    default (None: the command resolves it, as the help says)."""
    checked = 0
    sub = next(a for a in parser()._actions if isinstance(a, argparse._SubParsersAction))
    for command, p in sub.choices.items():
        for action in p._actions:
            text = p._get_formatter()._expand_help(action) if action.help else ""
            if "(default " in text and action.default is not None and "default all" not in text:
                stated = text.split("(default ")[1].split(")")[0].split(",")[0]
                stated = {"π": str(np.pi)}.get(stated, stated)
                assert stated == str(action.default), (command, action.dest)
                checked += 1
    assert checked >= 18


def test_each_step_gets_what_it_was_given(tmp_path, coords, calls, capsys):
    c, out = ["--coordinates", str(coords)], tmp_path / "o"
    p = ["low_re", "--param", "drag_ratio=3", *c, "--out", str(out)]
    assert main(["fields", *p, "--points", "13"]) == 0
    assert main(["shapes", *p, "--shape", "0.1,0.2", "--shape=-2,2"]) == 0
    argv = ["sweep", *p, "--amplitudes", "0.5,1.5", "--tolerance", "1e-8"]
    assert main([*argv, "--summary", str(tmp_path / "s")]) == 0
    argv = ["strokes", *p, "--order", "2", "--joint-limit", "1.1", "--tolerance", "1e-9"]
    assert main(argv) == 0
    assert [command for command, _ in calls] == ["fields", "shapes", "sweep", "strokes"]
    for _, args in calls:
        assert args[:2] == ("low_re", LOW)
        loaded = args[2]
        assert (loaded.grid.points, loaded.grid.half_width) == (9, 2.0)
    assert calls[0][1][3:] == (13, out, None)
    assert calls[1][1][3:] == ([(0.1, 0.2), (-2.0, 2.0)], out, None)
    sweep = calls[2][1]
    np.testing.assert_array_equal(sweep[3], [0.5, 1.5])
    assert sweep[4:] == (1e-8, out, tmp_path / "s", None, ())
    assert calls[3][1][3:] == (2, 1.1, 1e-9, out, None)
    assert capsys.readouterr().out == ""


def test_optimize_gets_its_grid_and_table(tmp_path, calls, capsys, monkeypatch):
    """The closed forms' grid spans ±π by default; a table's grid spans the table's domain,
    up to which --half-width may reach (to rounding) and not beyond. The table is loaded
    for the parameters given (here a stand-in: loading is tested with the tables)."""
    out = tmp_path / "oc.npz"
    assert main(["optimize", "low_re", "--param", "drag_ratio=3", "--out", str(out)]) == 0
    assert calls[-1] == ("optimize", ("low_re", LOW, Grid(31, np.pi), out, None))
    limit, loaded = 1.25, []
    table = SimpleNamespace(half_width=limit)
    monkeypatch.setattr(cli, "connection", lambda *args: loaded.append(args) or table)
    high = ["optimize", "high_re", "--param", "hydrodynamics=decoupled", "--table", "t.npz"]
    assert main([*high, "--points", "5", "--out", str(out)]) == 0
    params = canonical("high_re", **DECOUPLED)
    assert loaded == [("high_re", params, Path("t.npz"))]
    assert calls[-1] == ("optimize", ("high_re", params, Grid(5, limit), out, table))
    for width in (limit * (1 + 1e-13), limit * (1 + 5e-13)):  # within 1e-12 relative
        assert main([*high, "--half-width", repr(width), "--out", str(out)]) == 0
        assert calls[-1][1][2] == Grid(31, width)
    count = len(calls)
    for width in (limit * (1 + 1e-11), 1.5 * limit):
        status, _, err = _run([*high, "--half-width", repr(width), "--out", str(out)], capsys)
        assert status == 2 and "exceeds the connection table's domain" in err
    assert len(calls) == count


def test_a_model_without_closed_form_needs_its_table_before_any_work(tmp_path, calls, capsys):
    out = str(tmp_path / "oc.npz")
    status, _, err = _run(
        ["optimize", "high_re", "--param", "hydrodynamics=decoupled", "--out", out], capsys
    )
    assert status == 2 and "hydrodynamics=decoupled has no closed form: give --table" in err
    assert calls == []


def test_the_grid_limits_amplitudes_and_joint_angles(tmp_path, coords, calls, capsys):
    """Beyond the ±2 rad grid, --within-grid leaves sweep amplitudes out (listed, and passed
    on for the summary) and brings the joint limit back to the grid; without it the sweep is
    refused before any work."""
    p = [
        "low_re",
        "--param",
        "drag_ratio=3",
        "--coordinates",
        str(coords),
        "--out",
        str(tmp_path / "o"),
    ]
    sweep = ["sweep", *p, "--amplitudes", "0.5,2.5,3,2", "--summary", str(tmp_path / "s")]
    status, out, _ = _run([*sweep, "--within-grid"], capsys)
    assert status == 0
    assert out == "[swimgeom] 2 amplitudes beyond the grid ±2 rad left out: 2.5, 3\n"
    np.testing.assert_array_equal(calls[-1][1][3], [0.5, 2.0])
    assert calls[-1][1][-1] == (2.5, 3.0)
    status, _, err = _run(sweep, capsys)
    assert status == 2 and "must lie in [0, 2] rad (the optimized-coordinate grid)" in err
    status, out, _ = _run(
        ["sweep", *p, "--amplitudes", "0.5", "--summary", "s", "--within-grid"], capsys
    )
    assert (status, out, calls[-1][1][-1]) == (0, "", ())
    strokes = ["strokes", *p, "--joint-limit", "2.5"]
    status, out, _ = _run([*strokes, "--within-grid"], capsys)
    assert status == 0 and calls[-1][1][4] == 2.0
    assert out == (
        "[swimgeom] --joint-limit 2.5 lies beyond the grid: the maximum-displacement stroke "
        "keeps |alpha_i| <= 2 rad instead\n"
    )
    for limit in ("2.5", "2"):  # passed on as given: the step refuses what lies beyond
        status, out, _ = _run(["strokes", *p, "--joint-limit", limit], capsys)
        assert (status, out, calls[-1][1][4]) == (0, "", float(limit))
    for limit in ("2", "1.1"):  # within the grid: as given, and nothing said
        status, out, _ = _run(["strokes", *p, "--joint-limit", limit, "--within-grid"], capsys)
        assert (status, out, calls[-1][1][4]) == (0, "", float(limit))


@pytest.mark.parametrize(
    "argv,message",
    [
        (["--tolerance", "0"], "--tolerance 0.0 must be in"),
        (["--amplitudes", "1:0:1"], "must be START:STOP:STEP"),
        (["--amplitudes", "x"], "must be START:STOP:STEP"),
    ],
)
def test_a_bad_sweep_option_is_refused_before_the_coordinates_are_read(
    tmp_path, calls, capsys, argv, message
):
    missing = str(tmp_path / "missing.npz")  # never read: the options fail first
    base = ["sweep", "low_re", "--coordinates", missing, "--out", "o", "--summary", "s"]
    status, _, err = _run([*base, *argv], capsys)
    assert status == 2 and message in err and "missing.npz" not in err
    assert calls == []


def test_explorer_data_records_the_case_and_its_strokes(tmp_path, coords, capsys):
    strokes = {
        "regime": "low_re",
        "parameters": LOW,
        "joint_limit": 1.25,
        "objectives": {"efficiency": {"coefficients": {"mean": [0, 0]}}},
    }
    path = tmp_path / "strokes.json"
    path.write_text(json.dumps(strokes))
    out = tmp_path / "d.js"
    p = ["low_re", "--param", "drag_ratio=3", "--coordinates", str(coords), "--out", str(out)]
    assert (
        main(["explorer-data", *p, "--name", "case", "--points", "5", "--strokes", str(path)]) == 0
    )
    name, data = explorer_data.read(out)
    assert (name, data["regime"], data["parameters"]) == ("case", "low_re", LOW)
    assert (data["optimized"]["points"], data["optimized"]["half_width"]) == (5, 2.0)
    assert data["optimal_strokes"] == {"efficiency": {"mean": [0, 0]}}
    assert data["optimal_strokes_joint_limit"] == 1.25
    assert main(["explorer-data", *p, "--name", "bare", "--points", "3"]) == 0
    name, data = explorer_data.read(out)
    assert (name, data["optimized"]["points"], data["optimal_strokes"]) == ("bare", 3, {})
    out.unlink()
    for bad, message in (
        ({**strokes, "parameters": canonical("low_re")}, "was made for other parameters"),
        ({**strokes, "regime": "high_re"}, "was made for other parameters"),
    ):
        path.write_text(json.dumps(bad))
        status, _, err = _run(["explorer-data", *p, "--name", "c", "--strokes", str(path)], capsys)
        assert status == 2 and f"{path} {message} than --param" in err
    status, _, err = _run(["explorer-data", *p, "--name", "c", "--points", "2"], capsys)
    assert status == 2 and "grid points per axis must be an integer ≥ 3, got 2" in err
    assert not out.exists()


def test_study_point_gets_its_design_and_settings(tmp_path, calls, capsys):
    out = tmp_path / "p.json"
    argv = ["study-point", "low_re", "--param", "drag_ratio=3", "--param", "link_ratio=0.5"]
    argv += ["--varied", "link_ratio", "--varied", "drag_ratio", "--varied", "link_ratio"]
    argv += ["--quantities", "purcell, efficient_stroke", "--points", "7", "--half-width", "2"]
    argv += ["--amplitudes", "0.5:1.5:0.5", "--tolerance", "1e-9", "--order", "3"]
    argv += ["--joint-limit", "1.25", "--height-points", "21", "--table-points", "9"]
    assert main([*argv, "--out", str(out)]) == 0
    ((command, args),) = calls
    assert command == "study-point"
    params = canonical("low_re", drag_ratio=3.0, link_ratio=0.5)
    given = {"link_ratio": 0.5, "drag_ratio": 3.0}  # in study order, each once
    groups = ["purcell", "efficient_stroke"]
    settings = {
        "optimization_points": 7,
        "half_width": 2.0,
        "amplitudes": "0.5:1.5:0.5",
        "tolerance": 1e-9,
        "stroke_order": 3,
        "joint_limit": 1.25,
        "height_points": 21,
        "table_points": 9,
    }
    assert args == ("low_re", params, given, groups, settings, out)
    assert list(args[2]) == ["link_ratio", "drag_ratio"]


@pytest.mark.parametrize(
    "argv,message",
    [
        (["--varied", "speed", "--varied", "colour"], "--varied speed: not a low_re parameter"),
        (
            ["--varied", "aspect_ratio", "--varied", "joint_gap"],
            "--varied aspect_ratio: the low_re model with hydrodynamics=paper has none",
        ),
        (
            ["--quantities", "purcell,speed,colour"],
            "--quantities 'speed': expected some of purcell",
        ),
        (["--points", "3"], "--points 3: optimized coordinates need at least 4 nodes"),
        (["--amplitudes", "0.5,3"], "amplitudes '0.5,3' must lie in [0, 2] rad"),
        (["--joint-limit", "2.5"], "amplitudes '2.5' must lie in [0, 2] rad"),
        (["--tolerance", "1"], "--tolerance 1.0 must be in"),
        (["--param", "drag_model=kinematic_snake"], "grid-based steps cannot use it"),
    ],
)
def test_a_bad_study_point_is_refused_before_any_work(tmp_path, calls, capsys, argv, message):
    out = tmp_path / "p.json"
    base = ["study-point", "low_re", "--half-width", "2", "--amplitudes", "0.5"]
    status, _, err = _run([*base, "--joint-limit", "1", *argv, "--out", str(out)], capsys)
    assert status == 2 and message in err
    assert calls == [] and not out.exists()


def test_study_table_gets_its_points_and_checks_its_outputs_first(tmp_path, calls, capsys):
    points = [str(tmp_path / "a.json"), str(tmp_path / "b.json")]
    out, meta = tmp_path / "t.csv", tmp_path / "m.json"
    assert (
        main(
            [
                "study-table",
                *points,
                "--along",
                "link_ratio",
                "--out",
                str(out),
                "--meta",
                str(meta),
            ]
        )
        == 0
    )
    assert calls == [("study-table", ([Path(p) for p in points], "link_ratio", out, meta))]
    assert main(["study-table", *points, "--out", str(out), "--meta", str(meta)]) == 0
    assert calls[-1][1][1] is None
    blocker = tmp_path / "file"
    blocker.write_text("x")
    for paths in ((blocker / "t.csv", meta), (out, blocker / "m.json")):
        argv = ["study-table", *points, "--out", str(paths[0]), "--meta", str(paths[1])]
        status, _, err = _run(argv, capsys)
        assert status == 2 and str(blocker) in err
    assert len(calls) == 2


def test_memory_refusal_names_the_largest_grid_that_fits(tmp_path, calls, capsys, monkeypatch):
    """At 16 kB per node, 100² nodes fit in 160 MB and 101² do not."""
    monkeypatch.setattr(cli, "_available_memory", lambda: cli.OPTIMIZE_BYTES_PER_NODE * 100**2)
    out = str(tmp_path / "oc.npz")
    assert main(["optimize", "low_re", "--points", "100", "--out", out]) == 0
    assert calls[-1][1][2] == Grid(100, np.pi)
    status, _, err = _run(["optimize", "low_re", "--points", "101", "--out", out], capsys)
    assert status == 2 and len(calls) == 1
    assert (
        "--points 101: the optimization needs about 0.152 GiB (≈16 kB per node), 0.149 GiB "
        "are available: use at most 100 points" in err
    )
    status, _, err = _run(["optimize", "low_re", "--points", "4", "--out", out], capsys)
    assert status == 0 and calls[-1][1][2] == Grid(4, np.pi)


class _Meminfo:
    def __init__(self, text):
        self.text = text

    def __call__(self, path):
        assert path == "/proc/meminfo"
        if self.text is None:
            raise OSError("no /proc")
        return io.StringIO(self.text)


def test_available_memory_is_the_kernels_estimate_or_all_memory(monkeypatch):
    monkeypatch.setattr(
        cli, "open", _Meminfo("MemTotal: 9 kB\nMemAvailable:    2048 kB\n"), raising=False
    )
    assert cli._available_memory() == 2048 * 1024
    everything = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    for text in (None, "MemTotal: 9 kB\n", "MemAvailable: lots kB\n", "garbage\n"):
        monkeypatch.setattr(cli, "open", _Meminfo(text), raising=False)
        assert cli._available_memory() == everything
