"""Optimal strokes: exact gradients, optimality against circles and squares, symmetry."""

import time

import numpy as np
import pytest

from swimgeom.model import gait, optimal, strokes
from swimgeom.model.coordinates import optimize
from swimgeom.model.fields import Grid


@pytest.fixture(scope="module")
def low_re_objective(models):
    """(model, optimized coordinates, order-3 objective) of the default low-Re swimmer."""
    n = models["low_re"]
    coords = optimize(n, Grid(31))
    table = optimal.height_table(n, coords, points=101)
    return n, coords, optimal.StrokeObjective(n, table, 3)


@pytest.fixture(scope="module")
def low_re(low_re_objective):
    """… and its most efficient stroke within ±π (a search: the tests that need none use
    low_re_objective, so a broken objective fails them before any search runs)."""
    n, coords, objective = low_re_objective
    return n, coords, objective, optimal.optimize_stroke(objective, "efficiency", np.pi, 1.0)


def test_the_objective_is_the_tables_line_integral_and_the_metric_length(low_re_objective):
    """For a fixed stroke of order 3: Δx_est = ∮ P dα2 (P the table's primitive) and
    S = ∮ √(ṙᵀMṙ) dt, both on 4096 nodes of the stroke itself (strokes.Fourier, not the
    objective's basis matrices); the objective's 256 nodes agree to 1e-11 and rounding."""
    n, _, objective = low_re_objective
    c = np.zeros((7, 2))
    c[0], c[1], c[2], c[3], c[6] = (0.1, -0.05), (0.8, 0.3), (-0.2, -0.7), (0.1, 0.05), (0, 0.08)
    for scale in (1.0, 0.02):  # a small stroke too: ṙᵀMṙ ~ 1e-4, far above the 1e-300 floor
        stroke = strokes.Fourier(c[0], scale * c[1::2], scale * c[2::2])
        t = np.arange(4096) / 4096
        r, v = stroke.position(t), stroke.velocity(t)
        dx = np.mean(objective.table.primitive.ev(r[:, 0], r[:, 1]) * v[:, 1])
        s = np.mean(np.sqrt(np.einsum("ni,nij,nj->n", v, n.metric(r[:, 0], r[:, 1]), v)))
        p = np.vstack([c[:1], scale * c[1:]]).ravel()
        got = objective.evaluate(p)
        assert got[0] == pytest.approx(dx, rel=1e-10, abs=0)
        assert got[1] == pytest.approx(s, rel=1e-14, abs=0)
        assert objective.displacement(p)[0] == got[0]
    at_rest = np.vstack([c[:1], 0 * c[1:]]).ravel()  # no motion: S is the floor √1e-300, not 0/0
    dx, s, gdx, gs = objective.evaluate(at_rest)
    assert dx == 0 and s <= 1e-150 and np.all(np.isfinite(gdx)) and np.all(np.isfinite(gs))


def test_height_table_holds_the_total_x_height_and_its_primitive(low_re_objective):
    """The table's DA'_x passes through the optimized coordinates' total x height at its
    nodes; its primitive P(α1, α2) = ∫₀^α1 DA'_x ds is a Gauss–Legendre rule's of order 96 to
    1e-8 there (1e-7 of |P|: the table's order 24 at the far corners) and to 1e-7 between
    them; ∂P/∂α1 is DA'_x to 1e-4 of its largest value (the splines' derivative)."""
    from dataclasses import FrozenInstanceError

    n, coords, objective = low_re_objective
    table, w = objective.table, coords.grid.half_width
    assert table.half_width == w
    with pytest.raises(FrozenInstanceError):
        table.half_width = 1.0  # built once per model, shared by its objectives
    axis = np.linspace(-w, w, 101)

    def height(a1, a2):
        return float(coords.height_functions(n, np.array(a1), np.array(a2)).total[..., 0])

    top = np.max(np.abs(table.height.ev(*np.meshgrid(axis, axis))))
    x, wq = np.polynomial.legendre.leggauss(96)
    rng = np.random.default_rng(3)
    nodes = [(axis[i], axis[j]) for i, j in [(0, 0), (10, 50), (73, 12), (100, 100), (88, 3)]]
    for k, (a1, a2) in enumerate(nodes + [tuple(p) for p in rng.uniform(-w, w, (5, 2))]):
        h = height(a1, a2)
        assert table.height.ev(a1, a2) == pytest.approx(h, abs=1e-15 if k < 5 else 1e-8)
        s = a1 * (x + 1) / 2  # Gauss–Legendre of order 96 on [0, α1]
        heights = coords.height_functions(n, s, np.full_like(s, a2)).total[..., 0]
        primitive = a1 / 2 * wq @ heights
        assert table.primitive.ev(a1, a2) == pytest.approx(primitive, abs=1e-8 if k < 5 else 1e-7)
        assert table.primitive.ev(a1, a2, dx=1) == pytest.approx(h, abs=1e-4 * top)


def test_gradients_match_finite_differences(low_re_objective):
    _, _, objective = low_re_objective
    rng = np.random.default_rng(4)
    p = optimal.starts(3, 1.0)[4] + 0.05 * rng.normal(size=14)
    dx, s, gdx, gs = objective.evaluate(p)
    efficiency, gradient = objective.efficiency(p)
    assert efficiency == dx / s
    h = 1e-6
    for i in range(len(p)):
        e = np.zeros_like(p)
        e[i] = h
        up, down = objective.evaluate(p + e), objective.evaluate(p - e)
        assert (up[0] - down[0]) / (2 * h) == pytest.approx(gdx[i], abs=1e-7)
        assert (up[1] - down[1]) / (2 * h) == pytest.approx(gs[i], abs=1e-7)
        ratio = (objective.efficiency(p + e)[0] - objective.efficiency(p - e)[0]) / (2 * h)
        assert ratio == pytest.approx(gradient[i], abs=1e-8)


