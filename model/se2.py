"""SE(2) as plain functions on arrays.

Conventions: an element is (x, y, θ) (translation first, radians), the *active* (alibi) pose of
a frame in the world; a twist is (vx, vy, ω). Composition g·h applies h in g's frame (right
action), so ġ = g ξ̂ for a body velocity ξ. All functions broadcast over leading axes:
arrays of shape (..., 3).
"""

import numpy as np


def _split(g):
    g = np.asarray(g, dtype=float)
    return g[..., 0], g[..., 1], g[..., 2]


def compose(g, h) -> np.ndarray:
    """g · h."""
    x, y, t = _split(g)
    u, v, s = _split(h)
    c, sn = np.cos(t), np.sin(t)
    return np.stack([x + c * u - sn * v, y + sn * u + c * v, t + s], axis=-1)


def inverse(g) -> np.ndarray:
    """g⁻¹."""
    x, y, t = _split(g)
    c, s = np.cos(t), np.sin(t)
    return np.stack([-c * x - s * y, s * x - c * y, -t], axis=-1)


def exp(xi) -> np.ndarray:
    """Group exponential of a twist, accurate to rounding for every ω."""
    vx, vy, w = _split(xi)
    tiny = np.abs(w) < 1e-8  # there sin ω / ω = 1 and (1 − cos ω)/ω = ω/2 to rounding
    ws = np.where(tiny, 1.0, w)
    a = np.where(tiny, 1.0, np.sin(ws) / ws)
    b = np.where(tiny, w / 2, 2 * np.sin(ws / 2) ** 2 / ws)  # (1 − cos ω)/ω, no cancellation
    return np.stack([a * vx - b * vy, b * vx + a * vy, w], axis=-1)


def log(g) -> np.ndarray:
    """Inverse of :func:`exp` for |θ| < π, accurate to rounding."""
    x, y, t = _split(g)
    tiny = np.abs(t) < 1e-8  # there (θ/2) cot(θ/2) = 1 to rounding
    ts = np.where(tiny, 1.0, t)
    half = np.where(tiny, 1.0, (ts / 2) / np.tan(ts / 2))  # (θ/2) cot(θ/2)
    return np.stack([half * x + t / 2 * y, -t / 2 * x + half * y, t], axis=-1)


def adjoint(g, xi) -> np.ndarray:
    """Ad_g ξ: the twist ξ (in h's frame) expressed in the frame g·h, i.e. (g ξ̂ g⁻¹)^∨."""
    x, y, t = _split(g)
    vx, vy, w = _split(xi)
    c, s = np.cos(t), np.sin(t)
    return np.stack([c * vx - s * vy + w * y, s * vx + c * vy - w * x, w], axis=-1)


def bracket(xi, eta) -> np.ndarray:
    """Lie bracket [ξ, η] = (ξ̂η̂ − η̂ξ̂)^∨ of se(2): (−ω_ξ η_y + ω_η ξ_y, ω_ξ η_x − ω_η ξ_x, 0)."""
    ax, ay, aw = _split(xi)
    bx, by, bw = _split(eta)
    zero = np.zeros(np.broadcast_shapes(aw.shape, bw.shape))
    return np.stack([-aw * by + bw * ay, aw * bx - bw * ax, zero], axis=-1)


def product(steps) -> np.ndarray:
    """g_1 · g_2 · … · g_N for steps of shape (N, 3), vectorised (SE(2) = R² ⋊ SO(2)).

    Rotations add; the translation of step n is rotated by the sum of the angles before it.
    """
    steps = np.asarray(steps, dtype=float)
    before = np.concatenate([[0.0], np.cumsum(steps[:-1, 2])])
    c, s = np.cos(before), np.sin(before)
    x = np.sum(c * steps[:, 0] - s * steps[:, 1])
    y = np.sum(s * steps[:, 0] + c * steps[:, 1])
    return np.array([x, y, np.sum(steps[:, 2])])
