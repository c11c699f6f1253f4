r"""Seismic instruments and vibration isolators (Angeles, Section 2.7.7).

A seismic instrument is a mass on a spring and dashpot inside a case that follows the
motion y(t) of the body it is fixed to. Its pick-up signal is the relative displacement
:math:`z = y - x`, which obeys :math:`\ddot z + 2\zeta\omega_n\dot z + \omega_n^2 z = \ddot y`
(Eq. 2.174). Read against the base acceleration, velocity or displacement it is

* an **accelerometer**, :math:`z/\ddot y = 1/(s^2 + 2\zeta\omega_n s + \omega_n^2)`, nominal
  sensitivity :math:`1/\omega_n^2` below resonance;
* a **velocity meter**, :math:`z/\dot y = s/(\cdot)`, nominal sensitivity
  :math:`1/(2\zeta\omega_n)` at :math:`\omega = \omega_n` (the book's normalisation
  :math:`\mu_V = r\mu` has the mid-band value :math:`1/(2\zeta)`);
* a **seismograph** (displacement meter), :math:`z/y = s^2/(\cdot)`, nominal sensitivity 1
  above resonance.

The normalised magnification of each is :math:`r^p\mu(r, \zeta)` with p = 0, 1, 2, and its
phase :math:`\phi + p\pi/2`, with :math:`\mu, \phi` from :mod:`mechlti.harmonic`.

The design procedures (usable band for an error tolerance, the damping ratio that
maximises it) are not in the book, which gives only the magnification factors and
qualitative rules; they are derived here from those factors and say so.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import _validation as _v
from . import harmonic
from ._constants import G
from ._result import Result, format_value
from .systems import SecondOrderSystem

__all__ = [
    "Accelerometer",
    "VelocityMeter",
    "Seismograph",
    "Band",
    "InstrumentDesign",
    "IsolatorDesign",
    "design_accelerometer",
    "design_seismograph",
    "design_velocity_meter",
    "design_isolator",
    "design_isolator_for",
    "EnvironmentIsolatorDesign",
    "DesignCheck",
]



def _fraction(value, name: str) -> float:
    x = _v.scalar(value, name, _v.positive)
    if not x < 1:
        raise ValueError(f"{name} must be in (0, 1); got {x!r}")
    if x < 1e-12:
        raise ValueError(f"{name} must be at least 1e-12 (a tolerance below rounding cannot be "
                         f"designed for); got {x!r}")
    return x


def _phase_limit(value) -> float | None:
    if value is None:
        return None
    x = _v.scalar(value, "phase_error", _v.positive)
    if not x < np.pi / 2:
        raise ValueError(f"phase_error must be in (0, pi/2) [rad]; got {x!r}")
    return x


def _quadratic_roots(b, c):
    """Real roots of u^2 + b u + c = 0 (ascending, stable), or ()."""
    disc = b * b - 4.0 * c
    if disc < 0:
        return ()
    q = -0.5 * (b + math.copysign(math.sqrt(disc), b))
    roots = sorted([q, c / q]) if q != 0 else [0.0, 0.0]
    return tuple(roots)


def _phase_ratio(zeta: float, phase: float) -> float:
    """Largest r with |phi(r)| = atan2(2 zeta r, 1 - r^2) <= phase (phase < pi/2).

    tan(phase) r^2 + 2 zeta r - tan(phase) = 0, positive root without cancellation; for
    zeta = 0 the phase is 0 below resonance and -pi above, so the limit is r = 1.
    """
    tp = math.tan(phase)
    return tp / (math.hypot(zeta, tp) + zeta)


def _amplitude_ratio(zeta: float, eps: float) -> float:
    """Largest r such that |mu(s) - 1| <= eps for all s in [0, r]

    mu = 1 + e <=> u^2 - 2(1 - 2 zeta^2) u + 1 - (1 + e)^-2 = 0 with u = r^2. The band ends
    at the first upward crossing of 1 + eps if the resonant peak rises above it (a peak
    that only touches 1 + eps, as at the optimal damping, does not end the band; the
    slack of 1e-12 absorbs the rounding of that tangency), else where mu falls to 1 - eps.
    """
    b = -2.0 * (1.0 - 2.0 * zeta * zeta)
    levels = [1.0 - eps]
    peak = harmonic.resonance(zeta).magnification
    if np.isfinite(peak) and peak > (1.0 + eps) * (1.0 + 1e-12) or zeta == 0.0:
        levels.append(1.0 + eps)
    limits = []
    for level in levels:
        c = 1.0 - level**-2
        limits += [u for u in _quadratic_roots(b, c) if u > 0]
    return math.sqrt(min(limits))


def _low_pass_limit(zeta: float, eps: float, phase: float | None) -> float:
    """Upper edge (frequency ratio) of the accelerometer's usable band."""
    r = _amplitude_ratio(zeta, eps)
    return r if phase is None else min(r, _phase_ratio(zeta, phase))


