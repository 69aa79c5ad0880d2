"""Analysis: gait integration, Stokes, small-stroke limit, optimized coordinates, paper claims."""

import dataclasses
import types

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from swimgeom.derivation import derive
from swimgeom.model import analysis, estimates, gait, se2, strokes
from swimgeom.model.coordinates import OptimizedCoordinates, optimize, q1_operators
from swimgeom.model.fields import Grid, original

LOOPS = [
    strokes.purcell_square(0.8),
    strokes.ellipse((0.3, -0.2), (1.1, 0.4), 0.6),
    strokes.circle((0.5, 0.5), 0.7, clockwise=False),
    strokes.Fourier([0.1, 0.0], [[1.0, 0.2], [0.2, -0.1]], [[0.0, -0.9], [0.15, 0.1]]),
    strokes.Sampled(
        np.column_stack(
            [
                np.cos(np.linspace(0, 2 * np.pi, 40, endpoint=False)),
                0.6 * np.sin(np.linspace(0, 2 * np.pi, 40, endpoint=False)),
            ]
        )
    ),
]


@pytest.fixture(scope="module")
def coords(models):
    return {name: optimize(models[name], Grid(31)) for name in ("low_re", "high_re")}


def reference_integration(numeric, stroke):
    """An independent integrator: ẋ = R(θ) ξ with scipy's DOP853, per smooth piece."""
    xi_of = gait.original_frame(numeric)

    def rhs(t, y):
        xi = xi_of(stroke.position(np.array([t])), stroke.velocity(np.array([t])))[0]
        c, s = np.cos(y[2]), np.sin(y[2])
        return [c * xi[0] - s * xi[1], s * xi[0] + c * xi[1], xi[2]]

    y = np.zeros(3)
    for a, b in zip(stroke.breaks[:-1], stroke.breaks[1:], strict=True):
        # evaluate strictly inside the piece: polygons are smooth only between corners
        sol = solve_ivp(
            lambda t, z, a=a, b=b: rhs(np.clip(t, a + 1e-12, b - 1e-12), z),
            (a, b),
            y,
            method="DOP853",
            rtol=1e-13,
            atol=1e-14,
        )
        y = sol.y[:, -1]
    return y


@pytest.mark.parametrize("name", ["low_re", "high_re"])
def test_gait_matches_independent_integrator(models, name):
    for stroke in LOOPS[:4]:
        ours = gait.integrate(gait.original_frame(models[name]), stroke, tol=1e-11)
        np.testing.assert_allclose(
            ours.displacement, reference_integration(models[name], stroke), atol=1e-10
        )


def test_gait_converges_under_refinement(models):
    xi = gait.original_frame(models["low_re"])
    stroke = LOOPS[1]
    exact = gait.integrate(xi, stroke, tol=1e-13).displacement
    errors = [
        np.max(
            np.abs(
                gait._magnus(
                    lambda t: xi(stroke.position(t), stroke.velocity(t)), stroke.breaks, n
                )[0]
                - exact
            )
        )
        for n in (8, 16, 32)
    ]
    assert errors[0] > errors[1] > errors[2]
    assert errors[1] / errors[2] > 12  # fourth order: ×16 per halving


def _counting(xi):
    """``xi`` and the list it appends each call's number of shapes to (the Magnus nodes)."""
    calls = []

    def counted(r, rdot):
        calls.append(len(r))
        return xi(r, rdot)

    return counted, calls


@pytest.mark.parametrize("stroke", LOOPS[:2], ids=["square", "ellipse"])
def test_gait_reports_its_intervals_and_an_error_that_bounds_the_true_one(models, stroke):
    """GaitResult.intervals is the number of Magnus steps of the result returned (counted at
    the body velocity: two nodes per step), and GaitResult.error bounds its true error, at
    the default tolerance 1e-10 too: the result is the finer of two passes at double the
    steps. Mutation survivors: the count's pieces len(breaks) − 1 → len(breaks) ^ 1, steps
    per piece ± 1, doubling 2n → 2 + n (whose last change no longer bounds the error), the
    default tolerance, and a mutable result."""
    xi = gait.original_frame(models["low_re"])
    counted, rows = _counting(xi)
    exact = gait.integrate(xi, stroke, tol=1e-14)
    for tol in (1e-6, None):
        rows.clear()
        result = gait.integrate(counted, stroke, **({} if tol is None else {"tol": tol}))
        assert result.intervals == rows[-1] // 2 == rows[-2]  # last pass: twice the one before
        assert result.intervals % (len(stroke.breaks) - 1) == 0
        true = max(
            np.max(np.abs(result.displacement - exact.displacement)),
            np.max(np.abs(result.bvi - exact.bvi)),
        )
        assert 0 < true <= result.error < (tol or 1e-10)
    with pytest.raises(dataclasses.FrozenInstanceError):
        result.error = 0.0


