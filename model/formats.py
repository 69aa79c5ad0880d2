"""The model stage's results files: their formats, readers and writers.

Formats (stable names; displacements in body lengths, angles in radians):
* ``optimized_coordinates.npz``: alpha (grid axis), beta_x, beta_y, beta_theta ([i2, i1]),
  regime, parameters (JSON), and the comparison with centre of mass / mean link orientation.
* ``fields.npz``: alpha, fields_*, curl_*, total_* for * in (original, optimized); fields
  have shape (n, n, 3, 2) [i2, i1, row x|y|θ, component α1|α2], heights (n, n, 3).
* ``purcell_sweep.csv``: amplitude,dx,dy,dtheta,bvi_x_original,bvi_x_optimized,
  cbvi_x_original,cbvi_x_optimized, and a JSON summary.
"""

import io
import json
import zipfile
from pathlib import Path

import numpy as np

from swimgeom.derivation.parameters import canonical
from swimgeom.files.write import write_atomic

from .coordinates import OptimizedCoordinates
from .fields import Grid

SWEEP_COLUMNS = (
    "amplitude",
    "dx",
    "dy",
    "dtheta",
    "bvi_x_original",
    "bvi_x_optimized",
    "cbvi_x_original",
    "cbvi_x_optimized",
)


def save_npz(path: Path, **arrays) -> None:
    """Write atomically (:func:`swimgeom.files.write.write_atomic`), never with pickles."""
    for name, value in arrays.items():
        if np.asarray(value).dtype.hasobject:
            raise ValueError(f"{name!r} holds Python objects, which would be pickled")
    buffer = io.BytesIO()
    np.savez_compressed(buffer, **arrays)
    write_atomic(path, buffer.getvalue())


COORDINATE_KEYS = ("alpha", "beta_x", "beta_y", "beta_theta", "regime", "parameters")


def read_npz(path: Path, keys: tuple[str, ...], what: str) -> dict[str, np.ndarray]:
    """The named arrays of a results .npz, or ValueError naming the file and what is wrong."""
    try:
        with np.load(path, allow_pickle=False) as f:
            missing = [k for k in keys if k not in f.files]
            if missing:
                raise ValueError(f"it has no {', '.join(missing)}")
            return {k: f[k] for k in keys}
    except FileNotFoundError:
        raise ValueError(f"{path}: no such file (expected {what})") from None
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as exc:
        reason = str(exc) if "it has no" in str(exc) else "truncated or not an .npz archive"
        raise ValueError(f"{path} is not {what}: {reason}") from None


def write_coordinates(
    path: Path,
    regime: str,
    params: dict,
    coords: OptimizedCoordinates,
    centre_of_mass: np.ndarray,
    mean_orientation: np.ndarray,
    check: dict[str, float],
) -> None:
    """Write optimized coordinates for :func:`read_coordinates`, with the centre of mass
    ([i2, i1, x|y]) and mean link orientation they are compared with, and that comparison."""
    save_npz(
        path,
        alpha=coords.grid.axis,
        beta_x=coords.beta_x,
        beta_y=coords.beta_y,
        beta_theta=coords.beta_theta,
        centre_of_mass=centre_of_mass,
        mean_orientation=mean_orientation,
        regime=regime,
        parameters=json.dumps(params, sort_keys=True),
        check=json.dumps(check, sort_keys=True),
    )


def read_coordinates(path: Path) -> tuple[str, dict, OptimizedCoordinates]:
    """Optimized coordinates with the regime and resolved parameters they were made for."""
    f = read_npz(path, COORDINATE_KEYS, "an optimized-coordinates file (swimgeom optimize)")
    try:
        regime = str(f["regime"])
        params = canonical(regime, **json.loads(str(f["parameters"])))
        axis = f["alpha"]
        grid = Grid(len(axis), float(axis[-1]))
        m = len(axis)
        if any(f[k].shape != (m, m) for k in ("beta_x", "beta_y", "beta_theta")):
            raise ValueError(f"β arrays are not {m}×{m}")
    except (ValueError, TypeError) as exc:
        raise ValueError(f"{path} is not a valid optimized-coordinates file: {exc}") from None
    return regime, params, OptimizedCoordinates(grid, f["beta_x"], f["beta_y"], f["beta_theta"])


def load_coordinates(path: Path, regime: str, params: dict) -> OptimizedCoordinates:
    """Read optimized coordinates, refusing a file made for another regime or parameters."""
    stored_regime, stored, coords = read_coordinates(path)
    if stored_regime != regime or stored != canonical(regime, **params):
        raise ValueError(
            f"{path} was made for {stored_regime} with {json.dumps(stored)}, not {regime} with "
            f"{json.dumps(params)}: rerun the optimize step"
        )
    return coords