def _band_pass_half_width(zeta: float, eps: float, phase: float | None):
    """Band [r1, r2] of the velocity meter where 2 zeta mu_V >= 1 - eps (and |phi_V| <= phase).

    Both conditions read |1 - r^2| <= 2 zeta kappa r, whose solution is
    r in [sqrt(1 + (zeta kappa)^2) - zeta kappa, sqrt(1 + (zeta kappa)^2) + zeta kappa]
    """
    kappa = math.sqrt((1.0 - eps) ** -2 - 1.0)
    if phase is not None:
        kappa = min(kappa, math.tan(phase))
    h = zeta * kappa
    upper = math.hypot(1.0, h) + h
    return 1.0 / upper, upper


@dataclass(frozen=True, eq=False)
class Band(Result):
    """A frequency band [rad/s], with the matching frequency ratios."""

    low: float
    high: float
    low_ratio: float
    high_ratio: float

    _units = {"low": "rad/s", "high": "rad/s"}

    def _inline(self) -> str:
        return (f"{format_value(self.low, 'rad/s')} to {format_value(self.high, 'rad/s')} "
                f"(r = {format_value(self.low_ratio)} to {format_value(self.high_ratio)})")


class _Instrument:
    """Shared parts: parameters, transfer function, magnification, phase, usable band."""

    _power = 0  # the s**p in z / (input) = s**p / (s^2 + 2 zeta wn s + wn^2)
    _input = ""  # name of the measured signal
    __slots__ = ("_wn", "_zeta")

    def __init__(self, natural_frequency, damping_ratio):
        self._wn = _v.scalar(natural_frequency, "natural_frequency", _v.positive)
        self._zeta = _v.scalar(damping_ratio, "damping_ratio", _v.nonnegative)

    @classmethod
    def from_mass_damping_stiffness(cls, mass, damping, stiffness):
        """Build from the seismic mass, damping and stiffness.

        Parameters
        ----------
        mass : float
            Seismic mass, > 0 [kg]
        damping : float
            Damping coefficient, >= 0 [N·s/m]
        stiffness : float
            Stiffness, > 0 [N/m]
        """
        s = SecondOrderSystem(mass, damping, stiffness)
        return cls(s.natural_frequency, s.damping_ratio)

    @property
    def natural_frequency(self) -> float:
        """Natural frequency [rad/s]."""
        return self._wn

    @property
    def damping_ratio(self) -> float:
        """Damping ratio [-]."""
        return self._zeta

    def __repr__(self) -> str:
        return (f"{type(self).__name__}(natural_frequency={self._wn!r}, "
                f"damping_ratio={self._zeta!r})")

    def tf(self, *, name: str | None = None):
        """Transfer function from the measured base signal to the pick-up signal z = y - x.

        Parameters
        ----------
        name : str, optional
            Name of the python-control system.

        Returns
        -------
        control.TransferFunction
            :math:`s^p/(s^2 + 2\\zeta\\omega_n s + \\omega_n^2)`, input named after the measured
            signal, output ``z``.
        """
        import control as ct

        wn, z = self._wn, self._zeta
        num = [1.0] + [0.0] * self._power
        return ct.tf(num, [1.0, 2 * z * wn, wn * wn], inputs=[self._input], outputs=["z"],
                     name=name)

    @property
    def nominal_gain(self) -> float:
        """Nominal sensitivity :math:`|z/\\text{input}|` [m per unit of the measured signal]."""
        raise NotImplementedError

    def magnification(self, frequency_ratio):
        """Normalised magnification :math:`r^p\\mu(r, \\zeta)` (Figs. 2.38, 2.43, 2.45).

        Parameters
        ----------
        frequency_ratio : array_like
            :math:`\\omega/\\omega_n` [-]
        """
        r = _v.nonnegative(frequency_ratio, "frequency_ratio")
        out = r**self._power * np.asarray(harmonic.magnification_factor(r, self._zeta))
        return _v.finish(out, r)

    def phase(self, frequency_ratio):
        """Phase of z relative to the measured signal, :math:`\\phi + p\\pi/2`.

        Parameters
        ----------
        frequency_ratio : array_like
            :math:`\\omega/\\omega_n` [-]
        """
        r = _v.nonnegative(frequency_ratio, "frequency_ratio")
        out = np.asarray(harmonic.phase_angle(r, self._zeta)) + self._power * np.pi / 2
        return _v.finish(out, r)

    @property
    def nominal_magnification(self) -> float:
        r"""The magnification :meth:`magnification` of a perfect reading: 1, or
        :math:`1/(2\zeta)` at mid-band for the velocity meter [-]."""
        return 1.0

    def reading_error(self, frequency_ratio):
        """Fractional amplitude error :math:`r^p\\mu/\\mu_{nominal} - 1`.

        Parameters
        ----------
        frequency_ratio : array_like
            :math:`\\omega/\\omega_n` [-]
        """
        m = np.asarray(self.magnification(frequency_ratio))
        return _v.finish(m / self.nominal_magnification - 1.0, np.asarray(frequency_ratio))

    def _band_ratios(self, eps, phase):
        raise NotImplementedError

    def usable_band(self, amplitude_error, phase_error=None) -> Band:
        """Frequency range in which the reading stays within the given errors.

        Parameters
        ----------
        amplitude_error : float
            Largest fractional deviation of the amplitude from the nominal sensitivity,
            in (0, 1) [-]
        phase_error : float, optional
            Largest deviation of the phase from the nominal phase (0), in (0, π/2) [rad]

        Returns
        -------
        Band
            ``low``, ``high`` [rad/s] and the frequency ratios; the band is contiguous and
            contains the nominal point (r = 0 for the accelerometer, r = ∞ for the
            seismograph, r = 1 for the velocity meter).
        """
        eps = _fraction(amplitude_error, "amplitude_error")
        phase = _phase_limit(phase_error)
        lo, hi = self._band_ratios(eps, phase)
        return Band(lo * self._wn, hi * self._wn, lo, hi)


