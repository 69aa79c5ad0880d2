"""The FMUs in real importers (fmpy, libcosimpy, our own C driver natively and under wine),
their validators, rebuilds from sources/, and misuse under AddressSanitizer and valgrind."""

import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from conftest import require
from fmpy.build import build_platform_binary
from fmpy.validation import validate_fmu

from swimgeom.derivation import derive
from swimgeom.derivation.codegen import c_prefix, generate_c
from swimgeom.derivation.numeric import numeric_swimmer
from swimgeom.fmu import build as fmu_build
from swimgeom.fmu import checks
from swimgeom.hydrodynamics.table import build as build_table
from swimgeom.hydrodynamics.table import load as load_table
from swimgeom.model import analysis, formats, gait, se2, strokes
from swimgeom.model.fields import Grid

pytestmark = pytest.mark.slow  # builds and imports the FMUs
DRIVER = Path(__file__).parent / "c" / "fmi2_driver.c"
HEADERS = fmu_build.HEADERS


def fmu_inputs(root: Path) -> tuple[Path, list[Path], list[Path]]:
    """Generated C, optimized-coordinate tables and small coupled connection tables (regimes
    3, 4) as the workflow's steps make them, written under `root`. The C mutation run
    (benchmarks/mutation_c.py) names one fresh folder in $SWIMGEOM_FMU_TEST_INPUTS for all its
    mutants, which change only fmu/src: the inputs are made once there and reused."""
    shared = os.environ.get("SWIMGEOM_FMU_TEST_INPUTS")
    root = Path(shared) if shared else root
    codegen = root / "codegen"
    tables = {
        case: root / f"table_{case}_{fmu_build.TABLE_CASES[case][0]}.npz"
        for case in fmu_build.COUPLED_REGIMES.values()
    }
    coords = [root / f"coords_{k}.npz" for k in range(len(fmu_build.TABLE_CASES))]
    if (root / "complete").is_file():
        return codegen, coords, list(tables.values())
    codegen.mkdir(parents=True, exist_ok=True)
    for regime in ("low_re", "high_re"):
        d = derive(regime)
        header, source = generate_c(d)
        (codegen / f"{c_prefix(d.cache_inputs)}.h").write_text(header)
        (codegen / f"{c_prefix(d.cache_inputs)}.c").write_text(source)
    for case, points in zip(tables, (11, 9), strict=True):
        regime, params = fmu_build.TABLE_CASES[case]
        formats.save_npz(tables[case], **build_table(regime, params, points, workers=1))
    for k, (regime, params) in enumerate(fmu_build.TABLE_CASES):
        if "hydrodynamics" in params:
            tabulated = load_table(tables[k], regime, params)
            grid = Grid(31, tabulated.half_width)
            analysis.run_optimize(regime, params, grid, coords[k], tabulated)
        else:
            analysis.run_optimize(regime, params, Grid(31), coords[k])
    (root / "complete").touch()
    return codegen, coords, list(tables.values())


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    root = tmp_path_factory.mktemp("fmu")
    codegen, coords, tables = fmu_inputs(root)
    fmi2, fmi3 = fmu_build.build(codegen, coords, tables, root / "out")
    guid = re.search(
        r'guid="([^"]+)"', zipfile.ZipFile(fmi2).read("modelDescription.xml").decode()
    ).group(1)
    return {
        "fmi2": fmi2,
        "fmi3": fmi3,
        "guid": guid,
        "root": root,
        "coords": coords,
        "codegen": codegen,
        "tables": tables,
    }


def test_rebuild_gives_identical_bytes(built, tmp_path):
    """Same inputs, same FMUs: binaries carry no temp path, timestamp or random image base."""
    again = fmu_build.build(built["codegen"], built["coords"], built["tables"], tmp_path)
    for version, path in zip(("fmi2", "fmi3"), again, strict=True):
        assert path.read_bytes() == built[version].read_bytes(), version


@pytest.fixture(scope="module", autouse=True)
def _unzip_root(tmp_path_factory):
    """Where fmpy_instance unzips: pytest's own temporary folder, which it prunes (fmpy's
    extract() makes a /tmp folder per call and never removes it: the mutation runs filled
    the disk with 25,000 of them)."""
    global _UNZIP_ROOT
    _UNZIP_ROOT = tmp_path_factory.mktemp("unzipped")
    yield


_UNZIP_ROOT: Path | None = None


def unzipped(fmu: Path) -> str:
    """A fresh folder holding the unzipped FMU (each instance loads its own binary)."""
    import tempfile

    from fmpy import extract

    return extract(str(fmu), unzipdir=tempfile.mkdtemp(dir=_UNZIP_ROOT))


def fmpy_instance(fmu: Path, cls, name: str):
    """(model description, instantiated fmpy wrapper) of one of our FMUs; cls e.g. FMU2Model."""
    from fmpy import read_model_description

    md = read_model_description(str(fmu))
    instance = cls(
        guid=md.guid,
        unzipDirectory=unzipped(fmu),
        modelIdentifier="ThreeLinkSwimmer",
        instanceName=name,
    )
    instance.instantiate()
    return md, instance


def python_displacement(regime: str, amplitude: float = 1.0) -> np.ndarray:
    """The Python model's Purcell displacement, as `fmu check` computes it."""
    code = {name: number for number, name in checks.REGIMES.items()}[regime]
    return np.array(checks.python_purcell(code, amplitude))


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_validators_pass(built, version):
    assert validate_fmu(str(built[version])) == []
    ok, text = checks.fmutool_check(built[version])
    assert ok, text


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
@pytest.mark.parametrize("regime", [1, 2])
def test_purcell_in_fmpy_matches_python(built, version, regime):
    got = checks.simulate_purcell(built[version], regime, 1.0)
    ref = python_displacement(checks.REGIMES[regime])
    np.testing.assert_allclose([got["x"], got["y"], got["theta"]], ref, atol=1e-8)


@pytest.mark.parametrize("table", [0, 1, 2], ids=["low_re", "high_re", "high_re_pf"])
def test_optimized_frame_output(built, table):
    """Each regime and added mass reads its own β table, and the frame is rotated with θ
    (a start orientation, since a Purcell cycle hardly rotates)."""
    regime, params = fmu_build.TABLE_CASES[table]
    start = {"theta_start": 0.7, "x_start": 0.2}
    if "added_mass" in params:
        start["added_mass"] = 2
    values = {"regime": 1 if regime == "low_re" else 2, "gait": 1, **start}
    # stop at t = 0.3, on the edge from (1, −1) to (−1, −1): an asymmetric shape, so β_θ ≠ 0
    r = fmpy.simulate_fmu(str(built["fmi2"]), start_values=values, stop_time=0.3, step_size=0.05)
    got = {k: float(r[k][-1]) for k in ("x", "y", "theta", "x_opt", "y_opt", "theta_opt")}
    shape = (float(r["alpha1"][-1]), float(r["alpha2"][-1]))
    np.testing.assert_allclose(shape, (0.6, -1.0), atol=1e-12)
    coords = formats.load_coordinates(built["coords"][table], regime, params)
    h = coords.frame(*shape)[0]
    assert abs(h[2]) > 0.05  # the frame's own rotation is exercised
    expected = se2.compose(np.array([got["x"], got["y"], got["theta"]]), h)
    np.testing.assert_allclose([got["x_opt"], got["y_opt"], got["theta_opt"]], expected, atol=1e-6)
    assert abs(got["theta"]) > 0.5  # and the world rotation


def coupled_purcell(built, regime: int = 3) -> list[float]:
    """A Purcell cycle (a = 1) of a coupled swimmer on the Python interpolant of the table
    the test FMUs were built from."""
    table = built["tables"][regime - 3]
    return checks.python_purcell(regime, 1.0, table=table)


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
@pytest.mark.parametrize("kind", ["CoSimulation", "ModelExchange"])
@pytest.mark.parametrize("regime", [3, 4])
def test_coupled_regime_matches_python(built, version, kind, regime):
    """Regimes 3, 4 (coupled, tabulated) against the Python interpolant of the same table,
    with their optimized frames; the table's own accuracy against the solver is in its
    report."""
    case = fmu_build.COUPLED_REGIMES[regime]
    python_regime, coupled = fmu_build.TABLE_CASES[case]
    got = checks.simulate_purcell(built[version], regime, 1.0, kind=kind)
    np.testing.assert_allclose(
        [got["x"], got["y"], got["theta"]], coupled_purcell(built, regime), atol=1e-7
    )
    coords = formats.load_coordinates(built["coords"][case], python_regime, coupled)
    h = coords.frame(1.0, 1.0)[0]
    expected = se2.compose(np.array([got["x"], got["y"], got["theta"]]), h)
    np.testing.assert_allclose([got["x_opt"], got["y_opt"], got["theta_opt"]], expected, atol=1e-6)
    # coupling changes the motion: the paper's closed form (regime 2 or 1) swims differently
    closed = checks.simulate_purcell(built[version], 5 - 3 * (regime == 4) - 1, 1.0, kind=kind)
    assert abs(closed["x"] - got["x"]) > 1e-3


