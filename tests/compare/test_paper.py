"""The paper without GL: the handout's tangent example, normal maps, the textures, the registry, probe scenes."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from shaderdbg import BadValue, UsageError, resources
from shaderdbg.check.references import reference, references
from shaderdbg.check.run import bundled_with_papers, named_steps, probe_scenes
from shaderdbg.check.targets import bundled_stages, paper_inputs
from shaderdbg.compare.paper import PAPERS, Inputs, evaluate
from shaderdbg.compare.paper.normalmap import UP, decode, encode, from_height, slopes, to_rgba8
from shaderdbg.compare.paper.tangent import face_tangent, parse_vertex, triangle_tangent
from shaderdbg.pipeline.shader import load
from shaderdbg.pipeline.vertex import split_scene
from shaderdbg.scene.spec import load_image, resolve

TEXTURES = Path(__file__).parents[2] / "shaders" / "textures"
HANDOUT = ("0,20,0:0,0", "20,20,0:1,0", "0,0,0:0,1")


# -- tangent space: the handout's worked example ---------------------------------------------------


def test_the_handouts_face_tangent_step_by_step():
    """V1 (0,20,0) uv (0,0), V2 (20,20,0) uv (1,0), V3 (0,0,0) uv (0,1): every number of the handout."""
    face = face_tangent(*(parse_vertex(v) for v in HANDOUT))
    np.testing.assert_array_equal(face.e21[0], [20, 0, 0])
    np.testing.assert_array_equal(face.e21[1], [1, 0])
    np.testing.assert_array_equal(face.e31[0], [0, -20, 0])
    np.testing.assert_array_equal(face.e31[1], [0, 1])
    assert face.edge == "E21"
    np.testing.assert_array_equal(face.t_raw, [20, 0, 0])
    np.testing.assert_array_equal(face.t, [1, 0, 0])
    np.testing.assert_array_equal(face.n_raw, [0, 0, -400])
    np.testing.assert_array_equal(face.n, [0, 0, -1])
    np.testing.assert_array_equal(face.b, [0, 1, 0])
    np.testing.assert_array_equal(face.m_wt, np.diag([1, 1, -1]))
    assert face.notes == []


def test_the_handouts_formula_corrected_gives_the_same_tangent():
    """generatTangent with st2 from s[3]: coef = 1, tangent = (20, 0, 0), the direction of T."""
    t = triangle_tangent(*(parse_vertex(v) for v in HANDOUT))
    np.testing.assert_array_equal(t.st1, [1, 0])
    np.testing.assert_array_equal(t.st2, [0, 1])
    assert t.det == 1 and t.coef == 1
    np.testing.assert_array_equal(t.tangent, [20, 0, 0])


def test_the_handouts_slip_gives_inf_and_nan():
    """As printed, st2 repeats s[2]: the determinant is 0, coef = 1/0 = inf and inf·0 is NaN."""
    t = triangle_tangent(*(parse_vertex(v) for v in HANDOUT), as_printed=True)
    np.testing.assert_array_equal(t.st2, t.st1)
    assert t.det == 0 and np.isposinf(t.coef)
    assert np.isnan(t.tangent).all()


def test_an_edge_without_u_change_falls_back_to_e31():
    """T comes from E31 where E21.u is 0 (the handout's note), and a triangle with no u change says so."""
    face = face_tangent(parse_vertex("0,0,0:0,0"), parse_vertex("0,5,0:0,1"), parse_vertex("4,0,0:2,0"))
    assert face.edge == "E31"
    np.testing.assert_array_equal(face.t_raw, [2, 0, 0])
    np.testing.assert_array_equal(face.t, [1, 0, 0])
    flat = face_tangent(parse_vertex("0,0,0:0,0"), parse_vertex("0,5,0:0,1"), parse_vertex("4,0,0:0,2"))
    assert flat.notes and not np.isfinite(flat.t).any()


@pytest.mark.parametrize("text", ["0,20,0", "0,20:0,0", "a,b,c:u,v", "1,2,3:4,5,6"])
def test_a_malformed_vertex_is_a_bad_value(text):
    with pytest.raises(BadValue, match="x,y,z:u,v"):
        parse_vertex(text)


# -- normal maps --------------------------------------------------------------------------------


def test_the_straight_up_normal_is_the_blue_of_normal_maps():
    """r = (x + 1)/2 …: (0, 0, 1) encodes as (0.5, 0.5, 1.0), and decode is the shaders' (c − 0.5)·2."""
    np.testing.assert_array_equal(encode([0.0, 0.0, 1.0]), UP)
    n = np.array([[0.6, -0.8, 0.0], [0.0, 0.0, -1.0]])
    np.testing.assert_allclose(decode(encode(n)), n, rtol=0, atol=1e-15)
    assert to_rgba8(encode([0.0, 0.0, 1.0])[None]).tolist() == [[128, 128, 255, 255]]


def test_a_height_ramp_leans_the_normal_downhill():
    """Heights rising along s (to the right) tilt the normal towards −s; flat ground is (0, 0, 1)."""
    height = np.tile(np.array([0.0, 0.25, 0.5, 0.25]), (4, 1))
    ds, dt = slopes(height, 2.0)
    assert ds[0, 1] == (0.5 - 0.0) * 2.0 and np.all(dt == 0)
    n = from_height(height, 2.0)
    assert n[0, 1, 0] < 0 and n[0, 3, 0] > 0
    np.testing.assert_allclose(np.linalg.norm(n, axis=-1), 1.0, atol=1e-15)
    np.testing.assert_array_equal(from_height(np.zeros((3, 3)), 5.0)[1, 1], [0, 0, 1])


def _texture_script():
    spec = importlib.util.spec_from_file_location("make_textures", TEXTURES / "make_textures.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_committed_textures_are_what_the_script_makes():
    """Every PNG in shaders/textures is exactly what make_textures.py computes (row 0 at the bottom)."""
    made = _texture_script().textures()
    assert sorted(made) == sorted(p.name for p in TEXTURES.glob("*.png"))
    for name, pixels in made.items():
        np.testing.assert_array_equal(load_image(TEXTURES / name), pixels, err_msg=name)


def test_the_brick_normal_map_is_its_height_maps():
    """bricks_normal.png is the normal map of bricks_height.png, encoded to 8 bits."""
    script = _texture_script()
    height = load_image(TEXTURES / "bricks_height.png")[..., 0] / 255.0
    normals = decode(load_image(TEXTURES / "bricks_normal.png")[..., :3] / 255.0)
    np.testing.assert_allclose(normals, from_height(height, script.BRICK_SCALE), atol=1 / 255 + 1e-12)


# -- the registry -------------------------------------------------------------------------------


def test_every_bundled_fragment_shader_has_a_paper():
    """Each bundled .frag has a paper and each paper a bundled shader."""
    assert sorted(PAPERS) == sorted(resources.bundled_shaders()) == bundled_with_papers()


def _declared_steps(info) -> set[str]:
    """A source's named intermediates: its float locals and its outputs (integer locals are loop counters)."""
    declared = {v.name for v in info.locals if v.type not in ("int", "uint")}
    return declared | {v.name for v in info.globals if v.storage == "out"}


@pytest.mark.parametrize("name", sorted(PAPERS))
def test_the_paper_names_every_local_and_output_of_its_shader(name):
    """The paper works out every named intermediate (each float local, each output) of each stage, and nothing else.

    Integer locals are loop counters (light_review's i), not steps of the shading.
    """
    stages = bundled_stages(name)
    assert {s.variable for s in named_steps(name) if s.stage == "fragment"} == _declared_steps(stages.fragment.info)
    vertex = {s.variable for s in named_steps(name) if s.stage == "vertex"}
    assert vertex == (_declared_steps(stages.vertex.info) if stages.vertex else set())


@pytest.mark.parametrize("name", sorted(PAPERS))
def test_every_probe_scene_drives_its_shader(name):
    """Every probe scene resolves against the shader (no unknown name) and sweeps what the default sweeps."""
    stages = bundled_stages(name)
    scenes = probe_scenes(name)
    assert scenes[0].name == "default" and len(scenes) >= 2
    swept = None
    for probe in scenes:
        if stages.vertex is not None:      # the fragment stage gets its share; inputs come from the raster
            spec = split_scene(probe.spec, stages.fragment.info, stages.vertex.info)[0]
            assert paper_inputs(name, probe).vertex.size[0] > 0, probe.name
        else:
            spec = probe.spec
        scene = resolve(stages.fragment.info, spec)
        assert swept is None or sorted(scene.swept_paths) == swept, probe.name   # one program per step
        swept = sorted(scene.swept_paths)


def _default_steps(name):
    sh = load(name)
    return evaluate(name, Inputs.of_scene(resolve(sh.info, sh.default_scene)))


@pytest.mark.parametrize("shader, variable, ops", [
    ("phong", "reflect_dir", {"reflect"}),
    ("phong", "n_dot_l", {"dot", "max"}),
    ("blinn_phong", "spec_power", {"pow", "select"}),
    ("point_light", "attenuation", {"/"}),
    ("grayscale", "gray", {"dot"}),
    ("bump_map", "bump_normal", {"-", "*"}),
    ("bump_procedural", "offset", {"fract", "-"}),
])
def test_each_step_records_the_operations_of_its_own_line(shader, variable, ops):
    """The registry lists the ops applied on a step's line, not its operands' (they have their own steps)."""
    assert set(reference(shader, variable).ops) == ops


def test_the_registry_maps_every_step_to_its_expected_array():
    """(shader, variable, stage) → Reference for every step; calling it gives the float32 expected array."""
    assert len(references()) == sum(len(named_steps(s)) for s in PAPERS)
    sh = load("diffuse")
    inputs = Inputs.of_scene(resolve(sh.info, sh.default_scene))
    got = reference("diffuse", "n_dot_l")(inputs)
    assert got.shape == (16, 16, 1) and got.dtype == np.float32
    normal = inputs["v_normal"].value / np.linalg.norm(inputs["v_normal"].value, axis=-1, keepdims=True)
    light = -inputs["u_light_direction"].value
    light /= np.linalg.norm(light, axis=-1, keepdims=True)
    np.testing.assert_allclose(got[..., 0], np.maximum(np.sum(normal * light, axis=-1), 0), rtol=1e-6)
    with pytest.raises(UsageError, match="not a named step"):
        reference("diffuse", "nope")


def test_a_loop_step_has_one_run_per_light():
    """light_review's loop runs three times; `total` also has the run of its declaration."""
    steps = _default_steps("light_review")
    assert len(steps.runs("attenuation")) == 3 and len(steps.runs("total")) == 4
    # light 0 is directional (w = 0): no attenuation whatever its k
    assert steps.runs("attenuation")[0].value.value.max() == 1.0
    assert steps.runs("attenuation")[1].value.value.max() < 1.0


def test_the_discard_paper_marks_where_later_steps_run():
    """texture_discard's row 7 crosses the ring's hole and its outside: texel does not run there."""
    steps = _default_steps("texture_discard")
    reached = steps.runs("texel")[0].reached[0]
    coverage = steps.runs("coverage")[0]
    assert coverage.reached is None
    np.testing.assert_array_equal(reached, coverage.value.value[0, :, 0] >= 0.5)
    assert 0 < reached.sum() < reached.size


def test_a_pairs_steps_are_looked_up_by_stage():
    """A name both stages of a pair declare needs its stage; a vertex reference is per vertex (N, C): here the
    plane's normals through the inverse transpose of the default scene's model matrix."""
    with pytest.raises(UsageError, match="both stages"):
        reference("bump_point", "normal")
    default = probe_scenes("bump_point")[0]
    inputs = paper_inputs("bump_point", default)
    got = reference("bump_point", "normal", "vertex")(inputs)
    model = np.array([float(x) for x in default.spec.set["u_model"].split(",")]).reshape(4, 4).T
    normals = inputs.vertex["a_normal"].value[0] @ np.linalg.inv(model[:3, :3])    # (M^-T n)^T = n^T M^-1
    np.testing.assert_allclose(got, normals / np.linalg.norm(normals, axis=-1, keepdims=True), atol=1e-7)
    w, h = default.spec.size
    assert reference("bump_point", "normal", "fragment")(inputs).shape == (h, w, 3)
