"""The explorer: its generated JavaScript against the Python model (Node), its data scripts,
the stroke files it exports, and the page itself in a real headless Chromium (Playwright
driving Debian's chromium): loading from file://, displacements against the Python model,
a drawn loop exported and integrated by `swimgeom integrate-stroke`, the URL state, the
keyboard, screenshots of each view, and the timings the speed targets name (printed)."""

import json
import subprocess
from base64 import b64decode
from pathlib import Path
from types import SimpleNamespace
from urllib.parse import quote

import numpy as np
import pytest
from conftest import require
from scipy.integrate import quad

from swimgeom.cli import main as cli_main
from swimgeom.derivation import derive
from swimgeom.derivation.codegen import c_prefix, generate_js
from swimgeom.derivation.parameters import resolve, symbol_values
from swimgeom.explorer.build import build, page_parameters
from swimgeom.hydrodynamics.table import build as build_table
from swimgeom.hydrodynamics.table import load as load_table
from swimgeom.model import estimates, explorer_data, gait, strokes
from swimgeom.model.connection import connection
from swimgeom.model.coordinates import optimize
from swimgeom.model.fields import Grid
from swimgeom.model.formats import save_npz

VARIANTS = {
    "low_re": {"length": 1.3, "link_ratio": 1.7, "drag_ratio": 3.1, "drag_coefficient": 0.7},
    "high_re": {
        "length": 0.9,
        "link_ratio": 0.6,
        "aspect_ratio": 7.0,
        "fluid_density": 1.2,
        "body_density": 2.5,
        "added_mass": "potential_flow",
        "joint_gap": 0.2,
    },
}
NODE_CHECK = """
const [script, regime, qs, ss] = process.argv.slice(1);  // node -e: no script name in argv
require(script);
const P = globalThis.swimgeomPhysics[regime];
const q = JSON.parse(qs), shapes = JSON.parse(ss);
const p = P.symbolValues(q), c = P.prepare(p);
const rows = shapes.map((pair) => {
  const [a1, a2] = pair.map((v) => (v === null ? NaN : v));  // JSON has no NaN, inf
  const trig = [Math.sin(a1), Math.cos(a1), Math.sin(a2), Math.cos(a2)];
  const A = new Float64Array(6), dA = new Float64Array(12), M = new Float64Array(4),
    dM = new Float64Array(8), connection = new Float64Array(6);
  const ok = P.geometryTrig(c, ...trig, A, dA, M, dM);
  const connectionOk = P.connectionTrig(c, ...trig, connection);
  return {ok, connectionOk, A: [...A], connection: [...connection], dA: [...dA], M: [...M],
    dM: [...dM], poses: P.linkPoses(a1, a2, p)};
});
console.log(JSON.stringify({symbols: p, rows}));
"""


@pytest.fixture(scope="module")
def physics(tmp_path_factory):
    """The generated scripts, as `swimgeom codegen` writes them."""
    out = tmp_path_factory.mktemp("physics")
    paths = []
    for regime in ("low_re", "high_re"):
        d = derive(regime)
        path = out / f"{c_prefix(d.cache_inputs)}.js"
        path.write_text(generate_js(d))
        paths.append(path)
    return paths


def _node(script: Path, regime: str, q: dict, shapes: np.ndarray) -> dict:
    node = require("node")
    pairs = [[v if np.isfinite(v) else None for v in row] for row in shapes.tolist()]
    argv = [node, "-e", NODE_CHECK, str(script), regime, json.dumps(q), json.dumps(pairs)]
    return json.loads(subprocess.run(argv, capture_output=True, text=True, check=True).stdout)