FIGURE_EIGHT = strokes.Fourier([0.2, -0.1], [[0.0, 0.0], [0.0, 0.0]], [[1.2, 0.0], [0.0, 0.7]])
TWICE_ROUND = strokes.Fourier([0.3, 0.1], [[0.0, 0.0], [0.6, 0.0]], [[0.0, 0.0], [0.0, 0.6]])


def test_area_integral_weights_by_winding_number():
    """Self-intersecting loops, as the docstring claims: a figure eight's lobes cancel, a circle
    run round twice counts twice (f ≡ 1 gives the signed, winding-weighted area)."""

    def one(a1, a2):
        return np.ones((*np.shape(a1), 1))

    assert estimates.area_integral(one, FIGURE_EIGHT)[0] == pytest.approx(0.0, abs=1e-12)
    assert estimates.area_integral(one, TWICE_ROUND)[0] == pytest.approx(2 * np.pi * 0.36)

    def left(a1, a2):  # only the left lobe (α1 < 0.2) of the figure eight has weight
        return (a1 - 0.2)[..., None]

    lobes = estimates.area_integral(left, FIGURE_EIGHT)[0]
    assert abs(lobes) > 0.1  # the lobes' opposite orientations do not cancel here


@pytest.mark.parametrize("name", ["low_re", "high_re"])
def test_stokes_on_self_intersecting_loops(models, name):
    n = models[name]
    for stroke in (FIGURE_EIGHT, TWICE_ROUND):
        line = estimates.line_integral(lambda a, b: original(n, a, b).fields, stroke, 128)
        area = estimates.area_integral(lambda a, b: original(n, a, b).curl, stroke, 64, 8)
        np.testing.assert_allclose(area, line, atol=1e-8)


@pytest.mark.parametrize(
    "start, passes",
    [
        (4, [4, 8, 16, 32, 64]),
        (3, [3, 6, 12, 24, 48]),
        (1, [1, 2, 4, 8, 16, 32, 64]),
        (32, [32, 64]),
    ],
)
def test_gait_work_is_bounded_by_max_intervals(models, start, passes):
    """An unreachable tolerance raises after passes of start, 2·start, … intervals per piece,
    none beyond max_intervals, also when it is no power-of-two multiple of the start (the
    stroke CLI's bound is not; `n >= max` → `n == max` looped forever there)."""
    xi, stroke = gait.original_frame(models["low_re"]), LOOPS[1]
    counted, nodes = _counting(xi)
    message = f"did not reach tolerance 1e-300 with {passes[-1]} intervals per piece"
    with pytest.raises(RuntimeError, match=message):
        gait.integrate(counted, stroke, tol=1e-300, start_intervals=start, max_intervals=64)
    assert [k // (2 * (len(stroke.breaks) - 1)) for k in nodes] == passes  # intervals per piece
    for bad in (0, 33, 2.0):
        with pytest.raises(ValueError, match="start_intervals must be an integer from 1"):
            gait.integrate(xi, stroke, start_intervals=bad, max_intervals=64)


@pytest.mark.parametrize("tol", [float("nan"), 0.0, -1e-3, float("inf")])
def test_gait_rejects_bad_tolerance(models, tol):
    with pytest.raises(ValueError, match="tolerance must be a positive number"):
        gait.integrate(gait.original_frame(models["low_re"]), LOOPS[0], tol=tol)


@pytest.mark.parametrize("name", ["low_re", "high_re"])
def test_stokes(models, name):
    n = models[name]
    for stroke in LOOPS:
        line = estimates.line_integral(lambda a, b: original(n, a, b).fields, stroke)
        area = estimates.area_integral(lambda a, b: original(n, a, b).curl, stroke)
        np.testing.assert_allclose(area, line, atol=1e-8)
        # and the line integral is the BVI of the gait integrator
        bvi = gait.integrate(gait.original_frame(n), stroke).bvi
        np.testing.assert_allclose(bvi, line, atol=1e-9)


@pytest.mark.parametrize("name", ["low_re", "high_re"])
def test_small_strokes_follow_total_curvature(models, name):
    n = models[name]
    centre = np.array([0.4, -0.3])
    da = original(n, *centre).total
    ratios = []
    for a in (0.4, 0.1, 0.0125):
        sq = strokes.Polygon(
            centre + a * np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]])
        )  # clockwise
        d = gait.integrate(gait.original_frame(n), sq, tol=1e-14).displacement
        ratios.append(d[0] / (-da[0] * (2 * a) ** 2))
    # the deviation is O(a) (start-point conjugation, higher brackets): it shrinks towards 0
    assert abs(ratios[-1] - 1) < 0.1 * abs(ratios[0] - 1) and abs(ratios[-1] - 1) < 1e-3


