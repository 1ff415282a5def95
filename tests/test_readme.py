"""The README stays true: it starts with the two set-up commands, it stays short, and its
Python snippets run; so do the snippets of the manual (docs/manual/*.md), which holds what
the README used to."""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
MANUAL = sorted((ROOT / "docs" / "manual").glob("*.md"))


def python_blocks(path: Path) -> list[str]:
    return re.findall(r"```python\n(.*?)```", path.read_text(), re.S)


def test_readme_starts_with_the_two_commands():
    text = README.read_text()
    block = re.search(r"```bash\n(.*?)```", text, re.S).group(1).strip().splitlines()
    assert block == ["pip install . && mrctl reproduce --out out/report", "bash tests/run_all.sh"]
    assert text.index("```bash") < 20


def test_readme_is_short_and_points_into_the_manual():
    text = README.read_text()
    assert len(text.splitlines()) <= 160
    for page in re.findall(r"\(docs/manual/([a-z_]+\.md)\)", text):
        assert (ROOT / "docs" / "manual" / page).is_file(), page


def test_readme_python_snippets_run():
    blocks = python_blocks(README)
    assert len(blocks) >= 3
    for code in blocks:
        exec(compile(code, str(README), "exec"), {})


@pytest.mark.parametrize("page", MANUAL, ids=[p.stem for p in MANUAL])
def test_manual_python_snippets_run(page):
    for code in python_blocks(page):
        exec(compile(code, str(page), "exec"), {})
