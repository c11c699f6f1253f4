"""The modules form layers, and no module imports one from a higher layer.

validation -> closed forms and damping -> harmonic and modal -> systems -> applications ->
identification -> plotting -> tour and CLI. Imports inside functions count too: a lazy
import is still a dependency.
"""

import ast
import glob
import os

import pytest
from conftest import REPO

LAYERS = [
    {"_validation", "_constants", "_result", "_jets", "_warnings"},
    {"sdof", "damping", "elements"},
    {"harmonic", "first_order", "modal"},
    {"systems"},
    {"instruments", "periodic", "coulomb", "discrete", "lagrange", "models", "shock"},
    {"frf", "identify", "records"},
    {"plotting"},
    {"tour", "cli", "__main__", "__init__"},
]
LAYER = {name: i for i, names in enumerate(LAYERS) for name in names}
FILES = sorted(glob.glob(os.path.join(REPO, "mechlti", "*.py")))


def _imports(path):
    """The mechlti modules a file imports, at module level or inside functions."""
    with open(path, encoding="utf-8") as fh:
        tree = ast.parse(fh.read())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level == 1 and node.module is None:  # from . import a, b (or a name of
                # the package itself, such as __version__)
                out |= {alias.name if alias.name in LAYER else "__init__" for alias in node.names}
            elif node.level == 1:  # from .a import b
                out.add(node.module.split(".")[0])
            elif node.module and node.module.startswith("mechlti."):
                out.add(node.module.split(".")[1])
        elif isinstance(node, ast.Import):
            out |= {a.name.split(".")[1] for a in node.names if a.name.startswith("mechlti.")}
    return out


def test_every_module_has_a_layer():
    names = {os.path.splitext(os.path.basename(p))[0] for p in FILES}
    assert names == set(LAYER)


@pytest.mark.parametrize("path", FILES, ids=os.path.basename)
def test_no_module_imports_a_higher_layer(path):
    me = os.path.splitext(os.path.basename(path))[0]
    for other in _imports(path):
        assert LAYER[other] <= LAYER[me], (
            f"mechlti.{me} (layer {LAYER[me]}) imports mechlti.{other} (layer {LAYER[other]})")


def test_the_damping_module_is_a_leaf():
    assert _imports(os.path.join(REPO, "mechlti", "damping.py")) <= LAYERS[0]
