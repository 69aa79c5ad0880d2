"""`swimgeom optimize | fields | sweep | …`: the model stage's steps (the workflow calls these)."""

import argparse
import json
import os
from pathlib import Path

import numpy as np

from swimgeom.derivation.parameters import (
    PARAMETERS,
    REGIMES,
    ParameterError,
    canonical,
    check_regime,
    check_tolerance,
    parse_params,
)
from swimgeom.files.write import check_writable

from . import analysis, explorer_data, formats, gait, strokes, study
from .connection import connection, is_numeric
from .fields import Grid
from .options import amplitudes, shape_pair

#: peak memory of the coordinate optimization per grid node (measured: 14–15 kB at 201²–401²)
OPTIMIZE_BYTES_PER_NODE = 16_000
#: a stroke file larger than this is refused before it is parsed
MAX_STROKE_BYTES = 8 * 2**20
#: Magnus intervals a stroke file's integration may use in all (a few seconds here)
MAX_STROKE_INTERVALS = 2**21


def _params(args, *outputs: str) -> dict:
    """Every parameter of the regime (defaults filled in, so files made here and by the
    workflow record the same), validated now, with the outputs checked writable: a bad value
    or path fails before any work."""
    check_regime(args.regime)
    params = canonical(args.regime, **parse_params(args.param))
    if params.get("drag_model") == "kinematic_snake":
        raise ParameterError(
            "drag_model=kinematic_snake is singular wherever alpha1 = alpha2, a line through "
            "every shape grid, so the grid-based steps cannot use it; evaluate it off that line "
            "with `swimgeom inspect low_re --param drag_model=kinematic_snake --at A1 A2`"
        )
    for out in outputs:
        check_writable(Path(out))
    return params


def _available_memory() -> int:
    try:
        with open("/proc/meminfo") as f:
            info = dict(line.split(":", 1) for line in f)
        return int(info["MemAvailable"].split()[0]) * 1024
    except (OSError, KeyError, ValueError):
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


def _optimization_grid(points: int, half_width: float) -> Grid:
    """The optimization grid, refused up front if it is too small for the bicubic β or would
    not fit in memory."""
    if points < 4:
        raise ParameterError(
            f"--points {points}: optimized coordinates need at least 4 nodes per axis "
            "(their β is a bicubic spline)"
        )
    need, have = OPTIMIZE_BYTES_PER_NODE * points**2, _available_memory()
    if need > have:
        fits = int((have / OPTIMIZE_BYTES_PER_NODE) ** 0.5)
        raise ParameterError(
            f"--points {points}: the optimization needs about {need / 2**30:.3g} GiB "
            f"(≈{OPTIMIZE_BYTES_PER_NODE // 1000} kB per node), {have / 2**30:.3g} GiB are "
            f"available: use at most {fits} points"
        )
    return Grid(points, half_width)


def _params_and_coordinates(args, *outputs: str):
    """Validated parameters, the optimized coordinates made for them (--coordinates) and the
    --table connection (None for the closed forms), all checked before any work."""
    params = _params(args, *outputs)
    numeric = _table(args, params)
    return params, formats.load_coordinates(Path(args.coordinates), args.regime, params), numeric


def _table(args, params: dict):
    """The --table file's connection for the coupled models (None for the closed forms),
    checked against the parameters before any work."""
    if args.table is None and not is_numeric(args.regime, params):
        return None
    return connection(args.regime, params, args.table)


def optimize_cmd(args) -> int:
    params = _params(args, args.out)
    table = _table(args, params)
    limit = np.pi if table is None else table.half_width
    width = limit if args.half_width is None else args.half_width
    if table is not None and width > limit * (1 + 1e-12):
        raise ParameterError(
            f"--half-width {width:g} exceeds the connection table's domain ±{limit:.6g} rad "
            "(shapes beyond it bring the links closer than the table was made for)"
        )
    grid = _optimization_grid(args.points, width)
    analysis.run_optimize(args.regime, params, grid, Path(args.out), table)
    return 0


def fields_cmd(args) -> int:
    params, coords, numeric = _params_and_coordinates(args, args.out)
    Grid(args.points, coords.grid.half_width)  # validated before any work
    analysis.run_fields(args.regime, params, coords, args.points, Path(args.out), numeric)
    return 0


