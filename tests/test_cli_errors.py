"""Bad input to the command line: one line naming the file or parameter, exit status 2."""

import json

import numpy as np
import pytest

from swimgeom.cli import main
from swimgeom.derivation.numeric import SingularShape, numeric_swimmer


@pytest.fixture(scope="module")
def coords(tmp_path_factory):
    path = tmp_path_factory.mktemp("coords") / "oc.npz"
    assert main(["optimize", "low_re", "--points", "9", "--out", str(path)]) == 0
    return path


def bad_files(tmp_path, coords):
    empty = tmp_path / "empty.npz"
    empty.write_bytes(b"")
    truncated = tmp_path / "truncated.npz"
    truncated.write_bytes(coords.read_bytes()[:200])
    text = tmp_path / "text.npz"
    text.write_text("alpha,beta\n1,2\n")
    keyless = tmp_path / "keyless.npz"
    np.savez(keyless, something=np.zeros(3))
    return {
        "empty": (empty, "truncated or not an .npz archive"),
        "truncated": (truncated, "truncated or not an .npz archive"),
        "text": (text, "truncated or not an .npz archive"),
        "keyless": (keyless, "it has no alpha, beta_x"),
        "missing": (tmp_path / "nope.npz", "no such file"),
    }


@pytest.mark.parametrize("kind", ["empty", "truncated", "text", "keyless", "missing"])
def test_bad_coordinates_files(tmp_path, coords, capsys, kind):
    path, message = bad_files(tmp_path, coords)[kind]
    argv = ["fields", "low_re", "--coordinates", str(path), "--out", str(tmp_path / "f.npz")]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert str(path) in err and message in err and "\n" not in err


@pytest.mark.parametrize(
    "argv,message",
    [
        (["optimize", "low_re", "--points", "3"], "need at least 4 nodes per axis"),
        (["optimize", "low_re", "--points", "100000"], "GiB are available: use at most"),
        (["optimize", "low_re", "--param", "length=2", "--param", "length=3"], "given twice"),
        (["inspect", "high_re", "--param", "length=1e40", "--param", "length=2"], "given twice"),
        (["inspect", "high_re", "--param", "length=1e400", "--at", "0", "0"], "must be finite"),
        (["inspect", "high_re", "--param", "fluid_density=1e200", "--at", "0", "0"], "outside"),
        (["inspect", "low_re", "--param", "drag_ratio=1e308", "--at", "0", "0"], "outside"),
        (
            ["inspect", "low_re", "--param", "drag_model=kinematic_snake", "--at", "0", "0"],
            "kinematic_snake is singular wherever alpha1 = alpha2",
        ),
        (["optimize", "low_re", "--param", "drag_model=kinematic_snake"], "grid-based steps"),
    ],
)
def test_one_line_errors(tmp_path, capsys, argv, message):
    if argv[0] == "optimize":
        argv = [*argv, "--out", str(tmp_path / "x.npz")]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and "\n" not in err
    assert not (tmp_path / "x.npz").exists()


def test_angles_out_of_range_are_refused(capsys):
    with pytest.raises(SystemExit) as e:
        main(["inspect", "low_re", "--at", "1e300", "0"])
    assert e.value.code == 2
    assert "|angle| ≤ 2π" in capsys.readouterr().err


def test_checks_come_before_work(tmp_path, coords, capsys):
    """`strokes --tolerance 0` was refused after 3.5 s; an unwritable --summary still let the
    sweep write its CSV."""
    out = tmp_path / "s.json"
    argv = ["strokes", "low_re", "--coordinates", str(coords), "--tolerance", "0"]
    assert main([*argv, "--out", str(out)]) == 2
    assert "--tolerance 0.0 must be in [1e-13, 0.01)" in capsys.readouterr().err
    csv = tmp_path / "sweep.csv"
    blocker = tmp_path / "file"
    blocker.write_text("x")
    argv = ["sweep", "low_re", "--coordinates", str(coords), "--amplitudes", "0.5"]
    assert main([*argv, "--out", str(csv), "--summary", str(blocker / "s.json")]) == 2
    assert not csv.exists()


