# One job per (scene, temperature, driving value): the steady state of one point.


rule simulate:
    output:
        f"{RESULTS}/points/{{scene}}/T={{T}}/{{drive}}={{value}}.parquet",
    log:
        f"{RESULTS}/logs/simulate/{{scene}}/T={{T}}/{{drive}}={{value}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/simulate/{{scene}}/T={{T}}/{{drive}}={{value}}.tsv"
    conda:
        "../envs/yielding.yaml"
    params:
        model=lambda w: config["scenes"][w.scene]["model"],
        args=simulate_args,
    shell:
        "python -m yielding simulate {params.model} {params.args} --scene {wildcards.scene} --out {output} 2> {log}"


rule trajectory:
    output:
        f"{RESULTS}/trajectories/{{fig}}/gdot={{value}}.parquet",
    log:
        f"{RESULTS}/logs/trajectory/{{fig}}/gdot={{value}}.log",
    conda:
        "../envs/yielding.yaml"
    params:
        args=trajectory_args,
        strain=lambda w: figure_spec(w.fig)["strain"],
        samples=lambda w: figure_spec(w.fig)["samples"],
        scene=lambda w: figure_spec(w.fig)["scenes"][0],
    shell:
        "python -m yielding trajectory pt {params.args} strain={params.strain} samples={params.samples}"
        " --scene {params.scene} --out {output} 2> {log}"
