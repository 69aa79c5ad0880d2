"""`swimgeom table`: a coupled connection on a Chebyshev grid (the workflow's step)."""

import argparse
import json
from pathlib import Path

from swimgeom.derivation.parameters import (
    PARAMETERS,
    REGIMES,
    ParameterError,
    canonical,
    parse_params,
)
from swimgeom.files.write import check_writable


def table_cmd(args) -> int:
    from swimgeom.model.formats import save_npz

    from .table import build

    params = canonical(args.regime, **parse_params(args.param))
    if params["hydrodynamics"] == "paper":
        raise ParameterError(
            "swimgeom table needs --param hydrodynamics=coupled or decoupled (the paper's "
            "models are closed form)"
        )
    if args.points < 3:
        raise ParameterError(f"--points {args.points}: a Chebyshev table needs at least 3")
    if args.workers is not None and args.workers < 1:
        raise ParameterError(f"--workers {args.workers} must be ≥ 1")
    check_writable(Path(args.out))
    table = build(args.regime, params, args.points, args.workers)
    save_npz(Path(args.out), **table)
    report = json.loads(table["report"])
    print(f"[swimgeom] wrote {args.out}: {json.dumps(report, sort_keys=True)}")
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    t = sub.add_parser("table", help="tabulate a coupled connection (Chebyshev grid)")
    t.add_argument("regime", choices=REGIMES)
    t.add_argument(
        "--param",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="a model parameter (repeat for more); "
        + "; ".join(f"{r}: {', '.join(PARAMETERS[r])}" for r in REGIMES),
    )
    t.add_argument(
        "--points", type=int, default=33, help="Chebyshev nodes per axis (default %(default)s)"
    )
    t.add_argument("--workers", type=int, help="processes (default: all cores)")
    t.add_argument("--out", required=True, help="connection_table.npz to write")
    t.set_defaults(func=table_cmd)
