"""Derivation: exact values, an independent numeric assembly, symmetries, limits."""

import numpy as np
import pytest
import sympy as sp

from swimgeom.derivation import ParameterError, derive

RNG = np.random.default_rng(7)
SHAPES = RNG.uniform(-3, 3, size=(6, 2))


def test_low_re_origin_exact():
    d = derive("low_re")
    a1, a2 = d.shape
    at0 = d.local_connection.xreplace(d.parameter_values()).subs({a1: 0, a2: 0})
    assert sp.simplify(
        at0
        - sp.Matrix([[0, 0], [sp.Rational(1, 18)] * 2, [sp.Rational(-7, 27), sp.Rational(7, 27)]])
    ) == sp.zeros(3, 2)
    # the θ row at the straight shape does not depend on the drag ratio
    theta = (
        d.local_connection[2, :]
        .xreplace({d.symbols["L"]: sp.Rational(1, 6), d.symbols["lamda"]: 1})
        .subs({a1: 0, a2: 0})
    )
    assert sp.simplify(theta - sp.Matrix([[sp.Rational(-7, 27), sp.Rational(7, 27)]])) == sp.zeros(
        1, 2
    )


def independent_links(
    regime,
    a1,
    a2,
    length=1.0,
    r=2.0,
    k=2.0,
    aspect=10.0,
    rho=1.0,
    kappa=1.0,
    rho_b=None,
    link_ratio=1.0,
    gap=0.0,
):
    """Numeric link poses (x, y, θ), Jacobians J and tensors T (tail, middle, head) from link
    geometry written out by hand (paper eqs. 6–8 with L ξθ, for a middle link of half-length L
    between outer links of half-length l = λL); ellipses of semi-major axis (1 − gap/2) times
    the half-length, links at density ``rho_b`` (default: the fluid's ``rho``)."""
    rho_b = rho if rho_b is None else rho_b
    L = length / (2 * (1 + 2 * link_ratio))
    lo = link_ratio * L
    c1, s1, c2, s2 = np.cos(a1), np.sin(a1), np.cos(a2), np.sin(a2)
    poses = [[-L - lo * c1, lo * s1, -a1], [0, 0, 0], [L + lo * c2, lo * s2, a2]]
    j1 = np.array([[c1, -s1, L * s1, 0, 0], [s1, c1, -(lo + c1 * L), lo, 0], [0, 0, 1, -1, 0]])
    j2 = np.hstack([np.eye(3), np.zeros((3, 2))])
    j3 = np.array([[c2, s2, L * s2, 0, 0], [-s2, c2, lo + c2 * L, 0, lo], [0, 0, 1, 0, 1]])

    def tensor(half):
        if regime == "low_re":
            return np.diag([k * half, r * k * half, r * k * half**3 / 3])
        a = half * (1 - gap / 2)
        b = a / aspect
        m = rho_b * np.pi * a * b
        return np.diag(
            [
                m + rho * np.pi * b**2,
                m + rho * np.pi * a**2,
                m * (a * a + b * b) / 4 + kappa * rho * (a * a - b * b) ** 2,
            ]
        )

    return np.array(poses), [j1, j2, j3], [tensor(h) for h in (lo, L, lo)]


def independent_omega(regime, a1, a2, **kw):
    """Numeric Ω = Σ JᵀTJ of the hand-written links."""
    _, jacobians, tensors = independent_links(regime, a1, a2, **kw)
    return sum(j.T @ t @ j for j, t in zip(jacobians, tensors, strict=True))


def independent_connection(regime, a1, a2, **kw):
    """Numeric A = Ω₁₁⁻¹ Ω₁₂ by a numpy solve of the hand-written Ω."""
    omega = independent_omega(regime, a1, a2, **kw)
    return np.linalg.solve(omega[:3, :3], omega[:3, 3:])


