# Default reproduction: every figure the pipeline makes, sized for a 2-core laptop.
# The paper's scale (longer runs, more temperatures, lower strain rates) is in config/paper.yaml.
# Each scene is one model, its parameters, temperatures, driving grid, accuracy and seed;
# each figure names the scene it draws and the exponents of its collapse.
results: results

scenes:
  ham_cuspy:  # Fig. 1: Hamiltonian model, cuspy (parabolic) potentials (paper: 512^2)
    model: hamiltonian
    # L = 96 from the accuracy study: beta 1.41 +- 0.01 against 1.35 +- 0.02 at L = 64 (Measurements)
    params: {potential: cuspy, L: 96, amplitude: 1.0, dt: 0.1}
    temperatures: [0, 0.0001, 0.0003, 0.001, 0.003]
    sigma: [0.44, 0.46, 0.48, 0.5, 0.52, 0.54, 0.56, 0.58, 0.6, 0.62, 0.64, 0.66, 0.68]
    accuracy: {rel_err: 0.02, abs_err: 2.0e-5, t_max: 1.0e+4, min_eff: 200}
    fit_T0: {sigma_max: 0.66}
    seed: 1
    disorder_samples: 4  # the T = 0 chain at 3 more disorder seeds: the summary's sample-to-sample spread
    # the theory's exponents (beta = psi / (1/alpha)) and the paper's values
    theory: {psi: 0.75, inv_alpha: 0.5, paper: {sigma_c: 0.7142, beta: 1.5}}
  ham_smooth:  # Fig. 2: Hamiltonian model, smooth (sinusoidal) potentials (paper: 256^2)
    model: hamiltonian
    params: {potential: smooth, L: 64, amplitude: 1.0, dt: 0.1}
    temperatures: [0, 0.001, 0.003, 0.01]
    sigma: [0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.1, 0.11, 0.12, 0.13, 0.14, 0.15, 0.16]
    accuracy: {rel_err: 0.02, abs_err: 2.0e-5, t_max: 1.0e+4, min_eff: 200}
    fit_T0: {sigma_max: 0.15}
    seed: 2
    disorder_samples: 4
    theory:
      psi: 1.3333333333333333
      inv_alpha: 0.6666666666666666
      paper:
        sigma_c: 0.6535
        beta: 2.0
        johnson_samwer_log: {C0: 0.44, C: 1.70, C_prime: 27.47}
        johnson_samwer_regularised: {C: 0.45, C_prime: 1.41, kappa: 0.375}
        master_curve: {C: 0.61, C_prime: 2.0, kappa: 0.5}
  epm_inst:  # Figs. 3 and 9(c): EPM, instantaneous events, alpha = 2 (paper: 2048^2)
    model: epm
    params: {L: 64, alpha: 2.0, events: instantaneous, dt: 0.1}
    temperatures: [0, 0.001, 0.003, 0.01, 0.03]
    gdot: {logspace: [-5, -1, 9]}
    accuracy: {rel_err: 0.003, t_max: 1.0e+8}
    seed: 3
    fit_T0: {shape: flat}  # the curve rises too little for a power law: sigma_c is its low-rate plateau
    theory:
      psi: 0.75
      inv_alpha: 0.5
      paper: {sigma_c: 0.8095, beta: 1.5, master_curve: {C: 2.25, C_prime: 0.08, kappa: 1.1}}
  epm_finite:  # Fig. 4: EPM, finite-duration events (tau_off = 1), alpha = 2
    model: epm
    # dt = 0.1 from the accuracy study: half the cost of 0.05, beta within its error (Measurements)
    params: {L: 64, alpha: 2.0, events: finite, tau_off: 1.0, dt: 0.1}
    temperatures: [0, 0.001, 0.003, 0.01, 0.03]
    gdot: {logspace: [-3, -1, 5]}
    accuracy: {rel_err: 0.003, t_max: 4.0e+4}
    seed: 4
    theory: {psi: 0.75, inv_alpha: 0.5, paper: {beta: 1.42}}
  epm_alpha1p5:  # Fig. 5: EPM, instantaneous events, alpha = 3/2
    model: epm
    params: {L: 64, alpha: 1.5, events: instantaneous, dt: 0.1}
    temperatures: [0, 0.001, 0.003, 0.01, 0.03]
    gdot: {logspace: [-5, -1, 9]}
    accuracy: {rel_err: 0.003, t_max: 1.0e+8}
    seed: 5
    fit_T0: {shape: flat}
    theory: {psi: 1.0, inv_alpha: 0.6666666666666666, paper: {sigma_c: 0.8095}}
  pt_cuspy:  # Fig. 6: PT, cuspy potential, H = 2/3
    model: pt
    params: {potential: cuspy, k0: 0.5, a: 1.0, b: 1.0, integrator: exact, dt: 0.05,
             dt_rate_exponent: 0.3333333333333333}
    temperatures: [0, 0.0001, 0.0003, 0.001, 0.003]
    gdot: {logspace: [-4, -1, 7]}
    accuracy: {rel_err: 0.003, t_max: 1.0e+10}
    fit_T0: {gdot_max: 0.11}
    seed: 6
    theory: {psi: 0.75, inv_alpha: 0.5, paper: {sigma_c: 0.5862}}
  pt_smooth:  # Fig. 7: PT, smooth potential, H = 2/3
    model: pt
    # the stable jump law (the default) makes sigma independent of dt up to 0.1 (Measurements)
    params: {potential: smooth, k0: 0.5, a: 1.0, b: 1.0, dt: 0.1}
    temperatures: [0, 0.003, 0.01, 0.03, 0.1]
    gdot: {logspace: [-3, -0.5, 6]}
    accuracy: {rel_err: 0.02, abs_err: 0.004, t_max: 1.0e+7}
    seed: 7
    theory: {psi: 1.3333333333333333, inv_alpha: 0.6666666666666666,
              paper: {sigma_c: 0.319, master_curve: {C: 0.18, C_prime: 4.5, kappa: 0.4}}}
  pt_omega:  # Fig. 11: PT, generic potential with omega = 3/2
    model: pt
    params: {potential: omega, omega: 1.5, k0: 0.5, a: 1.0, b: 1.0, dt: 0.1}
    temperatures: [0, 0.003, 0.01, 0.03, 0.1]
    gdot: {logspace: [-3, -0.5, 6]}
    accuracy: {rel_err: 0.02, abs_err: 0.004, t_max: 1.0e+7}
    seed: 11
    theory: {psi: 1.1, inv_alpha: 0.6, paper: {sigma_c: 0.34}}
  pt_tau:  # Fig. 10: T = 0, a = 0 trajectories, slow and fast drive
    model: pt
    params: {potential: cuspy, k0: 0.5, a: 0.0, b: 1.0, dt: 0.01}
    temperatures: [0]
    gdot: [1.0e-3, 0.5]
    seed: 10

