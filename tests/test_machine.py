"""A test that needs a program of the machine skips without it, except under CI, where it fails the run."""

import pytest

from machine import missing


def test_a_missing_program_skips_on_a_developers_machine(monkeypatch):
    monkeypatch.delenv("CI", raising=False)
    with pytest.raises(pytest.skip.Exception, match="xvfb-run.* is not installed"):
        missing("xvfb-run", "apt-get install xvfb")


def test_a_missing_program_fails_the_run_under_ci(monkeypatch):
    monkeypatch.setenv("CI", "true")
    with pytest.raises(pytest.fail.Exception, match="xvfb-run is missing, and under CI its tests must run"):
        missing("xvfb-run", "apt-get install xvfb")
