"""Cache behaviour and the `swimgeom inspect` / `codegen` command line."""

import json
import math
import os
import re
import subprocess
import sys
import time

import pytest

from swimgeom.cli import main
from swimgeom.derivation import cache, derive
from swimgeom.derivation.codegen import generate_c, generate_js
from swimgeom.derivation.numeric import evaluator_source
from swimgeom.derivation.parameters import REGIMES


def test_cache_hit_is_fast_and_keyed(derivation_cache):
    derive("low_re")
    t = time.perf_counter()
    derive("low_re")
    assert time.perf_counter() - t < 2.0  # generous: the benchmark reports the real figure
    key = cache.key({"regime": "low_re", "drag_model": "rft"})
    assert (derivation_cache / f"low_re-rft-{key}.json").is_file()
    assert key != cache.key({"regime": "low_re", "drag_model": "kinematic_snake"})


def test_numeric_model_needs_no_sympy_once_cached(derivation_cache):
    """A model process loads the generated numpy code from the cache without importing SymPy."""
    derive("low_re").numeric()  # fills the cache (derivation and generated numpy module)
    code = (
        "import sys; from swimgeom.derivation.numeric import numeric_swimmer; "
        "a = numeric_swimmer('low_re', drag_ratio=3).connection(0.0, 0.0); "
        "print('sympy' in sys.modules, a[2, 1])"
    )
    env = {**os.environ, "SWIMGEOM_CACHE": str(derivation_cache)}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    imported, a_theta = out.stdout.split()
    assert imported == "False"
    assert float(a_theta) == pytest.approx(7 / 27)  # θ row at the straight shape: r-independent


def test_inspect_at_json(capsys):
    assert main(["inspect", "low_re", "--at", "0", "0"]) == 0
    a = json.loads(capsys.readouterr().out)["A"]
    assert a[1] == pytest.approx([1 / 18, 1 / 18]) and a[2] == pytest.approx([-7 / 27, 7 / 27])
    assert (
        main(["inspect", "high_re", "--at", "0.3", "0.2", "--param", "added_mass=potential_flow"])
        == 0
    )
    b = json.loads(capsys.readouterr().out)["A"]
    assert main(["inspect", "high_re", "--at", "0.3", "0.2"]) == 0
    c = json.loads(capsys.readouterr().out)["A"]
    assert b[2][0] != pytest.approx(c[2][0])
    assert main(["inspect", "high_re", "--at", "0", "0"]) == 0  # its x row evaluates to −0.0
    text = capsys.readouterr().out
    assert json.loads(text)["A"][0] == [0, 0] and "-0.0" not in text


LOW_GIVEN = {"length": 1.3, "link_ratio": 1.7, "drag_ratio": 3.0, "drag_coefficient": 0.7}
EVERY = {**LOW_GIVEN, "hydrodynamics": "paper", "drag_model": "rft"}  # named, though defaults
ENTRIES = [(i, j) for i in ("x", "y", "theta") for j in ("alpha1", "alpha2")]


def _inspect(capsys, *argv) -> str:
    assert main(["inspect", *argv]) == 0
    return capsys.readouterr().out


def _given(params: dict) -> list[str]:
    return [a for k, v in params.items() for a in ("--param", f"{k}={v}")]


