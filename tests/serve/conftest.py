"""What the serve tests share: a small shader with a loop, its folder, and a session's test client."""

from __future__ import annotations

import pytest

pytest.importorskip("starlette", reason="shaderdbg serve's extra is not installed (pip install -e '.[serve]')")

#: a loop (three iterations of one line), a uniform and an input swept across x; 16x16 keeps a frame cheap
LOOP = """#version 330 core
in vec2 v_uv;
uniform float u_gain;
out vec4 frag_color;
void main() {
    float acc = 0.0;
    for (int i = 0; i < 3; i++) {
        acc += v_uv.x * u_gain;
    }
    frag_color = vec4(acc, v_uv.y, 0.0, 1.0);
}
"""
SCENE = {"set": {"u_gain": "0.5"}, "vary": {"v_uv": "0,0.25:1,0.25"}, "size": "16x16"}


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    """A session over a shader file in a folder of its own, with a running app: (client, session, path)."""
    from starlette.testclient import TestClient

    from shaderdbg.serve.app import create_app, new_session
    folder = tmp_path_factory.mktemp("lab")
    path = folder / "loop.frag"
    path.write_text(LOOP)
    session = new_session(str(path))
    with TestClient(create_app(session)) as client:
        yield client, session, path
