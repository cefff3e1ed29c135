"""The naming rule for the stages that run on the submitting host of a cluster."""

import pytest

from camless.localrules import is_local_rule


@pytest.mark.parametrize("rule", ["all", "coverage", "plot_control_4_4", "claims",
                                  "claims_imaging", "report_table_imaging_peers",
                                  "engine_sensitivity_table"])
def test_small_stages_are_local(rule):
    assert is_local_rule(rule)


@pytest.mark.parametrize("rule", ["control_designs", "volterra_sweep", "engine_study",
                                  "imaging_frames", "identification_fit", "table_engine",
                                  "report", "allocation"])
def test_compute_stages_are_batch_jobs(rule):
    assert not is_local_rule(rule)
