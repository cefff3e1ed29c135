"""Invalid configurations stop the run before any job, naming the key and what is allowed."""

import copy
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from camless.config import ConfigError, load_schema, validate_config
from camless.config.registry import cross_checks

REPO = Path(__file__).resolve().parents[2]
SCHEMA = load_schema(REPO / "workflow/schemas/config.schema.yaml")
CONFIG = yaml.safe_load((REPO / "config.yaml").read_text())


def _checks():
    """The cross-field checks the Snakefile runs (see workflow/rules/common.smk)."""
    return cross_checks(REPO)


def _set(cfg, dotted, value):
    *head, last = dotted.split(".")
    node = cfg
    for key in head:
        node = node[key]
    if value is _DELETE:
        del node[last]
    else:
        node[last] = value


_DELETE = object()

# (dotted key to change, new value, substrings the message must contain)
BAD = [
    # wrong types
    ("actuator.inner_loop.k_st_A_per_m", "100", ["actuator.inner_loop.k_st_A_per_m", "number"]),
    ("actuator.inner_loop.x_peq_mm", None, ["actuator.inner_loop.x_peq_mm", "number"]),
    ("actuator.h1.n_frequencies", 99.5, ["actuator.h1.n_frequencies", "integer"]),
    ("actuator.h1.n_frequencies", "many", ["actuator.h1.n_frequencies", "integer"]),
    ("actuator.table", 3, ["actuator.table", "string"]),
    ("actuator.inner_loop", [1, 2], ["actuator.inner_loop", "object"]),
    ("actuator.h1", "1-100 Hz", ["actuator.h1", "object"]),
    # out of range
    ("actuator.inner_loop.k_st_A_per_m", 0, ["actuator.inner_loop.k_st_A_per_m", "> 0"]),
    ("actuator.inner_loop.k_st_A_per_m", -5.0, ["actuator.inner_loop.k_st_A_per_m", "> 0"]),
    ("actuator.inner_loop.k_st_A_per_m", 1e6, ["actuator.inner_loop.k_st_A_per_m", "<= 10000"]),
    ("actuator.inner_loop.x_peq_mm", 0.0, ["actuator.inner_loop.x_peq_mm", "> 0"]),
    ("actuator.inner_loop.x_peq_mm", 25.0, ["actuator.inner_loop.x_peq_mm", "<= 10"]),
    ("actuator.h1.f_min_Hz", -1.0, ["actuator.h1.f_min_Hz", "> 0"]),
    ("actuator.h1.f_max_Hz", 0, ["actuator.h1.f_max_Hz", "> 0"]),
    ("actuator.h1.n_frequencies", 2, ["actuator.h1.n_frequencies", ">= 3"]),
    ("actuator.table", "data/actuator/table_3_1.txt", ["actuator.table", r"\.csv$"]),
    # unknown keys
    ("actuator.inner_loop.k_st", 100.0, ["unknown key 'actuator.inner_loop.k_st'",
                                         "k_st_A_per_m"]),
    ("actuator.h1.n_points", 10, ["unknown key 'actuator.h1.n_points'", "n_frequencies"]),
    ("actuatr", {}, ["unknown key 'actuatr'", "actuator"]),
    # missing keys
    ("actuator.inner_loop.x_peq_mm", _DELETE, ["missing key 'actuator.inner_loop.x_peq_mm'",
                                               "number"]),
    ("actuator.h1", _DELETE, ["missing key 'actuator.h1'"]),
    ("actuator.table", _DELETE, ["missing key 'actuator.table'"]),
    # cross-field
    ("actuator.inner_loop.x_peq_mm", 4.5, ["actuator.inner_loop.x_peq_mm", "p_s",
                                           "x_peq_mm < 3.98"]),
    ("actuator.h1.f_min_Hz", 200.0, ["actuator.h1.f_min_Hz", "actuator.h1.f_max_Hz"]),
    ("actuator.table", "data/actuator/nonexistent.csv", ["actuator.table", "does not exist"]),
    # imaging (sec. 2.3.2)
    ("imaging.source", "camera", ["imaging.source", "synthetic", "user"]),
    ("imaging.synthetic.n_cycles", 1, ["imaging.synthetic.n_cycles", ">= 2"]),
    ("imaging.synthetic.n_cycles", 500, ["imaging.synthetic.n_cycles", "<= 100"]),
    ("imaging.processing.beta", 1.5, ["imaging.processing.beta", "<= 1"]),
    ("imaging.processing.median_px", 7, ["imaging.processing.median_px", "3", "5"]),
    ("imaging.calibration.trusted_route", "best", ["imaging.calibration.trusted_route",
                                                   "area_partial"]),
    ("imaging.user.path", "frames.tif", ["imaging.user.path", "h5|csv"]),
    ("imaging.synthetic.scene.front", 1.0, ["unknown key 'imaging.synthetic.scene.front'"]),
    ("imaging.synthetic.true_eta", 40.0, ["imaging.synthetic.true_eta", "eta sweep"]),
    ("imaging.synthetic.scene.eps_sparse", 0.7, ["eps_sparse", "smaller emissivity"]),
    ("imaging.source", "user", ["imaging.user.path", "no frames file"]),
    ("imaging.synthetic.n_cycles", 100, ["imaging.synthetic", "pixels in all"]),
    ("engine.twozone.eta_source", "images", ["engine.twozone.eta_source", "fixed", "imaging"]),
    # identification strand
    ("identification.records.source", "prototype", ["identification.records.source",
                                                    "synthetic"]),
    ("identification.records.user_path", "data/x.txt", ["identification.records.user_path"]),
    ("identification.experiment.sensor.adc_bits", 4,
     ["identification.experiment.sensor.adc_bits", ">= 8"]),
    ("identification.experiment.parameter_errors", {"bogus": 0.1},
     ["identification.experiment.parameter_errors"]),
    ("identification.experiment.parameter_errors", {"beta": -1.5},
     ["identification.experiment.parameter_errors"]),
    ("identification.experiment.piston_friction.velocity_scale_m_per_s", 0.0,
     ["identification.experiment.piston_friction.velocity_scale_m_per_s", "> 0"]),
    ("identification.experiment.f_min_Hz", 200.0,
     ["identification.experiment.f_min_Hz", "below f_max_Hz"]),
    ("identification.experiment.sensor.sample_rate_Hz", 1000.0,
     ["identification.experiment.sensor.sample_rate_Hz", "aliases"]),
    ("identification.fit.max_degree", 13, ["identification.fit.max_degree", "<= 12"]),
    # control strand
    ("control.design_model", "fitted", ["control.design_model", "analytic"]),
    ("control.high_order_N", 0, ["control.high_order_N", ">= 1"]),
    ("control.scheduling.sigma_per_s", 100.0, ["control.scheduling.sigma_per_s", "<= 30"]),
    ("control.reference.stationary.evaluate_after_s", 9.0,
     ["control.reference.stationary.evaluate_after_s", "before the end"]),
    ("control.reference.amplitude_mm", 2.0, ["control.reference.offset_mm", "seat"]),
    ("control.reference.stationary.rate_Hz_per_s", 1.0,
     ["control.reference.stationary.rate_Hz_per_s", "must be 0"]),
    ("control.analysis.f_max_Hz", 6000.0, ["control.analysis.f_max_Hz", "Nyquist"]),
    ("control.reference.stationary.f_start_Hz", 7.0, ["control.sample_rate_Hz",
                                                      "whole number of samples"]),
]


