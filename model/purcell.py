"""Exact quantities of the Purcell sweep: Δx(a) with its sensitivity dΔx/da, the peak (the
root of dΔx/da) and the reversal (the root of Δx), and the same for the optimized-frame BVI.

The square r(t; a) = a p(t) is straight on each of its four edges, so along an edge ξ(t) and
∂ξ/∂a = −(Σ_j p_j ∂A/∂α_j) a ṗ − A ṗ (the exact ∂A of the derivation) are analytic in t. The
pose and its sensitivity follow from nested integrals, θ = ∫ξ_θ, x = ∫R(θ) ξ_xy, and their
a-derivatives (the variational equations of ġ = g ξ̂, in the world frame); each is a
Chebyshev series on the edge, integrated exactly, with the number of nodes doubled until two
successive results differ by less than the tolerance (spectral convergence). Δx and dΔx/da
are in body lengths (per radian), as the sweep reports them.

The optimized-frame BVI is the line integral of the optimized x connection field around the
square, and its a-derivative (Stokes: the BVI is minus the area integral of the optimized x
height function) the integral of that height function around the square's boundary.

Roots are found by Brent's method; each comes with its measured accuracy: the change in the
root when the integration tolerance is made 100× tighter, plus the bracket tolerance.
"""

from dataclasses import dataclass

import numpy as np
from numpy.polynomial import chebyshev
from scipy.optimize import brentq

_UNIT = np.array([[1.0, 1.0], [1.0, -1.0], [-1.0, -1.0], [-1.0, 1.0]])  # clockwise corners
_XTOL = 1e-12  # rad, Brent's bracket tolerance
#: refinements agree to roundoff at best, so a tolerance is met once they agree to this times
#: (1 + |value|) (measured: dΔx/da ≈ −0.86 at the high-Re reversal jitters by 2e-15 between
#: 128 and 2048 nodes per edge, so the Brent roots' 100× tighter pass at 1e-15 could fail)
ROUNDOFF = 64 * np.finfo(float).eps
#: the integration tolerance of the sweep's exact roots, :func:`exact_summary`'s default
EXACT_TOLERANCE = 1e-13


def _edge_pass(numeric, a: float, n: int, start: np.ndarray):
    """Integrate all four edges with n Chebyshev nodes each; returns the state
    (x, θ, ∂x/∂a, ∂θ/∂a) at t = 1 from ``start`` (world frame, lengths raw; y and ∂y/∂a are
    not integrated: the integrands of x and ∂x/∂a involve θ and ∂θ/∂a, never y)."""
    state = start.copy()
    k = np.arange(n)
    s = -np.cos(np.pi * k / (n - 1))  # Chebyshev–Lobatto nodes on [−1, 1]
    for e in range(4):
        p0, p1 = _UNIT[e], _UNIT[(e + 1) % 4]
        u = (s + 1) / 2  # fraction of the edge
        p = p0 + u[:, None] * (p1 - p0)
        pdot = 4.0 * (p1 - p0)  # per unit time (each edge lasts 1/4)
        geo = numeric.geometry(a * p[:, 0], a * p[:, 1])
        A, dA = geo.A, geo.dA  # (n, 3, 2), (n, 2, 3, 2)
        xi = -a * A @ pdot
        directional = np.einsum("nj,njkl->nkl", p, dA)  # Σ_j p_j ∂A/∂α_j
        dxi = -a * directional @ pdot - A @ pdot

        def cumulative(f, s=s, n=n):
            """∫ f dt from the edge's start to each node (dt = ds/8: each edge lasts 1/4)."""
            coef = chebyshev.chebfit(s, f, n - 1)
            return chebyshev.chebval(s, chebyshev.chebint(coef, lbnd=-1)) / 8.0

        theta = state[1] + cumulative(xi[:, 2])
        dtheta = state[3] + cumulative(dxi[:, 2])
        c, sn = np.cos(theta), np.sin(theta)
        vx = c * xi[:, 0] - sn * xi[:, 1]
        vy = sn * xi[:, 0] + c * xi[:, 1]
        dvx = -dtheta * vy + c * dxi[:, 0] - sn * dxi[:, 1]
        state = np.array(
            [
                state[0] + cumulative(vx)[-1],
                theta[-1],
                state[2] + cumulative(dvx)[-1],
                dtheta[-1],
            ]
        )
    return state


