"""mechlti: dynamic response of linear mechanical systems, on python-control.

Modules
-------
sdof
    Closed-form time responses of second-order systems (Angeles, Ch. 2).
first_order
    Closed forms of first-order systems: unit, total and harmonic responses.
damping
    Decrement, damping ratio, energy per cycle and equivalent dashpots; the damping
    regimes (Sections 1.7, 2.3.2.1, 2.7.5, 2.9).
elements
    Springs, dashpots, their arrays and friction forces (Sections 1.5, 1.7, 1.8).
harmonic
    Harmonic response, magnification factors, transmissibility (Section 2.7).
instruments
    Accelerometer, seismograph, velocity meter and isolator design (Section 2.7.7).
periodic
    Fourier series and the periodic response (Section 2.8).
coulomb
    Mass and spring with Coulomb friction (Section 2.9).
shock
    Shock pulses and their exact responses, shock response spectra, PSD specifications and
    random response.
modal
    Normal and complex modes of n-dof systems, damping models, FRF matrices, modal
    superposition.
discrete
    Zero-order-hold discretisation from the closed forms, and fast simulation.
frf
    Frequency-response functions (H1, H2, Hv) and coherence estimated from force and
    response records.
identify
    Damping identification from records: logarithmic decrement, free-decay fit,
    half-power points and FRF fit.
records
    Time records and FRFs from CSV and UFF files.
lagrange, models
    Equations of motion, equilibria and linear models from energies, and the Chapter 1
    systems ready-made (Ch. 1; these import sympy, so ``import mechlti`` does not load them:
    ``from mechlti import lagrange, models``).
systems
    :class:`SecondOrderSystem` and :class:`FirstOrderSystem`, thin holders of physical
    parameters that build python-control objects.
plotting
    Figures (imports matplotlib when first used; never touches global state).

Importing mechlti imports numpy and scipy only: python-control and matplotlib load
when a function needs them, sympy never at import.
"""

from . import (
    coulomb,
    damping,
    discrete,
    elements,
    first_order,
    frf,
    harmonic,
    identify,
    instruments,
    modal,
    periodic,
    records,
    sdof,
    shock,
)
from ._warnings import MechltiWarning
from .systems import FirstOrderSystem, MultiDofSystem, SecondOrderSystem

__version__ = "0.1.0"

# modules loaded on first access (they import sympy or matplotlib): ``mechlti.lagrange``
# works after ``import mechlti`` without making the import heavy
_LAZY = ("lagrange", "models", "plotting", "tour", "cli")


def __getattr__(name):
    if name in _LAZY:
        import importlib

        module = importlib.import_module(f".{name}", __name__)
        globals()[name] = module
        return module
    raise AttributeError(f"module 'mechlti' has no attribute {name!r}")


def __dir__():
    return sorted({*globals(), *_LAZY})

__all__ = [
    "SecondOrderSystem",
    "FirstOrderSystem",
    "MultiDofSystem",
    "sdof",
    "first_order",
    "damping",
    "elements",
    "discrete",
    "modal",
    "harmonic",
    "instruments",
    "periodic",
    "coulomb",
    "frf",
    "identify",
    "records",
    "shock",
    "MechltiWarning",
    "__version__",
]
