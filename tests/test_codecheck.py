"""derivation/codecheck.py: the checker between a cached generated module and exec. It accepts
the printer's form and refuses every other construct (each edit breaks one rule and parses)."""

import ast
import textwrap

import numpy as np
import pytest

from swimgeom.derivation import codecheck

GOOD = '''\
"""doc"""
import numpy
STRUCTURE = {'regime': 'low_re'}
N_BASE = 1
def base(alpha1, alpha2, p):
    """doc"""
    L = p['L']
    t0 = numpy.cos(alpha1)**2 - 2*L/3
    return [t0, -t0**(-1), numpy.pi]
'''


def test_codecheck_accepts_the_generated_form():
    ns = codecheck.load(GOOD, "good")
    assert ns["base"](0.0, 0.0, {"L": 3.0}) == pytest.approx([-1.0, 1.0, 3.141592653589793])


@pytest.mark.parametrize(
    "edit",
    [
        ("import numpy", "import os"),
        ("import numpy", "import numpy as os"),
        ("import numpy", "from numpy import cos"),
        ("numpy.cos(alpha1)", "numpy.os.system('x')"),
        ("numpy.cos(alpha1)", "__import__('os')"),
        ("numpy.cos(alpha1)", "open('/etc/passwd')"),
        ("numpy.cos(alpha1)", "alpha1.__class__"),
        ("numpy.cos(alpha1)", "(lambda: 1)()"),
        ("numpy.cos(alpha1)", "[x for x in ()]"),
        ("numpy.cos(alpha1)", "numpy.cos(alpha1, out=alpha2)"),
        ("numpy.cos(alpha1)", "p['L']"),
        ("numpy.cos(alpha1)", "undefined_name"),
        ("**2", "**(10**100)"),
        ("**2", "**alpha1"),
        ("t0 = ", "numpy = "),
        ("t0 = numpy", "t0: float = numpy"),
        ("def base(alpha1, alpha2, p):", "def base(alpha1, alpha2, p=print):"),
        ("def base(", "@print\ndef base("),
        ("def base(", "def __init__("),
        ("N_BASE = 1", "N_BASE = print"),
        ("N_BASE = 1", "import sys"),
        ("    return", "    while True: pass\n    return"),
        ("    return [", "    t1 = ["),  # a list, but not returned
        ("numpy.pi]", "open('/etc/passwd')]"),  # in the returned list
        ("**2", "**65"),  # one over the largest exponent
        ("**2", "**-65"),
        ("p['L']", "alpha1['L']"),  # only p may be subscripted, and only by a string
        ("p['L']", "t0['L']"),
        ("p['L']", "p[0]"),
        ('    """doc"""', "    u = 'text'"),  # a string assigned, not a docstring
        ('    """doc"""', "    1"),
        ("N_BASE = 1", "N_BASE = 1\n'text'"),  # a string statement after the docstring
        ("(alpha1, alpha2, p)", "(alpha1, p, alpha2)"),  # argument lists sorting above
        ("(alpha1, alpha2, p)", "(alpha1, alpha2, a, p)"),  # and below the right one
        ("(alpha1, alpha2, p)", "(alpha1, alpha2)"),
        ("(alpha1, alpha2, p)", "(alpha1, alpha2, p, *args)"),
        ("(alpha1, alpha2, p)", "(alpha1, alpha2, p, **kwargs)"),
        ("(alpha1, alpha2, p)", "(alpha1, alpha2, p, *, k)"),
        ("(alpha1, alpha2, p)", "(alpha1, alpha2, p, /)"),
        ("(alpha1, alpha2, p)", "(alpha1: float, alpha2, p)"),
        ("(alpha1, alpha2, p):", "(alpha1, alpha2, p) -> list:"),
        ("numpy.cos(alpha1)", "numpy.cos()"),  # one argument exactly
        ("numpy.cos(alpha1)", "numpy.cos(alpha1, alpha2)"),
        ("numpy.cos(alpha1)", "alpha1.cos(alpha1)"),  # numpy's functions only
        ("numpy.cos(alpha1)", "p.cos(alpha1)"),
        ("numpy.pi", "p.pi"),
        ("t0 = ", "t0 = t1 = "),
        ("N_BASE = 1", "N_BASE = STRUCTURE = 1"),
        ("N_BASE = 1", "OTHER = 1"),
        ("{'regime': 'low_re'}", "{'regime': print}"),
        ("{'regime': 'low_re'}", "{'regime': 1}"),
        ("{'regime': 'low_re'}", "print"),
    ],
)
def test_codecheck_refuses_anything_else(edit):
    old, new = edit
    assert old in GOOD
    bad = GOOD.replace(old, new, 1)
    ast.parse(bad)  # refused by the checker, not the parser
    with pytest.raises(codecheck.UnsafeSource):
        codecheck.load(bad, "bad")


def test_codecheck_limits_are_inclusive():
    """The largest exponent and the largest source are accepted; one more is refused."""
    codecheck.load(GOOD.replace("**2", "**64").replace("**(-1)", "**(-64)"), "exponents")
    pad = "#" * (codecheck._MAX_SOURCE - len(GOOD) - 1) + "\n"
    assert len(GOOD + pad) == codecheck._MAX_SOURCE
    codecheck.load(GOOD + pad, "largest")
    for source in (GOOD + pad + "\n", None, b"import numpy\n"):
        with pytest.raises(codecheck.UnsafeSource, match="missing or too large"):
            codecheck.load(source, "too large")


def test_codecheck_loads_are_memoized_and_import_numpy_only():
    """One namespace per source (read-only, as documented); its only builtin, the import,
    gives numpy to a plain `import numpy` and refuses anything else at run time too."""
    ns = codecheck.load(GOOD, "memo")
    assert codecheck.load(GOOD, "memo") is ns
    importer = ns["__builtins__"]["__import__"]
    assert importer("numpy", {}, {}, None, 0) is importer("numpy") is np  # __import__ defaults
    assert importer("".join(["num", "py"])) is np  # equal to the literal, not the same object
    for args in [
        ("math",),
        ("os",),
        ("zlib",),
        ("numpy", {}, {}, ("pi",)),
        ("numpy", {}, {}, None, 1),
    ]:
        with pytest.raises(ImportError, match="may import numpy only"):
            importer(*args)


def test_codecheck_survives_deep_nesting():
    deep = GOOD.replace("numpy.cos(alpha1)", "(" * 50_000 + "alpha1" + ")" * 50_000)
    with pytest.raises(codecheck.UnsafeSource):
        codecheck.load(deep, "deep")


def test_generated_code_runs_without_builtins():
    src = textwrap.dedent(GOOD)
    ns = codecheck.load(src, "builtins")
    assert set(ns["__builtins__"]) == {"__import__"}
