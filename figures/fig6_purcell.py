"""Fig. 6: (a) Purcell squares on the x height function; (b, c) displacement vs amplitude."""

import csv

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
inp, par = snakemake.input, snakemake.params
# sized for the paper's text width, so its text prints at about the body text's size
fig, ((ax_a, ax_key), (ax_b, ax_c)) = plt.subplots(2, 2, figsize=(7.5, 6.6), layout="constrained")
fig.get_layout_engine().set(w_pad=0.1, h_pad=0.1)
axes = [ax_a, ax_b, ax_c]
f = load(inp.fields[0])
height_map(
    axes[0], f["alpha"], f["curl_optimized"][..., 0], "x height, optimized (body lengths rad⁻²)"
)
for a in par.squares:
    sq = np.array([[a, a], [a, -a], [-a, -a], [-a, a], [a, a]])
    axes[0].plot(sq[:, 0], sq[:, 1], "k-", lw=1)
    axes[0].annotate(
        "", xy=(a, 0), xytext=(a, a * 0.4), arrowprops={"arrowstyle": "-|>", "lw": 0.8}
    )
shape_axes(
    axes[0],
    float(f["alpha"][-1]),
    f"(a) clockwise Purcell squares, a = {', '.join(f'{a:g}' for a in par.squares)} rad\n"
    f"{regime_title(f)}",
)
for ax, label, path, summary in zip(axes[1:], "bc", inp.sweeps, inp.summaries, strict=True):
    with open(path) as fh:
        rows = list(csv.DictReader(fh))
    col = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    ax.plot(col["amplitude"], col["dx"], "k-", lw=2, label="true displacement Δx")
    ax.plot(
        col["amplitude"], col["bvi_x_optimized"], "C0--o", ms=3, label="BVI, optimized coordinates"
    )
    ax.plot(
        col["amplitude"],
        col["cbvi_x_original"],
        "C3:s",
        ms=3,
        label="Lie-bracket estimate, original coordinates",
    )
    ax.plot(col["amplitude"], col["bvi_x_original"], "0.6", lw=1, label="BVI, original coordinates")
    exact = load_json(summary)
    if exact["peak_amplitude"] is not None:
        ax.plot(exact["peak_amplitude"], exact["peak_dx"], "k*", ms=9, label="exact peak")
    if exact["sign_reversal_amplitude"] is not None:
        ax.plot(exact["sign_reversal_amplitude"], 0.0, "ko", mfc="w", ms=6, label="exact reversal")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("Purcell amplitude a (rad)")
    ax.set_ylabel("Δx per cycle (body lengths)")
    ax.set_title(f"({label}) {regime_title(exact)}")
ax_key.axis("off")
ax_key.legend(*axes[1].get_legend_handles_labels(), loc="center", fontsize=8.5, frameon=False)
save(fig, snakemake.output)
