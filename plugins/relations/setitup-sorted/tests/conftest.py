"""Under setitup's own test run the rootdir is setitup's, so the distribution under test is
named here (a plugin's own checkout sets ``setitup_distribution`` in its pyproject)."""

import pytest


@pytest.fixture(scope="session")
def setitup_distribution() -> str:
    return "setitup-sorted"
