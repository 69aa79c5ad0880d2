"""Design studies: configuration checks, point names, the optimum finder, one point's
quantities against independent evaluations, and the table's determinism."""

import json
import re
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from swimgeom.model import optimal, purcell, study
from swimgeom.model.connection import connection
from swimgeom.model.coordinates import optimize
from swimgeom.model.fields import Grid
from swimgeom.workflow.config import ConfigError
from swimgeom.workflow.studies import load, point_name

ROOT = Path(__file__).resolve().parents[1]
CI_STUDY = ROOT / "config/studies/ci.yaml"


def write_study(tmp_path: Path, **changes) -> Path:
    data = yaml.safe_load(CI_STUDY.read_text())
    for key, value in changes.items():
        if value is None:
            data.pop(key, None)
        else:
            data[key] = value
    path = tmp_path / "trial.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_the_shipped_studies_load():
    default = load(ROOT / "config/studies/default.yaml")
    assert len(default.points) == 20 * 6 and default.varied == ["link_ratio", "drag_ratio"]
    assert load(CI_STUDY).optimum_along == "link_ratio"


@pytest.mark.parametrize(
    "changes,message",
    [
        ({"grid": {"link_ratio": [1, -2]}}, "link_ratio=-2 must be > 0"),
        ({"grid": {"link_ratio": [1], "drag_ratoi": [2]}}, "drag_ratoi"),
        ({"quantities": ["purcell", "speed"]}, "'speed' is not one of"),
        ({"parameters": {"link_ratio": 1}}, "'link_ratio' is both fixed and varied"),
        ({"optimum_along": "aspect_ratio"}, "optimum_along 'aspect_ratio' is not a varied"),
        ({"colour": "red"}, "'colour' was unexpected"),
        (
            {"parameters": {"hydrodynamics": "coupled"}, "grid": {"link_ratio": [2]}},
            "point link_ratio-2.0: parameter link_ratio=2 applies to hydrodynamics=paper only",
        ),
        ({"settings": {**load(CI_STUDY).settings, "half_width": 0.8}}, "half_width 0.8 < 1"),
        ({"settings": {**load(CI_STUDY).settings, "tolerance": 0}}, "settings.tolerance 0"),
    ],
)
def test_a_bad_study_is_refused_with_one_message(tmp_path, changes, message):
    with pytest.raises(ConfigError) as info:
        load(write_study(tmp_path, **changes))
    text = str(info.value)
    assert message in text and "\n" not in text and text.startswith("study trial")


def test_point_names_do_not_move_when_points_are_added(tmp_path):
    small = load(write_study(tmp_path, grid={"link_ratio": [0.5, 1], "drag_ratio": [2]}))
    big = load(write_study(tmp_path, grid={"link_ratio": [0.5, 0.7, 1], "drag_ratio": [2, 3]}))
    assert set(small.points) < set(big.points)
    assert point_name({"link_ratio": 0.5, "drag_ratio": 2}, ["link_ratio", "drag_ratio"]) == (
        "link_ratio-0.5_drag_ratio-2.0"
    )


LAMBDAS = [0.5, 0.8, 1.0, 1.5, 2.0, 3.0]


def _skewed_peak(x, top):
    """A smooth peak at x = top in log x, skewed so that a parabola through three samples is
    not exact."""
    u = np.log(np.asarray(x) / top)
    return np.exp(-(u**2)) * (1 + 0.2 * u)


def test_optimum_of_a_known_curve():
    """A smooth peak sampled as the default study samples λ: the vertex lands within the
    accuracy it reports, and that accuracy is below 1 %."""
    x = np.array([0.25, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 1.2, 1.4, 1.7, 2, 2.5, 3])
    u, top = np.log(x), np.log(1.37)
    y = _skewed_peak(x, 1.37)
    true = np.exp(top + (np.sqrt(1 + 2 * 0.2**2) - 1) / (2 * 0.2))  # root of the derivative
    found = study.optimum(x, y)
    assert abs(found["argmax"] / true - 1) <= 2 * found["relative_accuracy"]
    assert found["relative_accuracy"] < 0.01
    assert study.optimum(x, np.exp(u)) is None  # maximum at the end: no bracket
    assert study.optimum(x, -u) is None  # nor at the start


