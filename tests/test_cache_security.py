"""The derivation cache holds data only: nothing placed in it runs, hangs or sticks."""

import hashlib
import json
import os
import pickle
import shutil
import subprocess
import sys

import pytest
import sympy as sp

from swimgeom.derivation import cache, derive, swimmer
from swimgeom.derivation.numeric import evaluator_source, numeric_swimmer

LOW = {"regime": "low_re", "drag_model": "rft"}
LOW_NUMPY = {**LOW, "artefact": "numpy"}


def entry(inputs: dict, prefix: str):
    return cache.cache_dir() / f"{prefix}-{cache.key(inputs)}.json"


def forged(inputs: dict, name: str, payload) -> str:
    """A well-formed entry with a matching key and checksum: only the payload is hostile."""
    body = json.dumps(payload, sort_keys=True)
    return json.dumps(
        {
            "format": cache.FORMAT,
            "name": name,
            "key": cache.key(inputs),
            "inputs": inputs,
            "sha256": cache._sha256(body),
            "payload": body,
        }
    )


class Marker:
    """Pickles to a call that creates a file: proof that unpickling ran code."""

    def __init__(self, path):
        self.path = str(path)

    def __reduce__(self):
        return (os.system, (f"touch {self.path}",))


def run_inspect(env_cache, cwd=None) -> subprocess.CompletedProcess:
    env = {**os.environ, "SWIMGEOM_CACHE": str(env_cache)}
    return subprocess.run(
        [sys.executable, "-m", "swimgeom.cli", "inspect", "low_re", "--at", "0.3", "0.2"],
        env=env,
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=120,
    )


def legacy_key(inputs: dict) -> str:
    """The key the pickle cache (format 1) used: the names the attack planted files under."""
    blob = json.dumps(
        {"inputs": inputs, "sympy": sp.__version__, "source": cache.source_fingerprint()},
        sort_keys=True,
    )
    return hashlib.sha256(blob.encode()).hexdigest()[:20]


@pytest.mark.slow  # a cold derivation in a fresh process
def test_planted_pickles_are_never_loaded(tmp_path):
    """The old attack: a pickle under a predictable name ran on `swimgeom inspect`."""
    folder = tmp_path / "cache"
    folder.mkdir()
    marker = tmp_path / "pwned"
    for name in ("low_re-rft", "low_re-rft-numpy"):
        for k in (legacy_key(LOW), legacy_key(LOW_NUMPY), cache.key(LOW), cache.key(LOW_NUMPY)):
            (folder / f"{name}-{k}.pickle").write_bytes(pickle.dumps(Marker(marker)))
    out = run_inspect(folder)
    assert out.returncode == 0, out.stderr
    assert not marker.exists()


@pytest.mark.slow  # generates the numpy module afresh
def test_planted_generated_code_does_not_run(tmp_path, monkeypatch, capsys):
    """A numpy-module entry with matching key and checksum but hostile source is refused,
    recomputed and overwritten; the hostile line never runs."""
    monkeypatch.setenv("SWIMGEOM_CACHE", str(tmp_path))
    marker = tmp_path / "pwned"
    good = evaluator_source("low_re", {"drag_model": "rft"})
    hostile = good.replace(
        "import numpy\n", f"import numpy\nimport os\nos.system('touch {marker}')\n"
    )
    path = entry(LOW_NUMPY, "low_re-rft-numpy")
    path.write_text(forged(LOW_NUMPY, "low_re-rft-numpy", hostile))
    a = numeric_swimmer("low_re").connection(0.3, 0.2)
    assert not marker.exists()
    assert "ignoring invalid derivation cache entry" in capsys.readouterr().err
    assert json.loads(json.loads(path.read_text())["payload"]) == good  # healed
    assert a[2, 0] == pytest.approx(derive("low_re").numeric().connection(0.3, 0.2)[2, 0])


@pytest.mark.parametrize(
    "content",
    [
        b"garbage",
        b"12345",
        json.dumps({"format": cache.FORMAT}).encode(),
        forged(LOW, "low_re-rft", 12345).encode(),
        forged(LOW, "low_re-rft", {"link_poses": [["Exec", "x"]]}).encode(),
        forged({**LOW, "drag_model": "kinematic_snake"}, "low_re-rft", {}).encode(),
    ],
    ids=["garbage", "int", "fields-missing", "payload-int", "unknown-node", "other-key"],
)
def test_bad_entries_are_refused(tmp_path, monkeypatch, capsys, content):
    """Each kind of bad entry is refused by the derivation's own reader, with a warning."""
    monkeypatch.setenv("SWIMGEOM_CACHE", str(tmp_path))
    entry(LOW, "low_re-rft").write_bytes(content)
    assert cache.load("low_re-rft", LOW, swimmer._decode) is None
    assert "ignoring invalid derivation cache entry" in capsys.readouterr().err


