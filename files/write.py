"""Atomic writing of results files.

:func:`write_atomic` writes to a temporary file with a unique name in the target's folder and
renames it over the target, so a reader sees the old file or the new one, never a torn one; a
failed write (full disk, kill) leaves the old file and removes the temporary one. An existing
target must be a regular file: devices, FIFOs, sockets, folders and symbolic links are refused
with :class:`OutputError`. A link is refused rather than followed, so a link planted in a shared
results folder cannot redirect a write elsewhere (linked *folders* on the way are fine). Each
file written is recorded in its folder's provenance (:mod:`.provenance`) unless
``record=False``.
"""

import json
import math
import os
import stat
import tempfile
from pathlib import Path


class OutputError(OSError):
    """An output path that cannot or must not be written; the message names it."""


def target_of(path: Path) -> Path:
    """The file a write to ``path`` replaces, checked to be absent or a regular file."""
    path = Path(path)
    try:
        st = path.lstat()
    except FileNotFoundError:
        return path
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {exc.strerror}") from None
    if stat.S_ISLNK(st.st_mode):
        raise OutputError(
            f"refusing to write {path}: it is a symbolic link (to {os.readlink(path)}); "
            "give the file's own path or remove the link"
        )
    if not stat.S_ISREG(st.st_mode):
        kind = "a folder" if stat.S_ISDIR(st.st_mode) else "not a regular file"
        raise OutputError(f"refusing to replace {path}: it is {kind}")
    return path


def check_writable(path: Path) -> Path:
    """Fail now, before any work, if ``path`` could not be written (folder made if needed)."""
    real = target_of(path)
    try:
        real.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"cannot create the folder of {path}: {exc.strerror}") from None
    if not os.access(real.parent, os.W_OK | os.X_OK):
        raise OutputError(f"cannot write {path}: its folder {real.parent} is not writable")
    return real


def write_atomic(path: Path, data: bytes | str, record: bool = True) -> Path:
    """Write ``data`` (str as UTF-8) to ``path`` atomically; returns the file written."""
    real = check_writable(path)
    blob = data.encode() if isinstance(data, str) else bytes(data)
    fd, tmp = tempfile.mkstemp(dir=real.parent, prefix=f".{real.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(blob)
        os.chmod(tmp, 0o666 & ~_UMASK)  # mkstemp makes 0600
        os.replace(tmp, real)
    except BaseException as exc:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        if isinstance(exc, OSError) and not isinstance(exc, OutputError):
            raise OutputError(f"cannot write {path}: {exc.strerror or exc}") from None
        raise
    if record:
        from . import provenance

        provenance.record(real, blob)
    return real


def _read_umask() -> int:
    mask = os.umask(0)  # the only way to read it is to set it: once, at import
    os.umask(mask)
    return mask


_UMASK = _read_umask()


def json_text(obj, indent: int | None = 2, sort_keys: bool = True) -> str:
    """Strict JSON (newline-terminated): a NaN or infinity raises ValueError naming where it is,
    instead of writing the non-JSON tokens NaN/Infinity."""

    def find(o, where: str) -> str | None:
        if isinstance(o, float) and not math.isfinite(o):
            return f"{where or 'the value'} is {o}"
        if isinstance(o, dict):
            items = o.items()
        else:
            items = enumerate(o) if isinstance(o, list | tuple) else ()
        for k, v in items:
            if (found := find(v, f"{where}[{k!r}]")) is not None:
                return found
        return None

    try:
        return json.dumps(obj, indent=indent, sort_keys=sort_keys, allow_nan=False) + "\n"
    except ValueError:
        raise ValueError(f"not writing non-JSON numbers: {find(obj, '')}") from None


def write_json(path: Path, obj, indent: int | None = 2, sort_keys: bool = True) -> Path:
    """:func:`write_atomic` of :func:`json_text`."""
    return write_atomic(path, json_text(obj, indent, sort_keys))
