"""Notebook tooling: build notebooks from their text twins, run them headless, refresh them.

    python tools/nb.py build [NAMES...]   notebooks/src/<stem>.py -> notebooks/<stem>.ipynb (outputs dropped)
    python tools/nb.py run [NAMES...]     execute each notebook at the thesis's parameters with papermill into
                                          build/notebooks/, two at a time (--jobs N to change), ch07 last;
                                          progress and wall time per notebook
    python tools/nb.py refresh [NAMES...] build, then execute in place so the committed outputs are current,
                                          and strip papermill's timestamps
    python tools/nb.py check              fail if any notebook's cells differ from its text twin
    python tools/nb.py diff [NAMES...]    execute the committed notebooks with their kernels rounding downward
                                          (--rounding MODE; tools/rounding.py) into build/rounding-<mode>/ and
                                          print, in full, every cell whose text differs from the committed one
                                          (the comparison nbval makes in `make test`)

``run`` and ``refresh`` are the thesis run: the notebooks write into a staging folder
(build/staging/figures, build/staging/results) that replaces figures/ and build/results/ only when
every notebook succeeded. A failed notebook leaves the previous thesis outputs as they were (the
failed run's stay in build/staging/ to look at). Runs at your own parameters never come here: they
go to build/runs/<run_name>/ (drillcore.repro.runs).

The text twins are jupytext "percent" scripts, read with jupytext and paired with the notebooks by
notebooks/jupytext.toml: ``# %%`` starts a code cell (``# %% tags=["parameters"]`` the papermill
parameters cell), ``# %% [markdown]`` a markdown cell whose lines are written as ``# text``. Edit the
twin (or the notebook in JupyterLab with jupytext), then ``make notebooks``.
"""

from __future__ import annotations

import json
import os
import sys
import time
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parent.parent
NB_DIR = ROOT / "notebooks"
SRC_DIR = NB_DIR / "src"
BUILD = ROOT / "build" / "notebooks"
KERNEL = {"name": "python3", "display_name": "Python 3", "language": "python"}


def parse_percent(text: str) -> list:
    """Cells of a percent-format text twin, read by jupytext (paired by notebooks/jupytext.toml)."""
    import jupytext

    cells = []
    for c in jupytext.reads(text, fmt="py:percent").cells:
        tags = list(c.metadata.get("tags", []))
        if c.cell_type == "markdown":
            cell = nbformat.v4.new_markdown_cell(c.source)
        else:
            cell = nbformat.v4.new_code_cell(c.source)
            if tags:
                cell.metadata["tags"] = tags
        cells.append(cell)
    return cells


def _twin_cells(cells) -> list:
    return [(c.cell_type, c.source, list(c.metadata.get("tags", []))) for c in cells]


def _stable_ids(nb):
    for i, cell in enumerate(nb.cells):
        cell.id = f"cell-{i:03d}"


def build(stem: str) -> Path:
    src = SRC_DIR / f"{stem}.py"
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = KERNEL
    nb.metadata["language_info"] = {"name": "python"}
    nb.cells = parse_percent(src.read_text(encoding="utf-8"))
    _stable_ids(nb)
    out = NB_DIR / f"{stem}.ipynb"
    nbformat.write(nb, out)
    return out


#: colours of the inline images of the committed notebooks (figures/ keeps the full-colour files)
INLINE_COLOURS = 64


def lighten_png(data: str) -> str:
    """A base64 PNG re-encoded with a 64-colour palette (no dithering): 3-4x smaller, the same picture
    to the eye. Deterministic (the same input gives the same bytes); kept only when it is smaller."""
    import base64
    import io

    from PIL import Image

    raw = base64.b64decode(data)
    img = Image.open(io.BytesIO(raw))
    if img.mode == "P":
        return data  # already a palette image (lightened before)
    out = io.BytesIO()
    img.convert("RGB").quantize(colors=INLINE_COLOURS, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE).save(
        out, "PNG", optimize=True
    )
    small = out.getvalue()
    return base64.b64encode(small).decode("ascii") + "\n" if len(small) < len(raw) else data


