"""Where the chunks of a sweep run: serially, on a reused local process pool, or on a dask client."""

from __future__ import annotations

import os
import time

__all__ = ["execute"]


def _mp_context():
    import multiprocessing as mp

    return mp.get_context("forkserver" if "forkserver" in mp.get_all_start_methods() else "spawn")


def execute(fn, tasks, client, workers, on_done):
    """Run ``fn`` over ``tasks`` (a dict index -> task) serially, on a process pool or a dask client;
    ``on_done(index, result)`` in the main process as each finishes (any order)."""
    if not tasks:
        return
    if client is not None:
        from distributed import as_completed

        futs = client.map(fn, list(tasks.values()), pure=False)
        index = {f.key: i for f, i in zip(futs, tasks)}
        for fut, result in as_completed(futs, with_results=True):
            on_done(index[fut.key], result)
        return
    if workers == 1:
        for i, t in tasks.items():
            on_done(i, fn(t))
        return
    from concurrent.futures import as_completed

    ex = _pool(workers)
    futs = {ex.submit(fn, t): i for i, t in tasks.items()}
    try:
        for fut in as_completed(futs):
            on_done(futs[fut], fut.result())
    except BaseException:
        for f in futs:
            f.cancel()
        raise


_POOLS: dict = {}


def _watch_parent(pid: int):
    """In a pool worker: exit when the sweeping process ``pid`` is gone (killed), instead of idling forever."""
    import threading

    def watch():
        while True:
            time.sleep(1.0)
            try:
                os.kill(pid, 0)
            except ProcessLookupError:
                os._exit(1)
            except PermissionError:
                pass

    threading.Thread(target=watch, daemon=True).start()


def _pool(workers: int):
    """The process pool of ``workers`` processes, started once and reused by later sweeps (the workers' imports
    and numba's kernel loading are paid once); shut down at exit or when it broke."""
    import atexit
    from concurrent.futures import ProcessPoolExecutor

    ex = _POOLS.get(workers)
    if ex is None or getattr(ex, "_broken", False) or getattr(ex, "_shutdown_thread", False):
        ex = _POOLS[workers] = ProcessPoolExecutor(
            max_workers=workers, mp_context=_mp_context(), initializer=_watch_parent, initargs=(os.getpid(),)
        )
        atexit.register(ex.shutdown, wait=True, cancel_futures=True)
    return ex
