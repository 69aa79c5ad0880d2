"""Net displacement over a stroke: ġ = g ξ̂ on SE(2), integrated exactly in the group.

ξ(t) depends only on the stroke, not on g, so a Magnus integrator applies: on each interval
of length h with Gauss–Legendre nodes X₁ = ξ(t₁), X₂ = ξ(t₂) the step is
exp(h/2 (X₁ + X₂) + √3/12 h² [X₁, X₂]) (fourth order; exact exponential), and the steps are
multiplied in one vectorised SE(2) product. The number of intervals doubles until two
successive results differ by less than the tolerance. Smooth pieces of the stroke (its
``breaks``) are integrated separately, so polygon corners cost no accuracy.
The body-velocity integral BVI = ∫ξ dt uses the same nodes.
"""

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from . import se2

_GAUSS = np.array([0.5 - np.sqrt(3) / 6, 0.5 + np.sqrt(3) / 6])

BodyVelocity = Callable[[np.ndarray, np.ndarray], np.ndarray]  # (r (N,2), ṙ (N,2)) → ξ (N,3)


@dataclass(frozen=True)
class GaitResult:
    """Δg = g(0)⁻¹ g(1) as (x, y, θ) in the start frame, BVI = ∫ξ dt, and the accuracy reached."""

    displacement: np.ndarray
    bvi: np.ndarray
    intervals: int
    error: float


def _magnus(xi_of_t: Callable[[np.ndarray], np.ndarray], breaks: np.ndarray, per_piece: int):
    edges = np.concatenate(
        [
            np.linspace(a, b, per_piece + 1)[:-1]
            for a, b in zip(breaks[:-1], breaks[1:], strict=True)
        ]
        + [breaks[-1:]]
    )
    h = np.diff(edges)
    nodes = edges[:-1, None] + h[:, None] * _GAUSS
    xi = xi_of_t(nodes.reshape(-1)).reshape(len(h), 2, 3)
    x1, x2 = xi[:, 0], xi[:, 1]
    omega = (h[:, None] / 2) * (x1 + x2) + (np.sqrt(3) / 12) * h[:, None] ** 2 * se2.bracket(x1, x2)
    return se2.product(se2.exp(omega)), np.sum((h[:, None] / 2) * (x1 + x2), axis=0)


def integrate(
    body_velocity: BodyVelocity,
    stroke,
    tol: float = 1e-10,
    start_intervals: int = 32,
    max_intervals: int = 1 << 15,
) -> GaitResult:
    """Integrate one period of ``stroke`` with body velocity ξ = body_velocity(r, ṙ).

    Passes of ``start_intervals``, twice that, … intervals per smooth piece, none of more than
    ``max_intervals``. Raises if the tolerance is not met by then, or if ξ is not finite along
    the stroke (e.g. a singular shape).
    """
    if not (np.isfinite(tol) and tol > 0):
        raise ValueError(f"tolerance must be a positive number, got {tol!r}")
    if not (isinstance(start_intervals, int) and 1 <= start_intervals <= max_intervals // 2):
        raise ValueError(
            f"start_intervals must be an integer from 1 to max_intervals / 2, got "
            f"{start_intervals!r} with max_intervals = {max_intervals!r}"
        )
    breaks = np.asarray(stroke.breaks, dtype=float)

    def xi_of_t(t):
        xi = np.asarray(body_velocity(stroke.position(t), stroke.velocity(t)), dtype=float)
        if not np.all(np.isfinite(xi)):
            raise ValueError("body velocity is not finite along the stroke (singular shape?)")
        return xi

    n = start_intervals
    g, bvi = _magnus(xi_of_t, breaks, n)
    while 2 * n <= max_intervals:
        g2, bvi2 = _magnus(xi_of_t, breaks, 2 * n)
        err = float(np.max(np.abs(np.concatenate([g2 - g, bvi2 - bvi]))))  # NaN propagates
        n *= 2
        if err < tol:
            return GaitResult(g2, bvi2, n * (len(breaks) - 1), err)
        g, bvi = g2, bvi2
    raise RuntimeError(
        f"gait integration did not reach tolerance {tol:g} with {n} intervals per piece "
        f"(max_intervals {max_intervals}; last change {err:.3g})"
    )


def original_frame(numeric) -> BodyVelocity:
    """ξ = −A(r) ṙ for a :class:`swimgeom.derivation.numeric.NumericSwimmer`."""

    def xi(r, rdot):
        return numeric.body_velocity(r[..., 0], r[..., 1], rdot[..., 0], rdot[..., 1])

    return xi
