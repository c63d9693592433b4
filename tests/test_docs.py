"""The documentation site (`make docs` -> build/docs/html/), opened in a real (headless) browser.

Every HTML page is served over a local http.server (127.0.0.1, a free port) and opened in Debian's
chromium through playwright (``executable_path=/usr/bin/chromium``; playwright's own browser download
is not used): no console errors, every <img> loads (lazy ones are made eager first), and the site's
search finds "critical length". Without a browser: every internal link (href and src, with its
#anchor) of every HTML file resolves, and the API reference documents every public function and
class of every drillcore module.

Skips with the reason when build/docs/html is missing, chromium or playwright is not installed;
with DRILLCORE_REQUIRE_RESULTS set those are failures.
"""

from __future__ import annotations

import functools
import html.parser
import http.server
import os
import sys
import threading
import urllib.parse
from pathlib import Path

import pytest
from conftest import CHROMIUM, CHROMIUM_FLAGS

ROOT = Path(__file__).resolve().parent.parent
HTML = ROOT / "build" / "docs" / "html"
REQUIRE = bool(os.environ.get("DRILLCORE_REQUIRE_RESULTS"))
sys.path.insert(0, str(ROOT / "tools"))
import docs as docs_tool  # noqa: E402

sys.path.pop(0)


def need(ok: bool, msg: str):
    if not ok:
        if REQUIRE:
            pytest.fail(msg)
        pytest.skip(msg)


def pages() -> list[Path]:
    need((HTML / "index.html").is_file(), f"{HTML.relative_to(ROOT)} is missing: `make docs` builds it")
    return sorted(p for p in HTML.rglob("*.html") if p.relative_to(HTML).parts[0] != "_static")


class _Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids, self.refs = set(), []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("id", "name") if tag in ("a",) else ("id",):
            if a.get(key):
                self.ids.add(a[key])
        for key in ("href", "src"):
            if a.get(key) and not (tag == "a" and key == "src"):
                self.refs.append((tag, a[key]))


@functools.lru_cache(maxsize=None)
def _parsed(path: Path) -> _Links:
    p = _Links()
    p.feed(path.read_text(encoding="utf-8"))
    return p


def test_every_internal_link_resolves():
    """Every relative href/src of every page names a file of the site, and its #anchor an id there."""
    bad = []
    for page in pages():
        for tag, ref in _parsed(page).refs:
            u = urllib.parse.urlsplit(ref)
            if u.scheme or u.netloc or ref.startswith(("mailto:", "javascript:", "data:")):
                continue
            path = urllib.parse.unquote(u.path)
            target = (page.parent / path).resolve() if path else page
            if target.is_dir():
                target = target / "index.html"
            if not target.is_file() or HTML.resolve() not in target.resolve().parents:
                bad.append(f"{page.relative_to(HTML)}: <{tag}> {ref} (no such file)")
            elif (
                u.fragment and target.suffix == ".html" and urllib.parse.unquote(u.fragment) not in _parsed(target).ids
            ):
                bad.append(f"{page.relative_to(HTML)}: <{tag}> {ref} (no such id)")
    assert not bad, f"{len(bad)} broken internal links:\n" + "\n".join(bad[:40])


def test_site_has_every_page():
    """Landing page, one page per chapter notebook, the report with its discrepancy log, gallery,
    architecture, API."""
    have = {p.relative_to(HTML).as_posix() for p in pages()}
    want = {
        "index.html",
        "reproduction.html",
        "gallery.html",
        "architecture.html",
        "api/index.html",
        "chapters/index.html",
        "search.html",
    }
    want |= {f"chapters/{stem}.html" for stem in docs_tool.chapter_notebooks(None)}
    assert not want - have, f"missing pages: {sorted(want - have)}"
    report = (HTML / "reproduction.html").read_text(encoding="utf-8")
    assert "Discrepancy log" in report and 'id="d-ch02-5"' in report
    assert "reproducible thesis figures written" in (HTML / "index.html").read_text(encoding="utf-8")


