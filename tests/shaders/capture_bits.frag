#version 330 core
// A float made from a 32-bit pattern, so any pattern (NaN payloads, -0.0,
// infinities, subnormals) reaches the capture without arithmetic on it.
uniform uint u_bits;
uniform uvec4 u_bits4;
out vec4 frag_color;

void main() {
    float f = uintBitsToFloat(u_bits);
    vec4 f4 = uintBitsToFloat(u_bits4);
    frag_color = vec4(f) + f4;
}
