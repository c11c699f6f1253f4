import os
import sys

import numpy as np
import pytest
from hypothesis import settings

# mpref.py (the 50-digit reference) lives beside the tests
sys.path.insert(0, os.path.dirname(__file__))

settings.register_profile("mechlti", deadline=None, max_examples=60, derandomize=True)
settings.load_profile("mechlti")

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def slow_rate(zeta):
    """Decay rate / omega_n of the slowest mode: zeta (zeta < 1) or zeta - sqrt(zeta^2 - 1)."""
    zeta = np.asarray(zeta, dtype=float)
    rho = np.sqrt(np.maximum(zeta - 1, 0)) * np.sqrt(zeta + 1)
    return np.where(zeta < 1, zeta, 1 / np.maximum(zeta + rho, 1.0))


@pytest.fixture
def repo_root():
    return REPO


@pytest.fixture(autouse=True)
def _numpy_print_options():
    """Restore numpy's print options after each test: importing pyyeti (a test-only
    reference) switches them to the legacy 1.13 style, which the doctests would see."""
    import numpy as np

    saved = np.get_printoptions()
    yield
    np.set_printoptions(**saved)
