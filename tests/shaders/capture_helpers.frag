#version 330 core
// Values flowing through a helper's parameters: `in` (v, k), `out` (result)
// and `inout` (acc). `acc` is also a local of main: that name alone is main's.
uniform vec3 u_a;
uniform float u_k;
out vec4 frag_color;

void scale(in vec3 v, in float k, out vec3 result, inout float acc) {
    vec3 scaled = v * k;      // @scaled: a local of the helper
    result = scaled + 1.0;
    acc += scaled.x;
}

void main() {
    float acc = 2.0;
    vec3 r;
    scale(u_a, u_k, r, acc);  // r is written through the out parameter
    acc *= 3.0;               // main's acc moves on; scale's acc does not
    frag_color = vec4(r * acc, 1.0);
}
