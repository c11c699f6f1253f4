"""mechlti.identify: the logarithmic decrement (Eqs. 2.26 to 2.29)."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mechlti import identify


@pytest.mark.parametrize(
    "zeta, delta",  # catalog §3.5 golden values (10 decimals)
    [(0.01, 0.0628349949), (0.05, 0.3145527023), (0.1, 0.6314838834), (0.2, 1.2825498302),
     (0.5, 3.6275987285)],
)
def test_golden_decrements(zeta, delta):
    assert identify.decrement_from_damping_ratio(zeta) == pytest.approx(delta, abs=5e-11)
    assert identify.damping_ratio_from_decrement(delta) == pytest.approx(zeta, abs=1e-10)


def test_book_examples():
    # Ex. 2.3.2: second peak 5 % of the first -> delta = 2.9957, zeta = 0.4304
    assert identify.damping_ratio_from_decrement(np.log(20)) == pytest.approx(0.4304, abs=5e-5)
    # Ex. 2.4.2: delta = ln(4.4)/5 -> exact 0.04711, approximate delta/(2 pi) 0.04716 (E10)
    d = np.log(4.4) / 5
    assert identify.damping_ratio_from_decrement(d) == pytest.approx(0.04711, abs=5e-6)
    assert identify.damping_ratio_from_decrement(d, approximate=True) == pytest.approx(
        0.04716, abs=5e-6)
    assert identify.decrement_from_damping_ratio(0.1, approximate=True) == pytest.approx(
        0.2 * np.pi, rel=1e-15)


@given(st.floats(0, 1 - 1e-9))
def test_round_trip(zeta):
    back = identify.damping_ratio_from_decrement(identify.decrement_from_damping_ratio(zeta))
    assert back == pytest.approx(zeta, rel=1e-13, abs=1e-300)


def test_broadcasting_and_types():
    z = np.array([[0.0, 0.1], [0.2, 0.3]])
    d = identify.decrement_from_damping_ratio(z)
    assert d.shape == (2, 2)
    assert type(identify.decrement_from_damping_ratio(0.1)) is float
    np.testing.assert_allclose(identify.damping_ratio_from_decrement(d), z, rtol=1e-14)


def test_bad_input():
    with pytest.raises(ValueError, match=r"damping_ratio must be < 1 for a logarithmic "
                                         r"decrement .* got 1.0"):
        identify.decrement_from_damping_ratio(1.0)
    with pytest.raises(ValueError, match=r"got 1.5"):
        identify.decrement_from_damping_ratio([0.2, 1.5])
    with pytest.raises(ValueError, match=r"decrement must be finite and >= 0; got -0.1"):
        identify.damping_ratio_from_decrement(-0.1)
    with pytest.raises(ValueError, match=r"damping_ratio must be finite and >= 0; got nan"):
        identify.decrement_from_damping_ratio(np.nan)
