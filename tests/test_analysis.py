"""model/analysis.py, the model stage's steps: each file it writes against closed forms or
an independent method (link geometry by hand, the Purcell edge quadrature, line integrals), and
every length divided by the swimmer's."""

import csv
import json

import numpy as np
import pytest
from conftest import link_centres

from swimgeom.derivation.numeric import numeric_swimmer
from swimgeom.model import analysis, estimates, gait, optimal, purcell, strokes
from swimgeom.model.coordinates import optimize
from swimgeom.model.fields import Grid, original
from swimgeom.model.formats import SWEEP_COLUMNS, read_coordinates

TOL = purcell.EXACT_TOLERANCE  # the Purcell integrations' tolerance (the sweep step's)

UNEQUAL = {"link_ratio": 2.0, "length": 3.0}  # outer links twice the middle one: L = 3/10


@pytest.fixture(scope="module")
def unequal():
    return numeric_swimmer("low_re", **UNEQUAL)


@pytest.fixture(scope="module")
def coords(models):
    return {name: optimize(models[name], Grid(15)) for name in ("low_re", "high_re")}


def test_swimmer_length_is_the_resolved_length():
    assert analysis.swimmer_length("low_re", {}) == 1.0
    assert analysis.swimmer_length("high_re", {"length": "2.5"}) == 2.5


def test_optimize_writes_the_frame_and_its_comparison(unequal, tmp_path):
    """The file holds the optimized frame and, compared with it, the centre of mass of links of
    uniform line density (weights λ : 1 : λ) and their mean orientation."""
    out = tmp_path / "coords.npz"
    grid = Grid(9, 2.0)
    oc = analysis.run_optimize("low_re", UNEQUAL, grid, out, unequal)
    regime, params, back = read_coordinates(out)
    assert regime == "low_re" and params["link_ratio"] == 2.0 and params["length"] == 3.0
    for k in ("beta_x", "beta_y", "beta_theta"):
        np.testing.assert_array_equal(getattr(back, k), getattr(oc, k))
    f = np.load(out)
    a1, a2 = grid.mesh()
    c = link_centres(a1, a2, 0.3, 2.0)
    w = np.array([2, 1, 2]) / 5
    com = np.einsum("i,ik...->...k", w, c[:, :2])
    mean = np.einsum("i,i...->...", w, c[:, 2])
    np.testing.assert_allclose(f["centre_of_mass"], com, atol=1e-14)
    np.testing.assert_allclose(f["mean_orientation"], mean, atol=1e-14)
    check = json.loads(str(f["check"]))
    rms = np.sqrt(np.mean((oc.beta_x - com[..., 0]) ** 2 + (oc.beta_y - com[..., 1]) ** 2))
    assert check["rms_beta_xy_minus_centre_of_mass"] == pytest.approx(rms / 3.0, rel=1e-12, abs=0)
    assert check["rms_centre_of_mass_offset"] == pytest.approx(
        np.sqrt(np.mean(np.sum(com**2, axis=-1))) / 3.0, rel=1e-12, abs=0
    )
    assert check["rms_beta_theta_minus_mean_orientation"] == pytest.approx(
        np.sqrt(np.mean((oc.beta_theta - mean) ** 2)), rel=1e-12, abs=0
    )
    assert check["rms_mean_orientation"] == pytest.approx(
        np.sqrt(np.mean(mean**2)), rel=1e-12, abs=0
    )
    assert 0 < check["rms_beta_xy_minus_centre_of_mass"] < check["rms_centre_of_mass_offset"]


def test_fields_are_written_on_their_own_grid(models, coords, tmp_path):
    """The fields file samples −A and the curls on a grid of its own resolution over the
    coordinates' width, in both frames."""
    out = tmp_path / "fields.npz"
    analysis.run_fields("low_re", {}, coords["low_re"], 7, out, models["low_re"])
    f = np.load(out)
    axis = np.linspace(-np.pi, np.pi, 7)
    np.testing.assert_array_equal(f["alpha"], axis)
    a1, a2 = np.meshgrid(axis, axis)
    np.testing.assert_allclose(f["fields_original"], -models["low_re"].connection(a1, a2))
    opt = coords["low_re"].height_functions(models["low_re"], a1, a2)
    for frame, h in (("original", None), ("optimized", opt)):
        assert f[f"fields_{frame}"].shape == (7, 7, 3, 2)
        assert f[f"curl_{frame}"].shape == f[f"total_{frame}"].shape == (7, 7, 3)
        if h is not None:
            np.testing.assert_array_equal(f[f"total_{frame}"], h.total)
            np.testing.assert_array_equal(f[f"curl_{frame}"], h.curl)
    assert str(f["regime"]) == "low_re" and json.loads(str(f["parameters"])) == {}


