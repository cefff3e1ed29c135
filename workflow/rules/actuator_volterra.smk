# Actuator strand, analytic Volterra model (thesis sections 3.2-3.3): Taylor/Carleman expansion
# -> GFRFs (3.44)-(3.47) -> harmonic spectra (3.10)-(3.11), checked against a steady-state sine
# sweep of the nonlinear model (3.31)-(3.33) -> Figs. 3.1, 3.5-3.8, error table, claims.
# Operating point and Table 3.1 come from the `actuator:` section, settings from `volterra:`.
# Every artifact, log and benchmark of the strand is under results/volterra/ (one name per strand).

from camless.volterra.checks import amplitude_label

VOL = config["volterra"]
VOL_AMPS = [amplitude_label(a) for a in VOL["spectra"]["amplitudes_mm"]]
VOL_REPORT_AMP = amplitude_label(VOL["spectra"]["report_amplitude_mm"])
VOL_ORIFICES = VOL["sweep"]["orifices"]
# the orifice the Volterra model is compared with: the smooth one it expands, if simulated
VOL_SIM = "tanh" if "tanh" in VOL_ORIFICES else VOL_ORIFICES[0]

# Each stage's params hold only the settings its script reads, so that changing one setting
# reruns only the stages that depend on it.
VOL_GRID = pick(VOL["spectra"], "f_min_Hz", "f_max_Hz", "n_frequencies")


wildcard_constraints:
    orifice="tanh|sharp",
    amp=r"\d+\.\d\d",


VOL_SWEEP = f"{RESULTS}/volterra/sweep/{{orifice}}_A{{amp}}mm.h5"


rule volterra_gfrf:
    """Taylor coefficients A_k (3.37) of the smooth actuator and its GFRFs H1, H2, H3 slice (3.44)-(3.47), checked against the literal Carleman formula"""
    message:
        "Volterra: Taylor coefficients (3.37) and GFRFs H1, H2, H3 (3.44)-(3.47), N = {VOL[order]}"
    input:
        table=ACT["table"],
    output:
        f"{RESULTS}/volterra/volterra_gfrf.h5",
    params:
        science=digest({
            "inner_loop": ACT["inner_loop"],
            "volterra": {**pick(VOL, "k_tanh_per_m", "order", "gfrf"), "spectra": VOL_GRID},
        }),
        code=code_hash("volterra_gfrf.py"),
    log:
        log_path("volterra", "volterra_gfrf"),
    benchmark:
        bench_path("volterra", "volterra_gfrf")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/volterra_gfrf.py"


rule volterra_spectra:
    """Harmonic output spectra (3.10)-(3.11) of single tones, each summed to the smallest order whose a-posteriori error estimate meets the target; non-convergent tones withheld"""
    message:
        "Volterra: harmonic output spectra (3.10)-(3.11) for A = {VOL[spectra][amplitudes_mm]} mm"
    input:
        table=ACT["table"],
    output:
        f"{RESULTS}/volterra/volterra_spectra.h5",
    params:
        science=digest({
            "inner_loop": ACT["inner_loop"],
            "volterra": pick(VOL, "k_tanh_per_m", "order", "spectra"),
        }),
        code=code_hash("volterra_spectra.py"),
    log:
        log_path("volterra", "volterra_spectra"),
    benchmark:
        bench_path("volterra", "volterra_spectra")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/volterra_spectra.py"


rule volterra_sweep:
    """Steady-state sine sweep of the nonlinear actuator (3.31)-(3.33), one orifice and amplitude: DFT harmonics, invalid tones coded"""
    message:
        "Volterra: steady-state sine sweep, {wildcards.orifice} orifice, A = {wildcards.amp} mm"
    input:
        table=ACT["table"],
    output:
        VOL_SWEEP,
    params:
        science=lambda wc: digest({
            "inner_loop": ACT["inner_loop"],
            "volterra": {**pick(VOL, "k_tanh_per_m", "sweep"), "spectra": VOL_GRID},
            "orifice": wc.orifice,
            "amplitude_mm": float(wc.amp),
        }),
        code=code_hash("volterra_sweep.py"),
    log:
        log_path("volterra", "volterra_sweep_{orifice}_A{amp}mm"),
    benchmark:
        bench_path("volterra", "volterra_sweep_{orifice}_A{amp}mm")
    threads: 2
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/volterra_sweep.py"