class Accelerometer(_Instrument):
    r"""Accelerometer: relative displacement z over base acceleration (Section 2.7.7.3).

    Parameters
    ----------
    natural_frequency : float
        Natural frequency, > 0 [rad/s]
    damping_ratio : float
        Damping ratio, >= 0 [-]

    Notes
    -----
    :math:`\mu_A = \mu` (Eq. 2.160); the reading is :math:`z\omega_n^2 \approx \ddot y` for
    :math:`r \ll 1` (a low-pass instrument).

    Examples
    --------
    >>> acc = Accelerometer(2 * 3.141592653589793 * 1000, 0.7)
    >>> band = acc.usable_band(0.01)
    >>> round(band.high_ratio, 4)
    0.4048
    """

    _power = 0
    _input = "ydd"
    __slots__ = ()

    @property
    def nominal_gain(self) -> float:
        """Static sensitivity :math:`1/\\omega_n^2` [m/(m/s²)]."""
        return 1.0 / self._wn**2

    def _band_ratios(self, eps, phase):
        return 0.0, _low_pass_limit(self._zeta, eps, phase)


class Seismograph(_Instrument):
    r"""Seismograph (displacement meter): z over base displacement (Section 2.7.7, Fig. 2.45).

    Parameters
    ----------
    natural_frequency : float
        Natural frequency, > 0 [rad/s]
    damping_ratio : float
        Damping ratio, >= 0 [-]

    Notes
    -----
    :math:`\mu_Y = r^2\mu` and :math:`\phi_Y = \pi + \phi` (Section 2.7.7, Fig. 2.45): a high-pass
    instrument, and :math:`\mu_Y(r) = \mu_A(1/r)`, :math:`\phi_Y(r) = -\phi_A(1/r)`, so its
    band is the accelerometer's mirrored. The book's remark that the slopes of the
    asymptotes differ by +20 dB/decade (the discussion of Fig. 2.45) does not hold: they
    differ by -40.

    Examples
    --------
    >>> s = Seismograph(1.0, 1 / 2 ** 0.5)
    >>> round(s.usable_band(0.05).low_ratio, 5)
    1.74426
    """

    _power = 2
    _input = "y"
    __slots__ = ()

    @property
    def nominal_gain(self) -> float:
        """High-frequency sensitivity, 1 [m/m]."""
        return 1.0

    def _band_ratios(self, eps, phase):
        r = _low_pass_limit(self._zeta, eps, phase)
        return (1.0 / r if r > 0 else math.inf), math.inf


class VelocityMeter(_Instrument):
    r"""Velocity meter: z over base velocity (Section 2.7.7.2).

    Parameters
    ----------
    natural_frequency : float
        Natural frequency, > 0 [rad/s]
    damping_ratio : float
        Damping ratio, > 0 [-]

    Notes
    -----
    :math:`\mu_V = r\mu`, :math:`\phi_V = \pi/2 + \phi` (Eq. 2.178). The curve peaks at r = 1
    with :math:`\mu_V = 1/(2\zeta)`, the nominal sensitivity; the book recommends heavy
    damping (ζ = 5, Fig. 2.44), which widens the band at the cost of sensitivity. Its
    useful range "from 0.2 ω_n to about 10 ω_n" for ζ = 5 is not a band of constant
    deviation: relative to the mid-band value :math:`\mu_V(1)`, the reading is -0.90 dB at
    r = 0.2 and -2.97 dB at r = 10 (:math:`\mu_V(r) = \mu_V(1/r)`). The -0.9 dB band is
    [0.2, 5] and the -3 dB band [0.099, 10.1]

    Examples
    --------
    >>> vm = VelocityMeter(1.0, 5.0)
    >>> band = vm.usable_band(1 - 2 ** -0.5)   # -3 dB
    >>> round(band.low_ratio, 5), round(band.high_ratio, 4)
    (0.09902, 10.099)
    """

    _power = 1
    _input = "yd"
    __slots__ = ()

    def __init__(self, natural_frequency, damping_ratio):
        super().__init__(natural_frequency, damping_ratio)
        if self._zeta == 0.0:
            raise ValueError("damping_ratio must be > 0 for a velocity meter (the undamped one "
                             "has an unbounded peak and no usable band); got 0.0")

    @property
    def nominal_gain(self) -> float:
        """Mid-band sensitivity :math:`1/(2\\zeta\\omega_n)` [m/(m/s)]."""
        return 1.0 / (2.0 * self._zeta * self._wn)

    @property
    def nominal_magnification(self) -> float:
        r"""Mid-band magnification :math:`r\mu(1, \zeta) = 1/(2\zeta)` [-]."""
        return 1.0 / (2.0 * self._zeta)

    def _band_ratios(self, eps, phase):
        return _band_pass_half_width(self._zeta, eps, phase)


