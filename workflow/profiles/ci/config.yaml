# CI / smoke workflow: 2 cores, reduced sizes (config/smoke.yaml overrides sizes only).
# Use as: snakemake --workflow-profile workflow/profiles/ci
cores: 2
configfile: [config.yaml, config/smoke.yaml]
rerun-incomplete: true
rerun-triggers: [mtime, params, input, code]
show-failed-logs: true
keep-going: false
latency-wait: 5
