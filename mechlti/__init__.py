"""mechlti: dynamic response of linear mechanical systems, on python-control."""
__version__ = "0.1.0"
from . import sdof  # noqa: F401