# ----------------------------------------------------------------------------------------
# design from a specification
# ----------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class DesignCheck(Result):
    """A design checked against a shock or a random environment.

    Attributes
    ----------
    quantity : str
        What was checked, e.g. ``"peak relative displacement"``.
    value : float
        Its value under the environment [SI unit of the quantity]
    limit : float
        The limit it is held to [SI unit of the quantity]
    passes : bool
        ``value <= limit``.
    margin : float
        ``limit / value`` (> 1 passes) [-]
    method : str
        How the value was obtained.
    """

    quantity: str
    value: float
    limit: float
    passes: bool
    margin: float
    method: str


def _check(quantity, value, limit, method) -> DesignCheck:
    lim = _v.scalar(limit, "limit", _v.positive)
    return DesignCheck(quantity, float(value), lim, bool(value <= lim),
                       lim / value if value > 0 else math.inf, method)


def _environment_response(wn, zeta, environment, output, duration):
    """(value, method) of a base-excited oscillator's response to a pulse (its exact peak)
    or a PSD specification (rms, or the expected peak over ``duration``)."""
    from . import shock

    if isinstance(environment, shock.Pulse):
        return (environment.peak_response(wn, zeta, output=output, excitation="base"),
                f"exact peak under {environment!r}")
    if isinstance(environment, shock.PSDSpec):
        sys = SecondOrderSystem(1.0, 2.0 * zeta * wn, wn * wn)
        r = shock.random_response(sys, environment, output=output, excitation="base")
        if duration is None:
            return r.rms, "rms under the PSD specification"
        k = float(shock.peak_factor(r.zero_crossing_rate, duration))
        return k * r.rms, (f"expected peak over {duration:g} s: peak factor {k:.4g} (Davenport) "
                           f"x rms {r.rms:.4g}")
    raise TypeError(f"environment must be a mechlti.shock pulse or PSDSpec; got "
                    f"{type(environment).__name__}")


@dataclass(frozen=True, eq=False)
class InstrumentDesign(Result):
    """An instrument designed to a specification (SI units, frequencies in rad/s).

    ``mass``, ``stiffness`` and ``damping`` are ``None`` unless a mass was given.
    ``worst_amplitude_error`` and ``worst_phase_error`` are the largest errors inside the
    achieved band (computed, not assumed).
    """

    kind: str
    natural_frequency: float
    damping_ratio: float
    band: Band
    amplitude_error: float
    phase_error: float | None
    worst_amplitude_error: float
    worst_phase_error: float
    mass: float | None = None
    stiffness: float | None = None
    damping: float | None = None

    _units = {"natural_frequency": "rad/s", "phase_error": "rad", "worst_phase_error": "rad",
              "mass": "kg", "stiffness": "N/m", "damping": "N s/m"}
    _labels = {"band": "usable band"}

    def check(self, environment, stroke, *, duration=None) -> DesignCheck:
        """Hold the seismic mass's travel within a stroke limit under a shock or a PSD.

        Parameters
        ----------
        environment : Pulse or PSDSpec
            A base-acceleration pulse (:mod:`mechlti.shock`) or PSD specification.
        stroke : float
            Largest admissible relative displacement of the seismic mass, > 0 [m]
        duration : float, optional
            For a PSD: the exposure, to check the expected peak (Davenport) instead of the
            rms [s]

        Returns
        -------
        DesignCheck
        """
        value, how = _environment_response(self.natural_frequency, self.damping_ratio,
                                           environment, "displacement", duration)
        from .shock import PSDSpec

        random_rms = isinstance(environment, PSDSpec) and duration is None
        quantity = "rms relative displacement" if random_rms else "peak relative displacement"
        return _check(quantity, value, stroke, how)

    @property
    def instrument(self):
        """The designed instrument object."""
        cls = {"accelerometer": Accelerometer, "seismograph": Seismograph,
               "velocity meter": VelocityMeter}[self.kind]
        return cls(self.natural_frequency, self.damping_ratio)