@pytest.mark.slow  # a whole point: sweep, two stroke optimizations
def test_a_point_against_independent_evaluations():
    """Equal links reproduce the paper's Purcell peak; the reported peak is where dΔx/da
    vanishes and beats its neighbours; the maximum-displacement stroke stays in the limit."""
    settings = {**load(CI_STUDY).settings, "optimization_points": 15, "height_points": 41}
    params = {"link_ratio": 1.4, "drag_ratio": 3.0}
    got = study.evaluate("low_re", params, list(study.QUANTITIES), settings, lambda m: None)
    q = got["quantities"]
    n = connection("low_re", params)
    peak = q["purcell_peak_amplitude"]
    assert abs(purcell.displacement(n, peak, 1.0, 1e-12)[1]) < 1e-7
    for a in (peak - 0.01, peak + 0.01):
        assert purcell.displacement(n, a, 1.0, 1e-12)[0] < q["purcell_peak_dx"]
    assert abs(purcell.displacement(n, q["purcell_reversal_amplitude"], 1.0, 1e-12)[0]) < 1e-9
    assert 0 < q["max_displacement_distance"] and 0 < q["efficient_stroke_d_over_s"]
    assert set(got["timing"]) >= {"purcell_samples", "height_table", "efficient_stroke"}


@pytest.mark.slow  # five small points: 20–40 s
def test_a_point_in_body_lengths_and_inside_its_range():
    """Lengths come out in body lengths: a swimmer twice as long has the same Purcell
    quantities, stroke distances and BVI error, and d/S falls by 2^(3/2) (S, the metric path
    length, scales as L^(3/2)). The sweep reaches the shape range's edge (2.5 rad, where it
    brackets the reversal at 2.05); the BVI error is the optimized frame's at 1 rad; the best
    stroke beats the best circle; the joint limit binds the displacement, capped at the range."""
    settings = {
        "optimization_points": 9,
        "half_width": 2.5,
        "amplitudes": "0.5:2.5:0.5",
        "tolerance": 1e-8,
        "stroke_order": 1,
        "joint_limit": 1.0,
        "height_points": 21,
    }
    params = {"link_ratio": 1.4, "drag_ratio": 3.0}

    def evaluate(groups=tuple(study.QUANTITIES), **changes):
        point = {**params, **changes.pop("params", {})}
        return study.evaluate("low_re", point, groups, {**settings, **changes}, lambda m: None)

    t0 = time.perf_counter()
    first = evaluate()
    elapsed = time.perf_counter() - t0
    laps = list(first["timing"].values())  # the parts, one after another: they add up
    assert min(laps) > 0 and sum(laps) == pytest.approx(elapsed, rel=0.05)
    one, two = first["quantities"], evaluate(params={"length": 2.0})["quantities"]
    for name, value in one.items():
        scale = 2**-1.5 if name == "efficient_stroke_d_over_s" else 1.0
        assert two[name] == pytest.approx(scale * value, rel=1e-5), name
    assert 2.0 < one["purcell_reversal_amplitude"] < 2.1

    n = connection("low_re", params)
    coords = optimize(n, Grid(9, 2.5))
    exact = purcell.displacement(n, 1.0, 1.0, 1e-8)[0]
    error = abs(purcell.bvi(coords, n, 1.0, 1.0, 1e-8)[0] / exact - 1)
    assert one["bvi_error_at_1rad"] == pytest.approx(error, rel=1e-5)
    circle = optimal.best_circle_and_square(n, coords, 1e-8, 2.4)["best_circle"]
    assert one["efficient_stroke_d_over_s"] > circle["efficiency"]

    reach = [
        evaluate(["max_displacement_stroke"], joint_limit=b)["quantities"][
            "max_displacement_distance"
        ]
        for b in (2.5, 3.0)
    ]
    assert reach[0] == reach[1] > 1.2 * one["max_displacement_distance"]


