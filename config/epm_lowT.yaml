# The instantaneous EPM at low temperatures: both scenes of the default (epm_inst, alpha = 2,
# and epm_alpha1p5, alpha = 3/2, config/config.yaml) at the default's L = 64, seeds and rates,
# with T = 1e-4 and 3e-4 added below the default's lowest T. Towards T -> 0, the theory's
# limit, does the free collapse fit come closer to the theory (docs: Measurements, "EPM flow
# curves")? About 6 minutes on 2 cores:
#   snakemake --cores 2 --configfile config/epm_lowT.yaml
#   python benchmarks/collapse_windows.py results/epm_lowT/flowcurves/epm_*.parquet
# The temperatures the default shares give the default's own points (same seeds, bit for bit).
results: results/epm_lowT

scenes:
  epm_inst:
    model: epm
    params: {L: 64, alpha: 2.0, events: instantaneous, dt: 0.1}
    temperatures: [0, 0.0001, 0.0003, 0.001, 0.003, 0.01, 0.03]
    gdot: {logspace: [-5, -1, 9]}
    accuracy: {rel_err: 0.003, t_max: 1.0e+8}
    seed: 3
    fit_T0: {shape: flat}
    theory: {psi: 0.75, inv_alpha: 0.5, paper: {sigma_c: 0.8095}}
  epm_alpha1p5:
    model: epm
    params: {L: 64, alpha: 1.5, events: instantaneous, dt: 0.1}
    temperatures: [0, 0.0001, 0.0003, 0.001, 0.003, 0.01, 0.03]
    gdot: {logspace: [-5, -1, 9]}
    accuracy: {rel_err: 0.003, t_max: 1.0e+8}
    seed: 5
    fit_T0: {shape: flat}
    theory: {psi: 1.0, inv_alpha: 0.6666666666666666, paper: {sigma_c: 0.8095}}

figures:
  fig17_collapse_epm_inst:
    kind: collapse_quality
    scenes: [epm_inst]
    sigma_c: T0
    caption: "Free collapse fit at T down to 1e-4, EPM, instantaneous events, alpha = 2"
  fig19_collapse_epm_alpha1p5:
    kind: collapse_quality
    scenes: [epm_alpha1p5]
    sigma_c: T0
    caption: "Free collapse fit at T down to 1e-4, EPM, instantaneous events, alpha = 3/2"