def strip_metadata(path: Path):
    """Drop papermill's timestamps and execution metadata so committed notebooks are stable, and
    store the inline figures as palette PNGs (:func:`lighten_png`) so the notebooks stay light."""
    nb = nbformat.read(path, as_version=4)
    nb.metadata.pop("papermill", None)
    nb.metadata["kernelspec"] = KERNEL
    for cell in nb.cells:
        cell.metadata.pop("papermill", None)
        cell.metadata.pop("execution", None)
        if cell.cell_type == "code":
            for out in cell.get("outputs", []):
                out.get("metadata", {}).pop("papermill", None)
                if "image/png" in out.get("data", {}):
                    out["data"]["image/png"] = lighten_png(out["data"]["image/png"])
    _stable_ids(nb)
    nbformat.write(nb, path)


#: a kernel that dies before it runs any cell is started again: nothing has run, so it is safe. On TCP ports that
#: was the start-up race of two kernels (papermill#511, jupyter_client#154); the kernels here are on IPC sockets
#: (tools/kernels.py), so it guards only against other start-up failures now.
KERNEL_START_FAILED = "Kernel died before replying to kernel_info"
KERNEL_START_ATTEMPTS = 3


def execute(src: Path, dst: Path, progress: bool = True, parameters: dict | None = None) -> float:
    """Execute notebook ``src`` with papermill (at ``parameters``, if given) into ``dst``, its kernel on the IPC
    transport (tools/kernels.py: no TCP ports to race for); returns seconds."""
    import papermill as pm

    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from kernels import IPCAsyncKernelManager

    sys.path.pop(0)
    t0 = time.perf_counter()
    for attempt in range(1, KERNEL_START_ATTEMPTS + 1):
        try:
            pm.execute_notebook(
                str(src),
                str(dst),
                parameters=parameters,
                kernel_name="python3",
                cwd=str(NB_DIR),
                progress_bar=progress,
                request_save_on_cell_execute=False,
                kernel_manager_class=IPCAsyncKernelManager,
            )
            break
        except RuntimeError as e:
            if KERNEL_START_FAILED not in str(e) or attempt == KERNEL_START_ATTEMPTS:
                raise
            print(f"{src.stem}: the kernel did not start ({e}); starting it again", file=sys.stderr, flush=True)
    return time.perf_counter() - t0


def stems(names) -> list[str]:
    if names:
        return [Path(n).stem for n in names]
    return sorted(p.stem for p in SRC_DIR.glob("*.py"))  # the chapters and the explorer


STAGING = ROOT / "build" / "staging"


def _record_written(stem: str, log: Path) -> list[str]:
    """Add the figures ``stem`` wrote (drillcore.repro.plotting.save logs each to $DRILLCORE_FIGURE_LOG) to
    the staged figures/manifest.json, which drillcore.repro.catalogue reads."""
    wrote = sorted(set(log.read_text(encoding="utf-8").split())) if log.is_file() else []
    path = STAGING / "figures" / "manifest.json"
    data = json.loads(path.read_text(encoding="utf-8")) if path.is_file() else {}
    data[stem] = wrote
    _write_manifest(path, data)
    return wrote


def _write_manifest(path: Path, data: dict):
    from drillcore.repro.runs import write_json_atomic

    # every chapter notebook (the catalogue expects each), and any other notebook only if it wrote figures
    keep = {k: v for k, v in data.items() if (SRC_DIR / f"{k}.py").is_file() and (k.startswith("ch") or v)}
    write_json_atomic(path, keep)  # readers never see a half-written file


