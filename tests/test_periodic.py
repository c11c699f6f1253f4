"""mechlti.periodic: Fourier coefficients (Tables 2.1, 2.2), periodic response, Ex. 2.8.6."""

import control as ct
import numpy as np
import pytest

from mechlti import FirstOrderSystem, SecondOrderSystem, periodic

A, RHO = 100.0, 0.5  # Ex. 2.8.5: crank a = 100 mm, rho = a/b = 0.5
B = A / RHO


def slider(theta):
    return A * np.cos(theta) + B * np.sqrt(1 - RHO**2 * np.sin(theta) ** 2)


def samples(N):
    return slider(2 * np.pi * np.arange(N) / N)


def test_table_2_1_book_convention():
    # Table 2.1, reproduced to 14 digits by the book's formulas (Eqs. 2.189 to 2.191)
    c2 = periodic.fourier_coefficients(samples(2), 2 * np.pi, 1, convention="book")
    assert (c2.a0, c2.a[0]) == pytest.approx((200.0, 200.0), abs=1e-11)
    c4 = periodic.fourier_coefficients(samples(4), 2 * np.pi, 2, convention="book")
    np.testing.assert_allclose([c4.a0, *c4.a], [186.60254037844, 100.0, 26.794919243112],
                               atol=1e-10)
    c8 = periodic.fourier_coefficients(samples(8), 2 * np.pi, 4, convention="book")
    np.testing.assert_allclose([c8.a0, *c8.a], [186.84270485857, 100.0, 13.397459621556, 0.0,
                                                -0.48032896025319], atol=1e-10)
    np.testing.assert_allclose(c8.b, 0.0, atol=1e-12)  # s is even
    assert c8.convention == "book"


def test_standard_and_exact_coefficients():
    # the standard convention halves the Nyquist entry; with 16 samples it is converged
    c8 = periodic.fourier_coefficients(samples(8), 2 * np.pi, 4)
    assert c8.a[3] == pytest.approx(-0.48032896025319 / 2, abs=1e-12)
    c16 = periodic.fourier_coefficients(samples(16), 2 * np.pi, 8)
    assert c16.a[1] == pytest.approx(13.388821, abs=5e-7)
    assert c16.a[3] == pytest.approx(-0.2401645, abs=5e-8)
    exact = periodic.fourier_coefficients(slider, 2 * np.pi, 8)
    assert exact.convention == "exact"
    got = [exact.a0, exact.a[0], exact.a[1], exact.a[3], exact.a[5], exact.a[7]]
    expected = [186.843091534, 100.0, 13.3888214, -0.2401634, 0.0086187, -0.00038667]
    for g, e, tol in zip(got, expected, [5e-10, 1e-10, 5e-8, 5e-8, 5e-8, 5e-9], strict=True):
        assert g == pytest.approx(e, abs=tol)  # half a unit of the table's last digit
    # trigonometric interpolation is exact at the samples
    c = periodic.fourier_coefficients(samples(8), 2 * np.pi, 4)
    np.testing.assert_allclose(periodic.fourier_series(c, 2 * np.pi * np.arange(8) / 8),
                               samples(8), rtol=1e-14)


def test_shifted_samples_rotate():
    # Eq. 2.195: samples starting at t0 give the same coefficients
    f = lambda t: 1.0 + 2 * np.cos(t) - 0.5 * np.sin(2 * t) + 0.25 * np.cos(3 * t)  # noqa: E731
    t0 = 0.3
    c = periodic.fourier_coefficients(f(t0 + 2 * np.pi * np.arange(8) / 8), 2 * np.pi, 3, t0=t0)
    np.testing.assert_allclose([c.a0, *c.a, *c.b], [1, 2, 0, 0.25, 0, -0.5, 0], atol=1e-14)


