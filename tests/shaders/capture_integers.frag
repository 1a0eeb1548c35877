#version 330 core
// Integers copied through unchanged, to check how many bits each encoding keeps.
uniform int u_i;
uniform uint u_u;
out vec4 frag_color;

void main() {
    int i = u_i;
    uint u = u_u;
    frag_color = vec4(float(i), float(u), 0.0, 1.0);
}
