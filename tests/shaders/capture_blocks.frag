#version 330 core
// Interface blocks: a named input block, anonymous input and uniform blocks, a named uniform block.
in VS_OUT {
    vec3 n;
    flat int k;
} fs_in;
layout(std140) uniform Block { vec4 tint; float w[2]; };
in Anon { vec2 uv; };
uniform Mats { mat3 m; } mats;
out vec4 c;
void main() {
    vec4 t = vec4(fs_in.n * float(fs_in.k), 1.0) * tint + vec4(uv, w[1], 0.0);
    c = t + vec4(mats.m[0], 0.0);
}