def test_each_call_of_the_objective_counts_one_evaluation(low_re_objective):
    n, _, objective = low_re_objective
    assert optimal.StrokeObjective(n, objective.table, 2).evaluations == 0
    p, before = optimal.starts(3, 1.0)[0], objective.evaluations
    objective.displacement(p)
    assert objective.evaluations == before + 1
    objective.evaluate(p)  # Δx with S: one evaluation
    assert objective.evaluations == before + 2


def test_estimate_matches_exact_integration_closely(low_re):
    n, coords, objective, run = low_re
    stroke = optimal.to_stroke(run["coefficients"])
    exact = optimal.exact_evaluation(n, coords, stroke, 1e-10)
    dx_est, s, _, _ = objective.evaluate(run["coefficients"].ravel())
    assert s == pytest.approx(exact["pathlength"], rel=1e-9)
    assert dx_est == pytest.approx(exact["dx"], rel=0.03)  # the optimized-coordinate estimate


def test_optimum_beats_circles_and_squares_up_to_the_reversal(low_re):
    """Below 2.2 rad, short of the reversal of Δx (the search's starts reach 1.2 rad; beyond
    the reversal a large square beats this optimum: see the next test)."""
    n, coords, _, run = low_re
    best = optimal.exact_evaluation(n, coords, optimal.to_stroke(run["coefficients"]), 1e-10)[
        "efficiency"
    ]
    for a in np.linspace(0.3, 2.2, 12):
        for stroke in (strokes.circle((0, 0), a), strokes.purcell_square(a)):
            assert optimal.exact_evaluation(n, coords, stroke, 1e-9)["efficiency"] < best


@pytest.mark.slow  # 98 exact integrations and three comparison runs: 5 s
def test_best_circle_and_square_are_the_best_over_the_whole_range(low_re_objective):
    """The comparison's circle and square are the most efficient of their families over
    [0.05, bound], each the exact figures of its amplitude. The square's efficiency has two
    maxima, the higher beyond the reversal of Δx (2.97 rad at low Re, d/S 0.1227 against
    0.0863 at 1.11 rad), where a 1-D search over the whole range stopped."""
    n, coords, _ = low_re_objective
    bound = 0.999 * np.pi
    best = optimal.best_circle_and_square(n, coords, 1e-9, bound)
    for name, make in (
        ("best_circle", lambda a: strokes.circle((0, 0), a)),
        ("best_purcell_square", strokes.purcell_square),
    ):
        b = best[name]
        assert b == {
            "amplitude": b["amplitude"],
            **optimal.exact_evaluation(n, coords, make(b["amplitude"]), 1e-9),
        }
        scan = [
            optimal.exact_evaluation(n, coords, make(a), 1e-9)["efficiency"]
            for a in np.linspace(0.05, bound, 49)
        ]
        assert max(scan) <= b["efficiency"] * (1 + 1e-7), name
        for a in b["amplitude"] + np.array([-2e-3, 2e-3]):  # a maximum, not a scan point
            assert (
                optimal.exact_evaluation(n, coords, make(a), 1e-9)["efficiency"] < b["efficiency"]
            )
    assert 1.2 < best["best_circle"]["amplitude"] < 1.4
    # ranges whose sample k lies 0.005 rad past or short of the circle's best: the refinement
    # searches both sides of the best sample (the last but one too), and finds it again
    a = best["best_circle"]["amplitude"]
    for k, offset in ((20, 0.005), (46, -0.005)):
        step = (a + offset - 0.05) / k
        shifted = optimal.best_circle_and_square(
            n, coords, 1e-9, 0.05 + (optimal.AMPLITUDE_SAMPLES - 1) * step
        )
        assert shifted["best_circle"]["amplitude"] == pytest.approx(a, abs=2e-4)
    assert 2.9 < best["best_purcell_square"]["amplitude"] < 3.05
    assert best["best_purcell_square"]["efficiency"] > 0.12


def test_best_circle_and_square_at_the_edge_of_a_small_range(low_re_objective):
    """Within 0.5 rad both families grow more efficient with amplitude (d ∝ a², S ∝ a): the
    best is the range's last amplitude, or a refinement just inside it."""
    n, coords, _ = low_re_objective
    best = optimal.best_circle_and_square(n, coords, 1e-9, 0.5)
    step = (0.5 - 0.05) / (optimal.AMPLITUDE_SAMPLES - 1)
    families = (lambda a: strokes.circle((0, 0), a), strokes.purcell_square)
    for b, make in zip(best.values(), families, strict=True):
        assert 0.5 - step < b["amplitude"] <= 0.5
        edge = optimal.exact_evaluation(n, coords, make(0.5), 1e-9)["efficiency"]
        assert b["efficiency"] >= edge  # no refinement inside the range beats its end


def test_reported_figures_do_not_depend_on_the_start_phase(low_re):
    """d = |(Δx, Δy)| and d/S are the same wherever on the loop the cycle starts; Δx is not."""
    n, coords, _, run = low_re
    stroke = optimal.to_stroke(run["coefficients"])
    k = np.arange(1, len(stroke.cos) + 1)[:, None]
    figures = []
    for shift in (0.0, 0.15, 0.3):
        ph = 2 * np.pi * k * shift  # r(t + shift): rotate each harmonic's (cos, sin) pair
        cos = stroke.cos * np.cos(ph) + stroke.sin * np.sin(ph)
        sin = stroke.sin * np.cos(ph) - stroke.cos * np.sin(ph)
        shifted = strokes.Fourier(stroke.mean, cos, sin)
        figures.append(optimal.exact_evaluation(n, coords, shifted, 1e-11))
    for f in figures[1:]:
        assert f["distance"] == pytest.approx(figures[0]["distance"], rel=1e-8)
        assert f["efficiency"] == pytest.approx(figures[0]["efficiency"], rel=1e-8)
    assert max(f["dx"] for f in figures) - min(f["dx"] for f in figures) > 1e-5


def test_local_optimality(low_re):
    _, _, objective, run = low_re
    p = run["coefficients"].ravel()
    f0 = objective.efficiency(p)[0]
    for i in range(len(p)):
        for eps in (1e-3, -1e-3):
            q = p.copy()
            q[i] += eps
            assert objective.efficiency(q)[0] <= f0 + 1e-9


