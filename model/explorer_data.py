"""The explorer's tabulated data for one case: what the page cannot compute live from the
generated closed form, labelled with the regime and parameters it was made for.

On a ``points``² grid over the optimized coordinates' domain (indexed [i2, i1]: α2 rows, α1
columns, like :class:`.fields.Grid`): the optimized fields A⃗'_j (x, y, θ rows), their curl
and total (Lie bracket) height functions, and the α1-primitive of each,
P(α1, α2) = ∫₀^α1 h(s, α2) ds, so that the page gets the signed area integral of a height
function over a loop as the line integral ∮ P dα2 (Green; the BVI and its Lie-bracket
correction). Also β of the optimized frame (the optimization grid) and the case's optimal
strokes (Fourier coefficients). These arrays are little-endian float32, base64: 6–7 digits,
what a page displays. P, by 48-node Gauss–Legendre quadrature, has about six of them in x
and y: measured within 1.1e-6 of the largest |P| against 200 nodes, both regimes' default
cases at 61 points (those heights are only as smooth as the bicubic β; θ's is smooth). A
coupled case adds its connection table (float64: the page integrates it exactly as the model
does) and its link bodies' semi-axes.
"""

import base64
import json
from pathlib import Path

import numpy as np

from swimgeom.files.write import write_atomic
from swimgeom.hydrodynamics.swimmer import swimmer

from .connection import is_numeric
from .coordinates import OptimizedCoordinates
from .fields import Grid

#: Gauss–Legendre nodes of the primitives' quadrature (benchmarks/explorer_quadrature.py)
QUADRATURE_NODES = 48
#: the global the data script assigns to (a classic script: pages opened from file:// cannot
#: fetch or import modules)
GLOBAL = "swimgeomData"


def _pack(a: np.ndarray, dtype: str = "<f4") -> str:
    """An array as base64 of its little-endian values (float32 unless ``dtype`` says)."""
    return base64.b64encode(np.ascontiguousarray(a, dtype=dtype).tobytes()).decode("ascii")


def tables(
    numeric, coords: OptimizedCoordinates, points: int, nodes: int = QUADRATURE_NODES
) -> dict:
    """The optimized-coordinate grids (see the module docstring), packed; the primitives by
    ``nodes``-point Gauss–Legendre quadrature."""
    grid = Grid(points, coords.grid.half_width)
    a1, a2 = grid.mesh()
    hf = coords.height_functions(numeric, a1, a2)
    x, w = np.polynomial.legendre.leggauss(nodes)
    s = a1[..., None] * (x + 1) / 2  # Gauss nodes on [0, α1]
    inner = coords.height_functions(numeric, s, np.broadcast_to(a2[..., None], s.shape))
    out = {"points": points, "half_width": grid.half_width}
    names = ("x", "y", "theta")
    for kind in ("curl", "total"):
        values = getattr(hf, kind)
        primitive = a1[..., None] / 2 * np.einsum("q,ijqk->ijk", w, getattr(inner, kind))
        out[kind] = {n: _pack(values[..., k]) for k, n in enumerate(names)}
        out[f"{kind}_primitive"] = {n: _pack(primitive[..., k]) for k, n in enumerate(names)}
    out["fields"] = {
        f"{n}_{j + 1}": _pack(hf.fields[..., k, j]) for k, n in enumerate(names) for j in (0, 1)
    }
    return out


def export(
    regime: str, params: dict, numeric, coords: OptimizedCoordinates, strokes: dict, points: int
) -> dict:
    """The data of one case: parameters, optimized-coordinate grids, β and optimal strokes."""
    beta = {
        "points": int(coords.grid.points),
        "half_width": float(coords.grid.half_width),
        **{n: _pack(getattr(coords, f"beta_{n}")) for n in ("x", "y", "theta")},
    }
    optimal = {kind: r["coefficients"] for kind, r in strokes.get("objectives", {}).items()}
    out = {
        "regime": regime,
        "parameters": params,
        "optimized": tables(numeric, coords, points),
        "beta": beta,
        "optimal_strokes": optimal,
        "optimal_strokes_joint_limit": strokes.get("joint_limit"),
    }
    if is_numeric(regime, params):
        out["connection_table"] = connection_table(numeric)
        out["bodies"] = list(swimmer(regime, **params).semi_axes)
    return out


def connection_table(table) -> dict:
    """A coupled model's connection as the page interpolates it, exactly as
    :class:`swimgeom.hydrodynamics.table.TabulatedSwimmer` does: the Chebyshev–Lobatto nodes
    (descending) and the 30 geometry values (A 6, ∂A 12, M 4, ∂M 8, row-major) at each node
    [i2, i1], float64 (the page's exact displacement must match the model's)."""
    return {
        "nodes": _pack(table.axis, "<f8"),
        "geometry": _pack(table.geometry_at_nodes(), "<f8"),
    }


def _prefix(name: str) -> str:
    return f"(globalThis.{GLOBAL} = globalThis.{GLOBAL} || {{}})[{json.dumps(name)}] = "


def write(name: str, data: dict, out: Path) -> None:
    """A classic script registering ``data`` as ``globalThis.swimgeomData[name]``."""
    write_atomic(
        out, _prefix(name) + json.dumps(data, sort_keys=True, separators=(",", ":")) + ";\n"
    )


def read(path: Path) -> tuple[str, dict]:
    """(name, data) of a data script :func:`write` made, or ValueError naming the file."""
    text = path.read_text()
    start = _prefix("")[:-6]  # up to the name's opening quote
    try:
        if not (text.startswith(start) and text.endswith(";\n")):
            raise ValueError
        name, _ = json.JSONDecoder().raw_decode(text, len(start))
        if not isinstance(name, str) or not text.startswith(_prefix(name)):
            raise ValueError
        data = json.loads(text[len(_prefix(name)) : -2])
        if not isinstance(data, dict) or not {"regime", "parameters", "optimized"} <= set(data):
            raise ValueError
    except ValueError:
        raise ValueError(
            f"{path} is not an explorer data script (swimgeom explorer-data)"
        ) from None
    return name, data
