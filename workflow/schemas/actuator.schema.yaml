$schema: "https://json-schema.org/draft/2020-12/schema"
description: Actuator physical model and operating point (thesis chapter 3).
type: object
additionalProperties: false
required: [table, inner_loop, h1]
properties:
  table:
    description: CSV of Table 3.1 (symbol, value, unit, description), relative to the repo root.
    type: string
    pattern: "\\.csv$"
  inner_loop:
    type: object
    additionalProperties: false
    required: [k_st_A_per_m, x_peq_mm]
    properties:
      k_st_A_per_m:
        description: inner-loop proportional gain k_st [A/m], Fig. 3.4
        type: number
        exclusiveMinimum: 0
        maximum: 10000
      x_peq_mm:
        description: equilibrium piston position x_peq [mm], section 3.3.1
        type: number
        exclusiveMinimum: 0
        maximum: 10
  h1:
    type: object
    additionalProperties: false
    required: [f_min_Hz, f_max_Hz, n_frequencies]
    properties:
      f_min_Hz:
        description: lowest frequency of the H1 grid [Hz]
        type: number
        exclusiveMinimum: 0
        maximum: 10000
      f_max_Hz:
        description: highest frequency of the H1 grid [Hz]
        type: number
        exclusiveMinimum: 0
        maximum: 10000
      n_frequencies:
        description: number of grid points (size)
        type: integer
        minimum: 3
        maximum: 1000000
