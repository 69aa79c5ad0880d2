"""A figure that says what is missing instead of faking it (until its analysis exists)."""

from swimgeom.figures.common import log_to, plt, save

log_to(snakemake)
fig, ax = plt.subplots(figsize=(6, 3))
ax.axis("off")
ax.text(0.5, 0.5, snakemake.params.message, ha="center", va="center", wrap=True)
save(fig, snakemake.output)
