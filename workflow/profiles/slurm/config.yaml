# Workflow profile for a SLURM cluster, through snakemake-executor-plugin-slurm (README,
# "Running on a cluster"):
#
#   snakemake --workflow-profile workflow/profiles/slurm --profile YOUR_SITE_PROFILE
#
# It sets no default-resources or set-resources, so that those of your own profile
# (slurm_account, slurm_partition: your site's) pass through: a key set here would replace
# yours. Each point's runtime, mem_mb and cpus_per_task come from the simulate rule.
executor: slurm
jobs: 100
latency-wait: 60
# Batching: the simulate jobs of a scene form the group "points_{scene}", and one SLURM job
# takes this many of its points (or chains of points; a scene with fewer, all of them).
group-components:
  points_{scene}: 16
# The plugin runs a batch's points one after another, so a batch must ask for one point's
# CPUs and memory and the sum of its points' runtimes: cores is the width Snakemake packs a
# batch into, and must equal the simulate rule's threads, a scene's `threads` (1 by default;
# a job's cpus_per_task is its threads). For scenes with `threads: N`, pass --cores N (run
# such scenes in a config of their own, apart from the one-thread ones).
cores: 1
