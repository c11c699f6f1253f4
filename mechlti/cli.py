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

from . import __version__

__all__ = ["main"]


class _UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, not usage plus message
        raise _UsageError(message)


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
    s.add_argument("--json", action="store_true", help="print the results as JSON")
    return parser


def _fmt(value: float, unit: str = "") -> str:
    if math.isinf(value):
        return "inf (none)"
    if math.isnan(value):
        return "n/a"
    return f"{value:.6g}{(' ' + unit) if unit else ''}"


def _sdof(args) -> int:
    from .systems import SecondOrderSystem

    if args.plot is not None:
        _check_png_target(args.plot)
    system = SecondOrderSystem(args.mass, args.damping, args.stiffness)
    metrics = system.step_metrics()
    result = {
        "mass": system.mass, "damping": system.damping, "stiffness": system.stiffness,
        "natural_frequency": system.natural_frequency, "damping_ratio": system.damping_ratio,
        "damped_frequency": system.damped_frequency, "regime": system.regime,
        "logarithmic_decrement": system.logarithmic_decrement,
        "step": metrics.to_dict(),
    }
    if args.plot is not None:
        from .plotting import plot_time_responses, save_figure

        lines = plot_time_responses(system)
        save_figure(lines["free"].figure, args.plot)
    if args.json:
        print(json.dumps(_json_safe(result), indent=2))
        return 0
    rows = [
        ("natural frequency", _fmt(system.natural_frequency, "rad/s")),
        ("damping ratio", _fmt(system.damping_ratio)),
        ("damped frequency", _fmt(system.damped_frequency, "rad/s")),
        ("regime", system.regime),
        ("logarithmic decrement", _fmt(system.logarithmic_decrement)),
        ("step: final value", _fmt(metrics.final_value, "m/N")),
        ("step: rise time 10-90 %", _fmt(metrics.rise_time, "s")),
        ("step: peak time", _fmt(metrics.peak_time, "s")),
        ("step: overshoot", _fmt(metrics.overshoot, "%")),
        ("step: settling time 2 %", _fmt(metrics.settling_time, "s")),
    ]
    width = max(len(r[0]) for r in rows)
    for label, value in rows:
        print(f"{label:<{width}}  {value}")
    if args.plot is not None:
        print(f"{'plot written to':<{width}}  {args.plot}")
    return 0


def _json_safe(obj):
    if isinstance(obj, dict):
        return {k: _json_safe(v) for k, v in obj.items()}
    if isinstance(obj, float) and not math.isfinite(obj):
        return None if math.isnan(obj) else ("inf" if obj > 0 else "-inf")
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
        return _sdof(args)
    except _UsageError as exc:
        print(f"mechlti: error: {exc} (see 'mechlti --help')", file=sys.stderr)
        return 2
    except (ValueError, TypeError, OSError) as exc:
        print(f"mechlti: error: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
