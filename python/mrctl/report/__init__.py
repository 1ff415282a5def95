"""The reproduction report (``mrctl reproduce --out DIR``): every table of the seed
(3.1, 5.2, 6.1, 6.2, 7.1, 7.2, 7.3) and the peak-response figures (5.3-5.4, the
base-isolated building) computed by mrctl beside the seed's own values, with time
histories, hysteresis loops, peaks per floor, PSDs (7.5, 7.6), Nichols charts with QFT
bounds (6.4-6.6, 6.15-6.17) and suspension responses (5.12-5.14) as PNG, written to
``DIR/report.md``, ``report.html`` and ``report.json``.

Every row is labelled *as the seed*, *reconstruction* or *not reproducible* (and the
baselines *not in the seed*; `readings`). Real data that is not bundled (the utfsm
damper tests, the classic El Centro and Taft files) is read from a data folder:
``--data DIR`` or the ``MRCTL_DATA`` variable.

Sections live in a registry (`register`, `sections`): a section is a function of a
`Context` returning blocks (`Text`, `Table`, `Image`, `Missing`); a part that needs
something not there yet (a controller that is not registered) is a `Missing` block
saying what and why, and is computed as soon as it is there.
"""

from __future__ import annotations

from . import (
    base_isolated,
    chapter7,
    figures,
    qft_nichols,
    readings,
    records_table,
    seed_values,
    six_story,
    studies,
    suspension,
    table_3_1,
)
from .registry import Context, Image, Missing, Section, Table, Text, register, sections
from .reproduce import DATA_ENV, ReportResult, reproduce

__all__ = ["reproduce", "ReportResult", "DATA_ENV", "register", "sections", "Section",
           "Context", "Text", "Table", "Image", "Missing", "figures", "seed_values",
           "readings", "studies", "six_story", "chapter7", "records_table", "base_isolated",
           "qft_nichols", "suspension", "table_3_1"]
