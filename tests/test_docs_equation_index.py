"""The equation index of the docs (docs/_ext/equation_index.py): an equation cited
inside a range is found, each citation names the function and file that cite it, and
numbers that are not equations are left out."""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "docs" / "_ext"))

import equation_index as ei  # noqa: E402


def test_ranges_and_non_equations():
    assert ei.citations_in("the compensator (4.30-4.35)") == [
        "4.30", "4.31", "4.32", "4.33", "4.34", "4.35"]
    assert ei.citations_in("Theorems 1 and 2, 5.6-5.8, then 7.22, 7.27 and 7.28.") == [
        "5.6", "5.7", "5.8", "7.22", "7.27", "7.28"]
    for text in ("S_L = 7.25", "1.094 / 3.169 / 4.738 Hz", "1.09 / 3.17 / 4.74 Hz",
                 "Table 5.1", "Figs. 5.3-5.4", "section 4.3.4", "scale 0.4", "2.5e-4 s",
                 "uncontrolled  1.00  1.00     5.03        3.24  0.000",
                 ">>> d.simulate(t, x, xd, 2.25)", "IV.7 (7.25)", "6.87 rad/s"):
        assert ei.citations_in(text) == [], text


def test_index_of_the_code():
    idx = ei.index()
    # 5.42 is the backstepping law: the Rust law and the Python controller cite it
    paths = {c.path for c in idx["5.42"]}
    assert "crates/mr_core/src/control/backstepping.rs" in paths
    assert any(p.startswith("python/mrctl/controllers/") for p in paths)
    # 4.33 is never cited alone: it is found through ranges such as 4.30-4.35
    assert idx["4.33"]
    # every citation names a function, class or module of a real file and line
    n_lines: dict[str, int] = {}
    for cites in idx.values():
        for c in cites:
            if c.path not in n_lines:
                n_lines[c.path] = len((ROOT / c.path).read_text().splitlines())
            assert 1 <= c.line <= n_lines[c.path] and c.where
    py = [c for cs in idx.values() for c in cs if c.path.endswith(".py")]
    assert any(c.where.startswith("mrctl.") and "." in c.where[6:] for c in py)
    rst = ei.rst()
    assert "Equation index" in rst and ".. _eq-5-42:" in rst
