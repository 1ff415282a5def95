"""Check every local link and anchor of the built site (no network).

    python docs/_ext/check_links.py docs/_build/html

For each HTML page: every ``href`` and ``src`` that is not an external URL
(``http:``, ``https:``, ``mailto:``, ``data:``, protocol-relative) must name an existing
file of the site, and every ``#fragment`` an ``id`` (or ``name``) of the target page.
Prints the broken ones and exits 1 if there are any.
"""

from __future__ import annotations

import sys
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

EXTERNAL = ("http:", "https:", "mailto:", "data:", "javascript:", "ftp:", "tel:")


class _Page(HTMLParser):
    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.ids: set[str] = set()
        self.links: list[tuple[str, str]] = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("id", "name"):
            if a.get(key):
                self.ids.add(a[key])
        for key in ("href", "src"):
            if a.get(key) is not None:
                self.links.append((tag, a[key]))


def _parse(path: Path) -> _Page:
    p = _Page()
    p.feed(path.read_text(encoding="utf-8", errors="replace"))
    return p


def _pages(site: Path) -> list[Path]:
    """The site's pages (the theme's templates copied into ``_static`` are not pages)."""
    return [p for p in site.rglob("*.html")
            if p.relative_to(site).parts[0] not in ("_static", "_sources")]


def check(site: Path) -> list[str]:
    """The broken local links of the site under ``site``."""
    site = site.resolve()
    pages = {p.resolve(): _parse(p) for p in _pages(site)}
    broken: list[str] = []
    for path, page in pages.items():
        for tag, link in page.links:
            if not link or link.startswith(EXTERNAL) or link.startswith("//"):
                continue
            parts = urlsplit(link)
            if parts.scheme:
                continue
            target = path if not parts.path else (path.parent / unquote(parts.path)).resolve()
            if target.is_dir():
                target = target / "index.html"
            where = f"{path.relative_to(site)}: {tag} {link}"
            if not target.exists():
                broken.append(f"{where}: no such file")
                continue
            if parts.fragment and target.suffix == ".html":
                ids = pages[target].ids if target in pages else _parse(target).ids
                if unquote(parts.fragment) not in ids:
                    broken.append(f"{where}: no anchor #{parts.fragment}")
    return broken


def main(argv: list[str]) -> int:
    site = Path(argv[1] if len(argv) > 1 else "docs/_build/html")
    if not (site / "index.html").is_file():
        print(f"{site}: no built site (index.html missing)")
        return 1
    broken = check(site)
    for b in broken:
        print(b)
    pages = _pages(site)
    n = sum(len(_parse(p).links) for p in pages)
    print(f"{len(broken)} broken local links of {n} links in {len(pages)} pages")
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
