"""Pipeline steps of the model stage: each reads its inputs and writes one results file
(formats and their readers and writers: :mod:`.formats`). ``numeric`` is the model's
connection (:func:`.connection.connection`; default: the closed form of the regime)."""

import csv
import io
import json
import time
from pathlib import Path

import numpy as np

from swimgeom.derivation.parameters import link_half_lengths, resolve
from swimgeom.files.progress import progress
from swimgeom.files.write import json_text, write_atomic, write_json

from . import estimates, gait, purcell, se2, strokes
from .connection import connection
from .coordinates import OptimizedCoordinates, optimize
from .fields import Grid, original
from .formats import SWEEP_COLUMNS, save_npz, write_coordinates


def swimmer_length(regime: str, params: dict) -> float:
    return float(resolve(regime, **params)["length"])


def run_optimize(
    regime: str, params: dict, grid: Grid, out: Path, numeric=None
) -> OptimizedCoordinates:
    numeric = connection(regime, params) if numeric is None else numeric
    t0 = time.perf_counter()
    oc = optimize(numeric, grid)
    elapsed = time.perf_counter() - t0
    progress(f"{regime}: optimized coordinates on {grid.points}² nodes in {elapsed:.2f} s")
    a1, a2 = grid.mesh()
    poses = numeric.link_poses(a1, a2)
    weights = np.array(link_half_lengths(regime, params))
    weights /= weights.sum()  # links of uniform line density
    com = np.einsum("...ij,i->...j", poses[..., :2], weights)
    mean_angle = poses[..., 2] @ weights
    length = swimmer_length(regime, params)
    check = {
        "rms_beta_xy_minus_centre_of_mass": float(
            np.sqrt(np.mean((oc.beta_x - com[..., 0]) ** 2 + (oc.beta_y - com[..., 1]) ** 2))
            / length
        ),
        "rms_centre_of_mass_offset": float(np.sqrt(np.mean(np.sum(com**2, axis=-1))) / length),
        "rms_beta_theta_minus_mean_orientation": float(
            np.sqrt(np.mean((oc.beta_theta - mean_angle) ** 2))
        ),
        "rms_mean_orientation": float(np.sqrt(np.mean(mean_angle**2))),
    }
    write_coordinates(out, regime, params, oc, com, mean_angle, check)
    progress(f"{regime}: wrote {out}  ({', '.join(f'{k}={v:.3g}' for k, v in check.items())})")
    return oc


def run_fields(
    regime: str,
    params: dict,
    coords: OptimizedCoordinates,
    points: int,
    out: Path,
    numeric=None,
) -> None:
    numeric = connection(regime, params) if numeric is None else numeric
    grid = Grid(points, coords.grid.half_width)
    a1, a2 = grid.mesh()
    orig = original(numeric, a1, a2)
    opt = coords.height_functions(numeric, a1, a2)
    save_npz(
        out,
        alpha=grid.axis,
        fields_original=orig.fields,
        curl_original=orig.curl,
        total_original=orig.total,
        fields_optimized=opt.fields,
        curl_optimized=opt.curl,
        total_optimized=opt.total,
        regime=regime,
        parameters=json.dumps(params, sort_keys=True),
    )
    progress(f"{regime}: wrote {out} ({points}×{points}, ±{grid.half_width:.4g} rad)")