def sweep_cmd(args) -> int:
    amplitudes(args.amplitudes)
    check_tolerance(args.tolerance, "--tolerance")
    params, coords, numeric = _params_and_coordinates(args, args.out, args.summary)
    w = coords.grid.half_width
    amps = amplitudes(args.amplitudes)
    beyond = tuple(float(a) for a in amps if a > w)
    if args.within_grid:
        amps = amps[amps <= w]
        if beyond:
            print(
                f"[swimgeom] {len(beyond)} amplitudes beyond the grid ±{w:.4g} rad left out: "
                + ", ".join(f"{a:g}" for a in beyond)
            )
    else:
        amps = amplitudes(args.amplitudes, w)
    analysis.run_sweep(
        args.regime,
        params,
        coords,
        amps,
        args.tolerance,
        Path(args.out),
        Path(args.summary),
        numeric,
        beyond if args.within_grid else (),
    )
    return 0


def shapes_cmd(args) -> int:
    params, coords, numeric = _params_and_coordinates(args, args.out)
    pairs = [shape_pair(item, coords.grid.half_width) for item in args.shape]
    analysis.run_shapes(args.regime, params, coords, pairs, Path(args.out), numeric)
    return 0


def strokes_cmd(args) -> int:
    check_tolerance(args.tolerance, "--tolerance")
    params, coords, numeric = _params_and_coordinates(args, args.out)
    limit = args.joint_limit
    if args.within_grid and limit > coords.grid.half_width:
        limit = coords.grid.half_width
        print(
            f"[swimgeom] --joint-limit {args.joint_limit:g} lies beyond the grid: the "
            f"maximum-displacement stroke keeps |alpha_i| <= {limit:.6g} rad instead"
        )
    analysis.run_optimal_strokes(
        args.regime,
        params,
        coords,
        args.order,
        limit,
        args.tolerance,
        Path(args.out),
        numeric,
    )
    return 0


def explorer_data_cmd(args) -> int:
    params, coords, numeric = _params_and_coordinates(args, args.out)
    Grid(args.points, coords.grid.half_width)  # validated before any work
    found = json.loads(Path(args.strokes).read_text()) if args.strokes else {}
    if found and (found.get("regime"), found.get("parameters")) != (args.regime, params):
        raise ValueError(
            f"{args.strokes} was made for other parameters than --param: rerun the strokes step"
        )
    if numeric is None:
        numeric = connection(args.regime, params)
    data = explorer_data.export(args.regime, params, numeric, coords, found, args.points)
    explorer_data.write(args.name, data, Path(args.out))
    return 0


