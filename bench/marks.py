"""Marks carried forward, measured on a class of one-bug submissions: does the first failure fall on the bug's line,
and are points lost only at the steps the bug changes?

    python bench/marks.py /work/class                      # carried forward (the default marking)
    python bench/marks.py /work/class --marking strict     # today's chain: every step after the slip fails
    python bench/marks.py /work/class --all -v             # the correct submissions too, one line each
    python bench/marks.py /work/class --correct            # the correct ones only: how many pass

The class folder holds ``manifest.json``: a list of submissions, each with ``file`` (and ``vert``), ``against``,
``correct``, ``bug_lines`` (the lines the bug is on) and ``steps_changed`` (the paper steps it changes).
One process, one GL context (llvmpipe unless ``GALLIUM_DRIVER`` says otherwise).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", help="the class folder (with manifest.json)")
    ap.add_argument("--marking", default="carried", choices=["carried", "strict"])
    ap.add_argument("--all", action="store_true", help="the correct submissions too")
    ap.add_argument("--correct", action="store_true", help="the correct submissions only")
    ap.add_argument("--only", help="the submissions whose id contains this")
    ap.add_argument("-v", "--verbose", action="store_true", help="one line per submission")
    args = ap.parse_args()

    from shaderdbg.check.run import Checker
    from shaderdbg.check.targets import Target
    from shaderdbg.errors import ShaderDbgError
    from shaderdbg.pipeline.inspector import Inspector

    folder = Path(args.folder)
    entries = [e for e in json.loads((folder / "manifest.json").read_text())
               if (args.all or e["correct"] == args.correct) and (args.only is None or args.only in e["id"])]
    checker = Checker(Inspector())
    at_line = only_changed = passed = errors = 0
    matched = {"line": 0, "lost": 0, "count": 0}    # among those whose inputs the correspondence got right
    t0 = time.perf_counter()
    for e in entries:
        target = Target(str(folder / e["file"]), e["against"], e.get("vert") and str(folder / e["vert"]))
        if "marking" in {f.name for f in dataclasses.fields(Target)}:
            target = dataclasses.replace(target, marking=args.marking)
        try:
            (c,) = checker.run([target])
        except ShaderDbgError as err:
            errors += 1
            print(f"{e['id']}: error: {err.message}", file=sys.stderr)
            continue
        lost = sorted(s.variable for s in c.steps if not s.passed)
        first = c.first_failure
        corr = c.correspondence
        inputs_ok = corr is not None and all(corr.student_of(p) == s for p, s in e.get("inputs", {}).items())
        if e["correct"]:
            passed += c.passed
            ok_line = ok_lost = c.passed
        else:
            ok_line = first is not None and first.line in e["bug_lines"]
            ok_lost = lost == sorted(e["steps_changed"])
            at_line += ok_line
            only_changed += ok_lost
            if inputs_ok:
                matched["count"] += 1
                matched["line"] += ok_line
                matched["lost"] += ok_lost
        if args.verbose:
            mark = "ok " if ok_line and ok_lost else "BAD"
            where = f"{first.variable}@{first.line}" if first is not None else "—"
            print(f"{mark} {e['id']:44} {'inputs ok ' if inputs_ok else 'inputs BAD'} first {where:22} "
                  f"bug {e['bug_lines']} lost {lost} "
                  f"changed {e['steps_changed']}")
    spent = time.perf_counter() - t0
    bugs = sum(not e["correct"] for e in entries)
    correct = len(entries) - bugs
    print(f"marking {args.marking}: {bugs} one-bug submissions: {at_line} fail first at the bug's line, "
          f"{only_changed} lose only the bug's steps" + (f"; {correct} correct: {passed} pass" if correct else "")
          + f"; {errors} could not be checked; {spent:.1f} s ({spent / max(len(entries), 1):.2f} s each)")
    print(f"  of the {matched['count']} one-bug submissions whose inputs were all matched right: {matched['line']} "
          f"fail first at the bug's line, {matched['lost']} lose only the bug's steps")
    return 0


if __name__ == "__main__":
    sys.exit(main())
