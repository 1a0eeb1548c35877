"""Every field of every route is checked before it reaches the render worker: a wrong type, a number out of
range, a NUL byte, a body nested too deep or too big is a 400 with a one-line JSON error, never a 500 — the
cases found by hand, and random JSON posted to every route (Hypothesis) through a real session."""

from __future__ import annotations

import json

import pytest

from shaderdbg.serve.validate import BODY_LIMIT, MAX_DEPTH

pytest.importorskip("hypothesis", reason="the dev extra is not installed (pip install -e '.[dev]')")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

POSTS = ["/api/frame", "/api/trace", "/api/against", "/api/hazards"]
#: the fields the routes read: random documents use them most, beside names of their own
FIELDS = ["variable", "x", "y", "line", "component", "colour", "set", "vary", "vary_y", "textures", "size",
          "probe", "hit"]


def _refused(r, status: int = 400) -> str:
    """The response is `status` with a one-line JSON error; its message."""
    assert r.status_code == status, (r.status_code, r.text[:300])
    error = r.json()["error"]
    assert isinstance(error, str) and error and "\n" not in error and "Traceback" not in error
    return error


@pytest.mark.parametrize("path, doc, says", [
    ("/api/trace", {"x": 1, "y": 1, "line": "abc"}, "'line' must be a whole number, not a string"),
    ("/api/trace", {"x": 1, "y": 1, "line": [1]}, "'line' must be a whole number, not a list"),
    ("/api/trace", '{"x": 1e400, "y": 1}', "1e400 is out of a float's range"),
    ("/api/trace", {"x": 1.5, "y": 1}, "'x' must be a whole number"),
    ("/api/trace", {"x": -1, "y": 1}, "'x' is -1: it must be 0 to 65536"),
    ("/api/trace", {"x": True, "y": 1}, "'x' must be a whole number, not true/false"),
    ("/api/frame", {"variable": "acc", "component": "x"}, "'component' must be a whole number"),
    ("/api/frame", {"variable": "acc", "textures": {"u_tex": "a\0b.png"}}, "holds a NUL byte"),
    ("/api/frame", {"variable": "ac\0c"}, "'variable' holds a NUL byte"),
    ("/api/frame", {"variable": "acc", "set": {"u_gain\0": "1"}}, "a key of 'set' holds a NUL byte"),
    ("/api/frame", {"variable": "acc", "set": {"u_gain": 1}}, "'set' must map names to strings"),
    ("/api/frame", {"variable": "acc", "size": 64}, "'size' must be a string, not a number"),
    ("/api/frame", '{"variable": NaN}', "NaN is not a JSON number"),
    ("/api/frame", "[" * 100_000 + "]" * 100_000, f"nests deeper than {MAX_DEPTH} levels"),
    ("/api/frame", '{"a":' * 20 + "1" + "}" * 20, f"nests deeper than {MAX_DEPTH} levels"),
    ("/api/frame", b"{\"variable\": \"\xff\"}", "not UTF-8 JSON"),
    ("/api/hazards", "[1, 2]", "must be a JSON object"),
    ("/api/against", {"variable": 3}, "'variable' must be a string"),
    ("/api/against", {"variable": "acc", "hit": 0}, "'hit' is 0: it must be 1 to"),
])
def test_a_malformed_field_is_a_400_naming_it(served, path, doc, says):
    client, session, _ = served
    kw = {"json": doc} if isinstance(doc, dict) else {"content": doc}
    assert says in _refused(client.post(path, params={"token": session.token}, **kw))


def test_a_nul_byte_in_a_file_path_is_a_400(served):
    client, session, _ = served
    assert "NUL byte" in _refused(client.get("/api/file", params={"token": session.token, "path": "loop\0.frag"}))


def test_a_body_over_the_limit_is_refused_unread(served):
    client, session, _ = served
    r = client.post("/api/frame", params={"token": session.token}, content=b" " * (BODY_LIMIT + 1))
    assert "over" in _refused(r, 403)
    r = client.post("/api/frame", params={"token": session.token}, content=b"{}",
                    headers={"content-length": "lots"})
    assert _refused(r).startswith("Content-Length 'lots'")


json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False, allow_infinity=False)
    | st.text(max_size=12),
    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=6), inner, max_size=3),
    max_leaves=8)
documents = st.dictionaries(st.sampled_from(FIELDS) | st.text(max_size=6), json_values, max_size=5)


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(path=st.sampled_from(POSTS), doc=documents | json_values)
def test_random_json_to_every_route_is_never_a_500(served, path, doc):
    client, session, _ = served
    r = client.post(path, params={"token": session.token}, content=json.dumps(doc).encode())
    assert r.status_code in (200, 400, 403, 404), (path, doc, r.status_code, r.text[:300])
    if r.status_code != 200:
        _refused(r, r.status_code)


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=st.text(max_size=20), data=st.binary(max_size=64))
def test_random_query_text_is_never_a_500(served, text, data):
    client, session, _ = served
    for r in (client.get("/api/file", params={"token": session.token, "path": text}),
              client.post("/api/upload", params={"token": session.token, "name": text}, content=data)):
        assert r.status_code in (200, 400, 403, 404), (text, r.status_code, r.text[:300])
