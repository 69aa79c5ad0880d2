import numpy as np

from swimgeom.model import se2

RNG = np.random.default_rng(1)


def matrix(g):
    x, y, t = g
    return np.array([[np.cos(t), -np.sin(t), x], [np.sin(t), np.cos(t), y], [0, 0, 1]])


def hat(v):
    return np.array([[0, -v[2], v[0]], [v[2], 0, v[1]], [0, 0, 0]])


def test_group_operations_match_matrices():
    for _ in range(20):
        g, h = RNG.uniform(-2, 2, 3), RNG.uniform(-2, 2, 3)
        np.testing.assert_allclose(matrix(se2.compose(g, h)), matrix(g) @ matrix(h), atol=1e-14)
        np.testing.assert_allclose(matrix(se2.inverse(g)), np.linalg.inv(matrix(g)), atol=1e-13)
        xi = RNG.uniform(-2, 2, 3)
        from scipy.linalg import expm

        np.testing.assert_allclose(matrix(se2.exp(xi)), expm(hat(xi)), atol=1e-13)
        np.testing.assert_allclose(se2.exp(se2.log(g * [1, 1, 0.9])), g * [1, 1, 0.9], atol=1e-13)
        ad = matrix(g) @ hat(xi) @ np.linalg.inv(matrix(g))
        np.testing.assert_allclose(hat(se2.adjoint(g, xi)), ad, atol=1e-13)
        eta = RNG.uniform(-2, 2, 3)
        np.testing.assert_allclose(
            hat(se2.bracket(xi, eta)), hat(xi) @ hat(eta) - hat(eta) @ hat(xi), atol=1e-13
        )
        # Ad(g)Ad(h) = Ad(gh)
        np.testing.assert_allclose(
            se2.adjoint(g, se2.adjoint(h, xi)), se2.adjoint(se2.compose(g, h), xi), atol=1e-13
        )


def test_small_angle_series():
    xi = np.array([0.3, -0.2, 1e-9])
    from scipy.linalg import expm

    np.testing.assert_allclose(matrix(se2.exp(xi)), expm(hat(xi)), atol=1e-15)


def test_product_is_sequential_composition():
    steps = RNG.uniform(-1, 1, (7, 3))
    g = np.zeros(3)
    for s in steps:
        g = se2.compose(g, s)
    np.testing.assert_allclose(se2.product(steps), g, atol=1e-14)


def test_exp_and_log_are_accurate_to_rounding_at_every_angle():
    """Against 40-digit references, including ω = 0 and the small angles where the textbook
    (1 − cos ω)/ω loses digits to cancellation."""
    import mpmath

    mpmath.mp.dps = 40
    for w in [0.0, 1e-300, 3e-9, 1e-8, 2e-8, 9.9e-7, 1.2e-6, 1e-4, 0.3, 2.5, -1e-5, -3.0]:
        xi = np.array([0.7, -0.4, w])
        wm = mpmath.mpf(w)
        a = mpmath.sinc(wm)
        b = (1 - mpmath.cos(wm)) / wm if w else mpmath.mpf(0)
        expected = [a * 0.7 + b * 0.4, b * 0.7 - a * 0.4, w]
        np.testing.assert_allclose(se2.exp(xi), np.array(expected, dtype=float), rtol=4e-16)
        if abs(w) < np.pi:
            half = wm / 2 / mpmath.tan(wm / 2) if w else mpmath.mpf(1)
            g = np.array([0.7, -0.4, w])
            expected = [half * 0.7 - wm / 2 * 0.4, -wm / 2 * 0.7 - half * 0.4, w]
            np.testing.assert_allclose(se2.log(g), np.array(expected, dtype=float), rtol=4e-16)


def test_functions_broadcast_over_leading_axes():
    """Arrays of shape (..., 3) give what the same call gives element by element."""
    a, b = RNG.uniform(-2, 2, (2, 4, 5, 3))
    a[0, :2, 2] = [0.0, 1e-9]  # the small-angle branches among the others
    for f in (se2.compose, se2.adjoint, se2.bracket):
        expected = [[f(a[i, j], b[i, j]) for j in range(5)] for i in range(4)]
        np.testing.assert_array_equal(f(a, b), expected, err_msg=f.__name__)
    for f in (se2.inverse, se2.exp, se2.log):
        expected = [[f(a[i, j]) for j in range(5)] for i in range(4)]
        np.testing.assert_array_equal(f(a), expected, err_msg=f.__name__)
