"""Fixtures of the web console tests (the helpers are in web_helpers)."""

import pytest

from web_helpers import close, serve


@pytest.fixture
def served(tmp_path):
    s = serve(tmp_path)
    try:
        yield s
    finally:
        close(s)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    """Keep each phase's report on the test, so a fixture can tell whether the test failed."""
    outcome = yield
    report = outcome.get_result()
    setattr(item, f"report_{report.when}", report)
