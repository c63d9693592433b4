"""Write figures/index.html (and its thumbnails): every catalogued figure, a page that opens from disk.

    python tools/gallery.py

Per figure: the thesis number and caption, a small thumbnail (``figures/thumbs/``, made here with
Pillow, deterministically; it loads lazily) that opens the full image on click, the parameters it is
drawn at (figures.tsv notes), and a link to its section on the rendered chapter page of the
documentation site (``make docs``: ``build/docs/html/chapters/<notebook>.html#<heading>``); for an
external figure the reason it cannot be reproduced and what we show instead. A small inline script
filters by chapter and by kind and searches the figure numbers and caption words (``?q=4.85.3``,
``?chapter=4``, ``?kind=computed`` in the address work too), and marks any image that fails to load
(a banner, and ``data-images-broken`` on the gallery's element, which the browser tests read).

The same markup is the gallery page of the documentation site (:func:`render` with
``target="docs"``, used by tools/docs.py). The page is deterministic: no timestamps, no absolute
paths; images are referenced relative to the page, so the folder can be opened or copied as it is.
"""

from __future__ import annotations

import html
import json
import re
import struct
import sys
import unicodedata
from pathlib import Path

from drillcore.repro import catalogue, runs
from drillcore.repro.report import figures_dir, project_root, results_dir

KIND_LABEL = {
    "computed": "computed",
    "schematic": "schematic, redrawn from the model",
    "reconstructed": "reconstructed from reported values",
    "external": "external (not reproducible)",
    "beyond": "beyond the thesis",
}
KIND_SHORT = {
    "computed": "computed",
    "schematic": "schematic",
    "reconstructed": "reconstructed",
    "external": "external",
    "beyond": "beyond the thesis",
}

THUMBS = "thumbs"  #: thumbnail folder, inside the figures folder
THUMB_WIDTH = 360  #: thumbnail width in pixels (height keeps the aspect ratio)
THUMB_COLOURS = 128  #: palette size of a thumbnail (plots have few colours; keeps them ~10-30 kB)
DOCS_FROM_FIGURES = "../build/docs/html/"  #: the docs site, seen from figures/index.html

CSS = """
.dcg { font: 14px/1.45 system-ui, -apple-system, "Segoe UI", sans-serif; color: #1d232a; }
.dcg h2 { font-size: 18px; margin: 28px 0 4px; padding-top: 8px; border-top: 2px solid #c9d2dc; }
.dcg h3 { font-size: 13.5px; margin: 0 0 6px; line-height: 1.35; }
.dcg table.counts { border-collapse: collapse; margin: 10px 0; font-size: 13px; }
.dcg table.counts th, .dcg table.counts td { border: 1px solid #d6dbe1; padding: 3px 8px; text-align: right; }
.dcg table.counts th:first-child, .dcg table.counts td:first-child, .dcg table.counts td.nb { text-align: left; }
.dcg .controls { position: sticky; top: var(--pst-header-height, 0px); z-index: 5; background: #fafbfc; padding: 8px 0; margin: 8px 0;
                 border-bottom: 1px solid #d6dbe1; display: flex; flex-wrap: wrap; gap: 8px 16px; align-items: center; }
.dcg .controls input[type=search] { min-width: 260px; padding: 4px 8px; font: inherit; }
.dcg .controls select { padding: 3px 6px; font: inherit; }
.dcg .controls label { white-space: nowrap; font-size: 13px; }
.dcg .count { font-size: 13px; color: #46525e; }
.dcg .grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(300px, 1fr)); gap: 14px; margin-top: 10px; }
.dcg figure { margin: 0; padding: 10px; background: #fff; border: 1px solid #dde2e8; border-radius: 6px; }
.dcg figure[hidden], .dcg section[hidden] { display: none; }
.dcg figure img { width: 100%; height: auto; display: block; border: 1px solid #eef1f4; background: #fff; }
.dcg figure.broken img { outline: 3px solid #c0392b; min-height: 60px; }
.dcg .kind { display: inline-block; font-size: 11px; padding: 0 7px; border-radius: 9px; background: #e8eef5;
             color: #33475b; margin-left: 6px; vertical-align: 1px; font-weight: normal; }
.dcg .kind.external { background: #f6eadb; color: #7a4b12; }
.dcg .kind.beyond { background: #e3f1e6; color: #1f6b35; }
.dcg .meta { font-size: 12.5px; color: #46525e; margin: 6px 0 0; }
.dcg .meta b { color: #1d232a; }
.dcg .placeholder { padding: 28px 12px; text-align: center; background: #f3f5f7; color: #7b8792; border: 1px dashed #c3cbd3; }
.dcg .placeholder.missing { background: #fdf0ee; color: #9b2c1f; border-color: #e3a69c; }
.dcg .params { font-size: 12px; color: #46525e; }
.dcg .params code, .dcg .meta code { background: #eef1f4; padding: 0 4px; border-radius: 3px; }
.dcg .banner { display: none; padding: 8px 12px; margin: 10px 0; background: #fdecea; color: #8a1f11; border: 1px solid #f5c2bb; }
.dcg .none { display: none; padding: 18px 0; color: #7b8792; }
"""

