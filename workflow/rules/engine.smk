# Engine strand, thesis chapter 2: Table 2.1 -> Cantera reference engine (GT-Power stand-in)
# -> calibration of C_d and alpha (Fig. 2.5) -> eta sweep (Fig. 2.6, table for the eta
# calibration) -> valve-timing studies (Figs. 2.12-2.14), lift-profile sensitivity, claims.

from camless.engine.checks import sensitivity_axes

ENG = config["engine"]
# What every engine artifact is a function of: the model settings.
ENG_MODEL = {k: ENG[k] for k in ("table", "speed_rpm", "manifold", "gas", "woschni", "flow",
                                 "initial", "theta_end_cad", "output_step_cad", "twozone",
                                 "valves", "solver")}
ENG_STUDIES = list(ENG["studies"])
# study: (figure, title, panel (a) layout: intake | exhaust lifts, or one panel per case)
ENG_FIGURES = {"intake_timing": ("2_12", "Fig. 2.12: intake valve timing shift", "by_kind"),
               "exhaust_timing": ("2_13", "Fig. 2.13: exhaust valve timing shift", "by_kind"),
               "intake_sync": ("2_14", "Fig. 2.14: synchronous vs asynchronous intake",
                               "by_case")}
ENG_LIFTS_MM, ENG_RAMPS_CAD = sensitivity_axes(ENG["sensitivity"])
ENG_LIFT_BATCHES = list(range(len(ENG_LIFTS_MM)))


# The eta calibration is an input of the studies when they take eta from imaging.
ENG_ETA_INPUT = (
    {"eta_calibration": f"{RESULTS}/imaging/eta_calibration.h5"}
    if ENG["twozone"]["eta_source"] == "imaging"
    else {}
)


wildcard_constraints:
    study="|".join(ENG_STUDIES),
    batch=r"\d+",


rule engine_reference:
    """Cantera reference engine, the GT-Power stand-in: variable- and constant-property air (sec. 2.3.1)."""
    message:
        "Engine: Cantera reference engine, variable- and constant-property air (sec. 2.3.1)"
    input:
        table=ENG["table"],
    output:
        f"{RESULTS}/engine/reference.h5",
    params:
        science=digest({"model": ENG_MODEL, "reference": ENG["reference"]}),
        code=code_hash("engine_reference.py"),
    log:
        log_path("engine", "reference"),
    benchmark:
        bench_path("engine", "reference")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/engine_reference.py"


rule engine_calibration:
    """Least-squares fit of C_d (2.10)-(2.11) and alpha (2.9) of the single-zone model to the reference (Fig. 2.5)."""
    message:
        "Engine: least-squares fit of C_d and alpha to the reference on p, T, m (Fig. 2.5)"
    input:
        table=ENG["table"],
        reference=rules.engine_reference.output[0],
    output:
        f"{RESULTS}/engine/calibration.h5",
    params:
        science=digest({"model": ENG_MODEL, "reference": ENG["reference"],
                 "calibration": ENG["calibration"]}),
        code=code_hash("engine_calibration.py"),
    log:
        log_path("engine", "calibration"),
    benchmark:
        bench_path("engine", "calibration")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/engine_calibration.py"


rule plot_engine_calibration:
    """Draw Fig. 2.5: valve lifts and p, T, m of the reference, the fit and the initial guess."""
    message:
        "Engine: Fig. 2.5 (calibration)"
    input:
        calibration=rules.engine_calibration.output[0],
    output:
        report(
            f"{RESULTS}/engine/fig_2_5_calibration.png",
            caption="../report/fig_2_5.rst",
            category="Chapter 2: engine",
            subcategory="Cylinder volume system",
        ),
    params:
        code=code_hash("plot_engine_calibration.py"),
    log:
        log_path("engine", "plot_calibration"),
    benchmark:
        bench_path("engine", "plot_calibration")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/plot_engine_calibration.py"


rule engine_eta_sweep:
    """Two-zone model (2.13)-(2.28) for each eta of (2.24): zonal traces and mixing degrees (Fig. 2.6)."""
    message:
        "Engine: two-zone model for eta in {ENG[eta_sweep][etas]} (Fig. 2.6, eq. 2.24)"
    input:
        table=ENG["table"],
        calibration=rules.engine_calibration.output[0],
    output:
        f"{RESULTS}/engine/eta_sweep.h5",
    params:
        science=digest({"model": ENG_MODEL, "eta_sweep": ENG["eta_sweep"]}),
        code=code_hash("engine_eta_sweep.py"),
    log:
        log_path("engine", "eta_sweep"),
    benchmark:
        bench_path("engine", "eta_sweep")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/engine_eta_sweep.py"


rule plot_engine_eta_sweep:
    """Draw Fig. 2.6: zonal temperatures by mixing degree."""
    message:
        "Engine: Fig. 2.6 (zonal temperatures by mixing degree)"
    input:
        eta_sweep=rules.engine_eta_sweep.output[0],
    output:
        report(
            f"{RESULTS}/engine/fig_2_6_eta_sweep.png",
            caption="../report/fig_2_6.rst",
            category="Chapter 2: engine",
            subcategory="Two-zone model",
        ),
    params:
        code=code_hash("plot_engine_eta_sweep.py"),
    log:
        log_path("engine", "plot_eta_sweep"),
    benchmark:
        bench_path("engine", "plot_eta_sweep")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/plot_engine_eta_sweep.py"


