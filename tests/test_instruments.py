"""mechlti.instruments: usable bands and designs, checked on the returned transfer functions.

Each design is verified the way a user would: evaluate the python-control transfer
function of the designed instrument over the claimed band and check the error bound, then
just outside the band and check that it fails. Reference numbers are derived from the
magnification factors of Section 2.7.7 (the design procedures are not in the book), to 5
decimals.
"""

import control as ct
import numpy as np
import pytest

from mechlti import instruments

SLACK = 1e-9  # relative slack on the error bounds (rounding of the tangency at the optimum)


def _errors(design, w):
    """Amplitude and phase errors of the designed tf at frequencies w [rad/s]."""
    inst = design.instrument
    g = ct.frequency_response(inst.tf(), w).complex
    amp = np.abs(g) / inst.nominal_gain  # the velocity meter's is its mid-band value
    return np.abs(amp - 1.0), np.abs(np.angle(g))


@pytest.mark.parametrize("eps, zeta, rmax", [(0.01, 0.65560, 0.58343), (0.02, 0.63362, 0.69283),
                                             (0.05, 0.58953, 0.86790), (0.10, 0.54009, 1.02735)])
def test_optimal_accelerometer(eps, zeta, rmax):
    w_max = 2 * np.pi * 2000.0
    d = instruments.design_accelerometer(w_max, eps)
    assert d.damping_ratio == pytest.approx(zeta, abs=5e-6)
    assert d.band.high_ratio == pytest.approx(rmax, abs=5e-6)
    assert d.band.high == pytest.approx(w_max, rel=1e-14)
    # the resonant peak is exactly 1 + eps at the optimum
    peak = 1 / (2 * d.damping_ratio * np.sqrt(1 - d.damping_ratio**2))
    assert peak == pytest.approx(1 + eps, rel=1e-14)
    w = np.linspace(0, w_max, 20001)
    amp, _ = _errors(d, w)
    assert amp.max() <= eps * (1 + SLACK)
    assert d.worst_amplitude_error == pytest.approx(eps, rel=1e-6)
    amp_out, _ = _errors(d, np.array([w_max * 1.001]))
    assert amp_out[0] > eps
    # any other damping ratio gives a narrower band
    for z in (d.damping_ratio * 0.98, d.damping_ratio * 1.02):
        assert instruments.Accelerometer(1.0, z).usable_band(eps).high_ratio < rmax


@pytest.mark.parametrize("eps, rmax", [(0.01, 0.37748), (0.02, 0.45062), (0.05, 0.57331),
                                       (0.10, 0.69593)])
def test_butterworth_accelerometer(eps, rmax):
    zeta = 1 / np.sqrt(2)
    band = instruments.Accelerometer(1.0, zeta).usable_band(eps)
    assert band.high_ratio == pytest.approx(rmax, abs=5e-6)
    assert band.high_ratio == pytest.approx(((1 - eps) ** -2 - 1) ** 0.25, rel=1e-12)


def test_accelerometer_with_given_damping_mass_and_phase():
    w_max = 500.0
    d = instruments.design_accelerometer(w_max, 0.05, damping_ratio=0.3, mass=0.02)
    assert d.stiffness == pytest.approx(0.02 * d.natural_frequency**2)
    assert d.damping == pytest.approx(2 * 0.3 * 0.02 * d.natural_frequency)
    w = np.linspace(0, w_max, 20001)
    amp, _ = _errors(d, w)
    assert amp.max() <= 0.05 * (1 + SLACK)
    assert _errors(d, np.array([w_max * 1.001]))[0][0] > 0.05
    # with a phase limit: the band may be set by phase; both bounds hold inside
    ph = np.radians(10)
    d2 = instruments.design_accelerometer(w_max, 0.05, phase_error=ph)
    amp, phase = _errors(d2, w)
    assert amp.max() <= 0.05 * (1 + SLACK) and phase.max() <= ph * (1 + SLACK)
    a_out, p_out = _errors(d2, np.array([w_max * 1.001]))
    assert a_out[0] > 0.05 or p_out[0] > ph
    assert d2.worst_phase_error == pytest.approx(ph, rel=1e-6)
    # the optimum balances the two limits, and beats its neighbours
    z = d2.damping_ratio
    for zz in (z * 0.99, z * 1.01):
        assert instruments.Accelerometer(1.0, zz).usable_band(0.05, ph).high_ratio < \
            d2.band.high_ratio


