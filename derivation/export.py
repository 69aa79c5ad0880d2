"""`swimgeom codegen`: write the generated C99, numpy and JavaScript evaluators to files.

Its own module so that the workflow's codegen step depends on what it runs, not on the
`inspect` command beside it (SymPy is imported by the command, not here).
"""

import argparse
from pathlib import Path

from .parameters import REGIMES, resolve, structure


def codegen(args: argparse.Namespace) -> int:
    from swimgeom.files.write import check_writable, write_atomic

    from .codegen import c_prefix, generate_c, generate_js
    from .numeric import evaluator_source
    from .swimmer import derive

    out = Path(args.out)
    # the default variant of each regime; every target checked before any work
    prefixes = {r: c_prefix(structure(r, resolve(r))) for r in args.regime or REGIMES}
    for prefix in prefixes.values():
        for ext in ("h", "c", "py", "js"):
            check_writable(out / f"{prefix}.{ext}")
    for regime, prefix in prefixes.items():
        d = derive(regime)
        header, source = generate_c(d)
        write_atomic(out / f"{prefix}.h", header)
        write_atomic(out / f"{prefix}.c", source)
        write_atomic(out / f"{prefix}.py", evaluator_source(regime, d.variant))
        write_atomic(out / f"{prefix}.js", generate_js(d))
        print(f"wrote {out / prefix}.h, .c, .py (numpy) and .js (the explorer's)")
    return 0


def add_command(sub: argparse._SubParsersAction) -> None:
    c = sub.add_parser("codegen", help="write the generated C99, numpy and JavaScript evaluators")
    c.add_argument("--out", default="results/codegen", help="output folder (default %(default)s)")
    c.add_argument("--regime", action="append", choices=REGIMES, help="default: both")
    c.set_defaults(func=codegen)
