"""Fig. 9 (not in the paper): θ height function, printed vs potential-flow rotational added mass."""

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
paper, pf = (load(p) for p in snakemake.input.fields)
fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
w = float(paper["alpha"][-1])
common = float(
    max(abs(paper["curl_original"][..., 2]).max(), abs(pf["curl_original"][..., 2]).max())
)
height_map(
    axes[0],
    paper["alpha"],
    paper["curl_original"][..., 2],
    "curl " + FIELD["θ"] + " (rad⁻¹)",
    vmax=common,
)
shape_axes(axes[0], w, "(a) printed M_θ = ρ(a²−b²)² (paper, eq. 15)")
height_map(
    axes[1],
    pf["alpha"],
    pf["curl_original"][..., 2],
    "curl " + FIELD["θ"] + " (rad⁻¹)",
    vmax=common,
)
shape_axes(axes[1], w, "(b) potential flow M_θ = ρπ(a²−b²)²/8")
height_map(
    axes[2],
    pf["alpha"],
    pf["curl_original"][..., 2] - paper["curl_original"][..., 2],
    "difference (b) − (a) (rad⁻¹)",
)
shape_axes(axes[2], w, "(c) difference (own colour scale)")
fig.suptitle(f"Rotational added mass and the θ height function — {regime_title(paper)}")
save(fig, snakemake.output)
