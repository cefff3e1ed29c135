# Local runs (picked up automatically by snakemake as the workflow profile).
cores: 2
rerun-incomplete: true
rerun-triggers: [mtime, params, input, code]
printshellcmds: true
show-failed-logs: true
keep-going: false
latency-wait: 5