def test_time_reversal_and_symmetry(low_re):
    n, coords, _, run = low_re
    stroke = optimal.to_stroke(run["coefficients"])
    forward = gait.integrate(coords.body_velocity(n), stroke, tol=1e-11).displacement
    samples = stroke.position(np.arange(256) / 256)
    reversed_stroke = strokes.Sampled(samples[::-1])
    backward = gait.integrate(coords.body_velocity(n), reversed_stroke, tol=1e-11).displacement
    assert backward[0] == pytest.approx(-forward[0], rel=1e-3)  # the spline resampling costs ~1e-4
    assert abs(forward[2]) < 1e-8  # zero net rotation: it swims straight
    # point symmetric about the straight shape: r(t + 1/2) = −r(t)
    np.testing.assert_allclose(
        stroke.position(np.arange(64) / 64 + 0.5), -stroke.position(np.arange(64) / 64), atol=1e-6
    )


def test_an_efficiency_search_reaches_as_far_as_its_largest_circle(low_re):
    """It starts from circles and ellipses only (radii 0.4, 0.8, 1.2 and semi-axes 1, 0.5,
    times the scale 1 here): the farthest any start reaches is the largest circle's radius."""
    assert low_re[3]["start_reach"] == pytest.approx(1.2, rel=1e-15, abs=0)


@pytest.mark.slow  # six searches, three of them for the largest displacement: 20–30 s
def test_the_optimum_does_not_depend_on_the_starts_size(low_re):
    """The starts' scale only seeds the search: from the default (min(1, bound/1.5)) and
    smaller ones, both kinds of search find the same best stroke. The displacement search also
    starts from the height function's sign regions, so even starts of size 0 do."""
    _, _, objective, run = low_re
    for scale in (None, 0.5, 0.15):
        again = optimal.optimize_stroke(objective, "efficiency", np.pi, scale)
        assert again["estimate"] == pytest.approx(run["estimate"], rel=1e-9)
        assert again["start_reach"] == pytest.approx(1.2 * (scale or 1), rel=1e-15, abs=0)
    best = [
        optimal.optimize_stroke(objective, "displacement", 1.5, s)["estimate"]
        for s in (None, 0.5, 0.0)
    ]
    assert best == pytest.approx([best[0]] * 3, rel=1e-9)
    assert best[0] > 0


def test_joint_limits_are_respected(models):
    n = models["low_re"]
    coords = optimize(n, Grid(31))
    objective = optimal.StrokeObjective(n, optimal.height_table(n, coords, points=101), 2)
    t0 = time.perf_counter()
    run = optimal.optimize_stroke(objective, "displacement", 1.2)  # starts' scale: 1.2/1.5
    elapsed = time.perf_counter() - t0
    assert 0.99 * elapsed - 1e-3 < run["wall_time"] <= elapsed  # all of it but the call
    r = optimal.to_stroke(run["coefficients"]).position(np.linspace(0, 1, 2001))
    assert np.max(np.abs(r)) <= 1.2
    assert all(c.shape == (5, 2) for c in [run["coefficients"], *run["candidates"]])
    np.testing.assert_array_equal(run["candidates"][0], run["coefficients"])


