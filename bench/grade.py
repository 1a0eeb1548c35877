"""`shaderdbg grade` of generated submissions through the real command line, with --jobs 1 and --jobs 2.

    .venv/bin/python bench/grade.py                  # 100 submissions, Mesa's shader cache off, jobs 1 then 2
    .venv/bin/python bench/grade.py --count 20 --jobs 1 2 3 --json /tmp/grade.json
    .venv/bin/python bench/grade.py --jobs 1 2 1 2   # each twice, interleaved: the ratio of the medians
    .venv/bin/python bench/grade.py --mesa-cache     # Mesa's on-disk shader cache as the machine has it

Each submission is a diffuse shader that renames the inputs, uniforms and locals (from a few styles
students use: camelCase, u_/v_ prefixes, single letters), half of them loose .frag files and half in a
student's folder, with at most one planted bug: a missing normalize, the light direction not
negated, N·L not clamped, a doubled term, a shader that does not compile; one submission hangs the
driver (a 50-million-element local array: llvmpipe compiles it for minutes) and one crashes it (Mesa
segfaults on a 20,000-term sum), both stopped by a short --timeout. Every --jobs value grades the same
folder in a fresh `shaderdbg grade` process (start-up included); printed: the wall time in all and per
submission, how many were graded as planted, the CPU time of grade and its workers (and so how many
cores they kept busy), the ratio to the first --jobs value, and the load average before and after (the
machine may be shared). By default Mesa's shader cache is off
(MESA_SHADER_CACHE_DISABLE=true), so every run compiles every program, as a first grading does.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

NAMES = [  # (normal in, light uniform, L_d, M_d, N, L, N·L, result, out)
    ("vNormal", "lightDir", "Ld", "Md", "N", "L", "NdotL", "result", "outColor"),
    ("v_normal", "u_light_dir", "u_light_diffuse", "u_material_diffuse", "n", "l", "lambert", "lit", "frag_color"),
    ("fragNormal", "uLightDirection", "uLightDiffuse", "uMaterialDiffuse", "norm", "toLight", "cosTheta",
     "colour", "fragColour"),
    ("normal_in", "light_direction", "lightDiffuse", "matDiffuse", "nn", "ll", "ndl", "d", "color"),
]
BUGS = {  # name -> (how the source changes, what the row must say: a diagnosis kind, or "error:" and a phrase)
    "none": (lambda s, n: s, None),
    "normalize": (lambda s, n: s.replace(f"normalize({n[0]})", n[0]), "normalize"),
    "sign": (lambda s, n: s.replace(f"normalize(-{n[1]})", f"normalize({n[1]})"), "negated"),
    "clamp": (lambda s, n: s.replace(f"max(dot({n[4]}, {n[5]}), 0.0)", f"dot({n[4]}, {n[5]})"), "unclamped"),
    "factor": (lambda s, n: s.replace(f"= {n[6]} *", f"= 2.0 * {n[6]} *"), "factor"),
    "compile": (lambda s, n: s.replace(f"{n[6]} * {n[2]}", f"{n[6]} * {n[2]}x"), "error:does not compile"),
}
#: Mesa segfaults compiling a 20,000-term sum (llvmpipe 22.3); the same as tests/check/test_grade_isolation.py
CRASH = ("#version 330 core\nuniform float u;\nout vec4 c;\nvoid main() {\n    float a = "
         + " + ".join(f"u * {i}.0" for i in range(20000)) + ";\n    c = vec4(a);\n}\n")
#: a 50-million-element local array keeps llvmpipe compiling for minutes
HANG = ("#version 330 core\nuniform float u;\nout vec4 c;\nvoid main() {\n    float big[50000000];\n"
        "    big[int(u)] = 1.0;\n    float a = big[int(u) + 1];\n    c = vec4(a);\n}\n")


def source(names: tuple[str, ...]) -> str:
    nin, light, ld, md, nn, ll, ndl, res, out = names
    return (f"#version 330 core\nin vec3 {nin};\nuniform vec3 {light};\nuniform vec3 {ld};\nuniform vec3 {md};\n"
            f"out vec4 {out};\n\nvoid main() {{\n    vec3 {nn} = normalize({nin});\n"
            f"    vec3 {ll} = normalize(-{light});\n    float {ndl} = max(dot({nn}, {ll}), 0.0);\n"
            f"    vec3 {res} = {ndl} * {ld} * {md};\n    {out} = vec4({res}, 1.0);\n}}\n")


def generate(folder: Path, count: int) -> dict[str, str | None]:
    """`count` submissions in `folder` (one hangs, one crashes); {row name: what its row must say}."""
    rng = random.Random(14)
    planted: dict[str, str | None] = {}
    special = {count // 3: ("hang", HANG, "error:longer than"), 2 * count // 3: ("crash", CRASH, "error:")}
    for i in range(count):
        if i in special:
            bug, text, want = special[i]
        else:
            names, bug = rng.choice(NAMES), rng.choice(list(BUGS))
            text, want = BUGS[bug][0](source(names), names), BUGS[bug][1]
            assert bug == "none" or text != source(names), bug
        if i % 2:                   # a student's folder, named by the student
            (folder / f"s{i:03d}_{bug}").mkdir()
            (folder / f"s{i:03d}_{bug}" / "diffuse.frag").write_text(text)
            planted[f"s{i:03d}_{bug}"] = want
        else:
            (folder / f"s{i:03d}_{bug}.frag").write_text(text)
            planted[str(folder / f"s{i:03d}_{bug}.frag")] = want
    return planted


def as_planted(row: dict, want: str | None) -> bool:
    """A pass where no bug was planted; the planted bug's diagnosis; the planted error's reason."""
    if want is None:
        return row["verdict"] == "pass"
    if want.startswith("error:"):
        return not row["compiled"] and want[len("error:"):] in (row["error"] or "")
    return row["first_failure"] is not None and row["first_failure"]["kind"] == want


def one_run(folder: str, jobs: int, timeout: float, env: dict) -> dict:
    load = os.getloadavg()[0]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "shaderdbg", "grade", folder, "--against", "diffuse", "--json",
                           "--jobs", str(jobs), "--timeout", str(timeout)], capture_output=True, text=True, env=env)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)     # grade and its workers (each joined by grade)
    if proc.returncode not in (0, 1):
        sys.exit(f"grade failed ({proc.returncode}):\n{proc.stderr}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"jobs": jobs, "wall_s": wall, "cpu_s": cpu, "rows": json.loads(proc.stdout), "load_before": load,
            "load_after": os.getloadavg()[0]}


def renderer(env: dict) -> str:
    code = "from shaderdbg import render; print(render.describe(render.context()))"
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env).stdout.strip()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=100)
    ap.add_argument("--jobs", type=int, nargs="+", default=[1, 2], help="the --jobs values, in order (default 1 2)")
    ap.add_argument("--timeout", type=float, default=5.0, help="grade's --timeout (default 5 s)")
    ap.add_argument("--mesa-cache", action="store_true", help="keep Mesa's on-disk shader cache (default: off)")
    ap.add_argument("--json", metavar="FILE", help="Write the numbers as JSON.")
    args = ap.parse_args()
    env = dict(os.environ)
    if not args.mesa_cache:
        env["MESA_SHADER_CACHE_DISABLE"] = "true"
    print(f"renderer: {renderer(env)}; Mesa shader cache {'as is' if args.mesa_cache else 'off'}; "
          f"{os.cpu_count()} CPUs; grade --timeout {args.timeout:g}")
    runs = []
    with tempfile.TemporaryDirectory() as folder:
        planted = generate(Path(folder), args.count)
        for jobs in args.jobs:
            run = one_run(folder, jobs, args.timeout, env)
            rows = run.pop("rows")
            assert [r["submission"] for r in rows] == sorted(planted, key=lambda n: Path(n).name), "row order"
            run["graded_as_planted"] = sum(as_planted(r, planted[r["submission"]]) for r in rows)
            run["count"] = len(rows)
            runs.append(run)
            print(f"--jobs {jobs}: {run['count']} submissions in {run['wall_s']:.1f} s "
                  f"({1000 * run['wall_s'] / run['count']:.0f} ms each, start-up included); "
                  f"{run['graded_as_planted']} graded as planted; CPU {run['cpu_s']:.1f} s "
                  f"({run['cpu_s'] / run['wall_s']:.2f} cores busy on average); load average "
                  f"{run['load_before']:.2f} before, {run['load_after']:.2f} after")
    medians = {j: statistics.median(r["wall_s"] for r in runs if r["jobs"] == j) for j in dict.fromkeys(args.jobs)}
    first = next(iter(medians))
    for j, wall in list(medians.items())[1:]:
        n = sum(r["jobs"] == j for r in runs)
        print(f"--jobs {j} / --jobs {first}: {wall / medians[first]:.2f}× the time"
              + (f" (medians of {n} runs each)" if n > 1 else ""))
    if args.json:
        Path(args.json).write_text(json.dumps({"runs": runs, "mesa_cache": args.mesa_cache}, indent=1))


if __name__ == "__main__":
    main()