def test_a_point_reranks_the_displacement_searchs_best_optima_exactly(monkeypatch):
    """The estimate ranks the searches' optima; exact integration decides among the best
    RERANKED of the displacement search (the best exact distance wins, also from the last of
    them, not from beyond) and takes the efficiency search's best as it is. The efficiency
    search stays inside the grid, the displacement search inside the joint limit. Exact
    integration runs to the tolerance in body lengths; distances come back in body lengths."""
    distance = [0.1, 0.3, 0.2, 0.25, 0.1, 0.5, 0.9, 0.1]  # by the estimate's rank
    efficiency = [0.2, 0.4, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]
    assert study.RERANKED == 6
    calls = []

    def optimize_stroke(objective, kind, bound):
        calls.append((kind, bound))
        return {"candidates": [np.array([[k, 0.0], [0.1, 0.0], [0.0, 0.1]]) for k in range(8)]}

    def exact_evaluation(numeric, coords, stroke, tol):
        assert tol == pytest.approx(1e-8 * 2.0, rel=1e-15, abs=0)  # 1e-8 body lengths of length 2
        k = int(stroke.mean[0])
        return {"distance": distance[k], "efficiency": efficiency[k]}

    monkeypatch.setattr(optimal, "optimize_stroke", optimize_stroke)
    monkeypatch.setattr(optimal, "exact_evaluation", exact_evaluation)
    settings = {
        "optimization_points": 7,
        "half_width": 2.5,
        "tolerance": 1e-8,
        "stroke_order": 1,
        "joint_limit": 1.0,
        "height_points": 11,
    }
    groups = ["efficient_stroke", "max_displacement_stroke"]
    q = study.evaluate("low_re", {"length": 2.0}, groups, settings, lambda m: None)["quantities"]
    (kind, inside), limit = calls[0], calls[1]  # strokes stay strictly inside the grid
    assert kind == "efficiency" and 0.99 * 2.5 < inside < 2.5 and limit == ("displacement", 1.0)
    assert q == {
        "efficient_stroke_d_over_s": 0.2 / 2.0,
        "efficient_stroke_distance": 0.1 / 2.0,
        "max_displacement_distance": 0.5 / 2.0,
    }


def _point(tmp_path: Path, link_ratio: float) -> Path:
    settings = {**load(CI_STUDY).settings, "optimization_points": 11, "height_points": 31}
    params = {"link_ratio": link_ratio, "drag_ratio": 2.0}
    out = tmp_path / f"p{link_ratio}.json"
    study.run_point("low_re", params, params, ["purcell"], settings, out)
    return out


@pytest.mark.slow  # three points, twice
def test_table_is_deterministic_and_refuses_foreign_points(tmp_path):
    points = [_point(tmp_path, v) for v in (0.5, 0.8, 1.0, 1.5, 2.0)]
    table, meta = tmp_path / "t.csv", tmp_path / "t.json"
    study.run_table(points, "link_ratio", table, meta)
    first = table.read_bytes()
    again = tmp_path / "again"
    again.mkdir()
    repeat = [_point(again, v) for v in (0.5, 0.8, 1.0, 1.5, 2.0)]  # timings differ
    assert (
        json.loads(repeat[0].read_text())["timing"] != json.loads(points[0].read_text())["timing"]
    )
    study.run_table(repeat, "link_ratio", table, meta)
    assert table.read_bytes() == first
    lines = first.decode().splitlines()
    assert lines[0].startswith("link_ratio,drag_ratio,purcell_peak_dx,")
    assert len(lines) == 6
    optima = json.loads(meta.read_text())["optima"]
    assert [o["quantity"] for o in optima] == ["purcell_peak_dx"]
    assert json.loads(meta.read_text())["columns"]["purcell_peak_dx"]["unit"] == "L"
    record = json.loads(points[0].read_text())
    record["varied"], record["point"] = ["drag_ratio"], {"drag_ratio": 2.0}
    points[0].write_text(json.dumps(record))
    with pytest.raises(ValueError, match="is a point of another study"):
        study.run_table(points, "link_ratio", table, meta)


