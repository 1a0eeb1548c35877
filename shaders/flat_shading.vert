#version 330 core
// Flat shading, the vertex stage: each vertex is lit here (ambient + Lambert diffuse from
// a directional light, in eye space) and its colour handed on `flat`: the rasterizer does
// not interpolate it, so every fragment of a triangle takes the colour of the triangle's
// provoking vertex (GL's default: its last one). One colour per triangle.
// shaderdbg inspect n_dot_l --shader flat_shading

in vec3 a_position;
in vec3 a_normal;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;    // derived from u_view * u_model unless set
uniform vec3 u_light_direction;  // the direction the light travels, in eye space
uniform vec3 u_light_color;
uniform vec3 u_ambient;          // the scene's ambient light
uniform vec3 u_diffuse_color;    // material

flat out vec3 v_color;

void main() {
    vec4 world_position = u_model * vec4(a_position, 1.0);
    vec4 eye_position = u_view * world_position;
    vec4 clip_position = u_projection * eye_position;
    vec3 normal = normalize(u_normal_matrix * a_normal);

    vec3 light_dir = normalize(-u_light_direction);
    float n_dot_l = max(dot(normal, light_dir), 0.0);
    vec3 ambient = u_ambient * u_diffuse_color;
    vec3 diffuse = n_dot_l * u_light_color * u_diffuse_color;

    v_color = ambient + diffuse;
    gl_Position = clip_position;
}
