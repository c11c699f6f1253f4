"""The one base of mechlti's result objects.

Every public result is a frozen dataclass deriving from :class:`Result`. A subclass
declares the unit of each field once, in ``_units``; the base gives it

* ``to_dict()``: plain Python values (arrays become lists, complex numbers
  ``{"real": ..., "imag": ...}``, nested results dictionaries), ready for ``json.dumps``
  once the non-finite floats are encoded;
* ``__str__``: an aligned two-column table, one row per scalar field, with units; a
  nested result contributes its rows prefixed by the field's label, or one row when it
  defines ``_inline``; an array field shows its shape, except the 1-D fields named in
  ``_columns``, which are printed as the columns of a table (a modal table, say), and
  those named in ``_hidden``, which only ``to_dict()`` shows.

The model is python-control's single ``TimeResponseData``: one type, one way to print,
one way to export. The command line prints ``str(result)`` and, with ``--json``,
``to_dict()``.
"""

from __future__ import annotations

import contextlib
import contextvars
import math
import numbers
from dataclasses import dataclass, fields
from typing import Any, ClassVar

import numpy as np

__all__: list[str] = []  # private module

# When set, every value in rad/s is also given in Hz: ``str`` appends "(f Hz)", and
# ``to_dict`` adds a ``<field>_hz`` entry next to each rad/s field. The command line sets
# it under ``--hz``, so that a user who typed Hz reads Hz.
_ALSO_HZ = contextvars.ContextVar("mechlti_also_hz", default=False)


@contextlib.contextmanager
def also_in_hz(enabled: bool = True):
    """Within the block, results also report their angular frequencies in Hz."""
    token = _ALSO_HZ.set(bool(enabled))
    try:
        yield
    finally:
        _ALSO_HZ.reset(token)


def _in_hz(value):
    """A rad/s value (scalar or array) in Hz."""
    return value / (2 * math.pi) if not isinstance(value, (list, tuple)) else [
        _in_hz(v) for v in value]


def format_value(value: Any, unit: str = "") -> str:
    """A value as the tables print it: six significant digits, then the unit."""
    if value is None:
        return "n/a"
    if isinstance(value, (bool, np.bool_)):
        return str(bool(value))
    if isinstance(value, numbers.Integral):
        text = str(int(value))
    elif isinstance(value, numbers.Real):
        v = float(value)
        if math.isnan(v):
            return "n/a"
        text = "inf" if v == math.inf else "-inf" if v == -math.inf else f"{v:.6g}"
        if unit == "rad/s" and _ALSO_HZ.get():
            return f"{text} rad/s ({v / (2 * math.pi):.6g} Hz)"
    elif isinstance(value, numbers.Complex):
        z = complex(value)
        text = f"{z.real:.6g}{z.imag:+.6g}j"
    else:
        return str(value)
    return f"{text} {unit}".rstrip()


def plain(value: Any) -> Any:
    """``value`` as plain Python data (lists, dicts, floats, ints, str, None)."""
    if isinstance(value, Result):
        return value.to_dict()
    if isinstance(value, np.ndarray):
        if value.dtype.kind == "c":
            return {"real": value.real.tolist(), "imag": value.imag.tolist()}
        return value.tolist()
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, numbers.Real):
        return float(value)
    if isinstance(value, numbers.Complex):
        z = complex(value)
        return {"real": z.real, "imag": z.imag}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    return value


