"""Package hygiene: a light, quiet import; documented parameters with units."""

import inspect
import re
import subprocess
import sys

import pytest

import mechlti
from mechlti import (
    first_order,
    instruments,
    periodic,
    plotting,
    sdof,
    systems,
)


def test_import_is_light_quiet_and_pure():
    # reading rcParams resolves the backend, which imports pyplot: check the modules
    # first, then the rcParams
    code = (
        "import sys, matplotlib\n"
        "import mechlti\n"
        "heavy = [m for m in ('sympy', 'control', 'matplotlib.pyplot', 'scipy.signal',\n"
        "                     'scipy.optimize', 'scipy.integrate') if m in sys.modules]\n"
        "print(heavy)\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout == "[]\n" and r.stderr == ""
    r = subprocess.run([sys.executable, "-c", "import mechlti"], capture_output=True, text=True,
                       timeout=120)
    assert r.stdout == "" and r.stderr == ""
    code = (
        "import matplotlib\n"
        "def rc():\n"  # all settings but the lazily resolved backend
        "    return {k: v for k, v in matplotlib.rcParams.items() if k != 'backend'}\n"
        "before = rc()\n"
        "import mechlti, mechlti.plotting, mechlti.tour\n"
        "assert rc() == before, 'rcParams changed'\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stdout == "" and r.stderr == "", r.stderr


def test_lazy_modules_load_on_first_access():
    code = (
        "import sys, mechlti\n"
        "assert 'sympy' not in sys.modules\n"
        "lin = mechlti.lagrange.LagrangeModel\n"
        "assert 'sympy' in sys.modules and mechlti.models.overhead_crane\n"
        "assert 'lagrange' in dir(mechlti)\n"
        "try:\n"
        "    mechlti.nonsense\n"
        "except AttributeError as e:\n"
        "    assert \"has no attribute 'nonsense'\" in str(e)\n"
        "else:\n"
        "    raise SystemExit('no AttributeError')\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr


def test_import_time_budget():
    # the cumulative import time python reports for mechlti (interpreter start-up
    # excluded), the fastest of five fresh processes (load on a shared machine only adds
    # time, so the minimum is the estimate of the import's own cost): within 0.5 s on the
    # project's machine, where it measures about 0.35 s
    times = []
    for _ in range(5):
        r = subprocess.run([sys.executable, "-X", "importtime", "-c", "import mechlti"],
                           capture_output=True, text=True, timeout=120)
        line = [x for x in r.stderr.splitlines() if x.rstrip().endswith("| mechlti")][0]
        times.append(int(line.split("|")[1]) / 1e6)
    assert min(times) < 0.5, times


def test_plotting_leaves_global_state_alone():
    import matplotlib

    before = {k: v for k, v in matplotlib.rcParams.items() if k != "backend"}
    plotting.plot_time_responses(mechlti.SecondOrderSystem(1, 0.3, 9))
    plotting.plot_magnification_family("seismograph")
    assert {k: v for k, v in matplotlib.rcParams.items() if k != "backend"} == before


from mechlti import lagrange, models  # noqa: E402  (sympy; the purity test runs apart)

MODULES = [getattr(mechlti, n) for n in mechlti.__all__ if inspect.ismodule(getattr(mechlti, n))]
MODULES += [lagrange, models, plotting]
PUBLIC = [getattr(module, n) for module in MODULES for n in module.__all__
          if inspect.isfunction(getattr(module, n))]
for cls in (systems.SecondOrderSystem, systems.FirstOrderSystem, systems.MultiDofSystem,
            instruments.Accelerometer, instruments.Seismograph, instruments.VelocityMeter,
            instruments._Instrument, periodic.FourierCoefficients, lagrange.LagrangeModel,
            lagrange.LinearModel):
    PUBLIC += [m for n, m in vars(cls).items() if not n.startswith("_")
               and (inspect.isfunction(m) or isinstance(m, classmethod))]

# parameters whose description need not end with a unit: options and objects
NO_UNIT = {"derivative", "approximate", "output", "normalized", "name", "system", "ax",
           "axes", "kind", "echo", "figure", "path", "nrows", "sharex", "f", "u", "force",
           "x0", "v0", "part", "db", "design", "coefficients", "dofs", "return_states",
           "convention", "endpoint", "harmonics", "order", "samples_per_period", "fit", "band",
           "cycles", "hz", "columns", "what", "time", "signal", "record", "real", "imag",
           "magnitude", "frf", "elements", "equilibrium", "parameters", "inputs", "search",
           "samples", "method", "normalization", "residual", "modes", "input_index",
           "coordinates", "entries", "excitation", "environment", "specs", "estimator",
           "window", "residuals", "reference", "responses", "diagram"}


def _params(func):
    func = func.__func__ if isinstance(func, classmethod) else func
    return [p for p in inspect.signature(func).parameters if p not in ("self", "cls")]


@pytest.mark.parametrize("func", PUBLIC, ids=lambda f: getattr(f, "__qualname__", str(f)))
def test_every_parameter_documented_with_unit(func):
    doc = inspect.getdoc(func.__func__ if isinstance(func, classmethod) else func) or ""
    for name in _params(func):
        m = re.search(rf"^\*{{0,2}}{name} : .*\n((?:    .*\n?)+)", doc, flags=re.M)
        assert m, f"{func.__qualname__}: parameter {name!r} is not documented"
        text = " ".join(m.group(1).split())
        if name not in NO_UNIT:
            assert text.endswith("]"), f"{func.__qualname__}: {name!r} lacks its [unit]"


@pytest.mark.parametrize("module", [sdof, first_order], ids=lambda m: m.__name__)
def test_closed_form_docstrings_cite_equations(module):
    for name in module.__all__:
        obj = getattr(module, name)
        if inspect.isfunction(obj) and name != "step_metrics":
            assert re.search(r"Eqs?\. ?2\.\d+|Ex(ample)?\. ?2\.\d", obj.__doc__), name
