#version 330 core
// Bump mapping under a spot light, the vertex stage: like bump_point.vert, the direction to
// the light goes into tangent space, and so does the spot's axis, so that bump_spot.frag
// can measure the cone there (T, B, N are orthonormal: angles are the same as in eye space).
// shaderdbg inspect v_spot_dir --shader bump_spot

in vec3 a_position;
in vec3 a_normal;
in vec4 a_tangent;               // along increasing u; w the handedness (±1)
in vec2 a_uv;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;    // derived from u_view * u_model unless set
uniform vec3 u_light_position;   // in eye space
uniform vec3 u_spot_direction;   // the spot's axis, in eye space

out vec2 v_uv;
out vec3 v_light_dir;            // towards the light, in tangent space
out vec3 v_spot_dir;             // the spot's axis, in tangent space

void main() {
    vec4 eye_position = u_view * (u_model * vec4(a_position, 1.0));
    gl_Position = u_projection * eye_position;

    vec3 n = normalize(u_normal_matrix * a_normal);
    vec3 t = normalize(u_normal_matrix * a_tangent.xyz);
    vec3 b = cross(n, t) * a_tangent.w;

    vec3 to_light = u_light_position - eye_position.xyz;
    v_light_dir = vec3(dot(to_light, t), dot(to_light, b), dot(to_light, n));
    v_spot_dir = vec3(dot(u_spot_direction, t), dot(u_spot_direction, b), dot(u_spot_direction, n));
    v_uv = a_uv;
}
