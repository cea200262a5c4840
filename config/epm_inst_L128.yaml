# The instantaneous EPM's flow curves and collapse at L = 128, beside the default's L = 64
# (docs: Measurements, "EPM flow curves"): does a larger lattice bring the collapse at the
# theory's exponents closer? About 9 minutes on 2 cores: snakemake --cores 2 --configfile config/epm_inst_L128.yaml
# The scene is the default's epm_inst (config/config.yaml) at L = 128, without T = 0.03 (its
# slowest temperature, whose stresses lie far below sigma_c).
results: results/epm_inst_L128

scenes:
  epm_inst:
    model: epm
    params: {L: 128, alpha: 2.0, events: instantaneous, dt: 0.1}
    temperatures: [0, 0.001, 0.003, 0.01]
    gdot: {logspace: [-5, -1, 9]}
    accuracy: {rel_err: 0.003, t_max: 1.0e+8}
    seed: 3
    fit_T0: {shape: flat}
    theory:
      psi: 0.75
      inv_alpha: 0.5
      paper: {sigma_c: 0.8095, beta: 1.5, master_curve: {C: 2.25, C_prime: 0.08, kappa: 1.1}}

figures:
  fig03_epm_instantaneous:
    kind: flow_collapse
    scenes: [epm_inst]
    psi: 0.75
    inv_alpha: 0.5
    caption: "Fig. 3 at L = 128: EPM, instantaneous events, alpha = 2; collapse psi = 3/4, alpha = 2"
    claim: "with sigma_c = 0.8095 from the T = 0 curve and beta = 3/2 taken as expected, a good collapse with psi = 3/4, alpha = 2"
  fig17_collapse_epm_inst:
    kind: collapse_quality
    scenes: [epm_inst]
    sigma_c: T0
    caption: "Free collapse fit at L = 128, EPM, instantaneous events, alpha = 2"
