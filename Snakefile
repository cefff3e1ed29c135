# camless: end-to-end reproduction of "Charge Mixing Model and Robust Tracking Control for
# Mechatronic Engines".  `snakemake` (workflow/profiles/default: 2 cores) runs everything;
# `snakemake --report results/report.html` collects the figures and the claims table.
#
# Parsing stays light: only PyYAML, jsonschema and small stdlib-only camless modules are
# imported here; the numerical stack is imported inside the jobs.


configfile: "config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/actuator.smk"
include: "workflow/rules/actuator_volterra.smk"
include: "workflow/rules/engine.smk"
include: "workflow/rules/imaging.smk"
include: "workflow/rules/identification.smk"
include: "workflow/rules/control.smk"
include: "workflow/rules/claims.smk"
include: "workflow/rules/report.smk"  # last: reads every strand's figures


onstart:
    remove_orphaned_scripts()


onsuccess:
    remove_orphaned_scripts()


onerror:
    remove_orphaned_scripts()


rule all:
    """Every figure, table and claim of the reproduction, and the coverage page (the default target)"""
    default_target: True
    input:
        default_targets(),


# after every rule is defined: plots and claims run on the submitting host on a cluster
run_small_stages_locally()
