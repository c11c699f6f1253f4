"""Measured records: time histories and FRFs read from CSV and UFF (type 58) files, and
FRFs written to UFF.

Every malformed input raises a ``ValueError`` that names the file and the line (CSV) or
the record (UFF). Reading never writes anything; :func:`write_frf` writes a whole file or
none.
"""

from __future__ import annotations

import csv
import os
import tempfile

import numpy as np

__all__ = ["read_csv_columns", "read_time_record", "read_frf", "write_frf"]


def _column_index(spec, header, path, what):
    if spec is None:
        return None
    if isinstance(spec, (int, np.integer)) and not isinstance(spec, bool):
        return int(spec)
    text = str(spec)
    if text.lstrip("-").isdigit():
        return int(text)
    if header is None:
        raise ValueError(f"{path}: {what} column {text!r} is a name, but the file has no header")
    if text not in header:
        raise ValueError(f"{path}: no {what} column named {text!r}; the header has {header}")
    return header.index(text)


def read_csv_columns(path, columns, *, what=None):
    """Numeric columns of a CSV file, chosen by name or 0-based index.

    Parameters
    ----------
    path : str or os.PathLike
        The file. Lines starting with ``#`` are comments; a first line that is not all
        numbers is the header; the delimiter (comma, semicolon, tab or spaces) is sniffed.
    columns : sequence of (int or str)
        The columns wanted, by 0-based index or header name.
    what : sequence of str, optional
        What each column is, for error messages.

    Returns
    -------
    list of numpy.ndarray
        One float array per requested column.
    """
    path = os.fspath(path)
    what = list(what) if what is not None else [f"#{i}" for i in range(len(columns))]
    _check_file(path)
    try:
        with open(path, newline="", encoding="utf-8-sig") as fh:
            lines = [(i + 1, line) for i, line in enumerate(fh)
                     if line.strip() and not line.lstrip().startswith("#")]
    except OSError as exc:
        raise ValueError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    except UnicodeDecodeError as exc:
        raise ValueError(f"{path}: not UTF-8 text (byte {exc.object[exc.start]:#04x} at offset "
                         f"{exc.start}); save it as UTF-8") from None
    nul = next((n for n, line in lines if "\x00" in line), None)
    if nul is not None:
        raise ValueError(f"{path}: line {nul} holds NUL bytes: a binary file, not CSV text")
    if not lines:
        raise ValueError(f"{path}: no data")
    sample = "".join(line for _, line in lines[:20])
    try:
        dialect = csv.Sniffer().sniff(sample, delimiters=",;\t ")
        delimiter = dialect.delimiter
    except csv.Error:
        delimiter = ","

    def split(line):
        if delimiter == " ":
            return line.split()
        return [c.strip() for c in next(csv.reader([line], delimiter=delimiter))]

    def numeric(cells):
        try:
            [float(c) for c in cells]
            return True
        except ValueError:
            return False

    header = None
    first_no, first = lines[0]
    if not numeric(split(first)):
        header = split(first)
        lines = lines[1:]
    idx = [_column_index(c, header, path, w) for c, w in zip(columns, what, strict=True)]
    data = [[] for _ in idx]
    for number, line in lines:
        cells = split(line)
        for j, (k, w) in enumerate(zip(idx, what, strict=True)):
            if k >= len(cells) or k < -len(cells):
                raise ValueError(f"{path}, line {number}: no column {k} ({w}); the line has "
                                 f"{len(cells)} field(s)")
            try:
                data[j].append(float(cells[k]))
            except ValueError:
                raise ValueError(f"{path}, line {number}: {w} column {k} holds {cells[k]!r}, "
                                 "not a number") from None
    if not data[0]:
        raise ValueError(f"{path}: a header but no data lines")
    out = [np.array(d) for d in data]
    for arr, w in zip(out, what, strict=True):
        bad = ~np.isfinite(arr)
        if bad.any():
            raise ValueError(f"{path}: {w} column holds a non-finite value ({arr[bad][0]!r})")
    return out


def _check_file(path: str) -> None:
    if os.path.isdir(path):
        raise ValueError(f"{path}: a directory, not a file")
    if not os.path.exists(path):
        raise ValueError(f"{path}: no such file")


