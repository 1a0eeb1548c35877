"""Speed against accuracy: every encoding × frame size × bundled variable, timed warm (compile out and in) and measured against the exact bits."""

from __future__ import annotations

import csv
import os
import statistics
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from .. import render
from ..compare.verdict import ulp_distance
from ..decode.encodings import ENCODINGS
from ..pipeline.inspector import Inspector

SHADER = "blinn_phong"
#: the bundled variables measured, each with the range rgba8 maps onto 0..255 for it
VARIABLES: tuple[tuple[str, tuple[float, float]], ...] = (
    ("diffuse", (0.0, 1.0)),         # vec3 in [0, 0.8]
    ("half_vector", (-1.0, 1.0)),    # a unit vec3
    ("spec_power", (0.0, 1.0)),      # pow(n·h, 32): down to ~1e-30, where only relative steps hold
)
SIZES = ((1, 1), (16, 16), (64, 64), (256, 256), (1024, 1024))
#: Mesa's on-disk shader cache is off where this variable says so when the context is made
DISK_CACHE_ENV = "MESA_SHADER_CACHE_DISABLE"
QUICK_SIZES = ((1, 1), (64, 64), (256, 256))


@dataclass
class BenchRow:
    """One encoding at one size for one variable.

    Attributes:
        warm_ms: median time of one ``Inspector.inspect``, the program already compiled.
        compile_ms: the same with the program cache emptied before each call (compile, link,
            llvmpipe's JIT and the first draw in).
        max_abs, mean_abs: absolute error against the exact value (``bits``), over ok pixel-components.
        max_ulp, mean_ulp: the same in float32 ULPs.
        flagged: pixel-components the encoding flagged.
    """

    encoding: str
    width: int
    height: int
    variable: str
    warm_ms: float
    compile_ms: float
    max_abs: float
    mean_abs: float
    max_ulp: float
    mean_ulp: float
    flagged: int
    values: int


def disk_cache_off() -> str:
    """Turn Mesa's on-disk shader cache off, if this process's context is not made yet, so that
    compile-in times are compiles, not cache hits.

    Returns:
        "off" or "on": the cache for the process's context (Mesa reads the variable when the
        context is made; a context made before keeps what the variable said then).
    """
    if not render.context_made():
        os.environ[DISK_CACHE_ENV] = "true"
    return "off" if os.environ.get(DISK_CACHE_ENV, "").strip().lower() in ("1", "true", "yes") else "on"


def plan(sizes=SIZES, variables=VARIABLES, encodings=None) -> list[tuple]:
    """The (variable, range, size, encoding) runs of a bench, in order."""
    names = list(encodings or ENCODINGS)
    return [(v, rng, size, e) for size in sizes for v, rng in variables for e in names]