@pytest.mark.parametrize("name", ["low_re", "high_re"])
def test_symmetric_strokes_go_straight(models, name):
    for a in (0.5, 1.5, 2.2):
        d = gait.integrate(
            gait.original_frame(models[name]), strokes.purcell_square(a)
        ).displacement
        assert abs(d[1]) < 1e-12 and abs(d[2]) < 1e-12


def test_isotropic_drag_does_not_translate(derivation_cache):
    """Becker et al. 2003: with r = 1 the centre of mass returns after any closed stroke."""
    n = derive("low_re", drag_ratio=1).numeric()
    for stroke in LOOPS:
        com_world_shift(n, stroke)


def test_floating_snake_can_only_rotate(derivation_cache):
    """Paper §2.4: without added mass the centre of mass is fixed; only net rotation remains."""
    n = derive("high_re", added_mass="none").numeric()
    rotations = [com_world_shift(n, stroke) for stroke in LOOPS]
    assert max(abs(r) for r in rotations) > 1e-3  # it does rotate


def com_world_shift(n, stroke):
    result = gait.integrate(gait.original_frame(n), stroke, tol=1e-12)
    com = n.link_poses(*stroke.position(0.0))[:, :2].mean(axis=0)
    moved = se2.compose(result.displacement, np.array([*com, 0.0]))[:2]
    np.testing.assert_allclose(moved, com, atol=1e-10)
    return result.displacement[2]


@pytest.mark.parametrize("points", [5, 6])
def test_q1_operators_integrate_bilinear_products_exactly(points):
    """The Q1 operators with 2×2 Gauss quadrature reproduce the exact finite-element mass and
    stiffness matrices, tensor products of the 1D ones (h/6 [2 1; 1 2], [1 −1; −1 1]/h), on
    odd and even grids. Mutation survivors: the Gauss points √3/6 → √3//6 (a midpoint rule),
    the weights h²/4 → h + h/4, and the elements' range n − 1 → n ^ 1 (equal for odd n)."""
    grid = Grid(points, 1.3)
    ops = q1_operators(grid)
    h = grid.axis[1] - grid.axis[0]
    m1 = np.diag(np.full(points, 2 * h / 3)) + (h / 6) * (
        np.eye(points, k=1) + np.eye(points, k=-1)
    )
    m1[0, 0] = m1[-1, -1] = h / 3
    k1 = (2 * np.eye(points) - np.eye(points, k=1) - np.eye(points, k=-1)) / h
    k1[0, 0] = k1[-1, -1] = 1 / h
    w = ops.weights[:, None]
    value, d1, d2 = (m.toarray() for m in (ops.value, ops.d1, ops.d2))
    np.testing.assert_allclose(value.T @ (w * value), np.kron(m1, m1), atol=1e-14)  # i2 * n + i1
    np.testing.assert_allclose(d1.T @ (w * d1), np.kron(m1, k1), atol=1e-13)
    np.testing.assert_allclose(d2.T @ (w * d2), np.kron(k1, m1), atol=1e-13)
    # the points too: 2×2 Gauss integrates (α1 + 0.3)³ (α2 − 0.2)² exactly

    def antiderivative(c, k):
        return ((1.3 + c) ** (k + 1) - (c - 1.3) ** (k + 1)) / (k + 1)

    a1, a2 = ops.points.T
    quadrature = np.sum(ops.weights * (a1 + 0.3) ** 3 * (a2 - 0.2) ** 2)
    assert quadrature == pytest.approx(
        antiderivative(0.3, 3) * antiderivative(-0.2, 2), rel=1e-13, abs=0
    )
    with pytest.raises(dataclasses.FrozenInstanceError):
        ops.weights = None
    # each map at the points themselves: a Q1 function's value and gradient, exactly (the
    # matrices above are blind to a Gauss point's shape function taken from its mirror point)
    n1, n2 = grid.mesh()
    nodal = (0.4 - 0.7 * n1 + 1.1 * n2 + 0.9 * n1 * n2).ravel()  # numbered i2 * n + i1
    np.testing.assert_allclose(value @ nodal, 0.4 - 0.7 * a1 + 1.1 * a2 + 0.9 * a1 * a2, atol=1e-14)
    np.testing.assert_allclose(d1 @ nodal, -0.7 + 0.9 * a2, atol=1e-13)
    np.testing.assert_allclose(d2 @ nodal, 1.1 + 0.9 * a1, atol=1e-13)


