"""User-format frames through the workflow: snakemake on a temporary copy of the repository.

Writes a small HDF5 stack in the documented user format (rendered by the synthetic engine at
eta = 16, 2 cycles x 5 angles, 160 x 120 pixels, no background frames), a CSV-manifest variant
for the import stage, selects them with ``imaging.source: user`` and runs the imaging stages and
the valve-timing study fed by the calibrated eta (``engine.twozone.eta_source: imaging``).
"""

import shutil
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import cv2
import h5py
import numpy as np
import pytest
import yaml

from camless.artifacts import read_artifact
from camless.imaging.params import camera_from_config, scene_from_config

REPO = Path(__file__).resolve().parents[2]
SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))
IGNORE = shutil.ignore_patterns(".venv", ".git", "results", ".snakemake", "__pycache__",
                                ".pytest_cache", ".ruff_cache", "*.egg-info", ".benchmarks")

pytestmark = pytest.mark.workflow


def _run(workdir, *args):
    proc = subprocess.run([SNAKEMAKE, "--cores", "2", *args], cwd=workdir, capture_output=True,
                          text=True, timeout=900)
    if proc.returncode != 0:
        raise AssertionError(f"snakemake failed:\n{proc.stdout[-4000:]}\n{proc.stderr[-4000:]}")
    return proc.stdout + proc.stderr


def _user_frames(engine, path):
    from camless.imaging.optics import ViewGeometry
    from camless.imaging.render import render

    v = engine.view
    view = ViewGeometry(160, 120, 0.6, v.bore_mm, v.window_diameter_mm, v.intake_diameter_mm,
                        v.exhaust_diameter_mm, v.intake_centers_mm, v.exhaust_centers_mm,
                        v.spark_center_mm, v.spark_radius_mm, v.exclusion_radius_mm)
    scene = replace(scene_from_config(engine.syn["scene"]), structure_length_mm=10.0)
    fs, _ = render(view, scene, camera_from_config(engine.syn["camera"]), engine.zones(16.0),
                   2, 0, 3)
    with h5py.File(path, "w") as h5:
        h5["frames"] = fs.frames
        h5["crank_angle_cad"] = fs.crank_angle_cad
        h5["cycle"] = fs.cycle
        h5["window_mask"] = fs.window_mask.astype(np.uint8)
        h5["exclusion_mask"] = fs.exclusion_mask.astype(np.uint8)
    return fs


def test_user_frames_run_through_the_workflow(engine, tmp_path):
    work = tmp_path / "repo"
    shutil.copytree(REPO, work, ignore=IGNORE)
    (work / "user").mkdir()
    fs = _user_frames(engine, work / "user/frames.h5")
    over = {"imaging": {"source": "user", "user": {"path": "user/frames.h5", "window_mask": "",
                                                   "exclusion_mask": ""}},
            "engine": {"twozone": {"eta_source": "imaging"}}}
    (work / "user.yaml").write_text(yaml.safe_dump(over))
    targets = ["results/imaging/claims.h5", "results/imaging/fig_2_11_temperature.png",
               "results/engine/study_intake_timing.h5"]
    _run(work, *targets, "--configfile", "config.yaml", "user.yaml")
    fr = read_artifact(work / "results/imaging/frames.h5", stage="imaging_import",
                       require=["frames"])
    assert np.array_equal(fr["frames"], fs.frames)
    assert not (work / "results/imaging/truth.h5").exists()
    ec = read_artifact(work / "results/imaging/eta_calibration.h5",
                       stage="imaging_eta_calibration", require=["eta"])
    study = read_artifact(work / "results/engine/study_intake_timing.h5", stage="engine_study",
                          require=["eta", "eta_source"])
    assert float(study["eta"]) == float(ec["eta"])
    assert "imaging" in str(study["eta_source"])
    assert abs(float(ec["eta"]) - 16.0) < 6.0    # coarse frames, 2 cycles: a loose check
    # the same frames as a CSV manifest of PNG files import to the same stack
    rows = ["file,crank_angle_cad,cycle"]
    for k, f in enumerate(fs.frames):
        cv2.imwrite(str(work / f"user/f{k:02d}.png"), f)
        rows.append(f"f{k:02d}.png,{fs.crank_angle_cad[k]},{fs.cycle[k]}")
    (work / "user/manifest.csv").write_text("\n".join(rows) + "\n")
    cv2.imwrite(str(work / "user/window.png"), fs.window_mask.astype(np.uint8) * 255)
    cv2.imwrite(str(work / "user/exclusion.png"), fs.exclusion_mask.astype(np.uint8) * 255)
    over["imaging"]["user"] = {"path": "user/manifest.csv", "window_mask": "user/window.png",
                               "exclusion_mask": "user/exclusion.png"}
    (work / "user.yaml").write_text(yaml.safe_dump(over))
    _run(work, "results/imaging/frames.h5", "--configfile", "config.yaml", "user.yaml")
    fr2 = read_artifact(work / "results/imaging/frames.h5", stage="imaging_import",
                        require=["frames", "window_mask"])
    assert np.array_equal(fr2["frames"], fs.frames)
    assert np.array_equal(fr2["window_mask"].astype(bool), fs.window_mask)
    # a broken user file stops before anything is written, naming file and frame
    with h5py.File(work / "user/frames.h5", "r+") as h5:
        h5["crank_angle_cad"][3] = np.nan
    over["imaging"]["user"] = {"path": "user/frames.h5", "window_mask": "",
                               "exclusion_mask": ""}
    (work / "user.yaml").write_text(yaml.safe_dump(over))
    proc = subprocess.run([SNAKEMAKE, "--cores", "1", "results/imaging/frames.h5",
                           "--forcerun", "imaging_import", "--configfile", "config.yaml",
                           "user.yaml"], cwd=work, capture_output=True, text=True, timeout=600)
    assert proc.returncode != 0
    log = (work / "results/logs/imaging/import.log").read_text()
    assert "user/frames.h5: frame 3: crank angle missing" in log
