"""The benchmarks page's mechanism: ``python benches/bench_x.py --docs`` keeps what the
script printed as a fragment (benches/docs_fragment.py), which the page renders verbatim
(docs/_ext/benchmarks_page.py); nothing typed by hand."""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "docs" / "_ext"))
sys.path.insert(0, str(ROOT / "benches"))

import benchmarks_page  # noqa: E402
from docs_fragment import documented  # noqa: E402


def test_docs_flag_keeps_the_printed_report(tmp_path, monkeypatch, capsys):
    seen = []

    def main():
        seen.append(list(sys.argv))
        print("case      mrctl   peer   ratio")
        print("passive    1.0 us  9.0 us  9.0x")

    monkeypatch.setattr(sys, "argv", ["bench_x.py", "--docs", "--quick"])
    path = documented(main, "bench_x", "Toy benchmark", folder=tmp_path)
    assert seen == [["bench_x.py", "--quick"]]  # --docs removed before main parses
    assert "ratio" in capsys.readouterr().out   # still printed
    frag = json.loads(path.read_text())
    assert frag["text"].splitlines()[1] == "passive    1.0 us  9.0 us  9.0x"
    assert frag["note"] == "``python benches/bench_x.py --quick``" and frag["date"]
    assert frag["load"].startswith("1-min load average ") and " after" in frag["load"]
    rst = benchmarks_page._rst(frag, path.name)
    assert rst[:2] == ["Toy benchmark", "-------------"]
    assert ".. code-block:: none" in rst and "   passive    1.0 us  9.0 us  9.0x" in rst
    assert not any("list-table" in ln for ln in rst)  # no empty table
    assert any(frag["load"] in ln for ln in rst)  # the page says how loaded the machine was


def test_without_the_flag_nothing_is_written(tmp_path, monkeypatch):
    monkeypatch.setattr(sys, "argv", ["bench_x.py"])
    assert documented(lambda: print("x"), "bench_x", "T", folder=tmp_path) is None
    assert not list(tmp_path.iterdir())


def test_table_fragments_still_render(tmp_path):
    p = benchmarks_page.write_fragment("t", "Table", [{"case": "a", "ratio": "2x"}],
                                       columns=["case", "ratio"], folder=tmp_path)
    rst = benchmarks_page._rst(json.loads(p.read_text()), p.name)
    assert ".. list-table::" in rst and not any("code-block" in ln for ln in rst)


def test_every_listed_script_takes_the_docs_flag():
    page = (ROOT / "docs" / "manual" / "benchmarks.md").read_text()
    listed = sorted(set(re.findall(r"`benches/(bench_\w+)\.py`", page)))
    assert listed == sorted(p.stem for p in (ROOT / "benches").glob("bench_*.py"))
    for name in listed:
        src = (ROOT / "benches" / f"{name}.py").read_text()
        assert "documented(" in src or '"--docs"' in src, f"{name} has no --docs"


def test_committed_fragments_say_machine_date_and_command():
    for f in sorted((ROOT / "docs" / "benchmarks").glob("*.json")):
        frag = json.loads(f.read_text())
        assert frag["title"] and frag["date"] and frag["machine"], f.name
        assert frag.get("text", "").strip() or frag["rows"], f.name
