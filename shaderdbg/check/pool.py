"""`shaderdbg check --jobs N`: the shaders split over worker processes, each with its own GL context.

llvmpipe compiles a program to machine code at its first draw, one at a time per
process; on a machine without Mesa's shader cache filled that is most of a check's
time, so N processes on N cores take about 1/N of it.
"""

from __future__ import annotations

import multiprocessing
import queue as queues
import time

from ..errors import ShaderDbgError
from ..pipeline.inspector import Inspector
from .run import Checker, Progress, as_target
from .steps import named_steps
from .targets import Target, probe_scenes, stages_of
from .verdicts import ShaderCheck, Timings

_SUMMED = ("link", "jit", "draw", "readback", "paper", "programs", "inspections")


def _work(index: int, group: list, renderer: str | None, fail_fast: bool, timed: bool, out,
          precision: str | None = None) -> None:
    """A worker: check its group and send ("tick", …) messages, then ("done", …) or ("error", …)."""
    def tick(done: int, total: int, what: str) -> None:
        out.put(("tick", index, done, what))
    timings = Timings() if timed else None
    try:
        checks = Checker(Inspector(renderer), tick, timings, fail_fast, precision).run(group)
    except ShaderDbgError:
        out.put(("error", index, None, None))
        return
    except BaseException:               # a bug: run it again in the parent to see the traceback
        out.put(("error", index, None, None))
        raise
    out.put(("done", index, checks, timings))


#: what compiling a program costs in inspections (llvmpipe without its shader cache: ~80 ms against ~1.5 ms)
PROGRAM_WEIGHT = 50


def _weight(target: Target) -> tuple[int, int]:
    """(balancing weight, inspections) of a target: its programs (one per step) and inspections."""
    steps = named_steps(target.name, stages_of(target))
    inspections = sum(s.runs for s in steps) * len(probe_scenes(target.name))
    return PROGRAM_WEIGHT * len(steps) + inspections, inspections


def _groups(targets: list, weights: list[int], jobs: int) -> list[list[int]]:
    """Target indices split into `jobs` groups of about equal weight (largest first)."""
    groups: list[list[int]] = [[] for _ in range(jobs)]
    loads = [0] * jobs
    for i in sorted(range(len(targets)), key=lambda i: -weights[i]):
        g = loads.index(min(loads))
        groups[g].append(i)
        loads[g] += weights[i]
    return [sorted(g) for g in groups if g]


def run(targets: list, jobs: int, renderer: str | None = None,
        progress: Progress | None = None, timings: Timings | None = None,
        fail_fast: bool = False, precision: str | None = None) -> list[ShaderCheck]:
    """Check targets (``Target``s, or (shader, against) pairs) in `jobs` worker processes; results in their order.

    Timings are summed over the workers (their parts can add up to more than the
    wall time, which is ``total``).

    Raises:
        ShaderDbgError: as ``Checker.run`` would (the failing group is run again here to raise it).
    """
    t0 = time.perf_counter()
    targets = [as_target(t) for t in targets]
    weights, sizes = zip(*[_weight(t) for t in targets])     # also checks every name first
    groups = _groups(targets, list(weights), max(1, jobs))
    ctx = multiprocessing.get_context("spawn")         # a forked GL context is not safe
    out = ctx.Queue()
    workers = [ctx.Process(target=_work, args=(i, [targets[j] for j in g], renderer, fail_fast,
                                               timings is not None, out, precision), daemon=True)
               for i, g in enumerate(groups)]
    for w in workers:
        w.start()
    done, results, failed = [0] * len(groups), {}, []
    total = sum(sizes)
    while len(results) + len(failed) < len(groups):
        try:
            kind, index, a, b = out.get(timeout=0.5)
        except queues.Empty:
            if not any(w.is_alive() for w in workers) and out.empty():
                failed += [i for i in range(len(groups)) if i not in results and i not in failed]
            continue
        if kind == "tick":
            done[index] = a
            if progress is not None:
                progress(sum(done), total, b)
        elif kind == "done":
            results[index] = (a, b)
        else:
            failed.append(index)
    for w in workers:
        w.join()
    for i in failed:         # raise the worker's error here, where the CLI can report it
        results[i] = (Checker(Inspector(renderer), fail_fast=fail_fast, precision=precision).run(
            [targets[j] for j in groups[i]]),
                      Timings())
    by_target = {}
    for i, g in enumerate(groups):
        checks, worker_timings = results[i]
        by_target.update(zip(g, checks))
        if timings is not None:
            for key in _SUMMED:
                setattr(timings, key, getattr(timings, key) + getattr(worker_timings, key))
    if timings is not None:
        timings.total += time.perf_counter() - t0
    return [by_target[i] for i in range(len(targets))]
