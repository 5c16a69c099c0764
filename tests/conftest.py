"""Shared fixtures. Helpers that tests import live in modules of their own (scenes.py, procs.py)."""

import pytest
from scenes import straight_map, straight_route


@pytest.fixture
def road():
    return straight_map(), straight_route()
