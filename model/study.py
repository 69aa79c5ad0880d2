"""Design studies: the quantities of one swimmer design (a study point), and the optimum of
each quantity along one parameter of a study's table.

A point is evaluated from scratch with the same model code as the paper's cases: the
connection, optimized coordinates on a grid, the Purcell sweep refined at its peak and
reversal (:mod:`.purcell`), and optimal strokes (:mod:`.optimal`) re-evaluated by exact SE(2)
integration. Lengths are in body lengths (divided by the swimmer length).
"""

import csv
import io
import json
import time
from pathlib import Path

import numpy as np

from swimgeom.derivation.parameters import PARAMETERS, resolve
from swimgeom.files.progress import progress
from swimgeom.files.write import write_atomic, write_json

from . import optimal, purcell
from .connection import connection, is_numeric
from .coordinates import optimize
from .fields import Grid
from .options import amplitudes as parse_amplitudes

#: the groups of quantities a study can ask for, each with its columns: (unit, description)
QUANTITIES: dict[str, dict[str, tuple[str, str]]] = {
    "purcell": {
        "purcell_peak_dx": ("L", "largest net Δx per cycle of the Purcell square"),
        "purcell_peak_amplitude": ("rad", "square half-width a of that peak"),
        "purcell_peak_amplitude_accuracy": ("rad", "measured accuracy of the peak amplitude"),
        "purcell_reversal_amplitude": (
            "rad",
            "first a beyond the peak where Δx changes sign (empty: none within the sweep)",
        ),
        "bvi_error_at_1rad": (
            "1",
            "relative error of the optimized-frame BVI estimate of Δx for the square a = 1 rad",
        ),
    },
    "efficient_stroke": {
        "efficient_stroke_d_over_s": (
            "L per unit metric length",
            "most efficient stroke: net translation per cycle d over metric path length S",
        ),
        "efficient_stroke_distance": ("L", "its net translation per cycle d"),
    },
    "max_displacement_stroke": {
        "max_displacement_distance": (
            "L",
            "net translation per cycle d = |(Δx, Δy)| of the stroke of largest Δx within the "
            "joint limit |α_i| ≤ joint_limit that a multi-start local search finds",
        ),
    },
}
#: how many of the maximum-displacement search's best local optima (by the Δx estimate) are
#: integrated exactly: near-equal optima of the estimate differ in their exact d by more than
#: they differ in the estimate
RERANKED = 6
#: the quantities an optimum is located for (the others describe the point)
OPTIMIZED = ("purcell_peak_dx", "efficient_stroke_d_over_s", "max_displacement_distance")


def columns(groups) -> dict[str, tuple[str, str]]:
    """The quantity columns of the requested groups, in the order of :data:`QUANTITIES`."""
    return {k: v for g in QUANTITIES if g in groups for k, v in QUANTITIES[g].items()}


