# The points of a scene, gathered into its flow-curve table.


rule flowcurve:
    input:
        lambda w: scene_point_files(w.scene),
    output:
        f"{RESULTS}/flowcurves/{{scene}}.parquet",
    log:
        f"{RESULTS}/logs/flowcurve/{{scene}}.log",
    conda:
        "../envs/yielding.yaml"
    shell:
        "python -m yielding aggregate {input} --out {output} 2> {log}"


# Every scene's fitted exponents against the theory and the paper.
rule summary:
    input:
        summary_fits,
    output:
        table=f"{RESULTS}/summary.parquet",
        markdown=report(
            f"{RESULTS}/summary.md",
            caption="../report/summary.rst",
            category="Summary",
        ),
    log:
        f"{RESULTS}/logs/summary.log",
    conda:
        "../envs/yielding.yaml"
    params:
        theory=lambda w: json.dumps(theories()),
    shell:
        "python -m yielding summary {input} --theory {params.theory:q}"
        " --out {output.table} --markdown {output.markdown} 2> {log}"
