"""Is a file's content of the format its name says? One check per results file type."""

import csv
import io
import json
import struct
import xml.etree.ElementTree as ET
import zipfile
import zlib
from pathlib import Path

import numpy as np

_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _png(blob: bytes) -> None:
    if not blob.startswith(_PNG_SIGNATURE):
        raise ValueError("no PNG signature")
    pos = len(_PNG_SIGNATURE)
    while True:
        if pos + 12 > len(blob):
            raise ValueError("truncated before the IEND chunk")
        (length,) = struct.unpack(">I", blob[pos : pos + 4])
        kind = blob[pos + 4 : pos + 8]
        body = blob[pos + 8 : pos + 8 + length]
        (crc,) = struct.unpack(">I", blob[pos + 8 + length : pos + 12 + length] or b"\0\0\0\0")
        if len(body) != length or zlib.crc32(kind + body) != crc:
            raise ValueError(f"chunk {kind!r} is damaged")
        if kind == b"IEND":
            return
        pos += 12 + length


def _pdf(blob: bytes) -> None:
    if not blob.startswith(b"%PDF-"):
        raise ValueError("no %PDF header")
    tail = blob[-1024:]
    if b"%%EOF" not in tail or b"startxref" not in tail:
        raise ValueError("no startxref/%%EOF trailer (truncated?)")


def _zip(blob: bytes) -> zipfile.ZipFile:
    try:
        z = zipfile.ZipFile(io.BytesIO(blob))
        bad = z.testzip()
    except (zipfile.BadZipFile, EOFError, OSError) as exc:
        raise ValueError(f"not a readable zip archive ({exc})") from None
    if bad is not None:
        raise ValueError(f"zip member {bad} is damaged")
    return z


def _npz(blob: bytes) -> None:
    z = _zip(blob)
    if not z.namelist():
        raise ValueError("no arrays")
    with np.load(io.BytesIO(blob), allow_pickle=False) as f:
        for name in f.files:
            f[name]


def _fmu(blob: bytes) -> None:
    z = _zip(blob)
    try:
        ET.fromstring(z.read("modelDescription.xml"))
    except KeyError:
        raise ValueError("no modelDescription.xml") from None
    except ET.ParseError as exc:
        raise ValueError(f"modelDescription.xml does not parse ({exc})") from None


def _reject_constant(name: str):
    raise ValueError(f"{name} is not JSON")


def _json(blob: bytes) -> None:
    json.loads(blob.decode(), parse_constant=_reject_constant)


def _csv(blob: bytes) -> None:
    if not blob.endswith(b"\n"):
        raise ValueError("the last row is cut off")
    rows = list(csv.reader(io.StringIO(blob.decode())))
    if not rows or not rows[0]:
        raise ValueError("no header")
    widths = {len(r) for r in rows}
    if widths != {len(rows[0])}:
        raise ValueError("rows of different lengths (truncated?)")


def _text(blob: bytes) -> None:
    blob.decode()


CHECKS = {
    ".png": (_png, "PNG image"),
    ".pdf": (_pdf, "PDF document"),
    ".npz": (_npz, "numpy .npz archive"),
    ".fmu": (_fmu, "FMU"),
    ".json": (_json, "JSON file"),
    ".csv": (_csv, "CSV table"),
}


def problem(path: Path, blob: bytes) -> str | None:
    """Why ``blob`` is not a valid file of ``path``'s type (None if it is; text otherwise)."""
    check, what = CHECKS.get(Path(path).suffix, (_text, "UTF-8 text file"))
    try:
        check(blob)
    except (ValueError, UnicodeDecodeError, zipfile.BadZipFile, OSError, struct.error) as exc:
        return f"not a valid {what}: {exc}"
    return None
