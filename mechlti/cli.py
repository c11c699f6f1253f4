"""The ``mechlti`` command line.

Every failure ends with one line on standard error and a non-zero exit status, never a
traceback, and never a half-written output file.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys

import numpy as np

from . import __version__

__all__ = ["main"]


class _UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, not usage plus message
        raise _UsageError(message)


_JSON_HELP = ("print the results as JSON (non-finite numbers as Infinity, -Infinity and NaN, "
              "which Python's json.loads reads back as floats)")


def _build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="mechlti",
        description="Dynamic response of linear mechanical systems (after J. Angeles, "
        "Dynamic Response of Linear Mechanical Systems, Springer 2011).",
    )
    parser.add_argument("--version", action="version", version=f"mechlti {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    tour = sub.add_parser("tour", help="print a worked design study and write its figures",
                          description="Print the landing-gear design study (Ex. 2.3.2) and "
                          "write its figures as PNG files.")
    tour.add_argument("--output-dir", default="mechlti-tour", metavar="DIR",
                      help="folder for the figures (default: %(default)s)")

    s = sub.add_parser("sdof", help="properties and step metrics of a mass-spring-damper",
                       description="Natural frequency, damping ratio, damped frequency, "
                       "regime, logarithmic decrement and step-response metrics of "
                       "m x'' + c x' + k x = F.")
    s.add_argument("--mass", type=float, required=True, metavar="M", help="mass [kg]")
    s.add_argument("--damping", type=float, required=True, metavar="C",
                   help="damping coefficient [N s/m]")
    s.add_argument("--stiffness", type=float, required=True, metavar="K",
                   help="stiffness [N/m]")
    s.add_argument("--plot", metavar="FILE.png",
                   help="write free, impulse and step response plots to this PNG file")
    s.add_argument("--json", action="store_true", help=_JSON_HELP)

    d = sub.add_parser("design", help="design an instrument or an isolator from a specification",
                       description="Design an accelerometer, seismograph, velocity meter or "
                       "vibration isolator from a specification (Section 2.7.7).")
    kinds = d.add_subparsers(dest="kind", metavar="KIND", parser_class=_Parser, required=True)

    def common(p, *, instrument=True):
        p.add_argument("--hz", action="store_true",
                       help="frequencies are given in Hz, and results also report them in Hz "
                       "(default: rad/s)")
        if instrument:
            p.add_argument("--amplitude-error", type=float, required=True, metavar="E",
                           help="largest fractional amplitude error, in (0, 1)")
            p.add_argument("--phase-error-deg", type=float, metavar="DEG",
                           help="largest phase error [deg]")
            p.add_argument("--damping-ratio", type=float, metavar="Z",
                           help="damping ratio (default: the best for the tolerance)")
            p.add_argument("--mass", type=float, metavar="M",
                           help="seismic mass [kg], to get stiffness and damping")
        p.add_argument("--plot", metavar="FILE.png", help="write the design's Bode plot")
        p.add_argument("--json", action="store_true", help=_JSON_HELP)

    a = kinds.add_parser("accelerometer", help="flat reading from 0 up to a frequency")
    a.add_argument("--max-frequency", type=float, required=True, metavar="W",
                   help="highest frequency to measure")
    common(a)
    g = kinds.add_parser("seismograph", help="flat reading above a frequency")
    g.add_argument("--min-frequency", type=float, required=True, metavar="W",
                   help="lowest frequency to measure")
    common(g)
    v = kinds.add_parser("velocity-meter", help="flat reading over a band")
    v.add_argument("--min-frequency", type=float, required=True, metavar="W",
                   help="lowest frequency to measure")
    v.add_argument("--max-frequency", type=float, required=True, metavar="W",
                   help="highest frequency to measure")
    common(v)
    i = kinds.add_parser("isolator", help="transmissibility bound at an excitation frequency")
    i.add_argument("--excitation-frequency", type=float, required=True, metavar="W",
                   help="lowest disturbing frequency")
    i.add_argument("--max-transmissibility", type=float, required=True, metavar="T",
                   help="largest admissible transmissibility, in (0, 1)")
    i.add_argument("--mass", type=float, required=True, metavar="M", help="isolated mass [kg]")
    i.add_argument("--damping-ratio", type=float, default=0.1, metavar="Z",
                   help="damping ratio of the mount (default: %(default)s)")
    common(i, instrument=False)

    ident = sub.add_parser("identify", help="identify natural frequency and damping from a file",
                           description="Identify natural frequency and damping ratio from a "
                           "free-decay record or an FRF, read from CSV or UFF (type 58). A CSV "
                           "file holds one sample per line, values separated by commas "
                           "(semicolons, tabs or spaces also work), an optional header line of "
                           "column names, and lines starting with # as comments; columns are "
                           "chosen by 0-based index or header name. decay: time [s] (default "
                           "column 0) and the record (default 1); frf: frequency (default 0, in "
                           "rad/s, or Hz with --hz) and the real and imaginary parts (default 1 "
                           "and 2), or a magnitude column; or, with --force and --response, a "
                           "time record of force and response from which the FRF is estimated "
                           "(H1 by default).")
    what = ident.add_subparsers(dest="source", metavar="SOURCE", parser_class=_Parser,
                                required=True)
    dec = what.add_parser("decay", help="a free-decay time record")
    dec.add_argument("file", metavar="FILE", help="CSV file, or .uff/.unv")
    dec.add_argument("--time", default="0", metavar="COL", help="time column, index or name")
    dec.add_argument("--signal", default="1", metavar="COL",
                     help="record column, index or name")
    dec.add_argument("--record", type=int, metavar="N", help="UFF record index")
    fr = what.add_parser("frf", help="a frequency-response function")
    fr.add_argument("file", metavar="FILE", help="CSV file, or .uff/.unv")
    fr.add_argument("--frequency", default="0", metavar="COL", help="frequency column")
    fr.add_argument("--real", default="1", metavar="COL", help="real-part column")
    fr.add_argument("--imag", default="2", metavar="COL", help="imaginary-part column")
    fr.add_argument("--magnitude", metavar="COL",
                    help="magnitude column instead of real and imaginary parts")
    fr.add_argument("--record", type=int, metavar="N", help="UFF record index")
    fr.add_argument("--kind", default="receptance",
                    choices=["receptance", "mobility", "accelerance"])
    fr.add_argument("--hz", action="store_true",
                    help="frequencies in Hz, and results also in Hz (default: rad/s)")
    fr.add_argument("--band", type=float, nargs=2, metavar=("LOW", "HIGH"),
                    help="fit only inside this band (units of the file)")
    fr.add_argument("--modes", type=int, metavar="N",
                    help="fit N modes at once (LSCF poles, LSFD residues) instead of one")
    fr.add_argument("--force", metavar="COL",
                    help="the file is a time record: its force column (estimate the FRF "
                    "from it and --response)")
    fr.add_argument("--response", metavar="COL", help="time record: the response column")
    fr.add_argument("--time", default="0", metavar="COL",
                    help="time record: the time column [s] (default: %(default)s)")
    fr.add_argument("--estimator", default="H1", choices=["H1", "H2", "Hv"],
                    help="time record: FRF estimator (default: %(default)s)")
    fr.add_argument("--window", default="hann", choices=["hann", "boxcar"],
                    help="time record: segment window, hann for random excitation, boxcar "
                    "for an impact (default: %(default)s)")
    fr.add_argument("--segment", type=int, metavar="N",
                    help="time record: samples per segment (default: N/8 for hann, the whole "
                    "record for boxcar)")
    fr.add_argument("--write-uff", metavar="FILE.uff",
                    help="write the FRF (read or estimated) as UFF type-58 records")
    for p in (dec, fr):
        p.add_argument("--plot", metavar="FILE.png", help="write the data with the fit over it")
        p.add_argument("--strict", action="store_true",
                       help="exit with status 3 when a fit is doubtful (its quality flag is not "
                       "'ok'; the reasons are printed as warnings either way)")
        p.add_argument("--json", action="store_true", help=_JSON_HELP)

    mo = sub.add_parser("modes", help="natural frequencies and mode shapes of an n-dof system",
                        description="Normal modes of M q'' + C q' + K q = 0: natural "
                        "frequencies [rad/s], kinds (elastic, rigid-body, unstable), damping "
                        "ratios and modal masses. The matrices come from a .npz file (arrays "
                        "named M and K, and optionally C; or mass, stiffness, damping) or from "
                        "CSV files of numbers separated by commas, one matrix row per line.")
    mo.add_argument("file", metavar="FILE.npz", nargs="?", help="the matrices in one .npz file")
    mo.add_argument("--mass", metavar="M.csv", help="mass matrix [kg] as CSV")
    mo.add_argument("--stiffness", metavar="K.csv", help="stiffness matrix [N/m] as CSV")
    mo.add_argument("--damping", metavar="C.csv", help="damping matrix [N s/m] as CSV")
    mo.add_argument("--normalization", default="mass", choices=["mass", "max", "unit"],
                    help="scale of the shapes (default: %(default)s)")
    mo.add_argument("--plot", metavar="FILE.png", help="write the mode shapes to this PNG file")
    mo.add_argument("--json", action="store_true", help=_JSON_HELP)
    return parser


def _print_result(result, plot=None) -> None:
    """Print a result's table, and where the plot went."""
    print(result)
    if plot is not None:
        print(f"plot written to  {plot}")


