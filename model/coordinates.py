"""Optimized coordinates (paper §5): the body frame that makes BVI ≈ net displacement.

θ: the Hodge–Helmholtz split of A⃗^θ on the grid rectangle. E minimises ∫|∇E − A⃗^θ|² with
natural (Neumann) boundary conditions; β_θ = −E, zero at the origin shape, and the new field
A⃗^θ + ∇β_θ is the divergence-free, zero-normal-flux part with the same curl.
x, y: one coupled least-squares solve for the reference-point shift (E_x, E_y) minimising
∫|A⃗^x + ∇E_x − E_y A⃗^θ|² + |A⃗^y + ∇E_y + E_x A⃗^θ|²; then the frame is rotated by β_θ.
New frame = old frame · h(r), h = (E_x, E_y, β_θ) as an SE(2) element (translate, then rotate).

Discretisation: bilinear (Q1) finite elements on the grid, 2×2 Gauss quadrature with the
fields evaluated exactly at the quadrature points, sparse normal equations (scipy.sparse).
β is then carried between nodes by a bicubic spline, which also gives ∇β.
"""

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps
import scipy.sparse.linalg as spla
from scipy.interpolate import RectBivariateSpline

from . import fields as fieldmod
from . import se2
from .fields import Grid, HeightFunctions

_G = np.array([0.5 - np.sqrt(3) / 6, 0.5 + np.sqrt(3) / 6])


@dataclass(frozen=True)
class Q1Operators:
    """Sparse maps from nodal values to values / gradients at the quadrature points."""

    points: np.ndarray  # (Q, 2) quadrature points (α1, α2)
    weights: np.ndarray  # (Q,)
    value: sps.csr_matrix  # (Q, N)
    d1: sps.csr_matrix  # ∂/∂α1
    d2: sps.csr_matrix  # ∂/∂α2


def q1_operators(grid: Grid) -> Q1Operators:
    """Assemble Q1 interpolation and gradient operators; nodes are numbered i2 * n + i1."""
    n, x = int(grid.points), grid.axis
    h = x[1] - x[0]
    e1, e2 = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="xy")
    e1, e2 = e1.ravel(), e2.ravel()
    rows, cols, val, g1, g2, pts = [], [], [], [], [], []
    q = 0
    for v in _G:
        for u in _G:
            qi = q + np.arange(e1.size) * 4
            # corners (du, dv): shape function and its gradient at (u, v)
            for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                fu, fv = (u if du else 1 - u), (v if dv else 1 - v)
                rows.append(qi)
                cols.append((e2 + dv) * n + e1 + du)
                val.append(np.full(e1.size, fu * fv))
                g1.append(np.full(e1.size, (1 if du else -1) * fv / h))
                g2.append(np.full(e1.size, (1 if dv else -1) * fu / h))
            pts.append(np.stack([x[e1] + u * h, x[e2] + v * h], axis=-1))
            q += 1
    points = np.stack(pts, axis=1).reshape(-1, 2)  # index = element * 4 + Gauss point
    r, c = np.concatenate(rows), np.concatenate(cols)
    shape = (4 * e1.size, n * n)

    def mat(data):
        return sps.csr_matrix((np.concatenate(data), (r, c)), shape=shape)

    return Q1Operators(points, np.full(shape[0], h * h / 4), mat(val), mat(g1), mat(g2))


def _solve(blocks: sps.spmatrix, rhs: np.ndarray, weights: np.ndarray, pin: int | None = None):
    """Weighted least squares min ‖√w (B u − rhs)‖² via sparse normal equations."""
    w = sps.diags(weights)
    normal = (blocks.T @ w @ blocks).tocsc()
    b = blocks.T @ (weights * rhs)
    if pin is None:
        return spla.spsolve(normal, b)
    keep = np.delete(np.arange(normal.shape[0]), pin)
    u = np.zeros(normal.shape[0])
    u[keep] = spla.spsolve(normal[keep][:, keep], b[keep])
    return u


