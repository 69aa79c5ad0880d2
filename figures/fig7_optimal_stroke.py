"""Fig. 7: optimal low-Re strokes on the A⃗ˣ field and on the x height-function contours."""

import numpy as np

from swimgeom.figures.common import (
    FIELD,
    height_map,
    load,
    load_json,
    log_to,
    plt,
    quiver_field,
    regime_title,
    save,
    shape_axes,
)

log_to(snakemake)
f = load(snakemake.input.fields)
opt = load_json(snakemake.input.strokes)
alpha, w = f["alpha"], float(f["alpha"][-1])
fig, axes = plt.subplots(1, 2, figsize=(9.5, 4.6), layout="constrained")
quiver_field(axes[0], alpha, f["fields_optimized"][..., 0, :], max(1, len(alpha) // 16))
shape_axes(axes[0], w, f"(a) on {FIELD['x']} (optimized coordinates)")
height_map(axes[1], alpha, f["curl_optimized"][..., 0], "x height, optimized (body lengths rad⁻²)")
axes[1].contour(alpha, alpha, f["curl_optimized"][..., 0], levels=12, colors="0.3", linewidths=0.4)
shape_axes(axes[1], w, "(b) on the x height-function contours")
styles = {
    "efficiency": ("k", "-", "speed-optimal (max d/S)"),
    "max_displacement": ("C2", "--", f"max displacement, |α| ≤ {opt['joint_limit']:g} rad"),
}
for ax in axes:
    for name, (color, ls, label) in styles.items():
        o = opt["objectives"][name]
        s = np.array(o["samples"] + o["samples"][:1])
        ax.plot(
            s[:, 0],
            s[:, 1],
            color=color,
            ls=ls,
            lw=2,
            label=f"{label}: d/S = {o['efficiency']:.4f}"
            + (" (crossed)" if o["crossed"] else " (pinched)" if o["pinched"] else " (convex)"),
        )
        ax.annotate("", xy=s[8], xytext=s[0], arrowprops={"arrowstyle": "-|>", "color": color})
    lim = opt["joint_limit"]
    ax.plot(
        [-lim, lim, lim, -lim, -lim],
        [-lim, -lim, lim, lim, -lim],
        ":",
        color="C2",
        lw=0.8,
        label=f"joint limit |α₁|, |α₂| ≤ {lim:g} rad",
    )
fig.legend(*axes[1].get_legend_handles_labels(), loc="outside lower center", ncols=3, fontsize=8)
circle, square = opt["comparison"]["best_circle"], opt["comparison"]["best_purcell_square"]
fig.suptitle(
    f"Optimal strokes — {regime_title(opt)}; best circle d/S = {circle['efficiency']:.4f} "
    f"({circle['amplitude']:.2f} rad), best Purcell square {square['efficiency']:.4f} "
    f"({square['amplitude']:.2f} rad)"
)
save(fig, snakemake.output)