@pytest.mark.parametrize("fmt", ["python", "c", "srepr"])
def test_inspect_prints_the_connection_the_model_evaluates(capsys, fmt):
    """With every parameter given, each printed entry is a closed form in α1, α2 alone whose
    value at a shape is the generated model's A there (the python and C text evaluated as
    Python, the srepr one rebuilt by SymPy)."""
    import sympy as sp

    from swimgeom.derivation.numeric import numeric_swimmer

    shape = {"alpha1": 0.4, "alpha2": -1.1}
    want = numeric_swimmer("low_re", **LOW_GIVEN).connection(*shape.values())
    names = {"math": math, "sin": math.sin, "cos": math.cos, "pow": pow, "sqrt": math.sqrt}
    for k, (row, col) in enumerate(ENTRIES):
        text = _inspect(
            capsys, "low_re", *_given(EVERY), "--entry", f"{row},{col}", "--format", fmt
        )
        if fmt == "srepr":
            e = eval(text, vars(sp))
            assert {s.name for s in e.free_symbols} <= set(shape)
            value = float(e.subs({sp.Symbol(n, real=True): v for n, v in shape.items()}))
        else:
            assert ("math.sin" in text) == (fmt == "python") and "sin(alpha1)" in text
            value = eval(text, {**names, **shape})
        assert value == pytest.approx(want[divmod(k, 2)], rel=1e-12, abs=1e-15), (row, col)


def test_inspect_prints_every_entry_labelled_and_substitutes_only_what_is_given(capsys):
    """Without --entry: the six entries in order, each headed and as --entry prints it (pretty
    by default). Only the symbols the given parameters determine are substituted: the high-Re
    links' a is L (the paper's) unless the length fixes both."""
    every = _inspect(capsys, "low_re", "--param", "drag_ratio=3")
    parts = re.split(r"^(A\[\w+, \w+\] =)\n", every, flags=re.M)
    assert parts[0] == "" and parts[1::2] == [f"A[{row}, {col}] =" for row, col in ENTRIES]
    for body, (row, col) in zip(parts[2::2], ENTRIES, strict=True):
        one = _inspect(capsys, "low_re", "--param", "drag_ratio=3", "--entry", f"{row},{col}")
        assert body == one + "\n" and ("α₁" in one or "α₂" in one)
    symbols = _inspect(capsys, "low_re", "--param", "drag_ratio=3", "--format", "srepr")
    assert "Symbol('L'" in symbols and "Symbol('r'" not in symbols
    assert "Symbol('lamda'" in symbols and "Symbol('k'" not in symbols  # k cancels from A
    regime = "".join(["high", "_re"])  # a string built at run time, as argv's are
    high = _inspect(capsys, regime, "--entry", "x,alpha1", "--format", "srepr")
    assert "Symbol('a'" not in high and "Symbol('L'" in high and "Symbol('b'" in high
    high = _inspect(
        capsys, "high_re", "--entry", "x,alpha1", "--format", "srepr", "--param", "aspect_ratio=5"
    )
    assert "Symbol('b'" not in high and "Symbol('L'" in high
    latex = _inspect(capsys, "low_re", "--entry", "y,alpha2", "--format", "latex")
    assert "\\sin{\\left(\\alpha_{1} \\right)}" in latex


def test_inspect_angles_are_joint_angles(capsys):
    for edge in (2 * math.pi, -2 * math.pi):
        assert main(["inspect", "low_re", "--at", repr(edge), "0"]) == 0
    capsys.readouterr()
    for bad, message in (
        (math.nextafter(2 * math.pi, 7), "|angle| ≤ 2π"),
        ("nan", "|angle| ≤ 2π"),
        ("one", "is not a number"),
    ):
        with pytest.raises(SystemExit):
            main(["inspect", "low_re", "--at", str(bad), "0"])
        assert message in capsys.readouterr().err


def test_inspect_a_model_without_closed_form_solves_one_shape(capsys):
    """hydrodynamics=decoupled|coupled: the solver's A and ∂A at --at, as JSON (the coupled
    one with its resolution and measured accuracy); asking for a printed form is refused."""
    from swimgeom.hydrodynamics import swimmer

    for model, extra in (
        ("decoupled", set()),
        ("coupled", {"resolution", "resolution_unit", "accuracy"}),
    ):
        given = {"hydrodynamics": model, "joint_gap": 0.3}
        record = json.loads(_inspect(capsys, "high_re", *_given(given), "--at", "0.5", "-0.2"))
        assert set(record) == {"A", "dA"} | extra
        geo, _, resolution, accuracy = swimmer("high_re", **given).solve(0.5, -0.2)
        assert record["A"] == geo.A.tolist() and record["dA"] == geo.dA.tolist()
        if extra:
            assert (record["resolution"], record["accuracy"]) == (resolution, accuracy)
            assert record["resolution_unit"] == "nodes per ellipse" and accuracy < 1e-8
        for misuse in (
            [],
            ["--at", "0.5", "-0.2", "--format", "c"],
            ["--at", "0.5", "-0.2", "--entry", "0,0"],
        ):
            assert main(["inspect", "high_re", *_given(given), *misuse]) == 2
            assert f"hydrodynamics={model} has no closed form" in capsys.readouterr().err


