"""The one generic path: per-link tensors → Σ JᵢᵀTᵢJᵢ → local connection and shape metric.

With Ω = Σ Jᵢᵀ Tᵢ Jᵢ (a symmetric (3+n)×(3+n) matrix, blocks Ω₁₁ 3×3, Ω₁₂ 3×n, Ω₂₂ n×n):

* low Re, Tᵢ = drag: the net body force is the first block row of Ω [ξ; ṙ] (force maps are the
  transposes of the velocity Jacobians), so F = 0 gives ξ = −Ω₁₁⁻¹Ω₁₂ ṙ (paper eqs. 10–12);
* high Re, Tᵢ = link + added inertia: Ω is the mass matrix 𝕄 of eq. 14, 𝕀 = Ω₁₁ and 𝕀A = Ω₁₂.

Either way A = Ω₁₁⁻¹ Ω₁₂ and ξ = −A ṙ. The reduced shape metric is M = PᵀΩP with P = [−A; I],
i.e. the Schur complement Ω₂₂ − Ω₂₁ A (dissipated power at low Re, twice the kinetic energy at
high Re, for ṙᵀ M ṙ).

Both are returned as polynomial numerators over one shared denominator D = det Ω₁₁ (after
cancellation), exact polynomials in sin/cos of the joint angles.
"""

from collections.abc import Sequence
from dataclasses import dataclass

import sympy as sp

from .trigpoly import TrigRing, cancel_common_factor


def assemble(jacobians: Sequence[sp.Matrix], tensors: Sequence[sp.Matrix]) -> sp.Matrix:
    """Ω = Σ Jᵢᵀ Tᵢ Jᵢ."""
    if len(jacobians) != len(tensors):
        raise ValueError(f"{len(jacobians)} link Jacobians but {len(tensors)} link tensors")
    n = jacobians[0].cols
    return sum((j.T * t * j for j, t in zip(jacobians, tensors, strict=True)), sp.zeros(n, n))


@dataclass(frozen=True)
class ClosedForm:
    """A = N_A / D and M = N_M / D with one shared denominator, plus exact α-derivatives.

    ``d_alpha[j]`` holds (∂D, ∂N_A, ∂N_M) with respect to α_(j+1). All entries are polynomials
    in sin/cos of the joint angles, collected by trigonometric monomial.
    """

    denominator: sp.Expr
    connection: sp.Matrix  # N_A, 3×n
    metric: sp.Matrix  # N_M, n×n
    d_alpha: tuple[tuple[sp.Expr, sp.Matrix, sp.Matrix], ...]

    def pieces(self) -> list[sp.Expr]:
        """Flat list [D, N_A, N_M, then the same for ∂/∂α1, ∂/∂α2, …] (row-major)."""
        out = [self.denominator, *self.connection, *self.metric]
        for d, na, nm in self.d_alpha:
            out += [d, *na, *nm]
        return out


def _cofactors3(m: list[list[sp.Poly]]) -> list[list[sp.Poly]]:
    """Cofactor matrix C of a 3×3 matrix of polynomials (adj = Cᵀ, det = Σ m₀ⱼ C₀ⱼ)."""

    def minor(i: int, j: int) -> sp.Poly:
        r = [k for k in range(3) if k != i]
        c = [k for k in range(3) if k != j]
        return m[r[0]][c[0]] * m[r[1]][c[1]] - m[r[0]][c[1]] * m[r[1]][c[0]]

    return [[minor(i, j) if (i + j) % 2 == 0 else -minor(i, j) for j in range(3)] for i in range(3)]


def connection_and_metric(
    omega: sp.Matrix, angles: Sequence[sp.Symbol], params: Sequence[sp.Symbol]
) -> ClosedForm:
    """A = adj(Ω₁₁) Ω₁₂ / det Ω₁₁ and M = Ω₂₂ − Ω₂₁ A, reduced and cancelled exactly."""
    ring = TrigRing(angles, params)
    n = omega.cols - 3
    zero = ring.poly(0)
    p = [[ring.poly(omega[i, j]) for j in range(omega.cols)] for i in range(omega.rows)]
    cof = _cofactors3([row[:3] for row in p[:3]])
    det = ring.reduce(sum((p[0][j] * cof[0][j] for j in range(3)), zero))
    if det.is_zero:
        raise ValueError("the locked tensor Ω₁₁ is singular at every shape: no local connection")
    adj_o12 = [
        ring.reduce(sum((cof[k][i] * p[k][3 + j] for k in range(3)), zero))
        for i in range(3)
        for j in range(n)
    ]
    a_num, den = cancel_common_factor(adj_o12, det)
    m_num = [
        ring.reduce(
            p[3 + i][3 + j] * den - sum((p[3 + i][k] * a_num[k * n + j] for k in range(3)), zero)
        )
        for i in range(n)
        for j in range(n)
    ]

    def form(d, na, nm):
        return (
            ring.expr(d),
            sp.Matrix(3, n, [ring.expr(e) for e in na]),
            sp.Matrix(n, n, [ring.expr(e) for e in nm]),
        )

    derivs = tuple(
        form(
            ring.d_dangle(den, j),
            [ring.d_dangle(e, j) for e in a_num],
            [ring.d_dangle(e, j) for e in m_num],
        )
        for j in range(n)
    )
    return ClosedForm(*form(den, a_num, m_num), derivs)
