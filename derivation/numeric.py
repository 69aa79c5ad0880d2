"""Vectorised numpy evaluation of a derivation with its parameters substituted.

The generated numpy code evaluates the closed-form pieces — denominator D, connection numerators
N_A, metric numerators N_M and their exact symbolic α-derivatives — in one CSE'd function, and
assembles A = N_A/D, ∂A = (∂N_A − A ∂D)/D (likewise M, ∂M). Arrays broadcast: shapes
``(...)`` in give ``(..., 3, 2)`` for A, ``(..., 2, 3, 2)`` for ∂A (axis −3 is ∂/∂α1, ∂/∂α2),
``(..., 2, 2)`` for M and ``(..., 2, 2, 2)`` for ∂M. Angles in radians.
"""

from dataclasses import dataclass

import numpy as np
import sympy as sp


@dataclass(frozen=True)
class Geometry:
    """A, ∂A/∂α, M, ∂M/∂α at a set of shapes (see module docstring for array layouts)."""

    A: np.ndarray
    dA: np.ndarray
    M: np.ndarray
    dM: np.ndarray


def closed_form_pieces(derivation, values: dict) -> list[sp.Expr]:
    """[D, N_A (row-major), N_M, then ∂/∂α1 of all, then ∂/∂α2 of all], parameters substituted."""
    return [sp.expand(e.xreplace(values)) for e in derivation.closed_form.pieces()]


def _as_shapes(alpha1, alpha2) -> tuple[np.ndarray, np.ndarray]:
    a1, a2 = np.broadcast_arrays(np.asarray(alpha1, dtype=float), np.asarray(alpha2, dtype=float))
    if not (np.all(np.isfinite(a1)) and np.all(np.isfinite(a2))):
        raise ValueError("shape angles alpha1, alpha2 must be finite (got NaN or inf)")
    return a1, a2


class NumericSwimmer:
    """Numeric A(r), M(r) and their derivatives for fixed parameter values."""

    def __init__(self, derivation, values: dict):
        free = set().union(*(sp.sympify(v).free_symbols for v in values.values()))
        if free:
            raise ValueError(
                f"parameter values must be numbers, got symbols {sorted(map(str, free))}"
            )
        self.derivation = derivation
        self.values = values
        pieces = closed_form_pieces(derivation, values)
        missing = set().union(*(p.free_symbols for p in pieces)) - set(derivation.shape)
        if missing:
            raise ValueError(
                f"unsubstituted symbols {sorted(map(str, missing))} in {derivation.regime}"
            )
        self._n = len(pieces) // 3
        self._f = sp.lambdify(derivation.shape, pieces, modules="numpy", cse=True)
        poses = [e.xreplace(values) for p in derivation.link_poses for e in p]
        self._poses = sp.lambdify(derivation.shape, poses, modules="numpy")

    def _pieces(self, alpha1, alpha2) -> np.ndarray:
        a1, a2 = _as_shapes(alpha1, alpha2)
        return np.stack([np.broadcast_to(v, a1.shape) for v in self._f(a1, a2)], axis=-1)

    def connection(self, alpha1, alpha2) -> np.ndarray:
        """A(r), shape (..., 3, 2); ξ = −A ṙ."""
        p = self._pieces(alpha1, alpha2)
        return p[..., 1:7].reshape(*p.shape[:-1], 3, 2) / p[..., :1, None]

    def metric(self, alpha1, alpha2) -> np.ndarray:
        """M(r), shape (..., 2, 2)."""
        p = self._pieces(alpha1, alpha2)
        return p[..., 7:11].reshape(*p.shape[:-1], 2, 2) / p[..., :1, None]

    def geometry(self, alpha1, alpha2) -> Geometry:
        """A, M and their exact α-derivatives at once (one evaluation of the generated code)."""
        p = self._pieces(alpha1, alpha2)
        n, lead = self._n, p.shape[:-1]
        d = p[..., 0][..., None, None]
        a = p[..., 1:7].reshape(*lead, 3, 2) / d
        m = p[..., 7:11].reshape(*lead, 2, 2) / d
        da, dm = [], []
        for j in (1, 2):
            q = p[..., j * n : (j + 1) * n]
            dd = q[..., 0][..., None, None]
            da.append((q[..., 1:7].reshape(*lead, 3, 2) - a * dd) / d)
            dm.append((q[..., 7:11].reshape(*lead, 2, 2) - m * dd) / d)
        return Geometry(a, np.stack(da, axis=-3), m, np.stack(dm, axis=-3))

    def link_poses(self, alpha1, alpha2) -> np.ndarray:
        """(x, y, θ) of each link centre in the middle-link frame, shape (..., 3 links, 3)."""
        a1, a2 = _as_shapes(alpha1, alpha2)
        v = [np.broadcast_to(e, a1.shape) for e in self._poses(a1, a2)]
        return np.stack(v, axis=-1).reshape(*a1.shape, 3, 3)

    def body_velocity(self, alpha1, alpha2, alpha1_dot, alpha2_dot) -> np.ndarray:
        """ξ = −A(r) ṙ, shape (..., 3): (ξx, ξy, ξθ) in the middle-link frame."""
        a = self.connection(alpha1, alpha2)
        rdot = np.stack(np.broadcast_arrays(alpha1_dot, alpha2_dot), axis=-1)
        return -np.einsum("...ij,...j->...i", a, rdot)
