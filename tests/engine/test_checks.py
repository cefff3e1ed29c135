"""Cross-field config checks: the shipped config passes, bad input names its keys."""

import copy
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from camless.config import ConfigError, load_schema, validate_config
from camless.engine.checks import check_engine_config

ROOT = Path(__file__).resolve().parents[2]
CONFIG = yaml.safe_load((ROOT / "config.yaml").read_text())
SCHEMA = load_schema(ROOT / "workflow/schemas/config.schema.yaml")


def _validate(cfg):
    validate_config(cfg, SCHEMA, [lambda c: check_engine_config(c, ROOT)])


def _set(cfg, dotted, value):
    *head, last = dotted.split(".")
    node = cfg
    for key in head:
        node = node[key]
    node[last] = value


def test_shipped_config_passes():
    assert list(check_engine_config(CONFIG, ROOT)) == []
    _validate(copy.deepcopy(CONFIG))


BAD = [
    ("engine.valves.intake_1.open_cad", 185.0, ["engine.valves.intake_1.open_cad",
                                                "engine.valves.intake_1.close_cad"]),
    ("engine.valves.exhaust_2.close_cad", -170.0, ["engine.valves.exhaust_2.close_cad",
                                                   "open_cad < close_cad"]),
    ("engine.valves.intake_2.ramp_cad", 80.0, ["engine.valves.intake_2.ramp_cad",
                                               "2 ramp_cad <= close_cad - open_cad"]),
    ("engine.valves.exhaust_1.max_lift_mm", 0.0, ["engine.valves.exhaust_1.max_lift_mm", "> 0"]),
    ("engine.valves.intake_1.diameter_mm", -34.0, ["engine.valves.intake_1.diameter_mm", "> 0"]),
    ("engine.initial.T_K", 1.0e5, ["engine.initial.T_K", "<= 4000"]),
    ("engine.manifold.p_im_Pa", 1.0e9, ["engine.manifold.p_im_Pa", "<= 50000000"]),
    ("engine.manifold.T_wall_K", -5.0, ["engine.manifold.T_wall_K", ">= 150"]),
    ("engine.initial.theta_cad", -150.0, ["engine.valves.exhaust_1", "engine.initial.theta_cad",
                                          "inside the window"]),
    ("engine.calibration.window_cad", [100.0, 50.0], ["engine.calibration.window_cad"]),
    ("engine.calibration.other_windows_cad", [[-200.0, 600.0]],
     ["engine.calibration.other_windows_cad[0]", "inside the simulated window"]),
    ("engine.sensitivity.ramp_cad_range", [30.0, 90.0], ["engine.sensitivity.ramp_cad_range",
                                                         "90"]),
    ("engine.sensitivity.n_ramps", 0, ["engine.sensitivity.n_ramps", ">= 1"]),
    ("engine.table", "data/engine/missing.csv", ["engine.table", "does not exist"]),
    ("engine.twozone.ev_inflow_zone", "both", ["engine.twozone.ev_inflow_zone"]),
    ("engine.manifold.p_im_Pa", 95000.0, ["engine.manifold.p_im_Pa", "p_im = 55000 Pa",
                                          "Table 2.1"]),
    ("engine.speed_rpm", 3000.0, ["engine.speed_rpm", "N = 1500 rpm"]),
    ("engine.valves.exhaust_2.diameter_mm", 32.0, ["engine.valves.exhaust_2.diameter_mm",
                                                   "D_ev = 30 mm"]),
    ("engine.valves.intake_3", {}, ["engine.valves.intake_3"]),
]


@pytest.mark.parametrize(("key", "value", "needles"), BAD, ids=[b[0] for b in BAD])
def test_bad_config_names_keys(key, value, needles):
    cfg = copy.deepcopy(CONFIG)
    _set(cfg, key, value)
    with pytest.raises(ConfigError) as err:
        _validate(cfg)
    for needle in needles:
        assert needle in str(err.value)


def test_study_shift_that_breaks_a_valve_is_caught():
    cfg = copy.deepcopy(CONFIG)
    cfg["engine"]["studies"]["intake_sync"]["cases"]["asynchronous"]["open_shift_cad"] = 140.0
    msgs = list(check_engine_config(cfg, ROOT))
    assert any("engine.studies.intake_sync.cases.asynchronous" in m and "intake_2" in m
               for m in msgs)


@pytest.mark.slow
def test_snakemake_stops_before_any_job(tmp_path):
    cfg = copy.deepcopy(CONFIG)
    cfg["engine"]["valves"]["intake_1"]["close_cad"] = 20.0
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(cfg))
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--cores", "1",
                           "--configfile", str(bad)], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode != 0
    assert "engine.valves.intake_1.close_cad" in proc.stdout + proc.stderr
