"""Planar potential flow round rigid ellipses: the coupled added-mass matrix and its exact
derivatives with respect to the bodies' poses, by a spectrally accurate boundary-integral method.

Problem (see hydrodynamics/coupled.md): fluid of density ρ at rest at infinity, zero
circulation, no penetration. The Kirchhoff potential φ_jl has ∂φ/∂n = n_l (l = x, y in body
j's frame) or (r − c_j) × n (l = rotation) on body j and 0 on the others; n points out of the
body into the fluid. M_(ik)(jl) = −ρ ∮_i φ_jl ∂φ_ik/∂n ds (kinetic energy ½ VᵀMV).

Method: Green's representation of the decaying exterior solution on the boundary,
½φ − Kφ = −S ∂φ/∂n, with K the double layer (kernel ∂Φ/∂n_y, Φ = −ln|x − y|/2π) and S the
single layer. This direct form selects the solution that vanishes at infinity (the constant,
which also has zero flux, is not in the null space: K1 = −½ on each curve, so (½ − K)1 = 1),
and ½ − K is invertible for disjoint smooth bodies; the smallest singular value is reported by
:meth:`Bodies.conditioning`. Each ellipse x = a cos t, y = b sin t carries N nodes of the
trapezoidal rule in t (spectral for smooth periodic integrands):
* self interaction, exactly: on an ellipse K maps e^{inτ} to −½ qⁿ e^{−int}, q = (a−b)/(a+b),
  so the self block is the exact operator on trigonometric polynomials of degree < N/2, for
  any aspect ratio; S f on the body itself follows from the isolated ellipse's exact boundary
  potentials, φ_x = −b cos t, φ_y = −a sin t, φ_θ = −(a² − b²) sin 2t / 4: S f = −(½ − K)φ_iso;
* other bodies: smooth kernels, trapezoidal rule. Their error falls like e^{−N δ}, δ set by
  how close the neighbours come (see :func:`resolution`).
Every body moves rigidly, so the self blocks never change with the shape; derivatives of the
cross blocks with respect to the shape follow from the bodies' point velocities, and
∂Φ = (½ − K)⁻¹ (∂RHS + ∂K Φ) reuses the factorisation.
"""

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import scipy.linalg as sla

TWO_PI = 2 * np.pi


