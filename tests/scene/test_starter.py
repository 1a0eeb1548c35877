"""`shaderdbg new` and `--scene NAME`: a copy of a bundled shader starts from the original's scene."""

from __future__ import annotations

import json

import numpy as np

from shaderdbg import resources
from tests.conftest import run_cli as run


def pixel(*args):
    return json.loads(run("inspect", *args, "--at", "3,5", "--json").stdout)["pixels"][0]["value"]


def test_scene_takes_a_bundled_shaders_name(gl, tmp_path):
    """A copy driven by --scene blinn_phong gives the bundled shader's values; without it, the zeros."""
    copy = tmp_path / "my_blinn.frag"
    copy.write_text(resources.bundled_text("blinn_phong.frag"))
    original = pixel("diffuse", "--shader", "blinn_phong")
    assert pixel("diffuse", "--shader", str(copy), "--scene", "blinn_phong") == original
    assert pixel("diffuse", "--shader", str(copy)) != original
    assert pixel("diffuse", "--scene", "blinn_phong") == original          # the scene names its own shader
    err = run("inspect", "diffuse", "--scene", "blinn_phonk", code=2).stderr
    assert err.startswith("error: scene file 'blinn_phonk' does not exist")


def test_new_copies_a_pair_with_its_scene_and_textures(gl, tmp_path):
    """bump_point: its fragment stage, scene, vertex stage and normal map; the copy runs as the original."""
    dest = tmp_path / "start"
    out = run("new", "bump_point", str(dest)).stdout.split()
    assert sorted(out) == sorted(str(dest / f) for f in ("bump_map.frag", "bump_point.toml", "bump_point.vert",
                                                         "textures/domes_normal.png"))
    assert (dest / "bump_point.vert").read_text() == resources.bundled_text("bump_point.vert")
    scene = str(dest / "bump_point.toml")
    got = np.array(pixel("diffuse", "--scene", scene))
    np.testing.assert_array_equal(got, pixel("diffuse", "--scene", "bump_point"))


def test_new_names_the_shader_in_a_scene_that_did_not(gl, tmp_path):
    dest = tmp_path / "mine"
    run("new", "blinn_phong", str(dest))
    assert 'shader = "blinn_phong.frag"' in (dest / "blinn_phong.toml").read_text()
    assert pixel("diffuse", "--scene", str(dest / "blinn_phong.toml")) == pixel("diffuse", "--scene", "blinn_phong")


def test_new_never_replaces_a_file(tmp_path):
    """One file of the user's in the way: nothing is written, the error names it."""
    dest = tmp_path / "mine"
    dest.mkdir()
    (dest / "blinn_phong.frag").write_text("// my work")
    err = run("new", "blinn_phong", str(dest), code=2).stderr
    assert err.startswith("error: not copying blinn_phong: already there:") and "blinn_phong.frag" in err
    assert (dest / "blinn_phong.frag").read_text() == "// my work" and not (dest / "blinn_phong.toml").exists()


def test_new_of_an_unknown_name_suggests(tmp_path):
    err = run("new", "blinn_phonk", str(tmp_path / "x"), code=2).stderr
    assert err.startswith("error: no bundled shader 'blinn_phonk'") and "Did you mean blinn_phong" in err
    assert not (tmp_path / "x").exists()


def test_new_where_no_folder_can_be_made_is_one_line(tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    result = run("new", "blinn_phong", str(blocker / "sub"), code=2)
    assert result.stderr.startswith("error: cannot write '") and "Traceback" not in result.stderr
    assert len(result.stderr.splitlines()) == 1
