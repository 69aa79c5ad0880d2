"""Per-link fluid tensors: body-frame force (low Re) or inertia (high Re) per unit link twist.

Each tensor T maps a link's body velocity ξ_i = (longitudinal, lateral, rotational) to a
generalised force (low Re: drag force/moment, F_i = T ξ_i) or is the link's effective
inertia (high Re: KE_i = ½ ξ_iᵀ T ξ_i). All are diagonal in the link's own frame.
"""

import sympy as sp


def rft_drag(half_length, k, drag_ratio) -> sp.Matrix:
    """Resistive-force-theory drag of a slender link of length 2L (paper eqs. 3–5).

    Longitudinal drag k/2 per unit length, lateral drag r·k/2 per unit length distributed
    along the link, so T = diag(kL, r kL, (r/3) k L³).
    """
    L, r = half_length, drag_ratio
    return sp.diag(k * L, r * k * L, r * k * L**3 / 3)


def kinematic_snake_constraint(half_length, k) -> sp.Matrix:
    """The kinematic-snake limit of :func:`rft_drag`: r → ∞ with no rotational drag.

    A local connection is unchanged by scaling T, so the limit of T/r = diag(kL/r, kL, 0)
    is diag(0, kL, 0): an ideal no-side-slip constraint at each link centre.
    """
    return sp.diag(0, k * half_length, 0)


def ellipse_added_mass(a, b, rho, rotational_coefficient) -> sp.Matrix:
    """Added mass of an ellipse with semi-axes a (along the link) and b (paper eq. 15).

    diag(ρπb², ρπa², κ ρ (a² − b²)²). The paper prints κ = 1; potential flow gives κ = π/8.
    """
    return sp.diag(
        rho * sp.pi * b**2, rho * sp.pi * a**2, rotational_coefficient * rho * (a**2 - b**2) ** 2
    )


def ellipse_body_inertia(a, b, body_density) -> sp.Matrix:
    """Inertia of a uniform elliptical lamina: m = ρ_b π a b, I = m (a² + b²)/4."""
    m = body_density * sp.pi * a * b
    return sp.diag(m, m, m * (a**2 + b**2) / 4)