def _sdof(args) -> int:
    from .systems import SecondOrderSystem

    if args.plot is not None:
        _check_png_target(args.plot)
    system = SecondOrderSystem(args.mass, args.damping, args.stiffness)
    summary = system.summary()
    if args.plot is not None:
        from .plotting import plot_time_responses, save_figure

        lines = plot_time_responses(system)
        save_figure(lines["free"].figure, args.plot)
    if args.json:
        print(json.dumps(_json_safe(summary.to_dict()), indent=2))
        return 0
    _print_result(summary, args.plot)
    return 0


def _design(args) -> int:
    from . import instruments

    if args.plot is not None:
        _check_png_target(args.plot)
    unit = 2 * math.pi if args.hz else 1.0
    if args.kind == "isolator":
        design = instruments.design_isolator(
            args.excitation_frequency * unit, args.max_transmissibility, args.mass,
            damping_ratio=args.damping_ratio)
    else:
        if args.phase_error_deg is not None and not 0.0 < args.phase_error_deg < 90.0:
            raise ValueError(f"--phase-error-deg must be in (0, 90) degrees; got "
                             f"{args.phase_error_deg!r}")
        phase = None if args.phase_error_deg is None else math.radians(args.phase_error_deg)
        kw = {"damping_ratio": args.damping_ratio, "mass": args.mass, "phase_error": phase}
        if args.kind == "accelerometer":
            design = instruments.design_accelerometer(args.max_frequency * unit,
                                                      args.amplitude_error, **kw)
        elif args.kind == "seismograph":
            design = instruments.design_seismograph(args.min_frequency * unit,
                                                    args.amplitude_error, **kw)
        else:
            design = instruments.design_velocity_meter(
                args.min_frequency * unit, args.max_frequency * unit, args.amplitude_error, **kw)
    if args.plot is not None:
        from .plotting import plot_design, save_figure

        save_figure(plot_design(design)["magnitude"].figure, args.plot)
    if args.json:
        print(json.dumps(_json_safe(design.to_dict()), indent=2))
        return 0
    _print_result(design, args.plot)
    return 0


