# Imaging strand, thesis sec. 2.3.2: IR frames (synthetic from the two-zone model at a known eta,
# or the user's) -> median filter + K-means (2.30) -> N(theta), in-situ Planck fit (2.32) ->
# eta by the thesis's temperature route and by the area routes -> (optionally) the valve-timing
# studies of engine.smk; Figs. 2.8, 2.10, 2.11, a peer table, claims.

IMG = config["imaging"]
IMG_SYNTHETIC = IMG["source"] == "synthetic"
# What the frames are a function of (the synthetic engine needs the engine model too).
IMG_FRAMES_SCIENCE = (
    {"synthetic": IMG["synthetic"], "model": ENG_MODEL}
    if IMG_SYNTHETIC
    else {"user": IMG["user"]}
)


# The ground truth, for the stages that score against it (synthetic frames only).
IMG_TRUTH = {"truth": f"{RESULTS}/imaging/truth.h5"} if IMG_SYNTHETIC else {}
# The user's frames file and, for a CSV manifest, its mask images.
IMG_USER_INPUTS = {"frames": IMG["user"]["path"]} | (
    {"window_mask": IMG["user"]["window_mask"], "exclusion_mask": IMG["user"]["exclusion_mask"]}
    if IMG["user"]["path"].endswith(".csv")
    else {}
)


if IMG_SYNTHETIC:

    rule imaging_frames:
        """Synthetic IR frames from the two-zone model at the true eta, eqs. (2.29), (2.31)"""
        message:
            "Imaging: synthetic IR frames at eta = {IMG[synthetic][true_eta]}, "
            "{IMG[synthetic][n_cycles]} cycles x {IMG[synthetic][angles_cad]} CAD (sec. 2.3.2)"
        input:
            table=ENG["table"],
            calibration=rules.engine_calibration.output[0],
        output:
            frames=f"{RESULTS}/imaging/frames.h5",
            truth=f"{RESULTS}/imaging/truth.h5",
        params:
            science=IMG_FRAMES_SCIENCE,
            code=code_hash("imaging_frames.py"),
        log:
            log_path("imaging", "frames"),
        benchmark:
            bench_path("imaging", "frames")
        conda:
            "../envs/camless.yaml"
        script:
            "../scripts/imaging_frames.py"

else:

    rule imaging_import:
        """User IR frames (HDF5 stack or CSV manifest of images), validated"""
        message:
            "Imaging: import and validate the user's frames {IMG[user][path]}"
        input:
            **IMG_USER_INPUTS,
        output:
            frames=f"{RESULTS}/imaging/frames.h5",
        params:
            science=IMG_FRAMES_SCIENCE,
            code=code_hash("imaging_import.py"),
        log:
            log_path("imaging", "import"),
        benchmark:
            bench_path("imaging", "import")
        conda:
            "../envs/camless.yaml"
        script:
            "../scripts/imaging_import.py"


rule imaging_segmentation:
    """Median filter, exclusion, beta-weighted K-means of (2.30); mixed-zone area fractions"""
    message:
        "Imaging: median filter and K-means (2.30), beta = {IMG[processing][beta]} (Fig. 2.8)"
    input:
        frames=f"{RESULTS}/imaging/frames.h5",
    output:
        f"{RESULTS}/imaging/segmentation.h5",
    params:
        science={"processing": IMG["processing"],
                 "front": pick(IMG["calibration"], "front_band_px", "level_radius_px")},
        code=code_hash("imaging_segmentation.py"),
    log:
        log_path("imaging", "segmentation"),
    benchmark:
        bench_path("imaging", "segmentation")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/imaging_segmentation.py"


rule imaging_eta_calibration:
    """N(theta), in-situ Planck fit (2.32), eta by the temperature and area routes"""
    message:
        "Imaging: eta calibration against the eta sweep, temperature and area routes "
        "(Figs. 2.10, 2.11)"
    input:
        segmentation=rules.imaging_segmentation.output[0],
        eta_sweep=rules.engine_eta_sweep.output[0],
    output:
        f"{RESULTS}/imaging/eta_calibration.h5",
    params:
        science={"calibration": IMG["calibration"]},
        code=code_hash("imaging_eta_calibration.py"),
    log:
        log_path("imaging", "eta_calibration"),
    benchmark:
        bench_path("imaging", "eta_calibration")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/imaging_eta_calibration.py"


