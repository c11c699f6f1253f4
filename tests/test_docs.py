"""The documentation's code runs, and the site check finds what a site lacks."""

import os
import re
import sys
import zlib

from conftest import REPO

DOCS = os.path.join(REPO, "docs")


def code_blocks(path, language="python"):
    with open(path, encoding="utf-8") as fh:
        text = fh.read()
    return re.findall(rf"```{language}\n(.*?)```", text, flags=re.S)


def test_python_control_page_runs():
    # the page's snippets build on each other: run them in order in one namespace
    import matplotlib

    matplotlib.use("Agg")
    namespace = {}
    blocks = code_blocks(os.path.join(DOCS, "python_control.md"))
    assert len(blocks) >= 5
    for block in blocks:
        exec(compile(block, "python_control.md", "exec"), namespace)  # noqa: S102
    assert namespace["dsys"].dt == 0.05
    assert namespace["closed"].input_labels == ["F_ext"]


def test_getting_started_shows_the_readme_example():
    (readme,) = [b for b in code_blocks(os.path.join(REPO, "README.md"))
                 if "SecondOrderSystem(mass=2.0" in b]
    (page,) = [b for b in code_blocks(os.path.join(DOCS, "getting_started.md"))
               if "SecondOrderSystem(mass=2.0" in b]
    assert page == readme


def _fake_site(tmp_path, drop_name=None, drop_example=None):
    """A directory that looks like a built site: an inventory and the gallery pages."""
    import glob

    sys.path.insert(0, DOCS)
    try:
        from _apipages import MODULES, public_names
    finally:
        sys.path.remove(DOCS)
    import importlib

    lines = []
    for module, _ in MODULES:
        mod = importlib.import_module(module)
        for name in public_names(module):
            home = getattr(getattr(mod, name), "__module__", module)
            full = f"{home}.{name}" if home.startswith("mechlti") else f"{module}.{name}"
            if name != drop_name:
                lines.append(f"{full} py:function 1 api/x.html -\n")
    head = b"# Sphinx inventory version 2\n# Project: x\n# Version: 1\n# zlib\n"
    (tmp_path / "objects.inv").write_bytes(head + zlib.compress("".join(lines).encode()))
    for script in glob.glob(os.path.join(REPO, "examples", "*", "*.py")):
        group = os.path.basename(os.path.dirname(script))
        stem = os.path.splitext(os.path.basename(script))[0]
        if stem == drop_example:
            continue
        (tmp_path / "gallery" / group).mkdir(parents=True, exist_ok=True)
        (tmp_path / "gallery" / group / f"{stem}.html").write_text(
            '<img class="sphx-glr-single-img"><div class="sphx-glr-script-out">', "utf-8")


def test_site_check_finds_what_is_missing(tmp_path):
    sys.path.insert(0, DOCS)
    try:
        import check_site
    finally:
        sys.path.remove(DOCS)
    whole = tmp_path / "whole"
    whole.mkdir()
    _fake_site(whole)
    assert check_site.missing(str(whole)) == []
    gappy = tmp_path / "gappy"
    gappy.mkdir()
    _fake_site(gappy, drop_name="fit_frf", drop_example="plot_landing_gear")
    assert check_site.missing(str(gappy)) == ["API: mechlti.identify.fit_frf",
                                              "gallery: responses/plot_landing_gear"]