@pytest.mark.slow  # a Node process per case
@pytest.mark.parametrize("regime", ["low_re", "high_re"])
@pytest.mark.parametrize("custom", [False, True])
def test_generated_javascript_matches_the_python_model(physics, regime, custom):
    """A (from both evaluators), dA (both angles), M, dM and the link poses at random shapes,
    and the symbol values from the user parameters, against the Python model (numpy code from
    the same derivation) and :func:`symbol_values`: to rounding."""
    q = VARIANTS[regime] if custom else page_parameters(regime, {})
    shapes = np.random.default_rng(3).uniform(-2.8, 2.8, (12, 2))
    out = _node(physics[0 if regime == "low_re" else 1], regime, q, shapes)
    expected = symbol_values(regime, resolve(regime, **q))
    assert out["symbols"] == pytest.approx(expected, rel=1e-15, abs=0)
    g = connection(regime, q).geometry(shapes[:, 0], shapes[:, 1])
    assert all(row["ok"] and row["connectionOk"] for row in out["rows"])
    for key, name in (("A", "A"), ("connection", "A"), ("dA", "dA"), ("M", "M"), ("dM", "dM")):
        js = np.array([row[key] for row in out["rows"]])  # connection: from connectionTrig
        py = getattr(g, name).reshape(len(shapes), -1)
        assert np.max(np.abs(js - py)) <= 1e-13 * np.max(np.abs(py)), key
    poses = np.array([row["poses"] for row in out["rows"]]).reshape(-1, 3, 3)
    d = derive(regime)
    values = {d.symbols[k]: v for k, v in expected.items()}
    a1, a2 = d.shape
    for shape, pose in zip(shapes, poses, strict=True):
        at = {**values, a1: shape[0], a2: shape[1]}
        exact = np.array([[float(e.evalf(subs=at)) for e in m] for m in d.link_poses])
        assert np.allclose(pose, exact, rtol=0, atol=1e-14)


NODE_SPOIL = """
const [script, regime, qs] = process.argv.slice(1);
require(script);
const P = globalThis.swimgeomPhysics[regime];
const good = P.prepare(P.symbolValues(JSON.parse(qs)));
const trig = [Math.sin(0.7), Math.cos(0.7), Math.sin(-0.4), Math.cos(-0.4)];
const finite = (...xs) => xs.every((x) => x.every(Number.isFinite));
const rows = [...good.keys()].map((j) => {
  const c = good.slice();
  c[j] = NaN;
  const A = new Float64Array(6), dA = new Float64Array(12), M = new Float64Array(4),
    dM = new Float64Array(8), only = new Float64Array(6);
  return [P.geometryTrig(c, ...trig, A, dA, M, dM), finite(A, dA, M, dM),
    P.connectionTrig(c, ...trig, only), finite(only)];
});
console.log(JSON.stringify(rows));
"""


@pytest.mark.slow
def test_javascript_refuses_coefficients_that_are_not_finite(physics):
    """One NaN coefficient at a time (the C's test checks which pieces each one spoils): an
    evaluator that returns true has finite outputs, and some coefficients are refused."""
    q = page_parameters("low_re", {})
    argv = [require("node"), "-e", NODE_SPOIL, str(physics[0]), "low_re", json.dumps(q)]
    rows = json.loads(subprocess.run(argv, capture_output=True, text=True, check=True).stdout)
    assert len(rows) > 100
    for j, (ok, finite, connection_ok, connection_finite) in enumerate(rows):
        assert finite or not ok, j
        assert connection_finite or not connection_ok, j
    assert sum(not r[0] for r in rows) > sum(not r[2] for r in rows) > 0


@pytest.mark.slow
def test_javascript_refuses_a_shape_that_is_not_finite(physics):
    """Both evaluators return false, never numbers, for a NaN or infinite joint angle."""
    q = page_parameters("low_re", {})
    out = _node(physics[0], "low_re", q, np.array([[np.nan, 0.3], [0.2, np.inf], [0.2, 0.3]]))
    assert [(r["ok"], r["connectionOk"]) for r in out["rows"]] == [(False, False)] * 2 + [
        (True,) * 2
    ]


@pytest.mark.slow
def test_added_mass_choice_reaches_the_javascript(physics):
    """κ per added-mass variant: printed (1) or potential flow (π/8); the variants of other
    derivations (none) are not in this script."""
    q = page_parameters("high_re", {})
    shapes = np.zeros((1, 2))
    for choice, kappa in (("paper", 1.0), ("potential_flow", np.pi / 8)):
        out = _node(physics[1], "high_re", {**q, "added_mass": choice}, shapes)
        assert out["symbols"]["kappa"] == pytest.approx(kappa, rel=1e-15, abs=0)
    out = _node(physics[1], "high_re", {**q, "added_mass": "none"}, shapes)
    assert "kappa" not in out["symbols"]  # undefined: the page never offers that choice


