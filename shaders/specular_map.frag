#version 330 core
// Lighting coefficients from textures: the diffuse colour comes from one map and the
// specular coefficient from another (bright where the surface is shiny), lit by one
// point light with Blinn-Phong.
// shaderdbg inspect shine --shader specular_map

in vec3 v_normal;              // surface normal, not necessarily unit length
in vec3 v_position;            // the shaded point
in vec2 v_uv;                  // texture coordinate

uniform sampler2D u_diffuse_map;
uniform sampler2D u_specular_map;  // the coefficient is in the red channel
uniform vec3 u_light_position;
uniform vec3 u_light_color;
uniform vec3 u_eye_position;
uniform vec3 u_ambient;            // the scene's ambient light
uniform float u_shininess;

out vec4 frag_color;

void main() {
    vec3 normal = normalize(v_normal);
    vec3 light_dir = normalize(u_light_position - v_position);
    vec3 view_dir = normalize(u_eye_position - v_position);
    vec3 half_vector = normalize(light_dir + view_dir);

    vec3 albedo = texture(u_diffuse_map, v_uv).rgb;
    float shine = texture(u_specular_map, v_uv).r;

    float n_dot_l = max(dot(normal, light_dir), 0.0);
    float n_dot_h = max(dot(normal, half_vector), 0.0);

    vec3 ambient = u_ambient * albedo;
    vec3 diffuse = n_dot_l * u_light_color * albedo;
    float spec_power = n_dot_l > 0.0 ? pow(n_dot_h, u_shininess) : 0.0;
    vec3 specular = spec_power * shine * u_light_color;

    vec3 color = ambient + diffuse + specular;
    frag_color = vec4(color, 1.0);
}
