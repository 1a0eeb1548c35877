"""How much of real-world GLSL shaderdbg can inspect: every name of every shader of public collections.

Usage (from the repository root, with the project's venv):

    python bench/corpus.py SOURCE [SOURCE ...] [--per-source N] [--names N] [--json OUT]

A SOURCE is a folder or a git directory (a bare mirror: its files are read with
``git show``), optionally ``PATH:SUBFOLDER``. Shaders are found in ``.frag``, ``.vert``,
``.fs``, ``.vs``, ``.glsl`` files, in HTML ``<script type="x-shader/x-…">`` tags and in
JavaScript/TypeScript template strings assigned to a name containing ``frag`` or ``vert``
(those with ``${…}`` interpolations are skipped). Nothing is written into the repository:
the collections are fetched at run time and the shaders stay where they are.

Per shader: its dialect (by the text alone, so a run of an older shaderdbg is labelled
alike), whether shaderdbg loads it (``vars``), whether the driver compiles it as shaderdbg
translates it, and then every input, uniform, output and local of it (up to ``--names``,
spread evenly; opaque types, structs and arrays, which are named by their parts, are left
out) inspected by name on a 1x1 frame (a vertex shader's per vertex, on a quad). The
figures per dialect are: shaders, loaded, compiled, names tried, names inspected; then
the failures grouped by their message (names and numbers taken out).

Each shader runs in a worker process with a time limit (``--timeout``, default 60 s), so
a shader llvmpipe takes minutes to compile costs one timeout, not the run. To compare
with another shaderdbg, run the script with that one first on PYTHONPATH.
"""

from __future__ import annotations

import argparse
import collections
import json
import multiprocessing
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import shaderdbg
from shaderdbg import resources

SUFFIXES = {".frag": "fragment", ".fs": "fragment", ".vert": "vertex", ".vs": "vertex", ".glsl": None}
SCRIPT_TAG = re.compile(r'<script[^>]*type="x-shader/x-(fragment|vertex)"[^>]*>(.*?)</script>', re.S)
TEMPLATE = re.compile(r"(\w*(?:frag|vert|fs|vs)\w*)\s*[=:]\s*(?:/\*\s*glsl\s*\*/\s*)?`([^`]*)`", re.S | re.I)
OPAQUE = re.compile(r"^(?:[iu]?sampler|[iu]?image|atomic_uint|[iu]?texture|sampler$)")
VULKAN = re.compile(r"\b(?:set\s*=|push_constant|constant_id|gl_VertexIndex|gl_InstanceIndex|subpassInput"
                    r"|input_attachment_index)")


def dialect(text: str) -> str:
    """The dialect a shader is written in, from its text."""
    version = re.search(r"^\s*#\s*version\s+(\d+)\s*(\w*)", text, re.M)
    if re.search(r"\bmainImage\s*\(", text) and (not re.search(r"\bvoid\s+main\s*\(", text) or (
            re.search(r"\bi(?:Resolution|Time|Mouse|Frame|Channel\d)\b", text)
            and not re.search(r"\buniform\s+\w+\s+i(?:Resolution|Time|Mouse|Frame|Channel\d)\b", text))):
        return "shadertoy"      # an Image pass, or an offline player's copy reading Shadertoy's uniforms
    if version and version.group(2) == "es":
        return "glsl-es-3"
    if VULKAN.search(text):
        return "vulkan"
    if (version and version.group(1) == "100") or (not version and re.search(r"\bprecision\s+\w+p\s+float", text)):
        return "glsl-es-1"
    if version is None or int(version.group(1)) < 330:
        return "desktop-1.x"
    return "desktop-core"


def stage_of(name: str, text: str, hint: str | None) -> str:
    if hint:
        return hint
    lower = name.lower()
    if any(k in lower for k in ("vert", ".vs", "_vs")) or re.search(r"\bgl_Position\s*=", text):
        return "vertex"
    return "fragment"


