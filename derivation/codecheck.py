"""Run generated numpy source only after checking it is the arithmetic codegen writes.

:func:`load` parses the source and walks its syntax tree against a whitelist of exactly what
:func:`swimgeom.derivation.codegen.generate_numpy` emits: a docstring, ``import numpy``,
constant ``STRUCTURE``/``N_BASE``, and functions ``f(alpha1, alpha2, p)`` whose bodies assign
``p['name']`` lookups and arithmetic (+ − × ÷, small constant powers, ``numpy.sin/cos/sqrt``,
``numpy.pi``) to fresh names and return a list. Anything else — other imports, attributes,
calls, builtins, loops, large exponents — raises :class:`UnsafeSource` before a line runs, and
the module then runs with no builtins but the import of numpy. So a cache entry written by
someone else can at worst give wrong numbers, never run code.
"""

import ast
from functools import lru_cache
from typing import Any

import numpy

_NUMPY_CALLS = frozenset({"sin", "cos", "sqrt"})
_NUMPY_CONSTANTS = frozenset({"pi"})
_BINOPS = (ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow)
_UNARY = (ast.USub, ast.UAdd)
_ARGS = ("alpha1", "alpha2", "p")
_MAX_EXPONENT = 64
_MAX_SOURCE = 5_000_000  # characters; generated modules are well under 100 kB


class UnsafeSource(ValueError):
    """Source that is not of the generated, arithmetic-only form."""


def _number(node: ast.AST) -> bool:
    return isinstance(node, ast.Constant) and type(node.value) in (int, float)


def _check_expr(node: ast.AST, names: set[str]) -> None:
    if _number(node):
        return
    if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Load) and node.id in names:
        return
    if isinstance(node, ast.BinOp) and isinstance(node.op, _BINOPS):
        _check_expr(node.left, names)
        if isinstance(node.op, ast.Pow):
            exponent = node.right
            if isinstance(exponent, ast.UnaryOp) and isinstance(exponent.op, _UNARY):
                exponent = exponent.operand
            if not (_number(exponent) and abs(exponent.value) <= _MAX_EXPONENT):
                raise UnsafeSource(f"line {node.lineno}: exponent must be a small constant")
            return
        _check_expr(node.right, names)
        return
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, _UNARY):
        _check_expr(node.operand, names)
        return
    if _numpy_attribute(node, _NUMPY_CONSTANTS):
        return
    if (
        isinstance(node, ast.Call)
        and _numpy_attribute(node.func, _NUMPY_CALLS)
        and len(node.args) == 1
        and not node.keywords
    ):
        _check_expr(node.args[0], names)
        return
    raise UnsafeSource(f"line {getattr(node, 'lineno', '?')}: {type(node).__name__} not allowed")


def _numpy_attribute(node: ast.AST, allowed: frozenset[str]) -> bool:
    return (
        isinstance(node, ast.Attribute)
        and isinstance(node.ctx, ast.Load)
        and isinstance(node.value, ast.Name)
        and node.value.id == "numpy"
        and node.attr in allowed
    )


