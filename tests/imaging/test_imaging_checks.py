"""Cross-field checks of the imaging section."""

import copy
from pathlib import Path

import yaml

from camless.imaging.checks import check_imaging_config

ROOT = Path(__file__).resolve().parents[2]
CONFIG = yaml.safe_load((ROOT / "config.yaml").read_text())


def _msgs(mutate):
    cfg = copy.deepcopy(CONFIG)
    mutate(cfg)
    return list(check_imaging_config(cfg, ROOT))


def test_shipped_config_is_clean():
    assert _msgs(lambda c: None) == []


def test_bad_settings_are_named():
    def user(c):
        c["imaging"]["source"] = "user"
    assert any("imaging.user.path" in m for m in _msgs(user))

    def big(c):
        c["imaging"]["synthetic"]["n_cycles"] = 100
        c["imaging"]["synthetic"]["width_px"] = 1280
        c["imaging"]["synthetic"]["height_px"] = 1024
    assert any("pixels in all" in m for m in _msgs(big))

    def soot(c):
        c["imaging"]["synthetic"]["scene"]["eps_sparse"] = 0.6
    assert any("eps_sparse" in m for m in _msgs(soot))

    def eta(c):
        c["imaging"]["synthetic"]["true_eta"] = 50.0
    assert any("outside the eta sweep" in m for m in _msgs(eta))

    def window(c):
        c["imaging"]["synthetic"]["pixel_mm"] = 0.2
    assert any("window (Table 2.1)" in m for m in _msgs(window))
