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

With --session PATH the session is kept in PATH (and its test command and pytest cache beside
it); a later run with the same PATH resumes its mutants not yet run, with the test command it
was made with, provided the module is byte for byte the one it was made for. A run stopped
by SIGINT or SIGTERM stops cosmic-ray and its test runs and puts the module back as it was;
only SIGKILL can leave a mutant in the file (`git checkout` it before resuming).
"""

import argparse
import hashlib
import os
import random
import shlex
import signal
import subprocess
import sys
import tempfile
import time
import tomllib
from pathlib import Path

from cosmic_ray.work_db import WorkDB, use_db
from cosmic_ray.work_item import TestOutcome, WorkerOutcome, WorkResult
from mutation_lines import line_filter
from sqlalchemy.exc import OperationalError

REPO = Path(__file__).resolve().parents[1]
COSMIC_RAY = [sys.executable, "-c", "import sys; from cosmic_ray.cli import main; sys.exit(main())"]


def _tally(session: Path) -> tuple[int, int, int]:
    """(sampled, done, survived) mutants of cosmic-ray's session (the rest are skipped)."""
    with use_db(str(session), WorkDB.Mode.open) as db:
        results = [r for _, r in db.completed_work_items]
        pending = sum(1 for _ in db.pending_work_items)
    ran = [r for r in results if r.worker_outcome != WorkerOutcome.SKIPPED]
    survived = sum(r.test_outcome == TestOutcome.SURVIVED for r in ran)
    return len(ran) + pending, len(ran), survived


def _start(command, **kwargs) -> subprocess.Popen:
    """A child in its own process group, so that :func:`_stop` reaches its children too."""
    return subprocess.Popen(command, cwd=REPO, start_new_session=True, **kwargs)


def _stop(child: subprocess.Popen) -> None:
    """End a child's whole process group if it still runs (SIGTERM, then SIGKILL after 30 s)."""
    if child.poll() is not None:
        return
    os.killpg(child.pid, signal.SIGTERM)
    try:
        child.wait(timeout=30)
    except subprocess.TimeoutExpired:
        os.killpg(child.pid, signal.SIGKILL)
        child.wait()


def main() -> None:
    signal.signal(signal.SIGTERM, lambda *_: sys.exit("stopped (SIGTERM)"))
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("module", help="a Python file of the repository to mutate")
    p.add_argument("--sample", type=int, default=30, help="mutants to run (default 30)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--lines", default="1-", help="A-B, A- or A, comma-separated: those lines only")
    p.add_argument("--tests", default="tests -m 'not slow'", help="pytest arguments")
    p.add_argument("--timeout", type=float, default=300.0, help="seconds per mutant")
    p.add_argument(
        "--session",
        type=Path,
        help="keep the session here; resume it if it exists (with its own sample and tests)",
    )
    args = p.parse_args()
    try:
        wanted = line_filter(args.lines)
    except ValueError as e:
        p.error(str(e))
    module = (REPO / args.module).resolve()
    if not module.is_file() or module.suffix != ".py":
        sys.exit(f"{args.module}: not a Python file of this repository")
    with tempfile.TemporaryDirectory() as tmp:
        session = args.session.resolve() if args.session else Path(tmp) / "session.sqlite"
        config, stamp = session.with_suffix(".toml"), session.with_suffix(".sha256")
        digest = hashlib.sha256(module.read_bytes()).hexdigest()
        resume = session.exists()
        if resume:
            if not stamp.is_file() or stamp.read_text() != digest:
                sys.exit(
                    f"{session} was made for another version of {args.module}: its mutants'"
                    " positions would be wrong (start a new session)"
                )
            command = tomllib.loads(config.read_text())["cosmic-ray"]["test-command"]
        else:
            # pytest's cache beside the session: the unmutated run derives into it, mutants of
            # other stages reuse that, and a mutated derivation (a new cache key) costs its own
            cache = session.with_suffix(".pytest-cache")
            command = (
                f"{shlex.quote(sys.executable)} -m pytest -x -q"
                f" -o cache_dir={shlex.quote(str(cache))} {args.tests}"
            )
        baseline = _start(command, shell=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            baseline.wait()
        finally:
            _stop(baseline)
        if baseline.returncode:
            sys.exit(f"the unmutated tests fail: {command}")
        if resume:
            sampled, done, _ = _tally(session)
            print(f"{session}: resuming, {sampled - done} of {sampled} mutants left", flush=True)
        else:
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
            stamp.write_text(digest)
            with use_db(str(session), WorkDB.Mode.open) as db:
                items = list(db.pending_work_items)
                asked = [k for k, it in enumerate(items) if wanted(it.mutations[0].start_pos[0])]
                keep = set(random.Random(args.seed).sample(asked, min(args.sample, len(asked))))
                skipped = WorkResult(output="not sampled", worker_outcome=WorkerOutcome.SKIPPED)
                db.set_multiple_results(
                    [it.job_id for k, it in enumerate(items) if k not in keep], skipped
                )
            print(
                f"{module.relative_to(REPO)}: {len(items)} mutants, {len(asked)} on the lines"
                f" asked for, running {len(keep)}",
                flush=True,
            )
        original = module.read_bytes()
        run = _start([*COSMIC_RAY, "exec", str(config), str(session)])
        try:
            while run.poll() is None:
                time.sleep(30)
                try:  # cosmic-ray writes the session meanwhile: a read may find it locked
                    sampled, done, survived = _tally(session)
                except OperationalError as e:
                    print(f"  (progress not read this time: {e.orig})", flush=True)
                    continue
                print(f"  {done} of {sampled} done, {survived} survived", flush=True)
        finally:
            if run.poll() is None:  # stopped: end the mutant's test run, put the module back
                _stop(run)
                module.write_bytes(original)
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
