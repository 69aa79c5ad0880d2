"""Fig. 17 (beyond the paper): what makes a low-Re stroke pinched. The speed-optimal strokes
(max d/S) and the strokes of largest displacement within the joint limit of the paper's RFT
model at several drag ratios and of the decoupled and coupled spheroids, with the share of
each loop's convex hull it leaves uncovered (0: convex)."""

import numpy as np

from swimgeom.figures.common import load_json, log_to, plt, save, shape_axes

log_to(snakemake)
data = [load_json(p) for p in snakemake.input.strokes]
fig, axes = plt.subplots(1, 2, figsize=(10, 6.6), layout="constrained")


def label(p: dict) -> str:
    model = p.get("hydrodynamics", "paper")
    if model == "paper":
        return f"RFT, r = {p['drag_ratio']:g}"
    return f"{model} spheroids, a/b = {p['aspect_ratio']:g}"


colors = plt.cm.viridis(np.linspace(0, 0.9, len(data)))
# one square for both panels, a tenth of a radian beyond the widest stroke
reach = max(np.abs(np.array(o["samples"])).max() for d in data for o in d["objectives"].values())
w = np.ceil(10 * reach + 1) / 10
titles = {
    "efficiency": "(a) speed-optimal strokes (max d/S)",
    "max_displacement": "(b) largest Δx within |αᵢ| ≤ {limit:g} rad",
}
for ax, (name, title) in zip(axes, titles.items(), strict=True):
    for d, color in zip(data, colors, strict=True):
        o = d["objectives"][name]
        s = np.array(o["samples"] + o["samples"][:1])
        coupled = d["parameters"].get("hydrodynamics") == "coupled"
        ax.plot(
            s[:, 0],
            s[:, 1],
            color="k" if coupled else color,
            lw=2 if coupled else 1.3,
            label=f"{label(d['parameters'])}: {100 * o['hull_deficit']:.2f} % of hull uncovered"
            + (", crossed" if o["crossed"] else ""),
        )
    shape_axes(ax, w, title.format(limit=data[0]["joint_limit"]))
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14))
fig.suptitle(f"Low-Re optimal strokes across drag models (Fourier order {data[0]['order']})")
save(fig, snakemake.output)
