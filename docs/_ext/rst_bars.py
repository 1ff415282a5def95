"""``|x|`` in a docstring is an absolute value, not an rst substitution reference.

`escape` puts a backslash before the bars of such spans, outside literals; line blocks
(a line starting ``| ``) and grid tables (``+-``, ``+=``, or a line between bars) are
left alone. Used on the API docstrings (docs/conf.py) and on the gallery's example
docstrings (gallery_staging.py).
"""

from __future__ import annotations

import re

_ABS = re.compile(r"(?<![\\|`\w])\|([^\s|`](?:[^|`]*?[^\s|`])?)\|(?![|`\w])")
_LITERAL = re.compile(r"(``.*?``|`[^`]*`)")


def _structural(line: str) -> bool:
    st = line.strip()
    return (st.startswith(("| ", "+-", "+=")) or st == "|"
            or (st.startswith("|") and st.endswith("|") and st.count("|") > 2
                and " | " in st))


def escape(line: str, backslash: str = "\\") -> str:
    """``line`` with ``|x|`` written ``\\|x\\|`` (``backslash``: what to insert, e.g.
    two backslashes inside a non-raw Python string)."""
    if "|" not in line or _structural(line):
        return line
    parts = _LITERAL.split(line)
    sub = backslash.replace("\\", "\\\\")
    return "".join(p if k % 2 else _ABS.sub(sub + r"|\1" + sub + "|", p)
                   for k, p in enumerate(parts))
