"""Figure scripts (one per figure, run by Snakemake) and their shared plotting helpers."""