rule volterra_errors:
    """Model-vs-simulation error of every harmonic per truncation order N = 1..max_order at the report amplitude, and how the error estimate bounds the simulated error (Fig. 3.6)"""
    message:
        "Volterra: model-vs-simulation error per harmonic and order at A = {VOL_REPORT_AMP} mm"
    input:
        spectra=rules.volterra_spectra.output[0],
        sweeps=[VOL_SWEEP.format(orifice=o, amp=VOL_REPORT_AMP) for o in VOL_ORIFICES],
        smooth_sweeps=[VOL_SWEEP.format(orifice=VOL_SIM, amp=a) for a in VOL_AMPS],
    output:
        h5=f"{RESULTS}/volterra/volterra_errors.h5",
        csv=report(
            f"{RESULTS}/volterra/volterra_errors.csv",
            caption="../report/volterra_errors.rst",
            category="Chapter 3: actuator",
            subcategory="Analytic spectra",
        ),
    params:
        science=digest({"report_amplitude_mm": VOL["spectra"]["report_amplitude_mm"],
                 "orifices": VOL_ORIFICES, "smooth_orifice": VOL_SIM}),
        code=code_hash("volterra_errors.py"),
    log:
        log_path("volterra", "volterra_errors"),
    benchmark:
        bench_path("volterra", "volterra_errors")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/volterra_errors.py"


rule volterra_convergence:
    """Truncation error against input amplitude at small amplitudes beside the power (3.10) predicts"""
    message:
        "Volterra: truncation error against amplitude at A = {VOL[convergence][amplitudes_mm]} mm"
    input:
        table=ACT["table"],
    output:
        h5=f"{RESULTS}/volterra/volterra_convergence.h5",
        csv=report(
            f"{RESULTS}/volterra/volterra_convergence.csv",
            caption="../report/volterra_convergence.rst",
            category="Chapter 3: actuator",
            subcategory="Analytic spectra",
        ),
    params:
        science=digest({
            "inner_loop": ACT["inner_loop"],
            "volterra": pick(VOL, "k_tanh_per_m", "order", "convergence"),
        }),
        code=code_hash("volterra_convergence.py"),
    log:
        log_path("volterra", "volterra_convergence"),
    benchmark:
        bench_path("volterra", "volterra_convergence")
    threads: 2
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/volterra_convergence.py"


rule volterra_orifice:
    """Orifice flow of (3.30) and (3.26) over spool position and cylinder pressure, and the simulated working ranges per amplitude (Fig. 3.8 data)"""
    message:
        "Volterra: orifice flow (3.26)/(3.30) over spool position and pressure, working ranges"
    input:
        table=ACT["table"],
        sweeps=[VOL_SWEEP.format(orifice=VOL_SIM, amp=a) for a in VOL_AMPS],
    output:
        f"{RESULTS}/volterra/orifice_map.h5",
    params:
        science=digest({"inner_loop": ACT["inner_loop"], "k_tanh_per_m": VOL["k_tanh_per_m"]}),
        code=code_hash("volterra_orifice.py"),
    log:
        log_path("volterra", "volterra_orifice"),
    benchmark:
        bench_path("volterra", "volterra_orifice")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/volterra_orifice.py"