def test_shapes_are_the_links_end_to_end(unequal, tmp_path):
    """Link end points by hand: joints at (∓L, 0), outer links 2λL long at −α1 and +α2; the
    optimized view is the same links seen from the optimized frame."""
    grid = Grid(9, 2.0)
    oc = optimize(unequal, grid)
    out = tmp_path / "shapes.json"
    shapes = [(0.4, -0.9), (1.2, 0.3)]
    analysis.run_shapes("low_re", UNEQUAL, oc, shapes, out, unequal)
    record = json.loads(out.read_text())
    assert record["regime"] == "low_re" and record["parameters"] == UNEQUAL
    L, lam = 0.3, 2.0
    assert record["half_lengths"] == pytest.approx([lam * L, L, lam * L])
    for (a1, a2), item in zip(shapes, record["shapes"], strict=True):
        assert item["alpha"] == [a1, a2]
        tail = [[-L - 2 * lam * L * np.cos(a1), 2 * lam * L * np.sin(a1)], [-L, 0]]
        head = [[L, 0], [L + 2 * lam * L * np.cos(a2), 2 * lam * L * np.sin(a2)]]
        want = np.array([tail, [[-L, 0], [L, 0]], head])
        np.testing.assert_allclose(item["original"]["links"], want, atol=1e-14)
        c = link_centres(a1, a2, L, lam)
        np.testing.assert_allclose(item["original"]["com"], c[:, :2].mean(axis=0), atol=1e-14)
        assert item["original"]["mean_angle"] == pytest.approx((a2 - a1) / 3, abs=1e-15)
        h = oc.frame(a1, a2)[0]
        np.testing.assert_allclose(item["frame"], h, atol=0)
        # seen from the frame h: p' = R(−h_θ)(p − h_xy), every angle less h_θ
        rot = np.array([[np.cos(h[2]), np.sin(h[2])], [-np.sin(h[2]), np.cos(h[2])]])
        np.testing.assert_allclose(item["optimized"]["links"], (want - h[:2]) @ rot.T, atol=1e-14)
        assert item["optimized"]["mean_angle"] == pytest.approx((a2 - a1) / 3 - h[2], abs=1e-14)


@pytest.mark.parametrize("name", ["low_re", "high_re"])
def test_a_sweep_row_against_independent_integrals(models, coords, name):
    """Δx by the Purcell edge quadrature, the BVIs by line integrals of the fields (original)
    and by the optimized-frame quadrature, the cBVIs by finer area rules. At a = 2 rad the
    integrator's first pass is not accurate enough: the tolerance must reach it."""
    n, oc, a = models[name], coords[name], 2.0
    row = analysis.purcell_row(n, oc, a, 1e-11, 1.0)
    assert set(row) == set(SWEEP_COLUMNS) and row["amplitude"] == a
    dx, _ = purcell.displacement(n, a, 1.0, TOL)
    # to the tolerance asked for: the integrator's first pass is off by 8e-10 (low Re) and
    # 1e-9 (high Re) at this amplitude
    assert abs(row["dx"] - dx) < 1e-10
    square = strokes.purcell_square(a)
    true = gait.integrate(gait.original_frame(n), square, tol=1e-12)
    assert [row["dy"], row["dtheta"]] == pytest.approx(true.displacement[1:], abs=1e-10)
    line = estimates.line_integral(lambda x, y: -n.connection(x, y), square, 256)
    assert row["bvi_x_original"] == pytest.approx(line[0], rel=1e-8)
    assert abs(row["bvi_x_optimized"] - purcell.bvi(oc, n, a, 1.0, TOL)[0]) < 1e-10

    # the cBVIs: the default area rule against a finer one (in the optimized frame β's spline
    # knots cut its panels: 4e-10 apart here)
    for column, total in (
        ("cbvi_x_original", lambda x, y: original(n, x, y).total),
        ("cbvi_x_optimized", lambda x, y: oc.height_functions(n, x, y).total),
    ):
        area = estimates.area_integral(total, square, intervals=48, s_intervals=12)
        assert row[column] == pytest.approx(area[0], rel=1e-6), column


def test_sweep_rows_are_in_body_lengths(coords):
    """A swimmer three times as long moves three times as far: the row is the same."""
    long = numeric_swimmer("low_re", length=3.0)
    oc = optimize(long, Grid(15))
    one = analysis.purcell_row(numeric_swimmer("low_re"), coords["low_re"], 0.9, 1e-11, 1.0)
    three = analysis.purcell_row(long, oc, 0.9, 1e-11, 3.0)
    for k in SWEEP_COLUMNS:
        assert three[k] == pytest.approx(one[k], rel=1e-7, abs=1e-12), k


