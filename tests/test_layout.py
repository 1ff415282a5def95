"""The layout of the tests and the metadata (issue 15).

Test files are named for what they test, flat in ``tests/``:
``test_<package>_<module>[_<topic>].py`` for ``python/mrctl/<package>/<module>.py``
(``test_controllers_lyapunov.py``, ``test_dampers_bouc_wen_opensees.py``),
``test_<package>[_<topic>].py`` for a package as a whole (``test_records.py``),
``test_<module>.py`` for a top-level module (``test_metrics.py``) and
``test_docs_<extension>.py`` for the docs' extensions of ``docs/_ext``. Flat rather than
one folder per package: the tests import their helpers (``checks``, ``ctl_common``,
``reference``) from ``tests/`` and each other (``test_cli``) by module name, and pytest's
default import mode needs unique basenames; one folder keeps both as they are. A test
that crosses every module is in the short list `CROSS_CUTTING`. The fuzzers of
``tests/fuzz/`` follow their own ``test_fuzz_<target>.py`` scheme (tests/fuzz/README.md).
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TESTS = ROOT / "tests"
PACKAGE = ROOT / "python" / "mrctl"
DOCS_EXT = ROOT / "docs" / "_ext"

#: Tests of no one module, and why.
CROSS_CUTTING = {
    "abuse": "issue 16's reproducers and findings across the modules (test_abuse_<topic>.py: "
             "finds, interrupt, leftovers)",
    "docs_site": "the built documentation site in a browser",
    "doctests": "the examples of every public docstring",
    "installed_copy": "an installed, non-editable copy of the package",
    "layout": "this file",
    "readme": "the README's commands and examples",
    "startup": "import and command-line start-up of the whole package",
    "stubs": "the extension's stubs (_core.pyi) against the extension",
}


def module_names() -> set[str]:
    """The names a test file may start with: modules and packages of ``mrctl`` with
    ``/`` as ``_`` (``controllers_lyapunov``, ``closed_loop``), the docs' extensions as
    ``docs_<name>``."""
    names = set()
    for p in PACKAGE.rglob("*.py"):
        parts = [x for x in p.relative_to(PACKAGE).with_suffix("").parts if x != "__init__"]
        if parts and not any(x.startswith("_") for x in parts):
            names.add("_".join(parts))
    names |= {f"docs_{p.stem}" for p in DOCS_EXT.glob("*.py")}
    return names


def test_every_test_file_names_its_module():
    names = module_names()
    unmapped = []
    for f in sorted(TESTS.glob("test_*.py")):
        stem = f.stem.removeprefix("test_")
        if any(stem == c or stem.startswith(c + "_") for c in CROSS_CUTTING):
            continue
        if not any(stem == m or stem.startswith(m + "_") for m in names):
            unmapped.append(f.name)
    assert not unmapped, (
        f"test files that name no module of python/mrctl (nor docs/_ext): {unmapped}; "
        "name them test_<package>_<module>[_<topic>].py, or add a test of no one "
        "module to CROSS_CUTTING with the reason")


def test_cross_cutting_list_is_short_and_current():
    assert len(CROSS_CUTTING) <= 10
    missing = [k for k in CROSS_CUTTING if not (TESTS / f"test_{k}.py").is_file()]
    assert not missing, f"CROSS_CUTTING names test files that do not exist: {missing}"


def test_the_scheme_sees_the_package():
    names = module_names()
    assert {"controllers_lyapunov", "closed_loop", "dampers_bouc_wen", "metrics",
            "docs_benchmarks_page"} <= names
    assert "controllers__registry" not in names  # private modules are not test names


def _pyproject() -> dict:
    if sys.version_info >= (3, 11):
        import tomllib
    else:  # Python 3.10
        import tomli as tomllib
    return tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))


def test_license_file_matches_the_metadata():
    project = _pyproject()["project"]
    assert project["license"] == {"text": "MIT"}
    assert "License :: OSI Approved :: MIT License" in project["classifiers"]
    text = (ROOT / "LICENSE").read_text(encoding="utf-8")
    assert text.splitlines()[0] == "MIT License"
    assert "Permission is hereby granted, free of charge" in text
    assert project["authors"] and project["maintainers"]
    holder = project["authors"][0]["name"]
    assert holder in text.splitlines()[2]  # "Copyright (c) <year> <authors>"


def test_no_invented_project_address():
    # The project has no public address yet (docs/manual/project.md): no URLs until then.
    assert "urls" not in _pyproject()["project"]
    assert "no public address" in (ROOT / "docs" / "manual" / "project.md").read_text()
