"""Mutation run for the hand-written FMU core, fmu/src/swimmer.c (issue 15). Not part of
.ci/run: a full run is hours here. Prints every surviving mutant; asserts nothing.

Each mutant changes one thing in code (never in comments or strings): a numeric literal
(0 ↔ 1, otherwise ×2 — so π/8 becomes π/16 and a tolerance bound moves), or an operator
(+ ↔ −, * ↔ /, < ↔ <=, > ↔ >=, == ↔ !=, && ↔ ||). The FMU tests build the FMU from fmu/src
themselves, so a mutant is killed when the selected tests fail (or time out) with it. The file
is restored after every mutant, also on Ctrl-C or SIGTERM. The tests' Python-made inputs
(optimized coordinates, connection tables) do not depend on swimmer.c: they are made once per
run, in a folder named by $SWIMGEOM_FMU_TEST_INPUTS, and with ccache installed
(Debian: /usr/lib/ccache) only swimmer.c is compiled again. --shard K/N runs every N-th
mutant from the K-th, so N clones of the repository can share the work (each mutates its own
swimmer.c); --lines A-B,C,D- keeps the mutants on those lines (to resume a run, or recheck
survivors). The tests run in a kill-first order: a test that killed a mutant moves to the front
for the next ones (with -x a killed mutant then usually costs one FMU build and one test).

    uv run python benchmarks/mutation_c.py [--sample N] [--seed S] [--shard K/N] [--lines A-B,C]
                                           [--tests PYTEST_K]
"""

import argparse
import os
import random
import re
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from mutation_lines import line_filter

ROOT = Path(__file__).resolve().parents[1]
SOURCE = ROOT / "fmu" / "src" / "swimmer.c"
DEFAULT_TESTS = "not sanitizers and not leak and not wine and not rebuild and not identical_bytes"
CCACHE = Path("/usr/lib/ccache")  # the compilers' names, run through ccache
PATH = os.pathsep.join([str(CCACHE)] * CCACHE.is_dir() + [os.environ.get("PATH", "")])
_TOKEN = re.compile(
    r"(?P<keep>->|\+\+|--|\w+\[)"  # member access, increments: not mutated
    r"|(?P<number>(?<![\w.])\d+\.?\d*(?:e[-+]?\d+)?(?![\w.]))"
    r"|(?P<op>&&|\|\||<=|>=|==|!=|[-+*/<>])"
)
_SWAP = {
    "+": "-", "-": "+", "*": "/", "/": "*", "<": "<=", "<=": "<", ">": ">=", ">=": ">",
    "==": "!=", "!=": "==", "&&": "||", "||": "&&",
}  # fmt: skip


def _code_spans(text: str):
    """(start, end) of the text outside comments, strings and preprocessor lines."""
    skip = re.compile(
        r"/\*.*?\*/|//[^\n]*|\"(?:\\.|[^\"\\])*\"|'(?:\\.|[^'\\])*'|^\s*#[^\n]*", re.S | re.M
    )
    pos = 0
    for m in skip.finditer(text):
        yield pos, m.start()
        pos = m.end()
    yield pos, len(text)


def mutants(text: str) -> list[tuple[int, int, str, str]]:
    """(start, end, old, new) for every mutable token."""
    out = []
    for a, b in _code_spans(text):
        for m in _TOKEN.finditer(text, a, b):
            old = m.group()
            if m.lastgroup == "keep":
                continue
            if m.lastgroup == "number":
                value = float(old)
                doubled = str(2 * int(old)) if old.isdigit() else repr(2 * value)
                new = "1" if value == 0 else "0" if value == 1 else doubled
            else:
                before = text[: m.start()].rstrip()
                unary = before[-1:] in "(,=!&|<>?:+-*/[{;" or before.endswith(("return", "sizeof"))
                if old in "-*" and unary:
                    continue  # unary minus or a dereference, not an operator
                if (
                    old == "*"
                    and re.match(r"\s*\w+\s*[,;)=\[]", text[m.end() :])
                    and re.search(
                        r"\b(double|int|char|void|SwimmerData|TrigCache|swimmer_logger)\s*$",
                        text[: m.start()],
                    )
                ):
                    continue  # a declaration's pointer star
                new = _SWAP[old]
            out.append((m.start(), m.end(), old, new))
    return out


