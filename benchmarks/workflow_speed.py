"""Benchmark of the whole workflow (issue 5). Prints figures; asserts nothing.

In a fresh clone of this repository's HEAD (dependency install timed but excluded, as the
aims say): a cold ``snakemake --cores all``, a no-op rerun, and a rerun after changing one
parameter (``strokes.order``). Baselines from the same run: the sum of the per-job wall times
in ``logs/benchmarks/`` (what one core would need) for the cold run, and a bare
``import snakemake.api`` for the no-op rerun.

    uv run python benchmarks/workflow_speed.py [--keep DIR]
"""

import argparse
import csv
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def timed(cmd: list[str], cwd: Path, env: dict) -> tuple[float, str]:
    t = time.perf_counter()
    out = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    elapsed = time.perf_counter() - t
    if out.returncode:
        sys.exit(f"{' '.join(cmd)} failed:\n{out.stdout}\n{out.stderr}")
    return elapsed, out.stdout + out.stderr


def job_seconds(clone: Path) -> dict[str, tuple[float, int]]:
    """(wall seconds, file mtime) of each job's last run, from the rules' benchmark files."""
    jobs = {}
    for path in sorted((clone / "logs" / "benchmarks").rglob("*.tsv")):
        with path.open() as f:
            rows = list(csv.DictReader(f, delimiter="\t"))
        name = str(path.relative_to(clone / "logs" / "benchmarks"))
        jobs[name] = (float(rows[-1]["s"]), path.stat().st_mtime_ns)
    return jobs


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--keep", type=Path, help="clone here and keep it (default: a temp dir)")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        clone = args.keep or Path(tmp) / "swimgeom"
        subprocess.run(["git", "clone", "-q", str(REPO), str(clone)], check=True)
        env = {k: v for k, v in os.environ.items() if k != "VIRTUAL_ENV"}
        env["SWIMGEOM_CACHE"] = str(clone / "results" / "cache" / "derivation")
        install, _ = timed(["uv", "sync", "--frozen", "--compile-bytecode", "-q"], clone, env)
        run = ["uv", "run", "--frozen", "snakemake", "--cores", "all", "-q"]
        cold, _ = timed(run, clone, env)
        jobs = job_seconds(clone)
        noop, _ = timed(run, clone, env)
        bare = ["uv", "run", "--frozen", "python", "-c", "import snakemake.api"]
        imp, _ = timed(bare, clone, env)
        config = clone / "config" / "config.yaml"
        text = config.read_text()
        if "order: 4 " not in text:
            sys.exit(f"{config}: expected 'strokes: order: 4' to change")
        config.write_text(text.replace("order: 4 ", "order: 3 ", 1))
        changed, _ = timed(run, clone, env)
        after = job_seconds(clone)
        rerun = sorted(k for k in after if after[k][1] != jobs[k][1])

    serial = sum(s for s, _ in jobs.values())
    print(f"dependency install (uv sync, excluded): {install:.1f} s")
    print(f"cold end-to-end: {cold:.1f} s  (aim ≤ 90 s with the coupled model, issue 11)")
    print(
        f"  baseline, sum of {len(jobs)} job times (one core): {serial:.1f} s"
        f" → ×{serial / cold:.2f} from running jobs in parallel"
    )
    for name, (s, _) in sorted(jobs.items(), key=lambda kv: -kv[1][0])[:6]:
        print(f"  {s:6.2f} s  {name}")
    print(f"no-op rerun: {noop:.2f} s  (aim ≤ 3 s)")
    print(f"  baseline, `import snakemake.api` alone: {imp:.2f} s → ×{noop / imp:.2f}")
    print(f"strokes.order 4 → 3: {changed:.1f} s, {len(rerun)} of {len(jobs)} jobs rerun:")
    print("  " + ", ".join(Path(r).stem for r in rerun))


if __name__ == "__main__":
    main()
