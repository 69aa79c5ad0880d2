"""Fig. 4: the swimmer at several shapes in original and optimized coordinates (θ = 0 each)."""

import numpy as np

from swimgeom.figures.common import load_json, log_to, plt, regime_title, save

log_to(snakemake)
fig, axes = plt.subplots(2, 2, figsize=(9, 8), layout="constrained")
for row, path in enumerate(snakemake.input.shapes):
    data = load_json(path)
    shapes = data["shapes"][1:]
    for col, frame in enumerate(("original", "optimized")):
        ax = axes[row, col]
        for i, s in enumerate(shapes):
            off = np.array([0.0, -0.45 * i])
            v = s[frame]
            for j, (p, q) in enumerate(np.array(v["links"])):
                ax.plot(
                    [p[0] + off[0], q[0] + off[0]],
                    [p[1] + off[1], q[1] + off[1]],
                    lw=3,
                    color=("0.55", "k", "0.55")[j],
                    solid_capstyle="round",
                )
            c, t = np.array(v["com"]) + off, v["mean_angle"]
            d = 0.45 * np.array([np.cos(t), np.sin(t)])
            ax.plot([c[0] - d[0], c[0] + d[0]], [c[1] - d[1], c[1] + d[1]], "--", color="C3", lw=1)
            ax.plot(*c, "o", color="C3", ms=3)
            ax.text(
                -0.62,
                off[1],
                f"α = ({s['alpha'][0]:+.2f}, {s['alpha'][1]:+.2f})".replace("-", "−"),
                fontsize=7,
                va="center",
                ha="right",
            )
        ax.set_aspect("equal")
        ax.set_xlim(-1.0, 0.6)
        ax.axis("off")
        ax.set_title(f"{frame} coordinates — {regime_title(data)}")
fig.suptitle(
    f"Swimmer at {len(shapes)} shapes with θ = 0: middle links aligned (left); "
    "mean-orientation lines (dashed, through the centre of mass) aligned in optimized "
    "coordinates (right)",
    fontsize=8,
)
save(fig, snakemake.output)
