# Fine chains of the two Hamiltonian scenes (docs: Statistics, "Are the error bars honest?"):
# one temperature each, sigma four times as dense as the default's, so that
# benchmarks/chain_scatter.py can tell the error bars' scale from the curve's shape (the shape
# left in an order-k difference falls as the spacing^k). About 4 minutes on 2 cores:
#   snakemake --cores 2 results/ham_chains/flowcurves/ham_cuspy.parquet \
#     results/ham_chains/flowcurves/ham_smooth.parquet --configfile config/ham_chains.yaml
#   python benchmarks/chain_scatter.py results/ham_chains/flowcurves/ham_*.parquet
# The scenes are the default's (config/config.yaml) with these temperatures and sigma.
results: results/ham_chains

scenes:
  ham_cuspy:
    model: hamiltonian
    params: {potential: cuspy, L: 96, amplitude: 1.0, dt: 0.1}
    temperatures: [0.001]
    sigma: [0.52, 0.525, 0.53, 0.535, 0.54, 0.545, 0.55, 0.555, 0.56, 0.565, 0.57, 0.575, 0.58, 0.585, 0.59, 0.595, 0.6, 0.605, 0.61, 0.615, 0.62, 0.625, 0.63, 0.635, 0.64, 0.645, 0.65, 0.655, 0.66, 0.665, 0.67, 0.675, 0.68]
    accuracy: {rel_err: 0.02, abs_err: 2.0e-5, t_max: 1.0e+4, min_eff: 200}
    seed: 1
    theory: {psi: 0.75, inv_alpha: 0.5}
  ham_smooth:
    model: hamiltonian
    params: {potential: smooth, L: 64, amplitude: 1.0, dt: 0.1}
    temperatures: [0.003]
    sigma: [0.08, 0.0825, 0.085, 0.0875, 0.09, 0.0925, 0.095, 0.0975, 0.1, 0.1025, 0.105, 0.1075, 0.11, 0.1125, 0.115, 0.1175, 0.12, 0.1225, 0.125, 0.1275, 0.13, 0.1325, 0.135, 0.1375, 0.14, 0.1425, 0.145, 0.1475, 0.15, 0.1525, 0.155, 0.1575, 0.16]
    accuracy: {rel_err: 0.02, abs_err: 2.0e-5, t_max: 1.0e+4, min_eff: 200}
    seed: 2
    theory: {psi: 1.3333333333333333, inv_alpha: 0.6666666666666666}

figures: {}
