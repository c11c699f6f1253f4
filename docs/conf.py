"""Sphinx configuration of the mechlti documentation.

Build (warnings are errors, every cross-reference must resolve):

    python -m sphinx -W --keep-going -n -b html docs docs/_build/html

The API pages are written at build time from each module's ``__all__`` (``docs/api`` is
generated, not edited), the gallery runs every script under ``examples/``, and the
intersphinx inventories come from ``docs/_inventories`` (builds have no network).
"""

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
sys.path.insert(0, HERE)

from _apipages import MODULES, write_api_pages, write_cli_page  # noqa: E402
from _gallery import figure_scraper, reset_argv  # noqa: E402

import mechlti  # noqa: E402

project = "mechlti"
author = "the mechlti developers"
copyright = "2026, the mechlti developers"
release = mechlti.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.intersphinx",
    "sphinx.ext.mathjax",
    "numpydoc",
    "myst_parser",
    "sphinx_gallery.gen_gallery",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "_inventories", "_templates", "**.ipynb_checkpoints",
                    "gallery/**.py", "gallery/**.json", "gallery/**.md5", "gallery/**.zip"]
templates_path = ["_templates"]
nitpicky = True

# --- API pages --------------------------------------------------------------------------
# the API pages, named explicitly: an incremental build then generates the stubs of a
# module page that is new since the last build (with True, autosummary scans only the
# documents the previous build knew)
autosummary_generate = [f"api/{name.split('.')[-1]}.rst" for name, _ in MODULES]
autodoc_typehints = "none"  # the numpydoc sections give types and units
autodoc_member_order = "bysource"
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
# the types of the Parameters and Returns sections link where they name a class: Python's
# and numpy's types, python-control's and matplotlib's classes, and mechlti's results
numpydoc_xref_param_type = True
numpydoc_xref_ignore = "all"  # only the aliases below link; the rest is prose ("of", "or")


def _mechlti_classes() -> dict:
    import importlib

    out = {}
    for module, _ in MODULES[1:]:
        mod = importlib.import_module(module)
        for name in mod.__all__:
            obj = getattr(mod, name)
            if isinstance(obj, type) and obj.__module__ == module:
                out[name] = f"{module}.{name}"
    return out


numpydoc_xref_aliases = {
    "array_like": ":term:`numpy:array_like`",
    "sequence": ":term:`python:sequence`",
    "ndarray": "numpy.ndarray",
    "StateSpace": "control.StateSpace",
    "TransferFunction": "control.TransferFunction",
    "TimeResponseData": "control.TimeResponseData",
    "Axes": "matplotlib.axes.Axes",
    "Figure": "matplotlib.figure.Figure",
    "Line2D": "matplotlib.lines.Line2D",
    **{name: name for name in (
        "numpy.ndarray", "control.StateSpace", "control.TransferFunction",
        "control.TimeResponseData", "matplotlib.axes.Axes", "matplotlib.figure.Figure",
        "matplotlib.lines.Line2D", "os.PathLike", "float", "int", "str", "bool", "dict",
        "tuple", "list", "complex", "callable")},
    **_mechlti_classes(),
}
add_module_names = False

# --- maths -------------------------------------------------------------------------------
# MathJax from its CDN when the pages are viewed; MECHLTI_MATHJAX points a build at a local
# copy (the rendering check in a browser without network uses Debian's libjs-mathjax)
if os.environ.get("MECHLTI_MATHJAX"):
    mathjax_path = os.environ["MECHLTI_MATHJAX"]

# --- intersphinx: inventories shipped in the repository ----------------------------------
_INV = os.path.join(HERE, "_inventories")
intersphinx_mapping = {
    "python": ("https://docs.python.org/3", os.path.join(_INV, "python.inv")),
    "numpy": ("https://numpy.org/doc/stable", os.path.join(_INV, "numpy.inv")),
    "scipy": ("https://docs.scipy.org/doc/scipy", os.path.join(_INV, "scipy.inv")),
    "matplotlib": ("https://matplotlib.org/stable", os.path.join(_INV, "matplotlib.inv")),
    "control": ("https://python-control.readthedocs.io/en/latest",
                os.path.join(_INV, "control.inv")),
    "sympy": ("https://docs.sympy.org/latest", os.path.join(_INV, "sympy.inv")),
}

# --- gallery -----------------------------------------------------------------------------
_EXAMPLES = "../examples"  # relative to this folder, as sphinx-gallery compares them
sphinx_gallery_conf = {
    "examples_dirs": _EXAMPLES,
    "gallery_dirs": "gallery",
    "filename_pattern": r".*\.py$",  # run every script, not only plot_*.py
    "subsection_order": [f"{_EXAMPLES}/{d}" for d in (
        "chapter1", "responses", "instruments", "identification", "discretisation",
        "modal")],
    "within_subsection_order": "FileNameSortKey",
    "image_scrapers": (figure_scraper,),
    "reset_argv": reset_argv,
    "download_all_examples": False,
    "remove_config_comments": True,
    "show_memory": False,
    "line_numbers": False,
    "capture_repr": (),
    "matplotlib_animations": False,
    "abort_on_example_error": True,
    "only_warn_on_example_error": False,
    "show_signature": False,
    "copyfile_regex": "",
}

# --- HTML --------------------------------------------------------------------------------
html_theme = "pydata_sphinx_theme"
html_title = f"mechlti {release}"
html_static_path = ["_static"]
html_css_files = ["mechlti.css"]
html_theme_options = {
    "navigation_with_keys": False,
    "header_links_before_dropdown": 4,
    "show_toc_level": 2,
    "secondary_sidebar_items": ["page-toc"],
    "footer_start": ["copyright"],
    "footer_end": [],
}
html_sidebars = {"index": [], "getting_started": [], "conventions": [], "python_control": []}
html_show_sourcelink = False
myst_heading_anchors = 3
suppress_warnings = ["myst.header", "config.cache"]  # the gallery hooks are functions


# The three system classes are documented once, in mechlti.systems; a reference to their
# top-level names (mechlti.MultiDofSystem.frf, or SecondOrderSystem.ss in a module that
# imports it) resolves there.
_SYSTEM_CLASSES = ("SecondOrderSystem", "FirstOrderSystem", "MultiDofSystem")


def _system_alias(app, env, node, contnode):
    target = node.get("reftarget", "")
    head = target.removeprefix("mechlti.")
    if node.get("refdomain") != "py" or head.split(".")[0] not in _SYSTEM_CLASSES:
        return None
    return env.get_domain("py").resolve_xref(env, node["refdoc"], app.builder, node["reftype"],
                                             "mechlti.systems." + head, node, contnode)


def setup(app):
    app.connect("missing-reference", _system_alias)


# the API and command-line pages, from __all__ and from the parser; the tour's figures
write_api_pages(HERE)
write_cli_page(HERE)


def _tour_figures():
    import contextlib
    import io

    from mechlti.tour import run_tour

    with contextlib.redirect_stdout(io.StringIO()):
        run_tour(os.path.join(HERE, "_static", "tour"))


_tour_figures()
