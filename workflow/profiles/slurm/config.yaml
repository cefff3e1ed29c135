# SLURM cluster via snakemake-executor-plugin-slurm.
# Use as: snakemake --workflow-profile workflow/profiles/slurm
#
# Account and partition: set them in the environment, which keeps every resource below
#   CAMLESS_SLURM_ACCOUNT=<account> CAMLESS_SLURM_PARTITION=<partition> snakemake --workflow-profile workflow/profiles/slurm
# (unset: no -A, and the cluster's default partition, the one `sinfo` marks with '*').  There is
# no partition every cluster has: `sinfo -s` lists yours.  Do NOT pass --default-resources on the
# command line: it replaces the whole map below, and every rule without its own set-resources
# entry loses its time limit and memory.  Per rule: --set-resources <rule>:slurm_partition=<p>.
#
# Job status: `squeue`, not `sacct`, which fails on clusters without accounting (the executor
# would log that only at debug level and wait forever); squeue works with and without
# accounting as long as the cluster keeps finished jobs for MinJobAge >= 3 x the first status
# interval (3 s here; SLURM's default MinJobAge is 300 s).  Polling starts 1 s after a submission
# and, while nothing finishes, backs off by 10 s a round (the executor's rule).
#
# Resources per rule (README "Running on SLURM"): light stages 1 CPU, 1 GB, 5-10 min; the sweep
# stages set their own in set-resources.
executor: slurm
jobs: 100
rerun-incomplete: true
rerun-triggers: [mtime, params, input, code]
latency-wait: 60
retries: 1
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 1
seconds-between-status-checks: 2
max-status-checks-per-second: 2
# The second-long plot_*, claims*, report_table_* stages, coverage and the *_table summaries
# (and `all`) are local rules (Snakefile, run_small_stages_locally): they run on this host in
# the main Snakemake process, two at a time, instead of each paying a batch job's start and
# two parses of the Snakefile.
local-cores: 2
# Group jobs.  Every stage of this workflow computes for seconds, while a batch job costs
# about 5 s before its stage starts (sbatch, the job's Snakemake, its srun step's Snakemake)
# and the executor adds 10 s to its polling interval after every round in which nothing
# finished.  So each strand's chain of stages runs as one group job (its links follow each
# other at once), and the points of a sweep go in bundles
# (group-components below: up to that many independent points in one job).  A larger sweep
# still spreads over the cluster: 100 sensitivity batches are 25 jobs (which is why the stages
# that gather a sweep, volterra_errors and volterra_orifice, are a group of their own).
# Strands are separate groups, so they run in parallel; engine_study is its own group because
# with engine.twozone.eta_source: imaging it waits for the imaging chain, which waits for the
# engine chain.  A group job is 1 CPU wide (resources below, local scope: per submission), so
# its stages run one after another.
groups:
  actuator_linearization: actuator_chain
  actuator_h1: actuator_chain
  engine_reference: engine_chain
  engine_calibration: engine_chain
  engine_eta_sweep: engine_chain
  engine_study: engine_studies
  engine_sensitivity: engine_sweep
  imaging_frames: imaging_chain
  imaging_segmentation: imaging_chain
  imaging_peers: imaging_chain
  imaging_eta_calibration: imaging_chain
  identification_experiment: identification_chain
  identification_harmonics: identification_chain
  identification_fit: identification_chain
  identification_spectra: identification_chain
  identification_gfrf: identification_chain
  control_designs: control_chain
  control_run: control_chain
  control_run_rc: control_chain
  control_order_sweep: control_chain
  control_error_gfrf: control_chain
  volterra_gfrf: volterra_analytic
  volterra_spectra: volterra_analytic
  volterra_convergence: volterra_sweeps
  volterra_sweep: volterra_sweeps
  volterra_errors: volterra_checks
  volterra_orifice: volterra_checks
group-components:
  engine_studies: 8
  engine_sweep: 4
  volterra_analytic: 2
  volterra_sweeps: 8
  volterra_checks: 2
resources:
  cpus_per_task: 1
set-resource-scopes:
  cpus_per_task: local
# One CPU per batch job, the numba sweeps included (their rules ask 2 threads for a local run):
# on a cluster the parallelism is in the jobs, and 1-CPU jobs fill any free core.  With 2-CPU
# jobs in the queue, SLURM's first-in-first-out main scheduler holds every later job until two
# cores are free at once (backfill looks only every 30 s by default), and on a small node the
# strands then run one after another.  The threads of a job follow its allocation (the scripts
# call camless.parallel.use_threads); the artifacts are the same bits on 1 thread as on 2.
set-threads:
  volterra_sweep: 1
  volterra_convergence: 1
  identification_experiment: 1
default-resources:
  # evaluated per job; empty = not passed to sbatch (see the head of this file)
  slurm_account: "__import__('os').environ.get('CAMLESS_SLURM_ACCOUNT', '')"
  slurm_partition: "__import__('os').environ.get('CAMLESS_SLURM_PARTITION', '')"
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
  # (1 thread here, set-threads above); every other volterra rule fits the defaults.
  volterra_gfrf:
    runtime: 10
    mem_mb: 2000
  volterra_sweep:
    runtime: 10
    mem_mb: 1000
  volterra_spectra:
    runtime: 10
    mem_mb: 1000
  volterra_convergence:
    runtime: 10
    mem_mb: 1000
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
  # Identification strand: the 300-tone RK4 records (numba, ~10 MB of samples); the
  # other identification rules fit the defaults.
  identification_experiment:
    runtime: 10
    mem_mb: 1000
  # Control strand: the design stage solves the LMIs (Clarabel, ~5 s) and RC/margin grids; each
  # closed-loop run is < 1 s of numba but holds 15 s x 10 kHz traces; the order sweep re-designs
  # and runs N = 1..6 (~30 s); the error-GFRF stage runs two smooth-orifice loops; the RC run
  # is < 1 s (ring-buffer kernel) with one trace per dataset.
  control_designs:
    runtime: 10
    mem_mb: 2000
  control_run:
    runtime: 10
    mem_mb: 2000
  control_run_rc:
    runtime: 10
    mem_mb: 1000
  control_order_sweep:
    runtime: 15
    mem_mb: 2000
  control_error_gfrf:
    runtime: 10
    mem_mb: 1000
