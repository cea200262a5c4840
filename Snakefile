# Reproduction of Ferrero, Kolton & Jagla, "The yielding of amorphous solids at finite
# temperatures": one job per simulation point, then flow curves, fits and figures.
# Targets: `snakemake --cores 2` (every figure), or one figure by its file,
# e.g. `snakemake --cores 2 results/figures/fig06_1pla1.pdf`.


# The default config, unless one is given with --configfile (which would otherwise be
# merged into this one, scenes and figures included).
if not config:

    configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/analysis.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/aggregate.smk"
include: "workflow/rules/fit.smk"
include: "workflow/rules/figures.smk"


rule all:
    default_target: True
    input:
        all_figures(),
        f"{RESULTS}/summary.md",
        f"{RESULTS}/summary.parquet",
