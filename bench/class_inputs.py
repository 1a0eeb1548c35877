"""How many correct submissions of a class pass their paper whole, and how many inputs are matched right.

A class folder holds a ``manifest.json``: one entry per submission with its file, the bundled shader
it answers (``against``), whether it is correct, and its names for the paper's inputs. Each family's
submissions are checked in one ``shaderdbg check … --against NAME --json`` process; the figures are
the correct submissions passing every step, and the paper inputs mapped to the manifest's name.

    python bench/class_inputs.py /path/to/class            # this checkout
    python bench/class_inputs.py /path/to/class --bugs     # the one-bug submissions: their inputs mapped
    PYTHONPATH=/path/to/other/checkout python bench/class_inputs.py /path/to/class
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from collections import defaultdict
from pathlib import Path


def main(folder: str, correct: bool = True) -> None:
    root = Path(folder)
    manifest = json.loads((root / "manifest.json").read_text())
    by_family = defaultdict(list)
    for entry in manifest:
        if entry["correct"] == correct and entry.get("bug") != "broken":
            by_family[entry["against"]].append(entry)
    passed = total = right = inputs = 0
    started = time.perf_counter()
    for against, entries in by_family.items():
        paths = [str(root / e["file"]) for e in entries]
        done = subprocess.run([sys.executable, "-m", "shaderdbg", "check", *paths, "--against", against, "--json"],
                              capture_output=True, text=True)
        try:
            shaders = {Path(s["shader"]).name: s for s in json.loads(done.stdout)["shaders"]}
        except (json.JSONDecodeError, KeyError):
            print(f"{against}: no report ({done.stderr.strip().splitlines()[-1:]})")
            continue
        for e in entries:
            out = shaders.get(Path(e["file"]).name)
            total += 1
            ok = out is not None and out.get("verdict") == "pass"
            passed += ok
            mapped = {m["paper"]: m["student"] for m in (out or {}).get("mapping", []) if m["kind"] == "input"}
            good = sum(mapped.get(p) == s for p, s in e["inputs"].items())
            right += good
            inputs += len(e["inputs"])
            if not correct and ok:
                print(f"  {e['id']}: passes: its bug ({e['bug']}) shows in no probe scene")
            if correct and not ok or not correct and good < len(e["inputs"]):
                first = (out or {}).get("first_failure")
                print(f"  {e['id']}: {out.get('verdict') if out else 'no report'}, first failure {first}, "
                      f"inputs {good}/{len(e['inputs'])} ({', '.join(e['transforms'])})")
    seconds = time.perf_counter() - started
    what = "correct submissions passing whole" if correct else "one-bug submissions passing (should be none)"
    print(f"{what}: {passed} of {total}; inputs mapped as the manifest says: {right} of {inputs}; {seconds:.0f} s")


if __name__ == "__main__":
    main(sys.argv[1], "--bugs" not in sys.argv[2:])
