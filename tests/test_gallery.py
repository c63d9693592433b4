"""figures/index.html: every catalogued figure, its thumbnails loading, filters and search, in a real (headless) browser.

The browser tests drive Debian's chromium (`apt-get install chromium`) with playwright
(``executable_path``; playwright's own browser download is not used); where either is missing they
skip and say so (fail with DRILLCORE_REQUIRE_RESULTS). The thumbnails load lazily, so a test first
makes every <img> eager and waits for it; the page marks a failed image on its error event
(``data-images-broken`` on the gallery's element, and a banner).
"""

import html.parser
import os
import sys
from pathlib import Path

import pytest
from conftest import CHROMIUM
from conftest import CHROMIUM_FLAGS as _FLAGS

from drillcore.repro import catalogue, report

CHROMIUM_FLAGS = ["--headless", *_FLAGS]

ROOT = Path(__file__).resolve().parent.parent
REQUIRE = bool(os.environ.get("DRILLCORE_REQUIRE_RESULTS"))
sys.path.insert(0, str(ROOT / "tools"))
import gallery  # noqa: E402

sys.path.pop(0)


class _Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.figures, self.imgs, self.body = [], [], {}

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "figure":
            self.figures.append(a.get("id", ""))
        elif tag == "img":
            self.imgs.append(a)
        elif tag == "body":
            self.body = a


def parse(text):
    p = _Page()
    p.feed(text)
    return p


@pytest.fixture(scope="module")
def browser():
    """Debian's chromium driven by playwright (its own browser download is not used)."""
    if not CHROMIUM:
        msg = "chromium is not installed (Debian: apt-get install chromium); the gallery browser checks need it"
        pytest.fail(msg) if REQUIRE else pytest.skip(msg)
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        msg = "playwright is not installed (pip install -e '.[docs]'); the gallery browser checks need it"
        pytest.fail(msg) if REQUIRE else pytest.skip(msg)
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=[f for f in CHROMIUM_FLAGS if f != "--headless"])
        try:
            yield b
        finally:
            b.close()


#: make every (lazy) image load and wait for it; returns the srcs that did not load
LOAD_ALL_IMAGES = """async () => {
  const imgs = Array.from(document.querySelectorAll("#dc-gallery figure img"));
  imgs.forEach(i => { i.loading = "eager"; });
  await Promise.all(imgs.map(i => i.complete ? null : new Promise(r => { i.addEventListener("load", r);
                                                                       i.addEventListener("error", r); })));
  return imgs.filter(i => i.naturalWidth === 0).map(i => i.getAttribute("src"));
}"""
SHOWN = "#dc-gallery figure[data-number]:not([hidden])"


def open_page(browser, page: Path):
    tab = browser.new_page()
    errors = []
    tab.on("pageerror", lambda e: errors.append(str(e)))
    tab.goto(page.resolve().as_uri(), wait_until="load")
    tab.wait_for_selector("#dc-gallery[data-ready='1']")
    return tab, errors


def shown(tab) -> list[str]:
    return tab.eval_on_selector_all(SHOWN, "fs => fs.map(f => f.getAttribute('data-number'))")


def _write_png(path: Path):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(2, 1.5))
    ax.plot([0, 1], [0, 1])
    fig.savefig(path, dpi=50)
    plt.close(fig)


def test_page_lists_every_catalogued_figure(tmp_path, monkeypatch):
    """Every catalogue entry has its <figure>; thumbnails (lazy) only where a file exists, each opening the
    full image; external reasons shown; each figure links to its section of the chapter page."""
    monkeypatch.setenv("DRILLCORE_FIGURES", str(tmp_path))
    _write_png(tmp_path / "figure_2.18.png")
    page, n_img = gallery.render()
    p = parse(page)
    entries = catalogue.entries()
    assert p.figures == [f"fig-{e.number}" for e in sorted(entries, key=lambda e: e.chapter)]
    assert n_img == 1 and [i["src"] for i in p.imgs] == ["thumbs/figure_2.18.png"]
    assert all(i.get("loading") == "lazy" for i in p.imgs)
    assert '<a class="full" href="figure_2.18.png"' in page
    for e in entries:
        if e.kind == "external":
            assert gallery.esc(e.reason) in page
        if e.notes:
            assert gallery.esc(e.notes) in page
    assert "file://" not in page and str(ROOT) not in page
    assert "../build/docs/html/chapters/ch02_static_bending.html#figures-2-182-24-" in page
    assert ".ipynb" not in page


def test_thumbnails_are_small_and_deterministic(tmp_path, monkeypatch):
    monkeypatch.setenv("DRILLCORE_FIGURES", str(tmp_path))
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 6))
    ax.plot(range(10))
    fig.savefig(tmp_path / "figure_2.18.png", dpi=120)
    plt.close(fig)
    (tmp_path / "thumbs").mkdir()
    (tmp_path / "thumbs" / "figure_9.99.png").write_bytes(b"stale")
    assert gallery.write_thumbnails(tmp_path) == 1
    thumb = tmp_path / "thumbs" / "figure_2.18.png"
    first = thumb.read_bytes()
    assert gallery.png_size(thumb) == (gallery.THUMB_WIDTH, 270)
    assert len(first) < (tmp_path / "figure_2.18.png").stat().st_size / 2
    assert not (tmp_path / "thumbs" / "figure_9.99.png").exists(), "orphan thumbnails are removed"
    assert gallery.write_thumbnails(tmp_path) == 0, "an up-to-date thumbnail is not redrawn"
    gallery.make_thumbnail(tmp_path / "figure_2.18.png", tmp_path / "again.png")
    assert (tmp_path / "again.png").read_bytes() == first


