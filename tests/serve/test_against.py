"""The paper beside the GPU through the API: the check's own JSON, the arrays its verdict judged, the
hazard map's categories, slider ranges, and a name without a paper refused."""

from __future__ import annotations

import base64
import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from shaderdbg.errors import UsageError

from ..conftest import run_cli

STUDENT = Path(__file__).parent.parent / "shaders" / "students" / "diffuse_no_normalize.frag"


@pytest.fixture(scope="module")
def against(tmp_path_factory):
    """A session over a student's diffuse (N never normalized) against diffuse's paper: (client, session, path)."""
    from starlette.testclient import TestClient

    from shaderdbg.serve.app import create_app, new_session
    path = tmp_path_factory.mktemp("against") / STUDENT.name
    shutil.copy(STUDENT, path)
    session = new_session(str(path), against="diffuse")
    with TestClient(create_app(session, watch=False)) as client:
        yield client, session, path


def _post(client, session, path, doc):
    return client.post(path, params={"token": session.token}, json=doc)


def _array(doc, key, dtype=np.float64):
    return np.frombuffer(base64.b64decode(doc[key]), dtype)


def test_the_against_view_is_the_checks_json_and_its_arrays(against):
    client, session, path = against
    cli = json.loads(run_cli("check", str(path), "--against", "diffuse", "--json", code=1).stdout)["shaders"][0]
    normal = next(s for s in cli["steps"] if s["step"] == "normal")
    worst = normal["worst"][0]           # the GPU and the paper at the worst pixel of the worst probe
    r = _post(client, session, "/api/against", {"variable": "N", "probe": worst["probe"]})
    assert r.status_code == 200, r.text
    doc = r.json()
    assert doc["check"] == cli            # mapping, every step's numbers, the first failure, the diagnosis
    assert doc["check"]["first_failure"]["line"] == 13 and doc["check"]["diagnosis"]["kind"] == "normalize"
    step = doc["step"]
    assert (step["variable"], step["student"], step["probe"]) == ("normal", "N", worst["probe"])
    w, h = step["size"]
    gpu, paper = (_array(step, k).reshape(h, w, 3) for k in ("gpu", "paper"))
    x, y = worst["x"], worst["y"]
    assert gpu[y, x].tolist() == worst["gpu"] and paper[y, x].tolist() == worst["paper"]     # bit for bit
    probe = next(p for p in normal["probes"] if p["probe"] == worst["probe"])
    assert step["verdict"]["max_error_ulp"] == probe["max_error_ulp"]
    assert step["verdict"]["failing"] == probe["failing_count"] and not step["verdict"]["passed"]
    ulps = _array(step, "error_ulp").reshape(h, w)
    assert ulps.max() == probe["max_error_ulp"] and step["error_range"] == [0.0, probe["max_error_ulp"]]
    # the paper's name for the step works too, and a variable that is no step says which are
    assert _post(client, session, "/api/against", {"variable": "normal"}).json()["step"]["student"] == "N"
    downstream = _post(client, session, "/api/against", {"variable": "result"}).json()["step"]     # off after N
    assert (downstream["variable"], downstream["student"], downstream["line"]) == ("diffuse", "result", 16)
    other = _post(client, session, "/api/against", {"variable": "vNormal"}).json()
    assert other["step"] is None and "not a step of diffuse's paper" in other["note"]


