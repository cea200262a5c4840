# Each figure from its cached tables: restyling a plot reruns no simulation.


report: "../report/workflow.rst"


rule figure:
    input:
        figure_files,
    output:
        pdf=layout.figure(RESULTS, "{fig}", "pdf"),
        png=report(
            layout.figure(RESULTS, "{fig}", "png"),
            caption="../report/figure.rst",
            category="Figures",
            labels=figure_labels,
        ),
        numbers=layout.figure(RESULTS, "{fig}", "parquet"),
    log:
        layout.log(RESULTS, "figure", "{fig}"),
    conda:
        "../envs/yielding.yaml"
    params:
        spec=lambda w: json.dumps(figure_spec(w.fig)),
        caption=figure_caption,
    shell:
        "python -m yielding figure {wildcards.fig} {input} --spec {params.spec:q} --out {output.pdf} 2> {log}"


# The forest plot of the summary's exponents against the theory's (target `exponents`).
rule exponents:
    input:
        layout.summary(RESULTS, "parquet"),
    output:
        pdf=layout.figure(RESULTS, "exponents", "pdf"),
        png=report(
            layout.figure(RESULTS, "exponents", "png"),
            caption="../report/exponents.rst",
            category="Summary",
        ),
        numbers=layout.figure(RESULTS, "exponents", "parquet"),
    log:
        layout.log(RESULTS, "figure", "exponents"),
    conda:
        "../envs/yielding.yaml"
    shell:
        "python -m yielding exponents {input} --out {output.pdf} 2> {log}"
