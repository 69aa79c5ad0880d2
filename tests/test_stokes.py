"""The coupled low-Re swimmer: the Stokes solver against closed forms (Chwang & Wu, Legendre
functions, the Stokes equations themselves), reciprocity, far-field decay, exact derivatives
against finite differences, symmetries, and the decoupled model's approach to RFT."""

import json

import mpmath as mp
import numpy as np
import pytest

from swimgeom.derivation import ParameterError
from swimgeom.derivation.numeric import numeric_swimmer
from swimgeom.hydrodynamics import UnresolvedShape, swimmer
from swimgeom.hydrodynamics.stokes_flow import (
    Spheroid,
    Spheroids,
    chwang_wu,
    legendre_p,
    legendre_q,
)

SHAPES = np.array([[0.3, -0.2], [1.0, 0.5], [-1.2, 1.1], [1.7, 1.6]])


@pytest.mark.parametrize("xi", [1.0005, 1.01, 1.2, 2.0, 7.5])
def test_legendre_functions_against_mpmath(xi):
    """Q_n⁽ᵏ⁾ (both recurrences: forward near the cut, backward ratios beyond; derivatives
    from Legendre's equation) and P_n⁽ᵏ⁾, k ≤ 3, against mpmath at 30 digits."""
    mp.mp.dps = 30
    degree, orders = 24, 4
    q = legendre_q(np.array([xi]), degree, orders)[:, :, 0]
    eta = 1.0 / xi - 0.3
    p = legendre_p(np.array([eta]), degree, orders)[:, :, 0]
    for n in (0, 1, 2, 7, 24):
        for k in range(orders):
            ref = mp.diff(lambda x, n=n: mp.legenq(n, 0, x, type=3), mp.mpf(xi), k)
            assert abs(q[k, n] - float(mp.re(ref))) <= 1e-10 * abs(float(mp.re(ref))), (n, k)
            pref = float(mp.diff(lambda x, n=n: mp.legendre(n, x), mp.mpf(eta), k))
            assert abs(p[k, n] - pref) <= 1e-11 * max(1.0, abs(pref)), (n, k)


def laplacian(f, pts, h=2e-3):
    """∇²f at points by central differences with one Richardson step (error O(h⁴))."""

    def at(step):
        eye = np.eye(3) * step
        return sum(f(pts + e) + f(pts - e) - 2 * f(pts) for e in eye) / step**2

    return (4 * at(h / 2) - at(h)) / 3


def test_basis_flows_solve_the_stokes_equations():
    """Every basis harmonic is harmonic, and every basis flow is divergence-free and
    satisfies μ∇²u = ∇p with p = 2μ∇·Φ (central differences at points off the body)."""
    s = Spheroid(1.0, 0.2, 6, 3)
    rng = np.random.default_rng(1)
    pts = rng.uniform(-1.5, 1.5, (5, 3)) + np.array([0.0, 0.6, 0.4])
    values = lambda p: s.harmonics(p)[0]  # noqa: E731
    assert np.abs(laplacian(values, pts)).max() < 1e-6 * np.abs(values(pts)).max()
    u, h = s.velocities, 1e-4
    eye = np.eye(3) * h
    div = sum((u(pts + e)[:, k] - u(pts - e)[:, k]) / (2 * h) for k, e in enumerate(eye))
    assert np.abs(div).max() < 1e-6 * np.abs(u(pts)).max()
    # ∇²u against ∇p/μ: p = 2μ∇·Φ; for a Φ_k flow ∇·Φ = ∂_k h, so ∇p/μ = 2∇(∂_k h)
    lap_u = laplacian(u, pts)
    for col, (field, n, m) in enumerate(s.modes):
        if field == 2:  # χ: a potential flow, ∇²∇χ = 0
            want = np.zeros((len(pts), 3))
        else:
            k = s.harmonic_index.index((n, m))
            dk = lambda p, f=field, k=k: s.harmonics(p)[1][k][:, f]  # noqa: E731
            want = np.stack([(dk(pts + e) - dk(pts - e)) / h for e in eye], -1)
        np.testing.assert_allclose(
            lap_u[:, :, col], s.scale[col] * want, atol=1e-5 * np.abs(lap_u).max()
        )


@pytest.mark.parametrize("aspect", [5, 20, 100])
def test_isolated_spheroid_against_chwang_wu(aspect):
    """Axial and transverse force and transverse-axis torque of one spheroid, 1e-10 relative
    (the issue asks 1e-6): its exact solution has finitely many terms in the basis."""
    s = Spheroid(0.95, 0.95 / aspect, 8, 2)
    np.testing.assert_allclose(s.isolated, chwang_wu(0.95, 0.95 / aspect), rtol=1e-10, atol=1e-12)


