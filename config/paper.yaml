# The paper's scale, for a cluster (see docs/cluster.md, "Running on a cluster").
# PT: more temperatures, strain rates down to 1e-5 and 0.1 % (cuspy) to 0.5 % (smooth,
# omega) standard errors. Thousands of CPU hours for the smooth and omega scenes.
results: results

scenes:
  ham_cuspy:
    model: hamiltonian
    params: {potential: cuspy, L: 512, amplitude: 1.0, dt: 0.1}
    temperatures: [0, 0.00003, 0.0001, 0.0003, 0.001, 0.003, 0.01, 0.02]
    sigma: {logspace: [-0.4, -0.13, 28]}
    accuracy: {rel_err: 0.005, abs_err: 1.0e-7, t_max: 1.0e+5, min_eff: 200}
    fit_T0: {sigma_max: 0.66}
    seed: 1
    theory: {psi: 0.75, inv_alpha: 0.5, paper: {sigma_c: 0.7142, beta: 1.5}}
  ham_smooth:
    model: hamiltonian
    params: {potential: smooth, L: 256, amplitude: 1.0, dt: 0.1}
    temperatures: [0, 0.0003, 0.001, 0.003, 0.01, 0.02]
    sigma: {logspace: [-1.4, -0.8, 25]}
    accuracy: {rel_err: 0.005, abs_err: 1.0e-7, t_max: 1.0e+5, min_eff: 200}
    fit_T0: {sigma_max: 0.15}
    seed: 2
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
    params: {L: 2048, alpha: 2.0, events: instantaneous, dt: 0.1}
    temperatures: [0, 0.0003, 0.001, 0.003, 0.01, 0.03]
    gdot: {logspace: [-6, -1, 16]}
    accuracy: {rel_err: 0.001, t_max: 1.0e+9}
    seed: 3
    fit_T0: {shape: flat}  # the curve rises too little for a power law: sigma_c is its low-rate plateau
    theory:
      psi: 0.75
      inv_alpha: 0.5
      paper: {sigma_c: 0.8095, beta: 1.5, master_curve: {C: 2.25, C_prime: 0.08, kappa: 1.1}}
  epm_finite:
    model: epm
    params: {L: 2048, alpha: 2.0, events: finite, tau_off: 1.0, dt: 0.05}
    temperatures: [0, 0.0003, 0.001, 0.003, 0.01, 0.03]
    gdot: {logspace: [-4, -1, 10]}
    accuracy: {rel_err: 0.001, t_max: 1.0e+6}
    seed: 4
    theory: {psi: 0.75, inv_alpha: 0.5, paper: {beta: 1.42}}
  epm_alpha1p5:
    model: epm
    params: {L: 2048, alpha: 1.5, events: instantaneous, dt: 0.1}
    temperatures: [0, 0.0003, 0.001, 0.003, 0.01, 0.03]
    gdot: {logspace: [-6, -1, 16]}
    accuracy: {rel_err: 0.001, t_max: 1.0e+9}
    seed: 5
    fit_T0: {shape: flat}
    theory: {psi: 1.0, inv_alpha: 0.6666666666666666, paper: {sigma_c: 0.8095}}
  pt_cuspy:
    model: pt
    params: {potential: cuspy, k0: 0.5, a: 1.0, b: 1.0, integrator: exact, dt: 0.02,
             dt_rate_exponent: 0.3333333333333333}
    temperatures: [0, 0.00003, 0.0001, 0.0003, 0.001, 0.003]
    gdot: {logspace: [-6, -1, 16]}
    accuracy: {rel_err: 0.001, t_max: 1.0e+10}
    fit_T0: {gdot_max: 0.11}
    seed: 6
    theory: {psi: 0.75, inv_alpha: 0.5, paper: {sigma_c: 0.5862}}
  pt_smooth:
    model: pt
    params: {potential: smooth, k0: 0.5, a: 1.0, b: 1.0, dt: 0.05}
    temperatures: [0, 0.001, 0.003, 0.01, 0.03, 0.1]
    gdot: {logspace: [-4, 0, 13]}
    accuracy: {rel_err: 0.005, abs_err: 0.001, t_max: 1.0e+10}
    fit_T0: {gdot_max: 0.35}
    seed: 7
    theory: {psi: 1.3333333333333333, inv_alpha: 0.6666666666666666,
              paper: {sigma_c: 0.319, master_curve: {C: 0.18, C_prime: 4.5, kappa: 0.4}}}
  pt_omega:
    model: pt
    params: {potential: omega, omega: 1.5, k0: 0.5, a: 1.0, b: 1.0, dt: 0.05}
    temperatures: [0, 0.001, 0.003, 0.01, 0.03, 0.1]
    gdot: {logspace: [-4, 0, 13]}
    accuracy: {rel_err: 0.005, abs_err: 0.001, t_max: 1.0e+10}
    fit_T0: {gdot_max: 0.35}
    seed: 11
    theory: {psi: 1.1, inv_alpha: 0.6, paper: {sigma_c: 0.34}}
  pt_tau:
    model: pt
    params: {potential: cuspy, k0: 0.5, a: 0.0, b: 1.0, dt: 0.001}
    temperatures: [0]
    gdot: [1.0e-4, 0.5]
    seed: 10

figures:
  fig03_epm_instantaneous: {kind: flow_collapse, scenes: [epm_inst], psi: 0.75, inv_alpha: 0.5}
  fig04_epm_finiteduration:
    {kind: flow_collapse, scenes: [epm_finite], psi: 0.75, inv_alpha: 0.5, effective_beta: [1.0e-3, 2.0e-2]}
  fig05_epm_alpha1p5:
    kind: flow_collapse
    scenes: [epm_alpha1p5]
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
  fig10_pt_tau: {kind: trajectory, scenes: [pt_tau], strain: 3.0, samples: 3000}
  fig11_1pla1intermedia: {kind: flow_collapse, scenes: [pt_omega], psi: 1.1, inv_alpha: 0.6}
  fig08_JS_form: {kind: js_form, scenes: [ham_smooth], gdot: [0.002, 0.004, 0.008, 0.016, 0.032]}
  fig09_log23: {kind: master_curve, scenes: [pt_smooth, ham_smooth, epm_inst]}
  fig12_collapse_ham_cuspy: {kind: collapse_quality, scenes: [ham_cuspy], sigma_max: 0.66}
  fig13_collapse_ham_smooth: {kind: collapse_quality, scenes: [ham_smooth], sigma_max: 0.15}
  fig14_collapse_pt_cuspy: {kind: collapse_quality, scenes: [pt_cuspy], gdot_max: 0.11, T_max: 0.0011, sigma_c: T0}
  fig15_collapse_pt_smooth: {kind: collapse_quality, scenes: [pt_smooth], gdot_max: 0.35, T_max: 0.03}
  fig16_collapse_pt_omega: {kind: collapse_quality, scenes: [pt_omega], gdot_max: 0.35, T_max: 0.03}
  fig17_collapse_epm_inst: {kind: collapse_quality, scenes: [epm_inst], sigma_c: T0}
  fig18_collapse_epm_finite: {kind: collapse_quality, scenes: [epm_finite]}
  fig19_collapse_epm_alpha1p5: {kind: collapse_quality, scenes: [epm_alpha1p5], sigma_c: T0}