PAGE_CSS = """
body { margin: 0 auto; max-width: 1180px; padding: 0 18px 60px; background: #fafbfc; }
header { padding: 18px 0 6px; }
h1 { font: 600 22px/1.3 system-ui, -apple-system, "Segoe UI", sans-serif; margin: 0 0 6px; }
"""

SCRIPT = r"""
(function () {
  var root = document.getElementById("dc-gallery");
  if (!root) return;
  var figs = Array.prototype.slice.call(root.querySelectorAll("figure[data-number]"));
  var sections = Array.prototype.slice.call(root.querySelectorAll("section[data-chapter]"));
  var q = document.getElementById("dc-q"), ch = document.getElementById("dc-chapter");
  var kinds = Array.prototype.slice.call(root.querySelectorAll("input.dc-kind"));
  var count = document.getElementById("dc-count"), none = document.getElementById("dc-none");
  var broken = [];
  function imageFailed(img) {
    var src = img.getAttribute("src");
    img.setAttribute("data-loaded", "0");
    img.closest("figure").classList.add("broken");
    if (broken.indexOf(src) < 0) broken.push(src);
    root.setAttribute("data-images-broken", broken.join(" "));
    var b = document.getElementById("dc-banner");
    b.textContent = broken.length + " image(s) failed to load: " + broken.join(", ");
    b.style.display = "block";
  }
  root.querySelectorAll("figure img").forEach(function (img) {
    if (img.complete && img.getAttribute("src") && img.naturalWidth === 0 && img.loading !== "lazy") imageFailed(img);
    img.addEventListener("error", function () { imageFailed(img); });
    img.addEventListener("load", function () { img.setAttribute("data-loaded", "1"); });
  });
  function terms() {
    return q.value.toLowerCase().replace(/\b(fig|figs|figure|figures)\b\.?/g, " ").split(/[\s,;]+/)
      .filter(function (t) { return t.length > 0; });
  }
  function matches(f, ts) {
    var num = f.getAttribute("data-number").toLowerCase(), text = f.getAttribute("data-text");
    return ts.every(function (t) {
      t = t.replace(/\.$/, "");
      if (/^b?\d+(\.\d+)*$/.test(t)) return num === t || num.indexOf(t + ".") === 0;
      return text.indexOf(t) >= 0;
    });
  }
  function apply() {
    var ts = terms(), c = ch.value, shown = 0, on = {};
    kinds.forEach(function (k) { on[k.value] = k.checked; });
    figs.forEach(function (f) {
      var ok = (!c || f.getAttribute("data-chapter") === c) && on[f.getAttribute("data-kind")] && matches(f, ts);
      f.hidden = !ok;
      if (ok) shown++;
    });
    sections.forEach(function (s) { s.hidden = !s.querySelector("figure[data-number]:not([hidden])"); });
    count.textContent = shown + " of " + figs.length + " figures shown";
    none.style.display = shown ? "none" : "block";
    root.setAttribute("data-shown", String(shown));
  }
  var params = new URLSearchParams(window.location.search);
  if (params.get("q")) q.value = params.get("q");
  if (params.get("chapter")) ch.value = params.get("chapter");
  if (params.get("kind")) {
    var want = params.get("kind").split(",");
    kinds.forEach(function (k) { k.checked = want.indexOf(k.value) >= 0; });
  }
  q.addEventListener("input", apply);
  ch.addEventListener("change", apply);
  kinds.forEach(function (k) { k.addEventListener("change", apply); });
  root.setAttribute("data-images-total", String(root.querySelectorAll("figure img").length));
  root.setAttribute("data-images-broken", "");
  apply();
  root.setAttribute("data-ready", "1");
})();
"""