@pytest.mark.parametrize("eps, zeta, rmin", [(0.01, None, 1.71400), (0.05, None, 1.15221),
                                             (0.01, 1 / np.sqrt(2), 2.64914),
                                             (0.05, 1 / np.sqrt(2), 1.74426)])
def test_seismograph(eps, zeta, rmin):
    w_min = 2 * np.pi * 0.5
    d = instruments.design_seismograph(w_min, eps, damping_ratio=zeta)
    assert d.band.low_ratio == pytest.approx(rmin, abs=5e-6)
    assert d.band.low == pytest.approx(w_min, rel=1e-14) and d.band.high == np.inf
    w = w_min * np.logspace(0, 4, 20001)
    amp, _ = _errors(d, w)
    assert amp.max() <= eps * (1 + SLACK)
    assert _errors(d, np.array([w_min * 0.999]))[0][0] > eps


def test_velocity_meter_book_case():
    # zeta = 5 (Fig. 2.44): mid-band 0.1 = 1/(2 zeta); mu_V(0.2) = mu_V(5) = 0.0901523
    vm = instruments.VelocityMeter(10.0, 5.0)
    assert vm.magnification(1.0) == pytest.approx(0.1, rel=1e-15)
    assert vm.magnification(0.2) == pytest.approx(0.0901523, abs=5e-8)
    assert vm.magnification(5.0) == pytest.approx(0.0901523, abs=5e-8)
    assert vm.magnification(10.0) == pytest.approx(0.0710651, abs=5e-8)
    assert vm.phase(0.2) == pytest.approx(np.radians(25.64), abs=5e-5)
    # the book's useful range 0.2 to 10 wn: -0.90 dB at r = 0.2 but -2.97 dB at r = 10,
    # relative to the mid-band value; the -0.9 dB band is [0.2, 5] (docs/errata.md)
    db = 20 * np.log10(np.array([vm.magnification(0.2), vm.magnification(10.0)]) / 0.1)
    np.testing.assert_allclose(db, [-0.9005, -2.9669], atol=5e-5)
    near = vm.usable_band(1 - vm.magnification(0.2) / 0.1)
    assert (near.low_ratio, near.high_ratio) == (pytest.approx(0.2, rel=1e-9),
                                                 pytest.approx(5.0, rel=1e-9))
    band = vm.usable_band(1 - 1 / np.sqrt(2))  # -3 dB
    assert band.low_ratio == pytest.approx(0.09902, abs=5e-6)
    assert band.high_ratio == pytest.approx(10.0990, abs=5e-5)
    assert band.low_ratio * band.high_ratio == pytest.approx(1.0, rel=1e-14)


def test_velocity_meter_design():
    w1, w2, eps = 2.0, 200.0, 0.1
    d = instruments.design_velocity_meter(w1, w2, eps, mass=0.1)
    assert d.natural_frequency == pytest.approx(20.0, rel=1e-14)
    assert d.band.low == pytest.approx(w1, rel=1e-12) and d.band.high == pytest.approx(w2, rel=1e-12)
    w = np.logspace(np.log10(w1), np.log10(w2), 20001)
    amp, _ = _errors(d, w)
    assert amp.max() <= eps * (1 + SLACK)
    for edge in (w1 * 0.999, w2 * 1.001):
        assert _errors(d, np.array([edge]))[0][0] > eps
    # the smallest damping ratio that covers the band: a 1 % smaller one does not
    with pytest.raises(ValueError, match=r"damping_ratio [0-9.]+ cannot cover the band: its "
                                         r"usable band spans a frequency ratio of"):
        instruments.design_velocity_meter(w1, w2, eps, damping_ratio=d.damping_ratio * 0.99)
    wider = instruments.design_velocity_meter(w1, w2, eps, damping_ratio=d.damping_ratio * 2)
    assert wider.band.low < w1 and wider.band.high > w2


