# Actuator strand, thesis chapter 3: Table 3.1 -> equilibrium and linearization (3.31)-(3.36)
# -> first-order GFRF H1 (3.44) -> Fig. 3.5a and the resonance claim.

ACT = config["actuator"]


rule actuator_linearization:
    """Equilibrium at x_peq and linearization A1, B0, C1 of the stabilized actuator (eqs. 3.31-3.36, Table 3.1)"""
    message:
        "Actuator: equilibrium and linearization A1, B0, C1 at x_peq (eqs. 3.31-3.36)"
    input:
        table=ACT["table"],
    output:
        f"{RESULTS}/actuator/linearization.h5",
    params:
        science=digest({"inner_loop": ACT["inner_loop"]}),
        code=code_hash("actuator_linearization.py"),
    log:
        log_path("actuator", "linearization"),
    benchmark:
        bench_path("actuator", "linearization")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/actuator_linearization.py"


rule actuator_h1:
    """First-order GFRF H1(jw) of the linearized actuator over the configured band (eq. 3.44)"""
    message:
        "Actuator: first-order GFRF H1(jw) over {ACT[h1][f_min_Hz]}-{ACT[h1][f_max_Hz]} Hz (eq. 3.44)"
    input:
        linearization=rules.actuator_linearization.output[0],
    output:
        f"{RESULTS}/actuator/h1.h5",
    params:
        science=digest({"h1": ACT["h1"]}),
        code=code_hash("actuator_h1.py"),
    log:
        log_path("actuator", "h1"),
    benchmark:
        bench_path("actuator", "h1")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/actuator_h1.py"


rule plot_actuator_h1:
    """Fig. 3.5(a): magnitude and phase of H1 with its resonance marked"""
    message:
        "Actuator: Fig. 3.5a (|H1|)"
    input:
        h1=rules.actuator_h1.output[0],
    output:
        report(
            f"{RESULTS}/actuator/fig_3_5a_h1.png",
            caption="../report/fig_3_5a.rst",
            category="Chapter 3: actuator",
            subcategory="Analytic GFRFs",
        ),
    params:
        code=code_hash("plot_actuator_h1.py"),
    log:
        log_path("actuator", "plot_h1"),
    benchmark:
        bench_path("actuator", "plot_h1")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/plot_actuator_h1.py"


rule claims_actuator:
    """The actuator strand's thesis claims (the H1 resonance) from its artifacts"""
    message:
        "Actuator: thesis claims from the artifacts"
    input:
        h1=rules.actuator_h1.output[0],
    output:
        f"{RESULTS}/actuator/claims.h5",
    params:
        code=code_hash("claims_actuator.py"),
    log:
        log_path("actuator", "claims"),
    benchmark:
        bench_path("actuator", "claims")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/claims_actuator.py"


ALL_TARGETS.extend(rules.plot_actuator_h1.output)
CLAIM_STRANDS.append("actuator")
