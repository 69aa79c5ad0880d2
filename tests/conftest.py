import os
import shutil

import numpy as np
import pytest


def se2_matrix(x, y, t) -> np.ndarray:
    """Homogeneous 3×3 matrix of the SE(2) element (x, y, θ)."""
    return np.array([[np.cos(t), -np.sin(t), x], [np.sin(t), np.cos(t), y], [0, 0, 1]])


def twist_matrix(v) -> np.ndarray:
    """3×3 se(2) matrix of the twist (vx, vy, ω)."""
    return np.array([[0, -v[2], v[0]], [v[2], 0, v[1]], [0, 0, 0]])


def link_centres(a1, a2, L, lam) -> np.ndarray:
    """(x, y, θ) of the tail, middle and head link centres of the three-link swimmer in the
    middle link's frame, by hand: the head at +α2 a half-length λL beyond the front joint
    (L, 0), the tail at −α1 behind the back joint (−L, 0). Shape (3 links, 3, ...)."""
    zero = 0 * np.asarray(a1, float)
    return np.array(
        [
            [-L - lam * L * np.cos(a1), lam * L * np.sin(a1), -a1 + zero],
            [zero, zero, zero],
            [L + lam * L * np.cos(a2), lam * L * np.sin(a2), a2 + zero],
        ]
    )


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


def _random_parameters(regime: str, rng) -> dict:
    """Every numeric parameter of a regime drawn over its useful range (unequal links,
    densities other than 1 and ρ ≠ ρ_b, a drag coefficient ≠ 1, either added mass, a gap)."""
    params = {
        "length": float(rng.uniform(0.2, 5.0)),
        "link_ratio": float(np.exp(rng.uniform(np.log(0.2), np.log(5.0)))),
    }
    if regime == "low_re":
        r, c = float(rng.uniform(1.2, 6.0)), float(rng.uniform(0.3, 3.0))
        return {**params, "drag_ratio": r, "drag_coefficient": c}
    aspect, rho, rho_b = (float(v) for v in rng.uniform([2, 0.3, 0.3], [20, 3, 3]))
    params.update(aspect_ratio=aspect, fluid_density=rho, body_density=rho_b)
    params.update(added_mass=str(rng.choice(["paper", "potential_flow"])))
    return {**params, "joint_gap": float(rng.uniform(0, 0.4))}


@pytest.fixture(scope="session")
def random_parameters():
    """``random_parameters(regime, rng)``: a random draw of a regime's numeric parameters."""
    return _random_parameters
