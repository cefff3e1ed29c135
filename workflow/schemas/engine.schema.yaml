$schema: "https://json-schema.org/draft/2020-12/schema"
description: Engine cylinder volume system, two-zone charge mixing model and studies (thesis chapter 2).
type: object
additionalProperties: false
required: [table, speed_rpm, manifold, gas, woschni, flow, initial, theta_end_cad, output_step_cad,
           twozone, valves, solver, reference, calibration, eta_sweep, studies, sensitivity]
properties:
  table:
    description: CSV of Table 2.1 (symbol, value, unit, si_value, si_unit, ...), relative to the repo root.
    type: string
    pattern: "\\.csv$"
  speed_rpm:
    description: engine speed [rev/min], sec. 2.3.1
    type: number
    exclusiveMinimum: 0
    maximum: 20000
  manifold:
    type: object
    additionalProperties: false
    required: [p_im_Pa, T_im_K, p_em_Pa, T_em_K, T_wall_K]
    properties:
      p_im_Pa:
        description: intake manifold pressure [Pa], Table 2.1
        type: number
        minimum: 1000
        maximum: 5.0e+7
      T_im_K:
        description: intake manifold temperature [K], Table 2.1
        type: number
        minimum: 150
        maximum: 4000
      p_em_Pa:
        description: exhaust manifold pressure [Pa], Table 2.1
        type: number
        minimum: 1000
        maximum: 5.0e+7
      T_em_K:
        description: exhaust manifold temperature [K], Table 2.1
        type: number
        minimum: 150
        maximum: 4000
      T_wall_K:
        description: cylinder wall temperature [K], Table 2.1
        type: number
        minimum: 150
        maximum: 4000
  gas:
    type: object
    additionalProperties: false
    required: [R_J_per_kgK, gamma]
    properties:
      R_J_per_kgK:
        description: specific gas constant R [J/(kg K)] (chosen)
        type: number
        exclusiveMinimum: 0
        maximum: 10000
      gamma:
        description: heat-capacity ratio [-] (chosen), in (1, 5/3]
        type: number
        exclusiveMinimum: 1
        maximum: 1.6667
  woschni:
    type: object
    additionalProperties: false
    required: [alpha, velocity_coefficient, pressure_unit_Pa]
    properties:
      alpha:
        description: scale factor alpha of (2.9) [-], thesis 2.00
        type: number
        exclusiveMinimum: 0
        maximum: 100
      velocity_coefficient:
        description: characteristic velocity of (2.9) as a multiple of the mean piston speed [-] (chosen)
        type: number
        exclusiveMinimum: 0
        maximum: 100
      pressure_unit_Pa:
        description: unit of p in (2.9) [Pa] (chosen, kPa)
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e+6
  flow:
    type: object
    additionalProperties: false
    required: [Cd, linear_pressure_ratio]
    properties:
      Cd:
        description: discharge coefficient of (2.10)-(2.11) [-], thesis 0.85
        type: number
        exclusiveMinimum: 0
        maximum: 1.5
      linear_pressure_ratio:
        description: pressure ratio above which Phi of (2.12) is continued linearly to 0 [-] (chosen)
        type: number
        exclusiveMinimum: 0.5
        maximum: 1
  initial:
    type: object
    additionalProperties: false
    required: [theta_cad, p_Pa, T_K]
    properties:
      theta_cad:
        description: start of the simulation [CAD], sec. 2.4.1
        type: number
        minimum: -720
        maximum: 720
      p_Pa:
        description: cylinder pressure at the start [Pa] (chosen)
        type: number
        minimum: 1000
        maximum: 5.0e+7
      T_K:
        description: cylinder temperature at the start [K] (chosen)
        type: number
        minimum: 150
        maximum: 4000
  theta_end_cad:
    description: end of the simulated window [CAD]
    type: number
    minimum: -720
    maximum: 1440
  output_step_cad:
    description: output grid spacing [CAD] (size)
    type: number
    exclusiveMinimum: 0
    maximum: 10
  twozone:
    type: object
    additionalProperties: false
    required: [eta, eta_source, unmixed_mass_floor_rel, ev_inflow_zone]
    properties:
      eta:
        description: mixing parameter eta of (2.24) for the valve-timing studies [-], thesis 8
        type: number
        minimum: 0
        maximum: 1000
      eta_source:
        description: >
          where the valve-timing studies take eta from: fixed (engine.twozone.eta) or imaging
          (the trusted route of results/imaging/eta_calibration.h5)
        enum: [fixed, imaging]
      unmixed_mass_floor_rel:
        description: unmixed-zone mass floor relative to the initial mass [-] (chosen)
        type: number
        exclusiveMinimum: 0
        maximum: 0.01
      ev_inflow_zone:
        description: zone that exhaust back-flow joins (chosen)
        enum: [unmixed, mixed]
  valves:
    type: object
    additionalProperties: false
    required: [intake_1, intake_2, exhaust_1, exhaust_2]
    properties:
      intake_1: &valve
        type: object
        additionalProperties: false
        required: [open_cad, close_cad, max_lift_mm, ramp_cad, diameter_mm]
        properties:
          open_cad:
            description: crank angle where the lift leaves zero [CAD], 0 = TDC of the intake stroke
            type: number
            minimum: -720
            maximum: 720
          close_cad:
            description: crank angle where the lift returns to zero [CAD]
            type: number
            minimum: -720
            maximum: 720
          max_lift_mm:
            description: plateau lift [mm] (chosen; the thesis gives no lift curve)
            type: number
            exclusiveMinimum: 0
            maximum: 30
          ramp_cad:
            description: length of each raised-cosine ramp [CAD] (chosen)
            type: number
            exclusiveMinimum: 0
            maximum: 360
          diameter_mm:
            description: valve diameter D of the curtain area pi D L and the port area pi D^2/4 [mm], Table 2.1
            type: number
            exclusiveMinimum: 0
            maximum: 100
      intake_2: *valve
      exhaust_1: *valve
      exhaust_2: *valve
  solver:
    type: object
    additionalProperties: false
    required: [rtol, atol_rel, h_max_cad]
    properties:
      rtol:
        description: relative tolerance of the Dormand-Prince integrator
        type: number
        exclusiveMinimum: 0
        maximum: 0.01
      atol_rel:
        description: absolute tolerance relative to each state's natural scale
        type: number
        exclusiveMinimum: 0
        maximum: 0.01
      h_max_cad:
        description: largest integration step [CAD]
        type: number
        exclusiveMinimum: 0
        maximum: 90
  reference:
    type: object
    additionalProperties: false
    required: [Cd, alpha, rtol, atol]
    properties:
      Cd:
        description: discharge coefficient of the Cantera reference engine [-]
        type: number
        exclusiveMinimum: 0
        maximum: 1.5
      alpha:
        description: Woschni scale factor of the Cantera reference engine [-]
        type: number
        exclusiveMinimum: 0
        maximum: 100
      rtol:
        description: CVODES relative tolerance
        type: number
        exclusiveMinimum: 0
        maximum: 0.01
      atol:
        description: CVODES absolute tolerance
        type: number
        exclusiveMinimum: 0
        maximum: 0.01
  calibration:
    type: object
    additionalProperties: false
    required: [window_cad, other_windows_cad, initial_Cd, initial_alpha]
    properties:
      window_cad:
        description: crank-angle window [start, end] of the least-squares fit [CAD]
        type: array
        items: {type: number, minimum: -720, maximum: 1440}
        minItems: 2
        maxItems: 2
      other_windows_cad:
        description: further fit windows [[start, end], ...] [CAD], refitted to show how C_d and alpha depend on the window
        type: array
        items:
          type: array
          items: {type: number, minimum: -720, maximum: 1440}
          minItems: 2
          maxItems: 2
        maxItems: 10
      initial_Cd:
        description: initial guess of C_d
        type: number
        exclusiveMinimum: 0
        maximum: 1.5
      initial_alpha:
        description: initial guess of alpha
        type: number
        exclusiveMinimum: 0
        maximum: 100
  eta_sweep:
    type: object
    additionalProperties: false
    required: [etas]
    properties:
      etas:
        description: mixing parameters eta of (2.24) for Fig. 2.6 and the eta-calibration table
        type: array
        items: {type: number, minimum: 0, maximum: 1000}
        minItems: 2
        maxItems: 100
        uniqueItems: true
  studies:
    type: object
    additionalProperties: false
    required: [intake_timing, exhaust_timing, intake_sync]
    properties:
      intake_timing:
        description: intake valve timing shift, Fig. 2.12
        type: object
        additionalProperties: false
        required: [cases]
        properties:
          cases:
            description: cases by name (advance, nominal and retard are required)
            type: object
            required: [advance, nominal, retard]
            additionalProperties: &case
              type: object
              additionalProperties: false
              required: [valves, open_shift_cad, close_shift_cad]
              properties:
                valves:
                  description: valves whose timing is shifted in this case
                  type: array
                  items:
                    enum: [intake_1, intake_2, exhaust_1, exhaust_2]
                  maxItems: 4
                  uniqueItems: true
                open_shift_cad:
                  description: shift of their opening angle [CAD], positive = retard
                  type: number
                  minimum: -90
                  maximum: 90
                close_shift_cad:
                  description: shift of their closing angle [CAD], positive = retard
                  type: number
                  minimum: -90
                  maximum: 90
      exhaust_timing:
        description: exhaust valve timing shift, Fig. 2.13
        type: object
        additionalProperties: false
        required: [cases]
        properties:
          cases:
            description: cases by name (advance, nominal and retard are required)
            type: object
            required: [advance, nominal, retard]
            additionalProperties: *case
      intake_sync:
        description: synchronous vs asynchronous intake valves, Fig. 2.14
        type: object
        additionalProperties: false
        required: [cases]
        properties:
          cases:
            description: cases by name (synchronous and asynchronous are required)
            type: object
            required: [synchronous, asynchronous]
            additionalProperties: *case
  sensitivity:
    type: object
    additionalProperties: false
    required: [max_lift_mm_range, ramp_cad_range, n_max_lifts, n_ramps]
    properties:
      max_lift_mm_range:
        description: smallest and largest plateau lift of the sensitivity grid [mm]
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 30}
        minItems: 2
        maxItems: 2
      ramp_cad_range:
        description: shortest and longest ramp of the sensitivity grid [CAD]
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 360}
        minItems: 2
        maxItems: 2
      n_max_lifts:
        description: number of evenly spaced maximum lifts (size; one job each)
        type: integer
        minimum: 1
        maximum: 100
      n_ramps:
        description: number of evenly spaced ramp lengths (size)
        type: integer
        minimum: 1
        maximum: 100
