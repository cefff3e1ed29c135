# SLURM cluster via snakemake-executor-plugin-slurm.
# Use as: snakemake --workflow-profile workflow/profiles/slurm
# Set your account/partition with --default-resources slurm_account=... slurm_partition=...
# or edit default-resources below.  Resources per rule (README "Running on SLURM"):
#   light stages (linearization, H1, plots, claims): 1 CPU, 1 GB, 5 min;
#   later sweep stages set their own in set-resources.
executor: slurm
jobs: 100
rerun-incomplete: true
rerun-triggers: [mtime, params, input, code]
latency-wait: 60
retries: 1
default-resources:
  slurm_partition: "main"
  runtime: 10
  mem_mb: 1000
  cpus_per_task: 1
set-resources:
  actuator_linearization:
    runtime: 5
    mem_mb: 500
  actuator_h1:
    runtime: 5
    mem_mb: 1000
  plot_actuator_h1:
    runtime: 5
    mem_mb: 1000
  claims:
    runtime: 5
    mem_mb: 500
  # Volterra strand: the literal Carleman check (780 x 780 solves) and the numba sine sweeps
  # (2 threads); every other volterra rule fits the defaults.
  volterra_gfrf:
    runtime: 10
    mem_mb: 2000
  volterra_sweep:
    runtime: 10
    mem_mb: 1000
    cpus_per_task: 2
  volterra_spectra:
    runtime: 10
    mem_mb: 1000
  volterra_convergence:
    runtime: 10
    mem_mb: 1000
    cpus_per_task: 2
  # Engine strand: Cantera reference, least-squares calibration (tens of model runs), one job
  # per valve-timing study and per sensitivity batch (one maximum lift x every ramp).
  engine_reference:
    runtime: 10
    mem_mb: 1000
  engine_calibration:
    runtime: 15
    mem_mb: 1000
  engine_study:
    runtime: 10
    mem_mb: 1000
  engine_sensitivity:
    runtime: 15
    mem_mb: 1000
  # Imaging strand: the synthetic frames (frames, truth and rendering buffers) and the peer
  # segmentations (SLIC ~0.1 s a frame); every other imaging rule fits the defaults.
  imaging_frames:
    runtime: 10
    mem_mb: 1000
  imaging_peers:
    runtime: 10
    mem_mb: 1000
  # Identification strand: the 300-tone RK4 records (2 numba threads, ~10 MB of samples); the
  # other identification rules fit the defaults.
  identification_experiment:
    runtime: 10
    mem_mb: 1000
    cpus_per_task: 2
