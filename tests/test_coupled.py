"""The coupled high-Re swimmer: the boundary-integral solver against closed forms, exact
derivatives against finite differences, symmetries, limits, and the tabulated connection."""

import json

import numpy as np
import pytest

from swimgeom.derivation import ParameterError
from swimgeom.derivation.numeric import numeric_swimmer
from swimgeom.hydrodynamics import UnresolvedShape, swimmer
from swimgeom.hydrodynamics.potential_flow import TWO_PI, Bodies, Ellipse, clearance

SHAPES = np.array([[0.3, -0.2], [1.0, 0.5], [-1.2, 1.1], [1.7, 1.6]])


def kress_single_layer(e: Ellipse, g: np.ndarray) -> np.ndarray:
    """S g on the ellipse by Kress's product quadrature for the log singularity (independent
    of the solver's self operators): S g(t) = −(1/2π) ∫ ln|x(t) − x(τ)| g(τ) dτ."""
    n, t = e.nodes, e.t
    diff = t[:, None] - t[None, :]
    m = np.arange(1, n // 2)
    lag = np.cos(np.outer(t, m)) @ (1 / m)  # circulant: R depends on t_i − t_j only
    r = -(4 * np.pi / n) * lag - (4 * np.pi / n**2) * np.cos(n // 2 * t)
    weights = r[(np.arange(n)[:, None] - np.arange(n)[None, :]) % n]
    x = e.points
    d2 = np.sum((x[:, None] - x[None]) ** 2, -1)
    sin2 = 4 * np.sin(diff / 2) ** 2
    speed2 = np.sum((np.stack([-e.a * np.sin(t), e.b * np.cos(t)], -1)) ** 2, -1)
    with np.errstate(divide="ignore", invalid="ignore"):
        smooth = np.where(np.eye(n, dtype=bool), np.log(speed2)[:, None], np.log(d2 / sin2))
    log_abs = 0.5 * (weights * 1.0)  # ½ ln(4 sin²) part, by the product rule
    integral = log_abs @ g + 0.5 * (TWO_PI / n) * smooth @ g
    return -integral / TWO_PI


@pytest.mark.parametrize("aspect, nodes", [(2, 128), (10, 256), (50, 1024)])
def test_self_operators_against_kress_quadrature(aspect, nodes):
    """The exact self operator and the isolated potentials give −S f = (½ − K) φ_iso; checked
    against S f by an independent log-singular quadrature (which needs more nodes as the
    ellipse gets slender)."""
    e = Ellipse(1.0, 1.0 / aspect, nodes)
    lhs = (0.5 * np.eye(e.nodes) - e.self_double_layer) @ e.isolated_potential
    rhs = -np.stack([kress_single_layer(e, e.data[:, k]) for k in range(3)], -1)
    np.testing.assert_allclose(lhs, rhs, atol=1e-10 * np.abs(rhs).max())


@pytest.mark.parametrize("aspect, nodes", [(2, 16), (10, 32), (10, 48), (50, 128)])
def test_self_operator_has_the_ellipse_spectrum(aspect, nodes):
    """The classical spectrum of an ellipse's double-layer (Neumann–Poincaré) operator in the
    parametric angle t: K cos mt = −½ qᵐ cos mt and K sin mt = +½ qᵐ sin mt, q = (a − b)/(a + b)
    (m = 0 is Gauss's −½), for every mode the nodes carry, the last ones included: the isolated
    potentials of the Kress test hold modes 1 and 2 only."""
    e = Ellipse(1.0, 1.0 / aspect, nodes)
    q = (e.a - e.b) / (e.a + e.b)
    for m in range(nodes // 2 + 1):
        half = 0.5 * q**m
        c, s = np.cos(m * e.t), np.sin(m * e.t)
        np.testing.assert_allclose(e.self_double_layer @ c, -half * c, rtol=0, atol=1e-13)
        np.testing.assert_allclose(e.self_double_layer @ s, half * s, rtol=0, atol=1e-13)


@pytest.mark.parametrize("aspect", [2, 10, 50])
def test_isolated_ellipse_added_mass(aspect):
    """One ellipse alone: πρb², πρa², πρ(a² − b²)²/8 to 1e-10 relative (ρ = 1)."""
    a, b = 0.7, 0.7 / aspect
    m = Bodies(Ellipse(a, b, 64), 1).solve(np.array([[0.2, -0.1, 0.4]]), np.zeros((1, 1, 3)))
    exact = np.diag([np.pi * b * b, np.pi * a * a, np.pi * (a * a - b * b) ** 2 / 8])
    np.testing.assert_allclose(m.added_mass, exact, rtol=1e-10, atol=1e-10 * exact.max())


def three_poses(d: float) -> np.ndarray:
    return np.array([[-d, 0.3 * d, 0.4], [0.0, 0.0, 0.0], [d, -0.2 * d, -0.7]])


def test_symmetric_positive_definite_and_far_field_decay():
    """The 9×9 matrix is symmetric and positive definite; pulled apart, the interaction blocks
    fall like 1/d² (dipole–dipole) and the diagonal blocks tend to the isolated ellipse."""
    e = Ellipse(0.158, 0.0158, 96)
    bodies = Bodies(e, 3)
    off = []
    for d in (0.5, 1.0, 2.0, 4.0):
        m = bodies.solve(three_poses(d), np.zeros((1, 3, 3))).added_mass
        np.testing.assert_allclose(m, m.T, atol=1e-14 * np.abs(m).max())
        assert np.linalg.eigvalsh(m).min() > 0
        block = m.copy()
        for i in range(3):
            block[3 * i : 3 * i + 3, 3 * i : 3 * i + 3] = 0
        off.append(np.abs(block).max())
        diag_error = np.abs(m[:3, :3] - e.isolated_added_mass).max()
    ratios = np.array(off[:-1]) / np.array(off[1:])
    assert np.all((ratios > 3.5) & (ratios < 4.5)), ratios  # 1/d²
    assert diag_error < 1e-3 * e.isolated_added_mass.max()


def test_decoupled_equals_closed_form_potential_flow():
    """The solver path with isolated ellipses equals the symbolic derivation with a = L − g/2
    and the potential-flow added mass (all four arrays), at parameters other than 1."""
    params = dict(length=1.7, aspect_ratio=7.0, fluid_density=2.5, body_density=0.8)
    numeric = swimmer("high_re", hydrodynamics="decoupled", joint_gap=0.15, **params).geometry(
        *SHAPES.T
    )
    closed = numeric_swimmer(
        "high_re", joint_gap=0.15, added_mass="potential_flow", **params
    ).geometry(*SHAPES.T)
    for name in ("A", "dA", "M", "dM"):
        got, want = getattr(numeric, name), getattr(closed, name)
        np.testing.assert_allclose(got, want, atol=1e-10 * np.abs(want).max(), err_msg=name)
    omega = swimmer("high_re", hydrodynamics="decoupled", joint_gap=0.15, **params).omega(*SHAPES.T)
    want = numeric_swimmer("high_re", joint_gap=0.15, added_mass="potential_flow", **params).omega(
        *SHAPES.T
    )
    np.testing.assert_allclose(omega, want, atol=1e-10 * np.abs(want).max())  # c_tow uses Ω


@pytest.fixture(scope="module")
def coupled():
    return swimmer("high_re", hydrodynamics="coupled", resolution=128)


def test_derivatives_against_finite_differences(coupled):
    """∂A, ∂M from the differentiated solve against central differences of the solver."""
    a1, a2 = 0.9, -0.6
    g = coupled.geometry(a1, a2)
    h = 1e-5
    for j, step in enumerate([(h, 0.0), (0.0, h)]):
        plus = coupled.geometry(a1 + step[0], a2 + step[1])
        minus = coupled.geometry(a1 - step[0], a2 - step[1])
        np.testing.assert_allclose(g.dA[j], (plus.A - minus.A) / (2 * h), atol=1e-8)
        scale = np.abs(g.M).max()
        np.testing.assert_allclose(g.dM[j], (plus.M - minus.M) / (2 * h), atol=1e-8 * scale)


def test_coupling_changes_the_connection(coupled):
    """Coupled and decoupled differ (by percents here), so the solver is not the identity."""
    a = coupled.connection(1.0, -0.5)
    b = swimmer("high_re", hydrodynamics="decoupled").connection(1.0, -0.5)
    assert np.abs(a - b).max() > 1e-3


def test_reflection_symmetries(coupled):
    """Mirror image (α → −α) and head–tail swap, as for the closed-form models."""
    rng = np.random.default_rng(3)
    for (a1, a2), rdot in zip(SHAPES[:3], rng.normal(size=(3, 2)), strict=True):
        xi = coupled.body_velocity(a1, a2, *rdot)
        flipped = coupled.body_velocity(-a1, -a2, *(-rdot))
        np.testing.assert_allclose(flipped, xi * [1, -1, -1], atol=1e-12)
        swapped = coupled.body_velocity(a2, a1, rdot[1], rdot[0])
        np.testing.assert_allclose(swapped, xi * [-1, 1, -1], atol=1e-12)


@pytest.mark.parametrize(
    "geometry",
    [
        pytest.param({}, id="default"),
        pytest.param(  # a long convergence check: the fast set keeps the default's
            {"aspect_ratio": 30.0, "joint_gap": 0.05},
            id="slender-narrow-gap",
            marks=pytest.mark.slow,
        ),
    ],
)
def test_automatic_resolution_meets_its_accuracy(geometry):
    """The automatic resolution's A and ∂A agree with a much finer solve to 1e-8 (the issue's
    target) at the grid domain's corners (its hardest shapes) and at random shapes, which
    take coarser resolutions from the calibration; closer shapes climb the ladder. For the
    default geometry and a slender one with a narrow gap, whose resolution differs."""
    s = swimmer("high_re", hydrodynamics="coupled", **geometry)
    w = s.domain.grid
    rng = np.random.default_rng(5)
    shapes = np.vstack([[[w, w], [w, -w], [-w, 0.3]], rng.uniform(-w, w, (4, 2))])
    shapes = np.vstack([shapes, [[s.domain.valid - 0.01, 0.0]]])  # outside the grid
    geo, _, nodes, accuracy = s.solve(*shapes.T)
    fine = swimmer("high_re", hydrodynamics="coupled", resolution=2 * int(nodes.max()), **geometry)
    fine = fine.geometry(*shapes.T)
    assert np.all(accuracy < 1e-8)
    assert len(set(nodes.tolist())) > 1  # not one resolution for all
    np.testing.assert_array_less(np.abs(geo.A - fine.A).max(axis=(-1, -2)), 1e-8)
    np.testing.assert_array_less(np.abs(geo.dA - fine.dA).max(axis=(-1, -2, -3)), 1e-8)


def test_clearance_against_an_independent_minimisation():
    """The clearance of separated ellipses at random poses equals the minimum distance found
    by Nelder–Mead from the best of a dense sampling, to 1e-10 (a wrong Newton step, tangent
    or sampling would leave the coarse sampled distance, off by up to 1e-3 here)."""
    from scipy.optimize import minimize

    e = Ellipse(1.0, 0.12, 8)
    rng = np.random.default_rng(8)
    t = np.linspace(0, TWO_PI, 2000, endpoint=False)

    def point(pose, u):
        c, s_ = np.cos(pose[2]), np.sin(pose[2])
        x, y = e.a * np.cos(u), e.b * np.sin(u)
        return np.stack([pose[0] + c * x - s_ * y, pose[1] + s_ * x + c * y], -1)

    checked = 0
    while checked < 6:
        p1 = np.array([0.0, 0.0, rng.uniform(-3, 3)])
        p2 = np.array([*rng.uniform(-1.5, 1.5, 2), rng.uniform(-3, 3)])
        got = float(clearance(e, p1, p2))
        if got < 0.01:
            continue  # overlapping or touching: not this test's case
        d = np.linalg.norm(point(p1, t)[:, None] - point(p2, t)[None], axis=-1)
        i, j = np.unravel_index(np.argmin(d), d.shape)
        best = minimize(
            lambda v, p1=p1, p2=p2: np.sum((point(p1, v[0]) - point(p2, v[1])) ** 2),
            [t[i], t[j]],
            method="Nelder-Mead",
            options={"xatol": 1e-12, "fatol": 1e-16},
        )
        assert abs(got - np.sqrt(best.fun)) < 1e-10, (p1, p2, got, np.sqrt(best.fun))
        checked += 1


def test_domain_and_refusals():
    s = swimmer("high_re", hydrodynamics="coupled")
    d = s.domain
    assert 0 < d.grid < d.valid < np.pi
    # the grid square's worst clearance is the grid clearance; its inside is clear of it
    a = np.linspace(-d.grid, d.grid, 15)
    a1, a2 = np.meshgrid(a, a)
    assert s.clearances(a1, a2).min() >= d.clearance_grid * (1 - 1e-6)
    with pytest.raises(UnresolvedShape, match=r"\(2\.5, 2\.5\).*overlap") as err:
        s.geometry(2.5, 2.5)
    need = 0.01 * s.values["a"]  # MIN_CLEARANCE a, in metres (length 1)
    assert f"needs ≥ {need:.3g} m" in str(err.value)
    assert f"{s.clearances(2.5, 2.5) * s.values['L']:.3g} m" in str(err.value)
    with pytest.raises(UnresolvedShape, match="closer than the solver"):
        s.geometry(d.valid + 1e-3, d.valid + 1e-3)
    # clearance: two ellipses side by side at a known distance
    e = Ellipse(1.0, 0.1, 8)
    c = clearance(e, np.array([0.0, 0.0, 0.0]), np.array([0.0, 0.5, 0.0]))
    assert abs(c - 0.3) < 1e-12
    with pytest.raises(ParameterError, match="added_mass"):
        swimmer("high_re", hydrodynamics="coupled", added_mass="none")
    with pytest.raises(ParameterError, match="resolution"):
        numeric_swimmer("high_re", resolution=64)
    with pytest.raises(ParameterError, match="integer"):
        swimmer("high_re", hydrodynamics="coupled", resolution=64.5)


def test_tabulated_connection(tmp_path):
    """A small table: exact at its nodes, spectrally close between them (its measured error
    is stored), refused outside its domain and for other parameters; the scallop theorem."""
    from swimgeom.hydrodynamics.table import build, load
    from swimgeom.model import gait, strokes
    from swimgeom.model.formats import save_npz

    params = {"hydrodynamics": "coupled", "joint_gap": 0.3}
    table = build("high_re", params, 9, workers=1)
    path = tmp_path / "table.npz"
    save_npz(path, **table)
    tab = load(path, "high_re", params)
    report = json.loads(str(table["report"]))
    direct = swimmer("high_re", **params)
    ax = tab.axis
    np.testing.assert_allclose(
        tab.geometry(ax[2], ax[5]).A, direct.geometry(ax[2], ax[5]).A, atol=1e-12
    )
    between = tab.geometry(0.31, -0.77).A
    err = np.abs(between - direct.geometry(0.31, -0.77).A).max()
    assert err <= 10 * report["interpolation_error"]["A"] + 1e-12
    assert report["interpolation_error"]["A"] < 5e-2  # 9 nodes per axis: a coarse table
    with pytest.raises(ValueError, match="outside"):
        tab.geometry(tab.half_width + 0.1, 0.0)
    with pytest.raises(ValueError, match="was made for"):
        load(path, "high_re", {"hydrodynamics": "coupled", "joint_gap": 0.2})
    # a reciprocal stroke (out and back along a line) gives no net motion
    line = strokes.ellipse(center=(0.2, -0.1), semi_axes=(0.8, 0.0), tilt=0.6)
    out = gait.integrate(gait.original_frame(tab), line, tol=1e-12)
    np.testing.assert_allclose(out.displacement, 0, atol=1e-12)


@pytest.mark.slow  # the CLI's table, optimize, sweep and strokes steps in turn
def test_command_line_steps_on_a_table(tmp_path, capsys):
    """The CLI: inspect solves one shape, table → optimize → sweep and strokes run on the
    table's domain, and misuse is refused with one line naming what is wrong."""
    from swimgeom.cli import main

    gap = ["--param", "hydrodynamics=coupled", "--param", "joint_gap=0.3"]
    assert main(["inspect", "high_re", *gap, "--at", "0.5", "-0.2"]) == 0
    record = json.loads(capsys.readouterr().out)
    direct = swimmer("high_re", hydrodynamics="coupled", joint_gap=0.3).connection(0.5, -0.2)
    np.testing.assert_allclose(record["A"], direct, atol=1e-15)
    assert record["accuracy"] < 1e-8 and record["resolution"] >= 32
    assert main(["inspect", "high_re", *gap, "--at", "0.5", "-0.2", "--format", "latex"]) == 2
    assert "no closed form" in capsys.readouterr().err
    table, coords = tmp_path / "table.npz", tmp_path / "coords.npz"
    assert (
        main(["table", "high_re", *gap, "--points", "9", "--workers", "1", "--out", str(table)])
        == 0
    )
    assert main(["optimize", "high_re", *gap, "--points", "9", "--out", str(coords)]) == 2
    assert "has no closed form: give --table" in capsys.readouterr().err
    wide = ["--half-width", "3.0", "--out", str(coords)]
    assert main(["optimize", "high_re", *gap, "--table", str(table), "--points", "9", *wide]) == 2
    assert "exceeds the connection table's domain" in capsys.readouterr().err
    # the closed form named on the command line (a parsed string, not the default's literal)
    paper = ["--param", "hydrodynamics=paper", "--table", str(table), "--out", str(coords)]
    for given in ([], paper[:2]):
        assert main(["optimize", "high_re", *given, *paper[2:]]) == 2
        assert "--table applies to hydrodynamics=coupled" in capsys.readouterr().err
    run = ["--table", str(table), "--coordinates", str(coords)]
    assert (
        main(
            [
                "optimize",
                "high_re",
                *gap,
                "--table",
                str(table),
                "--points",
                "9",
                "--out",
                str(coords),
            ]
        )
        == 0
    )
    w = load_half_width(coords)
    sweep = ["sweep", "high_re", *gap, *run, "--amplitudes", "0.5,1.0,2.5", "--tolerance", "1e-8"]
    out = ["--out", str(tmp_path / "s.csv"), "--summary", str(tmp_path / "s.json")]
    assert main([*sweep, *out]) == 2  # 2.5 rad is beyond the grid
    assert f"[0, {w:g}]" in capsys.readouterr().err
    assert main([*sweep, *out, "--within-grid"]) == 0
    summary = json.loads((tmp_path / "s.json").read_text())
    assert summary["amplitudes_beyond_grid"] == [2.5] and summary["grid_half_width"] == w


def load_half_width(path) -> float:
    with np.load(path) as f:
        return float(f["alpha"][-1])
