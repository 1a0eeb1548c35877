"""The server's API through Starlette's TestClient: the token, the folder guard, uploads, and values
equal to the library's (a real worker process with a real GL context behind it)."""

from __future__ import annotations

import base64
import json

import numpy as np
import pytest

from shaderdbg.report.trace import trace_json

from .conftest import LOOP, SCENE


def _get(client, session, url, **params):
    return client.get(url, params={"token": session.token, **params})


def _post(client, session, path, doc):
    return client.post(path, params={"token": session.token}, json=doc)


@pytest.mark.parametrize("path, params", [("/", {}), ("/static/app.js", {}), ("/api/session", {}),
                                          ("/api/file", {"path": "loop.frag"})])
def test_a_request_without_the_token_is_refused(served, path, params):
    client, session, _ = served
    assert client.get(path, params=params).status_code == 403
    wrong = session.token[:-1] + ("x" if session.token[-1] != "x" else "y")   # one character off
    assert client.get(path, params={**params, "token": wrong}).status_code == 403
    assert client.get(path, params={**params, "token": session.token}).status_code == 200
    assert client.get(path, params=params, headers={"X-ShaderDbg-Token": session.token}).status_code == 200


def test_a_websocket_without_the_token_is_closed(served):
    from starlette.websockets import WebSocketDisconnect
    client, session, _ = served
    with pytest.raises(WebSocketDisconnect):
        with client.websocket_connect("/ws") as ws:
            ws.receive_text()


def test_the_page_carries_its_token_to_its_scripts(served):
    client, session, _ = served
    page = _get(client, session, "/").text
    assert f'content="{session.token}"' in page and f"static/app.js?token={session.token}" in page
    assert "{{TOKEN}}" not in page


@pytest.mark.parametrize("path", ["/etc/passwd", "../../../etc/passwd", "sub/../../outside.frag"])
def test_a_path_outside_the_folder_is_refused(served, path):
    client, session, _ = served
    r = _get(client, session, "/api/file", path=path)
    assert r.status_code == 403
    assert "outside the folders" in r.json()["error"]


def test_a_file_in_the_folder_is_served(served):
    client, session, path = served
    r = _get(client, session, "/api/file", path="loop.frag")
    assert r.status_code == 200 and r.text == path.read_text()


def test_a_texture_outside_the_folder_is_refused_before_it_reaches_the_renderer(served):
    client, session, _ = served
    r = _post(client, session, "/api/frame", {"variable": "acc", "textures": {"u_tex": "/etc/hostname"}})
    assert r.status_code == 403


def test_uploads_are_size_limited_and_named_plainly(served):
    client, session, _ = served
    small = _post_bytes(client, session, "ok.png", b"\x89PNG" + b"0" * 100)
    assert small.status_code == 200 and small.json()["bytes"] == 104
    too_big = _post_bytes(client, session, "big.png", b"0" * (session.upload_limit + 1))
    assert too_big.status_code == 403 and "limit" in too_big.json()["error"]
    assert _post_bytes(client, session, "../evil.png", b"x").status_code == 400


def _post_bytes(client, session, name, data):
    return client.post("/api/upload", params={"token": session.token, "name": name}, content=data)


def test_the_session_lists_the_variables_and_inputs(served):
    client, session, _ = served
    doc = _get(client, session, "/api/session").json()
    assert {v["name"] for v in doc["variables"]} >= {"acc", "i", "v_uv", "u_gain", "frag_color"}
    assert [(i["name"], i["kind"]) for i in doc["inputs"]] == [("v_uv", "input"), ("u_gain", "uniform")]
    assert doc["outputs"] == ["frag_color"]


def test_a_pixels_trace_is_the_librarys(served, gl):
    client, session, path = served
    r = _post(client, session, "/api/trace", {**SCENE, "x": 5, "y": 3})
    assert r.status_code == 200, r.text
    doc = r.json()
    expected = trace_json(gl.trace(str(path), at=[(5, 3)], set=SCENE["set"], vary=SCENE["vary"], size="16x16"), 5, 3)
    assert doc["trace"] == json.loads(json.dumps(expected))
    assert [s["variable"] for s in doc["trace"]["steps"]].count("acc") == 4     # the declaration and 3 iterations
    locals_ = {v["name"]: v["value"] for v in doc["locals"]}
    # acc = 3 * x * gain at x's pixel centre, (5 + 0.5) / 16; 0.5 * 5.5/16 * 3 is exact in float32
    assert locals_["acc"] == [pytest.approx(3 * 0.5 * 5.5 / 16, rel=1e-6)]
    assert "acc = " in doc["hints"]["8"]


