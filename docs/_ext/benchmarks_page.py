"""The benchmarks page: the fragments the benchmark scripts write, never typed by hand.

A benchmark script writes its results with `write_fragment` into
``docs/benchmarks/<name>.json`` (the numbers of one run: mrctl's time, its peer's, the
ratio and the goal, with the machine and the date: as table rows, or as the text the
script printed, which ``python benches/bench_x.py --docs`` keeps, `benches/docs_fragment.py`);
the ``.. benchmarks::`` directive renders every fragment at build time, in name order.
With no fragment the page says so.
"""

from __future__ import annotations

import json
from pathlib import Path

from docutils import nodes
from docutils.parsers.rst import Directive
from docutils.statemachine import StringList
from sphinx.util.nodes import nested_parse_with_titles

FRAGMENTS = Path(__file__).resolve().parents[1] / "benchmarks"


def write_fragment(name: str, title: str, rows: list[dict], *, columns: list[str],
                   note: str = "", machine: str = "", date: str = "", text: str = "",
                   load: str = "", folder: Path = FRAGMENTS) -> Path:
    """Write one benchmark's results for the docs (called by the benchmark scripts).

    ``rows``: dicts with the keys of ``columns`` (e.g. ``case``, ``mrctl``, ``peer``,
    ``ratio``, ``goal``), values as printed; ``text``: the script's printed report,
    shown verbatim (below the table, if there is one); ``machine``, ``date`` and ``load``
    (the machine's load average during the run: timings on a loaded machine skew) are
    printed under it.
    """
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}.json"
    path.write_text(json.dumps({"title": title, "columns": columns, "rows": rows,
                                "note": note, "machine": machine, "date": date,
                                "load": load, "text": text}, indent=1) + "\n")
    return path


def _rst(frag: dict, source: str) -> list[str]:
    cols = frag["columns"]
    lines = [frag["title"], "-" * len(frag["title"]), ""]
    if frag.get("note"):
        lines += [frag["note"], ""]
    if cols:
        lines += [".. list-table::", "   :header-rows: 1", ""]
        lines.append("   * - " + "\n     - ".join(cols))
        for row in frag["rows"]:
            lines.append("   * - " + "\n     - ".join(str(row.get(c, "")) for c in cols))
    if frag.get("text", "").strip():
        lines += ["", ".. code-block:: none", ""]
        lines += [("   " + ln).rstrip() for ln in frag["text"].rstrip().splitlines()]
    meta = ", ".join(x for x in (frag.get("machine", ""), frag.get("date", ""),
                                 frag.get("load", "")) if x)
    lines += ["", f"Written by the benchmark script to ``docs/benchmarks/{source}``"
              + (f" ({meta})." if meta else "."), ""]
    return lines


class BenchmarksDirective(Directive):
    has_content = False

    def run(self):
        files = sorted(FRAGMENTS.glob("*.json"))
        lines = ["The numbers on this page come from the benchmark scripts of ``benches/``, "
                 "which print mrctl and its peer from the same run, the ratio and the goal, "
                 "and write them here with ``docs/_ext/benchmarks_page.write_fragment``; "
                 "none is typed by hand.", ""]
        if not files:
            lines += ["No benchmark has written its fragment yet: run the scripts of "
                      "``benches/`` on the reference machine.", ""]
        for f in files:
            lines += _rst(json.loads(f.read_text()), f.name)
        node = nodes.section()
        node.document = self.state.document
        nested_parse_with_titles(self.state, StringList(lines), node)
        return node.children


def setup(app):
    app.add_directive("benchmarks", BenchmarksDirective)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
