#version 330 core
// An emissive surface: the light the object gives off itself (emission) added to the
// ambient and diffuse light it reflects. Emission depends on no light and no normal.
// shaderdbg inspect color --shader emission

in vec3 v_normal;                 // surface normal, not necessarily unit length

uniform vec3 u_emission;          // the material's emissive colour
uniform vec3 u_light_direction;   // a directional light: the way its rays travel
uniform vec3 u_light_color;
uniform vec3 u_ambient;           // the scene's ambient light
uniform vec3 u_diffuse_color;     // material

out vec4 frag_color;

void main() {
    vec3 normal = normalize(v_normal);
    vec3 light_dir = normalize(-u_light_direction);
    float n_dot_l = max(dot(normal, light_dir), 0.0);
    vec3 ambient = u_ambient * u_diffuse_color;
    vec3 diffuse = n_dot_l * u_light_color * u_diffuse_color;
    vec3 color = u_emission + ambient + diffuse;
    frag_color = vec4(color, 1.0);
}
