#version 330 core
// Ambient light, the lab's I_a = G_a·M_a + L_a·M_a: the scene's global ambient and
// one light's ambient colour, each scaled by the material's ambient coefficient.
// shaderdbg inspect ambient --shader ambient

uniform vec3 u_global_ambient;     // G_a (gl_LightModel.ambient)
uniform vec3 u_light_ambient;      // L_a (gl_LightSource[0].ambient)
uniform vec3 u_material_ambient;   // M_a (gl_FrontMaterial.ambient)

out vec4 frag_color;

void main() {
    vec3 global_term = u_global_ambient * u_material_ambient;
    vec3 light_term = u_light_ambient * u_material_ambient;
    vec3 ambient = global_term + light_term;
    frag_color = vec4(ambient, 1.0);
}
