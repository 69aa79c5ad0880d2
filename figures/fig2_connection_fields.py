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
UNITS = ("body lengths/rad", "body lengths/rad", "rad/rad")
fig, axes = plt.subplots(2, 3, figsize=(11, 6.8), layout="constrained")
for row, path in enumerate(snakemake.input.fields):
    f = load(path)
    alpha = f["alpha"]
    stride = max(1, len(alpha) // 12)
    for k in range(3):
        ax = axes[row, k]
        label = f"|{FIELD[ROWS[k]]}| ({UNITS[k]})"
        quiver_field(ax, alpha, f["fields_original"][..., k, :], stride, label)
        shape_axes(ax, float(alpha[-1]), f"{FIELD[ROWS[k]]} — {regime_title(f)}")
fig.suptitle("Connection vector fields −A (original coordinates), arrows coloured by magnitude")
save(fig, snakemake.output)
