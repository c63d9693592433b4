"""Write figures/index.html: every catalogued figure on one page that opens from disk (no server).

    python tools/gallery.py

Per figure: the thesis number and caption, our image, the parameters it is drawn at (figures.tsv
notes), the notebook that draws it; for an external figure the reason it cannot be reproduced and
what we show instead. Images are referenced relative to the page (figure_2.18.png), so the folder
can be opened or copied as it is. A small inline script marks any image that fails to load
(a banner at the top, and data-images-* attributes on <body> that tests/test_gallery.py reads).
The page is deterministic: no timestamps, no absolute paths.
"""
from __future__ import annotations

import html
import json
import struct
import sys

from drillcore import catalogue
from drillcore.report import figures_dir, results_dir

KIND_LABEL = {
    "computed": "computed",
    "schematic": "schematic, redrawn from the model",
    "reconstructed": "reconstructed from reported values",
    "external": "external (not reproducible)",
    "beyond": "beyond the thesis",
}

CSS = """
body { font: 14px/1.45 system-ui, -apple-system, "Segoe UI", sans-serif; margin: 0 auto; max-width: 1180px;
       padding: 0 18px 60px; color: #1d232a; background: #fafbfc; }
header { padding: 18px 0 6px; border-bottom: 1px solid #d6dbe1; }
h1 { font-size: 22px; margin: 0 0 6px; }
h2 { font-size: 18px; margin: 34px 0 4px; padding-top: 8px; border-top: 2px solid #c9d2dc; }
h3 { font-size: 14.5px; margin: 0 0 6px; }
nav a { margin-right: 12px; white-space: nowrap; }
table.counts { border-collapse: collapse; margin: 10px 0; font-size: 13px; }
table.counts th, table.counts td { border: 1px solid #d6dbe1; padding: 3px 8px; text-align: right; }
table.counts th:first-child, table.counts td:first-child, table.counts td.nb { text-align: left; }
.grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(520px, 1fr)); gap: 16px; margin-top: 12px; }
figure { margin: 0; padding: 12px; background: #fff; border: 1px solid #dde2e8; border-radius: 6px; }
figure.wide { grid-column: 1 / -1; }
figure.wide img { max-width: 1100px; }
figure img { width: 100%; height: auto; display: block; border: 1px solid #eef1f4; }
figure.broken img { outline: 3px solid #c0392b; min-height: 60px; }
.kind { display: inline-block; font-size: 11.5px; padding: 1px 7px; border-radius: 9px; background: #e8eef5;
        color: #33475b; margin-left: 6px; vertical-align: 1px; }
.kind.external { background: #f6eadb; color: #7a4b12; }
.kind.beyond { background: #e3f1e6; color: #1f6b35; }
.meta { font-size: 12.5px; color: #46525e; margin: 6px 0 0; }
.meta b { color: #1d232a; }
.placeholder { padding: 28px 12px; text-align: center; background: #f3f5f7; color: #7b8792; border: 1px dashed #c3cbd3; }
.placeholder.missing { background: #fdf0ee; color: #9b2c1f; border-color: #e3a69c; }
.params { font-size: 12px; color: #46525e; }
.params code { background: #eef1f4; padding: 0 4px; border-radius: 3px; }
#banner { display: none; padding: 8px 12px; margin: 10px 0; background: #fdecea; color: #8a1f11; border: 1px solid #f5c2bb; }
"""

SCRIPT = """
window.addEventListener("load", function () {
  var imgs = document.querySelectorAll("figure img"), broken = [];
  imgs.forEach(function (img) {
    var ok = img.complete && img.naturalWidth > 0;
    img.setAttribute("data-loaded", ok ? "1" : "0");
    if (!ok) { img.closest("figure").classList.add("broken"); broken.push(img.getAttribute("src")); }
  });
  document.body.setAttribute("data-images-total", String(imgs.length));
  document.body.setAttribute("data-images-loaded", String(imgs.length - broken.length));
  document.body.setAttribute("data-images-broken", broken.join(" "));
  if (broken.length) {
    var b = document.getElementById("banner");
    b.textContent = broken.length + " image(s) failed to load: " + broken.join(", ");
    b.style.display = "block";
  }
});
"""


def esc(text) -> str:
    return html.escape(str(text), quote=True)


def _parameters(stems) -> str:
    """The papermill parameters each notebook ran with (from its results record)."""
    out = []
    for stem in stems:
        path = results_dir() / f"{stem}.json"
        if not path.is_file():
            out.append(f'<p class="params"><code>{esc(stem)}</code>: no results record yet '
                       f"(the notebook has not run)</p>")
            continue
        params = json.loads(path.read_text(encoding="utf-8")).get("parameters") or {}
        items = ", ".join(f"<code>{esc(k)} = {esc(v)}</code>" for k, v in sorted(params.items()))
        out.append(f'<p class="params">parameters of <code>{esc(stem)}</code>: {items or "none"}</p>')
    return "\n".join(out)


def png_size(path) -> tuple[int, int]:
    """(width, height) from a PNG's IHDR chunk."""
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path} is not a PNG file")
    return struct.unpack(">II", head[16:24])


