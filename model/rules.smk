rule optimize_coordinates:
    output:
        "results/{regime}/optimized_coordinates.npz",
    log:
        "logs/model/optimize_{regime}.log",
    benchmark:
        "logs/benchmarks/model/optimize_{regime}.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    params:
        flags=lambda w: param_flags(w.regime),
        points=config["grid"]["optimization_points"],
        half_width=config["grid"]["half_width"],
    shell:
        "swimgeom optimize {wildcards.regime} {params.flags} --points {params.points}"
        " --half-width {params.half_width} --out {output} > {log} 2>&1"


rule fields:
    input:
        "results/{regime}/optimized_coordinates.npz",
    output:
        "results/{regime}/fields.npz",
    log:
        "logs/model/fields_{regime}.log",
    benchmark:
        "logs/benchmarks/model/fields_{regime}.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    params:
        flags=lambda w: param_flags(w.regime),
        points=config["grid"]["evaluation_points"],
    shell:
        "swimgeom fields {wildcards.regime} {params.flags} --coordinates {input}"
        " --points {params.points} --out {output} > {log} 2>&1"


rule purcell_sweep:
    input:
        "results/{regime}/optimized_coordinates.npz",
    output:
        csv="results/{regime}/purcell_sweep.csv",
        summary="results/{regime}/summary.json",
    log:
        "logs/model/sweep_{regime}.log",
    benchmark:
        "logs/benchmarks/model/sweep_{regime}.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    params:
        flags=lambda w: param_flags(w.regime),
        amplitudes=config["purcell"]["amplitudes"],
        tolerance=config["purcell"]["tolerance"],
    shell:
        "swimgeom sweep {wildcards.regime} {params.flags} --coordinates {input}"
        " --amplitudes {params.amplitudes} --tolerance {params.tolerance}"
        " --out {output.csv} --summary {output.summary} > {log} 2>&1"