def test_chwang_wu_tends_to_the_sphere():
    np.testing.assert_allclose(
        np.diag(chwang_wu(1.0, 1.0 - 1e-6)), [6 * np.pi, 6 * np.pi, 8 * np.pi], rtol=1e-5
    )


def three_poses(d: float) -> np.ndarray:
    return np.array([[-d, 0.3 * d, 0.4], [0.0, 0.0, 0.0], [d, -0.2 * d, -0.7]])


def test_reciprocity_positivity_and_far_field_decay():
    """R is symmetric to the convergence level and positive definite; pulled apart, the
    interaction blocks fall like 1/d (Stokeslet–Stokeslet) and the diagonal blocks tend to
    the isolated spheroid's."""
    sp = Spheroid(0.95, 0.95 / 20, 16, 2)
    bodies = Spheroids(sp, 3)
    off = []
    exact = chwang_wu(0.95, 0.95 / 20)
    for d in (4.0, 8.0, 16.0, 32.0):
        R = bodies.solve(three_poses(d), np.zeros((0, 3, 3))).resistance
        np.testing.assert_allclose(R, R.T, atol=1e-7 * np.abs(R).max())
        assert np.linalg.eigvalsh(0.5 * (R + R.T)).min() > 0
        block = R.copy()
        for i in range(3):
            block[3 * i : 3 * i + 3, 3 * i : 3 * i + 3] = 0
        off.append(np.abs(block[:2, 3:5]).max())  # force–force interactions of links 1, 2
        diag_error = np.abs(R[:3, :3] - exact).max() / np.abs(exact).max()
    ratios = np.array(off[:-1]) / np.array(off[1:])
    assert np.all((ratios > 1.8) & (ratios < 2.2)), ratios  # 1/d
    assert diag_error < 0.05


@pytest.fixture(scope="module")
def coupled():
    return swimmer("low_re", hydrodynamics="coupled", resolution=16)


def test_derivatives_against_finite_differences(coupled):
    """∂A, ∂M from the complex-step differentiated solve against central differences."""
    a1, a2 = 0.9, -0.6
    g = coupled.geometry(a1, a2)
    h = 1e-5
    for j, step in enumerate([(h, 0.0), (0.0, h)]):
        plus = coupled.geometry(a1 + step[0], a2 + step[1])
        minus = coupled.geometry(a1 - step[0], a2 - step[1])
        np.testing.assert_allclose(g.dA[j], (plus.A - minus.A) / (2 * h), atol=1e-8)
        scale = np.abs(g.M).max()
        np.testing.assert_allclose(g.dM[j], (plus.M - minus.M) / (2 * h), atol=1e-8 * scale)


def test_reflection_symmetries(coupled):
    """Mirror image (α → −α) and head–tail swap, as for the closed-form models."""
    rng = np.random.default_rng(3)
    for (a1, a2), rdot in zip(SHAPES[:3], rng.normal(size=(3, 2)), strict=True):
        xi = coupled.body_velocity(a1, a2, *rdot)
        flipped = coupled.body_velocity(-a1, -a2, *(-rdot))
        np.testing.assert_allclose(flipped, xi * [1, -1, -1], atol=1e-11)
        swapped = coupled.body_velocity(a2, a1, rdot[1], rdot[0])
        np.testing.assert_allclose(swapped, xi * [-1, 1, -1], atol=1e-11)


@pytest.mark.slow  # many Stokes solves
def test_scallop_theorem():
    """A reciprocal stroke (out and back along a line) gives no net motion, on the solver."""
    from swimgeom.model import gait, strokes

    s = swimmer("low_re", hydrodynamics="coupled", resolution=8)
    line = strokes.ellipse(center=(0.2, -0.1), semi_axes=(0.8, 0.0), tilt=0.6)
    out = gait.integrate(gait.original_frame(s), line, tol=1e-10)
    np.testing.assert_allclose(out.displacement, 0, atol=1e-12)


def test_coupling_changes_the_connection(coupled):
    a = coupled.connection(1.0, -0.5)
    b = swimmer("low_re", hydrodynamics="decoupled").connection(1.0, -0.5)
    assert np.abs(a - b).max() > 1e-3


def test_physical_units():
    """Length scales A's x, y rows and M by L³; viscosity scales M only."""
    base = swimmer("low_re", hydrodynamics="coupled", resolution=12)
    other = swimmer("low_re", hydrodynamics="coupled", resolution=12, length=2.5, viscosity=3.0)
    g, h = base.geometry(0.7, -0.4), other.geometry(0.7, -0.4)
    np.testing.assert_allclose(h.A, g.A * np.array([2.5, 2.5, 1.0])[:, None], rtol=1e-12)
    np.testing.assert_allclose(h.M, g.M * 3.0 * 2.5**3, rtol=1e-12)


