"""The long fuzz run (issue 12): mutated bundled shaders and odd option values through the CLI.

    .venv/bin/python bench/fuzz.py                    # 2,000 cases, seed 12, in one process
    .venv/bin/python bench/fuzz.py --cases 5000 --seed 7
    .venv/bin/python bench/fuzz.py --isolated         # each case in its own process, with a timeout:
                                                      # a segfault or a hang shows as one
    .venv/bin/python bench/fuzz.py --json /tmp/fuzz.json

The cases and the property are ``shaderdbg.measure.fuzz``'s (the suite's ``tests/measure/test_fuzz.py`` runs 300 of
them under Hypothesis): exit 0 with the values the shader itself gives (its output drawn as
written with moderngl alone, within ``fuzz.ULPS``) where the scene allows a reference, or a
non-zero exit with one ``error:`` line; never a traceback. Prints the counts by verdict and by
mutation, the most common errors, and every failure; exits 1 when any case failed.
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import subprocess
import sys
import tempfile
import time
import traceback
from pathlib import Path

from click.testing import CliRunner

from shaderdbg import render
from shaderdbg.measure import fuzz
from shaderdbg.cli import cli


def in_process(case: fuzz.Case, path: Path, reference) -> fuzz.Outcome:
    args = [a.replace("{shader}", str(path)) for a in case.args]
    result = CliRunner().invoke(cli, args, catch_exceptions=True)
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        text = "".join(traceback.format_exception(result.exception)).strip().splitlines()
        return fuzz.Outcome("FAIL", -1, "a traceback", text[-1])
    return fuzz.check(case, result.exit_code, result.stdout, result.stderr, reference)


def isolated(case: fuzz.Case, path: Path, reference, timeout: float) -> fuzz.Outcome:
    args = [a.replace("{shader}", str(path)) for a in case.args]
    try:
        done = subprocess.run([sys.executable, "-m", "shaderdbg", *args], capture_output=True, text=True,
                              timeout=timeout, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return fuzz.Outcome("FAIL", -1, f"a hang (over {timeout:g} s)")
    if done.returncode < 0:
        return fuzz.Outcome("FAIL", done.returncode, f"killed by signal {-done.returncode}")
    return fuzz.check(case, done.returncode, done.stdout, done.stderr, reference)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cases", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=12)
    parser.add_argument("--isolated", action="store_true", help="each case in its own process")
    parser.add_argument("--timeout", type=float, default=60.0, help="with --isolated: seconds a case may take")
    parser.add_argument("--json", help="write the counts and failures here")
    parser.add_argument("--top", type=int, default=15, help="how many kinds of error to list")
    opts = parser.parse_args(argv)

    reference = fuzz.Reference(render.context())
    verdicts, by_mutation, errors = collections.Counter(), collections.defaultdict(collections.Counter), \
        collections.Counter()
    failures = []
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "fuzz.frag"
        for i in range(opts.cases):
            case = fuzz.make_case(fuzz.RandomPicker(opts.seed * 1_000_003 + i))
            path.write_text(case.source)
            outcome = (isolated(case, path, reference, opts.timeout) if opts.isolated
                       else in_process(case, path, reference))
            verdicts[outcome.verdict] += 1
            by_mutation[case.mutation.split(" ")[0]][outcome.verdict] += 1
            if outcome.verdict == "error":
                errors[_shape(outcome.first_line)] += 1
            if outcome.verdict == "FAIL":
                failures.append({"case": i, "why": outcome.why, "line": outcome.first_line,
                                 "mutation": case.mutation, "origin": case.origin,
                                 "args": [a for a in case.args if "{shader}" not in a][:16]})
            if (i + 1) % 250 == 0:
                print(f"  {i + 1} cases, {time.perf_counter() - start:.0f} s: {dict(verdicts)}", file=sys.stderr)
    elapsed = time.perf_counter() - start
    print(f"{opts.cases} cases (seed {opts.seed}, {'isolated' if opts.isolated else 'in process'}) "
          f"in {elapsed:.0f} s")
    for verdict in ("checked", "ok", "error", "FAIL"):
        print(f"  {verdict:8} {verdicts[verdict]}")
    print("by mutation (checked / ok / error / FAIL):")
    for kind, counts in sorted(by_mutation.items()):
        print(f"  {kind:14} {counts['checked']:5} {counts['ok']:5} {counts['error']:5} {counts['FAIL']:5}")
    print("most common errors:")
    for shape, count in errors.most_common(opts.top):
        print(f"  {count:5}  {shape}")
    for f in failures:
        print(f"FAIL case {f['case']}: {f['why']} {f['line']}\n     {f['origin']}: {f['mutation']}; {f['args']}")
    if opts.json:
        Path(opts.json).write_text(json.dumps({"cases": opts.cases, "seed": opts.seed, "seconds": elapsed,
                                               "verdicts": verdicts, "failures": failures,
                                               "by_mutation": by_mutation}, indent=1))
    return 1 if failures else 0


def _shape(line: str) -> str:
    """An error line with its paths, numbers and quoted names blanked, to count alike errors together."""
    import re
    line = re.sub(r"/\S+", "PATH", line)
    line = re.sub(r"'[^']*'", "'…'", line)
    return re.sub(r"\d+", "N", line)[:110]


if __name__ == "__main__":
    sys.stdout.flush()
    code = main()
    sys.stdout.flush()
    os._exit(code)
