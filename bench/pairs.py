"""`check` of a student's vertex + fragment pair against its paper beside `check` of the bundled pair against its own,
warm: one process and one GL context, each checked once first (programs compiled, Mesa's cache hit), then in turn.

    .venv/bin/python bench/pairs.py                       # gouraud, 5 rounds
    .venv/bin/python bench/pairs.py --against phong_shading --rounds 9 --json /tmp/pairs.json

The student's check matches both stages' names first (``check/pairs.py``: two traces per probe scene
and per assignment of the inputs tried), then judges every step from those traces; the bundled
pair's check traces each stage once per probe scene. The figure is the ratio of the medians.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

from shaderdbg.check.run import Checker, Target

STUDENTS = Path(__file__).parent.parent / "tests" / "shaders" / "students"
PAIRS = {"gouraud": ("gouraud_own_names.frag", "gouraud_own_names.vert"),
         "phong_shading": ("phong_shading_own_names.frag", "phong_shading_own_names.vert")}


def timed(checker: Checker, target: Target) -> float:
    t = time.perf_counter()
    (result,) = checker.run([target])
    if not result.passed:
        raise SystemExit(f"{target.label} does not pass against {target.name}")
    return time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--against", default="gouraud", choices=sorted(PAIRS))
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--json", help="write the figures here")
    args = ap.parse_args()
    frag, vert = PAIRS[args.against]
    student = Target(str(STUDENTS / frag), args.against, str(STUDENTS / vert))
    bundled = Target(args.against)
    checker = Checker()
    timed(checker, student), timed(checker, bundled)      # warm: programs compiled and cached
    times = {"student": [], "bundled": []}
    for _ in range(args.rounds):
        times["student"].append(timed(checker, student))
        times["bundled"].append(timed(checker, bundled))
    med = {k: statistics.median(v) for k, v in times.items()}
    renderer = checker.run([bundled])[0].renderer
    out = {"against": args.against, "renderer": renderer, "rounds": args.rounds, "warm": True,
           "student_s": med["student"], "bundled_s": med["bundled"], "ratio": med["student"] / med["bundled"],
           "times": times}
    print(f"{args.against} on {renderer}, warm, median of {args.rounds}: student's pair {med['student']:.3f} s, "
          f"bundled pair {med['bundled']:.3f} s: {out['ratio']:.2f}×")
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
