"""Shared fixtures: the synthetic optical engine of config.yaml and the engine's eta sweep."""

from __future__ import annotations

import copy
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml

from camless.engine.params import model_from_config
from camless.engine.solver import SolverOptions, output_grid
from camless.engine.studies import eta_sweep
from camless.engine.twozone import simulate_two_zone
from camless.imaging.chain import calibrate_routes, segment_stack
from camless.imaging.eta_calibration import model_table
from camless.imaging.params import (
    calibration_from_config,
    camera_from_config,
    scene_from_config,
    segmentation_from_config,
    view_from_config,
)
from camless.imaging.render import render, zone_states

ROOT = Path(__file__).resolve().parents[2]
CONFIG = yaml.safe_load((ROOT / "config.yaml").read_text())
#: a wider sweep than the workflow's, so that eta = 32 lies inside and the temperature route's
#: bias is not cut at an edge
SWEEP_ETAS = np.arange(0.0, 57.0, 4.0)


def imaging_config() -> dict:
    return copy.deepcopy(CONFIG["imaging"])


class Engine:
    """The engine model, its eta sweep at the imaged angles and a renderer of frame sets."""

    def __init__(self):
        eng = CONFIG["engine"]
        self.model = model_from_config(eng, ROOT)
        self.opts = SolverOptions.from_config(eng["solver"])
        self.theta = output_grid(self.model, 1.0)
        img = imaging_config()
        self.syn = img["synthetic"]
        self.angles = np.array(self.syn["angles_cad"], float)
        runs = eta_sweep(self.model, SWEEP_ETAS, self.opts, self.theta)
        self.table = model_table(self.theta, SWEEP_ETAS, [r.T1_K for r in runs],
                                 [r.T2_K for r in runs], [r.V1_m3 for r in runs],
                                 runs[0].V_cyl_m3, self.angles)
        self.T2 = runs[0].T2_K
        self.view = view_from_config(self.syn, ROOT / eng["table"])
        self.proc = segmentation_from_config(img["processing"])
        self.calib = calibration_from_config(img["calibration"])
        self._zones = {}

    def zones(self, eta):
        if eta not in self._zones:
            r = simulate_two_zone(self.model, eta, self.theta, self.opts, flows=False)
            self._zones[eta] = zone_states(r, self.angles, self.model.geometry)
        return self._zones[eta]

    def frames(self, eta=8.0, front_mm=0.0, seed=1, n_cycles=None, **scene):
        sc = replace(scene_from_config(self.syn["scene"]), front_mm=front_mm, **scene)
        return render(self.view, sc, camera_from_config(self.syn["camera"]), self.zones(eta),
                      n_cycles or int(self.syn["n_cycles"]),
                      int(self.syn["n_background_cycles"]), seed)

    def chain(self, fs):
        seg = segment_stack(fs.frames, fs.crank_angle_cad, fs.window_mask, fs.exclusion_mask,
                            self.proc, self.calib, fs.background, fs.background_crank_angle_cad)
        T2 = np.interp(fs.crank_angle_cad, self.theta, self.T2)
        routes, zi, thermo = calibrate_routes(fs.crank_angle_cad, seg, self.table, self.calib, T2,
                                              fs.cycle)
        return seg, routes, zi, thermo


@pytest.fixture(scope="session")
def engine() -> Engine:
    return Engine()


@pytest.fixture(scope="session")
def default_run(engine):
    """The default synthetic frames (true eta 8, sharp front) through the whole chain."""
    fs, truth = engine.frames()
    return (fs, truth) + engine.chain(fs)