def test_isolator():
    w, T, m = 2 * np.pi * 25.0, 0.1, 80.0
    for zeta in (0.0, 0.05, 0.2):
        d = instruments.design_isolator(w, T, m, damping_ratio=zeta)
        g = d.system().transmissibility_tf()
        at = abs(ct.frequency_response(g, [w]).complex[0])
        assert at == pytest.approx(T, rel=1e-12)
        above = np.abs(ct.frequency_response(g, w * np.linspace(1.0001, 10, 100)).complex)
        assert np.all(above < T)
        below = abs(ct.frequency_response(g, [w * 0.999]).complex[0])
        assert below > T
        assert d.frequency_ratio > np.sqrt(2)
        assert d.static_deflection == pytest.approx(9.81 * m / d.stiffness)
        assert d.transmissibility == pytest.approx(T, rel=1e-12)
    assert instruments.design_isolator(w, T, m, damping_ratio=0.0).frequency_ratio ** 2 == \
        pytest.approx(1 + 1 / T, rel=1e-14)
    grid = np.linspace(0, 3, 300001)
    d = instruments.design_isolator(w, T, m, damping_ratio=0.1)
    assert d.resonant_transmissibility == pytest.approx(
        np.abs(ct.frequency_response(d.system().transmissibility_tf(),
                                     grid * d.natural_frequency).complex).max(), rel=1e-9)


def test_from_mass_damping_stiffness_and_repr():
    a = instruments.Accelerometer.from_mass_damping_stiffness(0.01, 2.0, 1e5)
    assert a.natural_frequency == pytest.approx(np.sqrt(1e7))
    assert a.damping_ratio == pytest.approx(2.0 / (2 * np.sqrt(1e5 * 0.01)))
    assert repr(instruments.Seismograph(1.0, 0.5)) == \
        "Seismograph(natural_frequency=1.0, damping_ratio=0.5)"
    assert instruments.VelocityMeter(2.0, 0.5).tf().input_labels == ["yd"]
    d = instruments.design_accelerometer(100.0, 0.02)
    assert d.to_dict()["band"]["high"] == pytest.approx(100.0)


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: instruments.design_accelerometer(100.0, 0.0), r"amplitude_error must be finite "
                                                                r"and > 0; got 0.0"),
        (lambda: instruments.design_accelerometer(100.0, 1.5), r"amplitude_error must be in "
                                                                r"\(0, 1\); got 1.5"),
        (lambda: instruments.design_accelerometer(-1.0, 0.1), r"max_frequency must be finite "
                                                               r"and > 0; got -1.0"),
        (lambda: instruments.design_accelerometer(1.0, 0.1, phase_error=2.0),
         r"phase_error must be in \(0, pi/2\) \[rad\]; got 2.0"),
        (lambda: instruments.design_seismograph(np.nan, 0.1), r"min_frequency must be finite "
                                                               r"and > 0; got nan"),
        (lambda: instruments.design_velocity_meter(10.0, 5.0, 0.1),
         r"max_frequency must be > min_frequency; got 5.0 <= 10.0"),
        (lambda: instruments.design_isolator(10.0, 1.2, 1.0),
         r"max_transmissibility must be in \(0, 1\); got 1.2"),
        (lambda: instruments.design_isolator(10.0, 0.5, -1.0), r"mass must be finite and > 0; "
                                                                r"got -1.0"),
        (lambda: instruments.VelocityMeter(1.0, 0.0), r"damping_ratio must be > 0 for a velocity "
                                                      r"meter"),
        (lambda: instruments.Accelerometer(1.0, 0.5).usable_band(-0.1),
         r"amplitude_error must be finite and > 0; got -0.1"),
    ],
)
def test_bad_specifications(call, match):
    with pytest.raises(ValueError, match=match):
        call()
