# The accuracy study (`snakemake --cores 2 accuracy`): the config's study variants, each run
# and fitted as a scene, set beside their cost (yielding.study). Not in the default target.


rule study:
    input:
        lambda w: [row[k] for row in study_rows() for k in ("flow", "t0", "collapse")],
    output:
        table=layout.study(RESULTS, "accuracy.parquet"),
        markdown=layout.study(RESULTS, "accuracy.md"),
        figures=[
            layout.study(RESULTS, f"{base}.{ext}")
            for base in config["study"]
            for ext in ("pdf", "png", "parquet")
        ],
    log:
        layout.log(RESULTS, "study", "study"),
    conda:
        "../envs/yielding.yaml"
    params:
        spec=study_spec,
        paper=f"{workflow.basedir}/config/paper.yaml",
    shell:
        "python -m yielding study --spec {params.spec:q} --paper {params.paper}"
        " --out {output.table} 2> {log}"


rule accuracy:
    input:
        lambda w: study_outputs(),
    localrule: True