def swap_in(todo: list[str], everything: bool):
    """Move the staged thesis outputs into figures/ and build/results/ (every notebook succeeded).

    A run of every notebook replaces both folders whole (nothing stale survives); a run of some
    notebooks replaces those notebooks' figures and records and keeps the others'."""
    import shutil

    from drillcore.repro import runs

    figs, res = runs.thesis_figures_dir(), runs.thesis_results_dir()
    new_figs, new_res = STAGING / "figures", STAGING / "results"
    if everything:
        for new, final in ((new_figs, figs), (new_res, res)):
            old = STAGING / f"previous-{final.name}"
            shutil.rmtree(old, ignore_errors=True)
            final.parent.mkdir(parents=True, exist_ok=True)
            if final.exists():
                os.replace(final, old)
            os.replace(new, final)
            shutil.rmtree(old, ignore_errors=True)
        return
    man_path = figs / "manifest.json"
    manifest = json.loads(man_path.read_text(encoding="utf-8")) if man_path.is_file() else {}
    staged = json.loads((new_figs / "manifest.json").read_text(encoding="utf-8"))
    figs.mkdir(parents=True, exist_ok=True)
    res.mkdir(parents=True, exist_ok=True)
    for stem in todo:
        for name in manifest.get(stem, []):
            if name not in staged.get(stem, []):
                (figs / name).unlink(missing_ok=True)  # a figure this notebook no longer writes
        for name in staged.get(stem, []):
            os.replace(new_figs / name, figs / name)
        manifest[stem] = staged.get(stem, [])
        if (new_res / f"{stem}.json").is_file():
            os.replace(new_res / f"{stem}.json", res / f"{stem}.json")
    _write_manifest(man_path, manifest)
    shutil.rmtree(STAGING, ignore_errors=True)


#: notebooks that read the other notebooks' results records: they run after all the others
LAST = ("ch07_conclusions",)
#: wall time [s] of each notebook in a thesis run on two cores (README, "How long"): the order in which a first
#: run starts them, longest first; later runs use their own last times (build/notebooks/seconds.json)
COST_S = {
    "ch04_orbit": 24,
    "ch09_regime_maps": 13,
    "ch10_fluted_section": 13,
    "ch08_two_plane": 11,
    "ch11_regenerative": 7,
    "ch02_static_bending": 10,
    "ch06_torsional_vibration": 9,
    "ch03_modal": 6,
    "explore": 4,
    "ch05_torsion_tests": 4,
    "ch01_introduction": 2,
}
SECONDS = BUILD / "seconds.json"


def expected_seconds(stem: str) -> float:
    """How long ``stem`` is expected to take: its last run's time, else COST_S, else 10 s (a new notebook)."""
    last = json.loads(SECONDS.read_text(encoding="utf-8")) if SECONDS.is_file() else {}
    return float(last.get(stem, COST_S.get(stem, 10.0)))


def _task(task: tuple) -> tuple:
    """Execute one notebook in a worker of :func:`run_pool`: ``task`` = (stem, src, dst, env, log, inplace,
    parameters: papermill's, or None).
    ``env`` is set in this process (every kernel it starts inherits it: the staging folders, the figure log,
    the rounding); the kernel's own output goes to ``log`` (shown if the notebook fails). Returns (stem, None
    or the error, seconds)."""
    stem, src, dst, env, log, inplace, parameters = task
    os.environ.update(env)
    t0 = time.perf_counter()
    saved = os.dup(1), os.dup(2)
    with open(log, "w") as out:  # the kernels write to this process's stdout and stderr
        os.dup2(out.fileno(), 1)
        os.dup2(out.fileno(), 2)
        try:
            execute(src, dst, progress=False, parameters=parameters)
            if inplace:
                strip_metadata(dst)
            error = None
        except Exception as e:  # papermill's error names the failing cell; keep the message, drop our frames
            error = f"{e}"
        finally:
            sys.stdout.flush()
            sys.stderr.flush()
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            os.close(saved[0])
            os.close(saved[1])
    return stem, error, time.perf_counter() - t0


def run_pool(tasks: list, jobs: int):
    """Yield (stem, error or None, seconds) of each :func:`_task` as it finishes, ``jobs`` at a time, in worker
    processes that live for the whole run (papermill is imported once per worker, not once per notebook)."""
    import multiprocessing

    if not tasks:
        return
    with multiprocessing.get_context("spawn").Pool(min(jobs, len(tasks))) as pool:
        yield from pool.imap_unordered(_task, tasks)


