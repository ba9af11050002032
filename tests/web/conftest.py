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
