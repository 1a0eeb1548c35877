#version 330 core
// Gouraud shading, the vertex stage: the whole Blinn-Phong colour (ambient + diffuse +
// the specular (N·H)^s of a point light) is worked out per vertex, in eye space with the
// viewer at the origin, and the rasterizer interpolates it across each triangle. A
// highlight that falls between vertices is lost: Phong shading (phong_shading) is not.
// shaderdbg inspect specular --shader gouraud

in vec3 a_position;
in vec3 a_normal;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;    // derived from u_view * u_model unless set
uniform vec3 u_light_position;   // in eye space
uniform vec3 u_light_color;
uniform vec3 u_ambient;          // the scene's ambient light
uniform vec3 u_diffuse_color;    // material
uniform vec3 u_specular_color;   // material
uniform float u_shininess;

out vec3 v_color;

void main() {
    vec4 world_position = u_model * vec4(a_position, 1.0);
    vec4 eye_position = u_view * world_position;
    vec4 clip_position = u_projection * eye_position;
    vec3 normal = normalize(u_normal_matrix * a_normal);

    vec3 light_dir = normalize(u_light_position - eye_position.xyz);
    vec3 view_dir = normalize(-eye_position.xyz);
    vec3 half_vector = normalize(light_dir + view_dir);
    float n_dot_l = max(dot(normal, light_dir), 0.0);
    float n_dot_h = max(dot(normal, half_vector), 0.0);
    float spec_power = n_dot_l > 0.0 ? pow(n_dot_h, u_shininess) : 0.0;

    vec3 ambient = u_ambient * u_diffuse_color;
    vec3 diffuse = n_dot_l * u_light_color * u_diffuse_color;
    vec3 specular = spec_power * u_light_color * u_specular_color;
    v_color = ambient + diffuse + specular;
    gl_Position = clip_position;
}
