"""Progress lines: every long step of the pipeline reports on stderr with this prefix (its log
file under logs/ when the workflow runs it)."""

import sys


def progress(message: str) -> None:
    print(f"[swimgeom] {message}", file=sys.stderr, flush=True)