@pytest.mark.parametrize(
    "name,regime,kw",
    [
        ("low_re", "low_re", {}),
        ("high_re", "high_re", {}),
        ("high_re_pf", "high_re", {"kappa": np.pi / 8}),
    ],
)
def test_symbolic_matches_independent_numeric(models, name, regime, kw):
    for a1, a2 in SHAPES:
        np.testing.assert_allclose(
            models[name].connection(a1, a2),
            independent_connection(regime, a1, a2, **kw),
            atol=1e-12,
        )


def independent_kwargs(regime: str, params: dict) -> dict:
    """The keyword arguments of independent_omega for the same user parameters."""
    kw = {"length": params["length"], "link_ratio": params["link_ratio"]}
    if regime == "low_re":
        return {**kw, "r": params["drag_ratio"], "k": 2 * params["drag_coefficient"]}
    kappa = 1.0 if params["added_mass"] == "paper" else np.pi / 8
    kw.update(aspect=params["aspect_ratio"], rho=params["fluid_density"], kappa=kappa)
    return {**kw, "rho_b": params["body_density"], "gap": params["joint_gap"]}


def independent_geometry(regime, a1, a2, h=1e-6, **kw):
    """A, M and their α-derivatives (central differences, error ~1e-10) from the hand-written Ω."""

    def am(x, y):
        omega = independent_omega(regime, x, y, **kw)
        a = np.linalg.solve(omega[:3, :3], omega[:3, 3:])
        return a, omega[3:, 3:] - omega[3:, :3] @ a

    a, m = am(a1, a2)
    da = [(am(a1 + h, a2)[0] - am(a1 - h, a2)[0]) / (2 * h)]
    da.append((am(a1, a2 + h)[0] - am(a1, a2 - h)[0]) / (2 * h))
    dm = [(am(a1 + h, a2)[1] - am(a1 - h, a2)[1]) / (2 * h)]
    dm.append((am(a1, a2 + h)[1] - am(a1, a2 - h)[1]) / (2 * h))
    return a, np.stack(da), m, np.stack(dm)


@pytest.mark.parametrize("regime", ["low_re", "high_re"])
def test_every_array_at_random_parameters(regime, random_parameters):
    """A, ∂A/∂α1, ∂A/∂α2, M, ∂M/∂α1, ∂M/∂α2, the link poses, Jacobians and their
    α-derivatives, Ω and the body inertia of the generated numpy code at random shapes and
    random parameters (unequal links, densities other than 1, ρ ≠ ρ_b, drag coefficient ≠ 1,
    both added masses, a joint gap) against the hand-written assembly: swapping ρ and ρ_b, or
    any sign in ∂M, fails."""
    from swimgeom.derivation.numeric import numeric_swimmer

    rng = np.random.default_rng(11)
    for _ in range(4):
        params = random_parameters(regime, rng)
        kw = independent_kwargs(regime, params)
        n = numeric_swimmer(regime, **params)
        g_all = n.geometry(*SHAPES[:3].T)
        poses, (jac, djac), omega = (
            n.link_poses(*SHAPES[:3].T),
            n.link_jacobians(*SHAPES[:3].T),
            n.omega(*SHAPES[:3].T),
        )
        for i, (a1, a2) in enumerate(SHAPES[:3]):
            a, da, m, dm = independent_geometry(regime, a1, a2, **kw)
            scale = np.max(np.abs(m))
            np.testing.assert_allclose(g_all.A[i], a, atol=1e-12)
            np.testing.assert_allclose(g_all.dA[i], da, atol=1e-8)
            np.testing.assert_allclose(g_all.M[i], m, atol=1e-12 * scale)
            np.testing.assert_allclose(g_all.dM[i], dm, atol=1e-7 * scale)
            want_poses, want_jac, _ = independent_links(regime, a1, a2, **kw)
            np.testing.assert_allclose(poses[i], want_poses, atol=1e-13)
            np.testing.assert_allclose(jac[i], np.stack(want_jac), atol=1e-13)
            h = 1e-6
            for j, step in enumerate(np.eye(2) * h):
                up = np.stack(independent_links(regime, *(np.array([a1, a2]) + step), **kw)[1])
                down = np.stack(independent_links(regime, *(np.array([a1, a2]) - step), **kw)[1])
                np.testing.assert_allclose(djac[i, j], (up - down) / (2 * h), atol=1e-9)
            want_omega = independent_omega(regime, a1, a2, **kw)
            np.testing.assert_allclose(
                omega[i], want_omega, atol=1e-12 * np.max(np.abs(want_omega))
            )
        if regime == "high_re":  # the middle link's own body
            half = kw["length"] / (2 * (1 + 2 * kw["link_ratio"]))
            major = half * (1 - kw["gap"] / 2)
            minor = major / kw["aspect"]
            mass = kw["rho_b"] * np.pi * major * minor
            want = [mass, mass, mass * (major**2 + minor**2) / 4]
            np.testing.assert_allclose(n.body_inertia(), want, rtol=1e-13)


