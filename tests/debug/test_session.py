"""The stepping engine on its own (no protocol): the stack over void helpers, moves both ways, line
breakpoints with conditions, hit conditions and log messages, discard and data breakpoints, a global
seen from every frame, evaluate, setting an input, and a saved shader traced again."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from shaderdbg.debug import Breakpoint, Session, Target
from shaderdbg.errors import BadValue, UsageError

HERE = Path(__file__).parent
VOID = str(HERE / "void_discard.frag")
LOOP = str(HERE / "helper_loop.frag")
#: acc sums 0+1+2+3 = 6 > v_uv.x = 0.5: the fragment is discarded at line 18
SET = {"v_uv": "0.5,0.5"}


def _line(path: str, text: str) -> int:
    return next(n for n, line in enumerate(Path(path).read_text().splitlines(), 1) if text in line)


@pytest.fixture
def void(shaderdbg):
    return Session(Target(VOID, pixel=(0, 0), set=SET), shaderdbg)


def test_a_void_helper_returns_to_its_caller_and_step_over_skips_it(void):
    s = void
    call, body = _line(VOID, "add(float(i));"), _line(VOID, "acc += vec3(k)")
    s.set_breakpoints([Breakpoint(body)])
    stop = s.resume()
    assert stop.reason == "breakpoint" and [(f.function, f.line, f.iteration) for f in s.stack()] == \
        [("add", body, None), ("main", call, 1)]
    assert s.step_out().reason == "step" and (s.step.line, len(s.stack())) == (call, 1)
    lines = []
    for _ in range(3):                        # over the next call: the loop's line, then the call's line
        s.next()
        lines.append((s.step.line, len(s.stack())))
    assert lines == [(_line(VOID, "for (int i"), 1), (call, 1), (_line(VOID, "for (int i"), 1)]
    s.step_back()
    assert (s.step.line, s.stack()[0].iteration) == (call, 2)
    s.step_back()                              # back into the helper's last line
    assert (s.step.line, s.stack()[0].function) == (body, "add")


def test_a_global_is_a_local_of_every_frame(void):
    s = void
    s.set_breakpoints([Breakpoint(_line(VOID, "void add("), hit_condition="3")])
    s.resume()
    assert s.stack()[1].iteration == 3
    # acc was written by the helper's earlier runs: 0 + 1 = 1, seen inside the third run and in main
    assert s.locals(0)["acc"].value.tolist() == [1.0, 1.0, 1.0] == s.locals(1)["acc"].value.tolist()
    assert s.locals(0)["k"].value.tolist() == [2.0] and "k" not in s.locals(1)


def test_conditions_hit_conditions_and_log_messages(void):
    s = void
    body = _line(VOID, "acc += vec3(k)")
    bps = s.set_breakpoints([Breakpoint(body, condition="acc.x >= 3.0 && k != 3.0"),
                             Breakpoint(body, log_message="k={k} acc={acc}"),
                             Breakpoint(body, hit_condition="% 2", condition="!(k < 0.0)")])
    assert [len(b.hits) for b in bps] == [1, 4, 2]
    stop = s.resume()
    assert stop.breakpoints == (bps[2].id,) and s.locals()["k"].value.tolist() == [1.0]
    assert stop.logs == ("k=0.0 acc=(0.0, 0.0, 0.0)", "k=1.0 acc=(1.0, 1.0, 1.0)")
    stop = s.resume()
    assert set(stop.breakpoints) == {bps[0].id} and s.locals()["k"].value.tolist() == [2.0]
    never = s.set_breakpoints([Breakpoint(body, condition="k > 10.0"), Breakpoint(body, condition="nope > 1.0")])
    assert never[0].verified and not never[0].hits and "never holds" in never[0].message
    assert "'nope' has no value" in never[1].message


def test_discard_and_data_breakpoints(void):
    s = void
    s.set_exceptions(["discard"])
    stop = s.resume()
    assert stop.reason == "exception" and s.step.line == _line(VOID, "discard;")
    s.position = s.entry()
    s.set_exceptions([])
    s.watch(["total"])
    assert s.resume().reason == "data breakpoint" and s.step.line == _line(VOID, "float total")
    assert s.resume().reason == "end" and s.position == len(s.steps) - 1
    assert s.reverse().reason == "data breakpoint"
    assert s.reverse().reason == "entry"
    with pytest.raises(UsageError, match="no step assigns 'nothing'"):
        s.watch(["nothing"])
    with pytest.raises(UsageError, match="unknown exception filter 'oops'"):
        s.set_exceptions(["oops"])


def test_evaluate_reads_the_trace_or_captures_and_set_value_runs_again(shaderdbg):
    s = Session(Target(LOOP, pixel=(0, 0), set={"v_uv": "0.25,0.5", "u_gain": "2"}), shaderdbg)
    s.set_breakpoints([Breakpoint(_line(LOOP, "acc += s"))])
    s.resume()
    node, where = s.evaluate("light", frame=0)
    assert where == "trace" and [c.name for c in node.children] == ["color", "k"]
    node, where = s.evaluate("m[1].y")
    assert (where, node.text) == ("trace", "4.0")
    node, where = s.evaluate("acc + light.k")
    assert where == "capture" and node.text == str(np.float32(0.125 + 2.0))
    with pytest.raises(BadValue, match="not a function"):
        s.evaluate("frobnicate(acc)")
    s.set_value("v_uv.x", "1.0")           # one component of an input: the run again, the cursor kept
    assert s.inputs()["v_uv"].value.tolist() == [1.0, 0.5]
    assert s.step.line == _line(LOOP, "acc += s") and s.locals()["acc"].value.tolist() == [2.0]
    with pytest.raises(UsageError, match="not an input or uniform"):
        s.set_value("acc", "1")
    with pytest.raises(BadValue):
        s.set_value("u_gain", "not a number")
    assert s.uniforms()["u_gain"].value.tolist() == [2.0]       # a bad value keeps the last run


def test_a_saved_shader_is_traced_again(shaderdbg, tmp_path):
    path = tmp_path / "s.frag"
    path.write_text(Path(VOID).read_text())
    s = Session(Target(str(path), pixel=(0, 0), set=SET), shaderdbg)
    assert path.resolve() in Target(str(path)).watched_files() and s.target.source_path() == path.resolve()
    s.set_breakpoints([Breakpoint(_line(VOID, "float total"))])
    path.write_text(Path(VOID).read_text().replace("acc.x;", "acc.x * 10.0;"))
    s.load()
    s.resume()
    assert s.locals()["total"].value.tolist() == [60.0]


def test_nan_stops_where_a_nan_is_made_not_where_it_is_carried(shaderdbg):
    """u_dir is 0 (unset): normalize makes NaN inside the helper; log(-0.5) makes another. The helper's
    return, the caller's d, k, the second helper's parameter and result, c and the output only carry them."""
    path = str(HERE / "nan_origins.frag")
    s = Session(Target(path, pixel=(0, 0), set=SET), shaderdbg)
    s.set_exceptions(["nan"])
    stops = []
    while (stop := s.resume()).reason != "end":
        stops.append((stop.reason, s.step.line, s.stack()[0].function))
    assert stops == [("exception", _line(path, "normalize(v)"), "unit"), ("exception", _line(path, "log("), "main")]
    carried = [st for st in s.steps if st.kind == "assign" and st.value is not None and np.isnan(st.value).any()]
    assert len(carried) > 5          # NaN reached d, k, a, b, z, c, frag_color: none of them stopped
