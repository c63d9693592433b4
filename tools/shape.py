"""Measure the code's shape against the targets of issue 11 (thin notebooks, small modules, no private
names across modules); tests/test_shape.py holds the targets.

    python tools/shape.py          print the table: lines per drillcore module; per notebook its code
                                   lines, defs and longest code cell; private names used across modules
    python tools/shape.py --json   the same as JSON

A notebook is measured on its text twin (notebooks/src/<stem>.py, read with jupytext): code lines are
the non-blank lines of its code cells. A private name is one with a single leading underscore; it is
used across modules when a file (of drillcore, the notebooks, benchmarks, tools or tests) imports it
(``from drillcore.static import _x``, ``from ..orbit import _y``, ``import scipy._z``) or reaches it as an
attribute of an imported module (``static._x``, ``static.bending._x``), unless the private module sits in
the importer's own package.
"""

from __future__ import annotations

import ast
import json
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
#: the eight chapter notebooks of the thesis run; notebooks added later are held to the per-notebook targets
THESIS_CHAPTERS = tuple(f"ch0{i}" for i in range(1, 9))


@dataclass(frozen=True)
class NotebookShape:
    stem: str
    code_lines: int
    defs: int
    longest_cell: int


def _private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


def notebook_shape(path: Path) -> NotebookShape:
    import jupytext

    nb = jupytext.read(path)
    lines = defs = longest = 0
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        code = [line for line in cell.source.splitlines() if line.strip()]
        lines += len(code)
        longest = max(longest, len(code))
        defs += sum(isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) for node in ast.walk(_parse(cell.source)))
    return NotebookShape(path.stem, lines, defs, longest)


def _parse(source: str) -> ast.AST:
    # IPython magics and shell escapes are not Python: blank them out before parsing
    return ast.parse("\n".join("" if line.lstrip().startswith(("%", "!")) else line for line in source.splitlines()))


def private_uses(path: Path) -> list[str]:
    """``file:line name`` for each private name ``path`` takes from another module."""
    tree = _parse(path.read_text(encoding="utf-8"))
    rel = path.relative_to(ROOT)
    package = rel.with_suffix("").parts[:-1]  # the folder: a module's package, or the package of an __init__
    own_package = ".".join(package)
    modules = {}  # local alias -> dotted module, for the attribute check
    found = []

    def absolute(node: ast.ImportFrom) -> str:
        """The dotted module of ``from <module> import`` (relative ones resolved against this file's package)."""
        if not node.level:
            return node.module or ""
        base = package[: len(package) - node.level + 1]
        return ".".join([*base, *([node.module] if node.module else [])])

    def other(module: str) -> bool:
        if "." not in module:  # a script's sibling (benchmarks/_timing.py) is in its own package
            return not (path.parent / f"{module}.py").is_file()
        return module.rsplit(".", 1)[0] != own_package

    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if any(_private(p) for p in alias.name.split(".")) and other(alias.name):
                    found.append(f"{rel}:{node.lineno} {alias.name}")
                modules[(alias.asname or alias.name).split(".")[0]] = alias.name
        elif isinstance(node, ast.ImportFrom):
            mod = absolute(node)
            if any(_private(p) for p in mod.split(".")) and other(mod):
                found.append(f"{rel}:{node.lineno} {mod}")
            for alias in node.names:
                if _private(alias.name) and mod != own_package:
                    found.append(f"{rel}:{node.lineno} {mod}.{alias.name}")
                modules[alias.asname or alias.name] = f"{mod}.{alias.name}"
    for node in ast.walk(tree):
        if not (isinstance(node, ast.Attribute) and _private(node.attr)):
            continue
        chain, base = [node.attr], node.value  # static.bending._x: walk down to the name it starts from
        while isinstance(base, ast.Attribute):
            chain.append(base.attr)
            base = base.value
        if (
            isinstance(base, ast.Name)
            and base.id in modules
            and modules[base.id].split(".")[0] in ("drillcore", "scipy", "numpy", "matplotlib")
        ):
            found.append(f"{rel}:{node.lineno} {modules[base.id]}.{'.'.join(reversed(chain))}")
    return sorted(set(found))


def measure() -> dict:
    package = sorted((ROOT / "drillcore").rglob("*.py"))
    modules = {str(p.relative_to(ROOT)): len(p.read_text(encoding="utf-8").splitlines()) for p in package}
    notebooks = [notebook_shape(p) for p in sorted((ROOT / "notebooks" / "src").glob("*.py"))]
    files = package + sorted((ROOT / "notebooks" / "src").glob("*.py"))
    files += sorted((ROOT / "benchmarks").glob("*.py")) + sorted((ROOT / "tools").glob("*.py"))
    files += sorted((ROOT / "tests").glob("*.py"))
    private = [use for f in files for use in private_uses(f)]
    chapters = [n for n in notebooks if n.stem.startswith(THESIS_CHAPTERS)]
    return {
        "modules": modules,
        "notebooks": [asdict(n) for n in notebooks],
        "chapters_code_lines": sum(n.code_lines for n in chapters),
        "chapters_defs": sum(n.defs for n in chapters),
        "private_cross_module_uses": private,
    }


def main(argv):
    import argparse

    ap = argparse.ArgumentParser(prog="tools/shape.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("--json", action="store_true", help="print JSON instead of the table")
    args = ap.parse_args(argv)
    m = measure()
    if args.json:
        print(json.dumps(m, indent=1))
        return
    print("lines per module (drillcore/)")
    for name, n in sorted(m["modules"].items(), key=lambda kv: -kv[1]):
        print(f"  {n:5d}  {name}")
    print("\nnotebooks (code lines, defs, longest code cell)")
    for n in m["notebooks"]:
        print(f"  {n['stem']:<28s} {n['code_lines']:5d} {n['defs']:4d} {n['longest_cell']:4d}")
    print(f"  {'ch01-ch08 together':<28s} {m['chapters_code_lines']:5d} {m['chapters_defs']:4d}")
    print(f"\nprivate names used across modules: {len(m['private_cross_module_uses'])}")
    for use in m["private_cross_module_uses"]:
        print(f"  {use}")


if __name__ == "__main__":
    main(sys.argv[1:])
