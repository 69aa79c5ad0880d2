"""Fig. 5: connection vector fields and height functions in optimized coordinates."""

from swimgeom.figures.common import (
    FIELD,
    ROWS,
    height_map,
    load,
    log_to,
    plt,
    quiver_field,
    regime_title,
    save,
    shape_axes,
)

log_to(snakemake)
fig, axes = plt.subplots(4, 3, figsize=(12.5, 14), layout="constrained")
fig.get_layout_engine().set(w_pad=0.12, h_pad=0.08)
for block, path in enumerate(snakemake.input.fields):
    f = load(path)
    alpha = f["alpha"]
    w = float(alpha[-1])
    regime = regime_title(f)
    for k in range(3):
        ax = axes[2 * block, k]
        unit = "rad/rad" if k == 2 else "body lengths/rad"
        label = f"|{FIELD[ROWS[k]]}| ({unit})"
        field = f["fields_optimized"][..., k, :]
        quiver_field(ax, alpha, field, max(1, len(alpha) // 12), label)
        shape_axes(ax, w, f"{FIELD[ROWS[k]]} optimized — {regime}")
        ax = axes[2 * block + 1, k]
        unit = "rad⁻¹" if k == 2 else "body lengths rad⁻²"
        height_map(ax, alpha, f["curl_optimized"][..., k], f"curl {FIELD[ROWS[k]]} ({unit})")
        shape_axes(ax, w, f"{ROWS[k]} height function, optimized — {regime}")
fig.suptitle("Optimized coordinates: fields (rows 1, 3) and height functions (rows 2, 4)")
save(fig, snakemake.output)
