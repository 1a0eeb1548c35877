"""Several render workers (``worker.Worker``), each a process with its own GL context: jobs are handed out
as workers free up, and a worker lost to a crash or a hang is replaced by its own ``Worker``."""

from __future__ import annotations

import queue
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ThreadPoolExecutor, as_completed

from .worker import DEFAULT_TIMEOUT, Worker


class WorkerPool:
    """`jobs` workers, started at once (their contexts are made side by side).

    Args:
        jobs: how many worker processes.
        renderer: "llvmpipe", "softpipe" or None (see ``render.context``).
        timeout: each worker's default seconds per request.
    """

    def __init__(self, jobs: int, renderer: str | None = None, timeout: float = DEFAULT_TIMEOUT):
        self.workers = [Worker(renderer, timeout) for _ in range(max(1, jobs))]
        self._free: queue.SimpleQueue[Worker] = queue.SimpleQueue()
        for w in self.workers:
            w.start()
            self._free.put(w)

    def run(self, job: Callable, items: Iterable) -> Iterator[tuple[int, object]]:
        """``job(worker, item)`` for each item on the first free worker; (index, result) as each finishes.

        An exception of a job is raised here, when its result is reached.
        """
        def on_free(item):
            w = self._free.get()
            try:
                return job(w, item)
            finally:
                self._free.put(w)

        ex = ThreadPoolExecutor(max_workers=len(self.workers), thread_name_prefix="shaderdbg-pool")
        try:
            futures = {ex.submit(on_free, item): i for i, item in enumerate(items)}
            for f in as_completed(futures):
                yield futures[f], f.result()
        finally:
            ex.shutdown(wait=False, cancel_futures=True)    # stopped early (an error, ^C): start no more

    def close(self) -> None:
        """Stop every worker process."""
        for w in self.workers:
            w.close()

    def __enter__(self) -> WorkerPool:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
