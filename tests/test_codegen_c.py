"""The generated C, compiled with the system compiler, against the sympy expressions (slow)
and against the generated numpy module at random parameters (fast)."""

import ctypes
import shutil
import subprocess

import numpy as np
import pytest
import sympy as sp

from swimgeom.derivation import derive
from swimgeom.derivation.codegen import c_prefix, generate_c
from swimgeom.derivation.numeric import numeric_swimmer
from swimgeom.derivation.parameters import resolve, symbol_values

CC = shutil.which("cc") or shutil.which("gcc")


def compiled(tmp_path, d, optimise="-O2"):
    """The derivation's generated C as a loaded shared library, with its parameter struct."""
    assert CC, "a C compiler is required"
    header, source = generate_c(d)
    prefix = c_prefix(d.cache_inputs)
    (tmp_path / f"{prefix}.h").write_text(header)
    (tmp_path / f"{prefix}.c").write_text(source)
    lib = tmp_path / "lib.so"
    flags = ["-std=c99", optimise, "-Wall", "-Wextra", "-Werror", "-pedantic", "-shared", "-fPIC"]
    subprocess.run([CC, *flags, "-o", str(lib), str(tmp_path / f"{prefix}.c"), "-lm"], check=True)

    class P(ctypes.Structure):
        _fields_ = [(s.name, ctypes.c_double) for s in d.free_parameters]

    return ctypes.CDLL(str(lib)), P, prefix


def call_geometry(fn, p, a1, a2):
    """(status, A 3×2, [∂A/∂α1, ∂A/∂α2], M 2×2, [∂M/∂α1, ∂M/∂α2]) of ``<prefix>_geometry``."""
    A, dA, M, dM = ((ctypes.c_double * n)() for n in (6, 12, 4, 8))
    status = fn(ctypes.byref(p), ctypes.c_double(a1), ctypes.c_double(a2), A, dA, M, dM)
    return (
        status,
        np.array(A).reshape(3, 2),
        np.array(dA).reshape(2, 3, 2),
        np.array(M).reshape(2, 2),
        np.array(dM).reshape(2, 2, 2),
    )


@pytest.mark.parametrize(
    "regime",
    ["low_re", pytest.param("high_re", marks=pytest.mark.slow)],  # high Re: its C prints in 5 s
)
def test_c_matches_the_numpy_module_at_random_parameters(tmp_path, regime, random_parameters):
    """Every C entry point that takes angles (geometry, connection) against the numpy module,
    itself checked against SymPy and a hand-written assembly (test_derivation.py)."""
    d = derive(regime)
    so, P, prefix = compiled(tmp_path, d, optimise="-O0")
    geometry, connection = so[f"{prefix}_geometry"], so[f"{prefix}_connection"]
    rng = np.random.default_rng(5)
    for _ in range(3):
        params = random_parameters(regime, rng)
        values = symbol_values(regime, resolve(regime, **params))
        p = P(*[values[s.name] for s in d.free_parameters])
        n = numeric_swimmer(regime, **params)
        for a1, a2 in rng.uniform(-3, 3, size=(3, 2)):
            status, A, dA, M, dM = call_geometry(geometry, p, a1, a2)
            want = n.geometry(a1, a2)
            scale = np.max(np.abs(want.M))
            assert status == 0
            np.testing.assert_allclose(A, want.A, atol=1e-12)
            np.testing.assert_allclose(dA, want.dA, atol=1e-11)
            np.testing.assert_allclose(M, want.M, atol=1e-12 * scale)
            np.testing.assert_allclose(dM, want.dM, atol=1e-11 * scale)
            only = (ctypes.c_double * 6)()
            assert connection(ctypes.byref(p), ctypes.c_double(a1), ctypes.c_double(a2), only) == 0
            np.testing.assert_allclose(np.array(only).reshape(3, 2), want.A, atol=1e-12)


