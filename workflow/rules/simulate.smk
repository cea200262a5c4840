# One job per (scene, temperature, driving value): the steady state of one point.


# FFT plans measured once per lattice size: every job of that size plans from this wisdom, so
# that its transforms round alike in every job, rerun or resumed.
rule fftw_wisdom:
    output:
        layout.wisdom(RESULTS, "{L}"),
    log:
        layout.log(RESULTS, "fftw_wisdom", "L={L}"),
    conda:
        "../envs/yielding.yaml"
    shell:
        "python -m yielding fftw-wisdom {wildcards.L} --out {output} 2> {log}"


# The same for a scene's `threads` > 1: FFTW's wisdom plans only the thread count it was
# measured at (yielding.layout.wisdom names its file).
rule fftw_wisdom_threads:
    output:
        layout.wisdom(RESULTS, "{L}", "{threads}"),
    log:
        layout.log(RESULTS, "fftw_wisdom", "L={L}_threads={threads}"),
    wildcard_constraints:
        L=r"\d+",
        threads=r"\d+",
    conda:
        "../envs/yielding.yaml"
    threads: lambda w: int(w.threads)
    shell:
        "python -m yielding fftw-wisdom {wildcards.L} --threads {wildcards.threads} --out {output} 2> {log}"


ruleorder: fftw_wisdom_threads > fftw_wisdom


rule simulate:
    input:
        # a chained point starts from the state its predecessor ended in; FFT models' plans
        unpack(point_inputs),
    output:
        point=layout.point(RESULTS, "{scene}", "{T}", "{drive}", "{value}"),
        state=layout.state(RESULTS, "{scene}", "{T}", "{drive}", "{value}"),
    log:
        layout.log(
            RESULTS,
            "simulate",
            layout.point_stem("{scene}", "{T}", "{drive}", "{value}"),
        ),
    benchmark:
        layout.benchmark(
            RESULTS,
            "simulate",
            layout.point_stem("{scene}", "{T}", "{drive}", "{value}"),
        )
    # On a cluster a scene's points (a chain's go together) are batched, --group-components
    # of them to a job (workflow/profiles/slurm); a local run ignores groups.
    group:
        "points_{scene}"
    conda:
        "../envs/yielding.yaml"
    # the scene's FFTW threads (1 by default); SLURM's cpus_per_task follows
    threads: lambda w: WITH_STUDY["scenes"][w.scene].get("threads", 1)
    resources:
        # minutes: 3 times the wall time predicted from the run in runtime_from, or twice the
        # model's bound (yielding.cost.runtime_minutes)
        runtime=lambda w: runtimes()[layout.point_stem(w.scene, w.T, w.drive, w.value)],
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
        checkpoint=layout.checkpoint(RESULTS, "{scene}", "{T}", "{drive}", "{value}"),
        every=config["checkpoint_seconds"],
    shell:
        "python -m yielding simulate {params.model} {params.args} {params.state_in} {params.wisdom}"
        " --scene {wildcards.scene}"
        " --checkpoint {params.checkpoint} --checkpoint-every {params.every}"
        " --state-out {output.state} --out {output.point} 2> {log}"


rule trajectory:
    output:
        layout.trajectory(RESULTS, "{fig}", "{value}"),
    log:
        layout.log(RESULTS, "trajectory", "{fig}/gdot={value}"),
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