def esc(text) -> str:
    return html.escape(str(text), quote=True)


# --- thumbnails -----------------------------------------------------------------------------------
def png_size(path) -> tuple[int, int]:
    """(width, height) from a PNG's IHDR chunk."""
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path} is not a PNG file")
    return struct.unpack(">II", head[16:24])


def thumb_size(size: tuple[int, int]) -> tuple[int, int]:
    """The thumbnail's (width, height) for an image of ``size``: THUMB_WIDTH wide at most, same aspect."""
    w, h = size
    if w <= THUMB_WIDTH:
        return w, h
    return THUMB_WIDTH, max(1, round(h * THUMB_WIDTH / w))


def make_thumbnail(src: Path, dst: Path) -> None:
    """Write a small palette PNG of ``src`` to ``dst``: the same input gives the same bytes (Lanczos
    resampling, an octree palette without dithering, no metadata; about 14 ms a figure, where a median-cut
    palette and PNG optimisation took 35 ms, for larger files)."""
    from PIL import Image

    with Image.open(src) as im:
        im = im.convert("RGB")
        small = im.resize(thumb_size(im.size), Image.Resampling.LANCZOS)
    small = small.quantize(colors=THUMB_COLOURS, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE)
    dst.parent.mkdir(parents=True, exist_ok=True)
    tmp = dst.with_name(dst.name + ".tmp")
    small.save(tmp, format="PNG")
    tmp.replace(dst)


def write_thumbnails(figdir: Path | None = None, thumbdir: Path | None = None) -> int:
    """Thumbnails of every figure in ``figdir`` (default the figures folder) into ``thumbdir``
    (default ``<figdir>/thumbs``); redraws only those older than their figure, removes orphans.
    Returns how many were (re)drawn."""
    figdir = Path(figdir or figures_dir())
    thumbdir = Path(thumbdir or figdir / THUMBS)
    known = catalogue.by_number(figdir)
    want = {e.file for e in known.values() if (figdir / e.file).is_file()}
    n = 0
    for name in sorted(want):
        src, dst = figdir / name, thumbdir / name
        if not dst.is_file() or dst.stat().st_mtime < src.stat().st_mtime:
            make_thumbnail(src, dst)
            n += 1
    if thumbdir.is_dir():
        for p in thumbdir.iterdir():
            if p.is_file() and p.name not in want:
                p.unlink()
    return n


# --- where each figure is on its chapter page ------------------------------------------------------
_NUM = r"B?\d+(?:\.\d+)+"
_REF = re.compile(rf"({_NUM})(?:\s*[–-]\s*({_NUM}))?")
_FIG_WORD = re.compile(r"\bfigures?\b", re.IGNORECASE)


