#version 330 core
// a student's diffuse in the lab's prefixes, the output named as the paper's: the normal never normalized
in vec3 v_normal;
uniform vec3 u_light_dir;
uniform vec3 u_light_diffuse;
uniform vec3 u_material_diffuse;
out vec4 frag_color;

void main() {
    vec3 n = v_normal;
    vec3 l = normalize(-u_light_dir);
    float lambert = max(dot(n, l), 0.0);
    vec3 lit = lambert * u_light_diffuse * u_material_diffuse;
    frag_color = vec4(lit, 1.0);
}