rule engine_study:
    """One valve-timing study of sec. 2.4: two-zone runs of its cases (Figs. 2.12-2.14)."""
    message:
        "Engine: valve-timing study {wildcards.study} (sec. 2.4)"
    input:
        **ENG_ETA_INPUT,
        table=ENG["table"],
        calibration=rules.engine_calibration.output[0],
    output:
        f"{RESULTS}/engine/study_{{study}}.h5",
    params:
        science=lambda w: digest({"model": ENG_MODEL, "study": w.study,
                           "cases": ENG["studies"][w.study]["cases"]}),
        code=code_hash("engine_study.py"),
    log:
        log_path("engine", "study_{study}"),
    benchmark:
        bench_path("engine", "study_{study}")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/engine_study.py"


for _study, (_fig, _title, _panels) in ENG_FIGURES.items():

    rule:
        """Draw Figs. 2.12-2.14: valve profiles, zonal masses and temperatures per case."""
        name:
            f"plot_engine_{_study}"
        message:
            f"Engine: {_title}"
        input:
            study=f"{RESULTS}/engine/study_{_study}.h5",
        output:
            report(
                f"{RESULTS}/engine/fig_{_fig}_{_study}.png",
                caption=f"../report/fig_{_fig}.rst",
                category="Chapter 2: engine",
                subcategory="Valve-timing studies",
            ),
        params:
            title=f"{_title} (thesis)",
            lift_panels=_panels,
            code=code_hash("plot_engine_study.py"),
        log:
            log_path("engine", f"plot_{_study}"),
        benchmark:
            bench_path("engine", f"plot_{_study}")
        conda:
            "../envs/camless.yaml"
        script:
            "../scripts/plot_engine_study.py"


rule engine_sensitivity:
    """Every sec. 2.4 case for one maximum lift and every ramp, port-limited and curtain-only flow area."""
    message:
        "Engine: lift-profile sensitivity, batch {wildcards.batch} (one maximum lift, all ramps)"
    input:
        **ENG_ETA_INPUT,
        table=ENG["table"],
        calibration=rules.engine_calibration.output[0],
    output:
        f"{RESULTS}/engine/sensitivity/lift_{{batch}}.h5",
    params:
        science=lambda w: digest({"model": ENG_MODEL, "studies": ENG["studies"],
                           "max_lift_mm": ENG_LIFTS_MM[int(w.batch)],
                           "ramp_cad": ENG_RAMPS_CAD}),
        code=code_hash("engine_sensitivity.py"),
    log:
        log_path("engine", "sensitivity_{batch}"),
    benchmark:
        bench_path("engine", "sensitivity_{batch}")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/engine_sensitivity.py"


rule engine_sensitivity_table:
    """Verdicts of the sec. 2.4 conclusions and the onset per lift profile, port limit on and off."""
    message:
        "Engine: sensitivity table of the sec. 2.4 conclusions over the lift profile"
    input:
        batches=expand(f"{RESULTS}/engine/sensitivity/lift_{{batch}}.h5", batch=ENG_LIFT_BATCHES),
        thesis_claims="data/engine/thesis_claims.csv",
    output:
        h5=f"{RESULTS}/engine/sensitivity.h5",
        csv=report(
            f"{RESULTS}/engine/sensitivity.csv",
            caption="../report/engine_sensitivity.rst",
            category="Chapter 2: engine",
            subcategory="Valve-timing studies",
        ),
    params:
        code=code_hash("engine_sensitivity_table.py"),
    log:
        log_path("engine", "sensitivity_table"),
    benchmark:
        bench_path("engine", "sensitivity_table")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/engine_sensitivity_table.py"


rule plot_engine_sensitivity:
    """Draw the sensitivity map: verdict and value per lift profile, flips by the port limit."""
    message:
        "Engine: lift-profile sensitivity map"
    input:
        table=rules.engine_sensitivity_table.output.h5,
    output:
        report(
            f"{RESULTS}/engine/fig_sensitivity.png",
            caption="../report/engine_sensitivity.rst",
            category="Chapter 2: engine",
            subcategory="Valve-timing studies",
        ),
    params:
        code=code_hash("plot_engine_sensitivity.py"),
    log:
        log_path("engine", "plot_sensitivity"),
    benchmark:
        bench_path("engine", "plot_sensitivity")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/plot_engine_sensitivity.py"


rule claims_engine:
    """Chapter-2 claims (sec. 2.3-2.4) computed from the engine artifacts."""
    message:
        "Engine: thesis claims from the artifacts"
    input:
        calibration=rules.engine_calibration.output[0],
        eta_sweep=rules.engine_eta_sweep.output[0],
        studies=expand(f"{RESULTS}/engine/study_{{study}}.h5", study=ENG_STUDIES),
    output:
        f"{RESULTS}/engine/claims.h5",
    params:
        eta=ENG["twozone"]["eta"],
        code=code_hash("claims_engine.py"),
    log:
        log_path("engine", "claims"),
    benchmark:
        bench_path("engine", "claims")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/claims_engine.py"


ALL_TARGETS.extend(rules.plot_engine_calibration.output)
ALL_TARGETS.extend(rules.plot_engine_eta_sweep.output)
ALL_TARGETS.extend(f"{RESULTS}/engine/fig_{fig}_{study}.png"
                   for study, (fig, _, _) in ENG_FIGURES.items())
ALL_TARGETS.extend(rules.engine_sensitivity_table.output)
ALL_TARGETS.extend(rules.plot_engine_sensitivity.output)
CLAIM_STRANDS.append("engine")
