import os
import shutil

import pytest


def require(tool: str) -> str:
    """A tool the test needs: in CI its absence is a failure (.ci/run installs it), else a skip."""
    path = shutil.which(tool)
    if path is None:
        if os.environ.get("CI"):
            pytest.fail(f"{tool} is not installed; .ci/run must install it")
        pytest.skip(f"{tool} not installed")
    return path


@pytest.fixture(scope="session", autouse=True)
def derivation_cache(request, tmp_path_factory):
    """The session's derivation cache, never the user's results/: a folder in pytest's cache
    (.pytest_cache), so a later run reuses its derivations (entries are keyed by the derivation's
    sources and SymPy's version, so a stale one is never read; `--cache-clear` empties it), or a
    fresh folder when pytest's cache is off (`-p no:cacheprovider`: .ci/run's runs on the newer
    Pythons derive from scratch that way)."""
    cache = getattr(request.config, "cache", None)
    if cache is not None:
        path = cache.mkdir("swimgeom-derivation")
    else:
        path = tmp_path_factory.mktemp("derivation-cache")
    old = os.environ.get("SWIMGEOM_CACHE")
    os.environ["SWIMGEOM_CACHE"] = str(path)
    yield path
    if old is None:
        os.environ.pop("SWIMGEOM_CACHE", None)
    else:
        os.environ["SWIMGEOM_CACHE"] = old


@pytest.fixture(scope="session")
def models(derivation_cache):
    """Numeric swimmers with default parameters, by name (the generated numpy evaluators, read
    without decoding the SymPy derivations: the same models as ``derive(...).numeric()``)."""
    from swimgeom.derivation.numeric import numeric_swimmer

    return {
        "low_re": numeric_swimmer("low_re"),
        "high_re": numeric_swimmer("high_re"),
        "high_re_pf": numeric_swimmer("high_re", added_mass="potential_flow"),
    }
