"""Benchmark of the FMU (issue 4). Prints figures; asserts nothing.

A C driver calls fmi2DoStep directly (low-Re Purcell gait, step 0.01, default tolerance 1e-10);
the baseline, measured in the same run, is the Python model with scipy's solve_ivp (DOP853,
rtol = atol = 1e-10) producing the same 100 communication points per cycle.

    uv run python benchmarks/fmu_speed.py [results/fmu/ThreeLinkSwimmer.fmu]
"""

import re
import subprocess
import sys
import tempfile
import time
import zipfile
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from swimgeom.derivation import derive
from swimgeom.fmu.build import HEADERS
from swimgeom.model import gait, strokes

DRIVER = Path(__file__).parents[1] / "tests" / "c" / "fmi2_driver.c"


def main(fmu: Path) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        with zipfile.ZipFile(fmu) as z:
            z.extractall(tmp)
            guid = re.search(r'guid="([^"]+)"', z.read("modelDescription.xml").decode()).group(1)
        exe = tmp / "driver"
        subprocess.run(
            ["cc", "-std=c99", "-O2", f"-I{HEADERS}", str(DRIVER), "-o", str(exe), "-ldl", "-lm"],
            check=True,
        )
        lib = tmp / "binaries" / "linux64" / "ThreeLinkSwimmer.so"
        n = 200_000
        rate = float(
            subprocess.run(
                [str(exe), str(lib), "bench", guid, str(n)],
                capture_output=True,
                text=True,
                check=True,
            ).stdout
        )
    xi = gait.original_frame(derive("low_re").numeric())
    stroke = strokes.purcell_square(1.0)

    def rhs(t, y):
        v = xi(stroke.position(np.array([t % 1.0])), stroke.velocity(np.array([t % 1.0])))[0]
        return [
            np.cos(y[2]) * v[0] - np.sin(y[2]) * v[1],
            np.sin(y[2]) * v[0] + np.cos(y[2]) * v[1],
            v[2],
        ]

    t0 = time.perf_counter()
    y = np.zeros(3)
    for k in range(4):  # one cycle, split at the corners like the FMU
        sol = solve_ivp(
            rhs,
            (k / 4, (k + 1) / 4),
            y,
            method="DOP853",
            rtol=1e-10,
            atol=1e-10,
            t_eval=np.linspace(k / 4, (k + 1) / 4, 26)[1:],
        )
        y = sol.y[:, -1]
    py_rate = 100 / (time.perf_counter() - t0)
    print(f"FMU doStep (C driver): {rate:,.0f} communication steps/s (target ≥ 1,000,000)")
    print(
        f"Python model (scipy DOP853, same trajectory, 1e-10): {py_rate:,.0f} steps/s "
        f"→ FMU ×{rate / py_rate:,.0f}"
    )


if __name__ == "__main__":
    main(Path(sys.argv[1] if len(sys.argv) > 1 else "results/fmu/ThreeLinkSwimmer.fmu"))