def test_densities_are_not_interchangeable():
    """ρ_b ≠ ρ changes the connection: a swap would be caught by the test above."""
    from swimgeom.derivation.numeric import numeric_swimmer

    one = numeric_swimmer("high_re", fluid_density=2.0, body_density=0.5).connection(0.4, 0.9)
    two = numeric_swimmer("high_re", fluid_density=0.5, body_density=2.0).connection(0.4, 0.9)
    assert np.max(np.abs(one - two)) > 1e-3


@pytest.mark.parametrize("regime", ["low_re", "high_re"])
def test_generated_omega_matches_independent_numeric(models, regime):
    """The generated numpy module's Ω (used for c_tow) against the hand-written assembly."""
    a1, a2 = SHAPES.T
    np.testing.assert_allclose(
        models[regime].omega(a1, a2),
        np.stack([independent_omega(regime, x, y) for x, y in SHAPES]),
        atol=1e-12,
    )


def test_parameters_substitute(derivation_cache):
    n = derive("low_re").numeric(drag_ratio=3, length=2)
    np.testing.assert_allclose(
        n.connection(0.4, -1.1),
        independent_connection("low_re", 0.4, -1.1, length=2, r=3),
        atol=1e-12,
    )


@pytest.mark.parametrize("name", ["low_re", "high_re"])
def test_symmetries(models, name):
    n = models[name]
    for (a1, a2), rdot in zip(SHAPES, RNG.normal(size=(6, 2)), strict=True):
        xi = n.body_velocity(a1, a2, *rdot)
        flipped = n.body_velocity(-a1, -a2, *(-rdot))
        np.testing.assert_allclose(flipped, xi * [1, -1, -1], atol=1e-13)
        swapped = n.body_velocity(a2, a1, rdot[1], rdot[0])
        np.testing.assert_allclose(swapped, xi * [-1, 1, -1], atol=1e-13)


def test_derivatives_match_finite_differences(models):
    g = models["high_re"].geometry(0.7, -0.4)
    h = 1e-6
    for j, (da1, da2) in enumerate([(h, 0), (0, h)]):
        fd = (
            models["high_re"].connection(0.7 + da1, -0.4 + da2)
            - models["high_re"].connection(0.7 - da1, -0.4 - da2)
        ) / (2 * h)
        np.testing.assert_allclose(g.dA[j], fd, atol=1e-8)
        fdm = (
            models["high_re"].metric(0.7 + da1, -0.4 + da2)
            - models["high_re"].metric(0.7 - da1, -0.4 - da2)
        ) / (2 * h)
        np.testing.assert_allclose(g.dM[j], fdm, atol=1e-7)


