# Reproduction of Ferrero, Kolton & Jagla, "The yielding of amorphous solids at finite
# temperatures": one job per simulation point, then flow curves, fits and figures.
# Targets: `snakemake --cores 2` (every figure), or one figure by its file,
# e.g. `snakemake --cores 2 results/figures/fig06_1pla1.pdf`; `snakemake --cores 2 accuracy`
# runs the accuracy study of the config's `study` entry.


from snakemake.utils import min_version

min_version("9.0")


# The default config, unless one is given with --configfile (which would otherwise be
# merged into this one, scenes and figures included); --config key=value overrides single
# keys of whichever is in force.
if not workflow.overwrite_configfiles:

    configfile: f"{workflow.basedir}/config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/analysis.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/aggregate.smk"
include: "workflow/rules/fit.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/study.smk"
include: "workflow/rules/sizes.smk"


rule all:
    default_target: True
    input:
        all_figures(),
        layout.summary(RESULTS, "md"),
        layout.summary(RESULTS, "parquet"),
        rules.exponents.output,


# Short targets: `snakemake --cores 2 fig06` for results/figures/fig06_1pla1.pdf (and its .png
# and numbers), `summary` (a rule) for the summary; `snakemake --list-target-rules` lists them.
for _fig in config["figures"]:

    rule:
        name:
            _fig.split("_")[0]
        input:
            layout.figure_files(RESULTS, _fig),
        localrule: True
