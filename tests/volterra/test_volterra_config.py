"""The `volterra:` config section: schema and cross-field checks stop bad input before any job."""

import copy
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from snakemake.utils import update_config

from camless.actuator.checks import check_actuator_config
from camless.config import ConfigError, load_schema, validate_config
from camless.volterra.checks import amplitude_label, check_volterra_config

REPO = Path(__file__).resolve().parents[2]
SCHEMA = load_schema(REPO / "workflow/schemas/config.schema.yaml")
CONFIG = yaml.safe_load((REPO / "config.yaml").read_text())


def _checks():
    return [lambda cfg: check_actuator_config(cfg, REPO),
            lambda cfg: check_volterra_config(cfg, REPO)]


def _validate(cfg):
    # other strands' sections are validated by their own tests; keep ours and the actuator's
    validate_config(cfg, SCHEMA, _checks())


def test_shipped_configs_pass_the_volterra_checks():
    assert list(check_volterra_config(CONFIG, REPO)) == []
    smoke = copy.deepcopy(CONFIG)
    update_config(smoke, yaml.safe_load((REPO / "config/smoke.yaml").read_text()))
    assert list(check_volterra_config(smoke, REPO)) == []
    _validate(CONFIG)


BAD = [
    ("k_tanh_per_m", 0.0, ["volterra.k_tanh_per_m", "> 0"]),
    ("order", 0, ["volterra.order", ">= 1"]),
    ("order", 7, ["volterra.order", "<= 6"]),
    ("order", 2.5, ["volterra.order", "integer"]),
    ("spectra.max_tail_ratio", 1.0, ["volterra.spectra.max_tail_ratio", "< 1"]),
    ("spectra.max_order", 3, ["volterra.spectra.max_order", "volterra.order"]),
    ("spectra.max_order", 21, ["volterra.spectra.max_order", "<= 20"]),
    ("spectra.target_relative_error", 0.0, ["volterra.spectra.target_relative_error", "> 0"]),
    ("spectra.amplitudes_mm", [1.25, 0.5], ["volterra.spectra.amplitudes_mm", "increase"]),
    ("spectra.amplitudes_mm", [0.5, -1.0], ["volterra.spectra.amplitudes_mm", "> 0"]),
    ("spectra.amplitudes_mm", [0.5, 0.501], ["volterra.spectra.amplitudes_mm", "two decimals"]),
    ("spectra.report_amplitude_mm", 1.0, ["volterra.spectra.report_amplitude_mm", "one of"]),
    ("spectra.f_min_Hz", 150.0, ["volterra.spectra.f_min_Hz", "f_max_Hz"]),
    ("gfrf.h3_f3_Hz", 500.0, ["volterra.gfrf.h3_f3_Hz", "grid_f_max_Hz"]),
    ("sweep.orifices", ["tanh", "linear"], ["volterra.sweep.orifices"]),
    ("spectra.f_max_Hz", 5000.0, ["volterra.sweep.min_rate_Hz.tanh", "alias"]),
    ("sweep.min_periods", 1, ["volterra.sweep.min_periods", ">= 2"]),
    ("sweep.steady_tol", 0.0, ["volterra.sweep.steady_tol", "> 0"]),
    ("spectra.n_points", 3, ["unknown key 'volterra.spectra.n_points'"]),
]


@pytest.mark.parametrize(("key", "value", "expect"), BAD, ids=[f"{k}={v!r}" for k, v, _ in BAD])
def test_bad_volterra_config_is_rejected(key, value, expect):
    cfg = copy.deepcopy(CONFIG)
    node = cfg["volterra"]
    *head, last = key.split(".")
    for k in head:
        node = node[k]
    node[last] = value
    with pytest.raises(ConfigError) as info:
        _validate(cfg)
    for part in expect:
        assert part in str(info.value), str(info.value)


def test_amplitude_labels_name_files():
    assert [amplitude_label(a) for a in (0.5, 1.25, 1.75)] == ["0.50", "1.25", "1.75"]


@pytest.mark.workflow
def test_snakemake_stops_before_any_job_on_bad_volterra_config(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("volterra:\n  k_tanh_per_m: -1.0\n")
    snakemake = Path(sys.executable).with_name("snakemake")
    proc = subprocess.run([str(snakemake), "-n", "--cores", "1", "--configfile", str(bad)],
                          cwd=REPO, capture_output=True, text=True, timeout=120)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "volterra.k_tanh_per_m" in out and "Job stats" not in out
