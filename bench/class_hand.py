"""A class of student submissions written by hand (not by class_gen's transformations), each validated by rendering.

    .venv/bin/python bench/class_hand.py                         # into /work/class-hand (refuses a non-empty folder)
    .venv/bin/python bench/class_hand.py --out /tmp/hand --force
    .venv/bin/python bench/class_hand.py --texts class_hand2_texts --out /work/class-hand2   # a second class
    .venv/bin/python bench/grade_class.py /work/class-hand --details

The shaders below (bench/class_hand_texts.py) are written the ways students in a lighting lab write them and
bench/class_gen.py does not: the colour accumulated with `+=` and `*=`, `clamp(dot(n, l), 0.0, 1.0)`,
normalisation written out (`l /= length(l)`, `x * inversesqrt(dot(x, x))`), swizzles, `const` locals, a `for`
loop over one light, a Light / Material struct handed to a helper, `in` / `inout` parameters, prototypes with
the body after main, `#define` names for uniforms, helpers returning vec4, `step` guards, `if (ndl > 0.0) {…}`
blocks, French / German / abbreviated names, one temporary reused for two things, several statements on a line
and expressions split over lines. Each text is one template; a second submission renames its inputs and
uniforms (a few name substitutions). A one-bug submission is a template with one student mistake typed into it
(a text replaced where it occurs once); its `bug_lines` are the lines of the submission that the replacement
changed, its `steps_changed` the bundled shader's steps whose operation the mistake alters, chosen by hand.
`--texts MODULE` takes the templates from another module of bench/ with the same RENAMES and TEMPLATES
(bench/class_hand2_texts.py: a second class, other students' styles and mistakes), validated the same way.

Validation (class_gen's Renderer, ulps, differs, scenes, probe_scenes): a correct submission must equal the
bundled shader within `--ulp` ULP (default 4) in the default scene and class_gen's own scenes (and its three
perturbed ones); a one-bug one must differ visibly (class_gen.differs) in at least one of them. What fails is
dropped and listed, never written. The manifest (<out>/manifest.json) has class_gen's format: id, family,
against, file, vert, correct, bug, bug_note, bug_line, bug_lines, steps_changed, transforms, naming, inputs,
shows_in (class_gen's scenes and `probe:NAME` for the checker's probe scenes where the bug shows), max_ulp.
"""

from __future__ import annotations

import argparse
import difflib
import importlib
import json
import random
import re
import sys
from collections import Counter
from pathlib import Path

from class_gen import FAMILIES, SHADERS, Renderer, differs, parse, probe_scenes, scenes, ulps

IDENT = re.compile(r"(?<![.\w])([A-Za-z_]\w*)\b")


def renamed(text: str, names: dict[str, str]) -> str:
    """`text` with every identifier `names` holds replaced (a field after a dot is left alone)."""
    return IDENT.sub(lambda m: names.get(m.group(1), m.group(1)), text)


def changed_lines(before: str, after: str) -> list[int]:
    """The 1-based lines of `after` that differ from `before` (a replacement, not a deletion of whole lines)."""
    a, b = before.splitlines(), after.splitlines()
    lines = []
    for op, _i1, _i2, j1, j2 in difflib.SequenceMatcher(a=a, b=b, autojunk=False).get_opcodes():
        if op == "delete":
            raise ValueError("a bug must change lines, not delete them")
        if op in ("replace", "insert"):
            lines += range(j1 + 1, j2 + 1)
    return lines


def submissions(texts: str = "class_hand_texts") -> list[dict]:
    """Every submission the templates of the module `texts` make, before validation: text, inputs, what is planted."""
    module = importlib.import_module(texts)
    out = []
    for k, t in enumerate(module.TEMPLATES):
        fam = t["family"]
        paper = parse(fam)
        variants = [("own", {})] + [("renamed", module.RENAMES[fam])] * (t.get("variants", 2) - 1)
        for v, (naming, names) in enumerate(variants):
            text = renamed(t["text"], names).lstrip("\n")
            inputs = {}
            for _, n in paper.inputs + paper.uniforms:
                gl = t.get("inputs", {}).get(n, n)
                head, dot, rest = gl.partition(".")
                inputs[n] = names.get(head, head) + dot + rest
            base = {"family": fam, "template": k, "text": text, "inputs": inputs, "naming": naming,
                    "transforms": list(t["styles"]) + ([f"names:{naming}"] if names else [])}
            out.append(dict(base, correct=True, bug=None, bug_note=None, bug_lines=[], steps_changed=[]))
            for bug in t.get("bugs", []):
                if bug.get("variant", 0) != v:
                    continue
                old, new = renamed(bug["old"], names), renamed(bug["new"], names)
                if text.count(old) != 1:
                    raise ValueError(f"template {k} ({fam}): {old!r} occurs {text.count(old)} times")
                bugged = text.replace(old, new)
                out.append(dict(base, text=bugged, correct=False, bug=bug["kind"], bug_note=bug.get("note", ""),
                                bug_lines=changed_lines(text, bugged), steps_changed=list(bug["steps"])))
    return out


