"""Compile the Typst paper offline and deterministically (fixed timestamp, bundled fonts only)."""

import sys
from pathlib import Path

import typst

from swimgeom.files.write import write_atomic

sys.stderr = open(snakemake.log[0], "w")  # noqa: SIM115
out = Path(snakemake.output.pdf)
pdf = typst.compile(
    snakemake.input.source,
    root=".",
    ignore_system_fonts=True,
    timestamp=0,
)
write_atomic(out, pdf)
print(f"wrote {out} ({len(pdf)} bytes)", file=sys.stderr)
