# The finite-size study: do sigma_c, the T = 0 beta, psi and 1/alpha approach the
# theory as L grows? `snakemake --cores 2 --configfile config/sizes.yaml sizes` runs the three
# scenes that miss the paper's collapse at four sizes each (the scene's own L and the study's
# L variants; every other setting as in config/config.yaml), then results/sizes/finite_size/
# sets each number against 1/L with its
# extrapolation x(L) = x_inf + c / L (yielding.analysis.finite_size) and the verdict's criteria
# at each L. `yielding estimate config/sizes.yaml --results results` (the scenes) and with
# --study (the L variants) predict its cost from the default run's points. The sizes are
# those that keep the estimate under 3 hours on 2 cores: the largest L of each scene is its
# costliest part (a step costs L^2 log L).
results: results/sizes

scenes:
  ham_cuspy:  # as the default's (without its disorder samples)
    model: hamiltonian
    params: {potential: cuspy, L: 96, amplitude: 1.0, dt: 0.1}
    temperatures: [0, 0.0001, 0.0003, 0.001, 0.003]
    sigma: [0.44, 0.46, 0.48, 0.5, 0.52, 0.54, 0.56, 0.58, 0.6, 0.62, 0.64, 0.66, 0.68]
    accuracy: {rel_err: 0.02, abs_err: 2.0e-5, t_max: 1.0e+4, min_eff: 200}
    fit_T0: {sigma_max: 0.66}
    seed: 1
    theory: {psi: 0.75, inv_alpha: 0.5, paper: {sigma_c: 0.7142, beta: 1.5}}
  ham_smooth:
    model: hamiltonian
    params: {potential: smooth, L: 64, amplitude: 1.0, dt: 0.1}
    temperatures: [0, 0.001, 0.003, 0.01]
    sigma: [0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.1, 0.11, 0.12, 0.13, 0.14, 0.15, 0.16]
    accuracy: {rel_err: 0.02, abs_err: 2.0e-5, t_max: 1.0e+4, min_eff: 200}
    fit_T0: {sigma_max: 0.15}
    seed: 2
    theory: {psi: 1.3333333333333333, inv_alpha: 0.6666666666666666, paper: {sigma_c: 0.6535, beta: 2.0}}
  epm_finite:
    model: epm
    params: {L: 64, alpha: 2.0, events: finite, tau_off: 1.0, dt: 0.1}
    temperatures: [0, 0.001, 0.003, 0.01, 0.03]
    gdot: {logspace: [-3, -1, 5]}
    accuracy: {rel_err: 0.003, t_max: 4.0e+4}
    seed: 4
    theory: {psi: 0.75, inv_alpha: 0.5, paper: {beta: 1.42}}

study:
  ham_cuspy:
    knobs: {L: [32, 48, 64]}
  ham_smooth:
    knobs: {L: [32, 48, 96]}
  epm_finite:
    knobs: {L: [32, 48, 96]}

finite_size:
  omega: 1.0

# The free collapse fits of the three scenes (their settings as in config/config.yaml)
figures:
  fig12_collapse_ham_cuspy:
    kind: collapse_quality
    scenes: [ham_cuspy]
    sigma_max: 0.66
    caption: "Free collapse fit, Hamiltonian model, cuspy potentials"
  fig13_collapse_ham_smooth:
    kind: collapse_quality
    scenes: [ham_smooth]
    sigma_max: 0.15
    caption: "Free collapse fit, Hamiltonian model, smooth potentials"
  fig18_collapse_epm_finite:
    kind: collapse_quality
    scenes: [epm_finite]
    caption: "Free collapse fit, EPM, finite events, alpha = 2"