def _worst_errors(inst: _Instrument, band: Band, samples: int = 20001):
    lo, hi = band.low_ratio, band.high_ratio
    if math.isinf(hi):  # seismograph: sample 1/r on (0, 1/lo]
        r = 1.0 / np.linspace(1.0 / lo, 0.0, samples)[:-1]
    else:
        r = np.linspace(lo, hi, samples)
    extra = []
    res = harmonic.resonance(inst.damping_ratio).frequency_ratio
    if inst._power == 0 and np.isfinite(res) and lo <= res <= hi:
        extra.append(res)  # accelerometer: the resonant peak
    if inst._power == 2 and np.isfinite(res) and res > 0 and lo <= 1.0 / res:
        extra.append(1.0 / res)  # seismograph: its mirror image
    r = np.concatenate([r, extra])
    amp = float(np.max(np.abs(np.asarray(inst.reading_error(r)))))
    ph = np.asarray(inst.phase(r))
    return amp, float(np.max(np.abs(ph)))


def _make_design(kind, inst, band, eps, phase, mass):
    amp, ph = _worst_errors(inst, band)
    extra = {}
    if mass is not None:
        m = _v.scalar(mass, "mass", _v.positive)
        wn, z = inst.natural_frequency, inst.damping_ratio
        s = SecondOrderSystem.from_natural_frequency(wn, z, m)
        extra = {"mass": m, "stiffness": s.stiffness, "damping": s.damping}
    return InstrumentDesign(kind, inst.natural_frequency, inst.damping_ratio, band, eps, phase,
                            amp, ph, **extra)


def _best_low_pass_zeta(eps: float, phase: float | None) -> float:
    """Damping ratio that maximises the accelerometer band for the tolerances.

    Without a phase limit: the ratio whose resonant peak is exactly 1 + eps,
    1/(2 zeta sqrt(1 - zeta^2)) = 1 + eps. Beyond it the band is set by mu = 1 - eps and
    shrinks as zeta grows; below it the peak exceeds 1 + eps and the band shrinks as zeta
    falls. The phase band shrinks as zeta grows, so with a phase limit the optimum is
    where the rising amplitude branch meets the phase limit, if that comes first.
    """
    from scipy import optimize

    p = 1.0 / (1.0 + eps)  # = 2 zeta sqrt(1 - zeta^2)
    z_amp = math.sqrt(0.5 * (1.0 - math.sqrt((1.0 - p) * (1.0 + p))))
    if phase is None or _phase_ratio(z_amp, phase) >= _amplitude_ratio(z_amp, eps):
        return z_amp
    # below z_amp the amplitude edge rises with zeta and the phase edge falls: they cross once
    return optimize.brentq(lambda z: _amplitude_ratio(z, eps) - _phase_ratio(z, phase),
                           0.0, z_amp, xtol=1e-15, rtol=1e-15)


def _low_pass_design(amplitude_error, phase_error, damping_ratio):
    """Validated tolerances, the damping ratio (given, or the best) and r_max."""
    eps = _fraction(amplitude_error, "amplitude_error")
    phase = _phase_limit(phase_error)
    if damping_ratio is None:
        zeta = _best_low_pass_zeta(eps, phase)
    else:
        zeta = _v.scalar(damping_ratio, "damping_ratio", _v.nonnegative)
    return eps, phase, zeta, _low_pass_limit(zeta, eps, phase)


def design_accelerometer(max_frequency, amplitude_error, *, damping_ratio=None, mass=None,
                         phase_error=None) -> InstrumentDesign:
    r"""Accelerometer whose reading stays within the tolerances from 0 to ``max_frequency``.

    Parameters
    ----------
    max_frequency : float
        Highest frequency to be measured, > 0 [rad/s]
    amplitude_error : float
        Largest fractional amplitude error, in (0, 1) [-]
    damping_ratio : float, optional
        Damping ratio, >= 0; by default the one that maximises the usable band [-]
    mass : float, optional
        Seismic mass, to obtain stiffness and damping [kg]
    phase_error : float, optional
        Largest phase error, in (0, π/2) [rad]

    Returns
    -------
    InstrumentDesign
        The natural frequency puts the band's upper edge at ``max_frequency``: the stiffest
        spring is not needed, the softest allowed one (the most sensitive instrument,
        sensitivity :math:`1/\omega_n^2`) is returned.

    Notes
    -----
    Derived from Eq. 2.160 (the book gives no design procedure). Without a phase limit the
    best damping ratio puts the resonant peak at exactly :math:`1+\varepsilon`:
    :math:`1/(2\zeta\sqrt{1-\zeta^2}) = 1 + \varepsilon` (ζ = 0.6556 for 1 %), giving
    :math:`r_{max} = 0.5834`.

    Examples
    --------
    >>> d = design_accelerometer(2 * 3.141592653589793 * 500, 0.01)
    >>> round(d.damping_ratio, 5), round(d.band.high_ratio, 5)
    (0.6556, 0.58343)
    """
    w_max = _v.scalar(max_frequency, "max_frequency", _v.positive)
    eps, phase, zeta, r_max = _low_pass_design(amplitude_error, phase_error, damping_ratio)
    inst = Accelerometer(w_max / r_max, zeta)
    return _make_design("accelerometer", inst, inst.usable_band(eps, phase), eps, phase, mass)


