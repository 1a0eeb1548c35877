"""`shaderdbg check` of every bundled shader, cold: a fresh process each run; wall time and where it goes.

    .venv/bin/python bench/check.py                  # 3 runs as the machine is, 1 with Mesa's shader cache off
    .venv/bin/python bench/check.py --jobs 1         # one process (default: check's own, one per CPU)
    .venv/bin/python bench/check.py --runs 5 --renderer softpipe --json /tmp/check.json

"As is" keeps Mesa's on-disk shader cache (~/.cache/mesa_shader_cache), which
every run after the first on a machine hits; "no shader cache" sets
MESA_SHADER_CACHE_DISABLE=true, so llvmpipe compiles every program again, as on
a first run. The split comes from `check --timings` inside the process; start-up
(interpreter, imports) is the wall time outside it.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

PARTS = ("compile_s", "link_s", "jit_s", "draw_s", "readback_s", "paper_s", "other_s")


def one_run(renderer: str | None, no_cache: bool, jobs: int | None) -> dict:
    """One `shaderdbg check --json --timings` in a fresh process: its timings plus the wall time."""
    env = dict(os.environ)
    if no_cache:
        env["MESA_SHADER_CACHE_DISABLE"] = "true"
    cmd = [sys.executable, "-m", "shaderdbg", "check", "--json", "--timings"]
    cmd += ["--renderer", renderer] if renderer else []
    cmd += ["--jobs", str(jobs)] if jobs else []
    t = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - t
    if proc.returncode != 0:
        sys.exit(f"check failed ({proc.returncode}):\n{proc.stderr}")
    out = json.loads(proc.stdout)
    return {"wall_s": wall, "startup_s": wall - out["timings"]["total_s"], **out["timings"],
            "renderer": out["renderer"]}


def summary(label: str, runs: list[dict]) -> dict:
    med = {k: statistics.median(r[k] for r in runs) for k in ("wall_s", "startup_s", "total_s", *PARTS)}
    print(f"{label} ({len(runs)} runs, medians), {runs[0]['renderer']}")
    print(f"  wall {med['wall_s']:.2f} s = start-up {med['startup_s']:.2f} s + check {med['total_s']:.2f} s")
    print(f"  check: compile {med['compile_s']:.2f} s (link {med['link_s']:.2f} + first-draw JIT "
          f"{med['jit_s']:.2f}), draw {med['draw_s']:.2f}, readback {med['readback_s']:.2f}, "
          f"paper {med['paper_s']:.2f}, other (Python) {med['other_s']:.2f}")
    print(f"  {runs[0]['programs']} programs, {runs[0]['inspections']} inspections")
    return {"label": label, "runs": runs, "median": med}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3, help="runs as the machine is (default 3)")
    ap.add_argument("--cold-runs", type=int, default=1, help="runs with the shader cache off (default 1)")
    ap.add_argument("--renderer", choices=["llvmpipe", "softpipe"])
    ap.add_argument("--jobs", type=int, help="check's --jobs (default: its own, one process per CPU)")
    ap.add_argument("--json", metavar="FILE", help="also write every run as JSON")
    args = ap.parse_args()
    one_run(args.renderer, False, args.jobs)     # unmeasured: page cache, bytecode, Mesa's cache filled
    jobs = f"--jobs {args.jobs}" if args.jobs else "--jobs: one per CPU"
    results = [summary(f"as is (Mesa shader cache on), {jobs}",
                       [one_run(args.renderer, False, args.jobs) for _ in range(args.runs)])]
    if args.cold_runs:
        results.append(summary(f"no shader cache (a first run), {jobs}",
                               [one_run(args.renderer, True, args.jobs) for _ in range(args.cold_runs)]))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=1)


if __name__ == "__main__":
    main()
