# Before any job: results files that differ from what swimgeom wrote (truncated, edited, or
# replaced since) stop the run with their names, instead of counting as up to date.
from pathlib import Path

from swimgeom.files import provenance

_changed = provenance.changed_since_written(Path("results"))
if _changed:
    raise WorkflowError(
        "these results files differ from what the workflow wrote:\n"
        + "".join(f"  {p}: {why}\n" for p, why in _changed.items())
        + "Delete them (rm "
        + " ".join(str(p) for p in _changed)
        + ") and rerun: the workflow remakes them and everything that depends on them."
    )
