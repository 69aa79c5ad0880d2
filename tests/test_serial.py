"""derivation/serial.py: the data-only format of cached expressions. Round trips are exact,
and decoding refuses, as a DecodeError, every tree it does not know (no derivation runs here but
the round trip of a real one)."""

import json

import pytest
import sympy as sp

from swimgeom.derivation import derive, serial


def test_serial_round_trip_of_every_kind():
    """Every kind the format holds, in a hand-made expression and matrix (no derivation)."""
    x, k = sp.Symbol("x", real=True), sp.Symbol("k", positive=True)
    e = sp.Rational(-3, 7) * k**2 * sp.sin(x) - sp.pi * sp.cos(2 * x) / k + 12345678901234567890
    m = sp.Matrix(2, 3, [e, 0, -1, sp.Rational(5, 2), x**-3, sp.Symbol("plain")])
    for obj in (e, m, sp.Integer(-7), sp.pi, k):
        back = serial.decode(json.loads(json.dumps(serial.encode(obj))))
        assert back == obj and sp.srepr(back) == sp.srepr(obj)
    assert serial.encode(sp.Rational(-3, 7)) == ["Q", -3, 7]
    assert serial.encode(sp.Matrix([[1, 2]])) == ["Matrix", 1, 2, [1, 2]]


@pytest.mark.parametrize(
    "regime",
    ["low_re", pytest.param("high_re", marks=pytest.mark.slow)],  # high Re: 10 s
)
def test_serial_round_trip_is_exact(regime):
    d = derive(regime)
    for obj in (*d.link_poses, *d.link_jacobians, *d.link_tensors, *d.closed_form.pieces()):
        back = serial.decode(json.loads(json.dumps(serial.encode(obj))))
        assert back == obj and sp.srepr(back) == sp.srepr(obj)


@pytest.mark.parametrize(
    "tree",
    [
        ["Exec", "1"],
        "x",
        None,
        True,  # a bool is not an integer here
        1.5,
        [],
        [1, 2],
        ["Q", 1, 0],
        ["Q", 1, -2],
        ["Q", 10**300, 1],
        ["Q", 1.5, 2],
        ["Q", True, 2],
        ["Q", 1],
        ["Q", 1, 2, 3],
        ["pi", 1],
        ["sin"],  # no arguments: not π under a head sorting after "pi"
        ["S", "x", {"__class__": True}],
        ["S", "x", {"positive": 1}],
        ["S", 1, {}],
        ["S", "x", []],
        ["S", "x"],
        ["Matrix", 2, 2, [1, 2, 3]],
        ["Matrix", 1, 1, [1, 2]],
        ["Mul", 2, 1, [3, 4]],  # a matrix's fields under another head
        ["Pow", 1, 1, [1]],
        ["Matrix", -1, 0, []],
        ["Matrix", 0, -1, []],
        ["Matrix", -1, -1, [1]],
        ["Matrix", 1, 1, "x"],
        ["Matrix", 1, 1, [["Exec"]]],
        ["Matrix", 1, 1],
        ["Matrix", 1, 1, [1], 5],
        ["Add"],
        ["Mul"],
        ["sin", ["Exec"]],
        ["sin", "x", {}],  # a symbol's fields under another head
        ["S", "x", {}, 1],
        ["sin", 1, 2],  # the heads' arities: a wrong one is refused, not a SymPy TypeError
        ["cos"],
        ["cos", 1, 2],
        ["Pow", 1],
        ["Pow", 1, 2, 3],
        ["Add", 1, ["Q", 1, 0]],
        10**serial._MAX_INT_DIGITS,  # one digit too many
        -(10**serial._MAX_INT_DIGITS),
    ],
)
def test_serial_refuses_what_it_does_not_know(tree):
    with pytest.raises(serial.DecodeError):  # not the TypeError or KeyError SymPy would raise
        serial.decode(tree)


@pytest.mark.parametrize(
    "tree, value",
    [
        (
            10**serial._MAX_INT_DIGITS - 1,
            sp.Integer(10**serial._MAX_INT_DIGITS - 1),
        ),  # the longest integer
        (-(10**serial._MAX_INT_DIGITS - 1), sp.Integer(-(10**serial._MAX_INT_DIGITS - 1))),
        (["Q", 3, 1], sp.Integer(3)),
        (["Q", -1, 3], sp.Rational(-1, 3)),
        (["Matrix", 0, 0, []], sp.zeros(0, 0)),
        (["Matrix", 1, 2, [0, ["pi"]]], sp.Matrix([[0, sp.pi]])),
        (["S", "k", {"positive": True}], sp.Symbol("k", positive=True)),
        (["Pow", ["S", "x", {}], -1], 1 / sp.Symbol("x")),
        (["Matrix", 20, 20, [0] * 400], sp.zeros(20, 20)),  # sizes beyond CPython's small ints
    ],
)
def test_serial_decodes_the_edges_of_what_it_knows(tree, value):
    back = serial.decode(tree)
    assert back == value and sp.srepr(back) == sp.srepr(value)


def test_serial_builds_without_evaluating():
    """Nodes are built as given, not evaluated: 2³ stays a power, and a planted power of two
    200-digit integers decodes at once instead of running out of time and memory."""
    small = serial.decode(["Pow", 2, 3])
    assert isinstance(small, sp.Pow) and small.args == (2, 3)
    assert serial.decode(["Add", 1, 1]).args == (1, 1)
    huge = 10**199
    big = serial.decode(["Pow", huge, huge])
    assert isinstance(big, sp.Pow) and big.args == (huge, huge)


def test_serial_refuses_to_encode_other_kinds():
    x = sp.Symbol("x")
    for obj in (sp.exp(x), sp.Float(1.5), sp.E, sp.I, sp.tan(x), 1.5, "x"):
        with pytest.raises(TypeError, match="cannot serialize"):
            serial.encode(obj)
    s = sp.Symbol("s", real=True, positive=True)
    assert serial.encode(s) == ["S", "s", {"positive": True, "real": True}]
