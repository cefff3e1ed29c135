# Identification strand, thesis section 3.4: sine-sweep records (the measurement stand-in, or the
# user's) -> harmonics with noise -> SK on T(jw) = G(jw)/G(-jw) -> Wiener and Hammerstein models
# (3.48)-(3.78) -> their GFRFs (3.50)/(3.51), and spectra against the measurements and the
# analytic Volterra model -> Figs. 3.10-3.12, claims.  Plant and operating point from
# `actuator:`, the analytic model's settings and the GFRF grid from `volterra:`, everything else
# from `identification:`.

IDC = config["identification"]
IDC_SYNTHETIC = IDC["records"]["source"] == "synthetic"
IDC_RECORDS = (f"{RESULTS}/identification/records.h5" if IDC_SYNTHETIC
               else IDC["records"]["user_path"])


if IDC_SYNTHETIC:

    rule identification_experiment:
        """Synthetic sine sweep on the stand-in: friction, leakage, parameter error, Table 3.2 sensor chain (sec. 3.4.3)"""
        message:
            "Identification: synthetic experiment, {IDC[experiment][n_frequencies]} tones x A = {IDC[experiment][amplitudes_mm]} mm"
        input:
            table=ACT["table"],
        output:
            records=f"{RESULTS}/identification/records.h5",
            truth=f"{RESULTS}/identification/experiment_truth.h5",
        params:
            science={
                "inner_loop": ACT["inner_loop"],
                "k_tanh_per_m": VOL["k_tanh_per_m"],
                "seed": IDC["seed"],
                "experiment": IDC["experiment"],
            },
            code=code_hash("identification_experiment.py"),
        log:
            log_path("identification", "experiment"),
        benchmark:
            bench_path("identification", "experiment")
        threads: 2
        conda:
            "../envs/camless.yaml"
        script:
            "../scripts/identification_experiment.py"


rule identification_harmonics:
    """Checked records -> DC and harmonics 1..4 over whole periods with noise estimates (3.52)"""
    message:
        "Identification: harmonics of {input.records}"
    input:
        records=IDC_RECORDS,
    output:
        f"{RESULTS}/identification/harmonics.h5",
    params:
        science={"harmonics": IDC["harmonics"]},
        code=code_hash("identification_harmonics.py"),
    log:
        log_path("identification", "harmonics"),
    benchmark:
        bench_path("identification", "harmonics")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/identification_harmonics.py"


rule identification_fit:
    """Shared linear block by SK on the phase (3.65)-(3.75), order by held-out tones, static blocks (3.76)-(3.78)"""
    message:
        "Identification: Wiener and Hammerstein models (orders n + m <= {IDC[fit][max_degree]})"
    input:
        harmonics=rules.identification_harmonics.output[0],
    output:
        f"{RESULTS}/identification/identified.h5",
    params:
        science={"fit": IDC["fit"]},
        code=code_hash("identification_fit.py"),
    log:
        log_path("identification", "fit"),
    benchmark:
        bench_path("identification", "fit")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/identification_fit.py"


rule identification_spectra:
    """Identified (3.53)-(3.62) and analytic (3.10)-(3.11) harmonic spectra against the measurements"""
    message:
        "Identification: predicted vs measured harmonic spectra, per harmonic and per model"
    input:
        harmonics=rules.identification_harmonics.output[0],
        identified=rules.identification_fit.output[0],
        table=ACT["table"],
    output:
        f"{RESULTS}/identification/spectra.h5",
    params:
        science={
            "inner_loop": ACT["inner_loop"],
            "volterra": {**pick(VOL, "k_tanh_per_m", "order"),
                         "max_tail_ratio": VOL["spectra"]["max_tail_ratio"]},
            "holdout_every": IDC["fit"]["holdout_every"],
        },
        code=code_hash("identification_spectra.py"),
    log:
        log_path("identification", "spectra"),
    benchmark:
        bench_path("identification", "spectra")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/identification_spectra.py"


rule identification_gfrf:
    """GFRFs (3.50)/(3.51) of the identified Wiener and Hammerstein models: H1, H2 grid, H3 slice on Fig. 3.5's axes"""
    message:
        "Identification: GFRFs H1, H2, H3 slice of the identified models on a {VOL[gfrf][n_grid]}^2 grid"
    input:
        identified=rules.identification_fit.output[0],
    output:
        f"{RESULTS}/identification/gfrf.h5",
    params:
        science={
            "spectra": VOL_GRID,
            "gfrf": pick(VOL["gfrf"], "grid_f_max_Hz", "n_grid", "h3_f3_Hz"),
        },
        code=code_hash("identification_gfrf.py"),
    log:
        log_path("identification", "gfrf"),
    benchmark:
        bench_path("identification", "gfrf")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/identification_gfrf.py"


ALL_TARGETS.extend(rules.identification_spectra.output)
ALL_TARGETS.extend(rules.identification_gfrf.output)
if IDC_SYNTHETIC:
    ALL_TARGETS.extend(rules.identification_experiment.output)


# figure -> (file name, caption, inputs)
_IDC_FIGS = {
    "3.10": ("fig_3_10_wiener_gfrfs", "fig_3_10",
             {"gfrf": rules.identification_gfrf.output[0]}),
    "3.11": ("fig_3_11_hammerstein_gfrfs", "fig_3_11",
             {"gfrf": rules.identification_gfrf.output[0]}),
    "3.12": ("fig_3_12_spectra", "fig_3_12",
             {"spectra": rules.identification_spectra.output[0]}),
    "validation": ("order_validation", "identification_validation",
                   {"identified": rules.identification_fit.output[0]}),
}

for _fig, (_name, _caption, _inputs) in _IDC_FIGS.items():

    rule:
        """Figs. 3.10, 3.11 (GFRFs (3.50)/(3.51) from gfrf.h5, on Fig. 3.5's axes), 3.12 (spectra) or the order-validation curve"""
        name:
            f"plot_identification_{_fig.replace('.', '_')}"
        message:
            f"Identification: {_name}"
        input:
            **_inputs,
        output:
            report(
                f"{RESULTS}/identification/{_name}.png",
                caption=f"../report/{_caption}.rst",
                category="Chapter 3: actuator",
                subcategory="Identified models",
            ),
        params:
            figure=_fig,
            code=code_hash("plot_identification.py"),
        log:
            log_path("identification", f"plot_{_fig.replace('.', '_')}"),
        benchmark:
            bench_path("identification", f"plot_{_fig.replace('.', '_')}")
        conda:
            "../envs/camless.yaml"
        script:
            "../scripts/plot_identification.py"


ALL_TARGETS.extend(f"{RESULTS}/identification/{n}.png" for n, _, _ in _IDC_FIGS.values())


rule claims_identification:
    """Claims of sec. 3.4.3 (Fig. 3.12 comparisons, recovery of known block models) from the artifacts"""
    message:
        "Identification: thesis claims of sec. 3.4.3 from the artifacts"
    input:
        spectra=rules.identification_spectra.output[0],
        harmonics=rules.identification_harmonics.output[0],
        identified=rules.identification_fit.output[0],
    output:
        f"{RESULTS}/identification/claims.h5",
    params:
        science={"fit": IDC["fit"], "seed": IDC["seed"]},
        code=code_hash("claims_identification.py"),
    log:
        log_path("identification", "claims"),
    benchmark:
        bench_path("identification", "claims")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/claims_identification.py"


CLAIM_STRANDS.append("identification")