def heading_anchor(text: str) -> str:
    """The id Sphinx (docutils ``make_id``) gives the section of a Markdown heading ``text``."""
    from docutils.nodes import make_id

    plain = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)  # [text](url) -> text
    plain = re.sub(r"[`*$]", "", plain)  # code, emphasis, math markers
    return make_id(unicodedata.normalize("NFKC", plain))


def _key(number: str) -> tuple:
    return (number.startswith("B"),) + tuple(int(x) for x in number.lstrip("B").split("."))


def figure_refs(title: str) -> list[tuple[str, str]]:
    """(first, last) figure numbers a heading is about: 'Figures 4.62–4.96 — ...' -> [('4.62', '4.96')],
    'Figures 6.4, 6.5 — ...' -> [('6.4', '6.4'), ('6.5', '6.5')]; only what follows 'Figure(s)' up
    to the heading's dash, so 'Section 2.2 — ...' is about no figure."""
    m = _FIG_WORD.search(title)
    if not m:
        return []
    span = re.split(r"\s[—:]\s|\s-\s", title[m.end() :], maxsplit=1)[0]
    return [(a, b or a) for a, b in _REF.findall(span)]


def notebook_sections(nb_path: Path) -> list[dict]:
    """The headings of a notebook in order: level, title, anchor, index of the cell, the source of the
    code cells up to the next heading (to find figures drawn under a heading that does not name them)."""
    nb = json.loads(Path(nb_path).read_text(encoding="utf-8"))
    out, used = [], set()
    for i, cell in enumerate(nb.get("cells", [])):
        src = "".join(cell.get("source", ""))
        if cell.get("cell_type") == "markdown":
            fence = False
            for line in src.splitlines():
                if line.lstrip().startswith(("```", "~~~")):
                    fence = not fence
                m = None if fence else re.match(r"^(#{1,6})\s+(.*?)\s*#*\s*$", line)
                if m:
                    anchor = heading_anchor(m.group(2))
                    out.append(
                        {
                            "level": len(m.group(1)),
                            "title": m.group(2),
                            "cell": i,
                            "anchor": anchor if anchor not in used else "",
                            "code": "",
                        }
                    )
                    used.add(anchor)
        elif cell.get("cell_type") == "code" and out:
            out[-1]["code"] += src + "\n"
    return out


def figure_sections(notebooks: Path | None = None) -> dict[str, dict]:
    """number -> {'page': 'chapters/<stem>.html', 'anchor': heading id or '', 'title': heading} for every
    catalogued figure whose notebook exists in ``notebooks`` (default <project>/notebooks): the heading
    that names it ('Figure 2.18 — ...'), else one whose range covers it ('Figures 4.62–4.96 — ...'),
    else the heading under which a code cell names it ("4.85.3" quoted), else the top of the page."""
    nbdir = Path(notebooks or project_root() / "notebooks")
    cache: dict[str, list[dict]] = {}
    out = {}
    for e in catalogue.entries():
        if not e.notebook or not (nbdir / f"{e.notebook}.ipynb").is_file():
            continue
        if e.notebook not in cache:
            cache[e.notebook] = notebook_sections(nbdir / f"{e.notebook}.ipynb")
        secs = [s for s in cache[e.notebook] if s["anchor"]]
        k = _key(e.number)
        exact = [s for s in secs if any(a == e.number == b for a, b in figure_refs(s["title"]))]
        ranged = [
            s for s in secs if any(_key(a)[0] == k[0] and _key(a) <= k <= _key(b) for a, b in figure_refs(s["title"]))
        ]
        quoted = re.compile(rf"""["']{re.escape(e.number)}["']""")
        coded = [s for s in secs if s["level"] > 1 and quoted.search(s["code"])]
        best = (exact or ranged or coded or [None])[0]
        out[e.number] = {
            "page": f"chapters/{e.notebook}.html",
            "anchor": best["anchor"] if best else "",
            "title": best["title"] if best else "",
        }
    return out


