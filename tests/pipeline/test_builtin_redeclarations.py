"""Real-world GLSL as written: built-ins redeclared (gl_FragCoord's origin and pixel centre,
gl_FragDepth's depth layout), interpolateAt*() on held and swept inputs, a mesh's colour and
texture-coordinate attributes by their common names. Each value is checked against the
rasterizer's own rule, worked out by hand, in `inspect` and in the trace alike."""

from __future__ import annotations

import json

import pytest

from tests.conftest import run_cli

SIZE = 8   # an 8×8 frame: every coordinate below is exact in float32


def _inspect(path: str, variable: str, at: str, *extra: str) -> list[float]:
    out = json.loads(run_cli("inspect", variable, "--shader", path, "--at", at, "--size", f"{SIZE}x{SIZE}",
                             "--json", *extra).stdout)
    (pixel,) = out["pixels"]
    assert pixel["state"] == "ok"
    return pixel["value"]


def _traced(path: str, variable: str, at: str, *extra: str) -> list[float]:
    out = json.loads(run_cli("trace", "--shader", path, "--at", at, "--size", f"{SIZE}x{SIZE}", "--json",
                             *extra).stdout)
    return [s["value"] for s in out["steps"] if s.get("variable") == variable][-1]


@pytest.mark.parametrize("layout, row_value", [
    ("origin_upper_left", lambda j: SIZE - j - 0.5),             # rows counted from the top, centres at .5
    ("origin_upper_left, pixel_center_integer", lambda j: SIZE - j - 1.0),
    ("pixel_center_integer", lambda j: float(j)),
])
def test_frag_coord_redeclared_keeps_its_layout(gl, shader_file, layout, row_value):
    path = shader_file(f"""#version 330
layout({layout}) in vec4 gl_FragCoord;
in float v;
out vec4 frag_color;
void main() {{
    float y = gl_FragCoord.y + 0.0 * v;
    frag_color = vec4(y);
}}
""")
    # the swept input still lands on the pixel shaderdbg counts from the bottom-left
    for j in (0, 2, SIZE - 1):
        assert _inspect(path, "y", f"3,{j}", "--vary-y", "v=0:1") == [row_value(j)]
        assert _traced(path, "y", f"3,{j}", "--vary-y", "v=0:1") == [row_value(j)]
        assert _inspect(path, "v", f"3,{j}", "--vary-y", "v=0:1") == [(j + 0.5) / SIZE]


def test_frag_depth_redeclared_and_written(gl, shader_file):
    path = shader_file("""#version 420
layout(depth_greater) out float gl_FragDepth;
out vec4 frag_color;
void main() {
    float d = 0.75;
    gl_FragDepth = d;
    frag_color = vec4(d);
}
""")
    assert _inspect(path, "d", "1,1") == [0.75]
    assert _traced(path, "d", "1,1") == [0.75]


def test_interpolate_at_on_a_swept_input(gl, shader_file):
    path = shader_file("""#version 400
in vec2 v_uv;
out vec4 frag_color;
void main() {
    vec2 c = interpolateAtCentroid(v_uv);
    vec2 s = interpolateAtSample(v_uv, 0);
    vec2 o = interpolateAtOffset(v_uv, vec2(0.5, 0.0));
    frag_color = vec4(c + s, o);
}
""")
    sweep = ("--vary", "v_uv=0,0:1,1")     # v_uv = (x + 0.5) / 8 in both components
    centre = [5.5 / SIZE] * 2
    assert _inspect(path, "c", "5,0", *sweep) == centre          # one sample per pixel: its centre
    assert _inspect(path, "s", "5,0", *sweep) == centre
    assert _inspect(path, "o", "5,0", *sweep) == [6.0 / SIZE] * 2  # half a pixel to the right
    assert _traced(path, "o", "5,0", *sweep) == [6.0 / SIZE] * 2


@pytest.mark.parametrize("name, semantic", [("tex", "uv"), ("aTexCoords", "uv"), ("inColor", "color"),
                                            ("a_col", "color"), ("vertexColour", "color")])
def test_attribute_roles_by_common_names(name, semantic):
    from shaderdbg.scene.mesh import semantic_of
    assert semantic_of(name) == semantic


def test_colour_attribute_is_white_on_a_mesh(gl, shader_file, tmp_path):
    vert = tmp_path / "c.vert"
    vert.write_text("""#version 330
in vec3 aPos;
in vec4 inColor;
out vec4 vColor;
void main() { vColor = inColor; gl_Position = vec4(aPos, 1.0); }
""")
    frag = shader_file("""#version 330
in vec4 vColor;
out vec4 frag_color;
void main() { vec4 c = vColor * 0.5; frag_color = c; }
""")
    assert _inspect(frag, "c", "4,4", "--vert", str(vert), "--mesh", "quad") == [0.5] * 4


VULKAN_BLOCKS = """#version 450
layout(location = 0) in vec2 inUV;
layout(location = 0) out vec4 outColor;
layout(set = 0, binding = 0) uniform UBO {
    layout(offset = 0) vec4 tint;
    layout(offset = 16) float scale;
} ubo;
layout(set = 0, binding = 1) buffer Counter { uint count; } counter;
void main() {
    float s = ubo.scale * 0.5;
    uint prev = atomicAdd(counter.count, 3u);
    uint now = counter.count;
    outColor = ubo.tint * s + vec4(float(prev + now));
}
"""


