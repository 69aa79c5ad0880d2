"""The suite's own tolerances: a fine relative tolerance must not hide behind a default absolute
one. `pytest.approx(x, rel=1e-15)` also accepts ±1e-12 absolute, which binds for |x| < 1000
(3 is checked to ±1e-12, not ±3e-15); `numpy.isclose`/`allclose` add ±1e-8 to any rtol. A
check that fine passes `abs=0` (or the absolute tolerance it means) explicitly."""

import ast
from pathlib import Path

import pytest

TESTS = Path(__file__).parent
FINE = 1e-11  # a rel below it loses to the 1e-12 absolute default up to |x| = 1e-12/rel > 0.1


def _name(func: ast.expr) -> str:
    """`approx` for `approx` or `pytest.approx`; `np.isclose` keeps its module's name."""
    if isinstance(func, ast.Attribute):
        base = getattr(func.value, "id", "")
        return f"np.{func.attr}" if base in ("np", "numpy") else func.attr
    return getattr(func, "id", "")


def _number(node: ast.expr | None) -> float | None:
    try:
        return float(ast.literal_eval(node)) if node is not None else None
    except (ValueError, TypeError, SyntaxError):
        return None  # a name or an expression: not judged


def loose_checks(source: str) -> list[int]:
    """Lines of `approx` calls with a literal rel < FINE and no abs, and of numpy's `isclose`/
    `allclose` calls without atol (`math.isclose`'s abs_tol defaults to 0)."""
    lines = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.Call):
            continue
        kw = {k.arg: k.value for k in node.keywords}
        name = _name(node.func)
        if name == "approx" and "abs" not in kw:
            rel = _number(kw.get("rel"))
            if rel is not None and rel < FINE:
                lines.append(node.lineno)
        elif name in ("np.isclose", "np.allclose") and "atol" not in kw:
            lines.append(node.lineno)
    return lines


@pytest.mark.parametrize(
    "call, loose",
    [
        ("pytest.approx(3.0, rel=1e-13)", True),
        ("approx(3.0, rel=1e-15)", True),
        ("pytest.approx(3.0, rel=1e-13, abs=0)", False),
        ("pytest.approx(3.0, rel=1e-9)", False),
        ("pytest.approx(3.0, rel=tol)", False),
        ("pytest.approx(3.0)", False),
        ("np.allclose(a, b, rtol=0)", True),
        ("numpy.isclose(a, b)", True),
        ("np.allclose(a, b, rtol=0, atol=1e-14)", False),
        ("math.isclose(a, b, rel_tol=1e-15)", False),
    ],
)
def test_the_check_tells_loose_from_explicit(call, loose):
    assert bool(loose_checks(f"x = {call}\n")) is loose


def test_no_fine_relative_tolerance_rides_on_a_default_absolute_one():
    found = [
        f"{path.name}:{line}"
        for path in sorted(TESTS.glob("**/*.py"))
        for line in loose_checks(path.read_text())
    ]
    assert not found, f"pass abs=0 (or atol) explicitly: {found}"
