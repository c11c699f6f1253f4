"""The README's Python example runs as written."""

import os
import re

from conftest import REPO


def _readme() -> str:
    with open(os.path.join(REPO, "README.md"), encoding="utf-8") as fh:
        return fh.read()


def test_readme_python_blocks_run():
    text = _readme()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert blocks
    for block in blocks:
        exec(compile(block, "README.md", "exec"), {})


def test_readme_quick_start_has_two_commands():
    text = _readme()
    block = text.split("<!-- quickstart -->")[1].split("<!-- /quickstart -->")[0]
    commands = [line for line in block.splitlines() if line.startswith("pip install")]
    assert commands == ['pip install . && mechlti tour',
                        'pip install ".[test]" && python -m pytest']


def test_docs_python_blocks_run():
    import glob

    for path in sorted(glob.glob(os.path.join(REPO, "docs", "*.md"))):
        with open(path, encoding="utf-8") as fh:
            blocks = re.findall(r"```python\n(.*?)```", fh.read(), flags=re.S)
        for block in blocks:
            exec(compile(block, os.path.basename(path), "exec"), {})
