# The finite-size study (`snakemake --cores 2 --configfile config/sizes.yaml sizes`): each
# family's scenes, one per lattice size, run and fitted as scenes; the numbers against 1/L
# and their extrapolation to L -> infinity (yielding.analysis.finite_size). Not in the
# default target.
rule finite_size:
    input:
        lambda w: [m[k] for m in size_members() for k in ("t0", "collapse") if k in m],
    output:
        sizes=layout.finite_size(RESULTS, "sizes.parquet"),
        extrapolation=layout.finite_size(RESULTS, "extrapolation.parquet"),
        markdown=layout.finite_size(RESULTS, "sizes.md"),
        figure=layout.finite_size(RESULTS, "sizes.pdf"),
        png=layout.finite_size(RESULTS, "sizes.png"),
    log:
        layout.log(RESULTS, "finite_size", "finite_size"),
    conda:
        "../envs/yielding.yaml"
    params:
        spec=size_spec,
    shell:
        "python -m yielding sizes --spec {params.spec:q} --out {output.sizes} 2> {log}"


rule sizes:
    input:
        lambda w: size_outputs(),
    localrule: True
