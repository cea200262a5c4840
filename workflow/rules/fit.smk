# The T = 0 fit gdot = A (sigma - sigma_c)^beta of each scene.


rule fit_t0:
    input:
        f"{RESULTS}/flowcurves/{{scene}}.parquet",
    output:
        f"{RESULTS}/fits/{{scene}}/T0.parquet",
    log:
        f"{RESULTS}/logs/fit_t0/{{scene}}.log",
    conda:
        "../envs/yielding.yaml"
    params:
        range=fit_range_args,
    shell:
        "python -m yielding fit-t0 {input} {params.range}"
        " --scene {wildcards.scene} --out {output} 2> {log}"
