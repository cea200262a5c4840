# The points of a scene, gathered into its flow-curve table.


rule flowcurve:
    input:
        lambda w: scene_point_files(w.scene),
    output:
        layout.flowcurve(RESULTS, "{scene}"),
    log:
        layout.log(RESULTS, "flowcurve", "{scene}"),
    conda:
        "../envs/yielding.yaml"
    shell:
        "python -m yielding aggregate {input} --out {output} 2> {log}"


# Every scene's fitted exponents against the theory and the paper.
rule summary:
    input:
        summary_fits,
    output:
        table=layout.summary(RESULTS, "parquet"),
        markdown=report(
            layout.summary(RESULTS, "md"),
            caption="../report/summary.rst",
            category="Summary",
        ),
    log:
        layout.log(RESULTS, "summary", "summary"),
    conda:
        "../envs/yielding.yaml"
    params:
        theory=lambda w: json.dumps(theories()),
        figures=lambda w: json.dumps(paper_figures()),
    shell:
        "python -m yielding summary {input} --theory {params.theory:q} --figures {params.figures:q}"
        " --out {output.table} --markdown {output.markdown} 2> {log}"
