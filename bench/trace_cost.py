"""What a trace costs against the shader itself, on the slowest real-world shaders: compile time first.

Usage (from the repository root, with the project's venv):

    python bench/trace_cost.py SOURCE [SOURCE ...] [--candidates 40] [--slowest 10] [--timeout 120] [--json OUT]

A SOURCE is what ``bench/corpus.py`` reads (a folder or a git mirror of a public collection, fetched at
run time; nothing of it is written into the repository). The ``--candidates`` longest fragment shaders
are compiled as written (shaderdbg's translation of a Shadertoy or ES shader, not instrumented) and the
``--slowest`` of them by that compile are measured, each step in a fresh process with Mesa's shader
cache off (``MESA_SHADER_CACHE_DISABLE=true``), so every number is a cold compile:

- ``plain``: the program as written, linked and drawn once on a 1×1 frame with moderngl alone (llvmpipe
  compiles a program at its first draw, so the draw is part of the compile);
- ``traced``: the same for the program ``shaderdbg trace`` draws (by default: see ``instrument.focus``);
- ``all``: the same for the program ``shaderdbg trace --all`` draws (every statement recorded);
- ``inspect``: ``Inspector.inspect`` of the shader's output, end to end, 1×1 frame;
- ``trace``: ``Inspector.trace`` of one pixel, end to end (its compile, draws and decoding).

Printed per shader: the seconds of each and the ratios traced / plain, all / plain and trace / inspect,
and the functions the default trace left out.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

MODES = ("plain", "traced", "all", "inspect", "trace")


def one(mode: str, path: str) -> float:
    """Seconds of one step (see the module's docstring) on the shader at `path`, in this process."""
    import numpy as np

    from shaderdbg import resources
    from shaderdbg.instrument.focus import Focus
    from shaderdbg.instrument.trace import instrument_trace
    from shaderdbg.pipeline.inspector import default_inspector
    from shaderdbg.pipeline.shader import load, specialized
    from shaderdbg.scene.spec import SceneSpec

    gl = default_inspector()
    ctx = gl.renderer.ctx
    sh = load(path, "fragment")
    output = next((v.name for v in sh.info.variables if v.storage == "out" or v.param_mode == "out"), None)
    if mode == "inspect":
        t = time.perf_counter()
        gl.inspect(path, output, size=(1, 1), at=[(0, 0)])
        return time.perf_counter() - t
    if mode == "trace":
        t = time.perf_counter()
        gl.trace(path, at=[(0, 0)], size=(1, 1))
        return time.perf_counter() - t
    sh, _, _ = specialized(sh, SceneSpec(size=(1, 1)))
    if mode == "plain":
        source = sh.program_source
    else:
        inst, plan = instrument_trace(sh.info, storage=True, focus=Focus(everything=True) if mode == "all" else None)
        source = sh.preamble + inst.source
        if plan.choice is not None and plan.choice.left_out:
            print(f"LEFT {','.join(plan.choice.left_out)}")
    t = time.perf_counter()
    prog = ctx.program(vertex_shader=resources.glsl("fullscreen_vert"), fragment_shader=source)
    fbo = ctx.framebuffer(color_attachments=[ctx.texture((1, 1), 4, dtype="f4")])
    log = ctx.buffer(reserve=4 * 4096)
    log.bind_to_storage_buffer(0)
    fbo.use()
    vao = ctx.vertex_array(prog, [])
    vao.render(vertices=3)
    np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32)
    return time.perf_counter() - t


def measured(mode: str, path: str, timeout: float) -> float | None:
    """`one(mode, path)` in a fresh process, cold (Mesa's cache off); None when it failed or timed out."""
    env = {**os.environ, "MESA_SHADER_CACHE_DISABLE": "true"}
    try:
        done = subprocess.run([sys.executable, __file__, "--one", mode, path], capture_output=True, text=True,
                              timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        return None
    found = re.search(r"^SECONDS (\S+)$", done.stdout, re.M)
    left = re.search(r"^LEFT (\S+)$", done.stdout, re.M)
    if found is None:
        sys.stderr.write(f"  {mode} failed on {path}: {(done.stderr.strip().splitlines() or ['?'])[-1]}\n")
    if left is not None:
        LEFT_OUT[path] = left.group(1).split(",")
    return float(found.group(1)) if found else None


LEFT_OUT: dict[str, list[str]] = {}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--one", nargs=2, metavar=("MODE", "PATH"), help=argparse.SUPPRESS)   # a worker's step
    ap.add_argument("sources", nargs="*")
    for flag, default, what in (("--candidates", 40, "the longest shaders compiled as written"),
                                ("--slowest", 10, "how many of them, slowest first, are measured")):
        ap.add_argument(flag, type=int, default=default, help=what)
    ap.add_argument("--timeout", type=float, default=120.0, help="seconds per step")
    ap.add_argument("--json", help="write the numbers here")
    args = ap.parse_args()
    if args.one:
        print(f"SECONDS {one(*args.one):.4f}")
        return
    sys.path.insert(0, str(Path(__file__).parent))
    import corpus

    found = [(name, text) for spec in args.sources for name, stage, text in corpus.shaders(corpus.Source(spec))
             if stage == "fragment"]
    found.sort(key=lambda f: -len(f[1]))
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        paths = []
        for i, (name, text) in enumerate(found[:args.candidates]):
            path = Path(folder) / f"s{i}.frag"
            path.write_text(text)
            paths.append((name, str(path)))
        plain = [(measured("plain", p, args.timeout), name, p) for name, p in paths]
        print(f"{len(found)} fragment shaders; the {len(paths)} longest compiled as written "
              f"({sum(s is None for s, _, _ in plain)} failed)", file=sys.stderr)
        slowest = sorted((r for r in plain if r[0] is not None), key=lambda r: -r[0])[:args.slowest]
        print(f"{'shader':<28} {'plain':>7} {'traced':>7} {'ratio':>6} {'all':>7} {'ratio':>6} "
              f"{'inspect':>8} {'trace':>7} {'ratio':>6}  left out")
        for seconds, name, path in slowest:
            row = {"shader": name, "plain": seconds, **{m: measured(m, path, args.timeout) for m in MODES[1:]}}
            row["left_out"] = LEFT_OUT.get(path, [])
            rows.append(row)

            def ratio(a, b):
                return f"{row[a] / row[b]:6.2f}" if row[a] and row[b] else "     -"

            def secs(m, w):
                return f"{row[m]:{w}.2f}" if row[m] is not None else f"{'-':>{w}}"
            print(f"{name[-28:]:<28} {secs('plain', 7)} {secs('traced', 7)} {ratio('traced', 'plain')} "
                  f"{secs('all', 7)} {ratio('all', 'plain')} {secs('inspect', 8)} {secs('trace', 7)} "
                  f"{ratio('trace', 'inspect')}  {len(row['left_out'])} functions", flush=True)
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
