#version 330 core
// Every basic type computed per vertex from the attributes, to be captured by transform feedback.
in vec3 a_position;
in vec2 a_uv;
in int a_id;
out vec3 v_pos;
void main() {
    float f = a_uv.x * 4.0;                      // quarters: exact
    vec2 f2 = a_uv * 2.0;
    vec3 f3 = a_position + vec3(1.0);
    vec4 f4 = vec4(a_position, f);
    int i = a_id * 3 - 1;
    ivec2 i2 = ivec2(a_id, -a_id);
    ivec3 i3 = ivec3(a_id) + ivec3(1, 2, 3);
    ivec4 i4 = ivec4(i2, i3.xy);
    uint u = uint(a_id) + 7u;
    uvec2 u2 = uvec2(u, u * 2u);
    uvec3 u3 = uvec3(u2, 9u);
    uvec4 u4 = uvec4(u3, u + 1u);
    bool b = a_id > 1;
    bvec2 b2 = bvec2(b, !b);
    bvec3 b3 = bvec3(b2, true);
    bvec4 b4 = bvec4(b3, a_id == 0);
    mat2 m2 = mat2(f, 1.0, 2.0, 3.0);
    mat3 m3 = mat3(f3, f3 * 2.0, vec3(f));
    mat4 m4 = mat4(f4, f4 * 2.0, vec4(1.0), vec4(f));
    mat2x3 m23 = mat2x3(f3, vec3(f));
    v_pos = f3 + vec3(float(i + int(u) + int(b)) + m2[0][0] + m3[2][2] + m4[3][3] + m23[1][1]
                      + float(i4.x + int(u4.w) + int(b4.w)));
    gl_Position = vec4(a_position, 1.0);
}