class Source:
    """A folder or a bare git directory, read the same way."""

    def __init__(self, spec: str):
        path, _, sub = spec.partition(":")
        self.root, self.sub = Path(path), sub.strip("/")
        self.git = (self.root / "HEAD").exists() and (self.root / "objects").exists()

    def files(self) -> list[str]:
        if self.git:
            out = subprocess.run(["git", "-C", str(self.root), "ls-tree", "-r", "--name-only", "HEAD"],
                                 capture_output=True, text=True, check=True).stdout.splitlines()
        else:
            out = [str(p.relative_to(self.root)) for p in self.root.rglob("*") if p.is_file()]
        return sorted(f for f in out if f.startswith(self.sub))

    def read(self, name: str) -> str:
        if self.git:
            return subprocess.run(["git", "-C", str(self.root), "show", f"HEAD:{name}"], capture_output=True,
                                  check=True).stdout.decode("utf-8", "replace")
        return (self.root / name).read_text(errors="replace")


def is_shader(text: str) -> bool:
    """A stage to run, not a library of functions (a Shadertoy Common tab, an include)."""
    return re.search(r"\b(?:main|mainImage)\s*\(", text) is not None


def shaders(source: Source) -> list[tuple[str, str, str]]:
    """(label, stage, text) of every shader of a source (libraries without an entry point left out)."""
    out = []
    for name in source.files():
        suffix = Path(name).suffix.lower()
        if suffix in SUFFIXES:
            text = source.read(name)
            out.append((name, stage_of(name, text, SUFFIXES[suffix]), text))
        elif suffix in (".html", ".htm"):
            for i, (kind, text) in enumerate(SCRIPT_TAG.findall(source.read(name))):
                out.append((f"{name}#{i}", kind, text.strip("\n")))
        elif suffix in (".js", ".ts", ".mjs"):
            text = source.read(name)
            for i, (var, body) in enumerate(TEMPLATE.findall(text)):
                if "${" not in body and ("main" in body):
                    out.append((f"{name}#{var}", "vertex" if re.search("vert|vs", var, re.I) else "fragment",
                                body.strip("\n")))
    return [(label, stage, text) for label, stage, text in out if is_shader(text)]


