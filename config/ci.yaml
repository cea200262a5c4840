# Tiny configuration for the tests: every scene kind and figure, in well under a minute.
results: results

scenes:
  pt_cuspy:
    model: pt
    params: {potential: cuspy, k0: 0.5, a: 1.0, b: 1.0, integrator: exact, dt: 0.05,
             dt_rate_exponent: 0.3333333333333333}
    temperatures: [0, 0.003, 0.01]
    gdot: {logspace: [-2, -1, 5]}
    accuracy: {rel_err: 0.02, t_max: 3.0e+4, min_eff: 20}
    seed: 1
    theory: {psi: 0.75, inv_alpha: 0.5, paper: {sigma_c: 0.5862}}
  pt_smooth:
    model: pt
    params: {potential: smooth, k0: 0.5, a: 1.0, b: 1.0, dt: 0.02}
    temperatures: [0, 0.01]
    gdot: {logspace: [-2, -1, 4]}
    accuracy: {rel_err: 0.02, t_max: 3.0e+4, min_eff: 20}
    seed: 2
    theory: {psi: 1.3333333333333333, inv_alpha: 0.6666666666666666,
              paper: {sigma_c: 0.319, master_curve: {C: 0.18, C_prime: 4.5, kappa: 0.4}}}
  pt_omega:
    model: pt
    params: {potential: omega, omega: 1.5, k0: 0.5, a: 1.0, b: 1.0, dt: 0.02}
    temperatures: [0, 0.01]
    gdot: {logspace: [-2, -1, 4]}
    accuracy: {rel_err: 0.02, t_max: 3.0e+4, min_eff: 20}
    seed: 3
    theory: {psi: 1.1, inv_alpha: 0.6, paper: {sigma_c: 0.34}}
  ham_cuspy:
    model: hamiltonian
    params: {potential: cuspy, L: 16}
    temperatures: [0, 0.002]
    sigma: [0.5, 0.55, 0.6, 0.65, 0.7, 0.8]
    accuracy: {rel_err: 0.05, abs_err: 1.0e-3, t_max: 400.0, min_eff: 10}
    seed: 5
    disorder_samples: 2
    theory: {psi: 0.75, inv_alpha: 0.5, paper: {sigma_c: 0.7142, beta: 1.5}}
  ham_smooth:
    model: hamiltonian
    params: {potential: smooth, L: 16}
    temperatures: [0, 0.005]
    sigma: [0.08, 0.1, 0.12, 0.15, 0.2, 0.25]
    accuracy: {rel_err: 0.05, abs_err: 1.0e-3, t_max: 400.0, min_eff: 10}
    seed: 8
    theory:
      psi: 1.3333333333333333
      inv_alpha: 0.6666666666666666
      paper:
        sigma_c: 0.6535
        beta: 2.0
        johnson_samwer_log: {C0: 0.44, C: 1.70, C_prime: 27.47}
        johnson_samwer_regularised: {C: 0.45, C_prime: 1.41, kappa: 0.375}
        master_curve: {C: 0.61, C_prime: 2.0, kappa: 0.5}
  epm_inst:
    model: epm
    params: {L: 16, alpha: 2.0, events: instantaneous, dt: 0.1}
    temperatures: [0, 0.01]
    gdot: [1.0e-3, 3.0e-3, 1.0e-2, 3.0e-2]
    accuracy: {rel_err: 0.002, t_max: 1.0e+6, min_eff: 20}
    seed: 3
    fit_T0: {shape: flat}
  epm_finite:
    model: epm
    params: {L: 16, alpha: 2.0, events: finite, dt: 0.05}
    temperatures: [0, 0.01]
    gdot: [1.0e-2, 3.0e-2, 0.1, 0.3]
    accuracy: {rel_err: 0.02, t_max: 2.0e+3, min_eff: 20}
    seed: 4
  pt_tau:
    model: pt
    params: {potential: cuspy, k0: 0.5, a: 0.0, b: 1.0, dt: 0.01}
    temperatures: [0]
    gdot: [1.0e-3, 0.5]
    seed: 4

# the accuracy study at this scale (`snakemake --cores 2 accuracy --configfile config/ci.yaml`)
study:
  pt_cuspy:
    knobs: {rel_err: [0.04], gdot_min: [0.015]}

figures:
  fig03_epm_instantaneous: {kind: flow_collapse, scenes: [epm_inst], psi: 0.75, inv_alpha: 0.5}
  fig04_epm_finiteduration:
    {kind: flow_collapse, scenes: [epm_finite], psi: 0.75, inv_alpha: 0.5, effective_beta: [1.0e-3, 0.1]}
  fig05_epm_alpha1p5:
    kind: flow_collapse
    scenes: [epm_inst]
    psi: 1.0
    inv_alpha: 0.6666666666666666
    extra_collapses: [{psi: 0.75, inv_alpha: 0.5, title: wrong collapse}]
  fig01_512parab: {kind: flow_collapse, scenes: [ham_cuspy], psi: 0.75, inv_alpha: 0.5, panels: [lin, log, collapse]}
  fig02_256smooth:
    kind: flow_collapse
    scenes: [ham_smooth]
    psi: 1.3333333333333333
    inv_alpha: 0.6666666666666666
    panels: [lin, log, collapse]
  fig06_1pla1: {kind: flow_collapse, scenes: [pt_cuspy], psi: 0.75, inv_alpha: 0.5}
  fig07_1pla2: {kind: flow_collapse, scenes: [pt_smooth], psi: 1.3333333333333333, inv_alpha: 0.6666666666666666}
  fig10_pt_tau: {kind: trajectory, scenes: [pt_tau], strain: 3.0, samples: 1500}
  fig11_1pla1intermedia: {kind: flow_collapse, scenes: [pt_omega], psi: 1.1, inv_alpha: 0.6}
  fig08_JS_form: {kind: js_form, scenes: [ham_smooth], gdot: [0.005, 0.01, 0.02, 0.04, 0.08]}
  fig09_log23: {kind: master_curve, scenes: [pt_smooth, ham_smooth]}
  fig12_collapse_pt_cuspy:
    {kind: collapse_quality, scenes: [pt_cuspy], grid: 9, bootstrap: 20, bootstrap_grid: 5, window_bootstrap: 10}