@pytest.mark.parametrize(
    "field, value, reason",
    [
        ("sha256", "0" * 64, "checksum mismatch"),  # below and above the true checksum
        ("sha256", "f" * 64, "checksum mismatch"),
        ("sha256", None, "checksum mismatch"),
        ("payload", None, "checksum mismatch"),
        ("format", cache.FORMAT + 1, "mismatched format"),
        ("name", "low_re-other", "mismatched name"),
        ("key", "0" * 20, "mismatched key"),
        ("inputs", {**LOW, "drag_model": "other"}, "mismatched inputs"),
    ],
)
def test_a_valid_entry_with_one_field_changed_is_refused(
    tmp_path, monkeypatch, capsys, field, value, reason
):
    """The real entry is read; the same with its checksum, format, name, key or inputs
    changed is refused by name."""
    derive("low_re")
    valid = json.loads(entry(LOW, "low_re-rft").read_text())  # from the session's cache
    monkeypatch.setenv("SWIMGEOM_CACHE", str(tmp_path))
    entry(LOW, "low_re-rft").write_text(json.dumps(valid))
    assert cache.load("low_re-rft", LOW, swimmer._decode) is not None
    entry(LOW, "low_re-rft").write_text(json.dumps({**valid, field: value}))
    assert cache.load("low_re-rft", LOW, swimmer._decode) is None
    assert f"({reason}); recomputing it" in capsys.readouterr().err


@pytest.mark.parametrize("extra, refused", [(0, False), (1, True)])
def test_an_entry_larger_than_any_derivation_is_not_read(
    tmp_path, monkeypatch, capsys, extra, refused
):
    """A (sparse) file over the size limit is refused unread; one at the limit is read."""
    monkeypatch.setenv("SWIMGEOM_CACHE", str(tmp_path))
    with open(entry(LOW, "low_re-rft"), "wb") as f:
        f.truncate(cache._MAX_ENTRY + extra)
    assert cache.load("low_re-rft", LOW, swimmer._decode) is None
    err = capsys.readouterr().err
    assert ("more than an entry can be" in err) == refused, err
    assert not refused or f"({cache._MAX_ENTRY + 1} bytes, more than" in err


def test_a_link_to_a_valid_entry_is_not_followed(tmp_path, monkeypatch, capsys):
    """Even a link to a well-formed entry is refused: the reader opens the entry itself only."""
    derive("low_re")
    elsewhere = tmp_path / "elsewhere.json"
    elsewhere.write_text(entry(LOW, "low_re-rft").read_text())  # from the session's cache
    monkeypatch.setenv("SWIMGEOM_CACHE", str(tmp_path))
    os.symlink(elsewhere, entry(LOW, "low_re-rft"))
    assert cache.load("low_re-rft", LOW, swimmer._decode) is None
    assert "ignoring invalid derivation cache entry" in capsys.readouterr().err


def test_a_planted_huge_file_is_refused_unread(tmp_path, monkeypatch, capsys):
    """A (sparse) 1 GiB entry: the limit stands between the largest real entry (below) and
    what a planted file could make the process read."""
    monkeypatch.setenv("SWIMGEOM_CACHE", str(tmp_path))
    with open(entry(LOW, "low_re-rft"), "wb") as f:
        f.truncate(2**30)
    assert cache.load("low_re-rft", LOW, swimmer._decode) is None
    assert f"{2**30} bytes, more than an entry can be" in capsys.readouterr().err


@pytest.mark.slow  # the high-Re derivation, if the session's cache lacks it
def test_the_largest_entry_is_well_inside_the_limit(capsys):
    """The high-Re derivation's entry (the largest the pipeline writes) is read back, with a
    margin of ten for larger derivations."""
    inputs = derive("high_re").cache_inputs
    name = "-".join(inputs.values())
    assert 10 * entry(inputs, name).stat().st_size < cache._MAX_ENTRY
    assert cache.load(name, inputs, swimmer._decode) is not None
    assert "ignoring" not in capsys.readouterr().err


def test_keys_do_not_depend_on_the_order_of_the_inputs():
    assert cache.key({"regime": "low_re", "drag_model": "rft"}) == cache.key(LOW)
    assert cache.key(dict(reversed(LOW.items()))) == cache.key(LOW)
    assert cache.key(LOW) != cache.key(LOW_NUMPY)


@pytest.mark.slow  # a cold derivation
def test_a_bad_entry_heals(tmp_path, monkeypatch, capsys):
    """A refused entry is recomputed and overwritten: the next derivation reads it quietly."""
    d = derive("low_re")
    shutil.copy(entry(LOW, "low_re-rft"), tmp_path)  # a valid entry, from the session's cache
    monkeypatch.setenv("SWIMGEOM_CACHE", str(tmp_path))
    assert derive("low_re").local_connection == d.local_connection
    assert "ignoring" not in capsys.readouterr().err
    entry(LOW, "low_re-rft").write_bytes(b"garbage")
    again = derive("low_re")
    assert again.local_connection == d.local_connection
    assert "ignoring invalid derivation cache entry" in capsys.readouterr().err
    derive("low_re")  # the entry was overwritten with a valid one: no second warning
    assert "ignoring" not in capsys.readouterr().err