def _identify(args) -> int:
    import warnings

    from ._warnings import MechltiWarning

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", MechltiWarning)
        status = _identify_fits(args)
    doubts = [w for w in caught if issubclass(w.category, MechltiWarning)]
    for w in doubts:
        print(f"mechlti: warning: {w.message}", file=sys.stderr)
    return 3 if (doubts and args.strict and status == 0) else status


def _identify_fits(args) -> int:
    from . import identify, records

    if args.plot is not None:
        _check_png_target(args.plot)
    out = {}
    if args.source == "decay":
        t, x = records.read_time_record(args.file, time=args.time, signal=args.signal,
                                        record=args.record)
        fit = identify.fit_free_decay(t, x)
        out["fit"] = fit
        try:
            out["decrement"] = identify.fit_decrement(t, x)
        except ValueError as exc:
            out["decrement"] = f"not applicable: {exc}"
        if args.plot is not None:
            from .plotting import plot_decay_fit, save_figure

            save_figure(plot_decay_fit(t, x, fit)["fit"].figure, args.plot)
    else:
        if args.write_uff is not None and not args.write_uff.lower().endswith((".uff", ".unv")):
            raise ValueError(f"--write-uff must name a .uff or .unv file; got {args.write_uff!r}")
        if (args.force is None) != (args.response is None):
            raise _UsageError("a time record needs both --force and --response")
        if args.force is not None:
            from . import frf

            t, force, response = records.read_csv_columns(
                args.file, [args.time, args.force, args.response],
                what=["time", "force", "response"])
            est = frf.estimate_frf(t, force, response, estimator=args.estimator,
                                   window=args.window, segment=args.segment, kind=args.kind)
            out["estimate"] = est
            keep = np.isfinite(est.frf) & (est.frequency > 0)
            f = est.frequency[keep] / (2 * math.pi if args.hz else 1.0)
            H = est.frf[keep]
        else:
            f, H = records.read_frf(args.file, frequency=args.frequency, real=args.real,
                                    imag=args.imag, magnitude=args.magnitude,
                                    record=args.record)
        try:
            out["half_power"] = identify.half_power(f, H, kind=args.kind, hz=args.hz)
        except ValueError as exc:
            out["half_power"] = f"not applicable: {exc}"
        w = f * (2 * math.pi if args.hz else 1.0)
        if np.iscomplexobj(H) and args.modes is not None:
            fit = identify.fit_modes(f, H, args.modes, kind=args.kind, band=args.band,
                                     hz=args.hz)
            out["modes"] = fit
            if args.plot is not None:
                from .plotting import plot_stabilisation, save_figure

                diagram = identify.stabilisation_diagram(f, H, max_order=fit.order,
                                                         kind=args.kind, band=args.band,
                                                         hz=args.hz)
                art = plot_stabilisation(diagram, w, H, fit=fit)
                save_figure(art["stable"].figure, args.plot)
        elif np.iscomplexobj(H):
            fit = identify.fit_frf(f, H, kind=args.kind, band=args.band, hz=args.hz)
            out["fit"] = fit
            if args.plot is not None:
                from .plotting import plot_frf_fit, save_figure

                save_figure(plot_frf_fit(w, H, fit)["fit"][0].figure, args.plot)
        elif args.plot is not None or args.modes is not None:
            raise ValueError("--plot and --modes need a complex FRF (real and imaginary parts)")
        if args.write_uff is not None:
            if not np.iscomplexobj(H):
                raise ValueError("--write-uff needs a complex FRF (real and imaginary parts)")
            records.write_frf(args.write_uff, f, H, kind=args.kind, hz=args.hz)
    if args.json:
        data = {k: (v if isinstance(v, str) else v.to_dict()) for k, v in out.items()}
        print(json.dumps(_json_safe(data), indent=2))
        return 0
    for key, value in out.items():
        print(f"[{key.replace('_', ' ')}]")
        print(value)
        print()
    if args.plot is not None:
        print(f"plot written to {args.plot}")
    if getattr(args, "write_uff", None) is not None:
        print(f"FRF written to {args.write_uff}")
    return 0


