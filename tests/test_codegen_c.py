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


@pytest.mark.slow  # compiles and runs C for each regime
@pytest.mark.parametrize(
    "regime,options",
    [("low_re", {}), ("high_re", {}), ("high_re", {"added_mass": "potential_flow"})],
)
def test_c_matches_sympy(tmp_path, regime, options):
    assert CC, "a C compiler is required"
    d = derive(regime, **options)
    header, source = generate_c(d)
    prefix = c_prefix(d.cache_inputs)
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
    params = list(d.free_parameters)

    class P(ctypes.Structure):
        _fields_ = [(s.name, ctypes.c_double) for s in params]

    fn = getattr(so, f"{prefix}_geometry")
    fn.restype = ctypes.c_int
    rng = np.random.default_rng(3)
    a1s, a2s = d.shape
    for trial in range(3):  # the defaults, then random values of every parameter symbol
        values = d.parameter_values(**options)
        if trial:
            values = {
                s: sp.Float(sp.N(v, 30) * rng.uniform(0.5, 2.0), 30) for s, v in values.items()
            }
        p = P(*[float(values[s]) for s in params])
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
            A, dA, M, dM = (
                (ctypes.c_double * 6)(),
                (ctypes.c_double * 12)(),
                (ctypes.c_double * 4)(),
                (ctypes.c_double * 8)(),
            )
            assert fn(ctypes.byref(p), ctypes.c_double(a1), ctypes.c_double(a2), A, dA, M, dM) == 0
            got = {
                "A": np.array(A).reshape(3, 2),
                "dA1": np.array(dA[:6]).reshape(3, 2),
                "dA2": np.array(dA[6:]).reshape(3, 2),
                "M": np.array(M).reshape(2, 2),
                "dM1": np.array(dM[:4]).reshape(2, 2),
                "dM2": np.array(dM[4:]).reshape(2, 2),
            }
            at = {a1s: sp.Float(a1, 30), a2s: sp.Float(a2, 30)}
            for name, expr in expected.items():
                ref = np.array(expr.evalf(30, subs=at), dtype=float)
                scale = max(1.0, float(np.max(np.abs(ref))))
                np.testing.assert_allclose(got[name], ref, atol=1e-11 * scale, err_msg=name)