@pytest.mark.parametrize("name", ["low_re", "high_re"])
def test_optimized_xy_shift_minimises_its_functional(models, name):
    """(β_x, β_y) is the minimiser of the module docstring's functional
    ∫ |A⃗^x + ∇E_x − E_y A⃗^θ|² + |A⃗^y + ∇E_y + E_x A⃗^θ|², written out here from the Q1
    operators (checked exactly above): J is quadratic, so its central difference is the
    exact directional derivative, zero at the minimum in every direction. (A mutation
    survivor fed A⃗^θ's wrong component into the solve, and every other test passed.)"""
    n, grid = models[name], Grid(9)
    oc, ops = optimize(n, grid), q1_operators(grid)
    f = original(n, ops.points[:, 0], ops.points[:, 1]).fields  # (Q, component, α-direction)

    def functional(ex, ey):
        grad_x = np.stack([ops.d1 @ ex, ops.d2 @ ex], axis=-1)
        grad_y = np.stack([ops.d1 @ ey, ops.d2 @ ey], axis=-1)
        rx = f[:, 0] + grad_x - (ops.value @ ey)[:, None] * f[:, 2]
        ry = f[:, 1] + grad_y + (ops.value @ ex)[:, None] * f[:, 2]
        return np.sum(ops.weights[:, None] * (rx**2 + ry**2))

    ex, ey = oc.beta_x.ravel(), oc.beta_y.ravel()  # nodes i2 * n + i1
    j0, eps = functional(ex, ey), 1e-2
    for v in np.random.default_rng(3).standard_normal((6, 2, ex.size)):
        jp = functional(ex + eps * v[0], ey + eps * v[1])
        jm = functional(ex - eps * v[0], ey - eps * v[1])
        slope, curvature = (jp - jm) / (2 * eps), (jp + jm - 2 * j0) / eps**2
        assert curvature > 0 and abs(slope) < 1e-12 * (curvature + j0)  # measured: |slope| ≤ 1e-14


