"""Shared pytest fixtures. The library is found as the package finds it
($SEAT_LIBRARY, else the loader's path); the tests in this folder run against
whichever `seat` package python imports (the installed one in CI)."""
import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, HERE)

import seat  # noqa: E402


def fixtures_dir():
    """The fixture bodies of ../shared beside the repository, or
    $SEAT_FIXTURES; None when absent (unit tests pass on the manikin alone)."""
    path = os.environ.get("SEAT_FIXTURES") or os.path.join(
        os.path.dirname(REPO), "shared", "data", "fixtures")
    return path if os.path.isdir(path) else None


@pytest.fixture
def ctx():
    with seat.Context() as c:
        yield c


@pytest.fixture(scope="module")
def manikin():
    with seat.Context() as c:
        yield c.manikin()
