# Control strand, thesis chapter 4: design model -> low/high-order internal models (4.26) with
# pole placement, robust RC (4.27), LMI-scheduled time-varying internal models (4.32)-(4.33)
# -> sampled-data closed loop on the nonlinear actuator ("simulation") -> DFT/STFT (4.11),
# error GFRFs (4.21)-(4.24), order sweep -> Figs. 4.2-4.9 and claims.
# Plant and operating point from the `actuator:` section, tanh sharpness from `volterra:`.

CTL = config["control"]
CTL_DESIGNS = ["low_order", "high_order", "repetitive", "tv_low_order", "tv_high_order"]
# The "experiment" plant is the identification strand's stand-in (identification.experiment);
# it joins when that section exists.
CTL_EXPERIMENT = config.get("identification", {}).get("experiment")
CTL_PLANTS = ["simulation"] + (["experiment"] if CTL_EXPERIMENT else [])
CTL_CASE_DESIGNS = {"stationary": ("low_order", "high_order"),
                    "nonstationary": ("tv_low_order", "tv_high_order")}
CTL_SCIENCE = {"inner_loop": ACT["inner_loop"], "k_tanh_per_m": VOL["k_tanh_per_m"]}


CTL_DESIGN = f"{RESULTS}/control/design_{{}}.h5"
CTL_IDENTIFIED = ({"identified": f"{RESULTS}/identification/identified.h5"}
                  if CTL["design_model"] == "identified" else {})
CTL_RUN = f"{RESULTS}/control/run_{{}}_{{}}.h5"
# robust RC (4.27) on the simulation plant, both references (no figure: the thesis shows none)
CTL_RC_RUN = f"{RESULTS}/control/rc_run_simulation_{{}}.h5"


wildcard_constraints:
    ctl_plant="simulation|experiment",
    ctl_case="stationary|nonstationary",


rule control_designs:
    """Every controller of chapter 4: IMs with pole placement (4.25)-(4.26), RC (4.27), LMI-scheduled TV IMs (4.32)-(4.33); closed-loop eigenvalues, margins, peak |F1| (4.21)"""
    message:
        "Control: design {CTL_DESIGNS} on the {CTL[design_model]} model (N = {CTL[high_order_N]})"
    input:
        table=ACT["table"],
        **CTL_IDENTIFIED,
    output:
        [CTL_DESIGN.format(n) for n in CTL_DESIGNS],
    params:
        science={**CTL_SCIENCE,
                 "control": pick(CTL, "design_model", "orifice", "sample_rate_Hz", "reference",
                                 "stabilizer", "high_order_N", "scheduling", "repetitive",
                                 "analysis")},
        code=code_hash("control_designs.py"),
    log:
        log_path("control", "designs"),
    benchmark:
        bench_path("control", "designs")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/control_designs.py"


rule control_run:
    """Sampled-data closed loop (10 kHz ZOH) of the low- and high-order designs on the nonlinear plant, reference (4.28); errors, DFTs, STFTs (4.11)"""
    message:
        "Control: closed loop on the {wildcards.ctl_plant} plant, {wildcards.ctl_case} reference"
    input:
        table=ACT["table"],
        low=lambda wc: CTL_DESIGN.format(CTL_CASE_DESIGNS[wc.ctl_case][0]),
        high=lambda wc: CTL_DESIGN.format(CTL_CASE_DESIGNS[wc.ctl_case][1]),
    output:
        f"{RESULTS}/control/run_{{ctl_plant}}_{{ctl_case}}.h5",
    params:
        science=lambda wc: {**CTL_SCIENCE, "plant": wc.ctl_plant, "case": wc.ctl_case,
                            "control": pick(CTL, "orifice", "sample_rate_Hz", "plant_substeps",
                                            "reference", "spectra"),
                            **({"experiment": CTL_EXPERIMENT,
                                "seed": config["identification"]["seed"]}
                               if wc.ctl_plant == "experiment" else {})},
        code=code_hash("control_run.py"),
    log:
        log_path("control", "run_{ctl_plant}_{ctl_case}"),
    benchmark:
        bench_path("control", "run_{ctl_plant}_{ctl_case}")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/control_run.py"


rule control_run_rc:
    """Sampled-data closed loop of the robust RC (4.27) on the simulation plant, u = C(z) e (ring-buffer delay line), reference (4.28); errors after the transient, first-period error, DFTs"""
    message:
        "Control: robust RC on the simulation plant, {wildcards.ctl_case} reference"
    input:
        table=ACT["table"],
        rc=CTL_DESIGN.format("repetitive"),
    output:
        f"{RESULTS}/control/rc_run_simulation_{{ctl_case}}.h5",
    params:
        science=lambda wc: {**CTL_SCIENCE, "case": wc.ctl_case,
                            "control": pick(CTL, "orifice", "sample_rate_Hz", "plant_substeps",
                                            "reference", "spectra")},
        code=code_hash("control_run_rc.py"),
    log:
        log_path("control", "rc_run_simulation_{ctl_case}"),
    benchmark:
        bench_path("control", "rc_run_simulation_{ctl_case}")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/control_run_rc.py"


