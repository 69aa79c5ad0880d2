"""Line and area integrals over strokes: BVI by Stokes, and the Lie-bracket (corrected) BVI.

``area_integral(f, stroke)`` is the signed integral of a height function f over the region a
closed stroke encloses (positive for counter-clockwise loops, negative for clockwise), by
Green's theorem: ∬ f dα1 dα2 = ∮ P dα2 with P(α1, α2) = ∫₀^α1 f(s, α2) ds. Both integrals use
composite Gauss–Legendre rules, so the result converges spectrally for smooth f and no
region mask is needed (loops may be non-convex or self-intersecting: winding-number weighted).
"""

from collections.abc import Callable

import numpy as np

_GL_T = np.polynomial.legendre.leggauss(8)
_GL_S = np.polynomial.legendre.leggauss(16)


def _stroke_nodes(stroke, intervals: int):
    """Gauss nodes in t over every smooth piece; returns (t, weights)."""
    x, w = _GL_T
    ts, ws = [], []
    for a, b in zip(stroke.breaks[:-1], stroke.breaks[1:], strict=True):
        edges = np.linspace(a, b, intervals + 1)
        h = np.diff(edges)[:, None]
        ts.append((edges[:-1, None] + h * (x + 1) / 2).ravel())
        ws.append((h * w / 2).ravel())
    return np.concatenate(ts), np.concatenate(ws)


def line_integral(field: Callable, stroke, intervals: int = 64) -> np.ndarray:
    """∮ F·dr for F = field(α1, α2) of shape (..., k, 2); returns shape (k,)."""
    t, w = _stroke_nodes(stroke, intervals)
    r, v = stroke.position(t), stroke.velocity(t)
    f = field(r[:, 0], r[:, 1])
    return np.einsum("n,nkj,nj->k", w, f, v)


def area_integral(
    height: Callable, stroke, intervals: int = 16, s_intervals: int = 4
) -> np.ndarray:
    """Signed ∬ height over the enclosed region; height(α1, α2) of shape (..., k)."""
    t, w = _stroke_nodes(stroke, intervals)
    r, v = stroke.position(t), stroke.velocity(t)
    moving = v[:, 1] != 0  # only edges with dα2 ≠ 0 contribute (skips e.g. horizontal edges)
    t, w, r, v = t[moving], w[moving], r[moving], v[moving]
    x, ws = _GL_S
    edges = np.linspace(0.0, 1.0, s_intervals + 1)
    u = (edges[:-1, None] + np.diff(edges)[:, None] * (x + 1) / 2).ravel()  # fractions of α1
    wu = (np.diff(edges)[:, None] * ws / 2).ravel()
    a1 = r[:, :1] * u  # (n, m): points on the segment from α1 = 0 to α1 = r1
    a2 = np.broadcast_to(r[:, 1:2], a1.shape)
    f = height(a1, a2)  # (n, m, k)
    p = r[:, 0, None] * np.einsum("m,nmk->nk", wu, f)
    return np.einsum("n,nk,n->k", w, p, v[:, 1])