@pytest.mark.parametrize(
    "regime, design",
    [
        (3, "aspect_ratio = 10 and joint_gap = 0.1, not 10"),
        (4, "spheroid_aspect_ratio = 20 and joint_gap = 0.1, not 20"),
    ],
)
def test_coupled_regime_refuses_and_warns(built, capfd, regime, design):
    """Amplitudes beyond the table are refused naming the parameter and the limit; another
    design (aspect ratio, gap) gives NaN motion with a warning, never a stale connection."""
    case = fmu_build.COUPLED_REGIMES[regime]
    w = load_table(built["tables"][regime - 3], *fmu_build.TABLE_CASES[case]).half_width
    with pytest.raises(Exception):  # noqa: B017 - fmpy raises its own error types
        checks.simulate_purcell(built["fmi2"], regime, w + 0.05)
    assert f"gait_amplitude = {w + 0.05:g}" in capfd.readouterr().out
    from fmpy.fmi1 import FMICallException

    # every shape the chosen gait reaches is checked at initialization, and only those (the C
    # mutation run found the ellipse's amplitudes unchecked when `gait == 2` became `gait == 4`)
    for used, unused, name in [
        (1, 2, "gait_amplitude"),
        (2, 1, "ellipse_amplitude1"),
        (2, 1, "ellipse_amplitude2"),
        (0, 1, "alpha1_start"),
        (0, 1, "alpha2_start"),
    ]:
        for gait_used, refused in ((used, True), (unused, False)):
            _, _, s = _initialized_slave(
                built, "fmi2", regime=regime, gait=gait_used, **{name: w + 0.05}
            )
            if refused:
                with pytest.raises(FMICallException):
                    s.exitInitializationMode()
                assert f"{name} = {w + 0.05:g}: regime {regime} needs" in capfd.readouterr().out
            else:
                s.exitInitializationMode()
            s.freeInstance()
        # the table's edge itself is in it (a C survivor: `<= w` -> `< w`)
        _, _, s = _initialized_slave(built, "fmi2", regime=regime, gait=used, **{name: w})
        s.exitInitializationMode()
        s.freeInstance()
    other = checks.simulate_purcell(built["fmi2"], regime, 1.0, joint_gap=0.2)
    assert np.isnan([other[k] for k in ("x", "y", "theta", "x_opt")]).all()
    out = capfd.readouterr().out
    assert f"(regime {regime}) is tabulated for {design} and 0.2" in out
    # the coupled tables are for equal links (C survivors: `k >= 0` -> `k > 0` let regime 3
    # use them for any link ratio; the message's table value 1 -> 0 went unread)
    unequal = checks.simulate_purcell(built["fmi2"], regime, 1.0, link_ratio=1.5)
    assert np.isnan([unequal[k] for k in ("x", "y", "theta", "x_opt")]).all()
    assert f"(regime {regime}) is tabulated for link_ratio = 1 and" in capfd.readouterr().out


@pytest.mark.parametrize(
    "regime, name, motion",
    [
        (1, "drag_ratio", "x_opt"),
        (1, "link_ratio", "x_opt"),
        (2, "aspect_ratio", "x_opt"),
        (3, "aspect_ratio", "x"),
        (3, "link_ratio", "x"),
        (4, "spheroid_aspect_ratio", "x"),
    ],
)
def test_a_design_matches_its_table_to_1e_12_relative(built, capfd, regime, name, motion):
    """A design value within 1e-12 relative of the one tabulated (a value that went through
    text) uses the table; 1.5e-12 off, or 20 % off, gives NaN and a warning naming the
    table's value and the one given (C survivors: the relative tolerance `*` -> `/` and
    1e-12 -> 2e-12, and the coupled warning naming the given aspect ratio as the table's)."""
    from fmpy import read_model_description

    md = read_model_description(str(built["fmi2"]))
    table = float(next(v.start for v in md.modelVariables if v.name == name))
    outputs = ("x", "x_opt")
    for factor, matches in ((1 + 0.5e-12, True), (1 + 1.5e-12, False), (1.2, False)):
        _, vr, s = _initialized_slave(built, "fmi2", regime=regime, **{name: table * factor})
        s.exitInitializationMode()
        got = dict(zip(outputs, s.getReal([vr[k] for k in outputs]), strict=True))
        s.freeInstance()
        out = capfd.readouterr().out
        assert np.isfinite(got[motion]) == matches, (factor, got)
        assert ("are NaN" not in out) == matches, out
        if factor == 1.2:
            given = f"{table * factor:g}"
            said = f"for {name} = {table:g}" + (
                " and joint_gap = 0.1, not " if regime > 2 else ", not "
            )
            assert said + given in out, out


@pytest.mark.parametrize("regime", [3, 4])
def test_external_gait_steps_stay_in_the_coupled_table(built, capfd, regime):
    """Under the external gait a step whose shape would leave the coupled table is refused
    before integrating, naming the table, for either joint; a step ending on its edge is
    taken (C survivors: every part of that check)."""
    from fmpy.fmi1 import FMICallException

    case = fmu_build.COUPLED_REGIMES[regime]
    w = load_table(built["tables"][regime - 3], *fmu_build.TABLE_CASES[case]).half_width
    for joint in ("alpha1", "alpha2"):
        start = {f"{joint}_start": w - 0.5, f"{joint}_dot": 1.0}
        md, vr, s = _initialized_slave(built, "fmi2", regime=regime, gait=0, **start)
        s.exitInitializationMode()
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.5)  # to the edge
        assert s.getReal([vr[joint]]) == [(w - 0.5) + 1.0 * 0.5] == [w]
        assert np.isfinite(s.getReal([vr["x"]])[0])
        capfd.readouterr()
        with pytest.raises(FMICallException):
            s.doStep(currentCommunicationPoint=0.5, communicationStepSize=0.5)
        out = capfd.readouterr().out
        assert f"would leave the coupled connection's table |alpha| <= {w:.6g} rad" in out, out
        assert "Integration failed" not in out  # refused before integrating, not during
        s.freeInstance()


@pytest.mark.parametrize("regime", [3, 4])
def test_external_gait_off_the_coupled_design_still_moves_the_shape(built, regime):
    """A design the coupled table does not cover gives NaN motion, but the external gait's
    shape still follows its inputs (C survivors: that branch's shape update)."""
    values = {"alpha1_start": 0.1, "alpha1_dot": 0.5, "alpha2_dot": -0.25}
    md, vr, s = _initialized_slave(built, "fmi2", regime=regime, gait=0, link_ratio=1.5, **values)
    s.exitInitializationMode()
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.5)
    outputs = ("alpha1", "alpha2", "x", "y", "theta", "xi_x", "xi_y", "xi_theta")
    got = s.getReal([vr[k] for k in outputs])
    assert got[:2] == [0.1 + 0.5 * 0.5, -0.25 * 0.5] and np.isnan(got[2:]).all()
    s.freeInstance()
    # model exchange: the shape rates are the inputs, the motion's are NaN
    from ctypes import c_double

    _, _, m = _initialized_model(built, regime=regime, gait=0, link_ratio=1.5, **values)
    m.exitInitializationMode()
    m.enterContinuousTimeMode()
    dx = (c_double * 5)()
    m.getDerivatives(dx, 5)
    assert list(dx)[:2] == [0.5, -0.25] and np.isnan(list(dx)[2:]).all()
    m.freeInstance()


def test_tables_for_another_swimmer(built, tmp_path, capfd):
    """A pipeline run with drag_ratio = 3 and length 2 builds an FMU whose defaults match its
    tables; for another drag ratio the optimized frame is NaN with a warning, never stale."""
    params = {"drag_ratio": 3, "length": 2}
    low = tmp_path / "low_r3.npz"
    analysis.run_optimize("low_re", params, Grid(31), low)
    fmi2, _ = fmu_build.build(
        built["codegen"], [low, *built["coords"][1:]], built["tables"], tmp_path / "out"
    )
    md = zipfile.ZipFile(fmi2).read("modelDescription.xml").decode()
    assert re.search(r'name="drag_ratio"[^>]*>\s*<Real [^>]*start="3.0"/>', md)
    got = checks.simulate_purcell(fmi2, 1, 1.0, length=2.0)
    numeric = numeric_swimmer("low_re", **params)
    ref = gait.integrate(gait.original_frame(numeric), strokes.purcell_square(1.0), tol=1e-12)
    np.testing.assert_allclose([got["x"], got["y"], got["theta"]], ref.displacement, atol=1e-8)
    h = formats.load_coordinates(low, "low_re", params).frame(1.0, 1.0)[0]
    expected = se2.compose(np.array([got["x"], got["y"], got["theta"]]), h)
    np.testing.assert_allclose([got["x_opt"], got["y_opt"], got["theta_opt"]], expected, atol=1e-6)
    capfd.readouterr()
    other = checks.simulate_purcell(fmi2, 1, 1.0, drag_ratio=2.0)
    assert np.isfinite(other["x"]) and np.isnan([other[k] for k in ("x_opt", "theta_opt")]).all()
    assert "optimized-frame table is for drag_ratio = 3, not 2" in capfd.readouterr().out


