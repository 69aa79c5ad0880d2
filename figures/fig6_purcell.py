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
fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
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
    f"(a) clockwise Purcell squares, a = {', '.join(f'{a:g}' for a in par.squares)} rad"
    f" — {regime_title(f)}",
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
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("Purcell amplitude a (rad)")
    ax.set_ylabel("net x displacement per cycle (body lengths)")
    ax.set_title(f"({label}) {regime_title(load_json(summary))}")
    ax.legend(fontsize=7)
save(fig, snakemake.output)