@pytest.mark.parametrize("name", ["low_re", "high_re"])
def test_optimized_theta_field(models, coords, name):
    n, oc = models[name], coords[name]
    a1, a2 = Grid(41, 3.0).mesh()
    orig, opt = original(n, a1, a2), oc.height_functions(n, a1, a2)
    np.testing.assert_allclose(
        opt.curl[..., 2], orig.curl[..., 2], atol=1e-12
    )  # θ height unchanged
    # weak divergence and normal flux of the discrete optimized field vanish (Neumann problem)
    ops = q1_operators(oc.grid)
    f = original(n, ops.points[:, 0], ops.points[:, 1]).fields[:, 2]
    bt = -oc.beta_theta.ravel()
    new = f - np.stack([ops.d1 @ bt, ops.d2 @ bt], axis=-1)
    weak_div = ops.d1.T @ (ops.weights * new[:, 0]) + ops.d2.T @ (ops.weights * new[:, 1])
    before = ops.d1.T @ (ops.weights * f[:, 0]) + ops.d2.T @ (ops.weights * f[:, 1])
    assert np.max(np.abs(weak_div)) < 1e-10 * np.max(np.abs(before)) + 1e-13
    # pointwise, between nodes (spline): far smaller divergence than the original field
    h = 1e-5

    def div(fn):
        return (
            fn(a1 + h, a2)[..., 0]
            - fn(a1 - h, a2)[..., 0]
            + fn(a1, a2 + h)[..., 1]
            - fn(a1, a2 - h)[..., 1]
        ) / (2 * h)

    d_new = div(lambda x, y: oc.height_functions(n, x, y).fields[..., 2, :])
    d_old = div(lambda x, y: original(n, x, y).fields[..., 2, :])
    assert np.sqrt(np.mean(d_new**2)) < 0.1 * np.sqrt(np.mean(d_old**2))
    # re-zeroed at the origin shape
    assert abs(oc.frame(0.0, 0.0)[0][2]) < 1e-12


class GradientField:
    """A stand-in connection whose θ field is the gradient of φ = 0.3 sin α1 + 0.2 α2 +
    0.1 α1 α2 + 0.05 α2², with no symmetry (every model here is head-tail symmetric, which
    zeroes β_θ at the origin by itself), and no x or y field."""

    @staticmethod
    def phi(a1, a2):
        return 0.3 * np.sin(a1) + 0.2 * a2 + 0.1 * a1 * a2 + 0.05 * a2**2

    def geometry(self, a1, a2):
        a1, a2 = np.broadcast_arrays(np.asarray(a1, float), np.asarray(a2, float))
        a = np.zeros((*a1.shape, 3, 2))
        a[..., 2, 0] = -(0.3 * np.cos(a1) + 0.1 * a2)  # fields are −A
        a[..., 2, 1] = -(0.2 + 0.1 * a1 + 0.1 * a2)
        return types.SimpleNamespace(A=a, dA=np.zeros((*a1.shape, 2, 3, 2)))


def test_optimized_theta_of_a_gradient_field_is_its_potential():
    """A⃗^θ = ∇φ is all gradient: β_θ = −(φ − φ(0)) (zero at the origin shape, not at the
    pinned corner node), converging at the nodes at fourth order on this field (measured
    4.009, 4.001: Q1 elements superconverge at the nodes of a uniform grid); with no x and y
    fields the shift is zero."""
    errors = []
    for points in (9, 17, 33):
        grid = Grid(points, 2.0)
        oc = optimize(GradientField(), grid)
        a1, a2 = grid.mesh()
        errors.append(np.max(np.abs(oc.beta_theta + GradientField.phi(a1, a2))))
        assert abs(oc.frame(0.0, 0.0)[0][2]) < 1e-14
        assert np.max(np.abs(oc.beta_x)) < 1e-14 and np.max(np.abs(oc.beta_y)) < 1e-14
    rates = np.log2(np.array(errors[:-1]) / errors[1:])
    assert errors[-1] < 1e-7 and np.all((rates > 3.7) & (rates < 4.3)), (errors, rates)


