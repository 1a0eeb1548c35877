"""`shaderdbg dap` driven by VS Code's own debug-adapter test client (npm's
@vscode/debugadapter-testsupport ``DebugClient``): the expectations are worked out here from
`trace --json` and `inspect`, and checked there. Skips where node or the package is missing."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import run_cli

from .test_dap import CALL_LINE, LAUNCH, NORMALIZE_LINE, R_LINE, SHADER, SQ_LINE, _line_of

PACKAGE = "@vscode/debugadapter-testsupport"
#: where the package is installed once, outside the checkout (``.ci/run`` installs it there)
NODE_MODULES = Path(os.environ.get("SHADERDBG_NODE_MODULES",
                                   Path.home() / ".cache" / "shaderdbg-node" / "node_modules"))


def _client_or_skip() -> str:
    node = shutil.which("node")
    if node is None:
        pytest.skip("node is not installed: VS Code's debug-adapter test client runs on it")
    if not (NODE_MODULES / PACKAGE / "package.json").is_file():
        pytest.skip(f"{PACKAGE} is not installed in {NODE_MODULES} (npm install --prefix "
                    f"{NODE_MODULES.parent} {PACKAGE}; or set SHADERDBG_NODE_MODULES)")
    return node


def _locals_per_iteration() -> list[dict]:
    """The helper's variables at the breakpoint on `sq = x * x` in each iteration, from `trace --json`."""
    out = run_cli("trace", "--shader", SHADER, "--at", "1,2", "--set", "v_uv=0.25,0.5", "--set", "u_gain=2",
                  "--json").stdout
    steps = json.loads(out)["steps"]
    per = []
    for i, stop in enumerate(s for s in steps if s["line"] == SQ_LINE):
        helper = [s for s in steps[:stop["step"]] if s["function"] == "shade" and s["variable"]]
        entry = [s for s in helper if s["line"] == _line_of("float shade(")][i]
        # a frame's Locals name its variables plainly: `sq`, which the trace calls `sq@9` (main has one too)
        shown = {re.sub(r"@\d+$", "", s["variable"]): s["value"] for s in helper if s["step"] >= entry["step"]}
        per.append({k: str(np.float32(v[0])) for k, v in shown.items()})
    return per


def test_vscode_debug_client(shaderdbg, tmp_path):
    node = _client_or_skip()
    expression = "sq * 3.0 + x"
    evaluated = shaderdbg.inspect(SHADER, expression, line=SQ_LINE, hit=3, at=[(1, 2)], set=LAUNCH["set"]).at(1, 2)
    after = shaderdbg.inspect(SHADER, "r", line=R_LINE, hit=3, at=[(1, 2)],
                              set={**LAUNCH["set"], "u_gain": 3}).at(1, 2)
    # r = x² · 2 is 0.125, 3.125, 10.125 over the iterations: only the third passes r > 10
    runs = [s for s in shaderdbg.trace(SHADER, at=[(1, 2)], set=LAUNCH["set"]).steps(1, 2) if s.name == "r"]
    passing = [n for n, s in enumerate(runs, 1) if s.value[0] > 10.0]
    want = {"adapter": str(Path(sys.executable).with_name("shaderdbg")), "shader": str(Path(SHADER).resolve()),
            "launch": {**LAUNCH, "stopOnEntry": False},
            "lines": {"sq": SQ_LINE, "r": R_LINE, "call": CALL_LINE, "normalize": NORMALIZE_LINE,
                      "helper": _line_of("float shade(")},
            "locals": _locals_per_iteration(), "expression": expression,
            "evaluated": str(np.float32(evaluated.value[0])), "gain": "3", "gain_shown": "3.0",
            "r_after_set": str(np.float32(after.value[0])), "condition": "r > 10.0",
            "condition_iteration": passing[0]}
    assert passing == [3]
    assert len(want["locals"]) == 3 and want["locals"][1] == {"x": "1.25", "sq": "1.5625"}
    (tmp_path / "want.json").write_text(json.dumps(want))
    env = {**os.environ, "NODE_PATH": str(NODE_MODULES)}
    run = subprocess.run([node, str(Path(__file__).with_name("vscode_client.js")), str(tmp_path / "want.json")],
                         capture_output=True, text=True, env=env, timeout=60)
    assert run.returncode == 0 and run.stdout.strip() == "ok", run.stderr