def _pytest(args: list[str], timeout: float, inputs: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "pytest", "-q", *args],  # pytest's cache: warm derivations
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=timeout,
        env={**os.environ, "PATH": PATH, "SWIMGEOM_FMU_TEST_INPUTS": str(inputs)},
    )


def collect_ids(tests: str, inputs: Path) -> list[str]:
    """Node ids of the selected FMU tests, in file order."""
    out = _pytest(["--collect-only", "tests/test_fmu.py", "-k", tests], 600.0, inputs)
    return [line for line in out.stdout.splitlines() if line.startswith("tests/test_fmu.py::")]


def killed(order: list[str], timeout: float, inputs: Path) -> tuple[bool, str]:
    """Whether the tests, run in `order` and stopping at the first failure, kill the mutant;
    a test that fails moves to the front of `order`."""
    try:
        out = _pytest(["-x", *order], timeout, inputs)
    except subprocess.TimeoutExpired:
        return True, "timeout"
    failed = re.findall(r"^FAILED (\S+)", out.stdout, re.M)
    if failed and failed[0] in order:
        order.insert(0, order.pop(order.index(failed[0])))
    return out.returncode != 0, (out.stdout.strip().splitlines() or ["?"])[-1]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--sample", type=int, default=0, help="random mutants to run (0: all)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--shard", default="1/1", help="K/N: every N-th mutant, from the K-th")
    p.add_argument("--lines", default="1-", help="A-B, A- or A, comma-separated: those lines only")
    p.add_argument("--tests", default=DEFAULT_TESTS, help="pytest -k expression")
    p.add_argument(
        "--timeout", type=float, help="seconds per mutant (default: 4 × the unmutated run's)"
    )
    args = p.parse_args()
    signal.signal(signal.SIGTERM, lambda *_: sys.exit("terminated"))  # runs the finally below
    k, _, n = args.shard.partition("/")
    if not (k.isdigit() and n.isdigit() and 1 <= int(k) <= int(n)):
        p.error(f"--shard {args.shard!r}: expected K/N with 1 <= K <= N")
    try:
        wanted = line_filter(args.lines)
    except ValueError as e:
        p.error(str(e))
    original = SOURCE.read_text()

    def on_lines(mutant: tuple[int, int, str, str]) -> bool:
        return wanted(original.count("\n", 0, mutant[0]) + 1)

    todo = [m for m in mutants(original) if on_lines(m)]
    if args.sample:
        todo = sorted(random.Random(args.seed).sample(todo, min(args.sample, len(todo))))
    todo = todo[int(k) - 1 :: int(n)]
    where = SOURCE.relative_to(ROOT)
    print(f"{len(mutants(original))} mutants in {where}, {len(todo)} of them to run")
    print(f"compilers through ccache: {'yes' if CCACHE.is_dir() else 'no (not installed)'}")
    survivors, t0 = [], time.perf_counter()
    with tempfile.TemporaryDirectory() as inputs:
        order = collect_ids(args.tests, Path(inputs))
        for run in ("making the inputs", "timed"):  # the second run reuses the inputs
            start = time.perf_counter()
            failed, summary = killed(order, args.timeout or 3600.0, Path(inputs))
            if failed:
                sys.exit(f"the unmutated tests fail ({summary}): nothing to compare")
            print(f"unmutated, {run}: {summary}")
        timeout = args.timeout or 4 * (time.perf_counter() - start)
        print(f"timeout per mutant: {timeout:.0f} s")
        try:
            for i, (a, b, old, new) in enumerate(todo, 1):
                SOURCE.write_text(original[:a] + new + original[b:])
                line = original.count("\n", 0, a) + 1
                dead, summary = killed(order, timeout, Path(inputs))
                where = f"line {line}: {old!r} → {new!r}"
                print(f"[{i}/{len(todo)}] {'killed ' if dead else 'SURVIVED'} {where} ({summary})")
                if not dead:
                    survivors.append(where + ": " + original.splitlines()[line - 1].strip())
        finally:
            SOURCE.write_text(original)
    elapsed = time.perf_counter() - t0
    print(f"\n{len(todo) - len(survivors)} of {len(todo)} killed in {elapsed:.0f} s")
    for s in survivors:
        print("survivor", s)


if __name__ == "__main__":
    main()
