"""Fig. 2: connection vector fields (rows of −A), low and high Re, original coordinates."""

from swimgeom.figures.common import (
    FIELD,
    ROWS,
    load,
    log_to,
    plt,
    quiver_field,
    regime_title,
    save,
    shape_axes,
)

log_to(snakemake)
fig, axes = plt.subplots(2, 3, figsize=(10, 6.8))
for row, path in enumerate(snakemake.input.fields):
    f = load(path)
    alpha = f["alpha"]
    stride = max(1, len(alpha) // 16)
    for k in range(3):
        ax = axes[row, k]
        quiver_field(ax, alpha, f["fields_original"][..., k, :], stride)
        shape_axes(ax, float(alpha[-1]), f"{FIELD[ROWS[k]]} — {regime_title(f)}")
fig.suptitle("Connection vector fields (original coordinates); colour = magnitude")
save(fig, snakemake.output)
