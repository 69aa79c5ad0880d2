"""The rules' code inputs: the files each step's code imports, and no others."""

from swimgeom.workflow.sources import closure


def test_each_step_depends_on_what_it_imports():
    model = closure("swimgeom.model.cli")
    figures = closure("swimgeom.figures.common")
    fmu_build = closure("swimgeom.fmu.build")
    codegen = closure("swimgeom.derivation.export")
    for files in (model, figures, fmu_build, codegen):
        assert "files/write.py" in files  # every step writes through it
    assert "model/formats.py" in fmu_build  # the FMU reads the coordinates through it
    assert "model/analysis.py" not in fmu_build
    # `inspect`'s code (derivation/cli.py) is no step's input: editing it reruns nothing
    for files in (model, figures, fmu_build, codegen, closure("swimgeom.hydrodynamics.cli")):
        assert "derivation/cli.py" not in files
    assert "derivation/parameters.py" in model  # model steps parse --param with it
    assert not [f for f in figures if f.startswith("model/")]


def test_relative_and_lazy_imports_are_followed():
    files = closure("swimgeom.derivation.export")
    assert "derivation/codegen.py" in files  # imported inside a function
    assert "derivation/trigpoly.py" in files  # reached through relative imports


def test_every_subpackage_is_followed():
    """The import closure knows every swimgeom subpackage pyproject.toml installs (a package
    left out makes edits to it invisible to the workflow, as hydrodynamics/ once was)."""
    import tomllib

    from swimgeom.workflow.sources import PACKAGES, ROOT

    setup = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    assert set(PACKAGES) == {name.split(".", 1)[1] for name in setup["package-dir"]}
    assert "hydrodynamics/swimmer.py" in closure("swimgeom.model.cli")  # tables load through it


def test_lazy_package_attributes_count_only_when_asked_for(tmp_path, monkeypatch):
    """A package's lazy ``__getattr__`` imports (derivation/__init__.py loads the SymPy
    derivation that way) belong to importers that ask the package for such a name, not to
    everyone importing one of its submodules: the figures do not depend on the derivation's
    SymPy code, a ``from swimgeom.derivation import derive`` does."""
    from swimgeom.workflow import sources

    pkg = tmp_path / "derivation"
    pkg.mkdir()
    (pkg / "__init__.py").write_text(
        "from .parameters import P\n\n"
        "def __getattr__(name):\n    from . import swimmer\n    return swimmer.derive\n"
    )
    (pkg / "parameters.py").write_text("P = 1\n")
    (pkg / "swimmer.py").write_text("derive = 2\n")
    app = tmp_path / "model"
    app.mkdir()
    (app / "__init__.py").write_text("")
    (app / "eager.py").write_text("from swimgeom.derivation.parameters import P\n")
    (app / "named.py").write_text("from swimgeom.derivation import P\n")
    (app / "lazy.py").write_text("from swimgeom.derivation import derive\n")
    monkeypatch.setattr(sources, "ROOT", tmp_path)
    for module in ("eager", "named"):
        assert "derivation/swimmer.py" not in sources.closure(f"swimgeom.model.{module}")
    assert "derivation/swimmer.py" in sources.closure("swimgeom.model.lazy")
    assert "derivation/swimmer.py" not in closure("swimgeom.figures.common")
