"""A design study's figures: each optimized quantity over the study's two varied parameters as
a heat map, the optimum along ``optimum_along`` marked for each value of the other, and the
same quantities as lines against ``optimum_along``; with a ``quantities`` output (the study's
own rule), every other quantity of the table as a heat map too. Reads the table and its
sidecar only."""

import csv
from pathlib import Path

import numpy as np

from swimgeom.figures.common import load_json, log_to, plt, save

log_to(snakemake)
meta = load_json(snakemake.input.study_meta)
with Path(snakemake.input.study_table).open() as f:
    rows = list(csv.DictReader(f))
along = meta["optimum_along"]
columns = meta["columns"]
params = [k for k, c in columns.items() if c["description"] == "parameter"]
others = [k for k in params if k != along]
LABELS = {
    "purcell_peak_dx": "Purcell peak Δx (L)",
    "efficient_stroke_d_over_s": "most efficient stroke d/S",
    "max_displacement_distance": "max-Δx stroke within the joint limit: d (L)",
}
shown = [q for q in LABELS if q in columns]


def number(v: str) -> float:
    return float(v) if v != "" else np.nan


def edges(values: list[float]) -> np.ndarray:
    """Cell edges of log-spaced samples: geometric midpoints, extended at both ends."""
    v = np.log(values)
    mid = (v[1:] + v[:-1]) / 2 if len(v) > 1 else np.array([])
    first = v[0] - (mid[0] - v[0] if len(mid) else 0.1)
    last = v[-1] + (v[-1] - mid[-1] if len(mid) else 0.1)
    return np.exp(np.concatenate([[first], mid, [last]]))


NICE = (0.1, 0.2, 0.25, 0.5, 1, 1.25, 1.5, 2, 3, 5, 10, 20, 50, 100, 200, 500, 1000)


def sample_ticks(axis, values: list[float]) -> None:
    """Ticks at the sampled values that are round numbers (all of them if fewer than two are),
    labelled plainly."""
    ticks = [v for v in values if any(abs(v - n) < 1e-9 * n for n in NICE)]
    ticks = ticks if len(ticks) >= 2 else values
    axis.set_ticks(ticks, [f"{v:g}" for v in ticks])
    axis.set_minor_locator(plt.NullLocator())


def grid_of(q: str) -> np.ndarray:
    """Column q of the table on the (other, along) grid; NaN where the table has no value."""
    grid = np.full((len(y_values), len(x_values)), np.nan)
    for r in rows:
        i = y_values.index(float(r[other])) if other else 0
        grid[i, x_values.index(float(r[along]))] = number(r[q])
    return grid


x_values = sorted({float(r[along]) for r in rows})
other = others[0] if others else None
y_values = sorted({float(r[other]) for r in rows}) if other else [0.0]
fig, axes = plt.subplots(
    2 if other else 1, len(shown), figsize=(3.6 * len(shown), 6.4 if other else 3.2), squeeze=False
)
colours = plt.cm.viridis(np.linspace(0, 0.9, len(y_values)))
for j, q in enumerate(shown):
    grid = grid_of(q)
    optima = [o for o in meta["optima"] if o["quantity"] == q]

    def best(o):
        return o["argmax"] if o["argmax"] is not None else o["sampled_argmax"]

    lines = axes[-1, j]
    for i, y in enumerate(y_values):
        label = f"{other} = {y:g}" if other else None
        lines.semilogx(x_values, grid[i], "o-", ms=3, color=colours[i], label=label)
    sample_ticks(lines.xaxis, x_values)
    for o in optima:
        i = y_values.index(float(o[other])) if other else 0
        lines.plot(best(o), o["max"], "*", ms=9, color=colours[i], mec="k", mew=0.5)
    lines.set_xlabel(f"{along} (outer / middle link length)" if along == "link_ratio" else along)
    lines.set_ylabel(LABELS[q])
    lines.axvline(1.0, color="0.6", lw=0.8, ls=":")
    if other:
        ax = axes[0, j]
        mesh = ax.pcolormesh(
            edges(x_values), edges(y_values), grid, shading="flat", cmap="viridis", rasterized=True
        )
        ax.set_xscale("log")
        ax.set_yscale("log")
        sample_ticks(ax.xaxis, x_values)
        sample_ticks(ax.yaxis, y_values)
        ax.plot(
            [best(o) for o in optima],
            [float(o[other]) for o in optima],
            "w*-",
            ms=8,
            mec="k",
            mew=0.5,
            lw=1,
        )
        ax.set_title(LABELS[q])
        ax.set_xlabel(along)
        ax.set_ylabel(other)
        fig.colorbar(mesh, ax=ax, shrink=0.9)
if other:
    handles, labels = axes[-1, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=min(6, len(labels)), fontsize=8)
name = Path(snakemake.input.study_table).parent.name
title = f"Design study “{name}” ({meta['regime'].replace('_re', ' Re')})"
fig.suptitle(f"{title}: stars mark the optimum")
outputs = snakemake.output
save(fig, outputs.figure if hasattr(outputs, "figure") else outputs)

if hasattr(outputs, "quantities"):
    rest = [q for q, c in columns.items() if c["description"] != "parameter" and q not in LABELS]
    fig, axes = plt.subplots(
        1, len(rest), figsize=(3.4 * len(rest), 3.2), squeeze=False, layout="constrained"
    )
    for ax, q in zip(axes[0], rest, strict=True):
        grid = grid_of(q)
        ys = y_values if other else [0.5, 2.0]
        mesh = ax.pcolormesh(edges(x_values), edges(ys), grid, cmap="viridis", rasterized=True)
        ax.set_xscale("log")
        ax.set_yscale("log")
        sample_ticks(ax.xaxis, x_values)
        if other:
            sample_ticks(ax.yaxis, y_values)
            ax.set_ylabel(other)
        ax.set_xlabel(along)
        unit = columns[q]["unit"]
        ax.set_title(f"{q} ({unit})" if unit != "1" else q, fontsize=8)
        fig.colorbar(mesh, ax=ax, shrink=0.9)
    fig.suptitle(f"{title}: the other quantities (blank: none, e.g. no reversal in the sweep)")
    save(fig, outputs.quantities)