@dataclass(frozen=True)
class OptimizedCoordinates:
    """β = (β_x, β_y, β_θ) on the grid nodes, arrays (points, points) indexed [i2, i1]."""

    grid: Grid
    beta_x: np.ndarray
    beta_y: np.ndarray
    beta_theta: np.ndarray

    def _splines(self):
        if not hasattr(self, "_cache"):
            x = self.grid.axis
            s = [
                RectBivariateSpline(x, x, b.T, kx=3, ky=3)
                for b in (self.beta_x, self.beta_y, self.beta_theta)
            ]
            object.__setattr__(self, "_cache", s)
        return self._cache

    def frame(self, alpha1, alpha2) -> tuple[np.ndarray, np.ndarray]:
        """h(r) (..., 3) and ∂h/∂α (..., 2, 3) from the bicubic interpolant of β."""
        a1, a2 = np.broadcast_arrays(np.asarray(alpha1, float), np.asarray(alpha2, float))
        w = self.grid.half_width * (1 + 1e-12)
        if np.any(np.abs(a1) > w) or np.any(np.abs(a2) > w):
            raise ValueError(
                f"shape outside the optimized-coordinate grid ±{self.grid.half_width:g} rad"
            )
        s = self._splines()
        h = np.stack([f.ev(a1, a2) for f in s], axis=-1)
        dh = np.stack(
            [np.stack([f.ev(a1, a2, dx=1), f.ev(a1, a2, dy=1)], axis=-1) for f in s], axis=-1
        )
        return h, dh

    def body_velocity(self, numeric):
        """ξ' = Ad_{h⁻¹} ξ + (h⁻¹ ḣ)^∨: the body velocity of the optimized frame."""

        def xi(r, rdot):
            base = numeric.body_velocity(r[..., 0], r[..., 1], rdot[..., 0], rdot[..., 1])
            h, dh = self.frame(r[..., 0], r[..., 1])
            hdot = np.einsum("...j,...jk->...k", rdot, dh)
            return se2.adjoint(se2.inverse(h), base) + _rotate_twist(-h[..., 2], hdot)

        return xi

    def height_functions(self, numeric, alpha1, alpha2) -> HeightFunctions:
        """Fields, curl and total height function in the optimized coordinates.

        A⃗'_j = Ad_{h⁻¹} A⃗_j + (h⁻¹ ∂_j h)^∨; the total curvature is gauge covariant,
        DA' = Ad_{h⁻¹} DA (exact), and curl' = DA' − [A⃗'_1, A⃗'_2].
        """
        orig = fieldmod.original(numeric, alpha1, alpha2)
        h, dh = self.frame(alpha1, alpha2)
        hinv = se2.inverse(h)
        cols = [
            se2.adjoint(hinv, orig.fields[..., :, j]) + _rotate_twist(-h[..., 2], dh[..., j, :])
            for j in (0, 1)
        ]
        total = se2.adjoint(hinv, orig.total)
        curl = total - se2.bracket(cols[0], cols[1])
        return HeightFunctions(np.stack(cols, axis=-1), curl, total)


def _rotate_twist(angle, twist):
    """(R(angle) v, ω): h⁻¹ ḣ for h = (p, β) is (R(−β) ṗ, β̇)."""
    c, s = np.cos(angle), np.sin(angle)
    v = twist
    return np.stack(
        [c * v[..., 0] - s * v[..., 1], s * v[..., 0] + c * v[..., 1], v[..., 2]], axis=-1
    )


def optimize(numeric, grid: Grid) -> OptimizedCoordinates:
    """Solve for β on ``grid`` (see module docstring)."""
    ops = q1_operators(grid)
    f = fieldmod.original(numeric, ops.points[:, 0], ops.points[:, 1]).fields  # (Q, 3, 2)
    n_nodes = int(grid.points) ** 2
    grad = sps.vstack([ops.d1, ops.d2]).tocsr()
    w2 = np.concatenate([ops.weights, ops.weights])

    # θ: min ‖∇E − A⃗^θ‖², E defined up to a constant (pinned, then re-zeroed at the origin)
    e = _solve(grad, np.concatenate([f[:, 2, 0], f[:, 2, 1]]), w2, pin=0)
    # x, y: residual [A⃗^x + ∇E_x − E_y A⃗^θ ; A⃗^y + ∇E_y + E_x A⃗^θ] = B u + c
    wt1 = sps.diags(f[:, 2, 0]) @ ops.value
    wt2 = sps.diags(f[:, 2, 1]) @ ops.value
    blocks = sps.bmat([[ops.d1, -wt1], [ops.d2, -wt2], [wt1, ops.d1], [wt2, ops.d2]]).tocsr()
    c = np.concatenate([f[:, 0, 0], f[:, 0, 1], f[:, 1, 0], f[:, 1, 1]])
    u = _solve(blocks, -c, np.concatenate([w2, w2]))
    n = int(grid.points)
    shape = (n, n)
    beta_theta = -e.reshape(shape)
    provisional = OptimizedCoordinates(
        grid, u[:n_nodes].reshape(shape), u[n_nodes:].reshape(shape), beta_theta
    )
    zero = provisional.frame(0.0, 0.0)[0][2]
    return OptimizedCoordinates(grid, provisional.beta_x, provisional.beta_y, beta_theta - zero)
