"""Parts a test needs that a machine may lack (the compiled module, the CLI): on a developer's
machine the test skips with the reason; in CI (the CI environment variable set, as .ci/run does)
it fails instead, so that a part missing there cannot hide behind a skip."""

import os

import pytest


def missing(reason):
    """pytest.skip(reason), or a failure when CI is set (also at module level)."""
    if os.environ.get("CI"):
        pytest.fail(f"{reason} (CI is set: every part must be built there)", pytrace=False)
    pytest.skip(reason, allow_module_level=True)


def import_or_missing(name, reason):
    """The module `name`, or missing(reason) when it cannot be imported."""
    try:
        return __import__(name)
    except ImportError:
        missing(reason)
