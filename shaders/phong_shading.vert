#version 330 core
// Phong shading, the vertex stage: the position and the normal are moved into eye space
// (model, view and normal matrices) and handed on to be interpolated; the lighting is
// worked out for every fragment by phong.frag (the Phong reflection model), with the
// eye at the origin of eye space.
// shaderdbg inspect v_normal --shader phong_shading

in vec3 a_position;
in vec3 a_normal;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;    // derived from u_view * u_model unless set

out vec3 v_position;             // eye space
out vec3 v_normal;               // eye space, not unit length: phong.frag normalizes it

void main() {
    vec4 world_position = u_model * vec4(a_position, 1.0);
    vec4 eye_position = u_view * world_position;
    vec4 clip_position = u_projection * eye_position;

    v_position = eye_position.xyz;
    v_normal = u_normal_matrix * a_normal;
    gl_Position = clip_position;
}
