$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Experimental Wiener and Hammerstein GFRFs (thesis section 3.4): the synthetic sine-sweep
  experiment on the measurement stand-in (or the user's records), harmonic extraction, SK
  identification of the linear block and least squares of the static block.
type: object
additionalProperties: false
required: [records, seed, experiment, harmonics, fit]
properties:
  records:
    type: object
    additionalProperties: false
    required: [source, user_path]
    properties:
      source:
        description: "synthetic: the measurement stand-in; user: the records in user_path"
        enum: [synthetic, user]
      user_path:
        description: user's records (HDF5 .h5/.hdf5 or .csv, docs/artifacts.md), relative to the repo root; read only with source user
        type: string
        pattern: "\\.(h5|hdf5|csv)$"
  seed:
    description: seed of the sensor noise of the synthetic experiment
    type: integer
    minimum: 0
    maximum: 4294967295
  experiment:
    type: object
    additionalProperties: false
    required: [orifice, f_min_Hz, f_max_Hz, n_frequencies, amplitudes_mm, substeps,
               settle_min_s, settle_periods, n_record_periods, rest_record_s, piston_friction,
               spool_friction, leakage_m3_per_s_Pa, parameter_errors, sensor]
    properties:
      orifice:
        description: orifice model of the stand-in, (3.30) tanh or (3.26) sharp
        enum: [tanh, sharp]
      f_min_Hz:
        description: lowest tone frequency [Hz]
        type: number
        exclusiveMinimum: 0
        maximum: 1000
      f_max_Hz:
        description: highest tone frequency [Hz]
        type: number
        exclusiveMinimum: 0
        maximum: 1000
      n_frequencies:
        description: tones per amplitude, evenly spaced (size)
        type: integer
        minimum: 8
        maximum: 400
      amplitudes_mm:
        description: tone amplitudes A of u = A sin(2 pi f t) [mm]
        type: array
        minItems: 1
        maxItems: 6
        items:
          type: number
          exclusiveMinimum: 0
          maximum: 5
      substeps:
        description: RK4 steps per DAQ sample
        type: integer
        minimum: 1
        maximum: 16
      settle_min_s:
        description: shortest transient discarded before recording [s]
        type: number
        minimum: 0
        maximum: 5
      settle_periods:
        description: transient discarded in input periods (the longer of the two is used)
        type: number
        minimum: 0
        maximum: 50
      n_record_periods:
        description: whole periods recorded per tone (size)
        type: integer
        minimum: 2
        maximum: 50
      rest_record_s:
        description: length of the rest record that zeroes the sensor [s]
        type: number
        exclusiveMinimum: 0
        maximum: 10
      piston_friction: &friction
        type: object
        additionalProperties: false
        required: [coulomb_N, viscous_N_s_per_m, velocity_scale_m_per_s]
        properties:
          coulomb_N:
            description: Coulomb friction level F_c [N]
            type: number
            minimum: 0
            maximum: 100
          viscous_N_s_per_m:
            description: extra viscous friction b [N s/m] on top of Table 3.1's damping
            type: number
            minimum: 0
            maximum: 1000
          velocity_scale_m_per_s:
            description: tanh smoothing velocity v_c of the Coulomb term [m/s]
            type: number
            exclusiveMinimum: 0
            maximum: 10
      spool_friction: *friction
      leakage_m3_per_s_Pa:
        description: internal leakage conductance C_l across the piston [m^3/(s Pa)]
        type: number
        minimum: 0
        maximum: 1.0e-10
      parameter_errors:
        description: relative errors e of Table 3.1 entries in the stand-in, true = (1 + e) x table
        type: object
        propertyNames:
          enum: [m_p, b_p, k_p, A_c, V_co, beta, p_s, W, m_s, b_s, k_s, F_pre, k_vcm, C_d, p_r, rho]
        additionalProperties:
          type: number
          exclusiveMinimum: -1
          maximum: 1
      sensor:
        type: object
        additionalProperties: false
        required: [noise_std_um, adc_bits, range_mm, sample_rate_Hz]
        properties:
          noise_std_um:
            description: position sensor noise standard deviation [um]
            type: number
            minimum: 0
            maximum: 1000
          adc_bits:
            description: DAQ resolution [bits] (PCI-DAS1602-16, Table 3.2)
            type: integer
            minimum: 8
            maximum: 24
          range_mm:
            description: sensor span mapped onto the ADC full scale, absolute 0..range [mm]
            type: number
            exclusiveMinimum: 0
            maximum: 100
          sample_rate_Hz:
            description: real-time sample rate of the records [Hz]
            type: number
            minimum: 100
            maximum: 100000
  harmonics:
    type: object
    additionalProperties: false
    required: [n_fit_harmonics, steady_rel_tol, steady_sigma]
    properties:
      n_fit_harmonics:
        description: harmonics fitted per period (0..4 are reported)
        type: integer
        minimum: 4
        maximum: 20
      steady_rel_tol:
        description: allowed first-to-last-period change of a harmonic relative to |Y1|
        type: number
        exclusiveMinimum: 0
        maximum: 1
      steady_sigma:
        description: allowed first-to-last-period change in standard errors of one period
        type: number
        exclusiveMinimum: 0
        maximum: 100
  fit:
    type: object
    additionalProperties: false
    required: [max_degree, holdout_every, parsimony, sk_max_iter, sk_tol, polish]
    properties:
      max_degree:
        description: largest order n + m of the linear block tried
        type: integer
        minimum: 1
        maximum: 12
      holdout_every:
        description: every holdout_every-th frequency is held out for order choice and scoring
        type: integer
        minimum: 2
        maximum: 20
      parsimony:
        description: smallest order within (1 + parsimony) of the best held-out phase error is chosen
        type: number
        minimum: 0
        maximum: 1
      sk_max_iter:
        description: SK iteration limit
        type: integer
        minimum: 1
        maximum: 1000
      sk_tol:
        description: SK stopping rule, largest coefficient change relative to the largest coefficient
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e-3
      polish:
        description: refine the SK result by Gauss-Newton on the output error (3.75) before the pole/zero assignment
        type: boolean
