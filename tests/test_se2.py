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