def test_optimized_frame_at_a_general_shape_and_length(built):
    """The optimized-frame outputs at a shape with no symmetry, for a swimmer of length 2 and
    a turned, shifted pose: the tables' β (for length 1) scaled in x, y only (C survivors:
    which components are scaled)."""
    values = {"regime": 1, "gait": 0, "alpha1_start": 0.3, "alpha2_start": -0.2, "length": 2.0}
    values.update(x_start=0.1, y_start=-0.3, theta_start=0.4)
    _, vr, s = _initialized_slave(built, "fmi2", **values)
    s.exitInitializationMode()
    got = s.getReal([vr[k] for k in ("x_opt", "y_opt", "theta_opt")])
    s.freeInstance()
    beta = formats.load_coordinates(built["coords"][0], "low_re", {}).frame(0.3, -0.2)[0]
    assert np.all(np.abs(beta) > 1e-3)  # every component matters here
    expected = se2.compose(np.array([0.1, -0.3, 0.4]), beta * [2.0, 2.0, 1.0])
    np.testing.assert_allclose(got, expected, atol=1e-6)


def test_build_refuses_tables_in_the_wrong_order(built, tmp_path):
    wrong = [built["coords"][1], built["coords"][0], *built["coords"][2:]]
    with pytest.raises(ValueError, match="the FMU needs low_re"):
        fmu_build.build(built["codegen"], wrong, built["tables"], tmp_path)
    swapped = [*built["coords"][:2], built["coords"][3], built["coords"][2], built["coords"][4]]
    with pytest.raises(ValueError, match="hydrodynamics"):
        fmu_build.build(built["codegen"], swapped, built["tables"], tmp_path)
    with pytest.raises(ValueError, match="low_re table, not high_re"):
        fmu_build.build(built["codegen"], built["coords"], built["tables"][::-1], tmp_path)


@pytest.mark.parametrize(
    "files, key, value, message",
    [
        ((2,), "aspect_ratio", 5.0, "are for different aspect ratios"),
        ((1, 2), "aspect_ratio", 5.0, "the FMU has one aspect_ratio"),
        ((0,), "link_ratio", 2.0, "the FMU has one link_ratio"),
    ],
)
def test_build_refuses_tables_of_two_designs(
    built, tmp_path, monkeypatch, files, key, value, message
):
    """The FMU has one value of each design parameter, so its tables must agree. (The C
    relies on it: for the coupled high-Re regime the optimized frame's check goes through
    the coupled design, and its closed-form fall-through names the same values only because
    these files agree; the survivor `>= 0` → `> 0` there is equivalent for that reason.)"""
    real = fmu_build.read_coordinates
    altered = {built["coords"][k] for k in files}

    def read(path):
        regime, params, coords = real(path)
        return regime, {**params, key: value} if path in altered else params, coords

    monkeypatch.setattr(fmu_build, "read_coordinates", read)
    with pytest.raises(ValueError, match=message):
        fmu_build.build(built["codegen"], built["coords"], built["tables"], tmp_path)
    assert not list(tmp_path.iterdir())  # nothing written


def test_build_refuses_coupled_tables_of_two_joint_gaps(built, tmp_path, monkeypatch):
    """The FMU has one joint_gap, so both coupled regimes' files must share it. Each
    connection table is refused unless made for its coordinates' parameters, so two gaps get
    this far only with two real tables of different gaps (minutes of solver time); here the
    low-Re coupled coordinates claim another gap and the table read is told the real one."""
    from swimgeom.hydrodynamics import table

    real_read, real_load = fmu_build.read_coordinates, table.load
    low_coupled = built["coords"][4]
    gap = real_read(low_coupled)[1]["joint_gap"]

    def read(path):
        regime, params, coords = real_read(path)
        return regime, {**params, "joint_gap": 2 * gap} if path == low_coupled else params, coords

    monkeypatch.setattr(fmu_build, "read_coordinates", read)
    monkeypatch.setattr(
        table, "load", lambda p, r, params: real_load(p, r, {**params, "joint_gap": gap})
    )
    with pytest.raises(ValueError, match=r"joint gaps \[.*\]; the FMU has one joint_gap"):
        fmu_build.build(built["codegen"], built["coords"], built["tables"], tmp_path)
    assert not list(tmp_path.iterdir())  # nothing written


@pytest.mark.parametrize("regime", [2, 3, 4])
def test_purcell_in_libcosimpy_matches_python(built, regime):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    ex = CosimExecution.from_step_size(step_size=10_000_000)  # nanoseconds: 0.01 s
    slave = ex.add_local_slave(
        CosimLocalSlave(fmu_path=str(built["fmi2"]), instance_name="swimmer")
    )
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(slave)}
    ex.integer_initial_value(slave, vr["regime"], regime)
    ex.integer_initial_value(slave, vr["gait"], 1)
    ex.real_initial_value(slave, vr["gait_amplitude"], 1.0)
    ex.simulate_until(target_time=1_000_000_000)
    got = observer.last_real_values(slave, [vr["x"], vr["y"], vr["theta"]])
    ref = python_displacement("high_re") if regime == 2 else coupled_purcell(built, regime)
    np.testing.assert_allclose(got, ref, atol=1e-8)


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_external_inputs_match_builtin_gait(built, version):
    a, quarter = 1.0, 0.25
    times, d1, d2 = [], [], []
    for k, (v1, v2) in enumerate([(0, -2 * a), (-2 * a, 0), (0, 2 * a), (2 * a, 0)]):
        for t in (k * quarter, (k + 1) * quarter):
            times.append(t)
            d1.append(v1 / quarter)
            d2.append(v2 / quarter)
    signals = np.array(
        list(zip(times, d1, d2, strict=True)),
        dtype=[("time", float), ("alpha1_dot", float), ("alpha2_dot", float)],
    )
    r = fmpy.simulate_fmu(
        str(built[version]),
        start_values={"regime": 1, "gait": 0, "alpha1_start": a, "alpha2_start": a},
        input=signals,
        stop_time=1.0,
        step_size=0.01,
        output_interval=0.01,
        fmi_type="CoSimulation",
    )
    np.testing.assert_allclose(
        [r["x"][-1], r["y"][-1], r["theta"][-1]], python_displacement("low_re"), atol=1e-8
    )
    np.testing.assert_allclose([r["alpha1"][-1], r["alpha2"][-1]], [a, a], atol=1e-10)


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_rebuild_from_sources(built, version, tmp_path):
    require("cmake")
    unzipped = tmp_path / version
    with zipfile.ZipFile(built[version]) as z:
        z.extractall(unzipped)
    shutil.rmtree(unzipped / "binaries")
    (tmp_path / "build").mkdir()
    build_platform_binary(unzipped, build_dir=tmp_path / "build")
    rebuilt = checks.simulate_purcell(unzipped, 1, 1.0)
    original = checks.simulate_purcell(built[version], 1, 1.0)
    for k in ("x", "y", "theta"):
        assert rebuilt[k] == pytest.approx(original[k], abs=1e-12)


def test_instances_are_independent(built):
    from fmpy import read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(built["fmi2"]))
    where = unzipped(built["fmi2"])
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slaves = []
    for regime in (1, 2):
        s = FMU2Slave(
            guid=md.guid,
            unzipDirectory=where,
            modelIdentifier="ThreeLinkSwimmer",
            instanceName=f"s{regime}",
        )
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.setInteger([vr["regime"], vr["gait"]], [regime, 1])
        s.enterInitializationMode()
        s.exitInitializationMode()
        slaves.append(s)
    for i in range(100):  # interleaved steps of two instances at once
        for s in slaves:
            s.doStep(currentCommunicationPoint=0.01 * i, communicationStepSize=0.01)
    state = slaves[0].getFMUstate()
    blob = slaves[0].serializeFMUstate(state)
    x_low = slaves[0].getReal([vr["x"]])[0]
    slaves[0].doStep(currentCommunicationPoint=1.0, communicationStepSize=0.3)
    slaves[0].setFMUstate(slaves[0].deSerializeFMUstate(blob))
    assert slaves[0].getReal([vr["x"]])[0] == x_low
    np.testing.assert_allclose(x_low, python_displacement("low_re")[0], atol=1e-8)
    np.testing.assert_allclose(
        slaves[1].getReal([vr["x"]])[0], python_displacement("high_re")[0], atol=1e-8
    )
    for s in slaves:
        s.terminate()
        s.freeInstance()


