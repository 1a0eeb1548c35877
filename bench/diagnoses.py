"""How right the first failure's diagnosis is, on a graded class: its variable, the planted bug's kind, or misleading.

    .venv/bin/python bench/grade_class.py /work/class --json /tmp/class.json      # grade first
    .venv/bin/python bench/diagnoses.py /work/class /tmp/class.json --details     # then read the diagnoses

Only the one-bug submissions whose first failure is at the bug's line are read (elsewhere the step itself is
wrong, and so is what is said of it). Each diagnosis is classified:

- own variable: the variable it speaks of (its first backticked name: every diagnosis begins with it) is the first
  failure's own (the grade row's `student`), and any line it names is that line;
- right kind: it says what the planted bug is, of that variable (``KINDS``: the manifest's `bug` → words a TA would
  expect, e.g. flipped_light → "negation" or "flipped", missing_normalize → "normalize"; a kind without words: "?");
- misleading: it speaks of another variable (the nearest, two values swapped) or names another line.

The JSON must come from grade_class.py with `first_student` in its rows (graded by this checkout's bench).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from collections import Counter
from pathlib import Path

_FLIP = r"negat|flipped|minus|sign"
_LEFT = r"leaves out|left out|without|missing|is 0 where|instead of|in place of"
_USED = r"in place of|instead of|where .* belongs|reads"
#: bug kind -> what a diagnosis that names it says (a regular expression, case-insensitive)
KINDS = {
    "missing_normalize": r"normaliz|unit length", "light_not_normalized": r"normaliz|unit length",
    "half_not_normalized": r"normaliz|unit length", "eye_not_normalized": r"normaliz|unit length",
    "texel_normalized_first": r"normaliz|unit length",
    "flipped_light": _FLIP, "flipped_view": _FLIP, "spot_dir_flipped": _FLIP, "surface_dir_flipped": _FLIP,
    "reflect_sign": _FLIP, "ramp_swapped": _FLIP, "view_flipped_in_half": _FLIP, "half_l_minus_v": _FLIP,
    "missing_nl_clamp": r"not clamped|max\(", "rolloff_unclamped": r"not clamped|clamp",
    "min_for_max": r"\bmin\b|min\(|clamp", "abs_for_max": r"abs|clamp|negative", "clamp_upper_half": r"clamp|0\.5",
    "ambient_left_out": _LEFT, "ambient_no_material": _LEFT, "light_colour_missing": _LEFT,
    "specular_no_light": _LEFT, "diffuse_colour_missing": _LEFT, "spot_not_applied": _LEFT,
    "half_from_light": _LEFT, "light_pos_as_dir": _LEFT + r"|position", "eye_as_view": _LEFT + r"|position",
    "diffuse_in_specular": _USED, "n_dot_v_diffuse": _USED, "r_dot_l": _USED,
    "specular_raw_normal": _USED + "|normaliz",
    "exponent_on_n_dot_l": _USED + r"|exponent|power", "smooth_swapped": _USED + r"|swap",
    "ambient_light_colour": r"extra|times|multiplied|too", "specular_diffuse_too": r"extra|times|multiplied|too",
    "alpha_zero": r"alpha", "alpha_one": r"alpha", "alpha_from_length": r"alpha",
    "missing_nl_guard": r"guard|unlit|grazing|n_dot_l|probe", "hardcoded_exponent": r"fixed power|exponent|constant",
    "pow_as_product": r"product|power|exponent|pow", "diffuse_halved": r"factor|0\.5|constant",
    "no_expansion": r"expansion|c \+ 1", "wrong_expansion": r"expansion|constant|weight|factor",
    "cutoff_flipped": r"flip|invert|compar|negat|1 −|swap", "ramp_denominator": r"constant|weight|factor|denominator",
    "reflect_args_swapped": r"swap|exchang|argument|in place of",
}
_NAMED = re.compile(r"`([^`]+)`")
#: a probe scene's note after its name: "'highlight' (the eye where the light reflects: …)"
_NOTES = re.compile(r"('[\w:.]+') \((?:[^()]|\([^()]*\))*\)")
_LINE = re.compile(r"\bline (\d+)")


def classify(row: dict) -> dict:
    """One graded row's diagnosis: own (of the first failure's variable, at its line), kind (True, False, or None: no
    words for the bug) and misleading (of another variable or line)."""
    text = row.get("diagnosis") or ""
    named = _NAMED.search(text)
    lines = {int(n) for n in _LINE.findall(text)}
    words = KINDS.get(row["bug"])
    said = _NOTES.sub(r"\1", text)        # what a probe scene is for is no word of the diagnosis
    own = named is not None and named.group(1) == row.get("first_student") and not lines - {row.get("first_line")}
    return {"own": own, "kind": None if words is None else own and bool(re.search(words, said, re.I)),
            "misleading": bool(text) and not own}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", type=Path, help="the class (its manifest.json)")
    ap.add_argument("graded", type=Path, help="grade_class.py's --json FILE")
    ap.add_argument("--details", action="store_true", help="a line per diagnosis not right on all three")
    args = ap.parse_args(argv)
    manifest = {e["id"]: e for e in json.loads((args.folder / "manifest.json").read_text())}
    rows = json.loads(args.graded.read_text())
    rows = rows.get("submissions", rows) if isinstance(rows, dict) else rows
    if rows and "first_student" not in rows[0]:
        sys.exit(f"{args.graded}: no first_student in its rows: grade with this checkout's bench/grade_class.py")
    read = [r for r in rows if not manifest[r["id"]]["correct"] and r.get("at_line")]
    counts = Counter()
    for r in read:
        c = classify(r)
        counts["own"] += c["own"]
        counts["kind"] += c["kind"] is True
        counts["no words"] += c["kind"] is None
        counts["misleading"] += c["misleading"]
        if args.details and not (c["own"] and c["kind"] and not c["misleading"]):
            flags = ("V" if c["own"] else "-") + ("K" if c["kind"] else "-") + ("M" if c["misleading"] else "")
            print(f"{flags:4} {r['id']:48} {r['first_step']} ({r.get('first_student')}, line {r['first_line']}): "
                  f"{r.get('diagnosis')}")
    print(f"{args.folder}: {len(read)} one-bug submissions first failing at the bug's line; diagnosis names its "
          f"variable {counts['own']}, the bug's kind {counts['kind']}"
          + (f" ({counts['no words']} kinds without words)" if counts["no words"] else "")
          + f", misleading {counts['misleading']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
