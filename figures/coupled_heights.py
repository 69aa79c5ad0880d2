"""Coupled-model figure (beyond the paper), either regime: x and θ height functions in
optimized coordinates, decoupled vs coupled links of the same geometry, and their difference."""

from swimgeom.figures.common import (
    FIELD,
    bodies,
    height_map,
    load,
    log_to,
    plt,
    save,
    shape_axes,
)

log_to(snakemake)
dec, cou = (load(p) for p in snakemake.input.fields)
fig, axes = plt.subplots(2, 3, figsize=(10, 6.2), layout="constrained")
fig.get_layout_engine().set(w_pad=0.08, h_pad=0.08)
w = float(cou["alpha"][-1])
for row, (k, unit) in enumerate(((0, "body lengths rad⁻²"), (2, "rad⁻¹"))):
    a, b = dec["curl_optimized"][..., k], cou["curl_optimized"][..., k]
    common = float(max(abs(a).max(), abs(b).max()))
    name = "x" if k == 0 else "θ"
    for col, (data, title) in enumerate(((a, "decoupled"), (b, "coupled"))):
        height_map(axes[row, col], cou["alpha"], data, f"curl {FIELD[name]} ({unit})", vmax=common)
        shape_axes(axes[row, col], w, f"({'abcdef'[3 * row + col]}) {name} height, {title}")
    # two lines: the label is longer than the colour bar
    height_map(axes[row, 2], cou["alpha"], b - a, f"coupled − decoupled\n({unit})")
    shape_axes(axes[row, 2], w, f"({'abcdef'[3 * row + 2]}) difference (own scale)")
fig.suptitle(f"Hydrodynamic coupling: height functions in optimized coordinates ({bodies(cou)})")
save(fig, snakemake.output)
