"""Benchmark of the FMU (issue 4). Prints figures; asserts nothing.

A C driver calls fmi2DoStep directly (low-Re Purcell gait, step 0.01, default tolerance 1e-10),
five interleaved runs per FMU (this VM's speed drifts, so medians and same-run ratios are the
figures to read). Baselines measured in the same run: the Python model with scipy's solve_ivp
(DOP853, rtol = atol = 1e-10) producing the same 100 communication points per cycle, and
optionally another FMU (e.g. one built from an earlier commit) for an A/B ratio.

    uv run python benchmarks/fmu_speed.py [FMU [BASELINE_FMU]]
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


def unpack(fmu: Path, where: Path) -> tuple[Path, str]:
    """(shared library, GUID) of an FMU extracted under ``where``."""
    with zipfile.ZipFile(fmu) as z:
        z.extractall(where)
        guid = re.search(r'guid="([^"]+)"', z.read("modelDescription.xml").decode()).group(1)
    return where / "binaries" / "linux64" / "ThreeLinkSwimmer.so", guid


def rates(fmus: list[Path], runs: int = 5, n: int = 400_000) -> list[list[float]]:
    """doSteps per second of each FMU, ``runs`` interleaved runs each."""
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        exe = tmp / "driver"
        libs = [unpack(f, tmp / str(i)) for i, f in enumerate(fmus)]
        sources = tmp / "0" / "sources"  # the driver's value references: the FMU's config.h
        subprocess.run(
            ["cc", "-std=c99", "-O2", f"-I{HEADERS}", f"-I{sources}", str(DRIVER)]
            + ["-o", str(exe), "-ldl", "-lm"],
            check=True,
        )
        out = [[] for _ in fmus]
        for _ in range(runs):
            for k, (lib, guid) in enumerate(libs):
                run = [str(exe), str(lib), "bench", guid, str(n)]
                out[k].append(float(subprocess.run(run, capture_output=True, text=True).stdout))
        return out


def main(fmu: Path, baseline: Path | None = None) -> None:
    measured = rates([fmu] if baseline is None else [fmu, baseline])
    rate = float(np.median(measured[0]))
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
    print(
        f"FMU doStep (C driver): median {rate:,.0f} communication steps/s "
        f"(min {min(measured[0]):,.0f}, max {max(measured[0]):,.0f}; target ≥ 4,000,000)"
    )
    if baseline is not None:
        base = float(np.median(measured[1]))
        ratios = [a / b for a, b in zip(*measured, strict=True)]
        print(
            f"baseline {baseline}: median {base:,.0f} steps/s → ×{rate / base:.2f} "
            f"(per interleaved pair: {', '.join(f'{r:.2f}' for r in ratios)})"
        )
    print(
        f"Python model (scipy DOP853, same trajectory, 1e-10): {py_rate:,.0f} steps/s "
        f"→ FMU ×{rate / py_rate:,.0f}"
    )


if __name__ == "__main__":
    args = [Path(a) for a in sys.argv[1:3]]
    main(args[0] if args else Path("results/fmu/ThreeLinkSwimmer.fmu"), *args[1:])