def test_data_script_round_trip_and_refusals(tmp_path):
    numeric = connection("low_re", {})
    coords = optimize(numeric, Grid(9))
    data = explorer_data.export("low_re", resolve("low_re"), numeric, coords, {}, 11)
    path = tmp_path / "d.js"
    explorer_data.write("low_re", data, path)
    name, back = explorer_data.read(path)
    assert (name, back) == ("low_re", json.loads(json.dumps(data)))
    text = path.read_text()
    explorer_data.write("low_re", dict(reversed(data.items())), path)  # keys in another order
    assert path.read_text() == text  # the same bytes: results are reproducible files
    least = {"regime": "low_re", "parameters": {}, "optimized": {}}  # the keys a page needs
    explorer_data.write("x", least, path)
    assert explorer_data.read(path) == ("x", least)
    head = text[: text.index("=", text.index("]")) + 2]  # the registration, up to the value
    for bad in (
        "alert(1)\n",
        text.replace("]", ")", 1),
        text[:-3],
        text[:-2] + "\n\n",  # no closing ";": not what write made, though the JSON parses
        head.replace('["low_re"]', "[3]") + json.dumps(data) + ";\n",  # a name not a string
        head + "[1];\n",  # data not an object
        head + json.dumps({k: v for k, v in data.items() if k != "optimized"}) + ";\n",
    ):
        path.write_text(bad)
        with pytest.raises(ValueError, match="is not an explorer data script"):
            explorer_data.read(path)


def _unpack(text: str, dtype: str = "<f4") -> np.ndarray:
    return np.frombuffer(b64decode(text), dtype)


def test_data_arrays_are_the_models_own(tabulated):
    """Every array a case's data carries, decoded, against the model it was made from: the
    optimized fields, curl and total height functions at each node [i2, i1] (evaluated there
    one shape at a time), their α1-primitives against adaptive quadrature, β on the
    optimization grid, the optimal strokes and joint limit passed through; a coupled model's
    table nodes and values bit for bit and its link bodies. float32 arrays: 6–7 digits."""
    record = {
        "objectives": {"efficiency": {"coefficients": {"mean": [0.1, 0], "cos": [[1, 0]]}}},
        "joint_limit": 1.25,
    }
    numeric = connection("low_re", VARIANTS["low_re"])
    coords = optimize(numeric, Grid(9, 2.5))
    params = resolve("low_re", **VARIANTS["low_re"])
    data = explorer_data.export("low_re", params, numeric, coords, record, 7)
    assert (data["regime"], data["parameters"]) == ("low_re", params)
    assert data["optimal_strokes"] == {"efficiency": {"mean": [0.1, 0], "cos": [[1, 0]]}}
    assert data["optimal_strokes_joint_limit"] == 1.25
    assert "connection_table" not in data and "bodies" not in data
    opt = data["optimized"]
    axis = Grid(7, 2.5).axis
    assert (opt["points"], opt["half_width"]) == (7, 2.5)
    names = ("x", "y", "theta")
    for i2, i1 in ((0, 6), (5, 1), (3, 3)):
        hf = coords.height_functions(numeric, axis[i1], axis[i2])
        for k, n in enumerate(names):
            for kind in ("curl", "total"):
                value = getattr(hf, kind)[k]
                got = _unpack(opt[kind][n]).reshape(7, 7)[i2, i1]
                assert got == pytest.approx(value, rel=1e-6, abs=1e-7), (kind, n)
                exact = quad(
                    lambda s, a2=axis[i2], k=k, kind=kind: getattr(
                        coords.height_functions(numeric, s, a2), kind
                    )[k],
                    0,
                    axis[i1],
                )[0]
                got = _unpack(opt[f"{kind}_primitive"][n]).reshape(7, 7)[i2, i1]
                assert got == pytest.approx(exact, rel=1e-6, abs=1e-7), (kind, n)
            for j in (0, 1):
                got = _unpack(opt["fields"][f"{n}_{j + 1}"]).reshape(7, 7)[i2, i1]
                assert got == pytest.approx(hf.fields[k, j], rel=1e-6, abs=1e-7), (n, j)
    beta = data["beta"]
    assert (beta["points"], beta["half_width"]) == (9, 2.5)
    for n in names:
        want = getattr(coords, f"beta_{n}").astype("<f4").ravel()
        np.testing.assert_array_equal(_unpack(beta[n]), want)
    _, table = tabulated
    params = resolve("high_re", **DECOUPLED)
    data = explorer_data.export("high_re", params, table, optimize(table, Grid(5, 1)), {}, 5)
    assert (data["optimal_strokes"], data["optimal_strokes_joint_limit"]) == ({}, None)
    np.testing.assert_array_equal(_unpack(data["connection_table"]["nodes"], "<f8"), table.axis)
    geometry = _unpack(data["connection_table"]["geometry"], "<f8")
    np.testing.assert_array_equal(geometry, table.geometry_at_nodes().ravel())
    a = (1 - params["joint_gap"] / 2) * params["length"] / 6  # equal links: half-length 1/6
    assert data["bodies"] == pytest.approx([a, a / params["aspect_ratio"]], rel=1e-15, abs=0)


