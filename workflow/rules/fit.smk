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
        gdot_min=lambda w: config["scenes"][w.scene]["fit_T0"]["gdot_min"],
        gdot_max=lambda w: config["scenes"][w.scene]["fit_T0"]["gdot_max"],
    shell:
        "python -m yielding fit-t0 {input} --gdot-min {params.gdot_min} --gdot-max {params.gdot_max}"
        " --scene {wildcards.scene} --out {output} 2> {log}"
