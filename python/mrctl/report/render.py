"""Render the report's blocks as markdown and as a standalone HTML page."""

from __future__ import annotations

import html
import re
from collections.abc import Sequence

from .registry import Block, Image, Missing, Table, Text

__all__ = ["markdown", "to_html"]


def _md_block(b: Block) -> str:
    if isinstance(b, Text):
        return b.text
    if isinstance(b, Table):
        def cell(c: str) -> str:
            return c.replace("|", "\\|")  # a pipe inside a cell (|U_d|) is not a column

        head = "| " + " | ".join(map(cell, b.header)) + " |\n|" + "---|" * len(b.header)
        body = "\n".join("| " + " | ".join(map(cell, r)) + " |" for r in b.rows)
        return head + "\n" + body + (f"\n\n*{b.caption}*" if b.caption else "")
    if isinstance(b, Image):
        return f"![{b.caption}]({b.path})"
    if isinstance(b, Missing):
        return f"> **Not computed: {b.what}.** {b.why[0].upper()}{b.why[1:]}."
    raise TypeError(type(b))


Sections = Sequence[tuple[str, str, Sequence[Block]]]


def _anchor(sec_id: str) -> str:
    return "sec-" + re.sub(r"[^A-Za-z0-9_-]", "-", sec_id)


def markdown(title: str, preamble: Sequence[Block], sections: Sections,
             appendix: Sections = ()) -> str:
    """``# title``, a table of contents, the preamble, then ``## <title>`` and each
    section's blocks, then the appendix sections (e.g. the list of runs)."""
    toc = "\n".join(f"- [{t}](#{_anchor(i)})" for i, t, _ in [*sections, *appendix])
    parts = [f"# {title}", "**Contents**\n\n" + toc, *(_md_block(b) for b in preamble)]
    for sec_id, sec_title, blocks in [*sections, *appendix]:
        parts.append(f'<a id="{_anchor(sec_id)}"></a>\n\n## {sec_title}')
        parts += [_md_block(b) for b in blocks]
    return "\n\n".join(parts) + "\n"


def _inline(text: str) -> str:
    t = html.escape(text)
    t = re.sub(r"`([^`]+)`", r"<code>\1</code>", t)
    t = re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", t)
    return re.sub(r"\*([^*]+)\*", r"<em>\1</em>", t)


def _html_block(b: Block) -> str:
    if isinstance(b, Text):
        return f"<p>{_inline(b.text)}</p>"
    if isinstance(b, Table):
        head = "".join(f"<th>{_inline(c)}</th>" for c in b.header)
        body = "".join("<tr>" + "".join(f"<td>{_inline(c)}</td>" for c in r) + "</tr>"
                       for r in b.rows)
        cap = f"<caption>{_inline(b.caption)}</caption>" if b.caption else ""
        return f"<table>{cap}<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"
    if isinstance(b, Image):
        return (f'<figure><img src="{html.escape(b.path)}" alt="{html.escape(b.caption)}">'
                f"<figcaption>{_inline(b.caption)}</figcaption></figure>")
    if isinstance(b, Missing):
        return (f'<blockquote class="missing"><strong>Not computed: {_inline(b.what)}.'
                f"</strong> {_inline(b.why)}.</blockquote>")
    raise TypeError(type(b))


_STYLE = ("body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em}"
          "table{border-collapse:collapse;margin:1em 0;font-size:90%}"
          "td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}"
          "th{background:#eee}img{max-width:100%}"
          "blockquote.missing{border-left:4px solid #c60;margin:1em 0;padding:.3em 1em;"
          "background:#fff6ee}"
          "nav.toc{border:1px solid #ccc;background:#fafafa;padding:.5em 1em;margin:1em 0}"
          "nav.toc ol{margin:.3em 0}")


def to_html(title: str, preamble: Sequence[Block], sections: Sections,
            appendix: Sections = ()) -> str:
    """The same content as `markdown`, as one HTML page (figures linked, not inlined),
    with a table of contents linking every section."""
    toc = "".join(f'<li><a href="#{html.escape(_anchor(i))}">{_inline(t)}</a></li>'
                  for i, t, _ in [*sections, *appendix])
    parts = [f"<h1>{_inline(title)}</h1>",
             f'<nav class="toc"><strong>Contents</strong><ol>{toc}</ol></nav>',
             *(_html_block(b) for b in preamble)]
    for sec_id, sec_title, blocks in [*sections, *appendix]:
        parts.append(f'<h2 id="{html.escape(_anchor(sec_id))}">{_inline(sec_title)}</h2>')
        parts += [_html_block(b) for b in blocks]
    return ("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\">"
            f"<title>{html.escape(title)}</title><style>{_STYLE}</style></head><body>\n"
            + "\n".join(parts) + "\n</body></html>\n")
