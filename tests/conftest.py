"""Shared fixtures and helpers for the uavsim test suite."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import settings

# One profile for the whole suite: no per-example deadline (numpy warm-up and the first
# env construction are slow on a cold cache), modest example counts set per test.
settings.register_profile("uavsim", deadline=None, print_blob=True)
settings.load_profile("uavsim")


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(12345)
