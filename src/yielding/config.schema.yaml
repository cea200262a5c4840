$schema: "https://json-schema.org/draft/2020-12/schema"
title: yielding pipeline configuration
description: >
  Scenes (a model, its parameters, temperatures, a driving grid, an accuracy target and a
  seed) and figures (which scenes they draw and with which exponents). Units: mu = 1
  (stress), tau = 1 (time), k_B = 1.
type: object
additionalProperties: false
required: [scenes, figures]
properties:
  results:
    type: string
    default: results
    description: folder (relative to the working directory) that receives every output
  checkpoint_seconds:
    type: number
    exclusiveMinimum: 0
    default: 300
    description: >
      wall seconds between a running point's checkpoints (results/checkpoints/, removed when
      the point is done); a killed job started again resumes from its last one
  runtime_from:
    type: string
    default: ""
    description: >
      results folder of an earlier run (e.g. of config/config.yaml): each point's scheduler
      time limit is then 3 times its wall time predicted from that run's points (yielding
      estimate); a scene that run lacks, and every scene when this is empty, gets twice its
      model's bound (estimated_seconds)
  scenes:
    description: the scenes, by name (a name is a letter, then letters, digits or _)
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
    additionalProperties: {$ref: "#/$defs/scene"}
  figures:
    description: the figures, by their target name figNN_LABEL (results/figures/figNN_LABEL.pdf)
    type: object
    propertyNames: {pattern: "^fig[0-9]{2}_[A-Za-z0-9_]+$"}
    additionalProperties: {$ref: "#/$defs/figure"}
  finite_size:
    description: >
      the finite-size study (`snakemake --cores 2 sizes`, not part of the default target): its
      families, each one model at several lattice sizes L, are the study's L variants of a scene
      with the scene itself (a family named after the scene), and those given here; each
      number (sigma_c, the T = 0 beta, psi, 1/alpha) is extrapolated to L -> infinity as
      x(L) = x_inf + c L^-omega (yielding.analysis.finite_size)
    type: object
    additionalProperties: false
    default: {}
    properties:
      omega:
        type: number
        exclusiveMinimum: 0
        default: 1.0
        description: exponent of the finite-size correction c L^-omega (1, the leading 1/L term)
      families:
        type: object
        default: {}
        description: "{FAMILY: [scene, ...]}: scenes of the config that differ in L only (T = 0 suffices)"
        additionalProperties:
          type: array
          minItems: 2
          items: {type: string}
  study:
    description: >
      the accuracy study (`snakemake --cores 2 accuracy`, not part of the default target),
      {SCENE: {knobs: {KNOB: [values]}, sigma_c: exact}}: per scene, knobs and the values each
      takes in turn, one knob at a time, the scene's own setting kept for the others; a knob is
      a model parameter, an accuracy key, or gdot_min / sigma_min (the lowest driving value; its
      points are the scene's); sigma_c, where known, is the reference of sigma_c's error. Each value
      makes a variant scene SCENE__KNOB_VALUE, run and fitted as a scene; results/study/ sets
      its sigma_c, beta and S at the theory's exponents beside its cost (yielding.study)
    type: object
    default: {}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [knobs]
      properties:
        knobs:
          type: object
          minProperties: 1
          description: >
            KNOB: [values]; a knob is a key of the scene's model parameters or of its accuracy
            (rel_err, abs_err, t_max, min_eff), or gdot_min / sigma_min (its lowest driving
            value: the grid less the values below it, points shared with the scene)
          additionalProperties:
            type: array
            minItems: 1
            items: {type: [number, string]}
        sigma_c:
          type: number
          description: >
            the scene's exact sigma_c where it is known (a test's quasi-static limit); without
            it sigma_c's error is measured from the variant with the smallest stated error