# --- the page -------------------------------------------------------------------------------------
def _parameters(stems) -> str:
    """The papermill parameters each notebook ran with (from its results record)."""
    out = []
    for stem in stems:
        path = results_dir() / f"{stem}.json"
        if not path.is_file():
            out.append(
                f'<p class="params"><code>{esc(stem)}</code>: no results record yet (the notebook has not run)</p>'
            )
            continue
        params = json.loads(path.read_text(encoding="utf-8")).get("parameters") or {}
        items = ", ".join(f"<code>{esc(k)} = {esc(v)}</code>" for k, v in sorted(params.items()))
        out.append(f'<p class="params">parameters of <code>{esc(stem)}</code>: {items or "none"}</p>')
    return "\n".join(out)


def _chapter_link(e: catalogue.Entry, where: dict | None, docs: str) -> str:
    if not where:
        return f"<b>Notebook:</b> <code>{esc(e.notebook)}</code>" if e.notebook else ""
    href = docs + where["page"] + (f"#{where['anchor']}" if where["anchor"] else "")
    title = where["title"] or f"chapter page {e.notebook}"
    return f'<b>Read it in:</b> <a class="section" href="{esc(href)}">{esc(e.notebook)} &middot; {esc(title)}</a>'


def _figure(e: catalogue.Entry, have: bool, figdir: Path, img: str, docs: str, where: dict | None) -> str:
    head = "Beyond the thesis" if e.kind == "beyond" else "Figure"
    kcls = "kind " + ("external" if e.kind == "external" else "beyond" if e.kind == "beyond" else "")
    text = " ".join([e.number, e.caption, e.kind, KIND_LABEL.get(e.kind, ""), e.notes, e.reason, e.instead]).lower()
    parts = [
        f'<figure id="fig-{esc(e.number)}" data-number="{esc(e.number)}" data-chapter="{e.chapter}" '
        f'data-kind="{esc(e.kind)}" data-text="{esc(text)}">',
        f'<h3>{head} {esc(e.number)} — {esc(e.caption)}<span class="{kcls.strip()}">'
        f"{esc(KIND_LABEL.get(e.kind, e.kind))}</span></h3>",
    ]
    if have:
        tw, th = thumb_size(png_size(figdir / e.file))
        alt = f"{head} {e.number}: {e.caption}" + (" (our counterpart)" if e.kind == "external" else "")
        parts.append(
            f'<a class="full" href="{esc(img + e.file)}" title="the full image">'
            f'<img src="{esc(img + THUMBS + "/" + e.file)}" loading="lazy" decoding="async" '
            f'width="{tw}" height="{th}" alt="{esc(alt)}"></a>'
        )
    elif e.kind == "external":
        parts.append('<div class="placeholder">not reproducible: see the reason below</div>')
    else:
        who = (
            f"notebook <code>{esc(e.notebook)}</code> has not written it"
            if e.notebook
            else "its chapter has no notebook yet"
        )
        parts.append(f'<div class="placeholder missing">missing: {who}</div>')
    meta = []
    if e.kind == "external":
        meta.append(f"<b>Why not reproduced:</b> {esc(e.reason)}")
        links = ", ".join(f'<a href="#fig-{esc(n)}">{"figure " if n[0].isdigit() else ""}{esc(n)}</a>' for n in e.shown)
        meta.append(f"<b>What we show instead:</b> {esc(e.instead)}" + (f" &rarr; {links}" if links else ""))
        if have:
            meta.append("<b>Image:</b> our counterpart, drawn from our model, not the thesis's figure.")
    if e.notes:
        meta.append(f"<b>Parameters:</b> {esc(e.notes)}")
    link = _chapter_link(e, where, docs)
    if link:
        meta.append(
            link
            + (f' &middot; <b>file:</b> <a href="{esc(img + e.file)}"><code>{esc(e.file)}</code></a>' if have else "")
        )
    parts.append("".join(f'<p class="meta">{m}</p>' for m in meta))
    parts.append("</figure>")
    return "\n".join(parts)