@pytest.mark.slow  # compiles the generated C
def test_trig_entry_points_refuse_any_piece_that_is_not_finite(tmp_path):
    """A coefficient table with one NaN entry (as an overflowing or corrupted caller's would
    be): `geometry_trig` returns -1 exactly when one of the 33 pieces it divides is not
    finite, `connection_trig` exactly when one of the 7 pieces of A is, and else give finite
    outputs; some entries spoil only the ∂/∂α2 pieces, so every piece's check is exercised."""
    from swimgeom.derivation.codegen import N_BASE, N_CONNECTION, trig_forms

    d = derive("low_re")
    so, P, prefix = compiled(tmp_path, d, optimise="-O0")
    n = trig_forms(d).n_coefficients

    class Coefficients(ctypes.Structure):
        _fields_ = [("c", ctypes.c_double * n)]

    values = symbol_values("low_re", resolve("low_re"))
    params, good = P(*[values[s.name] for s in d.free_parameters]), Coefficients()
    so[f"{prefix}_prepare"](ctypes.byref(params), ctypes.byref(good))
    trig = [ctypes.c_double(f(a)) for a in (0.7, -0.4) for f in (np.sin, np.cos)]
    first_spoilt = set()
    for j in range(n):
        c = Coefficients()
        c.c[:] = good.c[:]
        c.c[j] = np.nan
        q, base = (ctypes.c_double * (3 * N_BASE))(), (ctypes.c_double * N_CONNECTION)()
        so[f"{prefix}_pieces_trig"](ctypes.byref(c), *trig, q)
        so[f"{prefix}_base_trig"](ctypes.byref(c), *trig, base)
        spoilt = ~np.isfinite(np.array(q))
        A, dA, M, dM = ((ctypes.c_double * k)() for k in (6, 12, 4, 8))
        status = so[f"{prefix}_geometry_trig"](ctypes.byref(c), *trig, A, dA, M, dM)
        assert status == (-1 if spoilt.any() else 0), j
        if status == 0:
            assert all(np.isfinite(np.array(x)).all() for x in (A, dA, M, dM)), j
        else:
            first_spoilt.add(int(np.argmax(spoilt)))
        only = (ctypes.c_double * 6)()
        status = so[f"{prefix}_connection_trig"](ctypes.byref(c), *trig, only)
        assert status == (0 if np.isfinite(np.array(base)).all() else -1), j
        assert status == -1 or np.isfinite(np.array(only)).all(), j
    assert 0 in first_spoilt and max(first_spoilt) >= 2 * N_BASE


@pytest.mark.slow  # compiles and runs C for each regime
@pytest.mark.parametrize(
    "regime,options",
    [("low_re", {}), ("high_re", {}), ("high_re", {"added_mass": "potential_flow"})],
)
def test_c_matches_sympy(tmp_path, regime, options):
    d = derive(regime, **options)
    so, P, prefix = compiled(tmp_path, d)
    fn = so[f"{prefix}_geometry"]  # returns int, ctypes' default
    rng = np.random.default_rng(3)
    a1s, a2s = d.shape
    for trial in range(3):  # the defaults, then random values of every parameter symbol
        values = d.parameter_values(**options)
        if trial:
            values = {
                s: sp.Float(sp.N(v, 30) * rng.uniform(0.5, 2.0), 30) for s, v in values.items()
            }
        p = P(*[float(values[s]) for s in d.free_parameters])
        a_sym = d.local_connection.xreplace(values)
        m_sym = d.metric.xreplace(values)
        expected = {
            "A": a_sym,
            "dA1": a_sym.diff(a1s),
            "dA2": a_sym.diff(a2s),
            "M": m_sym,
            "dM1": m_sym.diff(a1s),
            "dM2": m_sym.diff(a2s),
        }
        for a1, a2 in rng.uniform(-3, 3, size=(3, 2)):
            status, A, dA, M, dM = call_geometry(fn, p, a1, a2)
            assert status == 0
            got = {"A": A, "dA1": dA[0], "dA2": dA[1], "M": M, "dM1": dM[0], "dM2": dM[1]}
            at = {a1s: sp.Float(a1, 30), a2s: sp.Float(a2, 30)}
            for name, expr in expected.items():
                ref = np.array(expr.evalf(30, subs=at), dtype=float)
                scale = max(1.0, float(np.max(np.abs(ref))))
                np.testing.assert_allclose(got[name], ref, atol=1e-11 * scale, err_msg=name)


def test_trig_forms_are_read_only():
    """The CSE'd forms the C and JavaScript printers share cannot be changed by either."""
    import dataclasses

    from swimgeom.derivation.codegen import trig_forms

    forms = trig_forms(derive("low_re"))
    with pytest.raises(dataclasses.FrozenInstanceError):
        forms.n_coefficients = 0