def test_the_joint_constraint_holds_each_angle_inside_the_limit_at_every_other_node(
    low_re_objective,
):
    """SLSQP's linear constraint: bound (1 − LIMIT_MARGIN) ∓ α_i(t_k) ≥ 0 at the 128 nodes
    t_k = 2k/N_T, for α1 then α2, with the matrix as its exact Jacobian."""
    _, _, objective = low_re_objective
    bound, p = 1.3, optimal.starts(3, 1.0)[4] + 0.1
    limit = objective.joint_limit(bound)
    assert limit["type"] == "ineq"
    t = 2 * np.arange(optimal.N_T // 2) / optimal.N_T
    r = optimal.to_stroke(p.reshape(-1, 2)).position(t)
    inner = bound * (1 - optimal.LIMIT_MARGIN)
    expected = np.concatenate([inner - r[:, 0], inner + r[:, 0], inner - r[:, 1], inner + r[:, 1]])
    np.testing.assert_allclose(limit["fun"](p), expected, rtol=0, atol=1e-14)
    jac = limit["jac"](p)
    np.testing.assert_allclose(jac @ p, expected - inner, rtol=0, atol=1e-14)
    assert jac.shape == (4 * len(t), len(p))


@pytest.mark.parametrize("bound", [0.5, 1.5, 3.0])
def test_the_coefficient_box_holds_every_stroke_within_the_limit(bound):
    """The box SLSQP searches holds each coefficient of any stroke with |α_i| ≤ bound: the
    mean to ±bound, the harmonics to ±2·bound, which the square wave bound·sign(cos 2πkt)
    (first harmonic 4/π·bound) and random strokes scaled onto the limit respect."""
    order = 3
    box = np.array(optimal.coefficient_box(order, bound))
    assert box.shape == (2 * (2 * order + 1), 2)
    np.testing.assert_array_equal(box[:2], [[-bound, bound]] * 2)
    np.testing.assert_array_equal(box[2:], [[-2 * bound, 2 * bound]] * (4 * order))
    t = np.arange(4096) / 4096
    phi = optimal.fourier_basis(order, t)[0]
    square = bound * np.sign(np.cos(2 * np.pi * t))
    c = np.linalg.lstsq(phi, np.column_stack([square, -square]), rcond=None)[0]
    assert np.max(np.abs(c[1:])) == pytest.approx(4 / np.pi * bound, rel=1e-3)
    rng = np.random.default_rng(6)
    for p in [c.ravel()] + [rng.normal(size=2 * (2 * order + 1)) for _ in range(20)]:
        q = p * bound / np.max(optimal.joint_peak(p.reshape(-1, 2)))  # onto the limit
        assert np.all((box[:, 0] <= q) & (q <= box[:, 1]))


def test_a_stroke_over_the_limit_between_samples_is_scaled_onto_it():
    """The joint constraint binds only at the optimizer's nodes: a stroke that overshoots
    between them is scaled onto the limit (checked on a far finer sampling), not lost."""
    bound, order = 1.5, 4
    t = np.linspace(0, 1, 200_001)
    phi = optimal.fourier_basis(order, t)[0]
    c = np.zeros((2 * order + 1, 2))
    c[7, 0] = bound * (1 + 3e-4) * np.cos(0.3)  # α1 = A cos(8πt − 0.3): peaks between samples
    c[8, 0] = bound * (1 + 3e-4) * np.sin(0.3)
    c[1, 1] = 0.5
    fixed = optimal.onto_limit(c.ravel(), bound).reshape(-1, 2)
    peak = np.max(np.abs(phi @ fixed))
    assert bound * (1 - 1e-4) < peak <= bound
    scale = fixed[7, 0] / c[7, 0]
    assert scale < 1
    np.testing.assert_allclose(fixed, scale * c, rtol=1e-15)  # the same stroke, scaled
    inside = c * 0.99
    assert np.array_equal(optimal.onto_limit(inside.ravel(), bound), inside.ravel())


def _true_peak(c: np.ndarray, n: int = 4096) -> np.ndarray:
    """max_t |α_i(t)| of Fourier coefficients c: the best of n samples, polished by Brent."""
    from scipy.optimize import minimize_scalar

    order = len(c) // 2

    def minus_abs(s, column):
        return -abs(optimal.fourier_basis(order, np.array([s]))[0] @ column)[0]

    t = np.arange(n) / n
    alpha = np.abs(optimal.fourier_basis(order, t)[0] @ c)
    peaks = []
    for i in (0, 1):
        k = int(np.argmax(alpha[:, i]))
        bounds = (t[k] - 1 / n, t[k] + 1 / n)
        res = minimize_scalar(
            minus_abs, bounds=bounds, args=(c[:, i],), method="bounded", options={"xatol": 1e-12}
        )
        peaks.append(max(-res.fun, alpha[k, i]))
    return np.array(peaks)


def test_joint_peak_bounds_each_angle_from_above_and_tightly():
    """joint_peak never falls below a stroke's true peak |α_i|, and it costs less than 1e-3 of
    the stroke's size Σ|c| (random strokes up to order 8)."""
    rng = np.random.default_rng(5)
    for order in (1, 3, 8):
        scale = 0.5 / (1 + np.arange(2 * order + 1))[:, None]
        for _ in range(20):
            c = rng.normal(size=(2 * order + 1, 2)) * scale
            true, peak = _true_peak(c), optimal.joint_peak(c)
            assert np.all(peak >= true) and np.all(peak - true < 1e-3 * np.abs(c).sum(axis=0))


def test_joint_peak_is_tight_for_a_peak_midway_between_samples():
    """α1 = A sin 2πk(t − Δt/2), Δt = 1/(4 N_T): each peak lies midway between two of the 4·N_T
    samples, which fall short of A by A (2πk)² Δt²/8 (3e-4 A at order 8), the slack
    joint_peak adds for the sine term. The bound is A to within the slack of the small cosine
    term the half-sample shift brings (7e-6 A): a slack 1/9 smaller, or a sine term counted
    as order 9, would fall below A or lie 6e-5 A above it."""
    order, amplitude = 8, 0.7
    shift = 2 * np.pi * order / (4 * optimal.N_T) / 2  # half a sample, in phase
    c = np.zeros((2 * order + 1, 2))
    c[2 * order - 1, 0] = -amplitude * np.sin(shift)  # cos 2πkt
    c[2 * order, 0] = amplitude * np.cos(shift)  # sin 2πkt
    c[0, 1] = 0.2  # α2 constant: no slack
    peak = optimal.joint_peak(c)
    assert amplitude <= peak[0] <= amplitude * (1 + 1.5e-5)
    assert peak[1] == 0.2


@pytest.mark.slow  # a study point's height table and stroke search
def test_displacement_search_keeps_a_stroke_pressed_into_the_limit():
    """At link ratio 2, drag ratio 10 the best stroke within ±1.5 rad has a lobe pressed into
    the corner α1 = 1.5; it overshoots the limit between the constraint nodes by 6e-5. The
    search used to discard it and report a stroke 3.4 % worse (estimate 0.4491, found by
    starting from the optima at link ratio 1.8)."""
    from swimgeom.model.connection import connection

    n = connection("low_re", {"link_ratio": 2.0, "drag_ratio": 10.0})
    coords = optimize(n, Grid(31))
    objective = optimal.StrokeObjective(n, optimal.height_table(n, coords, 81), 4)
    run = optimal.optimize_stroke(objective, "displacement", 1.5, 1.0)
    assert run["estimate"] > 0.4645
    r = optimal.to_stroke(run["coefficients"]).position(np.linspace(0, 1, 100_001))
    assert np.max(np.abs(r)) <= 1.5


def test_displacement_search_finds_the_figure_eight_a_simple_loop_cannot_beat(models):
    """With the height function α₁ (negative left, positive right), Δx ≈ ∬ w α₁ is at most
    b³ for a simple loop in |α_i| ≤ b (the half plane α₁ > 0 enclosed once) and 2b³ for a
    figure eight (clockwise left, anticlockwise right). The search must find a crossed
    stroke beyond b³, from the starts round the sign regions, and each shape enclosed once."""
    b = 1.0
    objective = optimal.StrokeObjective(models["low_re"], _linear_height_table(), 3)
    kind = "".join(["displace", "ment"])  # as read from a file: equal, not the same object
    run = optimal.optimize_stroke(objective, kind, b, 0.8)
    samples = optimal.to_stroke(run["coefficients"]).position(np.arange(512) / 512)
    assert optimal.is_crossed(samples)
    assert b**3 * 1.2 < run["estimate"] < 2 * b**3
    for c in run["candidates"]:
        loop = optimal.to_stroke(c).position(np.arange(512) / 512)
        assert np.abs(optimal.winding_numbers(loop, optimal._probes(b))).max() == 1


def test_pinch_detection():
    """The hull deficit: 0 for an ellipse, the notch's share for a notched square; a ripple
    that flips the curvature's sign but leaves no visible waist is not a pinch."""
    t = np.linspace(0, 2 * np.pi, 400, endpoint=False)
    ellipse = np.column_stack([np.cos(t), 0.5 * np.sin(t)])
    assert optimal.hull_deficit(ellipse) < 1e-12 and not optimal.is_pinched(ellipse)
    r = 1 + 0.7 * np.cos(2 * t)  # a peanut: waist at θ = ±π/2
    assert optimal.is_pinched(np.column_stack([r * np.cos(t), r * np.sin(t)]))
    # the unit square with a triangular notch of depth 0.4 in its top edge: area 1 − 0.1
    corners = np.array([[0, 0], [1, 0], [1, 1], [0.75, 1], [0.5, 0.6], [0.25, 1], [0, 1]])
    edges = [
        np.linspace(p, q, 50, endpoint=False)
        for p, q in zip(corners, np.roll(corners, -1, 0), strict=True)
    ]
    assert abs(optimal.hull_deficit(np.vstack(edges)) - 0.1) < 1e-12
    ripple = ellipse * (1 + 1e-4 * np.cos(40 * t))[:, None]
    assert not optimal.is_pinched(ripple)


def test_winding_numbers_tell_repeats_from_figure_eights():
    """The optimizer's feasibility: a stroke encloses each shape at most once (|w| ≤ 1). A loop
    traced three times per cycle moves three times as far and must not win; a figure eight
    (w = +1 and −1 in its lobes) is one stroke, and crossed."""
    from swimgeom.model.optimal import hull_deficit, is_crossed, winding_numbers

    t = np.linspace(0, 1, 512, endpoint=False)[:, None]
    points = np.array([[0.0, 0.0], [0.9, 0.0], [0.0, 0.6], [2.0, 0.0], [0.5, 0.5], [-0.5, -0.5]])
    loop = np.hstack([np.cos(2 * np.pi * t), 0.5 * np.sin(2 * np.pi * t)])
    assert winding_numbers(loop, points).tolist() == [1, 1, 0, 0, 0, 0]
    assert winding_numbers(loop[::-1], points).tolist() == [-1, -1, 0, 0, 0, 0]
    thrice = np.hstack([np.cos(6 * np.pi * t), np.sin(6 * np.pi * t)])
    assert winding_numbers(thrice, points[:1]).tolist() == [3]
    eight = np.hstack([np.sin(2 * np.pi * t), np.sin(4 * np.pi * t)])
    assert winding_numbers(eight, points[4:]).tolist() == [-1, 1]
    assert is_crossed(eight) and not is_crossed(loop) and not is_crossed(thrice)
    probes = optimal._probes(1.5)
    assert optimal.encloses_once(loop, probes) and optimal.encloses_once(eight, probes)
    assert not optimal.encloses_once(thrice, probes)
    assert not optimal.encloses_once(np.hstack([np.cos(2 * np.pi * t), 0 * t]), probes)  # a line
    assert not optimal.encloses_once(loop + 5.0, probes)  # none of the probes
    # a bow tie: two triangles of area 1 each in a hull of area 4 (the grid count: ~1 %)
    bow = np.array([[-1.0, -1.0], [1.0, 1.0], [1.0, -1.0], [-1.0, 1.0]])
    assert is_crossed(bow) and abs(hull_deficit(bow) - 0.5) < 0.01
    assert abs(hull_deficit(1.5 * bow) - 0.5) < 0.01  # the grid spans the curve's reach
    # lobes of 4/3 and 1/3 in a trapezoid of 3, enclosing 5/12 of the probed square, not 1/2
    lopsided = np.array([[-1.0, -1.0], [-1.0, 1.0], [1.0, -0.5], [1.0, 0.5]])
    assert is_crossed(lopsided) and abs(hull_deficit(lopsided) - 4 / 9) < 0.01


@pytest.mark.parametrize("order, scale", [(1, 1.0), (3, 0.5)])
def test_the_starts_are_clockwise_circles_and_ellipses_of_three_sizes_and_tilts(order, scale):
    """Circles of radius 0.4, 0.8 and 1.2 and ellipses of semi-axes 1 × 0.5 at tilts ±45°
    and 0°, all times ``scale``, centred at the origin, clockwise (+x round negative height),
    of the first harmonic only."""
    starts = optimal.starts(order, scale)
    assert len(starts) == 6
    samples = []
    for p in starts:
        c = p.reshape(-1, 2)
        assert c.shape == (2 * order + 1, 2) and not c[0].any() and not c[3:].any()
        samples.append(optimal.to_stroke(c).position(np.arange(256) / 256))
    for loop in samples:
        assert optimal.winding_numbers(loop, np.zeros((1, 2))).tolist() == [-1]
    for loop, radius in zip(samples[:3], (0.4, 0.8, 1.2), strict=True):
        np.testing.assert_allclose(np.hypot(*loop.T), radius * scale, rtol=1e-14)
    for loop, tilt in zip(samples[3:], (45.0, -45.0, 0.0), strict=True):
        axes = optimal.principal_axes(loop)
        assert axes["tilt_deg"] == pytest.approx(tilt, abs=1e-10)
        assert axes["aspect"] == pytest.approx(2.0, rel=1e-12, abs=0)
        assert np.max(np.hypot(*loop.T)) == pytest.approx(scale, rel=1e-12, abs=0)


def test_the_towing_coefficient_is_the_straight_swimmers_longitudinal_resistance():
    """c_tow: at low Re the longitudinal drag per unit length times the length; at high Re the
    links' masses ρ_b π a b plus their longitudinal added masses ρ π b² (three ellipses of
    semi-axes a = L, b = a / aspect ratio)."""
    from swimgeom.model.connection import connection

    low = {"length": 1.5, "drag_coefficient": 0.7, "drag_ratio": 3.0, "link_ratio": 1.4}
    assert optimal.towing_coefficient(connection("low_re", low)) == pytest.approx(
        0.7 * 1.5, rel=1e-14, abs=0
    )
    high = {"length": 1.5, "fluid_density": 2.0, "body_density": 3.0, "aspect_ratio": 5.0}
    a, b = 1.5 / 6, 1.5 / 6 / 5
    assert optimal.towing_coefficient(connection("high_re", high)) == pytest.approx(
        3 * (3.0 * np.pi * a * b + 2.0 * np.pi * b**2), rel=1e-14, abs=0
    )


def test_a_search_counts_every_starts_iterations_from_starts_of_the_default_scale(
    models, monkeypatch
):
    """``iterations`` is the sum over the starts of each local search's SLSQP iterations;
    without a scale the starts are sized min(1, bound/1.5). ``start_reach`` is the largest
    |α_i| of a start: the largest circle's radius 1.2·scale among the circles and ellipses
    (semi-axes 1 and 0.5·scale), at most the bound with the sign regions' loops."""
    from scipy.optimize import minimize

    iterations, scales = [], []

    def counting(fun, x0, **kwargs):
        res = minimize(fun, x0, **kwargs)
        if callable(kwargs.get("method")):  # a start's search (_slsqp), not its restarts
            iterations.append(int(res.nit))
        return res

    def recording(order, scale, starts=optimal.starts):
        scales.append(scale)
        return starts(order, scale)

    monkeypatch.setattr(optimal, "minimize", counting)
    monkeypatch.setattr(optimal, "starts", recording)
    table = _linear_height_table(2.0)
    objective = optimal.StrokeObjective(models["low_re"], table, 2)
    for bound, scale in ((1.2, 0.8), (1.8, 1.0)):
        iterations.clear()
        run = optimal.optimize_stroke(objective, "displacement", bound)
        assert scales[-1] == pytest.approx(scale, rel=1e-15, abs=0)
        assert len(iterations) == 6 + len(optimal.region_starts(table, bound, 2))
        assert run["iterations"] == sum(iterations) > 0
        assert 1.2 * scale <= run["start_reach"] <= bound


def test_an_unknown_objective_is_refused(low_re_objective):
    _, _, objective = low_re_objective
    with pytest.raises(ValueError, match="objective kind must be 'efficiency' or 'displacement'"):
        optimal.optimize_stroke(objective, "speed", np.pi, 1.0)


def _ellipse(centre, semi_axes, tilt_deg, n=200, phase=0.3) -> np.ndarray:
    """n samples, uniform in the parameter, of an ellipse with these semi-axes (along its own
    x and y), its own x axis tilted by tilt_deg from the α1 axis."""
    t = phase + 2 * np.pi * np.arange(n) / n
    local = np.column_stack([semi_axes[0] * np.cos(t), semi_axes[1] * np.sin(t)])
    c, s = np.cos(np.radians(tilt_deg)), np.sin(np.radians(tilt_deg))
    return local @ np.array([[c, s], [-s, c]]) + centre


@pytest.mark.parametrize(
    "semi_axes, tilt, major_tilt",
    [
        ((1.3, 0.4), 0.0, 0.0),
        ((1.3, 0.4), 30.0, 30.0),
        ((1.3, 0.4), -60.0, -60.0),
        ((1.3, 0.4), 89.0, 89.0),
        ((1.3, 0.4), -89.5, -89.5),
        ((1.3, 0.4), 150.0, -30.0),  # an axis, not a direction: folded into [−90, 90]
        ((0.4, 1.3), 30.0, -60.0),  # the major axis is the ellipse's own y axis
        ((0.4, 1.3), -45.0, 45.0),
    ],
)
def test_principal_axes_of_an_ellipse(semi_axes, tilt, major_tilt):
    """Samples uniform in the parameter have covariance R diag(a², b²)/2 Rᵀ: the major axis's
    tilt and the ratio of the semi-axes, wherever the ellipse is centred."""
    axes = optimal.principal_axes(_ellipse((0.5, -0.2), semi_axes, tilt))
    assert axes["tilt_deg"] == pytest.approx(major_tilt, abs=1e-10)
    assert axes["aspect"] == pytest.approx(1.3 / 0.4, rel=1e-12, abs=0)


def test_principal_axes_along_the_second_axis_is_at_plus_or_minus_90():
    axes = optimal.principal_axes(_ellipse((0.0, 0.0), (1.3, 0.4), 90.0))
    assert abs(axes["tilt_deg"]) == pytest.approx(90.0, abs=1e-10)
    assert axes["aspect"] == pytest.approx(1.3 / 0.4, rel=1e-12, abs=0)


def test_describe_records_the_stroke_its_exact_figures_and_its_shape(low_re_objective):
    """The JSON record of an optimum: its coefficients, the exact SE(2) displacement (against
    gait.integrate) and path length (against a finer rule), the dimensionless efficiency, the
    search's figures passed through, and the shape of 256 samples (a tilted ellipse here)."""
    n, coords, _ = low_re_objective
    c = np.zeros((5, 2))
    c[0] = (0.1, -0.05)
    c[1:3] = _ellipse((0, 0), (1.0, 0.4), 35.0, n=4, phase=0.0)[[0, 1]]  # cos, sin rows
    estimate, run = {"dx": 0.123}, {"iterations": 17, "start_reach": 1.1, "wall_time": 2.5}
    d = optimal.describe(n, coords, c, estimate, 1e-10, 3.0, run)
    stroke = strokes.Fourier(c[0], c[1::2], c[2::2])
    assert d["coefficients"] == {
        "mean": c[0].tolist(),
        "cos": c[1::2].tolist(),
        "sin": c[2::2].tolist(),
    }
    true = gait.integrate(coords.body_velocity(n), stroke, tol=1e-12).displacement
    assert [d["dx"], d["dy"], d["dtheta"]] == pytest.approx(true, abs=1e-9)
    assert d["distance"] == pytest.approx(np.hypot(*true[:2]), abs=1e-9)
    t = np.arange(8192) / 8192
    v, m = stroke.velocity(t), n.metric(*stroke.position(t).T)
    length = np.mean(np.sqrt(np.einsum("ni,nij,nj->n", v, m, v)))
    assert d["pathlength"] == pytest.approx(length, rel=1e-12, abs=0)
    assert d["efficiency"] == d["distance"] / d["pathlength"]
    assert d["dimensionless_efficiency"] == 3.0 * d["efficiency"] ** 2
    assert (d["estimate"], d["iterations"], d["start_reach"], d["wall_time"]) == (
        estimate,
        17,
        1.1,
        2.5,
    )
    samples = np.array(d["samples"])
    np.testing.assert_array_equal(samples, stroke.position(np.arange(256) / 256))
    assert d["crossed"] is False and d["pinched"] is False and d["hull_deficit"] < 1e-12
    assert d["principal_axes"]["tilt_deg"] == pytest.approx(35.0, abs=1e-10)
    assert d["principal_axes"]["aspect"] == pytest.approx(2.5, rel=1e-12, abs=0)


def _table(height, primitive=None, half_width=1.2, points=61) -> optimal.HeightTable:
    """A height table of DA'_x = height(α1, α2) and its α1-primitive on |α_i| ≤ half_width
    (the primitive defaults to the height itself: region_starts reads the height only)."""
    from scipy.interpolate import RectBivariateSpline

    axis = np.linspace(-half_width, half_width, points)
    a1, a2 = np.meshgrid(axis, axis, indexing="ij")
    h = RectBivariateSpline(axis, axis, height(a1, a2))
    p = h if primitive is None else RectBivariateSpline(axis, axis, primitive(a1, a2))
    return optimal.HeightTable(h, p, half_width)


def _linear_height_table(half_width: float = 1.2) -> optimal.HeightTable:
    """DA'_x = α1 on |α_i| ≤ half_width: negative left of α1 = 0, positive right of it."""
    return _table(lambda a1, a2: a1, lambda a1, a2: a1**2 / 2, half_width)


def _windings(starts, probes) -> list[list[int]]:
    """Each start's (flattened order-3 coefficients) winding number round each probe."""
    phi = optimal.fourier_basis(3, np.arange(512) / 512)[0]
    return [optimal.winding_numbers(phi @ p.reshape(-1, 2), probes).tolist() for p in starts]


def test_region_starts_run_round_each_sign_region_in_its_sense_and_across_both():
    """With DA'_x = α1 and |α_i| ≤ 1: one region of each sign. The starts, in order: the
    positive one bridged to the negative one (a figure eight), the positive one alone
    (anticlockwise: w = +1 right of α1 = 0), the two joined (the same eight), then the same
    from the negative side (clockwise alone: w = −1 left). Each is fitted at Fourier order 3
    and shrunk onto 10 × LIMIT_MARGIN inside the limit."""
    bound = 1.0
    starts = optimal.region_starts(_linear_height_table(), bound, 3)
    probes = np.array([[0.5, 0.0], [-0.5, 0.0], [0.6, 0.7], [-0.6, -0.7]])
    eight, right, left = [1, -1, 1, -1], [1, 0, 1, 0], [0, -1, 0, -1]
    assert _windings(starts, probes) == [eight, right, eight, eight, left, eight]
    for p in starts:
        assert p.shape == (14,)
        peak = np.max(optimal.joint_peak(p.reshape(-1, 2)))
        assert peak == pytest.approx(bound * (1 - 10 * optimal.LIMIT_MARGIN), rel=1e-12, abs=0)


def test_region_starts_begin_from_the_largest_region_of_each_sign():
    """DA'_x = (α1 + 0.6)(α1 − 0.3): positive in a wide strip right (α1 > 0.3) and a narrow
    one left (α1 < −0.6), negative between (contourpy finds the narrow one first). The
    positive side's starts use the wide strip alone; the negative side bridges to each
    positive strip, largest first, then to both."""
    starts = optimal.region_starts(_table(lambda a1, a2: (a1 + 0.6) * (a1 - 0.3)), 1.0, 3)
    probes = np.array([[0.7, 0.0], [-0.1, 0.0], [-0.8, 0.0]])  # wide, middle, narrow
    assert _windings(starts, probes) == [
        [1, -1, 0],  # the wide positive strip bridged to the negative one
        [1, 0, 0],  # the wide positive strip alone
        [1, -1, 0],  # joined to every negative region (the one)
        [1, -1, 0],  # the negative strip bridged to the wide positive one
        [0, -1, 1],  # … to the narrow one
        [0, -1, 0],  # the negative strip alone
        [1, -1, 1],  # joined to both
    ]


@pytest.mark.parametrize(
    "centre, rest",
    [((1.0, 0.0), [0, -1]), ((1.0, -1.0), [0, -1]), ((0.3, 0.0), [-1, -1])],
)
def test_a_disc_where_the_height_is_positive_gives_one_region_of_each_sign(centre, rest):
    """DA'_x > 0 on the disc of radius 0.3 about ``centre``, negative elsewhere. About (1, 0)
    and the corner (1, −1), where α1 α2 < 0, the disc is a cap at the limit smaller than
    1/4 rad² (0.14 and 0.07): told from its surroundings by its sign, not its size or place.
    About (0.3, 0) it is an island, a hole in the negative region, which is no start of its
    own (contourpy runs it counterclockwise): alone, clockwise round positive height, it would
    lose; joined to the limit, it would run twice round the island. Six starts: the disc's
    three, the rest's three; alone, the positive one runs anticlockwise round the disc and the
    negative one clockwise round the rest (round the island too); none winds twice (the
    bridged starts' order-3 fits are too coarse to follow further)."""
    c1, c2 = centre
    table = _table(lambda a1, a2: 0.09 - (a1 - c1) ** 2 - (a2 - c2) ** 2)
    starts = optimal.region_starts(table, 1.0, 3)
    windings = _windings(starts, np.array([[0.9 * c1, 0.9 * c2], [-0.5, 0.0]]))
    assert len(starts) == 6
    assert windings[1] == [1, 0] and windings[4] == rest
    assert max(abs(w) for ws in windings for w in ws) == 1


def test_region_starts_skip_loops_of_a_few_grid_cells():
    """A sign region a few of the 161 × 161 grid's cells across (a disc of radius 0.012 rad
    where DA'_x > 0, the rest negative) gives no loop of its own, nor a hole in the negative
    region's: the one start runs clockwise round the limit."""

    def blip(a1, a2):
        return 2 * np.exp(-((a1 - 0.3) ** 2 + a2**2) / (0.012**2 / np.log(2))) - 1

    starts = optimal.region_starts(_table(blip, points=241), 1.0, 3)
    assert _windings(starts, np.array([[0.0, 0.0], [0.3, 0.0]])) == [[-1, -1]]


def test_winding_is_probed_at_the_centres_of_an_n_by_n_grid_of_cells():
    probes = optimal._probes(1.5, 4)
    cells = np.array([-1.125, -0.375, 0.375, 1.125])
    np.testing.assert_array_equal(
        probes, np.stack(np.meshgrid(cells, cells, indexing="ij"), -1).reshape(-1, 2)
    )
    assert optimal._probes(2.0).shape == (64 * 64, 2)


def test_a_bridge_joins_two_loops_at_their_nearest_points():
    a = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    b = np.array([[3.0, 0.3], [3.5, 0.3], [3.5, 0.6], [3.0, 0.6]])  # nearest: a[1], b[0]
    expected = np.vstack([a[:2], b, b[:1], a[1:]])
    np.testing.assert_array_equal(optimal._bridge(a, b), expected)
    np.testing.assert_array_equal(optimal._bridge(b, a), np.vstack([b[:1], a[1:], a[:2], b]))


def test_a_loop_is_fitted_at_uniform_arc_length_and_shrunk_into_the_limit():
    """A 600-gon on a circle of radius R about c, started at angle 0 and run anticlockwise,
    is the order-1 stroke c + R (cos 2πt, sin 2πt) (to the polygon's 1.4e-5 R); inside the
    limit it is kept as fitted, beyond it scaled about the origin until its joint_peak is
    10 × LIMIT_MARGIN inside the limit."""
    angle = 2 * np.pi * np.arange(600) / 600
    centre = np.array([0.1, -0.2])
    for radius in (0.5, 3.0):
        loop = centre + radius * np.column_stack([np.cos(angle), np.sin(angle)])
        c = optimal._fit(loop, 3, 10.0).reshape(-1, 2)
        expected = np.zeros((7, 2))
        expected[0], expected[1, 0], expected[2, 1] = centre, radius, radius
        np.testing.assert_allclose(c, expected, atol=3e-5 * radius)
        shrunk = optimal._fit(loop, 3, 1.0).reshape(-1, 2)
        if radius == 0.5:
            np.testing.assert_array_equal(shrunk, c)
        else:
            scale = shrunk[1, 0] / c[1, 0]
            assert 0 < scale < 1
            np.testing.assert_allclose(shrunk, scale * c, rtol=1e-13, atol=1e-17)
            assert np.max(optimal.joint_peak(shrunk)) == pytest.approx(0.98, rel=1e-13, abs=0)


def test_slsqp_restarts_until_it_converges_and_counts_every_iteration(monkeypatch):
    """A run cut off at max_iter is restarted where it stopped (at most ``restarts`` runs,
    none after one converges); the iterations reported are all the runs' together."""
    from scipy.optimize import minimize, rosen, rosen_der

    runs = []

    def counting(*args, **kwargs):
        res = minimize(*args, **kwargs)
        runs.append((int(res.nit), bool(res.success)))
        return res

    monkeypatch.setattr(optimal, "minimize", counting)
    local = {"jac": rosen_der, "bounds": None, "constraints": [], "max_iter": 15}
    res = optimal._slsqp(rosen, np.array([-1.2, 1.0, 0.5]), **local)
    assert len(runs) > 1 and [s for _, s in runs] == [False] * (len(runs) - 1) + [True]
    assert res.success and res.nit == sum(n for n, _ in runs)
    np.testing.assert_allclose(res.x, 1.0, atol=1e-5)
    runs.clear()
    res = optimal._slsqp(rosen, np.array([-1.2, 1.0, 0.5]), **local, restarts=2)
    assert len(runs) == 2 and not res.success and res.nit == sum(n for n, _ in runs)
    runs.clear()
    optimal._slsqp(rosen, np.array([-1.2, 1.0, 0.5]), **{**local, "max_iter": 2})
    assert len(runs) == 5  # by default


def test_a_figure_eight_away_from_the_origin_is_crossed():
    """is_crossed probes a square just larger than the curve's reach from the origin."""
    t = np.linspace(0, 1, 512, endpoint=False)[:, None]
    eight = np.hstack([np.sin(2 * np.pi * t), 0.5 * np.sin(4 * np.pi * t)])
    circle = 0.4 * np.hstack([np.cos(2 * np.pi * t), np.sin(2 * np.pi * t)])
    for offset in ((0.3, 0.2), (-2.0, 1.5), (5.0, 0.0)):
        assert optimal.is_crossed(eight + offset)
        assert not optimal.is_crossed(circle + offset)
        assert not optimal.is_crossed(circle[::-1] + offset)  # clockwise: w = −1 and 0


def test_the_hull_deficit_of_a_convex_polygon_is_zero_not_a_rounding_below_it():
    """For a regular heptagon 1 − area/hull rounds to −2.2e-16: the deficit is clamped to 0."""
    t = 2 * np.pi * np.arange(7) / 7
    heptagon = 1.7 * np.column_stack([np.cos(t), np.sin(t)]) + 0.3
    assert optimal.hull_deficit(heptagon) == 0.0