def render_fragment(
    target: str = "disk", notebooks: Path | None = None, figdir: Path | None = None, reproduction: str | None = None
) -> tuple[str, int]:
    """The gallery's markup (one <div id="dc-gallery">, its style and script) and the number of images.

    ``target="disk"``: for figures/index.html (images beside the page, chapter links into
    ../build/docs/html/); ``target="docs"``: for the docs site's gallery page (images under figures/,
    chapter pages beside it). ``reproduction`` is the link to the reproduction report."""
    if target not in ("disk", "docs"):
        raise ValueError(f"target must be 'disk' or 'docs', not {target!r}")
    figdir = Path(figdir or figures_dir())
    img, docs = ("", DOCS_FROM_FIGURES) if target == "disk" else ("figures/", "")
    if reproduction is None:
        reproduction = "../REPRODUCTION.md" if target == "disk" else "reproduction.html"
    entries = catalogue.entries(figdir)
    chapters = catalogue.chapter_figures(figdir)
    have = {e.number: catalogue.written(e, figdir) for e in entries}
    where = figure_sections(notebooks)
    n_img = sum(have.values())
    shown = [c for c in chapters if c.thesis or c.beyond]
    rows = []
    for c in shown:
        rows.append(
            f'<tr><td><a href="#ch{c.chapter}">{c.chapter} {esc(catalogue.CHAPTER_TITLES.get(c.chapter, ""))}</a></td>'
            f'<td class="nb">{esc(", ".join(c.notebooks) or "-")}</td><td>{c.thesis}</td><td>{c.reproducible}</td>'
            f"<td>{c.written}</td><td>{c.external}</td><td>{c.external_shown}</td><td>{c.beyond}</td>"
            f"<td>{c.beyond_written}</td></tr>"
        )
    t = {
        k: sum(getattr(c, k) for c in shown)
        for k in ("thesis", "reproducible", "written", "external", "external_shown", "beyond", "beyond_written")
    }
    rows.append(
        f"<tr><th>total</th><th></th><th>{t['thesis']}</th><th>{t['reproducible']}</th><th>{t['written']}</th>"
        f"<th>{t['external']}</th><th>{t['external_shown']}</th><th>{t['beyond']}</th><th>{t['beyond_written']}</th></tr>"
    )
    kinds_n = {k: sum(e.kind == k for e in entries) for k in KIND_LABEL}
    controls = [
        '<div class="controls">',
        '<input type="search" id="dc-q" placeholder="search: 4.85.3, orbit, torque ..." '
        'aria-label="search the figures by number or caption words">',
        '<select id="dc-chapter" aria-label="chapter"><option value="">all chapters</option>'
        + "".join(
            f'<option value="{c.chapter}">chapter {c.chapter}: '
            f"{esc(catalogue.CHAPTER_TITLES.get(c.chapter, ''))}</option>"
            for c in shown
        )
        + "</select>",
        "<span>"
        + " ".join(
            f'<label><input type="checkbox" class="dc-kind" value="{k}" checked> '
            f"{esc(KIND_SHORT[k])} ({kinds_n[k]})</label>"
            for k in KIND_LABEL
            if kinds_n[k]
        )
        + "</span>",
        '<span class="count" id="dc-count"></span>',
        "</div>",
    ]
    out = [
        '<div class="dcg" id="dc-gallery">',
        f"<style>{CSS}</style>",
        "<p>S. C. Kadam, <i>Static and Dynamic Analysis of Twist Drills Subjected to Cutting Loads</i>. "
        f"{t['written']} of {t['reproducible']} reproducible thesis figures written, {t['external']} external "
        f"figures catalogued with the reason ({t['external_shown']} with our counterpart), "
        f"{t['beyond_written']} of {t['beyond']} beyond-the-thesis figures. "
        f'Numbers and the discrepancy log: <a href="{esc(reproduction)}">the reproduction report</a>; '
        f'the machine-readable catalogue: <a href="{esc(img)}catalogue.tsv">catalogue.tsv</a>. '
        "Click a thumbnail for the full image, a section link for the figure on its chapter page.</p>",
        '<div class="banner" id="dc-banner"></div>',
        '<table class="counts"><tr><th>chapter</th><th>notebook</th><th>thesis figures</th><th>reproducible</th>'
        "<th>written</th><th>external</th><th>ours shown</th><th>beyond</th><th>written</th></tr>",
        *rows,
        "</table>",
        *controls,
        '<p class="none" id="dc-none">No figure matches.</p>',
    ]
    for c in shown:
        out.append(f'<section id="ch{c.chapter}" data-chapter="{c.chapter}">')
        out.append(f"<h2>Chapter {c.chapter} — {esc(catalogue.CHAPTER_TITLES.get(c.chapter, ''))}</h2>")
        out.append(
            f'<p class="meta">notebook: {esc(", ".join(c.notebooks)) or "no notebook yet"} &middot; '
            f"{c.written} of {c.reproducible} reproducible figures written, {c.external} external"
            + (f", {c.beyond_written} of {c.beyond} beyond the thesis" if c.beyond else "")
            + "</p>"
        )
        out.append(_parameters(c.notebooks))
        out.append('<div class="grid">')
        for e in entries:
            if e.chapter == c.chapter:
                out.append(_figure(e, have[e.number], figdir, img, docs, where.get(e.number)))
        out.append("</div>")
        out.append("</section>")
    out.append(f"<script>{SCRIPT}</script>")
    out.append("</div>")
    return "\n".join(out) + "\n", n_img


