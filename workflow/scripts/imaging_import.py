"""The user's IR frames (HDF5 stack or CSV manifest of images), validated
-> results/imaging/frames.h5 (the same layout as the synthetic frames)."""

from camless.artifacts import Data, write_artifact
from camless.imaging.byo import load_user_frames
from camless.runlog import stage_log

with stage_log(snakemake.log[0], snakemake.rule) as log:
    science = dict(snakemake.params.science)
    inp = snakemake.input
    fs = load_user_frames(inp.frames, inp.get("window_mask", ""), inp.get("exclusion_mask", ""))
    log.info("%d frames of %s at %s CAD", fs.frames.shape[0], fs.frames.shape[1:],
             sorted(set(fs.crank_angle_cad.tolist())))
    write_artifact(
        snakemake.output.frames, stage=snakemake.rule, params=science,
        code_sha256=snakemake.params.code,
        data={
            "frames": Data(fs.frames, "counts", "user IR frames (n, height, width)"),
            "crank_angle_cad": Data(fs.crank_angle_cad, "CAD", "crank angle of each frame"),
            "cycle": Data(fs.cycle, "1", "cycle number of each frame"),
            "window_mask": Data(fs.window_mask, "", "pixels inside the optical window"),
            "exclusion_mask": Data(fs.exclusion_mask, "", "pixels excluded"),
            "background": Data(fs.background, "counts", "gas-free frames (may be empty)"),
            "background_crank_angle_cad": Data(fs.background_crank_angle_cad, "CAD",
                                               "crank angle of each gas-free frame"),
            "pixel_mm": Data(float("nan"), "mm", "pixel size (not given)"),
        },
    )
