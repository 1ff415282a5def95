"""The type stubs of the extension (python/mrctl/_core.pyi) cover every public name of
`mrctl._core`, and every keyword of the closed-loop entry points."""

import ast
from pathlib import Path

import mrctl._core as core

STUB = Path(__file__).resolve().parents[1] / "python" / "mrctl" / "_core.pyi"


def _defs():
    tree = ast.parse(STUB.read_text())
    return {n.name: n for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}


def test_every_public_name_is_stubbed():
    public = {x for x in dir(core) if not x.startswith("_")}
    assert public - set(_defs()) == set()


def test_closed_loop_keywords_are_stubbed():
    defs = _defs()
    for name in ("simulate", "simulate_batch", "controller_samples"):
        stub = defs[name].args
        stubbed = {a.arg for a in stub.args + stub.kwonlyargs}
        sig = getattr(core, name).__text_signature__ or ""
        given = {p.split("=")[0].strip().lstrip("*") for p in sig.strip("()").split(",")}
        given -= {"", "$module", "/", "py"}
        assert given - stubbed == set(), name
