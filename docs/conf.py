"""Sphinx configuration of the mrctl site (see docs/README.md and docs/about.rst).

Built by ``python -m sphinx -W --keep-going -b html docs docs/_build/html``
(tests/run_all.sh does it): warnings are errors; then ``docs/_ext/check_links.py``
checks every local link and anchor of the built site (no network).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
sys.path.insert(0, str(DOCS / "_ext"))

import mrctl  # noqa: E402  (the installed or editable package)

project = "mrctl"
author = "the mrctl developers"
copyright = "2026, the mrctl developers"
release = mrctl.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "numpydoc",
    "sphinx_gallery.gen_gallery",
    "myst_parser",
    "equation_index",
    "benchmarks_page",
    "gallery_staging",
]

templates_path = ["_templates"]
# The manual (docs/manual/*.md) and the seed readings are Markdown, read by myst-parser.
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
myst_heading_anchors = 3
exclude_patterns = ["_build", "README.md", "benchmarks/**", "auto_examples/*.ipynb",
                    "auto_examples/*.py", "auto_examples/*.zip"]
default_role = "py:obj"  # `name` links where it resolves, plain code where not
nitpicky = False
suppress_warnings = ["config.cache"]  # the gallery conf holds a callable

# API reference: one page per public module, generated from the docstrings
autosummary_generate = True
autosummary_imported_members = False
autodoc_default_options = {"members": True, "undoc-members": False,
                           "show-inheritance": True}
autodoc_typehints = "none"
autodoc_member_order = "bysource"
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
numpydoc_validation_checks: set[str] = set()

html_theme = "pydata_sphinx_theme"
html_title = f"mrctl {release}"
html_static_path: list[str] = []
html_theme_options = {
    "navigation_with_keys": False,
    "show_prev_next": False,
    "secondary_sidebar_items": ["page-toc"],
    "footer_start": ["copyright"],
    "footer_end": [],
}
html_show_sourcelink = False
html_copy_source = False

# The gallery: every script of examples/ executed (gallery_staging.py gives each a
# title and states the quick settings of the slow ones; outputs cached by hash).
from gallery_staging import QUICK_ARGS, STAGING, reset_argv, restore_cache, stage  # noqa: E402

stage()
restore_cache()

sphinx_gallery_conf = {
    "examples_dirs": os.path.relpath(STAGING, DOCS),
    "gallery_dirs": "auto_examples",
    "filename_pattern": r".*",
    "reset_argv": reset_argv,
    "abort_on_example_error": True,
    "write_computation_times": False,
    "download_all_examples": False,
    "show_signature": False,
    "capture_repr": (),
    "min_reported_time": 1e9,
    "remove_config_comments": True,
    "within_subsection_order": "FileNameSortKey",
    "image_scrapers": ("matplotlib",),
    "matplotlib_animations": False,
    # examples run in this many processes (tests/run_all.sh: the machine's 2 cores)
    "parallel": max(1, int(os.environ.get("MRCTL_DOCS_JOBS", "1"))),
}
gallery_quick_args = QUICK_ARGS


# ``|x|`` in a docstring is an absolute value, not an rst substitution (rst_bars.py).
from rst_bars import escape as _escape_line  # noqa: E402


def _escape_bars(app, what, name, obj, options, lines):
    for i, line in enumerate(lines):
        lines[i] = _escape_line(line)


def setup(app):
    app.connect("autodoc-process-docstring", _escape_bars)