@pytest.mark.slow  # builds a decoupled connection table
def test_a_decoupled_point_builds_its_own_table():
    """hydrodynamics=decoupled (low Re, spheroids): the point tabulates its connection, and the
    sweep and strokes stay in the table's domain; the peak is the workflow's decoupled one
    (README: 0.0442 at 1.400 rad with 33 nodes) to the coarse table's accuracy."""
    settings = {**load(CI_STUDY).settings, "optimization_points": 15, "height_points": 41}
    settings["table_points"] = 13
    params = {"hydrodynamics": "decoupled", "aspect_ratio": 20.0}
    got = study.evaluate("low_re", params, ["purcell"], settings, lambda m: None)["quantities"]
    assert abs(got["purcell_peak_dx"] - 0.0442) < 2e-4
    assert abs(got["purcell_peak_amplitude"] - 1.400) < 5e-3


def _known_points(tmp_path: Path, timing: float, groups=tuple(study.QUANTITIES)) -> list[Path]:
    """Point files of a 6 × 2 study (link_ratio × drag_ratio) whose quantities are known
    curves, given out of order: at drag ratio 2, a skewed Purcell peak at λ = 1.37, an
    efficiency rising to the last sample and a displacement missing at the default λ = 1; at drag
    ratio 5, a peak at λ = 0.9, an efficiency 0 at the default λ = 1 and no displacement."""
    quantities = {
        2.0: lambda x: {
            "purcell_peak_dx": _skewed_peak(x, 1.37),
            "efficient_stroke_d_over_s": x / 10,
            "max_displacement_distance": None if x == 1.0 else 1 / (1 + (x - 0.8) ** 2),
        },
        5.0: lambda x: {
            "purcell_peak_dx": _skewed_peak(x, 0.9),
            "efficient_stroke_d_over_s": _skewed_peak(x, 1.2) - _skewed_peak(1.0, 1.2),
            "max_displacement_distance": None,
        },
    }
    points = []
    for k, (x, r) in enumerate([(x, r) for x in LAMBDAS[::-1] for r in (5.0, 2.0)]):
        q = {name: quantities[r](x).get(name) for name in study.columns(groups)}
        record = {
            "regime": "low_re",
            "parameters": {"link_ratio": x, "drag_ratio": r},
            "point": {"link_ratio": x, "drag_ratio": r},
            "varied": ["link_ratio", "drag_ratio"],
            "settings": {"tolerance": 1e-10},
            "quantity_groups": list(groups),
            "quantities": q,
            "timing": {"purcell_samples": timing * (k + 1)},
        }
        points.append(tmp_path / f"p{k}.json")
        points[-1].write_text(json.dumps(record))
    return points


