"""Optimal strokes from the height functions (paper §6.2–6.3, computed rather than cited).

Cost: the metric path length S = ∮ √(ṙᵀ M(r) ṙ) dt, M the dissipated-power metric (low Re) or
the reduced kinetic-energy metric (high Re) from the derivation. Executed at constant metric
speed (the optimal pacing), a stroke of period T costs power P = (S/T)² and moves at
U = d/T (d the net translation per cycle, below), so at fixed power U = √P · d/S, and the
Lighthill-type efficiency P_tow/P = c_tow U²/P = c_tow (d/S)² with c_tow the longitudinal
resistance (low Re) or mass (high Re) of the straight swimmer. Maximising d/S therefore
maximises both; that ratio is the ``efficiency`` reported, and c_tow (d/S)² the dimensionless
one. The optimizer maximises its estimate Δx/S.

Strokes are Fourier series r(t) = c₀ + Σₖ aₖ cos 2πkt + bₖ sin 2πkt, period 1. Δx is
estimated from the optimized-coordinate total height function DA'_x, Δx ≈ ∬ DA'_x (signed
by orientation) = ∮ P dα₂ with P(α) = ∫₀^α₁ DA'_x ds tabulated once on a fine grid. The
Ramasamy–Hatton variational gradient is δΔx = ∮ DA'_x (δr₁ ṙ₂ − δr₂ ṙ₁) dt (height times
the stroke's normal) and δS = ∮ [ṙᵀM δṙ + ½ ṙᵀ(∂M·δr) ṙ] / √(ṙᵀMṙ) dt with exact ∂M. Joint
limits |α_i(t)| ≤ bound are linear constraints on the coefficients (SLSQP). Every reported
optimum is then re-evaluated by exact SE(2) integration in the optimized frame.

Exact figures use d = |(Δx, Δy)|, the net translation per cycle: for a stroke with no net
rotation it does not depend on where on the loop the cycle starts, whereas Δx and Δy rotate
with that start phase (by up to ~1 % for these strokes). The reported ``efficiency`` is d/S.
"""

import time
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import RectBivariateSpline
from scipy.optimize import minimize, minimize_scalar

from . import gait, strokes
from .coordinates import OptimizedCoordinates

LIMIT_MARGIN = 2e-3  # constraints sit this much (relative) inside a joint limit: see joint_limit
N_T = 256  # time nodes: the trapezoid rule is spectrally accurate for periodic integrands
_GL = np.polynomial.legendre.leggauss(24)
AMPLITUDE_SAMPLES = 48  # circles' and squares' amplitudes scanned before a 1-D refinement


@dataclass(frozen=True)
class HeightTable:
    """Splines of DA'_x and of its α1-primitive P on a fine grid (built once per model)."""

    height: RectBivariateSpline
    primitive: RectBivariateSpline
    half_width: float


def height_table(numeric, coords: OptimizedCoordinates, points: int = 161) -> HeightTable:
    w = coords.grid.half_width
    axis = np.linspace(-w, w, points)
    a1, a2 = np.meshgrid(axis, axis, indexing="ij")
    f = coords.height_functions(numeric, a1, a2).total[..., 0]
    x, wq = _GL
    s = a1[..., None] * (x + 1) / 2  # Gauss nodes on [0, α1]
    fs = coords.height_functions(numeric, s, np.broadcast_to(a2[..., None], s.shape)).total[..., 0]
    p = a1 / 2 * np.einsum("q,ijq->ij", wq, fs)
    return HeightTable(RectBivariateSpline(axis, axis, f), RectBivariateSpline(axis, axis, p), w)


def fourier_basis(order: int, t: np.ndarray):
    """φ(t) = [1, cos 2πt, sin 2πt, …] and φ'(t), shapes (len(t), 2·order + 1)."""
    k = np.arange(1, order + 1)
    ph = 2 * np.pi * t[:, None] * k
    phi = np.column_stack(
        [np.ones_like(t)]
        + [c for pair in zip(np.cos(ph).T, np.sin(ph).T, strict=True) for c in pair]
    )
    dphi = np.column_stack(
        [np.zeros_like(t)]
        + [
            c
            for pair in zip(
                (-2 * np.pi * k * np.sin(ph)).T, (2 * np.pi * k * np.cos(ph)).T, strict=True
            )
            for c in pair
        ]
    )
    return phi, dphi


