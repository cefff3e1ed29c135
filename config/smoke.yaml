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
imaging:
  # Sizes only: 4 cycles per angle (20 frames), one gas-free frame per angle, SLIC on one cycle.
  synthetic:
    n_cycles: 4
    n_background_cycles: 1
  peers:
    slic_cycles: 1
identification:
  # Sizes only: 25 tones per amplitude (every 4th held out: 19 fitting frequencies).
  experiment:
    n_frequencies: 25
control:
  # Sizes only: 2 s / 4 s runs, N up to 3, coarser grids.
  reference:
    stationary: {duration_s: 2.0}
    nonstationary: {duration_s: 4.0}
  order_sweep_n_max: 3
  scheduling: {n_between: 2}
  analysis: {n_frequencies: 4000, bode_n_frequencies: 1001}
  spectra: {n_stft_times: 2, n_stft_frequencies: 101}