def test_table_2_2_rms():
    # coefficients of sqrt(1 - rho^2 sin^2) = (s - a cos)/b; Sigma of Table 2.2
    def sigma(N, conv):
        th = 2 * np.pi * np.arange(N) / N
        g = (samples(N) - A * np.cos(th)) / B  # sampled directly, as the book does
        return periodic.rms(periodic.fourier_coefficients(g, 2 * np.pi, N // 2,
                                                          convention=conv))

    exact = np.sqrt(1 - RHO**2 / 2)
    assert periodic.rms(lambda th: np.sqrt(1 - RHO**2 * np.sin(th) ** 2), 2 * np.pi) == \
        pytest.approx(exact, rel=1e-12)
    assert sigma(2, "book") == pytest.approx(1.0, abs=5e-5)
    assert sigma(4, "book") == pytest.approx(0.937810, abs=5e-7)
    assert sigma(8, "book") == pytest.approx(0.9354151, abs=5e-8)
    # the book's values exceed the exact rms (against Eq. 2.200a); the standard ones do not
    assert sigma(4, "dft") == pytest.approx(0.934214, abs=5e-7) and sigma(4, "dft") < exact
    assert sigma(8, "dft") == pytest.approx(0.9354140, abs=5e-8) and sigma(8, "dft") < exact
    # rms of samples and of the slider (200 mm exactly: the cross term integrates to 0)
    assert periodic.rms(lambda th: slider(th), 2 * np.pi) == pytest.approx(200.0, rel=1e-12)
    assert periodic.rms(samples(64)) == pytest.approx(200.0, rel=1e-12)


def test_examples_2_8_1_and_2_8_3():
    # Ex. 2.8.1: sin^2(w0 t) = 1/2 - cos(2 w0 t)/2 over the book's period 2 pi / w0: a2 = -1/2
    c = periodic.fourier_coefficients(lambda t: np.sin(t) ** 2, 2 * np.pi, 4)
    np.testing.assert_allclose([c.a0, *c.a, *c.b], [0.5, 0, -0.5, 0, 0, 0, 0, 0, 0],
                               atol=1e-13)
    # over its own period pi the same function has w0 = 2, and the book's a2 appears as a1
    c = periodic.fourier_coefficients(lambda t: np.sin(t) ** 2, np.pi, 3)
    np.testing.assert_allclose([c.a0, *c.a, *c.b], [0.5, -0.5, 0, 0, 0, 0, 0], atol=1e-13)
    sq = periodic.fourier_coefficients(lambda t: 1.0 if (t % 1.0) < 0.5 else -1.0, 1.0, 3)
    assert sq.b[0] == pytest.approx(1.2732395, abs=5e-8)
    assert sq.b[2] == pytest.approx(0.4244132, abs=5e-8)
    assert abs(sq.b[1]) < 1e-8


def _square_wave(t, T=1.0):
    return 1.0 if (t % T) < 0.5 * T else -1.0


def test_example_2_8_2_train_of_alternating_impulses():
    # f = sum (-1)^i delta(t - i T/2) is half the derivative of the square wave (the
    # book's route (i) of Ex. 2.8.3 read backwards): a_k = 4/T for odd k, 0 for even k
    T = 1.0
    sq = periodic.fourier_coefficients(_square_wave, T, 7)
    train = sq.derivative(1).scaled(0.5)
    expected = np.where(np.arange(1, 8) % 2 == 1, 4.0 / T, 0.0)
    np.testing.assert_allclose(train.a, expected, atol=5e-6)
    np.testing.assert_allclose(train.b, 0.0, atol=1e-8)
    assert train.a0 == 0.0


def test_example_2_8_4_pyramid():
    # pyr(x) = 1/2 int_0^x [1 + sq] = x/2 + a lambda-periodic part whose series is
    # lambda/8 - (lambda/pi^2) sum cos(2 pi (2k-1) x / lambda) / (2k-1)^2
    lam = 2.0

    def pyramid(x):
        n, r = divmod(x, lam)
        return n * lam / 2 + min(r, lam / 2)

    c = periodic.fourier_coefficients(lambda x: pyramid(x) - x / 2, lam, 6)
    k = np.arange(1, 7)
    expected = np.where(k % 2 == 1, -lam / (np.pi**2 * k**2), 0.0)
    assert c.a0 == pytest.approx(lam / 8, abs=1e-11)
    np.testing.assert_allclose(c.a, expected, atol=1e-10)
    np.testing.assert_allclose(c.b, 0.0, atol=1e-10)
    # its derivative is the square wave over two, term by term
    sq = periodic.fourier_coefficients(lambda x: _square_wave(x, lam), lam, 6)
    np.testing.assert_allclose(c.derivative(1).b, 0.5 * sq.b, atol=1e-8)