def cmd_run(names, inplace=False, jobs=None):
    """Run the notebooks, ``jobs`` at a time (default: 2, or 1 on a one-core machine), those in LAST after the rest."""
    todo = stems(names)
    missing = [s for s in todo if not (NB_DIR / f"{s}.ipynb").is_file()]
    if missing and not inplace:
        sys.exit(f"notebooks missing for {', '.join(missing)}: build them from notebooks/src with `make notebooks`")
    jobs = jobs or max(1, min(2, os.cpu_count() or 1))
    BUILD.mkdir(parents=True, exist_ok=True)
    import shutil

    shutil.rmtree(STAGING, ignore_errors=True)
    (STAGING / "figures").mkdir(parents=True)
    (STAGING / "results").mkdir(parents=True)
    if set(LAST) & set(todo):
        # ch07 reads the other records and counts the other figures: this run's staged ones, else the thesis
        # run's present ones (copied into the staging folder; swap_in moves only this run's notebooks' files)
        from drillcore.repro import runs

        for p in sorted(runs.thesis_results_dir().glob("*.json")):
            if p.stem not in todo:
                shutil.copy2(p, STAGING / "results" / p.name)
        figs = runs.thesis_figures_dir()
        man = figs / "manifest.json"
        if man.is_file():
            others = {k: v for k, v in json.loads(man.read_text(encoding="utf-8")).items() if k not in todo}
            for name in (n for files in others.values() for n in files):
                if (figs / name).is_file():
                    shutil.copy2(figs / name, STAGING / "figures" / name)
            _write_manifest(STAGING / "figures" / "manifest.json", others)
    # the thesis run writes into the staging folder; inherited by every kernel
    os.environ["DRILLCORE_FIGURES"] = str(STAGING / "figures")
    os.environ["DRILLCORE_RESULTS"] = str(STAGING / "results")
    failed = run_waves(todo, jobs, BUILD, inplace, None, _record_written)
    if failed:
        sys.exit(
            f"failed: {', '.join(failed)}; figures/ and build/results/ are unchanged "
            f"(this run's outputs are in {STAGING.relative_to(ROOT)}/)"
        )
    del os.environ["DRILLCORE_FIGURES"], os.environ["DRILLCORE_RESULTS"]
    swap_in(todo, everything=set(todo) == set(stems(None)))
    print("thesis outputs swapped in: figures/, build/results/")


def run_waves(todo: list, jobs: int, out_dir: Path, inplace: bool, parameters: dict | None, written) -> list:
    """Execute ``todo`` on :func:`run_pool`, those in LAST after the rest (into ``out_dir``, or in place), at
    papermill ``parameters``; ``written(stem, figure log)`` returns the figures a notebook wrote. Prints each
    notebook as it finishes and the wall times; returns the failed stems."""
    # longest first (longest processing time first: two workers finish close together), by the last run's
    # times on this machine, else by COST_S
    first = sorted((s for s in todo if s not in LAST), key=lambda s: -expected_seconds(s))
    waves = [first, [s for s in todo if s in LAST]]
    times, figs, failed, t_all, n_done = {}, {}, [], time.perf_counter(), 0
    print(f"running {len(todo)} notebooks, {jobs} at a time", flush=True)
    out_dir.mkdir(parents=True, exist_ok=True)
    for wave in waves:
        tasks = []
        for stem in wave:
            log = out_dir / f"{stem}.figures"
            log.unlink(missing_ok=True)
            src = NB_DIR / f"{stem}.ipynb"
            dst = src if inplace else out_dir / f"{stem}.ipynb"
            env = {"DRILLCORE_FIGURE_LOG": str(log)}  # inherited by the kernel
            tasks.append((stem, src, dst, env, out_dir / f"{stem}.log", inplace, parameters))
        for stem, error, seconds in run_pool(tasks, jobs):
            n_done += 1
            times[stem] = seconds
            figs[stem] = len(written(stem, out_dir / f"{stem}.figures"))
            if error:
                failed.append(stem)
                chatter = (out_dir / f"{stem}.log").read_text(encoding="utf-8", errors="replace")[-3000:]
                print(f"{chatter}\n{stem} FAILED:\n{error}", flush=True)
            print(
                f"[{n_done}/{len(todo)}] {stem} {'FAILED' if error else 'done'} in {seconds:z.1f} s, "
                f"{figs[stem]} figures written ({time.perf_counter() - t_all:z.0f} s elapsed)",
                flush=True,
            )
    total = time.perf_counter() - t_all
    last = json.loads(SECONDS.read_text(encoding="utf-8")) if SECONDS.is_file() else {}
    BUILD.mkdir(parents=True, exist_ok=True)
    SECONDS.write_text(json.dumps({**last, **{k: round(v, 1) for k, v in times.items()}}, indent=1), encoding="utf-8")
    print("\nwall time per notebook:")
    for stem in todo:
        if stem in times:
            print(f"  {stem:<28s} {times[stem]:z7.1f} s  {figs[stem]:4d} figures")
    print(f"  {'total (wall)':<28s} {total:z7.1f} s  {sum(figs.values()):4d} figures")
    return failed


