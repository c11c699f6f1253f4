"""mechlti.elements: the constitutive relations of Section 1.5 and the friction models."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mechlti import elements


def test_reference_values():
    # Eqs. 1.9 to 1.18 evaluated by hand
    assert elements.in_series(1000.0, 3000.0) == pytest.approx(750.0, rel=1e-15)
    assert elements.in_parallel(1000.0, 3000.0) == 4000.0
    assert elements.axial_stiffness(1e-4, 200e9, 2.0) == pytest.approx(1.0e7, rel=1e-15)
    assert elements.cantilever_stiffness(200e9, 1e-8, 1.0) == pytest.approx(6000.0, rel=1e-15)
    assert elements.circular_shaft_stiffness(80e9, 0.01, 1.0) == pytest.approx(1256.637, abs=5e-4)
    assert elements.torsional_stiffness(80e9, np.pi * 0.01**4 / 2, 1.0) == pytest.approx(
        elements.circular_shaft_stiffness(80e9, 0.01, 1.0), rel=1e-15)


@pytest.mark.parametrize("hd, f_half, slope0, slope1", [(0.4, 0.53, 1.16, 0.92),
                                                        (1.0, 0.6875, 2.0, 0.5),
                                                        (np.sqrt(2), 0.875, 3.0, 0.0),
                                                        (2.0, 1.25, 5.0, -1.0)])
def test_belleville_table(hd, f_half, slope0, slope1):
    # the Belleville spring's force law (Section 1.5), evaluated: F/F0 at xi = 0.5,
    # dF/dxi / F0 at xi = 0 and 1
    h, d, f0 = 2e-3, 2e-3 / hd, 500.0
    assert elements.belleville_force(0.5 * h, h, d, f0) / f0 == pytest.approx(f_half, abs=1e-12)
    assert elements.belleville_force(h, h, d, f0) == pytest.approx(f0, rel=1e-15)
    assert elements.belleville_stiffness(0.0, h, d, f0) * h / f0 == pytest.approx(slope0,
                                                                                  abs=1e-12)
    assert elements.belleville_stiffness(h, h, d, f0) * h / f0 == pytest.approx(slope1,
                                                                                 abs=1e-12)


@given(x=st.floats(0, 2e-3))
def test_belleville_stiffness_is_the_derivative(x):
    h, d, f0, e = 1e-3, 1.2e-3, 300.0, 1e-9
    num = (elements.belleville_force(x + e, h, d, f0) - elements.belleville_force(x - e, h, d, f0))
    assert elements.belleville_stiffness(x, h, d, f0) == pytest.approx(num / (2 * e), rel=1e-5,
                                                                       abs=1e-3)


@given(k=st.lists(st.floats(1e-3, 1e6), min_size=1, max_size=6))
def test_series_and_parallel_identities(k):
    ser = elements.in_series(*k)
    assert ser == pytest.approx(1 / sum(1 / v for v in k), rel=1e-12)
    assert ser <= min(k) * (1 + 1e-12)
    assert elements.in_parallel(k) == pytest.approx(sum(k), rel=1e-12)


def test_arrays_broadcast_and_zero():
    out = elements.in_series(np.array([1.0, 2.0]), 2.0)
    np.testing.assert_allclose(out, [2 / 3, 1.0])
    assert elements.in_series(0.0, 5.0) == 0.0
    with pytest.raises(ValueError, match=r"elements must hold at least one stiffness or "
                                         r"damping coefficient; got none"):
        elements.in_parallel()
    with pytest.raises(ValueError, match=r"element 1 must be finite and >= 0; got -2.0"):
        elements.in_series(1.0, -2.0)


def test_friction_models():
    np.testing.assert_array_equal(elements.coulomb_friction([-1.0, 0.0, 2.0], 3.0), [3, 0, -3])
    np.testing.assert_array_equal(elements.coulomb_friction_saturated([0.5, 2, -5], 1.0),
                                  [0.5, 1, -1])
    # the friction of the sign form opposes the motion: its power is -mu N |v| (Eq. 1.44)
    v = np.array([-2.0, 0.5])
    np.testing.assert_allclose(elements.coulomb_friction(v, 3.0) * v, -3.0 * np.abs(v))
    with pytest.raises(ValueError, match=r"friction_force must be finite and >= 0; got -1.0"):
        elements.coulomb_friction(1.0, -1.0)


def test_bad_input():
    with pytest.raises(ValueError, match=r"length must be finite and > 0; got 0.0"):
        elements.axial_stiffness(1e-4, 2e11, 0.0)
    with pytest.raises(ValueError, match=r"radius must be finite and > 0; got -0.01"):
        elements.circular_shaft_stiffness(8e10, -0.01, 1.0)
    with pytest.raises(ValueError, match=r"reference_force must be finite and > 0; got 0.0"):
        elements.belleville_force(0.0, 1.0, 1.0, 0.0)
