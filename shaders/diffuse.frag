#version 330 core
// Diffuse light from a directional light (parallel rays, no attenuation): the lab's
// I_d = max(N·L, 0)·L_d·M_d, with N and L normalised first so that N·L = cos(θ).
// shaderdbg inspect n_dot_l --shader diffuse

in vec3 v_normal;                  // surface normal, not necessarily unit length

uniform vec3 u_light_direction;    // the way the light travels (from the light to the scene)
uniform vec3 u_light_diffuse;      // L_d
uniform vec3 u_material_diffuse;   // M_d

out vec4 frag_color;

void main() {
    vec3 normal = normalize(v_normal);
    vec3 light_dir = normalize(-u_light_direction);   // from the surface towards the light
    float n_dot_l = max(dot(normal, light_dir), 0.0);
    vec3 diffuse = n_dot_l * u_light_diffuse * u_material_diffuse;
    frag_color = vec4(diffuse, 1.0);
}
