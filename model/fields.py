"""Connection vector fields and height functions on the shape space.

Fields are the rows of −A (paper eq. 17): ``fields[..., k, j]`` is component j (α1, α2) of
A⃗^k, k ∈ (x, y, θ). Height functions are their curls, exact from ∂A:
curl A⃗^k = ∂₁A⃗^k₂ − ∂₂A⃗^k₁, and the total (Lie bracket) height function is
DA = curl A⃗ + [A⃗₁, A⃗₂] with A⃗_j = fields[..., :, j] ∈ se(2). A clockwise loop around a
region of negative height gives positive displacement.
"""

from dataclasses import dataclass

import numpy as np

from . import se2


@dataclass(frozen=True)
class Grid:
    """Square grid of shapes: ``points`` nodes per axis on [−half_width, half_width]² (rad)."""

    points: int
    half_width: float = np.pi

    def __post_init__(self):
        if int(self.points) != self.points or self.points < 3:
            raise ValueError(f"grid points per axis must be an integer ≥ 3, got {self.points!r}")
        if not (np.isfinite(self.half_width) and self.half_width > 0):
            raise ValueError(
                f"grid half_width must be a positive number of radians, got {self.half_width!r}"
            )

    @property
    def axis(self) -> np.ndarray:
        return np.linspace(-self.half_width, self.half_width, int(self.points))

    def mesh(self) -> tuple[np.ndarray, np.ndarray]:
        """(α1, α2) arrays of shape (points, points), indexed [i2, i1] (α2 rows, α1 columns)."""
        return np.meshgrid(self.axis, self.axis, indexing="xy")


@dataclass(frozen=True)
class HeightFunctions:
    fields: np.ndarray  # (..., 3, 2)
    curl: np.ndarray  # (..., 3)
    total: np.ndarray  # (..., 3)


def original(numeric, alpha1, alpha2) -> HeightFunctions:
    """Fields, curl and total height function in the original (middle-link) coordinates."""
    g = numeric.geometry(alpha1, alpha2)
    fields = -g.A
    curl = -(g.dA[..., 0, :, 1] - g.dA[..., 1, :, 0])
    return HeightFunctions(fields, curl, curl + se2.bracket(fields[..., :, 0], fields[..., :, 1]))