def _same(a, b) -> bool:
    """Equality that treats two NaNs as equal and arrays element by element."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return np.shape(a) == np.shape(b) and bool(np.array_equal(a, b, equal_nan=True))
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    result = a == b
    return bool(result) if not isinstance(result, np.ndarray) else bool(np.all(result))


@dataclass(frozen=True, eq=False)
class Result:
    """Base of the frozen result dataclasses: ``to_dict()``, an aligned ``str`` and ``==``.

    Subclasses are declared ``@dataclass(frozen=True, eq=False)`` so that this ``==``,
    which compares array fields element by element, is the one used. Results are not
    hashable (their fields may be arrays).
    """

    # field name -> unit, printed after the value
    _units: ClassVar[dict[str, str]] = {}
    # field name -> label, where the label is not the name with spaces
    _labels: ClassVar[dict[str, str]] = {}
    # 1-D fields of one length printed as the columns of a table after the scalar rows
    _columns: ClassVar[tuple[str, ...]] = ()
    # fields left out of the printed table (still in to_dict): matrices, say
    _hidden: ClassVar[tuple[str, ...]] = ()

    def __eq__(self, other) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        for f in fields(self):
            a, b = getattr(self, f.name), getattr(other, f.name)
            if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
                if not (np.shape(a) == np.shape(b) and np.array_equal(a, b, equal_nan=True)):
                    return False
            elif isinstance(a, dict) and isinstance(b, dict):
                if a.keys() != b.keys() or any(not _same(a[k], b[k]) for k in a):
                    return False
            elif not _same(a, b):
                return False
        return True

    __hash__ = None

    def to_dict(self) -> dict:
        """The fields as plain Python data (arrays as lists, complex as real and imag)."""
        out = {}
        for f in fields(self):
            value = getattr(self, f.name)
            out[f.name] = plain(value)
            if _ALSO_HZ.get() and self._units.get(f.name) == "rad/s" and value is not None:
                out[f.name + "_hz"] = plain(_in_hz(value))
        return out

    def _label(self, name: str) -> str:
        return self._labels.get(name, name.replace("_", " "))

    def _inline(self) -> str | None:
        """One-line text used when this result is a field of another; None for rows."""
        return None

    def _rows(self) -> list[tuple[str, str]]:
        rows = []
        for f in fields(self):
            if f.name in self._columns or f.name in self._hidden:
                continue
            value = getattr(self, f.name)
            label = self._label(f.name)
            if isinstance(value, Result):
                inline = value._inline()
                if inline is not None:
                    rows.append((label, inline))
                else:
                    rows += [(f"{label}: {k}", v) for k, v in value._rows()]
            elif isinstance(value, np.ndarray) and value.ndim > 0:
                rows.append((label, f"array of shape {value.shape}"))
            elif isinstance(value, (list, tuple, dict)):
                rows.append((label, f"{type(value).__name__} of {len(value)} items"))
            else:
                rows.append((label, format_value(value, self._units.get(f.name, ""))))
        return rows

    def _table(self) -> list[str]:
        if not self._columns:
            return []
        heads = []
        for name in self._columns:
            unit = self._units.get(name, "")
            heads.append(self._label(name) + (f" [{unit}]" if unit else ""))
        cols = [[format_value(v) for v in getattr(self, name)] for name in self._columns]
        if _ALSO_HZ.get():
            for name in self._columns:
                if self._units.get(name) == "rad/s":
                    heads.append(self._label(name) + " [Hz]")
                    cols.append([format_value(v) for v in _in_hz(getattr(self, name))])
        body = [[str(i + 1) for i in range(len(cols[0]))]] + cols
        heads = ["#"] + heads
        widths = [max(len(h), *(len(x) for x in c)) if c else len(h)
                  for h, c in zip(heads, body, strict=True)]
        lines = ["  ".join(h.rjust(w) for h, w in zip(heads, widths, strict=True))]
        for r in range(len(body[0])):
            lines.append("  ".join(c[r].rjust(w) for c, w in zip(body, widths, strict=True)))
        return lines

    def __str__(self) -> str:
        rows = self._rows()
        table = self._table()
        if not rows and not table:
            return type(self).__name__
        out = []
        if rows:
            width = max(len(k) for k, _ in rows)
            out = [f"{k:<{width}}  {v}" for k, v in rows]
        if table:
            out += ([""] if out else []) + table
        return "\n".join(out)