def to_stroke(coeffs: np.ndarray) -> strokes.Fourier:
    """(2·order + 1, 2) coefficients in basis order → a Fourier stroke."""
    c = np.asarray(coeffs).reshape(-1, 2)
    return strokes.Fourier(c[0], c[1::2], c[2::2])


class StrokeObjective:
    """Δx estimate, path length and their exact gradients for Fourier coefficients."""

    def __init__(self, numeric, table: HeightTable, order: int):
        self.numeric, self.table, self.order = numeric, table, order
        self.t = np.arange(N_T) / N_T
        self.phi, self.dphi = fourier_basis(order, self.t)
        self.evaluations = 0

    def displacement(self, p: np.ndarray):
        """(Δx_est, ∂Δx/∂p) with p flattened (2·order + 1, 2)."""
        self.evaluations += 1
        c = p.reshape(-1, 2)
        r, v = self.phi @ c, self.dphi @ c
        w = 1.0 / N_T
        P = self.table.primitive.ev(r[:, 0], r[:, 1])
        f = self.table.primitive.ev(r[:, 0], r[:, 1], dx=1)  # = DA'_x, consistent with P
        g_dx = np.zeros_like(c)
        g_dx[:, 0] = w * self.phi.T @ (f * v[:, 1])
        g_dx[:, 1] = -w * self.phi.T @ (f * v[:, 0])
        return w * np.sum(P * v[:, 1]), g_dx.ravel()

    def evaluate(self, p: np.ndarray):
        """(Δx_est, S, ∂Δx/∂p, ∂S/∂p) with p flattened (2·order + 1, 2)."""
        dx_est, g_dx = self.displacement(p)
        c = p.reshape(-1, 2)
        r, v = self.phi @ c, self.dphi @ c
        w = 1.0 / N_T
        geo = self.numeric.geometry(r[:, 0], r[:, 1])
        mv = np.einsum("nij,nj->ni", geo.M, v)
        q = np.maximum(np.einsum("ni,ni->n", v, mv), 1e-300)
        speed = np.sqrt(q)
        s = w * np.sum(speed)
        dm = np.einsum("nci,ni->nc", np.einsum("ncij,nj->nci", geo.dM, v), v)  # ṙᵀ ∂_c M ṙ
        g_s = w * (self.dphi.T @ (mv / speed[:, None]) + 0.5 * self.phi.T @ (dm / speed[:, None]))
        return dx_est, s, g_dx, g_s.ravel()

    def efficiency(self, p: np.ndarray):
        """(Δx_est/S, its gradient) with p flattened (2·order + 1, 2)."""
        dx, s, gdx, gs = self.evaluate(p)
        return dx / s, (gdx * s - dx * gs) / s**2

    def joint_limit(self, bound: float):
        """Linear constraints bound ∓ r(t_k) ≥ 0 at every other time node, as an SLSQP dict.

        (All 256 nodes make SLSQP's active-set problem too large to converge reliably. Between
        128 nodes a band-limited stroke overshoots by ~1e-3 relative, so the constraint is set
        LIMIT_MARGIN inside the bound, and a result that still overshoots the bound itself is
        scaled onto it by :func:`onto_limit`.)"""
        phi = self.phi[::2]
        n = phi.shape[1]
        rows = []
        for comp in (0, 1):
            m = np.zeros((len(phi), n, 2))
            m[:, :, comp] = phi
            rows.append(m.reshape(len(phi), -1))
        a = np.vstack([-rows[0], rows[0], -rows[1], rows[1]])
        inner = bound * (1 - LIMIT_MARGIN)
        return {"type": "ineq", "fun": lambda p: inner + a @ p, "jac": lambda p: a}


def path_length(numeric, stroke, n: int = 1024) -> float:
    t = np.arange(n) / n
    r, v = stroke.position(t), stroke.velocity(t)
    m = numeric.metric(r[:, 0], r[:, 1])
    return float(np.mean(np.sqrt(np.einsum("ni,nij,nj->n", v, m, v))))


