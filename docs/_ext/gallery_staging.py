"""The gallery's sources: every script of ``examples/``, staged for sphinx-gallery.

sphinx-gallery wants a title at the top of each example's docstring; the examples are
plain scripts (``python examples/x.py``). So each is copied unchanged to
``.gallery_src/`` (beside ``examples/``, so paths the scripts compute from
``__file__`` still hold) with its first docstring line repeated as an rst title.

Affordable in CI: the slow examples run with the quick settings of `QUICK_ARGS`
(stated on the gallery page), and the executed output is cached by the example's
hash: sphinx-gallery re-runs an example only when its source changed (its ``.md5``);
the whole ``auto_examples`` folder is kept in ``$MRCTL_DOCS_CACHE`` (default
``~/.cache/mrctl/docs-gallery``, one folder per mrctl version and quick setting)
between builds. ``MRCTL_DOCS_CACHE=off`` disables the cache; ``MRCTL_DOCS_FULL=1``
runs every example with its own defaults (no quick settings).

Examples that read ``../shared/data`` (or ``$MRCTL_DATA``) are left out, with the
reason on the gallery page, when that folder is absent.
"""

from __future__ import annotations

import ast
import hashlib
import os
import re
import shutil
import tempfile
from pathlib import Path

from rst_bars import escape

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
STAGING = ROOT / ".gallery_src"
GALLERY = ROOT / "docs" / "auto_examples"
FULL = os.environ.get("MRCTL_DOCS_FULL", "") not in ("", "0")
OUT = Path(tempfile.gettempdir()) / "mrctl-docs-gallery-out"

#: Command-line arguments of the examples in the gallery: output folders out of the
#: repository, and the quick settings of the slow ones (unless MRCTL_DOCS_FULL=1).
QUICK_ARGS: dict[str, list[str]] = {
    "identify_utfsm": ["--quick", "--models", "bingham,bouc-wen,spencer,suspension-tanh",
                       "--narx-nfev", "20", "--out", "{out}"],
    "monte_carlo": ["--samples", "3", "--out", "{out}"],
    "ida_fragility": ["--records", "4", "--levels", "4", "--bootstrap", "100", "--out",
                      "{out}"],
    "robustness": ["--duration", "10"],
    "qft_tables": ["--duration", "8"],
    "lmi_tables": ["--duration", "8"],
    "three_story_controllers": ["--duration", "8"],
    "jansen_dyke_comparison": ["--duration", "8"],
    "yielding_six_story": ["--duration", "10"],
    "qft_three_story": ["--maxiter", "20", "--out", "{out}/nichols.png"],
    "rd1005_switching_voltage": ["--out", "{out}"],
    "suspension_figs512_514": ["--plot", "{out}/suspension.png"],
    "base_isolated_figs53_54": ["--taft", "{data}/ground_motions/reference/"
                                "RSN15_KERN_TAF111_S69E_dt0.01_g.txt"],
}
#: Arguments kept with MRCTL_DOCS_FULL=1 (where files go, where the data is).
_ALWAYS = {"--out", "--plot", "--taft"}
#: Examples that need the data folder, and what they read from it.
NEEDS_DATA = {"identify_utfsm": "mr_damper/utfsm2022_sinusoidal",
              "base_isolated_figs53_54": "ground_motions/reference"}


def data_root() -> Path:
    """``$MRCTL_DATA``, else ``../shared/data`` beside the repository."""
    env = os.environ.get("MRCTL_DATA")
    return Path(env).expanduser() if env else ROOT.parent / "shared" / "data"


def _args(name: str, out: str | None = None, data: str | None = None) -> list[str]:
    """The arguments of example ``name`` (``out``, ``data``: the folders shown)."""
    args = QUICK_ARGS.get(name, [])
    if FULL:
        keep: list[str] = []
        for i, a in enumerate(args):
            if a in _ALWAYS:
                keep += args[i:i + 2]
        args = keep
    return [a.format(out=out if out is not None else OUT / name,
                     data=data if data is not None else data_root()) for a in args]


def reset_argv(gallery_conf, script_vars) -> list[str]:
    """sphinx-gallery's ``reset_argv``: the arguments of one example."""
    return _args(Path(script_vars["src_file"]).stem)


def _title(source: str, name: str) -> str:
    m = re.match(r'\s*(?:[rRuU]?)"""(.*?)(?:\n|""")', source, re.S)
    first = m.group(1).strip() if m else name.replace("_", " ")
    first = re.split(r":\s| \(", first)[0].rstrip(".,;")
    if len(first) > 72:
        first = first[:69].rsplit(" ", 1)[0] + " ..."
    return first


