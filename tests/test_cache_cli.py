"""Cache behaviour and the `swimgeom inspect` / `codegen` command line."""

import json
import os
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


@pytest.mark.parametrize("fmt", ["pretty", "latex", "srepr", "c", "python"])
def test_inspect_formats(capsys, fmt):
    assert (
        main(
            [
                "inspect",
                "low_re",
                "--entry",
                "theta,alpha1",
                "--format",
                fmt,
                "--param",
                "drag_ratio=3",
            ]
        )
        == 0
    )
    out = capsys.readouterr().out
    assert out.strip() and "alpha" in out.replace("α", "alpha")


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