def _read_matrices(args):
    """M, C, K from the modes command's files."""
    if args.file is not None:
        if any(x is not None for x in (args.mass, args.stiffness, args.damping)):
            raise _UsageError("give either FILE.npz or --mass/--stiffness/--damping, not both")
        if not args.file.lower().endswith(".npz"):
            raise ValueError(f"FILE must be a .npz file; got {args.file!r}")
        with np.load(args.file, allow_pickle=False) as data:
            def get(*names, required=True):
                for nm in names:
                    if nm in data:
                        return np.array(data[nm], dtype=float)
                if required:
                    raise ValueError(f"{args.file}: no array named {' or '.join(names)}; it "
                                     f"holds {sorted(data.files)}")
                return None

            M, K, C = get("M", "mass"), get("K", "stiffness"), get("C", "damping",
                                                                  required=False)
    else:
        if args.mass is None or args.stiffness is None:
            raise _UsageError("give FILE.npz, or both --mass and --stiffness")

        def load(path, what):
            try:
                return np.loadtxt(path, delimiter=",", ndmin=2)
            except ValueError as exc:
                raise ValueError(f"{what} file {path!r} is not a CSV matrix of numbers: "
                                 f"{exc}") from None

        M, K = load(args.mass, "--mass"), load(args.stiffness, "--stiffness")
        C = None if args.damping is None else load(args.damping, "--damping")
    return M, (np.zeros_like(M) if C is None else C), K


def _modes(args) -> int:
    from .systems import MultiDofSystem

    if args.plot is not None:
        _check_png_target(args.plot)
    M, C, K = _read_matrices(args)
    modes = MultiDofSystem(M, C, K).modes(normalization=args.normalization)
    if args.plot is not None:
        from .plotting import plot_mode_shapes, save_figure

        save_figure(plot_mode_shapes(modes)[0].figure, args.plot)
    if args.json:
        print(json.dumps(_json_safe(modes.to_dict()), indent=2))
        return 0
    _print_result(modes, args.plot)
    return 0


def _json_safe(obj):
    """Plain data for ``json.dumps``: floats, including the non-finite ones, pass through
    (written Infinity, -Infinity and NaN, which ``json.loads`` reads back as floats)."""
    if isinstance(obj, dict):
        return {k: _json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_json_safe(v) for v in obj]
    return obj


def _check_png_target(path: str) -> None:
    if not path.lower().endswith(".png"):
        raise ValueError(f"--plot must name a .png file; got {path!r}")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise ValueError(f"--plot: folder {folder!r} does not exist")


def main(argv=None) -> int:
    """Entry point of the ``mechlti`` console script; returns the exit status."""
    parser = _build_parser()
    try:
        args = parser.parse_args(argv)
        if args.command is None:
            parser.print_help()
            return 0
        if args.command == "tour":
            from .tour import run_tour

            run_tour(args.output_dir)
            return 0
        from ._result import also_in_hz

        with also_in_hz(getattr(args, "hz", False)):  # frequencies typed in Hz are read in Hz
            if args.command == "design":
                return _design(args)
            if args.command == "identify":
                return _identify(args)
        if args.command == "modes":
            return _modes(args)
        return _sdof(args)
    except BrokenPipeError:  # the reader (head, less) closed the pipe: nothing went wrong
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # no second error when Python flushes at exit
        return 0
    except _UsageError as exc:
        print(f"mechlti: error: {exc} (see 'mechlti --help')", file=sys.stderr)
        return 2
    except (ValueError, TypeError, OSError) as exc:
        print(f"mechlti: error: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