def _uff_sets(path):
    import pyuff

    path = os.fspath(path)
    _check_file(path)
    try:
        sets = pyuff.UFF(path).read_sets()
    except Exception as exc:  # pyuff raises bare Exceptions on malformed files
        raise ValueError(f"{path}: not a readable UFF file ({exc})") from None
    if isinstance(sets, dict):
        sets = [sets]
    if not sets:
        raise ValueError(f"{path}: holds no UFF records")
    return path, sets


def _uff_58(path, record, func_types, what):
    path, sets = _uff_sets(path)
    if record is None:
        candidates = [i for i, s in enumerate(sets) if s.get("type") == 58
                      and s.get("func_type") in func_types]
        if not candidates:
            kinds = sorted({(s.get("type"), s.get("func_type")) for s in sets}, key=str)
            raise ValueError(f"{path}: no type-58 record of function type {func_types} ({what}); "
                             f"found (type, function type) {kinds}")
        record = candidates[0]
    if not 0 <= record < len(sets):
        raise ValueError(f"{path}: record {record} does not exist (the file has {len(sets)})")
    s = sets[record]
    if s.get("type") != 58:
        raise ValueError(f"{path}: record {record} is of type {s.get('type')}, not 58")
    if s.get("func_type") not in func_types:
        raise ValueError(f"{path}: record {record} has function type {s.get('func_type')}, "
                         f"not {func_types} ({what})")
    x = np.asarray(s.get("x"), dtype=float)
    y = np.asarray(s.get("data"))
    if x.shape != y.shape or x.ndim != 1 or x.size == 0:
        raise ValueError(f"{path}: record {record} has {x.size} abscissae and {y.size} values")
    n = s.get("num_pts")
    if n is not None and int(n) != y.size:
        raise ValueError(f"{path}: record {record}'s header says {int(n)} points but it holds "
                         f"{y.size} values: a truncated or edited file")
    return x, y


def read_time_record(path, *, time=0, signal=1, record=None):
    """A time history (t, x) from a CSV file or a UFF type-58 record.

    Parameters
    ----------
    path : str or os.PathLike
        ``.uff``/``.unv`` files are read as UFF (with ``pyuff``), anything else as CSV.
    time : int or str, optional
        CSV column of the times, by index or name.
    signal : int or str, optional
        CSV column of the record, by index or name.
    record : int, optional
        UFF record index; by default the first type-58 time response (function type 1).

    Returns
    -------
    tuple of numpy.ndarray
        Times [s] and values.
    """
    if _is_uff(path):
        x, y = _uff_58(path, record, (0, 1), "time response")
        if np.iscomplexobj(y):
            raise ValueError(f"{os.fspath(path)}: the time record holds complex values")
        return x, y.astype(float)
    t, x = read_csv_columns(path, [time, signal], what=["time", "signal"])
    return t, x


def read_frf(path, *, frequency=0, real=1, imag=2, magnitude=None, record=None):
    """A frequency-response function from a CSV file or a UFF type-58 record.

    Parameters
    ----------
    path : str or os.PathLike
        ``.uff``/``.unv`` files are read as UFF, anything else as CSV.
    frequency : int or str, optional
        CSV column of the frequencies, by index or name [-]
    real : int or str, optional
        CSV column of the real parts.
    imag : int or str, optional
        CSV column of the imaginary parts.
    magnitude : int or str, optional
        CSV column of magnitudes instead of real and imaginary parts.
    record : int, optional
        UFF record index; by default the first FRF (function type 4).

    Returns
    -------
    tuple of numpy.ndarray
        Frequencies (in the file's unit) and complex (or, from magnitudes, real) values.
    """
    if _is_uff(path):
        return _uff_58(path, record, (4,), "frequency response function")
    if magnitude is not None:
        f, m = read_csv_columns(path, [frequency, magnitude], what=["frequency", "magnitude"])
        return f, m
    f, re, im = read_csv_columns(path, [frequency, real, imag],
                                 what=["frequency", "real part", "imaginary part"])
    return f, re + 1j * im


def _is_uff(path) -> bool:
    return os.fspath(path).lower().endswith((".uff", ".unv"))


