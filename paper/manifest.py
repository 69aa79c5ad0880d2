"""results/MANIFEST.sha256: checksums of every figure, table, the generated code, the FMUs and
the paper (sha256sum format).

optimal_strokes.json is not listed: it records wall-clock times, so its bytes differ between
runs; every number the paper takes from it goes through numbers.json, which is listed."""

import hashlib
from pathlib import Path

paths = sorted(set(snakemake.input))
lines = [f"{hashlib.sha256(Path(p).read_bytes()).hexdigest()}  {p}" for p in paths]
Path(snakemake.output[0]).write_text("\n".join(lines) + "\n")