@dataclass(frozen=True)
class Ellipse:
    """One ellipse's quadrature in its own frame: semi-axes a (along x) ≥ b, N nodes."""

    a: float
    b: float
    nodes: int

    def __post_init__(self):
        if not (0 < self.b <= self.a and np.isfinite(self.a)):
            raise ValueError(
                f"ellipse semi-axes must satisfy 0 < b ≤ a, got a={self.a}, b={self.b}"
            )
        if int(self.nodes) != self.nodes or self.nodes < 8 or self.nodes % 2:
            raise ValueError(f"nodes per ellipse must be an even integer ≥ 8, got {self.nodes!r}")

    @cached_property
    def t(self) -> np.ndarray:
        return TWO_PI * np.arange(self.nodes) / self.nodes

    @cached_property
    def points(self) -> np.ndarray:
        """(N, 2) node positions."""
        return np.stack([self.a * np.cos(self.t), self.b * np.sin(self.t)], axis=-1)

    @cached_property
    def normal_speed(self) -> np.ndarray:
        """(N, 2): outward normal × |dx/dt| = (b cos t, a sin t)."""
        return np.stack([self.b * np.cos(self.t), self.a * np.sin(self.t)], axis=-1)

    @cached_property
    def data(self) -> np.ndarray:
        """(N, 3): Neumann data × |dx/dt| for the modes x, y, rotation: n_x, n_y, x n_y − y n_x."""
        (x, y), (nx, ny) = self.points.T, self.normal_speed.T
        return np.stack([nx, ny, x * ny - y * nx], axis=-1)

    @cached_property
    def isolated_potential(self) -> np.ndarray:
        """(N, 3): the isolated ellipse's exact boundary potentials for the three modes."""
        a, b, t = self.a, self.b, self.t
        return np.stack(
            [-b * np.cos(t), -a * np.sin(t), -(a * a - b * b) * np.sin(2 * t) / 4], axis=-1
        )

    @cached_property
    def self_double_layer(self) -> np.ndarray:
        """(N, N): the exact double-layer self operator on trigonometric polynomials."""
        n = self.nodes
        q = (self.a - self.b) / (self.a + self.b)
        m = np.arange(n // 2 + 1)
        weight = q**m * np.where((m == 0) | (m == n // 2), 1.0, 2.0)
        kernel = -np.cos(np.outer(self.t, m)) @ weight / (2 * n)  # of t_a + t_b only
        index = np.arange(n)
        return kernel[(index[:, None] + index[None, :]) % n]

    @cached_property
    def isolated_added_mass(self) -> np.ndarray:
        """diag(πb², πa², π(a² − b²)²/8) per unit density, from the quadrature (exact)."""
        return -(TWO_PI / self.nodes) * self.data.T @ self.isolated_potential


def _rotation(theta: np.ndarray) -> np.ndarray:
    c, s = np.cos(theta), np.sin(theta)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)


@dataclass(frozen=True)
class Solution:
    """Added mass per unit density (3n×3n: body i's modes x, y, rotation at rows 3i…3i+2, each
    in its own frame) and its derivatives with respect to the shape variables (S×3n×3n)."""

    added_mass: np.ndarray
    derivative: np.ndarray


class Bodies:
    """``count`` identical ellipses in the plane (see the module docstring)."""

    def __init__(self, ellipse: Ellipse, count: int):
        self.ellipse, self.count = ellipse, count
        N = ellipse.nodes
        self._rows = [slice(i * N, (i + 1) * N) for i in range(count)]
        block = 0.5 * np.eye(N) - ellipse.self_double_layer
        # the shape-independent parts: self blocks of the system and of the right-hand side
        # (−S f = (½ − K) φ_iso on a body), and the Neumann data of every mode
        self._system = np.zeros((count * N, count * N))
        self._rhs = np.zeros((count * N, 3 * count))
        self._data = np.zeros((count * N, 3 * count))
        for i, rows in enumerate(self._rows):
            self._system[rows, rows] = block
            self._rhs[rows, 3 * i : 3 * i + 3] = block @ ellipse.isolated_potential
            self._data[rows, 3 * i : 3 * i + 3] = ellipse.data

    def solve(self, poses: np.ndarray, velocities: np.ndarray) -> Solution:
        """Added mass at body poses (n, 3) (x, y, θ in a common frame) and its derivatives.

        ``velocities`` (S, n, 3): each body's twist (vx, vy, ω) in its own frame per unit rate
        of each shape variable (the link Jacobians' shape columns).
        """
        e, n, N = self.ellipse, self.count, self.ellipse.nodes
        h = TWO_PI / N
        c_k, c_s = h / TWO_PI, -h / (2 * TWO_PI)  # double layer (d·ν)/r², single layer ln r²
        rot = _rotation(np.asarray(poses, float)[:, 2])  # (n, 2, 2)
        x = poses[:, None, :2] + np.einsum("nij,kj->nki", rot, e.points)  # (n, N, 2)
        nu = np.einsum("nij,kj->nki", rot, e.normal_speed)
        vel = np.asarray(velocities, float)
        perp = np.stack([-e.points[:, 1], e.points[:, 0]], -1)
        xdot = np.einsum("nij,snkj->snki", rot, vel[..., None, :2] + vel[..., None, 2:3] * perp)
        nudot = vel[..., None, 2:3] * np.stack([-nu[..., 1], nu[..., 0]], -1)[None]
        moving = np.any(vel != 0, axis=-1)  # (S, n)

        # the double layer between bodies i and j, and its rate, from d = x_a − y_b (a on i, b on
        # j) in both directions: on j (spec "abk,bk->ab") it is k_ij; on i ("abk,ak->ab") it is
        # −k_jiᵀ, since x_j − x_i = −d
        def double_layer(spec, d, r2, nu):
            return c_k * np.einsum(spec, d, nu) / r2

        def double_layer_rate(spec, d, dd, r2, rate, nu, nudot, k):
            return c_k * (np.einsum(spec, dd, nu) + np.einsum(spec, d, nudot)) / r2 - k * rate

        on_j, on_i = "abk,bk->ab", "abk,ak->ab"
        rows, dim = self._rows, 3 * n
        system, rhs = self._system.copy(), self._rhs.copy()
        pairs = {}
        for i in range(n):
            for j in range(i + 1, n):
                d = x[i][:, None] - x[j][None]  # x_a − y_b, a on body i, b on body j
                r2 = np.einsum("abk,abk->ab", d, d)
                s = c_s * np.log(r2)
                k_ij, k_ji = double_layer(on_j, d, r2, nu[j]), -double_layer(on_i, d, r2, nu[i]).T
                system[rows[i], rows[j]] = -k_ij
                system[rows[j], rows[i]] = -k_ji
                rhs[rows[i], 3 * j : 3 * j + 3] = -s @ e.data
                rhs[rows[j], 3 * i : 3 * i + 3] = -s.T @ e.data
                pairs[i, j] = (d, r2, k_ij, k_ji)
        lu = sla.lu_factor(system, check_finite=False)
        phi = sla.lu_solve(lu, rhs, check_finite=False)
        adjoint = sla.lu_solve(lu, h * self._data, trans=1, check_finite=False)
        mass = -adjoint.T @ rhs
        # ∂M = −Ψᵀ (∂RHS + ∂K Φ), Ψ = (½ − K)⁻ᵀ h f: only pairs with a moving body contribute
        deriv = np.zeros((len(vel), dim, dim))
        for m in range(len(vel)):
            for (i, j), (d, r2, k_ij, k_ji) in pairs.items():
                if not (moving[m, i] or moving[m, j]):
                    continue
                dd = xdot[m, i][:, None] - xdot[m, j][None]
                rate = 2 * np.einsum("abk,abk->ab", d, dd) / r2  # ∂r²/r²
                dk_ij = double_layer_rate(on_j, d, dd, r2, rate, nu[j], nudot[m, j], k_ij)
                dk_ji = -double_layer_rate(on_i, d, dd, r2, rate, nu[i], nudot[m, i], -k_ji.T).T
                ds = c_s * rate
                psi_i, psi_j = adjoint[rows[i]], adjoint[rows[j]]
                deriv[m, :, 3 * j : 3 * j + 3] += psi_i.T @ (ds @ e.data)
                deriv[m, :, 3 * i : 3 * i + 3] += psi_j.T @ (ds.T @ e.data)
                deriv[m] -= psi_i.T @ (dk_ij @ phi[rows[j]])
                deriv[m] -= psi_j.T @ (dk_ji @ phi[rows[i]])
        return Solution(mass, deriv)


def clearance(ellipse: Ellipse, pose_i: np.ndarray, pose_j: np.ndarray) -> np.ndarray:
    """Smallest distance between two ellipses at poses (..., 3); negative if they overlap
    (then minus the depth of the deepest sampled point of one inside the other, roughly).

    Best pair of a 64×64 sampling, refined by Newton's method on |x_i(t) − x_j(s)|² (to
    rounding for separated bodies, which are convex)."""
    pose_i, pose_j = np.broadcast_arrays(np.asarray(pose_i, float), np.asarray(pose_j, float))
    lead = pose_i.shape[:-1]
    pi_, pj = pose_i.reshape(-1, 3), pose_j.reshape(-1, 3)
    a, b = ellipse.a, ellipse.b
    t0 = TWO_PI * np.arange(64) / 64

    def curve(pose, t):
        c, s = np.cos(pose[:, 2:3]), np.sin(pose[:, 2:3])
        px, py = a * np.cos(t), b * np.sin(t)
        dx, dy = -a * np.sin(t), b * np.cos(t)
        pos = np.stack([pose[:, :1] + c * px - s * py, pose[:, 1:2] + s * px + c * py], -1)
        der = np.stack([c * dx - s * dy, s * dx + c * dy], -1)
        return pos, der, -(pos - pose[:, None, :2])  # second derivative: −(x − centre)

    xi, _, _ = curve(pi_, t0[None])
    xj, _, _ = curve(pj, t0[None])
    ni, nj = np.einsum("bki,bki->bk", xi, xi), np.einsum("bki,bki->bk", xj, xj)
    d2 = ni[:, :, None] + nj[:, None, :] - 2 * np.matmul(xi, np.swapaxes(xj, 1, 2))
    best = d2.reshape(len(pi_), -1).argmin(-1)
    t, s = t0[best // 64], t0[best % 64]
    for _ in range(20):
        x1, d1, s1 = (v[:, 0] for v in curve(pi_, t[:, None]))
        x2, d2_, s2 = (v[:, 0] for v in curve(pj, s[:, None]))
        r = x1 - x2
        g = np.stack([np.sum(r * d1, -1), -np.sum(r * d2_, -1)], -1)
        h11 = np.sum(d1 * d1, -1) + np.sum(r * s1, -1)
        h22 = np.sum(d2_ * d2_, -1) - np.sum(r * s2, -1)
        h12 = -np.sum(d1 * d2_, -1)
        det = h11 * h22 - h12**2
        ok = det > 0
        step_t = np.where(ok, (h22 * g[:, 0] - h12 * g[:, 1]) / np.where(ok, det, 1), 0)
        step_s = np.where(ok, (h11 * g[:, 1] - h12 * g[:, 0]) / np.where(ok, det, 1), 0)
        t, s = t - np.clip(step_t, -0.1, 0.1), s - np.clip(step_s, -0.1, 0.1)
        if max(np.abs(step_t).max(), np.abs(step_s).max()) < 1e-13:
            break
    x1 = curve(pi_, t[:, None])[0][:, 0]
    x2 = curve(pj, s[:, None])[0][:, 0]
    sampled = np.sqrt(np.maximum(d2.reshape(len(pi_), -1)[np.arange(len(pi_)), best], 0))
    dist = np.minimum(np.sqrt(np.sum((x1 - x2) ** 2, -1)), sampled)

    def inside(pose, pts):  # depth of sampled points inside the ellipse at pose, ≥ 0
        c, s = np.cos(pose[:, 2:3]), np.sin(pose[:, 2:3])
        rel = pts - pose[:, None, :2]
        u, v = c * rel[..., 0] + s * rel[..., 1], -s * rel[..., 0] + c * rel[..., 1]
        level = np.sqrt((u / a) ** 2 + (v / b) ** 2)
        return np.max(np.where(level < 1, (1 - level) * b, 0), axis=-1)

    depth = np.maximum(inside(pi_, xj), inside(pj, xi))
    return np.where(depth > 0, -depth, dist).reshape(lead)