def test_optimized_frame_is_the_bicubic_interpolant_of_beta():
    """Nodal values of cubic polynomials come back exactly between the nodes, with their
    gradients; the record is read-only; a narrow grid holds its own edge."""
    grid = Grid(7, 0.5)
    a1, a2 = grid.mesh()
    cubic = [
        0.2 + a1**3 - 0.5 * a1 * a2**2,
        a2**3 + 0.3 * a1**2 * a2 - a1,
        0.7 * a1**2 * a2 + 0.1 * a2**2,
    ]
    oc = OptimizedCoordinates(grid, *cubic)
    p1, p2 = np.array([0.13, -0.41, 0.5]), np.array([-0.27, 0.33, -0.5])
    h, dh = oc.frame(p1, p2)
    want = np.stack(
        [
            0.2 + p1**3 - 0.5 * p1 * p2**2,
            p2**3 + 0.3 * p1**2 * p2 - p1,
            0.7 * p1**2 * p2 + 0.1 * p2**2,
        ],
        axis=-1,
    )
    np.testing.assert_allclose(h, want, atol=1e-13)
    d1 = np.stack([3 * p1**2 - 0.5 * p2**2, 0.6 * p1 * p2 - 1, 1.4 * p1 * p2], axis=-1)
    d2 = np.stack([-p1 * p2, 3 * p2**2 + 0.3 * p1**2, 0.7 * p1**2 + 0.2 * p2], axis=-1)
    np.testing.assert_allclose(dh, np.stack([d1, d2], axis=-2), atol=1e-12)
    assert np.all(np.isfinite(oc.frame(0.5 * (1 + 5e-13), -0.5)[0]))
    with pytest.raises(ValueError, match="outside"):
        oc.frame(0.5 * (1 + 1e-11), 0.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        oc.beta_x = None


@pytest.mark.parametrize("name", ["low_re", "high_re"])
def test_optimized_curl_matches_finite_differences(models, coords, name):
    """curl' from gauge covariance (DA' = Ad_h⁻¹ DA) against differences of the optimized fields."""
    n, oc = models[name], coords[name]
    pts = np.random.default_rng(5).uniform(-2.5, 2.5, size=(8, 2))
    h = 1e-5
    f = lambda x, y: oc.height_functions(n, x, y).fields  # noqa: E731
    a1, a2 = pts[:, 0], pts[:, 1]
    fd = (
        f(a1 + h, a2)[..., :, 1]
        - f(a1 - h, a2)[..., :, 1]
        - f(a1, a2 + h)[..., :, 0]
        + f(a1, a2 - h)[..., :, 0]
    ) / (2 * h)
    np.testing.assert_allclose(oc.height_functions(n, a1, a2).curl, fd, atol=1e-5)


def test_optimized_displacement_is_conjugate(models, coords):
    n, oc = models["high_re"], coords["high_re"]
    stroke = LOOPS[1]
    d = gait.integrate(gait.original_frame(n), stroke, tol=1e-12).displacement
    d_opt = gait.integrate(oc.body_velocity(n), stroke, tol=1e-12).displacement
    h0 = oc.frame(*stroke.position(0.0))[0]
    np.testing.assert_allclose(d_opt, se2.compose(se2.inverse(h0), se2.compose(d, h0)), atol=1e-10)


def test_frame_outside_grid_is_refused(coords):
    """Either angle beyond the grid is refused; the grid's edge itself, to rounding, is a shape
    it holds."""
    oc = coords["low_re"]
    for shape in ((4.0, 0.0), (0.0, -4.0), ([0.0, 0.1], [0.2, 3.2])):
        with pytest.raises(ValueError, match="outside the optimized-coordinate grid"):
            oc.frame(*shape)
    h, dh = oc.frame([np.pi, -np.pi], [-np.pi, np.pi])
    assert np.all(np.isfinite(h)) and np.all(np.isfinite(dh))
    edge = np.pi * (1 + 5e-13)  # rounding beyond the edge (a stroke's corner) is the edge
    assert np.all(np.isfinite(oc.frame(edge, -edge)[0]))


def test_paper_claims_low_re(models, coords):
    rows = [
        analysis.purcell_row(models["low_re"], coords["low_re"], a, 1e-10, 1.0)
        for a in np.arange(0.125, 2.26, 0.125)
    ]
    s = analysis.summarize(rows)
    assert s["max_rel_error_bvi_optimized"] < 0.02  # paper §6.1: essentially exact to 1 rad
    assert s["max_rel_error_bvi_original"] > 0.5  # the original-coordinate BVI is far off
    assert 1.0 < s["sampled_peak_amplitude"] < 1.75  # exact peak and reversal: test_purcell
    assert rows[-1]["dx"] < 0 < rows[0]["dx"]


def test_grid_refuses_what_is_not_a_grid():
    """A grid needs an integer ≥ 3 of points per axis and a finite positive half width; its
    values and the height functions' are read-only (cosmic-ray survivors: every part of that
    check, and `frozen`)."""
    import dataclasses

    for points in (2, 3.5, -3, 0):
        with pytest.raises(ValueError, match=rf"integer ≥ 3, got {points!r}"):
            Grid(points)
    for width in (0.0, -1.0, float("nan"), float("inf"), -float("inf")):
        with pytest.raises(ValueError, match="positive number of radians"):
            Grid(5, width)
    grid = Grid(3, 1e-300)  # the smallest of each is a grid
    assert grid.axis.tolist() == [-1e-300, 0.0, 1e-300] and Grid(4.0).points == 4.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        grid.points = 5
    h = original(derive("low_re").numeric(), 0.3, 0.2)
    with pytest.raises(dataclasses.FrozenInstanceError):
        h.curl = None


def test_a_body_velocity_that_is_not_finite_is_refused():
    """A singular shape on the stroke (NaN or inf in ξ) raises instead of integrating."""
    for bad in (np.nan, np.inf):

        def xi(r, rdot, bad=bad):
            out = np.zeros((len(np.atleast_2d(r)), 3))
            out[-1, 1] = bad
            return out

        with pytest.raises(ValueError, match="body velocity is not finite along the stroke"):
            gait.integrate(xi, strokes.circle((0, 0), 0.5))


def test_summary_errors_are_over_the_amplitudes_up_to_the_limit():
    """Relative errors of each estimate over 0 < a ≤ limit (edge included), None without such
    amplitudes; the sampled peak is the amplitude of the largest displacement."""
    rows = [
        {"amplitude": a, "dx": dx, **{k: dx * (1 + e) for k in analysis_columns()}}
        for a, dx, e in [(0.0, 0.0, 9.0), (0.5, 0.1, 0.01), (1.0, 0.3, -0.02), (1.5, 0.2, 0.5)]
    ]
    s = analysis.summarize(rows, accuracy_limit=1.0)
    assert analysis.summarize(rows) == s  # by default to 1 rad, as the paper reports (§6.1)
    for k in analysis_columns():
        assert s[summary_key(k)] == pytest.approx(0.02)
    assert s["sampled_peak_amplitude"] == 1.0 and s["accuracy_amplitude_limit"] == 1.0
    wide = analysis.summarize(rows, accuracy_limit=1.5)
    assert wide[summary_key("bvi_x_original")] == pytest.approx(0.5)
    none = analysis.summarize(rows[:1], accuracy_limit=1.0)
    assert all(none[summary_key(k)] is None for k in analysis_columns())


def analysis_columns():
    return ("bvi_x_optimized", "bvi_x_original", "cbvi_x_original", "cbvi_x_optimized")


def summary_key(column):
    """The summary's name for the error of a sweep column: bvi_x_original → bvi_original."""
    return "max_rel_error_" + column.replace("_x_", "_")


@pytest.mark.parametrize(
    "order,limit,message",
    [
        (0, 1.0, "Fourier order must be an integer ≥ 1, got 0"),
        (1.5, 1.0, "Fourier order must be an integer ≥ 1, got 1.5"),
        (3, 0.0, r"joint limit 0.0 must be in \(0, 2\] \(the coordinate grid\)"),
        (3, 2.5, r"joint limit 2.5 must be in \(0, 2\]"),
        (1, -0.5, r"joint limit -0.5 must be in \(0, 2\]"),  # order 1 is an order
    ],
)
def test_optimal_stroke_run_refuses_bad_settings_first(order, limit, message, tmp_path):
    coords = types.SimpleNamespace(grid=types.SimpleNamespace(half_width=2.0))
    with pytest.raises(ValueError, match=message):
        analysis.run_optimal_strokes("low_re", {}, coords, order, limit, 1e-8, tmp_path / "o")
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("order, limit", [(1, 2.0), (4, 1e-3), (2.0, 1.0)])
def test_optimal_stroke_run_takes_the_edges_of_its_settings(order, limit, tmp_path):
    """Order 1 (or 2.0, a whole number) and a joint limit of the grid's whole width are settings
    (the run gets past its checks to the model: a stand-in that stops it there)."""

    class Reached(Exception):
        pass

    class Model:
        def __getattr__(self, name):
            raise Reached(name)

    coords = types.SimpleNamespace(grid=types.SimpleNamespace(half_width=2.0))
    with pytest.raises(Reached):
        analysis.run_optimal_strokes("low_re", {}, coords, order, limit, 1e-8, tmp_path, Model())
