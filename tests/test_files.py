"""Results files: atomic writes that never replace non-files, provenance, format checks."""

import errno
import io
import json
import os
import subprocess
import sys
import zipfile

import numpy as np
import pytest

from swimgeom.cli import main
from swimgeom.files import formats, provenance
from swimgeom.files.write import OutputError, json_text, write_atomic, write_json


def test_write_is_atomic_and_recorded(tmp_path):
    out = tmp_path / "sub" / "a.json"
    write_json(out, {"x": 1})
    assert json.loads(out.read_text()) == {"x": 1}
    assert provenance.problem(out) is None
    assert sorted(p.name for p in out.parent.iterdir()) == [".provenance", "a.json"]
    out.write_text('{"x": 2}\n')
    assert "changed since swimgeom wrote it" in provenance.problem(out)
    assert provenance.changed_since_written(tmp_path) == {out: provenance.problem(out, False)}


@pytest.mark.parametrize("kind", ["fifo", "folder", "symlink"])
def test_non_regular_targets_are_refused_and_kept(tmp_path, kind):
    target = tmp_path / "target"
    victim = tmp_path / "victim"
    victim.write_text("keep")
    if kind == "fifo":
        os.mkfifo(target)
    elif kind == "folder":
        target.mkdir()
    else:
        target.symlink_to(victim)
    with pytest.raises(OutputError, match="refusing to"):
        write_atomic(target, b"new")
    assert victim.read_text() == "keep"
    assert {p.name for p in tmp_path.iterdir()} == {"target", "victim"}  # no temporary left


def test_cli_refuses_a_device_before_any_work(capsys):
    """`--out /dev/full` (as root) once replaced the device node with a zip file."""
    before = os.stat("/dev/full")
    assert main(["optimize", "low_re", "--points", "5", "--out", "/dev/full"]) == 2
    err = capsys.readouterr().err
    assert "refusing to replace /dev/full: it is not a regular file" in err
    after = os.stat("/dev/full")
    assert (after.st_mode, after.st_rdev, after.st_ino) == (
        before.st_mode,
        before.st_rdev,
        before.st_ino,
    )


def test_a_failed_write_keeps_the_old_file_and_leaves_no_temporary(tmp_path, monkeypatch):
    out = tmp_path / "a.npz"
    write_atomic(out, b"old")

    def full_disk(*args):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(os, "replace", full_disk)
    with pytest.raises(OutputError, match="No space left on device"):
        write_atomic(out, b"new")
    assert out.read_bytes() == b"old"
    assert sorted(p.name for p in tmp_path.iterdir()) == [".provenance", "a.npz"]


def test_concurrent_writers_to_one_output_all_succeed(tmp_path):
    """Temporary names are unique per process (a fixed X.tmp.npz failed 1 run in 8)."""
    out = tmp_path / "same.npz"
    code = (
        "import sys; from swimgeom.files.write import write_atomic\n"
        "for i in range(200): write_atomic(sys.argv[1], sys.argv[2].encode() * 1000)\n"
    )
    procs = [
        subprocess.Popen([sys.executable, "-c", code, str(out), tag], stderr=subprocess.PIPE)
        for tag in "abcd"
    ]
    errors = [p.communicate(timeout=120)[1] for p in procs]
    assert [p.returncode for p in procs] == [0] * 4, errors
    assert out.read_bytes() in {t.encode() * 1000 for t in "abcd"}
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


def test_json_outputs_refuse_nan_and_infinity():
    assert json_text({"a": [1.0, None]}) == '{\n  "a": [\n    1.0,\n    null\n  ]\n}\n'
    with pytest.raises(ValueError, match=r"\['a'\]\[1\] is nan"):
        json_text({"a": [1.0, float("nan")]})
    with pytest.raises(ValueError, match=r"\['b'\] is inf"):
        json_text({"b": float("inf")})


def png_bytes() -> bytes:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(1, 1))
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png")
    plt.close(fig)
    return buffer.getvalue()


def npz_bytes() -> bytes:
    buffer = io.BytesIO()
    np.savez_compressed(buffer, a=np.arange(1000.0))
    return buffer.getvalue()


def fmu_bytes(md: bytes = b"<fmiModelDescription/>") -> bytes:
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w") as z:
        z.writestr("modelDescription.xml", md)
    return buffer.getvalue()


@pytest.mark.parametrize(
    "name,good",
    [
        ("f.png", png_bytes),
        ("f.npz", npz_bytes),
        ("f.fmu", fmu_bytes),
        ("f.json", lambda: b'{"a": 1}'),
        ("f.csv", lambda: b"a,b\n1,2\n3,4\n"),
        ("f.pdf", lambda: b"%PDF-1.7\n...\nstartxref\n123\n%%EOF\n"),
    ],
)
def test_formats_accept_good_files_and_name_truncated_ones(name, good):
    blob = good()
    assert formats.problem(name, blob) is None
    assert formats.problem(name, blob[: len(blob) // 2]).startswith("not a valid")
    assert formats.problem(name, b"partial").startswith("not a valid")


@pytest.mark.parametrize(
    "name,blob,why",
    [
        ("f.json", b'{"a": NaN}', "NaN is not JSON"),
        ("f.csv", b"a,b\n1\n", "rows of different lengths"),
        ("f.fmu", fmu_bytes(b"<unclosed"), "modelDescription.xml does not parse"),
    ],
)
def test_formats_name_what_is_wrong(name, blob, why):
    assert why in formats.problem(name, blob)
