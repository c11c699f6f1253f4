"""The README's Python example runs as written."""

import os
import re

from conftest import REPO


def _readme() -> str:
    with open(os.path.join(REPO, "README.md"), encoding="utf-8") as fh:
        return fh.read()


def test_readme_python_blocks_run():
    # the blocks hold their own asserts; check what they leave behind too
    text = _readme()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert blocks
    names = {}
    for block in blocks:
        exec(compile(block, "README.md", "exec"), names)
    gear = names["gear"]
    assert (gear.natural_frequency, gear.damping_ratio, gear.regime) == (5.0, 0.2, "underdamped")
    assert names["phi"].shape == (501, 2, 2)
    assert names["acc"].band.high > 0 and abs(names["acc"].worst_amplitude_error - 0.02) < 1e-9


def test_readme_quick_start_has_two_commands():
    text = _readme()
    block = text.split("<!-- quickstart -->")[1].split("<!-- /quickstart -->")[0]
    commands = [line for line in block.splitlines() if line.startswith("pip install")]
    assert commands == ['pip install . && mechlti tour',
                        'pip install ".[test]" && python -m pytest']


def test_docs_python_blocks_run():
    import glob

    ran = 0
    for path in sorted(glob.glob(os.path.join(REPO, "docs", "*.md"))):
        with open(path, encoding="utf-8") as fh:
            blocks = re.findall(r"```python\n(.*?)```", fh.read(), flags=re.S)
        namespace = {}  # the blocks of one page build on each other
        for block in blocks:
            exec(compile(block, os.path.basename(path), "exec"), namespace)
            ran += 1
    assert ran >= 1
