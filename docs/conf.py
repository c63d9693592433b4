"""Sphinx configuration of the drillcore documentation site (`make docs`, driven by tools/docs.py).

The sources Sphinx reads are assembled by tools/docs.py in build/docs/src (the hand-written pages of
docs/, the committed executed notebooks, REPRODUCTION.md, the generated API and gallery pages); this
file is read from docs/ with ``sphinx-build -c docs``. Nothing is executed: the notebooks are shown
with the outputs they were committed with (``nb_execution_mode = "off"``). The site works offline:
MathJax is served from the site itself (copied from the sphinx-mathjax-offline package).
"""

from __future__ import annotations

import importlib.util
import os
import re
import shutil
from pathlib import Path

import drillcore

_ROOT = Path(__file__).resolve().parent.parent

project = "drillcore"
author = "drillcore contributors"
copyright = "drillcore contributors"
release = version = drillcore.__version__

extensions = [
    "myst_nb",  # Markdown pages and the executed notebooks (also loads myst_parser)
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.napoleon",  # numpy-style "Parameters / Returns" sections
    "sphinx.ext.mathjax",
]
templates_path = ["_templates"]
exclude_patterns = ["_build", "_extra", "**.ipynb_checkpoints", "_gallery.html"]
# the notebooks (written by others, shown as committed) go from a level-1 title to '###' subsections
suppress_warnings = ["myst.header"]
# numpy-style lines "phi : phase of the rotating force" (drillcore.orbit) put words where a type goes; Sphinx
# then looks 'phase' up as a Python object and, finding two attributes of that name, warns of the ambiguity
suppress_warnings += ["ref.python"]
source_suffix = {".md": "myst-nb", ".ipynb": "myst-nb", ".rst": "restructuredtext"}
root_doc = "index"

# --- notebooks: shown as committed, never executed -------------------------------------------------
nb_execution_mode = "off"
nb_output_stderr = "show"
nb_merge_streams = True
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence"]
myst_dmath_double_inline = True

# --- API reference -------------------------------------------------------------------------------
autosummary_generate = False  # tools/docs.py writes the API pages (one per module)
autodoc_default_options = {"members": True, "undoc-members": True, "show-inheritance": True}
autodoc_member_order = "bysource"
autodoc_typehints = "description"
autodoc_preserve_defaults = True
napoleon_numpy_docstring = True
napoleon_google_docstring = False
napoleon_use_rtype = False
napoleon_use_ivar = True  # "Attributes" as a field list: dataclass fields are documented once

# --- HTML ----------------------------------------------------------------------------------------
html_theme = "pydata_sphinx_theme"
html_title = "drillcore"
html_favicon = "_static/favicon.svg"
html_static_path: list[str] = []
# the gallery's figures and thumbnails: tools/docs.py puts them in <source>/_extra (a path relative to docs/)
html_extra_path = [
    os.path.relpath(
        Path(os.environ.get("DRILLCORE_DOCS_SRC", _ROOT / "build" / "docs" / "src")) / "_extra",
        Path(__file__).resolve().parent,
    )
]
html_show_sourcelink = False
html_copy_source = False
html_last_updated_fmt = None
html_theme_options = {
    "navigation_with_keys": False,
    "show_toc_level": 2,
    "navbar_align": "left",
    "header_links_before_dropdown": 7,
    "footer_start": ["copyright"],
    "footer_end": [],
    "secondary_sidebar_items": ["page-toc"],
}
html_context = {"default_mode": "light"}
html_sidebars = {"**": ["sidebar-nav-bs"], "index": [], "gallery": []}

# MathJax from the site itself (offline): the needed part of sphinx-mathjax-offline's copy of MathJax 3.
_MATHJAX = importlib.util.find_spec("sphinx-mathjax-offline")
if _MATHJAX is not None:
    mathjax_path = "mathjax/tex-chtml.js"


def _copy_mathjax(app, exc):
    if exc is not None or _MATHJAX is None or app.builder.format != "html":
        return
    src = Path(_MATHJAX.origin).parent / "static" / "mathjax"
    dst = Path(app.outdir) / "_static" / "mathjax"
    shutil.rmtree(dst, ignore_errors=True)
    dst.mkdir(parents=True)
    shutil.copy2(src / "tex-chtml.js", dst / "tex-chtml.js")
    for sub in ("input/tex/extensions", "output/chtml/fonts/woff-v2", "ui", "a11y"):  # what tex-chtml.js loads
        if (src / sub).is_dir():
            shutil.copytree(src / sub, dst / sub)


# --- docstrings are plain text --------------------------------------------------------------------
# drillcore's docstrings are written to be read as text: |z| is an absolute value, an indented block
# after a paragraph is a formula. Read as reStructuredText, |z| would be a substitution and a formula
# block a block quote (with "unexpected indentation" errors). So, before napoleon: an indented block
# after a blank line becomes a literal block, and every '|' outside literals is escaped.
_LIST_ITEM = re.compile(r"^\s*([-*+]|\d+[.)])\s")
_LITERAL = re.compile(r"(``.+?``)")


def _escape_bars(line: str) -> str:
    return "".join(part if part.startswith("``") else part.replace("|", "\\|") for part in _LITERAL.split(line))


def plain_text_docstring(lines: list[str]) -> list[str]:
    """The docstring's lines as reStructuredText that reads as the plain text was meant."""
    out: list[str] = []
    literal_base = None  # the indentation that ends the current literal block
    last_indent, last_text, blank = 0, "", True
    for line in lines:
        text = line.strip()
        indent = len(line) - len(line.lstrip())
        if literal_base is not None:
            if not text or indent > literal_base:
                out.append(line)
                continue
            literal_base = None
        if text and blank and out and indent > last_indent and not _LIST_ITEM.match(last_text):
            if not last_text.endswith("::"):
                out += [" " * last_indent + "::", ""]
            literal_base = last_indent
            out.append(line)
        else:
            out.append(_escape_bars(line))
            if text:
                last_indent, last_text = indent, text
        blank = not text
    return out


def _process_docstring(app, what, name, obj, options, lines):
    lines[:] = plain_text_docstring(lines)


def setup(app):
    app.connect("build-finished", _copy_mathjax)
    app.connect("autodoc-process-docstring", _process_docstring, priority=400)  # napoleon runs at 500