def exact_evaluation(numeric, coords, stroke, tol: float) -> dict:
    """Exact SE(2) displacement of the optimized frame per cycle (start frame), its length d,
    path length S, and efficiency d/S (see the module docstring)."""
    res = gait.integrate(coords.body_velocity(numeric), stroke, tol=tol)
    s = path_length(numeric, stroke)
    dx, dy, dth = (float(v) for v in res.displacement)
    d = float(np.hypot(dx, dy))
    return {"dx": dx, "dy": dy, "dtheta": dth, "distance": d, "pathlength": s, "efficiency": d / s}


def starts(order: int, scale: float) -> list[np.ndarray]:
    """Clockwise circles and ellipses of varied size and tilt (clockwise: +x at negative height)."""
    out = []
    for radius in (0.4, 0.8, 1.2):
        out.append(strokes.circle((0, 0), radius * scale))
    for tilt in (np.pi / 4, -np.pi / 4, 0.0):
        out.append(strokes.ellipse((0, 0), (1.0 * scale, 0.5 * scale), tilt))
    coeffs = []
    for s in out:
        c = np.zeros((2 * order + 1, 2))
        c[0] = s.mean
        c[1] = s.cos[0]
        c[2] = s.sin[0]
        coeffs.append(c.ravel())
    return coeffs


def optimize_stroke(
    objective: StrokeObjective,
    kind: str,
    bound: float,
    scale: float | None = None,
    max_iter: int = 200,
) -> dict:
    """Best stroke over all starts (each shape enclosed at most once). kind: 'efficiency' (max
    Δx/S) or 'displacement' (max Δx, starts also from the height function's sign regions).
    ``scale`` sizes the starts (:func:`starts`, rad), by default min(1, bound/1.5). The
    workflow's plans find the same optima in both regimes from any scale in [0.14, 2]
    (efficiency) or [0, 1] (displacement, which also starts from the sign regions).
    ``candidates`` lists every distinct feasible local optimum found, best first;
    ``start_reach`` is the largest |α_i| any start reaches (rad), the search's local reach."""
    if kind not in ("efficiency", "displacement"):
        raise ValueError(f"objective kind must be 'efficiency' or 'displacement', got {kind!r}")

    def fun(p):
        if kind == "displacement":
            dx, gdx = objective.displacement(p)
            return -dx, -gdx
        ratio, gradient = objective.efficiency(p)
        return -ratio, -gradient

    t0 = time.perf_counter()
    local = {
        "method": _slsqp,
        "jac": True,
        "bounds": coefficient_box(objective.order, bound),
        "constraints": [objective.joint_limit(bound)],
        "options": {"max_iter": max_iter},
    }

    probes = _probes(bound)

    def feasible(p) -> bool:
        return encloses_once(objective.phi @ p.reshape(-1, 2), probes)

    found: dict[float, np.ndarray] = {}  # objective value (rounded: duplicates) → coefficients
    iterations = 0
    initial = starts(objective.order, min(1.0, bound / 1.5) if scale is None else scale)
    if kind == "displacement":
        initial += region_starts(objective.table, bound, objective.order)
    reach = max(float(np.max(sampled_peak(p.reshape(-1, 2)))) for p in initial)
    for p0 in initial:
        res = minimize(fun, p0, **local)
        iterations += int(res.nit)
        x = onto_limit(res.x, bound)
        if feasible(x):
            found.setdefault(round(float(fun(x)[0]), 12), x)
    if not found:
        raise RuntimeError(
            f"no start converged to a stroke within ±{bound:g} rad enclosing each shape once"
        )
    ranked = [found[f] for f in sorted(found)]
    return {
        "coefficients": ranked[0].reshape(-1, 2),
        "candidates": [p.reshape(-1, 2) for p in ranked],
        "estimate": -min(found),
        "iterations": iterations,
        "start_reach": reach,
        "wall_time": time.perf_counter() - t0,
        "evaluations": objective.evaluations,
    }


def coefficient_box(order: int, bound: float) -> list[tuple[float, float]]:
    """SLSQP's box bounds on the flattened coefficients (rows 1, cos 2πt, sin 2πt, …; columns
    α1, α2): a stroke with |α_i(t)| ≤ bound has |c₀| ≤ bound and |aₖ|, |bₖ| ≤ 2·bound. Valid,
    if loose: the largest is 4/π·bound, the first harmonic of a square wave."""
    return [(-bound, bound)] * 2 + [(-2 * bound, 2 * bound)] * (4 * order)