def _unzip_binary(built, tmp_path) -> Path:
    if not (tmp_path / "fmu").exists():
        with zipfile.ZipFile(built["fmi2"]) as z:
            z.extractall(tmp_path / "fmu")
    return tmp_path / "fmu"


def compile_driver(
    built,
    tmp_path,
    exe: Path,
    compiler: str = "cc",
    flags=("-std=c99", "-O2"),
    libs=("-ldl", "-lm"),
) -> Path:
    """Our C importer, its value references taken from the FMU's generated config.h."""
    sources = _unzip_binary(built, tmp_path) / "sources"
    command = [compiler, *flags, f"-I{HEADERS}", f"-I{sources}", str(DRIVER), "-o", str(exe)]
    subprocess.run([*command, *libs], check=True)
    return exe


def test_misuse_is_rejected_with_named_messages(built, tmp_path):
    fmu = _unzip_binary(built, tmp_path)
    exe = compile_driver(built, tmp_path, tmp_path / "driver")
    out = subprocess.run(
        [str(exe), str(fmu / "binaries/linux64/ThreeLinkSwimmer.so"), "misuse", built["guid"]],
        capture_output=True,
        text=True,
        env=os.environ | {"DRIVER_VERBOSE": "1"},
    )
    assert out.returncode == 0 and out.stdout.strip() == "ok", out.stderr
    for phrase in (
        "length = -1: must be > 0",
        "aspect_ratio = 1: must be > 1",
        "length = nan: must be finite",
        "regime = 5: must be 1 (low Re), 2 (high Re), 3 (high Re, coupled) or 4 (low Re, coupled)",
        "alpha1_dot = nan is not finite",
        "Illegal call sequence",
        "Expected GUID",
    ):
        assert phrase in out.stderr


def test_random_call_sequences_under_sanitizers(built, tmp_path):
    fmu = _unzip_binary(built, tmp_path)
    src = fmu / "sources"
    flags = ["-std=c99", "-g", "-O1", "-fsanitize=address,undefined", "-fno-sanitize-recover=all"]
    lib = tmp_path / "asan.so"
    sources = [str(src / s) for s in fmu_build._sources(2)]
    subprocess.run(
        [
            "cc",
            *flags,
            "-shared",
            "-fPIC",
            f"-I{src}",
            f"-I{HEADERS}",
            *sources,
            "-o",
            str(lib),
            "-lm",
        ],
        check=True,
    )
    exe = compile_driver(built, tmp_path, tmp_path / "driver_asan", flags=flags)
    for seed in ("1", "2"):
        out = subprocess.run(
            [str(exe), str(lib), "fuzz", built["guid"], "3000", seed],
            capture_output=True,
            text=True,
        )
        assert out.returncode == 0 and out.stdout.strip() == "ok", out.stderr[-2000:]


