# The T = 0 fit gdot = A (sigma - sigma_c)^beta of each scene, the fits the analysis figures
# draw, and each flow_collapse figure's own (S at its exponents, its effective beta).


rule fit_t0:
    input:
        layout.flowcurve(RESULTS, "{scene}"),
    output:
        layout.fit(RESULTS, "{scene}", "T0"),
    log:
        layout.log(RESULTS, "fit_t0", "{scene}"),
    conda:
        "../envs/yielding.yaml"
    params:
        range=fit_range_args,
    shell:
        "python -m yielding fit-t0 {input} {params.range}"
        " --scene {wildcards.scene} --out {output} 2> {log}"


rule fit_collapse:
    input:
        flow=layout.flowcurve(RESULTS, "{scene}"),
        t0=collapse_sigma_c_input,
    output:
        fit=layout.fit(RESULTS, "{scene}", "collapse"),
        landscape=layout.fit(RESULTS, "{scene}", "collapse_landscape"),
    log:
        layout.log(RESULTS, "fit_collapse", "{scene}"),
    benchmark:
        layout.benchmark(RESULTS, "fit_collapse", "{scene}")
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
        flow=layout.flowcurve(RESULTS, "{scene}"),
        t0=layout.fit(RESULTS, "{scene}", "T0"),
    output:
        layout.fit(RESULTS, "{scene}", "master_curve"),
    log:
        layout.log(RESULTS, "fit_master_curve", "{scene}"),
    conda:
        "../envs/yielding.yaml"
    params:
        theory=theory_args,
    shell:
        "python -m yielding fit-master-curve {input.flow} {input.t0} {params.theory}"
        " --scene {wildcards.scene} --out {output} 2> {log}"


rule fit_johnson_samwer:
    input:
        flow=layout.flowcurve(RESULTS, "{scene}"),
        t0=layout.fit(RESULTS, "{scene}", "T0"),
    output:
        layout.fit(RESULTS, "{scene}", "johnson_samwer"),
    log:
        layout.log(RESULTS, "fit_johnson_samwer", "{scene}"),
    conda:
        "../envs/yielding.yaml"
    params:
        theory=theory_args,
        levels=js_levels,
    shell:
        "python -m yielding fit-johnson-samwer {input.flow} {input.t0} {params.theory} --gdot={params.levels}"
        " --scene {wildcards.scene} --out {output} 2> {log}"


rule fit_flow_collapse:
    input:
        flow=layout.flowcurve(RESULTS, "{scene}"),
        t0=flow_collapse_t0_input,
    output:
        layout.figure_fit(RESULTS, "{scene}", "{fig}"),
    log:
        layout.log(RESULTS, "fit_flow_collapse", "{scene}/{fig}"),
    conda:
        "../envs/yielding.yaml"
    params:
        spec=lambda w: json.dumps(figure_spec(w.fig)),
        t0=lambda w, input: f"--fit-t0 {input.t0}" if input.t0 else "",
    shell:
        "python -m yielding fit-flow-collapse {input.flow} --spec {params.spec:q} {params.t0}"
        " --scene {wildcards.scene} --out {output} 2> {log}"