def test_decoupled_spheroids_approach_rft():
    """Isolated slender spheroids: the drag ratio tends to RFT's 2 and the torque to RFT's
    (transverse drag × a²/3) like 1/ln(aspect), and the decoupled connection at a small gap
    tends to RFT's (r = 2) at that rate: error × ln(aspect) settles (measured ≈ 0.036)."""
    aspects = np.array([10.0, 100.0, 1000.0, 1e4])
    shapes = SHAPES[:3]
    rft = numeric_swimmer("low_re").connection(*shapes.T)
    ratios, torques, errors = [], [], []
    for aspect in aspects:
        R = chwang_wu(1.0, 1.0 / aspect)
        ratios.append(R[1, 1] / R[0, 0])
        torques.append(3 * R[2, 2] / R[1, 1])
        d = swimmer("low_re", hydrodynamics="decoupled", aspect_ratio=aspect, joint_gap=0.02)
        errors.append(np.abs(d.connection(*shapes.T) - rft).max())
    ratios, torques, errors = np.array(ratios), np.array(torques), np.array(errors)
    log = np.log(aspects)
    for deviation in (2 - ratios, torques - 1, errors):
        assert np.all(deviation > 0) and np.all(np.diff(deviation) < 0)
        scaled = deviation * log
        assert abs(scaled[-1] / scaled[-2] - 1) < 0.1, scaled  # ∝ 1/ln(aspect)


def test_domain_and_refusals():
    s = swimmer("low_re", hydrodynamics="coupled")
    d = s.domain
    assert 0 < d.grid < d.valid < np.pi
    with pytest.raises(UnresolvedShape, match=r"\(2\.6, 2\.6\).*overlap"):
        s.geometry(2.6, 2.6)
    with pytest.raises(ParameterError, match="drag_ratio"):
        swimmer("low_re", hydrodynamics="coupled", drag_ratio=3)
    with pytest.raises(ParameterError, match="aspect_ratio applies to hydrodynamics=coupled"):
        numeric_swimmer("low_re", aspect_ratio=20)
    with pytest.raises(ParameterError, match="resolution applies to hydrodynamics=coupled only"):
        swimmer("low_re", hydrodynamics="decoupled", resolution=16)
    with pytest.raises(ParameterError, match="integer"):
        swimmer("low_re", hydrodynamics="coupled", resolution=16.5)


@pytest.mark.slow
def test_automatic_resolution_meets_its_accuracy():
    """The calibrated resolution's A and ∂A agree with a finer solve to 1e-6 (the issue's aim)
    at the grid domain's corners (the hardest shapes) and at random shapes."""
    s = swimmer("low_re", hydrodynamics="coupled")
    w = s.domain.grid
    rng = np.random.default_rng(5)
    shapes = np.vstack([[[w, w], [w, -w]], rng.uniform(-w, w, (3, 2))])
    geo, _, degree, accuracy = s.solve(*shapes.T)
    finer = s.LADDER[s.LADDER.index(int(degree.max())) + 1]
    fine = swimmer("low_re", hydrodynamics="coupled", resolution=finer).geometry(*shapes.T)
    assert np.all(accuracy < 1e-6)
    np.testing.assert_array_less(np.abs(geo.A - fine.A).max(axis=(-1, -2)), 1e-6)
    np.testing.assert_array_less(np.abs(geo.dA - fine.dA).max(axis=(-1, -2, -3)), 1e-6)


def test_inspect_at_a_shape(capsys):
    from swimgeom.cli import main

    args = ["inspect", "low_re", "--param", "hydrodynamics=coupled", "--at", "0.5", "-0.2"]
    assert main(args) == 0
    record = json.loads(capsys.readouterr().out)
    direct = swimmer("low_re", hydrodynamics="coupled").connection(0.5, -0.2)
    np.testing.assert_allclose(record["A"], direct, atol=1e-15)
    assert record["resolution_unit"] == "harmonic degree" and record["accuracy"] < 1e-6


@pytest.mark.slow  # two process pools
def test_table_does_not_depend_on_the_worker_count():
    """Chunks of a few shapes still take the calibrated resolution: one worker and three give
    the same table, byte for byte."""
    from swimgeom.hydrodynamics.table import build

    params = {"hydrodynamics": "coupled", "joint_gap": 0.3}
    one, three = build("low_re", params, 3, workers=1), build("low_re", params, 3, workers=3)
    for key in ("geometry", "omega", "resolution", "accuracy"):
        assert one[key].tobytes() == three[key].tobytes(), key
