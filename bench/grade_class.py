"""`shaderdbg grade` of the class that bench/class_gen.py writes, scored against what was planted.

    .venv/bin/python bench/class_gen.py --out /work/class              # once: the class and its manifest
    .venv/bin/python bench/grade_class.py /work/class                  # grade it with --jobs 2
    .venv/bin/python bench/grade_class.py /work/class --jobs 1 --family diffuse --details
    .venv/bin/python bench/grade_class.py /work/class --json /tmp/grade_class.json -- --marking strict

Each family's submissions are graded by one fresh `shaderdbg grade FILES --against FAMILY --json --jobs N`
process (start-up included; arguments after `--` are passed on). Printed, from the rows against the manifest:

- correct submissions given full marks (score = max_score);
- one-bug submissions whose first failure is at the bug's line (first_failure.line = bug_line, or any of
  bug_lines where the mistake is written on more than one);
- one-bug submissions that lose points only at the steps the bug changes (the steps with points below their
  maximum are exactly the manifest's steps_changed);
- the wall time in all and per submission, and the CPU time of grade and its workers.

By default Mesa's on-disk shader cache is off (MESA_SHADER_CACHE_DISABLE=true: every program compiled, as a
first grading does); --mesa-cache keeps it as the machine has it. --python PATH grades with another
interpreter's shaderdbg (e.g. a venv with another checkout installed: the figures of main beside a branch's).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def grade(python: str, files: list[Path], against: str, jobs: int, extra: list[str], env: dict) -> tuple[list[dict], float, float]:
    """The rows of one `shaderdbg grade` process over `files`, its wall time and its CPU time (workers too)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    proc = subprocess.run([python, "-m", "shaderdbg", "grade", *map(str, files), "--against", against,
                           "--json", "--jobs", str(jobs), *extra], capture_output=True, text=True, env=env)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode not in (0, 1):
        sys.exit(f"grade --against {against} failed ({proc.returncode}):\n{proc.stderr[-3000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return json.loads(proc.stdout), wall, cpu


def lost_steps(row: dict) -> set[str]:
    return {t["step"] for t in row.get("tests", []) if t.get("points", 0) < t.get("max_points", 0)}


def judge(entry: dict, row: dict) -> dict:
    """What the row says of the submission beside what the manifest planted."""
    first = row.get("first_failure") or {}
    full = row.get("score") == row.get("max_score") and row.get("compiled", False)
    out = {"id": entry["id"], "correct": entry["correct"], "score": row.get("score"),
           "max_score": row.get("max_score"), "full": full, "first_line": first.get("line"),
           "first_step": first.get("step"), "first_student": first.get("student"),
           "diagnosis": first.get("diagnosis") or row.get("error"), "diagnosis_kind": first.get("kind"),
           "lost": sorted(lost_steps(row)), "transforms": entry["transforms"]}
    if not entry["correct"]:
        out["bug"] = entry["bug"]
        out["bug_line"] = entry["bug_line"]
        out["at_line"] = first.get("line") in (entry.get("bug_lines") or [entry["bug_line"]])
        out["only_changed"] = set(out["lost"]) == set(entry["steps_changed"])
        out["steps_changed"] = entry["steps_changed"]
        out["shows_in"] = entry["shows_in"]
    return out


def breakdown(judged: list[dict], manifest: list[dict]) -> list[str]:
    """The figures per family, and the correct submissions' full marks per transformation."""
    graded = {j["id"] for j in judged}
    family = {e["id"]: e["family"] for e in manifest if e["id"] in graded}
    lines = ["family        correct: full marks   one-bug: at the line / only its steps / missed"]
    for fam in sorted(set(family.values())):
        ok = [j for j in judged if j["correct"] and family[j["id"]] == fam]
        bad = [j for j in judged if not j["correct"] and family[j["id"]] == fam]
        lines.append(f"{fam:12s}  {sum(j['full'] for j in ok):3d} of {len(ok):3d}           "
                     f"{sum(j['at_line'] for j in bad):3d} / {sum(j['only_changed'] for j in bad):3d} / "
                     f"{sum(j['full'] for j in bad):3d} of {len(bad)}")
    per: dict[str, list[int]] = {}
    for j in judged:
        if j["correct"]:
            for t in {t.split(":")[0] for t in j["transforms"]} or {"(none)"}:
                per.setdefault(t, [0, 0])
                per[t][0] += 1
                per[t][1] += j["full"]
    lines.append("correct submissions with full marks, by transformation:")
    lines += [f"  {t:16s} {full:3d} of {n:3d}" for t, (n, full) in sorted(per.items(), key=lambda x: x[1][1] / x[1][0])]
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", type=Path, nargs="?", default=Path("/work/class"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--family", action="append", help="only these families (default: all in the manifest)")
    ap.add_argument("--mesa-cache", action="store_true", help="keep Mesa's on-disk shader cache (default: off)")
    ap.add_argument("--python", default=sys.executable, help="the interpreter whose shaderdbg grades")
    ap.add_argument("--only", action="append", metavar="TEXT", help="only the submissions whose id holds TEXT")
    ap.add_argument("--details", action="store_true", help="a line per submission that was not graded as planted")
    ap.add_argument("--json", metavar="FILE", help="write every submission's judgement and the figures as JSON")
    ap.add_argument("--again", metavar="FILE", help="print the figures of a --json FILE again, without grading")
    ap.add_argument("extra", nargs="*", help="after --: arguments passed on to shaderdbg grade")
    args = ap.parse_args()
    manifest = json.loads((args.folder / "manifest.json").read_text())
    if args.again:
        done = json.loads(Path(args.again).read_text())
        print("\n".join(done["summary"] + breakdown(done["submissions"], manifest)))
        return
    env = dict(os.environ)
    if not args.mesa_cache:
        env["MESA_SHADER_CACHE_DISABLE"] = "true"
    families = args.family or sorted({e["family"] for e in manifest})
    judged, wall, cpu = [], 0.0, 0.0
    for fam in families:
        entries = [e for e in manifest if e["family"] == fam and (not args.only or any(t in e["id"] for t in args.only))]
        if not entries:
            continue
        files = [args.folder / e["file"] for e in entries]
        rows, w, c = grade(args.python, files, entries[0]["against"], args.jobs, args.extra, env)
        wall += w
        cpu += c
        by_file = {str(Path(r["submission"]).resolve()): r for r in rows}
        for e, f in zip(entries, files):
            judged.append(judge(e, by_file[str(f.resolve())]))
        print(f"  {fam:12s} {len(entries):3d} submissions  {w:6.1f} s", file=sys.stderr)
    correct = [j for j in judged if j["correct"]]
    bugs = [j for j in judged if not j["correct"]]
    n = len(judged)
    lines = [
        f"shaderdbg grade of {args.folder} ({n} submissions: {len(correct)} correct, {len(bugs)} one-bug), "
        f"--jobs {args.jobs}, {args.python}, Mesa shader cache {'as is' if args.mesa_cache else 'off'}"
        + (f", grade {' '.join(args.extra)}" if args.extra else ""),
        f"correct given full marks:               {sum(j['full'] for j in correct):3d} of {len(correct)}",
        f"one-bug failing first at the bug's line: {sum(j['at_line'] for j in bugs):3d} of {len(bugs)}",
        f"one-bug losing only the changed steps:   {sum(j['only_changed'] for j in bugs):3d} of {len(bugs)}",
        f"one-bug given full marks (bug missed):   {sum(j['full'] for j in bugs):3d} of {len(bugs)}",
        f"seconds: {wall:.1f} in all, {wall / max(n, 1):.2f} per submission (CPU {cpu:.1f} s, "
        f"{cpu / max(wall, 1e-9):.2f} cores busy; load average {os.getloadavg()[0]:.1f})",
    ]
    print("\n".join(lines + breakdown(judged, manifest)))
    if args.details:
        print("\ncorrect, not full marks:")
        for j in correct:
            if not j["full"]:
                print(f"  {j['id']:40s} {j['score']}/{j['max_score']}  {' '.join(j['transforms'])}\n"
                      f"      {(j['diagnosis'] or '')[:160]}")
        print("\none-bug, not as planted:")
        for j in bugs:
            if not (j["at_line"] and j["only_changed"]):
                print(f"  {j['id']:40s} {j['score']}/{j['max_score']}  line {j['first_line']} (bug {j['bug_line']})"
                      f"  lost {','.join(j['lost'])} (changed {','.join(j['steps_changed'])})")
    if args.json:
        Path(args.json).write_text(json.dumps({"summary": lines, "wall_s": wall, "cpu_s": cpu,
                                               "submissions": judged}, indent=1) + "\n")


if __name__ == "__main__":
    main()