def test_a_frame_is_the_librarys(served, gl):
    client, session, path = served
    r = _post(client, session, "/api/frame", {**SCENE, "variable": "acc", "colour": "frag_color"})
    assert r.status_code == 200, r.text
    doc = r.json()
    insp = gl.inspect(str(path), "acc", set=SCENE["set"], vary=SCENE["vary"], size="16x16")
    values = np.frombuffer(base64.b64decode(doc["values"]), np.float32).reshape(16, 16, 1)
    np.testing.assert_array_equal(values, insp.values)
    assert doc["range"] == [float(insp.values.min()), float(insp.values.max())]
    assert doc["heatmap"].startswith("data:image/png;base64,") and doc["colour_variable"] == "frag_color"


def test_a_held_uniform_changes_the_frame(served):
    client, session, _ = served

    def acc_at_0(gain):
        doc = _post(client, session, "/api/frame", {**SCENE, "set": {"u_gain": gain}, "variable": "acc"}).json()
        return np.frombuffer(base64.b64decode(doc["values"]), np.float32)[0]
    # pixel (0, 0): x = 0.5/16, acc = 3 * x * gain
    assert acc_at_0("1") == pytest.approx(3 / 32) and acc_at_0("2") == pytest.approx(6 / 32)


def test_a_compile_error_says_the_users_line(served, tmp_path):
    client, session, path = served
    good = path.read_text()
    try:
        path.write_text(good.replace("acc += v_uv.x * u_gain;", "acc += v_uv.x * undeclared;"))
        r = _post(client, session, "/api/frame", {**SCENE, "variable": "frag_color"})
        assert r.status_code == 400
        assert r.json()["kind"] == "CompileError" and r.json()["line"] == 8
    finally:
        path.write_text(good)
    assert _post(client, session, "/api/frame", {**SCENE, "variable": "frag_color"}).status_code == 200


def test_a_bad_value_is_a_message_not_a_failure(served):
    client, session, _ = served
    r = _post(client, session, "/api/frame", {"variable": "acc", "set": {"u_gain": "banana"}})
    assert r.status_code == 400 and "u_gain" in r.json()["error"]
    r = _post(client, session, "/api/frame", {"variable": "nope"})
    assert r.status_code == 400 and r.json()["kind"] == "UnknownVariable"


def test_saving_the_shader_is_pushed_to_the_page(served):
    client, session, path = served
    with client.websocket_connect("/ws", params={"token": session.token}) as ws:
        path.write_text(path.read_text() + "\n")
        assert json.loads(ws.receive_text()) == {"event": "changed", "files": ["loop.frag"]}


def test_the_page_fetches_nothing_from_elsewhere():
    """Labs and CI often have no network: the page's files name no other host (no CDN, no fonts)."""
    from importlib import resources
    static = resources.files("shaderdbg.serve").joinpath("static")
    names = sorted(f.name for f in static.iterdir() if f.name.endswith((".html", ".js", ".css")))
    assert names == ["app.js", "debugger.js", "index.html", "paper.js", "style.css"]
    for name in names:
        text = static.joinpath(name).read_text()
        assert "http://" not in text and "https://" not in text and "//cdn" not in text, name


def test_the_uploads_go_when_the_session_ends(tmp_path):
    from starlette.testclient import TestClient

    from shaderdbg.serve.app import create_app, new_session
    (tmp_path / "s.frag").write_text("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n")
    session = new_session(str(tmp_path / "s.frag"))
    with TestClient(create_app(session, watch=False)) as client:
        assert _post_bytes(client, session, "t.png", b"\x89PNG").status_code == 200
        assert (session.uploads / "t.png").is_file()
    assert not session.uploads.exists()


def test_the_debugger_answers_a_bad_move_in_one_line(served):
    """The debugger's requests are checked before the worker sees them; a good one stops at main's entry."""
    client, session, path = served
    bad = _post(client, session, "/api/debug", {"x": 0, "y": 0, "move": "sideways"})
    assert bad.status_code == 400 and "unknown move 'sideways'" in bad.json()["error"]
    assert "integer x and y" in _post(client, session, "/api/debug", {"move": "next"}).json()["error"]
    stop = _post(client, session, "/api/debug", {"x": 0, "y": 0, "move": "next", **SCENE}).json()
    first = LOOP.splitlines().index("    float acc = 0.0;") + 1
    assert stop["reason"] == "entry" and stop["stack"] == [{"function": "main", "line": first, "iteration": None}]