def test_instantiate_free_cycles_leak_nothing(built, tmp_path):
    require("valgrind")
    fmu = _unzip_binary(built, tmp_path)
    exe = compile_driver(built, tmp_path, tmp_path / "driver")
    out = subprocess.run(
        [
            "valgrind",
            "-q",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite,indirect",
            "--error-exitcode=9",
            str(exe),
            str(fmu / "binaries/linux64/ThreeLinkSwimmer.so"),
            "cycles",
            built["guid"],
            "40",
        ],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0 and out.stdout.strip() == "ok", out.stderr[-3000:]


def test_win64_dll_under_wine(built, tmp_path):
    require(fmu_build.MINGW)
    wine = require("wine")
    fmu = _unzip_binary(built, tmp_path)
    dll = fmu / "binaries/win64/ThreeLinkSwimmer.dll"
    assert dll.exists()
    exe = compile_driver(
        built, tmp_path, tmp_path / "driver.exe", fmu_build.MINGW, libs=("-static",)
    )
    env = os.environ | {"WINEDEBUG": "-all", "WINEPREFIX": str(tmp_path / "wine")}
    for regime, ref in (
        (1, python_displacement("low_re")),
        (3, coupled_purcell(built)),
        (4, coupled_purcell(built, 4)),
    ):
        out = subprocess.run(
            [wine, str(exe), str(dll), "smoke", built["guid"], str(regime)],
            capture_output=True,
            text=True,
            env=env,
            timeout=600,
        )
        x, y, theta = (float(v) for v in out.stdout.split()[-3:])
        np.testing.assert_allclose([x, y, theta], ref, atol=1e-8, err_msg=f"regime {regime}")


def test_ellipse_gait_matches_python(built):
    a1, a2, phase = 0.9, 0.6, -np.pi / 2
    r = fmpy.simulate_fmu(
        str(built["fmi2"]),
        start_values={
            "regime": 2,
            "gait": 2,
            "ellipse_amplitude1": a1,
            "ellipse_amplitude2": a2,
            "ellipse_phase": phase,
        },
        stop_time=1.0,
        step_size=0.01,
        output_interval=0.01,
        fmi_type="CoSimulation",
    )
    # α1 = A1 cos 2πt, α2 = A2 cos(2πt − φ) = A2 (cos φ cos 2πt + sin φ sin 2πt)
    stroke = strokes.Fourier([0.0, 0.0], [[a1, a2 * np.cos(phase)]], [[0.0, a2 * np.sin(phase)]])
    ref = gait.integrate(
        gait.original_frame(derive("high_re").numeric()), stroke, tol=1e-12
    ).displacement
    np.testing.assert_allclose([r["x"][-1], r["y"][-1], r["theta"][-1]], ref, atol=1e-8)
    assert abs(ref[0]) > 1e-3  # the clockwise ellipse swims forward


def test_linux_binary_needs_only_libc_and_libm(built, tmp_path):
    require("readelf")
    fmu = _unzip_binary(built, tmp_path)
    out = subprocess.run(
        ["readelf", "-d", str(fmu / "binaries/linux64/ThreeLinkSwimmer.so")],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    needed = set(re.findall(r"Shared library: \[([^\]]+)\]", out))
    assert needed <= {"libc.so.6", "libm.so.6"}, needed
    symbols = subprocess.run(
        ["readelf", "--dyn-syms", "-W", str(fmu / "binaries/linux64/ThreeLinkSwimmer.so")],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    exported = {
        line.split()[-1]
        for line in symbols.splitlines()
        if " GLOBAL " in line and " DEFAULT " in line and "UND" not in line
    }
    assert exported and all(name.startswith("fmi2") for name in exported), sorted(exported)[:10]


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
@pytest.mark.parametrize("regime", [1, 2])
def test_model_exchange_in_fmpy_matches_python(built, version, regime):
    """Model exchange: fmpy's CVode integrates the FMU's derivatives, stopping at the square's
    corners as time events; the cycle matches the Python model."""
    r = fmpy.simulate_fmu(
        str(built[version]),
        fmi_type="ModelExchange",
        start_values={"regime": regime, "gait": 1, "gait_amplitude": 1.0},
        stop_time=1.0,
        output_interval=0.01,
        relative_tolerance=1e-10,
    )
    got = [float(r[k][-1]) for k in ("x", "y", "theta")]
    np.testing.assert_allclose(got, python_displacement(checks.REGIMES[regime]), atol=1e-7)
    assert [r["alpha1"][-1], r["alpha2"][-1]] == pytest.approx([1.0, 1.0], abs=1e-12)


def test_model_exchange_ellipse_matches_python(built):
    """Model exchange on the ellipse gait from a turned start pose: the pose, the joint angles
    (integrated from the FMU's shape rates) and the body velocity outputs ξ = −A(r) ṙ match
    the Python model (C survivors: the angles' rates, the world y rate, ξ never compared)."""
    values, start = FMU_VARIANTS["high-ellipse-phase"]
    period = values["gait_period"]
    r = fmpy.simulate_fmu(
        str(built["fmi2"]),
        fmi_type="ModelExchange",
        start_values=values,
        start_time=start,
        stop_time=start + period,
        output_interval=period / 50,
        relative_tolerance=1e-10,
    )
    got = [float(r[k][-1]) for k in ("x", "y", "theta")]
    np.testing.assert_allclose(got, _python_reference(values, start), atol=1e-7)
    w, t = 2 * np.pi / period, float(r["time"][-1])
    a1, a2, phase = (
        values[k] for k in ("ellipse_amplitude1", "ellipse_amplitude2", "ellipse_phase")
    )
    shape = np.array([a1 * np.cos(w * t), a2 * np.cos(w * t - phase)])
    rate = np.array([-w * a1 * np.sin(w * t), -w * a2 * np.sin(w * t - phase)])
    np.testing.assert_allclose([r["alpha1"][-1], r["alpha2"][-1]], shape, atol=1e-7)
    xi = numeric_swimmer("high_re").body_velocity(*shape, *rate)
    np.testing.assert_allclose([r[f"xi_{k}"][-1] for k in ("x", "y", "theta")], xi, atol=1e-12)


def test_model_exchange_rejects_misuse(built):
    from ctypes import c_double, c_int, c_void_p

    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Model

    _, m = fmpy_instance(built["fmi2"], FMU2Model, "m")

    def initialized():
        m.reset()
        m.setupExperiment(startTime=0.0)
        m.enterInitializationMode()
        m.exitInitializationMode()

    x = (c_double * 5)()
    initialized()
    with pytest.raises(FMICallException):
        m.setContinuousStates(x, 5)  # only in continuous-time mode
    initialized()
    m.newDiscreteStates()
    m.enterContinuousTimeMode()
    m.getContinuousStates(x, 5)
    with pytest.raises(FMICallException):
        m.getDerivatives((c_double * 4)(), 4)  # five states
    initialized()
    m.enterContinuousTimeMode()
    bad = (c_double * 5)(0.1, 0.2, float("nan"), 0.0, 0.0)
    with pytest.raises(FMICallException):
        m.setContinuousStates(bad, 5)
    from fmpy.fmi2 import FMU2Slave

    _, cs = fmpy_instance(built["fmi2"], FMU2Slave, "cs")
    cs_state = cs.getFMUstate()
    initialized()
    with pytest.raises(FMICallException):
        m.setFMUstate(cs_state)  # a co-simulation state into a model-exchange instance
    cs.freeFMUstate(cs_state)
    cs.freeInstance()
    initialized()
    do_step = m.dll.fmi2DoStep  # not bound by fmpy's FMU2Model
    do_step.argtypes, do_step.restype = [c_void_p, c_double, c_double, c_int], c_int
    assert do_step(m.component, 0.0, 0.01, 1) == 3  # fmi2Error: a model-exchange instance
    m.freeInstance()


def test_fmi3_model_exchange_rejects_misuse(built):
    from ctypes import c_double

    from fmpy.fmi1 import FMICallException
    from fmpy.fmi3 import FMU3Model

    _, m = fmpy_instance(built["fmi3"], FMU3Model, "m")
    assert m.getNumberOfContinuousStates() == 5
    m.enterInitializationMode(startTime=0.0)
    m.exitInitializationMode()
    with pytest.raises(FMICallException):
        m.setContinuousStates((c_double * 5)(), 5)  # only in continuous-time mode
    m.reset()
    m.enterInitializationMode(startTime=0.0)
    m.exitInitializationMode()
    m.updateDiscreteStates()
    m.enterContinuousTimeMode()
    with pytest.raises(FMICallException):
        m.getContinuousStateDerivatives((c_double * 3)(), 3)
    m.freeInstance()


def test_fmi3_rejects_misuse(built):
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi3 import FMU3Slave

    md, s = fmpy_instance(built["fmi3"], FMU3Slave, "s")
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)  # before initialization
    s.reset()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s.setFloat64([vr["length"]], [-1.0])
    s.enterInitializationMode(startTime=0.0)
    with pytest.raises(FMICallException):
        s.exitInitializationMode()  # length ≤ 0
    s.reset()
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    with pytest.raises(FMICallException):
        s.setFloat64([vr["alpha1_dot"]], [float("nan")])
    assert s.getFloat64([vr["x"]]) == [0.0]
    s.freeInstance()


def _initialized_slave(built, version: str, start_time: float = 0.0, **values):
    """An fmpy co-simulation instance of our FMU in initialization mode, with integer/real
    ``values`` set."""
    from fmpy.fmi2 import FMU2Slave
    from fmpy.fmi3 import FMU3Slave

    cls = FMU2Slave if version == "fmi2" else FMU3Slave
    return _initialized(built[version], cls, version, start_time, values)


def _initialized_model(built, start_time: float = 0.0, **values):
    """The same for an fmpy FMI 2 model-exchange instance."""
    from fmpy.fmi2 import FMU2Model

    return _initialized(built["fmi2"], FMU2Model, "fmi2", start_time, values)


def _initialized(fmu: Path, cls, version: str, start_time: float, values: dict):
    md, s = fmpy_instance(fmu, cls, "s")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    ints = {k: v for k, v in values.items() if isinstance(v, int)}
    reals = {k: v for k, v in values.items() if not isinstance(v, int)}
    set_int = s.setInteger if version == "fmi2" else s.setInt32
    set_real = s.setReal if version == "fmi2" else s.setFloat64
    if version == "fmi2":
        s.setupExperiment(startTime=start_time)
    if ints:
        set_int([vr[k] for k in ints], list(ints.values()))
    if reals:
        set_real([vr[k] for k in reals], list(reals.values()))
    if version == "fmi2":
        s.enterInitializationMode()
    else:
        s.enterInitializationMode(startTime=start_time)
    return md, vr, s


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
@pytest.mark.parametrize("period,start", [(1e-300, 0.3), (1e-9, 0.0)])
def test_tiny_gait_period_is_refused_not_spun(built, version, period, start, capfd):
    """doStep(0.3, 0.1) with gait_period 1e-300 ran for more than 90 s; 1e-9 at t = 0 meant
    4e8 corner pieces. Both are refused at once with a message naming gait_period."""
    import time

    from fmpy.fmi1 import FMICallException

    _, _, s = _initialized_slave(built, version, start, gait=1, gait_period=period)
    t0 = time.perf_counter()
    with pytest.raises(FMICallException):
        s.exitInitializationMode()
        s.doStep(currentCommunicationPoint=start, communicationStepSize=0.1)
    assert time.perf_counter() - t0 < 5.0
    assert f"gait_period = {period:g} is too short" in capfd.readouterr().out
    s.freeInstance()


def test_tiny_gait_period_in_model_exchange_is_refused(built, capfd):
    from fmpy.fmi1 import FMICallException

    _, _, m = _initialized_model(built, 0.3, gait=1, gait_period=1e-300)
    with pytest.raises(FMICallException):
        m.exitInitializationMode()
    assert "gait_period = 1e-300 is too short to resolve at time 0.3" in capfd.readouterr().out
    m.freeInstance()
    # a short period that resolves is fine: an event covers no time, so no piece budget (a C
    # survivor counted one time unit there, refusing periods below 4e-5)
    _, _, m = _initialized_model(built, gait=1, gait_period=1e-5)
    m.exitInitializationMode()
    assert m.newDiscreteStates()[4:] == (True, 2.5e-6)
    m.freeInstance()


def test_gait_period_resolution_is_relative_to_the_time(built, capfd):
    """A built-in gait's piece (a quarter period of the square, a period of the ellipse) must
    exceed 1e-12 max(1, |t|, |t + h|) over a step [t, t + h]; the refusal names that bound.
    (C survivors: the bound's factor, its floor 1 and t + h, and the bound it suggests.)"""
    from fmpy.fmi1 import FMICallException

    cases = [  # start, gait, piece / 1e-12 scale, suggested bound
        (0.0, 1, 1.5, None),
        (0.0, 1, 0.5, "4e-12"),
        (0.0, 2, 1.5, None),
        (0.0, 2, 0.5, "1e-12"),
        (1e6, 1, 1.5, None),
        (1e6, 1, 0.5, "4e-06"),
    ]
    for start, gait_kind, ratio, suggested in cases:
        period = (4.0 if gait_kind == 1 else 1.0) * ratio * 1e-12 * max(1.0, start)
        _, _, s = _initialized_slave(built, "fmi2", start, gait=gait_kind, gait_period=period)
        if suggested is None:
            s.exitInitializationMode()
        else:
            with pytest.raises(FMICallException):
                s.exitInitializationMode()
            out = capfd.readouterr().out
            assert f"too short to resolve at time {start:g}" in out, out
            assert f"use gait_period > {suggested}" in out, out
        s.freeInstance()
    # a step to 2e6 from 1e6: a piece of 1.5e-6 resolves at its start but not at its end
    _, _, s = _initialized_slave(built, "fmi2", 1e6, gait=1, gait_period=6e-6)
    s.exitInitializationMode()
    capfd.readouterr()
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=1e6, communicationStepSize=1e6)
    out = capfd.readouterr().out
    assert "too short to resolve at time 1e+06" in out and "use gait_period > 8e-06" in out, out
    s.freeInstance()


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_a_bad_step_size_is_refused(built, version, capfd):
    """doStep with a negative, infinite or NaN step size is refused with a message, and one of
    zero is taken, under the external gait (C survivors: the check's `||` -> `&&` took an
    infinite step, `return -1` -> `-0` after its message let time run backwards)."""
    from fmpy.fmi1 import FMICallException

    for h in (-0.1, float("inf"), float("nan")):
        _, _, s = _initialized_slave(built, version, gait=0, alpha1_dot=0.5)
        s.exitInitializationMode()
        with pytest.raises(FMICallException):
            s.doStep(currentCommunicationPoint=0.0, communicationStepSize=h)
        out = capfd.readouterr().out  # logged as an error (a C survivor logged it as OK)
        assert "[ERROR] Communication step size must be finite and >= 0" in out, (h, out)
        s.freeInstance()
    # a step of zero is one (a C survivor refused it): nothing moves
    md, vr, s = _initialized_slave(built, version, gait=0, alpha1_dot=0.5)
    s.exitInitializationMode()
    get = s.getReal if version == "fmi2" else s.getFloat64
    before = get([vr[k] for k in ("alpha1", "x", "theta")])
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.0)
    assert get([vr[k] for k in ("alpha1", "x", "theta")]) == before
    s.freeInstance()


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_tolerance_rule_is_the_python_one(built, version, capfd):
    """tolerance 1e-300 was accepted by the FMU (its error estimate rounds to zero)."""
    from fmpy.fmi1 import FMICallException

    from swimgeom.derivation.parameters import TOLERANCE_RANGE

    lowest = TOLERANCE_RANGE[0]
    highest = TOLERANCE_RANGE[1]  # exclusive (a C survivor: `<` -> `<=` there)
    cases = [(1e-300, False), (lowest * 0.99, False), (lowest, True)]
    for tol, ok in [*cases, (highest, False), (highest * (1 - 1e-12), True)]:
        _, _, s = _initialized_slave(built, version, tolerance=tol)
        if ok:
            s.exitInitializationMode()
        else:
            with pytest.raises(FMICallException):
                s.exitInitializationMode()
            assert "tolerance" in capfd.readouterr().out
        s.freeInstance()