def test_metric_is_schur_complement_and_positive(models):
    n = models["low_re"]
    m = n.metric(0.3, 1.2)
    L = 1 / 6
    a = independent_connection("low_re", 0.3, 1.2)
    p = np.vstack([-a, np.eye(2)])
    # P^T Ω P by the independent assembly, via the power of a unit shape velocity
    c1, s1, c2, s2 = np.cos(0.3), np.sin(0.3), np.cos(1.2), np.sin(1.2)
    j1 = np.array([[c1, -s1, L * s1, 0, 0], [s1, c1, -(1 + c1) * L, L, 0], [0, 0, 1, -1, 0]])
    j2 = np.hstack([np.eye(3), np.zeros((3, 2))])
    j3 = np.array([[c2, s2, L * s2, 0, 0], [-s2, c2, (1 + c2) * L, 0, L], [0, 0, 1, 0, 1]])
    t = np.diag([2 * L, 4 * L, 4 * L**3 / 3])
    omega = sum(j.T @ t @ j for j in (j1, j2, j3))
    np.testing.assert_allclose(m, p.T @ omega @ p, atol=1e-13)
    assert np.all(np.linalg.eigvalsh(m) > 0)


def test_kinematic_snake_is_the_limit(derivation_cache):
    """Against RFT links with lateral drag 1e8 times the longitudinal and no rotational drag,
    for equal and unequal links. (Three no-slip constraints fix ξ whatever their weights, so
    the constraint's scale k·L itself cannot matter.)"""
    for ratio in (1.0, 2.5):
        snake = derive("low_re", drag_model="kinematic_snake").numeric(link_ratio=ratio)
        L = 1 / (2 * (1 + 2 * ratio))
        for a1, a2 in [(0.9, -0.3), (-1.2, 0.5)]:
            _, jacobians, _ = independent_links("low_re", a1, a2, link_ratio=ratio)
            omega = sum(
                j.T @ np.diag([h, 1e8 * h, 0.0]) @ j
                for j, h in zip(jacobians, (ratio * L, L, ratio * L), strict=True)
            )
            near = np.linalg.solve(omega[:3, :3], omega[:3, 3:])
            np.testing.assert_allclose(snake.connection(a1, a2), near, atol=1e-6)


def test_bad_input_is_named():
    with pytest.raises(ParameterError, match="unknown regime 'mid_re'"):
        derive("mid_re")
    with pytest.raises(ParameterError, match="drag_ratio"):
        derive("low_re", drag_ratio=-2)
    with pytest.raises(ParameterError, match="aspect_ratio"):
        derive("high_re", aspect_ratio=1)
    with pytest.raises(ParameterError, match="length"):
        derive("low_re").numeric(length=float("nan"))
    with pytest.raises(ParameterError, match="added_mass"):
        derive("high_re", added_mass="huge")
    with pytest.raises(ValueError, match="finite"):
        derive("low_re").numeric().connection(np.nan, 0.0)


@pytest.mark.parametrize("regime,power", [("low_re", 2), ("high_re", 3)])
def test_link_ratio_limits(regime, power):
    """Outer links of vanishing length move nothing: A → 0 like λ² (drag ∝ length, moment arm
    ∝ length) at low Re and λ³ at high Re (mass ∝ area); a vanishing middle link leaves two
    equal links that counter-rotate about their hinge, so the middle frame turns half of
    each joint's rate (A_θ → ∓1/2)."""
    from swimgeom.derivation.numeric import numeric_swimmer

    def a(ratio):
        return numeric_swimmer(regime, link_ratio=ratio).connection(0.7, -0.4)

    small = np.abs(a(1e-3)).max(axis=1)
    np.testing.assert_allclose(np.abs(a(2e-3)).max(axis=1) / small, 2**power, rtol=2e-2)
    np.testing.assert_allclose(a(1e6)[2], [-0.5, 0.5], atol=1e-5)


def test_link_ratio_is_refused_for_the_coupled_models():
    from swimgeom.derivation.parameters import resolve

    for regime in ("low_re", "high_re"):
        with pytest.raises(ParameterError, match="link_ratio=2.0 applies to hydrodynamics=paper"):
            resolve(regime, hydrodynamics="coupled", link_ratio=2.0)
        assert resolve(regime, hydrodynamics="decoupled", link_ratio=1)["link_ratio"] == 1


