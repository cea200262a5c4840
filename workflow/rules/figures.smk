# Each figure from its cached tables: restyling a plot reruns no simulation.


rule figure:
    input:
        figure_inputs,
    output:
        pdf=f"{RESULTS}/figures/{{fig}}.pdf",
        png=f"{RESULTS}/figures/{{fig}}.png",
        numbers=f"{RESULTS}/figures/{{fig}}.parquet",
    log:
        f"{RESULTS}/logs/figure/{{fig}}.log",
    conda:
        "../envs/yielding.yaml"
    params:
        spec=lambda w: json.dumps(figure_spec(w.fig)),
    shell:
        "python -m yielding figure {wildcards.fig} {input} --spec {params.spec:q} --out {output.pdf} 2> {log}"
