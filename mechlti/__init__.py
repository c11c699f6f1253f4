"""mechlti: dynamic response of linear mechanical systems, on python-control.

Modules
-------
sdof
    Closed-form time responses of first- and second-order systems (Angeles, Ch. 2).
harmonic
    Harmonic response, magnification factors, transmissibility (Section 2.7).
instruments
    Accelerometer, seismograph, velocity meter and isolator design (Section 2.7.7).
discrete
    Zero-order-hold discretisation from the closed forms, and fast simulation.
identify
    Damping identification (logarithmic decrement).
systems
    :class:`SecondOrderSystem` and :class:`FirstOrderSystem`, thin holders of physical
    parameters that build python-control objects.
plotting
    Figures (imports matplotlib when first used; never touches global state).

Importing mechlti imports numpy and scipy only: python-control and matplotlib load
when a function needs them, sympy never at import.
"""

from . import discrete, harmonic, identify, instruments, sdof
from .systems import FirstOrderSystem, MultiDofSystem, SecondOrderSystem

__version__ = "0.1.0"

__all__ = [
    "SecondOrderSystem",
    "FirstOrderSystem",
    "MultiDofSystem",
    "sdof",
    "discrete",
    "harmonic",
    "instruments",
    "identify",
    "__version__",
]
