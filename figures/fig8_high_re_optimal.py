"""Fig. 8: high-Re optimal stroke and best ellipse (Kanso's family) on the x height function."""

import numpy as np

from swimgeom.figures.common import (
    height_map,
    load,
    load_json,
    log_to,
    plt,
    regime_title,
    save,
    shape_axes,
)

log_to(snakemake)
f = load(snakemake.input.fields)
opt = load_json(snakemake.input.strokes)
alpha, w = f["alpha"], float(f["alpha"][-1])
fig, ax = plt.subplots(figsize=(6, 4.8))
height_map(ax, alpha, f["curl_optimized"][..., 0], "x height, optimized (body lengths rad⁻²)")
ax.contour(alpha, alpha, f["curl_optimized"][..., 0], levels=12, colors="0.3", linewidths=0.4)
for name, color, ls, label in (
    ("efficiency", "k", "-", f"optimum, order {opt['order']}"),
    ("best_ellipse", "C1", "--", "best ellipse"),
):
    o = opt["objectives"][name]
    s = np.array(o["samples"] + o["samples"][:1])
    ax.plot(
        s[:, 0], s[:, 1], color=color, ls=ls, lw=2, label=f"{label}: d/S = {o['efficiency']:.4f}"
    )
    ax.annotate("", xy=s[8], xytext=s[0], arrowprops={"arrowstyle": "-|>", "color": color})
shape_axes(ax, w, f"Optimal strokes — {regime_title(opt)}")
ax.legend(fontsize=7, loc="lower left")
save(fig, snakemake.output)