rule control_order_sweep:
    """Reduction of the max tracking error against the internal model's order N (4.26), stationary and nonstationary, simulation plant"""
    message:
        "Control: order sweep N = 1..{CTL[order_sweep_n_max]}"
    input:
        table=ACT["table"],
        low=CTL_DESIGN.format("low_order"),
        tv_low=CTL_DESIGN.format("tv_low_order"),
        **CTL_IDENTIFIED,
    output:
        f"{RESULTS}/control/order_sweep.h5",
    params:
        science={**CTL_SCIENCE,
                 "control": pick(CTL, "orifice", "sample_rate_Hz", "plant_substeps",
                                 "reference", "stabilizer", "order_sweep_n_max", "scheduling",
                                 "repetitive", "design_model")},
        code=code_hash("control_order_sweep.py"),
    log:
        log_path("control", "order_sweep"),
    benchmark:
        bench_path("control", "order_sweep")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/control_order_sweep.py"


rule control_error_gfrf:
    """Tracking-error GFRFs F1..F3 (4.21)-(4.24) from the actuator's H1..H3 and the controller; predicted error harmonics (4.16)-(4.17) beside the simulated ones"""
    message:
        "Control: error GFRFs F1..F{CTL[error_gfrf][order]} and predicted error spectrum"
    input:
        table=ACT["table"],
        low=CTL_DESIGN.format("low_order"),
        high=CTL_DESIGN.format("high_order"),
        run=f"{RESULTS}/control/run_simulation_stationary.h5",
    output:
        f"{RESULTS}/control/error_gfrf.h5",
    params:
        science={**CTL_SCIENCE,
                 "control": pick(CTL, "reference", "error_gfrf", "plant_substeps")},
        code=code_hash("control_error_gfrf.py"),
    log:
        log_path("control", "error_gfrf"),
    benchmark:
        bench_path("control", "error_gfrf")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/control_error_gfrf.py"


_CTL_FIGS = {
    "4.2": ("fig_4_2_stft_illustration", {}),
    "4.3": ("fig_4_3_rc_bode",
            {"low": CTL_DESIGN.format("low_order"), "rc": CTL_DESIGN.format("repetitive")}),
    "4.4": ("fig_4_4_stationary", {"run": CTL_RUN.format("simulation", "stationary")}),
    "4.6": ("fig_4_6_nonstationary", {"run": CTL_RUN.format("simulation", "nonstationary")}),
    "4.7": ("fig_4_7_stft", {"run": CTL_RUN.format("simulation", "nonstationary")}),
    "designs": ("control_designs", {"designs": [CTL_DESIGN.format(n) for n in CTL_DESIGNS]}),
    "error_gfrf": ("control_error_spectrum", {"error_gfrf": rules.control_error_gfrf.output[0]}),
    "order_sweep": ("control_order_sweep", {"sweep": rules.control_order_sweep.output[0]}),
}
if "experiment" in CTL_PLANTS:
    _CTL_FIGS.update({
        "4.5": ("fig_4_5_stationary_experiment",
                {"run": CTL_RUN.format("experiment", "stationary")}),
        "4.8": ("fig_4_8_nonstationary_experiment",
                {"run": CTL_RUN.format("experiment", "nonstationary")}),
        "4.9": ("fig_4_9_stft_experiment",
                {"run": CTL_RUN.format("experiment", "nonstationary")}),
    })

for _fig, (_name, _inputs) in _CTL_FIGS.items():
    _tag = _fig.replace(".", "_")
    _cap = f"fig_{_tag}" if _fig[0].isdigit() else f"control_{_tag}"

    rule:
        """One figure of the control strand (Figs. 4.2-4.9, design and error views) from its artifacts"""
        name:
            f"plot_control_{_tag}"
        message:
            f"Control: figure {_fig}"
        input:
            **_inputs,
        output:
            report(
                f"{RESULTS}/control/{_name}.png",
                caption=f"../report/{_cap}.rst",
                category="Chapter 4: control",
                subcategory="Figures",
            ),
        params:
            figure=_fig,
            science=pick(CTL, "reference", "spectra"),
            code=code_hash("plot_control.py"),
        log:
            log_path("control", f"plot_{_tag}"),
        benchmark:
            bench_path("control", f"plot_{_tag}")
        conda:
            "../envs/camless.yaml"
        script:
            "../scripts/plot_control.py"


rule claims_control:
    """Claims of secs. 4.3.2-4.4.2 (max-error reductions, order sweep, RC peaks and RC runs) from the artifacts"""
    message:
        "Control: thesis claims of chapter 4 from the artifacts"
    input:
        runs=[CTL_RUN.format(p, c) for p in CTL_PLANTS for c in CTL_CASE_DESIGNS],
        rc_runs=[CTL_RC_RUN.format(c) for c in CTL_CASE_DESIGNS],
        sweep=rules.control_order_sweep.output[0],
        rc=CTL_DESIGN.format("repetitive"),
        low=CTL_DESIGN.format("low_order"),
    output:
        f"{RESULTS}/control/claims.h5",
    params:
        science={"reference": CTL["reference"]},
        code=code_hash("claims_control.py"),
    log:
        log_path("control", "claims"),
    benchmark:
        bench_path("control", "claims")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/claims_control.py"


ALL_TARGETS.extend(rules.control_designs.output)
ALL_TARGETS.extend(CTL_RUN.format(p, c) for p in CTL_PLANTS for c in CTL_CASE_DESIGNS)
ALL_TARGETS.extend(CTL_RC_RUN.format(c) for c in CTL_CASE_DESIGNS)
ALL_TARGETS.extend(rules.control_order_sweep.output)
ALL_TARGETS.extend(rules.control_error_gfrf.output)
ALL_TARGETS.extend(f"{RESULTS}/control/{n}.png" for n, _ in _CTL_FIGS.values())
CLAIM_STRANDS.append("control")
