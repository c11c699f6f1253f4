"""sphinx-gallery hooks for the example scripts.

The scripts draw with :func:`mechlti.plotting.new_axes`, which makes figures without pyplot
(so that mechlti never touches pyplot's global state); sphinx-gallery's own scraper only
sees pyplot's figures. ``figure_scraper`` finds the figures among the script's variables
instead. ``reset_argv`` gives each script a path in a temporary folder for the PNG it
writes, so that a build leaves nothing in the source tree.
"""

import os
import tempfile

_SEEN: dict[str, set] = {}
_OUT = tempfile.mkdtemp(prefix="mechlti-gallery-")


def _figures(value, found, depth=0):
    from matplotlib.artist import Artist
    from matplotlib.figure import Figure

    if depth > 3:
        return
    if isinstance(value, Figure):
        found.append(value)
    elif isinstance(value, Artist) and value.figure is not None:
        found.append(value.figure)
    elif isinstance(value, dict):
        for v in value.values():
            _figures(v, found, depth + 1)
    elif isinstance(value, (list, tuple)):
        for v in value[:50]:
            _figures(v, found, depth + 1)


def figure_scraper(block, block_vars, gallery_conf):
    """Save each figure the script holds and has not shown yet; return the reST for them."""
    from sphinx_gallery.scrapers import figure_rst

    seen = _SEEN.setdefault(block_vars["src_file"], set())
    found = []
    for name, value in block_vars["example_globals"].items():
        if not name.startswith("__"):
            _figures(value, found)
    paths = []
    for fig in found:
        root = fig.figure if hasattr(fig, "figure") and fig.figure is not None else fig
        while getattr(root, "figure", root) is not root:  # a subfigure: its parent
            root = root.figure
        if id(root) in seen:
            continue
        seen.add(id(root))
        path = next(block_vars["image_path_iterator"])
        root.savefig(path, dpi=100)
        paths.append(path)
    return figure_rst(paths, gallery_conf["src_dir"])


def reset_argv(gallery_conf, script_vars):
    """The script's one argument: where to write its PNG (a temporary folder)."""
    name = os.path.splitext(os.path.basename(script_vars["src_file"]))[0]
    return [os.path.join(_OUT, name + ".png")]