# The accuracy study (`snakemake --cores 2 accuracy` after `make reproduce`, whose points it
# reuses; its cost first from `yielding estimate config/config.yaml --study`; not part of the
# default target): one knob at a time, each value a variant scene; results/study/ sets
# sigma_c, beta and S beside their cost.
study:
  pt_cuspy:
    knobs: {rel_err: [0.01, 0.006], dt: [0.02, 0.2], gdot_min: [3.16e-4, 1.0e-3]}
  ham_cuspy:
    knobs: {L: [32, 64], dt: [0.05], abs_err: [4.0e-5], sigma_min: [0.5]}
  epm_finite:
    knobs: {L: [32, 48], dt: [0.05], t_max: [2.0e+4], gdot_min: [3.16e-3]}

figures:
  fig01_512parab:
    kind: flow_collapse
    scenes: [ham_cuspy]
    psi: 0.75
    inv_alpha: 0.5
    panels: [lin, log, collapse]
    caption: "Fig. 1: Hamiltonian model, cuspy potentials, L = 96 (paper: 512); collapse psi = 3/4, alpha = 2"
    claim: "T = 0 follows gdot ~ (sigma - sigma_c)^(3/2) from sigma_c = 0.7142; the flow curves collapse with psi = 3/4, alpha = 2 up to T ~ 0.02"
  fig02_256smooth:
    kind: flow_collapse
    scenes: [ham_smooth]
    psi: 1.3333333333333333
    inv_alpha: 0.6666666666666666
    panels: [lin, log, collapse]
    caption: "Fig. 2: Hamiltonian model, smooth potentials, L = 64 (paper: 256); collapse psi = 4/3, alpha = 3/2"
    claim: "T = 0 follows gdot ~ (sigma - sigma_c)^2 from sigma_c = 0.6535; collapse with psi = 4/3, alpha = 3/2"
  fig03_epm_instantaneous:
    kind: flow_collapse
    scenes: [epm_inst]
    psi: 0.75
    inv_alpha: 0.5
    caption: "Fig. 3: EPM, instantaneous events, alpha = 2, L = 64 (paper: 2048); collapse psi = 3/4, alpha = 2"
    claim: "with sigma_c = 0.8095 from the T = 0 curve and beta = 3/2 taken as expected, a good collapse with psi = 3/4, alpha = 2"
  fig04_epm_finiteduration:
    kind: flow_collapse
    scenes: [epm_finite]
    psi: 0.75
    inv_alpha: 0.5
    effective_beta: [1.0e-3, 2.0e-2]
    caption: "Fig. 4: EPM, finite events (tau_off = 1), alpha = 2, L = 64; collapse psi = 3/4; inset: effective beta"
    claim: "the collapse with psi = 3/4 is not perfect; an effective beta = 1.42 (psi = 0.71) collapses better"
  fig05_epm_alpha1p5:
    kind: flow_collapse
    scenes: [epm_alpha1p5]
    psi: 1.0
    inv_alpha: 0.6666666666666666
    extra_collapses: [{psi: 0.75, inv_alpha: 0.5, title: "wrong collapse"}]
    caption: "Fig. 5: EPM, instantaneous events, alpha = 3/2, L = 64; collapses psi = 1, alpha = 3/2 (right), psi = 3/4, alpha = 2 (wrong)"
    claim: "psi = 1, alpha = 3/2 collapses the curves (beta = 3/2); psi = 3/4, alpha = 2 completely fails"
  fig06_1pla1:
    kind: flow_collapse
    scenes: [pt_cuspy]
    psi: 0.75
    inv_alpha: 0.5
    caption: "Fig. 6: PT, cuspy potential, H = 2/3; collapse with omega = 1: psi = 3/4, 1/alpha = 1/2"
    claim: "a very good collapse with psi = 3/4, 1/alpha = 1/2 (omega = 1, beta = 3/2)"
    cause: &pt_cause "the T = 0 pinning force sigma - b gdot is flat at these rates, so the drift, not the noise, sets the flow curve (Measurements: the PT pinning force)"
  fig07_1pla2:
    kind: flow_collapse
    scenes: [pt_smooth]
    psi: 1.3333333333333333
    inv_alpha: 0.6666666666666666
    caption: "Fig. 7: PT, smooth potential, H = 2/3; collapse with omega = 2: psi = 4/3, 1/alpha = 2/3"
    claim: "a very good collapse with psi = 4/3, 1/alpha = 2/3 (omega = 2, beta = 2)"
    cause: *pt_cause
  fig10_pt_tau:
    kind: trajectory
    scenes: [pt_tau]
    strain: 3.0
    samples: 3000
    caption: "Fig. 10: PT at T = 0, a = 0: x(t) and w(t), slow (black) and fast (red) drive"
    claim: "at gdot -> 0 the particle sticks and slips by whole periods; at finite gdot it lags and slides"
  fig11_1pla1intermedia:
    kind: flow_collapse
    scenes: [pt_omega]
    psi: 1.1
    inv_alpha: 0.6
    caption: "Fig. 11: PT, generic potential omega = 3/2, H = 2/3; collapse with psi = 11/10, 1/alpha = 3/5"
    claim: "a good collapse with psi = 11/10, 1/alpha = 3/5 (omega = 3/2)"
    cause: *pt_cause
  fig08_JS_form:
    kind: js_form
    scenes: [ham_smooth]
    gdot: [0.002, 0.004, 0.008, 0.016, 0.032]
    caption: "Fig. 8: Hamiltonian, smooth potentials: sigma(T) at fixed gdot; Johnson-Samwer fits, log and regularised forms"
    claim: "sigma(T) at fixed gdot follows the Johnson-Samwer form, better in its regularised version"
  fig09_log23:
    kind: master_curve
    scenes: [pt_smooth, ham_smooth, epm_inst]
    caption: "Fig. 9: master curves [sigma(gdot, 0) - sigma(gdot, T)] / T^(1/alpha) against gdot / T^psi, theory's exponents"
    claim: "the master curves of PT, Hamiltonian and EPM follow y = [C^-1 ln(C'/x^kappa + 1)]^(1/alpha)"
  # The free collapse fits, one figure per scene: the stress (strain-rate) window is the T = 0
  # fit's; the PT smooth and omega fits leave out T = 0.1, a third of the smooth potential's
  # zero-stress barrier (1/pi), where the flow curves keep no trace of sigma_c.
  fig12_collapse_ham_cuspy:
    kind: collapse_quality
    scenes: [ham_cuspy]
    sigma_max: 0.66
    caption: "Free collapse fit, Hamiltonian model, cuspy potentials: the measure over (psi, 1/alpha) and the collapse at the fit"
  fig13_collapse_ham_smooth:
    kind: collapse_quality
    scenes: [ham_smooth]
    sigma_max: 0.15
    caption: "Free collapse fit, Hamiltonian model, smooth potentials: the measure over (psi, 1/alpha) and the collapse at the fit"
  fig14_collapse_pt_cuspy:
    kind: collapse_quality
    scenes: [pt_cuspy]
    gdot_max: 0.11
    # T = 0.003 is left out: its slow branch nears 0.5, the floor of the tilted washboard
    # (mean force 1/2), 1.3 T^(1/2) below sigma_c, where the thermal branch leaves the scaling form
    T_max: 0.0011
    sigma_c: T0  # the paper's procedure: sigma_c (its 0.5862) from the T = 0 curve
    caption: "Free collapse fit, PT, cuspy potential: the measure over (psi, 1/alpha) and the collapse at the fit"
  fig15_collapse_pt_smooth:
    kind: collapse_quality
    scenes: [pt_smooth]
    T_max: 0.03
    caption: "Free collapse fit, PT, smooth potential: the measure over (psi, 1/alpha) and the collapse at the fit"
  fig16_collapse_pt_omega:
    kind: collapse_quality
    scenes: [pt_omega]
    T_max: 0.03
    caption: "Free collapse fit, PT, omega = 3/2: the measure over (psi, 1/alpha) and the collapse at the fit"
  fig17_collapse_epm_inst:
    kind: collapse_quality
    scenes: [epm_inst]
    sigma_c: T0  # the paper's procedure: sigma_c from the flat T = 0 curve
    caption: "Free collapse fit, EPM, instantaneous events, alpha = 2: the measure over (psi, 1/alpha) and the collapse at the fit"
  fig18_collapse_epm_finite:
    kind: collapse_quality
    scenes: [epm_finite]
    caption: "Free collapse fit, EPM, finite events, alpha = 2: the measure over (psi, 1/alpha) and the collapse at the fit"
  fig19_collapse_epm_alpha1p5:
    kind: collapse_quality
    scenes: [epm_alpha1p5]
    sigma_c: T0  # the paper's procedure: sigma_c from the flat T = 0 curve
    caption: "Free collapse fit, EPM, instantaneous events, alpha = 3/2: the measure over (psi, 1/alpha) and the collapse at the fit"
