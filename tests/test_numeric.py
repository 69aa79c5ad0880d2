"""derivation/numeric.py beyond the arrays test_derivation compares with SymPy: the body
velocity against the fluid's force (or momentum) balance, broadcasting, and the singular shapes
of the kinematic snake (the cached generated module is used; nothing is derived here)."""

import dataclasses

import numpy as np
import pytest

from swimgeom.derivation.numeric import (
    NumericSwimmer,
    SingularShape,
    evaluator_source,
    numeric_swimmer,
)

#: a 2×3 array of α1 against α2 of 3, broadcast together (two rows of three shapes)
A1 = np.array([[0.1, -0.4, 0.9], [1.2, 0.0, -1.0]])
A2 = np.array([0.3, 0.2, -0.6])
MODELS = [("low_re", {}), ("low_re", {"drag_ratio": 5, "length": 3}), ("high_re", {})]


@pytest.mark.parametrize("regime, params", MODELS)
def test_body_velocity_balances_the_fluid(regime, params):
    """ξ = −A ṙ is the body velocity at which the net fluid force and moment on the swimmer
    vanish (low Re) or its momentum stays zero (high Re): the first block row of Ω [ξ; ṙ]."""
    s = numeric_swimmer(regime, **params)
    rng = np.random.default_rng(7)
    a1, a2 = rng.uniform(-2.5, 2.5, (2, 6))
    d1, d2 = rng.normal(size=(2, 6))
    xi = s.body_velocity(a1, a2, d1, d2)
    assert xi.shape == (6, 3)
    omega = s.omega(a1, a2)
    state = np.concatenate([xi, np.stack([d1, d2], axis=-1)], axis=-1)
    balance = np.einsum("...ij,...j->...i", omega[..., :3, :], state)
    scale = np.abs(omega[..., :3, 3:]).max() * np.abs(state).max()
    assert np.abs(balance).max() < 1e-12 * scale
    assert np.abs(xi).max() > 0.01 * np.abs(state[..., 3:]).max()  # not the trivial ξ = 0


def test_body_velocity_broadcasts():
    """Shapes and joint rates broadcast together; ξ is linear in ṙ."""
    s = numeric_swimmer("low_re")
    a1, a2 = A1, A2
    rates = np.array([[1.0], [-2.0]])  # one per row of a1, broadcast along it
    xi = s.body_velocity(a1, a2, rates, 0.5)
    assert xi.shape == (2, 3, 3)
    for i in range(2):
        for j in range(3):
            a = s.connection(a1[i, j], a2[j])
            np.testing.assert_allclose(xi[i, j], -a @ [rates[i, 0], 0.5], rtol=1e-14)
    one = s.body_velocity(0.3, -0.2, 1.0, 0.0) + s.body_velocity(0.3, -0.2, 0.0, 2.0)
    np.testing.assert_allclose(s.body_velocity(0.3, -0.2, 1.0, 2.0), one, rtol=1e-14)
    assert s.body_velocity(0.3, -0.2, 1.0, 2.0).shape == (3,)


def test_the_snake_is_singular_on_its_whole_line():
    """On α1 = α2 the snake's D is zero, or rounding noise (≈ ε max|D|) at most shapes; either
    way every shape there is refused, by connection and geometry alike, with the hint; a
    shape 1e-6 off the line, away from the fold, is not (A ~ 1/δ there: it is the physics)."""
    snake = numeric_swimmer("low_re", drag_model="kinematic_snake")
    line = np.random.default_rng(2).uniform(-np.pi, np.pi, 200)
    for call in (snake.connection, snake.geometry, snake.metric):
        with pytest.raises(SingularShape, match=r"\(200 of 200 shapes\): drag_model=kin"):
            call(line, line)
    for a in line[:20]:
        with pytest.raises(SingularShape, match=r"= \([^)]*\): drag_model="):  # no count
            snake.geometry(a, a)
    # the line crosses the torus's edge: (π, −π) is the shape (π, π)
    with pytest.raises(SingularShape, match=r"= \(3.14159, -3.14159\): drag_model=kin"):
        snake.connection(np.pi, -np.pi)
    near = line[np.abs(line) < 2]  # towards the folded shape (π, π) D falls off faster still
    assert np.all(np.isfinite(snake.connection(near, near + 1e-6)))
    with pytest.raises(SingularShape, match=r"= \(0.4, 0.4\) \(1 of 3 shapes\)"):
        snake.geometry([0.1, 0.4, 0.7], [0.3, 0.4, 0.5])
    with pytest.raises(SingularShape, match=r"= \(0.1, 0.1\) \(2 of 3 shapes\)"):  # the first
        snake.connection([0.1, 0.4, 0.7], [0.1, 0.5, 0.7])