def _stroke_file(tmp_path, record) -> Path:
    path = tmp_path / "stroke.json"
    path.write_text(json.dumps(record))
    return path


def test_integrate_stroke_matches_the_model(tmp_path, capsys):
    """`swimgeom integrate-stroke` on a polygon and a Fourier stroke at non-default
    parameters: the Python model's exact displacement, in body lengths."""
    q = VARIANTS["low_re"]
    n = connection("low_re", q)
    for stroke, record in (
        (
            strokes.purcell_square(0.9),
            {"kind": "polygon", "vertices": [[0.9, 0.9], [0.9, -0.9], [-0.9, -0.9], [-0.9, 0.9]]},
        ),
        (strokes.ellipse((0.1, 0), (1.0, 0.5), 0.3), None),
    ):
        if record is None:
            record = {
                "kind": "fourier",
                "mean": stroke.mean.tolist(),
                "cos": stroke.cos.tolist(),
                "sin": stroke.sin.tolist(),
            }
        path = _stroke_file(
            tmp_path, {"swimgeom_stroke": 1, "regime": "low_re", "parameters": q, "stroke": record}
        )
        assert cli_main(["integrate-stroke", str(path)]) == 0
        out = json.loads(capsys.readouterr().out)
        expected = gait.integrate(
            gait.original_frame(n), stroke, tol=1e-10 * q["length"]
        ).displacement
        expected[:2] /= q["length"]
        assert np.allclose(out["displacement"], expected, rtol=0, atol=1e-12)


@pytest.mark.parametrize(
    ("record", "message"),
    [
        ({"regime": "low_re"}, "not a swimgeom stroke file"),
        ({"swimgeom_stroke": 1, "regime": "mid_re", "stroke": {}}, "regime"),
        (
            {
                "swimgeom_stroke": 1,
                "regime": "low_re",
                "parameters": {"drag_ratio": -1},
                "stroke": {},
            },
            "drag_ratio",
        ),
        ({"swimgeom_stroke": 1, "regime": "low_re", "stroke": {"kind": "spline"}}, "kind must be"),
        (
            {
                "swimgeom_stroke": 1,
                "regime": "low_re",
                "stroke": {"kind": "polygon", "vertices": [[0, "1"], [1, 0], [0, 0]]},
            },
            "numbers only",
        ),
        (
            {
                "swimgeom_stroke": 1,
                "regime": "low_re",
                "stroke": {"kind": "polygon", "vertices": [[0, 0]] * 10001},
            },
            "at most 10000",
        ),
        (
            {
                "swimgeom_stroke": 1,
                "regime": "low_re",
                "stroke": {
                    "kind": "fourier",
                    "mean": [0, 0],
                    "cos": [[1, 0]],
                    "sin": [[0, 1], [0, 0]],
                },
            },
            "shape",
        ),
        (
            {
                "swimgeom_stroke": 1,
                "regime": "low_re",
                "stroke": {"kind": "polygon", "vertices": [[0, 0], [1e400, 0], [0, 1]]},
            },
            "NaN or inf",
        ),
    ],
)
def test_integrate_stroke_refuses_bad_files(tmp_path, capsys, record, message):
    path = tmp_path / "stroke.json"
    path.write_text(json.dumps(record).replace("Infinity", "1e400"))
    assert cli_main(["integrate-stroke", str(path)]) == 2
    err = capsys.readouterr().err
    assert "swimgeom integrate-stroke: error:" in err and message in err, err
    assert len(err.strip().splitlines()) == 1


