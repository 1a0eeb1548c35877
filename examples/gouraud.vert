#version 330 core
// Gouraud: Lambert lighting per vertex, tinted by a per-vertex colour, interpolated.
in vec3 a_position;
in vec3 a_normal;
in vec3 a_color;
uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;
uniform vec3 u_light_dir;
out vec3 v_color;
void main() {
    vec3 n = normalize(u_normal_matrix * a_normal);
    float lambert = max(dot(n, normalize(u_light_dir)), 0.0);
    v_color = a_color * lambert;
    gl_Position = u_projection * u_view * u_model * vec4(a_position, 1.0);
}
