$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Internal-model tracking control of the actuator (thesis chapter 4): references (4.28), designs
  (low/high-order internal models, robust repetitive control, LMI-scheduled time-varying internal
  models), closed-loop runs, spectra and error GFRFs. The plant comes from the actuator section.
type: object
additionalProperties: false
required: [design_model, orifice, sample_rate_Hz, plant_substeps, reference, stabilizer,
           high_order_N, order_sweep_n_max, scheduling, repetitive, analysis, spectra, error_gfrf]
properties:
  design_model:
    description: linear model the controllers are designed on (analytic linearization or identified c1 G(s))
    enum: [analytic, identified]
  orifice:
    description: orifice of the simulation plant, smooth (3.30) or sharp (3.26)
    enum: [tanh, sharp]
  sample_rate_Hz:
    description: controller sample rate [Hz]; the plant's RK4 runs at an integer multiple of it
    type: number
    minimum: 1000
    maximum: 100000
  plant_substeps:
    type: object
    additionalProperties: false
    required: [tanh, sharp]
    properties:
      tanh: {description: "RK4 steps per control sample, smooth orifice", type: integer, minimum: 1, maximum: 32}
      sharp: {description: "RK4 steps per control sample, sharp orifice", type: integer, minimum: 1, maximum: 32}
  reference:
    type: object
    additionalProperties: false
    required: [offset_mm, amplitude_mm, phase_rad, stationary, nonstationary]
    properties:
      offset_mm: {description: "gamma_0 of (4.28), absolute valve lift [mm]", type: number, exclusiveMinimum: 0, maximum: 4}
      amplitude_mm: {description: "gamma_1 of (4.28) [mm]", type: number, exclusiveMinimum: 0, maximum: 2}
      phase_rad: {description: "psi_1 of (4.28) [rad]", type: number, minimum: -7, maximum: 7}
      stationary:
        description: stationary reference of sec. 4.3.3
        type: object
        additionalProperties: false
        required: [f_start_Hz, rate_Hz_per_s, duration_s, evaluate_after_s]
        properties:
          f_start_Hz: {description: "omega_1(0) / (2 pi) of (4.28) [Hz]", type: number, exclusiveMinimum: 0, maximum: 200}
          rate_Hz_per_s: {description: "d omega_1/dt / (2 pi) [Hz/s]; 0 = stationary", type: number, minimum: -100, maximum: 100}
          duration_s: {description: "length of the closed-loop run [s] (size)", type: number, exclusiveMinimum: 0, maximum: 60}
          evaluate_after_s: {description: "errors are judged after this time (end of the transient) [s]", type: number, minimum: 0, maximum: 60}
      nonstationary:
        description: nonstationary reference of sec. 4.4.2
        type: object
        additionalProperties: false
        required: [f_start_Hz, rate_Hz_per_s, duration_s, evaluate_after_s]
        properties:
          f_start_Hz: {description: "omega_1(0) / (2 pi) of (4.28) [Hz]", type: number, exclusiveMinimum: 0, maximum: 200}
          rate_Hz_per_s: {description: "d omega_1/dt / (2 pi) [Hz/s]; 0 = stationary", type: number, minimum: -100, maximum: 100}
          duration_s: {description: "length of the closed-loop run [s] (size)", type: number, exclusiveMinimum: 0, maximum: 60}
          evaluate_after_s: {description: "errors are judged after this time (end of the transient) [s]", type: number, minimum: 0, maximum: 60}
  stabilizer:
    type: object
    additionalProperties: false
    required: [im_decay_per_s, observer_decay_per_s]
    properties:
      im_decay_per_s: {description: "real part (negated) given to every internal-model pole by pole placement [1/s]", type: number, exclusiveMinimum: 0, maximum: 1000}
      observer_decay_per_s: {description: "observer poles get real parts at most minus this [1/s]", type: number, exclusiveMinimum: 0, maximum: 5000}
  high_order_N:
    description: order N of the high-order internal models (4.26), harmonics 0..N
    type: integer
    minimum: 1
    maximum: 12
  order_sweep_n_max:
    description: the sweep of the max-error reduction runs N = 1..order_sweep_n_max (size)
    type: integer
    minimum: 1
    maximum: 12
  scheduling:
    type: object
    additionalProperties: false
    required: [n_grid, sigma_per_s, n_between, check_fraction]
    properties:
      n_grid: {description: "LMI grid speeds over the nonstationary range (size)", type: integer, minimum: 2, maximum: 41}
      sigma_per_s: {description: "decay rate of the LMIs [1/s]", type: number, exclusiveMinimum: 0, maximum: 30}
      n_between: {description: "check speeds inside each grid interval (size)", type: integer, minimum: 0, maximum: 50}
      check_fraction: {description: "between grid points the sampled decay must exceed this fraction of sigma", type: number, exclusiveMinimum: 0, maximum: 1}
  repetitive:
    type: object
    additionalProperties: false
    required: [gain, q_cutoff_Hz]
    properties:
      gain: {description: "K_r of (4.27)", type: number, exclusiveMinimum: 0, exclusiveMaximum: 2}
      q_cutoff_Hz: {description: "-6 dB cutoff of the zero-phase low-pass Q [Hz]", type: number, minimum: 20, maximum: 2000}
  analysis:
    type: object
    additionalProperties: false
    required: [f_max_Hz, n_frequencies, bode_f_max_Hz, bode_n_frequencies]
    properties:
      f_max_Hz: {description: "top of the margin / |F1| grid [Hz], below Nyquist", type: number, exclusiveMinimum: 0, maximum: 50000}
      n_frequencies: {description: "points of the margin / |F1| grid (size)", type: integer, minimum: 100, maximum: 200000}
      bode_f_max_Hz: {description: "top of the Bode plot of Fig. 4.3 [Hz]", type: number, exclusiveMinimum: 0, maximum: 5000}
      bode_n_frequencies: {description: "points of the Bode plot (size)", type: integer, minimum: 100, maximum: 200000}
  spectra:
    type: object
    additionalProperties: false
    required: [f_max_Hz, stft_width_s, n_stft_times, n_stft_frequencies]
    properties:
      f_max_Hz: {description: "top of the DFT / STFT axes [Hz]", type: number, exclusiveMinimum: 0, maximum: 5000}
      stft_width_s: {description: "standard deviation of the Gaussian STFT window (4.11) [s]", type: number, exclusiveMinimum: 0, maximum: 5}
      n_stft_times: {description: "window centres of Figs. 4.7/4.9 (size)", type: integer, minimum: 1, maximum: 12}
      n_stft_frequencies: {description: "STFT frequencies on [0, f_max_Hz] (size)", type: integer, minimum: 11, maximum: 5001}
  error_gfrf:
    type: object
    additionalProperties: false
    required: [order, n_harmonics]
    properties:
      order: {description: "highest error GFRF F_n used in (4.16)-(4.17)", type: integer, minimum: 1, maximum: 3}
      n_harmonics: {description: "harmonics 0..n of the predicted error spectrum", type: integer, minimum: 1, maximum: 8}