def _field_offset(blob_a: bytes, blob_b: bytes, size: int = 4) -> int:
    """Offset of the one aligned ``size``-byte field in which two snapshots differ."""
    diff = [i for i, (a, b) in enumerate(zip(blob_a, blob_b, strict=True)) if a != b]
    assert diff and diff[-1] - diff[0] < size, "the snapshots differ in more than one field"
    return diff[0] - diff[0] % size


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_deserialized_states_are_validated(built, version, capfd):
    """With the magic intact, a forged regime, gait, length, tolerance, period or state mask
    used to be accepted; each field is now checked as initialization checks parameters.
    Offsets come from diffing two snapshots, so the test knows no struct layout."""
    import struct

    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Slave
    from fmpy.fmi3 import FMU3Slave

    cls = FMU2Slave if version == "fmi2" else FMU3Slave
    md, s = fmpy_instance(built[version], cls, "s")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    set_int = s.setInteger if version == "fmi2" else s.setInt32
    set_real = s.setReal if version == "fmi2" else s.setFloat64

    def snapshot() -> bytes:
        state = s.getFMUState() if version == "fmi3" else s.getFMUstate()
        serialize = s.serializeFMUState if version == "fmi3" else s.serializeFMUstate
        blob = bytes(serialize(state))
        (s.freeFMUState if version == "fmi3" else s.freeFMUstate)(state)
        return blob

    base = snapshot()  # Instantiated, defaults
    offsets = {}
    set_int([vr["regime"]], [2])
    offsets["regime"] = ("i", _field_offset(base, snapshot()))
    set_int([vr["regime"], vr["gait"]], [1, 2])
    offsets["gait"] = ("i", _field_offset(base, snapshot()))
    set_int([vr["gait"]], [1])
    for name in ("length", "tolerance", "gait_period"):
        before = snapshot()
        set_real([vr[name]], [0.5])
        offsets[name] = ("d", _field_offset(before, snapshot(), 8))
    set_real([vr[n] for n in ("length", "tolerance", "gait_period")], [1.0, 1e-10, 1.0])
    before = snapshot()
    if version == "fmi2":
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
    else:
        s.enterInitializationMode(startTime=0.0)
    offsets["state"] = ("i", _field_offset(before, snapshot()))  # only the mode changed
    s.exitInitializationMode()
    good = snapshot()
    restore = s.deserializeFMUState if version == "fmi3" else s.deSerializeFMUstate
    set_state = s.setFMUState if version == "fmi3" else s.setFMUstate
    set_state(restore(good))  # the genuine snapshot is accepted
    forged = {
        "regime": (
            99,
            "regime = 99: must be 1 (low Re), 2 (high Re), 3 (high Re, coupled) or 4 (low Re, "
            "coupled)",
        ),
        "gait": (7, "gait = 7: must be 0 (external), 1 (Purcell) or 2 (ellipse)"),
        "length": (-1.0, "length = -1: must be > 0"),
        "tolerance": (-1.0, "tolerance = -1: must be in [1e-13, 0.01)"),
        "state": (0x7FFFFFFF, "invalid instance state field 0x7FFFFFFF"),
    }
    for name, (value, message) in forged.items():
        kind, at = offsets[name]
        fmt = "<i" if kind == "i" else "<d"
        blob = bytearray(good)
        blob[at : at + struct.calcsize(fmt)] = struct.pack(fmt, value)
        capfd.readouterr()
        with pytest.raises(FMICallException):
            restore(bytes(blob))
        assert message in capfd.readouterr().out, name
        s.reset()
    # a period that is legal but too short for the step: accepted, and doStep refuses at once
    _, at = offsets["gait_period"]
    blob = bytearray(good)
    blob[at : at + 8] = struct.pack("<d", 1e-9)
    s.reset()
    set_state(restore(bytes(blob)))
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    assert "gait_period = 1e-09 is too short for a step of 0.1" in capfd.readouterr().out
    s.freeInstance()


@pytest.mark.parametrize("regime", [1, 2])
def test_fmu_is_exact_at_extreme_lengths(built, regime):
    """The FMU evaluates A nondimensionally like the Python model: any representable length
    scales the displacement exactly (1e-36 and 1e35 used to underflow or overflow)."""
    unit = checks.simulate_purcell(built["fmi2"], regime, 1.0)
    for length in (1e-36, 1e35):
        got = checks.simulate_purcell(built["fmi2"], regime, 1.0, length=length)
        np.testing.assert_allclose(got["x"] / length, unit["x"], rtol=1e-10)
        np.testing.assert_allclose(got["theta"], unit["theta"], rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_span_bounds_are_inclusive_and_the_piece_budget_exact(built, version, capfd):
    """The ends of every parameter span are accepted; a Purcell step spanning 2e5 corners
    (quarter periods) is refused although it is only 5e4 periods."""
    from fmpy.fmi1 import FMICallException

    for values in ({"length": 1e-60}, {"length": 1e60}, {"aspect_ratio": 1e12, "regime": 2}):
        _, _, s = _initialized_slave(built, version, **values)
        s.exitInitializationMode()
        s.freeInstance()
    _, _, s = _initialized_slave(built, version, gait=1, gait_period=2e-5)
    s.exitInitializationMode()
    capfd.readouterr()
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=1.0)
    assert "would take 2e+05 gait corners in one step" in capfd.readouterr().out
    s.freeInstance()
    # exactly the budget, 1e5 corners, is one step (a C survivor: `<=` -> `<` there)
    _, _, s = _initialized_slave(built, version, gait=1, gait_period=4.0)
    s.exitInitializationMode()
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e5)
    s.freeInstance()


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_every_parameter_is_checked_at_its_bounds(built, version, capfd):
    """Each integer parameter one past its declared min or max is refused with its name and
    accepted at both; each real parameter and input set to NaN is refused as not finite. (The
    C mutation run found `regime < 0`, `gait > 4` and a finiteness check skipping the first
    parameter surviving the suite.)"""
    from fmpy import read_model_description
    from fmpy.fmi1 import FMICallException

    md = read_model_description(str(built[version]))
    tunable = [v for v in md.modelVariables if v.causality in ("parameter", "input")]
    ints = [v for v in tunable if v.type in ("Integer", "Int32")]
    assert {v.name for v in ints} == {"regime", "added_mass", "gait"}
    for v in ints:
        lo, hi = int(v.min), int(v.max)
        for value, ok in ((lo - 1, False), (lo, True), (hi, True), (hi + 1, False)):
            _, _, s = _initialized_slave(built, version, **{v.name: value})
            if ok:
                s.exitInitializationMode()
            else:
                with pytest.raises(FMICallException):
                    s.exitInitializationMode()
                assert f"{v.name} = {value}: must be" in capfd.readouterr().out
            s.freeInstance()
    # the period must be > 0 even where its length is not used (external gait: the C run
    # found `> 0` -> `>= 0` surviving, as the gait-work check refuses 0 under the others)
    for period, ok in ((0.0, False), (-1.0, False), (1e-300, True)):
        _, _, s = _initialized_slave(built, version, gait=0, gait_period=period)
        if ok:
            s.exitInitializationMode()
        else:
            with pytest.raises(FMICallException):
                s.exitInitializationMode()
            assert f"gait_period = {period:g}: must be > 0" in capfd.readouterr().out
        s.freeInstance()
    reals = [v for v in tunable if v.type in ("Real", "Float64")]
    assert len(reals) > 10
    for v in reals:
        _, vr, s = _initialized_slave(built, version)
        set_real = s.setReal if version == "fmi2" else s.setFloat64
        with pytest.raises(FMICallException):  # an input is refused when set, a parameter later
            set_real([vr[v.name]], [float("nan")])
            s.exitInitializationMode()
        s.freeInstance()
        out = capfd.readouterr().out
        assert f"{v.name} = nan" in out and "finite" in out, (v.name, out)


