"""Traces on GL: a fragment's whole run recorded in one draw, its values bit-equal to single-probe inspections.

The contract checked here: every value in a trace equals what ``inspect VAR`` (its last value) and
``inspect VAR --line L --hit K`` (each run of an assignment) capture at the same pixel, with the
bit-exact ``bits`` encoding. Pixels are GL window coordinates (origin bottom-left).
"""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from shaderdbg import UsageError, resources
from shaderdbg.pipeline.shader import _bundled_scene_file
from tests.conftest import SHADERS, run_cli

TRACE = SHADERS / "trace"
LOOPS, HELPERS = str(TRACE / "loops.frag"), str(TRACE / "helpers.frag")
#: the test shaders' scene: uv swept over the frame (so branches go both ways), a limit for the discard
UV = {"vary": {"v_uv.x": ("0", "1")}, "vary_y": {"v_uv.y": ("0", "1")}, "size": (16, 16)}
HELPERS_SCENE = {**UV, "set": {"u_limit": "2.0"}}
PIXELS = [(1, 1), (8, 3), (14, 14), (5, 11)]
FRAGMENT_ONLY = sorted(n for n in resources.bundled_shaders() if not _bundled_scene_file(n).vert)


def _bits(step) -> list[int]:
    return [int(b) for b in step.bits]


def same_bits(a, b, gtype) -> bool:
    """Bit for bit, but a NaN's sign and payload: GLSL promises neither, and two compiled programs
    (the trace's, the inspection's) may produce NaN through different instructions."""
    a, b = np.asarray(a, np.uint32), np.asarray(b, np.uint32)
    if gtype is not None and gtype.kind == "float":
        nan_a, nan_b = np.isnan(a.view(np.float32)), np.isnan(b.view(np.float32))
        return bool(np.array_equal(nan_a, nan_b) and np.array_equal(a[~nan_a], b[~nan_b]))
    return bool(np.array_equal(a, b))


def assert_trace_matches_inspections(gl, shader, scene: dict, pixels) -> int:
    """Every variable's last traced value, and each run of a one-statement line, equal the
    inspections of it at those pixels. Returns how many values were compared."""
    trace = gl.trace(shader, at=pixels, **scene)
    compared = 0
    names = {(s.name, s.site.function) for p in pixels for s in trace.steps(*p) if s.kind in ("assign", "input")}
    sh = shaderdbg_load(shader)
    for name, function in sorted(names, key=str):
        several = len(sh.info.named(name)) > 1
        insp = gl.inspect(shader, name, function=function if several else None, encoding="bits", at=pixels, **scene)
        for x, y in pixels:
            last = trace.value(name, x, y)
            if last is None or last.site.function != function:
                continue
            got = insp.at(x, y)
            assert got.bits is not None, (name, x, y, got.state)
            assert same_bits(got.bits, last.bits, last.gtype), (shader, name, (x, y))
            compared += 1
    # each run of an assignment that stands alone on its line, by --line and --hit
    for x, y in pixels[:2]:
        for step in trace.steps(x, y):
            on_line = sh.info.statements_on(step.line)
            if step.kind != "assign" or len(on_line) != 1 or on_line[0].type not in (
                    "expression_statement", "local_declaration"):
                continue
            insp = gl.inspect(shader, step.name, line=step.line, hit=step.hit, encoding="bits", at=[(x, y)], **scene)
            assert same_bits(insp.at(x, y).bits, step.bits, step.gtype), (shader, step.name, step.line, step.hit)
            compared += 1
    return compared


def shaderdbg_load(shader):
    from shaderdbg.pipeline import load
    return load(shader)


# -- the recording ----------------------------------------------------------------------------


