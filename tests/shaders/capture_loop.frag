#version 330 core
// A sum accumulated in a for loop: after iteration i (1-based) it holds
// u_base + i * u_step. u_count sets how many times the body runs.
uniform float u_base;
uniform float u_step;
uniform int u_count;
out vec4 frag_color;

void main() {
    float sum = u_base;
    for (int i = 0; i < u_count; i++) {
        sum += u_step;  // @loop-body
    }
    frag_color = vec4(sum);
}
