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