@pytest.mark.slow  # a cold derivation in a fresh process
def test_fifo_and_symlink_entries_neither_hang_nor_redirect(tmp_path, monkeypatch):
    monkeypatch.setenv("SWIMGEOM_CACHE", str(tmp_path))
    victim = tmp_path / "victim.txt"
    victim.write_text("keep me")
    os.mkfifo(entry(LOW, "low_re-rft"))
    os.symlink(victim, entry(LOW_NUMPY, "low_re-rft-numpy"))
    out = run_inspect(tmp_path)  # a FIFO opened for reading would block forever
    assert out.returncode == 0, out.stderr
    assert victim.read_text() == "keep me"  # the link was replaced, not written through
    assert not entry(LOW_NUMPY, "low_re-rft-numpy").is_symlink()


@pytest.mark.slow  # a cold derivation in a fresh process
@pytest.mark.parametrize("kind", ["file", "under-file"])
def test_unusable_cache_warns_once_and_computes(tmp_path, kind):
    blocker = tmp_path / "a-file"
    blocker.write_text("x")
    where = blocker if kind == "file" else blocker / "cache"
    out = run_inspect(where)
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["A"][2][0] == pytest.approx(-0.2567237185088817)
    assert out.stderr.count("is not usable") == 1 and "going on without caching" in out.stderr
    assert out.stderr.count("swimgeom:") == 1, out.stderr  # and nothing tried to read it
    reason = "not a folder" if kind == "file" else "Not a directory"
    assert f"is not usable ({reason}); going on" in out.stderr, out.stderr


@pytest.mark.slow  # a cold derivation in a fresh process
def test_empty_cache_variable_means_the_default(tmp_path):
    out = run_inspect("", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert list((tmp_path / "results" / "cache" / "derivation").glob("low_re-rft-*.json"))
    assert [p.name for p in tmp_path.iterdir()] == ["results"]


@pytest.mark.slow  # two cold derivations
def test_entries_are_keyed_by_sympy_version_and_source(tmp_path, monkeypatch):
    """A new SymPy or an edited derivation source gives a new key: the old entry is not read,
    the derivation runs again and is stored under the new key."""

    monkeypatch.setenv("SWIMGEOM_CACHE", str(tmp_path / "cache"))
    derive("low_re")
    before = cache.key(LOW)
    # the entry alone: no temporary, and no provenance record (a cache is not a result)
    assert [p.name for p in (tmp_path / "cache").iterdir()] == [entry(LOW, "low_re-rft").name]

    monkeypatch.setattr(cache, "version", lambda name: "0.0.0-other")
    assert cache.key(LOW) != before
    assert not entry(LOW, "low_re-rft").exists()
    derive("low_re")
    assert entry(LOW, "low_re-rft").exists()
    monkeypatch.undo()
    monkeypatch.setenv("SWIMGEOM_CACHE", str(tmp_path / "cache"))

    source = tmp_path / "source"
    shutil.copytree(cache._SOURCE_DIR, source, ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(cache, "_SOURCE_DIR", source)
    assert cache.key(LOW) == before
    (source / "cli.py").write_text((source / "cli.py").read_text() + "\n# a help text edited\n")
    assert cache.key(LOW) == before  # the CLI is not part of what an entry holds
    numpy_before = cache.key(LOW_NUMPY)
    (source / "codegen.py").write_text((source / "codegen.py").read_text() + "\n# edited\n")
    assert cache.key(LOW) == before  # the printers: the generated code only
    assert cache.key(LOW_NUMPY) != numpy_before
    numpy_before = cache.key(LOW_NUMPY)
    (source / "tensors.py").write_text((source / "tensors.py").read_text() + "\n# edited\n")
    assert cache.key(LOW) != before and cache.key(LOW_NUMPY) != numpy_before


@pytest.mark.slow  # a derivation in a fresh process
def test_fingerprint_covers_every_module_the_derivation_imports():
    """Every derivation module imported by derive() is in the derivation's fingerprint, and
    with codegen's in the generated code's."""
    import subprocess
    import sys

    listed = (
        "print(' '.join(sorted(m.split('.')[-1] for m in sys.modules "
        "if m.startswith('swimgeom.derivation.'))))"
    )
    code = (
        f"import sys; from swimgeom.derivation import derive; d = derive('low_re'); {listed}; "
        f"from swimgeom.derivation import codegen; codegen.generate_numpy(d); {listed}"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    alone, both = ({f"{m}.py" for m in line.split()} for line in out.stdout.splitlines())
    assert alone == set(cache.FINGERPRINTED["derivation"]), alone
    assert both == set(cache.FINGERPRINTED["numpy"]), both
