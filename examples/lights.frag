#version 330 core
// An array of structs as a uniform: set and inspect its parts by their GLSL paths.
struct Light {
    vec3 color;
    float intensity;
};
uniform Light u_lights[2];
out vec4 frag_color;

void main() {
    vec3 total = u_lights[0].color * u_lights[0].intensity
               + u_lights[1].color * u_lights[1].intensity;
    frag_color = vec4(total, 1.0);
}