def evaluate(regime: str, params: dict, groups, settings: dict, progress=progress) -> dict:
    """The quantities (``groups`` of :data:`QUANTITIES`) of one design, and the wall time of
    each part (s). ``settings``: optimization_points, half_width (rad), amplitudes (the
    sweep's samples, START:STOP:STEP), tolerance (body lengths), stroke_order, joint_limit
    (rad), height_points (the strokes' height-function table), table_points (the coupled
    and decoupled models' connection table). A coupled model's domain caps the shape range,
    the sweep and the joint limit."""
    timing, out = {}, {}
    clock = time.perf_counter()

    def lap(name: str) -> None:
        nonlocal clock
        now = time.perf_counter()
        timing[name] = now - clock
        clock = now

    length = float(resolve(regime, **params)["length"])
    tol = settings["tolerance"]
    numeric, half_width = _connection(regime, params, settings)
    coords = optimize(numeric, Grid(settings["optimization_points"], half_width))
    lap("connection_and_coordinates")
    if "purcell" in groups:
        a = parse_amplitudes(settings["amplitudes"])
        a = a[a <= half_width]  # a coupled model's domain may end before the sweep does
        dx = [purcell.displacement(numeric, x, length, tol)[0] for x in a]
        lap("purcell_samples")
        peak, zero = purcell.refine(
            a, dx, lambda x, t: purcell.displacement(numeric, x, length, t), tol
        )
        lap("purcell_refine")
        at_one = purcell.displacement(numeric, 1.0, length, tol)[0]
        estimate = purcell.bvi(coords, numeric, 1.0, length, tol)[0]
        lap("bvi_at_1rad")
        out.update(
            purcell_peak_dx=None if peak is None else peak.value,
            purcell_peak_amplitude=None if peak is None else peak.amplitude,
            purcell_peak_amplitude_accuracy=None if peak is None else peak.accuracy,
            purcell_reversal_amplitude=None if zero is None else zero.amplitude,
            bvi_error_at_1rad=abs(estimate - at_one) / abs(at_one),
        )
        progress(
            f"Purcell peak Δx = {out['purcell_peak_dx']} at a = {out['purcell_peak_amplitude']}"
        )
    strokes = [g for g in ("efficient_stroke", "max_displacement_stroke") if g in groups]
    if strokes:
        table = optimal.height_table(numeric, coords, settings["height_points"])
        lap("height_table")
    plans = {
        "efficient_stroke": ("efficiency", 0.999 * half_width),
        "max_displacement_stroke": ("displacement", min(settings["joint_limit"], half_width)),
    }
    for group in strokes:
        kind, bound = plans[group]
        objective = optimal.StrokeObjective(numeric, table, settings["stroke_order"])
        run = optimal.optimize_stroke(objective, kind, bound)
        ranked = run["candidates"][: RERANKED if kind == "displacement" else 1]
        evaluated = [
            optimal.exact_evaluation(numeric, coords, optimal.to_stroke(c), tol * length)
            for c in ranked
        ]
        key = "distance" if kind == "displacement" else "efficiency"
        exact = max(evaluated, key=lambda e: e[key])
        lap(group)
        if group == "efficient_stroke":
            out["efficient_stroke_d_over_s"] = exact["efficiency"] / length
            out["efficient_stroke_distance"] = exact["distance"] / length
        else:
            out["max_displacement_distance"] = exact["distance"] / length
        progress(f"{group}: {kind} optimum, exact d/S = {exact['efficiency']:.6g}")
    return {"quantities": out, "timing": timing}


def _connection(regime: str, params: dict, settings: dict):
    """The point's connection and shape range: the closed form on ``half_width``, or for the
    coupled and decoupled models a Chebyshev table of ``table_points`` nodes per axis built for
    the point (:mod:`swimgeom.hydrodynamics.table`), on its domain where that is narrower."""
    if not is_numeric(regime, params):
        return connection(regime, params), settings["half_width"]
    from swimgeom.hydrodynamics.table import TabulatedSwimmer, build

    table = build(regime, params, settings["table_points"], workers=1)
    numeric = TabulatedSwimmer(table, regime, params)
    return numeric, min(settings["half_width"], numeric.half_width)


