"""Vectorised numpy evaluation of a derivation through its generated numpy module.

The module (:func:`swimgeom.derivation.codegen.generate_numpy`) evaluates the closed-form
pieces — denominator D, connection numerators N_A, metric numerators N_M and their exact
symbolic α-derivatives — in CSE'd functions of the shape and the parameter values; this module
assembles A = N_A/D, ∂A = (∂N_A − A ∂D)/D (likewise M, ∂M). Arrays broadcast: shapes ``(...)``
in give ``(..., 3, 2)`` for A, ``(..., 2, 3, 2)`` for ∂A (axis −3 is ∂/∂α1, ∂/∂α2),
``(..., 2, 2)`` for M and ``(..., 2, 2, 2)`` for ∂M. Angles in radians.

No SymPy is imported when the generated module is in the cache (see :mod:`.cache`), so a model
process starts in numpy time; on a cache miss the derivation runs once and fills it.

Evaluation is nondimensional: the generated code runs with the link half-length L = 1 and unit
density (high Re) or drag constant (low Re), and results are scaled back — lengths (the x, y
rows of A, link positions) by L, the metric by its energy scale k L³ (low Re) or ρ L⁴ (high Re).
So A is exact for any representable length or density; only M's own magnitude scales.
Where the connection is singular (D = 0, the kinematic snake on α1 = α2) evaluation raises
:class:`SingularShape` instead of returning NaN or a value of rounding noise: the snake's D
counts as zero within 16 ε of its largest magnitude on the shape torus (on its singular line
rounding leaves up to 4 ε max|D|, measured for link ratios 1e-6 to 1e6, and A would be ~1/ε).
"""

from dataclasses import dataclass
from typing import Any

import numpy as np

from . import cache, codecheck
from .parameters import STRUCTURAL, resolve, structure, symbol_values


@dataclass(frozen=True)
class Geometry:
    """A, ∂A/∂α, M, ∂M/∂α at a set of shapes (see module docstring for array layouts)."""

    A: np.ndarray
    dA: np.ndarray
    M: np.ndarray
    dM: np.ndarray


def evaluator_source(regime: str, variant: dict[str, str]) -> str:
    """Source of the generated numpy module of a derivation (cached; derived on a miss)."""
    inputs = {**structure(regime, variant), "artefact": "numpy"}

    def compute():
        from .codegen import generate_numpy
        from .swimmer import derive

        return generate_numpy(derive(regime, **variant))

    def decode(payload) -> str:
        codecheck.load(payload, "<swimgeom cache>")  # raises UnsafeSource (a ValueError)
        return payload

    return cache.memoize("-".join(inputs.values()), inputs, compute, decode=decode)


def numeric_swimmer(regime: str, **params: Any) -> "NumericSwimmer":
    """Numeric model of a regime for parameter values (defaults filled in, each validated)."""
    given = resolve(regime, **params)
    variant = {name: given[name] for name in STRUCTURAL[regime]}
    return NumericSwimmer(regime, evaluator_source(regime, variant), symbol_values(regime, given))


class SingularShape(ValueError):
    """The local connection is undefined at a requested shape (its denominator D vanishes)."""


def _scales(regime: str, values: dict[str, float]) -> tuple[dict[str, float], float, float]:
    """(dimensionless symbol values, length scale L, energy scale) of physical symbol values."""
    L = values["L"]
    if regime == "low_re":
        return (
            {"L": 1.0, "lamda": values["lamda"], "k": 1.0, "r": values["r"]},
            L,
            values["k"] * L**3,
        )
    rho = values["rho"]
    hat = {"L": 1.0, "lamda": values["lamda"], "a": values["a"] / L, "b": values["b"] / L}
    hat["rho"] = 1.0
    hat["rho_b"] = values["rho_b"] / rho
    return {**hat, "kappa": values["kappa"]}, L, rho * L**4


def _as_shapes(alpha1, alpha2) -> tuple[np.ndarray, np.ndarray]:
    a1, a2 = np.broadcast_arrays(np.asarray(alpha1, dtype=float), np.asarray(alpha2, dtype=float))
    if not (np.all(np.isfinite(a1)) and np.all(np.isfinite(a2))):
        raise ValueError("shape angles alpha1, alpha2 must be finite (got NaN or inf)")
    return a1, a2


