"""Fig. 3: θ height functions curl A⃗ᶿ, low and high Re."""

from swimgeom.figures.common import (
    FIELD,
    height_map,
    load,
    log_to,
    plt,
    regime_title,
    save,
    shape_axes,
)

log_to(snakemake)
fig, axes = plt.subplots(1, 2, figsize=(9, 3.8))
for ax, label, path in zip(axes, "ab", snakemake.input.fields, strict=True):
    f = load(path)
    height_map(ax, f["alpha"], f["curl_original"][..., 2], "curl " + FIELD["θ"] + " (rad⁻¹)")
    shape_axes(ax, float(f["alpha"][-1]), f"({label}) {regime_title(f)}")
fig.suptitle("θ height functions")
save(fig, snakemake.output)
