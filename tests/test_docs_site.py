"""The built documentation site (docs/_build/html, made by tests/run_all.sh before the
tests): its index page opened in a real headless Chromium (Debian's chromium and
chromium-driver, through selenium; nothing downloaded), the gallery's figures loaded
(naturalWidth > 0), and the local links checked."""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SITE = ROOT / "docs" / "_build" / "html"
sys.path.insert(0, str(ROOT / "docs" / "_ext"))

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
DRIVER = shutil.which("chromedriver")

needs_site = pytest.mark.skipif(not (SITE / "index.html").is_file(),
                                reason="the docs site is not built (tests/run_all.sh "
                                       "builds it: python -m sphinx -W -b html docs "
                                       "docs/_build/html)")


@pytest.fixture(scope="module")
def browser():
    if not (CHROMIUM and DRIVER):
        pytest.skip("Debian's chromium and chromium-driver are not installed "
                    "(tests/run_all.sh installs them)")
    webdriver = pytest.importorskip("selenium.webdriver")
    from selenium.webdriver.chrome.service import Service

    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu",
                "--disable-dev-shm-usage", "--allow-file-access-from-files",
                "--window-size=1280,1000"):
        opts.add_argument(arg)
    drv = webdriver.Chrome(service=Service(executable_path=DRIVER), options=opts)
    drv.set_page_load_timeout(120)
    yield drv
    drv.quit()


def _images(drv) -> list[dict]:
    return drv.execute_script(
        "return Array.from(document.images).map(i => ({src: i.getAttribute('src'), "
        "complete: i.complete, w: i.naturalWidth, h: i.naturalHeight}));")


@needs_site
def test_index_opens_and_the_gallery_figures_load(browser):
    browser.get((SITE / "index.html").as_uri())
    assert "mrctl" in browser.title
    links = browser.execute_script(
        "return Array.from(document.querySelectorAll('a')).map(a => a.href);")
    gallery = [u for u in links if u.endswith("auto_examples/index.html")]
    assert gallery, "the index page links to the gallery"
    browser.get(gallery[0])
    thumbs = _images(browser)
    examples = browser.execute_script(
        "return Array.from(document.querySelectorAll('.sphx-glr-thumbcontainer a'))"
        ".map(a => a.href);")
    staged = sorted(p.stem for p in (ROOT / ".gallery_src").glob("*.py"))
    assert len(set(examples)) == len(staged) > 0
    assert thumbs and all(i["complete"] and i["w"] > 0 for i in thumbs), thumbs
    figures = 0
    for url in sorted(set(examples)):
        browser.get(url)
        imgs = [i for i in _images(browser) if "sphx_glr_" in (i["src"] or "")]
        bad = [i for i in imgs if not (i["complete"] and i["w"] > 0 and i["h"] > 0)]
        assert not bad, (url, bad)
        figures += len(imgs)
        page = browser.page_source
        assert "sphx-glr-script-out" in page or imgs, f"{url} shows no output"
    assert figures >= 4  # the examples that draw: at least rd1005, suspension, QFT, MC


@needs_site
def test_local_links_and_anchors_resolve():
    from check_links import check

    assert check(SITE) == []


def test_link_checker_finds_broken_links(tmp_path):
    from check_links import check

    (tmp_path / "a.html").write_text('<p id="x"></p><a href="b.html#y">b</a>'
                                     '<a href="#x">x</a><a href="https://example.org/">e</a>'
                                     '<img src="missing.png">')
    (tmp_path / "b.html").write_text('<h1 id="z">b</h1><a href="a.html#x">a</a>')
    broken = check(tmp_path)
    assert broken == ["a.html: a b.html#y: no anchor #y",
                      "a.html: img missing.png: no such file"]
