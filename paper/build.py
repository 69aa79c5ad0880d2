"""Compile the Typst paper offline and deterministically (fixed timestamp, bundled fonts only)."""

import sys
from pathlib import Path

import typst

sys.stderr = open(snakemake.log[0], "w")  # noqa: SIM115
out = Path(snakemake.output.pdf)
out.parent.mkdir(parents=True, exist_ok=True)
pdf = typst.compile(
    snakemake.input.source,
    root=".",
    ignore_system_fonts=True,
    timestamp=0,
)
out.write_bytes(pdf)
print(f"wrote {out} ({len(pdf)} bytes)", file=sys.stderr)
