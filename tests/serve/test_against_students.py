"""The page's own scene beside the paper for a GLSL 1.x student (its fixed-function fields read back as the
paper's inputs) and for a step inside an expression (captured after its line)."""

from __future__ import annotations

from pathlib import Path

import pytest

STUDENTS = Path(__file__).parent.parent / "shaders" / "students"


@pytest.fixture
def session_of():
    from starlette.testclient import TestClient

    from shaderdbg.serve.app import create_app, new_session

    def post(file: str, against: str, doc: dict) -> dict:
        session = new_session(str(STUDENTS / file), against=against)
        with TestClient(create_app(session, watch=False)) as client:
            r = client.post("/api/against", params={"token": session.token}, json=doc)
        assert r.status_code == 200, r.text
        return r.json()
    return post


def test_a_legacy_students_page_scene_is_the_papers_through_its_fields(session_of):
    """The page holds gl_FrontMaterial.diffuse and sweeps gl_LightSource[0].position (w = 0, towards the light):
    the paper is worked from them as u_material_diffuse and u_light_direction = −xyz, so they agree everywhere,
    and still do with the material moved off the default scene's."""
    page = {"set": {"gl_LightSource[0].diffuse": "1, 1, 1, 1", "gl_FrontMaterial.diffuse": "0.1, 0.9, 0.5, 1"},
            "vary": {"normal": "-1, 0, 1 : 1, 0, 1"},
            "vary_y": {"gl_LightSource[0].position": "0.5, 0.5, 1, 0 : -0.5, -0.5, 1, 0"}, "size": "16x16"}
    doc = session_of("legacy_diffuse.frag", "diffuse", {"variable": "col", "probe": "page", **page})
    step = doc["step"]
    assert (step["variable"], step["student"], step["probe"]) == ("diffuse", "col", "page")
    assert step["verdict"]["passed"] and step["verdict"]["compared"] == 256
    flipped = {**page, "vary_y": {"gl_LightSource[0].position": "-0.5, -0.5, -1, 0 : 0.5, 0.5, -1, 0"}}
    doc = session_of("legacy_diffuse.frag", "diffuse", {"variable": "col", "probe": "page", **flipped})
    assert doc["step"]["verdict"]["passed"]      # the paper follows the field: lit from behind, both are 0


def test_an_inline_steps_page_scene_is_captured_after_its_line(session_of):
    page = {"set": {"Ld": "1, 1, 1", "Md": "0.8, 0.3, 0.2"}, "vary": {"vNormal": "-1, 0, 1 : 1, 0, 1"},
            "vary_y": {"lightDir": "-0.5, -0.5, -1 : 0.5, 0.5, -1"}, "size": "16x16"}
    doc = session_of("inline_diffuse.frag", "diffuse",
                     {"variable": "max(dot(N, normalize(-lightDir)), 0.0)", "probe": "page", **page})
    step = doc["step"]
    assert (step["variable"], step["line"]) == ("n_dot_l", 11)
    assert step["verdict"]["passed"] and step["verdict"]["compared"] == 256


def test_a_legacy_students_page_offers_its_fixed_function_fields_and_its_gl_fragcolor(gl):
    """The inputs a GLSL 1.x shader reads from GL's state are the page's fields, by the paths --set takes (a
    slider each, its range holding GL's default); the frame's colour is gl_FragColor, as written; a field set
    on the page moves the value as `inspect --set` does."""
    import base64

    import numpy as np
    from starlette.testclient import TestClient

    from shaderdbg.serve.app import create_app, new_session

    path = str(STUDENTS / "legacy_diffuse_flipped.frag")
    session = new_session(path)
    with TestClient(create_app(session, watch=False)) as client:
        doc = client.get("/api/session", params={"token": session.token}).json()
        fields = {i["name"]: i for i in doc["inputs"]}
        assert doc["outputs"] == ["gl_FragColor"]
        light = fields["gl_LightSource[0].position"]
        assert (light["kind"], light["type"], light["slider"]["components"]) == ("uniform", "vec4", 4)
        assert light["slider"]["min"] <= 0 and light["slider"]["max"] >= 1       # GL's default (0, 0, 1, 0)
        assert {"gl_FrontMaterial.diffuse", "gl_LightSource[0].diffuse"} <= set(fields)
        scene = {"set": {"gl_LightSource[0].position": "0, 0, -1, 0"}, "vary": {"normal": "-1, 0, 1 : 1, 0, 1"},
                 "size": "16x16"}
        r = client.post("/api/frame", params={"token": session.token},
                        json={**scene, "variable": "lambert", "colour": "gl_FragColor"})
    assert r.status_code == 200, r.text
    frame = r.json()
    assert frame["colour_variable"] == "gl_FragColor" and frame["colour"].startswith("data:image/png")
    values = np.frombuffer(base64.b64decode(frame["values"]), np.float32).reshape(16, 16, 1)
    want = gl.inspect(path, "lambert", set=scene["set"], vary=scene["vary"], size="16x16").values
    np.testing.assert_array_equal(values, want)
    assert values.max() > 0.5       # the light moved to (0, 0, -1): the flipped shader now lights the surface


def test_a_step_whose_name_a_helper_shadows_is_mains_variable_on_the_page(session_of):
    """`light_dir` is main's `l`, which `lambert(vec3 n, vec3 l)` shadows: the check and the page take main's,
    not the parameter's last value (the half vector, at the helper's second call). `result = AMB * KD;` (line
    17) is the ambient step; the terms added to it after are found inside their expressions, none missing."""
    page = {"set": {"LP": "2, 2, 4", "EP": "0, 0, 5", "LC": "1, 1, 1", "AMB": "0.1, 0.1, 0.1", "KD": "0.8, 0.3, 0.2",
                    "KS": "1, 1, 1", "SH": "32"}, "vary": {"vN": "-1, 0, 1 : 1, 0, 1"},
            "vary_y": {"vP": "0, -1, 0 : 0, 1, 0"}, "size": "8x8"}
    doc = session_of("blinn_helpers_accumulated.frag", "blinn_phong", {"variable": "light_dir", "probe": "page",
                                                                       **page})
    step = doc["step"]
    # main's `l`, written where the helper computes it: `dirTo`'s return, on line 8
    assert (step["variable"], step["student"], step["line"]) == ("light_dir", "l", 8)
    assert step["verdict"]["passed"] and step["verdict"]["compared"] == 64
    found = {m["paper"]: (m["student"], m["how"]) for m in doc["check"]["mapping"] if m["kind"] == "step"}
    assert found["half_vector"] == ("h", "value") and found["ambient"] == ("result@17", "value")
    assert found["diffuse"] == ("nl * LC * KD", "expression") and "none" not in {h for _, h in found.values()}
    assert doc["check"]["verdict"] == "pass"
