# Helpers of the analysis rules (fits, figures, summary): which settings a scene's fits take
# from the figure that shows them (its kind's record, yielding.figure_kinds, says which fits it
# draws), the report's captions, and what the summary gathers.


def analysis_figure(kind, scene):
    """The figure of this kind that shows the scene (for a study variant, its scene)."""
    scene = STUDY[scene]["base"] if scene in STUDY else scene
    for spec in config["figures"].values():
        if spec["kind"] == kind and scene in spec["scenes"]:
            return spec
    raise WorkflowError(
        f"no {kind} figure shows scene {scene!r}, so its fit has no settings"
    )


def figure_settings(spec):
    """A figure's own settings: its config entry but for kind, scenes and its texts."""
    return {
        k: v
        for k, v in spec.items()
        if k not in ("kind", "scenes", "caption", "claim", "cause")
    }


def figure_labels(wildcards, input, output):
    """The report's labels of a figure, read when the report is made: what the paper claims,
    what the run measured (the fits among its inputs that its kind reports).
    """
    from yielding.report import measured

    spec = figure_spec(wildcards.fig)
    return {
        "figure": wildcards.fig,
        "paper": spec.get("claim", ""),
        "measured": measured(spec["kind"], list(input)),
    }


def collapse_sigma_c_input(wildcards):
    """The scene's T = 0 fit where its collapse fit holds sigma_c there (sigma_c: T0), else none."""
    spec = analysis_figure("collapse_quality", wildcards.scene)
    if spec.get("sigma_c", "free") == "T0":
        return layout.fit(RESULTS, wildcards.scene, "T0")
    return []


def fit_settings(wildcards):
    return json.dumps(
        figure_settings(analysis_figure("collapse_quality", wildcards.scene))
    )


def theory_args(wildcards, prefix=""):
    """--psi=... --inv-alpha=... from the scene's theory entry ('' if it has none)."""
    theory = WITH_STUDY["scenes"][wildcards.scene].get("theory")
    if theory is None:
        return ""
    return (
        f"--{prefix}psi={theory['psi']!r} --{prefix}inv-alpha={theory['inv_alpha']!r}"
    )


def js_levels(wildcards):
    levels = ycfg.grid_values(analysis_figure("js_form", wildcards.scene)["gdot"])
    return ",".join(repr(g) for g in levels)


def figure_files(wildcards):
    """The tables a figure draws, in the order its kind reads them."""
    spec = figure_spec(wildcards.fig)
    return ykinds.KINDS[spec["kind"]].inputs(
        RESULTS, wildcards.fig, spec, config["scenes"]
    )


def flow_collapse_t0_input(wildcards):
    """The T = 0 fit a flow_collapse figure's fit takes sigma_c from (sigma_c: fit), else none."""
    if figure_spec(wildcards.fig).get("sigma_c", "fit") == "fit":
        return layout.fit(RESULTS, wildcards.scene, "T0")
    return []


# What each kind of figure shows: the schema's description of `kind`, one "kind: what" per clause.
KINDS = dict(
    part.strip().split(": ", 1)
    for part in ycfg.load_schema()["$defs"]["figure"]["properties"]["kind"][
        "description"
    ].split(";")
)


def figure_caption(wildcards):
    """The report's caption: the figure's own, what its kind shows, its scenes and settings."""
    spec = figure_spec(wildcards.fig)
    scenes = [
        f"``{name}`` ({config['scenes'][name]['model']}, "
        f"{json.dumps(config['scenes'][name]['params'])}, T = {config['scenes'][name]['temperatures']})"
        for name in spec["scenes"]
    ]
    return (
        f"{spec.get('caption', wildcards.fig)}\n\n"
        f"Kind ``{spec['kind']}``: {KINDS[spec['kind']]}. Scenes: {'; '.join(scenes)}. "
        f"Settings: ``{json.dumps(figure_settings(spec))}``."
    )


def summary_fits(wildcards):
    """The T = 0 fits of the scenes with a theory entry and of their disorder samples, and
    every analysis figure's fits."""
    t0 = [
        layout.fit(RESULTS, scene, "T0")
        for scene, spec in config["scenes"].items()
        if "theory" in spec and 0 in spec["temperatures"]
    ]
    shown = [
        layout.fit(RESULTS, scene, name)
        for spec in config["figures"].values()
        for scene in spec["scenes"]
        for name in ykinds.KINDS[spec["kind"]].fits
    ]
    return list(dict.fromkeys(t0 + ysamples.sample_files(config, RESULTS) + shown))


def paper_figures():
    """{figure: {scenes, caption, claim, cause}} of the figures the summary judges: those of the
    judged kinds (not the free collapse fits', which are this workflow's, not the paper's).
    """
    keys = ("scenes", "caption", "claim", "cause")
    return {
        name: {k: spec[k] for k in keys if k in spec}
        for name, spec in config["figures"].items()
        if ykinds.KINDS[spec["kind"]].judged
    }


def theories():
    return {
        s: spec["theory"] for s, spec in config["scenes"].items() if "theory" in spec
    }


# The accuracy study's inputs and outputs (workflow/rules/study.smk).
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
            "flow": layout.flowcurve(RESULTS, row["name"]),
            "t0": layout.fit(RESULTS, row["name"], "T0"),
            "collapse": layout.fit(RESULTS, row["name"], "collapse"),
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
    figures = [
        layout.study(RESULTS, f"{base}.{ext}")
        for base in config["study"]
        for ext in ("pdf", "png", "parquet")
    ]
    return [
        layout.study(RESULTS, "accuracy.parquet"),
        layout.study(RESULTS, "accuracy.md"),
        *figures,
    ]


# The finite-size study (workflow/rules/sizes.smk).

SIZE_FAMILIES = yfinite.families(config)
SIZE_FILES = (
    "sizes.parquet",
    "extrapolation.parquet",
    "sizes.md",
    "sizes.pdf",
    "sizes.png",
)


def size_members():
    """Each family's scenes with their L, T = 0 fit and, where the scene has a collapse fit
    (T > 0 and a collapse_quality figure for it or its study's scene), that fit."""
    out = []
    for family, members in SIZE_FAMILIES.items():
        for scene, L in members:
            spec = WITH_STUDY["scenes"][scene]
            base = STUDY[scene]["base"] if scene in STUDY else scene
            shown = any(
                f["kind"] == "collapse_quality" and base in f["scenes"]
                for f in config["figures"].values()
            )
            fits = {"t0": layout.fit(RESULTS, scene, "T0")}
            if shown and any(T > 0 for T in spec["temperatures"]):
                fits["collapse"] = layout.fit(RESULTS, scene, "collapse")
            theory = WITH_STUDY["scenes"][base].get("theory", {})
            out.append(
                {"family": family, "scene": scene, "L": L, "theory": theory} | fits
            )
    return out


def size_spec(wildcards):
    omega = config.get("finite_size", {}).get("omega", 1.0)
    return json.dumps({"omega": omega, "members": size_members()})


def size_outputs():
    if not SIZE_FAMILIES:
        raise WorkflowError(
            "the config has no finite-size families (a study of L, or finite_size.families):"
            " the sizes target needs them (config/sizes.yaml has them)"
        )
    return [layout.finite_size(RESULTS, name) for name in SIZE_FILES]
