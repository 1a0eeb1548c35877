#version 330 core
// Blinn-Phong lighting from one point light, each step in a named variable so
// that it can be inspected: shaderdbg inspect half_vector --shader blinn_phong

in vec3 v_normal;             // surface normal, not necessarily unit length
in vec3 v_position;           // the shaded point

uniform vec3 u_light_position;
uniform vec3 u_light_color;
uniform vec3 u_eye_position;
uniform vec3 u_ambient;        // the scene's ambient light
uniform vec3 u_diffuse_color;  // material
uniform vec3 u_specular_color; // material
uniform float u_shininess;

out vec4 frag_color;

void main() {
    vec3 normal = normalize(v_normal);
    vec3 light_dir = normalize(u_light_position - v_position);
    vec3 view_dir = normalize(u_eye_position - v_position);
    vec3 half_vector = normalize(light_dir + view_dir);

    float n_dot_l = max(dot(normal, light_dir), 0.0);
    float n_dot_h = max(dot(normal, half_vector), 0.0);

    vec3 ambient = u_ambient * u_diffuse_color;
    vec3 diffuse = n_dot_l * u_light_color * u_diffuse_color;
    float spec_power = n_dot_l > 0.0 ? pow(n_dot_h, u_shininess) : 0.0;
    vec3 specular = spec_power * u_light_color * u_specular_color;

    vec3 color = ambient + diffuse + specular;
    frag_color = vec4(color, 1.0);
}
