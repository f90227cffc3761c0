"""Shared test configuration: every random choice is seeded so CI is deterministic."""

import os

import numpy as np
import pytest
from hypothesis import HealthCheck, settings

# Hypothesis: derandomized (the seed is derived from each test), no example database, bounded time.
settings.register_profile(
    "ci",
    derandomize=True,
    database=None,
    deadline=None,
    max_examples=60,
    suppress_health_check=[HealthCheck.too_slow],
    print_blob=True,
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


@pytest.fixture
def rng():
    """A numpy Generator with a fixed seed, fresh for each test."""
    return np.random.default_rng(20261214)