def _staged(source: str, name: str) -> str:
    """The example with a title, and ``__file__`` and ``__doc__`` set (hidden from the
    page) as the script sees them when run: sphinx-gallery defines no ``__file__``
    and an empty ``__doc__``."""
    title = escape(_title(source, name), "\\\\")  # in the staged non-raw docstring
    head = f'"""{title}\n{"=" * len(title)}\n\n``examples/{name}.py``\n\n'
    m = re.match(r'(\s*)([rRuU]?)"""', source)
    body = source[m.end():] if m else '"""\n' + source
    end = body.index('"""') + 3
    # |x| in the docstring (the page's text) is an absolute value, not a substitution
    raw = bool(m and m.group(2) in "rR" and m.group(2))
    text = "\n".join(escape(ln, "\\" if raw else "\\\\")
                     for ln in body[:end - 3].split("\n"))
    body = text + body[end - 3:]
    end = len(text) + 3
    future = list(re.finditer(r"^from __future__ import .*$", body[end:], re.M))
    at = end + (future[-1].end() if future else 0)
    doc = ast.get_docstring(ast.parse(source), clean=False) or ""
    hidden = ("\n# sphinx_gallery_start_ignore\n"
              # sphinx-gallery runs an example in its own folder: a relative path
              # keeps the staged file (and its md5) the same in any checkout
              f"__file__ = __import__('os').path.abspath('../examples/{name}.py')\n"
              f"__doc__ = {doc!r}\n"
              "# sphinx_gallery_end_ignore\n")
    return head + body[:at] + hidden + body[at:]


def missing_data() -> dict[str, str]:
    """Examples left out because the data folder lacks what they read."""
    root = data_root()
    return {n: f"{root / rel} is not present" for n, rel in NEEDS_DATA.items()
            if not (root / rel).exists()}


def _write(path: Path, text: str) -> None:
    if not path.exists() or path.read_text() != text:
        path.write_text(text)


def stage() -> list[str]:
    """Copy the examples to `STAGING` (unchanged files keep their md5) and write the
    gallery's header; returns the staged names."""
    STAGING.mkdir(exist_ok=True)
    skip = missing_data()
    names = []
    for src in sorted(EXAMPLES.glob("*.py")):
        name = src.stem
        target = STAGING / src.name
        if name in skip:
            target.unlink(missing_ok=True)
            continue
        _write(target, _staged(src.read_text(), name))
        (OUT / name).mkdir(parents=True, exist_ok=True)  # where its files go
        names.append(name)
    for stale in STAGING.glob("*.py"):
        if stale.stem not in names:
            stale.unlink()
    shown = {n: " ".join(_args(n, out="OUT", data="DATA")) for n in names}
    rows = "\n".join(f"   * - ``{n}.py``\n     - ``{shown[n] or '(none)'}``" for n in names)
    left = "".join(f"\n* ``examples/{n}.py``: left out, {why}." for n, why in skip.items())
    mode = ("every example with its own defaults (``MRCTL_DOCS_FULL=1``)" if FULL else
            "the slow examples with the quick settings below, so that the site builds "
            "in a few minutes; ``MRCTL_DOCS_FULL=1`` runs each with its own defaults")
    header = f"""Gallery
=======

Every script of ``examples/``, executed when the site is built: its printed output
and the figures it draws. The build runs {mode}. Each example runs again only when its
source changes (outputs cached by the example's hash; see ``docs/README.md``).

``OUT`` is a temporary folder for the files the examples write, ``DATA`` the data
folder (``../shared/data`` or ``$MRCTL_DATA``).

.. list-table:: Arguments given to the examples
   :header-rows: 1

   * - example
     - arguments
{rows}
{left}
"""
    _write(STAGING / "GALLERY_HEADER.rst", header)
    return names


def _cache_dir() -> Path | None:
    setting = os.environ.get("MRCTL_DOCS_CACHE", "")
    if setting.lower() == "off":
        return None
    import mrctl

    base = Path(setting).expanduser() if setting else Path.home() / ".cache" / "mrctl" / \
        "docs-gallery"
    key = hashlib.sha256(repr(sorted(QUICK_ARGS.items())).encode()).hexdigest()[:12]
    return base / f"{mrctl.__version__}-{'full' if FULL else 'quick-' + key}"


def restore_cache() -> None:
    """Before the build: the cached executed gallery, when there is none yet."""
    cache = _cache_dir()
    if cache is not None and cache.is_dir() and not GALLERY.exists():
        shutil.copytree(cache, GALLERY)


def save_cache(app, exception) -> None:
    """After a successful build: keep the executed gallery for the next build."""
    cache = _cache_dir()
    if exception is not None or cache is None or not GALLERY.is_dir():
        return
    tmp = cache.with_name(cache.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    shutil.copytree(GALLERY, tmp)
    shutil.rmtree(cache, ignore_errors=True)
    tmp.rename(cache)


def setup(app):
    app.connect("build-finished", save_cache)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