def design_seismograph(min_frequency, amplitude_error, *, damping_ratio=None, mass=None,
                       phase_error=None) -> InstrumentDesign:
    r"""Seismograph whose reading stays within the tolerances above ``min_frequency``.

    Parameters
    ----------
    min_frequency : float
        Lowest frequency to be measured, > 0 [rad/s]
    amplitude_error : float
        Largest fractional amplitude error, in (0, 1) [-]
    damping_ratio : float, optional
        Damping ratio, >= 0; by default the one that maximises the usable band [-]
    mass : float, optional
        Seismic mass, to obtain stiffness and damping [kg]
    phase_error : float, optional
        Largest phase error, in (0, π/2) [rad]

    Returns
    -------
    InstrumentDesign
        The natural frequency puts the band's lower edge at ``min_frequency`` (the
        stiffest admissible spring).

    Notes
    -----
    The mirror image of :func:`design_accelerometer`: :math:`\mu_Y(r) = \mu_A(1/r)`, so
    :math:`r_{min} = 1/r_{max}` with the same damping ratio.

    Examples
    --------
    >>> d = design_seismograph(1.0, 0.05)
    >>> round(d.band.low_ratio, 5)
    1.15221
    """
    w_min = _v.scalar(min_frequency, "min_frequency", _v.positive)
    eps, phase, zeta, r_max = _low_pass_design(amplitude_error, phase_error, damping_ratio)
    inst = Seismograph(w_min * r_max, zeta)  # r_min = 1 / r_max
    return _make_design("seismograph", inst, inst.usable_band(eps, phase), eps, phase, mass)


def design_velocity_meter(min_frequency, max_frequency, amplitude_error, *, damping_ratio=None,
                          mass=None, phase_error=None) -> InstrumentDesign:
    r"""Velocity meter whose reading stays within the tolerances over a frequency band.

    Parameters
    ----------
    min_frequency : float
        Lowest frequency to be measured, > 0 [rad/s]
    max_frequency : float
        Highest frequency to be measured, > ``min_frequency`` [rad/s]
    amplitude_error : float
        Largest fractional amplitude error relative to the mid-band value, in (0, 1) [-]
    damping_ratio : float, optional
        Damping ratio, > 0; by default the smallest that covers the band (the most
        sensitive instrument: sensitivity :math:`1/(2\zeta\omega_n)` falls with ζ) [-]
    mass : float, optional
        Seismic mass, to obtain stiffness and damping [kg]
    phase_error : float, optional
        Largest phase error, in (0, π/2) [rad]

    Returns
    -------
    InstrumentDesign
        :math:`\omega_n = \sqrt{\omega_{min}\omega_{max}}`, the geometric centre of the band
        (the band is symmetric in :math:`\log r`).

    Raises
    ------
    ValueError
        If a given damping ratio cannot cover the band: its band ratio
        :math:`(\sqrt{1+h^2}+h)^2`, :math:`h = \zeta\kappa`, is smaller than
        :math:`\omega_{max}/\omega_{min}`.

    Notes
    -----
    From :math:`\mu_V = r\mu` (Eq. 2.178): both tolerances read
    :math:`|1-r^2| \le 2\zeta\kappa r`, with :math:`\kappa = \sqrt{(1-\varepsilon)^{-2}-1}`
    for the amplitude and :math:`\kappa = \tan\phi_{max}` for the phase.

    Examples
    --------
    >>> d = design_velocity_meter(0.2, 10.0, 0.1)
    >>> round(d.natural_frequency, 6), round(d.damping_ratio, 3)
    (1.414214, 7.154)
    """
    w1 = _v.scalar(min_frequency, "min_frequency", _v.positive)
    w2 = _v.scalar(max_frequency, "max_frequency", _v.positive)
    if not w2 > w1:
        raise ValueError(f"max_frequency must be > min_frequency; got {w2!r} <= {w1!r}")
    eps = _fraction(amplitude_error, "amplitude_error")
    phase = _phase_limit(phase_error)
    kappa = math.sqrt((1.0 - eps) ** -2 - 1.0)
    if phase is not None:
        kappa = min(kappa, math.tan(phase))
    ratio = math.sqrt(w2 / w1)  # needed upper band edge in r, with wn at the centre
    h_needed = 0.5 * (ratio - 1.0 / ratio)  # sqrt(1 + h^2) + h = ratio
    if damping_ratio is None:
        zeta = h_needed / kappa
    else:
        zeta = _v.scalar(damping_ratio, "damping_ratio", _v.positive)
        if zeta * kappa < h_needed * (1 - 1e-12):
            _, upper = _band_pass_half_width(zeta, eps, phase)
            raise ValueError(
                f"damping_ratio {zeta!r} cannot cover the band: its usable band spans a "
                f"frequency ratio of {upper * upper:.6g}, the specification "
                f"{w2 / w1:.6g}; damping_ratio must be at least {h_needed / kappa:.6g}")
    inst = VelocityMeter(math.sqrt(w1 * w2), zeta)
    return _make_design("velocity meter", inst, inst.usable_band(eps, phase), eps, phase, mass)