@pytest.mark.parametrize("ratio", [1e-3, 1e3])
def test_the_snakes_floor_scales_with_its_denominator(ratio):
    """Unequal links change D's magnitude by orders (max |D| ≈ 0.5 at λ = 1e-3, 2e6 at 1e3),
    and its rounding noise on the line with it: the line is refused at either, and shapes 1e-3
    off it are not (at λ = 1e3 their |D| falls to 1.4e-14 max |D|, 4 times the floor)."""
    snake = numeric_swimmer("low_re", drag_model="kinematic_snake", link_ratio=ratio)
    line = np.random.default_rng(4).uniform(-2, 2, 100)
    with pytest.raises(SingularShape, match=r"\(100 of 100 shapes\)"):
        snake.connection(line, line)
    assert np.all(np.isfinite(snake.connection(line, line + 1e-3)))


@pytest.mark.parametrize("regime", ["low_re", "high_re"])
def test_positive_definite_models_are_never_refused(regime):
    """RFT drag and the ideal fluid have D > 0: no shape is refused, even where D is small
    (a drag ratio of 1e-12 leaves |D| ≈ 1e-16 of its largest value)."""
    params = {"drag_ratio": 1e-12} if regime == "low_re" else {"aspect_ratio": 1e12}
    s = numeric_swimmer(regime, **params)
    axis = np.linspace(-np.pi, np.pi, 73)
    a1, a2 = np.meshgrid(axis, axis)
    assert np.all(np.isfinite(s.geometry(a1, a2).A))
    assert np.all(np.isfinite(s.connection(a1, a2)))  # the straight shape is on the grid


@pytest.mark.parametrize("regime", ["low_re", "high_re"])
def test_every_array_broadcasts_over_any_shape_of_shapes(regime):
    """Scalars, 1-D and 2-D arrays of shapes give the arrays of each shape, stacked in front."""
    s = numeric_swimmer(regime)
    a1, a2 = A1, A2
    arrays = {
        "connection": (3, 2),
        "link_poses": (3, 3),
        "omega": (5, 5),
    }
    for name, tail in arrays.items():
        grid = getattr(s, name)(a1, a2)
        assert grid.shape == (2, 3, *tail), name
        for i, j in ((0, 0), (1, 2)):
            np.testing.assert_array_equal(grid[i, j], getattr(s, name)(a1[i, j], a2[j]), name)
    jac, djac = s.link_jacobians(a1, a2)
    assert jac.shape == (2, 3, 3, 3, 5) and djac.shape == (2, 3, 2, 3, 3, 5)
    one, done = s.link_jacobians(a1[1, 2], a2[2])
    np.testing.assert_array_equal(jac[1, 2], one)
    np.testing.assert_array_equal(djac[1, 2], done)
    g = s.geometry(a1, a2)
    with pytest.raises(dataclasses.FrozenInstanceError):
        g.A = None  # read-only
    assert (g.A.shape, g.dA.shape, g.M.shape, g.dM.shape) == (
        (2, 3, 3, 2),
        (2, 3, 2, 3, 2),
        (2, 3, 2, 2),
        (2, 3, 2, 2, 2),
    )


def test_regimes_named_at_run_time():
    """A regime read at run time (a command line's) is compared by value."""
    high = numeric_swimmer("".join(["high", "_re"]))
    np.testing.assert_allclose(high.body_inertia(), numeric_swimmer("high_re").body_inertia())
    low = numeric_swimmer("".join(["low", "_re"]), length=2.0)
    np.testing.assert_allclose(
        low.metric(0.2, 0.4), numeric_swimmer("low_re", length=2.0).metric(0.2, 0.4)
    )


def test_misuse_is_named():
    """Non-finite shapes, a high-Re quantity asked of a low-Re model, and generated code of the
    other regime (both ways) are refused by name."""
    low = numeric_swimmer("low_re")
    with pytest.raises(ValueError, match="body_inertia is a high-Re quantity"):
        low.body_inertia()
    for bad in (np.nan, np.inf, [0.1, -np.inf]):
        with pytest.raises(ValueError, match="must be finite"):
            low.connection(bad, 0.2)
        with pytest.raises(ValueError, match="must be finite"):
            low.geometry(0.2, bad)
    for regime, other, variant in (
        ("low_re", "high_re", {"added_mass": "paper"}),
        ("high_re", "low_re", {"drag_model": "rft"}),
    ):
        source = evaluator_source(other, variant)
        with pytest.raises(ValueError, match=f"generated code is for .*{other}.*, not {regime}"):
            NumericSwimmer(regime, source, numeric_swimmer(regime).values)
