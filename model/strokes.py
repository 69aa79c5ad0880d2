"""Closed strokes r(t) = (α1(t), α2(t)) in the shape space, period 1, radians.

Every stroke provides ``position(t)``, ``velocity(t)`` (vectorised over t ∈ [0, 1]) and
``breaks``: the times between which it is smooth (corners of polygons), so integrators never
step across a kink. Orientation matters: a clockwise loop around negative height gives +x.
"""

from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import CubicSpline


def _check_points(points, what: str) -> np.ndarray:
    p = np.asarray(points, dtype=float)
    if p.shape[1:] != (2,) or len(p) < 3:
        raise ValueError(
            f"{what} needs an (N ≥ 3, 2) array of [alpha1, alpha2], got shape {p.shape}"
        )
    if not np.all(np.isfinite(p)):
        raise ValueError(f"{what} contains NaN or inf")
    return p


@dataclass(frozen=True)
class Polygon:
    """Straight edges between vertices, each edge in equal time, closed back to the first."""

    vertices: np.ndarray

    def __post_init__(self):
        object.__setattr__(self, "vertices", _check_points(self.vertices, "Polygon"))

    @property
    def breaks(self) -> np.ndarray:
        return np.linspace(0.0, 1.0, len(self.vertices) + 1)

    def _edge(self, t):
        t = np.asarray(t, dtype=float)
        n = len(self.vertices)
        k = np.minimum(np.floor(t * n).astype(int), n - 1)  # t = 1 ends the last edge
        return k, t * n - k

    def position(self, t) -> np.ndarray:
        k, u = self._edge(t)
        v = self.vertices
        w = np.roll(v, -1, axis=0)
        return v[k] + u[..., None] * (w[k] - v[k])

    def velocity(self, t) -> np.ndarray:
        k, _ = self._edge(t)
        v = self.vertices
        return len(v) * (np.roll(v, -1, axis=0)[k] - v[k])


def purcell_square(amplitude: float) -> Polygon:
    """Purcell's stroke: clockwise (a, a) → (a, −a) → (−a, −a) → (−a, a) (paper §6.1)."""
    a = float(amplitude)
    return Polygon(np.array([[a, a], [a, -a], [-a, -a], [-a, a]]))


@dataclass(frozen=True)
class Fourier:
    """r(t) = c0 + Σ_k a_k cos 2πkt + b_k sin 2πkt; ``cos``/``sin`` of shape (order, 2)."""

    mean: np.ndarray
    cos: np.ndarray
    sin: np.ndarray
    breaks: np.ndarray = field(default_factory=lambda: np.array([0.0, 1.0]))

    def __post_init__(self):
        for name in ("mean", "cos", "sin"):
            value = np.asarray(getattr(self, name), dtype=float)
            if not np.all(np.isfinite(value)):
                raise ValueError(f"Fourier stroke coefficient {name} contains NaN or inf")
            object.__setattr__(self, name, value)
        if self.mean.shape != (2,):
            raise ValueError(
                f"Fourier stroke mean must be [alpha1, alpha2], got shape {self.mean.shape}"
            )
        if self.cos.shape != self.sin.shape or self.cos.shape[1:] != (2,):
            raise ValueError(
                "Fourier cos and sin coefficients must both have shape (order, 2), got "
                f"{self.cos.shape} and {self.sin.shape}"
            )
        if len(self.cos) < 1:
            raise ValueError("a Fourier stroke needs at least one harmonic (order ≥ 1)")

    def _phases(self, t):
        k = np.arange(1, len(self.cos) + 1)
        return 2 * np.pi * np.asarray(t, dtype=float)[..., None] * k, 2 * np.pi * k

    def position(self, t) -> np.ndarray:
        ph, _ = self._phases(t)
        return self.mean + np.cos(ph) @ self.cos + np.sin(ph) @ self.sin

    def velocity(self, t) -> np.ndarray:
        ph, w = self._phases(t)
        return (-np.sin(ph) * w) @ self.cos + (np.cos(ph) * w) @ self.sin


def ellipse(center, semi_axes, tilt: float = 0.0, clockwise: bool = True) -> Fourier:
    """Ellipse with given semi-axes, major axis at angle ``tilt`` from the α1 axis."""
    a, b = semi_axes
    u = np.array([np.cos(tilt), np.sin(tilt)])
    v = np.array([-np.sin(tilt), np.cos(tilt)])
    sign = -1.0 if clockwise else 1.0
    return Fourier(np.asarray(center, dtype=float), [a * u], [sign * b * v])


def circle(center, radius: float, clockwise: bool = True) -> Fourier:
    return ellipse(center, (radius, radius), 0.0, clockwise)


@dataclass(frozen=True)
class Sampled:
    """A closed curve through sampled points at equal time steps (periodic cubic spline)."""

    points: np.ndarray

    def __post_init__(self):
        p = _check_points(self.points, "Sampled stroke")
        if np.allclose(p[0], p[-1]):
            p = p[:-1]
        t = np.linspace(0.0, 1.0, len(p) + 1)
        object.__setattr__(self, "points", p)
        object.__setattr__(
            self, "_spline", CubicSpline(t, np.vstack([p, p[:1]]), bc_type="periodic")
        )

    breaks = np.array([0.0, 1.0])

    def position(self, t) -> np.ndarray:
        return self._spline(np.asarray(t, dtype=float))

    def velocity(self, t) -> np.ndarray:
        return self._spline(np.asarray(t, dtype=float), 1)


#: limits on a stroke read from a file: enough for any drawn loop or Fourier series, small
#: enough that a hostile file cannot make the integration run for hours
MAX_VERTICES, MAX_ORDER = 10_000, 64


def from_record(record) -> Polygon | Fourier:
    """A stroke from its JSON form (the explorer's export): ``{"kind": "polygon", "vertices":
    [[α1, α2], …]}`` or ``{"kind": "fourier", "mean": [2], "cos": [[2], …], "sin": [[2], …]}``,
    radians. Raises ValueError naming what is wrong."""
    if not isinstance(record, dict):
        raise ValueError("stroke must be an object with a 'kind'")
    kind = record.get("kind")
    if kind == "polygon":
        vertices = record.get("vertices")
        if not isinstance(vertices, list) or len(vertices) > MAX_VERTICES:
            raise ValueError(f"polygon stroke needs a list of at most {MAX_VERTICES} vertices")
        return Polygon(_numbers(vertices, "polygon vertices"))
    if kind == "fourier":
        parts = {k: record.get(k) for k in ("mean", "cos", "sin")}
        if not all(isinstance(v, list) for v in parts.values()) or len(parts["cos"]) > MAX_ORDER:
            raise ValueError(
                f"fourier stroke needs lists mean, cos and sin (order at most {MAX_ORDER})"
            )
        return Fourier(*(_numbers(parts[k], f"fourier {k}") for k in ("mean", "cos", "sin")))
    raise ValueError(f"stroke kind must be 'polygon' or 'fourier', got {kind!r}")


def _numbers(value, what: str) -> np.ndarray:
    """A nested list of JSON numbers (never strings or booleans) as a float array."""

    def ok(v):
        if isinstance(v, list):
            return all(ok(x) for x in v)
        return isinstance(v, (int, float)) and not isinstance(v, bool)

    if not ok(value):
        raise ValueError(f"{what} must contain numbers only")
    try:
        return np.asarray(value, dtype=float)
    except ValueError:
        raise ValueError(f"{what} must be a rectangular list of numbers") from None