@dataclass(frozen=True, eq=False)
class IsolatorDesign(Result):
    """A vibration isolator (SI units, frequencies in rad/s)."""

    excitation_frequency: float
    max_transmissibility: float
    mass: float
    damping_ratio: float
    natural_frequency: float
    stiffness: float
    damping: float
    static_deflection: float
    frequency_ratio: float
    transmissibility: float
    resonant_transmissibility: float

    _units = {"excitation_frequency": "rad/s", "mass": "kg", "natural_frequency": "rad/s",
              "stiffness": "N/m", "damping": "N s/m", "static_deflection": "m"}

    def system(self):
        """The isolated mass as a :class:`mechlti.SecondOrderSystem`."""
        return SecondOrderSystem(self.mass, self.damping, self.stiffness)

    def check(self, environment, limit, *, duration=None) -> DesignCheck:
        """The acceleration the mount transmits to the mass under a shock or a PSD.

        Parameters
        ----------
        environment : Pulse or PSDSpec
            A base-acceleration pulse (:mod:`mechlti.shock`) or PSD specification.
        limit : float
            Largest admissible absolute acceleration of the mass (peak for a pulse, rms
            for a PSD unless ``duration`` is given), > 0 [m/s²]
        duration : float, optional
            For a PSD: the exposure, to check the expected peak instead of the rms [s]

        Returns
        -------
        DesignCheck
        """
        value, how = _environment_response(self.natural_frequency, self.damping_ratio,
                                           environment, "acceleration", duration)
        return _check("transmitted acceleration", value, limit, how)


def design_isolator(excitation_frequency, max_transmissibility, mass, *,
                    damping_ratio=0.1) -> IsolatorDesign:
    r"""Stiffness and damping that keep the transmissibility below a bound at a frequency.

    Parameters
    ----------
    excitation_frequency : float
        Lowest frequency of the disturbing force or base motion, > 0 [rad/s]
    max_transmissibility : float
        Largest admissible transmissibility :math:`\mu_F` there, in (0, 1) [-]
    mass : float
        Isolated mass, > 0 [kg]
    damping_ratio : float, optional
        Damping ratio of the mount, >= 0 (0.1 by default, a rubber mount: lower damping
        isolates better above :math:`\sqrt2\omega_n` but amplifies more at resonance) [-]

    Returns
    -------
    IsolatorDesign
        The stiffest mount that meets the bound (softer mounts isolate better but sag
        more): :math:`\mu_F(r^*, \zeta) = T^*`, :math:`\omega_n = \omega/r^*`,
        :math:`k = m\omega_n^2`, :math:`c = 2\zeta m\omega_n`, static deflection
        :math:`g/\omega_n^2`, and the peak transmissibility met when passing resonance.

    Notes
    -----
    :math:`\mu_F = T^*` (Eq. 2.168) is the quadratic
    :math:`T^{*2}u^2 + (4\zeta^2T^{*2} - 2T^{*2} - 4\zeta^2)u + T^{*2} - 1 = 0` in
    :math:`u = r^2`, with one positive root, above 2 (:math:`r > \sqrt 2`, the book's
    isolation rule). :math:`\mu_F` decreases for :math:`r > \sqrt2`, so any
    :math:`\omega_n \le \omega/r^*` meets the bound.

    See Also
    --------
    design_isolator_for : the same design against a shock pulse or a PSD specification,
        where the limit is an acceleration rather than a transmissibility.

    Examples
    --------
    >>> d = design_isolator(2 * 3.141592653589793 * 30, 0.1, 50.0, damping_ratio=0.0)
    >>> round(d.frequency_ratio ** 2, 10)   # 1 + 1/T for zeta = 0
    11.0
    """
    w = _v.scalar(excitation_frequency, "excitation_frequency", _v.positive)
    T = _fraction(max_transmissibility, "max_transmissibility")
    m = _v.scalar(mass, "mass", _v.positive)
    z = _v.scalar(damping_ratio, "damping_ratio", _v.nonnegative)
    t2, z2 = T * T, z * z
    if t2 < 1e-280:
        raise ValueError(f"max_transmissibility must be at least 1e-140 (the frequency ratio "
                         f"it needs, about 1/sqrt(T), must stay representable); got {T!r}")
    roots = _quadratic_roots((4 * z2 * t2 - 2 * t2 - 4 * z2) / t2, (t2 - 1) / t2)
    u = max(roots)
    r = math.sqrt(u)
    wn = w / r
    mount = SecondOrderSystem.from_natural_frequency(wn, z, m)
    peak_r2 = (math.sqrt(1 + 8 * z2) - 1) / (4 * z2) if z > 0 else 1.0
    peak = float(harmonic.transmissibility(math.sqrt(peak_r2), z))
    return IsolatorDesign(
        excitation_frequency=w, max_transmissibility=T, mass=m, damping_ratio=z,
        natural_frequency=wn, stiffness=mount.stiffness, damping=mount.damping,
        static_deflection=G / (wn * wn), frequency_ratio=r,
        transmissibility=float(harmonic.transmissibility(r, z)),
        resonant_transmissibility=peak,
    )


