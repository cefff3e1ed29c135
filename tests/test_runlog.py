"""Stage logs: everything to the rule's log file, warnings also on the console."""

import logging

import pytest

from camless.runlog import stage_log


def test_warnings_reach_the_console_and_the_log_and_info_only_the_log(tmp_path, capsys):
    log_file = tmp_path / "logs/s.log"
    with stage_log(log_file, "volterra_spectra") as log:
        log.info("an ordinary step")
        log.warning("A = 1.75 mm: 2 tones withheld")
        logging.getLogger("camless.volterra.spectra").warning("from the library")
    err = capsys.readouterr().err
    assert "camless volterra_spectra WARNING: A = 1.75 mm: 2 tones withheld" in err
    assert "camless volterra_spectra WARNING: from the library" in err
    assert "ordinary" not in err
    text = log_file.read_text()
    assert "an ordinary step" in text and "tones withheld" in text and "finished" in text


def test_a_failure_is_logged_then_raised_and_handlers_are_released(tmp_path, capsys):
    with pytest.raises(ValueError, match="boom"), stage_log(tmp_path / "f.log", "x"):
        raise ValueError("boom")
    assert "stage x failed" in (tmp_path / "f.log").read_text()
    assert "boom" in capsys.readouterr().err  # an ERROR is a warning a user must see
    assert not logging.getLogger("camless").handlers
