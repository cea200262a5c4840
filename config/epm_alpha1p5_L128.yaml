# The instantaneous EPM with alpha = 3/2 (Fig. 5) at L = 128, beside the default's L = 64
# (docs: Measurements, "EPM flow curves"): does a larger lattice bring the free collapse fit,
# whose 1/alpha lies 2.4 errors above 2/3 at L = 64, closer to the theory? About 15 minutes
# on 2 cores: snakemake --cores 2 --configfile config/epm_alpha1p5_L128.yaml
# The scene is the default's epm_alpha1p5 (config/config.yaml) at L = 128.
results: results/epm_alpha1p5_L128

scenes:
  epm_alpha1p5:
    model: epm
    params: {L: 128, alpha: 1.5, events: instantaneous, dt: 0.1}
    temperatures: [0, 0.001, 0.003, 0.01, 0.03]
    gdot: {logspace: [-5, -1, 9]}
    accuracy: {rel_err: 0.003, t_max: 1.0e+8}
    seed: 5
    fit_T0: {shape: flat}
    theory: {psi: 1.0, inv_alpha: 0.6666666666666666, paper: {sigma_c: 0.8095}}

figures:
  fig05_epm_alpha1p5:
    kind: flow_collapse
    scenes: [epm_alpha1p5]
    psi: 1.0
    inv_alpha: 0.6666666666666666
    extra_collapses: [{psi: 0.75, inv_alpha: 0.5, title: "wrong collapse"}]
    caption: "Fig. 5 at L = 128: EPM, instantaneous events, alpha = 3/2; collapses psi = 1, alpha = 3/2 (right), psi = 3/4, alpha = 2 (wrong)"
    claim: "psi = 1, alpha = 3/2 collapses the curves (beta = 3/2); psi = 3/4, alpha = 2 completely fails"
  fig19_collapse_epm_alpha1p5:
    kind: collapse_quality
    scenes: [epm_alpha1p5]
    sigma_c: T0
    caption: "Free collapse fit at L = 128, EPM, instantaneous events, alpha = 3/2"
