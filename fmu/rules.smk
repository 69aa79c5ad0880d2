rule fmu_build:
    input:
        generated=expand(
            "results/codegen/swimgeom_{regime}.{ext}", regime=REGIMES, ext=["c", "h"]
        ),
        coordinates=expand(
            "results/{case}/optimized_coordinates.npz",
            case=["low_re", "high_re", "high_re_potential_flow", "high_re_coupled"],
        ),
        table="results/high_re_coupled/connection_table.npz",
        code=SOURCES["fmu_build"] + glob.glob("fmu/src/*.[ch]"),
    output:
        fmi2="results/fmu/ThreeLinkSwimmer.fmu",
        fmi3="results/fmu/ThreeLinkSwimmer-fmi3.fmu",
    log:
        "logs/fmu/build.log",
    benchmark:
        "logs/benchmarks/fmu/build.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    shell:
        "swimgeom fmu build --codegen results/codegen --coordinates {input.coordinates}"
        " --table {input.table} --out results/fmu > {log} 2>&1"


rule fmu_check:
    input:
        fmi2="results/fmu/ThreeLinkSwimmer.fmu",
        fmi3="results/fmu/ThreeLinkSwimmer-fmi3.fmu",
        table="results/high_re_coupled/connection_table.npz",
        code=SOURCES["fmu_check"],
    output:
        "results/fmu/checks.json",
    log:
        "logs/fmu/check.log",
    benchmark:
        "logs/benchmarks/fmu/check.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    shell:
        "swimgeom fmu check {input.fmi2} {input.fmi3} --table {input.table}"
        " --out {output} > {log} 2>&1"