rule imaging_peers:
    """Segmentation accuracy (adjusted Rand index) and time: thesis cost, cv2.kmeans, SLIC"""
    message:
        "Imaging: thesis cost (2.30) beside cv2.kmeans and scikit-image SLIC (ARI, time)"
    input:
        **IMG_TRUTH,
        frames=f"{RESULTS}/imaging/frames.h5",
        segmentation=rules.imaging_segmentation.output[0],
    output:
        h5=f"{RESULTS}/imaging/peers.h5",
        csv=report(
            f"{RESULTS}/imaging/peers.csv",
            caption="../report/imaging_peers.rst",
            category="Chapter 2: imaging",
            subcategory="Segmentation",
        ),
        timing=report(
            f"{RESULTS}/benchmarks/imaging/peers_timing.tsv",
            caption="../report/imaging_peers_timing.rst",
            category="Chapter 2: imaging",
            subcategory="Segmentation",
        ),
    params:
        science={"processing": IMG["processing"], "peers": IMG["peers"]},
        code=code_hash("imaging_peers.py"),
    log:
        log_path("imaging", "peers"),
    benchmark:
        bench_path("imaging", "peers")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/imaging_peers.py"


rule plot_imaging:
    """Figs. 2.8 (raw and segmented), 2.10 (normalized intensities), 2.11 (zone temperatures)"""
    message:
        "Imaging: Figs. 2.8, 2.10, 2.11"
    input:
        **IMG_TRUTH,
        frames=f"{RESULTS}/imaging/frames.h5",
        segmentation=rules.imaging_segmentation.output[0],
        eta_calibration=rules.imaging_eta_calibration.output[0],
    output:
        fig_2_8=report(
            f"{RESULTS}/imaging/fig_2_8_segmentation.png",
            caption="../report/fig_2_8.rst",
            category="Chapter 2: imaging",
            subcategory="Segmentation",
        ),
        fig_2_10=report(
            f"{RESULTS}/imaging/fig_2_10_intensity.png",
            caption="../report/fig_2_10.rst",
            category="Chapter 2: imaging",
            subcategory="Thermometry",
        ),
        fig_2_11=report(
            f"{RESULTS}/imaging/fig_2_11_temperature.png",
            caption="../report/fig_2_11.rst",
            category="Chapter 2: imaging",
            subcategory="Thermometry",
        ),
    params:
        angles_cad=[40.0, 50.0, 60.0, 70.0],
        code=code_hash("plot_imaging.py"),
    log:
        log_path("imaging", "plot"),
    benchmark:
        bench_path("imaging", "plot")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/plot_imaging.py"


rule claims_imaging:
    """Imaging claims: eta recovered by each route against the true eta; the thesis's eta = 8"""
    message:
        "Imaging: thesis claims from the artifacts"
    input:
        **IMG_TRUTH,
        eta_calibration=rules.imaging_eta_calibration.output[0],
        peers=rules.imaging_peers.output.h5,
    output:
        f"{RESULTS}/imaging/claims.h5",
    params:
        code=code_hash("claims_imaging.py"),
    log:
        log_path("imaging", "claims"),
    benchmark:
        bench_path("imaging", "claims")
    conda:
        "../envs/camless.yaml"
    script:
        "../scripts/claims_imaging.py"


ALL_TARGETS.extend(rules.plot_imaging.output)
ALL_TARGETS.extend(rules.imaging_peers.output)
ALL_TARGETS.append(rules.imaging_eta_calibration.output[0])
if IMG_SYNTHETIC:
    ALL_TARGETS.extend(rules.imaging_frames.output)
CLAIM_STRANDS.append("imaging")
