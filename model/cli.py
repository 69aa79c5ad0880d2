"""`swimgeom optimize | fields | sweep`: the model stage's steps (the workflow calls these)."""

import argparse
from pathlib import Path

import numpy as np

from swimgeom.derivation.cli import parse_params
from swimgeom.derivation.parameters import REGIMES, ParameterError, check_regime, resolve

from . import analysis
from .fields import Grid


def _params(args) -> dict:
    """User parameters, validated now so a bad value fails before any work."""
    check_regime(args.regime)
    params = parse_params(args.param)
    resolve(args.regime, **params)
    return params


def amplitudes(text: str) -> np.ndarray:
    """'START:STOP:STEP' (inclusive) or a comma-separated list, radians ≥ 0."""
    try:
        if ":" in text:
            start, stop, step = (float(v) for v in text.split(":"))
            if not step > 0 or stop < start:
                raise ValueError
            values = start + step * np.arange(int(round((stop - start) / step)) + 1)
        else:
            values = np.array([float(v) for v in text.split(",")])
    except ValueError:
        raise ParameterError(
            f"amplitudes {text!r} must be START:STOP:STEP (step > 0) or a list a1,a2,…"
        ) from None
    if not np.all(np.isfinite(values)) or np.any(values < 0):
        raise ParameterError(f"amplitudes {text!r} must be finite and ≥ 0")
    return values


def _params_and_coordinates(args):
    """Validated parameters and the optimized coordinates made for them (--coordinates)."""
    params = _params(args)
    return params, analysis.load_coordinates(Path(args.coordinates), args.regime, params)


def optimize_cmd(args) -> int:
    grid = Grid(args.points, args.half_width)
    analysis.run_optimize(args.regime, _params(args), grid, Path(args.out))
    return 0


def fields_cmd(args) -> int:
    params, coords = _params_and_coordinates(args)
    analysis.run_fields(args.regime, params, coords, args.points, Path(args.out))
    return 0


def sweep_cmd(args) -> int:
    amps = amplitudes(args.amplitudes)
    params, coords = _params_and_coordinates(args)
    if amps.max() > coords.grid.half_width:
        raise ParameterError(
            f"Purcell amplitude {amps.max():g} lies outside the optimized-coordinate grid "
            f"±{coords.grid.half_width:g} rad"
        )
    analysis.run_sweep(
        args.regime, params, coords, amps, args.tolerance, Path(args.out), Path(args.summary)
    )
    return 0


def shapes_cmd(args) -> int:
    params, coords = _params_and_coordinates(args)
    pairs = []
    for item in args.shape:
        try:
            a1, a2 = (float(v) for v in item.split(","))
        except ValueError:
            raise ParameterError(f"--shape {item!r} must be ALPHA1,ALPHA2 in radians") from None
        pairs.append((a1, a2))
    analysis.run_shapes(args.regime, params, coords, pairs, Path(args.out))
    return 0


def strokes_cmd(args) -> int:
    params, coords = _params_and_coordinates(args)
    analysis.run_optimal_strokes(
        args.regime, params, coords, args.order, args.joint_limit, args.tolerance, Path(args.out)
    )
    return 0


def _common(p: argparse.ArgumentParser, coordinates: bool = True) -> None:
    p.add_argument("regime", choices=REGIMES)
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE")
    if coordinates:
        p.add_argument("--coordinates", required=True, help="optimized_coordinates.npz")


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("optimize", help="optimized coordinates β(r) on a grid")
    _common(p, coordinates=False)
    p.add_argument("--points", type=int, default=31, help="grid nodes per axis (default 31)")
    p.add_argument("--half-width", type=float, default=np.pi, help="grid range ±W rad (default π)")
    p.add_argument("--out", required=True)
    p.set_defaults(func=optimize_cmd)

    f = sub.add_parser("fields", help="connection fields and height functions, both coordinates")
    _common(f)
    f.add_argument("--points", type=int, default=61, help="evaluation grid nodes per axis")
    f.add_argument("--out", required=True)
    f.set_defaults(func=fields_cmd)

    h = sub.add_parser("shapes", help="swimmer link positions at shapes, both frames (figures)")
    _common(h)
    h.add_argument("--shape", action="append", required=True, metavar="ALPHA1,ALPHA2")
    h.add_argument("--out", required=True)
    h.set_defaults(func=shapes_cmd)

    o = sub.add_parser("strokes", help="optimal strokes (efficiency, max displacement, ellipse)")
    _common(o)
    o.add_argument("--order", type=int, default=4, help="Fourier order (default 4)")
    o.add_argument(
        "--joint-limit", type=float, default=1.5, help="|α_i| bound for max displacement"
    )
    o.add_argument("--tolerance", type=float, default=1e-10)
    o.add_argument("--out", required=True)
    o.set_defaults(func=strokes_cmd)

    s = sub.add_parser("sweep", help="Purcell amplitude sweep (paper §6.1)")
    _common(s)
    s.add_argument("--amplitudes", default="0:2.25:0.125")
    s.add_argument("--tolerance", type=float, default=1e-10)
    s.add_argument("--out", required=True)
    s.add_argument("--summary", required=True)
    s.set_defaults(func=sweep_cmd)
