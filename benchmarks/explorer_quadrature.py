"""The accuracy of the explorer data's α1-primitives P = ∫₀^α1 h ds (model/explorer_data.py):
for both regimes' default swimmers (optimized coordinates on 31 nodes, data on 61 points), the
largest error of each primitive, relative to its largest |P|, at several Gauss–Legendre node
counts against 200 nodes. The optimized x, y heights are only as smooth as the bicubic β, so
the rule converges algebraically there. Prints a table; asserts nothing.

    uv run python benchmarks/explorer_quadrature.py
"""

from base64 import b64decode

import numpy as np

from swimgeom.model import explorer_data
from swimgeom.model.connection import connection
from swimgeom.model.coordinates import optimize
from swimgeom.model.fields import Grid

NODES = (12, 24, 32, 47, explorer_data.QUADRATURE_NODES, 64)
REFERENCE = 200


def primitives(numeric, coords, nodes: int) -> dict[str, np.ndarray]:
    t = explorer_data.tables(numeric, coords, 61, nodes)
    return {
        f"{kind} {n}": np.frombuffer(b64decode(t[f"{kind}_primitive"][n]), "<f4")
        for kind in ("curl", "total")
        for n in ("x", "y", "theta")
    }


def main() -> None:
    print(f"largest |P − P_{REFERENCE}| / largest |P_{REFERENCE}| (float32 data: ~6e-8)")
    print(f"{'case':<8} {'primitive':<13}" + "".join(f"{n:>10}" for n in NODES))
    for regime in ("low_re", "high_re"):
        numeric = connection(regime, {})
        coords = optimize(numeric, Grid(31))
        ref = primitives(numeric, coords, REFERENCE)
        runs = {n: primitives(numeric, coords, n) for n in NODES}
        for name, exact in ref.items():
            scale = np.max(np.abs(exact))
            errors = [np.max(np.abs(runs[n][name] - exact)) / scale for n in NODES]
            print(f"{regime:<8} {name:<13}" + "".join(f"{e:>10.1e}" for e in errors))


if __name__ == "__main__":
    main()
