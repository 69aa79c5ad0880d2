"""Benchmark of the optimal-stroke search (issue 6). Prints figures; asserts nothing.

Low-Re speed-optimal stroke from cold (fresh model: height-function table, all starts,
exact re-evaluation), and evaluations per second of the objective with its gradient against
the same objective evaluated by finite differences (the baseline, same run).

    uv run python benchmarks/optimal_speed.py
"""

import time

import numpy as np

from swimgeom.derivation import derive
from swimgeom.model import optimal
from swimgeom.model.coordinates import optimize
from swimgeom.model.fields import Grid


def main() -> None:
    t0 = time.perf_counter()
    n = derive("low_re").numeric()
    coords = optimize(n, Grid(31))
    table = optimal.height_table(n, coords)
    t_table = time.perf_counter() - t0
    objective = optimal.StrokeObjective(n, table, 4)
    run = optimal.optimize_stroke(objective, "efficiency", 0.999 * np.pi, 1.0)
    exact = optimal.exact_evaluation(n, coords, optimal.to_stroke(run["coefficients"]), 1e-10)
    total = time.perf_counter() - t0
    print(
        f"low-Re speed-optimal stroke from cold: {total:.2f} s (target ≤ 30 s; model + table "
        f"{t_table:.2f} s, {len(optimal.starts(4, 1.0))} starts {run['wall_time']:.2f} s, "
        f"{run['iterations']} iterations); exact d/S = {exact['efficiency']:.5f}"
    )
    p = run["coefficients"].ravel()
    reps = 200
    t = time.perf_counter()
    for _ in range(reps):
        objective.evaluate(p)
    per = (time.perf_counter() - t) / reps
    t = time.perf_counter()
    for i in range(len(p)):  # finite-difference gradient: 2 evaluations per coefficient
        e = np.zeros_like(p)
        e[i] = 1e-6
        objective.evaluate(p + e)
        objective.evaluate(p - e)
    fd = time.perf_counter() - t
    print(
        f"objective + exact gradient: {1 / per:.0f} evaluations/s ({per * 1e3:.2f} ms); "
        f"finite-difference gradient baseline {fd * 1e3:.1f} ms → ×{fd / per:.0f}"
    )


if __name__ == "__main__":
    main()