def test_integrate_stroke_bounds_its_work_and_refuses_what_is_not_a_stroke(
    tmp_path, capsys, monkeypatch
):
    """However many pieces a stroke has, its integration may use about 2²¹ Magnus intervals
    in all (at least 256 per piece), at the tolerance given in body lengths; a file over
    8 MiB, not JSON, or with parameters that are not an object is refused unread or unrun."""
    from swimgeom.model import cli as model_cli

    made = []

    def record(velocity, stroke, tol, max_intervals):
        made.append((len(stroke.breaks) - 1, tol, max_intervals))
        return SimpleNamespace(displacement=np.zeros(3))

    monkeypatch.setattr(gait, "integrate", record)
    ring = np.linspace(0, 2 * np.pi, 10000, endpoint=False)
    records = [{"kind": "fourier", "mean": [0, 0], "cos": [[1, 0]], "sin": [[0, -1]]}]
    for count in (4, 5, 2000, 10000):  # polygons of so many pieces
        vertices = np.stack([np.cos(ring[:: 10000 // count]), np.sin(ring[:: 10000 // count])])
        records.append({"kind": "polygon", "vertices": vertices.T.tolist()})
    path = tmp_path / "stroke.json"
    for stroke in records:
        record = {"swimgeom_stroke": 1, "regime": "low_re", "parameters": {"length": 1.3}}
        path.write_text(json.dumps({**record, "stroke": stroke}))
        assert cli_main(["integrate-stroke", str(path), "--tolerance", "1e-9"]) == 0
    tol = pytest.approx(1.3e-9, rel=1e-15, abs=0)
    assert made == [
        (1, tol, 2**21),
        (4, tol, 2**19),
        (5, tol, 419430),
        (2000, tol, 1048),
        (10000, tol, 256),
    ]
    assert model_cli.MAX_STROKE_INTERVALS == 2**21
    capsys.readouterr()
    limit = model_cli.MAX_STROKE_BYTES
    assert limit == 8 * 2**20
    for content, message in (
        (b" " * (limit + 1), f"{path} is larger than 8 MiB: not a stroke"),
        (b" " * limit, f"{path} is not JSON"),  # read: not over the limit
        (b"\xff{}", f"{path} is not JSON"),
        (b"{", f"{path} is not JSON"),
        (
            b'{"swimgeom_stroke": 1, "regime": "low_re", "parameters": [1]}',
            "parameters must be an object",
        ),
    ):
        path.write_bytes(content)
        assert cli_main(["integrate-stroke", str(path)]) == 2
        err = capsys.readouterr().err
        assert message in err and len(err.strip().splitlines()) == 1
    assert len(made) == 5


# ---------------------------------------------------------------- in the browser

CASES = {
    "low_re": ("low_re", {}),
    "high_re": ("high_re", {}),
    "high_re_potential_flow": ("high_re", {"added_mass": "potential_flow"}),
}


DECOUPLED = {"hydrodynamics": "decoupled"}  # high Re: fast to tabulate, same page code path


@pytest.fixture(scope="module")
def tabulated(tmp_path_factory):
    """A high-Re decoupled connection table (7 Chebyshev nodes per axis), on disk and loaded."""
    path = tmp_path_factory.mktemp("table") / "connection_table.npz"
    save_npz(path, **build_table("high_re", DECOUPLED, 7, workers=1))
    return path, load_table(path, "high_re", DECOUPLED)


@pytest.fixture(scope="module")
def page_dir(physics, tabulated, tmp_path_factory):
    """The page built as the workflow builds it, with optimized coordinates on a coarse grid
    (31 nodes: the page interpolates them; the checks here do not depend on the resolution)
    and one tabulated model."""
    root = tmp_path_factory.mktemp("explorer")
    data = []
    circle = {"mean": [0, 0], "cos": [[1.0, 0.0]], "sin": [[0.0, -1.0]]}
    box = {"mean": [0, 0], "cos": [[1.4, 0.0]], "sin": [[0.0, -1.4]]}
    objectives = {  # as `swimgeom strokes` names them
        "efficiency": {"coefficients": circle},
        "max_displacement": {"coefficients": box},
    }
    strokes_record = {"objectives": objectives, "joint_limit": 1.5}
    cases = {**CASES, "high_re_decoupled": ("high_re", DECOUPLED)}
    for name, (regime, given) in cases.items():
        params = resolve(regime, **given)
        numeric = tabulated[1] if name == "high_re_decoupled" else connection(regime, params)
        width = getattr(numeric, "half_width", np.pi)
        coords = optimize(numeric, Grid(31 if width == np.pi else 13, width))
        path = root / "data" / f"{name}.js"
        data_ = explorer_data.export(regime, params, numeric, coords, strokes_record, 61)
        explorer_data.write(name, data_, path)
        data.append(path)
    out = root / "page"
    build(physics, data, out)
    return out


@pytest.fixture(scope="module")
def browser():
    require("chromium")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(
            executable_path=require("chromium"),
            args=["--no-sandbox", "--disable-gpu", "--disable-background-networking"],
        )
        yield b
        b.close()


class Page:
    """One tab on the explorer, collecting console errors and failed requests."""

    def __init__(self, browser, url, **kwargs):
        self.problems = []
        self.page = browser.new_page(accept_downloads=True, **kwargs)
        self.page.on(
            "console", lambda m: m.type in ("error", "warning") and self.problems.append(m.text)
        )
        self.page.on("pageerror", lambda e: self.problems.append(str(e)))
        self.page.on("requestfailed", lambda r: self.problems.append(f"failed request {r.url}"))
        self.page.goto(url)
        self.page.wait_for_selector("body[data-ready=true]", timeout=20_000)

    def results(self) -> dict:
        return self.page.evaluate("swimgeomExplorer.results")

    def set_number(self, selector: str, value) -> None:
        self.page.fill(selector, str(value))
        self.page.dispatch_event(selector, "change")

    def close(self):
        """Close the tab, failing if it logged errors or a request failed."""
        if not self.page.is_closed():
            assert self.problems == [], self.problems
            self.page.close()


@pytest.fixture
def tab(browser, page_dir):
    tabs = []

    def open_(fragment="", **kwargs):
        t = Page(browser, (page_dir / "index.html").as_uri() + fragment, **kwargs)
        tabs.append(t)
        return t

    yield open_
    for t in tabs:
        t.close()


def _python_dx(regime, params, stroke):
    n = connection(regime, params)
    return gait.integrate(gait.original_frame(n), stroke, tol=1e-12).displacement


@pytest.mark.slow
def test_page_matches_the_python_model(tab):
    """Loads from file:// without console errors or failed requests (checked on close); the
    Purcell square at 1 rad in both regimes and after a parameter change equals the Python
    model to 1e-8; the optimized-frame BVI to the interpolation's accuracy."""
    t = tab()
    square = strokes.purcell_square(1.0)
    for regime in ("low_re", "high_re"):
        t.page.select_option("#regime", regime)
        shown = float(t.page.get_attribute("#dx", "data-value"))
        assert abs(shown - _python_dx(regime, {}, square)[0]) < 1e-8
        np.testing.assert_allclose(
            t.results()["displacement"], _python_dx(regime, {}, square), rtol=0, atol=1e-8
        )
    t.page.select_option("#regime", "low_re")
    t.set_number("#param-drag_ratio", 3)
    assert "tabulated for" in t.page.inner_text("#table-note")
    r = t.results()
    np.testing.assert_allclose(
        r["displacement"], _python_dx("low_re", {"drag_ratio": 3.0}, square), rtol=0, atol=1e-8
    )
    assert "displacement_optimized" not in r  # optimized coordinates are not tabulated at r = 3
    assert t.page.inner_text("#dx-opt") == "—"
    t.set_number("#param-drag_ratio", 2)
    r = t.results()
    # BVI in optimized coordinates: the page's line integral of the tabulated primitive against
    # the Python model's area integral of the exact optimized height function
    numeric = connection("low_re", {})
    coords = optimize(numeric, Grid(31))
    curl = estimates.area_integral(
        lambda a1, a2: coords.height_functions(numeric, a1, a2).curl, square
    )
    assert abs(r["bvi_optimized"][0] - curl[0]) < 2e-3 * abs(curl[0])


@pytest.mark.slow
def test_drawn_loop_exported_and_integrated_by_swimgeom(tab, tmp_path, capsys):
    """A loop drawn with synthetic mouse events, exported as JSON and integrated by
    `swimgeom integrate-stroke`, gives the displacement the page shows (1e-8)."""
    t = tab()
    t.page.select_option("#stroke-kind", "drawn")
    box = t.page.locator("#shape-space").bounding_box()
    cx, cy, rad = (
        box["x"] + box["width"] * 0.52,
        box["y"] + box["height"] * 0.45,
        box["width"] * 0.22,
    )
    angles = np.linspace(0, 2 * np.pi, 60)
    t.page.mouse.move(cx + rad, cy)
    t.page.mouse.down()
    for a in angles[1:]:  # clockwise on screen: y grows downwards, so this is α-clockwise
        t.page.mouse.move(cx + rad * np.cos(a) * 1.2, cy + rad * np.sin(a) * 0.8)
    t.page.mouse.up()
    shown = t.results()["displacement"]
    with t.page.expect_download() as info:
        t.page.click("#export")
    record = json.loads(Path(info.value.path()).read_text())
    assert record["stroke"]["kind"] == "polygon" and len(record["stroke"]["vertices"]) > 20
    path = _stroke_file(tmp_path, record)
    assert cli_main(["integrate-stroke", str(path)]) == 0
    out = json.loads(capsys.readouterr().out)
    np.testing.assert_allclose(out["displacement"], shown, rtol=0, atol=1e-8)
    assert shown[0] > 0.01  # a clockwise loop round the negative x-height: forward


@pytest.mark.slow
def test_tabulated_model_matches_the_python_model(tab, tabulated, tmp_path, capsys):
    """A coupled-type model: the page interpolates the table exactly as the model does, so
    the Purcell square (inside the table's domain) moves it as in Python (1e-8), and its
    exported stroke integrates to the same with `swimgeom integrate-stroke --table`."""
    path, table = tabulated
    t = tab(
        "#" + quote(json.dumps({"regime": "high_re_decoupled", "stroke": {"square": {"a": 0.7}}}))
    )
    shown = t.results()["displacement"]
    square = strokes.purcell_square(0.7)
    expected = gait.integrate(gait.original_frame(table), square, tol=1e-12).displacement
    np.testing.assert_allclose(shown, expected, rtol=0, atol=1e-8)
    assert "tabulated model" in t.page.inner_text("#parameters")
    record = t.page.evaluate("swimgeomExplorer.strokeRecord()")
    stroke_file = _stroke_file(tmp_path, record)
    assert cli_main(["integrate-stroke", str(stroke_file)]) == 2
    assert "give --table" in capsys.readouterr().err
    assert cli_main(["integrate-stroke", str(stroke_file), "--table", str(path)]) == 0
    out = json.loads(capsys.readouterr().out)
    np.testing.assert_allclose(out["displacement"], shown, rtol=0, atol=1e-8)


@pytest.mark.slow
def test_url_hash_round_trips_the_state(tab):
    t = tab()
    t.page.select_option("#regime", "high_re")
    t.set_number("#param-aspect_ratio", 7)
    t.page.select_option("#param-added_mass", "potential_flow")
    t.page.select_option("#stroke-kind", "ellipse")
    t.set_number("#ellipse-tilt", -0.4)
    t.page.select_option("#component", "2")
    state, results, url = t.results(), t.page.evaluate("swimgeomExplorer.state"), t.page.url
    assert "#" in url
    u = tab(url[url.index("#") :])
    assert u.page.evaluate("swimgeomExplorer.state") == results
    assert u.results() == state
    assert u.page.input_value("#param-aspect_ratio") == "7"
    assert u.page.input_value("#component") == "2"
    # a damaged or hostile hash: defaults and a message, never an error
    hostile = {"regime": "low_re", "q": {"low_re": {"drag_ratio": -5}}}
    bad = tab("#" + quote(json.dumps(hostile)))
    assert "could not be read" in bad.page.inner_text("#table-note")
    assert bad.page.evaluate("swimgeomExplorer.state.q.low_re.drag_ratio") == 2


@pytest.mark.slow
def test_the_swimmer_swims(tab):
    """Play runs the animation: after more than one cycle the middle link's centre has moved
    by about the exact displacement per cycle times the cycles swum (the Purcell square has no
    net rotation); Pause stops it."""
    t = tab()
    t.page.eval_on_selector(
        "#speed", "e => { e.value = '2'; e.dispatchEvent(new Event('input')); }"
    )
    t.page.click("#play")
    t.page.wait_for_function("swimgeomExplorer.animation.cycles > 2", timeout=20_000)
    t.page.click("#play")
    a = t.page.evaluate("swimgeomExplorer.animation")
    assert not a["playing"]
    dx = t.results()["displacement"][0]
    whole = int(a["cycles"])
    assert whole * dx - 0.05 < a["position"][0] < (whole + 1) * dx + 0.05


@pytest.mark.slow
def test_optimal_strokes_from_results(tab):
    """Every objective the strokes step writes is offered by its name and integrates to the
    Python model's displacement; a link naming one the case lacks falls back to the first."""
    t = tab("#" + quote(json.dumps({"stroke": {"kind": "optimal", "optimal": "max_displacement"}})))
    options = t.page.eval_on_selector_all("#optimal-kind option", "os => os.map(o => o.value)")
    assert options == ["efficiency", "max_displacement"]
    assert t.page.input_value("#optimal-kind") == "max_displacement"
    wide = strokes.circle((0, 0), 1.4)
    np.testing.assert_allclose(
        t.results()["displacement"], _python_dx("low_re", {}, wide), atol=1e-8
    )
    u = tab("#" + quote(json.dumps({"stroke": {"kind": "optimal", "optimal": "no_such"}})))
    assert u.page.input_value("#optimal-kind") == "efficiency"
    assert u.results()["ok"]


@pytest.mark.slow
def test_keyboard_and_invalid_input(tab):
    """Controls are reachable and operable by keyboard; an invalid value is refused with a
    message and the previous value kept."""
    t = tab()
    t.page.focus("#square-a-range")
    before = t.results()["displacement"][0]
    t.page.keyboard.press("ArrowRight")
    t.page.keyboard.press("ArrowRight")
    assert t.results()["displacement"][0] != before
    t.set_number("#param-drag_ratio", -1)
    assert "previous value is kept" in t.page.inner_text("#table-note")
    assert t.page.evaluate("swimgeomExplorer.state.q.low_re.drag_ratio") == 2
    unlabelled = (
        "[...document.querySelectorAll('input, select')]"
        ".filter(e => !e.labels.length && !e.getAttribute('aria-label')).map(e => e.id)"
    )
    assert t.page.evaluate(unlabelled) == []


@pytest.mark.slow
def test_screenshots_and_timings(tab, tmp_path_factory):
    """A screenshot of each main view (printed paths; look at them), and the browser timings
    the speed targets name: page ready (≤ 1 s), one Purcell-square displacement at 1e-10
    (≤ 5 ms), a 101×101 height-function recompute (≤ 100 ms). Printed, not asserted."""
    folder = tmp_path_factory.mktemp("explorer-screenshots")
    views = {
        "low_re_x_original": "",
        "low_re_theta_optimized": {
            "view": {"component": 2, "coordinates": "optimized", "kind": "total", "field": True}
        },
        "high_re_ellipse": {"regime": "high_re", "stroke": {"kind": "ellipse"}},
        "low_re_optimal": {"stroke": {"kind": "optimal"}},
        "tabulated_decoupled": {"regime": "high_re_decoupled"},
    }
    for name, state in views.items():
        fragment = "" if not state else "#" + json.dumps(state)
        t = tab(fragment, viewport={"width": 1400, "height": 1000})
        t.page.screenshot(path=str(folder / f"{name}.png"), full_page=True)
        t.close()
    phone = tab(viewport={"width": 390, "height": 844})
    phone.page.screenshot(path=str(folder / "phone.png"), full_page=True)
    phone.close()
    print(f"\nexplorer screenshots: {folder}")
    for regime in ("low_re", "high_re"):
        t = tab("#" + quote(json.dumps({"regime": regime})))
        timings = t.page.evaluate("swimgeomExplorer.benchmark(200)")
        t.close()
        print(
            f"explorer timings, {regime} (ms): page ready {timings['ready_ms']:.0f} (≤ 1000), "
            f"Purcell displacement at 1e-10 {timings['displacement_ms']:.3f} (≤ 5), "
            f"101×101 heights {timings['heights_ms']:.1f} (≤ 100), "
            f"whole update after a slider move {timings['update_ms']:.1f}"
        )
        assert all(np.isfinite(v) for v in timings.values())