def test_example_2_8_5_truncation_of_the_peak():
    # the N_h = 4 series from the book's coefficients (Table 2.1) at theta = 0, where
    # s = a + b = 300 mm: 299.7598, 0.080 % low (the book says "less than 0.01 %")
    c8 = periodic.fourier_coefficients(samples(8), 2 * np.pi, 4, convention="book")
    peak = periodic.fourier_series(c8, 0.0)
    assert peak == pytest.approx(299.7598, abs=5e-5)
    assert 100 * (300 - peak) / 300 == pytest.approx(0.080, abs=5e-4)
    # the standard coefficients interpolate: exact at the sample theta = 0
    std = periodic.fourier_coefficients(samples(8), 2 * np.pi, 4)
    assert periodic.fourier_series(std, 0.0) == pytest.approx(300.0, rel=1e-14)


def test_derivative_and_scaling():
    c = periodic.FourierCoefficients(1.0, np.array([2.0, 0.5]), np.array([0.0, -1.0]), 2.0)
    d2 = c.derivative(2)
    t = np.linspace(0, 2, 7)
    w = np.pi
    f2 = -(w**2) * 2.0 * np.cos(w * t) - (2 * w) ** 2 * (0.5 * np.cos(2 * w * t)
                                                          - np.sin(2 * w * t))
    np.testing.assert_allclose(periodic.fourier_series(d2, t), f2, atol=1e-12)
    assert c.scaled(3.0).a0 == 3.0
    with pytest.raises(ValueError, match=r"order must be a whole number >= 0; got -1"):
        c.derivative(-1)


def test_example_2_8_6_compressor_foundation():
    # Ex. 2.8.6: Table 2.1 N_h = 4 coefficients (book convention), m = 10 kg piston,
    # M = 200 kg housing, omega_n = 26.1799 rad/s (250 rpm, rounded as in the book), zeta 0.2,
    # 100 rpm; transmitted force printed to 4 to 7 digits
    m, M, wn, zeta = 10.0, 200.0, 26.1799, 0.2
    w0 = 100 * 2 * np.pi / 60
    T = 2 * np.pi / w0
    s = periodic.fourier_coefficients(samples(8) * 1e-3, T, 4, convention="book")  # [m]
    force = s.derivative(2).scaled(-m)  # -m s'' on the housing
    housing = SecondOrderSystem.from_natural_frequency(wn, zeta, mass=M + m)
    t = np.linspace(0, T, 60001)
    F = periodic.transmitted_force(housing, force, t=t)
    for k, expected, tol in ((0, 129.8758, 5e-5), (1, 128.1051, 5e-5), (3, 5.93415, 5e-6)):
        assert F.amplitudes[k] == pytest.approx(expected, abs=tol)
    assert F.amplitudes[2] < 1e-9
    np.testing.assert_allclose(np.degrees(F.phases[[0, 1]]), [-1.6940, -23.8890], atol=5e-5)
    # the fourth harmonic's force coefficient is negative: psi_4 + 180 deg
    assert np.degrees(F.phases[3]) == pytest.approx(-125.0746 + 180, abs=5e-4)
    i_max, i_min = np.argmax(F.response), np.argmin(F.response)
    assert F.response[i_max] == pytest.approx(256.307, abs=5e-4)
    assert t[i_max] == pytest.approx(0.012917, abs=2e-5)
    assert F.response[i_min] == pytest.approx(-172.021, abs=5e-4)
    assert t[i_min] == pytest.approx(0.194329, abs=2e-5)
    assert F.rms == pytest.approx(129.062, abs=5e-4)
    spots = periodic.transmitted_force(housing, force, t=[0.0, 0.1, 0.2, 0.3]).response
    for got, expected, tol in zip(spots, [250.360, 57.098, -170.989, -9.2786],
                                  [5e-4, 5e-4, 5e-4, 5e-5], strict=True):
        assert got == pytest.approx(expected, abs=tol)


