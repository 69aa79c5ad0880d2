"""Benchmark of the derivation stage (issue 2). Prints figures; asserts nothing.

Cold = a fresh process with an empty cache: derivation + simplification + C generation of both
regimes. Cached = the same in a second fresh process. Vectorised numeric A on a 101×101 grid
is compared with a per-point loop over the same shapes (the baseline, same run).

    uv run python benchmarks/derivation_speed.py
"""

import os
import subprocess
import sys
import tempfile
import time

import numpy as np

CHILD = """
import time
t0 = time.perf_counter()
from swimgeom.derivation import derive
from swimgeom.derivation.codegen import generate_c
t1 = time.perf_counter()
for regime in ("low_re", "high_re"):
    generate_c(derive(regime))
t2 = time.perf_counter()
for regime in ("low_re", "high_re"):
    derive(regime).numeric()
t3 = time.perf_counter()
print(f"{t1 - t0:.3f} {t2 - t1:.3f} {t3 - t2:.3f}")
"""

MODEL_START = """
import time
t0 = time.perf_counter()
from swimgeom.derivation.numeric import numeric_swimmer
for regime in ("low_re", "high_re"):
    numeric_swimmer(regime)
print(f"{time.perf_counter() - t0:.3f}")
"""


def child(cache: str, code: str) -> list[float]:
    env = {**os.environ, "SWIMGEOM_CACHE": cache}
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True
    )
    return [float(v) for v in out.stdout.split()]


def main() -> None:
    with tempfile.TemporaryDirectory() as cache:
        imp, cold, numpy_cold = child(cache, CHILD)
        _, warm, numpy_warm = child(cache, CHILD)
        (start,) = child(cache, MODEL_START)
    print(f"import swimgeom.derivation: {imp:.2f} s")
    print(f"cold derive + simplify + C codegen, both regimes: {cold:.2f} s  (target ≤ 10 s)")
    print(f"  then the generated numpy modules (CSE + print), both regimes: {numpy_cold:.2f} s")
    print(f"cached rerun (derive from cache + C codegen): {warm:.2f} s")
    print(f"model start: numeric models of both regimes from the cache, no SymPy: {start:.2f} s")
    print(f"  (import included; baseline, cached derive().numeric(): {imp + numpy_warm:.2f} s)")

    from swimgeom.derivation import derive

    t = time.perf_counter()
    d = derive("low_re")
    load = time.perf_counter() - t
    print(f"cached derive('low_re') alone: {load * 1e3:.0f} ms  (target ≤ 500 ms)")
    for regime in ("low_re", "high_re"):
        n = derive(regime).numeric()
        g = np.linspace(-np.pi, np.pi, 101)
        a1, a2 = np.meshgrid(g, g)
        n.connection(a1, a2)
        reps = 20
        t = time.perf_counter()
        for _ in range(reps):
            n.connection(a1, a2)
        vec = (time.perf_counter() - t) / reps
        t = time.perf_counter()
        for x, y in zip(a1.ravel()[:500], a2.ravel()[:500], strict=True):
            n.connection(x, y)
        loop = (time.perf_counter() - t) / 500 * a1.size
        print(
            f"{regime}: numeric A on 101×101: {vec * 1e3:.1f} ms (target ≤ 50 ms); "
            f"per-point loop baseline {loop * 1e3:.0f} ms → ×{loop / vec:.0f}"
        )
    del d


if __name__ == "__main__":
    main()