def test_table_and_optima_of_known_points(tmp_path):
    """The table lists the points as given, and the sidecar finds each quantity's optimum
    along λ for each drag ratio: a bracketed peak is study.optimum's vertex, a peak at an end
    or a missing value is the largest sample, and the gain over the default λ = 1 is
    reported where the value there is known and not zero. Timings do not reach the table."""
    points = _known_points(tmp_path, 1.0)
    table, meta = tmp_path / "t.csv", tmp_path / "t.json"
    study.run_table(points, "link_ratio", table, meta)
    rows = table.read_text().splitlines()
    names = list(study.columns(study.QUANTITIES))
    assert rows[0].split(",") == ["link_ratio", "drag_ratio", *names]
    assert len(rows) == 13 and rows[1].startswith("3.0,5.0,")
    assert rows[2].split(",")[:3] == [
        "3.0",
        "2.0",
        repr(float(_skewed_peak(3.0, 1.37))),
    ]
    assert (
        rows[8].endswith(",0.1,,")
        and rows[8].split(",")[names.index("purcell_peak_amplitude") + 2] == ""
    )

    side = json.loads(meta.read_text())
    assert (side["regime"], side["settings"], side["optimum_along"]) == (
        "low_re",
        {"tolerance": 1e-10},
        "link_ratio",
    )
    assert side["columns"]["link_ratio"] == {"unit": "1", "description": "parameter"}
    assert side["columns"]["max_displacement_distance"]["unit"] == "L"
    lam = np.array(LAMBDAS)
    found = {(o["drag_ratio"], o["quantity"]): o for o in side["optima"]}
    assert [(o["drag_ratio"], o["quantity"]) for o in side["optima"]] == [
        (r, q) for r in (5.0, 2.0) for q in study.OPTIMIZED
    ]
    for r, top in ((2.0, 1.37), (5.0, 0.9)):
        o = found[(r, "purcell_peak_dx")]
        curve = _skewed_peak(lam, top)
        exact = study.optimum(lam, curve)
        assert o["argmax"] == pytest.approx(exact["argmax"], rel=1e-12, abs=0)
        assert o["max"] == pytest.approx(exact["max"], rel=1e-12, abs=0)
        assert o["relative_accuracy"] == pytest.approx(exact["relative_accuracy"], rel=1e-12, abs=0)
        assert o["sampled_argmax"] == lam[np.argmax(curve)] and o["at_default"] == curve[2]
        assert o["gain_over_default"] == pytest.approx(
            exact["max"] / curve[2] - 1, rel=1e-12, abs=0
        )
    rising = found[(2.0, "efficient_stroke_d_over_s")]
    assert (rising["argmax"], rising["relative_accuracy"]) == (None, None)
    assert (rising["sampled_argmax"], rising["max"], rising["at_default"]) == (
        3.0,
        0.3,
        0.1,
    )
    assert rising["gain_over_default"] == pytest.approx(2.0, rel=1e-12, abs=0)
    gap = found[(2.0, "max_displacement_distance")]
    assert (gap["argmax"], gap["sampled_argmax"], gap["max"]) == (None, 0.8, 1.0)
    assert (gap["at_default"], gap["gain_over_default"]) == (None, None)
    zero = found[(5.0, "efficient_stroke_d_over_s")]
    assert zero["at_default"] == 0 and zero["gain_over_default"] is None and zero["argmax"] > 1
    none = found[(5.0, "max_displacement_distance")]
    assert [
        none[k] for k in ("sampled_argmax", "argmax", "max", "at_default", "gain_over_default")
    ] == [None] * 5

    first = (table.read_bytes(), meta.read_bytes())
    again = tmp_path / "again"
    again.mkdir()
    study.run_table(_known_points(again, 2.0), "link_ratio", table, meta)
    assert (table.read_bytes(), meta.read_bytes()) == first
    study.run_table(points, None, table, meta)
    assert json.loads(meta.read_text())["optima"] == []
    study.run_table(points, "drag_ratio", table, meta)  # 2 samples along r: no optimum
    optima = json.loads(meta.read_text())["optima"]
    assert [(o["link_ratio"], o["quantity"]) for o in optima] == [
        (x, q) for x in LAMBDAS[::-1] for q in study.OPTIMIZED
    ]
    assert {o["argmax"] for o in optima} == {None}
    some = _known_points(tmp_path / "again", 1.0, ["purcell", "max_displacement_stroke"])
    study.run_table(some, "link_ratio", table, meta)
    optima = json.loads(meta.read_text())["optima"]
    assert [o["quantity"] for o in optima] == ["purcell_peak_dx", "max_displacement_distance"] * 2
    off_default = [p for p in points if json.loads(p.read_text())["point"]["link_ratio"] != 1.0]
    study.run_table(off_default, "link_ratio", table, meta)
    optima = json.loads(meta.read_text())["optima"]
    assert {(o["at_default"], o["gain_over_default"]) for o in optima} == {(None, None)}


