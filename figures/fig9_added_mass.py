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
# sized for the paper's text width, so its text prints at about the body text's size
fig, axes = plt.subplots(2, 2, figsize=(7.5, 6.8), layout="constrained")
fig.get_layout_engine().set(w_pad=0.1, h_pad=0.08)
axes = axes.ravel()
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
shape_axes(axes[0], w, "(a) $M_\\theta$ as printed (eq. 15)")
height_map(
    axes[1],
    pf["alpha"],
    pf["curl_original"][..., 2],
    "curl " + FIELD["θ"] + " (rad⁻¹)",
    vmax=common,
)
shape_axes(axes[1], w, "(b) $M_\\theta$ of potential flow")
height_map(
    axes[2],
    pf["alpha"],
    pf["curl_original"][..., 2] - paper["curl_original"][..., 2],
    "(b) − (a) (rad⁻¹)",
)
shape_axes(axes[2], w, "(c) (b) − (a), own colour scale")
axes[3].axis("off")
axes[3].text(
    0.05,
    0.5,
    "θ height function (curl of the θ connection\nfield, original coordinates) with the\n"
    "rotational added mass\n\n"
    "(a) as printed: $M_\\theta = \\rho\\,(a^2-b^2)^2$\n"
    "(b) potential flow: $M_\\theta = \\rho\\pi\\,(a^2-b^2)^2/8$\n\n"
    f"links at the fluid density;\n{regime_title(paper)}",
    va="center",
    fontsize=8.5,
)
fig.suptitle("Rotational added mass and the θ height function")
save(fig, snakemake.output)
