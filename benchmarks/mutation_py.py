"""Mutation testing of the Python physics core with cosmic-ray (issue 15). Prints the
surviving mutants; asserts nothing. Not part of `.ci/run`: each mutant costs a test run.

    uv run python benchmarks/mutation_py.py hydrodynamics/potential_flow.py \
        [--sample N] [--seed S] [--lines A-B,C] [--tests "tests/test_coupled.py -k 'not tabulated'"]

Makes a cosmic-ray session of every mutant of the file, keeps a seeded random sample of N (the
rest are marked skipped, as cosmic-ray's own filters do; --lines keeps only the mutants on those
lines, to run a file in parts or recheck survivors with more tests), runs the sample with the test
command (`python -m pytest -x -q` and the --tests arguments, default the fast suite; the
derivations the unmutated run makes are reused by every mutant outside derivation/), and
prints each survivor with its operator, line, source and mutated source. cosmic-ray mutates the
file in place and restores it after each mutant: do not edit or commit while it runs.
"""

import argparse
import random
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from cosmic_ray.work_db import WorkDB, use_db
from cosmic_ray.work_item import TestOutcome, WorkerOutcome, WorkResult
from mutation_lines import line_filter
from sqlalchemy.exc import OperationalError

REPO = Path(__file__).resolve().parents[1]
COSMIC_RAY = [sys.executable, "-c", "import sys; from cosmic_ray.cli import main; sys.exit(main())"]


def _progress(session: Path, skipped: int) -> tuple[int, int]:
    """(done, survived) of the sampled mutants, read from cosmic-ray's session."""
    with use_db(str(session), WorkDB.Mode.open) as db:
        results = [r for _, r in db.completed_work_items]
    survived = sum(r.test_outcome == TestOutcome.SURVIVED for r in results)
    return len(results) - skipped, survived


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("module", help="a Python file of the repository to mutate")
    p.add_argument("--sample", type=int, default=30, help="mutants to run (default 30)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--lines", default="1-", help="A-B, A- or A, comma-separated: those lines only")
    p.add_argument("--tests", default="tests -m 'not slow'", help="pytest arguments")
    p.add_argument("--timeout", type=float, default=300.0, help="seconds per mutant")
    args = p.parse_args()
    try:
        wanted = line_filter(args.lines)
    except ValueError as e:
        p.error(str(e))
    module = (REPO / args.module).resolve()
    if not module.is_file() or module.suffix != ".py":
        sys.exit(f"{args.module}: not a Python file of this repository")
    with tempfile.TemporaryDirectory() as tmp:
        # pytest's cache in the run's own folder: the unmutated run derives into it, mutants of
        # other stages reuse that, and a mutated derivation (a new cache key) costs its own
        command = (
            f"{shlex.quote(sys.executable)} -m pytest -x -q"
            f" -o cache_dir={shlex.quote(str(Path(tmp) / 'pytest-cache'))} {args.tests}"
        )
        if subprocess.run(command, shell=True, cwd=REPO, capture_output=True).returncode:
            sys.exit(f"the unmutated tests fail: {command}")
        config, session = Path(tmp) / "cosmic-ray.toml", Path(tmp) / "session.sqlite"
        config.write_text(
            "[cosmic-ray]\n"
            f"module-path = {str(module)!r}\n"
            f"timeout = {args.timeout}\n"
            "excluded-modules = []\n"
            f"test-command = {command!r}\n"
            "[cosmic-ray.distributor]\n"
            'name = "local"\n'
        )
        subprocess.run([*COSMIC_RAY, "init", str(config), str(session)], cwd=REPO, check=True)
        with use_db(str(session), WorkDB.Mode.open) as db:
            items = list(db.pending_work_items)
            asked = [k for k, it in enumerate(items) if wanted(it.mutations[0].start_pos[0])]
            keep = set(random.Random(args.seed).sample(asked, min(args.sample, len(asked))))
            skipped = WorkResult(output="not sampled", worker_outcome=WorkerOutcome.SKIPPED)
            db.set_multiple_results(
                [it.job_id for k, it in enumerate(items) if k not in keep], skipped
            )
        print(
            f"{module.relative_to(REPO)}: {len(items)} mutants, {len(asked)} on the lines asked"
            f" for, running {len(keep)}",
            flush=True,
        )
        run = subprocess.Popen([*COSMIC_RAY, "exec", str(config), str(session)], cwd=REPO)
        while run.poll() is None:
            time.sleep(30)
            try:  # cosmic-ray writes the session meanwhile: a read may find it locked
                done, survived = _progress(session, len(items) - len(keep))
            except OperationalError as e:
                print(f"  (progress not read this time: {e.orig})", flush=True)
                continue
            print(f"  {done} of {len(keep)} done, {survived} survived", flush=True)
        if run.returncode:
            sys.exit(f"cosmic-ray exec failed ({run.returncode})")
        lines = module.read_text().splitlines()
        survivors, ran = [], 0
        with use_db(str(session), WorkDB.Mode.open) as db:
            for item, result in db.completed_work_items:
                if result.worker_outcome == WorkerOutcome.SKIPPED:
                    continue
                ran += 1
                if result.test_outcome == TestOutcome.SURVIVED:
                    m = item.mutations[0]
                    added = [d[1:] for d in (result.diff or "").splitlines() if d[:1] == "+"]
                    mutated = next((d for d in added if not d.startswith("++")), "?")
                    survivors.append((m.start_pos[0], m.operator_name, mutated.strip()))
    for line, operator, mutated in sorted(survivors):
        print(f"SURVIVED line {line}: {operator}\n    {lines[line - 1].strip()}\n -> {mutated}")
    print(f"{len(survivors)} of {ran} sampled mutants survived")


if __name__ == "__main__":
    main()
