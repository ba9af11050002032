"""Programs of the machine that some tests need (a virtual screen, a headless browser), and what a test
does without one: it skips on a developer's machine, but under CI (the environment variable ``CI`` set)
the run fails, since CI installs them (``.ci/run``) and a skip there would hide that they never ran."""

from __future__ import annotations

import os

import pytest


def under_ci() -> bool:
    return bool(os.environ.get("CI"))


def missing(what: str, install: str) -> None:
    """``what`` is not on this machine: fail under CI, else skip (the test, or the module when called at
    its top)."""
    if under_ci():
        pytest.fail(f"{what} is missing, and under CI its tests must run: {install}", pytrace=False)
    pytest.skip(f"{what} is not installed ({install})", allow_module_level=True)
