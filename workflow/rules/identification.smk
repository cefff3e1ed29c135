# Identification strand, thesis section 3.4: sine-sweep records (the measurement stand-in, or the
# user's) -> harmonics with noise -> SK on T(jw) = G(jw)/G(-jw) -> Wiener and Hammerstein models
# (3.48)-(3.78) -> spectra against the measurements and the analytic Volterra model -> Figs.
# 3.10-3.12, claims.  Plant and operating point from `actuator:`, the analytic model's settings
# and the GFRF grid from `volterra:`, everything else from `identification:`.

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


ALL_TARGETS.extend(rules.identification_spectra.output)
if IDC_SYNTHETIC:
    ALL_TARGETS.extend(rules.identification_experiment.output)
