"""Speed of the assertion helpers: 200 assertions on one warm session vs bare inspections.

Each round runs one `assert_var` and one `Inspector.inspect` with the same probe and
scene, interleaved so drift hits both; the figure is the ratio of medians
(target: assertion ≤ 1.2× inspection).

    python bench/asserts.py [--n 200]
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np
from perf import median, table

from shaderdbg.pipeline.inspector import Inspector
from shaderdbg.testing import assert_var

TARGET = 1.2
SHADER = "blinn_phong"


def cases(n: int):
    """n (variable, scene, expected) triples: n_dot_l for normals at several angles, expected in numpy."""
    light = np.array([2.0, 2.0, 4.0])
    for i in range(n):
        angle = np.pi * i / n
        normal = np.array([np.cos(angle), 0.0, np.sin(angle)])
        scene = {"v_normal": ",".join(f"{c:.6f}" for c in normal), "v_position": "0, 0, 0"}
        n32 = np.array([float(c) for c in scene["v_normal"].split(",")])
        expected = max(float(np.dot(n32 / np.linalg.norm(n32), light / np.linalg.norm(light))), 0.0)
        yield "n_dot_l", scene, expected


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=200, help="assertions (and inspections) measured")
    args = ap.parse_args(argv)
    insp = Inspector()
    work = list(cases(args.n))
    for var, scene, expected in work[:5]:          # warm-up: program compiled, caches filled
        assert_var(SHADER, var, expected, set=scene, atol=1e-6, inspector=insp)
    t_assert, t_inspect = [], []
    for var, scene, expected in work:
        t0 = time.perf_counter()
        assert_var(SHADER, var, expected, set=scene, atol=1e-6, inspector=insp)
        t1 = time.perf_counter()
        insp.inspect(SHADER, var, set=scene)
        t2 = time.perf_counter()
        t_assert.append(t1 - t0)
        t_inspect.append(t2 - t1)
    ratio = median(t_assert) / median(t_inspect)
    print(table(["", "median ms", "total s"],
                [("assert_var", f"{median(t_assert) * 1e3:.3f}", f"{sum(t_assert):.3f}"),
                 ("Inspector.inspect", f"{median(t_inspect) * 1e3:.3f}", f"{sum(t_inspect):.3f}")]))
    print(f"{args.n} assertions, {insp.renderer.compiles} program(s) compiled; "
          f"assert / inspect = {ratio:.2f}x (target <= {TARGET}x: {'holds' if ratio <= TARGET else 'MISSES'})")
    return 0 if ratio <= TARGET else 1


if __name__ == "__main__":
    sys.exit(main())
