# swimgeom: derivation → generated C → optimized coordinates → fields → Purcell sweep
from snakemake.utils import min_version, validate

min_version("9.0")


configfile: "config/config.yaml"


validate(config, "config/schema.yaml")

REGIMES = ["low_re", "high_re"]


include: "workflow/common.smk"
include: "derivation/rules.smk"
include: "model/rules.smk"


rule all:
    default_target: True
    input:
        expand("results/codegen/swimgeom_{regime}.c", regime=REGIMES),
        expand("results/{regime}/fields.npz", regime=REGIMES),
        expand("results/{regime}/purcell_sweep.csv", regime=REGIMES),