def _check_function(fn: ast.FunctionDef) -> None:
    if fn.name.startswith("_") or fn.name in ("numpy", "STRUCTURE", "N_BASE"):
        raise UnsafeSource(f"line {fn.lineno}: function name {fn.name!r} not allowed")
    a = fn.args
    if (
        [x.arg for x in a.args] != list(_ARGS)
        or a.posonlyargs
        or a.kwonlyargs
        or a.vararg
        or a.kwarg
        or a.defaults
        or fn.decorator_list
        or fn.returns
        or any(x.annotation for x in a.args)
    ):
        raise UnsafeSource(f"function {fn.name}: signature must be ({', '.join(_ARGS)})")
    body = list(fn.body)
    if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
        if not isinstance(body[0].value.value, str):
            raise UnsafeSource(f"function {fn.name}: bad docstring")
        body = body[1:]
    if not body or not isinstance(body[-1], ast.Return):
        raise UnsafeSource(f"function {fn.name} must end in a return")
    names = {"alpha1", "alpha2"}
    for stmt in body[:-1]:
        if not (
            isinstance(stmt, ast.Assign)
            and len(stmt.targets) == 1
            and isinstance(stmt.targets[0], ast.Name)
            and stmt.targets[0].id not in (*_ARGS, "numpy")
        ):
            raise UnsafeSource(f"line {stmt.lineno}: only `name = expression` is allowed")
        value = stmt.value
        if isinstance(value, ast.Subscript):  # p['L']
            ok = (
                isinstance(value.value, ast.Name)
                and value.value.id == "p"
                and isinstance(value.slice, ast.Constant)
                and isinstance(value.slice.value, str)
            )
            if not ok:
                raise UnsafeSource(f"line {stmt.lineno}: only p['name'] may be subscripted")
        else:
            _check_expr(value, names)
        names.add(stmt.targets[0].id)
    result = body[-1].value
    if not isinstance(result, ast.List):
        raise UnsafeSource(f"function {fn.name} must return a list")
    for e in result.elts:
        _check_expr(e, names)


def _check_module(tree: ast.Module) -> None:
    for i, stmt in enumerate(tree.body):
        if i == 0 and isinstance(stmt, ast.Expr) and isinstance(stmt.value, ast.Constant):
            if isinstance(stmt.value.value, str):
                continue
        if isinstance(stmt, ast.Import):
            if [(a.name, a.asname) for a in stmt.names] != [("numpy", None)]:
                raise UnsafeSource(f"line {stmt.lineno}: only `import numpy` is allowed")
        elif isinstance(stmt, ast.Assign) and len(stmt.targets) == 1:
            target = stmt.targets[0]
            if not (isinstance(target, ast.Name) and target.id in ("STRUCTURE", "N_BASE")):
                raise UnsafeSource(f"line {stmt.lineno}: unexpected module-level assignment")
            if target.id == "N_BASE" and not (
                isinstance(stmt.value, ast.Constant) and type(stmt.value.value) is int
            ):
                raise UnsafeSource(f"line {stmt.lineno}: N_BASE must be an integer")
            if target.id == "STRUCTURE" and not (
                isinstance(stmt.value, ast.Dict)
                and all(
                    isinstance(x, ast.Constant) and isinstance(x.value, str)
                    for x in (*stmt.value.keys, *stmt.value.values)
                )
            ):
                raise UnsafeSource(f"line {stmt.lineno}: STRUCTURE must map strings to strings")
        elif isinstance(stmt, ast.FunctionDef):
            _check_function(stmt)
        else:
            raise UnsafeSource(f"line {stmt.lineno}: {type(stmt).__name__} not allowed")


def _import_numpy_only(name, globals=None, locals=None, fromlist=(), level=0):  # noqa: A002
    if name != "numpy" or fromlist or level:
        raise ImportError(f"generated code may import numpy only, not {name!r}")
    return numpy


@lru_cache(maxsize=32)
def load(source: str, filename: str) -> dict[str, Any]:
    """The namespace of checked generated source (raises :class:`UnsafeSource`); memoized,
    so treat the returned namespace as read-only."""
    if not isinstance(source, str) or len(source) > _MAX_SOURCE:
        raise UnsafeSource("generated source missing or too large")
    try:
        tree = ast.parse(source, filename)
    except (SyntaxError, ValueError, RecursionError, MemoryError) as exc:
        raise UnsafeSource(f"generated source does not parse: {exc}") from None
    try:
        _check_module(tree)
    except RecursionError:
        raise UnsafeSource("generated source is nested too deeply") from None
    namespace: dict[str, Any] = {"__builtins__": {"__import__": _import_numpy_only}}
    exec(compile(tree, filename, "exec"), namespace)
    return namespace
