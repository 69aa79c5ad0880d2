"""The generic path of derivation/connection.py (Ω = Σ JᵀTJ → A = Ω₁₁⁻¹Ω₁₂, M = Ω₂₂ − Ω₂₁A
over one denominator, with exact α-derivatives) on chains other than the swimmer's: two links
(one joint) and four links (three joints), against numeric linear algebra on Ω and finite
differences."""

import numpy as np
import pytest
import sympy as sp

from swimgeom.derivation import kinematics as kin
from swimgeom.derivation.connection import assemble, connection_and_metric

K = sp.Symbol("k", positive=True)
CHAINS = {  # half-lengths, base link, drag scale (a symbol k = 1.7 in the coefficients, or 1)
    "two links": ((sp.Rational(1, 2), sp.Rational(1, 3)), 0, K),
    # numeric coefficients: with k, lambdify alone takes 8 s on its 75 000 operations
    "four links": (
        (sp.Rational(1, 5), sp.Rational(1, 3), sp.Rational(1, 4), sp.Rational(2, 5)),
        1,
        sp.Integer(1),
    ),
}
SLOW = {"four links"}  # 4 s


def numeric_a_and_m(omega):
    a = np.linalg.solve(omega[:3, :3], omega[:3, 3:])
    return a, omega[3:, 3:] - omega[3:, :3] @ a


@pytest.mark.parametrize(
    "name", [pytest.param(n, marks=pytest.mark.slow) if n in SLOW else n for n in CHAINS]
)
def test_closed_form_matches_numeric_linear_algebra_and_differences(name):
    half, base, scale = CHAINS[name]
    phi = sp.symbols(f"phi1:{len(half)}", real=True)
    n = len(phi)
    tensors = [
        sp.diag(scale * (1 + i), 3 * scale + i, sp.Rational(i + 1, 7)) for i in range(len(half))
    ]
    omega = assemble(kin.chain_jacobians(half, phi, base), tensors)
    form = connection_and_metric(omega, phi, [K])
    k = 1.7
    omega_at = sp.lambdify([*phi, K], omega, "numpy")
    pieces = sp.lambdify([*phi, K], form.pieces(), "numpy")
    rng = np.random.default_rng(n)

    def closed(r):
        """A, M and their α-derivatives from the closed form's numerators and denominator."""
        flat = pieces(*r, k)
        per = 1 + 3 * n + n * n
        blocks = [flat[i * per : (i + 1) * per] for i in range(n + 1)]
        d, na, nm = (
            blocks[0][0],
            np.reshape(blocks[0][1 : 1 + 3 * n], (3, n)),
            np.reshape(blocks[0][1 + 3 * n :], (n, n)),
        )
        derivs = []
        for b in blocks[1:]:
            dd = b[0]
            dna = np.reshape(b[1 : 1 + 3 * n], (3, n))
            dnm = np.reshape(b[1 + 3 * n :], (n, n))
            derivs.append(((dna - na / d * dd) / d, (dnm - nm / d * dd) / d))
        return na / d, nm / d, derivs

    for _ in range(3):
        r = rng.uniform(-1.5, 1.5, n)
        a, m, derivs = closed(r)
        want_a, want_m = numeric_a_and_m(np.array(omega_at(*r, k), dtype=float))
        np.testing.assert_allclose(a, want_a, atol=1e-12)
        np.testing.assert_allclose(m, want_m, atol=1e-12)
        np.testing.assert_allclose(m, m.T, atol=1e-13)
        assert np.all(np.linalg.eigvalsh(m) > 0)  # drag dissipates at every shape
        h = 1e-6
        for j, (da, dm) in enumerate(derivs):
            e = np.eye(n)[j] * h
            up = numeric_a_and_m(np.array(omega_at(*(r + e), k), dtype=float))
            down = numeric_a_and_m(np.array(omega_at(*(r - e), k), dtype=float))
            np.testing.assert_allclose(da, (up[0] - down[0]) / (2 * h), atol=1e-7)
            np.testing.assert_allclose(dm, (up[1] - down[1]) / (2 * h), atol=1e-7)


def test_mismatched_and_singular_systems_are_refused():
    phi = sp.symbols("phi1", real=True)
    jac = kin.chain_jacobians((1, 1), [phi], 0)
    with pytest.raises(ValueError, match="2 link Jacobians but 1 link tensors"):
        assemble(jac, [sp.eye(3)])
    with pytest.raises(ValueError, match="1 link Jacobians but 2 link tensors"):
        assemble(jac[:1], [sp.eye(3), sp.eye(3)])
    omega = assemble(jac, [sp.diag(0, 1, 0), sp.zeros(3)])  # no longitudinal drag anywhere
    with pytest.raises(ValueError, match="singular at every shape: no local connection"):
        connection_and_metric(omega, [phi], [])


def test_the_closed_form_is_read_only():
    import dataclasses

    phi = sp.symbols("phi1", real=True)
    jac = kin.chain_jacobians((1, 1), [phi], 0)
    form = connection_and_metric(assemble(jac, [sp.diag(1, 2, 1), sp.diag(1, 3, 1)]), [phi], [])
    with pytest.raises(dataclasses.FrozenInstanceError):
        form.denominator = sp.Integer(1)