@dataclass(frozen=True, eq=False)
class EnvironmentIsolatorDesign(Result):
    """An isolator designed against a shock or a random environment (SI units).

    ``transmitted`` is the absolute acceleration of the mass (the exact peak for a pulse,
    the rms for a PSD), ``travel`` the relative displacement (likewise) that the mount
    must allow.
    """

    environment: str
    limit: float
    mass: float
    damping_ratio: float
    natural_frequency: float
    stiffness: float
    damping: float
    static_deflection: float
    transmitted: float
    travel: float

    _units = {"limit": "m/s²", "mass": "kg", "natural_frequency": "rad/s", "stiffness": "N/m",
              "damping": "N s/m", "static_deflection": "m", "transmitted": "m/s²",
              "travel": "m"}

    def system(self):
        """The isolated mass as a :class:`mechlti.SecondOrderSystem`."""
        return SecondOrderSystem(self.mass, self.damping, self.stiffness)


def design_isolator_for(environment, limit, mass, *, damping_ratio=0.1,
                        samples: int = 48) -> EnvironmentIsolatorDesign:
    r"""The stiffest mount that keeps the transmitted acceleration within a limit under a
    shock pulse or a random (PSD) base acceleration.

    Parameters
    ----------
    environment : Pulse or PSDSpec
        The base acceleration: a pulse of :mod:`mechlti.shock` (the limit holds the exact
        peak) or a PSD specification (the limit holds the rms).
    limit : float
        Largest admissible absolute acceleration of the mass, > 0 and below the input's own
        level (its peak, or its rms) [m/s²]
    mass : float
        Isolated mass, > 0 [kg]
    damping_ratio : float, optional
        Damping ratio of the mount, in (0, 1) [-]
    samples : int, optional
        Natural frequencies tried on a logarithmic grid before the bracketed refinement [-]

    Returns
    -------
    EnvironmentIsolatorDesign

    Notes
    -----
    The transmitted acceleration is not monotonic in the mount's natural frequency when
    the input's spectrum has structure (a resonance inside a PSD's band transmits more
    than a stiffer mount above it), so the search scans a logarithmic grid of natural
    frequencies from stiff (above the input's content) to soft, takes the stiffest grid
    point that meets the limit, and refines between it and the stiffer neighbour by
    Brent's method. :func:`design_isolator` designs against a harmonic input.
    """
    from scipy import optimize

    from . import shock

    lim = _v.scalar(limit, "limit", _v.positive)
    m = _v.scalar(mass, "mass", _v.positive)
    z = _v.scalar(damping_ratio, "damping_ratio", _v.positive)
    if not z < 1:
        raise ValueError(f"damping_ratio must be in (0, 1); got {z!r}")
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 4:
        raise ValueError(f"samples must be a whole number >= 4; got {samples!r}")
    if isinstance(environment, shock.Pulse):
        level = abs(environment.amplitude)
        d = environment.duration
        hi, lo = 2 * math.pi * 20.0 / d, 2 * math.pi * 0.01 / d
        kind = f"{environment!r}, peak"
    elif isinstance(environment, shock.PSDSpec):
        level = environment.rms
        hi = 2 * math.pi * 4.0 * float(environment.frequencies[-1])
        lo = 2 * math.pi * 0.01 * float(environment.frequencies[0])
        kind = f"{environment!r}, rms"
    else:
        raise TypeError(f"environment must be a mechlti.shock pulse or PSDSpec; got "
                        f"{type(environment).__name__}")
    if lim >= level:
        raise ValueError(f"limit must be below the input's own level {level:.6g} m/s² (a rigid "
                         f"mount already meets {lim!r})")

    def transmitted(wn):
        return _environment_response(wn, z, environment, "acceleration", None)[0]

    grid = np.geomspace(hi, lo, int(samples))
    values = [transmitted(w) for w in grid]
    ok = [i for i, v in enumerate(values) if v <= lim]
    if not ok:
        raise ValueError(f"no mount with natural frequency down to {lo:.4g} rad/s and damping "
                         f"ratio {z!r} keeps the transmitted acceleration below {lim!r} m/s² "
                         f"(the softest tried transmits {values[-1]:.4g})")
    i = ok[0]
    wn = float(grid[i])
    if i > 0:
        wn = optimize.brentq(lambda w: transmitted(w) - lim, grid[i], grid[i - 1],
                             xtol=1e-12, rtol=1e-10)
    mount = SecondOrderSystem.from_natural_frequency(wn, z, m)
    travel = _environment_response(wn, z, environment, "displacement", None)[0]
    return EnvironmentIsolatorDesign(
        environment=kind, limit=lim, mass=m, damping_ratio=z, natural_frequency=wn,
        stiffness=mount.stiffness, damping=mount.damping, static_deflection=G / (wn * wn),
        transmitted=transmitted(wn), travel=travel)

