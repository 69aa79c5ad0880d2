"""Benchmark of the model stage (issue 3). Prints figures; asserts nothing.

Coordinate optimization cost against grid size (the 31×31 case is the baseline for the growth
ratios), and the whole Purcell sweep (19 amplitudes, both frames, both regimes, 1e-10).

    uv run python benchmarks/model_speed.py
"""

import time

import numpy as np

from swimgeom.derivation import derive
from swimgeom.model import analysis
from swimgeom.model.coordinates import optimize
from swimgeom.model.fields import Grid


def main() -> None:
    models = {r: derive(r).numeric() for r in ("low_re", "high_re")}
    print("coordinate optimization (low_re), seconds, best of 3:")
    print("| grid | nodes | time (s) | × 31² time |")
    print("|---|---|---|---|")
    base = None
    coords = {}
    for n in (31, 51, 101, 151):
        best = min(_timed(lambda n=n: optimize(models["low_re"], Grid(n))) for _ in range(3))
        base = base or best
        print(f"| {n}×{n} | {n * n} | {best:.3f} | {best / base:.1f} |")
    for r in models:
        coords[r] = optimize(models[r], Grid(31))
    amps = np.arange(0, 2.2501, 0.125)
    t = time.perf_counter()
    for r in models:
        for a in amps:
            analysis.purcell_row(models[r], coords[r], float(a), 1e-10, 1.0)
    total = time.perf_counter() - t
    print(
        f"Purcell sweep, {len(amps)} amplitudes × 2 frames × 2 regimes at 1e-10: "
        f"{total:.2f} s (target ≤ 10 s)"
    )


def _timed(fn) -> float:
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


if __name__ == "__main__":
    main()
