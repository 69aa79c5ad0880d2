"""Coupled-model figure (beyond the paper), either regime: the Purcell sweep of the paper's
model (and, at high Re, its potential-flow variant), the decoupled links with joint gaps and
the coupled swimmer."""

import csv

import numpy as np

from swimgeom.figures.common import load_json, log_to, plt, save

log_to(snakemake)
inp = snakemake.input
fig, ax = plt.subplots(figsize=(7.0, 4.4), layout="constrained")


def style(regime: str, params: dict) -> tuple[str, str, str]:
    """Label, colour and line style of a case, from the parameters its summary records."""
    model, gap = params.get("hydrodynamics", "paper"), params.get("joint_gap")
    if model == "coupled":
        return f"coupled, gap {gap:g} L", "k", "-"
    if model == "decoupled":
        return f"decoupled, gap {gap:g} L", "C2", "-."
    if regime == "low_re":
        return f"paper's model (RFT, r = {params['drag_ratio']:g})", "0.55", "-"
    if params["added_mass"] == "potential_flow":
        return "paper's geometry, potential-flow M_θ", "C0", "--"
    return "paper's model (printed M_θ, no gap)", "0.55", "-"


limit = None
for path, summary_path in zip(inp.sweeps, inp.summaries, strict=True):
    summary = load_json(summary_path)
    regime = summary["regime"]
    label, color, ls = style(regime, summary["parameters"])
    with open(path) as fh:
        rows = list(csv.DictReader(fh))
    a = np.array([float(r["amplitude"]) for r in rows])
    dx = np.array([float(r["dx"]) for r in rows])
    ax.plot(a, dx, color=color, ls=ls, lw=2 if color == "k" else 1.5, label=label)
    s = summary
    if s["peak_amplitude"] is not None:
        ax.plot(s["peak_amplitude"], s["peak_dx"], "*", color=color, ms=9)
    if s["sign_reversal_amplitude"] is not None:
        ax.plot(s["sign_reversal_amplitude"], 0.0, "o", color=color, mfc="w", ms=6)
    if s.get("amplitudes_beyond_grid"):
        limit = s["grid_half_width"]
if limit is not None:
    ax.axvline(limit, color="k", lw=0.8, ls=":")
    ax.annotate(
        "links within half the gap\nof each other beyond",
        xy=(limit, 0.03),  # bottom left of the line: the sweeps pass above it there
        xycoords=("data", "axes fraction"),
        xytext=(-6, 0),
        textcoords="offset points",
        ha="right",
        va="bottom",
        fontsize=8,
    )
ax.axhline(0, color="k", lw=0.5)
ax.set_xlabel("Purcell amplitude a (rad)")
ax.set_ylabel("Δx per cycle (body lengths)")
where = "high Re" if regime == "high_re" else "low Re"
ax.set_title(f"Purcell sweep at {where}: coupling and geometry (★ exact peak, ○ exact reversal)")
ax.legend(fontsize=8, loc="lower left")
save(fig, snakemake.output)