def test_the_pages_own_scene_beside_the_paper_of_that_scene(against, gl):
    """The page's inputs (the copy's names) are the paper's (by the mapping): the paper there is
    `inspect --paper`'s of the bundled shader in the same scene, and the GPU's is `inspect`'s of the copy."""
    client, session, path = against
    page = {"set": {"lightDir": "0.3,0.2,-1", "Ld": "1,1,1", "Md": "0.8,0.3,0.2"}, "vary": {"vNormal": "-1,0,1:1,0,1"},
            "size": "8x8"}
    doc = _post(client, session, "/api/against", {**page, "variable": "N", "probe": "page"}).json()
    step = doc["step"]
    assert step["probe"] == "page" and step["probes"][0]["probe"] == "page" and not step["verdict"]["passed"]
    gpu, paper = (_array(step, k).reshape(8, 8, 3) for k in ("gpu", "paper"))
    bundled = json.loads(run_cli("inspect", "normal", "--shader", "diffuse", "--set", "u_light_direction=0.3,0.2,-1",
                                 "--set", "u_light_diffuse=1,1,1", "--set", "u_material_diffuse=0.8,0.3,0.2",
                                 "--vary", "v_normal=-1,0,1:1,0,1", "--size", "8x8", "--paper", "--at", "2,3",
                                 "--json").stdout)
    assert paper[3, 2].tolist() == bundled["paper"]["pixels"][0]["paper"]
    copy = gl.inspect(str(path), "N", set=page["set"], vary=page["vary"], size="8x8")
    assert np.array_equal(gpu, copy.values.astype(np.float64))      # N unnormalized: (x, 0, 1)
    assert gpu[3, 2].tolist() != paper[3, 2].tolist()


def test_a_saved_fix_is_checked_again(against):
    client, session, path = against
    broken = path.read_text()
    try:
        path.write_text(broken.replace("vec3 N = vNormal;", "vec3 N = normalize(vNormal);"))
        doc = _post(client, session, "/api/against", {"variable": "N"}).json()
        assert doc["check"]["passed"] and doc["check"]["first_failure"] is None and doc["step"]["verdict"]["passed"]
    finally:
        path.write_text(broken)
    assert not _post(client, session, "/api/against", {"variable": "N"}).json()["check"]["passed"]


def test_a_name_without_a_paper_is_refused_with_close_names(tmp_path):
    from shaderdbg.serve.app import new_session
    with pytest.raises(UsageError, match="Did you mean diffuse"):
        new_session(str(STUDENT), against="difuse")
    result = run_cli("serve", str(STUDENT), "--against", "difuse", "--no-open", code=2)
    assert result.stderr.startswith("error: no paper for 'difuse'") and "Did you mean diffuse?" in result.stderr
    assert "Traceback" not in result.stderr
    unpapered = run_cli("serve", str(STUDENT), "--map", "u_light_diffuse=Ld", "--no-open", code=2)
    assert unpapered.stderr.startswith("error: --map names the paper's") and "Traceback" not in unpapered.stderr


def test_a_bundled_shader_has_its_own_paper_and_a_session_without_one_says_so(served):
    from shaderdbg.serve.app import new_session
    assert new_session("diffuse").against == "diffuse"
    client, session, _ = served
    r = _post(client, session, "/api/against", {"variable": "acc"})
    assert r.status_code == 400 and "--against NAME" in r.json()["error"]


def test_the_hazard_map_as_categories(served, gl):
    from shaderdbg.serve import views
    client, session, _ = served
    r = _post(client, session, "/api/hazards", {"set": {"u_gain": "1"}, "size": "8x8"})
    assert r.status_code == 200 and r.json()["legend"] == []          # the loop hits no hazard
    insp = gl.hazard_map("diffuse", set={"v_normal": "0,0,0"}, size="8x8")
    fired = sorted((s for s in insp.hazards.sites if insp.hazards.count(s)), key=lambda s: (s.line, s.column))
    doc = views.hazards(gl, shader="diffuse", set={"v_normal": "0,0,0"}, size="8x8")
    categories = np.frombuffer(base64.b64decode(doc["categories"]), np.uint8).reshape(8, 8)
    assert fired and [(c["line"], c["kind"]) for c in doc["legend"]] == [(s.line, s.kind) for s in fired]
    assert np.array_equal(categories > 0, insp.hazards.any)
    assert (categories == 1).sum() == insp.hazards.count(fired[0])     # the first site, in source order, first