def test_fmu_parameter_spans_are_the_python_ones(built, capfd):
    from fmpy.fmi1 import FMICallException

    from swimgeom.fmu.variables import parameter_spans

    assert parameter_spans()["length"] == (0.0, 1e-60, 1e60)
    assert parameter_spans()["aspect_ratio"] == (1.0, 1.0, 1e12)
    md = zipfile.ZipFile(built["fmi2"]).read("modelDescription.xml").decode()
    assert re.search(r'name="aspect_ratio"[^>]*>\s*<Real [^>]*min="1.0000000000000002"', md)
    assert re.search(r'name="tolerance"[^>]*>\s*<Real [^>]*min="1e-13" max="0.009999', md)
    _, _, s = _initialized_slave(built, "fmi2", length=1e70)
    with pytest.raises(FMICallException):
        s.exitInitializationMode()
    assert "length = 1e+70: must be in [1e-60, 1e+60]" in capfd.readouterr().out
    s.freeInstance()


class _Shifted:
    """A unit-period stroke started at phase ``s0`` (the FMU's gaits run on absolute time)."""

    def __init__(self, stroke, s0: float):
        self.stroke, self.s0 = stroke, s0 % 1.0
        cuts = (np.asarray(stroke.breaks) - self.s0) % 1.0
        self.breaks = np.unique(np.concatenate([[0.0, 1.0], cuts]))

    def position(self, t):
        return self.stroke.position((np.asarray(t) + self.s0) % 1.0)

    def velocity(self, t):
        return self.stroke.velocity((np.asarray(t) + self.s0) % 1.0)


class _Line:
    """External inputs: the shape moves at constant rates from its start for one time unit."""

    breaks = np.array([0.0, 1.0])

    def __init__(self, start, rates):
        self.start, self.rates = np.asarray(start, float), np.asarray(rates, float)

    def position(self, t):
        return self.start + np.asarray(t)[..., None] * self.rates

    def velocity(self, t):
        return np.broadcast_to(self.rates, (*np.shape(t), 2))


_ELLIPSE = {"ellipse_amplitude1": 0.8, "ellipse_amplitude2": 1.0, "ellipse_phase": -1.4}
FMU_VARIANTS = {
    "low-purcell": ({"regime": 1, "gait": 1}, 0.0),
    "high-potential-flow-purcell": ({"regime": 2, "gait": 1, "added_mass": 2}, 0.0),
    "low-period-start-pose": (
        {
            "regime": 1,
            "gait": 1,
            "gait_period": 2.5,
            "x_start": 0.3,
            "y_start": -0.2,
            "theta_start": 0.7,
        },
        0.625,
    ),
    "high-ellipse-phase": (
        {
            "regime": 2,
            "gait": 2,
            "gait_period": 0.8,
            "ellipse_amplitude1": 0.9,
            "ellipse_amplitude2": 0.6,
            "ellipse_phase": -1.2,
            "theta_start": -1.0,
        },
        0.1,
    ),
    "high-potential-flow-ellipse": (
        {
            "regime": 2,
            "gait": 2,
            "added_mass": 2,
            "ellipse_amplitude1": 1.1,
            "ellipse_amplitude2": 0.7,
            "ellipse_phase": 0.9,
        },
        0.0,
    ),
    "low-external-inputs": (
        {
            "regime": 1,
            "gait": 0,
            "alpha1_start": 0.2,
            "alpha2_start": -0.3,
            "alpha1_dot": 0.5,
            "alpha2_dot": -0.4,
        },
        0.0,
    ),
    "high-other-aspect": ({"regime": 2, "gait": 1, "aspect_ratio": 5.0, "length": 2.0}, 0.0),
    "low-long-outer-links": ({"regime": 1, "gait": 1, "link_ratio": 1.7, "length": 1.5}, 0.0),
    "high-short-outer-links": ({"regime": 2, "gait": 2, "link_ratio": 0.6, **_ELLIPSE}, 0.3),
}


def _python_reference(values: dict, start: float) -> np.ndarray:
    """World pose after one gait period (one time unit for external inputs), from the
    Python model with the same parameters, gait and start."""
    regime = "low_re" if values["regime"] == 1 else "high_re"
    params = {"length": values.get("length", 1.0), "link_ratio": values.get("link_ratio", 1.0)}
    if regime == "high_re":
        params["aspect_ratio"] = values.get("aspect_ratio", 10.0)
        params["added_mass"] = "potential_flow" if values.get("added_mass") == 2 else "paper"
    period = values.get("gait_period", 1.0)
    if values["gait"] == 1:
        stroke = _Shifted(strokes.purcell_square(values.get("gait_amplitude", 1.0)), start / period)
    elif values["gait"] == 2:
        a1, a2, phase = (
            values[k] for k in ("ellipse_amplitude1", "ellipse_amplitude2", "ellipse_phase")
        )
        ellipse = strokes.Fourier([0, 0], [[a1, a2 * np.cos(phase)]], [[0, a2 * np.sin(phase)]])
        stroke = _Shifted(ellipse, start / period)
    else:
        stroke = _Line(
            (values["alpha1_start"], values["alpha2_start"]),
            (values["alpha1_dot"], values["alpha2_dot"]),
        )
    xi = gait.original_frame(numeric_swimmer(regime, **params))
    delta = gait.integrate(xi, stroke, tol=1e-12).displacement
    pose = [values.get(k, 0.0) for k in ("x_start", "y_start", "theta_start")]
    return se2.compose(np.array(pose), delta)


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
@pytest.mark.parametrize("variant", list(FMU_VARIANTS))
def test_every_fmu_variant_matches_python(built, version, variant):
    """Added mass, both regimes, every gait, startTime ≠ 0, gait_period ≠ 1, a start pose,
    external inputs, unequal links, an off-table aspect ratio or link ratio (optimized frame
    NaN, pose still exact)."""
    values, start = FMU_VARIANTS[variant]
    period = values.get("gait_period", 1.0) if values["gait"] else 1.0
    r = fmpy.simulate_fmu(
        str(built[version]),
        start_values=values,
        start_time=start,
        stop_time=start + period,
        step_size=period / 50,
        output_interval=period / 50,
        fmi_type="CoSimulation",
    )
    got = np.array([r[k][-1] for k in ("x", "y", "theta")])
    np.testing.assert_allclose(got, _python_reference(values, start), atol=1e-9)
    off_table = values.get("aspect_ratio", 10.0) != 10.0 or values.get("link_ratio", 1.0) != 1.0
    assert np.isnan(r["x_opt"][-1]) == off_table


def test_fmu_is_exact_along_a_nearly_straight_path(built):
    """Shape rates that differ by 2e-8 along the diagonal α1 = α2, where the swimmer only
    drifts sideways: each step turns by less than 1e-8 rad, the SE(2) exponential's
    small-angle branch. The x drift (2e-9) and the turn (6e-10) that the asymmetry makes
    are exact to 1e-6 relative (a C survivor, b = θ/2 → 2θ there, was off by 3e-4)."""
    values = {"regime": 2, "gait": 0, "alpha1_start": 0.4, "alpha2_start": 0.4}
    values.update(alpha1_dot=1.0, alpha2_dot=1.0 + 2e-8)
    r = fmpy.simulate_fmu(
        str(built["fmi2"]), start_values=values, stop_time=1.0, fmi_type="CoSimulation"
    )
    got = np.array([r[k][-1] for k in ("x", "y", "theta")])
    ref = _python_reference(values, 0.0)
    assert 1e-9 < abs(ref[0]) < 1e-8 and 1e-10 < abs(ref[2]) < 1e-9
    np.testing.assert_allclose(got, ref, rtol=1e-6)


