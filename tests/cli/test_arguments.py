"""How commands are given a shader: positional or --shader alike, and the scene file beside it read."""

from __future__ import annotations

import json
import subprocess
import sys
import threading
import urllib.request

import pytest

from ..conftest import run_cli

#: the scene options that make a run small (4x4: the values below are those of pixel (1, 2))
SMALL = ("--size", "4x4")


@pytest.mark.parametrize("command", [
    ("inspect", "n_dot_l", "{shader}", "--at", "1,2", *SMALL, "--json"),
    ("trace", "{shader}", "--at", "1,2", *SMALL, "--json"),
    ("vars", "{shader}", "--json"),
    ("where", "u_light_position.x > 1.0", "{shader}", *SMALL, "--json"),
    ("coverage", "{shader}", *SMALL, "--json"),
    ("hazards", "{shader}", *SMALL, "--json"),
], ids=lambda c: c[0])
def test_the_shader_positional_is_the_shader_option(gl, command):
    """`CMD … SHADER` prints what `CMD … --shader SHADER` does (spot_light, not the default blinn_phong)."""
    positional = [a.replace("{shader}", "spot_light") for a in command]
    option = [a for a in command if a != "{shader}"] + ["--shader", "spot_light"]
    default = [a for a in command if a != "{shader}"]
    given = run_cli(*positional).stdout
    assert given == run_cli(*option).stdout
    if command[0] != "hazards":   # neither shader's hazards fire in its own scene: the two reports agree
        assert given != run_cli(*default).stdout


def test_a_shader_named_both_ways_is_one_usage_line(gl):
    err = run_cli("trace", "spot_light", "--shader", "blinn_phong", code=2).stderr
    assert err.startswith("error: the shader is named twice (spot_light and --shader blinn_phong)")
    assert len(err.splitlines()) == 1


@pytest.fixture
def copy(tmp_path, monkeypatch):
    """A copy of blinn_phong as `shaderdbg new` makes it (blinn_phong.frag, blinn_phong.toml), cwd beside it."""
    monkeypatch.chdir(tmp_path)
    made = run_cli("new", "blinn_phong", "my_blinn")
    return tmp_path / "my_blinn" / "blinn_phong.frag", made


def test_new_prints_a_command_for_each_face_of_the_copy(copy):
    fragment, made = copy
    said = made.stderr.splitlines()
    for command in (f"shaderdbg inspect VARIABLE my_blinn/blinn_phong.frag", "shaderdbg trace my_blinn/blinn_phong.frag",
                    "shaderdbg check my_blinn/blinn_phong.frag --against blinn_phong",
                    "shaderdbg serve my_blinn/blinn_phong.frag"):
        assert any(line.strip().startswith(command) for line in said), (command, said)


def test_the_scene_beside_the_shader_drives_it_and_is_named(gl, copy):
    """The copy without --scene gives the bundled shader's values (its scene is read, and said to be);
    with the scene file gone it is the least scene again (every input 0: normalize(0) is NaN)."""
    fragment, _ = copy
    rel = "my_blinn/blinn_phong.frag"
    args = ("inspect", "diffuse", rel, "--at", "20,40", "--json")
    beside = run_cli(*args)
    bundled = json.loads(run_cli("inspect", "diffuse", "--at", "20,40", "--json").stdout)["pixels"]
    assert json.loads(beside.stdout)["pixels"] == bundled
    assert beside.stderr.splitlines()[0].startswith("scene: my_blinn/blinn_phong.toml (beside the shader")
    for command in (("trace", rel, "--at", "20,40", "--json"), ("vars", rel, "--at", "20,40", "--json")):
        assert run_cli(*command).stderr.startswith("scene: my_blinn/blinn_phong.toml")
    fragment.with_suffix(".toml").unlink()
    alone = run_cli("inspect", "normal", rel, "--at", "20,40", "--json")
    assert "scene:" not in alone.stderr
    assert json.loads(alone.stdout)["pixels"][0]["value"] == ["nan", "nan", "nan"]


def test_a_scene_given_wins_over_the_one_beside(gl, copy, tmp_path):
    fragment, _ = copy
    (tmp_path / "other.toml").write_text('[set]\nv_normal = "0, 0, 1"\nv_position = "0, 0, 0"\n'
                                          'u_light_position = "0, 0, 1"\nu_light_color = "1, 1, 1"\n'
                                          'u_diffuse_color = "1, 1, 1"\n')
    out = run_cli("inspect", "n_dot_l", str(fragment), "--scene", "other.toml", "--at", "0,0", "--json")
    assert "scene:" not in out.stderr
    assert json.loads(out.stdout)["pixels"][0]["value"] == [1.0]


def test_serve_reads_the_scene_beside_the_shader(gl, copy):
    fragment, _ = copy
    proc = subprocess.Popen([sys.executable, "-m", "shaderdbg", "serve", str(fragment), "--no-open"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    stop = threading.Timer(60, proc.kill)       # a server that never prints its URL fails the test, not the run
    stop.start()
    try:
        base, token = proc.stdout.readline().strip().split("/?token=")
        with urllib.request.urlopen(f"{base}/api/session?token={token}", timeout=30) as answer:
            assert json.load(answer)["scene"] == str(fragment.with_suffix(".toml"))
    finally:
        stop.cancel()
        proc.terminate()
        proc.wait(15)
    assert f"scene: {fragment.with_suffix('.toml')} (beside the shader" in proc.stderr.read()


def test_new_names_a_scene_not_beside_the_fragment_stage_on_each_line(gl, tmp_path, monkeypatch):
    """bump_point's fragment stage is bump_map.frag and its scene bump_point.toml: no scene beside it, so
    each command printed names the scene; the check names both stages; the inspect line runs as printed."""
    monkeypatch.chdir(tmp_path)
    said = [line.strip() for line in run_cli("new", "bump_point", "b").stderr.splitlines()]
    assert said[0] == "start with:"
    assert "shaderdbg inspect VARIABLE b/bump_map.frag --scene b/bump_point.toml" in said
    assert "shaderdbg check b/bump_point.vert b/bump_map.frag --against bump_point" in said
    inspect = next(line for line in said if line.startswith("shaderdbg inspect"))
    out = run_cli(*inspect.replace("VARIABLE", "light_vec").split()[1:], "--at", "3,3", "--json")
    assert "scene:" not in out.stderr and json.loads(out.stdout)["hints"] == []