def test_files_made_by_the_cli_record_every_parameter(tmp_path, coords):
    """The workflow passes every parameter; a CLI run with none must record the same."""
    out = tmp_path / "shapes.json"
    argv = ["shapes", "low_re", "--coordinates", str(coords), "--shape", "0.1,0.2"]
    assert main([*argv, "--out", str(out)]) == 0
    assert json.loads(out.read_text())["parameters"] == {
        "aspect_ratio": None,
        "drag_coefficient": 1.0,
        "drag_model": "rft",
        "drag_ratio": 2.0,
        "hydrodynamics": "paper",
        "joint_gap": None,
        "length": 1.0,
        "link_ratio": 1.0,
        "resolution": None,
        "viscosity": None,
    }


@pytest.mark.parametrize("regime", ["low_re", "high_re"])
@pytest.mark.parametrize("length", [1e-60, 1e-40, 1e-36, 1e35, 1e60])
def test_any_representable_length_gives_exact_results(regime, length):
    """High-Re length 1e-36 was 21 % off, 1e-40 NaN, 1e35 infinite: evaluation is now
    nondimensional, so A's x, y rows scale exactly with the length and its θ row not at all,
    and M scales with L³ (low Re) or L⁴ (high Re)."""
    unit = numeric_swimmer(regime).geometry(0.4, -1.1)
    scaled = numeric_swimmer(regime, length=length).geometry(0.4, -1.1)
    np.testing.assert_allclose(scaled.A[:2], unit.A[:2] * length, rtol=1e-14)
    np.testing.assert_allclose(scaled.A[2], unit.A[2], rtol=1e-14)
    np.testing.assert_allclose(scaled.dA[:, :2], unit.dA[:, :2] * length, rtol=1e-13)
    power = 3 if regime == "low_re" else 4
    np.testing.assert_allclose(scaled.M, unit.M * length**power, rtol=1e-13)


def test_density_scale_drops_out():
    unit = numeric_swimmer("high_re", body_density=2.0)
    scaled = numeric_swimmer("high_re", fluid_density=1e-50, body_density=2e-50)
    np.testing.assert_allclose(scaled.connection(0.3, 0.9), unit.connection(0.3, 0.9), rtol=1e-14)
    np.testing.assert_allclose(scaled.metric(0.3, 0.9), unit.metric(0.3, 0.9) * 1e-50, rtol=1e-14)


def test_singular_shapes_raise_in_the_api():
    snake = numeric_swimmer("low_re", drag_model="kinematic_snake")
    with pytest.raises(SingularShape, match=r"at \(alpha1, alpha2\) = \(0.5, 0.5\) \(1 of 2"):
        snake.connection(np.array([0.1, 0.5]), np.array([0.3, 0.5]))


def test_coordinates_of_another_shape_or_swimmer_are_refused(tmp_path, coords, capsys):
    arrays = dict(np.load(coords))
    arrays["beta_y"] = arrays["beta_y"][:-1]
    cropped = tmp_path / "cropped.npz"
    np.savez(cropped, **arrays)
    out = str(tmp_path / "f.npz")
    assert main(["fields", "low_re", "--coordinates", str(cropped), "--out", out]) == 2
    assert (
        "is not a valid optimized-coordinates file: β arrays are not 9×9" in capsys.readouterr().err
    )
    for argv in (["high_re"], ["low_re", "--param", "drag_ratio=3"]):
        assert main(["fields", *argv, "--coordinates", str(coords), "--out", out]) == 2
        err = capsys.readouterr().err
        assert f"{coords} was made for low_re with" in err and "rerun the optimize step" in err
    assert not (tmp_path / "f.npz").exists()