def test_fmu_tolerance_is_honoured(built):
    """The integrator's error follows its tolerance, per unit of 1 + |pose| (a mixed
    absolute/relative norm): 1e-5 is visibly looser than 1e-12 at the origin and far from it,
    and far from it the same tolerance allows a larger error. C survivors: 1 + |pose| →
    1 − |pose| made the scale negative and every step accepted; tolerance · (1 + |pose|) →
    tolerance / (1 + |pose|) tightened every step far from the origin."""
    values = {"regime": 2, "gait": 1, "gait_amplitude": 1.3}
    errors = {}
    for start in ((0.0, 0.0, 0.0), (50.0, -20.0, 3.0)):
        at = {**values, **dict(zip(("x_start", "y_start", "theta_start"), start, strict=True))}
        ref = _python_reference(at, 0.0)
        for tol in (1e-5, 1e-12):
            r = fmpy.simulate_fmu(
                str(built["fmi2"]),
                start_values={**at, "tolerance": tol},
                stop_time=1.0,
                step_size=0.25,
                output_interval=0.25,
            )
            error = np.max(np.abs([r[k][-1] - v for k, v in zip("xy", ref, strict=False)]))
            errors[start[0], tol] = error / (1 + max(map(abs, start)))
    for x in (0.0, 50.0):  # measured, per unit of 1 + |pose|: 1e-14 and 1.5e-7 .. 2.8e-6
        assert errors[x, 1e-12] < 1e-11 < errors[x, 1e-5] < 1e-4
    assert errors[50.0, 1e-5] > 5 * errors[0.0, 1e-5]


def test_ci_cannot_quietly_skip(built, tmp_path, monkeypatch):
    """.ci/run sets CI itself; under CI a missing tool fails its test (require) and a missing
    mingw-w64 fails the FMU build instead of dropping the win64 binary."""
    run = (Path(__file__).parents[1] / ".ci" / "run").read_text()
    assert re.search(r"^export CI=true$", run, re.M)
    real_which = shutil.which
    monkeypatch.setattr(shutil, "which", lambda t: None if t == fmu_build.MINGW else real_which(t))
    monkeypatch.setenv("CI", "true")
    with pytest.raises(RuntimeError, match="CI requires them"):
        fmu_build.build(built["codegen"], built["coords"], built["tables"], tmp_path)
    monkeypatch.setattr(shutil, "which", lambda t: None)
    with pytest.raises(pytest.fail.Exception, match="not installed; .ci/run must install it"):
        require("wine")


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_a_logged_warning_returns_warning_status(built, version, capfd):
    """As the reference FMUs do: initialization that logs a warning (off-table drag ratio:
    the optimized frame is NaN) returns fmi2Warning / fmi3Warning, not OK."""

    def exit_status(s) -> int:  # the raw status (fmpy's wrappers do not return warnings)
        call = getattr(s, f"{version}ExitInitializationMode")
        return int(call(s.component))

    _, _, s = _initialized_slave(built, version, drag_ratio=3.0)
    assert exit_status(s) == 1  # fmi2Warning == fmi3Warning == 1
    assert "optimized-frame table is for drag_ratio = 2, not 3" in capfd.readouterr().out
    s.freeInstance()
    _, _, s = _initialized_slave(built, version)
    assert exit_status(s) == 0
    s.freeInstance()


def test_getters_follow_each_versions_state_table(built):
    """FMI 2.0 forbids fmi2GetReal while Instantiated (its state table); FMI 3.0 allows
    fmi3GetFloat64 there (as the 3.0 Reference FMUs do)."""
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Slave
    from fmpy.fmi3 import FMU3Slave

    md, s2 = fmpy_instance(built["fmi2"], FMU2Slave, "s2")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    with pytest.raises(FMICallException):
        s2.getReal([vr["length"]])
    s2.freeInstance()
    _, s3 = fmpy_instance(built["fmi3"], FMU3Slave, "s3")
    assert s3.getFloat64([vr["length"]]) == [1.0]
    s3.freeInstance()


@pytest.mark.parametrize("gait_kind", [1, 2])
def test_model_exchange_gait_phase_at_extreme_times(built, capfd, gait_kind):
    """Just before a period boundary, where t/T − ⌊t/T⌋ rounds up to 1, the square is on its
    last side (derivatives as a hair earlier, never past the corner table: a C survivor moved
    that clamp); where the period cannot be resolved, GetDerivatives refuses as doStep does
    (it reported a singular connection)."""
    from ctypes import c_double

    from fmpy.fmi1 import FMICallException

    _, _, m = _initialized_model(built, gait=gait_kind, gait_period=0.5)
    m.exitInitializationMode()
    m.enterContinuousTimeMode()

    def derivatives(t):
        m.setTime(t)
        dx = (c_double * 5)()
        m.getDerivatives(dx, 5)
        return np.array(dx)

    if gait_kind == 1:
        u = -1e-300 / 0.5
        assert u - np.floor(u) == 1.0  # the phase of t = -1e-300 rounds up to 1
        np.testing.assert_allclose(derivatives(-1e-300), derivatives(-0.5 * 2**-30), rtol=1e-6)
    with pytest.raises(FMICallException):
        derivatives(1e308)
    assert "too short to resolve at time 1e+308" in capfd.readouterr().out
    m.freeInstance()


def test_model_exchange_refuses_a_shape_outside_the_coupled_table(built, capfd):
    """Under the external gait the importer's shape state can leave the coupled table:
    GetDerivatives refuses naming the table's reach (a C survivor made that path use an
    unset connection)."""
    from ctypes import c_double

    from fmpy.fmi1 import FMICallException

    w = load_table(built["tables"][0], *fmu_build.TABLE_CASES[fmu_build.COUPLED_REGIMES[3]])
    _, _, m = _initialized_model(built, regime=3, gait=0)
    m.exitInitializationMode()
    m.enterContinuousTimeMode()
    dx = (c_double * 5)()
    m.setContinuousStates((c_double * 5)(0.5 * w.half_width, 0.0, 0.0, 0.0, 0.0), 5)
    m.getDerivatives(dx, 5)
    assert np.isfinite(list(dx)).all()
    m.setContinuousStates((c_double * 5)(w.half_width + 0.1, 0.0, 0.0, 0.0, 0.0), 5)
    with pytest.raises(FMICallException):
        m.getDerivatives(dx, 5)
    out = capfd.readouterr().out
    assert f"is outside regime 3's coupled table (|alpha| <= {w.half_width:.6g} rad)" in out, out
    m.freeInstance()


def test_model_exchange_event_reports_when_it_moves_the_shape(built):
    """At a time event the shape is put back on the built-in gait; newDiscreteStates says
    valuesOfContinuousStatesChanged exactly when that moved either joint angle (never under
    the external gait)."""
    from ctypes import c_double

    from fmpy.fmi2 import FMU2Model

    _, m = fmpy_instance(built["fmi2"], FMU2Model, "m")
    m.setupExperiment(startTime=0.0)
    m.enterInitializationMode()
    m.exitInitializationMode()
    # initialization already put it on the gait; the next event is the next corner (a C
    # survivor scheduled one every eighth period)
    assert m.newDiscreteStates()[3:] == (False, True, 0.25)
    m.enterContinuousTimeMode()
    m.setTime(0.25)  # the square's second corner, (a, −a): the two joints differ there
    x = (c_double * 5)(1.0, -1.0, 0.0, 0.0, 0.0)
    m.setContinuousStates(x, 5)
    m.enterEventMode()
    assert m.newDiscreteStates()[3:] == (False, True, 0.5)  # on the gait: nothing moved
    m.enterContinuousTimeMode()
    for joint in (0, 1):
        off = (c_double * 5)(*x)
        off[joint] += 1e-3  # one joint drifted off the gait, the other exactly on it
        m.setContinuousStates(off, 5)
        m.enterEventMode()
        assert m.newDiscreteStates()[3] is True, joint
        m.enterContinuousTimeMode()
        m.setContinuousStates(x, 5)
    m.freeInstance()
    # the external gait's shape is the importer's state: an event never moves it (a C
    # survivor reported a move under gait 0)
    _, _, m = _initialized_model(built, gait=0)
    m.exitInitializationMode()
    assert m.newDiscreteStates()[3] is False
    m.enterContinuousTimeMode()
    m.setTime(0.25)
    m.setContinuousStates((c_double * 5)(0.3, -0.2, 0.0, 0.0, 0.0), 5)
    m.enterEventMode()
    assert m.newDiscreteStates()[3:5] == (False, False)  # nothing moved, no event ahead
    m.freeInstance()