def test_the_shipped_configs_are_valid():
    validate_config(CONFIG, SCHEMA, _checks())
    smoke = copy.deepcopy(CONFIG)
    from snakemake.utils import update_config

    update_config(smoke, yaml.safe_load((REPO / "config/smoke.yaml").read_text()))
    validate_config(smoke, SCHEMA, _checks())


def test_smoke_config_changes_sizes_only():
    """Every key the smoke file overrides is a size (grid points, cases, durations)."""
    smoke = yaml.safe_load((REPO / "config/smoke.yaml").read_text())

    def leaves(node, prefix=""):
        for k, v in node.items():
            key = f"{prefix}.{k}" if prefix else k
            yield from leaves(v, key) if isinstance(v, dict) else [key]

    size_words = ("n_", "num_", "_count", "duration", "n_periods", "cycles", "frames", "points")
    for key in leaves(smoke):
        assert any(w in key.rsplit(".", 1)[-1] for w in size_words), key


@pytest.mark.parametrize(("key", "value", "expect"), BAD,
                         ids=[f"{k}={v!r}"[:60] for k, v, _ in BAD])
def test_bad_config_is_rejected_with_key_and_allowed(key, value, expect):
    cfg = copy.deepcopy(CONFIG)
    _set(cfg, key, value)
    with pytest.raises(ConfigError) as info:
        validate_config(cfg, SCHEMA, _checks())
    msg = str(info.value)
    for part in expect:
        if part.startswith("\\") or "$" in part:
            assert part.replace("\\", "") in msg, msg
        else:
            assert part in msg, msg


def test_user_records_must_exist():
    cfg = copy.deepcopy(CONFIG)
    cfg["identification"]["records"] = {"source": "user", "user_path": "data/nope.csv"}
    with pytest.raises(ConfigError, match="identification.records.user_path.*does not exist"):
        validate_config(cfg, SCHEMA, _checks())


def test_identification_orders_need_training_frequencies():
    cfg = copy.deepcopy(CONFIG)
    cfg["identification"]["experiment"]["n_frequencies"] = 8
    cfg["identification"]["fit"]["max_degree"] = 8
    with pytest.raises(ConfigError, match="training frequencies"):
        validate_config(cfg, SCHEMA, _checks())


def test_all_problems_reported_at_once():
    cfg = copy.deepcopy(CONFIG)
    cfg["actuator"]["inner_loop"]["k_st_A_per_m"] = -1
    cfg["actuator"]["h1"]["n_frequencies"] = 1
    with pytest.raises(ConfigError) as info:
        validate_config(cfg, SCHEMA, _checks())
    assert "k_st_A_per_m" in str(info.value) and "n_frequencies" in str(info.value)


@pytest.mark.workflow
def test_snakemake_stops_before_any_job(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("actuator:\n  inner_loop:\n    k_st_A_per_m: -3\n")
    snakemake = Path(sys.executable).with_name("snakemake")
    proc = subprocess.run([str(snakemake), "-n", "--cores", "1", "--configfile", str(bad)],
                          cwd=REPO, capture_output=True, text=True, timeout=120)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "actuator.inner_loop.k_st_A_per_m" in out and "> 0" in out
    assert "Job stats" not in out and "rule " not in out.split("invalid configuration")[0]