def onto_limit(p: np.ndarray, bound: float) -> np.ndarray:
    """Flattened Fourier coefficients p of a stroke, scaled about the origin just enough that
    |α_i(t)| ≤ bound for every t (by :func:`joint_peak`). The joint constraint holds only at
    the optimizer's nodes, so a stroke pressed into a corner of the limit can overshoot between
    them (measured: 6e-5 relative); scaling repairs that at a cost of the same order in Δx
    instead of discarding the stroke."""
    worst = float(np.max(joint_peak(p.reshape(-1, 2))))
    return p * (bound / worst) if worst > bound else p


def sampled_peak(c: np.ndarray) -> np.ndarray:
    """The largest |α1| and |α2| (rad) of 4·N_T samples of the stroke with Fourier
    coefficients c (rows 1, cos 2πt, sin 2πt, cos 4πt, …; columns α1, α2). A multiple of 4
    samples: a circle's samples reach its radius."""
    n = 4 * N_T
    return np.max(np.abs(fourier_basis(len(c) // 2, np.arange(n) / n)[0] @ c), axis=0)


def joint_peak(c: np.ndarray) -> np.ndarray:
    """Upper bounds (rad) of max_t |α1(t)| and max_t |α2(t)| for Fourier coefficients c (as
    :func:`sampled_peak`): the largest of its samples plus M Δt²/8, the most a curve with
    |α''| ≤ M can rise between samples Δt apart."""
    n = 4 * N_T
    k = (np.arange(len(c)) + 1) // 2  # each row's order
    return sampled_peak(c) + (2 * np.pi * k) ** 2 @ np.abs(c) / (8 * n**2)


def _slsqp(fun, x0, args=(), *, jac, bounds, constraints, max_iter, restarts=5, **_):
    """SLSQP (tolerance 1e-12), restarted where it stopped until it reports convergence: a
    run cut off at the iteration limit is not an optimum. A ``minimize`` method callable."""
    nit = 0
    for _ in range(restarts):
        res = minimize(
            fun,
            x0,
            args=args,
            jac=jac,
            method="SLSQP",
            bounds=bounds,
            constraints=constraints,
            options={"maxiter": max_iter, "ftol": 1e-12},
        )
        nit, x0 = nit + int(res.nit), res.x
        if res.success:
            break
    res.nit = nit
    return res


def best_circle_and_square(numeric, coords, tol: float, bound: float) -> dict:
    """Best clockwise origin-centred circle and Purcell square by exact efficiency d/S over
    amplitudes [0.05, bound] rad: the best of AMPLITUDE_SAMPLES evenly spaced ones, refined by
    a bounded 1-D search between its neighbours. The efficiency has more than one maximum in
    amplitude (at low Re the square's second, beyond the reversal of Δx near 2.1 rad, is the
    higher), so a 1-D search over the whole range alone can stop at the lower one."""
    grid = np.linspace(0.05, bound, AMPLITUDE_SAMPLES)
    out = {}
    for name, make in (
        ("best_circle", lambda a: strokes.circle((0, 0), a)),
        ("best_purcell_square", strokes.purcell_square),
    ):

        def efficiency(a, make=make):
            return exact_evaluation(numeric, coords, make(a), tol)["efficiency"]

        scan = [efficiency(a) for a in grid]
        i = int(np.argmax(scan))
        res = minimize_scalar(
            lambda a, f=efficiency: -f(a),
            bounds=(grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]),
            method="bounded",
            options={"xatol": 1e-4},
        )
        a = float(res.x) if -res.fun > scan[i] else float(grid[i])
        out[name] = {"amplitude": a, **exact_evaluation(numeric, coords, make(a), tol)}
    return out


def towing_coefficient(numeric) -> float:
    """c_tow = Ω₁₁[x, x] at r = 0: longitudinal drag (low Re) or effective mass (high Re) of the
    straight swimmer."""
    return float(numeric.omega(0.0, 0.0)[0, 0])


def winding_numbers(samples: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Winding number of the closed polygon ``samples`` (n, 2) round each of ``points`` (m, 2):
    +1 inside a counterclockwise loop, −1 inside a clockwise one, 2 inside a loop wound twice,
    +1 and −1 in the two lobes of a figure eight (signed crossings of a rightward ray)."""
    a, b = samples, np.roll(samples, -1, axis=0)
    px, py = points[:, :1], points[:, 1:]
    side = (b[:, 0] - a[:, 0]) * (py - a[:, 1]) - (px - a[:, 0]) * (b[:, 1] - a[:, 1])
    up = (a[:, 1] <= py) & (b[:, 1] > py) & (side > 0)
    down = (a[:, 1] > py) & (b[:, 1] <= py) & (side < 0)
    return up.sum(axis=1) - down.sum(axis=1)


def encloses_once(samples: np.ndarray, probes: np.ndarray) -> bool:
    """True if the closed polygon ``samples`` encloses some of ``probes`` and none twice (|w| =
    1 at most): a loop wound k times moves k times as far, a repeat and not a new stroke, while
    a figure eight (regions of both senses) is one stroke; a loop enclosing no probe is none."""
    return bool(np.max(np.abs(winding_numbers(samples, probes))) == 1)


def _probes(bound: float, n: int = 64) -> np.ndarray:
    """n² cell centres covering the square |α_i| ≤ bound, where strokes' winding is probed."""
    axis = (np.arange(n) + 0.5) / n * 2 * bound - bound
    return np.stack(np.meshgrid(axis, axis, indexing="ij"), axis=-1).reshape(-1, 2)


def region_starts(table: HeightTable, bound: float, order: int) -> list[np.ndarray]:
    """Starts for the largest Δx within |α_i| ≤ bound, from where DA'_x has one sign.

    Δx ≈ ∬ w DA'_x over the plane (w the stroke's winding number, |w| ≤ 1 for one stroke), so
    the ideal stroke runs clockwise round the negative regions and anticlockwise round the
    positive ones, crossing itself between them. The starts: the largest region of each sign
    alone, joined by a bridge to each region of the other sign, and to all of them; each loop
    is the outer zero contour (contourpy) of the sign region cut to the limit (its holes are
    the other sign's regions), fitted by least squares with Fourier order ``order`` and
    shrunk into the limit."""
    import contourpy

    axis = np.linspace(-bound, bound, 161)
    a1, a2 = np.meshgrid(axis, axis, indexing="ij")
    h = table.height.ev(a1, a2)
    h = h / max(float(np.max(np.abs(h))), 1e-300)
    outside = np.maximum(np.abs(a1), np.abs(a2)) - bound * (1 - LIMIT_MARGIN)

    def loops(f) -> list[np.ndarray]:
        """Outer boundaries of the regions f < 0, counterclockwise, largest first. contourpy
        runs them clockwise (f < 0 on the right) and the holes in them (islands of the other
        sign, which have loops of their own) counterclockwise: holes are left out."""
        out = []
        for line in contourpy.contour_generator(axis, axis, f.T).lines(0.0):
            if len(line) > 8 and np.allclose(line[0], line[-1]):
                x, y = line[:-1, 0], line[:-1, 1]
                area = 0.5 * (np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
                if area < 0:
                    out.append((-area, line[-2::-1]))
        return [loop for _, loop in sorted(out, key=lambda t: -t[0])]

    positive = loops(np.maximum(-h, outside))  # anticlockwise round DA'_x > 0: +Δx
    negative = [loop[::-1] for loop in loops(np.maximum(h, outside))]  # clockwise round < 0
    curves = []
    for main, other in ((positive, negative), (negative, positive)):
        if main:
            joined = main[0]
            for loop in other:
                curves.append(_bridge(main[0], loop))
                joined = _bridge(joined, loop)
            curves += [main[0], joined] if other else [main[0]]
    return [_fit(c, order, bound) for c in curves]


def _bridge(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """One closed polygon: along a, over to b at their nearest points, round b, back, on."""
    d = np.linalg.norm(a[:, None] - b[None], axis=-1)
    i, j = np.unravel_index(np.argmin(d), d.shape)
    return np.concatenate([a[: i + 1], b[j:], b[: j + 1], a[i:]])


def _fit(curve: np.ndarray, order: int, bound: float) -> np.ndarray:
    """Least-squares Fourier coefficients (flattened) of a closed polygon traversed at uniform
    arc-length speed, scaled about the origin to stay 10 × LIMIT_MARGIN (relative) inside ±bound."""
    closed = np.vstack([curve, curve[:1]])
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(closed, axis=0), axis=1))])
    t = np.arange(N_T) / N_T
    z = np.column_stack([np.interp(t * s[-1], s, closed[:, k]) for k in (0, 1)])
    c = np.linalg.lstsq(fourier_basis(order, t)[0], z, rcond=None)[0]
    inner = bound * (1 - 10 * LIMIT_MARGIN)
    return (c * min(1.0, inner / float(np.max(joint_peak(c))))).ravel()


#: a loop is pinched (a visible waist, as Tam & Hosoi's "peanut") when it leaves more than this
#: fraction of its convex hull's area uncovered; a curvature sign test alone flags ripples of
#: a truncated Fourier series (measured: deficits of 1e-5 in strokes that look convex)
PINCHED = 0.01


def is_crossed(samples: np.ndarray) -> bool:
    """True if the closed curve encloses shapes in both senses (it crosses itself, as a
    figure eight does)."""
    w = winding_numbers(samples, _probes(1.01 * float(np.max(np.abs(samples))), 128))
    return bool(w.max() > 0 > w.min())


def hull_deficit(samples: np.ndarray) -> float:
    """1 − (area enclosed by the closed sampled curve) / (area of its convex hull): 0 for a
    convex loop, larger the deeper it is pinched. A crossed curve's enclosed area (any
    sense) is counted on a 256² grid (accurate to ~1 %), a simple curve's exactly."""
    from scipy.spatial import ConvexHull

    x, y = samples[:, 0], samples[:, 1]
    if is_crossed(samples):
        reach = float(np.max(np.abs(samples)))
        inside = winding_numbers(samples, _probes(reach, 256)) != 0
        area = np.mean(inside) * (2 * reach) ** 2
    else:
        area = 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
    return float(max(0.0, 1.0 - area / ConvexHull(samples).volume))


def is_pinched(samples: np.ndarray) -> bool:
    """True if the closed curve is pinched: simple, with a hull deficit over :data:`PINCHED`."""
    return not is_crossed(samples) and hull_deficit(samples) > PINCHED


def principal_axes(samples: np.ndarray) -> dict:
    """Orientation of the major axis (deg from the α1 axis, in [−90, 90]; ±90 is the α2 axis)
    and aspect ratio (major/minor, ≥ 1) of a closed curve's samples, from their scatter matrix
    C (the covariance times the sample count; both figures are scale-free):
    tilt = ½ atan2(2 C₁₂, C₁₁ − C₂₂), aspect = √(λ_max/λ_min)."""
    c = samples - samples.mean(axis=0)
    scatter = c.T @ c
    small, large = np.linalg.eigvalsh(scatter)
    tilt = 0.5 * np.arctan2(2 * scatter[0, 1], scatter[0, 0] - scatter[1, 1])
    return {"tilt_deg": float(np.degrees(tilt)), "aspect": float(np.sqrt(large / small))}


def describe(
    numeric, coords, coeffs: np.ndarray, estimate: dict, tol: float, c_tow: float, run: dict
) -> dict:
    """The JSON record of one optimum: coefficients, exact and estimated figures, samples."""
    stroke = to_stroke(coeffs)
    exact = exact_evaluation(numeric, coords, stroke, tol)
    samples = stroke.position(np.arange(256) / 256)
    return {
        "coefficients": {
            "mean": stroke.mean.tolist(),
            "cos": stroke.cos.tolist(),
            "sin": stroke.sin.tolist(),
        },
        **exact,
        "dimensionless_efficiency": c_tow * exact["efficiency"] ** 2,
        "estimate": estimate,
        "iterations": run["iterations"],
        "start_reach": run["start_reach"],
        "wall_time": run["wall_time"],
        "pinched": is_pinched(samples),
        "crossed": is_crossed(samples),
        "hull_deficit": hull_deficit(samples),
        "principal_axes": principal_axes(samples),
        "samples": samples.tolist(),
    }
