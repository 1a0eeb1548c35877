#version 330 core
// A branch taken only where u_t > 1.0: `hidden` is assigned only inside it.
uniform float u_t;
out vec4 frag_color;

void main() {
    float r = 1.0;
    if (u_t > 1.0) {
        float hidden = u_t * 2.0;
        r = hidden;
    }
    frag_color = vec4(r);
}
