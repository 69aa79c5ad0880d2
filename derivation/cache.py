"""On-disk cache of symbolic derivations and the code generated from them, keyed by inputs and
by the derivation source code (no SymPy import: numeric work reads generated code from here).

Location: ``$SWIMGEOM_CACHE`` if set, else ``results/cache/derivation`` under the working
directory. A key changes whenever the regime, a structural option, the SymPy version or any
source file of this package changes, so stale entries are never read.
"""

import hashlib
import json
import os
import pickle
import sys
from collections.abc import Callable
from importlib.metadata import version
from pathlib import Path
from typing import Any

_SOURCE_DIR = Path(__file__).parent


def cache_dir() -> Path:
    return Path(os.environ.get("SWIMGEOM_CACHE", Path.cwd() / "results" / "cache" / "derivation"))


def source_fingerprint() -> str:
    h = hashlib.sha256()
    for path in sorted(_SOURCE_DIR.glob("*.py")):
        h.update(path.name.encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def key(inputs: dict[str, Any]) -> str:
    blob = json.dumps(
        {"inputs": inputs, "sympy": version("sympy"), "source": source_fingerprint()},
        sort_keys=True,
    )
    return hashlib.sha256(blob.encode()).hexdigest()[:20]


def load(name: str, inputs: dict[str, Any]) -> Any | None:
    path = cache_dir() / f"{name}-{key(inputs)}.pickle"
    try:
        with path.open("rb") as f:
            return pickle.load(f)
    except FileNotFoundError:
        return None
    except Exception as exc:  # a truncated or foreign file: recompute, say so
        print(f"swimgeom: ignoring unreadable derivation cache {path}: {exc}", file=sys.stderr)
        return None


def store(name: str, inputs: dict[str, Any], value: Any) -> Path:
    directory = cache_dir()
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"{name}-{key(inputs)}.pickle"
    tmp = path.with_suffix(f".tmp{os.getpid()}")
    with tmp.open("wb") as f:
        pickle.dump(value, f, protocol=pickle.HIGHEST_PROTOCOL)
    tmp.replace(path)  # atomic: a killed run never leaves a half-written entry
    return path


def memoize(name: str, inputs: dict[str, Any], compute: Callable[[], Any]) -> Any:
    """The cached value for ``inputs``, or ``compute()`` stored under ``name`` on a miss."""
    value = load(name, inputs)
    if value is None:
        value = compute()
        store(name, inputs, value)
    return value