def _figure(e: catalogue.Entry, have: bool) -> str:
    head = "Beyond the thesis" if e.kind == "beyond" else "Figure"
    kcls = "kind " + ("external" if e.kind == "external" else "beyond" if e.kind == "beyond" else "")
    size = png_size(figures_dir() / e.file) if have else None
    wide = bool(size) and size[0] > 1.6 * size[1]
    parts = [f'<figure id="fig-{esc(e.number)}" data-kind="{esc(e.kind)}"' + (' class="wide"' if wide else "") + ">",
             f'<h3>{head} {esc(e.number)} — {esc(e.caption)}<span class="{kcls.strip()}">{esc(KIND_LABEL.get(e.kind, e.kind))}</span></h3>']
    if have:
        alt = f"{head} {e.number}: {e.caption}" + (" (our counterpart)" if e.kind == "external" else "")
        parts.append(f'<a href="{esc(e.file)}"><img src="{esc(e.file)}" width="{size[0]}" height="{size[1]}" '
                     f'alt="{esc(alt)}"></a>')
    elif e.kind == "external":
        parts.append('<div class="placeholder">not reproducible: see the reason below</div>')
    else:
        who = f"notebook <code>{esc(e.notebook)}</code> has not written it" if e.notebook else \
            "its chapter has no notebook yet"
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
    if e.notebook:
        meta.append(f'<b>Notebook:</b> <a href="../notebooks/{esc(e.notebook)}.ipynb">{esc(e.notebook)}</a>'
                    f' &middot; <b>file:</b> <code>{esc(e.file)}</code>' if (have or e.expected) else
                    f'<b>Notebook:</b> <a href="../notebooks/{esc(e.notebook)}.ipynb">{esc(e.notebook)}</a>')
    parts.append("".join(f'<p class="meta">{m}</p>' for m in meta))
    parts.append("</figure>")
    return "\n".join(parts)


def render() -> str:
    entries = catalogue.entries()
    chapters = catalogue.chapter_figures()
    have = {e.number: catalogue.written(e) for e in entries}
    n_img = sum(have.values())
    shown = [c for c in chapters if c.thesis or c.beyond]
    rows = []
    for c in shown:
        rows.append(f'<tr><td><a href="#ch{c.chapter}">{c.chapter} {esc(catalogue.CHAPTER_TITLES.get(c.chapter, ""))}</a></td>'
                    f'<td class="nb">{esc(", ".join(c.notebooks) or "-")}</td><td>{c.thesis}</td><td>{c.reproducible}</td>'
                    f"<td>{c.written}</td><td>{c.external}</td><td>{c.external_shown}</td><td>{c.beyond}</td>"
                    f"<td>{c.beyond_written}</td></tr>")
    t = {k: sum(getattr(c, k) for c in shown) for k in
         ("thesis", "reproducible", "written", "external", "external_shown", "beyond", "beyond_written")}
    rows.append(f"<tr><th>total</th><th></th><th>{t['thesis']}</th><th>{t['reproducible']}</th><th>{t['written']}</th>"
                f"<th>{t['external']}</th><th>{t['external_shown']}</th><th>{t['beyond']}</th><th>{t['beyond_written']}</th></tr>")
    out = ["<!DOCTYPE html>", '<html lang="en">', "<head>", '<meta charset="utf-8">',
           '<meta name="viewport" content="width=device-width, initial-scale=1">',
           "<title>drillcore — every figure of the thesis</title>", f"<style>{CSS}</style>", "</head>", "<body>",
           "<header>", "<h1>Every figure of the thesis, reproduced from its equations</h1>",
           "<p>S. C. Kadam, <i>Static and Dynamic Analysis of Twist Drills Subjected to Cutting Loads</i>. "
           f"{t['written']} of {t['reproducible']} reproducible thesis figures written, {t['external']} external "
           f"figures catalogued with the reason ({t['external_shown']} with our counterpart), "
           f"{t['beyond_written']} of {t['beyond']} beyond-the-thesis figures. "
           'Numbers and the discrepancy log: <a href="../REPRODUCTION.md">REPRODUCTION.md</a>; '
           'the machine-readable catalogue: <a href="catalogue.tsv">catalogue.tsv</a>.</p>',
           '<div id="banner"></div>',
           '<table class="counts"><tr><th>chapter</th><th>notebook</th><th>thesis figures</th><th>reproducible</th>'
           "<th>written</th><th>external</th><th>ours shown</th><th>beyond</th><th>written</th></tr>",
           *rows, "</table>",
           "<nav>" + "".join(f'<a href="#ch{c.chapter}">chapter {c.chapter}</a>' for c in shown) + "</nav>",
           "</header>"]
    for c in shown:
        out.append(f'<section id="ch{c.chapter}">')
        out.append(f"<h2>Chapter {c.chapter} — {esc(catalogue.CHAPTER_TITLES.get(c.chapter, ''))}</h2>")
        nbs = ", ".join(f'<a href="../notebooks/{esc(s)}.ipynb">{esc(s)}</a>' for s in c.notebooks) or "no notebook yet"
        out.append(f'<p class="meta">notebook: {nbs} &middot; {c.written} of {c.reproducible} reproducible figures '
                   f"written, {c.external} external" + (f", {c.beyond_written} of {c.beyond} beyond the thesis" if c.beyond else "")
                   + "</p>")
        out.append(_parameters(c.notebooks))
        out.append('<div class="grid">')
        for e in entries:
            if e.chapter == c.chapter:
                out.append(_figure(e, have[e.number]))
        out.append("</div>")
        out.append("</section>")
    out.append(f"<script>{SCRIPT}</script>")
    out.append("</body>")
    out.append("</html>")
    return "\n".join(out) + "\n", n_img


def main(argv) -> int:
    import argparse

    argparse.ArgumentParser(prog="tools/gallery.py", description="Write figures/index.html: every catalogued "
                            "figure of the thesis run on one page.").parse_args(argv)
    page, n_img = render()
    out = figures_dir()
    out.mkdir(parents=True, exist_ok=True)
    (out / "index.html").write_text(page, encoding="utf-8")
    n = len(catalogue.entries())
    print(f"gallery: {out.name}/index.html, {n} catalogued figures, {n_img} images")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
