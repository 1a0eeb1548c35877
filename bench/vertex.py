"""Speed of a vertex-stage inspection: a variable of a 10k-vertex sphere, warm, vs one transform-feedback draw.

The floor is the same instrumented vertex program, its attributes already in GL
buffers, run once with transform feedback and read back with plain moderngl on the
same context. Rounds are interleaved; the figure is the ratio of medians.

    python bench/vertex.py [--detail 71] [--reps 100]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
from perf import median, table

from shaderdbg.decode.encodings import ENCODINGS
from shaderdbg.instrument.plan import Probe, plan_capture
from shaderdbg.instrument.rewrite import instrument
from shaderdbg.pipeline.inspector import Inspector
from shaderdbg.pipeline.shader import load
from shaderdbg.pipeline.vertex import VARYINGS

VERT = Path(__file__).parent.parent / "tests" / "shaders" / "stage" / "gouraud.vert"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--detail", type=int, default=71, help="sphere rings (vertices ≈ 2·detail²)")
    ap.add_argument("--reps", type=int, default=100)
    ap.add_argument("--var", default="lambert")
    args = ap.parse_args(argv)
    insp = Inspector()
    kw = dict(vert=str(VERT), mesh="sphere", detail=args.detail, set={"u_light_dir": "0, 0, 1"})
    first = insp.inspect(None, args.var, **kw)
    count = len(first.states)

    # the floor: the very program the API compiled, buffers filled once, one transform + read
    vsh = load(str(VERT))
    inst = instrument(vsh.info, plan_capture(vsh.info, Probe(args.var)), ENCODINGS["bits"], stage="vertex")
    r = insp.renderer
    prog = r.program(inst.source, None, VARYINGS)
    ctx = r.ctx
    attrs = first.stage.mesh.attributes
    bufs = [(ctx.buffer(np.ascontiguousarray(a).tobytes()), f"{a.shape[1]}f", n) for n, a in attrs.items()
            if prog.get(n, None) is not None]
    vao = ctx.vertex_array(prog, bufs)
    out = ctx.buffer(reserve=count * len(VARYINGS) * 16)
    r.framebuffer((1, 1), ("u4",)).use()
    prog["u_light_dir"].value = (0.0, 0.0, 1.0)

    t_api, t_floor = [], []
    for _ in range(args.reps):
        t0 = time.perf_counter()
        insp.inspect(None, args.var, **kw)
        t1 = time.perf_counter()
        vao.transform(out, mode=ctx.POINTS, vertices=count)
        np.frombuffer(out.read(), np.uint32)
        t2 = time.perf_counter()
        t_api.append(t1 - t0)
        t_floor.append(t2 - t1)
    ratio = median(t_api) / median(t_floor)
    print(f"sphere of {count} vertices, variable {args.var}; {r.compiles} program(s) compiled")
    print(table(["", "median ms"], [("API, warm (scene resolved, buffers filled, decoded)", f"{median(t_api) * 1e3:.3f}"),
                                    ("floor: one transform feedback + read", f"{median(t_floor) * 1e3:.3f}")]))
    print(f"API / floor = {ratio:.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
