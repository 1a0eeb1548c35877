#version 330 core
// Reads a tangent with its handedness in w.
in vec3 a_position;
in vec3 a_normal;
in vec4 a_tangent;
out vec3 v_b;
void main() {
    vec3 bitangent = cross(a_normal, a_tangent.xyz) * a_tangent.w;
    v_b = bitangent;
    gl_Position = vec4(a_position, 1.0);
}