def test_the_sweep_files(models, coords, tmp_path, capsys):
    """The table holds each row exactly (shortest repr), the summary its settings, the sampled
    errors and the exact peak found between the samples."""
    table, summary = tmp_path / "sweep.csv", tmp_path / "summary.json"
    amplitudes = [0.5, 1.0, 1.25, 1.5, 2.0, 2.25]
    rows = analysis.run_sweep(
        "low_re", {}, coords["low_re"], amplitudes, 1e-10, table, summary, models["low_re"], (3.5,)
    )
    err = capsys.readouterr().err  # progress, counted, with each row's own Δx
    assert f"Purcell a=0.5 (1/6) dx={rows[0]['dx']:+.6f}" in err
    assert f"Purcell a=2.25 (6/6) dx={rows[-1]['dx']:+.6f}" in err
    with table.open() as f:
        read = list(csv.DictReader(f))
    assert list(read[0]) == list(SWEEP_COLUMNS) and len(read) == len(amplitudes)
    for r, back in zip(rows, read, strict=True):
        assert {k: float(v) for k, v in back.items()} == r
    s = json.loads(summary.read_text())
    assert (s["regime"], s["parameters"], s["tolerance"]) == ("low_re", {}, 1e-10)
    assert s["amplitudes_beyond_grid"] == [3.5] and s["grid_half_width"] == np.pi
    for k, v in analysis.summarize(rows).items():
        assert s[k] == v, k
    assert 1.0 < s["peak_amplitude"] < 1.5
    assert s["peak_dx"] == pytest.approx(
        purcell.displacement(models["low_re"], s["peak_amplitude"], 1.0, TOL)[0]
    )
    assert 2.0 < s["sign_reversal_amplitude"] < 2.25
    assert abs(s["dx_at_sign_reversal"]) < 1e-12


@pytest.mark.slow  # three stroke optimizations: 10–40 s
def test_optimal_strokes_run_each_plan(models, coords, tmp_path, capsys):
    """The most efficient stroke of the order asked for inside the grid, the best ellipse (order
    1), and the largest displacement within the joint limit; the file is the record returned."""
    n, oc, out = models["low_re"], coords["low_re"], tmp_path / "optimal.json"
    r = analysis.run_optimal_strokes("low_re", {}, oc, 2, 1.0, 1e-8, out, n)
    assert json.loads(out.read_text()) == json.loads(json.dumps(r))
    assert (r["regime"], r["parameters"], r["order"], r["joint_limit"]) == ("low_re", {}, 2, 1.0)
    assert r["c_tow"] == optimal.towing_coefficient(n)
    objectives = r["objectives"]
    orders = {k: len(v["coefficients"]["cos"]) for k, v in objectives.items()}
    assert orders == {"efficiency": 2, "max_displacement": 2, "best_ellipse": 1}
    reach = {k: np.abs(np.array(v["samples"])).max() for k, v in objectives.items()}
    assert reach["max_displacement"] <= 1.0 + 1e-9
    assert 1.0 < reach["efficiency"] <= 0.999 * np.pi and reach["best_ellipse"] <= 0.999 * np.pi
    for v in objectives.values():
        est = v["estimate"]
        assert est["efficiency"] == pytest.approx(est["dx"] / est["pathlength"], rel=1e-14, abs=0)
        assert v["efficiency"] == pytest.approx(v["distance"] / v["pathlength"], rel=1e-14, abs=0)
    assert set(r["comparison"]) == {"best_circle", "best_purcell_square"}
    err = capsys.readouterr().err
    assert "height-function table" in err and err.count("evaluations/s") == 3


def test_steps_use_the_model_they_are_given(unequal, tmp_path):
    """A model passed in (a tabulated coupled one, say) is the one used, not the closed form
    the parameters name: here the parameters say equal links and the model has unequal ones."""
    grid = Grid(9, 2.0)
    oc = analysis.run_optimize("low_re", {}, grid, tmp_path / "c.npz", unequal)
    np.testing.assert_array_equal(oc.beta_theta, optimize(unequal, grid).beta_theta)
    analysis.run_fields("low_re", {}, oc, 5, tmp_path / "f.npz", unequal)
    a1, a2 = Grid(5, 2.0).mesh()
    fields = np.load(tmp_path / "f.npz")["fields_original"]
    np.testing.assert_allclose(fields, -unequal.connection(a1, a2), rtol=1e-13, atol=1e-15)
    analysis.run_shapes("low_re", {}, oc, [(0.4, -0.9)], tmp_path / "s.json", unequal)
    com = json.loads((tmp_path / "s.json").read_text())["shapes"][0]["original"]["com"]
    np.testing.assert_allclose(com, link_centres(0.4, -0.9, 0.3, 2.0)[:, :2].mean(axis=0))
    table, summary = tmp_path / "sweep.csv", tmp_path / "summary.json"
    rows = analysis.run_sweep("low_re", {}, oc, [0.5], 1e-10, table, summary, unequal)
    assert abs(rows[0]["dx"] - purcell.displacement(unequal, 0.5, 1.0, TOL)[0]) < 1e-10