def integrate_stroke_cmd(args) -> int:
    """The exact displacement per cycle of a stroke file (the explorer's export), in the
    middle-link frame, as JSON on stdout."""
    check_tolerance(args.tolerance, "--tolerance")
    path = Path(args.file)
    if path.stat().st_size > MAX_STROKE_BYTES:
        raise ValueError(f"{path} is larger than {MAX_STROKE_BYTES // 2**20} MiB: not a stroke")
    try:
        record = json.loads(path.read_text())
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ValueError(f"{path} is not JSON: {exc}") from None
    if not isinstance(record, dict) or record.get("swimgeom_stroke") != 1:
        raise ValueError(f'{path} is not a swimgeom stroke file (no "swimgeom_stroke": 1)')
    regime = check_regime(record.get("regime"))
    given = record.get("parameters", {})
    if not isinstance(given, dict):
        raise ValueError(f"{path}: parameters must be an object")
    params = canonical(regime, **given)
    stroke = strokes.from_record(record.get("stroke"))
    numeric = connection(regime, params, args.table)
    length = params["length"]
    # bounded work whatever the file holds: at most ~2²¹ Magnus intervals in all
    pieces = len(stroke.breaks) - 1
    res = gait.integrate(
        gait.original_frame(numeric),
        stroke,
        tol=args.tolerance * length,
        max_intervals=max(256, MAX_STROKE_INTERVALS // pieces),
    )
    dx, dy, dth = (float(v) for v in res.displacement)
    out = {
        "regime": regime,
        "parameters": params,
        "frame": "middle link",
        "displacement": [dx / length, dy / length, dth],
        "tolerance": args.tolerance,
    }
    print(json.dumps(out))
    return 0


def study_point_cmd(args) -> int:
    check_tolerance(args.tolerance, "--tolerance")
    params = _params(args, args.out)
    missing = [k for k in args.varied if k not in params]
    if missing:
        raise ParameterError(f"--varied {missing[0]}: not a {args.regime} parameter")
    unused = [k for k in args.varied if params[k] is None]  # no value: this model lacks it
    if unused:
        raise ParameterError(
            f"--varied {unused[0]}: the {args.regime} model with "
            f"hydrodynamics={params['hydrodynamics']} has none"
        )
    given = {k: params[k] for k in dict.fromkeys(args.varied)}  # resolved, in study order
    groups = [g.strip() for g in args.quantities.split(",")]
    unknown = [g for g in groups if g not in study.QUANTITIES]
    if unknown:
        raise ParameterError(
            f"--quantities {unknown[0]!r}: expected some of {', '.join(study.QUANTITIES)}"
        )
    settings = {
        "optimization_points": args.points,
        "half_width": args.half_width,
        "amplitudes": args.amplitudes,
        "tolerance": args.tolerance,
        "stroke_order": args.order,
        "joint_limit": args.joint_limit,
        "height_points": args.height_points,
        "table_points": args.table_points,
    }
    _optimization_grid(args.points, args.half_width)
    amplitudes(args.amplitudes, args.half_width)
    amplitudes(str(args.joint_limit), args.half_width)
    study.run_point(args.regime, params, given, groups, settings, Path(args.out))
    return 0


def study_table_cmd(args) -> int:
    for out in (args.out, args.meta):
        check_writable(Path(out))
    study.run_table([Path(p) for p in args.points], args.along, Path(args.out), Path(args.meta))
    return 0


def _common(p: argparse.ArgumentParser, coordinates: bool = True) -> None:
    p.add_argument("regime", choices=REGIMES)
    p.add_argument(
        "--param",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="a model parameter (repeat for more); "
        + "; ".join(f"{r}: {', '.join(PARAMETERS[r])}" for r in REGIMES),
    )
    p.add_argument(
        "--table",
        type=Path,
        help="connection_table.npz made by `swimgeom table` (hydrodynamics=coupled|decoupled)",
    )
    if coordinates:
        p.add_argument(
            "--coordinates",
            required=True,
            help="optimized_coordinates.npz made by `swimgeom optimize` for the same parameters",
        )


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("optimize", help="optimized coordinates β(r) on a grid")
    _common(p, coordinates=False)
    p.add_argument(
        "--points", type=int, default=31, help="grid nodes per axis (default %(default)s)"
    )
    p.add_argument(
        "--half-width",
        type=float,
        help="grid range ±W rad (default π, or the connection table's domain)",
    )
    p.add_argument("--out", required=True, help="optimized_coordinates .npz to write")
    p.set_defaults(func=optimize_cmd)

    f = sub.add_parser("fields", help="connection fields and height functions, both coordinates")
    _common(f)
    f.add_argument(
        "--points",
        type=int,
        default=61,
        help="evaluation grid nodes per axis (default %(default)s)",
    )
    f.add_argument("--out", required=True, help="fields .npz to write")
    f.set_defaults(func=fields_cmd)

    h = sub.add_parser("shapes", help="swimmer link positions at shapes, both frames (figures)")
    _common(h)
    h.add_argument("--shape", action="append", required=True, metavar="ALPHA1,ALPHA2")
    h.add_argument("--out", required=True, help="JSON file of link positions")
    h.set_defaults(func=shapes_cmd)

    o = sub.add_parser("strokes", help="optimal strokes (efficiency, max displacement, ellipse)")
    _common(o)
    o.add_argument("--order", type=int, default=4, help="Fourier order (default %(default)s)")
    o.add_argument(
        "--joint-limit",
        type=float,
        default=1.5,
        help="|α_i| bound for max displacement (default %(default)s)",
    )
    o.add_argument(
        "--within-grid",
        action="store_true",
        help="a joint limit beyond the grid becomes the grid's half-width instead of an error",
    )
    o.add_argument(
        "--tolerance",
        type=float,
        default=1e-10,
        help="relative tolerance of the exact re-integration of each stroke (default %(default)s)",
    )
    o.add_argument("--out", required=True, help="JSON file of the strokes found")
    o.set_defaults(func=strokes_cmd)

    s = sub.add_parser("sweep", help="Purcell amplitude sweep (paper §6.1)")
    _common(s)
    s.add_argument(
        "--amplitudes",
        default="0:2.25:0.125",
        help="START:STOP:STEP (inclusive) or a list a1,a2,… in radians (default %(default)s)",
    )
    s.add_argument(
        "--tolerance",
        type=float,
        default=1e-10,
        help="relative tolerance of the gait integration, in body lengths (default %(default)s)",
    )
    s.add_argument(
        "--within-grid",
        action="store_true",
        help="leave out amplitudes beyond the grid (listed in the summary) instead of refusing",
    )
    s.add_argument("--out", required=True, help="CSV table, one row per amplitude")
    s.add_argument("--summary", required=True, help="JSON summary (peak, reversal, BVI errors)")
    s.set_defaults(func=sweep_cmd)

    e = sub.add_parser("explorer-data", help="a case's tabulated grids for the web explorer")
    _common(e)
    e.add_argument("--strokes", help="optimal_strokes.json of the same case (optional)")
    e.add_argument("--name", required=True, help="the case's name in the page")
    e.add_argument(
        "--points", type=int, default=61, help="grid nodes per axis (default %(default)s)"
    )
    e.add_argument("--out", required=True, help="data script (.js) to write")
    e.set_defaults(func=explorer_data_cmd)

    i = sub.add_parser(
        "integrate-stroke", help="exact displacement per cycle of a stroke file (JSON)"
    )
    i.add_argument("file", help="stroke JSON, e.g. exported by the explorer")
    i.add_argument(
        "--table",
        type=Path,
        help="connection_table.npz of a coupled or decoupled model (results/<case>/)",
    )
    i.add_argument(
        "--tolerance", type=float, default=1e-10, help="integration tolerance (default %(default)s)"
    )
    i.set_defaults(func=integrate_stroke_cmd)

    q = sub.add_parser("study-point", help="the quantities of one design of a study")
    _common(q, coordinates=False)
    q.add_argument(
        "--varied",
        action="append",
        default=[],
        metavar="NAME",
        help="a parameter the study varies: a column of its table, in this order (repeat)",
    )
    q.add_argument(
        "--quantities",
        default=",".join(study.QUANTITIES),
        help=f"comma-separated groups of {', '.join(study.QUANTITIES)} (default all)",
    )
    q.add_argument(
        "--points",
        type=int,
        default=31,
        help="optimized-coordinate grid nodes (default %(default)s)",
    )
    q.add_argument("--half-width", type=float, default=np.pi, help="grid range ±W rad (default π)")
    q.add_argument(
        "--amplitudes",
        default="0.125:3.125:0.125",
        help="Purcell samples, rad (default %(default)s)",
    )
    q.add_argument(
        "--tolerance", type=float, default=1e-10, help="integration tolerance (default %(default)s)"
    )
    q.add_argument(
        "--order",
        type=int,
        default=4,
        help="Fourier order of optimal strokes (default %(default)s)",
    )
    q.add_argument(
        "--joint-limit",
        type=float,
        default=1.5,
        help="max-displacement |α_i| bound (default %(default)s)",
    )
    q.add_argument(
        "--height-points",
        type=int,
        default=81,
        help="strokes' height table nodes (default %(default)s)",
    )
    q.add_argument(
        "--table-points",
        type=int,
        default=13,
        help="coupled models: connection table nodes (default %(default)s)",
    )
    q.add_argument("--out", required=True, help="JSON file of the point")
    q.set_defaults(func=study_point_cmd)

    t = sub.add_parser("study-table", help="a study's table from its point files")
    t.add_argument("points", nargs="+", help="point JSON files, in the table's order")
    t.add_argument("--along", help="parameter along which each quantity's optimum is located")
    t.add_argument("--out", required=True, help="table CSV to write")
    t.add_argument("--meta", required=True, help="sidecar JSON: units, descriptions, optima")
    t.set_defaults(func=study_table_cmd)
