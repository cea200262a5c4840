# Each figure from its cached tables: restyling a plot reruns no simulation.


report: "../report/workflow.rst"


rule figure:
    input:
        figure_files,
    output:
        pdf=f"{RESULTS}/figures/{{fig}}.pdf",
        png=report(
            f"{RESULTS}/figures/{{fig}}.png",
            caption="../report/figure.rst",
            category="Figures",
            labels=figure_labels,
        ),
        numbers=f"{RESULTS}/figures/{{fig}}.parquet",
    log:
        f"{RESULTS}/logs/figure/{{fig}}.log",
    conda:
        "../envs/yielding.yaml"
    params:
        spec=lambda w: json.dumps(figure_spec(w.fig)),
        caption=figure_caption,
    shell:
        "python -m yielding figure {wildcards.fig} {input} --spec {params.spec:q} --out {output.pdf} 2> {log}"