def test_periodic_response_matches_long_simulation():
    # a finite series, so K harmonics are exact; python-control interpolates the input
    # linearly, an O(h^2) error of about 1e-7 relative at h = 5e-4 s; after 60 s the
    # transient (zeta wn = 0.6) is down to e^-36
    w0 = 1.3
    f = lambda t: 1 + 2 * np.cos(w0 * t) - 0.5 * np.sin(3 * w0 * t) + 0.3 * np.cos(5 * w0 * t)  # noqa: E731
    s = SecondOrderSystem(2.0, 2.4, 18.0)  # wn = 3, zeta = 0.2: the 2nd harmonic near resonance
    T = 2 * np.pi / w0
    t = np.arange(0, 60.0, 5e-4)
    sim = ct.forced_response(s.ss(), t, U=f(t)).outputs
    tail = t > 60.0 - T
    r = periodic.periodic_response(s, f, T, t[tail], harmonics=5)
    scale = np.max(np.abs(sim[tail]))
    np.testing.assert_allclose(r.response, sim[tail], rtol=0, atol=1e-6 * scale)
    assert r.mean == pytest.approx(1 / 18.0)
    # the series is complete: the estimate is only the quadrature's noise (rms^2 to 1e-11
    # relative leaves sqrt(1e-11) rms = 3e-6 rms of input, times the small gain beyond K)
    assert r.truncation_error < 1e-6 * r.rms
    # first-order system: x' = -a x + b u
    g = FirstOrderSystem(0.8, input_gain=2.0)
    sim = ct.forced_response(g.ss(), t, U=f(t)).outputs
    r = periodic.periodic_response(g, f, T, t[tail], harmonics=5)
    np.testing.assert_allclose(r.response, sim[tail], rtol=0, atol=1e-6 * np.max(np.abs(sim)))
    assert r.mean == pytest.approx(2.0 / 0.8)


def test_truncation_error_estimate_bounds_the_neglected_part():
    s = SecondOrderSystem(1.0, 0.5, 4.0)
    sq = lambda t: 1.0 if (t % 2.0) < 1.0 else -1.0  # noqa: E731
    t = np.linspace(0, 2, 401)
    coarse = periodic.periodic_response(s, sq, 2.0, t, harmonics=3)
    fine = periodic.periodic_response(s, sq, 2.0, t, harmonics=60)
    neglected = np.sqrt(np.mean((fine.response - coarse.response) ** 2))
    assert 0 < neglected <= coarse.truncation_error


def test_bad_input():
    with pytest.raises(ValueError, match=r"f is not periodic: with endpoint=True its last "
                                         r"sample must equal the first; got f\[0\] = 1.0 and "
                                         r"f\[-1\] = 2.0"):
        periodic.fourier_coefficients([1.0, 0.0, -1.0, 2.0], 1.0, 1, endpoint=True)
    c = periodic.fourier_coefficients([1.0, 0.0, -1.0, 1.0], 1.0, 1, endpoint=True)
    assert c.a[0] == pytest.approx(1.0)
    with pytest.raises(ValueError, match=r"harmonics must be at most N // 2 = 2 for N = 4 "
                                         r"samples; got 3"):
        periodic.fourier_coefficients(np.ones(4), 1.0, 3)
    with pytest.raises(ValueError, match=r"harmonics must be a whole number >= 1; got 0"):
        periodic.fourier_coefficients(np.ones(4), 1.0, 0)
    with pytest.raises(ValueError, match=r"convention must be one of \('dft', 'book'\); got "
                                         r"'fft'"):
        periodic.fourier_coefficients(np.ones(4), 1.0, 1, convention="fft")
    with pytest.raises(ValueError, match=r"convention must be one of \('dft', 'book'\); got "
                                         r"'fft'"):
        periodic.fourier_coefficients(np.cos, 2 * np.pi, 1, convention="fft")
    same = [periodic.fourier_coefficients(np.cos, 2 * np.pi, 2, convention=c) for c in
            ("dft", "book")]
    assert same[0] == same[1]
    with pytest.raises(ValueError, match=r"period must be finite and > 0; got -1.0"):
        periodic.fourier_coefficients(np.ones(4), -1.0, 1)
    with pytest.raises(ValueError, match=r"a harmonic of the input hits the undamped natural "
                                         r"frequency"):
        periodic.periodic_response(SecondOrderSystem(1.0, 0.0, 4.0), lambda t: np.cos(2 * t),
                                   np.pi, 0.0, harmonics=2)
    with pytest.raises(ValueError, match=r"harmonics is needed"):
        periodic.periodic_response(SecondOrderSystem(1.0, 0.1, 4.0), np.ones(8), 1.0, 0.0)
    with pytest.raises(ValueError, match=r"a first-order system needs rate > 0"):
        periodic.periodic_response(FirstOrderSystem(-1.0), np.ones(8), 1.0, 0.0, harmonics=2)


def test_harmonics_of_a_callable_are_bounded():
    with pytest.raises(ValueError, match=r"harmonics must be at most 2000 for a callable"):
        periodic.fourier_coefficients(np.cos, 2 * np.pi, 10**9)
