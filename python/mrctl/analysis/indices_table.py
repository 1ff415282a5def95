"""A table of the indices J1..J6 (Table 5.1) of several runs, as the seed's Tables
5.2, 6.2 and 7.3 print them: J3 in cm, J4 in m/s^2, J6 in N (the rows keep SI).

These are the seed's J1-J6, not the J1-J17 of the structural-control benchmark
problems (Ohtori et al. 2004), which `mrctl.analysis.benchmark_criteria` computes."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass

from ..closed_loop import SimulationResult
from ..exceptions import ParameterError

__all__ = ["indices_table", "IndicesTable", "INDICES", "NOTE"]

#: Printed under the tables: the names are the seed's, not the benchmark problems'.
NOTE = ("J1-J6 are the seed's indices (Table 5.1), not the J1-J17 of the benchmark "
        "problems (Ohtori et al. 2004; mrctl.analysis.benchmark_criteria).")

#: The indices of Table 5.1 with their units in the rows (SI).
INDICES = {"J1": "-", "J2": "-", "J3": "m", "J4": "m/s^2", "J5": "-", "J6": "N"}

# Display (header, factor from SI, format) as Table 5.2.
_DISPLAY = {"J1": ("J1", 1.0, "{:.2f}"), "J2": ("J2", 1.0, "{:.2f}"),
            "J3": ("J3 (cm)", 100.0, "{:.2f}"), "J4": ("J4 (m/s^2)", 1.0, "{:.2f}"),
            "J5": ("J5", 1.0, "{:.3f}"), "J6": ("J6 (N)", 1.0, "{:.2f}")}


@dataclass(frozen=True)
class IndicesTable:
    """Rows ``{"name": ..., "J1": ..., ..., "J6": ...}`` (SI; ``None`` where a run has
    no such index, e.g. J1, J2 without an uncontrolled run). Iterating gives the rows;
    ``str()`` gives the markdown table."""

    rows: list[dict[str, float | str | None]]

    def __iter__(self) -> Iterator[dict[str, float | str | None]]:
        return iter(self.rows)

    def __len__(self) -> int:
        return len(self.rows)

    def _cells(self) -> tuple[list[str], list[list[str]]]:
        head = ["controller"] + [_DISPLAY[j][0] for j in INDICES]
        body = []
        for r in self.rows:
            cells = [str(r["name"])]
            for j in INDICES:
                v = r[j]
                cells.append("-" if v is None else _DISPLAY[j][2].format(_DISPLAY[j][1] * float(v)))
            body.append(cells)
        return head, body

    def markdown(self) -> str:
        """A markdown table (J3 in cm, as the seed's tables); `NOTE` says whose names
        these are, for the text around it."""
        head, body = self._cells()
        lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        lines += ["| " + " | ".join(c) + " |" for c in body]
        return "\n".join(lines)

    def text(self) -> str:
        """A plain text table with aligned columns (J3 in cm), then `NOTE`."""
        head, body = self._cells()
        widths = [max(len(row[k]) for row in [head] + body) for k in range(len(head))]
        def fmt(row: list[str]) -> str:
            return "  ".join(c.ljust(w) if k == 0 else c.rjust(w)
                             for k, (c, w) in enumerate(zip(row, widths))).rstrip()

        return "\n".join([fmt(head)] + [fmt(r) for r in body] + [NOTE])

    def __str__(self) -> str:
        return self.markdown()


def indices_table(results: Mapping[str, SimulationResult]) -> IndicesTable:
    """The indices J1..J6 of named runs, one row per run in the mapping's order.

    Parameters
    ----------
    results : mapping of str to SimulationResult
        Runs keyed by the controller's (or case's) name.

    Returns
    -------
    IndicesTable
        ``.rows`` (SI), ``.markdown()``, ``.text()``.

    Examples
    --------
    >>> from mrctl import records, structures
    >>> from mrctl.closed_loop import simulate
    >>> from mrctl.dampers import presets
    >>> b, d = structures.presets.three_story(), [presets.rd1005()]
    >>> rec = records.bundled("el-centro").scaled(0.4)
    >>> runs = {c: simulate(b, d, c, rec, s_l=7.25, s_f=60.0)
    ...         for c in ("uncontrolled", "passive-off", "passive-on")}
    >>> print(indices_table(runs).text())
    controller      J1    J2  J3 (cm)  J4 (m/s^2)     J5  J6 (N)
    uncontrolled  1.00  1.00     5.03        3.24  0.000    0.00
    passive-off   0.88  0.61     3.89        2.51  0.007   32.60
    passive-on    0.56  0.53     0.61        2.20  0.110  414.10
    J1-J6 are the seed's indices (Table 5.1), not the J1-J17 of the benchmark problems
    (Ohtori et al. 2004; mrctl.analysis.benchmark_criteria).
    """
    if not isinstance(results, Mapping) or not results:
        raise ParameterError("argument `results` must be a non-empty mapping of name to "
                             "SimulationResult", argument="results")
    rows: list[dict[str, float | str | None]] = []
    for name, r in results.items():
        if not isinstance(r, SimulationResult):
            raise ParameterError(f"argument `results`[{name!r}] is not a SimulationResult",
                                 argument="results")
        row: dict[str, float | str | None] = {"name": str(name)}
        for j in INDICES:
            row[j] = float(r.indices[j]) if j in r.indices else None
        rows.append(row)
    return IndicesTable(rows)