def test_vulkan_blocks_with_offsets_and_a_storage_counter(gl, shader_file):
    """Vulkan's uniform blocks are std140 (member offsets allowed) and its storage blocks std430; a
    storage block is held like an input, and an atomic on it does what it does for a lone fragment."""
    path = shader_file(VULKAN_BLOCKS)
    given = ("--set", "ubo.scale=3", "--set", "counter.count=7")
    assert _inspect(path, "s", "0,0", *given) == [1.5]
    assert _inspect(path, "prev", "0,0", *given) == [7]
    assert _inspect(path, "now", "0,0", *given) == [10]
    assert _traced(path, "now", "0,0", *given) == [10]
    assert _inspect(path, "prev", "0,0") == [0]              # not given: zero, like an input


def test_unknown_set_on_a_dialect_shader_is_a_usage_error(gl, shader_file):
    path = shader_file(VULKAN_BLOCKS)
    out = run_cli("inspect", "s", "--shader", path, "--set", "nosuch=1", code=2)
    assert "unknown input or uniform for --set 'nosuch'" in out.stderr and "ubo.scale" in out.stderr


@pytest.mark.parametrize("word", ["sample", "buffer", "precise"])
def test_later_keywords_as_names(gl, shader_file, word):
    """GLSL 3.30 lets a shader name a variable `sample` or `buffer` (keywords from 4.00 and 4.30);
    assigned in a braceless if and for, every assignment is seen (a storage-buffer trace cannot
    compile `buffer` as a name: such a trace uses the colour targets)."""
    path = shader_file(f"""#version 330
out vec4 frag_color;
uniform float k;
void main() {{
    float {word}[3];
    if (k > 0.5) {word}[0] = 1.0; else {word}[0] = 2.0;
    for (int i = 1; i < 3; i++) {word}[i] = float(i);
    float t = {word}[0] + {word}[2];
    frag_color = vec4(t);
}}
""")
    assert _inspect(path, f"{word}[0]", "0,0", "--set", "k=1") == [1.0]
    assert _inspect(path, f"{word}[2]", "0,0", "--set", "k=1") == [2.0]
    assert _traced(path, "t", "0,0", "--set", "k=0") == [4.0]
    assert _traced(path, f"{word}[2]", "0,0", "--set", "k=0") == [2.0]


def test_shadertoy_cube_channels_inferred_from_their_lookups(gl, shader_file):
    """A channel read with a direction (a vec3: a variable, a helper's parameter, reflect()'s result)
    is a cube map, the others stay 2D images: the shader compiles as Shadertoy compiles it, each
    channel reading its kind's default texture (opaque white)."""
    path = shader_file("""vec3 sky(vec3 d) { return texture(iChannel1, d).rgb; }
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.xy;
    vec3 dir = normalize(vec3(uv - 0.5, 1.0));
    vec3 env = sky(dir) + textureLod(iChannel2, reflect(dir, vec3(0.0, 1.0, 0.0)) * 2.0, 0.0).rgb;
    vec3 base = texture(iChannel0, uv).rgb;
    fragColor = vec4(env * 0.5 + base * 0.25, 1.0);
}
""", "cubes.glsl")
    assert _inspect(path, "env", "3,3") == [2.0, 2.0, 2.0]
    assert _inspect(path, "base", "3,3") == [1.0, 1.0, 1.0]
    out = json.loads(run_cli("vars", "--shader", path, "--json").stdout)
    types = {r["name"]: r["type"] for r in out["variables"]}
    assert (types["iChannel0"], types["iChannel1"], types["iChannel2"]) == ("sampler2D", "samplerCube", "samplerCube")


def test_an_attribute_no_mesh_supplies_is_zero_and_said(gl, tmp_path):
    """A per-instance or custom attribute (inAlpha) is fed zero at every vertex, as an input nothing
    gives is, and the report says how to give it; --set still gives it."""
    vert = tmp_path / "a.vert"
    vert.write_text("""#version 330
in vec3 aPos;
in float inAlpha;
out float vAlpha;
void main() { vAlpha = inAlpha + 0.5; gl_Position = vec4(aPos, 1.0); }
""")
    def run(*extra):
        return json.loads(run_cli("inspect", "vAlpha", "--vert", str(vert), "--stage", "vertex", "--json",
                                  *extra).stdout)
    out = run()
    assert [v["value"] for v in out["vertices"]] == [[0.5]] * 4
    assert out["held"]["inAlpha"]["how"] == "not given" and "--set" in out["held"]["inAlpha"]["note"]
    assert [v["value"] for v in run("--set", "inAlpha=0.25")["vertices"]] == [[0.75]] * 4


def test_a_storage_blocks_runtime_sized_array_is_held(gl, shader_file):
    """A linked list's `Node nodes[];` (a storage block's runtime-sized member) indexed by an atomic
    counter: no buffer is bound, so the block is held (the counter as given) and the array has a
    fixed number of elements, at zero."""
    path = shader_file("""#version 450
struct Node { vec4 color; uint next; };
layout(set = 0, binding = 1) buffer Counter { uint count; };
layout(set = 0, binding = 3) buffer List { Node nodes[]; };
layout(location = 0) out vec4 outColor;
void main() {
    uint i = atomicAdd(count, 1u);
    nodes[i].next = i + 1u;
    uint after = nodes[i].next + count;
    outColor = vec4(float(after));
}
""")
    assert _inspect(path, "i", "0,0", "--set", "count=5") == [5]
    assert _inspect(path, "after", "0,0", "--set", "count=5") == [12]       # 6 + the counter, now 6