def spread(items: list, n: int) -> list:
    """Up to n items, evenly spaced (deterministic)."""
    if n <= 0 or len(items) <= n:
        return items
    return [items[i * len(items) // n] for i in range(n)]


# -- the worker ---------------------------------------------------------------------------

_inspector = None


def _short(e: BaseException) -> str:
    return str(e).splitlines()[0] if str(e) else type(e).__name__


def measure(args: tuple[str, str, str, int, str]) -> dict:
    """One shader: loaded, compiled, and each of its names inspected (run in the worker)."""
    global _inspector
    try:
        from shaderdbg.report.data import vars_rows
    except ImportError:         # a shaderdbg from before the package layout
        from shaderdbg.report import vars_rows
    label, stage, text, names, tmp = args
    if _inspector is None:
        _inspector = shaderdbg.Inspector()
    path = Path(tmp) / ("shader" + (".vert" if stage == "vertex" else ".frag"))
    path.write_text(text)
    out = {"label": label, "stage": stage, "loaded": False, "compiled": False, "names": []}
    try:
        sh = shaderdbg.load(str(path), stage)
    except shaderdbg.ShaderDbgError as e:
        out["error"] = f"{type(e).__name__}: {_short(e)}"
        return out
    except Exception as e:      # a traceback shaderdbg should not give
        out["error"] = f"CRASH {type(e).__name__}: {_short(e)}"
        return out
    out["loaded"] = True
    preamble = getattr(sh, "program_source", None)
    program = preamble if preamble is not None else (
        (sh.legacy.preamble + sh.legacy.source) if sh.legacy else sh.source)
    renderer = _inspector.renderer
    try:
        if stage == "vertex":
            renderer.ctx.program(vertex_shader=program)
        else:
            renderer.ctx.program(vertex_shader=resources.glsl("fullscreen_vert"), fragment_shader=program)
    except Exception as e:
        # a link error (a fragment input the full-screen triangle does not write) is no fault of the shader's
        if "Linker failed" not in str(e):
            out["error"] = f"driver: {_first_error(e)}"
            return out
    out["compiled"] = True
    rows = [r for r in vars_rows(sh.info, sh.legacy or getattr(sh, "dialect", None))
            if not OPAQUE.match(r["type"]) and "[" not in r["type"] and r["type"] not in sh.info.structs
            and "field" not in r["kind"] and "[" not in r["name"]]
    for row in spread(rows, names):
        kw = {"function": row["function"]} if row["function"] else {}
        try:
            if stage == "vertex":
                _inspector.inspect(None, row["name"], vert=str(path), mesh="quad", detail=1, **kw)
            else:
                _inspector.inspect(str(path), row["name"], size=(1, 1), **kw)
            out["names"].append((row["name"], row["kind"], None))
        except shaderdbg.ShaderDbgError as e:
            out["names"].append((row["name"], row["kind"], f"{type(e).__name__}: {_short(e)}"))
        except Exception as e:
            out["names"].append((row["name"], row["kind"], f"CRASH {type(e).__name__}: {_short(e)}"))
    return out


def _first_error(e: BaseException) -> str:
    """The driver's first error line (moderngl puts its own heading first)."""
    lines = [l.strip() for l in str(e).splitlines() if "error" in l.lower() and "failed" not in l.lower()]
    return lines[0] if lines else _short(e)


def category(message: str) -> str:
    """A failure message with the shader's own names, numbers and paths taken out."""
    m = re.sub(r"'[^']*'|`[^']*'|\"[^\"]*\"", "'…'", message)
    m = re.sub(r"/\S+", "…", m)
    return re.sub(r"\d+", "N", m)[:140]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sources", nargs="+")
    ap.add_argument("--per-source", type=int, default=60, help="shaders per source, spread evenly (0: all)")
    ap.add_argument("--names", type=int, default=12, help="names per shader, spread evenly (0: all)")
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds per shader")
    ap.add_argument("--json", help="write every shader's result here")
    args = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="sdbg-corpus-")
    todo = []
    for spec in args.sources:
        found = shaders(Source(spec))
        todo += [(f"{spec}:{label}", stage, text) for label, stage, text in spread(found, args.per_source)]
    results = []
    pool = multiprocessing.get_context("spawn").Pool(1)
    start = time.perf_counter()
    for i, (label, stage, text) in enumerate(todo):
        job = pool.apply_async(measure, ((label, stage, text, args.names, tmp),))
        try:
            r = job.get(timeout=args.timeout)
        except multiprocessing.TimeoutError:
            pool.terminate()
            pool = multiprocessing.get_context("spawn").Pool(1)
            r = {"label": label, "stage": stage, "loaded": False, "compiled": False, "names": [],
                 "error": f"timeout after {args.timeout:g} s"}
        r["dialect"] = dialect(text) + ("" if stage == "fragment" else " (vertex)")
        results.append(r)
        print(f"[{i + 1}/{len(todo)}] {r['dialect']:<22} {label}: "
              f"{'ok' if r['compiled'] else r.get('error', '?')[:90]}", file=sys.stderr)
    pool.terminate()
    report(results, time.perf_counter() - start)
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))
    return 0


def report(results: list[dict], seconds: float) -> None:
    by = collections.defaultdict(list)
    for r in results:
        by[r["dialect"]].append(r)
    print(f"{'dialect':<24}{'shaders':>8}{'loaded':>8}{'compiled':>9}{'names':>7}{'inspected':>10}{'share':>8}")
    total = [0, 0, 0, 0, 0]
    for d, rs in sorted(by.items()):
        names = [n for r in rs for n in r["names"]]
        row = [len(rs), sum(r["loaded"] for r in rs), sum(r["compiled"] for r in rs), len(names),
               sum(n[2] is None for n in names)]
        total = [a + b for a, b in zip(total, row)]
        share = f"{100 * row[4] / row[3]:.1f} %" if row[3] else "—"
        print(f"{d:<24}{row[0]:>8}{row[1]:>8}{row[2]:>9}{row[3]:>7}{row[4]:>10}{share:>8}")
    share = f"{100 * total[4] / total[3]:.1f} %" if total[3] else "—"
    print(f"{'all':<24}{total[0]:>8}{total[1]:>8}{total[2]:>9}{total[3]:>7}{total[4]:>10}{share:>8}")
    print(f"({seconds:.0f} s)")
    shader_fail = collections.Counter((r["dialect"], category(r["error"])) for r in results if "error" in r)
    name_fail = collections.Counter((r["dialect"], category(n[2])) for r in results for n in r["names"] if n[2])
    for title, counter in (("shaders not loaded or not compiled", shader_fail), ("names not inspected", name_fail)):
        if counter:
            print(f"\n{title}:")
            for (d, msg), k in counter.most_common():
                print(f"  {k:>4}  {d:<22} {msg}")


if __name__ == "__main__":
    sys.exit(main())