def test_every_figure_has_its_section():
    """The chapter headings the figures link to: the heading naming the figure, else the range covering it."""
    where = gallery.figure_sections()
    for e in catalogue.entries():
        if e.notebook and (ROOT / "notebooks" / f"{e.notebook}.ipynb").is_file():
            assert where[e.number]["page"] == f"chapters/{e.notebook}.html"
    assert where["4.85.3"]["title"].startswith("Figures 4.62–4.96")
    assert where["2.1"]["title"].startswith("Figure 2.1 ")
    assert where["6.5"]["title"].startswith("Figures 6.4, 6.5")
    assert where["B8.3"]["title"].startswith("Figure B8.3 ")
    assert gallery.heading_anchor("Figures 4.62–4.96 — effect (F = 1 N, λ = 1)") == "figures-4-624-96-effect-f-1-n-1"
    assert gallery.figure_refs("Section 2.2 — moment of inertia (eqs 2.1–2.8)") == []


def _gallery_in(tmp_path, monkeypatch, numbers) -> Path:
    figs = tmp_path / "figures"
    figs.mkdir()
    monkeypatch.setenv("DRILLCORE_FIGURES", str(figs))
    for n in numbers:
        _write_png(figs / f"figure_{n}.png")
    gallery.write_thumbnails(figs)
    page, _ = gallery.render()
    (figs / "index.html").write_text(page, encoding="utf-8")
    return figs


@pytest.mark.browser
def test_browser_flags_a_broken_image(tmp_path, monkeypatch, browser):
    """The check can fail: a truncated thumbnail is reported as broken by the page in a real browser."""
    figs = _gallery_in(tmp_path, monkeypatch, ["1.2", "2.1"])
    good = (figs / "thumbs" / "figure_2.1.png").read_bytes()
    (figs / "thumbs" / "figure_2.1.png").write_bytes(good[:40])  # header intact, image data cut off
    tab, errors = open_page(browser, figs / "index.html")
    assert tab.evaluate(LOAD_ALL_IMAGES) == ["thumbs/figure_2.1.png"]
    root = tab.locator("#dc-gallery")
    assert root.get_attribute("data-images-total") == "2"
    assert root.get_attribute("data-images-broken") == "thumbs/figure_2.1.png"
    assert tab.locator("#dc-banner").is_visible()
    assert not errors


@pytest.mark.browser
def test_browser_filters_and_search(tmp_path, monkeypatch, browser):
    """Thumbnails load; the chapter filter hides every other chapter; the kind filter; search by number and
    by caption words; the full image on click."""
    figs = _gallery_in(tmp_path, monkeypatch, ["2.18", "2.19", "4.85.3", "B8.1"])
    entries = catalogue.entries(figs)
    tab, errors = open_page(browser, figs / "index.html")
    assert tab.evaluate(LOAD_ALL_IMAGES) == []
    assert len(shown(tab)) == len(entries)
    tab.select_option("#dc-chapter", "2")
    assert sorted(shown(tab)) == sorted(e.number for e in entries if e.chapter == 2)
    assert tab.locator("section#ch4").is_hidden() and tab.locator("section#ch2").is_visible()
    tab.select_option("#dc-chapter", "")
    for k in tab.locator("input.dc-kind").all():
        if k.get_attribute("value") != "external":
            k.uncheck()
    assert sorted(shown(tab)) == sorted(e.number for e in entries if e.kind == "external")
    for k in tab.locator("input.dc-kind").all():
        k.check()
    for query in ("4.85.3", "fig 4.85.3", "Figure 4.85.3"):
        tab.fill("#dc-q", query)
        assert shown(tab) == ["4.85.3"], query
    tab.fill("#dc-q", "4.85")
    assert sorted(shown(tab)) == sorted(e.number for e in entries if e.number == "4.85" or e.number.startswith("4.85."))
    tab.fill("#dc-q", "torque twist")
    words = shown(tab)
    assert words and all(
        "torque" in e.caption.lower() + e.notes.lower()
        and "twist" in (e.caption + e.notes + e.reason + e.instead).lower()
        for e in entries
        if e.number in words
    )
    tab.fill("#dc-q", "no-such-figure-word")
    assert shown(tab) == [] and tab.locator("#dc-none").is_visible()
    tab.fill("#dc-q", "4.85.3")
    href = tab.get_attribute("#fig-4\\.85\\.3 a.section", "href")
    assert href.startswith("../build/docs/html/chapters/ch04_orbit.html#figures-4-624-96-"), href
    tab.click("#fig-4\\.85\\.3 a.full")
    tab.wait_for_load_state()
    assert tab.url.endswith("/figure_4.85.3.png")
    assert not errors


@pytest.mark.browser
def test_gallery_shows_every_figure_written(browser):
    """After `make figures`: figures/index.html loads in chromium and every thumbnail in it loads."""
    page = report.figures_dir() / "index.html"
    if not page.is_file():
        msg = f"{page} is missing: `make figures` runs tools/gallery.py to write it"
        if REQUIRE:
            pytest.fail(msg)
        pytest.skip(msg)
    written = [e for e in catalogue.entries() if catalogue.written(e)]
    p = parse(page.read_text(encoding="utf-8"))
    if sorted(i["src"] for i in p.imgs) != sorted(f"{gallery.THUMBS}/{e.file}" for e in written):
        msg = "figures/index.html does not show the figures now in figures/: run tools/gallery.py"
        if REQUIRE:
            pytest.fail(msg)
        pytest.skip(msg)
    tab, errors = open_page(browser, page)
    assert tab.evaluate(LOAD_ALL_IMAGES) == [], "thumbnails that did not load"
    assert tab.locator("#dc-gallery").get_attribute("data-images-total") == str(len(written))
    assert not errors
