# What a user with a cluster runs first, before config/paper.yaml: the points that buy the most
# fidelity per core-hour, chosen from the finite-size study (config/sizes.yaml; its tables in
# reference/, shown on the Measurements page, "Finite size").
#
# - ham_smooth at L = 512: its free collapse psi approaches the theory's as L grows, and the
#   trend enters the verdict's tolerance between the sizes run and L = 512 (the study's
#   L_within); its other exponents already lie within it. The paper ran this scene at L = 256.
# - ham_cuspy at L = 256: its psi is undecided at the sizes run (its limit lies beyond the
#   tolerance, within 2 of its errors); a larger L shrinks that error and decides it.
# Left out: the finite-event EPM, whose psi misses the theory's at every L with no trend
# towards it (finite size is not what holds it back), and the PT scenes, whose T = 0 pinning
# force is flat at every size (a single particle). Every other setting is the default's, so
# the points continue the study's sizes. Cost: `yielding estimate config/paper_first.yaml
# --results results --cores N`.
results: results/paper_first

scenes:
  ham_smooth:
    model: hamiltonian
    params: {potential: smooth, L: 512, amplitude: 1.0, dt: 0.1}
    temperatures: [0, 0.001, 0.003, 0.01]
    sigma: [0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.1, 0.11, 0.12, 0.13, 0.14, 0.15, 0.16]
    accuracy: {rel_err: 0.02, abs_err: 2.0e-5, t_max: 1.0e+4, min_eff: 200}
    fit_T0: {sigma_max: 0.15}
    seed: 2
    theory: {psi: 1.3333333333333333, inv_alpha: 0.6666666666666666, paper: {sigma_c: 0.6535, beta: 2.0}}
  ham_cuspy:
    model: hamiltonian
    params: {potential: cuspy, L: 256, amplitude: 1.0, dt: 0.1}
    temperatures: [0, 0.0001, 0.0003, 0.001, 0.003]
    sigma: [0.44, 0.46, 0.48, 0.5, 0.52, 0.54, 0.56, 0.58, 0.6, 0.62, 0.64, 0.66, 0.68]
    accuracy: {rel_err: 0.02, abs_err: 2.0e-5, t_max: 1.0e+4, min_eff: 200}
    fit_T0: {sigma_max: 0.66}
    seed: 1
    theory: {psi: 0.75, inv_alpha: 0.5, paper: {sigma_c: 0.7142, beta: 1.5}}

# The free collapse fits of both scenes (their settings as in config/config.yaml)
figures:
  fig13_collapse_ham_smooth:
    kind: collapse_quality
    scenes: [ham_smooth]
    sigma_max: 0.15
    caption: "Free collapse fit, Hamiltonian model, smooth potentials, L = 512"
  fig12_collapse_ham_cuspy:
    kind: collapse_quality
    scenes: [ham_cuspy]
    sigma_max: 0.66
    caption: "Free collapse fit, Hamiltonian model, cuspy potentials, L = 256"
