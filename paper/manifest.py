"""results/MANIFEST.sha256: checksums of every figure, table, the generated code, the FMUs and
the paper (sha256sum format), written only after each file is verified: present, of the format
its name says, and unchanged since swimgeom wrote it (its recorded provenance). A file that
fails is named and nothing is certified.

optimal_strokes.json is not listed: it records wall-clock times, so its bytes differ between
runs; every number the paper takes from it goes through numbers.json, which is listed."""

import hashlib
from pathlib import Path

from swimgeom.files import provenance
from swimgeom.files.write import write_atomic

paths = sorted(set(snakemake.input) - set(snakemake.input.code))  # the results, not the code
bad = {p: why for p in paths if (why := provenance.problem(Path(p))) is not None}
if bad:
    listing = "; ".join(f"{p}: {why}" for p, why in bad.items())
    raise SystemExit(f"swimgeom manifest: not certifying results: {listing}")
lines = [f"{hashlib.sha256(Path(p).read_bytes()).hexdigest()}  {p}" for p in paths]
write_atomic(Path(snakemake.output[0]), "\n".join(lines) + "\n")
