"""The render worker is a process of its own: when it dies or hangs it is replaced, the request says
what happened, and the server goes on serving; a request that found the worker dead is sent once more."""

from __future__ import annotations

import json
import os
import signal

import pytest

from shaderdbg.serve.worker import Worker, WorkerLost

from .conftest import SCENE

#: a loop whose bound comes from a uniform, so the compiler cannot shorten it. llvmpipe stops a fragment's
#: loops after 65535 iterations (its guard against endless ones), so the hang is a frame of a million
#: fragments at 65535 sines each: about 7e10, minutes on a CPU, against a limit of 2 s
HANG = """#version 330 core
uniform int u_n;
out vec4 frag_color;
void main() {
    float acc = 0.0;
    for (int i = 0; i < u_n; i++) {
        acc = sin(acc + float(i));
    }
    frag_color = vec4(acc);
}
"""


@pytest.fixture
def worker():
    w = Worker()
    yield w
    w.close()


def test_a_killed_worker_is_replaced(worker):
    first = worker.call("ping", {})[1]["pid"]
    os.kill(first, signal.SIGKILL)          # what a driver crash looks like from outside
    with pytest.raises(WorkerLost, match="died") as lost:     # during the request, or before it (a race)
        worker.call("ping", {})
    assert not lost.value.hung
    status, answer = worker.call("ping", {})
    assert status == "ok" and answer["pid"] != first and worker.restarts == 1


def test_a_hung_shader_is_stopped_and_the_worker_replaced(worker, tmp_path):
    path = tmp_path / "hang.frag"
    path.write_text(HANG)
    first = worker.call("ping", {})[1]["pid"]     # the worker is up: only the draw counts against the limit
    with pytest.raises(WorkerLost, match="took longer than 2 s") as lost:
        worker.call("frame", {"shader": str(path), "variable": "acc", "set": {"u_n": "2000000000"},
                              "size": "1024x1024"}, timeout=2)
    assert lost.value.hung          # the server does not send it again: it would hang the new worker too
    status, answer = worker.call("ping", {})
    assert status == "ok" and answer["pid"] != first


def test_the_page_is_told_and_the_request_is_sent_again_to_the_new_worker(served):
    client, session, _ = served
    worker = client.app.state.worker
    pid = worker.call("ping", {})[1]["pid"]
    restarts = worker.restarts
    with client.websocket_connect("/ws", params={"token": session.token}) as ws:
        os.kill(pid, signal.SIGKILL)
        r = client.post("/api/frame", params={"token": session.token}, json={**SCENE, "variable": "acc"})
        assert r.status_code == 200 and r.json()["variable"] == "acc"      # answered by the new worker
        pushed = json.loads(ws.receive_text())
        assert pushed["event"] == "worker" and "died" in pushed["message"]
    assert worker.restarts == restarts + 1 and worker.call("ping", {})[1]["pid"] != pid
