"""Count the examples of a fuzz run from its ``--hypothesis-show-statistics`` output.

    python -m pytest tests/fuzz -q --hypothesis-show-statistics > fuzz.log
    python tests/fuzz/count_examples.py fuzz.log

Prints the number of tests with statistics and, per hypothesis phase (generate,
shrink, ...), the examples run (passing + failing) and the invalid draws discarded.
"""

from __future__ import annotations

import re
import sys

_PHASE = re.compile(r"during (\w+) phase \([^)]*\):\n(?:.*\n)*?\s*- (\d+) passing, "
                    r"(\d+) failing, and (\d+) invalid")


def count(text: str) -> tuple[int, dict[str, list[int]]]:
    """``(tests, {phase: [passing, failing, invalid]})`` of a statistics report."""
    stats = text[text.find("Hypothesis Statistics"):]
    tests = len(re.findall(r"^tests/fuzz/\S+::\S+:$", stats, flags=re.M))
    phases: dict[str, list[int]] = {}
    for phase, p, f, i in _PHASE.findall(stats):
        a = phases.setdefault(phase, [0, 0, 0])
        a[0] += int(p)
        a[1] += int(f)
        a[2] += int(i)
    return tests, phases


if __name__ == "__main__":
    n, phases = count(open(sys.argv[1], encoding="utf-8").read())
    print(f"tests with statistics: {n}")
    for k, (p, f, i) in phases.items():
        print(f"  {k}: {p + f} examples ({p} passing, {f} failing), {i} invalid draws "
              "discarded")
