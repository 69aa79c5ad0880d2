"""Python helpers of the Snakemake workflow (configuration checks)."""
