rule optimize_coordinates:
    input:
        # the derivation is cached by the codegen step; every model step then loads it
        lambda w: f"results/codegen/swimgeom_{case_regime(w)}.c",
    output:
        "results/{case}/optimized_coordinates.npz",
    log:
        "logs/model/optimize_{case}.log",
    benchmark:
        "logs/benchmarks/model/optimize_{case}.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    params:
        regime=case_regime,
        flags=case_flags,
        points=config["grid"]["optimization_points"],
        half_width=config["grid"]["half_width"],
    shell:
        "swimgeom optimize {params.regime} {params.flags} --points {params.points}"
        " --half-width {params.half_width} --out {output} > {log} 2>&1"


rule fields:
    input:
        "results/{case}/optimized_coordinates.npz",
    output:
        "results/{case}/fields.npz",
    log:
        "logs/model/fields_{case}.log",
    benchmark:
        "logs/benchmarks/model/fields_{case}.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    params:
        regime=case_regime,
        flags=case_flags,
        points=config["grid"]["evaluation_points"],
    shell:
        "swimgeom fields {params.regime} {params.flags} --coordinates {input}"
        " --points {params.points} --out {output} > {log} 2>&1"


rule swimmer_shapes:
    input:
        "results/{case}/optimized_coordinates.npz",
    output:
        "results/{case}/swimmer_shapes.json",
    log:
        "logs/model/shapes_{case}.log",
    benchmark:
        "logs/benchmarks/model/shapes_{case}.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    params:
        regime=case_regime,
        flags=case_flags,
        shapes=" ".join(f"--shape={s}" for s in config["figures"]["shapes"]),
    shell:
        "swimgeom shapes {params.regime} {params.flags} --coordinates {input}"
        " {params.shapes} --out {output} > {log} 2>&1"


rule purcell_sweep:
    input:
        "results/{case}/optimized_coordinates.npz",
    output:
        csv="results/{case}/purcell_sweep.csv",
        summary="results/{case}/summary.json",
    log:
        "logs/model/sweep_{case}.log",
    benchmark:
        "logs/benchmarks/model/sweep_{case}.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    params:
        regime=case_regime,
        flags=case_flags,
        amplitudes=config["purcell"]["amplitudes"],
        tolerance=config["purcell"]["tolerance"],
    shell:
        "swimgeom sweep {params.regime} {params.flags} --coordinates {input}"
        " --amplitudes {params.amplitudes} --tolerance {params.tolerance}"
        " --out {output.csv} --summary {output.summary} > {log} 2>&1"
