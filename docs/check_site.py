"""Checks a built site: every public name of every module has its API entry, and every
example script its gallery page with a figure. Run after the Sphinx build:

    python docs/check_site.py docs/_build/html

Exits 1 with the list of what is missing.
"""

import glob
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)


def missing(html: str) -> list[str]:
    import zlib

    from _apipages import MODULES, public_names

    # objects.inv: four header lines, then zlib-compressed "name domain:role priority uri
    # display" lines (Sphinx's inventory format, version 2)
    with open(os.path.join(html, "objects.inv"), "rb") as fh:
        for _ in range(4):
            fh.readline()
        body = zlib.decompress(fh.read()).decode("utf-8")
    documented = {line.split(" ", 1)[0] for line in body.splitlines() if line}
    import importlib

    out = []
    for module, _ in MODULES:
        mod = importlib.import_module(module)
        for name in public_names(module):
            home = getattr(getattr(mod, name), "__module__", module)  # a re-export's home
            if not {f"{module}.{name}", f"{home}.{name}"} & documented:
                out.append(f"API: {module}.{name}")
    for script in sorted(glob.glob(os.path.join(HERE, "..", "examples", "*", "*.py"))):
        group = os.path.basename(os.path.dirname(script))
        stem = os.path.splitext(os.path.basename(script))[0]
        page = os.path.join(html, "gallery", group, stem + ".html")
        if not os.path.exists(page):
            out.append(f"gallery: {group}/{stem}")
            continue
        with open(page, encoding="utf-8") as fh:
            text = fh.read()
        if "sphx-glr-single-img" not in text and "sphx-glr-multi-img" not in text:
            out.append(f"gallery figure: {group}/{stem}")
        if "sphx-glr-script-out" not in text:
            out.append(f"gallery output: {group}/{stem}")
    return out


if __name__ == "__main__":
    gaps = missing(sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "_build", "html"))
    for gap in gaps:
        print(f"missing {gap}", file=sys.stderr)
    sys.exit(1 if gaps else 0)