def run_shapes(
    regime: str,
    params: dict,
    coords: OptimizedCoordinates,
    shapes,
    out: Path,
    numeric=None,
) -> None:
    """Link end points at given shapes, in the middle-link frame and in the optimized frame.

    JSON: {"regime", "parameters", "half_lengths" (tail, middle, head), "shapes": [{"alpha",
    "original": {links, com, mean_angle}, "optimized": {...}, "frame": h}]}; links are
    [[x0, y0], [x1, y1]] per link, tail first.
    The optimized view places the optimized frame at the origin with θ = 0.
    """
    numeric = connection(regime, params) if numeric is None else numeric
    halves = link_half_lengths(regime, params)
    items = []
    for a1, a2 in shapes:
        poses = numeric.link_poses(a1, a2)
        h = coords.frame(a1, a2)[0]
        hinv = se2.inverse(h)

        def view(g, poses=poses):
            p = se2.compose(g, poses)
            ends = [
                [
                    (
                        p[i, :2] + s * halves[i] * np.array([np.cos(p[i, 2]), np.sin(p[i, 2])])
                    ).tolist()
                    for s in (-1, 1)
                ]
                for i in range(3)
            ]
            return {
                "links": ends,
                "com": p[:, :2].mean(axis=0).tolist(),
                "mean_angle": float(p[:, 2].mean()),
            }

        items.append(
            {
                "alpha": [float(a1), float(a2)],
                "original": view(np.zeros(3)),
                "optimized": view(hinv),
                "frame": h.tolist(),
            }
        )
    record = {"regime": regime, "parameters": params, "half_lengths": halves, "shapes": items}
    write_json(out, record, indent=1, sort_keys=False)
    progress(f"{regime}: wrote {out} ({len(items)} shapes)")


def purcell_row(
    numeric, coords: OptimizedCoordinates, amplitude: float, tol: float, length: float
) -> dict:
    """One row of the sweep (see module docstring); lengths divided by the swimmer length."""
    stroke = strokes.purcell_square(amplitude)
    true = gait.integrate(gait.original_frame(numeric), stroke, tol=tol * length)
    opt = gait.integrate(coords.body_velocity(numeric), stroke, tol=tol * length)
    c_orig = estimates.area_integral(lambda a, b: original(numeric, a, b).total, stroke)
    c_opt = estimates.area_integral(
        lambda a, b: coords.height_functions(numeric, a, b).total, stroke
    )
    return {
        "amplitude": amplitude,
        "dx": true.displacement[0] / length,
        "dy": true.displacement[1] / length,
        "dtheta": true.displacement[2],
        "bvi_x_original": true.bvi[0] / length,
        "bvi_x_optimized": opt.bvi[0] / length,
        "cbvi_x_original": c_orig[0] / length,
        "cbvi_x_optimized": c_opt[0] / length,
    }


def summarize(rows: list[dict], accuracy_limit: float = 1.0) -> dict:
    """BVI errors for amplitudes ≤ limit, and the sampled peak (the exact peak and reversal
    come from :func:`swimgeom.model.purcell.exact_summary`)."""
    a = np.array([r["amplitude"] for r in rows])
    dx = np.array([r["dx"] for r in rows])
    small = (a > 0) & (a <= accuracy_limit + 1e-12)

    def max_rel(col: str):
        if not np.any(small):
            return None
        est = np.array([r[col] for r in rows])[small]
        return float(np.max(np.abs(est - dx[small]) / np.abs(dx[small])))

    return {
        "sampled_peak_amplitude": float(a[int(np.argmax(dx))]),
        "accuracy_amplitude_limit": accuracy_limit,
        "max_rel_error_bvi_optimized": max_rel("bvi_x_optimized"),
        "max_rel_error_bvi_original": max_rel("bvi_x_original"),
        "max_rel_error_cbvi_original": max_rel("cbvi_x_original"),
        "max_rel_error_cbvi_optimized": max_rel("cbvi_x_optimized"),
    }


