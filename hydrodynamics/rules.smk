rule connection_table:
    input:
        # the solver takes the links' kinematics from the generated numpy module
        derived="results/codegen/swimgeom_high_re.py",
        code=SOURCES["hydrodynamics"],
    output:
        "results/{case}/connection_table.npz",
    log:
        "logs/hydrodynamics/table_{case}.log",
    benchmark:
        "logs/benchmarks/hydrodynamics/table_{case}.tsv"
    wildcard_constraints:
        case="|".join(COUPLED),
    conda:
        "../workflow/envs/swimgeom.yaml"
    # all cores: Snakemake caps a job's threads at --cores (workflow.cores would be undefined
    # when a report is built)
    threads: 64
    params:
        flags=case_params,
        points=config["coupled"]["table_points"],
    shell:
        "swimgeom table high_re {params.flags} --points {params.points}"
        " --workers {threads} --out {output} > {log} 2>&1"
