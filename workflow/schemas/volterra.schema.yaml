$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Analytic Volterra model of the actuator (thesis sections 3.2-3.3): Taylor/Carleman expansion,
  GFRFs, harmonic spectra and the steady-state sine sweep that checks them. The operating point
  (k_st, x_peq) and Table 3.1 come from the actuator section.
type: object
additionalProperties: false
required: [k_tanh_per_m, order, gfrf, spectra, sweep, convergence]
properties:
  k_tanh_per_m:
    description: sharpness k of the tanh orifice switch (3.30) [1/m]
    type: number
    exclusiveMinimum: 0
    maximum: 1000000
  order:
    description: truncation order N of the GFRFs (Fig. 3.5) and the smallest order of the spectra (harmonics 0..N); at most 6 because the GFRF stage writes the dense Kronecker matrices A_k (5 x 5^k) and the convergence stage expands to N + 2
    type: integer
    minimum: 1
    maximum: 6
  gfrf:
    type: object
    additionalProperties: false
    required: [grid_f_max_Hz, n_grid, h3_f3_Hz, n_check_tuples]
    properties:
      grid_f_max_Hz:
        description: the H2 / H3 grids span [-grid_f_max_Hz, grid_f_max_Hz] on each axis [Hz]
        type: number
        exclusiveMinimum: 0
        maximum: 10000
      n_grid:
        description: grid points per axis of the H2 / H3 grids (size)
        type: integer
        minimum: 3
        maximum: 2001
      h3_f3_Hz:
        description: fixed third argument of the H3 slice of Fig. 3.5c [Hz]
        type: number
        minimum: -10000
        maximum: 10000
      n_check_tuples:
        description: random frequency tuples per order on which the literal Carleman formula checks the fast GFRFs (size)
        type: integer
        minimum: 0
        maximum: 20
  spectra:
    type: object
    additionalProperties: false
    required: [f_min_Hz, f_max_Hz, n_frequencies, amplitudes_mm, report_amplitude_mm,
               max_order, target_relative_error, max_tail_ratio]
    properties:
      f_min_Hz:
        description: lowest input frequency of the single tones [Hz]
        type: number
        exclusiveMinimum: 0
        maximum: 10000
      f_max_Hz:
        description: highest input frequency of the single tones [Hz]
        type: number
        exclusiveMinimum: 0
        maximum: 10000
      n_frequencies:
        description: equally spaced input frequencies on [f_min_Hz, f_max_Hz] (size)
        type: integer
        minimum: 2
        maximum: 100000
      amplitudes_mm:
        description: input amplitudes A of u = A sin(wt) [mm], Fig. 3.7
        type: array
        minItems: 1
        maxItems: 10
        items:
          type: number
          exclusiveMinimum: 0
          maximum: 10
      report_amplitude_mm:
        description: amplitude of Figs. 3.1/3.6 and of the error table [mm]
        type: number
        exclusiveMinimum: 0
        maximum: 10
      max_order:
        description: largest truncation order N of the spectra, chosen per tone by the error estimate (the Taylor expansion goes to max_order + 4, at most 24)
        type: integer
        minimum: 1
        maximum: 20
      target_relative_error:
        description: relative error target of each harmonic's a-posteriori truncation-error estimate [-]
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
      max_tail_ratio:
        description: largest accepted tail ratio max(||Y_N+1|| / ||Y_N-1||, ||Y_N+2|| / ||Y_N||) (root-sum-square over each order's harmonics) at every order used [-]
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
  sweep:
    type: object
    additionalProperties: false
    required: [orifices, min_rate_Hz, steady_tol, min_periods, max_time_s, n_harmonics]
    properties:
      orifices:
        description: orifice models simulated, smooth (3.30) and/or original (3.26)
        type: array
        minItems: 1
        maxItems: 2
        uniqueItems: true
        items:
          enum: [tanh, sharp]
      min_rate_Hz:
        description: lowest RK4 step (and sampling) rate per orifice model [Hz]
        type: object
        additionalProperties: false
        required: [tanh, sharp]
        properties:
          tanh:
            description: rate for the smooth orifice (3.30) [Hz]
            type: number
            minimum: 1000
            maximum: 10000000
          sharp:
            description: rate for the original orifice (3.26) [Hz]
            type: number
            minimum: 1000
            maximum: 10000000
      steady_tol:
        description: relative agreement of successive output periods defining the steady state
        type: number
        exclusiveMinimum: 0
        maximum: 0.01
      min_periods:
        description: fewest input periods integrated per tone
        type: integer
        minimum: 2
        maximum: 1000
      max_time_s:
        description: longest simulated time per tone [s]
        type: number
        exclusiveMinimum: 0
        maximum: 1000
      n_harmonics:
        description: highest harmonic extracted by the DFT (Fig. 3.1 shows 0..5)
        type: integer
        minimum: 1
        maximum: 20
  convergence:
    type: object
    additionalProperties: false
    required: [amplitudes_mm, frequencies_Hz, min_rate_Hz, steady_tol, max_slope_deviation]
    properties:
      amplitudes_mm:
        description: small input amplitudes of the truncation-error slopes [mm] (at least two, increasing)
        type: array
        minItems: 2
        maxItems: 20
        items:
          type: number
          exclusiveMinimum: 0
          maximum: 10
      frequencies_Hz:
        description: input frequencies of the truncation-error slopes [Hz]
        type: array
        minItems: 1
        maxItems: 100
        items:
          type: number
          exclusiveMinimum: 0
          maximum: 10000
      min_rate_Hz:
        description: lowest RK4 step rate of these (smooth-orifice) simulations [Hz]
        type: number
        minimum: 1000
        maximum: 10000000
      steady_tol:
        description: periodic steady state tolerance of these simulations
        type: number
        exclusiveMinimum: 0
        maximum: 0.01
      max_slope_deviation:
        description: largest accepted |fitted slope - predicted power| before the stage fails [-]
        type: number
        exclusiveMinimum: 0
        maximum: 1
