"""`swimgeom inspect`: look at the derived expressions (`swimgeom codegen` is in `export`).

SymPy is imported by the command, not here: the other subcommands never load it.
"""

import argparse
import json
import math

from . import export
from .parameters import DETERMINES, PARAMETERS, REGIMES, ParameterError, parse_params

FORMATS = ("c", "latex", "pretty", "python", "srepr")


def printer(fmt: str):
    """The SymPy printer of an --format choice."""
    import sympy as sp

    return {
        "pretty": lambda e: sp.pretty(e, use_unicode=True),
        "latex": sp.latex,
        "srepr": sp.srepr,
        "c": lambda e: sp.ccode(e, standard="c99"),
        "python": sp.pycode,
    }[fmt]


def _angle(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"shape angle {text!r} is not a number") from None
    if not abs(value) <= 2 * math.pi:
        raise argparse.ArgumentTypeError(
            f"shape angle {text!r} must be a joint angle in radians, |angle| ≤ 2π"
        )
    return value


def _inspect_numeric(args: argparse.Namespace, params: dict) -> int:
    """inspect for hydrodynamics=coupled|decoupled: the solver at one shape (no closed form)."""
    from swimgeom.hydrodynamics import swimmer

    model = params["hydrodynamics"]
    if args.at is None or args.format is not None or args.entry is not None:
        raise ParameterError(
            f"hydrodynamics={model} has no closed form to print: use --at ALPHA1 ALPHA2 for "
            "its numeric A as JSON (--format and --entry apply to the closed-form models)"
        )
    s = swimmer(args.regime, **params)
    geo, _, resolution, accuracy = s.solve(*args.at)
    record = {"A": (geo.A + 0.0).tolist(), "dA": (geo.dA + 0.0).tolist()}
    if model == "coupled":
        record["resolution"] = int(resolution)
        record["resolution_unit"] = s.RESOLUTION
        record["accuracy"] = None if math.isnan(accuracy) else float(accuracy)
    print(json.dumps(record))
    return 0


def inspect(args: argparse.Namespace) -> int:
    from .parameters import resolve

    params = parse_params(args.param)
    if resolve(args.regime, **params)["hydrodynamics"] != "paper":
        return _inspect_numeric(args, resolve(args.regime, **params))

    if args.at is not None:  # numbers: the generated numpy evaluator, never the decoded SymPy
        from .numeric import numeric_swimmer

        a = numeric_swimmer(args.regime, **params).connection(*args.at)
        print(json.dumps({"A": (a + 0.0).tolist()}))  # + 0.0: no "-0.0"
        return 0

    from .swimmer import COLUMNS, ROWS, derive, entry_index

    args.format = args.format or "pretty"
    d = derive(args.regime, **params)  # validates every name and value first
    # substitute only the symbols the given parameters determine; the rest stay symbolic
    given = {n for name in params for n in DETERMINES[name]}
    values = {s: v for s, v in d.parameter_values().items() if s.name in given}
    if args.regime == "high_re" and "a" not in given:  # the paper's links: a = L
        values[d.symbols["a"]] = d.symbols["L"]
    show = printer(args.format)
    entries = (
        [entry_index(args.entry)] if args.entry else [(i, j) for i in range(3) for j in range(2)]
    )
    for i, j in entries:
        e = d.local_connection[i, j].xreplace(values)
        if args.entry:
            print(show(e))
        else:
            print(f"A[{ROWS[i]}, {COLUMNS[j]}] =\n{show(e)}\n")
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("inspect", help="show the local connection A(r) of a regime")
    p.add_argument("regime", help=f"one of {', '.join(REGIMES)}")
    p.add_argument("--entry", help="ROW,COL of A: 0-based or names (x|y|theta, alpha1|alpha2)")
    p.add_argument("--format", choices=FORMATS, help="printer of the expressions (default pretty)")
    p.add_argument(
        "--param",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="; ".join(f"{r}: {', '.join(PARAMETERS[r])}" for r in REGIMES),
    )
    p.add_argument(
        "--at", nargs=2, type=_angle, metavar=("ALPHA1", "ALPHA2"), help="print numeric A as JSON"
    )
    p.set_defaults(func=inspect)
    export.add_command(sub)