def generate(out: Path, ulp_limit: int, seed: int, log=print, texts: str = "class_hand_texts") -> list[dict]:
    """Validate every submission of the module `texts` by rendering, write those that pass under `out`, return the
    manifest."""
    rend = Renderer()
    fam_scenes = {f: scenes(f, random.Random(f"{seed}:{f}")) for f in FAMILIES}
    fam_probes = {f: probe_scenes(f) for f in FAMILIES}
    papers = {f: parse(f) for f in FAMILIES}
    originals = {}
    for f, sh in papers.items():
        text = (SHADERS / f"{f}.frag").read_text()
        gl = {n: n for _, n in sh.inputs + sh.uniforms}
        utypes = {n: t for t, n in sh.uniforms}
        originals[f] = {name: rend.render(text, "330", sh.inputs, gl, utypes, sc)
                        for name, sc in {**fam_scenes[f], **fam_probes[f]}.items()}
    counts = {f: 0 for f in FAMILIES}
    entries, dropped = [], []
    for sub in submissions(texts):
        f, sh = sub["family"], papers[sub["family"]]
        utypes = {n: t for t, n in sh.uniforms}
        what = f"template {sub['template']} ({f}, {sub['naming']}, {sub['bug'] or 'correct'})"
        version = "120" if sub["text"].startswith("#version 120") else "330"
        try:
            got = {name: rend.render(sub["text"], version, sh.inputs, sub["inputs"], utypes, sc)
                   for name, sc in fam_scenes[f].items()}
        except Exception as exc:
            dropped.append(f"{what}: does not render: {' '.join(str(exc).split())[:300]}")
            continue
        dist = {name: int(ulps(got[name], originals[f][name]).max()) for name in got}
        if sub["correct"]:
            if max(dist.values()) > ulp_limit:
                far = {k: v for k, v in dist.items() if v > ulp_limit}
                dropped.append(f"{what}: correct one differs by {far} ULP")
                continue
            shows = []
        else:
            shows = [name for name in got if differs(got[name], originals[f][name])]
            if not shows:
                dropped.append(f"{what}: the bug does not show in any scene")
                continue
            for name, sc in fam_probes[f].items():
                mine = rend.render(sub["text"], version, sh.inputs, sub["inputs"], utypes, sc)
                if differs(mine, originals[f][name]):
                    shows.append(name)
        counts[f] += 1
        ident = f"{f}-h{counts[f]:03d}" + ("" if sub["correct"] else f"-{sub['bug']}")
        path = out / f / f"{ident}.frag"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(sub["text"])
        entries.append({
            "id": ident, "family": f, "against": f, "file": str(path.relative_to(out)), "vert": None,
            "correct": sub["correct"], "bug": sub["bug"], "bug_note": sub["bug_note"],
            "bug_line": sub["bug_lines"][0] if sub["bug_lines"] else None, "bug_lines": sub["bug_lines"],
            "steps_changed": sub["steps_changed"], "transforms": sub["transforms"], "naming": sub["naming"],
            "inputs": sub["inputs"], "shows_in": shows, "max_ulp": max(dist.values()),
        })
    log(f"written {sum(e['correct'] for e in entries)} correct, {sum(not e['correct'] for e in entries)} one-bug; "
        f"dropped {len(dropped)}")
    for d in dropped:
        log(f"  dropped {d}")
    return entries


def clear(out: Path, force: bool) -> None:
    """Refuse a folder that holds anything unless `force`; with it, the class's old .frag files are removed."""
    if out.exists() and any(out.iterdir()):
        if not force:
            sys.exit(f"{out} is not empty: --force replaces the class there")
        for old in out.glob("*/*.frag"):
            old.unlink()
    out.mkdir(parents=True, exist_ok=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("/work/class-hand"))
    ap.add_argument("--seed", type=int, default=22, help="the seed of class_gen's perturbed scenes")
    ap.add_argument("--ulp", type=int, default=4, help="the most a correct submission may differ (default 4 ULP)")
    ap.add_argument("--texts", default="class_hand_texts",
                    help="the module of bench/ that holds the templates (default class_hand_texts)")
    ap.add_argument("--force", action="store_true", help="replace the .frag files and manifest already there")
    args = ap.parse_args()
    try:
        module = importlib.import_module(args.texts)
    except ModuleNotFoundError:
        sys.exit(f"--texts {args.texts}: no such module in bench/")
    if not hasattr(module, "TEMPLATES") or not hasattr(module, "RENAMES"):
        sys.exit(f"--texts {args.texts}: the module has no TEMPLATES and RENAMES")
    clear(args.out, args.force)
    entries = generate(args.out, args.ulp, args.seed, texts=args.texts)
    (args.out / "manifest.json").write_text(json.dumps(entries, indent=1) + "\n")
    tally = Counter((e["family"], "correct" if e["correct"] else "one-bug") for e in entries)
    for (f, kind), n in sorted(tally.items()):
        print(f"  {f:12s} {kind:8s} {n}")
    print(f"manifest: {args.out / 'manifest.json'}")


if __name__ == "__main__":
    main()
