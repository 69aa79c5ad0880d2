"""Recorded provenance: which files swimgeom wrote, with what content.

Every file :func:`swimgeom.files.write.write_atomic` writes gets a record
``<folder>/.provenance/<name>.json`` = {"file", "size", "sha256", "writer"}. :func:`problems`
checks files against their records and their format (:mod:`.formats`), so a step that
certifies results (the manifest) or a run that starts (the workflow's pre-flight) can say
which file was truncated, edited or not made by swimgeom at all.
"""

import hashlib
import json
from pathlib import Path

from . import formats
from .write import write_atomic

WRITER = "swimgeom"
FOLDER = ".provenance"


def record_path(path: Path) -> Path:
    return path.parent / FOLDER / f"{path.name}.json"


def record(path: Path, blob: bytes) -> None:
    """Record that swimgeom just wrote ``blob`` to ``path``."""
    entry = {
        "file": path.name,
        "size": len(blob),
        "sha256": hashlib.sha256(blob).hexdigest(),
        "writer": WRITER,
    }
    write_atomic(record_path(path), json.dumps(entry, sort_keys=True) + "\n", record=False)


def _recorded(path: Path) -> dict | None:
    try:
        entry = json.loads(record_path(path).read_text())
    except (OSError, ValueError):
        return None
    if not isinstance(entry, dict) or entry.get("writer") != WRITER:
        return None
    return entry if entry.get("file") == path.name else None


def problem(path: Path, check_format: bool = True) -> str | None:
    """Why ``path`` is not a file swimgeom made and left unchanged (None if it is)."""
    path = Path(path)
    try:
        blob = path.read_bytes()
    except FileNotFoundError:
        return "missing"
    except OSError as exc:
        return f"unreadable ({exc.strerror})"
    entry = _recorded(path)
    if entry is None:
        return "not written by swimgeom (no provenance record)"
    if entry.get("sha256") != hashlib.sha256(blob).hexdigest():
        return (
            f"changed since swimgeom wrote it ({len(blob)} bytes now, "
            f"{entry.get('size')} written): truncated or edited"
        )
    if check_format:
        return formats.problem(path, blob)
    return None


def changed_since_written(root: Path) -> dict[Path, str]:
    """Files under ``root`` whose content differs from their provenance record (missing files
    are not listed: a workflow remakes those)."""
    out = {}
    for rec in sorted(Path(root).glob(f"**/{FOLDER}/*.json")):
        path = rec.parent.parent / rec.name[: -len(".json")]
        if path.exists():
            why = problem(path, check_format=False)
            if why is not None:
                out[path] = why
    return out