@pytest.mark.parametrize(
    "argv,message",
    [
        (["inspect", "mid_re"], "unknown regime 'mid_re'"),
        (["inspect", "low_re", "--param", "drag_ratio=abc", "--at", "0", "0"], "drag_ratio"),
        (["inspect", "low_re", "--param", "nonsense"], "NAME=VALUE"),
        (["inspect", "low_re", "--entry", "3,0"], "entry row"),
        (["inspect", "low_re", "--entry", "x"], "ROW,COL"),
        (["inspect", "high_re", "--param", "colour=red"], "unknown high_re parameter 'colour'"),
    ],
)
def test_inspect_errors_are_one_line(capsys, argv, message):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and "\n" not in err


@pytest.mark.slow  # two cold derivations in fresh processes
def test_codegen_is_deterministic(tmp_path, derivation_cache):
    outs = []
    for seed in ("1", "2"):
        out = tmp_path / seed
        env = {
            **os.environ,
            "PYTHONHASHSEED": seed,
            "SWIMGEOM_CACHE": str(tmp_path / f"cache{seed}"),
        }
        subprocess.run(
            [
                sys.executable,
                "-m",
                "swimgeom.cli",
                "codegen",
                "--out",
                str(out),
                "--regime",
                "low_re",
            ],
            check=True,
            env=env,
            capture_output=True,
        )
        outs.append({p.name: p.read_bytes() for p in out.iterdir() if p.is_file()})
    assert outs[0] == outs[1] and sorted(outs[0]) == [
        "swimgeom_low_re.c",
        "swimgeom_low_re.h",
        "swimgeom_low_re.js",
        "swimgeom_low_re.py",
    ]
    d = derive("low_re")  # and each file is its printer's output
    header, source = generate_c(d)
    assert outs[0]["swimgeom_low_re.h"].decode() == header
    assert outs[0]["swimgeom_low_re.c"].decode() == source
    assert outs[0]["swimgeom_low_re.py"].decode() == evaluator_source("low_re", d.variant)
    assert outs[0]["swimgeom_low_re.js"].decode() == generate_js(d)


def test_codegen_checks_every_target_before_deriving(tmp_path, monkeypatch, capsys):
    """Under the names it writes; a target it cannot write stops it before any SymPy work."""
    from swimgeom.derivation import swimmer
    from swimgeom.files import write

    def derive(*args, **kwargs):
        raise RuntimeError("derived")

    monkeypatch.setattr(swimmer, "derive", derive)
    blocker = tmp_path / "a file"
    blocker.write_text("")
    assert main(["codegen", "--out", str(blocker / "codegen")]) == 2
    err = capsys.readouterr().err.strip()
    assert "cannot write" in err and "swimgeom_low_re.h: Not a directory" in err
    checked = []
    monkeypatch.setattr(write, "check_writable", lambda path: checked.append(path.name))
    assert main(["codegen", "--out", str(tmp_path), "--regime", "high_re"]) == 2
    assert "derived" in capsys.readouterr().err
    assert checked == [f"swimgeom_high_re.{ext}" for ext in ("h", "c", "py", "js")]
    checked.clear()
    assert main(["codegen", "--out", str(tmp_path)]) == 2  # both regimes by default
    assert checked == [f"swimgeom_{r}.{e}" for r in REGIMES for e in ("h", "c", "py", "js")]