def optimum(x, y) -> dict | None:
    """Maximum of a quantity y sampled at x > 0 (one row of a study along a parameter): the
    vertex of the parabola in log x through the sampled maximum and its two neighbours, with
    its accuracy measured as the largest distance to the maximum of a cubic through four
    samples round it (the neighbours and one more on either side). None if the maximum is at
    an end, a value is missing or there are fewer than four samples."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if np.any(~np.isfinite(y)) or len(x) < 4:
        return None
    i = int(np.argmax(y))
    if not 0 < i < len(x) - 1:
        return None
    u = np.log(x)
    parabola = np.polyfit(u[i - 1 : i + 2], y[i - 1 : i + 2], 2)
    vertex = -parabola[1] / (2 * parabola[0])
    fine = np.linspace(u[i - 1], u[i + 1], 2001)
    deviations = []
    for four in (slice(i - 2, i + 2), slice(i - 1, i + 3)):
        if four.start >= 0 and four.stop <= len(x):
            cubic = np.polyfit(u[four], y[four], 3)
            deviations.append(abs(np.exp(fine[np.argmax(np.polyval(cubic, fine))] - vertex) - 1))
    return {
        "argmax": float(np.exp(vertex)),
        "max": float(np.polyval(parabola, vertex)),
        "relative_accuracy": float(max(deviations)),
    }


def cell(v) -> str:
    """A parameter or quantity value as text: numbers by repr of their float (2 → '2.0'),
    None empty, anything else as it is. Point names and table cells both use it."""
    if v is None:
        return ""
    return repr(float(v)) if isinstance(v, int | float) and not isinstance(v, bool) else str(v)


def run_point(regime: str, params: dict, given: dict, groups, settings: dict, out: Path) -> dict:
    """Evaluate one point and write its JSON: {"regime", "parameters" (all, resolved),
    "point" (the study's own values), "settings", "quantities", "timing"}."""
    t0 = time.perf_counter()
    result = evaluate(regime, params, groups, settings, progress)
    record = {
        "regime": regime,
        "parameters": params,
        "point": given,
        "varied": list(given),
        "settings": settings,
        "quantity_groups": list(groups),
        **result,
    }
    write_json(out, record)
    progress(f"study point {_cell_list(given)} in {time.perf_counter() - t0:.2f} s → {out}")
    return record


#: what the table step reads of a point file (:func:`run_point` writes these and more)
POINT_KEYS = frozenset({"regime", "point", "varied", "settings", "quantity_groups", "quantities"})


def _read_point(path: Path) -> dict:
    try:
        record = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise ValueError(f"study point {path}: cannot be read ({exc})") from None
    if (
        not isinstance(record, dict)
        or not POINT_KEYS <= set(record)
        or not all(isinstance(record[k], dict) for k in ("point", "settings", "quantities"))
        or not all(isinstance(record[k], list) for k in ("varied", "quantity_groups"))
    ):
        raise ValueError(f"study point {path}: not a point file of `swimgeom study-point`")
    if set(record["point"]) != set(record["varied"]):
        raise ValueError(
            f"study point {path}: its values {sorted(record['point'])} are not those of the "
            f"parameters it varies {record['varied']}"
        )
    if not set(columns(record["quantity_groups"])) <= set(record["quantities"]):
        raise ValueError(f"study point {path}: values missing for its quantity groups' columns")
    return record


def _cell_list(given: dict) -> str:
    return ", ".join(f"{k}={cell(v)}" for k, v in given.items())


def run_table(points: list[Path], along: str | None, out: Path, meta_out: Path) -> None:
    """The tidy table of a study (one row per point file, in the order given: its varied
    parameters, then its quantities) and its sidecar JSON: the columns' units and
    descriptions, and the optimum of each quantity of :data:`OPTIMIZED` along ``along`` for
    each combination of the other varied parameters. Deterministic: the same point files give
    the same bytes."""
    records = [_read_point(Path(p)) for p in points]
    if not records:
        raise ValueError("a study table needs at least one point")
    first = records[0]
    varied = first["varied"]
    groups = first["quantity_groups"]
    for path, r in zip(points, records, strict=True):
        if r["varied"] != varied or r["quantity_groups"] != groups:
            raise ValueError(f"{path} is a point of another study (it varies {r['varied']})")
        if r["settings"] != first["settings"] or r["regime"] != first["regime"]:
            raise ValueError(f"{path} was computed with other settings than {points[0]}")
    quantities = columns(groups)
    text = io.StringIO()
    w = csv.writer(text, lineterminator="\n")
    w.writerow([*varied, *quantities])
    for r in records:
        w.writerow(
            [cell(r["point"][k]) for k in varied] + [cell(r["quantities"][q]) for q in quantities]
        )
    meta = {
        "regime": first["regime"],
        "settings": first["settings"],
        "columns": {
            **{k: {"unit": _unit(first["regime"], k), "description": "parameter"} for k in varied},
            **{q: {"unit": u, "description": d} for q, (u, d) in quantities.items()},
        },
        "optimum_along": along,
        "optima": [] if along is None else _optima(records, varied, along, quantities),
    }
    write_atomic(out, text.getvalue())
    write_json(meta_out, meta)
    progress(f"study table of {len(records)} points → {out}")


def _unit(regime: str, name: str) -> str:
    return PARAMETERS[regime][name].unit


def _optima(records: list[dict], varied: list[str], along: str, quantities) -> list[dict]:
    others = [k for k in varied if k != along]
    default = PARAMETERS[records[0]["regime"]][along].default
    rows = []
    slices: dict[tuple, list[dict]] = {}
    for r in records:
        slices.setdefault(tuple(r["point"][k] for k in others), []).append(r)
    for key, members in slices.items():
        members = sorted(members, key=lambda r: float(r["point"][along]))
        x = [float(r["point"][along]) for r in members]
        for q in OPTIMIZED:
            if q not in quantities:
                continue
            y = [r["quantities"][q] for r in members]
            values = [np.nan if v is None else v for v in y]
            found = optimum(x, values)
            at_default = next((v for xi, v in zip(x, y, strict=True) if xi == default), None)
            i = int(np.nanargmax(values)) if not np.all(np.isnan(values)) else None
            best = found["max"] if found else (None if i is None else values[i])
            rows.append(
                {
                    **dict(zip(others, key, strict=True)),
                    "quantity": q,
                    "sampled_argmax": None if i is None else x[i],
                    "argmax": found and found["argmax"],
                    "max": best,
                    "relative_accuracy": found and found["relative_accuracy"],
                    "at_default": at_default,
                    "gain_over_default": (
                        None if at_default in (None, 0) or best is None else best / at_default - 1
                    ),
                }
            )
    return rows
