"""Design studies (issue 13): the cost of one study point, cold, by part (targets: ≤ 2 s for
the RFT sweep summary, ≤ 5 s for its most efficient stroke), the cost of a fresh
`swimgeom study-point` process, and how well the default study's grid locates the optimum
link ratio: its parabola-vertex estimate against a direct maximisation over λ (Brent, in
ln λ) at the paper's drag ratio r = 2. Prints tables; asserts nothing.

    uv run python benchmarks/study_speed.py [--accuracy-only]
"""

import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from scipy.optimize import minimize_scalar

from swimgeom.model import study
from swimgeom.workflow.studies import load

ROOT = Path(__file__).resolve().parents[1]
DEFAULT = load(ROOT / "config/studies/default.yaml")
SETTINGS = DEFAULT.settings


def breakdown() -> None:
    print("## One point, cold (RFT, r = 2), seconds by part\n")
    print("| link ratio | part | time (s) |\n|---|---|---|")
    for ratio in (0.5, 1.0, 2.5):
        params = {"link_ratio": ratio, "drag_ratio": 2.0}
        for groups in (["purcell"], ["efficient_stroke"], ["max_displacement_stroke"]):
            timing = study.evaluate("low_re", params, groups, SETTINGS, lambda m: None)["timing"]
            for part, seconds in timing.items():
                print(f"| {ratio} | {groups[0]}: {part} | {seconds:.2f} |")
            print(f"| {ratio} | **{groups[0]}: total** | **{sum(timing.values()):.2f}** |")


def process_cost() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "p.json"
        argv = [sys.executable, "-m", "swimgeom.cli", "study-point", "low_re"]
        argv += ["--param", "link_ratio=1.3"]
        argv += ["--varied", "link_ratio", "--height-points", str(SETTINGS["height_points"])]
        t0 = time.perf_counter()
        subprocess.run([*argv, "--out", str(out)], check=True, capture_output=True)
        wall = time.perf_counter() - t0
    print(f"\nA whole `swimgeom study-point` process (every quantity): {wall:.2f} s\n")


def quantity(name: str, group: str):
    def at(log_ratio: float) -> float:
        params = {"link_ratio": float(np.exp(log_ratio)), "drag_ratio": 2.0}
        return study.evaluate("low_re", params, [group], SETTINGS, lambda m: None)["quantities"][
            name
        ]

    return at


def optimum_accuracy() -> None:
    print("## Optimum link ratio at r = 2: the grid's estimate against a direct maximisation\n")
    print("| quantity | grid estimate | its stated accuracy | direct (Brent) | difference |")
    print("|---|---|---|---|---|")
    ratios = np.array(sorted({p["link_ratio"] for p in DEFAULT.points.values()}), dtype=float)
    for name, group in (
        ("purcell_peak_dx", "purcell"),
        ("efficient_stroke_d_over_s", "efficient_stroke"),
        ("max_displacement_distance", "max_displacement_stroke"),
    ):
        f = quantity(name, group)
        samples = [f(np.log(x)) for x in ratios]
        grid = study.optimum(ratios, samples)
        i = int(np.argmax(samples))
        direct = minimize_scalar(
            lambda u, f=f: -f(u),
            bounds=(np.log(ratios[i - 1]), np.log(ratios[i + 1])),
            method="bounded",
            options={"xatol": 1e-4},
        )
        best = float(np.exp(direct.x))
        print(
            f"| {name} | {grid['argmax']:.4f} | {100 * grid['relative_accuracy']:.2f} % | "
            f"{best:.4f} | {100 * abs(grid['argmax'] / best - 1):.2f} % |",
            flush=True,
        )


if __name__ == "__main__":
    if "--accuracy-only" not in sys.argv:
        breakdown()
        process_cost()
    optimum_accuracy()
    sys.stdout.flush()
