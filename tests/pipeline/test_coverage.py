"""Frame maps from one whole-frame trace (coverage), conditions over the frame (where), every hit
(inspect --hit all) and the locals view (vars --at); maps are (H, W), row 0 the bottom row."""

from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

from shaderdbg import State
from shaderdbg.pipeline import load
from tests.conftest import run_cli
from tests.pipeline.test_trace import HELPERS, HELPERS_SCENE, LOOPS, UV


def test_coverage_line_counts_equal_inspections_at_each_line(gl):
    """For every line holding one assignment, the pixels that ran it and how often equal what
    `inspect VAR --line L` says (its hit count per pixel, and its reached pixels)."""
    cov = gl.coverage(HELPERS, **HELPERS_SCENE)
    info = load(HELPERS).info
    checked = 0
    for c in cov.lines:
        on_line = info.statements_on(c.line)
        names = [v.name for v in info.variables if any(a.line == c.line and a.kind == "after" for a in v.assignments)]
        if len(on_line) != 1 or on_line[0].type not in ("expression_statement", "local_declaration") or not names:
            continue
        insp = gl.inspect(HELPERS, names[0], line=c.line, **HELPERS_SCENE)
        hits = np.where(insp.frame.captured, insp.frame.hits, 0)
        assert np.array_equal(c.map, hits), c.line
        assert c.pixels == int((hits > 0).sum()) and c.runs == int(hits.sum())
        checked += 1
    assert checked >= 8


def test_coverage_branches_loops_and_cost(gl):
    cov = gl.coverage(LOOPS, **UV)
    loop = next(lp for lp in cov.loops if lp.construct == "for")
    # acc passes 1.5 (breaking) only where x is large enough: the trip count falls as x grows
    trips = loop.trips[0]
    assert trips[0] == 5 and trips[-1] < trips[0] and np.all(np.diff(trips) <= 0)
    do = next(lp for lp in cov.loops if lp.construct == "do")
    assert np.all(do.trips == 3)                        # k: 2, 4, 6
    ternary = next(b for b in cov.branches if b.construct == "?:")
    assert ternary.true_pixels == ternary.false_pixels == 128     # v_uv.y > 0.5 on the top half
    assert np.all(ternary.map[8:] == 1) and np.all(ternary.map[:8] == 0)
    trace = gl.trace(LOOPS, at=[(0, 0), (15, 15)], **UV)
    for x, y in [(0, 0), (15, 15)]:
        assert cov.cost[y, x] == len(trace.steps(x, y))


def test_coverage_and_where_commands(gl, tmp_path):
    image = tmp_path / "cost.png"
    doc = json.loads(run_cli("coverage", "--shader", HELPERS, "--vary", "v_uv.x=0:1", "--vary-y", "v_uv.y=0:1",
                             "--set", "u_limit=2", "--size", "16x16", "--image", str(image), "--json").stdout)
    assert doc["size"] == [16, 16] and doc["overflow"] == 0
    lines = {entry["line"]: entry for entry in doc["lines"]}
    assert lines[32]["pixels"] == 256 - 64    # reject(s): a void call, marked where it returned (64 discard in it)
    assert lines[34]["pixels"] + lines[37]["pixels"] + 64 == 256   # early return, the rest, and 64 discarded
    with Image.open(image) as im:
        assert im.info.get("Software") == "shaderdbg" and im.width > 16
    where_png = tmp_path / "where.png"
    where = json.loads(run_cli("where", "whole > 1.5", "--shader", HELPERS, "--line", "30", "--vary",
                               "v_uv.x=0:1", "--vary-y", "v_uv.y=0:1", "--set", "u_limit=2", "--size", "16x16",
                               "--image", str(where_png), "--json").stdout)
    with Image.open(where_png) as im:       # two categories with a legend: exactly the two colours in the map
        assert im.info.get("Software") == "shaderdbg"
        colours = {c for _, c in im.convert("RGB").getcolors(1 << 16)}
        assert (250, 200, 40) in colours and (60, 60, 110) in colours
    # p.x = 3 * (x + 0.5) / 16 has floor 2 from x = 11 on: 5 columns of 16
    assert where["true"] == 80 and where["false"] == 176 and all(x >= 11 for x, _ in where["pixels"])
    bad = run_cli("where", "whole", "--shader", HELPERS, "--line", "30", code=2)
    assert "needs a boolean condition" in bad.stderr


def test_inspect_hit_all_lists_every_value(gl):
    doc = json.loads(run_cli("inspect", "acc", "--shader", LOOPS, "--vary", "v_uv.x=0:1", "--size", "16x16",
                             "--at", "7,12", "--hit", "all", "--json").stdout)
    (pixel,) = doc["pixels"]
    assert pixel["history"] == [[0.0], [0.0], [0.9375], [2.34375]] and pixel["value"] == [2.34375]
    table = run_cli("inspect", "acc", "--shader", LOOPS, "--vary", "v_uv.x=0:1", "--size", "16x16",
                    "--at", "7,12", "--hit", "all").stdout
    assert "0.0, 0.0, 0.9375, 2.34375" in table
    assert "is not a run number" in run_cli("inspect", "acc", "--shader", LOOPS, "--hit", "x", code=2).stderr


def test_vars_at_a_pixel_is_a_locals_view(gl):
    doc = json.loads(run_cli("vars", "--shader", LOOPS, "--vary", "v_uv.x=0:1", "--size", "16x16",
                             "--at", "7,12", "--json").stdout)
    found = {v["name"]: v for v in doc["variables"]}
    assert found["acc"]["value"] == [2.34375] and found["k"]["value"] == [6] and found["k"]["type"] == "int"
    inside = json.loads(run_cli("vars", "--shader", LOOPS, "--vary", "v_uv.x=0:1", "--size", "16x16",
                                "--at", "7,12", "--line", "10", "--json").stdout)
    assert {v["name"] for v in inside["variables"]} == {"v_uv", "acc", "i"}
    assert "--line goes with --at" in run_cli("vars", "--shader", LOOPS, "--line", "3", code=2).stderr


@pytest.mark.parametrize("where", ["texture_discard"])
def test_a_trace_marks_discarded_pixels(gl, where):
    trace = gl.trace(where, size=(16, 16))
    insp = gl.inspect(where, "coverage", size=(16, 16))
    discarded = insp.states == State.DISCARDED
    assert np.array_equal(trace.log.discarded.reshape(16, 16), discarded) and discarded.any()


def test_a_shader_that_does_not_compile_is_blamed_at_its_line(gl, shader_file):
    path = shader_file("#version 330 core\nout vec4 c;\nvoid main() {\n    c = vec4(oops);\n}\n")
    result = run_cli("trace", "--shader", path, "--at", "0,0", code=4)
    assert "oops" in result.stderr and ":4" in result.stderr