def test_loops_break_continue_switch_do_and_ternary(gl):
    """At uv = (0.46875, ·): i = 0, 2, 3 accumulate (1 is skipped), the loop breaks at 3 with acc = 2.34375;
    k runs 2, 4, 6; the switch takes case 6; each step is numbered with its loop iteration."""
    trace = gl.trace(LOOPS, at=[(7, 12)], **UV)        # v_uv = ((7 + 0.5) / 16, (12 + 0.5) / 16)
    steps = trace.steps(7, 12)
    acc = [float(s.value[0]) for s in trace.history("acc", 7, 12)]
    # x = 0.46875: acc = 0, then += 0.46875 * i for i = 0, 2, 3 (dyadic: exact in float32)
    assert acc == [0.0, 0.0, 0.9375, 2.34375]
    loop = [s for s in steps if s.line == 8]
    assert [(s.kind, s.iteration) for s in loop if s.kind == "branch"] == [("branch", i) for i in (1, 2, 3, 4)]
    continues = [s for s in steps if s.line == 9 and s.kind == "branch"]
    assert [bool(s.value[0]) for s in continues] == [False, True, False, False]
    assert [int(s.value[0]) for s in trace.history("k", 7, 12)] == [0, 2, 4, 6]
    do = [s for s in steps if s.line == 16]
    assert [bool(s.value[0]) for s in do] == [True, True, False] and [s.iteration for s in do] == [2, 3, 3]
    assert trace.value("scale", 7, 12).value[0] == 0.5
    ternary = next(s for s in steps if s.name == "?:")
    assert ternary.value[0] and trace.value("side", 7, 12).value[0] == 1.0
    assert trace.overflow(7, 12) == 0 and not trace.discarded(7, 12)


def test_helpers_out_parameters_early_return_and_a_discard_inside_a_helper(gl):
    trace = gl.trace(HELPERS, at=[(2, 9), (9, 9), (2, 15)], **HELPERS_SCENE)
    # (2, 9): p = (0.46875, 1.78125): split writes whole = 0, rest = 0.25 + 0.46875
    assert trace.value("whole", 2, 9).value[0] == 0.0 and trace.value("rest", 2, 9).value[0] == 0.71875
    calls = [s.name for s in trace.steps(2, 9) if s.kind == "call"]
    assert calls == ["split", "shade", "square", "square", "reject"]
    returns = [s for s in trace.steps(2, 9) if s.kind == "return"]
    assert [s.site.function for s in returns] == ["square", "square", "shade"]
    assert trace.value("m", 2, 9).gtype.name == "mat2" and trace.value("iv", 2, 9).value.tolist() == [0, -3, 7]
    assert trace.value("b", 2, 9).value.tolist() == [False, True]
    # (9, 9): whole = 1 … still below 1.5; (2, 15): s > 2 — the helper discards, nothing after is recorded
    assert trace.discarded(2, 15) and not trace.discarded(2, 9)
    last = trace.steps(2, 15)[-1]
    assert last.kind == "discard" and last.site.function == "reject"
    assert trace.value("m", 2, 15) is None


def test_an_early_return_in_main_ends_the_run(gl):
    trace = gl.trace(HELPERS, at=[(13, 2)], **HELPERS_SCENE)     # p.x = 2.53: whole = 2 > 1.5
    kinds = [(s.kind, s.site.function) for s in trace.steps(13, 2)]
    assert kinds[-1] == ("return", "main")
    assert trace.value("frag_color", 13, 2).value.tolist() == [1.0, 0.0, 0.0, 1.0]
    assert trace.value("m", 13, 2) is None


@pytest.mark.parametrize("shader, scene", [(LOOPS, UV), (HELPERS, HELPERS_SCENE)], ids=["loops", "helpers"])
def test_test_shaders_trace_equals_inspections(gl, shader, scene):
    assert assert_trace_matches_inspections(gl, shader, scene, PIXELS) > 20


@pytest.mark.parametrize("name", FRAGMENT_ONLY)
def test_bundled_shaders_trace_equals_inspections(gl, name):
    """Every variable of every bundled fragment shader, at three pixels of its own scene."""
    assert assert_trace_matches_inspections(gl, name, {"size": (8, 8)}, [(0, 0), (3, 5), (7, 7)]) > 0


PAIRS = sorted(n for n in resources.bundled_shaders() if _bundled_scene_file(n).vert)


