"""Writes the intersphinx inventories in this folder (``python make_inventories.py``).

Builds have no network, so the inventories of the projects mechlti's pages link to are
shipped here. Each holds only the names these pages use, with the address each project's
documentation gives them (its URL scheme: ``reference/generated/<name>.html`` for numpy and
scipy, ``generated/<name>.html`` for python-control, and so on). Add a name here when a
docstring starts to link to it; the nitpicky build says which.
"""

import os
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))

# project -> (display name, version, [(name, domain:role, relative URI), ...])
PROJECTS = {
    "python": ("Python", "3", [
        *[(t, "py:class", f"library/functions.html#{t}")
          for t in ("float", "int", "str", "bool", "dict", "tuple", "list", "complex")],
        ("callable", "py:function", "library/functions.html#callable"),
        ("os.PathLike", "py:class", "library/os.html#os.PathLike"),
        ("sequence", "std:term", "glossary.html#term-sequence"),
        ("UserWarning", "py:exception", "library/exceptions.html#UserWarning"),
        ("bltin-boolean-values", "std:label", "library/stdtypes.html#bltin-boolean-values"),
        *[(c, "py:data", f"library/constants.html#{c}") for c in ("None", "True", "False")],
    ]),
    "numpy": ("NumPy", "2", [
        ("numpy.ndarray", "py:class", "reference/generated/numpy.ndarray.html"),
        ("array_like", "std:term", "glossary.html#term-array_like"),
    ]),
    "scipy": ("SciPy", "1", [
        (f"scipy.{name}", "py:function", f"reference/generated/scipy.{name}.html")
        for name in ("signal.lfilter", "optimize.root", "optimize.least_squares",
                     "linalg.expm", "linalg.eigh", "linalg.eig", "integrate.quad",
                     "integrate.solve_ivp")
    ]),
    "matplotlib": ("Matplotlib", "3", [
        ("matplotlib.figure.Figure", "py:class", "api/_as_gen/matplotlib.figure.Figure.html"),
        ("matplotlib.axes.Axes", "py:class", "api/_as_gen/matplotlib.axes.Axes.html"),
        ("matplotlib.lines.Line2D", "py:class", "api/_as_gen/matplotlib.lines.Line2D.html"),
        ("matplotlib.pyplot", "py:module", "api/pyplot_summary.html"),
    ]),
    "control": ("python-control", "0.10", [
        (f"control.{name}", "py:class", f"generated/control.{name}.html")
        for name in ("StateSpace", "TransferFunction", "TimeResponseData")
    ] + [(f"control.{name}", "py:function", f"generated/control.{name}.html")
         for name in ("sample_system", "step_info", "damp", "c2d", "forced_response",
                      "bode_plot", "interconnect", "frequency_response")]),
    "sympy": ("SymPy", "1", [
        ("sympy.solvers.solvers.solve", "py:function",
         "modules/solvers/solvers.html#sympy.solvers.solvers.solve"),
        ("sympy.core.symbol.Symbol", "py:class", "modules/core.html#sympy.core.symbol.Symbol"),
        ("sympy.core.expr.Expr", "py:class", "modules/core.html#sympy.core.expr.Expr"),
        ("sympy.matrices.dense.MutableDenseMatrix", "py:class",
         "modules/matrices/dense.html#sympy.matrices.dense.MutableDenseMatrix"),
        ("sympy.physics.mechanics", "py:module", "modules/physics/mechanics/index.html"),
    ]),
}


def write(project: str) -> None:
    title, version, entries = PROJECTS[project]
    head = ("# Sphinx inventory version 2\n"
            f"# Project: {title}\n"
            f"# Version: {version}\n"
            "# The remainder of this file is compressed using zlib.\n").encode()
    # labels carry their section title as display name; other entries none ("-")
    lines = "".join(f"{name} {role} {-1 if role == 'std:label' else 1} {uri} "
                    f"{'Boolean Values' if role == 'std:label' else '-'}\n"
                    for name, role, uri in sorted(entries))
    with open(os.path.join(HERE, f"{project}.inv"), "wb") as fh:
        fh.write(head + zlib.compress(lines.encode()))


if __name__ == "__main__":
    for p in PROJECTS:
        write(p)