def test_a_point_file_is_its_record(monkeypatch, tmp_path, capsys):
    """run_point writes what it returns: the regime, every parameter, the study's own values
    and their names, the settings and groups, and the evaluation's quantities and timing; the
    table step reads it back."""
    calls = []
    quantities = dict.fromkeys(study.columns(["purcell"])) | {"purcell_peak_dx": 0.25}

    def evaluate(regime, params, groups, settings, progress):
        calls.append((regime, params, groups, settings))
        return {"quantities": quantities, "timing": {"purcell_samples": 1.5}}

    monkeypatch.setattr(study, "evaluate", evaluate)
    params, given = {"link_ratio": 2.0, "drag_ratio": 3.0}, {"link_ratio": 2}
    out = tmp_path / "point.json"
    record = study.run_point("low_re", params, given, ["purcell"], {"tolerance": 1e-9}, out)
    assert calls == [("low_re", params, ["purcell"], {"tolerance": 1e-9})]
    assert (
        json.loads(out.read_text())
        == record
        == {
            "regime": "low_re",
            "parameters": params,
            "point": given,
            "varied": ["link_ratio"],
            "settings": {"tolerance": 1e-9},
            "quantity_groups": ["purcell"],
            "quantities": quantities,
            "timing": {"purcell_samples": 1.5},
        }
    )
    err = capsys.readouterr().err
    assert re.fullmatch(rf"\[swimgeom\] study point link_ratio=2.0 in \d\.\d\d s → {out}\n", err)
    study.run_table([out], "link_ratio", tmp_path / "t.csv", tmp_path / "t.json")
    assert (tmp_path / "t.csv").read_text().splitlines()[1].startswith("2.0,0.25,,")


def test_table_refuses_what_is_not_one_study(tmp_path):
    """Unreadable, foreign or inconsistent point files are refused by name before a table is
    written; the cell format is the point names' (2 → 2.0, None → empty)."""
    table, meta = tmp_path / "t.csv", tmp_path / "t.json"

    def point(name, **changes):
        record = {  # what the table step reads, and no more
            "point": {"link_ratio": 1.0},
            "varied": ["link_ratio"],
            "quantity_groups": ["purcell"],
            "quantities": dict.fromkeys(study.columns(["purcell"]), 0.5),
            "settings": {"tolerance": 1e-9},
            "regime": "low_re",
            **changes,
        }
        path = tmp_path / name
        path.write_text(json.dumps({k: v for k, v in record.items() if v is not None}))
        return path

    good = point("good.json")
    mine = dict.fromkeys(study.columns(["efficient_stroke"]), 0.5)  # a stroke study's values
    garbage = tmp_path / "garbage.json"
    garbage.write_text("{not json")
    listed = tmp_path / "list.json"
    listed.write_text("[1, 2]")
    cases = [
        ([], "a study table needs at least one point"),
        ([garbage], "garbage.json: cannot be read"),
        ([tmp_path / "missing.json"], "missing.json: cannot be read"),
        ([listed], "not a point file of `swimgeom study-point`"),
        ([good, point("tol.json", settings={"tolerance": 1e-8})], "with other settings than"),
        ([good, point("high.json", regime="high_re")], "with other settings than"),
        ([good, point("groups.json", quantity_groups=["strokes"])], "a point of another study"),
        (
            [
                good,
                point("more.json", varied=["link_ratio", "x"], point={"link_ratio": 1.0, "x": 1.0}),
            ],
            "a point of another study",
        ),
        (
            [good, point("fewer.json", varied=["aspect_ratio"], point={"aspect_ratio": 5.0})],
            "a point of another study",
        ),
        (
            [good, point("first.json", quantity_groups=["efficient_stroke"], quantities=mine)],
            "another study",
        ),
        ([point("high.json", regime="high_re"), good], "with other settings than"),
        ([good, point("empty.json", settings={})], "empty.json was computed .* than .*good.json"),
        ([good, point("p.json", point={"drag_ratio": 1.0})], r"p.json: its values \['drag"),
        ([point("q.json", quantities={"purcell_peak_dx": 1.0})], "q.json: values missing for"),
        *[
            ([point(f"no_{k}.json", **{k: None})], f"no_{k}.json: not a point file")
            for k in sorted(study.POINT_KEYS)
        ],
        *[
            ([point(f"{k}_is_text.json", **{k: "text"})], "_is_text.json: not a point file")
            for k in sorted(study.POINT_KEYS - {"regime"})
        ],
    ]
    for points, message in cases:
        with pytest.raises(ValueError, match=message):
            study.run_table(points, "link_ratio", table, meta)
    assert not table.exists() and not meta.exists()
    more = point("extra.json", quantities={**json.loads(good.read_text())["quantities"], "n": 1})
    study.run_table([good, more], "link_ratio", table, meta)  # those keys are enough
    assert table.read_text().splitlines()[1] == "1.0" + ",0.5" * 5
    assert (study.cell(None), study.cell(2), study.cell(0.5), study.cell("rft")) == (
        "",
        "2.0",
        "0.5",
        "rft",
    )
    assert study.cell(True) == "True"