# UFF specific data types of the ordinate for each kind of FRF (the denominator is force, 13)
_UFF_ORDINATE = {"receptance": 8, "mobility": 11, "accelerance": 12}


def write_frf(path, frequency, frf, *, kind: str = "receptance", hz: bool = False,
              reference: tuple = (1, 3), responses=None, name: str = "mechlti") -> None:
    """Write FRFs as UFF type-58 records (through ``pyuff``), atomically.

    Parameters
    ----------
    path : str or os.PathLike
        Target ``.uff`` or ``.unv`` file; replaced if it exists, and whole or absent.
    frequency : array_like
        Frequencies, increasing; in Hz with ``hz=True`` [rad/s]
    frf : array_like
        Complex FRF, (F,), or (F, p) for p responses to the one input [unit of the FRF]
    kind : {"receptance", "mobility", "accelerance"}, optional
        What the FRF relates; written as the ordinate's data type.
    hz : bool, optional
        ``frequency`` is in Hz. The file always holds Hz, as UFF readers expect.
    reference : tuple of int, optional
        (node, direction) of the force.
    responses : sequence of tuple of int, optional
        (node, direction) of each response; (1, 3), (2, 3), ... by default.
    name : str, optional
        The records' first ID line.

    Notes
    -----
    The values are written in binary double precision (UFF's binary type-58 form), so that
    reading them back gives the same numbers; :func:`read_frf` reads them.
    """
    import pyuff

    path = os.fspath(path)
    if not _is_uff(path):
        raise ValueError(f"path must end in .uff or .unv; got {path!r}")
    if kind not in _UFF_ORDINATE:
        raise ValueError(f"kind must be one of {tuple(_UFF_ORDINATE)}; got {kind!r}")
    f = np.asarray(frequency, dtype=float)
    H = np.asarray(frf)
    if H.ndim == 1:
        H = H[:, None]
    if f.ndim != 1 or H.ndim != 2 or H.shape[0] != f.size or f.size < 2:
        raise ValueError(f"frequency and frf must be (F,) and (F,) or (F, p); got shapes "
                         f"{f.shape} and {np.shape(frf)}")
    if not (np.all(np.isfinite(f)) and np.all(np.isfinite(H))):
        raise ValueError("frequency and frf must be finite (an estimate's NaN frequencies "
                         "have no UFF value)")
    if np.any(np.diff(f) <= 0):
        raise ValueError("frequency must be strictly increasing")
    f_hz = f if hz else f / (2 * np.pi)
    p = H.shape[1]
    responses = [(j + 1, 3) for j in range(p)] if responses is None else list(responses)
    if len(responses) != p:
        raise ValueError(f"responses must give one (node, direction) per response ({p}); got "
                         f"{len(responses)}")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise ValueError(f"{path}: its folder does not exist")
    fd, tmp = tempfile.mkstemp(suffix=os.path.splitext(path)[1], prefix=".mechlti-",
                               dir=folder)
    os.close(fd)
    os.unlink(tmp)  # pyuff creates the file itself
    import gc
    import warnings

    try:
        with warnings.catch_warnings():
            # pyuff's binary writer leaves its file objects to the garbage collector: collect
            # them here, where their ResourceWarning is known and harmless
            warnings.simplefilter("ignore", ResourceWarning)
            _write_58_sets(pyuff, tmp, responses, reference, name, kind, H, f_hz)
            gc.collect()
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _write_58_sets(pyuff, tmp, responses, reference, name, kind, H, f_hz):
    uff = pyuff.UFF(tmp)
    for j, (node, direction) in enumerate(responses):
        uff.write_sets(pyuff.prepare_58(
            binary=1, func_type=4, id1=name, rsp_node=int(node), rsp_dir=int(direction),
            ref_node=int(reference[0]), ref_dir=int(reference[1]), ord_data_type=6,
            data=H[:, j].astype(complex), x=f_hz, abscissa_spacing=0,
            abscissa_spec_data_type=18, ordinate_spec_data_type=_UFF_ORDINATE[kind],
            orddenom_spec_data_type=13, z_axis_spec_data_type=0), mode="add")
