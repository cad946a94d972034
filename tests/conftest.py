"""Shared fixtures and hypothesis strategies for the quatlib tests."""

import os

import numpy as np
import pytest
from hypothesis import settings, strategies as st


# Locally every run explores new examples; in CI (CI=true) the examples are fixed so that a
# submission's result does not depend on luck. HYPOTHESIS_PROFILE=thorough explores far more.
settings.register_profile("quatlib", max_examples=200, deadline=None)
settings.register_profile("ci", max_examples=200, deadline=None, derandomize=True)
settings.register_profile("thorough", max_examples=5000, deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci" if os.environ.get("CI") else "quatlib"))

SEED = 20261213


@pytest.fixture
def rng():
    return np.random.default_rng(SEED)


def random_unit_quaternions(rng, n):
    """n unit quaternions uniformly distributed on S^3 (normalised Gaussians)."""
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


_component = st.floats(-1.0, 1.0, allow_nan=False, allow_subnormal=False)


@st.composite
def unit_quaternions(draw):
    """A unit quaternion as a (4,) array, drawn away from the zero vector before normalising."""
    q = np.array([draw(_component) for _ in range(4)])
    n = np.linalg.norm(q)
    if n < 1e-3:
        q, n = np.array([1.0, 0.0, 0.0, 0.0]), 1.0
    return q / n


@st.composite
def vectors(draw, scale=10.0):
    return np.array([draw(st.floats(-scale, scale, allow_nan=False)) for _ in range(3)])


def same_rotation(p, q, atol=1e-12):
    """True where p and q are the same rotation (equal up to sign), for unit quaternions."""
    p, q = np.broadcast_arrays(np.asarray(p, float), np.asarray(q, float))
    distance = np.minimum(np.abs(p - q).max(axis=-1), np.abs(p + q).max(axis=-1))
    return bool(np.all(distance <= atol))
