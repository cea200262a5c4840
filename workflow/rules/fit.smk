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


rule fit_collapse:
    input:
        flow=f"{RESULTS}/flowcurves/{{scene}}.parquet",
        t0=collapse_sigma_c_input,
    output:
        fit=f"{RESULTS}/fits/{{scene}}/collapse.parquet",
        landscape=f"{RESULTS}/fits/{{scene}}/collapse_landscape.parquet",
    log:
        f"{RESULTS}/logs/fit_collapse/{{scene}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/fit_collapse/{{scene}}.tsv"
    conda:
        "../envs/yielding.yaml"
    params:
        settings=fit_settings,
        theory=lambda w: theory_args(w, prefix="theory-"),
        sigma_c=lambda w, input: f"--sigma-c-from {input.t0}" if input.t0 else "",
    shell:
        "python -m yielding fit-collapse {input.flow} --settings {params.settings:q} {params.theory}"
        " {params.sigma_c}"
        " --scene {wildcards.scene} --out {output.fit} --landscape {output.landscape} 2> {log}"


rule fit_master_curve:
    input:
        flow=f"{RESULTS}/flowcurves/{{scene}}.parquet",
        t0=f"{RESULTS}/fits/{{scene}}/T0.parquet",
    output:
        f"{RESULTS}/fits/{{scene}}/master_curve.parquet",
    log:
        f"{RESULTS}/logs/fit_master_curve/{{scene}}.log",
    conda:
        "../envs/yielding.yaml"
    params:
        theory=theory_args,
    shell:
        "python -m yielding fit-master-curve {input.flow} {input.t0} {params.theory}"
        " --scene {wildcards.scene} --out {output} 2> {log}"


rule fit_johnson_samwer:
    input:
        flow=f"{RESULTS}/flowcurves/{{scene}}.parquet",
        t0=f"{RESULTS}/fits/{{scene}}/T0.parquet",
    output:
        f"{RESULTS}/fits/{{scene}}/johnson_samwer.parquet",
    log:
        f"{RESULTS}/logs/fit_johnson_samwer/{{scene}}.log",
    conda:
        "../envs/yielding.yaml"
    params:
        theory=theory_args,
        levels=js_levels,
    shell:
        "python -m yielding fit-johnson-samwer {input.flow} {input.t0} {params.theory} --gdot={params.levels}"
        " --scene {wildcards.scene} --out {output} 2> {log}"