class NumericSwimmer:
    """Numeric A(r), M(r) and their derivatives for fixed parameter values.

    ``values``: the derivation's symbol values by name (floats), e.g. {"L": 1/6, "k": 2, "r": 2}.
    """

    def __init__(self, regime: str, source: str, values: dict[str, float]):
        namespace = codecheck.load(source, f"<swimgeom generated numpy: {regime}>")
        if namespace.get("STRUCTURE", {}).get("regime") != regime:
            raise ValueError(f"generated code is for {namespace['STRUCTURE']}, not {regime}")
        self.regime = regime
        self.values = dict(values)
        self._hat, self._length, self._energy = _scales(regime, self.values)
        self._rows = np.array([self._length, self._length, 1.0])[:, None]  # A's x, y rows: L
        self._n = namespace["N_BASE"]
        self._code = namespace
        self._d_floor, self._hint = 0.0, ""  # D > 0 where Ω₁₁ is positive definite
        if namespace["STRUCTURE"].get("drag_model") == "kinematic_snake":
            torus = np.meshgrid(*[np.linspace(-np.pi, np.pi, 33)] * 2)
            d = self._call("base", *torus)[..., 0]
            self._d_floor = 16 * np.finfo(float).eps * float(np.max(np.abs(d)))
            self._hint = ": drag_model=kinematic_snake is singular wherever alpha1 = alpha2"

    def _call(self, name: str, alpha1, alpha2) -> np.ndarray:
        a1, a2 = _as_shapes(alpha1, alpha2)
        with np.errstate(all="ignore"):
            out = self._code[name](a1, a2, self._hat)
        return np.stack([np.broadcast_to(v, a1.shape) for v in out], axis=-1)

    def _check_denominator(self, d: np.ndarray, alpha1, alpha2) -> None:
        bad = ~(np.isfinite(d) & (np.abs(d) > self._d_floor))
        if np.any(bad):
            shapes = [np.broadcast_to(np.asarray(a, float), d.shape)[bad] for a in (alpha1, alpha2)]
            a1, a2 = shapes[0][0], shapes[1][0]
            where = "" if d.ndim == 0 else f" ({np.count_nonzero(bad)} of {d.size} shapes)"
            raise SingularShape(
                f"the local connection is singular at (alpha1, alpha2) = ({a1:g}, {a2:g}){where}"
                + self._hint
            )

    def connection(self, alpha1, alpha2) -> np.ndarray:
        """A(r), shape (..., 3, 2); ξ = −A ṙ."""
        p = self._call("base", alpha1, alpha2)
        self._check_denominator(p[..., 0], alpha1, alpha2)
        with np.errstate(all="ignore"):
            return p[..., 1:7].reshape(*p.shape[:-1], 3, 2) / p[..., :1, None] * self._rows

    def metric(self, alpha1, alpha2) -> np.ndarray:
        """M(r), shape (..., 2, 2)."""
        return self.geometry(alpha1, alpha2).M

    def geometry(self, alpha1, alpha2) -> Geometry:
        """A, M and their exact α-derivatives at once (one evaluation of the generated code)."""
        p = self._call("pieces", alpha1, alpha2)
        self._check_denominator(p[..., 0], alpha1, alpha2)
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
        rows, e = self._rows, self._energy
        return Geometry(a * rows, np.stack(da, axis=-3) * rows, m * e, np.stack(dm, axis=-3) * e)

    def link_poses(self, alpha1, alpha2) -> np.ndarray:
        """(x, y, θ) of each link centre in the middle-link frame, shape (..., 3 links, 3)."""
        p = self._call("link_poses", alpha1, alpha2)
        return p.reshape(*p.shape[:-1], 3, 3) * np.array([self._length, self._length, 1.0])

    def link_jacobians(self, alpha1, alpha2) -> tuple[np.ndarray, np.ndarray]:
        """J of each link (..., 3 links, 3, 5), ξ_link = J [ξ; ṙ] in the link's frame, and
        ∂J/∂α (..., 2, 3, 3, 5)."""
        p = self._call("link_jacobians", alpha1, alpha2)
        p = p.reshape(*p.shape[:-1], 3, 3, 3, 5)
        out = np.array([self._length, self._length, 1.0])[:, None]
        cols = np.array([self._length, self._length, 1.0, 1.0, 1.0])
        p = p * (out / cols)
        return p[..., 0, :, :, :], p[..., 1:, :, :, :]

    def body_inertia(self) -> np.ndarray:
        """diag(m, m, I) of one link's own body (high Re): m = ρ_b π a b, I = m (a² + b²)/4."""
        if self.regime != "high_re":
            raise ValueError("body_inertia is a high-Re quantity")
        p = self._call("body_inertia", 0.0, 0.0)
        rho, L = self.values["rho"], self._length
        return p * rho * np.array([L**2, L**2, L**4])

    def omega(self, alpha1, alpha2) -> np.ndarray:
        """Ω = Σ JᵢᵀTᵢJᵢ, shape (..., 5, 5): drag (low Re) or mass (high Re) matrix, (ξ, ṙ)."""
        p = self._call("omega", alpha1, alpha2)
        s = 1.0 / np.array([self._length, self._length, 1.0, 1.0, 1.0])  # Ω = e S⁻¹ Ω̂ S⁻¹
        return p.reshape(*p.shape[:-1], 5, 5) * (self._energy * s[:, None] * s[None, :])

    def body_velocity(self, alpha1, alpha2, alpha1_dot, alpha2_dot) -> np.ndarray:
        """ξ = −A(r) ṙ, shape (..., 3): (ξx, ξy, ξθ) in the middle-link frame."""
        a = self.connection(alpha1, alpha2)
        rdot = np.stack(np.broadcast_arrays(alpha1_dot, alpha2_dot), axis=-1)
        return -np.einsum("...ij,...j->...i", a, rdot)