def cmd_run_drill(path: str, jobs=None) -> None:
    """Every chapter notebook at the drill of drill file ``path`` (``-p drill_file``), as your run named after the
    drill: staged in build/runs/.staging/<name>/ and moved to build/runs/<name>/ only when all succeed, then its
    REPORT.md. The thesis drill's file is the thesis run."""
    import shutil

    from drillcore.repro import drills, runs

    try:
        df = drills.read_drill_file(path)
    except ValueError as e:
        sys.exit(f"error: {e}")  # nothing was written
    chapters = [s for s in stems(None) if s.startswith("ch")]
    if df.is_thesis:
        print(f"{path} is the thesis drill: the thesis run")
        return cmd_run(None, jobs=jobs)
    jobs = jobs or max(1, min(2, os.cpu_count() or 1))
    final, stage_root = runs.runs_dir() / df.name, runs.runs_dir() / ".staging"
    stage = stage_root / df.name
    shutil.rmtree(stage, ignore_errors=True)
    os.environ["DRILLCORE_RUNS"] = str(stage_root)  # every kernel writes its run there
    print(df.table(), flush=True)
    rel = runs.project_path
    params = {"run_name": df.name, "drill_file": rel(Path(path))}  # the project's drills/ by their relative path
    t0 = time.perf_counter()
    failed = run_waves(chapters, jobs, stage / "notebooks", False, params, lambda stem, log: _figures_of(stage, stem))
    del os.environ["DRILLCORE_RUNS"]
    if failed:
        sys.exit(f"failed: {', '.join(failed)}; {rel(final)}/ is unchanged (this run's outputs are in {rel(stage)}/)")
    old = stage_root / f"previous-{df.name}"
    shutil.rmtree(old, ignore_errors=True)
    if final.exists():
        os.replace(final, old)
    os.replace(stage, final)
    shutil.rmtree(old, ignore_errors=True)
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    import gallery as gallery_tool
    import report as report_tool

    sys.path.pop(0)
    out = report_tool.write_run_report(df.name)
    page = gallery_tool.write_run_gallery(df.name)
    print(
        f"your drill '{df.name}': {rel(final)}/ in {time.perf_counter() - t0:z.0f} s; report {rel(out)}, "
        f"gallery {rel(page)}"
    )


def _figures_of(stage: Path, stem: str) -> list:
    """The figures a notebook of a drill run wrote (its entry of the run's status.json)."""
    status = stage / "status.json"
    data = json.loads(status.read_text(encoding="utf-8")) if status.is_file() else {}
    return data.get(stem, {}).get("figures", [])


