# Smoke workflow (CI and `make test`): the same science as config.yaml, smaller sizes only.
actuator:
  h1:
    n_frequencies: 199
engine:
  # Sizes only: a 2 x 2 lift-profile sensitivity grid (the range ends).
  sensitivity:
    n_max_lifts: 2
    n_ramps: 2
volterra:
  # Sizes only: coarser GFRF grids, 25 input frequencies, one literal-Carleman check tuple.
  gfrf:
    n_grid: 41
    n_check_tuples: 1
  spectra:
    n_frequencies: 25
control:
  reference:
    stationary: {f_start_Hz: 10.0, rate_Hz_per_s: 0.0, duration_s: 2.0, evaluate_after_s: 1.0}
    nonstationary: {f_start_Hz: 5.0, rate_Hz_per_s: 1.0, duration_s: 4.0, evaluate_after_s: 1.0}
  order_sweep_N: [1, 2, 4]
  scheduling: {n_grid: 4, sigma_per_s: 15.0, n_between: 2, check_fraction: 0.5}
  analysis: {f_max_Hz: 4990.0, n_frequencies: 4000, bode_f_max_Hz: 50.0, bode_n_frequencies: 1001}
  spectra: {f_max_Hz: 100.0, stft_width_s: 0.1, stft_times_s: [1.0, 3.0], n_stft_frequencies: 101}