_VOL_FIG_INPUTS = {
    "3.1": {"sweep": VOL_SWEEP.format(orifice="sharp" if "sharp" in VOL_ORIFICES else VOL_SIM,
                                      amp=VOL_REPORT_AMP)},
    "3.5": {"gfrf": rules.volterra_gfrf.output[0]},
    "3.6": {"spectra": rules.volterra_spectra.output[0],
            "sweeps": [VOL_SWEEP.format(orifice=VOL_SIM, amp=a) for a in VOL_AMPS],
            **({"sharp": VOL_SWEEP.format(orifice="sharp", amp=VOL_REPORT_AMP)}
               if "sharp" in VOL_ORIFICES and VOL_SIM != "sharp" else {})},
    "3.7": {"spectra": rules.volterra_spectra.output[0],
            "sweeps": [VOL_SWEEP.format(orifice=VOL_SIM, amp=a) for a in VOL_AMPS]},
    "3.8": {"orifice": rules.volterra_orifice.output[0]},
    "orders": {"errors": rules.volterra_errors.output.h5},
}
_VOL_FIG_NAMES = {"3.1": "fig_3_1_output_dft", "3.5": "fig_3_5_gfrfs",
                  "3.6": "fig_3_6_spectra", "3.7": "fig_3_7_fundamental",
                  "3.8": "fig_3_8_orifice", "orders": "volterra_order_errors"}
_VOL_FIG_SUB = {"3.1": "Analytic spectra", "3.5": "Analytic GFRFs", "3.6": "Analytic spectra",
                "3.7": "Analytic spectra", "3.8": "Orifice", "orders": "Analytic spectra"}

for _fig, _name in _VOL_FIG_NAMES.items():

    rule:
        """Volterra figure (thesis Figs. 3.1, 3.5-3.8; order errors) drawn from the artifacts"""
        name:
            f"plot_volterra_{_fig.replace('.', '_')}"
        message:
            f"Volterra: Fig. {_fig}"
        input:
            **_VOL_FIG_INPUTS[_fig],
        output:
            report(
                f"{RESULTS}/volterra/{_name}.png",
                caption=(f"../report/fig_{_fig.replace('.', '_')}.rst" if _fig[0].isdigit()
                         else f"../report/{_name}.rst"),
                category="Chapter 3: actuator",
                subcategory=_VOL_FIG_SUB[_fig],
            ),
        params:
            figure=_fig,
            science=digest({"report_amplitude_mm": VOL["spectra"]["report_amplitude_mm"]}),
            code=code_hash("plot_volterra.py"),
        log:
            log_path("volterra", f"plot_volterra_{_fig.replace('.', '_')}"),
        benchmark:
            bench_path("volterra", f"plot_volterra_{_fig.replace('.', '_')}")
        conda:
            "../envs/camless.yaml"
        script:
            "../scripts/plot_volterra.py"


rule claims_volterra:
    """Thesis claims of sec. 3.3.2 computed from the Volterra artifacts"""
    message:
        "Volterra: thesis claims of sec. 3.3.2 from the artifacts"
    input:
        gfrf=rules.volterra_gfrf.output[0],
        spectra=rules.volterra_spectra.output[0],
        errors=rules.volterra_errors.output.h5,
        sweeps=[VOL_SWEEP.format(orifice=VOL_SIM, amp=a) for a in VOL_AMPS],
    output:
        f"{RESULTS}/volterra/claims.h5",
    params:
        science=digest({"report_amplitude_mm": VOL["spectra"]["report_amplitude_mm"]}),
        code=code_hash("claims_volterra.py"),
    log:
        log_path("volterra", "claims"),
    benchmark:
        bench_path("volterra", "claims")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/claims_volterra.py"


ALL_TARGETS.extend(f"{RESULTS}/volterra/{n}.png" for n in _VOL_FIG_NAMES.values())
ALL_TARGETS.extend(rules.volterra_convergence.output)
ALL_TARGETS.extend(rules.volterra_errors.output)
ALL_TARGETS.extend([rules.volterra_gfrf.output[0], rules.volterra_spectra.output[0],
                    rules.volterra_orifice.output[0]])
ALL_TARGETS.extend(sorted({VOL_SWEEP.format(orifice=VOL_SIM, amp=a) for a in VOL_AMPS}
                          | {VOL_SWEEP.format(orifice=o, amp=VOL_REPORT_AMP) for o in VOL_ORIFICES}))
CLAIM_STRANDS.append("volterra")
