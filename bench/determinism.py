"""The same `shaderdbg check` gives the same answer every time: N fresh processes per rasterizer, each
checking the same bundled shaders; per shader, how many distinct answers (verdicts and every number of
`check --json`) came back.

    .venv/bin/python bench/determinism.py                          # every bundled shader, 20 runs each rasterizer
    .venv/bin/python bench/determinism.py --runs 8 --renderer softpipe flat_shading gouraud
    .venv/bin/python bench/determinism.py --runs 5 --json /tmp/determinism.json

A run is one `shaderdbg check NAME… --json --renderer R` process (its own workers, one per CPU), since what
differed before (softpipe's flat values on an indexed mesh draw) differed between processes, not between
draws of one process. The exit status is 0 when every shader gave one answer on each rasterizer.
"""

from __future__ import annotations

import argparse
import collections
import hashlib
import json
import subprocess
import sys
import time


def one_run(shaders: list[str], renderer: str) -> dict[str, tuple[str, str]]:
    """One `check --json` process: per shader, (its verdict, a digest of its whole entry)."""
    cmd = [sys.executable, "-m", "shaderdbg", "check", *shaders, "--json", "--renderer", renderer]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode not in (0, 1):
        sys.exit(f"check failed ({proc.returncode}):\n{proc.stderr}")
    out = {}
    for entry in json.loads(proc.stdout)["shaders"]:
        digest = hashlib.sha256(json.dumps(entry, sort_keys=True).encode()).hexdigest()[:12]
        out[entry["shader"]] = ("pass" if entry["passed"] else "FAIL", digest)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("shaders", nargs="*", help="bundled shaders (default: every one with a paper)")
    ap.add_argument("--runs", type=int, default=20, help="fresh processes per rasterizer (default 20)")
    ap.add_argument("--renderer", action="append", choices=["llvmpipe", "softpipe"],
                    help="rasterizer (repeatable; default both)")
    ap.add_argument("--json", metavar="FILE", help="also write the answers per run as JSON")
    args = ap.parse_args()
    if args.shaders:
        shaders = args.shaders
    else:
        from shaderdbg.check.run import bundled_with_papers
        shaders = list(bundled_with_papers())
    report, steady = {}, True
    for renderer in args.renderer or ["llvmpipe", "softpipe"]:
        answers: dict[str, list[tuple[str, str]]] = collections.defaultdict(list)
        start = time.perf_counter()
        for k in range(args.runs):
            for name, answer in one_run(shaders, renderer).items():
                answers[name].append(answer)
            print(f"\r{renderer}: run {k + 1}/{args.runs}", end="", file=sys.stderr, flush=True)
        print(file=sys.stderr)
        wall = time.perf_counter() - start
        print(f"{renderer}: {args.runs} runs of check on {len(shaders)} shaders, {wall:.0f} s")
        for name in shaders:
            seen = collections.Counter(answers[name])
            verdicts = collections.Counter(v for v, _ in answers[name])
            same = len(seen) == 1
            steady &= same
            print(f"  {name:<22} {'same' if same else 'DIFFERS':<8} {len(seen)} answer(s); verdicts "
                  + ", ".join(f"{v} ×{n}" for v, n in sorted(verdicts.items())))
        report[renderer] = {"runs": args.runs, "wall_s": wall,
                            "answers": {n: [list(a) for a in answers[n]] for n in shaders}}
    print("every shader gave one answer on each rasterizer" if steady else "SOME ANSWERS DIFFER")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(report, f, indent=1)
    sys.exit(0 if steady else 1)


if __name__ == "__main__":
    main()