@pytest.mark.parametrize("name", PAIRS)
def test_bundled_pairs_fragments_on_their_mesh_equal_inspections(gl, name):
    """With the pair's own vertex stage: each pixel's log is the fragment the framebuffer kept, its
    interpolated inputs first, every value bit-equal to the inspection on the same mesh."""
    size = _bundled_scene_file(name).spec.size
    pixels = [(size[0] // 2, size[1] // 2), (size[0] // 3, size[1] // 4)]
    assert assert_trace_matches_inspections(gl, name, {"stage": "fragment"}, pixels) > 0
    trace = gl.trace(name, at=pixels[:1])
    assert trace.steps(*pixels[0])[0].kind == "input"


@pytest.mark.parametrize("name", PAIRS)
def test_bundled_vertex_shaders_trace_per_vertex(gl, name):
    vert = _bundled_scene_file(name).vert
    trace = gl.trace(None, vert=vert, vertex=[0, 3])
    assert trace.shader_stage == "vertex" and trace.pixels == [(0, 0), (3, 0)]
    compared = 0
    for index, _ in trace.pixels:
        for step in trace.steps(index, 0):
            if step.kind != "assign" or step.hit != len(trace.history(step.name, index, 0)):
                continue
            insp = gl.inspect(None, step.name, vert=vert, encoding="bits")
            assert same_bits(insp.bits[index], step.bits, step.gtype), (name, step.name, index)
            compared += 1
    assert compared > 2


def test_the_front_fragment_is_the_one_traced(gl):
    """On a cube, front and back faces cover the same pixels: the log is the front one's, as the
    framebuffer (and so the inspection) keeps it."""
    pixels = [(8, 8), (5, 9)]
    trace = gl.trace("gouraud", mesh="cube", size=(16, 16), at=pixels)
    for x, y in pixels:
        final = trace.value("frag_color", x, y)
        insp = gl.inspect("gouraud", "frag_color", mesh="cube", size=(16, 16), encoding="bits")
        assert [int(b) for b in insp.at(x, y).bits] == _bits(final)


def test_trace_command_with_a_vertex_stage(gl):
    doc = json.loads(run_cli("trace", "--vert", _bundled_scene_file("gouraud").vert, "--vertex-index", "2",
                             "--json").stdout)
    assert doc["vertex"] == 2 and doc["stage"] == "vertex" and doc["steps"][0]["kind"] == "input"
    assert "not both" in run_cli("trace", "--vert", "x.vert", "--vertex-index", "1", "--at", "0,0", code=2).stderr
    bad = run_cli("trace", "--vert", _bundled_scene_file("gouraud").vert, "--vertex-index", "99999", code=2)
    assert "is not in the mesh" in bad.stderr
    empty = run_cli("trace", "--shader", "gouraud", "--mesh", "triangle", "--at", "15,15").stdout
    assert "no fragment ran here" in " ".join(empty.split())


def test_both_mechanisms_give_the_same_log(gl):
    """The colour targets (29 words a draw) carry the same records as the storage buffer."""
    a = gl.trace(LOOPS, at=PIXELS, **UV)
    b = gl.trace(LOOPS, at=PIXELS, mechanism="colour targets", **UV)
    assert a.mechanism == "storage buffer" and b.mechanism == "colour targets"
    for p in PIXELS:
        assert [(s.site.id, _bits(s) if s.bits is not None else None) for s in a.steps(*p)] == \
               [(s.site.id, _bits(s) if s.bits is not None else None) for s in b.steps(*p)]


def test_overflow_is_counted_never_silently_cut(gl):
    full = gl.trace(LOOPS, at=[(7, 12)], **UV)
    small = gl.trace(LOOPS, at=[(7, 12)], capacity=24, **UV)
    kept = small.steps(7, 12)
    assert 0 < len(kept) < len(full.steps(7, 12))
    # every record of the run is either kept (a prefix of it) or counted as lost
    assert small.overflow(7, 12) == int(full.log.counts[0]) - int(small.log.counts[0]) > 0
    assert [s.site.id for s in kept] == [s.site.id for s in full.steps(7, 12)][:len(kept)]
    doc = json.loads(run_cli("trace", "--shader", LOOPS, "--vary", "v_uv.x=0:1", "--size", "16x16",
                             "--at", "7,12", "--capacity", "24", "--json").stdout)
    assert doc["overflow"] == small.overflow(7, 12) and len(doc["steps"]) == len(kept)


def test_a_whole_frame_in_one_trace(gl):
    """Every pixel at once: each pixel's log is its own run (the sweep reaches it exactly)."""
    frame = gl.trace(LOOPS, **UV)
    assert len(frame.pixels) == 256 and frame.log.lost.sum() == 0
    for x, y in PIXELS:
        one = gl.trace(LOOPS, at=[(x, y)], **UV)
        assert [_bits(s) for s in frame.steps(x, y) if s.bits is not None] == \
               [_bits(s) for s in one.steps(x, y) if s.bits is not None]


def test_legacy_shaders_are_traced_as_written(gl):
    legacy = SHADERS / "legacy"
    trace = gl.trace(str(legacy / "lighting.frag"), at=[(0, 0)], set={"gl_LightSource[0].position": "0,3,4,0"})
    steps = trace.steps(0, 0)
    assert steps and all(s.line <= len(trace.source.splitlines()) for s in steps)
    names = {s.name for s in steps if s.kind == "assign"}
    assert not any(n.startswith("sdbg_") for n in names)


def test_bad_input_is_a_clear_error(gl):
    with pytest.raises(UsageError, match="outside the 16x16 frame"):
        gl.trace(LOOPS, at=[(16, 0)], **UV)
    with pytest.raises(UsageError, match="was not traced"):
        gl.trace(LOOPS, at=[(1, 1)], **UV).steps(2, 2)
    result = run_cli("trace", "--shader", LOOPS, "--at", "0,0", "--only", "nosuch", code=2)
    assert "no step assigns 'nosuch'" in result.stderr and "acc" in result.stderr


# -- the command ------------------------------------------------------------------------------


def test_trace_command_json_and_tables(gl):
    doc = json.loads(run_cli("trace", "--shader", LOOPS, "--vary", "v_uv.x=0:1", "--size", "16x16",
                             "--at", "7,12", "--json").stdout)
    assert doc["pixel"] == [7, 12] and doc["mechanism"] == "storage buffer" and doc["overflow"] == 0
    first = doc["steps"][0]
    assert set(first) >= {"step", "line", "function", "iteration", "kind", "variable", "type", "value", "bits"}
    assert {s["kind"] for s in doc["steps"]} == {"input", "assign", "branch", "statement"}    # + continue, break
    only = json.loads(run_cli("trace", "--shader", LOOPS, "--vary", "v_uv.x=0:1", "--size", "16x16",
                              "--at", "7,12", "--only", "acc", "--json").stdout)
    assert [s["value"][0] for s in only["steps"]] == [0.0, 0.0, 0.9375, 2.34375]
    ranged = json.loads(run_cli("trace", "--shader", LOOPS, "--at", "0,0", "--from", "13", "--to", "16",
                                "--json").stdout)
    assert {s["line"] for s in ranged["steps"]} <= {13, 14, 15, 16}
    table = run_cli("trace", "--shader", LOOPS, "--vary", "v_uv.x=0:1", "--size", "16x16", "--at", "7,12").stdout
    assert "acc = 2.34375" in table and "storage buffer" in table
    source = run_cli("trace", "--shader", LOOPS, "--vary", "v_uv.x=0:1", "--size", "16x16", "--at", "7,12",
                     "--source").stdout
    line10 = next(t for t in source.splitlines() if "acc += v_uv.x" in t)
    assert "acc = 0.0; acc = 0.9375; acc = 2.34375" in line10


def test_softpipe_traces_through_the_colour_targets():
    """softpipe (GL 3.3, no storage buffers): the fallback mechanism, values equal to its own inspections."""
    code = """
import json
from shaderdbg.pipeline import Inspector
from tests.pipeline.test_trace import assert_trace_matches_inspections, LOOPS, UV, PIXELS
import numpy as np
gl = Inspector("softpipe")
n = assert_trace_matches_inspections(gl, LOOPS, UV, PIXELS)
# a whole frame where quads diverge (discarded pixels beside kept ones): the same values as inspections
scene = {"vary": {"v_uv": ("0, 0.15625", "1, 0.15625")}, "size": (16, 1)}
values, assigned, _ = gl.trace("texture_discard", **scene).frame("texel")
insp = gl.inspect("texture_discard", "texel", encoding="bits", **scene)
same = bool(np.array_equal(assigned, insp.frame.captured)
            and np.array_equal(values.view(np.uint32)[assigned], insp.frame.bits[assigned]))
print(json.dumps({"compared": n, "frame": same, "mechanism": gl.trace(LOOPS, at=[(0, 0)], **UV).mechanism}))
"""
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=240,
                          cwd=str(SHADERS.parent.parent))
    if proc.returncode != 0 and "NoContext" in proc.stderr:
        pytest.skip("no softpipe context: " + proc.stderr.strip().splitlines()[-1])
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    assert out["mechanism"] == "colour targets" and out["compared"] > 20 and out["frame"]


def test_api_values_and_locals(gl):
    trace = gl.trace(LOOPS, at=[(7, 12)], **UV)
    assert trace.value("acc", 7, 12, line=10, hit=2).value[0] == 0.9375
    inside = trace.locals(7, 12, line=10)
    assert set(inside) >= {"acc", "i", "v_uv"} and inside["acc"].value[0] == 2.34375
    final = trace.locals(7, 12)
    assert np.array_equal(final["frag_color"].value, np.float32([2.34375 * 0.5, 1.0, 6.0, 1.0]))