def reps_for(size: tuple[int, int], quick: bool = False) -> tuple[int, int]:
    """(warm, compile-in) repetitions: many for small frames, a few for large ones."""
    pixels = size[0] * size[1]
    warm = max(5, min(25, 200_000 // pixels))
    return (max(3, warm // 3), 2) if quick else (warm, max(3, min(5, warm // 4)))


def run(sizes=SIZES, variables=VARIABLES, encodings=None, quick: bool = False,
        inspector: Inspector | None = None, progress=None) -> list[BenchRow]:
    """Measure every encoding × size × variable.

    The encodings of one (size, variable) are timed round-robin, one call each per round
    with the order rotating, so that a change in the machine's load falls on all alike.

    Args:
        sizes: (W, H) frames, on the bundled shader's default scene.
        variables: (name, rgba8 range) pairs.
        encodings: names; default all.
        quick: fewer repetitions.
        inspector: the Inspector to time (default a fresh one: one context, its own cache).
        progress: called as progress(description, runs done) after each (size, variable).

    Returns:
        One BenchRow per run, in ``plan`` order.
    """
    inspector = inspector or Inspector()
    names = list(encodings or ENCODINGS)
    rows = []
    for size in sizes:
        warm_reps, compile_reps = reps_for(size, quick)
        for variable, rng in variables:
            calls = {e: _call(inspector, variable, size, e, rng) for e in names}
            ref = inspector.inspect(SHADER, variable, size=size, encoding="bits")
            first = {e: call() for e, call in calls.items()}          # compile, JIT, first draw: not timed
            warm = _round_robin(calls, warm_reps)
            compiled = _round_robin(calls, compile_reps, before=inspector.renderer.forget_programs)
            rows += [_row(e, size, variable, warm[e], compiled[e], ref, first[e]) for e in names]
            if progress is not None:
                progress(f"{size[0]}x{size[1]} {variable}", len(names))
    return rows


def _call(inspector: Inspector, variable: str, size, name: str, rng):
    kw = {"size": size, "encoding": name, "range": rng if name == "rgba8" else None}
    return lambda: inspector.inspect(SHADER, variable, **kw)


def _round_robin(calls: dict, reps: int, before=None) -> dict[str, float]:
    """Median ms per call of each, timed one call per round, the order rotating each round."""
    times = {name: [] for name in calls}
    order = list(calls)
    for i in range(reps):
        for name in order[i % len(order):] + order[:i % len(order)]:
            if before is not None:
                before()
            t = time.perf_counter()
            calls[name]()
            times[name].append(time.perf_counter() - t)
    return {name: statistics.median(ts) * 1e3 for name, ts in times.items()}


def _row(name: str, size, variable: str, warm: float, compiled: float, ref, insp) -> BenchRow:
    """Errors of one inspection against the exact one, over the ok pixels' components."""
    ok = ref.states == 0
    want, got = ref.values[ok].astype(np.float64), insp.values[ok].astype(np.float64)
    with np.errstate(invalid="ignore"):
        err = np.where(np.isnan(want) & np.isnan(got), 0.0, np.abs(got - want))
    ulp = ulp_distance(got, want)
    return BenchRow(name, size[0], size[1], variable, warm, compiled, float(err.max()), float(err.mean()),
                    float(ulp.max()), float(ulp.mean()), int(np.count_nonzero(insp.frame.flags)), int(err.size))


def summary(rows: list[BenchRow]) -> list[dict]:
    """One entry per (encoding, size) over the variables: mean times, the worst max error and
    the mean of the mean errors, the flags; and whether it sits on its size's Pareto front
    (no other encoding at that size is both faster, warm, and no less accurate in max ULP)."""
    groups: dict[tuple, list[BenchRow]] = {}
    for r in rows:
        groups.setdefault((r.encoding, r.width, r.height), []).append(r)
    out = []
    for (name, w, h), rs in groups.items():
        out.append({"encoding": name, "width": w, "height": h,
                    "warm_ms": statistics.mean(r.warm_ms for r in rs),
                    "compile_ms": statistics.mean(r.compile_ms for r in rs),
                    "max_abs": max(r.max_abs for r in rs), "mean_abs": statistics.mean(r.mean_abs for r in rs),
                    "max_ulp": max(r.max_ulp for r in rs), "mean_ulp": statistics.mean(r.mean_ulp for r in rs),
                    "flagged": sum(r.flagged for r in rs)})
    for entry in out:
        rivals = [o for o in out if (o["width"], o["height"]) == (entry["width"], entry["height"])]
        entry["pareto"] = not any(_dominates(o, entry, "max_ulp") for o in rivals)
        entry["pareto_abs"] = not any(_dominates(o, entry, "max_abs") for o in rivals)
    return out


def _dominates(a: dict, b: dict, error: str) -> bool:
    no_worse = a["warm_ms"] <= b["warm_ms"] and a[error] <= b[error]
    return no_worse and (a["warm_ms"] < b["warm_ms"] or a[error] < b[error])


def write_csv(rows: list[BenchRow], path: str | Path) -> Path:
    """Every row, one line per encoding × size × variable.

    Returns:
        The path written.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(BenchRow.__dataclass_fields__))
        writer.writeheader()
        for r in rows:
            writer.writerow(asdict(r))
    return path
