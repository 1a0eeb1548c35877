"""`shaderdbg grade` of generated submissions: a diffuse shader with its names and one planted bug varied.

    .venv/bin/python bench/grade.py                  # 100 submissions, one fresh `grade` process
    .venv/bin/python bench/grade.py --count 20 --json /tmp/grade.json

Each submission renames the inputs, uniforms and locals (from a few styles students use:
camelCase, u_/v_ prefixes, single letters) and plants at most one bug: a missing normalize,
the light direction not negated, N·L not clamped, a doubled term. The run's wall time, the
time per submission, and whether each bug was diagnosed as planted are printed.
"""

from __future__ import annotations

import argparse
import json
import random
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
BUGS = {  # name -> (how the source changes, the diagnosis kind expected)
    "none": (lambda s, n: s, None),
    "normalize": (lambda s, n: s.replace(f"normalize({n[0]})", n[0]), "normalize"),
    "sign": (lambda s, n: s.replace(f"normalize(-{n[1]})", f"normalize({n[1]})"), "negated"),
    "clamp": (lambda s, n: s.replace(f"max(dot({n[4]}, {n[5]}), 0.0)", f"dot({n[4]}, {n[5]})"), "unclamped"),
    "factor": (lambda s, n: s.replace(f"= {n[6]} *", f"= 2.0 * {n[6]} *"), "factor"),
}


def source(names: tuple[str, ...]) -> str:
    nin, light, ld, md, nn, ll, ndl, res, out = names
    return (f"#version 330 core\nin vec3 {nin};\nuniform vec3 {light};\nuniform vec3 {ld};\nuniform vec3 {md};\n"
            f"out vec4 {out};\n\nvoid main() {{\n    vec3 {nn} = normalize({nin});\n"
            f"    vec3 {ll} = normalize(-{light});\n    float {ndl} = max(dot({nn}, {ll}), 0.0);\n"
            f"    vec3 {res} = {ndl} * {ld} * {md};\n    {out} = vec4({res}, 1.0);\n}}\n")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=100)
    ap.add_argument("--json", metavar="FILE", help="Write the numbers as JSON.")
    args = ap.parse_args()
    rng = random.Random(14)
    planted = {}
    with tempfile.TemporaryDirectory() as folder:
        for i in range(args.count):
            names, bug = rng.choice(NAMES), rng.choice(list(BUGS))
            text = BUGS[bug][0](source(names), names)
            assert bug == "none" or text != source(names), bug
            path = Path(folder) / f"s{i:03d}_{bug}.frag"
            path.write_text(text)
            planted[str(path)] = BUGS[bug][1]
        t = time.perf_counter()
        proc = subprocess.run([sys.executable, "-m", "shaderdbg", "grade", folder, "--against", "diffuse", "--json"],
                              capture_output=True, text=True)
        wall = time.perf_counter() - t
    rows = json.loads(proc.stdout)
    right = 0
    for r in rows:
        want = planted[r["submission"]]
        got = r["first_failure"]
        ok = (r["verdict"] == "pass") if want is None else (got is not None and got["kind"] == want)
        right += ok
    print(f"{len(rows)} submissions graded in {wall:.1f} s ({1000 * wall / len(rows):.0f} ms each, one process, "
          f"start-up included); {right} graded as planted (a pass where no bug, the planted bug's diagnosis where one)")
    if args.json:
        Path(args.json).write_text(json.dumps({"count": len(rows), "wall_s": wall, "graded_as_planted": right}))


if __name__ == "__main__":
    main()