def _compared_text(cell, patterns) -> dict:
    """The text nbval compares of a code cell's outputs ({key: [sanitized text, ...]}), nbval's own rules: streams
    coalesced by name, images and metadata skipped, the sanitize patterns applied; {} when the cell is not
    compared (``# NBVAL_IGNORE_OUTPUT``, ``# NBVAL_SKIP`` or their cell tags)."""
    import re

    from nbval.plugin import coalesce_streams, find_comment_markers, find_metadata_tags

    options = dict(find_comment_markers(cell.source)) | dict(find_metadata_tags(cell.metadata))
    if options.get("skip") or options.get("check") is False:
        return {}
    out = {}
    skip = {"metadata", "traceback", "execution_count", "output_type", "name", "image/png", "image/jpeg"}
    for o in coalesce_streams([nbformat.from_dict(dict(x)) for x in cell.get("outputs", [])]):
        items = [(o.name, o.text)] if o.output_type == "stream" else list(o.get("data", {}).items())
        if o.output_type == "error":
            items = [("ename", o.ename), ("evalue", o.evalue)]
        for key, text in items:
            if key in skip or not isinstance(text, str):
                continue
            for regex, replace in patterns:
                text = re.sub(regex, replace, text)
            out.setdefault(key, []).append(text)
    return out


def differing_cells(committed: Path, executed: Path) -> list[str]:
    """Unified diffs of the code cells whose compared text (:func:`_compared_text`) differs between two copies
    of one notebook, each headed with nbval's cell number (code cells counted from 0)."""
    import difflib

    from nbval.plugin import get_sanitize_patterns

    patterns = get_sanitize_patterns((ROOT / "tests" / "nbval_sanitize.cfg").read_text(encoding="utf-8"))
    ref = [c for c in nbformat.read(committed, as_version=4).cells if c.cell_type == "code"]
    new = [c for c in nbformat.read(executed, as_version=4).cells if c.cell_type == "code"]
    new = [c for c in new if "injected-parameters" not in c.metadata.get("tags", [])]
    diffs = []
    for i, (a, b) in enumerate(zip(ref, new)):
        ta, tb = _compared_text(a, patterns), _compared_text(b, patterns)
        if ta == tb:
            continue
        lines = []
        for key in sorted(set(ta) | set(tb)):
            old, now = "".join(ta.get(key, [])), "".join(tb.get(key, []))
            if old != now:
                lines += difflib.unified_diff(
                    old.splitlines(), now.splitlines(), f"committed {key}", f"executed {key}", lineterm="", n=0
                )
        diffs.append(f"{committed.name} cell {i}:\n" + "\n".join(lines))
    return diffs


def cmd_diff(names, mode: str, jobs=None) -> int:
    """Execute the committed notebooks at the thesis's parameters with their kernels rounding ``mode`` into
    build/rounding-<mode>/ (figures and records there too; ch07 reads a copy of the thesis run's records) and
    print every cell whose compared text differs from the committed notebook's. Returns 1 if any differs."""
    import shutil

    sys.path.insert(0, str(Path(__file__).resolve().parent))
    import rounding

    from drillcore.repro import runs

    todo = stems(names)
    out_dir = ROOT / "build" / f"rounding-{mode}"
    shutil.rmtree(out_dir, ignore_errors=True)
    (out_dir / "figures").mkdir(parents=True)
    (out_dir / "results").mkdir(parents=True)
    for p in sorted(runs.thesis_results_dir().glob("*.json")):
        shutil.copy2(p, out_dir / "results" / p.name)  # ch07 reads the other chapters' records
    env = rounding.environment(mode, {})
    env.update(DRILLCORE_FIGURES=str(out_dir / "figures"), DRILLCORE_RESULTS=str(out_dir / "results"))
    jobs = jobs or max(1, min(2, os.cpu_count() or 1))
    diffs, failed = [], []
    print(f"executing {len(todo)} notebooks rounding {mode}, {jobs} at a time, into {out_dir.relative_to(ROOT)}/")
    tasks = [
        (stem, NB_DIR / f"{stem}.ipynb", out_dir / f"{stem}.ipynb", env, out_dir / f"{stem}.log", False, None)
        for stem in todo
    ]
    for stem, error, _ in run_pool(tasks, jobs):
        if error:
            failed.append(stem)
            print(f"{stem} FAILED rounding {mode}:\n{error[-3000:]}")
            continue
        d = differing_cells(NB_DIR / f"{stem}.ipynb", out_dir / f"{stem}.ipynb")
        diffs += d
        print(f"  {stem}: {len(d)} cell(s) differ" if d else f"  {stem}: same text", flush=True)
    for d in diffs:
        print("\n" + d)
    print(f"\n{len(diffs)} cell(s) differ rounding {mode}" + (f"; failed: {', '.join(failed)}" if failed else ""))
    return 1 if diffs or failed else 0


