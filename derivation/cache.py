"""On-disk cache of symbolic derivations and the numpy code generated from them, as data only.

Location: ``$SWIMGEOM_CACHE`` if set and not empty, else ``results/cache/derivation`` under the
working directory. An entry ``<name>-<key>.json`` holds {"format", "name", "key", "inputs",
"payload", "sha256"}; the key changes whenever the inputs (regime, structural options), the
SymPy version or a source file that computes the entry (:data:`FINGERPRINTED`) change, so
stale entries are never read.

Nothing in the cache can run code: payloads are JSON (expression trees decoded through a
whitelist, :mod:`.serial`, or generated numpy source that :mod:`.codecheck` verifies before it
runs; C is regenerated, never cached). An entry that is not a regular file, does not parse,
names another key or inputs, fails its checksum or is refused by its decoder is reported once,
recomputed and overwritten. A cache folder that cannot be used (not a folder, read-only) gives
one warning and the run goes on without caching.
"""

import errno
import hashlib
import json
import os
import stat
import sys
from collections.abc import Callable
from importlib.metadata import version
from pathlib import Path
from typing import Any

from swimgeom.files.write import write_atomic

FORMAT = 2  # 1 was pickle
_SOURCE_DIR = Path(__file__).parent
_MAX_ENTRY = 64 * 2**20  # bytes; the largest entry (the high-Re derivation) is ~5.4 MB
_unusable: set[Path] = set()  # folders already reported unusable in this process


def cache_dir() -> Path:
    value = os.environ.get("SWIMGEOM_CACHE", "")
    return Path(value) if value else Path.cwd() / "results" / "cache" / "derivation"


#: the modules whose code decides what a cache entry holds, by artefact: a derivation (the
#: derivation, its simplification, the parameter table and the entry formats), and the numpy
#: module generated from it (those and the code printers); editing any other module of the
#: package (the CLI, the numeric evaluator, the checker) keeps the cache valid, and editing the
#: printers keeps the derivations
_DERIVATION_SOURCES = (
    "cache.py",
    "connection.py",
    "kinematics.py",
    "parameters.py",
    "serial.py",
    "swimmer.py",
    "tensors.py",
    "trigpoly.py",
)
FINGERPRINTED = {"derivation": _DERIVATION_SOURCES, "numpy": (*_DERIVATION_SOURCES, "codegen.py")}


def source_fingerprint(artefact: str = "derivation") -> str:
    h = hashlib.sha256()
    for name in FINGERPRINTED[artefact]:
        h.update(name.encode())
        h.update((_SOURCE_DIR / name).read_bytes())
    return h.hexdigest()


def key(inputs: dict[str, Any]) -> str:
    """An entry's key: its inputs (``artefact`` "numpy" for generated code, else a derivation),
    the SymPy version and the fingerprint of the sources that artefact depends on."""
    source = source_fingerprint(inputs.get("artefact", "derivation"))
    blob = json.dumps(
        {"inputs": inputs, "sympy": version("sympy"), "source": source, "v": FORMAT},
        sort_keys=True,
    )
    return hashlib.sha256(blob.encode()).hexdigest()[:20]


def _warn(message: str) -> None:
    print(f"swimgeom: {message}", file=sys.stderr)


def _read(path: Path) -> bytes | None:
    """Bytes of a regular file (never blocks on a FIFO, never follows a symlink), or None."""
    flags = os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_NOFOLLOW", 0)
    try:
        fd = os.open(path, flags)
    except FileNotFoundError:
        return None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise OSError("not a regular file")
        if st.st_size > _MAX_ENTRY:
            raise OSError(f"{st.st_size} bytes, more than an entry can be")
        chunks = []
        while chunk := os.read(fd, 1 << 20):
            chunks.append(chunk)
        return b"".join(chunks)
    finally:
        os.close(fd)


def load(name: str, inputs: dict[str, Any], decode: Callable[[Any], Any]) -> Any | None:
    """The decoded payload of a valid entry, or None (reported if an entry was refused)."""
    k = key(inputs)
    directory = cache_dir()
    if not _usable(directory):
        return None
    path = directory / f"{name}-{k}.json"
    try:
        blob = _read(path)
        if blob is None:
            return None
        entry = json.loads(blob)
        if not isinstance(entry, dict):
            raise ValueError("not a cache entry")
        expect = {"format": FORMAT, "name": name, "key": k, "inputs": inputs}
        wrong = [field for field, value in expect.items() if entry.get(field) != value]
        if wrong:
            raise ValueError(f"mismatched {', '.join(wrong)}")
        payload = entry.get("payload")
        if not isinstance(payload, str) or _sha256(payload) != entry.get("sha256"):
            raise ValueError("checksum mismatch")
        return decode(json.loads(payload))
    except (OSError, ValueError, TypeError, KeyError, RecursionError, MemoryError) as exc:
        _warn(f"ignoring invalid derivation cache entry {path} ({exc}); recomputing it")
        return None


def store(name: str, inputs: dict[str, Any], payload: Any) -> Path | None:
    """Write an entry atomically; None (with one warning per folder) if the cache is unusable."""
    directory = cache_dir()
    if not _usable(directory):
        return None
    k = key(inputs)
    path = directory / f"{name}-{k}.json"
    body = json.dumps(payload, sort_keys=True)
    entry = {"format": FORMAT, "name": name, "key": k, "inputs": inputs}
    entry.update(sha256=_sha256(body), payload=body)
    try:  # atomic: a killed run never leaves a half-written entry
        if path.is_symlink() or path.exists() and not (path.is_file() or path.is_dir()):
            path.unlink()  # a planted link or FIFO: replace it, never write through it
        return write_atomic(path, json.dumps(entry, sort_keys=True), record=False)
    except OSError as exc:
        _give_up(directory, exc)
        return None


def _sha256(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


def _usable(directory: Path) -> bool:
    """False (reported once) for a cache path that is not a folder or runs through a file."""
    if directory in _unusable:
        return False
    existing = next((p for p in (directory, *directory.parents) if p.exists()), directory)
    if existing.exists() and not existing.is_dir():
        reason = "not a folder" if existing == directory else os.strerror(errno.ENOTDIR)
        _give_up(directory, OSError(reason))
        return False
    return True


def _give_up(directory: Path, exc: OSError) -> None:
    _unusable.add(directory)
    _warn(
        f"derivation cache {directory} is not usable ({exc.strerror or exc}); "
        "going on without caching (set SWIMGEOM_CACHE to a writable folder)"
    )


def memoize(
    name: str,
    inputs: dict[str, Any],
    compute: Callable[[], Any],
    encode: Callable[[Any], Any] = lambda value: value,
    decode: Callable[[Any], Any] = lambda payload: payload,
) -> Any:
    """The cached value for ``inputs``, or ``compute()`` stored under ``name`` on a miss.

    ``encode`` turns a value into JSON-ready data and ``decode`` back (raising ValueError or
    TypeError for data that is not a valid value).
    """
    value = load(name, inputs, decode)
    if value is None:
        value = compute()
        store(name, inputs, encode(value))
    return value
