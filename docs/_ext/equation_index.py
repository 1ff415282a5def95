"""The equation index: the seed's equation numbers cited in the code, each with the
function (or class, module) and file that cite it, generated at every docs build
into ``docs/equations.rst``.

A citation is a number ``C.N`` (chapter 2-7, equation 1-99) in a comment, docstring
or string of ``python/mrctl`` or in a comment of ``crates/``; a range ``4.32-4.34``
cites every number in it (4.32, 4.33, 4.34). Numbers that are not equations are left
out: those after "Table", "Fig.", "section", "ch.", "default", "=" ...,
numbers or lists of numbers followed by a unit (``7.25 Hz``, ``1.09 / 3.17 Hz``),
rows of a printed table, doctest lines, section numbers (``4.3.4``), decimals such as
``0.4`` and another book's numbering (``IV.7 (7.25)``).

Run alone: ``python docs/_ext/equation_index.py [4.33]`` prints the index (or where
one equation is cited).
"""

from __future__ import annotations

import ast
import io
import re
import sys
import tokenize
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SOURCES = (("python/mrctl", "*.py"), ("crates", "*.rs"))

_NUM = r"([2-7])\.([1-9]\d?)"
_CITE = re.compile(r"(?<![\w.\-/=+*^])" + _NUM +
                   r"(?:\s*(?:-|–|to)\s*(?:([2-7])\.)?([1-9]\d?))?(?![\w]|\.\d|\s*[=%])")
_NOT_BEFORE = re.compile(
    r"(?:\b(?:tables?|figs?\.?|figures?|sections?|§|ch\.|chapters?|theorems?|lemmas?|"
    r"remarks?|versions?|python|v|step|steps|x|scale|scaled|about|approx\.?|default|"
    r"s_l|s_f|dt|eta|alpha|beta|gamma|k|c|m|n)\s+|[~<>=*]\s*|"
    r"\b[IVX]+\.\d+\s*\(\s*)"
    r"(?:\d\.\d+\s*(?:,|and|-)\s*)*$", re.IGNORECASE)
#: a number, or a list of numbers (``1.09 / 3.17 / 4.74``), then a unit
_UNIT_AFTER = re.compile(
    r"(?:\s*(?:/|,|and|or)?\s*\d+(?:\.\d+)?)*"
    r"\s*(?:hz|s|ms|rad|m|mm|cm|km|n|kn|mn|v|a|kg|dB|deg|g|gal|%|x|e[-+]?\d|[-+]\d|"
    r"rad/s|m/s|1/s|ns|us|cores?|times|fold|mb|gb|kb|minutes?|seconds?|hours?)\b",
    re.IGNORECASE)
#: a table row: decimal numbers separated by white space only
_TABLE_NEIGHBOUR_BEFORE = re.compile(r"\d\.\d+[ \t]+$")
_TABLE_NEIGHBOUR_AFTER = re.compile(r"[ \t]+-?\d*\.\d+")


@dataclass(frozen=True)
class Citation:
    """One citation of an equation: where it is and what cites it."""

    equation: str
    path: str
    line: int
    where: str


def citations_in(text: str) -> list[str]:
    """The equation numbers cited in ``text`` (ranges expanded), in order.

    >>> citations_in("RK4 (4.32-4.34), gain 7.25 Hz, Tables 5.1, 6.2; see 5.42 and 5.48")
    ['4.32', '4.33', '4.34', '5.42', '5.48']
    >>> citations_in("S_L = 7.25; 1.09 / 3.17 / 4.74 Hz; row 0.88  3.89  2.51")
    []
    """
    return [eq for _, eq in citations_at(text)]


def _doctest_mask(text: str) -> list[tuple[int, int]]:
    """Offsets of doctest lines (``>>>``, ``...`` and their expected output)."""
    spans, pos, inside = [], 0, False
    for ln in text.splitlines(keepends=True):
        s = ln.strip()
        if s.startswith((">>>", "... ")) or s == "...":
            inside = True
        elif not s:
            inside = False
        if inside:
            spans.append((pos, pos + len(ln)))
        pos += len(ln)
    return spans


def citations_at(text: str) -> list[tuple[int, str]]:
    """``(offset, equation)`` of each citation in ``text`` (see `citations_in`)."""
    out: list[tuple[int, str]] = []
    masked = _doctest_mask(text)
    for m in _CITE.finditer(text):
        if any(a <= m.start() < b for a, b in masked):
            continue
        before = text[max(0, m.start() - 40):m.start()]
        if _NOT_BEFORE.search(before):
            continue
        if _UNIT_AFTER.match(text, m.end()) and not m.group(4):
            continue
        if _TABLE_NEIGHBOUR_BEFORE.search(before) or _TABLE_NEIGHBOUR_AFTER.match(text, m.end()):
            continue
        ch, a = int(m.group(1)), int(m.group(2))
        if m.group(4):
            ch2 = int(m.group(3)) if m.group(3) else ch
            b = int(m.group(4))
            if ch2 == ch and a < b <= a + 40:
                out += [(m.start(), f"{ch}.{k}") for k in range(a, b + 1)]
                continue
            if ch2 != ch:
                out += [(m.start(), f"{ch}.{a}"), (m.start(), f"{ch2}.{b}")]
                continue
        out.append((m.start(), f"{ch}.{a}"))
    return out


def _python_scopes(tree: ast.AST) -> list[tuple[int, int, str]]:
    scopes: list[tuple[int, int, str]] = []

    def walk(node: ast.AST, prefix: str) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                name = f"{prefix}{child.name}"
                scopes.append((child.lineno, child.end_lineno or child.lineno, name))
                walk(child, name + ".")
            else:
                walk(child, prefix)

    walk(tree, "")
    return scopes


