#version 330 core
// One local of every capturable basic type, each computed from the uniforms
// with one simple operation, so the capture sees the type the compiler gives
// it. Matrices are built from column vectors: m[col][row].
uniform float u_f;
uniform vec2 u_v2;
uniform vec3 u_v3;
uniform vec4 u_v4;
uniform int u_i;
uniform ivec2 u_i2;
uniform ivec3 u_i3;
uniform ivec4 u_i4;
uniform uint u_u;
uniform uvec2 u_u2;
uniform uvec3 u_u3;
uniform uvec4 u_u4;
uniform bool u_b;
uniform bvec2 u_b2;
uniform bvec3 u_b3;
uniform bvec4 u_b4;
uniform mat2x3 u_m23;
out vec4 frag_color;

void main() {
    float t_float = u_f * 2.0;
    vec2 t_vec2 = u_v2 + 1.0;
    vec3 t_vec3 = -u_v3;
    vec4 t_vec4 = u_v4 * 0.5;
    int t_int = u_i * 3;
    ivec2 t_ivec2 = u_i2 - 1;
    ivec3 t_ivec3 = u_i3 * 2;
    ivec4 t_ivec4 = -u_i4;
    uint t_uint = u_u + 5u;
    uvec2 t_uvec2 = u_u2 * 2u;
    uvec3 t_uvec3 = u_u3 + 1u;
    uvec4 t_uvec4 = u_u4 / 2u;
    bool t_bool = !u_b;
    bvec2 t_bvec2 = not(u_b2);
    bvec3 t_bvec3 = not(u_b3);
    bvec4 t_bvec4 = not(u_b4);
    mat2 t_mat2 = mat2(u_v2, u_v2 * 3.0);
    mat3 t_mat3 = mat3(u_v3, u_v3 + 1.0, u_v3 * -2.0);
    mat4 t_mat4 = mat4(u_v4, u_v4.yzwx, u_v4 * 0.5, -u_v4);
    mat2x3 t_mat2x3 = mat2x3(u_v3, u_v3.zxy);
    mat2x3 t_held = u_m23;
    frag_color = vec4(t_float);
}
