# One job per (scene, temperature, driving value): the steady state of one point.


# FFT plans measured once per lattice size: every job of that size plans from this wisdom, so
# that its transforms round alike in every job, rerun or resumed.
rule fftw_wisdom:
    output:
        f"{RESULTS}/fftw/L={{L}}.wisdom",
    log:
        f"{RESULTS}/logs/fftw_wisdom/L={{L}}.log",
    conda:
        "../envs/yielding.yaml"
    shell:
        "python -m yielding fftw-wisdom {wildcards.L} --out {output} 2> {log}"


rule simulate:
    input:
        # a chained point starts from the state its predecessor ended in; FFT models' plans
        unpack(point_inputs),
    output:
        point=f"{RESULTS}/points/{{scene}}/T={{T}}/{{drive}}={{value}}.parquet",
        state=f"{RESULTS}/states/{{scene}}/T={{T}}/{{drive}}={{value}}.npz",
    log:
        f"{RESULTS}/logs/simulate/{{scene}}/T={{T}}/{{drive}}={{value}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/simulate/{{scene}}/T={{T}}/{{drive}}={{value}}.tsv"
    # On a cluster a scene's points (a chain's go together) are batched, --group-components
    # of them to a job (workflow/profiles/slurm); a local run ignores groups.
    group:
        "points_{scene}"
    conda:
        "../envs/yielding.yaml"
    resources:
        # minutes: 3 times the wall time predicted from the run in runtime_from, or twice the
        # model's bound (yielding.cost.runtime_minutes)
        runtime=lambda w: runtimes()[f"{w.scene}/T={w.T}/{w.drive}={w.value}"],
        mem_mb=1000,
        cpus_per_task=lambda w, threads: threads,
    params:
        model=lambda w: WITH_STUDY["scenes"][w.scene]["model"],
        args=simulate_args,
        state_in=lambda w, input: (
            f"--state-in {input.state}" if "state" in input.keys() else ""
        ),
        wisdom=lambda w, input: (
            f"--fftw-wisdom {input.wisdom}" if "wisdom" in input.keys() else ""
        ),
        # not an output: it must outlive a killed job, and the job removes it when done
        checkpoint=f"{RESULTS}/checkpoints/{{scene}}/T={{T}}/{{drive}}={{value}}.npz",
        every=config["checkpoint_seconds"],
    shell:
        "python -m yielding simulate {params.model} {params.args} {params.state_in} {params.wisdom}"
        " --scene {wildcards.scene}"
        " --checkpoint {params.checkpoint} --checkpoint-every {params.every}"
        " --state-out {output.state} --out {output.point} 2> {log}"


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