def _python(path: Path, rel: str, module: str) -> list[Citation]:
    src = path.read_text(encoding="utf-8")
    try:
        scopes = _python_scopes(ast.parse(src))
    except SyntaxError:
        return []

    def where(line: int) -> str:
        inner = [s for s in scopes if s[0] <= line <= s[1]]
        return f"{module}.{max(inner)[2]}" if inner else module

    out: list[Citation] = []
    for tok in tokenize.generate_tokens(io.StringIO(src).readline):
        if tok.type not in (tokenize.COMMENT, tokenize.STRING) and \
                getattr(tokenize, "FSTRING_MIDDLE", -1) != tok.type:
            continue
        text = tok.string
        for offset, eq in citations_at(text):
            line = tok.start[0] + text.count("\n", 0, offset)
            out.append(Citation(eq, rel, line, where(line)))
    return out


_RUST_ITEM = re.compile(r"^\s*(?:pub(?:\([^)]*\))?\s+)?(?:const\s+|unsafe\s+)?"
                        r"(fn|struct|enum|trait|impl|mod|macro_rules!)\s*(?:<[^>]*>\s*)?"
                        r"([A-Za-z_][\w:]*)?(?:\s*<[^>]*>)?(?:\s+for\s+([A-Za-z_]\w*))?")


def _rust(path: Path, rel: str) -> list[Citation]:
    lines = path.read_text(encoding="utf-8").splitlines()
    items = []
    for i, ln in enumerate(lines, start=1):
        m = _RUST_ITEM.match(ln)
        if m and not ln.lstrip().startswith("//"):
            kind, name, target = m.groups()
            label = f"{kind} {target or name or ''}".strip() if kind == "impl" else \
                (name or kind)
            items.append((i, label))
    out: list[Citation] = []
    for i, ln in enumerate(lines, start=1):
        pos = ln.find("//")
        if pos < 0:
            continue
        text = ln[pos + 2:]
        doc = text.startswith("/") or text.startswith("!")
        found = citations_in(text)
        if not found:
            continue
        if doc and not text.startswith("!"):
            nxt = [lab for j, lab in items if j > i]
            label = nxt[0] if nxt else path.stem
        else:
            prev = [lab for j, lab in items if j <= i]
            label = prev[-1] if prev else path.stem
        for eq in found:
            out.append(Citation(eq, rel, i, label))
    return out


def scan(root: Path = ROOT) -> list[Citation]:
    """Every citation in the package's Python and the crates' Rust, sorted."""
    out: list[Citation] = []
    for folder, pattern in SOURCES:
        base = root / folder
        for path in sorted(base.rglob(pattern)):
            if "target" in path.parts or "__pycache__" in path.parts:
                continue
            rel = path.relative_to(root).as_posix()
            if path.suffix == ".py":
                mod = ".".join(path.relative_to(root / "python").with_suffix("").parts)
                mod = mod.removesuffix(".__init__")
                out += _python(path, rel, mod)
            else:
                out += _rust(path, rel)
    key = lambda c: (*map(int, c.equation.split(".")), c.path, c.line)  # noqa: E731
    return sorted(set(out), key=key)


def index(root: Path = ROOT) -> dict[str, list[Citation]]:
    """Equation number -> its citations."""
    out: dict[str, list[Citation]] = defaultdict(list)
    for c in scan(root):
        out[c.equation].append(c)
    return dict(out)


def rst(root: Path = ROOT) -> str:
    """The index as an rst page."""
    idx = index(root)
    lines = [
        ".. This page is generated by docs/_ext/equation_index.py at every build.",
        "",
        "Equation index",
        "==============",
        "",
        "The seed's equation numbers as the code cites them: each equation with the "
        "function (or class, module) and the file and line that cite it, found in the "
        "comments, docstrings and messages of ``python/mrctl`` and the comments of "
        "``crates/``. A range such as 4.32-4.34 cites each of its numbers. "
        f"{len(idx)} equations, {sum(map(len, idx.values()))} citations.",
        "",
    ]
    by_chapter: dict[int, list[str]] = defaultdict(list)
    for eq in idx:
        by_chapter[int(eq.split(".")[0])].append(eq)
    for ch in sorted(by_chapter):
        title = f"Chapter {ch}"
        lines += [title, "-" * len(title), "", ".. list-table::", "   :header-rows: 1",
                  "   :widths: 8 46 46", "", "   * - equation", "     - cited by",
                  "     - file"]
        for eq in by_chapter[ch]:
            cites = idx[eq]
            lines.append(f"   * - .. _eq-{eq.replace('.', '-')}:")
            lines.append("")
            lines.append(f"       **{eq}**")
            lines.append("     - " + "\n       ".join(
                f"| ``{c.where}``" for c in cites))
            lines.append("     - " + "\n       ".join(
                f"| ``{c.path}:{c.line}``" for c in cites))
        lines.append("")
    return "\n".join(lines) + "\n"


def write(app) -> None:
    """Sphinx ``builder-inited``: write ``equations.rst`` in the source folder."""
    target = Path(app.srcdir) / "equations.rst"
    text = rst()
    if not target.exists() or target.read_text() != text:
        target.write_text(text)


def setup(app):
    app.connect("builder-inited", write)
    return {"parallel_read_safe": True, "parallel_write_safe": True}


if __name__ == "__main__":
    idx = index()
    wanted = sys.argv[1:]
    for eq, cites in idx.items():
        if wanted and eq not in wanted:
            continue
        for c in cites:
            print(f"{eq:>6}  {c.path}:{c.line}  {c.where}")
