# The accuracy study (`snakemake --cores 2 accuracy`): the config's study variants, each run
# and fitted as a scene, set beside their cost (yielding.study). Not in the default target.


def study_rows():
    """Each studied scene (knob "default"), then its variants, with their flow curve and fits."""
    rows = []
    for base in config["study"]:
        rows.append({"name": base, "base": base, "knob": "default", "value": ""})
        rows += [
            {"name": name, "base": base, "knob": v["knob"], "value": str(v["value"])}
            for name, v in STUDY.items()
            if v["base"] == base
        ]
    return [
        row
        | {
            "flow": f"{RESULTS}/flowcurves/{row['name']}.parquet",
            "t0": f"{RESULTS}/fits/{row['name']}/T0.parquet",
            "collapse": f"{RESULTS}/fits/{row['name']}/collapse.parquet",
        }
        for row in rows
    ]


def study_spec(wildcards):
    return json.dumps(
        {
            "variants": study_rows(),
            "theory": {
                base: config["scenes"][base]["theory"] for base in config["study"]
            },
            "exact_sigma_c": {
                base: entry["sigma_c"]
                for base, entry in config["study"].items()
                if "sigma_c" in entry
            },
        }
    )


def study_outputs():
    if not config["study"]:
        raise WorkflowError(
            "config key study is empty: the accuracy target needs scenes to vary"
            " (config/config.yaml has one)"
        )
    return [f"{RESULTS}/study/accuracy.{ext}" for ext in ("parquet", "md")] + [
        f"{RESULTS}/study/{base}.{ext}"
        for base in config["study"]
        for ext in ("pdf", "png", "parquet")
    ]


rule study:
    input:
        lambda w: [row[k] for row in study_rows() for k in ("flow", "t0", "collapse")],
    output:
        table=f"{RESULTS}/study/accuracy.parquet",
        markdown=f"{RESULTS}/study/accuracy.md",
        figures=[
            f"{RESULTS}/study/{base}.{ext}"
            for base in config["study"]
            for ext in ("pdf", "png", "parquet")
        ],
    log:
        f"{RESULTS}/logs/study.log",
    conda:
        "../envs/yielding.yaml"
    params:
        spec=study_spec,
        paper=f"{workflow.basedir}/config/paper.yaml",
    shell:
        "python -m yielding study --spec {params.spec:q} --paper {params.paper}"
        " --out {output.table} 2> {log}"


rule accuracy:
    input:
        lambda w: study_outputs(),
    localrule: True