def render(notebooks: Path | None = None, figdir: Path | None = None) -> tuple[str, int]:
    """figures/index.html: the whole page (opens from disk), and the number of images on it."""
    body, n_img = render_fragment("disk", notebooks, figdir)
    out = [
        "<!DOCTYPE html>",
        '<html lang="en">',
        "<head>",
        '<meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        "<title>drillcore — every figure of the thesis</title>",
        f"<style>{PAGE_CSS}</style>",
        "</head>",
        "<body>",
        "<header><h1>Every figure of the thesis, reproduced from its equations</h1></header>",
        body.rstrip("\n"),
        "</body>",
        "</html>",
    ]
    return "\n".join(out) + "\n", n_img


def write_run_gallery(name: str) -> Path:
    """build/runs/<name>/figures/index.html: the gallery of your run (its figures, its executed notebooks)."""
    folder = runs.runs_dir() / name
    if not (folder / "figures").is_dir():
        raise SystemExit(f"tools/gallery.py: error: no figures in {folder}/figures (run tools/nb.py run --drill first)")
    write_thumbnails(folder / "figures")
    page, _ = render(folder / "notebooks", folder / "figures")
    out = folder / "figures" / "index.html"
    out.write_text(page.replace("every figure of the thesis", f"every figure at the drill '{name}'"), encoding="utf-8")
    return out


def main(argv) -> int:
    import argparse

    ap = argparse.ArgumentParser(
        prog="tools/gallery.py",
        description="Write figures/index.html and figures/thumbs/: "
        "every catalogued figure of the thesis run on one page.",
    )
    ap.add_argument("--run", metavar="NAME", help="the gallery of your run build/runs/<NAME>/ instead")
    args = ap.parse_args(argv)
    if args.run:
        page = write_run_gallery(args.run)
        print(f"gallery: {page}")
        return 0
    out = figures_dir()
    out.mkdir(parents=True, exist_ok=True)
    n_thumbs = write_thumbnails(out)
    page, n_img = render()
    (out / "index.html").write_text(page, encoding="utf-8")
    n = len(catalogue.entries())
    print(f"gallery: {out.name}/index.html, {n} catalogued figures, {n_img} images ({n_thumbs} thumbnails redrawn)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
