"""`shaderdbg dap` driven over stdio by a DAP client, on real GL: a breakpoint in a helper called in a
loop, the stack with the caller's line and iteration, locals as `trace --json` gives them, steps both
ways, evaluate as `inspect --line --hit` captures, setVariable, a NaN stop, and errors as responses."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import run_cli

from .dap_client import DapClient

SHADER = str(Path(__file__).with_name("helper_loop.frag"))
#: v_uv.x = 0.25: the helper squares 0.25, 1.25, 2.25 (exact in float32), times u_gain = 2
LAUNCH = {"shader": SHADER, "pixel": [1, 2], "set": {"v_uv": [0.25, 0.5], "u_gain": 2}}
SQ_LINE, R_LINE, CALL_LINE, NORMALIZE_LINE = 10, 11, 21, 24


def _line_of(text: str) -> int:
    return next(n for n, line in enumerate(Path(SHADER).read_text().splitlines(), 1) if text in line)


def test_the_lines_named_here_are_the_shaders():
    assert (SQ_LINE, R_LINE, CALL_LINE, NORMALIZE_LINE) == (
        _line_of("sq = x * x"), _line_of("float r ="), _line_of("shade(v_uv.x"), _line_of("normalize("))


@pytest.fixture
def client(shaderdbg):
    c = DapClient("--no-watch")
    yield c
    c.close()


def _trace_steps() -> list[dict]:
    out = run_cli("trace", "--shader", SHADER, "--at", "1,2", "--set", "v_uv=0.25,0.5", "--set", "u_gain=2",
                  "--json").stdout
    return json.loads(out)["steps"]


def test_a_session_through_breakpoints_steps_stack_variables_and_evaluate(client, shaderdbg):
    caps = client.request("initialize", {"adapterID": "shaderdbg", "linesStartAt1": True})["body"]
    assert caps["supportsStepBack"] and caps["supportsConditionalBreakpoints"]
    assert {f["filter"] for f in caps["exceptionBreakpointFilters"]} == {"nan", "discard"}
    client.request("launch", LAUNCH)
    client.event("initialized")
    bps = client.request("setBreakpoints", {"source": {"path": SHADER},
                                            "breakpoints": [{"line": SQ_LINE}]})["body"]["breakpoints"]
    assert bps[0]["verified"] and bps[0]["line"] == SQ_LINE
    client.request("configurationDone")
    steps = _trace_steps()

    # once per iteration, the stack shows main's calling line and the iteration
    for iteration in (1, 2, 3):
        stop = client.event("stopped")["body"] if iteration == 1 else client.stopped("continue")
        assert stop["reason"] == "breakpoint"
        frames = client.top()
        assert [(f["name"], f["line"]) for f in frames] == [("shade", SQ_LINE),
                                                          (f"main (iteration {iteration})", CALL_LINE)]
        assert frames[0]["source"]["path"] == str(Path(SHADER).resolve())
        # the helper's locals are the trace's values at that step
        shown = client.variables(frames[0]["id"])
        # the trace names it sq@9: main declares an `sq` too
        assigned = [s for s in steps if s["line"] == SQ_LINE and s["variable"] == "sq@9"][iteration - 1]
        x = [s for s in steps if s["function"] == "shade" and s["variable"] == "x"][iteration - 1]
        assert shown["sq"]["value"] == str(np.float32(assigned["value"][0]))
        assert shown["x"]["value"] == str(np.float32(x["value"][0]))
        assert shown["sq"]["value"] == str(np.float32((0.25 + iteration - 1) ** 2))

    # main's frame: its own locals, a struct's fields and a matrix's columns as children
    main = client.variables(frames[1]["id"])
    assert main["acc"]["value"] == str(np.float32(2 * (0.0625 + 1.5625)))
    light = client.children(main["light"]["variablesReference"])
    assert light["k"]["value"] == "2.0"
    assert [c["value"] for c in client.children(light["color"]["variablesReference"]).values()] == \
        ["0.5", "0.25", "1.0"]
    columns = client.children(main["m"]["variablesReference"])
    assert [c["value"] for c in columns.values()] == ["(1.0, 2.0)", "(3.0, 4.0)"]
    inputs = client.variables(frames[1]["id"], "Inputs")
    assert inputs["v_uv"]["value"] == "(0.25, 0.5)"

    # stepBack returns to the previous step: the helper's entry with its parameter; next comes back
    back = client.stopped("stepBack")
    assert back["reason"] == "step" and client.top()[0]["line"] == _line_of("float shade(")
    client.stopped("next")
    assert client.top()[0]["line"] == SQ_LINE

    # evaluate: a recorded name from the trace, anything else captured as inspect --line --hit does
    e = client.request("evaluate", {"expression": "sq", "frameId": 1, "context": "watch"})["body"]
    assert e["result"] == str(np.float32(2.25 ** 2))
    e = client.request("evaluate", {"expression": "sq * 3.0 + x", "frameId": 1, "context": "repl"})["body"]
    captured = shaderdbg.inspect(SHADER, "sq * 3.0 + x", line=SQ_LINE, hit=3, at=[(1, 2)],
                                 set=LAUNCH["set"]).at(1, 2)
    assert e["result"] == str(np.float32(captured.value[0])) == str(np.float32(2.25 ** 2 * 3 + 2.25))
    bad = client.request("evaluate", {"expression": "sq +* 2", "frameId": 1}, ok=False)
    assert "cannot read the expression" in bad["message"]

    # setVariable of a uniform runs again: the next values are as inspect --set gives them
    uniforms = client.variables(1, "Uniforms")
    ref = client.request("scopes", {"frameId": 1})["body"]["scopes"][2]["variablesReference"]
    assert uniforms["u_gain"]["value"] == "2.0"
    set_to = client.request("setVariable", {"variablesReference": ref, "name": "u_gain", "value": "3"})["body"]
    assert set_to["value"] == "3.0"
    client.event("stopped")
    client.stopped("next")
    assert client.top()[0]["line"] == R_LINE
    r = client.variables(1)["r"]["value"]
    expected = shaderdbg.inspect(SHADER, "r", line=R_LINE, hit=3, at=[(1, 2)],
                                 set={**LAUNCH["set"], "u_gain": 3}).at(1, 2)
    assert r == str(np.float32(expected.value[0])) == str(np.float32(2.25 ** 2 * 3))
    local = client.request("setVariable", {"variablesReference": 1, "name": "r", "value": "1"}, ok=False)
    assert "cannot be set" in local["message"]

    # a conditional breakpoint, then "NaN or Inf produced" at the normalize of a zero vector
    client.stopped("reverseContinue")
    client.request("setBreakpoints", {"source": {"path": SHADER},
                                      "breakpoints": [{"line": R_LINE, "condition": "r > 10.0"}]})
    client.request("setExceptionBreakpoints", {"filters": ["nan"]})
    client.stopped("reverseContinue")           # back to the start of the run
    stop = client.stopped("continue")
    assert stop["reason"] == "breakpoint" and client.top()[1]["name"] == "main (iteration 3)"
    stop = client.stopped("continue")
    assert stop["reason"] == "exception" and client.top()[0]["line"] == NORMALIZE_LINE
    assert "NaN or Inf" in stop["description"]

    # a log point says and does not stop; stepOut returns to the calling line; a data breakpoint on acc
    client.request("setExceptionBreakpoints", {"filters": []})
    client.request("setBreakpoints", {"source": {"path": SHADER}, "breakpoints": [
        {"line": SQ_LINE}, {"line": R_LINE, "logMessage": "r={r} at x={x}"}]})
    client.stopped("reverseContinue")            # the third hit of the sq line, back from the normalize
    client.stopped("reverseContinue")
    assert client.stopped("reverseContinue")["reason"] == "breakpoint"      # the first hit
    client.outputs.clear()
    assert client.stopped("continue")["reason"] == "breakpoint"
    assert client.outputs == [f"r={np.float32(0.0625 * 3)} at x=0.25\n"]      # u_gain is 3 now
    out = client.stopped("stepOut")
    assert [(f["name"], f["line"]) for f in client.top()] == [("main (iteration 2)", CALL_LINE)], out
    ref = client.request("scopes", {"frameId": 1})["body"]["scopes"][0]["variablesReference"]
    info = client.request("dataBreakpointInfo", {"variablesReference": ref, "name": "acc"})["body"]
    assert info["dataId"] == "acc"
    client.request("setBreakpoints", {"source": {"path": SHADER}, "breakpoints": []})
    client.request("setDataBreakpoints", {"breakpoints": [{"dataId": "acc"}]})
    stop = client.stopped("continue")
    assert stop["reason"] == "data breakpoint" and client.top()[0]["line"] == _line_of("acc += s")
    # u_gain is 3 over the whole run now: acc = 3 · (0.25² + 1.25²)
    assert client.variables(1)["acc"]["value"] == str(np.float32(3 * (0.0625 + 1.5625)))


def test_bad_requests_are_error_responses_and_a_saved_shader_restarts(shaderdbg, tmp_path):
    shader = tmp_path / "s.frag"
    shader.write_text(Path(SHADER).read_text())
    c = DapClient()
    try:
        c.request("initialize", {"adapterID": "shaderdbg"})
        missing = c.request("launch", {"shader": "no_such_shader.frag"}, ok=False)
        assert "no_such_shader" in missing["message"]
        assert "pixel" in c.request("launch", {"shader": SHADER, "pixel": "middle"}, ok=False)["message"]
        assert "unknown launch argument 'pixle'" in c.request("launch", {"shader": SHADER, "pixle": [0, 0]},
                                                              ok=False)["message"]
        assert "outside the 64x64 frame" in c.request("launch", {"shader": SHADER, "pixel": [99, 0]},
                                                      ok=False)["message"]
        assert "send 'launch' first" in c.request("stackTrace", {"threadId": 1}, ok=False)["message"]
        assert "must be an object" in c.request("launch", [SHADER], ok=False)["message"]
        c.proc.stdin.write(b"Content-Length: 2\r\n\r\n[]")             # not a message: said, then skipped
        c.proc.stdin.flush()
        assert "a message is a JSON object" in c.event("output")["body"]["output"]
        c.request("launch", {**LAUNCH, "shader": str(shader), "stopOnEntry": True})
        c.event("initialized")
        bps = c.request("setBreakpoints", {"source": {"path": str(shader)}, "breakpoints": [
            {"line": SQ_LINE, "condition": "sq >"}, {"line": SQ_LINE, "hitCondition": "every other"},
            {"line": 999}]})["body"]["breakpoints"]
        assert [b["verified"] for b in bps] == [False, False, False]
        assert "cannot read" in bps[0]["message"] and "hit condition" in bps[1]["message"]
        other = c.request("setBreakpoints", {"source": {"path": SHADER}, "breakpoints": [{"line": SQ_LINE}]})
        assert "not the shader being debugged" in other["body"]["breakpoints"][0]["message"]
        c.request("configurationDone")
        assert c.event("stopped")["body"]["reason"] == "entry"
        assert "unsupported request 'frobnicate'" in c.request("frobnicate", ok=False)["message"]
        assert c.top()[0]["line"] == _line_of("Light light =")
        # saved: traced again at the same pixel, from the start
        shader.write_text(Path(SHADER).read_text().replace("float acc = 0.0;", "float acc = 100.0;"))
        assert c.event("stopped")["body"]["reason"] == "entry"
        for _ in range(2):
            c.stopped("next")
        assert c.top()[0]["line"] == _line_of("float acc =") and c.variables(1)["acc"]["value"] == "100.0"
    finally:
        c.close()
    assert c.proc.returncode == 0
