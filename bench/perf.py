"""Performance targets of shaderdbg, each measured as a ratio against a floor taken in the same run.

    .venv/bin/python bench/perf.py [warm|cold|memory|all] [options]

warm    One inspection of one variable (default ``diffuse``) of the bundled
        ``blinn_phong`` shader at its default 64x64 scene, through
        ``Inspector.inspect``:
          * api warm  - the program is already in the Renderer's cache;
          * api fresh - the program cache is emptied (programs released) before
                        every call, so each call compiles and links again;
        against the raw moderngl floor on the same context, with the SAME
        instrumented source (built by ``shaderdbg.instrument.instrument`` exactly as
        ``session.py`` does, and checked against the Renderer's cache), the same
        uniforms and input textures, a full-screen triangle and the same readback:
          * floor compile   - ctx.program + vertex_array + uniforms + draw + read;
          * floor draw+read - the program already built: uniforms + draw + read.
        All four are interleaved round by round (rotating the order); medians.
        Target: api warm <= 1.5x floor (with compile).
cold    ``.venv/bin/shaderdbg inspect diffuse`` as a subprocess, end to end,
        against ``python -c "import moderngl; moderngl.create_context(standalone=True,
        backend='egl')"``; interleaved, medians of 5. Target <= 3x. Then where the
        CLI's time goes: ``-X importtime`` of ``import shaderdbg.cli`` (self time per
        top-level package) and a timed replay of the CLI's phases in a fresh process
        (startup, imports, context, parse, scene+instrument, compile, first
        draw/read, report printing, exit).
memory  RSS growth over 1,000 warm inspections cycling through every inspectable
        variable of blinn_phong (after a warm-up that compiles them all). Target <= 5 MB.

Options: --reps N (warm rounds, default 200), --cold-reps N (default 5),
--var NAME (warm variable), --inspections N (memory, default 1000),
--no-mesa-cache (sets MESA_SHADER_CACHE_DISABLE=true here and in subprocesses),
--json FILE (write every number), --profile (cProfile of the warm API call).

The script only reads shaderdbg: "api fresh" empties the program cache with
``Renderer.forget_programs()``, and the source check looks the floor's program up in it.
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import re
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent
SHADER = "blinn_phong"
WARM_TARGET, COLD_TARGET, MEMORY_TARGET_MB = 1.5, 3.0, 5.0
FLOOR_CODE = "import moderngl; moderngl.create_context(standalone=True, backend='egl')"


# --------------------------------------------------------------------------- helpers

def ms(seconds: float) -> str:
    return f"{seconds * 1e3:8.3f}"


def median(xs):
    return statistics.median(xs) if xs else float("nan")


def quantile(xs, q):
    if not xs:
        return float("nan")
    s = sorted(xs)
    return s[min(len(s) - 1, max(0, int(round(q * (len(s) - 1)))))]


def table(headers, rows) -> str:
    cells = [[str(h) for h in headers]] + [[str(c) for c in r] for r in rows]
    widths = [max(len(r[i]) for r in cells) for i in range(len(headers))]
    line = lambda r: "  ".join(c.rjust(w) if i else c.ljust(w) for i, (c, w) in enumerate(zip(r, widths)))
    return "\n".join([line(cells[0]), "  ".join("-" * w for w in widths)] + [line(r) for r in cells[1:]])


def verdict(value, target) -> str:
    return "holds" if value <= target else "MISSES"


def rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def header(title: str) -> None:
    print(f"\n=== {title} " + "=" * max(0, 72 - len(title)))


# --------------------------------------------------------------------------- warm

class Floor:
    """The same instrumented program, drawn and read back with plain moderngl calls."""

    def __init__(self, ctx, vertex: str, fragment: str, uniforms: dict, textures: dict, size, n_values: int):
        import moderngl
        import numpy as np
        self.np, self.mgl = np, moderngl
        self.ctx, self.vertex, self.fragment = ctx, vertex, fragment
        self.uniforms = uniforms            # GL name -> value
        self.n_values = n_values            # value targets read after the meta target
        self.textures = {}                  # sampler name -> texture, made once
        for name, (data, nearest) in textures.items():
            h, w = data.shape[:2]
            if nearest:
                kind = data.dtype.kind
                dtype = {"f": "f4", "i": "i4"}.get(kind, "u4")
                arr = data.astype({"f4": np.float32, "i4": np.int32, "u4": np.uint32}[dtype])
                tex = ctx.texture((w, h), data.shape[2], np.ascontiguousarray(arr).tobytes(), dtype=dtype)
                tex.filter = (ctx.NEAREST, ctx.NEAREST)
            else:
                tex = ctx.texture((w, h), 4, np.ascontiguousarray(data, dtype=np.uint8).tobytes())
                tex.filter = (ctx.LINEAR, ctx.LINEAR)
            self.textures[name] = tex
        targets = [ctx.texture(size, 4, dtype="u4")] + [ctx.texture(size, 4, dtype="f4") for _ in range(4)]
        self.fbo = ctx.framebuffer(color_attachments=targets)
        self.prog = ctx.program(vertex_shader=vertex, fragment_shader=fragment)
        self.vao = ctx.vertex_array(self.prog, [])

    def _draw_read(self, prog, vao):
        np = self.np
        for name, value in self.uniforms.items():
            member = prog.get(name, None)
            if member is not None:
                member.value = value
        for unit, (name, tex) in enumerate(self.textures.items()):
            member = prog.get(name, None)
            if member is not None:
                member.value = unit
                tex.use(location=unit)
        self.fbo.use()
        vao.render(mode=self.mgl.TRIANGLES, vertices=3)
        w, h = self.fbo.size
        out = [np.frombuffer(self.fbo.read(components=4, attachment=0, dtype="u4"), np.uint32).reshape(h, w, 4)]
        for i in range(self.n_values):
            out.append(np.frombuffer(self.fbo.read(components=4, attachment=1 + i, dtype="f4"),
                                     np.float32).reshape(h, w, 4))
        return out

    def draw_read(self) -> float:
        t = time.perf_counter()
        self._draw_read(self.prog, self.vao)
        return time.perf_counter() - t

    def compile_draw_read(self) -> float:
        t = time.perf_counter()
        prog = self.ctx.program(vertex_shader=self.vertex, fragment_shader=self.fragment)
        vao = self.ctx.vertex_array(prog, [])
        self._draw_read(prog, vao)
        dt = time.perf_counter() - t
        vao.release()
        prog.release()
        return dt

    def frame(self):
        return self._draw_read(self.prog, self.vao)


def _instrumented(variable: str):
    """The instrumented source and scene, built exactly as Inspector.inspect builds them."""
    from shaderdbg.decode.encodings import encoding
    from shaderdbg.instrument.plan import Probe, plan_capture
    from shaderdbg.instrument.rewrite import instrument
    from shaderdbg.pipeline.shader import load
    from shaderdbg.scene.spec import SceneSpec, resolve
    sh = load(SHADER)
    enc = encoding("float32")
    spec = SceneSpec({}, {}, {}, {}, sh.default_scene.size).merged_over(sh.default_scene)
    scene = resolve(sh.info, spec)
    plan = plan_capture(sh.info, Probe(variable, None, None, None))
    inst = instrument(sh.info, plan, enc, scene.swept_paths)
    return sh, scene, inst


def _floor_inputs(scene, inst):
    """Uniforms and textures as session._run gives them (GL names, flat values)."""
    import numpy as np
    uniforms = {"_sdbg_hit": inst.plan.probe.hit or 0}
    textures = {}
    for path, b in scene.bindings.items():
        if b.swept:
            textures[inst.swept[path]] = (b.value, True)
        elif b.value is not None:
            if path in inst.held:
                name = inst.held[path]
            else:
                root = re.split(r"[.\[]", path, maxsplit=1)[0]
                name = inst.renamed.get(root, root) + path[len(root):]
            items = [bool(v) if b.value.dtype == np.bool_ else v.item() for v in b.value]
            uniforms[name] = items[0] if len(items) == 1 else tuple(items)
    for name, (_, pixels) in scene.textures.items():
        textures[name] = (pixels, False)
    return uniforms, textures


def bench_warm(args) -> dict:
    import numpy as np

    from shaderdbg import render, resources
    from shaderdbg.pipeline.inspector import Inspector
    header(f"warm: Inspector.inspect('{SHADER}', '{args.var}') vs raw moderngl, same context")
    ctx = render.context()
    insp = Inspector()
    first = insp.inspect(SHADER, args.var)
    r = insp.renderer
    assert r.ctx is ctx

    sh, scene, inst = _instrumented(args.var)
    vertex = resources.glsl("fullscreen_vert")
    cached = getattr(r, "_programs", {})
    same_source = (vertex, inst.source, ()) in cached if cached else None   # (vertex, fragment, varyings)
    uniforms, textures = _floor_inputs(scene, inst)
    gtype = first.gtype or inst.plan.declared_type
    n_values = -(-gtype.components // 4) if gtype else 0
    floor = Floor(ctx, vertex, inst.source, uniforms, textures, scene.size, n_values)

    # the floor must produce what the API decoded, or it is not the same work
    meta, *vals = floor.frame()
    raw = np.concatenate(vals, axis=-1)[..., : gtype.components] if vals else None
    same_frame = bool(raw is not None and np.array_equal(raw, first.values, equal_nan=True)
                      and np.array_equal(meta[..., 0], first.states))

    r.forget_programs()

    def api_warm():
        t = time.perf_counter()
        insp.inspect(SHADER, args.var)
        return time.perf_counter() - t

    def api_fresh():
        r.forget_programs()             # not timed: the next inspection compiles and links again
        before = r.compiles
        t = time.perf_counter()
        insp.inspect(SHADER, args.var)
        dt = time.perf_counter() - t
        compiles.append(r.compiles - before)
        return dt

    compiles: list[int] = []
    modes = {"api warm": api_warm, "api fresh": api_fresh,
             "floor compile": floor.compile_draw_read, "floor draw+read": floor.draw_read}
    names = list(modes)
    times = {n: [] for n in names}
    warmup = max(3, args.reps // 20)
    for i in range(warmup + args.reps):
        order = names[i % 4:] + names[:i % 4]
        for n in order:
            dt = modes[n]()
            if i >= warmup:
                times[n].append(dt)
    insp.inspect(SHADER, args.var)   # leave the program cached again

    med = {n: median(v) for n, v in times.items()}
    rows = [(n, ms(med[n]), ms(quantile(times[n], 0.1)), ms(quantile(times[n], 0.9)), ms(min(times[n])),
             len(times[n])) for n in names]
    print(table(["measurement", "median ms", "p10 ms", "p90 ms", "min ms", "n"], rows))
    ratios = {
        "api warm / floor compile": med["api warm"] / med["floor compile"],
        "api warm / floor draw+read": med["api warm"] / med["floor draw+read"],
        "api fresh / floor compile": med["api fresh"] / med["floor compile"],
        "api fresh / floor draw+read": med["api fresh"] / med["floor draw+read"],
    }
    print()
    print(table(["ratio (medians)", "value"], [(k, f"{v:.2f}x") for k, v in ratios.items()]))
    print(f"\nchecks: floor source == Renderer's cached source: {same_source}; "
          f"floor frame == API values/states: {same_frame}; "
          f"api fresh compiled once per call: {bool(compiles) and all(c == 1 for c in compiles)} "
          f"(cache emptied); "
          f"renderer: {render.describe(ctx)}; MESA_SHADER_CACHE_DISABLE={os.environ.get('MESA_SHADER_CACHE_DISABLE', '')!r}")
    print(f"overhead of the API over the draw+read floor: {ms(med['api warm'] - med['floor draw+read']).strip()} ms/call")
    r_warm = ratios["api warm / floor compile"]
    print(f"target api warm <= {WARM_TARGET}x floor (with compile): {r_warm:.2f}x -> {verdict(r_warm, WARM_TARGET)}")
    if args.profile:
        _profile_warm(insp, args.var)
    return {"medians_s": med, "ratios": ratios, "same_source": same_source, "same_frame": same_frame,
            "reps": args.reps, "target": WARM_TARGET, "holds": r_warm <= WARM_TARGET}


def _profile_warm(insp, var, calls: int = 300) -> None:
    """Per-call cumulative time of shaderdbg's own functions (cProfile: relative shares only)."""
    import cProfile
    import pstats
    pr = cProfile.Profile()
    pr.enable()
    for _ in range(calls):
        insp.inspect(SHADER, var)
    pr.disable()
    st = pstats.Stats(pr)
    rows = []
    for (file, line, func), (cc, nc, tt, ct, _) in st.stats.items():
        if "shaderdbg" in file or "moderngl" in file:
            rows.append((ct / calls, tt / calls, nc // calls, f"{Path(file).parent.name}/{Path(file).name}:{func}"))
    rows.sort(reverse=True)
    print(f"\ncProfile of {calls} warm calls (per call; profiler overhead inflates small functions):")
    print(table(["function", "cum ms", "self ms", "calls"],
                [(n, f"{c * 1e3:.3f}", f"{t * 1e3:.3f}", k) for c, t, k, n in rows[:18]]))


# --------------------------------------------------------------------------- cold

def _run_timed(cmd, env) -> float:
    t = time.perf_counter()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, cwd=ROOT)
    dt = time.perf_counter() - t
    if p.returncode != 0:
        raise SystemExit(f"{cmd} failed ({p.returncode}):\n{p.stderr.decode()[-2000:]}")
    return dt


_PHASE_HEAD = r"""
import time
T0 = time.time(); t = time.perf_counter(); out = {}
def mark(name):
    global t
    now = time.perf_counter(); out[name] = now - t; t = now
"""
_PHASE_TAIL = r"""
import json, sys
sys.stdout.write(json.dumps({"T0": T0, "T1": time.time(), "phases": out}) + "\n"); sys.stdout.flush()
"""
#: the CLI's work (`shaderdbg inspect diffuse`), phase by phase, without click
CLI_PHASES = _PHASE_HEAD + r"""
import shaderdbg.cli
mark("imports (import shaderdbg.cli)")
from shaderdbg import render, resources
from shaderdbg.report import data as report
from shaderdbg.decode import encoding
from shaderdbg.instrument import Probe, instrument, plan_capture
from shaderdbg.scene import SceneSpec, resolve
from shaderdbg.pipeline import Inspector, load
import moderngl
mark("import moderngl (lazy in render.context)")
ctx = render.context()
mark("context (EGL, llvmpipe)")
sh = load("blinn_phong"); default = sh.default_scene
mark("load + parse (tree-sitter) + scene toml")
spec = SceneSpec({}, {}, {}, {}, default.size).merged_over(default)
scene = resolve(sh.info, spec)
inst = instrument(sh.info, plan_capture(sh.info, Probe("diffuse")), encoding("float32"), scene.swept_paths)
mark("scene resolve + plan + instrument")
insp = Inspector()
insp.renderer.program(resources.glsl("fullscreen_vert"), inst.source)
mark("compile + link (ctx.program)")
result = insp.inspect("blinn_phong", "diffuse")
mark("inspect, program cached (1st draw: llvmpipe JIT)")
import os
from rich.console import Console
from shaderdbg.report import tables
with open(os.devnull, "w") as devnull:
    tables.print_inspection(Console(file=devnull, highlight=False, soft_wrap=False), result,
                            report.default_pixels(result.size))
mark("report printing (rich)")
""" + _PHASE_TAIL
FLOOR_PHASES = _PHASE_HEAD + r"""
import moderngl
mark("import moderngl (lazy in render.context)")
moderngl.create_context(standalone=True, backend='egl')
mark("context (EGL, llvmpipe)")
""" + _PHASE_TAIL
#: what-if experiments, NOT shaderdbg's behaviour: the console script's work (cli() in-process,
#: same argv and output) ending in os._exit (no interpreter finalization, no EGL teardown),
#: optionally with the modules the default `inspect` never uses stubbed out (PIL: heatmaps
#: only; rich.syntax: compile-error excerpts only) to price making those imports lazy
WHAT_IF = r"""
import os, sys, types
if {stub}:
    syn = types.ModuleType("rich.syntax"); syn.Syntax = None; sys.modules["rich.syntax"] = syn
    pil = types.ModuleType("PIL"); pil.__path__ = []; sys.modules["PIL"] = pil
    for sub in ("Image", "ImageDraw", "ImageFont"):
        m = types.ModuleType("PIL." + sub); setattr(pil, sub, m); sys.modules["PIL." + sub] = m
sys.argv = ["shaderdbg", "inspect", "diffuse"]
from shaderdbg.cli import cli
code = 0
try:
    cli()
except SystemExit as e:
    code = e.code or 0
sys.stdout.flush(); sys.stderr.flush()
os._exit(code)
"""
STARTUP, EXIT, TOTAL = "interpreter startup (spawn..first line)", "exit (GL/EGL teardown, interpreter)", "total"


def _phases(code: str, env, reps: int) -> dict[str, float]:
    runs = []
    for _ in range(reps):
        t_spawn = time.time()
        p = subprocess.run([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           env=env, cwd=ROOT)
        t_end = time.time()
        if p.returncode != 0:
            raise SystemExit(f"phase replay failed:\n{p.stderr.decode()[-2000:]}")
        d = json.loads(p.stdout.decode().strip().splitlines()[-1])
        runs.append({STARTUP: d["T0"] - t_spawn, **d["phases"], EXIT: t_end - d["T1"], TOTAL: t_end - t_spawn})
    return {k: median([r[k] for r in runs]) for k in runs[0]}


def _importtime(env, reps: int = 3):
    """Self time per top-level package and per module of `import shaderdbg.cli` (medians), and the sum."""
    per_pkg, per_mod, totals = [], [], []
    pat = re.compile(r"^import time:\s+(\d+) \|\s+(\d+) \| ( *)(\S+)")
    for _ in range(reps):
        p = subprocess.run([sys.executable, "-X", "importtime", "-c", "import shaderdbg.cli"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, cwd=ROOT)
        pkgs, mods = {}, {}
        for line in p.stderr.decode().splitlines():
            m = pat.match(line)
            if m:
                self_us, name = int(m.group(1)), m.group(4)
                top = name.split(".")[0]
                pkgs[top] = pkgs.get(top, 0) + self_us
                mods[name] = self_us
        per_pkg.append(pkgs)
        per_mod.append(mods)
        totals.append(sum(mods.values()))
    pkgs = {k: median([r.get(k, 0) for r in per_pkg]) for k in set().union(*per_pkg)}
    mods = {k: median([r.get(k, 0) for r in per_mod]) for k in set().union(*per_mod)}
    return median(totals), pkgs, mods


def _envs() -> dict[str, dict]:
    """The environment as it is, and one with a bytecode cache kept outside the tree.

    Where PYTHONDONTWRITEBYTECODE is set (as in this sandbox) an editable install has no
    .pyc for shaderdbg and every process compiles its sources; an installed wheel would
    have them. PYTHONPYCACHEPREFIX puts the cache in a temporary folder (not in shaderdbg/).
    """
    import tempfile
    as_is = dict(os.environ)
    cached = dict(os.environ)
    cached.pop("PYTHONDONTWRITEBYTECODE", None)
    cached["PYTHONPYCACHEPREFIX"] = tempfile.mkdtemp(prefix="shaderdbg-bench-pyc-")
    if as_is.get("PYTHONDONTWRITEBYTECODE") or as_is.get("PYTHONPYCACHEPREFIX"):
        return {"as is": as_is, "bytecode cached": cached}
    return {"as is": as_is}


def bench_cold(args) -> dict:
    import shutil
    header("cold: `shaderdbg inspect diffuse` subprocess vs python + moderngl context")
    envs = _envs()
    print("environments: " + "; ".join(
        f"{k}: PYTHONDONTWRITEBYTECODE={e.get('PYTHONDONTWRITEBYTECODE', '')!r} "
        f"PYTHONPYCACHEPREFIX={'<tmp>' if e.get('PYTHONPYCACHEPREFIX') else ''!r}" for k, e in envs.items()))
    cmds = {"cli": [str(BIN / "shaderdbg"), "inspect", "diffuse"],
            "floor": [sys.executable, "-c", FLOOR_CODE],
            "bare": [sys.executable, "-c", "pass"],
            "exit": [sys.executable, "-c", WHAT_IF.format(stub=False)],
            "exit+lazy": [sys.executable, "-c", WHAT_IF.format(stub=True)]}
    label = {"cli": "shaderdbg inspect diffuse", "floor": "python + moderngl context (floor)",
             "bare": "python -c pass (reference)",
             "exit": "what-if: same CLI, os._exit after flush",
             "exit+lazy": "what-if: + PIL, rich.syntax not imported"}
    jobs = [(e, c) for e in envs for c in cmds]
    for e, c in jobs:                # warm the page cache and the bytecode cache; not counted
        _run_timed(cmds[c], envs[e])
    times = {j: [] for j in jobs}
    for i in range(args.cold_reps):
        for e, c in (jobs if i % 2 == 0 else jobs[::-1]):
            times[(e, c)].append(_run_timed(cmds[c], envs[e]))
    med = {j: median(v) for j, v in times.items()}
    print(table(["environment", "command", "median ms", "min ms", "max ms", "n"],
                [(e, label[c], ms(med[(e, c)]), ms(min(v)), ms(max(v)), len(v)) for (e, c), v in times.items()]))
    out = {"medians_s": {f"{e}: {label[c]}": v for (e, c), v in med.items()}, "ratio": {}, "net_ratio": {}}
    print()
    for e in envs:
        ratio = med[(e, "cli")] / med[(e, "floor")]
        net = (med[(e, "cli")] - med[(e, "bare")]) / (med[(e, "floor")] - med[(e, "bare")])
        out["ratio"][e], out["net_ratio"][e] = ratio, net
        print(f"[{e}] cli / floor (medians): {ratio:.2f}x -> target <= {COLD_TARGET}x {verdict(ratio, COLD_TARGET)}"
              f"   (net of bare interpreter startup: {net:.2f}x)")

    for e in envs:
        print(f"[{e}] what-if ratios: " + ", ".join(
            f"{label[w][9:]}: {med[(e, w)] / med[(e, 'floor')]:.2f}x" for w in ("exit", "exit+lazy")))
    out["what_if_ratio"] = {f"{e}: {label[w]}": med[(e, w)] / med[(e, "floor")]
                            for e in envs for w in ("exit", "exit+lazy")}

    print(f"\nwhere the time goes: each phase replayed in a fresh process, medians of {args.cold_reps} "
          f"(the replay calls the library directly, without click):")
    ph = {(e, w): _phases(CLI_PHASES if w == "cli" else FLOOR_PHASES, envs[e], args.cold_reps)
          for e in envs for w in ("cli", "floor")}
    keys = list(ph[(next(iter(envs)), "cli")])
    cols = [(e, w) for e in envs for w in ("cli", "floor")]
    print(table(["phase"] + [f"{w} [{e}] ms" for e, w in cols],
                [(k, *(ms(ph[c][k]) if k in ph[c] else "" for c in cols)) for k in keys]))
    out["phases_s"] = {f"{w} [{e}]": v for (e, w), v in ph.items()}

    imps = {e: _importtime(envs[e]) for e in envs}
    print("\n-X importtime of `import shaderdbg.cli`: self time summed per top-level package "
          "(the whole interpreter's imports; medians of 3):")
    first = next(iter(envs))
    order = sorted(imps[first][1], key=lambda k: -imps[first][1][k])[:12]
    print(table(["package"] + [f"self ms [{e}]" for e in envs],
                [(k, *(f"{imps[e][1].get(k, 0) / 1e3:8.2f}" for e in envs)) for k in order]
                + [("(sum of all)", *(f"{imps[e][0] / 1e3:8.2f}" for e in envs))]))
    print()
    order = sorted(imps[first][2], key=lambda k: -imps[first][2][k])[:12]
    print(table(["module"] + [f"self ms [{e}]" for e in envs],
                [(k, *(f"{imps[e][2].get(k, 0) / 1e3:8.2f}" for e in envs)) for k in order]))
    out["importtime_self_us"] = {e: imps[e][1] for e in envs}
    for e in envs:
        if e != "as is":
            shutil.rmtree(envs[e]["PYTHONPYCACHEPREFIX"], ignore_errors=True)
    # the target is judged on the environment as it is; other rows are for the diagnosis
    out["target"], out["holds"] = COLD_TARGET, out["ratio"]["as is"] <= COLD_TARGET
    return out


# --------------------------------------------------------------------------- memory

def bench_memory(args) -> dict:
    from shaderdbg import ShaderDbgError, variables
    from shaderdbg.pipeline.inspector import Inspector
    header(f"memory: RSS over {args.inspections} warm inspections cycling through {SHADER}'s variables")
    insp = Inspector()
    names, skipped = [], []
    for v in variables(SHADER).variables:
        if v.name in names:
            continue
        try:
            insp.inspect(SHADER, v.name)
            names.append(v.name)
        except ShaderDbgError as e:
            skipped.append(f"{v.name} ({type(e).__name__})")
    for _ in range(3):               # warm-up: every program compiled, caches and pools filled
        for n in names:
            insp.inspect(SHADER, n)
    gc.collect()
    rss0, blocks0 = rss_bytes(), sys.getallocatedblocks()
    curve = []
    step = max(1, args.inspections // 10)
    t = time.perf_counter()
    for i in range(args.inspections):
        insp.inspect(SHADER, names[i % len(names)])
        if (i + 1) % step == 0:
            curve.append(rss_bytes())
    dt = time.perf_counter() - t
    gc.collect()
    rss1, blocks1 = rss_bytes(), sys.getallocatedblocks()
    growth = (rss1 - rss0) / 2**20
    print(f"variables cycled ({len(names)}): {', '.join(names)}")
    if skipped:
        print(f"skipped (not inspectable by name): {', '.join(skipped)}")
    print(f"programs compiled: {insp.renderer.compiles}; {args.inspections} inspections in {dt:.2f} s "
          f"({dt / args.inspections * 1e3:.2f} ms each)")
    print(table(["", "RSS MB"], [("after warm-up", f"{rss0 / 2**20:.2f}"),
                                 (f"after {args.inspections}", f"{rss1 / 2**20:.2f}"),
                                 ("growth", f"{growth:+.2f}"),
                                 ("peak (ru_maxrss)", f"{resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.2f}")]))
    print("RSS every %d inspections (MB): %s" % (step, " ".join(f"{b / 2**20:.1f}" for b in curve)))
    print(f"Python allocated blocks: {blocks0} -> {blocks1} ({blocks1 - blocks0:+d})")
    print(f"target growth <= {MEMORY_TARGET_MB} MB: {growth:+.2f} MB -> {verdict(growth, MEMORY_TARGET_MB)}")
    return {"rss_after_warmup_mb": rss0 / 2**20, "rss_after_mb": rss1 / 2**20, "growth_mb": growth,
            "curve_mb": [b / 2**20 for b in curve], "blocks_delta": blocks1 - blocks0,
            "variables": names, "target": MEMORY_TARGET_MB, "holds": growth <= MEMORY_TARGET_MB}


# --------------------------------------------------------------------------- main

def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("which", nargs="?", default="all", choices=["warm", "cold", "memory", "all"])
    ap.add_argument("--reps", type=int, default=200, help="warm: measured rounds (each runs all four)")
    ap.add_argument("--cold-reps", type=int, default=5, help="cold: runs of each command")
    ap.add_argument("--var", default="diffuse", help="warm: the variable inspected")
    ap.add_argument("--inspections", type=int, default=1000, help="memory: warm inspections measured")
    ap.add_argument("--no-mesa-cache", action="store_true",
                    help="set MESA_SHADER_CACHE_DISABLE=true (here and in subprocesses)")
    ap.add_argument("--profile", action="store_true", help="warm: cProfile the warm API call")
    ap.add_argument("--json", metavar="FILE", help="write every number as JSON")
    args = ap.parse_args(argv)
    if args.no_mesa_cache:
        os.environ["MESA_SHADER_CACHE_DISABLE"] = "true"   # before the context is made
    results = {}
    # memory first: it wants the cleanest process; cold runs only subprocesses
    order = ["memory", "warm", "cold"] if args.which == "all" else [args.which]
    for name in order:
        results[name] = {"memory": bench_memory, "warm": bench_warm, "cold": bench_cold}[name](args)
    header("summary")
    rows = []
    if "warm" in results:
        w = results["warm"]
        rows.append(("warm api / floor (with compile)", f"{w['ratios']['api warm / floor compile']:.2f}x",
                     f"<= {WARM_TARGET}x", verdict(w['ratios']['api warm / floor compile'], WARM_TARGET)))
        rows.append(("  warm api / floor draw+read", f"{w['ratios']['api warm / floor draw+read']:.2f}x", "", ""))
        rows.append(("  fresh api / floor (with compile)", f"{w['ratios']['api fresh / floor compile']:.2f}x", "", ""))
    if "cold" in results:
        c = results["cold"]
        for e, r in c["ratio"].items():
            rows.append((f"cold cli / python+context [{e}]", f"{r:.2f}x", f"<= {COLD_TARGET}x",
                         verdict(r, COLD_TARGET)))
    if "memory" in results:
        m = results["memory"]
        rows.append((f"RSS growth over {args.inspections}", f"{m['growth_mb']:+.2f} MB", f"<= {MEMORY_TARGET_MB} MB",
                     verdict(m["growth_mb"], MEMORY_TARGET_MB)))
    print(table(["target", "measured", "target", "verdict"], rows))
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=2, default=float))
    return 0 if all(r.get("holds", True) for r in results.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
