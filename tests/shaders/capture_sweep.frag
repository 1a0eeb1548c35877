#version 330 core
// Inputs to sweep and hold: v across x, q across y, u_held constant.
in float v;
in vec2 q;
uniform float u_held;
out vec4 frag_color;

void main() {
    float s = v;
    vec2 t = q;
    float h = u_held;
    vec3 grid = vec3(v, q.x, u_held);
    frag_color = vec4(grid, s + t.y + h);
}
