"""The exact trigonometric polynomial ring of derivation/trigpoly.py, against SymPy's own
differentiation and plain numeric evaluation at random points."""

import numpy as np
import pytest
import sympy as sp

from swimgeom.derivation.trigpoly import TrigRing, cancel_common_factor

A1, A2 = sp.symbols("alpha1 alpha2", real=True)
K, R = sp.symbols("k r", positive=True)
RING = TrigRing((A1, A2), (K, R))
EXPRS = [  # sums of angles, high powers of sines, π and parameters in the coefficients
    sp.sin(A1) ** 5 * sp.cos(A2) ** 2 * K - sp.Rational(3, 7) * sp.sin(A2) ** 4 * R**2,
    sp.cos(A1 + A2) ** 3 * sp.sin(A1 - 2 * A2) + sp.pi * K * sp.sin(A1) ** 2 * sp.sin(A2) ** 3,
    (K * sp.sin(A1) + R * sp.cos(A2) - 2) ** 3 * sp.sin(A2) ** 2,
    sp.Integer(7),
]


def values(expr, rng, n=5):
    f = sp.lambdify((A1, A2, K, R), expr, "numpy")
    pts = rng.uniform(-2, 2, (n, 2)), rng.uniform(0.5, 2, (n, 2))
    return np.array([f(*a, *p) for a, p in zip(*pts, strict=True)], dtype=float)


@pytest.mark.parametrize("k", range(len(EXPRS)))
def test_normal_form_is_exact_reduced_and_unique(k):
    expr, rng = EXPRS[k], np.random.default_rng(k)
    p = RING.poly(expr)
    sines = [RING.gens.index(s) for s in RING.sines]
    assert all(m[i] <= 1 for m in p.monoms() for i in sines)  # every s² eliminated
    back = RING.expr(p)
    state = rng.bit_generator.state
    want = values(expr, rng)
    rng.bit_generator.state = state
    np.testing.assert_allclose(values(back, rng), want, rtol=1e-12, atol=1e-12)
    assert RING.poly(back) == p  # the round trip is the identity on normal forms
    # the same function written with cos² instead of sin² has the same normal form
    other = expr.subs(sp.sin(A1) ** 2, 1 - sp.cos(A1) ** 2)
    assert RING.poly(sp.expand(other)) == p


@pytest.mark.parametrize("k", range(len(EXPRS)))
@pytest.mark.parametrize("j", [0, 1])
def test_angle_derivative_matches_sympy(k, j):
    expr, rng = EXPRS[k], np.random.default_rng(10 + k)
    got = RING.expr(RING.d_dangle(RING.poly(expr), j))
    state = rng.bit_generator.state
    want = values(sp.diff(expr, (A1, A2)[j]), rng)
    rng.bit_generator.state = state
    np.testing.assert_allclose(values(got, rng), want, rtol=1e-11, atol=1e-11)


def test_identities_reduce_to_the_zero_polynomial():
    pythagoras = sp.sin(A1) ** 2 + sp.cos(A1) ** 2 - 1
    double = sp.sin(2 * A2) - 2 * sp.sin(A2) * sp.cos(A2)
    for expr in (pythagoras, K * double**3, sp.Integer(0)):
        p = RING.poly(expr)
        assert p.is_zero and p.gens == RING.gens
    assert RING.d_dangle(RING.poly(K * R + 3), 0).is_zero
    assert RING.expr(RING.poly(pythagoras)) == 0


def test_what_is_not_a_trigonometric_polynomial_is_refused():
    for expr in (sp.sin(A1 / 2), sp.cos(K) * sp.sin(A1)):
        with pytest.raises(ValueError, match="not a polynomial in sin/cos"):
            RING.poly(expr)


def test_cancelling_a_monomial_only_and_nothing():
    """The common factor of the live entries only (zeros skipped); D's leading coefficient 1."""
    s, c = RING.sines[0], RING.cosines[1]

    def poly(e):
        return sp.Poly(e, *RING.gens, domain="QQ")

    tops = [poly(s**2 * c * K * (s + 1)), poly(0), poly(3 * s * c**2 * K**2)]
    nums, den = cancel_common_factor(tops, poly(-4 * s * c * K * (c + R)))
    assert [n.as_expr() for n in nums] == [-(s**2 + s) / 4, 0, -3 * c * K / 4]
    assert den.as_expr() == c + R
    nums, den = cancel_common_factor([poly(0), poly(0)], poly(6 * s * (c + R)))  # A ≡ 0
    assert [n.is_zero for n in nums] == [True, True] and den.as_expr() == 1  # 0/1
    coprime = [poly(s + 1), poly(c)]
    nums, den = cancel_common_factor(coprime, poly(2 * R + 4))
    assert [n.as_expr() for n in nums] == [(s + 1) / 2, c / 2] and den.as_expr() == R + 2


def test_the_gcd_takes_every_entry_into_account():
    """A factor shared by all numerators but not by D, or by D and all numerators but the
    first, is not cancelled (cosmic-ray survivors: the gcd skipped D or the first numerator)."""
    s, c = RING.sines[0], RING.cosines[1]
    f, g = s + c + 1, c + K + 2

    def poly(e):
        return sp.Poly(e, *RING.gens, domain="QQ")

    for tops, bottom in (
        ([f * g * (s - 3), f * g * (c + 5)], f * (s * c + 7)),
        ([f * (s - 3), f * g * (c + 5)], f * g * (s * c + 7)),
    ):
        nums, den = cancel_common_factor([poly(e) for e in tops], poly(bottom))
        assert sp.cancel(den.as_expr() * f / bottom).is_number  # D/f: only f was cancelled
        for e, n in zip(tops, nums, strict=True):
            assert sp.cancel(n.as_expr() / den.as_expr() - e / bottom) == 0
