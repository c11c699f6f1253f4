"""Writes the API reference pages (docs/api/*.rst) from each module's ``__all__``, and the
command-line page from the argparse parser, so that neither can fall behind the code."""

import importlib
import os

# (module, one line for the index), in the order of the API index
MODULES = [
    ("mechlti", "the top-level names: the system classes, the subpackages, the warning class"),
    ("mechlti.systems", "SecondOrderSystem, FirstOrderSystem, MultiDofSystem"),
    ("mechlti.sdof", "closed-form responses of the second-order normal form (Chapter 2)"),
    ("mechlti.first_order", "closed forms of the first-order system"),
    ("mechlti.damping", "damping ratio, decrement, energy per cycle, equivalent viscous damping"),
    ("mechlti.harmonic", "magnification, phase, transmissibility, harmonic responses (Section 2.7)"),
    ("mechlti.elements", "stiffness of springs, shafts and beams; series and parallel; friction"),
    ("mechlti.coulomb", "free vibration with Coulomb friction (Section 2.9)"),
    ("mechlti.periodic", "Fourier series and periodic responses (Section 2.8)"),
    ("mechlti.discrete", "zero-order hold and fast simulation (Section 2.6)"),
    ("mechlti.modal", "normal and complex modes, modal damping, FRF matrices"),
    ("mechlti.shock", "shock pulses, shock response spectra, random vibration"),
    ("mechlti.instruments", "accelerometer, seismograph, velocity meter, isolator design"),
    ("mechlti.frf", "FRFs (H1, H2, Hv) and coherence estimated from time records"),
    ("mechlti.identify", "damping identification from free decays and FRFs"),
    ("mechlti.records", "reading CSV and UFF records"),
    ("mechlti.lagrange", "linear models from Lagrange's equations (Chapter 1; imports sympy)"),
    ("mechlti.models", "the Chapter 1 systems as LagrangeModels (imports sympy)"),
    ("mechlti.plotting", "figures without pyplot"),
    ("mechlti.tour", "the landing-gear study behind mechlti tour"),
]

# names in __all__ that are modules (documented on their own pages) or not objects
_SKIP = {"__version__"}


def public_names(module_name: str) -> list[str]:
    """The documented names of a module: its ``__all__`` less submodules and the version."""
    import types

    mod = importlib.import_module(module_name)
    return [n for n in mod.__all__ if n not in _SKIP
            and not isinstance(getattr(mod, n), types.ModuleType)]


def _write(path: str, text: str) -> None:
    """Write only when the text changed, so that Sphinx rebuilds only what changed."""
    if os.path.exists(path):
        with open(path, encoding="utf-8") as fh:
            if fh.read() == text:
                return
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(text)


def write_api_pages(docs: str) -> None:
    folder = os.path.join(docs, "api")
    os.makedirs(folder, exist_ok=True)
    index = ["API reference", "=============", "",
             "One page per module; every parameter's docstring ends with its unit in "
             "brackets, e.g. ``[rad/s]``, and book references read *Eq. 2.42*, *Ex. 2.3.2*, "
             "*Section 2.7.7*.", "", ".. toctree::", "   :hidden:", ""]
    rows = []
    for name, line in MODULES:
        short = name.split(".")[-1] if "." in name else "mechlti"
        index.append(f"   {short}")
        rows.append(f"   * - :doc:`{short}`\n     - {line}")
        title = f"``{name}``"
        names = public_names(name)
        body = [title, "=" * len(title), ""]
        if name == "mechlti":
            body += [".. automodule:: mechlti", "", "The top level re-exports "
                     ":class:`~mechlti.systems.SecondOrderSystem`, "
                     ":class:`~mechlti.systems.FirstOrderSystem`, "
                     ":class:`~mechlti.systems.MultiDofSystem` and the modules, and defines "
                     "mechlti's warning class:", "", ".. autoexception:: mechlti.MechltiWarning",
                     ""]
        else:
            body += [f".. automodule:: {name}", "", f".. currentmodule:: {name}", "",
                     ".. autosummary::", "   :toctree: generated/", "   :nosignatures:", ""]
            body += [f"   {n}" for n in names]
        _write(os.path.join(folder, f"{short}.rst"), "\n".join(body) + "\n")
    index += ["", ".. list-table::", "   :widths: 25 75", "   :header-rows: 1", "",
              "   * - module", "     - what it holds"] + rows + [
        "", "The command line is described in :doc:`cli`.", ""]
    index.insert(index.index("   :hidden:") + 2, "   cli")
    _write(os.path.join(folder, "index.rst"), "\n".join(index) + "\n")


def write_cli_page(docs: str) -> None:
    """docs/api/cli.rst: the help of ``mechlti`` and of each command, as argparse prints it."""
    import argparse

    from mechlti.cli import _build_parser

    parser = _build_parser()
    parser.prog = "mechlti"
    os.environ.setdefault("COLUMNS", "88")
    out = ["Command line: ``mechlti``", "==========================", "",
           "Installed with the package. Each command's help, as ``--help`` prints it:", ""]

    def section(title, p, level):
        out.extend([title, level * len(title), "", ".. code-block:: text", ""])
        out.extend("   " + line if line else "" for line in p.format_help().splitlines())
        out.append("")

    section("mechlti", parser, "-")
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                section(f"mechlti {name}", sub, "-")
                for a in sub._actions:
                    if isinstance(a, argparse._SubParsersAction):
                        for n2, s2 in a.choices.items():
                            section(f"mechlti {name} {n2}", s2, "~")
    _write(os.path.join(docs, "api", "cli.rst"), "\n".join(out) + "\n")
