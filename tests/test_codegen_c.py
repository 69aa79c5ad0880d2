"""The generated C, compiled with the system compiler, against the sympy expressions."""

import ctypes
import shutil
import subprocess

import numpy as np
import pytest
import sympy as sp

from swimgeom.derivation import derive
from swimgeom.derivation.codegen import c_prefix, generate_c

CC = shutil.which("cc") or shutil.which("gcc")


@pytest.mark.parametrize(
    "regime,options",
    [("low_re", {}), ("high_re", {}), ("high_re", {"added_mass": "potential_flow"})],
)
def test_c_matches_sympy(tmp_path, regime, options):
    assert CC, "a C compiler is required"
    d = derive(regime, **options)
    header, source = generate_c(d)
    prefix = c_prefix(d)
    (tmp_path / f"{prefix}.h").write_text(header)
    (tmp_path / f"{prefix}.c").write_text(source)
    lib = tmp_path / "lib.so"
    subprocess.run(
        [
            CC,
            "-std=c99",
            "-O2",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            "-shared",
            "-fPIC",
            "-o",
            str(lib),
            str(tmp_path / f"{prefix}.c"),
            "-lm",
        ],
        check=True,
    )
    so = ctypes.CDLL(str(lib))
    values = d.parameter_values(**options)
    params = list(d.free_parameters)

    class P(ctypes.Structure):
        _fields_ = [(s.name, ctypes.c_double) for s in params]

    p = P(*[float(values[s]) for s in params])
    fn = getattr(so, f"{prefix}_geometry")
    fn.restype = ctypes.c_int
    a_sym = d.local_connection.xreplace(values)
    m_sym = d.metric.xreplace(values)
    a1s, a2s = d.shape
    for a1, a2 in np.random.default_rng(3).uniform(-3, 3, size=(5, 2)):
        A, dA, M, dM = (
            (ctypes.c_double * 6)(),
            (ctypes.c_double * 12)(),
            (ctypes.c_double * 4)(),
            (ctypes.c_double * 8)(),
        )
        assert fn(ctypes.byref(p), ctypes.c_double(a1), ctypes.c_double(a2), A, dA, M, dM) == 0
        at = {a1s: sp.Float(a1, 30), a2s: sp.Float(a2, 30)}
        ref = np.array(a_sym.evalf(30, subs=at), dtype=float)
        np.testing.assert_allclose(np.array(A).reshape(3, 2), ref, atol=1e-12)
        np.testing.assert_allclose(
            np.array(M).reshape(2, 2), np.array(m_sym.evalf(30, subs=at), dtype=float), atol=1e-12
        )
        dref = np.array(a_sym.diff(a1s).evalf(30, subs=at), dtype=float)
        np.testing.assert_allclose(np.array(dA[:6]).reshape(3, 2), dref, atol=1e-11)