@pytest.mark.parametrize("regime", ["low_re", "high_re"])
def test_symmetries_of_unequal_links(regime):
    """Unequal outer links keep the head–tail and mirror symmetries of the equal swimmer."""
    from swimgeom.derivation.numeric import numeric_swimmer

    n = numeric_swimmer(regime, link_ratio=2.7)
    for (a1, a2), rdot in zip(SHAPES, RNG.normal(size=(6, 2)), strict=True):
        xi = n.body_velocity(a1, a2, *rdot)
        np.testing.assert_allclose(
            n.body_velocity(-a1, -a2, *(-rdot)), xi * [1, -1, -1], atol=1e-13
        )
        swapped = n.body_velocity(a2, a1, rdot[1], rdot[0])
        np.testing.assert_allclose(swapped, xi * [-1, 1, -1], atol=1e-13)


def test_common_factor_is_cancelled_exactly():
    """The cancellation divides out the whole gcd (a monomial times polynomial factors), not
    only the monomial: against SymPy's own cancellation of each quotient."""
    from swimgeom.derivation.trigpoly import cancel_common_factor

    x, y, k = sp.symbols("x y k")
    gens = (x, y, k, sp.pi)
    common = (x + 2 * y * k - 3) * (x**2 + k) * k**2 * sp.pi
    tops = [common * (x - y), common * sp.Rational(3, 7) * y**3, sp.Integer(0), common * k]
    bottom = -common * (x**3 + y + 5) * 2
    nums, den = cancel_common_factor(
        [sp.Poly(e, *gens, domain="QQ") for e in tops], sp.Poly(bottom, *gens, domain="QQ")
    )
    assert den.LC() == 1 and den.total_degree() == 3
    for e, n in zip(tops, nums, strict=True):
        assert sp.cancel(n.as_expr() / den.as_expr() - e / bottom) == 0


def test_generated_code_is_named_and_labelled_by_its_variant():
    """Default variants get the plain prefix the workflow's files use; another variant appends
    its value, and the banner names the options (mutation survivors of derivation/codegen.py:
    `v != default` → `is` / `<=` in the prefix, `k != "regime"` → `is` in the banner)."""
    from swimgeom.derivation.codegen import _generated_by, c_prefix

    for regime, variant, option in (
        ("low_re", {}, "drag_model=rft"),
        ("high_re", {}, "added_mass=ideal_fluid"),
        ("low_re", {"drag_model": "kinematic_snake"}, "drag_model=kinematic_snake"),
    ):
        d = derive(regime, **variant)
        assert c_prefix(d.cache_inputs) == "_".join(["swimgeom", regime, *variant.values()])
        banner = f"Generated by swimgeom.derivation.codegen for {regime} ({option})."
        assert _generated_by(d) == banner
    # a value sorting after the default is a variant too (survivor `!=` → `<`)
    assert c_prefix({"regime": "high_re", "added_mass": "none"}) == "swimgeom_high_re_none"
    # a default read at run time (argv, a config file) is equal to, not the same object as,
    # the literal: still the plain prefix (survivor `v != default` → `is not`)
    rft = "".join(["r", "ft"])
    assert rft is not derive("low_re").cache_inputs["drag_model"]
    assert c_prefix({"regime": "low_re", "drag_model": rft}) == "swimgeom_low_re"


@pytest.mark.slow  # prints two numpy modules: 5–9 s
def test_generated_numpy_for_a_regime_named_at_run_time():
    """`swimgeom codegen high_re` passes argparse's string, equal to but not the same object
    as a literal: the high-Re module still gets its body inertia (survivor `==` → `is`)."""
    from swimgeom.derivation.codegen import generate_numpy

    regime = "".join(["high", "_re"])
    assert "def body_inertia(" in generate_numpy(derive(regime))
    assert "def body_inertia(" not in generate_numpy(derive("low_re"))


def test_structural_options_are_checked():
    d = derive("low_re")
    with pytest.raises(ParameterError, match=r"drag_model='kinematic_snake' needs its own deriv"):
        d.numeric(drag_model="kinematic_snake")
    assert d.numeric(drag_model="rft").values == d.numeric().values  # its own value is fine