def displacement(numeric, a: float, length: float, tol: float) -> tuple[float, float]:
    """(Δx, dΔx/da) of the clockwise Purcell square of amplitude ``a`` rad, in body lengths,
    converged to ``tol`` or to roundoff (RuntimeError if 4096 nodes per edge do not get there)."""
    n, previous = 16, None
    while n <= 4096:
        state = _edge_pass(numeric, float(a), n, np.zeros(4))
        here = np.array([state[0], state[2]]) / length
        if _converged(here, previous, tol):
            return float(here[0]), float(here[1])
        previous, n = here, 2 * n
    raise RuntimeError(f"Purcell displacement at a = {a:g} did not converge to {tol:g}")


def _panels(a: float, knots: np.ndarray, m: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss–Legendre nodes and weights on [−a, a], m per panel, panels split at ``knots``
    (the β spline's knots: the height function is smooth between them, so this converges
    spectrally)."""
    cuts = np.unique(np.concatenate([[-a, a], knots[(knots > -a) & (knots < a)]]))
    x, w = np.polynomial.legendre.leggauss(m)
    lo, h = cuts[:-1, None], np.diff(cuts)[:, None]
    return (lo + h * (x + 1) / 2).ravel(), (h * w / 2).ravel()


def bvi(coords, numeric, a: float, length: float, tol: float) -> tuple[float, float]:
    """(BVI_x, dBVI_x/da) of the clockwise square in optimized coordinates, body lengths:
    the line integral ∮ A⃗'ˣ·dr and, by Stokes (BVI = −∬ h over the square), the rim integral
    −∮ h ds of the optimized x height function h; panel Gauss rules refined until two
    successive results differ by less than ``tol``."""
    knots = coords.grid.axis
    m, previous = 4, None
    while m <= 64:
        s, w = _panels(a, knots, m)
        edge = np.full_like(s, a)
        # clockwise: (a, s↓), (s↓, −a), (−a, s↑), (s↑, a), as (α1, α2, dα1/ds, dα2/ds)
        sides = [(edge, s, 0, -1), (s, -edge, -1, 0), (-edge, s, 0, 1), (s, edge, 1, 0)]
        hf = coords.height_functions(  # all four sides in one evaluation
            numeric, np.concatenate([x[0] for x in sides]), np.concatenate([x[1] for x in sides])
        )
        line = rim = 0.0
        for k, (_, _, d1, d2) in enumerate(sides):
            side = slice(k * len(s), (k + 1) * len(s))
            fx = hf.fields[side, 0]
            line += float(w @ (fx[:, 0] * d1 + fx[:, 1] * d2))
            rim -= float(w @ hf.curl[side, 0])
        here = np.array([line, rim]) / length
        if _converged(here, previous, tol):
            return float(here[0]), float(here[1])
        previous, m = here, 2 * m
    raise RuntimeError(f"optimized BVI at a = {a:g} did not converge to {tol:g}")


def _converged(here: np.ndarray, previous: np.ndarray | None, tol: float) -> bool:
    """Two successive refinements agree to ``tol``, or to roundoff (:data:`ROUNDOFF`)."""
    if previous is None:
        return False
    return bool(np.all(np.abs(here - previous) < np.maximum(tol, ROUNDOFF * (1 + np.abs(here)))))


@dataclass(frozen=True)
class Root:
    """An amplitude found by root-finding, the curve's value there, and the measured accuracy
    of the amplitude (rad)."""

    amplitude: float
    value: float
    accuracy: float


def _root(f, lo: float, hi: float, value, tol: float) -> Root:
    """Brent root of f(a, tol) in [lo, hi]. Accuracy: the root's change when the tolerance is
    100× tighter, plus the bracket tolerance and the function's error over its slope."""
    eps = 4 * np.finfo(float).eps
    a = brentq(lambda x: f(x, tol), lo, hi, xtol=_XTOL, rtol=eps)
    tight = brentq(lambda x: f(x, tol / 100), lo, hi, xtol=_XTOL, rtol=eps)
    slope = abs(f(hi, tol) - f(lo, tol)) / (hi - lo)
    return Root(float(a), float(value(a)), float(abs(a - tight) + 2 * _XTOL + tol / slope))


def _first_fall(values: np.ndarray, start: int) -> int | None:
    """First i ≥ start with values[i] > 0 ≥ values[i + 1]."""
    for i in range(start, len(values) - 1):
        if values[i] > 0 >= values[i + 1]:
            return i
    return None


def refine(amplitudes, sampled, f, tol: float) -> tuple[Root | None, Root | None]:
    """(peak, zero) of a curve sampled at ``amplitudes``, refined with ``f(a, tol) → (value,
    slope)``: the peak is bracketed by the samples either side of the sampled maximum (where
    the slope changes sign), the zero by the first fall through zero after it; None where
    there is no bracket."""
    if not tol >= 0:  # the accuracy adds tol / slope: a negative one would shrink it
        raise ValueError(f"the integration tolerance must be a number >= 0, got {tol!r}")
    a = np.asarray(amplitudes, dtype=float)
    sampled = np.asarray(sampled, dtype=float)
    i = int(np.argmax(sampled))

    def value(x):
        return f(x, tol)[0]

    peak = zero = None
    if 0 < i < len(a) - 1:
        peak = _root(lambda x, t: f(x, t)[1], a[i - 1], a[i + 1], value, tol)
    j = _first_fall(sampled, i)
    if j is not None:
        zero = _root(lambda x, t: f(x, t)[0], a[j], a[j + 1], value, tol)
    return peak, zero


def exact_summary(
    numeric, coords, amplitudes, dx, bvi_opt, length: float, tol: float = EXACT_TOLERANCE
) -> dict:
    """Peak and sign reversal of Δx(a) and of the optimized-frame BVI(a), each refined from
    the sampled curves ``dx`` and ``bvi_opt`` at ``amplitudes`` (:func:`refine`). Keys (None
    where there is no bracket): peak_amplitude, peak_dx, sign_reversal_amplitude,
    dx_at_sign_reversal, and bvi_optimized_peak_amplitude, bvi_optimized_peak,
    bvi_optimized_zero_amplitude, bvi_optimized_at_zero, each amplitude with ``*_accuracy``
    (rad); ``exact_tolerance`` is the integration tolerance."""
    curves = {
        "dx": (dx, lambda x, t: displacement(numeric, x, length, t)),
        "bvi": (bvi_opt, lambda x, t: bvi(coords, numeric, x, length, t)),
    }
    found = {}
    for name, (sampled, f) in curves.items():
        found[name, "peak"], found[name, "zero"] = refine(amplitudes, sampled, f, tol)
    names = {
        ("dx", "peak"): ("peak_amplitude", "peak_dx"),
        ("dx", "zero"): ("sign_reversal_amplitude", "dx_at_sign_reversal"),
        ("bvi", "peak"): ("bvi_optimized_peak_amplitude", "bvi_optimized_peak"),
        ("bvi", "zero"): ("bvi_optimized_zero_amplitude", "bvi_optimized_at_zero"),
    }
    out: dict = {"exact_tolerance": tol}
    for key, (amplitude, value_name) in names.items():
        root = found[key]
        out[amplitude] = None if root is None else root.amplitude
        out[amplitude + "_accuracy"] = None if root is None else root.accuracy
        out[value_name] = None if root is None else root.value
    return out