def test_api_documents_every_public_function_and_class():
    pages()
    missing = []
    for mod in docs_tool.public_modules():
        page = HTML / "api" / f"{mod}.html"
        ids = _parsed(page).ids if page.is_file() else set()
        if not page.is_file():
            missing.append(f"{mod} (no page)")
        funcs, classes = docs_tool.public_members(mod)
        missing += [f"{mod}.{n}" for n in funcs + classes if f"{mod}.{n}" not in ids]
    assert not missing, f"not in the API reference: {missing}"


# --- in the browser --------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def site():
    """(base URL, playwright browser) for build/docs/html served on 127.0.0.1."""
    pages()
    need(bool(CHROMIUM), "chromium is not installed (Debian: apt-get install chromium); the docs browser tests need it")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        need(False, "playwright is not installed (pip install -e '.[docs]'); the docs browser tests need it")

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(HTML)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_FLAGS)
            try:
                yield f"http://127.0.0.1:{server.server_address[1]}/", browser
            finally:
                browser.close()
    finally:
        server.shutdown()
        server.server_close()


LOAD_ALL_IMAGES = """async () => {
  const imgs = Array.from(document.images);
  imgs.forEach(i => { i.loading = "eager"; });
  await Promise.all(imgs.map(i => i.complete ? null : new Promise(r => { i.addEventListener("load", r);
                                                                       i.addEventListener("error", r); })));
  return imgs.filter(i => i.naturalWidth === 0).map(i => i.getAttribute("src"));
}"""


@pytest.mark.browser
def test_every_page_loads_without_errors_and_its_images_load(site):
    base, browser = site
    ctx = browser.new_context()
    page = ctx.new_page()
    errors = []
    page.on(
        "console", lambda m: errors.append(f"{page.url}: console {m.type}: {m.text}") if m.type == "error" else None
    )
    page.on("pageerror", lambda e: errors.append(f"{page.url}: {e}"))
    # (a request still in flight when the test moves on to the next page ends as net::ERR_ABORTED)
    page.on(
        "requestfailed",
        lambda r: (
            None
            if "ERR_ABORTED" in (r.failure or "")
            else errors.append(f"{page.url}: request failed {r.url} {r.failure}")
        ),
    )
    page.on("response", lambda r: errors.append(f"{page.url}: HTTP {r.status} {r.url}") if r.status >= 400 else None)
    broken = []
    for path in pages():
        rel = path.relative_to(HTML).as_posix()
        page.goto(base + rel, wait_until="load")
        broken += [f"{rel}: {src}" for src in page.evaluate(LOAD_ALL_IMAGES)]
    ctx.close()
    assert not errors, "\n".join(errors[:30])
    assert not broken, f"{len(broken)} images did not load:\n" + "\n".join(broken[:30])


@pytest.mark.browser
def test_search_finds_critical_length(site):
    base, browser = site
    page = browser.new_page()
    page.goto(base + "search.html?q=critical+length", wait_until="load")
    page.wait_for_selector("#search-results ul.search li", timeout=30000)
    hits = page.eval_on_selector_all("#search-results ul.search li a", "els => els.map(e => e.getAttribute('href'))")
    page.close()
    assert hits, "the search for 'critical length' found nothing"
    assert any("ch02_static_bending" in h or "reproduction" in h for h in hits), hits


@pytest.mark.browser
def test_gallery_page_of_the_site(site):
    """The gallery page of the site: its thumbnails load, and a figure's link opens its chapter section."""
    base, browser = site
    page = browser.new_page()
    page.goto(base + "gallery.html", wait_until="load")
    page.wait_for_selector("#dc-gallery[data-ready='1']")
    assert page.evaluate(LOAD_ALL_IMAGES) == []
    page.fill("#dc-q", "4.85.3")
    shown = page.eval_on_selector_all("#dc-gallery figure[data-number]:not([hidden])", "fs => fs.map(f => f.id)")
    assert shown == ["fig-4.85.3"]
    href = page.get_attribute("#fig-4\\.85\\.3 a.section", "href")
    page.close()
    assert href and href.startswith("chapters/ch04_orbit.html#"), href
