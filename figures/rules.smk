rule fig1_model:
    input:
        code=SOURCES["figures"],
        shapes="results/low_re/swimmer_shapes.json",
    output:
        report(
            "results/figures/fig1_model.png",
            caption="captions/fig1_model.rst",
            category="Figures",
        ),
        "results/figures/fig1_model.pdf",
    log:
        "logs/figures/fig1_model.log",
    benchmark:
        "logs/benchmarks/figures/fig1_model.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    script:
        "fig1_model.py"


rule fig2_connection_fields:
    input:
        code=SOURCES["figures"],
        fields=expand("results/{regime}/fields.npz", regime=REGIMES),
    output:
        report(
            "results/figures/fig2_connection_fields.png",
            caption="captions/fig2_connection_fields.rst",
            category="Figures",
        ),
        "results/figures/fig2_connection_fields.pdf",
    log:
        "logs/figures/fig2_connection_fields.log",
    benchmark:
        "logs/benchmarks/figures/fig2_connection_fields.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    script:
        "fig2_connection_fields.py"


rule fig3_theta_height:
    input:
        code=SOURCES["figures"],
        fields=expand("results/{regime}/fields.npz", regime=REGIMES),
    output:
        report(
            "results/figures/fig3_theta_height.png",
            caption="captions/fig3_theta_height.rst",
            category="Figures",
        ),
        "results/figures/fig3_theta_height.pdf",
    log:
        "logs/figures/fig3_theta_height.log",
    benchmark:
        "logs/benchmarks/figures/fig3_theta_height.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    script:
        "fig3_theta_height.py"


rule fig4_optimized_shapes:
    input:
        code=SOURCES["figures"],
        shapes=expand("results/{regime}/swimmer_shapes.json", regime=REGIMES),
    output:
        report(
            "results/figures/fig4_optimized_shapes.png",
            caption="captions/fig4_optimized_shapes.rst",
            category="Figures",
        ),
        "results/figures/fig4_optimized_shapes.pdf",
    log:
        "logs/figures/fig4_optimized_shapes.log",
    benchmark:
        "logs/benchmarks/figures/fig4_optimized_shapes.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    script:
        "fig4_optimized_shapes.py"


rule fig5_optimized_fields:
    input:
        code=SOURCES["figures"],
        fields=expand("results/{regime}/fields.npz", regime=REGIMES),
    output:
        report(
            "results/figures/fig5_optimized_fields.png",
            caption="captions/fig5_optimized_fields.rst",
            category="Figures",
        ),
        "results/figures/fig5_optimized_fields.pdf",
    log:
        "logs/figures/fig5_optimized_fields.log",
    benchmark:
        "logs/benchmarks/figures/fig5_optimized_fields.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    script:
        "fig5_optimized_fields.py"


rule fig6_purcell:
    input:
        code=SOURCES["figures"],
        fields=["results/low_re/fields.npz"],
        sweeps=expand("results/{regime}/purcell_sweep.csv", regime=REGIMES),
        summaries=expand("results/{regime}/summary.json", regime=REGIMES),
    output:
        report(
            "results/figures/fig6_purcell.png",
            caption="captions/fig6_purcell.rst",
            category="Figures",
        ),
        "results/figures/fig6_purcell.pdf",
    log:
        "logs/figures/fig6_purcell.log",
    benchmark:
        "logs/benchmarks/figures/fig6_purcell.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    params:
        squares=config["figures"]["purcell_squares"],
    script:
        "fig6_purcell.py"


rule fig9_added_mass:
    input:
        code=SOURCES["figures"],
        fields=[
            "results/high_re/fields.npz",
            "results/high_re_potential_flow/fields.npz",
        ],
    output:
        report(
            "results/figures/fig9_added_mass.png",
            caption="captions/fig9_added_mass.rst",
            category="Figures",
        ),
        "results/figures/fig9_added_mass.pdf",
    log:
        "logs/figures/fig9_added_mass.log",
    benchmark:
        "logs/benchmarks/figures/fig9_added_mass.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    script:
        "fig9_added_mass.py"


rule fig7_optimal_stroke:
    input:
        code=SOURCES["figures"],
        fields="results/low_re/fields.npz",
        strokes="results/low_re/optimal_strokes.json",
    output:
        report(
            "results/figures/fig7_optimal_stroke.png",
            caption="captions/fig7_optimal_stroke.rst",
            category="Figures",
        ),
        "results/figures/fig7_optimal_stroke.pdf",
    log:
        "logs/figures/fig7_optimal_stroke.log",
    benchmark:
        "logs/benchmarks/figures/fig7_optimal_stroke.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    script:
        "fig7_optimal_stroke.py"


rule fig8_high_re_optimal:
    input:
        code=SOURCES["figures"],
        fields="results/high_re/fields.npz",
        strokes="results/high_re/optimal_strokes.json",
    output:
        report(
            "results/figures/fig8_high_re_optimal.png",
            caption="captions/fig8_high_re_optimal.rst",
            category="Figures",
        ),
        "results/figures/fig8_high_re_optimal.pdf",
    log:
        "logs/figures/fig8_high_re_optimal.log",
    benchmark:
        "logs/benchmarks/figures/fig8_high_re_optimal.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    script:
        "fig8_high_re_optimal.py"


rule fig10_coupled_heights:
    input:
        code=SOURCES["figures"],
        fields=[
            "results/high_re_decoupled/fields.npz",
            "results/high_re_coupled/fields.npz",
        ],
    output:
        report(
            "results/figures/fig10_coupled_heights.png",
            caption="captions/fig10_coupled_heights.rst",
            category="Figures",
        ),
        "results/figures/fig10_coupled_heights.pdf",
    log:
        "logs/figures/fig10_coupled_heights.log",
    benchmark:
        "logs/benchmarks/figures/fig10_coupled_heights.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    script:
        "fig10_coupled_heights.py"


rule fig11_coupled_purcell:
    input:
        code=SOURCES["figures"],
        sweeps=expand("results/{case}/purcell_sweep.csv", case=HIGH_RE_CASES),
        summaries=expand("results/{case}/summary.json", case=HIGH_RE_CASES),
    output:
        report(
            "results/figures/fig11_coupled_purcell.png",
            caption="captions/fig11_coupled_purcell.rst",
            category="Figures",
        ),
        "results/figures/fig11_coupled_purcell.pdf",
    log:
        "logs/figures/fig11_coupled_purcell.log",
    benchmark:
        "logs/benchmarks/figures/fig11_coupled_purcell.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    script:
        "fig11_coupled_purcell.py"


rule fig12_coupled_strokes:
    input:
        code=SOURCES["figures"],
        fields=[
            "results/high_re_decoupled/fields.npz",
            "results/high_re_coupled/fields.npz",
        ],
        strokes=[
            "results/high_re_decoupled/optimal_strokes.json",
            "results/high_re_coupled/optimal_strokes.json",
        ],
    output:
        report(
            "results/figures/fig12_coupled_strokes.png",
            caption="captions/fig12_coupled_strokes.rst",
            category="Figures",
        ),
        "results/figures/fig12_coupled_strokes.pdf",
    log:
        "logs/figures/fig12_coupled_strokes.log",
    benchmark:
        "logs/benchmarks/figures/fig12_coupled_strokes.tsv"
    conda:
        "../workflow/envs/swimgeom.yaml"
    script:
        "fig12_coupled_strokes.py"
