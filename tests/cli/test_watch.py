"""--watch: a command runs again each time its shader is saved; errors are shown, never fatal."""

from __future__ import annotations

import threading
import time

import pytest

from shaderdbg.cli.common import watch_loop, watched_paths

pytest.importorskip("watchfiles", reason="--watch needs the serve extra (watchfiles)")


def test_a_save_runs_the_command_again(tmp_path):
    shader = tmp_path / "s.frag"
    shader.write_text("one")
    runs, stop = [], threading.Event()

    def run():
        runs.append(shader.read_text())
        if len(runs) == 2:
            stop.set()

    loop = threading.Thread(target=watch_loop, args=(run, [str(shader)], stop))
    loop.start()
    deadline = time.monotonic() + 20
    while not runs and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(0.5)                     # the watch has started
    shader.write_text("two")
    loop.join(timeout=20)
    assert not loop.is_alive() and runs == ["one", "two"]


def test_an_error_in_a_run_does_not_end_the_watch(tmp_path):
    from shaderdbg.errors import UsageError
    shader = tmp_path / "s.frag"
    shader.write_text("x")
    runs, stop = [], threading.Event()

    def run():
        runs.append(1)
        if len(runs) == 2:
            stop.set()
            return
        raise UsageError("a bad value")

    loop = threading.Thread(target=watch_loop, args=(run, [str(shader)], stop))
    loop.start()
    time.sleep(1.0)
    shader.write_text("y")
    loop.join(timeout=20)
    assert not loop.is_alive() and len(runs) == 2


def test_bundled_names_are_watched_as_their_files(tmp_path):
    paths = watched_paths(["blinn_phong", str(tmp_path / "missing.frag"), None])
    assert len(paths) == 1 and paths[0].endswith("blinn_phong.frag")
