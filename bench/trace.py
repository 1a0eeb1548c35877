"""Trace speed, as ratios measured in one run (warm: programs compiled and Mesa's disk cache warm).

    python bench/trace.py [--reps N]

- one pixel of blinn_phong traced (every step) vs one single-variable inspection of that pixel;
- the whole 64x64 frame traced vs one inspection of the whole frame;
- the log's size: bytes per step and per pixel, and the default capacities.
``shaderdbg check``'s cold time (Mesa's shader cache off) is measured by running
``MESA_SHADER_CACHE_DISABLE=true shaderdbg check --timings`` (see the README of bench/).
"""

from __future__ import annotations

import argparse
import statistics
import time

from shaderdbg.pipeline import Inspector
from shaderdbg.pipeline.tracer import FRAME_BUDGET_WORDS, PIXEL_CAPACITY


def medians_ms(a, b, reps: int) -> tuple[float, float]:
    """Medians of `a` and `b`, run alternately (so that load on the machine falls on both alike)."""
    a(), b()                               # warm: compile, JIT, buffers
    ta, tb = [], []
    for _ in range(reps):
        for fn, out in ((a, ta), (b, tb)):
            t = time.perf_counter()
            fn()
            out.append(time.perf_counter() - t)
    return statistics.median(ta) * 1e3, statistics.median(tb) * 1e3


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=50)
    args = ap.parse_args()
    gl = Inspector()
    renderer = gl.renderer.ctx.info["GL_RENDERER"]
    pixel = [(40, 40)]
    rows = []
    rows.append(("one pixel: trace (every step) / inspect (one variable)",
                 *medians_ms(lambda: gl.trace("blinn_phong", at=pixel).steps(*pixel[0]),
                             lambda: gl.inspect("blinn_phong", "n_dot_l", at=pixel), args.reps)))
    rows.append(("64x64 frame: trace / inspect", *medians_ms(lambda: gl.trace("blinn_phong").frame("n_dot_l"),
                                                             lambda: gl.inspect("blinn_phong", "n_dot_l"),
                                                             args.reps)))
    print(f"renderer: {renderer}; warm (programs compiled, Mesa's disk cache warm); medians of {args.reps}")
    for what, a, b in rows:
        print(f"{what:58s} {a:8.3f} ms / {b:8.3f} ms = {a / b:5.2f}x")
    t = gl.trace("blinn_phong", at=pixel)
    words = int(t.log.needed[0]) - 3
    steps = len(t.steps(*pixel[0]))
    print(f"log: blinn_phong's {steps} steps take {4 * words} bytes ({4 * words / steps:.1f} bytes a step: 4 + 4 per "
          f"component); default capacity {PIXEL_CAPACITY} words ({4 * PIXEL_CAPACITY // 1024} KiB) a pixel for "
          f"--at, a frame within {4 * FRAME_BUDGET_WORDS // 2**20} MiB")


if __name__ == "__main__":
    main()
