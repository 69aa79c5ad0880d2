"""Data-only serialization of the SymPy objects a derivation holds (for the disk cache).

An expression becomes a JSON tree: integers as numbers, ``["Q", p, q]`` rationals,
``["pi"]``, ``["S", name, {assumption: bool}]`` symbols, ``[head, *args]`` for the heads in
:data:`HEADS` (Add, Mul, Pow, sin, cos) and ``["Matrix", rows, cols, [entries…]]``. Decoding
builds objects through that whitelist only — nothing is evaluated or imported — and raises
:class:`DecodeError` on anything else, so a cache entry can hold wrong data but never code.
Round trips are exact (``decode(encode(e)) == e``, structurally).
"""

from typing import Any

import sympy as sp
from sympy.core.assumptions import _assume_defined

HEADS = {"Add": sp.Add, "Mul": sp.Mul, "Pow": sp.Pow, "sin": sp.sin, "cos": sp.cos}
_ARITY = {"Pow": 2, "sin": 1, "cos": 1}  # Add and Mul take one or more
_ASSUMPTIONS = frozenset(_assume_defined)
_MAX_INT_DIGITS = 200  # exact coefficients of a derivation are far shorter


class DecodeError(ValueError):
    """Serialized data that is not an expression tree of the whitelisted kinds."""


def encode(obj: Any) -> Any:
    """JSON-ready tree of an expression or matrix (raises TypeError for unsupported kinds)."""
    if isinstance(obj, sp.MatrixBase):
        return ["Matrix", obj.rows, obj.cols, [encode(e) for e in obj]]
    if isinstance(obj, sp.Integer):
        return int(obj)
    if isinstance(obj, sp.Rational):
        return ["Q", int(obj.p), int(obj.q)]
    if obj is sp.pi:
        return ["pi"]
    if isinstance(obj, sp.Symbol):
        return ["S", obj.name, dict(obj._assumptions_orig)]
    head = type(obj).__name__
    if HEADS.get(head) is type(obj):
        return [head, *(encode(a) for a in obj.args)]
    raise TypeError(f"cannot serialize {type(obj).__name__} ({obj!r:.60})")


def _int(value: Any) -> int:
    if type(value) is not int or len(str(abs(value))) > _MAX_INT_DIGITS:
        raise DecodeError(f"expected a (short) integer, got {value!r:.60}")
    return value


def decode(tree: Any) -> Any:
    """The expression or matrix of a tree made by :func:`encode`."""
    if type(tree) is int:
        return sp.Integer(_int(tree))
    if not isinstance(tree, list) or not tree or not isinstance(tree[0], str):
        raise DecodeError(f"not an expression node: {tree!r:.60}")
    head, args = tree[0], tree[1:]
    if head == "Q" and len(args) == 2:
        p, q = _int(args[0]), _int(args[1])
        if q <= 0:
            raise DecodeError(f"rational with denominator {q}")
        return sp.Rational(p, q)
    if head == "pi" and not args:
        return sp.pi
    if head == "S" and len(args) == 2:
        name, assumptions = args
        ok = isinstance(name, str) and isinstance(assumptions, dict)
        if not ok or not all(k in _ASSUMPTIONS and type(v) is bool for k, v in assumptions.items()):
            raise DecodeError(f"bad symbol {args!r:.60}")
        return sp.Symbol(name, **assumptions)
    if head == "Matrix" and len(args) == 3:
        rows, cols, entries = _int(args[0]), _int(args[1]), args[2]
        if not isinstance(entries, list) or rows < 0 or cols < 0 or len(entries) != rows * cols:
            raise DecodeError(f"bad matrix {rows}×{cols}")
        return sp.Matrix(rows, cols, [decode(e) for e in entries])
    if head in HEADS and args and len(args) == _ARITY.get(head, len(args)):
        return HEADS[head](*(decode(a) for a in args), evaluate=False)
    raise DecodeError(f"unknown node {head!r:.40} with {len(args)} arguments")