def test_optimum_is_the_parabolas_vertex_and_its_accuracy_the_cubics_distance():
    """Worked by hand at each interior peak of six samples (both ends of the bracket, odd and
    even indices): the vertex and height of the parabola through the peak and its neighbours,
    and the largest relative distance of a four-sample cubic's maximum from that vertex
    (solved from the cubic's derivative), to the finder's 2001-point search."""
    u = np.log(LAMBDAS)
    for top, peak in ((0.7, 1), (0.95, 2), (1.35, 3), (1.9, 4)):
        y = _skewed_peak(LAMBDAS, top)
        assert np.argmax(y) == peak
        (u0, u1, u2), (y0, y1, y2) = u[peak - 1 : peak + 2], y[peak - 1 : peak + 2]
        vertex = u1 - 0.5 * ((u1 - u0) ** 2 * (y1 - y2) - (u1 - u2) ** 2 * (y1 - y0)) / (
            (u1 - u0) * (y1 - y2) - (u1 - u2) * (y1 - y0)
        )
        height = sum(  # Lagrange's form of the parabola, at the vertex
            yk * np.prod([(vertex - uj) / (uk - uj) for uj in (u0, u1, u2) if uj != uk])
            for uk, yk in ((u0, y0), (u1, y1), (u2, y2))
        )
        distances = []
        for first in (peak - 2, peak - 1):
            if first < 0 or first + 4 > len(u):
                continue
            coef = np.linalg.solve(np.vander(u[first : first + 4], 4), y[first : first + 4])
            roots = np.roots(np.polyder(coef)).real
            best = roots[np.polyval(np.polyder(coef, 2), roots) < 0][0]
            assert u0 < best < u2
            distances.append(abs(np.exp(best - vertex) - 1))
        found = study.optimum(LAMBDAS, y)
        assert found["argmax"] == pytest.approx(np.exp(vertex), rel=1e-12, abs=0)
        assert found["max"] == pytest.approx(height, rel=1e-12, abs=0)
        grid = (u2 - u0) / 2000  # the finder's search spacing: it is off by half of it at most
        assert found["relative_accuracy"] == pytest.approx(max(distances), abs=0.55 * grid)
        assert len(distances) == (1 if peak in (1, 4) else 2)


def test_optimum_needs_four_finite_samples():
    x = np.array([0.5, 1.0, 1.5, 2.0, 2.5])
    y = -((x - 1.4) ** 2)
    assert study.optimum(x, y) is not None
    assert study.optimum(x[1:5], y[1:5])["argmax"] > 1.0  # four are enough
    assert study.optimum(x[1:4], y[1:4]) is None  # bracketed, but three
    assert study.optimum(x, np.where(x == 2.5, np.nan, y)) is None