$defs:
  grid:
    description: >
      Driving values: an explicit list, or {logspace: [first_exponent, last_exponent, count]}
      for count values evenly spaced in log10.
    oneOf:
      - type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0}
      - type: object
        additionalProperties: false
        required: [logspace]
        properties:
          logspace:
            type: array
            prefixItems:
              - {type: number, minimum: -300, maximum: 300}
              - {type: number, minimum: -300, maximum: 300}
              - {type: integer, minimum: 1}
            minItems: 3
            maxItems: 3

  accuracy:
    description: >
      When a point's steady-state run stops: its relative (or absolute) error target, with at
      least min_eff effective samples, or at t_max.
    type: object
    additionalProperties: false
    default: {}
    properties:
      rel_err:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.01
        description: target relative standard error of the steady-state mean
      t_max:
        type: number
        exclusiveMinimum: 0
        default: 1.0e+6
        description: cap on simulated time (transient included); the run stops there if the target is not met
      min_eff:
        type: integer
        minimum: 10
        default: 50
        description: fewest effective (independent) samples before the target may be declared met
      abs_err:
        type: number
        minimum: 0
        default: 0.0
        description: an absolute standard error that also counts as the target met (0 switches it off)

  pt_params:
    description: Prandtl-Tomlinson particle with mechanical and thermal noise (see the docs, Models)
    type: object
    additionalProperties: false
    default: {}
    properties:
      potential:
        enum: [cuspy, smooth, omega]
        default: cuspy
        description: "-V'(x): cuspy floor(x) - x, smooth sin(2 pi x), omega [1 - cos(2 pi x)]^(omega/2) / c_omega - 1"
      omega:
        type: number
        minimum: 1
        maximum: 10
        default: 1.5
        description: exponent of the generic potential near its yield point (used by potential=omega only)
      k0:
        type: number
        exclusiveMinimum: 0
        default: 0.5
        description: spring constant between particle and driver
      a:
        type: number
        minimum: 0
        default: 1.0
        description: amplitude of the heavy-tailed mechanical noise (0 switches it off)
      b:
        type: number
        exclusiveMinimum: 0
        default: 1.0
        description: driver velocity per unit strain rate
      H:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.6666666666666666
        description: Hurst exponent of the mechanical noise
      noise_law:
        enum: [stable, eta_h]
        default: stable
        description: "the driver's jump per step: stable: the symmetric 1/H-stable law with eta_H's tail, whose sums keep their law (the dt -> 0 limit); eta_h: the paper's eta_H each step, whose results drift with dt, about as dt^(1/3)"
      eps:
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
        default: 1.0e-9
        description: "noise_law eta_h: cut-off of the heavy tail, |eta_H| <= 1/eps - 1"
      dt:
        type: number
        exclusiveMinimum: 0
        maximum: 10
        default: 0.01
        description: time step, also the interval between the driver's noise jumps
      dt_rate_exponent:
        type: number
        minimum: 0
        maximum: 1
        default: 0.0
        description: "the step at strain rate gdot is dt gdot^(-dt_rate_exponent) (integrator exact only); 1 - H keeps it a fixed fraction of the cuspy slip's delay"
      integrator:
        enum: [euler, exact]
        default: euler
        description: "euler: Euler-Maruyama; exact: exact Ornstein-Uhlenbeck steps inside each parabola (cuspy only)"
      edge_dt:
        type: number
        exclusiveMinimum: 0
        default: 0.01
        description: "integrator exact at T > 0: the Euler-Maruyama step within a few thermal lengths of a cusp"

  hamiltonian_params:
    description: 2D Hamiltonian model with disordered potentials (see the docs, Models)
    type: object
    additionalProperties: false
    default: {}
    properties:
      potential:
        enum: [cuspy, smooth]
        default: cuspy
        description: "-V'(e) in an interval of width Delta: cuspy A (e0 - e), smooth A (Delta/2pi) sin(2pi (e0 - e)/Delta)"
      disorder_seed:
        type: integer
        minimum: -1
        default: -1
        description: >
          seed of the quenched disorder (the interval widths), apart from the noise's seed; -1 (the
          default) takes the scene's seed, so every point of a scene sees one disorder sample
      L:
        type: integer
        minimum: 2
        maximum: 8192
        default: 64
        description: linear size of the periodic L x L lattice
      amplitude:
        type: number
        exclusiveMinimum: 0
        default: 1.0
        description: prefactor A of -V'
      dt:
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.1
        description: Euler-Maruyama time step (the paper's 0.1)
      kernel:
        enum: [continuum, lattice]
        default: continuum
        description: "q^2 in the Eshelby kernel: continuum q^2, or lattice 2 - 2 cos q"
      flow_sigma:
        type: number
        exclusiveMinimum: 0
        default: 1.0
        description: stress of the flowing state an independent start begins from
      flow_time:
        type: number
        minimum: 0
        default: 0.0
        description: time at flow_sigma before an independent start is measured (0 starts from e = 0)

  epm_params:
    description: 2D elasto-plastic model with Arrhenius activation (see the docs, Models)
    type: object
    additionalProperties: false
    default: {}
    properties:
      L:
        type: integer
        minimum: 2
        maximum: 8192
        default: 64
        description: linear size of the periodic L x L lattice (L = 1 has no q != 0 mode, no Eshelby kernel)
      alpha:
        type: number
        exclusiveMinimum: 0
        maximum: 10
        default: 2.0
        description: barrier exponent of the activation rate exp(-(sigmaY - sigma)^alpha / T)
      events:
        enum: [instantaneous, finite]
        default: instantaneous
        description: "plastic events: instantaneous (the whole stress released in one step) or finite (duration ~ Exp(tau_off))"
      plastic_strain:
        enum: [sigma, sigma/g0]
        default: sigma
        description: >
          the plastic strain of an instantaneous event at stress sigma_i: sigma (the paper's
          model: the relaxation dsigma_i/dt = -g0 sigma_i / tau applied for one tau in one step,
          the site keeps (1 - g0) sigma_i) or sigma/g0 (the whole stress released, the site to 0:
          not the paper's model, its sigma_c is 0.577 against the paper's 0.8095)
      tau_off:
        type: number
        exclusiveMinimum: 0
        default: 1.0
        description: mean duration of a finite event (events = finite only)
      dt:
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.05
        description: time step (fixed-step integrator; the step an avalanche advances by)
      integrator:
        enum: [auto, fixed, event]
        default: auto
        description: "auto: event-driven for instantaneous events, fixed-step otherwise"
      kappa:
        type: number
        exclusiveMinimum: 0
        default: 1.0
        description: G_0 = -kappa, the mean-stress relaxation per unit plastic strain
      kernel:
        enum: [continuum, lattice]
        default: continuum
        description: "q^2 in the Eshelby kernel: continuum q^2, or lattice 2 - 2 cos q"
      y_min:
        type: number
        exclusiveMinimum: 0
        default: 1.0
        description: smallest threshold; thresholds are y_min + y_scale Exp(1)
      y_scale:
        type: number
        minimum: 0
        default: 0.1
        description: scale of the exponential part of the thresholds

  theory:
    description: >
      The theory's exponents for the scene (beta = psi / (1/alpha)) and the paper's values
      where it gives them: the summary compares the fits with them, Figs. 8 and 9 scale with them.
    type: object
    additionalProperties: false
    required: [psi, inv_alpha]
    properties:
      psi: {type: number, exclusiveMinimum: 0, description: exponent of T in gdot / T^psi}
      inv_alpha: {type: number, exclusiveMinimum: 0, description: exponent of T in (sigma - sigma_c) / T^(1/alpha)}
      paper:
        type: object
        additionalProperties: false
        default: {}
        description: the paper's values for this scene's figures
        properties:
          sigma_c: {type: number, description: critical stress the paper quotes}
          beta: {type: number, exclusiveMinimum: 0, description: flow exponent the paper's T = 0 curve follows}
          master_curve: {$ref: "#/$defs/paper_constants"}
          johnson_samwer_log: {$ref: "#/$defs/paper_constants"}
          johnson_samwer_regularised: {$ref: "#/$defs/paper_constants"}

  paper_constants:
    description: constants of a fit the paper quotes (C0 of Eq. sigma_de_T0; C, C', kappa)
    type: object
    additionalProperties: false
    properties:
      C0: {type: number}
      C: {type: number, exclusiveMinimum: 0}
      C_prime: {type: number, exclusiveMinimum: 0}
      kappa: {type: number, exclusiveMinimum: 0}

  range:
    description: "[low, high], low < high"
    type: array
    prefixItems: [{type: number}, {type: number}]
    minItems: 2
    maxItems: 2

  scene:
    description: >
      One model at several temperatures over a grid of driving values (gdot for pt and epm,
      sigma for hamiltonian), with its parameters (params: the model's group below), accuracy,
      seed, and the theory it is compared with.
    type: object
    additionalProperties: false
    required: [model, temperatures, seed]
    properties:
      model:
        enum: [pt, hamiltonian, epm]
        description: which model the scene runs
      params:
        type: object
        default: {}
        description: the model's parameters (its group below); unset ones take their defaults
      temperatures:
        type: array
        minItems: 1
        items: {type: number, minimum: 0}
        description: temperatures of the scene; T = 0 takes the athermal path
      gdot:
        $ref: "#/$defs/grid"
        description: imposed strain rates (strain-controlled models)
      sigma:
        $ref: "#/$defs/grid"
        description: imposed stresses (stress-controlled models)
      protocol:
        enum: [chain, independent]
        description: >
          chain: at each T the points run from the largest driving value down, each starting
          from the state the previous one ended in (the paper's protocol); independent: each
          point starts afresh
      accuracy: {$ref: "#/$defs/accuracy", default: {}}
      seed:
        type: integer
        minimum: 0
        description: entropy of the scene; each point's stream is derived from it, T and the driving value
      fit_T0:
        type: object
        additionalProperties: false
        default: {}
        description: which T = 0 points the fit gdot = A (sigma - sigma_c)^beta uses
        properties:
          gdot_min: {type: number, minimum: 0, default: 0.0}
          gdot_max: {type: number, exclusiveMinimum: 0, default: 1.0e+300}
          sigma_min: {type: number, default: -1.0e+300}
          sigma_max: {type: number, default: 1.0e+300}
          shape:
            enum: [auto, flat, power_law]
            default: auto
            description: >
              auto: sigma_c and no beta when the candidates do not rise with gdot (within 2
              errors of the slope), the power law otherwise; flat: sigma_c as the low-rate
              plateau (the weighted mean of the 3 lowest-rate points, refused if they rise), for a curve known to rise
              too little for a power law (the instantaneous EPM); power_law: always the power law
      disorder_samples:
        type: integer
        minimum: 1
        default: 1
        description: >
          how many disorder samples the T = 0 fit is made on (a model with quenched disorder:
          hamiltonian). The scene's own points are sample 1; sample k = 2, ..., K reruns its
          T = 0 points with the disorder seed moved by k - 1, as the scene SCENE__disorder_k,
          and the summary sets the spread of the K fits' sigma_c and beta beside their
          statistical errors
      threads:
        type: integer
        minimum: 1
        default: 1
        description: >
          threads of each of the scene's jobs (lattice models: FFTW's threads for the FFT pair,
          Numba's for the Hamiltonian model's per-site pass, the rule's threads and the SLURM
          CPUs); a result is the same bit for bit at a given
          wisdom and thread count, and differs in rounding between counts. Threads can pay on
          large lattices with free cores only (benchmarks/bench_threads.py); 1 keeps every result as before
      theory: {$ref: "#/$defs/theory"}
    allOf:
      - if: {properties: {model: {const: pt}}}
        then:
          required: [gdot]
          properties:
            params: {$ref: "#/$defs/pt_params"}
            protocol: {enum: [independent], default: independent}
      - if: {properties: {model: {const: epm}}}
        then:
          required: [gdot]
          properties:
            params: {$ref: "#/$defs/epm_params"}
            protocol: {enum: [independent], default: independent}
      - if: {properties: {model: {const: hamiltonian}}}
        then:
          required: [sigma]
          properties:
            params: {$ref: "#/$defs/hamiltonian_params"}
            protocol: {default: chain}

  figure:
    type: object
    required: [kind, scenes]
    properties:
      kind:
        enum: [flow_collapse, trajectory, collapse_quality, js_form, master_curve]
        description: >
          flow_collapse: flow curves and the thermal-rounding collapse of one scene;
          trajectory: x(t) and w(t) of a Prandtl-Tomlinson scene at T = 0, a = 0;
          collapse_quality: the free collapse fit of one scene, its measure over (psi, 1/alpha);
          js_form: sigma against T at fixed strain rates with the Johnson-Samwer fits (Fig. 8);
          master_curve: the master curves of the scenes, a panel each, with their fits (Fig. 9)
      scenes:
        type: array
        minItems: 1
        items: {type: string}
        description: the scenes the figure draws
      caption: {type: string, description: the figure's title and the start of its report caption}
      claim: {type: string, description: "what the paper claims for this figure (the report's label 'paper')"}
      cause:
        type: string
        pattern: "^(?!.*[0-9][.][0-9])(?!.*[0-9]e-?[0-9])(?!.*[+]-)(?!.*±)[^\n]*$"
        description: >-
          why the figure is not reproduced, where a measurement shows it: one line naming that measurement, with
          no typed measured number (no decimals, no error bars); shown with a verdict other than reproduced
          (else the failing criteria are)
    allOf:
      - if: {properties: {kind: {const: flow_collapse}}}
        then:
          additionalProperties: false
          required: [psi, inv_alpha]
          properties:
            kind: {}
            caption: {}
            claim: {}
            cause: {}
            scenes: {maxItems: 1}
            psi: {type: number, exclusiveMinimum: 0, description: exponent of T in gdot / T^psi}
            inv_alpha: {type: number, exclusiveMinimum: 0, description: exponent of T in (sigma - sigma_c) / T^(1/alpha)}
            sigma_c:
              oneOf:
                - {const: fit}
                - {type: number}
              default: fit
              description: critical stress of the collapse; 'fit' takes it from the scene's T = 0 fit
            panels:
              type: array
              minItems: 1
              uniqueItems: true
              items: {enum: [lin, log, collapse]}
              default: [log, collapse]
              description: "flow curves on linear (lin) or log gdot (log) axes, and the collapse"
            extra_collapses:
              type: array
              description: more collapse panels, each with its own exponents (Fig. 5's wrong collapse)
              items:
                type: object
                additionalProperties: false
                required: [psi, inv_alpha]
                properties:
                  psi: {type: number, exclusiveMinimum: 0}
                  inv_alpha: {type: number, exclusiveMinimum: 0}
                  title: {type: string}
            effective_beta:
              $ref: "#/$defs/range"
              description: >
                [low, high] of sigma - sigma_c: an inset collapse with beta fitted to the T = 0
                points in that range, alpha kept and psi = beta / alpha (Fig. 4)
      - if: {properties: {kind: {const: trajectory}}}
        then:
          additionalProperties: false
          properties:
            kind: {}
            caption: {}
            claim: {}
            cause: {}
            scenes: {maxItems: 1}
            strain:
              type: number
              exclusiveMinimum: 0
              default: 3.0
              description: driver displacement b * gdot * t shown
            samples:
              type: integer
              minimum: 10
              default: 2000
              description: points recorded along each trajectory
      - if: {properties: {kind: {const: collapse_quality}}}
        then:
          additionalProperties: false
          properties:
            kind: {}
            caption: {}
            claim: {}
            cause: {}
            scenes: {maxItems: 1}
            T_max: {type: number, exclusiveMinimum: 0, default: 1.0e+300, description: highest temperature fitted}
            sigma_min: {type: number, default: -1.0e+300, description: smallest stress fitted}
            sigma_max: {type: number, default: 1.0e+300, description: largest stress fitted}
            gdot_min: {type: number, minimum: 0, default: 0.0, description: smallest strain rate fitted}
            gdot_max: {type: number, exclusiveMinimum: 0, default: 1.0e+300, description: largest strain rate fitted}
            min_snr:
              type: number
              minimum: 0
              default: 3.0
              description: a measured gdot enters when it exceeds this many error bars (its log is taken)
            psi_range: {$ref: "#/$defs/range", default: [0.25, 2.5], description: psi searched}
            inv_alpha_range: {$ref: "#/$defs/range", default: [0.2, 1.0], description: 1/alpha searched}
            grid: {type: integer, minimum: 3, maximum: 200, default: 25, description: nodes per axis of the landscape}
            bootstrap: {type: integer, minimum: 10, default: 200, description: bootstrap replicas}
            bootstrap_grid:
              type: integer
              minimum: 3
              maximum: 200
              default: 9
              description: nodes per axis of each replica's global search
            seed: {type: integer, minimum: 0, default: 0, description: seed of the bootstrap's random stream}
            window_bootstrap:
              type: integer
              minimum: 0
              default: 50
              description: >-
                bootstrap replicas of each window variant (the fit without the highest or lowest T, or the
                top or bottom quarter of the imposed values), whose shifts give the exponents' systematic
                error from the window; 0: none
            sigma_c:
              enum: [free, T0]
              default: free
              description: >
                free: sigma_c is fitted with the exponents; T0: it is held at the scene's T = 0
                fit (the paper's procedure, for a T = 0 curve that fixes sigma_c far better
                than the thermal points can: the instantaneous EPM)
      - if: {properties: {kind: {const: js_form}}}
        then:
          additionalProperties: false
          required: [gdot]
          properties:
            kind: {}
            caption: {}
            claim: {}
            cause: {}
            scenes: {maxItems: 1}
            gdot:
              $ref: "#/$defs/grid"
              description: strain rates at which sigma(T) is read off the flow curves
      - if: {properties: {kind: {const: master_curve}}}
        then:
          additionalProperties: false
          properties:
            kind: {}
            caption: {}
            claim: {}
            cause: {}
            scenes: {}