def test_sliders_span_the_scenes_and_struct_fields_are_listed(gl):
    from shaderdbg.serve import views
    doc = views.session(gl, shader="light_review")
    rows = {i["name"]: i for i in doc["inputs"]}
    assert "u_lights" not in rows and rows["u_lights[1].diffuse"]["type"] == "vec3"
    assert rows["u_lights[2].spot_arc"]["value"] == "0.95"
    assert rows["u_shininess"]["slider"]["max"] == 128          # the probe scene 'shiny' sets 128
    assert rows["v_position"]["slider"]["min"] == -1.5 and rows["v_position"]["slider"]["components"] == 3


NESTED = """#version 330 core
struct Inner { vec3 a; float b; };
struct Outer { Inner inner; vec2 c; };
uniform Outer u_o;
uniform float u_arr[2];
out vec4 frag_color;
void main() {
    float v = u_o.inner.b + u_arr[1];
    frag_color = vec4(u_o.inner.a, v);
}
"""


def test_nested_struct_and_array_fields_are_fields_set_by_their_paths(gl, tmp_path):
    from shaderdbg.serve import views
    path = tmp_path / "nested.frag"
    path.write_text(NESTED)
    rows = {i["name"]: i for i in views.session(gl, shader=str(path))["inputs"]}
    assert list(rows) == ["u_o.inner.a", "u_o.inner.b", "u_o.c", "u_arr[0]", "u_arr[1]"]
    assert [rows[n]["slider"]["components"] for n in rows] == [3, 1, 2, 1, 1]
    doc = views.frame(gl, shader=str(path), variable="v", set={"u_o.inner.b": "0.25", "u_arr[1]": "0.5"},
                      size="2x2")
    assert np.frombuffer(base64.b64decode(doc["values"]), np.float32).tolist() == [0.75] * 4


def test_names_given_by_map_are_the_checks(gl):
    """`serve --map`: the names the check is told, as `check --map` takes them (its JSON, mapping and all)."""
    from starlette.testclient import TestClient

    from shaderdbg.serve.app import create_app, new_session
    ab = STUDENT.parent / "diffuse_ab.frag"
    maps = ["--map", "u_light_diffuse=a", "--map", "u_material_diffuse=b"]
    cli = json.loads(run_cli("check", str(ab), "--against", "diffuse", *maps, "--json").stdout)["shaders"][0]
    session = new_session(str(ab), against="diffuse", maps=(("u_light_diffuse", "a"), ("u_material_diffuse", "b")))
    with TestClient(create_app(session, watch=False)) as client:
        doc = _post(client, session, "/api/against", {"variable": "lambert"}).json()
        inputs = {i["name"]: i["value"] for i in client.get("/api/session", params={"token": session.token})
                  .json()["inputs"]}
    assert doc["check"] == cli and doc["check"]["passed"]
    assert {m["paper"]: (m["student"], m["how"]) for m in cli["mapping"]}["u_light_diffuse"] == ("a", "given")
    assert inputs["a"] == "1, 1, 1" and inputs["b"] == "0.8, 0.3, 0.2"     # the paper's scene, in the copy's names
    with pytest.raises(UsageError, match="--against NAME"):
        new_session(str(ab), maps=(("u_light_diffuse", "a"),))


def test_a_step_in_a_loop_is_shown_run_by_run(gl):
    """light_review's attenuation runs once per light: each (probe, run) its own view, its verdict the check's."""
    from starlette.testclient import TestClient

    from shaderdbg.serve.app import create_app, new_session
    session = new_session("light_review")
    with TestClient(create_app(session, watch=False)) as client:
        runs = [_post(client, session, "/api/against", {"variable": "attenuation", "probe": "behind", "hit": k})
                .json() for k in (1, 2, 3)]
    step = next(s for s in runs[0]["check"]["steps"] if s["step"] == "attenuation")
    checked = {(p["probe"], p["hit"]): p for p in step["probes"]}
    for k, doc in zip((1, 2, 3), runs):
        assert (doc["step"]["probe"], doc["step"]["hit"]) == ("behind", k)
        assert doc["step"]["verdict"]["max_error_ulp"] == checked[("behind", k)]["max_error_ulp"]
    first, second = (_array(d["step"], "gpu") for d in runs[:2])
    assert not np.array_equal(first, second)        # the directional light's run and the point light's differ