def cmd_check():
    bad = []
    for stem in stems(None):
        want = _twin_cells(parse_percent((SRC_DIR / f"{stem}.py").read_text(encoding="utf-8")))
        path = NB_DIR / f"{stem}.ipynb"
        if not path.exists():
            bad.append(f"{path.name} is missing (run make notebooks)")
            continue
        nb = nbformat.read(path, as_version=4)
        have = _twin_cells(nb.cells)
        if have != want:
            bad.append(f"{path.name} differs from src/{stem}.py (run make notebooks)")
    for b in bad:
        print(b)
    return 1 if bad else 0


def main(argv):
    import argparse

    ap = argparse.ArgumentParser(
        prog="tools/nb.py",
        description=__doc__.split("\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="\n".join(__doc__.split("\n")[1:]),
    )
    sub = ap.add_subparsers(dest="cmd", required=True, metavar="{build,run,refresh,check,diff}")
    for name, what in (
        ("build", "notebooks/src/<stem>.py -> notebooks/<stem>.ipynb (outputs dropped)"),
        ("run", "execute the notebooks at the thesis's parameters (the thesis run)"),
        ("refresh", "build, then execute in place (the committed outputs)"),
    ):
        p = sub.add_parser(name, help=what, description=what)
        p.add_argument("names", nargs="*", help="notebook stems or paths (default: every chapter notebook)")
        if name != "build":
            p.add_argument("--jobs", type=int, default=None, help="notebooks at a time (default: 2)")
        if name == "run":
            p.add_argument(
                "--drill",
                default=None,
                metavar="FILE",
                help="a drill file (drills/<name>.toml): every chapter at that drill, into build/runs/<name>/",
            )
    sub.add_parser("check", help="fail if any notebook's cells differ from its text twin")
    what = "execute the committed notebooks rounding another way and show every cell whose text changes"
    p = sub.add_parser("diff", help=what, description=what)
    p.add_argument("names", nargs="*", help="notebook stems or paths (default: every chapter notebook)")
    p.add_argument("--rounding", default="downward", choices=("downward", "upward", "towardzero", "nearest"))
    p.add_argument("--jobs", type=int, default=None, help="notebooks at a time (default: 2)")
    args = ap.parse_args(argv)
    names = getattr(args, "names", [])
    unknown = [n for n in stems(names) if not (SRC_DIR / f"{n}.py").is_file()]
    if unknown:
        ap.error(f"no text twin notebooks/src/<stem>.py for: {', '.join(unknown)}")
    if getattr(args, "jobs", None) is not None and args.jobs < 1:
        ap.error(f"--jobs must be >= 1, got {args.jobs}")
    if args.cmd == "build":
        for stem in stems(names):
            print("built", build(stem).relative_to(ROOT))
    elif args.cmd == "run" and args.drill:
        if names:
            ap.error("--drill runs every chapter: give no notebook names")
        cmd_run_drill(args.drill, jobs=args.jobs)
    elif args.cmd == "run":
        cmd_run(names, jobs=args.jobs)
    elif args.cmd == "refresh":
        for stem in stems(names):
            build(stem)
        cmd_run(names, inplace=True, jobs=args.jobs)
    elif args.cmd == "check":
        return cmd_check()
    elif args.cmd == "diff":
        return cmd_diff(names, args.rounding, args.jobs)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
