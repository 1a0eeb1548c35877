#version 330 core
// A sum accumulated in a loop: after the k-th run of line 12 it holds
// u_base + k * u_step (u_count runs in all).
uniform float u_base;
uniform float u_step;
uniform int u_count = 3;
out vec4 frag_color;

void main() {
    float acc = u_base;
    for (int i = 0; i < u_count; i++) {
        acc += u_step;
    }
    frag_color = vec4(acc);
}