def run_sweep(
    regime: str,
    params: dict,
    coords: OptimizedCoordinates,
    amplitudes,
    tol: float,
    out: Path,
    summary_out: Path,
    numeric=None,
    beyond_grid: tuple[float, ...] = (),
) -> list[dict]:
    """The sweep; ``beyond_grid``: configured amplitudes left out because they leave the
    model's grid (recorded in the summary)."""
    numeric = connection(regime, params) if numeric is None else numeric
    length = swimmer_length(regime, params)
    rows = []
    t0 = time.perf_counter()
    for i, a in enumerate(amplitudes, 1):
        rows.append(purcell_row(numeric, coords, float(a), tol, length))
        progress(f"{regime}: Purcell a={a:.4g} ({i}/{len(amplitudes)}) dx={rows[-1]['dx']:+.6f}")
    table = io.StringIO()
    w = csv.DictWriter(table, fieldnames=SWEEP_COLUMNS, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: repr(float(v)) for k, v in r.items()})
    exact = purcell.exact_summary(
        numeric,
        coords,
        [r["amplitude"] for r in rows],
        [r["dx"] for r in rows],
        [r["bvi_x_optimized"] for r in rows],
        length,
    )
    progress(
        f"{regime}: exact peak a = {exact['peak_amplitude']} (±{exact['peak_amplitude_accuracy']}"
        f"), reversal a = {exact['sign_reversal_amplitude']}"
    )
    summary = {
        "regime": regime,
        "parameters": params,
        "tolerance": tol,
        **summarize(rows),
        **exact,
        "amplitudes_beyond_grid": [float(a) for a in beyond_grid],
        "grid_half_width": coords.grid.half_width,
    }
    summary_text = json_text(summary)
    write_atomic(out, table.getvalue())
    write_atomic(summary_out, summary_text)
    progress(
        f"{regime}: sweep of {len(rows)} amplitudes in {time.perf_counter() - t0:.2f} s → {out}"
    )
    return rows


def run_optimal_strokes(
    regime: str,
    params: dict,
    coords: OptimizedCoordinates,
    order: int,
    joint_limit: float,
    tol: float,
    out: Path,
    numeric=None,
) -> dict:
    """Optimal strokes for the objectives of ``optimal`` and the best circle / Purcell square."""
    from . import optimal

    if int(order) != order or order < 1:
        raise ValueError(f"Fourier order must be an integer ≥ 1, got {order!r}")
    if not 0 < joint_limit <= coords.grid.half_width:
        raise ValueError(
            f"joint limit {joint_limit!r} must be in (0, {coords.grid.half_width:g}] "
            "(the coordinate grid)"
        )
    numeric = connection(regime, params) if numeric is None else numeric
    c_tow = optimal.towing_coefficient(numeric)
    t0 = time.perf_counter()
    table = optimal.height_table(numeric, coords)
    progress(f"{regime}: height-function table in {time.perf_counter() - t0:.2f} s")
    w = 0.999 * coords.grid.half_width  # strokes stay strictly inside the coordinate grid
    plans = {
        "efficiency": (order, "efficiency", w),
        "max_displacement": (order, "displacement", joint_limit),
        "best_ellipse": (1, "efficiency", w),
    }
    result = {
        "regime": regime,
        "parameters": params,
        "order": order,
        "joint_limit": joint_limit,
        "c_tow": c_tow,
    }
    objectives = {}
    for name, (k, kind, bound) in plans.items():
        objective = optimal.StrokeObjective(numeric, table, k)
        run = optimal.optimize_stroke(objective, kind, bound)
        dx, s, _, _ = objective.evaluate(run["coefficients"].ravel())
        est = {"dx": float(dx), "pathlength": float(s), "efficiency": float(dx / s)}
        objectives[name] = optimal.describe(
            numeric, coords, run["coefficients"], est, tol, c_tow, run
        )
        rate = run["evaluations"] / run["wall_time"]
        progress(
            f"{regime}: {name}: d = {objectives[name]['distance']:.5f}, "
            f"d/S = {objectives[name]['efficiency']:.5f} (estimate {est['efficiency']:.5f}), "
            f"{run['iterations']} iterations, {run['wall_time']:.2f} s, "
            f"{rate:.0f} objective+gradient evaluations/s"
        )
    result["objectives"] = objectives
    result["comparison"] = optimal.best_circle_and_square(numeric, coords, tol, w)
    write_json(out, result, indent=1, sort_keys=False)
    progress(f"{regime}: wrote {out}")
    return result
