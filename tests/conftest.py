import pytest


@pytest.fixture(scope="session", autouse=True)
def derivation_cache(tmp_path_factory):
    """Each test session derives into its own cache folder (never the user's results/)."""
    import os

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
    """Numeric swimmers with default parameters, by name."""
    from swimgeom.derivation import derive

    return {
        "low_re": derive("low_re").numeric(),
        "high_re": derive("high_re").numeric(),
        "high_re_pf": derive("high_re", added_mass="potential_flow").numeric(),
    }
